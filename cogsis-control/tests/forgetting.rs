//! Forgetting a stale association (`LearningConfig::forget_after`): the counter's rules tick
//! by tick, the default that changes nothing, relearning after forgetting, a charger that
//! stopped charging in the paper's arena, and the configurations refused; then the same for
//! `ForgetRule::Sought` (forget the colour being sought) against the default
//! `ForgetRule::AllRecalled`. Needs in the paper order (0 = temperature, 1 = charge), colours
//! `[r, g, b]`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::cell::Cell;

use cogsis_cdm::NeedSet;
use cogsis_cmm::InternalImage;
use cogsis_cmm::image::ErrorType;
use cogsis_control::{
    Behaviour, CogsisController, ControllerConfig, ForgetRule, Goal, LearningConfig, Obstacle,
    TickInput, TickRecord, paper,
};
use cogsis_sensors::{HomeostaticVariable, Status, Zone, presets};
use common::{Lamp, Recording, Scripted, TinyMemory, rows_of, set};

const T: usize = paper::TEMPERATURE;
const C: usize = paper::CHARGE;
const TICK: core::time::Duration = paper::TICK;

/// The homeostasis threshold arm's configuration (warmth while `T < 20`, charge while
/// `C < 2.5`), learning on, forgetting after `forget_after`.
fn config(forget_after: Option<u32>) -> ControllerConfig<2, 3> {
    let mut config = paper::homeostasis_threshold_config();
    config.learning.enabled = true;
    config.learning.forget_after = forget_after;
    config
}

/// The threshold arm with the memory trained as after meeting both lamps
/// (warmth → red, charge → blue).
fn threshold_arm(forget_after: Option<u32>) -> paper::ThresholdController<Recording> {
    trained_threshold_arm(config(forget_after))
}

/// The homeostasis threshold arm with the trained memory and the configuration `config`.
fn trained_threshold_arm(config: ControllerConfig<2, 3>) -> paper::ThresholdController<Recording> {
    CogsisController::new(
        paper::homeostasis_threshold(),
        paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap(),
        Recording::default(),
        config,
    )
    .unwrap()
}

/// The conflict setup's threshold arm with the paper's conflict associations and `config`.
fn trained_conflict_arm(config: ControllerConfig<2, 3>) -> paper::ThresholdController<Recording> {
    CogsisController::new(
        paper::conflict_threshold(),
        paper::memory(Some(&paper::CONFLICT_ASSOCIATIONS)).unwrap(),
        Recording::default(),
        config,
    )
    .unwrap()
}

/// Warm enough (warmth inactive), charge `charge` (active below 2.5), in blue light `blue`.
fn at_blue(charge: f32, blue: f32) -> TickInput<2, 3> {
    TickInput::new([22.0, charge], [0.0, 0.0, blue], TICK)
}

/// The stale case: the robot sits in the blue light, needing charge, and the charge does not
/// rise. The association goes on exactly the `n`-th tick, and only the charge row goes.
#[test]
fn a_stale_association_is_forgotten_after_exactly_n_ticks() {
    for n in [1u32, 2, 7, 25] {
        let mut ctl = threshold_arm(Some(n));
        assert_eq!(ctl.forget_after(), Some(n));
        for k in 1..n {
            let rec = ctl.tick(&at_blue(2.0, 50.0)).unwrap();
            assert_eq!(rec.goal, Goal::Seek(2), "n {n}, tick {k}");
            assert!(rec.forgot.is_empty(), "n {n}: forgot early, at tick {k}");
            assert_eq!(ctl.stale_ticks(), &[0, k], "n {n}");
        }
        let rec = ctl.tick(&at_blue(2.0, 50.0)).unwrap();
        assert_eq!(rec.forgot, set(&[C]), "n {n}");
        assert_eq!(
            rec.goal,
            Goal::Seek(2),
            "this tick still acted on the old association"
        );
        assert_eq!(ctl.stale_ticks(), &[0, 0]);
        assert_eq!(
            ctl.image().to_string(),
            "1 0 0\n0 0 0",
            "warmth -> red kept"
        );
        // Nothing is recalled for charge any more: the robot wanders, and the counter rests.
        for _ in 0..3 * n {
            let rec = ctl.tick(&at_blue(2.0, 50.0)).unwrap();
            assert_eq!((rec.recalled, rec.goal), ([0, 0, 0], Goal::Wander));
            assert!(rec.forgot.is_empty());
            assert_eq!(ctl.stale_ticks(), &[0, 0]);
        }
    }
}

/// An internal event of the need (its value rose by `internal_rise`) restarts the count: the
/// place works after all.
#[test]
fn a_rise_resets_the_counter() {
    let mut ctl = threshold_arm(Some(5));
    for k in 1..=4 {
        ctl.tick(&at_blue(1.0, 50.0)).unwrap();
        assert_eq!(ctl.stale_ticks()[C], k);
    }
    // Charge up by 0.8 (still below 2.5, so still active): an event, learned, count to 0.
    let rec = ctl.tick(&at_blue(1.8, 50.0)).unwrap();
    assert_eq!((rec.learned_needs, rec.forgot), (set(&[C]), set(&[])));
    assert_eq!(ctl.stale_ticks()[C], 0);
    // A rise below `internal_rise` (0.15) is no event: it counts.
    for k in 1..=4 {
        let rec = ctl.tick(&at_blue(1.8 + 0.01 * k as f32, 50.0)).unwrap();
        assert!(rec.forgot.is_empty(), "tick {k} after the rise");
        assert_eq!(ctl.stale_ticks()[C], k);
    }
    let rec = ctl.tick(&at_blue(1.85, 50.0)).unwrap();
    assert_eq!(
        rec.forgot,
        set(&[C]),
        "five ticks without an event after the rise"
    );
}

