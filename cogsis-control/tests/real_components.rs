//! The controller with the real components: the 15-agent flock of `cogsis-cdm` and the fixed
//! 2 × 3 CMM of `cogsis-cmm`. Needs in the paper order (0 = temperature, 1 = charge).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use core::mem::size_of;

use cogsis_cmm::InternalImage;
use cogsis_control::{Behaviour, CogsisController, Goal, LastCommand, Obstacle, TickInput, paper};
use cogsis_sensors::{HomeostaticVariable, Status, Zone, presets};
use common::{Lamp, Recording, homeostasis_tour, rows_of, set};
use rand_core::SeedableRng;

const T: usize = paper::TEMPERATURE;
const C: usize = paper::CHARGE;

/// The controller's own state, besides its three components, stays small.
#[test]
fn controller_overhead_is_small() {
    let total = size_of::<paper::CdmController<LastCommand>>();
    let parts =
        size_of::<paper::CdmFlock>() + size_of::<paper::Memory>() + size_of::<LastCommand>();
    println!(
        "CDM arm: controller {total} B = flock {} B + memory {} B + actuator {} B + own state {} B",
        size_of::<paper::CdmFlock>(),
        size_of::<paper::Memory>(),
        size_of::<LastCommand>(),
        total - parts
    );
    assert!(total - parts <= 256, "own state {} B", total - parts);
    let threshold = size_of::<paper::ThresholdController<LastCommand>>();
    println!("threshold arm: controller {threshold} B");
    assert!(threshold <= 512);
}

/// The project's size target: a controller with a 15-agent fixed-capacity flock, 2 needs and 3 colours in
/// at most 2 KiB. Measured: 1,744 B = flock 1,472 B + CMM 40 B + `LastCommand` 24 B + the
/// controller's own state 208 B.
#[test]
fn size_of_the_paper_controller_is_at_most_2_kib() {
    let total = size_of::<paper::CdmController<LastCommand>>();
    assert!(
        total <= 2048,
        "{total} B (flock alone {} B)",
        size_of::<paper::CdmFlock>()
    );
}

/// Low charge → the threshold arm activates charge → the CMM recalls blue → the robot climbs
/// to the blue lamp.
#[test]
fn threshold_arm_with_the_cmm_seeks_blue() {
    let blue = Lamp {
        x: 2.24,
        y: 0.58,
        channel: 2,
    };
    let red = Lamp {
        x: 0.0,
        y: 0.98,
        channel: 0,
    };
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap(),
        Recording::at(1.12, 0.54, -2.0),
        paper::homeostasis_threshold_config(),
    )
    .unwrap();
    let mut closest = f32::MAX;
    for _ in 0..300 {
        let a = ctl.actuator();
        let rec = ctl
            .tick(&TickInput::new(
                [22.0, 2.0],
                Lamp::light(&[blue, red], a.x, a.y),
                paper::TICK,
            ))
            .unwrap();
        assert_eq!(
            (rec.cue, rec.recalled, rec.goal),
            ([0, 1], [0, 0, 1], Goal::Seek(2))
        );
        closest = closest.min(blue.dist(ctl.actuator().x, ctl.actuator().y));
    }
    assert!(closest < 0.2, "closest {closest}");
}

/// The conflict memory with both needs active cancels; one need seeks or flees red.
#[test]
fn conflict_cue_cancels_with_the_cmm() {
    let mut ctl = CogsisController::new(
        paper::conflict_threshold(),
        paper::memory(Some(&paper::CONFLICT_ASSOCIATIONS)).unwrap(),
        LastCommand::default(),
        paper::conflict_threshold_config(),
    )
    .unwrap();
    for (temp, charge, active, recalled, goal) in [
        (30.0, 2.0, set(&[T, C]), [0, 0, 0], Goal::Wander),
        (30.0, 9.0, set(&[T]), [-1, 0, 0], Goal::Flee(0)),
        (20.0, 2.0, set(&[C]), [1, 0, 0], Goal::Seek(0)),
        (20.0, 9.0, set(&[]), [0, 0, 0], Goal::Wander),
    ] {
        let rec = ctl
            .tick(&TickInput::new(
                [temp, charge],
                [5.0, 0.0, 0.0],
                paper::TICK,
            ))
            .unwrap();
        assert_eq!(
            (rec.active, rec.recalled, rec.goal),
            (active, recalled, goal),
            "T {temp} C {charge}"
        );
    }
}

