//! The simulator's configuration: every parameter of the world, the robot, the needs and the
//! time base, with the reference values of the authors' published simulation as defaults
//! ([reference model §4–5](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#4-internal-sensors)). The two setups of the paper are [`Config::homeostasis`] and
//! [`Config::conflict`]; both can be written to and read from JSON files.
//!
//! ```
//! use cogsis_sim::config::{Config, Setup};
//! let c = Config::preset(Setup::Conflict);
//! assert_eq!(c.lamps.len(), 1);
//! let json = c.to_json()?;
//! assert_eq!(Config::from_json(&json)?, c);
//! # Ok::<(), cogsis_sim::config::ConfigError>(())
//! ```

use core::fmt;
use std::path::Path;

use cogsis_control::paper;
use cogsis_sensors::{
    FailPoint, HomeostaticConfig, HomeostaticVariable, SensorError, UrgencyMapping, Zone, presets,
};
use serde::{Deserialize, Serialize};

pub mod events;
pub mod faults;
pub(crate) mod json;
pub mod lab;
pub mod sharing;
pub mod triad;
mod validate;

pub use events::{Change, Event};
pub use faults::{Faults, InternalFault, LightFault};
pub use sharing::{Policy, Sharing};

use crate::models::published::Mechanisms;

/// Most colour channels a configuration may name: the width of the robot's light sensor as
/// the controller sees it (channels past a configuration's own are dark).
pub const MAX_CHANNELS: usize = 8;
/// Most needs a configuration may hold (the simulator's controllers are built for 1 to 8).
pub const MAX_NEEDS: usize = 8;
/// The light at a point, per channel in the order of the configuration's `channels`;
/// entries past the configuration's channels are 0.
pub type Light = [f64; MAX_CHANNELS];

/// Red, green and blue light as a [`Light`] of the paper's channels (the rest dark).
pub fn rgb_light(rgb: [f64; 3]) -> Light {
    let mut l = [0.0; MAX_CHANNELS];
    l[..3].copy_from_slice(&rgb);
    l
}

/// The paper's channels, `red`, `green`, `blue`: the default of [`Config::channels`].
pub fn rgb_channels() -> Vec<String> {
    vec!["red".into(), "green".into(), "blue".into()]
}

/// A colour channel: an index into the configuration's [`Config::channels`] (in files a
/// channel is written by its name, `"red"`; [`Config::channel`] looks it up).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize,
)]
#[serde(transparent)]
pub struct Channel(u8);

impl Channel {
    /// Red, the first of the paper's channels.
    pub const RED: Channel = Channel(0);
    /// Green, the second.
    pub const GREEN: Channel = Channel(1);
    /// Blue, the third.
    pub const BLUE: Channel = Channel(2);
    /// The paper's channels in order (the published model's sensor).
    pub const RGB: [Channel; 3] = [Channel::RED, Channel::GREEN, Channel::BLUE];

    /// The channel at `index`, if it is below [`MAX_CHANNELS`].
    pub const fn from_index(index: usize) -> Option<Channel> {
        if index < MAX_CHANNELS {
            Some(Channel(index as u8))
        } else {
            None
        }
    }

    /// Its index in the configuration's channels (and in a [`Light`]).
    pub const fn index(self) -> usize {
        self.0 as usize
    }
}

/// The paper's two experimental setups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Setup {
    /// Red warming lamp and blue charging lamp at opposite ends; both needs are deficits.
    Homeostasis,
    /// One red lamp that both charges and heats; heat is a need to avoid.
    Conflict,
    /// Three needs (the paper's discussion: more needs than two): charge under a blue lamp,
    /// heat to avoid under a red one, repair under a green one ([`Config::triad`]).
    Triad,
}

impl Setup {
    /// Lower-case name (`homeostasis`, `conflict`).
    pub const fn name(self) -> &'static str {
        match self {
            Setup::Homeostasis => "homeostasis",
            Setup::Conflict => "conflict",
            Setup::Triad => "triad",
        }
    }
}