/// Leaving the colour (its cue detector falls back below `cue_level − cue_hysteresis`, 8)
/// restarts the count; a dip that stays above it does not.
#[test]
fn leaving_the_colour_resets_the_counter() {
    let mut ctl = threshold_arm(Some(5));
    for k in 1..=3 {
        ctl.tick(&at_blue(2.0, 50.0)).unwrap();
        assert_eq!(ctl.stale_ticks()[C], k);
    }
    ctl.tick(&at_blue(2.0, 9.0)).unwrap(); // below the level 10, within the hysteresis
    assert_eq!(ctl.stale_ticks()[C], 4, "still at blue");
    let rec = ctl.tick(&at_blue(2.0, 5.0)).unwrap(); // left the light
    assert_eq!((ctl.stale_ticks()[C], rec.forgot), (0, set(&[])));
    ctl.tick(&at_blue(2.0, 9.0)).unwrap(); // not yet back: 9 does not re-cross the level 10
    assert_eq!(ctl.stale_ticks()[C], 0);
    for k in 1..=4 {
        let rec = ctl.tick(&at_blue(2.0, 50.0)).unwrap();
        assert!(rec.forgot.is_empty());
        assert_eq!(ctl.stale_ticks()[C], k);
    }
    assert_eq!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot, set(&[C]));
}

/// A need that stops being active restarts its count; the robot must be at *every* colour
/// recalled for the need.
#[test]
fn an_inactive_need_or_a_missing_colour_resets_the_counter() {
    // Scripted decisions (two decision steps per tick): charge active for 3 ticks, inactive
    // for 1, then active.
    let mut script = Vec::new();
    for active in [true, true, true, false, true, true, true, true] {
        let s = if active { set(&[C]) } else { set(&[]) };
        script.extend([s, s]);
    }
    let mut ctl = CogsisController::new(
        Scripted::new(script),
        paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap(),
        Recording::default(),
        config(Some(4)),
    )
    .unwrap();
    let counts: Vec<u32> = (0..8)
        .map(|_| {
            ctl.tick(&at_blue(2.0, 50.0)).unwrap();
            ctl.stale_ticks()[C]
        })
        .collect();
    assert_eq!(
        counts,
        [1, 2, 3, 0, 1, 2, 3, 0],
        "forgotten at the 4th active tick"
    );
    assert_eq!(rows_of(ctl.image())[C], [false; 3]);

    // Charge stored against red and blue: at blue alone the robot is not at its colours.
    let mut ctl = threshold_arm(Some(2));
    ctl.image_mut()
        .learn(&[false, true], &[true, false, false])
        .unwrap();
    for _ in 0..5 {
        ctl.tick(&at_blue(2.0, 50.0)).unwrap();
        assert_eq!(ctl.stale_ticks()[C], 0);
    }
    let both = TickInput::new([22.0, 2.0], [50.0, 0.0, 50.0], TICK);
    assert!(ctl.tick(&both).unwrap().forgot.is_empty());
    assert_eq!(ctl.tick(&both).unwrap().forgot, set(&[C]));
    assert_eq!(
        rows_of(ctl.image())[C],
        [false; 3],
        "both colours forgotten"
    );
}

/// Each need has its own counter; both can go in the same tick.
#[test]
fn needs_are_forgotten_independently() {
    let mut ctl = threshold_arm(Some(3));
    // Cold (warmth active) and flat, in red and blue light, neither rising.
    let both = TickInput::new([15.0, 2.0], [50.0, 0.0, 50.0], TICK);
    ctl.tick(&both).unwrap();
    ctl.tick(&both).unwrap();
    assert_eq!(ctl.stale_ticks(), &[2, 2]);
    assert_eq!(ctl.tick(&both).unwrap().forgot, set(&[T, C]));
    assert_eq!(ctl.image().to_string(), "0 0 0\n0 0 0");

    // Warmth rising under red keeps red; charge flat under blue loses blue.
    let mut ctl = threshold_arm(Some(3));
    let mut temp = 10.0;
    let mut forgot = Vec::new();
    for _ in 0..3 {
        temp += 1.3;
        let rec = ctl
            .tick(&TickInput::new([temp, 2.0], [50.0, 0.0, 50.0], TICK))
            .unwrap();
        forgot.push(rec.forgot);
    }
    assert_eq!(forgot, [set(&[]), set(&[]), set(&[C])]);
    assert_eq!(
        ctl.stale_ticks(),
        &[0, 0],
        "warmth's rises reset its counter"
    );
    let rows = rows_of(ctl.image());
    // (Each rise of warmth was learned against both colours on: red and blue.)
    assert_eq!((rows[T][0], rows[C]), (true, [false; 3]));
}

/// Dwelling does not stop the counter: stopped at a stale charger is exactly the failure.
#[test]
fn the_counter_runs_while_dwelling() {
    let mut ctl = threshold_arm(Some(4));
    let mut input = at_blue(2.0, 50.0);
    input.met = Some(set(&[C])); // the environment says "in the charging light"
    for k in 1..=3 {
        let rec = ctl.tick(&input).unwrap();
        assert!(matches!(rec.behaviour, Behaviour::Dwelling { .. }));
        assert_eq!(ctl.stale_ticks()[C], k);
    }
    let rec = ctl.tick(&input).unwrap();
    assert!(matches!(rec.behaviour, Behaviour::Dwelling { .. }));
    assert_eq!(rec.forgot, set(&[C]));
}

