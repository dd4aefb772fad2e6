//! The controller end to end against test doubles (a 2×3 memory, a scripted decision maker,
//! a recording actuator) and scripted sensors. Needs in the paper order: 0 = temperature,
//! 1 = charge; colours r, g, b.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use core::time::Duration;

use cogsis_cdm::NeedSet;
use cogsis_control::{
    Behaviour, CogsisController, Command, ControlErrorKind, ControllerConfig, Goal, Motion,
    Obstacle, Phase, TickInput, paper,
};
use cogsis_sensors::{HomeostaticVariable, Zone, presets};
use common::{Lamp, Recording, Scripted, TinyMemory, homeostasis_tour, rows_of, set};

const T: usize = paper::TEMPERATURE;
const C: usize = paper::CHARGE;
const TICK: Duration = paper::TICK;

fn trained(rows: &[[bool; 3]; 2]) -> TinyMemory {
    let mut m = TinyMemory::default();
    paper::train(&mut m, rows).unwrap();
    m
}

/// Low charge → the threshold arm activates charge → the memory recalls blue → the robot
/// seeks blue and climbs to the blue lamp; there, charging, it dwells.
#[test]
fn low_charge_recalls_blue_and_seeks_blue() {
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
        trained(&paper::HOMEOSTASIS_ASSOCIATIONS),
        Recording::at(1.12, 0.54, 2.0),
        paper::homeostasis_threshold_config(),
    )
    .unwrap();
    let mut reached = None;
    for t in 0..400 {
        let a = ctl.actuator();
        let input = TickInput::new([22.0, 2.0], Lamp::light(&[blue, red], a.x, a.y), TICK);
        let rec = ctl.tick(&input).unwrap();
        assert_eq!(rec.urgencies, [22.0, 2.0], "identity mapping: raw values");
        assert_eq!(rec.active, set(&[C]));
        assert_eq!(rec.cue, [0, 1]);
        assert_eq!(rec.recalled, [0, 0, 1]);
        assert_eq!(rec.goal, Goal::Seek(2));
        assert_eq!(ctl.actuator().commands.last(), Some(&rec.command));
        let a = ctl.actuator();
        if reached.is_none() && blue.dist(a.x, a.y) < 0.2 {
            reached = Some(t);
        }
    }
    let t = reached.expect("never reached the blue lamp");
    assert!(t < 300, "took {t} ticks");
    assert!(blue.dist(ctl.actuator().x, ctl.actuator().y) < 0.3);
    assert!(
        Zone::HOMEOSTASIS_CHARGING
            .contains(&Lamp::light(&[blue], ctl.actuator().x, ctl.actuator().y))
            .unwrap()
    );

    // Charging (the environment says so): the robot stops for 10 ticks.
    let n = ctl.actuator().commands.len();
    let mut input = TickInput::new([22.0, 2.0], [0.0, 0.0, 100.0], TICK);
    input.met = Some(set(&[C]));
    for k in 0..10 {
        let rec = ctl.tick(&input).unwrap();
        assert_eq!(rec.behaviour, Behaviour::Dwelling { remaining: 9 - k });
        assert_eq!(rec.command, Command::Stop);
    }
    assert!(
        ctl.actuator().commands[n..]
            .iter()
            .all(|c| *c == Command::Stop)
    );
}

