//! What a controller is built from: its needs, the learning parameters and the schedule.

use cogsis_sensors::UrgencyMapping;

#[cfg(doc)]
use super::{CogsisController, TickRecord};
use crate::chromotaxis::ChromotaxisConfig;

/// Whether an active need makes the robot approach or avoid its associated cue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Polarity {
    /// Restore a deficit: seek the cue (cue sign `+1`): charge, warmth.
    Approach,
    /// Avoid an excess: flee the cue (cue sign `−1`): heat in the conflict setup.
    Avoid,
}

impl Polarity {
    /// The cue sign of an active need: `+1` or `−1`.
    pub const fn sign(self) -> i8 {
        match self {
            Polarity::Approach => 1,
            Polarity::Avoid => -1,
        }
    }
}

/// One need as the controller sees it.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NeedConfig {
    /// From the need's raw sensor value to its urgency.
    pub mapping: UrgencyMapping,
    /// Approach or avoid the associated cue.
    pub polarity: Polarity,
}

impl NeedConfig {
    /// A need from its mapping and polarity.
    pub const fn new(mapping: UrgencyMapping, polarity: Polarity) -> Self {
        NeedConfig { mapping, polarity }
    }
}

/// Online learning parameters (see the [module docs](super#learning)). With the `serde`
/// feature it is (de)serializable for `NEEDS, COLOURS ≤ 32` (serde's array limit).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct LearningConfig<const NEEDS: usize, const COLOURS: usize> {
    /// Learning on or off (off in the paper's experiments).
    pub enabled: bool,
    /// Per need: the rise of its raw value (`> 0`) that counts as an internal event.
    pub internal_rise: [f32; NEEDS],
    /// Per colour: the level the channel must exceed to count as an external event.
    pub cue_level: [f32; COLOURS],
    /// Per colour: how far (`≥ 0`) below its level the channel must fall to re-arm.
    pub cue_hysteresis: [f32; COLOURS],
    /// Forget a stale association after this many consecutive ticks (`≥ 1`) at the need's
    /// recalled colours without an internal event; `None` (the default) never forgets. Runs
    /// only while learning is on. See the [module docs](super#forgetting).
    #[cfg_attr(feature = "serde", serde(default))]
    pub forget_after: Option<u32>,
    /// Which colours the stale-association counter watches and forgets:
    /// [`ForgetRule::AllRecalled`] (the default) or [`ForgetRule::Sought`]. Used only with
    /// `forget_after: Some(_)`; a rule other than the default without it is refused by
    /// [`CogsisController::new`]. See the [module docs](super#forgetting).
    #[cfg_attr(feature = "serde", serde(default))]
    pub forget_rule: ForgetRule,
}

/// Which association of a need the stale-association counter watches, and what it forgets
/// ([`LearningConfig::forget_rule`]; see the [module docs](super#forgetting)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ForgetRule {
    /// Count while the robot is at *every* colour the image recalls for the need; forget
    /// them all. The default, and the only rule before [`ForgetRule::Sought`] existed.
    #[default]
    AllRecalled,
    /// Count while the robot is at the colour the controller is steering by for the need
    /// (the tick's [`goal`](TickRecord::goal), when the image recalls that colour for the
    /// need and the goal's direction is the need's polarity); forget that one colour, and
    /// keep the need's other colours.
    Sought,
}

impl<const NEEDS: usize, const COLOURS: usize> LearningConfig<NEEDS, COLOURS> {
    /// Learning off, with the defaults: internal rise 0.15 (below the smallest net rise of
    /// the paper's variables under their lamps, 0.2 for conflict charge, and above float
    /// noise), cue level 10 with hysteresis 2 (the lowest zone threshold of the published
    /// simulation, red > 10 for heating, in its light units), never forgetting
    /// (`forget_after: None`, `forget_rule: AllRecalled`).
    pub const DEFAULT: Self = LearningConfig {
        enabled: false,
        internal_rise: [0.15; NEEDS],
        cue_level: [10.0; COLOURS],
        cue_hysteresis: [2.0; COLOURS],
        forget_after: None,
        forget_rule: ForgetRule::AllRecalled,
    };
}

impl<const NEEDS: usize, const COLOURS: usize> Default for LearningConfig<NEEDS, COLOURS> {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Everything a [`CogsisController`] is built from, besides its three components.
/// (De)serializable with the `serde` feature for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[NeedConfig; NEEDS]: serde::Serialize, [f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[NeedConfig; NEEDS]: serde::Deserialize<'de>, [f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct ControllerConfig<const NEEDS: usize, const COLOURS: usize> {
    /// One entry per need, in the decision maker's need order.
    pub needs: [NeedConfig; NEEDS],
    /// Decision steps per control tick (`1 ≤ decision_steps ≤` [`MAX_DECISION_STEPS`]); the
    /// published simulation: 2.
    pub decision_steps: u32,
    /// Ticks to stop for while a need is being met; the published simulation: 10.
    pub dwell_ticks: u32,
    /// Chromotaxis parameters.
    pub chromotaxis: ChromotaxisConfig,
    /// Online learning.
    pub learning: LearningConfig<NEEDS, COLOURS>,
}

impl<const NEEDS: usize, const COLOURS: usize> ControllerConfig<NEEDS, COLOURS> {
    /// The published simulation's schedule for these needs: 2 decision steps per tick, a
    /// 10-tick dwell, [`ChromotaxisConfig::PAPER`], learning off with the default
    /// parameters.
    pub const fn new(needs: [NeedConfig; NEEDS]) -> Self {
        ControllerConfig {
            needs,
            decision_steps: 2,
            dwell_ticks: 10,
            chromotaxis: ChromotaxisConfig::PAPER,
            learning: LearningConfig::DEFAULT,
        }
    }
}

/// The most decision steps per control tick ([`ControllerConfig::decision_steps`]) that
/// [`CogsisController::new`] accepts: 10,000.
///
/// Every tick runs all of them, so this bounds a tick's work: unbounded, `u32::MAX` steps
/// would make one tick run for hours. The bound is generous: 5,000 times the published
/// schedule's 2 and 1,000 times the finest schedule the simulator's sweeps study (10 per
/// 0.45 s tick); at the paper's tick it gives steps of 45 µs, far finer than the flock's
/// motion needs. The paper's 15-agent flock takes about 10 ms of one core for 10,000 steps;
/// a step's cost grows with the flock's size and with the decision maker (an ensemble steps
/// every member), so the tick's time is the bound times the cost of one step.
pub const MAX_DECISION_STEPS: u32 = 10_000;
