//! The world-and-robot models the experiments run.
//!
//! - [`intended`]: the model as the paper intends it, run by the crates of this workspace
//!   (`cogsis-control`'s controller with the `cogsis-cdm` flock or the threshold control).
//! - [`published`]: the authors' published simulation, mechanism by mechanism, each behind a
//!   switch of its own ([`published::Mechanisms`]).
//!
//! Both fill a [`RunResult`]; a recorded run's trace and timeline (and, replayed, its
//! replay frames) come from a [`record::Recorder`], which keeps them bounded whatever the
//! cap.

pub mod intended;
pub mod published;
pub mod record;

use crate::config::Channel;

/// The arms of a comparison: the paper's two (CDM, threshold) and the baselines and
/// ensembles beside them (intended model only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Arm {
    /// The flocking CDM decides.
    Cdm,
    /// The paper's fixed thresholds decide.
    Threshold,
    /// An ensemble of the flock and the threshold control, combined by the mean of their
    /// supports (a need is active when the flock's share of agents at its attractor and the
    /// threshold's 0/1 average to at least ½).
    Ensemble,
    /// An ensemble of the flock and the threshold control by majority (of two: both agree).
    EnsembleMajority,
    /// Motivation-based winner-take-all (deficit × cue, with hysteresis; Cañamero,
    /// Avila-García): the field's standard action selection.
    Wta,
}

impl Arm {
    /// The paper's two arms, CDM first (the default of a comparison).
    pub const ALL: [Arm; 2] = [Arm::Cdm, Arm::Threshold];

    /// Every arm, in report order.
    pub const EVERY: [Arm; 5] = [
        Arm::Cdm,
        Arm::Threshold,
        Arm::Ensemble,
        Arm::EnsembleMajority,
        Arm::Wta,
    ];

    /// Lower-case name (as in `--arms` and the result files).
    pub const fn name(self) -> &'static str {
        match self {
            Arm::Cdm => "cdm",
            Arm::Threshold => "threshold",
            Arm::Ensemble => "ensemble",
            Arm::EnsembleMajority => "ensemble-majority",
            Arm::Wta => "wta",
        }
    }

    /// The arm called `name`.
    pub fn from_name(name: &str) -> Option<Arm> {
        Arm::EVERY.into_iter().find(|a| a.name() == name)
    }

    /// Whether the published model has this arm (the paper's two only).
    pub const fn in_published(self) -> bool {
        matches!(self, Arm::Cdm | Arm::Threshold)
    }
}

/// What the controller was doing in a tick.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Behaviour {
    /// Nothing to seek or flee: straight ahead.
    Wander,
    /// Climbing the gradient of a colour (a channel of the configuration's `channels`).
    Seek(Channel),
    /// Descending the gradient of a colour.
    Flee(Channel),
    /// Stopped while a need is being met.
    Dwell,
}

impl Behaviour {
    /// Short label for tables and legends, the channel named from `channels` (a
    /// configuration's [`Config::channels`](crate::config::Config::channels)).
    pub fn label(self, channels: &[String]) -> String {
        let name = |c: Channel| channels.get(c.index()).map_or("?", String::as_str);
        match self {
            Behaviour::Wander => "wander".into(),
            Behaviour::Seek(c) => format!("seek {}", name(c)),
            Behaviour::Flee(c) => format!("flee {}", name(c)),
            Behaviour::Dwell => "dwell".into(),
        }
    }
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cause {
    /// Still alive at the cap.
    Survived,
    /// The need with this index crossed its fail point.
    Failed(usize),
}

/// One recorded control tick.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TracePoint {
    /// Simulated time, seconds.
    pub t: f64,
    /// Position x, cm.
    pub x: f64,
    /// Position y, cm.
    pub y: f64,
    /// What the controller was doing.
    pub behaviour: Behaviour,
    /// Bit mask of the active needs.
    pub active: u32,
}

/// One recorded sensor period.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TimelinePoint {
    /// Simulated time, seconds.
    pub t: f64,
    /// Internal variables after the update, in need order.
    pub values: Vec<f64>,
    /// Bit mask of the needs active in the tick that followed.
    pub active: u32,
}

/// What a run records beside its result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Recording {
    /// Nothing (the replicates that are neither plotted nor replayed).
    #[default]
    Off,
    /// The trace and the timeline, for the plots ([`record::Recorder`]).
    Plots,
    /// Those and the replay frames, for the replay page ([`record::Replay`]).
    Replay,
}

impl From<bool> for Recording {
    /// `true`: [`Recording::Plots`]; `false`: [`Recording::Off`].
    fn from(on: bool) -> Self {
        if on { Recording::Plots } else { Recording::Off }
    }
}

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Simulated seconds until the run ended (failure, cap or goal).
    pub seconds: f64,
    /// Control ticks (the published model: loops) until the run ended.
    pub ticks: u64,
    /// Whether the run was still alive at the cap (censored survival).
    pub censored: bool,
    /// Times the published wall rules would have let the robot leave the arena (it is kept
    /// inside instead); always 0 in the intended model.
    pub escapes: u32,
    /// Why it ended (`Survived` also for a reached goal or a missed goal at the cap).
    pub cause: Cause,
    /// Whether the goal zone was reached (always `false` without a goal).
    pub reached: bool,
    /// First time (s) the internal image equalled the configured memory, with learning on.
    pub learned_at: Option<f64>,
    /// The internal image at the end, one row per need, one column per channel.
    pub memory: Vec<Vec<bool>>,
    /// Per-tick trace (empty unless recorded), bounded: every tick of the plotted window,
    /// the rest thinned to a fixed number of points once it outgrows it
    /// ([`record::Recorder`]).
    pub trace: Vec<TracePoint>,
    /// Per-period timeline (empty unless recorded), bounded the same way.
    pub timeline: Vec<TimelinePoint>,
    /// The replay frames, one per trace point (`None` unless replayed:
    /// [`Recording::Replay`]).
    pub replay: Option<Box<record::Replay>>,
}

impl RunResult {
    /// A result with nothing in it (a placeholder once a recorded run has been moved out).
    pub fn empty() -> Self {
        RunResult {
            seconds: 0.0,
            ticks: 0,
            censored: false,
            escapes: 0,
            cause: Cause::Survived,
            reached: false,
            learned_at: None,
            memory: Vec::new(),
            trace: Vec::new(),
            timeline: Vec::new(),
            replay: None,
        }
    }
}