/// The conflict setup: charge (approach) and heat (avoid) both stored against red. Both
/// active: the cues cancel and the robot wanders; one active: seek or flee red.
#[test]
fn conflict_cue_cancels() {
    let mem = trained(&paper::CONFLICT_ASSOCIATIONS);
    let both = set(&[T, C]);
    let mut ctl = CogsisController::new(
        Scripted::always(both),
        mem.clone(),
        Recording::default(),
        paper::conflict_cdm_config(),
    )
    .unwrap();
    for _ in 0..5 {
        let rec = ctl
            .tick(&TickInput::new([50.0, 2.0], [30.0, 0.0, 0.0], TICK))
            .unwrap();
        assert_eq!(rec.cue, [-1, 1]);
        assert_eq!(rec.recalled, [0, 0, 0]);
        assert_eq!(rec.goal, Goal::Wander);
        assert_eq!(rec.command, Command::Move(Motion::forward(0.05)));
        assert_eq!(rec.behaviour, Behaviour::Moving(Phase::Wander));
    }
    // CDM mappings were applied: heat 50 -> 50/45 - 1, charge 2 -> 20/4 - 1.
    let u = &ctl.decision().last_urgencies;
    assert!((u[0] - (50.0 / 45.0 - 1.0)).abs() < 1e-6 && (u[1] - 4.0).abs() < 1e-6);

    for (active, want) in [(set(&[T]), Goal::Flee(0)), (set(&[C]), Goal::Seek(0))] {
        let mut ctl = CogsisController::new(
            Scripted::always(active),
            mem.clone(),
            Recording::default(),
            paper::conflict_cdm_config(),
        )
        .unwrap();
        let rec = ctl
            .tick(&TickInput::new([50.0, 2.0], [30.0, 0.0, 0.0], TICK))
            .unwrap();
        assert_eq!(rec.goal, want);
    }
    // The threshold arm in the same situation (T > 25 and C < 2.5): also cancels.
    let mut ctl = CogsisController::new(
        paper::conflict_threshold(),
        mem,
        Recording::default(),
        paper::conflict_threshold_config(),
    )
    .unwrap();
    let rec = ctl
        .tick(&TickInput::new([30.0, 2.0], [30.0, 0.0, 0.0], TICK))
        .unwrap();
    assert_eq!(
        (rec.active, rec.recalled, rec.goal),
        (set(&[T, C]), [0, 0, 0], Goal::Wander)
    );
}

#[test]
fn online_learning_learns_the_paper_matrix() {
    let (mem, learned) = homeostasis_tour(TinyMemory::default(), true);
    assert!(learned > 0);
    let rows = rows_of(&mem);
    // The paper prints rows (charge, temperature), columns (r, g, b).
    let paper_layout = [rows[C], rows[T]];
    let b = |v: [u8; 3]| v.map(|x| x == 1);
    assert_eq!(paper_layout, [b([0, 0, 1]), b([1, 0, 0])]);
    assert_eq!(rows, paper::HOMEOSTASIS_ASSOCIATIONS);

    let (mem, learned) = homeostasis_tour(TinyMemory::default(), false);
    assert_eq!(
        (learned, mem.rows),
        (0, [[false; 3]; 2]),
        "learning off: nothing stored"
    );
}

