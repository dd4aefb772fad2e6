#!/usr/bin/env bash
# Regenerates the sensitivity atlas (docs/sensitivity.md): every sweep, the lab experiments
# and the per-arm diagnostics the atlas quotes.
#
#   bash docs/atlas/run.sh            # everything (about 20 minutes on 2 shared cores)
#   bash docs/atlas/run.sh conflict-zone-spread lab   # only the named parts
#   N=50 bash docs/atlas/run.sh       # fewer replicates per arm and cell (default 200)
#
# Each sweep writes its result set (sweep.csv, sweep.json and heatmap.svg or line.svg) into
# docs/atlas/<name>/ and its printed table into docs/atlas/<name>.txt. The sweep replaces its
# folder as a whole and refuses one that holds anything else, so nothing else goes in there.
# The lab experiments write their full result sets (with replay pages) into results/atlas/,
# which is not committed; their printed tables go to docs/atlas/lab-*.txt. Diagnostics
# (examples/arm_diagnostics.rs: decision lengths, trips, time in zones) go to
# docs/atlas/diagnostics/*.txt. Every run uses seed 1, the intended model unless the name
# says published, and the 29-minute cap of the presets. Nothing here is tuned: the grids are
# fixed in advance around the reference values.
set -euo pipefail

cd "$(dirname "$0")/../.."
cargo build --release -p cogsis-sim --bin cogsis-sim --example arm_diagnostics
BIN=target/release/cogsis-sim
DIAG=target/release/examples/arm_diagnostics
ATLAS=docs/atlas
RESULTS=results/atlas
N=${N:-200}
mkdir -p "$ATLAS/diagnostics" "$RESULTS"

# sweep NAME ARGS...: one sweep into docs/atlas/NAME/, its table into docs/atlas/NAME.txt.
sweep() {
    local name=$1
    shift
    echo "== sweep $name" >&2
    "$BIN" sweep "$@" -n "$N" -s 1 -o "$ATLAS/$name" | tee "$ATLAS/$name.txt"
}

# diag NAME PRESET [--set PATH=VALUE ...]: the per-arm diagnostics of one configuration.
diag() {
    local name=$1
    shift
    echo "== diagnostics $name" >&2
    "$DIAG" "$@" -n 100 | tee "$ATLAS/diagnostics/$name.txt"
}