/// A rectangular arena with walls all round; origin bottom-left, y up, centimetres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arena {
    /// Width (x extent), cm. Reference 224.
    pub width: f64,
    /// Height (y extent), cm. Reference 108.
    pub height: f64,
    /// Robots in the arena (intended model; 1 to [`sharing::MAX_ROBOTS`], default 1 and
    /// then left out of files): [`sharing`].
    #[serde(
        default = "sharing::one_robot",
        skip_serializing_if = "sharing::is_one"
    )]
    pub robots: u32,
}

/// A lamp: light I(d) = `peak` · exp(−d² / (2 `spread`²)) in its channel at distance d;
/// the light of several lamps adds per channel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lamp {
    /// Position `[x, y]`, cm (may lie on a wall).
    pub position: [f64; 2],
    /// The name of the colour channel it lights (one of [`Config::channels`]).
    pub channel: String,
    /// Light at the lamp itself. Reference 159.6.
    pub peak: f64,
    /// Gaussian spread σ, cm. Reference 50 (so 2σ² = 5000).
    pub spread: f64,
}

/// Whether a need restores a deficit (seek its source) or avoids an excess (flee it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Polarity {
    /// The variable must be kept up (charge; warmth in the homeostasis setup): urgency
    /// max(baseline / (2 v) − 1, 0).
    Restore,
    /// The variable must be kept down (heat in the conflict setup): urgency
    /// max(v / baseline − 1, 0).
    Avoid,
}

/// One homeostatic need: its internal variable, the zone that acts on it, its polarity and
/// the calibrations of both decision arms.
///
/// The variable's fields (`start`, `rise`, `fall`, `min`, `max`, `fail`) are one
/// [`cogsis_sensors::HomeostaticConfig`] ([`Need::homeostatic`]); the zone is a
/// [`cogsis_sensors::Zone`] ([`Need::zone`]); polarity and baseline give the CDM arm's
/// [`cogsis_sensors::UrgencyMapping`] ([`Need::urgency_mapping`]). In a file the fail point
/// is written `{"value": 55.0, "at_or_above": true}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Need {
    /// Short name (`temperature`, `charge`), used in outputs and failure causes.
    pub name: String,
    /// Value at the start of a run.
    pub start: f32,
    /// Added per sensor period while the robot is in the need's zone.
    pub rise: f32,
    /// Subtracted every sensor period (also while in the zone).
    pub fall: f32,
    /// Lower limit the value saturates at.
    pub min: f32,
    /// Upper limit the value saturates at.
    pub max: f32,
    /// Failure point, if the need has one.
    #[serde(with = "fail_format")]
    pub fail: Option<FailPoint>,
    /// The zone: where the light of the channel named `zone_channel` (one of
    /// [`Config::channels`]) exceeds `zone_threshold`.
    pub zone_channel: String,
    /// Light level above which the robot is in the zone.
    pub zone_threshold: f32,
    /// The zone tied to one lamp instead of a channel: where lamp `zone_lamp`'s own light
    /// (whatever its colour) exceeds `zone_threshold` (intended model; `None`, the default
    /// and left out of files: the channel's light). See [`events`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zone_lamp: Option<usize>,
    /// Restore a deficit or avoid an excess.
    pub polarity: Polarity,
    /// Calibration baseline of the urgency mapping (45 for temperature, 20 for charge).
    pub baseline: f32,
    /// The threshold arm: a restore need is active while the value is below this, an avoid
    /// need while it is above. `None`: the threshold arm never activates the need.
    pub control_threshold: Option<f32>,
}

/// The file format of a fail point: `{"value": v, "at_or_above": bool}` (`true`: failure at
/// or above `v`; `false`: below it).
mod fail_format {
    use cogsis_sensors::{FailDirection, FailPoint};
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        value: f32,
        at_or_above: bool,
    }

    #[allow(clippy::ref_option)] // the signature serde's `with` requires
    pub(super) fn serialize<S: Serializer>(
        fail: &Option<FailPoint>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        fail.map(|f| File {
            value: f.value,
            at_or_above: f.direction == FailDirection::AtOrAbove,
        })
        .serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Option<FailPoint>, D::Error> {
        Ok(Option::<File>::deserialize(d)?.map(|f| FailPoint {
            value: f.value,
            direction: if f.at_or_above {
                FailDirection::AtOrAbove
            } else {
                FailDirection::Below
            },
        }))
    }
}