/// Only the blue charging lamp: the paper's first matrix `[[0,0,1],[0,0,0]]`. Conflict
/// setup: a red lamp that charges and heats stores both needs against red.
#[test]
fn online_learning_blue_only_and_conflict() {
    for (conflict, want) in [
        (false, paper::BLUE_ONLY_ASSOCIATIONS),
        (true, paper::CONFLICT_ASSOCIATIONS),
    ] {
        let mut config = if conflict {
            paper::conflict_cdm_config()
        } else {
            paper::homeostasis_cdm_config()
        };
        config.learning.enabled = true;
        let mut ctl = CogsisController::new(
            Scripted::always(NeedSet::EMPTY),
            TinyMemory::default(),
            Recording::default(),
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
        for t in 0..300usize {
            let bump = if (100..200).contains(&t) {
                150.0 * (core::f32::consts::PI * (t - 100) as f32 / 100.0).sin()
            } else {
                0.0
            };
            let rgb = if conflict {
                [bump, 0.0, 0.0]
            } else {
                [0.0, 0.0, bump]
            };
            if t % 5 == 0 {
                let (warm, chg) = if conflict {
                    (
                        Zone::CONFLICT_HEATING.contains(&rgb).unwrap(),
                        Zone::CONFLICT_CHARGING.contains(&rgb).unwrap(),
                    )
                } else {
                    (false, Zone::HOMEOSTASIS_CHARGING.contains(&rgb).unwrap())
                };
                temp.step(warm).unwrap();
                charge.step(chg).unwrap();
            }
            ctl.tick(&TickInput::new([temp.value(), charge.value()], rgb, TICK))
                .unwrap();
        }
        assert_eq!(rows_of(ctl.image()), want, "conflict = {conflict}");
    }
}

/// Two decision steps per tick, each with half the tick.
#[test]
fn decision_schedule() {
    let mut ctl = CogsisController::new(
        Scripted::always(NeedSet::EMPTY),
        TinyMemory::default(),
        Recording::default(),
        paper::homeostasis_cdm_config(),
    )
    .unwrap();
    for _ in 0..3 {
        ctl.tick(&TickInput::new([10.0, 5.0], [0.0; 3], TICK))
            .unwrap();
    }
    assert_eq!(ctl.decision().steps, 6);
    assert!(
        ctl.decision()
            .dts
            .iter()
            .all(|&d| d == paper::DECISION_STEP)
    );
    assert_eq!(ctl.ticks(), 3);

    let mut config = paper::homeostasis_cdm_config();
    config.decision_steps = 0;
    let err = CogsisController::new(
        Scripted::always(NeedSet::EMPTY),
        TinyMemory::default(),
        Recording::default(),
        config,
    );
    assert!(err.is_err());
}

/// Dwell inferred from the sensors: charge active and rising (charging) stops the robot for
/// 10 ticks, renewed while charging continues; when the charge falls again it moves.
#[test]
fn dwell_inferred_from_rising_charge() {
    let mut ctl = CogsisController::new(
        Scripted::always(set(&[C])),
        trained(&paper::HOMEOSTASIS_ASSOCIATIONS),
        Recording::default(),
        paper::homeostasis_cdm_config(),
    )
    .unwrap();
    let mut charge = 2.0f32;
    let mut stops = Vec::new();
    for t in 0..60 {
        if t % 5 == 0 && t > 0 {
            charge += if t <= 20 { 0.7 } else { -0.1 };
        }
        let rec = ctl
            .tick(&TickInput::new([22.0, charge], [0.0, 0.0, 50.0], TICK))
            .unwrap();
        stops.push(rec.command == Command::Stop);
        assert_eq!(rec.met.contains(C), (5..25).contains(&t), "tick {t}");
    }
    // Rising at ticks 5, 10, 15, 20: dwell from 5 through 24 (two 10-tick dwells); the fall
    // at 25 ends the trend, so the robot moves from 25 on.
    let want: Vec<bool> = (0..60).map(|t| (5..25).contains(&t)).collect();
    assert_eq!(stops, want);
    // An inactive need being met does not dwell.
    let mut ctl = CogsisController::new(
        Scripted::always(NeedSet::EMPTY),
        TinyMemory::default(),
        Recording::default(),
        paper::homeostasis_cdm_config(),
    )
    .unwrap();
    ctl.tick(&TickInput::new([22.0, 2.0], [0.0; 3], TICK))
        .unwrap();
    let rec = ctl
        .tick(&TickInput::new([22.0, 3.0], [0.0; 3], TICK))
        .unwrap();
    assert!(rec.met.contains(C));
    assert_eq!(rec.behaviour, Behaviour::Moving(Phase::Wander));
}

/// For an avoid need, being met is cooling.
#[test]
fn dwell_while_cooling_an_avoided_heat() {
    let mut ctl = CogsisController::new(
        Scripted::always(set(&[T])),
        trained(&paper::CONFLICT_ASSOCIATIONS),
        Recording::default(),
        paper::conflict_cdm_config(),
    )
    .unwrap();
    let r1 = ctl
        .tick(&TickInput::new([50.0, 5.0], [5.0, 0.0, 0.0], TICK))
        .unwrap();
    assert_eq!(
        (r1.goal, r1.command.motion().is_some()),
        (Goal::Flee(0), true)
    );
    let r2 = ctl
        .tick(&TickInput::new([49.2, 5.0], [4.0, 0.0, 0.0], TICK))
        .unwrap();
    assert!(r2.met.contains(T));
    assert_eq!(r2.command, Command::Stop);
}

/// Bad input is a typed error and changes nothing; bad shapes are configuration errors.
#[test]
fn bad_input_is_an_error_and_changes_nothing() {
    let mut ctl = CogsisController::new(
        Scripted::always(set(&[C])),
        trained(&paper::HOMEOSTASIS_ASSOCIATIONS),
        Recording::default(),
        paper::homeostasis_cdm_config(),
    )
    .unwrap();
    let bad_inputs = [
        TickInput::new([f32::NAN, 2.0], [0.0; 3], TICK),
        TickInput::new([10.0, f32::INFINITY], [0.0; 3], TICK),
        TickInput::new([10.0, 2.0], [0.0, f32::NAN, 0.0], TICK),
        TickInput {
            obstacle: Some(Obstacle::new(-0.1, 0.0)),
            ..TickInput::new([10.0, 2.0], [0.0; 3], TICK)
        },
    ];
    for input in &bad_inputs {
        let err = ctl.tick(input).unwrap_err();
        assert_eq!(err.kind(), ControlErrorKind::Input, "{err}");
    }
    assert_eq!(
        (
            ctl.ticks(),
            ctl.decision().steps,
            ctl.actuator().commands.len()
        ),
        (0, 0, 0)
    );

    // The threshold arm rejects a negative raw value (identity mapping) the same way.
    let mut th = CogsisController::new(
        paper::homeostasis_threshold(),
        TinyMemory::default(),
        Recording::default(),
        paper::homeostasis_threshold_config(),
    )
    .unwrap();
    assert_eq!(
        th.tick(&TickInput::new([-5.0, 2.0], [0.0; 3], TICK))
            .unwrap_err()
            .kind(),
        ControlErrorKind::Input
    );

    // Shapes: a 3-need config for a 2-need memory / decision maker.
    let cfg3: ControllerConfig<3, 3> =
        ControllerConfig::new([paper::homeostasis_cdm_needs()[0]; 3]);
    assert!(
        CogsisController::new(
            cogsis_control::ThresholdControl::new([cogsis_control::Rule::Never; 3]).unwrap(),
            TinyMemory::default(),
            Recording::default(),
            cfg3
        )
        .is_err()
    );
    let cfg24: ControllerConfig<2, 4> = ControllerConfig::new(paper::homeostasis_cdm_needs());
    assert!(
        CogsisController::new(
            Scripted::always(NeedSet::EMPTY),
            TinyMemory::default(),
            Recording::default(),
            cfg24
        )
        .is_err()
    );
}

/// Recall priority: seek before flee, lower channel first; and wall avoidance overrides.
#[test]
fn priority_and_walls() {
    // Charge -> green and blue, heat -> red: seek green (first channel sought) even though
    // red is fled.
    let rows = [[true, false, false], [false, true, true]];
    let mut ctl = CogsisController::new(
        Scripted::always(set(&[T, C])),
        trained(&rows),
        Recording::default(),
        paper::conflict_cdm_config(),
    )
    .unwrap();
    let rec = ctl
        .tick(&TickInput::new([50.0, 2.0], [0.0; 3], TICK))
        .unwrap();
    assert_eq!(rec.recalled, [-1, 1, 1]);
    assert_eq!(rec.goal, Goal::Seek(1));
    // Only heat: flee red.
    let rows = [[false, true, true], [false, false, false]];
    let mut ctl = CogsisController::new(
        Scripted::always(set(&[T])),
        trained(&rows),
        Recording::default(),
        paper::conflict_cdm_config(),
    )
    .unwrap();
    let rec = ctl
        .tick(&TickInput::new([50.0, 2.0], [0.0; 3], TICK))
        .unwrap();
    assert_eq!((rec.recalled, rec.goal), ([0, -1, -1], Goal::Flee(1)));
    let mut input = TickInput::new([50.0, 2.0], [0.0; 3], TICK);
    input.obstacle = Some(Obstacle::new(0.05, 0.2));
    let rec = ctl.tick(&input).unwrap();
    assert_eq!(rec.behaviour, Behaviour::Moving(Phase::AvoidWall));
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn any_f32() -> impl Strategy<Value = f32> {
        prop_oneof![
            8 => -5.0f32..60.0,
            1 => any::<u32>().prop_map(f32::from_bits),
        ]
    }

    fn input() -> impl Strategy<Value = (TickInput<2, 3>, bool)> {
        (
            [any_f32(), any_f32()],
            [any_f32(), any_f32(), any_f32()],
            prop::option::of((0.0f32..0.5, -4.0f32..4.0)),
            prop::option::of(0u32..4),
            1u64..2000,
        )
            .prop_map(|(internal, colour, obstacle, met, ms)| {
                let input = TickInput {
                    internal,
                    colour,
                    obstacle: obstacle.map(|(d, b)| Obstacle::new(d, b)),
                    met: met.map(NeedSet::from_bits),
                    dt: Duration::from_millis(ms),
                };
                let finite = internal.iter().chain(&colour).all(|v| v.is_finite());
                (input, finite)
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]

        /// Whatever the input, a tick never panics; it fails exactly on non-finite values
        /// (or a value the mapping rejects), changing nothing; and every record is
        /// consistent: cue from active needs and polarities, goal from the recall by
        /// priority, a dwell sends a stop, the actuator got the record's command.
        #[test]
        fn ticks_are_total_and_consistent(
            script in prop::collection::vec(0u32..4, 1..8),
            inputs in prop::collection::vec(input(), 1..40),
            conflict in any::<bool>(),
            learning in any::<bool>(),
        ) {
            let mut config = if conflict { paper::conflict_cdm_config() } else { paper::homeostasis_cdm_config() };
            config.learning.enabled = learning;
            let rows = if conflict { paper::CONFLICT_ASSOCIATIONS } else { paper::HOMEOSTASIS_ASSOCIATIONS };
            let mut ctl = CogsisController::new(
                Scripted::new(script.into_iter().map(NeedSet::from_bits).collect()),
                trained(&rows),
                Recording::default(),
                config,
            )
            .unwrap();
            let polarity = config.needs.map(|n| n.polarity.sign());
            for (input, finite) in inputs {
                let (ticks, cmds) = (ctl.ticks(), ctl.actuator().commands.len());
                match ctl.tick(&input) {
                    Err(e) => {
                        prop_assert!(!finite, "finite input rejected: {e}");
                        prop_assert_eq!(e.kind(), ControlErrorKind::Input);
                        prop_assert_eq!((ctl.ticks(), ctl.actuator().commands.len()), (ticks, cmds));
                    }
                    Ok(rec) => {
                        prop_assert!(finite);
                        for (i, &sign) in polarity.iter().enumerate() {
                            let want = if rec.active.contains(i) { sign } else { 0 };
                            prop_assert_eq!(rec.cue[i], want);
                            prop_assert!(rec.urgencies[i].is_finite() && rec.urgencies[i] >= 0.0);
                        }
                        let want = match (rec.recalled.iter().position(|&r| r > 0), rec.recalled.iter().position(|&r| r < 0)) {
                            (Some(c), _) => Goal::Seek(c),
                            (None, Some(c)) => Goal::Flee(c),
                            (None, None) => Goal::Wander,
                        };
                        prop_assert_eq!(rec.goal, want);
                        if let Behaviour::Dwelling { .. } = rec.behaviour {
                            prop_assert_eq!(rec.command, Command::Stop);
                        } else {
                            let m = rec.command.motion().unwrap();
                            prop_assert!(m.turn.is_finite() && m.turn.abs() <= core::f32::consts::PI + 1e-5);
                            prop_assert!(m.forward.abs() == 0.05);
                        }
                        prop_assert_eq!(ctl.actuator().commands.last(), Some(&rec.command));
                        if !learning {
                            prop_assert!(rec.learned_needs.is_empty());
                        }
                    }
                }
            }
        }
    }
}
