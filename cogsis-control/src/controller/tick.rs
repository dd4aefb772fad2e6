//! One control tick's input and its observable record.

use core::time::Duration;

use cogsis_cdm::NeedSet;

use crate::actuator::{Command, Motion};
use crate::chromotaxis::{Goal, Obstacle, Phase};

/// The input of one control tick: what the robot senses now, and how long the tick lasts.
/// (De)serializable with the `serde` feature for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct TickInput<const NEEDS: usize, const COLOURS: usize> {
    /// Raw internal sensor values, one per need (charge, temperature, ...), in the decision
    /// maker's need order.
    pub internal: [f32; NEEDS],
    /// The colour reading, one value per channel (`[r, g, b]`), measured where the robot is
    /// now.
    pub colour: [f32; COLOURS],
    /// The nearest obstacle, if the proximity sensors see one.
    pub obstacle: Option<Obstacle>,
    /// The needs the environment reports as being met now; `None` lets the controller infer
    /// it from the sensor values (see the [module docs](super#how-the-controller-knows-a-need-is-being-met)).
    pub met: Option<NeedSet>,
    /// Length of this control tick; each decision step gets `dt / decision_steps`.
    pub dt: Duration,
}

impl<const NEEDS: usize, const COLOURS: usize> TickInput<NEEDS, COLOURS> {
    /// An input with no obstacle and `met` inferred.
    pub const fn new(internal: [f32; NEEDS], colour: [f32; COLOURS], dt: Duration) -> Self {
        TickInput {
            internal,
            colour,
            obstacle: None,
            met: None,
            dt,
        }
    }
}

/// What the robot did in a tick, besides moving.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Behaviour {
    /// Chromotaxis (or wandering, or wall avoidance) in this phase.
    Moving(Phase),
    /// Stopped while a need is being met; `remaining` ticks of the dwell are left after this
    /// one.
    Dwelling {
        /// Ticks of the dwell left after this one.
        remaining: u32,
    },
}

/// The observable record of one control tick. (De)serializable with the `serde` feature
/// for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [i8; NEEDS]: serde::Serialize, [i8; COLOURS]: serde::Serialize, [bool; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [i8; NEEDS]: serde::Deserialize<'de>, [i8; COLOURS]: serde::Deserialize<'de>, [bool; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct TickRecord<const NEEDS: usize, const COLOURS: usize> {
    /// Index of this tick, from 0.
    pub tick: u64,
    /// The urgency of each need passed to the decision maker.
    pub urgencies: [f32; NEEDS],
    /// The needs active after the tick's last decision step.
    pub active: NeedSet,
    /// The signed cue given to the image (`+1` approach, `−1` avoid, `0` inactive).
    pub cue: [i8; NEEDS],
    /// The image's answer per colour (`+1` seek, `−1` flee, `0` neither).
    pub recalled: [i8; COLOURS],
    /// The target chosen by priority.
    pub goal: Goal,
    /// The needs being met (given or inferred).
    pub met: NeedSet,
    /// Moving or dwelling.
    pub behaviour: Behaviour,
    /// The command sent to the actuator.
    pub command: Command,
    /// The needs whose internal event was learned this tick (empty if nothing was learned).
    pub learned_needs: NeedSet,
    /// The colours they were associated with this tick.
    pub learned_colours: [bool; COLOURS],
    /// The needs whose stale association was forgotten this tick (see the
    /// [module docs](super#forgetting)); always empty with `forget_after: None`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub forgot: NeedSet,
}

impl<const NEEDS: usize, const COLOURS: usize> TickRecord<NEEDS, COLOURS> {
    /// The motion of this tick, `None` while dwelling.
    pub const fn motion(&self) -> Option<Motion> {
        self.command.motion()
    }
}