impl Need {
    /// A need from a `cogsis-sensors` variable preset, zone and paper urgency mapping
    /// (`Deficit`: a need to restore; `Excess`: one to avoid), and its control threshold.
    fn from_preset(
        name: &str,
        variable: HomeostaticConfig,
        zone: Zone,
        mapping: UrgencyMapping,
        control_threshold: f32,
    ) -> Need {
        let (polarity, baseline) = match mapping {
            UrgencyMapping::Excess { baseline } => (Polarity::Avoid, baseline),
            UrgencyMapping::Deficit { baseline } => (Polarity::Restore, baseline),
            UrgencyMapping::Identity | UrgencyMapping::Custom(_) => (Polarity::Restore, 1.0),
        };
        Need {
            name: name.into(),
            start: variable.start,
            rise: variable.rise,
            fall: variable.fall,
            min: variable.min,
            max: variable.max,
            fail: variable.fail,
            zone_channel: rgb_channels()
                .into_iter()
                .nth(zone.channel)
                .unwrap_or_else(|| "red".into()),
            zone_threshold: zone.above,
            zone_lamp: None,
            polarity,
            baseline,
            control_threshold: Some(control_threshold),
        }
    }

    /// The internal variable's parameters, for a [`HomeostaticVariable`].
    pub fn homeostatic(&self) -> HomeostaticConfig {
        HomeostaticConfig {
            start: self.start,
            rise: self.rise,
            fall: self.fall,
            min: self.min,
            max: self.max,
            fail: self.fail,
        }
    }

    /// The internal variable at its start value.
    ///
    /// # Errors
    /// The parameters are invalid (see [`HomeostaticConfig::validate`]).
    pub fn variable(&self) -> Result<HomeostaticVariable, SensorError> {
        HomeostaticVariable::new(self.homeostatic())
    }

    /// The need's zone among `channels` (a configuration's [`Config::channels`]): light in
    /// `zone_channel` above `zone_threshold`. A channel `channels` does not name (not in a
    /// validated configuration) gives a zone the robot is never in.
    pub fn zone(&self, channels: &[String]) -> Zone {
        Zone {
            channel: channels
                .iter()
                .position(|c| *c == self.zone_channel)
                .unwrap_or(usize::MAX),
            above: self.zone_threshold,
        }
    }

    /// The CDM arm's urgency mapping ([reference model §2](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#2-from-sensor-values-to-urgency)): a restore need is a
    /// [`UrgencyMapping::Deficit`], an avoid need an [`UrgencyMapping::Excess`], with the
    /// need's baseline.
    pub fn urgency_mapping(&self) -> UrgencyMapping {
        match self.polarity {
            Polarity::Restore => UrgencyMapping::Deficit {
                baseline: self.baseline,
            },
            Polarity::Avoid => UrgencyMapping::Excess {
                baseline: self.baseline,
            },
        }
    }
}

/// How the robot turns away from a wall it comes within `wall_margin` of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallTurn {
    /// Mirror the heading off the wall like a billiard ball (the published simulation
    /// reflects; the default).
    #[default]
    Reflect,
    /// Turn to face directly away from the wall.
    FaceAway,
}

/// Which arms of a comparison dwell (stay put for `dwell_ticks` control ticks) while a need
/// is being met, in the intended model. The published model's dwell follows its own switches
/// (`published.dwell`, `published.threshold_conflict`, `published.threshold_homeostasis`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DwellArms {
    /// Both arms dwell (the reference model; the default).
    #[default]
    Both,
    /// Only the CDM arm dwells.
    Cdm,
    /// Only the threshold arm dwells.
    Threshold,
    /// Neither arm dwells.
    None,
}

impl DwellArms {
    /// Whether the CDM arm dwells.
    pub const fn cdm(self) -> bool {
        matches!(self, DwellArms::Both | DwellArms::Cdm)
    }

    /// Whether the threshold arm dwells.
    pub const fn threshold(self) -> bool {
        matches!(self, DwellArms::Both | DwellArms::Threshold)
    }
}

