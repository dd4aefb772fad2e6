//! Several robots in one arena and the sharing of their experience (intended model).
//!
//! `arena.robots` (1 to [`MAX_ROBOTS`], default 1 and then left out of files) robots, discs
//! of `robot.radius` cm (default [`DEFAULT_RADIUS`], the Pi-Swarm's, left out of files at
//! the default), run in one arena ([`crate::models::intended::swarm`]). `sharing` says when
//! two living robots OR-merge their internal images both ways:
//!
//! - `"none"` (the default, left out of files): never;
//! - `"contact"`: every control tick, every pair of living robots whose centres are within
//!   `range` cm (default 2 × `robot.radius` + 10);
//! - `"broadcast"`: every `every` seconds (default one sensor period), every pair of living
//!   robots within `range`.
//!
//! ```json
//! "sharing": {"policy": "broadcast", "range": 60.0, "every": 10.0}
//! ```

use serde::{Deserialize, Serialize};

use super::{Config, ConfigError, limits, num};

/// Most robots an arena may hold.
pub const MAX_ROBOTS: u32 = 64;
/// The default robot radius, cm (the Pi-Swarm's 12 cm diameter).
pub const DEFAULT_RADIUS: f64 = 6.0;

/// When robots share their internal images.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Policy {
    /// Never.
    #[default]
    None,
    /// Every tick, pairs within range.
    Contact,
    /// Every `every` seconds, pairs within range.
    Broadcast,
}

impl Policy {
    /// The name in files and tables.
    pub const fn name(self) -> &'static str {
        match self {
            Policy::None => "none",
            Policy::Contact => "contact",
            Policy::Broadcast => "broadcast",
        }
    }
}

/// The sharing of experience among the robots of one arena (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sharing {
    /// When robots share.
    #[serde(default)]
    pub policy: Policy,
    /// Centre distance within which two robots share, cm (`None`: 2 × `robot.radius` + 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range: Option<f64>,
    /// Broadcast period, seconds (`None`: one sensor period).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub every: Option<f64>,
}

impl Sharing {
    /// Whether this is the default (no sharing, nothing set): left out of files.
    pub fn is_none(&self) -> bool {
        *self == Sharing::default()
    }

    /// The sharing range of `config`, cm.
    pub fn range_in(&self, config: &Config) -> f64 {
        self.range.unwrap_or(2.0 * config.robot.radius + 10.0)
    }

    /// The broadcast period of `config` in control ticks (at least 1).
    pub fn every_ticks(&self, config: &Config) -> u64 {
        let tick = config.timing.tick();
        let every = self.every.unwrap_or(config.timing.sensor_period());
        if tick > 0.0 {
            ((every / tick).round() as u64).max(1)
        } else {
            1
        }
    }
}

/// `robot.radius`'s default (serde).
pub(crate) fn default_radius() -> f64 {
    DEFAULT_RADIUS
}

/// Whether `r` is the default radius (left out of files).
pub(crate) fn is_default_radius(r: &f64) -> bool {
    *r == DEFAULT_RADIUS
}

/// `arena.robots`'s default (serde).
pub(crate) fn one_robot() -> u32 {
    1
}

/// Whether `n` is one robot (left out of files).
pub(crate) fn is_one(n: &u32) -> bool {
    *n == 1
}

impl Config {
    /// Checks `arena.robots`, `robot.radius` and `sharing`.
    pub(crate) fn validate_swarm(&self) -> Result<(), ConfigError> {
        use super::validate::bad;
        let n = self.arena.robots;
        if !(1..=MAX_ROBOTS).contains(&n) {
            return bad(format!(
                "arena.robots must lie in [1, {MAX_ROBOTS}], got {n}"
            ));
        }
        let r = self.robot.radius;
        if !(r.is_finite() && r > 0.0 && r <= limits::ARENA_MAX) {
            return bad(format!(
                "robot.radius must be a positive number of cm (at most {}), got {}",
                num(limits::ARENA_MAX),
                num(r)
            ));
        }
        // With one robot the radius is unused (walls stop the robot's centre).
        let side = self.arena.width.min(self.arena.height);
        if n > 1 && 2.0 * r > side {
            return bad(format!(
                "robot.radius must let a robot's disc fit the arena with arena.robots = {n} (at most {} cm), got {}",
                num(side / 2.0),
                num(r)
            ));
        }
        // The robots' discs must fit their start box with room to spare (half its area),
        // so a start without overlaps is found quickly.
        let bw = 2.0 * self.robot.start_half_width + 2.0 * r;
        let bh = 2.0 * self.robot.start_half_height + 2.0 * r;
        let need = f64::from(n) * (2.0 * r) * (2.0 * r);
        if n > 1 && need > 0.5 * bw * bh {
            return bad(format!(
                "arena.robots ({n}) discs of robot.radius {} cm do not fit the start box (robot.start_half_width, robot.start_half_height) with room to spare: at most {} robots",
                num(r),
                ((0.5 * bw * bh) / ((2.0 * r) * (2.0 * r))).floor()
            ));
        }
        let s = &self.sharing;
        if let Some(range) = s.range
            && !(range.is_finite() && (0.0..=limits::COORDINATE_MAX).contains(&range))
        {
            return bad(format!(
                "sharing.range must lie in [0, {}] cm, got {}",
                num(limits::COORDINATE_MAX),
                num(range)
            ));
        }
        if let Some(every) = s.every
            && !(every.is_finite() && every > 0.0 && every <= limits::TICK_MAX * 1e3)
        {
            return bad(format!(
                "sharing.every must be a positive number of seconds (at most {}), got {}",
                num(limits::TICK_MAX * 1e3),
                num(every)
            ));
        }
        Ok(())
    }
}
