//! The bounds [`Config::validate`] holds every value to.
//!
//! They are physical for a lab robot (the paper's arena is 224 × 108 cm, its lamps give
//! 159.6 at the bulb, its robot steps 5 cm per 0.45 s tick) with ample room either side, and
//! they keep every number a run computes finite: positions and squared distances in `f64`,
//! the colour readings, internal values and urgencies the controller takes in `f32`, the
//! plot coordinates in `i32` pixels.

#[cfg(doc)]
use super::Config;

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