/// Online learning into the real CMM reproduces the paper's trained matrix.
#[test]
fn online_learning_into_the_cmm() {
    let (cmm, learned) = homeostasis_tour(paper::memory(None).unwrap(), true);
    assert!(learned > 0);
    // Our rows are (temperature, charge); the paper prints (charge, temperature).
    assert_eq!(cmm.to_string(), "1 0 0\n0 0 1");
    let rows = rows_of(&cmm);
    assert_eq!(
        [rows[C], rows[T]],
        [[false, false, true], [true, false, false]]
    );
    let (cmm, _) = homeostasis_tour(paper::memory(None).unwrap(), false);
    assert_eq!(cmm.to_string(), "0 0 0\n0 0 0");
    assert_eq!((cmm.motive_len(), cmm.context_len()), (2, 3));
}

/// Runs a seeded controller in the paper's arena (2.24 × 1.08 m, walls, lamps in metres) for
/// the 29-minute cap or until a sensor fails; logs every tick's record with the sensor values.
fn arena_run<D: cogsis_cdm::DecisionMaker>(
    decision: D,
    conflict: bool,
    config: cogsis_control::ControllerConfig<2, 3>,
) -> Vec<(cogsis_control::TickRecord<2, 3>, f32, f32)>
where
    D::Error: core::fmt::Debug,
{
    let (lamps, rows): (Vec<Lamp>, _) = if conflict {
        (
            vec![Lamp {
                x: 0.0,
                y: 0.98,
                channel: 0,
            }],
            paper::CONFLICT_ASSOCIATIONS,
        )
    } else {
        (
            vec![
                Lamp {
                    x: 2.24,
                    y: 0.58,
                    channel: 2,
                },
                Lamp {
                    x: 0.0,
                    y: 0.98,
                    channel: 0,
                },
            ],
            paper::HOMEOSTASIS_ASSOCIATIONS,
        )
    };
    let mut ctl = CogsisController::new(
        decision,
        paper::memory(Some(&rows)).unwrap(),
        Recording::at(1.12, 0.54, 0.5),
        config,
    )
    .unwrap();
    let (tp, cp) = if conflict {
        (presets::CONFLICT_TEMPERATURE, presets::CONFLICT_CHARGE)
    } else {
        (
            presets::HOMEOSTASIS_TEMPERATURE,
            presets::HOMEOSTASIS_CHARGE,
        )
    };
    let mut temp = HomeostaticVariable::new(tp).unwrap();
    let mut charge = HomeostaticVariable::new(cp).unwrap();
    let mut log = Vec::new();
    for t in 0..3866u32 {
        let (x, y, h) = (ctl.actuator().x, ctl.actuator().y, ctl.actuator().heading);
        let rgb = Lamp::light(&lamps, x, y);
        if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
            let (warm, charging) = if conflict {
                (Zone::CONFLICT_HEATING, Zone::CONFLICT_CHARGING)
            } else {
                (Zone::HOMEOSTASIS_WARMING, Zone::HOMEOSTASIS_CHARGING)
            };
            let a = temp.step(warm.contains(&rgb).unwrap()).unwrap();
            let b = charge.step(charging.contains(&rgb).unwrap()).unwrap();
            if a == Status::Failed || b == Status::Failed {
                break;
            }
        }
        use core::f32::consts::{FRAC_PI_2, PI};
        let walls = [
            (x, PI),
            (2.24 - x, 0.0),
            (y, -FRAC_PI_2),
            (1.08 - y, FRAC_PI_2),
        ];
        let (d, dir) = walls
            .into_iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        let mut input = TickInput::new([temp.value(), charge.value()], rgb, paper::TICK);
        input.obstacle = Some(Obstacle::new(d.max(0.0), dir - h));
        let rec = ctl.tick(&input).unwrap();
        let a = ctl.actuator_mut();
        a.x = a.x.clamp(0.0, 2.24);
        a.y = a.y.clamp(0.0, 1.08);
        log.push((rec, temp.value(), charge.value()));
    }
    log
}