/// The charger was recoloured from blue to green: blue is forgotten, then the first charge
/// under green is learned, and the image recalls green for charge.
#[test]
fn after_forgetting_the_new_colour_is_learned() {
    let mut ctl = threshold_arm(Some(10));
    let mut charge = HomeostaticVariable::new(presets::HOMEOSTASIS_CHARGE).unwrap();
    for _ in 0..25 {
        charge.step(false).unwrap(); // 5.0 -> 2.5: the threshold arm now wants charge
    }
    let mut run = |ctl: &mut paper::ThresholdController<Recording>,
                   rgb: [f32; 3],
                   charging: bool,
                   ticks: u32| {
        let mut log: Vec<TickRecord<2, 3>> = Vec::new();
        for t in 0..ticks {
            if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
                charge.step(charging).unwrap();
            }
            log.push(
                ctl.tick(&TickInput::new([22.0, charge.value()], rgb, TICK))
                    .unwrap(),
            );
        }
        log
    };
    // Blue light that no longer charges: the charge falls, blue is forgotten on tick 10.
    let log = run(&mut ctl, [0.0, 0.0, 80.0], false, 12);
    let forgot: Vec<u64> = log
        .iter()
        .filter(|r| !r.forgot.is_empty())
        .map(|r| r.tick)
        .collect();
    assert_eq!(forgot, [9]);
    assert_eq!(rows_of(ctl.image())[C], [false; 3]);
    assert_eq!(log.last().unwrap().goal, Goal::Wander);
    // Green light that charges: the first rise is learned against green, and kept.
    let log = run(&mut ctl, [0.0, 80.0, 0.0], true, 30);
    let first = log.iter().find(|r| !r.learned_needs.is_empty()).unwrap();
    assert_eq!(
        (first.learned_needs, first.learned_colours),
        (set(&[C]), [false, true, false])
    );
    assert!(
        log.iter().all(|r| r.forgot.is_empty()),
        "a working charger is kept"
    );
    assert_eq!(rows_of(ctl.image())[C], [false, true, false]);
    assert_eq!(ctl.image().to_string(), "1 0 0\n0 1 0");
    // Away from the lamp and flat again, the robot now seeks green.
    let rec = ctl
        .tick(&TickInput::new([22.0, 2.0], [0.0; 3], TICK))
        .unwrap();
    assert_eq!(rec.goal, Goal::Seek(1));
}

/// With learning off there is no forgetting: the counters stay at 0 until learning is
/// switched on, and restart when it is switched off again.
#[test]
fn learning_off_never_forgets() {
    let mut config = config(Some(3));
    config.learning.enabled = false;
    let mut ctl = trained_threshold_arm(config);
    for _ in 0..10 {
        assert!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot.is_empty());
        assert_eq!(ctl.stale_ticks(), &[0, 0]);
    }
    ctl.set_learning(true);
    ctl.tick(&at_blue(2.0, 50.0)).unwrap();
    ctl.tick(&at_blue(2.0, 50.0)).unwrap();
    assert_eq!(ctl.stale_ticks(), &[0, 2]);
    ctl.set_learning(false);
    ctl.tick(&at_blue(2.0, 50.0)).unwrap();
    assert_eq!(ctl.stale_ticks(), &[0, 0]);
    ctl.set_learning(true);
    for _ in 0..2 {
        assert!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot.is_empty());
    }
    assert_eq!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot, set(&[C]));
    // `reset` clears the counters with the rest of the controller's history.
    let mut ctl = threshold_arm(Some(3));
    ctl.tick(&at_blue(2.0, 50.0)).unwrap();
    ctl.reset();
    assert_eq!(ctl.stale_ticks(), &[0, 0]);
}

/// The conflict setup's avoided need uses the same rule: heat stored against red, the robot
/// hot in red light whose temperature does not rise, forgets heat -> red (red no longer
/// heats). Charge -> red is kept.
#[test]
fn an_avoided_need_forgets_a_colour_that_no_longer_raises_it() {
    let mut config = paper::conflict_threshold_config();
    config.learning.enabled = true;
    config.learning.forget_after = Some(3);
    let mut ctl = trained_conflict_arm(config);
    let hot_in_red = TickInput::new([30.0, 9.0], [50.0, 0.0, 0.0], TICK);
    assert_eq!(ctl.tick(&hot_in_red).unwrap().goal, Goal::Flee(0));
    ctl.tick(&hot_in_red).unwrap();
    assert_eq!(ctl.tick(&hot_in_red).unwrap().forgot, set(&[T]));
    assert_eq!(ctl.image().to_string(), "0 0 0\n1 0 0");
}

/// An image that counts the calls it gets, forwarding them to the paper's CMM.
#[derive(Debug)]
struct Counting {
    inner: paper::Memory,
    learn: Cell<u32>,
    recall: Cell<u32>,
    recall_signed: Cell<u32>,
    forget: Cell<u32>,
}

impl ErrorType for Counting {
    type Error = cogsis_cmm::CmmError;
}

impl InternalImage for Counting {
    fn motive_len(&self) -> usize {
        self.inner.motive_len()
    }
    fn context_len(&self) -> usize {
        self.inner.context_len()
    }
    fn learn(&mut self, m: &[bool], c: &[bool]) -> Result<(), Self::Error> {
        self.learn.set(self.learn.get() + 1);
        self.inner.learn(m, c)
    }
    fn recall(&self, m: &[bool], c: &mut [bool]) -> Result<(), Self::Error> {
        self.recall.set(self.recall.get() + 1);
        self.inner.recall(m, c)
    }
    fn recall_signed(&self, m: &[i8], c: &mut [i8]) -> Result<(), Self::Error> {
        self.recall_signed.set(self.recall_signed.get() + 1);
        self.inner.recall_signed(m, c)
    }
    fn forget(&mut self, m: &[bool], c: &[bool]) -> Result<(), Self::Error> {
        self.forget.set(self.forget.get() + 1);
        self.inner.forget(m, c)
    }
    fn can_forget(&self) -> bool {
        self.inner.can_forget()
    }
}

