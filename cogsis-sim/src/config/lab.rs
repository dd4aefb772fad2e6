//! The `lab` presets: the intended model in the paper's laboratory arena, with spot lamps.
//!
//! Placeholder; calibrated below.

use super::{Config, Setup};

/// The spread σ of the lab's spot lamps, cm.
pub const LAB_SPREAD: f64 = 25.0;

impl Config {
    /// The homeostasis setup in the lab arena (see the module docs).
    pub fn lab() -> Self {
        let mut c = Config::homeostasis();
        for l in &mut c.lamps {
            l.spread = LAB_SPREAD;
        }
        c
    }

    /// The conflict setup in the lab arena (see the module docs).
    pub fn lab_conflict() -> Self {
        let mut c = Config::conflict();
        for l in &mut c.lamps {
            l.spread = LAB_SPREAD;
        }
        debug_assert_eq!(c.setup, Setup::Conflict);
        c
    }
}
