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

use std::path::Path;

use cogsis_control::paper;
use cogsis_sensors::{UrgencyMapping, Zone, presets};
use serde::{Deserialize, Serialize};

mod error;
pub mod events;
pub mod faults;
mod file;
pub(crate) mod json;
pub mod lab;
pub mod limits;
mod need;
mod robot;
pub mod sharing;
pub mod triad;
mod validate;

pub use error::{ConfigError, ConfigErrorKind};
pub use events::{Change, Event};
pub use faults::{Faults, InternalFault, LightFault};
pub(crate) use file::kind_of;
use file::read_config_text;
pub use need::{Need, Polarity};
pub use robot::{DwellArms, ForgetRule, Robot, WallTurn};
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

#[cfg(test)]
mod tests;