/// The paper's homeostasis arena (2.24 × 1.08 m, lamps in metres) with the charger's light
/// `charger` at the blue lamp's place; `charges` says whether it still charges. The
/// threshold arm, learning on, starts from the trained memory (warmth → red, charge → blue).
/// Runs to the 29-minute cap or a failure; returns every record, the sensors, and the image.
fn arena<I: InternalImage + core::fmt::Debug>(
    image: I,
    config: ControllerConfig<2, 3>,
    charges: bool,
    start: (f32, f32, f32),
) -> (
    Vec<(TickRecord<2, 3>, f32, f32)>,
    I,
    Vec<cogsis_control::Command>,
)
where
    I::Error: core::fmt::Debug,
{
    let lamps = [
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
    ];
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        image,
        Recording::at(start.0, start.1, start.2),
        config,
    )
    .unwrap();
    let mut temp = HomeostaticVariable::new(presets::HOMEOSTASIS_TEMPERATURE).unwrap();
    let mut charge = HomeostaticVariable::new(presets::HOMEOSTASIS_CHARGE).unwrap();
    let mut log = Vec::new();
    for t in 0..3866u32 {
        let (x, y, h) = (ctl.actuator().x, ctl.actuator().y, ctl.actuator().heading);
        let rgb = Lamp::light(&lamps, x, y);
        if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
            let warm = Zone::HOMEOSTASIS_WARMING.contains(&rgb).unwrap();
            let charging = charges && Zone::HOMEOSTASIS_CHARGING.contains(&rgb).unwrap();
            let a = temp.step(warm).unwrap();
            let b = charge.step(charging).unwrap();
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
        let mut input = TickInput::new([temp.value(), charge.value()], rgb, TICK);
        input.obstacle = Some(Obstacle::new(d.max(0.0), dir - h));
        let rec = ctl.tick(&input).unwrap();
        let a = ctl.actuator_mut();
        a.x = a.x.clamp(0.0, 2.24);
        a.y = a.y.clamp(0.0, 1.08);
        log.push((rec, temp.value(), charge.value()));
    }
    let (_, image, actuator) = ctl.into_parts();
    (log, image, actuator.commands)
}

fn counting() -> Counting {
    Counting {
        inner: paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap(),
        learn: Cell::new(0),
        recall: Cell::new(0),
        recall_signed: Cell::new(0),
        forget: Cell::new(0),
    }
}

/// `forget_after: None` (the default) changes nothing: the image gets exactly the calls it
/// got before the option existed (one signed recall a tick, a learn per learning tick, no
/// unsigned recall, no forget), no record reports forgetting, and the counters stay at 0.
/// A forgetting delay longer than the run (`Some(u32::MAX)`) gives the same records,
/// commands and memory: the counters observe, they do not steer. With learning off,
/// `Some(n)` is inert as well.
#[test]
fn forget_after_none_changes_nothing() {
    let start = (1.12, 0.54, 0.5);
    assert_eq!(LearningConfig::<2, 3>::DEFAULT.forget_after, None);
    assert_eq!(LearningConfig::<2, 3>::default(), LearningConfig::DEFAULT);
    assert_eq!(
        paper::homeostasis_threshold_config().learning.forget_after,
        None
    );
    let (log, image, commands) = arena(counting(), config(None), false, start);
    assert!(log.len() > 100);
    assert!(log.iter().all(|(r, ..)| r.forgot.is_empty()));
    let learned = log
        .iter()
        .filter(|(r, ..)| !r.learned_needs.is_empty())
        .count();
    assert_eq!(
        (
            image.recall_signed.get() as usize,
            image.learn.get() as usize,
            image.recall.get(),
            image.forget.get()
        ),
        (log.len(), learned, 0, 0)
    );
    let (never, never_image, never_commands) =
        arena(counting(), config(Some(u32::MAX)), false, start);
    assert_eq!(never, log);
    assert_eq!(never_commands, commands);
    assert_eq!(never_image.inner, image.inner);
    assert!(never_image.recall.get() > 0, "the counter did run");
    assert_eq!(never_image.forget.get(), 0);

    let mut off = config(Some(5));
    off.learning.enabled = false;
    let mut off_none = config(None);
    off_none.learning.enabled = false;
    let (a, a_image, _) = arena(counting(), off, false, start);
    let (b, ..) = arena(counting(), off_none, false, start);
    assert_eq!(a, b);
    assert_eq!((a_image.recall.get(), a_image.forget.get()), (0, 0));
}

/// Start poses for the arena runs (x, y in metres, heading in radians).
const STARTS: [(f32, f32, f32); 5] = [
    (1.12, 0.54, 0.5),
    (0.8, 0.3, 2.0),
    (1.5, 0.7, -1.0),
    (0.3, 0.2, 1.0),
    (2.0, 1.0, 3.0),
];

