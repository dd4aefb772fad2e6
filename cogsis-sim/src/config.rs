//! The simulator's configuration: every parameter of the world, the robot, the needs and the
//! time base, with the reference values of the authors' published simulation as defaults
//! (DESIGN.md §4.4–4.5). The two setups of the paper are [`Config::homeostasis`] and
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

use crate::models::published::Mechanisms;

/// A colour channel of the robot's RGB sensor: `cogsis_sensors`' channel (red 0, green 1,
/// blue 2), written lower-case (`"red"`) in files.
pub use cogsis_sensors::Channel;

/// The lower-case name of a channel (`red`, `green`, `blue`), as in files and outputs.
pub const fn channel_name(c: Channel) -> &'static str {
    match c {
        Channel::Red => "red",
        Channel::Green => "green",
        Channel::Blue => "blue",
    }
}

/// The file format of a [`Channel`]: its lower-case name.
pub(crate) mod channel_format {
    use super::{Channel, channel_name};
    use serde::{Deserialize, Deserializer, Serializer, de::Error};

    #[allow(clippy::trivially_copy_pass_by_ref)] // the signature serde's `with` requires
    pub(crate) fn serialize<S: Serializer>(c: &Channel, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(channel_name(*c))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Channel, D::Error> {
        let name = <&str>::deserialize(d)?;
        Channel::ALL
            .into_iter()
            .find(|&c| channel_name(c) == name)
            .ok_or_else(|| D::Error::unknown_variant(name, &["red", "green", "blue"]))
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
}

impl Setup {
    /// Lower-case name (`homeostasis`, `conflict`).
    pub const fn name(self) -> &'static str {
        match self {
            Setup::Homeostasis => "homeostasis",
            Setup::Conflict => "conflict",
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
}

/// A lamp: light I(d) = `peak` · exp(−d² / (2 `spread`²)) in its channel at distance d;
/// the light of several lamps adds per channel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lamp {
    /// Position `[x, y]`, cm (may lie on a wall).
    pub position: [f64; 2],
    /// The colour channel it lights.
    #[serde(with = "channel_format")]
    pub channel: Channel,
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
    /// The zone: where the light of `zone_channel` exceeds `zone_threshold`.
    #[serde(with = "channel_format")]
    pub zone_channel: Channel,
    /// Light level above which the robot is in the zone.
    pub zone_threshold: f32,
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
            zone_channel: Channel::from_index(zone.channel).unwrap_or(Channel::Red),
            zone_threshold: zone.above,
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

    /// The need's zone: light in `zone_channel` above `zone_threshold`.
    pub fn zone(&self) -> Zone {
        Zone {
            channel: self.zone_channel.index(),
            above: self.zone_threshold,
        }
    }

    /// The CDM arm's urgency mapping (DESIGN.md §4.2): a restore need is a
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
    /// Start: x uniform in arena centre ± this, cm. Reference 50.
    pub start_half_width: f64,
    /// Start: y uniform in arena centre ± this, cm. Reference 40.
    pub start_half_height: f64,
}

/// The time base (DESIGN.md §4.5).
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
    /// The lamps.
    pub lamps: Vec<Lamp>,
    /// The needs, in the CDM's attractor order (need 0 = temperature, need 1 = charge).
    pub needs: Vec<Need>,
    /// The trained internal image, one row per need, columns red, green, blue: +1 where the
    /// need is associated with the colour (the published simulation wrote these in by hand).
    pub memory: Vec<[bool; 3]>,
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
        }
    }

    fn base(setup: Setup, lamps: Vec<Lamp>, needs: Vec<Need>, memory: Vec<[bool; 3]>) -> Self {
        Config {
            setup,
            arena: Arena {
                width: 224.0,
                height: 108.0,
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
                start_half_width: 50.0,
                start_half_height: 40.0,
            },
            timing: Timing {
                cdm_step: 0.225,
                cdm_steps_per_tick: 2,
                ticks_per_sensor_period: 5,
                cap: 1740.0,
            },
            published: Mechanisms::PUBLISHED,
        }
    }

    /// The homeostasis setup: red warming lamp at (0, 98), blue charging lamp at (224, 58);
    /// warming where red > 20, charging where blue > 30; the first table of DESIGN.md §4.4;
    /// memory charge→blue, warmth→red.
    pub fn homeostasis() -> Self {
        let lamps = vec![
            Lamp {
                position: [0.0, 98.0],
                channel: Channel::Red,
                peak: PEAK,
                spread: SPREAD,
            },
            Lamp {
                position: [224.0, 58.0],
                channel: Channel::Blue,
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
            vec![[true, false, false], [false, false, true]],
        )
    }

    /// The conflict setup: one red lamp at (0, 98) that heats where red > 10 and charges
    /// where red > 20; the second table of DESIGN.md §4.4; memory charge→red, heat→red.
    pub fn conflict() -> Self {
        let lamps = vec![Lamp {
            position: [0.0, 98.0],
            channel: Channel::Red,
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
            vec![[true, false, false], [true, false, false]],
        )
    }

    /// Checks every value; the message names the first offending field.
    ///
    /// # Errors
    /// [`ConfigErrorKind::Invalid`].
    pub fn validate(&self) -> Result<(), ConfigError> {
        fn bad(msg: String) -> Result<(), ConfigError> {
            Err(ConfigError::new(ConfigErrorKind::Invalid, msg))
        }
        fn pos(name: &str, v: f64) -> Result<(), ConfigError> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                bad(format!("{name} must be a positive number, got {v}"))
            }
        }
        fn fin(name: &str, v: f64) -> Result<(), ConfigError> {
            if v.is_finite() {
                Ok(())
            } else {
                bad(format!("{name} must be finite, got {v}"))
            }
        }
        pos("arena.width", self.arena.width)?;
        pos("arena.height", self.arena.height)?;
        for (i, l) in self.lamps.iter().enumerate() {
            fin(&format!("lamps[{i}].position[0]"), l.position[0])?;
            fin(&format!("lamps[{i}].position[1]"), l.position[1])?;
            fin(&format!("lamps[{i}].peak"), l.peak)?;
            pos(&format!("lamps[{i}].spread"), l.spread)?;
        }
        if self.needs.is_empty() || self.needs.len() > 8 {
            return bad(format!(
                "needs must hold 1 to 8 needs, got {}",
                self.needs.len()
            ));
        }
        if self.memory.len() != self.needs.len() {
            return bad(format!(
                "memory must have one row per need ({}), got {}",
                self.needs.len(),
                self.memory.len()
            ));
        }
        for (i, n) in self.needs.iter().enumerate() {
            let p = format!("needs[{i}]");
            n.homeostatic()
                .validate()
                .or_else(|e| bad(format!("{p} ({}): {e}", n.name)))?;
            fin(&format!("{p}.zone_threshold"), f64::from(n.zone_threshold))?;
            pos(&format!("{p}.baseline"), f64::from(n.baseline))?;
            if let Some(t) = n.control_threshold {
                fin(&format!("{p}.control_threshold"), f64::from(t))?;
            }
        }
        fin("colour_event_threshold", self.colour_event_threshold)?;
        pos("robot.step", self.robot.step)?;
        fin("robot.probe_angle_deg", self.robot.probe_angle_deg)?;
        if !(self.robot.wall_margin.is_finite() && self.robot.wall_margin >= 0.0) {
            return bad("robot.wall_margin must be a non-negative number".into());
        }
        pos("robot.proximity_range", self.robot.proximity_range)?;
        for (f, v, lim) in [
            (
                "robot.start_half_width",
                self.robot.start_half_width,
                self.arena.width / 2.0,
            ),
            (
                "robot.start_half_height",
                self.robot.start_half_height,
                self.arena.height / 2.0,
            ),
        ] {
            if !(v.is_finite() && (0.0..=lim).contains(&v)) {
                return bad(format!(
                    "{f} must lie in [0, {lim}] (half the arena), got {v}"
                ));
            }
        }
        pos("timing.cdm_step", self.timing.cdm_step)?;
        if self.timing.cdm_steps_per_tick == 0 {
            return bad("timing.cdm_steps_per_tick must be at least 1".into());
        }
        if self.timing.ticks_per_sensor_period == 0 {
            return bad("timing.ticks_per_sensor_period must be at least 1".into());
        }
        pos("timing.cap", self.timing.cap)?;
        if self.timing.cap_ticks() > 100_000_000 {
            return bad("timing.cap is more than 10^8 control ticks".into());
        }
        Ok(())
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
        let c: Config = serde_json::from_str(text).map_err(|e| {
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
        let text = std::fs::read_to_string(path).map_err(|e| {
            ConfigError::new(
                ConfigErrorKind::Io,
                format!("cannot read config {}: {e}", path.display()),
            )
        })?;
        Config::from_json(&text).map_err(|e| {
            ConfigError::new(
                e.kind(),
                format!("config {}: {}", path.display(), e.message),
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_round_trip() {
        for s in [Setup::Homeostasis, Setup::Conflict] {
            let c = Config::preset(s);
            c.validate().unwrap();
            assert_eq!(Config::from_json(&c.to_json().unwrap()).unwrap(), c);
        }
    }

    #[test]
    fn time_base() {
        let t = Config::conflict().timing;
        assert!((t.tick() - 0.45).abs() < 1e-12);
        assert!((t.sensor_period() - 2.25).abs() < 1e-12);
        assert_eq!(t.cap_ticks(), 3866);
    }

    #[test]
    fn needs_are_the_sensor_presets() {
        use cogsis_sensors::Urgency;
        let c = Config::conflict();
        let (heat, charge) = (&c.needs[0], &c.needs[1]);
        assert_eq!(heat.homeostatic(), presets::CONFLICT_TEMPERATURE);
        assert_eq!(charge.homeostatic(), presets::CONFLICT_CHARGE);
        assert_eq!(heat.zone(), Zone::CONFLICT_HEATING);
        assert_eq!(charge.zone(), Zone::CONFLICT_CHARGING);
        let h = Config::homeostasis();
        assert_eq!(h.needs[0].homeostatic(), presets::HOMEOSTASIS_TEMPERATURE);
        assert_eq!(h.needs[1].homeostatic(), presets::HOMEOSTASIS_CHARGE);
        assert_eq!(h.needs[0].zone(), Zone::HOMEOSTASIS_WARMING);
        assert_eq!(h.needs[1].zone(), Zone::HOMEOSTASIS_CHARGING);
        assert_eq!(heat.control_threshold, Some(25.0));
        assert_eq!(charge.control_threshold, Some(2.5));
        assert_eq!(h.needs[0].control_threshold, Some(20.0));
        assert_eq!((heat.polarity, heat.baseline), (Polarity::Avoid, 45.0));
        assert_eq!(
            (charge.polarity, charge.baseline),
            (Polarity::Restore, 20.0)
        );
        // Polarity and baseline give the paper's mappings (DESIGN.md §4.2).
        for (need, paper) in [
            (heat, UrgencyMapping::HEAT),
            (charge, UrgencyMapping::CHARGE),
            (&h.needs[0], UrgencyMapping::WARMTH),
        ] {
            for v in [0.5f32, 2.5, 5.0, 30.0, 54.0] {
                assert_eq!(
                    need.urgency_mapping().urgency(v).unwrap(),
                    paper.urgency(v).unwrap()
                );
            }
        }
    }

    #[test]
    fn fail_point_file_format() {
        let json = Config::conflict().to_json().unwrap();
        assert!(json.contains("\"at_or_above\": true"), "{json}");
        assert!(json.contains("\"at_or_above\": false"), "{json}");
        assert!(
            json.contains("\"fall\": 0.1,"),
            "f32 written shortest: {json}"
        );
        let mut c = Config::conflict();
        c.needs[1].start = 20.0; // above max 15
        let e = c.validate().unwrap_err();
        assert_eq!(e.kind(), ConfigErrorKind::Invalid);
        assert!(e.to_string().contains("needs[1] (charge)"), "{e}");
        let mut c = Config::conflict();
        c.needs[0].rise = -1.0;
        assert!(c.validate().is_err());
    }

    #[test]
    fn invalid_values_are_named() {
        let mut c = Config::conflict();
        c.arena.width = -1.0;
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("arena.width")
        );
        let mut c = Config::conflict();
        c.memory.pop();
        assert_eq!(c.validate().unwrap_err().kind(), ConfigErrorKind::Invalid);
        let mut c = Config::conflict();
        c.timing.ticks_per_sensor_period = 0;
        assert!(c.validate().is_err());
        assert_eq!(
            Config::from_json("{").unwrap_err().kind(),
            ConfigErrorKind::Parse
        );
        assert_eq!(
            Config::load(Path::new("/nonexistent/x.json"))
                .unwrap_err()
                .kind(),
            ConfigErrorKind::Io
        );
    }
}