run() {
    case $1 in
    # Zone size × lamp spread. Both zone thresholds of a setup move together (linked axes,
    # `+PATH`), keeping the presets' ratio: conflict charging 10..60 with heating 5..30
    # (reference 20 / 10); homeostasis warming 10..60 with charging 15..90 (reference
    # 20 / 30). Every lamp's spread moves together, 10..60 cm (reference 50; lab 16).
    # A zone of threshold θ reaches d = spread · √(2 ln(159.6 / θ)) from its lamp.
    conflict-zone-spread)
        sweep "$1" --setup conflict \
            --vary 'needs[1].zone_threshold=10:60:6' --vary '+needs[0].zone_threshold=5:30:6' \
            --vary 'lamps[0].spread=10:60:6'
        ;;
    homeostasis-zone-spread)
        sweep "$1" --setup homeostasis \
            --vary 'needs[0].zone_threshold=10:60:6' --vary '+needs[1].zone_threshold=15:90:6' \
            --vary 'lamps[0].spread=10:60:6' --vary '+lamps[1].spread=10:60:6'
        ;;
    # Urgency calibration (the CDM's mapping baseline) × the threshold arm's control
    # threshold, per need. Conflict heat: Excess, urgency max(T / b − 1, 0), b 15..65
    # (reference 45), heat threshold 15..40 (reference 25). Charge (both setups): Deficit,
    # max(b / (2C) − 1, 0), b 10..35 (reference 20), threshold 0.5..5.5 (reference 2.5).
    # Homeostasis warmth: Deficit, b 15..65 (reference 45; the published 15 gives the flock
    # no warmth urgency at all), threshold 10..35 (reference 20).
    conflict-heat-calibration)
        sweep "$1" --setup conflict \
            --vary 'needs[0].baseline=15:65:6' --vary 'needs[0].control_threshold=15:40:6'
        ;;
    # The heat calibration again in a hot arena: the conflict zone-spread grid's cell with
    # spread 60 and thresholds 10 / 5 (heating reaches 158 cm, most of the arena).
    conflict-heat-calibration-hot)
        sweep "$1" --setup conflict \
            --set 'lamps[0].spread=60' --set 'needs[0].zone_threshold=5' --set 'needs[1].zone_threshold=10' \
            --vary 'needs[0].baseline=15:65:6' --vary 'needs[0].control_threshold=15:40:6'
        ;;
    conflict-charge-calibration)
        sweep "$1" --setup conflict \
            --vary 'needs[1].baseline=10:35:6' --vary 'needs[1].control_threshold=0.5:5.5:6'
        ;;
    homeostasis-warmth-calibration)
        sweep "$1" --setup homeostasis \
            --vary 'needs[0].baseline=15:65:6' --vary 'needs[0].control_threshold=10:35:6'
        ;;
    homeostasis-charge-calibration)
        sweep "$1" --setup homeostasis \
            --vary 'needs[1].baseline=10:35:6' --vary 'needs[1].control_threshold=0.5:5.5:6'
        ;;
    # Dwell: how many ticks a robot stays put while a need is being met (reference 10), and
    # which arms dwell at all (reference both).
    conflict-dwell)
        sweep "$1" --setup conflict \
            --vary 'robot.dwell_ticks=0,5,10,20,40' --vary 'robot.dwell_arms=both,cdm,threshold,none'
        ;;
    homeostasis-dwell)
        sweep "$1" --setup homeostasis \
            --vary 'robot.dwell_ticks=0,5,10,20,40' --vary 'robot.dwell_arms=both,cdm,threshold,none'
        ;;
    # Decision speed: CDM steps per control tick 1, 2, 5, 10 at the reference 0.45 s tick
    # (timing.cdm_step moves with it, so the tick, the robot's speed and the sensor period
    # stay as they are and only the flock runs faster), × the robot's step per tick, cm.
    conflict-speed)
        sweep "$1" --setup conflict \
            --vary 'timing.cdm_steps_per_tick=1,2,5,10' --vary '+timing.cdm_step=0.45,0.225,0.09,0.045' \
            --vary 'robot.step=2.5,5,7.5,10'
        ;;
    homeostasis-speed)
        sweep "$1" --setup homeostasis \
            --vary 'timing.cdm_steps_per_tick=1,2,5,10' --vary '+timing.cdm_step=0.45,0.225,0.09,0.045' \
            --vary 'robot.step=2.5,5,7.5,10'
        ;;
    # The same calibration and dwell grids in the lab arenas (spot lamps, spread 16 cm),
    # where the reference-world grids above leave nearly every run at the cap.
    lab-conflict-charge-calibration)
        sweep "$1" --setup lab-conflict \
            --vary 'needs[1].baseline=10:35:6' --vary 'needs[1].control_threshold=0.5:5.5:6'
        ;;
    lab-homeostasis-warmth-calibration)
        sweep "$1" --setup lab \
            --vary 'needs[0].baseline=15:65:6' --vary 'needs[0].control_threshold=10:35:6'
        ;;
    lab-conflict-dwell)
        sweep "$1" --setup lab-conflict \
            --vary 'robot.dwell_ticks=0,5,10,20,40' --vary 'robot.dwell_arms=both,cdm,threshold,none'
        ;;
    lab-homeostasis-dwell)
        sweep "$1" --setup lab \
            --vary 'robot.dwell_ticks=0,5,10,20,40' --vary 'robot.dwell_arms=both,cdm,threshold,none'
        ;;
    # The wall rule: mirror reflection (reference) or turning to face directly away.
    conflict-walls)
        sweep "$1" --setup conflict --vary 'robot.wall_turn=reflect,face_away'
        ;;
    homeostasis-walls)
        sweep "$1" --setup homeostasis --vary 'robot.wall_turn=reflect,face_away'
        ;;
    # The published model: the sensing slip × the threshold arm's published behaviour
    # (conflict: never dwells, seek wins; homeostasis: dwells on a background CDM's
    # decisions) × the published dwell. Three fields: a table, no plot.
    published-conflict)
        sweep "$1" --setup conflict --model published \
            --vary 'published.sensing=quarter_offset,true_position' \
            --vary 'published.threshold_conflict=published,intended' \
            --vary 'published.dwell=published,intended'
        ;;
    published-homeostasis)
        sweep "$1" --setup homeostasis --model published \
            --vary 'published.sensing=quarter_offset,true_position' \
            --vary 'published.threshold_homeostasis=published,intended' \
            --vary 'published.dwell=published,intended'
        ;;
    # The lab presets (spot lamps, spread 16 cm), intended model, 200 per arm; their
    # traversal times (the calibration target: upper quartile ≤ 45 s).
    lab)
        "$BIN" preset lab --out "$RESULTS/lab.json"
        "$BIN" preset lab-conflict --out "$RESULTS/lab-conflict.json"
        "$BIN" experiment homeostasis --model intended -n 200 --config "$RESULTS/lab.json" \
            -o "$RESULTS/lab-homeostasis" | tee "$ATLAS/lab-homeostasis.txt"
        "$BIN" experiment conflict --model intended -n 200 --config "$RESULTS/lab-conflict.json" \
            -o "$RESULTS/lab-conflict" | tee "$ATLAS/lab-conflict.txt"
        "$BIN" experiment traversal -n 200 --config "$RESULTS/lab.json" \
            -o "$RESULTS/lab-traversal" | tee "$ATLAS/lab-traversal.txt"
        ;;
    # Per-arm diagnostics (100 replicates, seed 1) of the configurations the atlas explains.
    diagnostics)
        diag conflict conflict
        diag homeostasis homeostasis
        diag lab-homeostasis lab
        diag lab-conflict lab-conflict
        diag conflict-spread20 conflict --set 'lamps[0].spread=20'
        diag conflict-face-away conflict --set robot.wall_turn=face_away
        diag homeostasis-face-away homeostasis --set robot.wall_turn=face_away
        diag homeostasis-spread30 homeostasis --set 'lamps[0].spread=30' --set 'lamps[1].spread=30'
        diag conflict-fast-flock-slow-robot conflict --set timing.cdm_steps_per_tick=10 \
            --set timing.cdm_step=0.045 --set robot.step=2.5
        diag conflict-no-dwell conflict --set robot.dwell_arms=none
        diag conflict-hot conflict --set 'lamps[0].spread=60' --set 'needs[0].zone_threshold=5' \
            --set 'needs[1].zone_threshold=10'
        diag lab-conflict-dwell40 lab-conflict --set robot.dwell_ticks=40
        diag lab-conflict-charge-baseline35 lab-conflict --set 'needs[1].baseline=35'
        diag lab-homeostasis-warmth-threshold10 lab --set 'needs[0].control_threshold=10'
        diag lab-homeostasis-warmth-baseline15 lab --set 'needs[0].baseline=15'
        ;;
    *)
        echo "unknown part: $1" >&2
        exit 2
        ;;
    esac
}

ALL=(conflict-zone-spread homeostasis-zone-spread
    conflict-heat-calibration conflict-heat-calibration-hot conflict-charge-calibration
    homeostasis-warmth-calibration homeostasis-charge-calibration
    lab-conflict-charge-calibration lab-homeostasis-warmth-calibration
    conflict-dwell homeostasis-dwell lab-conflict-dwell lab-homeostasis-dwell
    conflict-speed homeostasis-speed
    conflict-walls homeostasis-walls published-conflict published-homeostasis
    lab diagnostics)
if [ $# -eq 0 ]; then
    set -- "${ALL[@]}"
fi
for part in "$@"; do
    run "$part"
done