/// Working lamps are kept: with both lamps working, a forgetting delay of 20 or 40 ticks
/// forgets nothing in 29 minutes from any of five starts, and every record is the one of the
/// run without forgetting. (10 ticks is too short: from the third start the robot forgets
/// warmth -> red at tick 28, in the light between the cue level and the warming zone, and
/// relearns it later; see the module docs on choosing `forget_after`.)
#[test]
fn working_lamps_are_kept_in_the_arena() {
    for start in STARTS {
        let (keep, keep_image, _) = arena(counting(), config(None), true, start);
        assert_eq!(keep.len(), 3866, "{start:?}: survives the 29 minutes");
        for n in [20, 40] {
            let (log, image, _) = arena(counting(), config(Some(n)), true, start);
            assert!(log == keep, "forget_after {n}, start {start:?}");
            assert_eq!((image.inner, image.forget.get()), (keep_image.inner, 0));
        }
    }
    let (log, image, _) = arena(counting(), config(Some(10)), true, STARTS[2]);
    let first = log.iter().find(|(r, ..)| !r.forgot.is_empty()).unwrap();
    assert_eq!((first.0.tick, first.0.forgot), (28, set(&[T])));
    assert_eq!(image.inner.to_string(), "1 0 0\n0 0 1", "relearned");
}

/// The moved charger, end to end: the blue lamp no longer charges. Without forgetting the
/// robot keeps returning to blue and never forgets it; with forgetting it drops charge -> blue
/// while it sits at the dead lamp, keeps warmth -> red, and stops seeking blue. (With no
/// charger left the battery fails at tick 245 either way.)
#[test]
fn a_dead_charger_in_the_arena_is_forgotten() {
    for start in STARTS {
        dead_charger(start);
    }
}

fn dead_charger(start: (f32, f32, f32)) {
    let (keep, keep_image, _) = arena(counting(), config(None), false, start);
    let (forget, forget_image, _) = arena(counting(), config(Some(40)), false, start);
    let seek_blue = |log: &[(TickRecord<2, 3>, f32, f32)]| {
        log.iter().filter(|(r, ..)| r.goal == Goal::Seek(2)).count()
    };
    let forgot: Vec<&TickRecord<2, 3>> = forget
        .iter()
        .map(|(r, ..)| r)
        .filter(|r| !r.forgot.is_empty())
        .collect();
    println!(
        "dead charger from {start:?}: without forgetting {} ticks, seek blue {}; with \
         forget_after 40: {} ticks, seek blue {}, forgot at ticks {:?}",
        keep.len(),
        seek_blue(&keep),
        forget.len(),
        seek_blue(&forget),
        forgot.iter().map(|r| r.tick).collect::<Vec<_>>(),
    );
    assert_eq!(
        rows_of(&keep_image.inner)[C],
        [false, false, true],
        "never forgets"
    );
    assert_eq!(forgot.len(), 1, "forgotten once");
    assert_eq!(forgot[0].forgot, set(&[C]));
    let at = forgot[0].tick as usize;
    // The 40 ticks before: charge active, in blue light, no charging.
    for (r, _, charge) in &forget[at + 1 - 40..=at] {
        assert!(r.active.contains(C) && *charge < 2.5);
        assert_eq!(r.recalled[2], 1);
    }
    assert_eq!(rows_of(&forget_image.inner)[C], [false; 3]);
    assert_eq!(rows_of(&forget_image.inner)[T], [true, false, false]);
    assert!(
        forget[at + 1..]
            .iter()
            .all(|(r, ..)| r.goal != Goal::Seek(2))
    );
    assert!(seek_blue(&forget) <= seek_blue(&keep));
    assert_eq!(forget_image.forget.get(), 1);
}

/// Bad configurations are refused with a typed error.
#[test]
fn bad_configurations_are_refused() {
    let err = CogsisController::new(
        paper::homeostasis_threshold(),
        paper::memory(None).unwrap(),
        Recording::default(),
        config(Some(0)),
    )
    .unwrap_err();
    assert_eq!((err.expected(), err.given()), (Some(1), Some(0)));
    assert_eq!(
        err.to_string(),
        "invalid configuration: forget_after must be at least 1 tick (None never forgets): \
         expected 1, given 0"
    );
    // An image whose `forget` is the trait's do-nothing default cannot be asked to forget.
    let err = CogsisController::new(
        paper::homeostasis_threshold(),
        TinyMemory::default(),
        Recording::default(),
        config(Some(10)),
    )
    .unwrap_err();
    assert_eq!(
        err.what(),
        "forget_after needs an internal image that can forget (InternalImage::can_forget)"
    );
    // Without forgetting, such an image is fine, as before.
    assert!(
        CogsisController::new(
            paper::homeostasis_threshold(),
            TinyMemory::default(),
            Recording::default(),
            config(None),
        )
        .is_ok()
    );
    // Through `&mut` the real memory still forgets.
    let mut memory = paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap();
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        &mut memory,
        Recording::default(),
        config(Some(1)),
    )
    .unwrap();
    assert_eq!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot, set(&[C]));
    drop(ctl);
    assert_eq!(memory.to_string(), "1 0 0\n0 0 0");
}

// ---------------------------------------------------------------------------------------
// `ForgetRule::Sought`: forget the colour the controller is steering by for the need.
// ---------------------------------------------------------------------------------------

/// [`config`] with the forgetting rule `rule`.
fn config_rule(forget_after: Option<u32>, rule: ForgetRule) -> ControllerConfig<2, 3> {
    let mut config = config(forget_after);
    config.learning.forget_rule = rule;
    config
}

/// The threshold arm (homeostasis), the trained memory (warmth → red, charge → blue), the
/// rule `rule`.
fn threshold_arm_rule(
    forget_after: u32,
    rule: ForgetRule,
) -> paper::ThresholdController<Recording> {
    trained_threshold_arm(config_rule(Some(forget_after), rule))
}

/// Warm enough, charge `charge`, in green light `green` and blue light `blue`.
fn at_green_blue(charge: f32, green: f32, blue: f32) -> TickInput<2, 3> {
    TickInput::new([22.0, charge], [0.0, green, blue], TICK)
}

