//! The `lab` presets: the intended model in the paper's laboratory arena, whose lamps were
//! spot lamps.
//!
//! Calibrated from the lab's facts only (the paper's appendix; DESIGN.md §4.5–4.6), never
//! from its survival tables:
//!
//! - **Arena, robot, time base, needs**: as the reference model — the lab arena is the
//!   224 × 108 cm arena with walls, the internal sensors are the paper's tables (simulated
//!   on the robot, one update per 2.25 s sensor period), the cap is the camera's 29 minutes.
//! - **Where the lamps point**: the reference positions, red (warming) at (0, 98) and blue
//!   (charging) at (224, 58): the published simulation was built to mirror the lab setup,
//!   and they are the only positions the sources give.
//! - **Zone sizes that a spot lamp gives**: the lab's LED lamps on tripods were aimed at
//!   parts of the arena, with each zone at the centre of its lamp's gradient. A spot lamp's
//!   light is modelled as the reference lamp's Gaussian with a narrower spread σ
//!   ([`LAB_SPREAD`]), peak and zone thresholds unchanged (red > 20 warming, blue > 30
//!   charging; conflict red > 10 heating, red > 20 charging), so a zone is the disc of
//!   radius σ √(2 ln(159.6 / threshold)) under its lamp: 29 cm for charging, 33 cm for
//!   warming, 38 cm for heating in the conflict setup (the reference lamps: 91, 102 and
//!   118 cm), cut by the walls.
//! - **Traversal time**: σ is the one free number, fitted so that the `traversal`
//!   experiment (chromotaxis from one lamp to the other's zone) gives the lab's upper
//!   quartile of 45 s: 1,000 replicates per lamp, both directions pooled, give 49.5 s at
//!   σ = 15 cm, 45.5 s at 16 cm, 42.8 s at 17 cm (the reference lamps: about 20 s). The
//!   control threshold 2.5 leaves 54 s, as in the lab.
//!
//! [`Config::lab`] is the homeostasis setup, [`Config::lab_conflict`] the conflict setup
//! (the same arena with the blue lamp removed); both keep the paper's setup in
//! [`Config::setup`], so they run in every experiment of that setup
//! (`experiment homeostasis --config lab.json`) and label their outputs by it.

use super::Config;

/// The spread σ of the lab's spot lamps, cm (the reference lamp's: 50). Fitted to the lab's
/// 45 s upper quartile of the crossing time (see the module docs).
pub const LAB_SPREAD: f64 = 16.0;

impl Config {
    /// The homeostasis setup in the lab arena: spot lamps of spread [`LAB_SPREAD`] at the
    /// reference positions, everything else the reference model's (see the module docs).
    pub fn lab() -> Self {
        spot(Config::homeostasis())
    }

    /// The conflict setup in the lab arena: one red spot lamp of spread [`LAB_SPREAD`] at
    /// (0, 98) that charges and heats (see the module docs).
    pub fn lab_conflict() -> Self {
        spot(Config::conflict())
    }
}

fn spot(mut c: Config) -> Config {
    for l in &mut c.lamps {
        l.spread = LAB_SPREAD;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Setup;

    /// A zone's radius under one lamp: where peak · exp(−r² / 2σ²) = threshold.
    fn radius(peak: f64, threshold: f32) -> f64 {
        LAB_SPREAD * (2.0 * (peak / f64::from(threshold)).ln()).sqrt()
    }

    #[test]
    fn lab_presets_are_the_setups_with_spot_lamps() {
        for (lab, reference, setup) in [
            (Config::lab(), Config::homeostasis(), Setup::Homeostasis),
            (Config::lab_conflict(), Config::conflict(), Setup::Conflict),
        ] {
            lab.validate().unwrap();
            assert_eq!(lab.setup, setup);
            assert_eq!(lab.lamps.len(), reference.lamps.len());
            for (l, r) in lab.lamps.iter().zip(&reference.lamps) {
                assert_eq!(
                    (l.position, &l.channel, l.peak),
                    (r.position, &r.channel, r.peak)
                );
                assert_eq!(l.spread, 16.0);
            }
            let mut same = lab.clone();
            same.lamps.clone_from(&reference.lamps);
            assert_eq!(same, reference, "only the lamps' spread differs");
        }
        let h = Config::lab();
        let r = |i: usize| radius(h.lamps[0].peak, h.needs[i].zone_threshold).round();
        assert_eq!((r(0), radius(159.6, 30.0).round()), (33.0, 29.0));
        let c = Config::lab_conflict();
        assert_eq!(
            radius(c.lamps[0].peak, c.needs[0].zone_threshold).round(),
            38.0
        );
    }
}
