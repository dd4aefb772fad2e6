//! One homeostatic need as a file gives it: its variable, zone, polarity and calibrations.

use cogsis_sensors::{
    FailPoint, HomeostaticConfig, HomeostaticVariable, SensorError, UrgencyMapping, Zone,
};

use serde::{Deserialize, Serialize};

use super::rgb_channels;
#[cfg(doc)]
use super::{Config, events};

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
    pub(super) fn from_preset(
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