/// Which colours the controller's stale-association counter watches and forgets
/// (`robot.forget_rule`; `cogsis-control`'s `ForgetRule`, used with
/// `robot.forget_after_ticks`). In files `"all_recalled"` or `"sought"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ForgetRule {
    /// Count while the robot is at every colour the memory recalls for the need, and forget
    /// them all (the default, left out of files).
    #[default]
    AllRecalled,
    /// Count while the robot is at the colour it is seeking (or fleeing) for the need, and
    /// forget that colour alone.
    Sought,
}

impl ForgetRule {
    /// The name in files.
    pub const fn name(self) -> &'static str {
        match self {
            ForgetRule::AllRecalled => "all_recalled",
            ForgetRule::Sought => "sought",
        }
    }

    /// Whether this is the default, [`ForgetRule::AllRecalled`] (left out of files).
    pub fn is_default(&self) -> bool {
        *self == ForgetRule::AllRecalled
    }
}

/// Read by hand, not derived: for a value that is not a name (`null`, `3`) a derived enum
/// gets serde_json's bare "expected value"; this one says which names it takes.
impl<'de> Deserialize<'de> for ForgetRule {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        const NAMES: &[&str] = &["all_recalled", "sought"];
        struct Name;
        impl serde::de::Visitor<'_> for Name {
            type Value = ForgetRule;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("`all_recalled` or `sought`")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<ForgetRule, E> {
                match v {
                    "all_recalled" => Ok(ForgetRule::AllRecalled),
                    "sought" => Ok(ForgetRule::Sought),
                    other => Err(E::unknown_variant(other, NAMES)),
                }
            }
        }
        d.deserialize_str(Name)
    }
}

/// The robot's body and its fixed reflexes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Robot {
    /// Forward step per control tick, cm. Reference 5.
    pub step: f64,
    /// Chromotaxis probe angle, degrees. Reference 35.
    pub probe_angle_deg: f64,
    /// Distance from a wall at which the robot turns away, cm. Reference 10.
    pub wall_margin: f64,
    /// How it turns away. Reference: reflect.
    #[serde(default)]
    pub wall_turn: WallTurn,
    /// Range of the proximity (IR) sensors, cm; readings saturate there. Default 30.
    pub proximity_range: f64,
    /// Control ticks the robot stays put while a need is being met. Reference 10.
    pub dwell_ticks: u32,
    /// Which arms dwell (intended model). Reference: both.
    #[serde(default)]
    pub dwell_arms: DwellArms,
    /// With learning on, forget a need's association with its recalled colour after this
    /// many control ticks active at that colour without the need's value rising
    /// (`cogsis-control`'s `LearningConfig::forget_after`: a stale association, a charger
    /// moved away, is dropped and a new one can be learned). `None` (the default, left out
    /// of files): a binary memory never forgets.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub forget_after_ticks: Option<u32>,
    /// Which colours that forgetting watches and drops: `all_recalled` (the default, left
    /// out of files: the need's every recalled colour, forgotten only while the robot is at
    /// all of them) or `sought` (the colour the robot is seeking for the need, alone). Only
    /// with `forget_after_ticks`; intended model only.
    #[serde(default, skip_serializing_if = "ForgetRule::is_default")]
    pub forget_rule: ForgetRule,
    /// Start: x uniform in arena centre ± this, cm. Reference 50.
    pub start_half_width: f64,
    /// The robot's body radius, cm, where robots meet each other ([`sharing`]; walls stop
    /// the robot's centre, as for one robot). Default 6 (the Pi-Swarm's), then left out of
    /// files.
    #[serde(
        default = "sharing::default_radius",
        skip_serializing_if = "sharing::is_default_radius"
    )]
    pub radius: f64,
    /// Start: y uniform in arena centre ± this, cm. Reference 40.
    pub start_half_height: f64,
}

/// The time base ([reference model §5](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#5-robot-arena-and-time-base)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    /// One CDM step, seconds. Reference 0.225.
    pub cdm_step: f64,
    /// CDM steps per control tick. Reference 2.
    pub cdm_steps_per_tick: u32,
    /// Control ticks per internal-sensor period. Reference 5 (2.25 s).
    pub ticks_per_sensor_period: u32,
    /// Runs stop here, seconds. Reference 1740 (29 minutes).
    pub cap: f64,
}

impl Timing {
    /// Length of a control tick, seconds.
    pub fn tick(&self) -> f64 {
        self.cdm_step * f64::from(self.cdm_steps_per_tick)
    }