/// The CDM arm in the homeostasis arena for the 29-minute cap (seeded): the flock's
/// decisions drive the robot to both lamps, it dwells under them, every tick's goal follows
/// from the decision by the priority rule, and the run is reproducible bit for bit.
#[test]
fn cdm_arm_in_the_homeostasis_arena() {
    let run = |seed: u64| {
        let mut rng = rand_pcg::Pcg32::seed_from_u64(seed);
        arena_run(
            paper::flock(&mut rng).unwrap(),
            false,
            paper::homeostasis_cdm_config(),
        )
    };
    let log = run(11);
    assert_eq!(log, run(11), "same seed, same run");
    let seek = |g: Goal| log.iter().filter(|(r, ..)| r.goal == g).count();
    let dwell = log
        .iter()
        .filter(|(r, ..)| matches!(r.behaviour, Behaviour::Dwelling { .. }))
        .count();
    println!(
        "homeostasis, CDM arm: {} ticks; seek red {} / blue {} ticks, dwell {dwell}",
        log.len(),
        seek(Goal::Seek(0)),
        seek(Goal::Seek(2)),
    );
    assert!(seek(Goal::Seek(0)) > 0, "never sought red (warmth)");
    assert!(seek(Goal::Seek(2)) > 0, "never sought blue (charge)");
    assert!(dwell > 0, "never dwelt");
    for (r, ..) in &log {
        let want = match (r.active.contains(T), r.active.contains(C)) {
            (true, _) => Goal::Seek(0), // seek red comes first by priority
            (false, true) => Goal::Seek(2),
            (false, false) => Goal::Wander,
        };
        assert_eq!(r.goal, want);
    }
}

/// Both arms in the conflict arena: the goal always follows from the decision (flee red for
/// heat alone, seek red for charge alone, wander when both cancel or neither is active), the
/// threshold arm acts exactly on its thresholds, and the runs are reproducible.
#[test]
fn both_arms_in_the_conflict_arena() {
    let mut rng = rand_pcg::Pcg32::seed_from_u64(5);
    let cdm = arena_run(
        paper::flock(&mut rng).unwrap(),
        true,
        paper::conflict_cdm_config(),
    );
    let threshold = arena_run(
        paper::conflict_threshold(),
        true,
        paper::conflict_threshold_config(),
    );
    assert_eq!(
        threshold,
        arena_run(
            paper::conflict_threshold(),
            true,
            paper::conflict_threshold_config()
        )
    );
    for (name, log) in [("CDM", &cdm), ("threshold", &threshold)] {
        let count = |f: &dyn Fn(&cogsis_control::TickRecord<2, 3>) -> bool| {
            log.iter().filter(|(r, ..)| f(r)).count()
        };
        println!(
            "conflict, {name} arm: {} ticks; flee red {}, seek red {}, cancelled {}, dwell {}",
            log.len(),
            count(&|r| r.goal == Goal::Flee(0)),
            count(&|r| r.goal == Goal::Seek(0)),
            count(&|r| r.active.len() == 2),
            count(&|r| matches!(r.behaviour, Behaviour::Dwelling { .. })),
        );
        for (r, ..) in log.iter() {
            let want = match (r.active.contains(T), r.active.contains(C)) {
                (true, false) => Goal::Flee(0),
                (false, true) => Goal::Seek(0),
                _ => Goal::Wander,
            };
            assert_eq!(r.goal, want, "{name}");
        }
    }
    for (r, temp, charge) in &threshold {
        assert_eq!(r.active.contains(T), *temp > 25.0);
        assert_eq!(r.active.contains(C), *charge < 2.5);
    }
    assert!(
        cdm.iter().any(|(r, ..)| r.goal == Goal::Flee(0)),
        "CDM arm never fled heat"
    );
    assert!(
        cdm.iter().any(|(r, ..)| r.goal == Goal::Seek(0)),
        "CDM arm never sought charge"
    );
}