/// The relocation case: charge is stored against green (the old charger, first in channel
/// order) and blue (the new one). The robot seeks green and stands in its light, blue dark,
/// the charge flat. `AllRecalled` never counts (the robot is not at blue); `Sought` counts at
/// green, forgets charge → green alone on the `n`-th tick, and the next tick seeks blue. At
/// the blue charger the charge rises and blue is kept.
#[test]
fn sought_forgets_the_stale_first_colour_where_all_recalled_never_fires() {
    let n = 12;
    for rule in [ForgetRule::AllRecalled, ForgetRule::Sought] {
        let mut ctl = threshold_arm_rule(n, rule);
        assert_eq!(ctl.forget_rule(), rule);
        ctl.image_mut()
            .learn(&[false, true], &[false, true, false])
            .unwrap();
        assert_eq!(rows_of(ctl.image())[C], [false, true, true]);
        let stale = at_green_blue(2.0, 50.0, 0.0);
        let mut forgot_at = None;
        for t in 0..5 * n {
            let rec = ctl.tick(&stale).unwrap();
            if !rec.forgot.is_empty() {
                assert_eq!((rec.forgot, rec.goal), (set(&[C]), Goal::Seek(1)));
                forgot_at = Some(t);
                break;
            }
            assert_eq!(rec.goal, Goal::Seek(1));
            let expected = if rule == ForgetRule::Sought { t + 1 } else { 0 };
            assert_eq!(ctl.stale_ticks()[C], expected, "{rule:?}, tick {t}");
        }
        match rule {
            ForgetRule::AllRecalled => {
                assert_eq!(forgot_at, None, "never at every recalled colour");
                assert_eq!(rows_of(ctl.image())[C], [false, true, true]);
            }
            ForgetRule::Sought => {
                assert_eq!(forgot_at, Some(n - 1), "the n-th tick in a row");
                assert_eq!(
                    rows_of(ctl.image()),
                    [[true, false, false], [false, false, true]],
                    "only charge -> green goes; charge -> blue and warmth -> red stay"
                );
                assert_eq!(ctl.stale_ticks(), &[0, 0]);
                // Still at green: green is no longer recalled, the robot now seeks blue.
                let rec = ctl.tick(&stale).unwrap();
                assert_eq!((rec.recalled, rec.goal), ([0, 0, 1], Goal::Seek(2)));
                assert_eq!(ctl.stale_ticks()[C], 0, "not at blue");
                // At the working blue charger: the charge rises every sensor period.
                let mut charge = 1.0;
                for t in 0..100u32 {
                    if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
                        charge += 0.2;
                        if charge > 2.4 {
                            charge = 1.0; // stay active: fall back below the threshold
                        }
                    }
                    let rec = ctl.tick(&at_green_blue(charge, 0.0, 80.0)).unwrap();
                    assert!(rec.forgot.is_empty(), "tick {t}: a working charger is kept");
                    assert!(ctl.stale_ticks()[C] < n);
                }
                assert_eq!(rows_of(ctl.image())[C], [false, false, true]);
            }
        }
    }
}

/// A working association that rises is never forgotten: at a charger that charges (a rise
/// of 0.2 every sensor period, 5 ticks), `forget_after` 12 never fires under `Sought`, and
/// the counter never passes 9 (the charge falls back to 0.5 after 2.3, and rises again a
/// sensor period later: two periods without a rise).
#[test]
fn sought_keeps_a_rising_association() {
    let mut ctl = threshold_arm_rule(12, ForgetRule::Sought);
    let mut charge = 0.5f32;
    let mut most = 0;
    for t in 0..400u32 {
        if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
            charge += 0.2;
            if charge > 2.4 {
                charge = 0.5;
            }
        }
        let rec = ctl.tick(&at_blue(charge, 80.0)).unwrap();
        assert_eq!(rec.goal, Goal::Seek(2));
        assert!(rec.forgot.is_empty(), "tick {t}");
        most = most.max(ctl.stale_ticks()[C]);
    }
    assert_eq!(most, 2 * paper::TICKS_PER_SENSOR_PERIOD - 1);
    assert_eq!(ctl.image().to_string(), "1 0 0\n0 0 1");
}

