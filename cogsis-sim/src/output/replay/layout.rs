//! The layout of the page's data: what `replay.html`'s script decodes, versioned by
//! [`VERSION`]. Kept apart from how it is built so that the page's side of the contract reads
//! in one place.

use serde::Serialize;

use crate::config::Channel;
use crate::models::Behaviour;
use crate::models::record::frame;

/// Version of the page's data layout.
pub const VERSION: u32 = 1;

/// Units per second of a time column (ms).
pub const TIME_SCALE: f64 = 1000.0;
/// Units per cm of the trace's positions (mm).
pub const POSITION_SCALE: f64 = 10.0;
/// Units per unit of an internal variable in the timeline.
pub const VALUE_SCALE: f64 = 1000.0;

/// Columns of the trace before the replay frame's: time, x, y, behaviour, active needs.
pub const TRACE_COLUMNS: usize = 5;
/// Columns of the timeline before the internal variables: time, active needs.
pub const TIMELINE_COLUMNS: usize = 2;

/// A behaviour as the page codes it, for a configuration of `channels` channels: 0 wander,
/// 1 dwell, 2 + channel seek, 2 + `channels` + channel flee (for the paper's red, green,
/// blue: seek 2–4, flee 5–7).
pub fn behaviour_code(b: Behaviour, channels: usize) -> i32 {
    let c = |ch: Channel| ch.index() as i32;
    match b {
        Behaviour::Wander => 0,
        Behaviour::Dwell => 1,
        Behaviour::Seek(ch) => 2 + c(ch),
        Behaviour::Flee(ch) => 2 + channels as i32 + c(ch),
    }
}

/// The behaviours in code order ([`behaviour_code`]) for `channels` channels.
pub fn behaviours(channels: usize) -> Vec<Behaviour> {
    let chans = || (0..channels).filter_map(Channel::from_index);
    [Behaviour::Wander, Behaviour::Dwell]
        .into_iter()
        .chain(chans().map(Behaviour::Seek))
        .chain(chans().map(Behaviour::Flee))
        .collect()
}

/// A behaviour's label and colour (the trace plot's).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BehaviourStyle {
    /// `seek red`, `wander`, …
    pub label: String,
    /// `#rrggbb`.
    pub colour: String,
}

/// A need as the page shows it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NeedInfo {
    /// `temperature`, `charge`, …
    pub name: String,
    /// Its colour in the plots, `#rrggbb`.
    pub colour: String,
    /// Its zone's channel (`red`, `green`, `blue`).
    pub channel: String,
    /// Light above which the robot is in the zone.
    pub zone_threshold: f64,
    /// `restore` (met inside its zone) or `avoid` (met outside).
    pub polarity: String,
    /// Lower and upper bound of the variable.
    pub range: [f64; 2],
    /// The fail point's value and whether it fails at or above it (below otherwise).
    pub fail: Option<(f64, bool)>,
    /// The threshold arm's control threshold.
    pub control_threshold: Option<f64>,
}

/// A lamp.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LampInfo {
    /// Position, cm from the bottom-left corner.
    pub position: [f64; 2],
    /// Its channel's colour, `#rrggbb`.
    pub colour: String,
}

/// A grid over the arena, packed: `nx × ny` cells of `cell` cm, row by row from the bottom
/// row, `channels` values per cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Grid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Side of a cell, cm.
    pub cell: f64,
    /// Values per column.
    pub values: usize,
    /// The packed columns ([`pack`](super::pack)).
    pub data: String,
}

/// A replayed flock's geometry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlockInfo {
    /// Side of its periodic world.
    pub world: f64,
    /// Decision radius.
    pub radius: f64,
    /// Agents an attractor must hold for its need to be active.
    pub quorum: u32,
    /// Number of agents.
    pub agents: usize,
    /// Attractors: centre, σ and need (`None`: the neutral one).
    pub attractors: Vec<([f64; 2], f64, Option<usize>)>,
    /// Whether it decides for the arm (`false`: it runs in the background, as the published
    /// homeostasis threshold arm's, whose dwell reads it).
    pub decides: bool,
}

/// One replayed run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunData {
    /// The arm.
    pub arm: String,
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed (a string: JavaScript numbers hold 53 bits).
    pub seed: String,
    /// Simulated seconds until the run ended.
    pub seconds: f64,
    /// Control ticks (published model: loops) until it ended.
    pub ticks: u64,
    /// Alive at the cap.
    pub censored: bool,
    /// `survived` or the failing need's name.
    pub cause: String,
    /// Wall escapes prevented (published model).
    pub escapes: u32,
    /// What decides: `flock` (the CDM arm), `thresholds` (the threshold arm, whose flock,
    /// if any, runs in the background), `fixed` (a fixed decision: traversal).
    pub decider: String,
    /// The flock, if one was recorded.
    pub flock: Option<FlockInfo>,
    /// Trace points (= replay frames).
    pub frames: usize,
    /// Columns of `trace`: [`TRACE_COLUMNS`] then the frame's ([`frame::width`]).
    pub columns: usize,
    /// The trace and frames, packed by column ([`pack`](super::pack)).
    pub trace: String,
    /// Timeline points.
    pub periods: usize,
    /// The timeline, packed: time, active, then one column per need.
    pub timeline: String,
}

/// Everything the page shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PageData {
    /// [`VERSION`].
    pub version: u32,
    /// The page's heading.
    pub title: String,
    /// A line under it.
    pub subtitle: String,
    /// `intended` or `published`.
    pub model: String,
    /// The arena's width and height, cm.
    pub arena: [f64; 2],
    /// The cap, simulated seconds.
    pub cap_seconds: f64,
    /// Seconds per control tick (loop).
    pub tick_seconds: f64,
    /// The needs, in need order (bit i of `active` is need i).
    pub needs: Vec<NeedInfo>,
    /// The lamps.
    pub lamps: Vec<LampInfo>,
    /// Styles of the behaviour codes ([`behaviour_code`]).
    pub behaviours: Vec<BehaviourStyle>,
    /// The light as the robot senses it, tenths, three columns (red, green, blue) over the
    /// cells.
    pub light: Grid,
    /// Per need, its zone: one column of run lengths along the cells (row by row from the
    /// bottom), alternating outside and inside (starting outside).
    pub zones: Vec<Grid>,
    /// Scales of the packed integers: units per second, cm, light, strength, …
    pub scales: Scales,
    /// The runs: arm by arm, replicate by replicate.
    pub runs: Vec<RunData>,
}

/// Units per unit of each quantity the page decodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scales {
    /// Time (per second).
    pub time: f64,
    /// Trace position (per cm).
    pub position: f64,
    /// Robot heading (per degree).
    pub heading: f64,
    /// Light.
    pub light: f64,
    /// Attractor strength.
    pub strength: f64,
    /// Agent position (per unit of the flock's world).
    pub agent: f64,
    /// Internal variable.
    pub value: f64,
}

/// The scales the data is quantised with.
pub const SCALES: Scales = Scales {
    time: TIME_SCALE,
    position: POSITION_SCALE,
    heading: frame::HEADING_SCALE,
    light: frame::LIGHT_SCALE,
    strength: frame::STRENGTH_SCALE,
    agent: frame::AGENT_SCALE,
    value: VALUE_SCALE,
};
