//! The robot's body and reflexes as a file gives them: its size and step, the wall rule,
//! dwelling and forgetting.

use core::fmt;

use serde::{Deserialize, Serialize};

use super::sharing;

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