    /// Length of a sensor period, seconds.
    pub fn sensor_period(&self) -> f64 {
        self.tick() * f64::from(self.ticks_per_sensor_period)
    }

    /// Number of whole control ticks within the cap.
    pub fn cap_ticks(&self) -> u64 {
        let t = self.tick();
        if t > 0.0 {
            (self.cap / t + 1e-9).floor() as u64
        } else {
            0
        }
    }
}

/// Everything the simulator needs for one setup.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Which of the paper's setups this is derived from (labels the outputs).
    pub setup: Setup,
    /// The arena.
    pub arena: Arena,
    /// The names of the colour channels of the robot's light sensor, in sensor order (1 to
    /// [`MAX_CHANNELS`], distinct; default the paper's `red`, `green`, `blue`). Lamps, zones
    /// and the memory's columns refer to them.
    #[serde(default = "rgb_channels")]
    pub channels: Vec<String>,
    /// The lamps.
    pub lamps: Vec<Lamp>,
    /// The needs (1 to [`MAX_NEEDS`]), in the CDM's attractor order (in the paper's setups
    /// need 0 = temperature, need 1 = charge).
    pub needs: Vec<Need>,
    /// The trained internal image, one row per need, one column per channel (in `channels`
    /// order): `true` where the need is associated with the colour (the published simulation
    /// wrote these in by hand).
    pub memory: Vec<Vec<bool>>,
    /// Light level above which a colour counts as seen, for online learning.
    pub colour_event_threshold: f64,
    /// The robot.
    pub robot: Robot,
    /// The time base.
    pub timing: Timing,
    /// The published model's mechanisms, each switchable alone to the intended behaviour
    /// (`"published": {"sensing": "true_position"}`); the intended model ignores them.
    #[serde(default)]
    pub published: Mechanisms,
    /// The robot's sensor faults (intended model; none by default, and then left out of
    /// files): [`faults`].
    #[serde(default, skip_serializing_if = "Faults::is_empty")]
    pub faults: Faults,
    /// Changes of the arena during a run (intended model; none by default, and then left
    /// out of files): [`events`].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<Event>,
    /// When the robots of one arena share their internal images (intended model; none by
    /// default, and then left out of files): [`sharing`].
    #[serde(default, skip_serializing_if = "Sharing::is_none")]
    pub sharing: Sharing,
}

/// What is wrong with a configuration or its file.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ConfigErrorKind {
    /// The file could not be read or written.
    Io,
    /// The text is not valid JSON for a configuration.
    Parse,
    /// A value is out of range.
    Invalid,
}

/// A configuration error: its kind and a message naming the offending field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConfigError {
    kind: ConfigErrorKind,
    message: String,
}

impl ConfigError {
    pub(crate) fn new(kind: ConfigErrorKind, message: impl Into<String>) -> Self {
        ConfigError {
            kind,
            message: message.into(),
        }
    }

