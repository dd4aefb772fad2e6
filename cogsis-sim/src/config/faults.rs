//! Sensor faults of the robot (intended model): what its sensors report instead of the
//! truth. The world is unchanged (a zone still charges; a variable still fails at its fail
//! point); only the controller's readings are wrong.
//!
//! Each fault is for one robot (`robot`, its index when `arena.robots` > 1) or, by default,
//! for every robot; each robot draws its own noise.
//!
//! - **Light**, per channel ([`LightFault`]): Gaussian noise of standard deviation
//!   `noise_sd` added to each reading (clamped at 0: a light sensor reads no negative light);
//!   `dropout`, the probability that a reading is missing, in which case the channel's last
//!   reading is held (0 before the first); `stuck_at`, from `stuck_from` seconds on, the
//!   channel reads that value whatever the light.
//! - **Internal sensors**, per need ([`InternalFault`]): a drift, the reading is the true
//!   value plus `drift_per_minute` × the minutes since the start, and Gaussian noise.
//!
//! The faults' random draws come from a stream of the replicate's own seed, so a replicate
//! with the same seed draws the same faults in both arms. A configuration without faults
//! (the default; the field is left out of files) runs exactly as before.
//!
//! ```json
//! "faults": {
//!   "light": [{"channel": "blue", "noise_sd": 20.0, "dropout": 0.25}],
//!   "internal": [{"need": "charge", "drift_per_minute": 0.1}]
//! }
//! ```

use serde::{Deserialize, Serialize};

use super::{Config, ConfigError, limits};

/// A fault of one light channel.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightFault {
    /// The channel (one of [`Config::channels`]).
    pub channel: String,
    /// Standard deviation of the Gaussian noise added to each reading, light units.
    #[serde(default)]
    pub noise_sd: f64,
    /// Probability that a reading is missing (the last reading is held), in [0, 1].
    #[serde(default)]
    pub dropout: f64,
    /// The value the channel is stuck at from `stuck_from` on (`None`: never stuck).
    #[serde(default)]
    pub stuck_at: Option<f64>,
    /// When the channel gets stuck, seconds from the start.
    #[serde(default)]
    pub stuck_from: f64,
    /// The robot with the fault (its index, below `arena.robots`); `None` (the default,
    /// left out of files): every robot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<usize>,
}

/// A fault of one need's internal sensor.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InternalFault {
    /// The need (one of the configuration's need names).
    pub need: String,
    /// Drift of the reading, units of the variable per simulated minute (either sign).
    #[serde(default)]
    pub drift_per_minute: f64,
    /// Standard deviation of the Gaussian noise added to each reading.
    #[serde(default)]
    pub noise_sd: f64,
    /// The robot with the fault (its index, below `arena.robots`); `None` (the default,
    /// left out of files): every robot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<usize>,
}

/// The robot's sensor faults (none by default).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Faults {
    /// Light channel faults.
    #[serde(default)]
    pub light: Vec<LightFault>,
    /// Internal sensor faults.
    #[serde(default)]
    pub internal: Vec<InternalFault>,
}

impl Faults {
    /// Whether there are none (then the field is left out of files).
    pub fn is_empty(&self) -> bool {
        self.light.is_empty() && self.internal.is_empty()
    }
}

impl Config {
    /// Checks [`Config::faults`]: channels and needs named by the configuration, every
    /// number finite and in range (noise and stuck values within the light or value bounds,
    /// dropout a probability, times non-negative).
    pub(super) fn validate_faults(&self) -> Result<(), ConfigError> {
        use super::validate::{bad, within};
        use limits::{LIGHT_MAX, TICK_MAX, VALUE_MAX};
        let most = 4 * super::MAX_CHANNELS.max(super::MAX_NEEDS);
        if self.faults.light.len() + self.faults.internal.len() > most {
            return bad(format!(
                "faults may list at most {most} faults, got {}",
                self.faults.light.len() + self.faults.internal.len()
            ));
        }
        let robots = self.arena.robots as usize;
        let robot_ok = |path: String, r: Option<usize>| match r {
            Some(k) if k >= robots => bad(format!(
                "{path} must index one of the {robots} robots (arena.robots), got {k}"
            )),
            _ => Ok(()),
        };
        for (i, f) in self.faults.light.iter().enumerate() {
            let p = format!("faults.light[{i}]");
            robot_ok(format!("{p}.robot"), f.robot)?;
            self.named_channel(&format!("{p}.channel"), &f.channel)?;
            within(&format!("{p}.noise_sd"), f.noise_sd, 0.0, LIGHT_MAX)?;
            within(&format!("{p}.dropout"), f.dropout, 0.0, 1.0)?;
            if let Some(v) = f.stuck_at {
                within(&format!("{p}.stuck_at"), v, 0.0, LIGHT_MAX)?;
            }
            within(
                &format!("{p}.stuck_from"),
                f.stuck_from,
                0.0,
                TICK_MAX * limits::CAP_TICKS_MAX as f64,
            )?;
        }
        for (i, f) in self.faults.internal.iter().enumerate() {
            let p = format!("faults.internal[{i}]");
            robot_ok(format!("{p}.robot"), f.robot)?;
            if !self.needs.iter().any(|n| n.name == f.need) {
                let names: Vec<&str> = self.needs.iter().map(|n| n.name.as_str()).collect();
                return bad(format!(
                    "{p}.need must name one of the needs ({}), got \"{}\"",
                    names.join(", "),
                    f.need
                ));
            }
            within(
                &format!("{p}.drift_per_minute"),
                f.drift_per_minute,
                -VALUE_MAX,
                VALUE_MAX,
            )?;
            within(&format!("{p}.noise_sd"), f.noise_sd, 0.0, VALUE_MAX)?;
        }
        Ok(())
    }
}