/// With one colour recalled per need, and the goal that colour whenever the robot is at it,
/// `Sought` is `AllRecalled`: the same records, counters and memory tick by tick through a
/// script of stale ticks, a rise, leaving the light, the other need, dwelling, forgetting,
/// learning a new colour and forgetting it again.
#[test]
fn sought_with_one_recalled_colour_is_all_recalled() {
    let mut script: Vec<TickInput<2, 3>> = Vec::new();
    // Warm (warmth inactive), charge active, in the blue light.
    script.extend([at_blue(2.0, 50.0); 3]);
    script.push(at_blue(2.2, 50.0)); // a rise: learned under blue, the count restarts
    script.extend([at_blue(2.2, 50.0); 2]);
    script.extend([at_blue(2.2, 5.0); 2]); // left the light
    script.push(at_blue(2.2, 50.0));
    // The environment says "charging" (dwelling), the value flat: forgotten while dwelling.
    let mut dwell = at_blue(2.2, 50.0);
    dwell.met = Some(set(&[C]));
    script.extend([dwell; 4]);
    script.extend([at_blue(2.2, 50.0); 3]); // nothing recalled for charge
    // Cold, in the red light: warmth counts under red and is forgotten.
    script.extend([TickInput::new([15.0, 2.2], [50.0, 0.0, 0.0], TICK); 5]);
    // A charger under green: the charge rises once (learned), then stays flat.
    script.push(TickInput::new([15.0, 1.0], [0.0, 60.0, 0.0], TICK));
    script.push(TickInput::new([15.0, 1.2], [0.0, 60.0, 0.0], TICK));
    script.extend([TickInput::new([15.0, 1.2], [0.0, 60.0, 0.0], TICK); 5]);
    let run = |rule: ForgetRule| {
        let mut ctl = threshold_arm_rule(4, rule);
        let log: Vec<(TickRecord<2, 3>, [u32; 2])> = script
            .iter()
            .map(|input| (ctl.tick(input).unwrap(), *ctl.stale_ticks()))
            .collect();
        (
            log,
            ctl.image().to_string(),
            ctl.actuator().commands.clone(),
        )
    };
    let all = run(ForgetRule::AllRecalled);
    let sought = run(ForgetRule::Sought);
    let forgot: Vec<(u64, NeedSet)> = all
        .0
        .iter()
        .filter(|(r, _)| !r.forgot.is_empty())
        .map(|(r, _)| (r.tick, r.forgot))
        .collect();
    assert_eq!(
        forgot,
        [(11, set(&[C])), (19, set(&[T])), (26, set(&[C]))],
        "charge -> blue while dwelling, warmth -> red, charge -> green"
    );
    assert!(matches!(all.0[11].0.behaviour, Behaviour::Dwelling { .. }));
    assert_eq!(all.0[22].0.learned_needs, set(&[C]));
    assert_eq!(all.1, "0 0 0\n0 0 0");
    assert_eq!(sought, all);
}

/// The goal belongs to another need: cold and flat, in red and blue light, the robot seeks
/// red for warmth (red is first). `AllRecalled` counts charge at blue all the same and
/// forgets it; under `Sought` charge has no sought colour and its counter rests, while
/// warmth, whose colour is the goal, counts and is forgotten.
#[test]
fn sought_counts_only_the_colour_the_robot_steers_by() {
    let both = TickInput::new([15.0, 2.0], [50.0, 0.0, 50.0], TICK);
    let mut all = threshold_arm_rule(3, ForgetRule::AllRecalled);
    let mut sought = threshold_arm_rule(3, ForgetRule::Sought);
    for k in 1..=2 {
        assert_eq!(all.tick(&both).unwrap().goal, Goal::Seek(0));
        assert_eq!(sought.tick(&both).unwrap().goal, Goal::Seek(0));
        assert_eq!(all.stale_ticks(), &[k, k]);
        assert_eq!(sought.stale_ticks(), &[k, 0]);
    }
    assert_eq!(all.tick(&both).unwrap().forgot, set(&[T, C]));
    assert_eq!(sought.tick(&both).unwrap().forgot, set(&[T]));
    assert_eq!(sought.image().to_string(), "0 0 0\n0 0 1");
    // Warmth gone, the goal is blue for charge: now charge counts, from 1.
    let rec = sought.tick(&both).unwrap();
    assert_eq!((rec.goal, *sought.stale_ticks()), (Goal::Seek(2), [0, 1]));
}

/// A change of the colour sought starts a new run. Conflict setup (heat avoided, charge
/// approached), decisions scripted; charge stored against green and blue, heat against
/// green. Charge alone seeks green; with heat active too, green cancels (+1 − 1) and charge
/// seeks blue. The robot stands in green and blue light, nothing rising.
#[test]
fn a_new_sought_colour_restarts_the_count() {
    let c = set(&[C]);
    let both = set(&[T, C]);
    let mut script = Vec::new();
    for s in [c, c, c, both, c, c, c, c] {
        script.extend([s, s]);
    }
    let mut config = paper::conflict_threshold_config();
    config.learning.enabled = true;
    config.learning.forget_after = Some(4);
    config.learning.forget_rule = ForgetRule::Sought;
    let mut memory = paper::memory(None).unwrap();
    memory.learn(&[false, true], &[false, true, true]).unwrap();
    memory.learn(&[true, false], &[false, true, false]).unwrap();
    let mut ctl =
        CogsisController::new(Scripted::new(script), memory, Recording::default(), config).unwrap();
    let input = TickInput::new([30.0, 9.0], [0.0, 50.0, 50.0], TICK);
    let mut seen = Vec::new();
    for _ in 0..8 {
        let rec = ctl.tick(&input).unwrap();
        seen.push((rec.goal, ctl.stale_ticks()[C], rec.forgot));
    }
    let none = set(&[]);
    assert_eq!(
        seen,
        [
            (Goal::Seek(1), 1, none),
            (Goal::Seek(1), 2, none),
            (Goal::Seek(1), 3, none),
            (Goal::Seek(2), 1, none), // blue, a new run
            (Goal::Seek(1), 1, none), // green again, a new run
            (Goal::Seek(1), 2, none),
            (Goal::Seek(1), 3, none),
            (Goal::Seek(1), 0, c), // the 4th tick at green in a row
        ]
    );
    assert_eq!(ctl.stale_ticks()[T], 0, "heat never had a sought colour");
    assert_eq!(
        rows_of(ctl.image()),
        [[false, true, false], [false, false, true]]
    );
}