    /// The kind of error.
    pub fn kind(&self) -> ConfigErrorKind {
        self.kind.clone()
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ConfigError {}

/// The bounds [`Config::validate`] holds every value to.
///
/// They are physical for a lab robot (the paper's arena is 224 × 108 cm, its lamps give
/// 159.6 at the bulb, its robot steps 5 cm per 0.45 s tick) with ample room either side, and
/// they keep every number a run computes finite: positions and squared distances in `f64`,
/// the colour readings, internal values and urgencies the controller takes in `f32`, the
/// plot coordinates in `i32` pixels.
pub mod limits {
    /// Shortest arena side, cm.
    pub const ARENA_MIN: f64 = 1.0;
    /// Longest arena side, cm: 1 km. A lab robot at the reference 5 cm per tick needs 2.5
    /// simulated hours to cross it; positions stay exact to far below a step in `f32`
    /// (the controller's unit) and the arena's squared diagonal (2·10¹⁰) is far from
    /// overflow. Also the bound of the robot's step and wall margin.
    pub const ARENA_MAX: f64 = 1e5;
    /// Largest lamp coordinate and proximity range, cm (10 km: a lamp may stand outside
    /// the arena).
    pub const COORDINATE_MAX: f64 = 1e6;
    /// Largest light level (lamp peak, zone threshold, colour event threshold), in the
    /// sensor's units (the reference lamp gives 159.6): the light of all lamps together
    /// stays finite in `f32`.
    pub const LIGHT_MAX: f64 = 1e6;
    /// Most lamps.
    pub const LAMPS_MAX: usize = 64;
    /// Smallest and largest lamp spread σ, cm.
    pub const SPREAD_MIN: f64 = 0.01;
    /// Largest lamp spread σ, cm.
    pub const SPREAD_MAX: f64 = 1e6;
    /// Largest internal value (start, rise, fall, limits, fail point, control threshold).
    pub const VALUE_MAX: f64 = 1e6;
    /// Smallest urgency baseline (the largest is [`VALUE_MAX`]).
    pub const BASELINE_MIN: f64 = 1e-3;
    /// Shortest robot step (and proximity range), cm.
    pub const STEP_MIN: f64 = 1e-3;
    /// Smallest chromotaxis probe angle, degrees (the largest is 90).
    pub const PROBE_MIN_DEG: f64 = 0.01;
    /// Shortest CDM step, seconds.
    pub const CDM_STEP_MIN: f64 = 1e-6;
    /// Longest CDM step and control tick, seconds (one hour).
    pub const TICK_MAX: f64 = 3600.0;
    /// Most control ticks within the cap (and most loops of the published cap).
    pub const CAP_TICKS_MAX: u64 = 100_000_000;
    /// Most CDM steps one run may take: 5·10⁸, the tick bound at the published model's 5
    /// steps per loop (about 65,000 reference runs of 29 minutes; minutes of one core).
    pub const RUN_CDM_STEPS_MAX: u64 = 500_000_000;
    /// Most CDM steps one experiment may take, over all its runs: 2·10¹⁰ (a million
    /// reference replicates per arm; hours on two cores).
    pub const EXPERIMENT_CDM_STEPS_MAX: u64 = 20_000_000_000;
    /// The most CDM steps a loop of the published model takes (5 in its homeostasis setup).
    pub const PUBLISHED_STEPS_PER_LOOP: u64 = 5;
    /// Largest configuration file, bytes (1 MiB).
    pub const FILE_MAX_BYTES: u64 = 1 << 20;
}

/// A number as error messages show it: plain where that is short (`0.225`, `1740`), in
/// exponent form otherwise (`1e308`, `1e-300`), never a 309-digit integer.
pub fn num(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// An `f32` as the `f64` of its shortest decimal form (`0.1f32` → `0.1`, not
/// `0.10000000149011612`), for messages and range checks.
fn wide(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::from(v))
}

const PEAK: f64 = 159.6;
const SPREAD: f64 = 50.0;

impl Default for Config {
    /// The conflict setup (the main job).
    fn default() -> Self {
        Config::conflict()
    }
}

impl Config {
    /// The preset for `setup`.
    pub fn preset(setup: Setup) -> Self {
        match setup {
            Setup::Homeostasis => Config::homeostasis(),
            Setup::Conflict => Config::conflict(),
            Setup::Triad => Config::triad(),
        }
    }

    fn base(setup: Setup, lamps: Vec<Lamp>, needs: Vec<Need>, memory: Vec<Vec<bool>>) -> Self {
        Config {
            setup,
            channels: rgb_channels(),
            arena: Arena {
                width: 224.0,
                height: 108.0,
                robots: 1,
            },
            lamps,
            needs,
            memory,
            colour_event_threshold: 20.0,
            robot: Robot {
                step: 5.0,
                probe_angle_deg: 35.0,
                wall_margin: 10.0,
                wall_turn: WallTurn::Reflect,
                proximity_range: 30.0,
                dwell_ticks: 10,
                dwell_arms: DwellArms::Both,
                forget_after_ticks: None,
                forget_rule: ForgetRule::AllRecalled,
                start_half_width: 50.0,
                start_half_height: 40.0,
                radius: sharing::DEFAULT_RADIUS,
            },
            timing: Timing {
                cdm_step: 0.225,
                cdm_steps_per_tick: 2,
                ticks_per_sensor_period: 5,
                cap: 1740.0,
            },
            published: Mechanisms::PUBLISHED,
            faults: Faults::default(),
            events: Vec::new(),
            sharing: Sharing::default(),
        }
    }

    /// The homeostasis setup: red warming lamp at (0, 98), blue charging lamp at (224, 58);
    /// warming where red > 20, charging where blue > 30; the first table of [reference model §4](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#4-internal-sensors);
    /// memory charge→blue, warmth→red.
    pub fn homeostasis() -> Self {
        let lamps = vec![
            Lamp {
                position: [0.0, 98.0],
                channel: "red".into(),
                peak: PEAK,
                spread: SPREAD,
            },
            Lamp {
                position: [224.0, 58.0],
                channel: "blue".into(),
                peak: PEAK,
                spread: SPREAD,
            },
        ];
        let needs = vec![
            Need::from_preset(
                "temperature",
                presets::HOMEOSTASIS_TEMPERATURE,
                Zone::HOMEOSTASIS_WARMING,
                UrgencyMapping::WARMTH,
                paper::CONTROL_WARMTH,
            ),
            Need::from_preset(
                "charge",
                presets::HOMEOSTASIS_CHARGE,
                Zone::HOMEOSTASIS_CHARGING,
                UrgencyMapping::CHARGE,
                paper::CONTROL_CHARGE,
            ),
        ];
        Config::base(
            Setup::Homeostasis,
            lamps,
            needs,
            vec![vec![true, false, false], vec![false, false, true]],
        )
    }

    /// The conflict setup: one red lamp at (0, 98) that heats where red > 10 and charges
    /// where red > 20; the second table of [reference model §4](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#4-internal-sensors); memory charge→red, heat→red.
    pub fn conflict() -> Self {
        let lamps = vec![Lamp {
            position: [0.0, 98.0],
            channel: "red".into(),
            peak: PEAK,
            spread: SPREAD,
        }];
        let needs = vec![
            Need::from_preset(
                "temperature",
                presets::CONFLICT_TEMPERATURE,
                Zone::CONFLICT_HEATING,
                UrgencyMapping::HEAT,
                paper::CONTROL_HEAT,
            ),
            Need::from_preset(
                "charge",
                presets::CONFLICT_CHARGE,
                Zone::CONFLICT_CHARGING,
                UrgencyMapping::CHARGE,
                paper::CONTROL_CHARGE,
            ),
        ];
        Config::base(
            Setup::Conflict,
            lamps,
            needs,
            vec![vec![true, false, false], vec![true, false, false]],
        )
    }

    /// The channel called `name`, if [`Config::channels`] has it.
    pub fn channel(&self, name: &str) -> Option<Channel> {
        self.channels
            .iter()
            .position(|c| c == name)
            .and_then(Channel::from_index)
    }

    /// The name of channel `c` (`"?"` for a channel this configuration does not have).
    pub fn channel_name(&self, c: Channel) -> &str {
        self.channels.get(c.index()).map_or("?", String::as_str)
    }

    /// The channel of lamp `lamp`'s light (`None` for a lamp it does not have or whose
    /// channel it does not name; neither in a validated configuration).
    pub fn lamp_channel(&self, lamp: usize) -> Option<Channel> {
        self.lamps.get(lamp).and_then(|l| self.channel(&l.channel))
    }

    /// Need `need`'s zone ([`Need::zone`] among this configuration's channels).
    pub fn zone(&self, need: usize) -> Option<Zone> {
        self.needs.get(need).map(|n| n.zone(&self.channels))
    }

    /// Whether this is the paper's shape: two needs and the channels red, green, blue (what
    /// the published model is written for).
    pub fn is_paper_shape(&self) -> bool {
        self.needs.len() == 2 && self.channels == rgb_channels()
    }

    /// Whether it uses what only the intended model has: sensor faults, environment
    /// events, zones tied to a lamp, several robots, sharing, a forgetting rule other than
    /// the default (`robot.forget_rule`).
    pub fn uses_intended_only(&self) -> bool {
        !self.faults.is_empty()
            || !self.robot.forget_rule.is_default()
            || !self.events.is_empty()
            || self.arena.robots > 1
            || !self.sharing.is_none()
            || self.needs.iter().any(|n| n.zone_lamp.is_some())
    }

    /// The CDM steps one run of the intended model takes at most: the control ticks within
    /// the cap times the CDM steps per tick (both arms step their decision maker that often).
    pub fn cdm_steps_per_run(&self) -> u64 {
        self.timing
            .cap_ticks()
            .saturating_mul(u64::from(self.timing.cdm_steps_per_tick))
    }

    /// An upper bound of the CDM steps one run of the published model takes: its cap (the
    /// larger of `published.cap_loops` and the ticks within `timing.cap`, whichever clock
    /// it runs) times the larger of `timing.cdm_steps_per_tick` and
    /// [`limits::PUBLISHED_STEPS_PER_LOOP`] (its loops step the CDM 2 or 5 times).
    pub fn published_cdm_steps_per_run(&self) -> u64 {
        let steps = u64::from(self.timing.cdm_steps_per_tick).max(limits::PUBLISHED_STEPS_PER_LOOP);
        self.published
            .cap_loops
            .max(self.timing.cap_ticks())
            .saturating_mul(steps)
    }

    /// Pretty JSON.
    ///
    /// # Errors
    /// [`ConfigErrorKind::Parse`] if serialisation fails (it does not for valid configs).
    pub fn to_json(&self) -> Result<String, ConfigError> {
        serde_json::to_string_pretty(self)
            .map_err(|e| ConfigError::new(ConfigErrorKind::Parse, e.to_string()))
    }

    /// Parses and validates a configuration.
    ///
    /// # Errors
    /// [`ConfigErrorKind::Parse`] or [`ConfigErrorKind::Invalid`].
    pub fn from_json(text: &str) -> Result<Self, ConfigError> {
        let c: Config = json::from_str(text).map_err(|e| {
            ConfigError::new(ConfigErrorKind::Parse, format!("invalid config: {e}"))
        })?;
        c.validate()?;
        Ok(c)
    }

    /// Reads, parses and validates a configuration file.
    ///
    /// # Errors
    /// [`ConfigErrorKind::Io`], [`ConfigErrorKind::Parse`] or [`ConfigErrorKind::Invalid`];
    /// the message names the file.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let text = read_config_text(path)?;
        Config::from_json(&text).map_err(|e| {
            ConfigError::new(
                e.kind(),
                format!("config {}: {}", path.display(), e.message),
            )
        })
    }
}

/// What kind of file system object `t` is, in words (`a folder`, `a FIFO`, …).
pub(crate) fn kind_of(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
    }
    if t.is_dir() {
        "a folder"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

/// The text of a configuration file: only a regular file (checked before it is opened, so
/// a FIFO without a writer cannot hang the read, and again on the open file), at most
/// [`limits::FILE_MAX_BYTES`] (also while reading, should it grow).
fn read_config_text(path: &Path) -> Result<String, ConfigError> {
    use std::io::Read;
    let io = |msg: String| ConfigError::new(ConfigErrorKind::Io, msg);
    let cannot = |e: std::io::Error| io(format!("cannot read config {}: {e}", path.display()));
    let max = limits::FILE_MAX_BYTES;
    let check = |meta: &std::fs::Metadata| {
        if !meta.is_file() {
            return Err(io(format!(
                "cannot read config {}: it is {}, not a regular file",
                path.display(),
                kind_of(meta.file_type())
            )));
        }
        if meta.len() > max {
            return Err(io(format!(
                "cannot read config {}: it holds {} bytes, more than the {} bytes (1 MiB) a configuration may have",
                path.display(),
                meta.len(),
                max
            )));
        }
        Ok(())
    };
    check(&std::fs::metadata(path).map_err(cannot)?)?;
    let file = std::fs::File::open(path).map_err(cannot)?;
    check(&file.metadata().map_err(cannot)?)?;
    let mut bytes = Vec::new();
    file.take(max + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > max {
        return Err(io(format!(
            "cannot read config {}: it holds more than the {max} bytes (1 MiB) a configuration may have",
            path.display()
        )));
    }
    String::from_utf8(bytes).map_err(|_| {
        ConfigError::new(
            ConfigErrorKind::Parse,
            format!("invalid config {}: not UTF-8 text", path.display()),
        )
    })
}

#[cfg(test)]
mod tests;