/// The avoided need under `Sought`: hot in red light that no longer heats, the robot flees
/// red (heat's colour, `Goal::Flee`), and forgets heat -> red alone; charge -> red is kept.
#[test]
fn sought_forgets_the_colour_an_avoided_need_flees() {
    let mut config = paper::conflict_threshold_config();
    config.learning.enabled = true;
    config.learning.forget_after = Some(3);
    config.learning.forget_rule = ForgetRule::Sought;
    let mut ctl = trained_conflict_arm(config);
    let hot_in_red = TickInput::new([30.0, 9.0], [50.0, 0.0, 0.0], TICK);
    assert_eq!(ctl.tick(&hot_in_red).unwrap().goal, Goal::Flee(0));
    assert_eq!(ctl.stale_ticks(), &[1, 0]);
    ctl.tick(&hot_in_red).unwrap();
    assert_eq!(ctl.tick(&hot_in_red).unwrap().forgot, set(&[T]));
    assert_eq!(ctl.image().to_string(), "0 0 0\n1 0 0");
}

/// With learning off `Sought` forgets nothing either: no counting, no recall, no forget,
/// and the same records as without forgetting; switched on, it counts.
#[test]
fn sought_with_learning_off_forgets_nothing() {
    let start = STARTS[0];
    let mut off = config_rule(Some(5), ForgetRule::Sought);
    off.learning.enabled = false;
    let mut off_none = config(None);
    off_none.learning.enabled = false;
    let (a, a_image, _) = arena(counting(), off, false, start);
    let (b, ..) = arena(counting(), off_none, false, start);
    assert_eq!(a, b);
    assert!(a.iter().all(|(r, ..)| r.forgot.is_empty()));
    assert_eq!((a_image.recall.get(), a_image.forget.get()), (0, 0));

    let mut config = config_rule(Some(3), ForgetRule::Sought);
    config.learning.enabled = false;
    let mut ctl = trained_threshold_arm(config);
    for _ in 0..10 {
        assert!(ctl.tick(&at_blue(2.0, 50.0)).unwrap().forgot.is_empty());
        assert_eq!(ctl.stale_ticks(), &[0, 0]);
    }
    assert_eq!(ctl.image().to_string(), "1 0 0\n0 0 1");
    ctl.set_learning(true);
    ctl.tick(&at_blue(2.0, 50.0)).unwrap();
    assert_eq!(ctl.stale_ticks(), &[0, 1]);
}

/// In the paper's arena `Sought` keeps both working lamps like `AllRecalled` (delays 20 and
/// 40, five starts: every record is the one without forgetting). At a dead charger it
/// forgets charge -> blue at most once, while seeking blue, on the same tick as
/// `AllRecalled` from four starts. From the fourth it never does: the robot seeks blue for
/// 30 ticks (156–185), then the cold makes red the goal again (red comes first) while it is
/// still in the blue light; `AllRecalled` goes on counting there and forgets at tick 215,
/// heading for red.
#[test]
fn sought_in_the_arena() {
    let forgot_at = |log: &[(TickRecord<2, 3>, f32, f32)]| -> Vec<(u64, NeedSet, Goal)> {
        log.iter()
            .map(|(r, ..)| r)
            .filter(|r| !r.forgot.is_empty())
            .map(|r| (r.tick, r.forgot, r.goal))
            .collect()
    };
    let mut seen = Vec::new();
    for start in STARTS {
        let (keep, keep_image, _) = arena(counting(), config(None), true, start);
        for n in [20, 40] {
            let (log, image, _) = arena(
                counting(),
                config_rule(Some(n), ForgetRule::Sought),
                true,
                start,
            );
            assert!(log == keep, "forget_after {n}, start {start:?}");
            assert_eq!((image.inner, image.forget.get()), (keep_image.inner, 0));
        }
        let (dead, dead_image, _) = arena(
            counting(),
            config_rule(Some(40), ForgetRule::Sought),
            false,
            start,
        );
        let (all, ..) = arena(counting(), config(Some(40)), false, start);
        let sought = forgot_at(&dead);
        for &(_, needs, goal) in &sought {
            assert_eq!((needs, goal), (set(&[C]), Goal::Seek(2)));
        }
        if !sought.is_empty() {
            assert_eq!(
                rows_of(&dead_image.inner),
                [[true, false, false], [false; 3]]
            );
        }
        seen.push((sought, forgot_at(&all)));
    }
    let at_164 = vec![(164, set(&[C]), Goal::Seek(2))];
    for (i, (sought, all)) in seen.iter().enumerate() {
        if i == 3 {
            assert_eq!(
                (sought.len(), all.clone()),
                (0, vec![(215, set(&[C]), Goal::Seek(0))])
            );
        } else {
            assert_eq!((sought, all), (&at_164, &at_164), "start {i}");
        }
    }
}

/// `Sought` without a forgetting delay has nothing to run: refused with a typed error. The
/// default rule without a delay is the default configuration.
#[test]
fn sought_without_forget_after_is_refused() {
    assert_eq!(
        LearningConfig::<2, 3>::DEFAULT.forget_rule,
        ForgetRule::AllRecalled
    );
    assert_eq!(ForgetRule::default(), ForgetRule::AllRecalled);
    let err = CogsisController::new(
        paper::homeostasis_threshold(),
        paper::memory(None).unwrap(),
        Recording::default(),
        config_rule(None, ForgetRule::Sought),
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid configuration: forget_rule Sought needs forget_after Some(n) (without it \
         nothing is forgotten)"
    );
    // The other refusals hold under `Sought` as well.
    let err = CogsisController::new(
        paper::homeostasis_threshold(),
        TinyMemory::default(),
        Recording::default(),
        config_rule(Some(10), ForgetRule::Sought),
    )
    .unwrap_err();
    assert_eq!(
        err.what(),
        "forget_after needs an internal image that can forget (InternalImage::can_forget)"
    );
    assert!(
        CogsisController::new(
            paper::homeostasis_threshold(),
            paper::memory(None).unwrap(),
            Recording::default(),
            config_rule(Some(0), ForgetRule::Sought),
        )
        .is_err()
    );
}
