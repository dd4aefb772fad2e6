//! The robot's internal variables in the published model: their update every
//! `update_every` CDM steps (mechanism 3), the charging/cooling flags that update refreshes,
//! the urgencies fed to the flock (mechanism 5) and the failure checks (mechanism 11).
//!
//! The update is the published C++ code's, per need (charge first): the value falls by
//! `fall` and is held at `min`; then, if the light on the need's channel is strictly above
//! its zone threshold, it rises by `rise` and is held at `max`. Values are `f32`, each
//! expression evaluated in `f64` (the C++ `double` literals) and stored as `f32`.

use cogsis_sensors::{FailDirection, Urgency};

use crate::config::Polarity;
use crate::error::{SimError, SimErrorKind};
use crate::models::published::PaperArm;
use crate::models::published::params::NeedParams;

/// The internal variables, temperature then charge, and whether the robot was in each
/// need's zone at the last update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Internals {
    /// Current values, temperature then charge.
    pub values: [f32; 2],
    /// Per need: in its zone at the last update (charging; for temperature, heating or
    /// warming — the published "cooling" flag is its negation).
    pub in_zone: [bool; 2],
}

impl Internals {
    /// Every variable at its start value, no zone.
    pub fn new(needs: &[NeedParams; 2]) -> Self {
        Internals {
            values: [needs[0].start, needs[1].start],
            in_zone: [false; 2],
        }
    }

    /// One update with the light `reading`.
    pub fn update(&mut self, needs: &[NeedParams; 2], reading: &[f64; 3]) {
        for i in [1, 0] {
            let n = &needs[i];
            let mut v = (f64::from(self.values[i]) - n.fall) as f32;
            v = v.max(n.min);
            let lit = reading
                .get(n.zone_channel)
                .is_some_and(|&l| l > f64::from(n.zone_threshold));
            if lit {
                v = ((f64::from(v) + n.rise) as f32).min(n.max);
            }
            self.values[i] = v;
            self.in_zone[i] = lit;
        }
    }

    /// Per need: whether it is being met now (a need to restore in its zone, a need to avoid
    /// out of it), by the flags of the last update.
    pub fn met(&self, needs: &[NeedParams; 2]) -> [bool; 2] {
        [0, 1].map(|i| match needs[i].polarity {
            Polarity::Restore => self.in_zone[i],
            Polarity::Avoid => !self.in_zone[i],
        })
    }

    /// The urgencies of the current values.
    ///
    /// # Errors
    /// A mapping that rejects a value (not for a valid configuration).
    pub fn urgencies(&self, needs: &[NeedParams; 2]) -> Result<[f32; 2], SimError> {
        let u = |i: usize| {
            needs[i].urgency.urgency(self.values[i]).map_err(|e| {
                SimError::new(
                    SimErrorKind::Controller,
                    format!("urgency of need {i}: {e}"),
                )
            })
        };
        Ok([u(0)?, u(1)?])
    }

    /// The first need past its fail point. With `published`, the published code's rule: the
    /// threshold arm fails at or below a "below" fail point (`charge <= 0.1`), the CDM arm
    /// strictly below it; otherwise the configuration's fail points for both arms.
    pub fn failed(&self, needs: &[NeedParams; 2], arm: PaperArm, published: bool) -> Option<usize> {
        (0..2).find(|&i| {
            needs[i].fail.is_some_and(|f| {
                let v = self.values[i];
                match (published, arm, f.direction) {
                    (true, PaperArm::Threshold, FailDirection::Below) => v <= f.value,
                    _ => f.fails(v),
                }
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::models::published::params::Params;

    #[test]
    fn published_charge_fails_on_the_fiftieth_update() {
        let p = Params::new(&Config::conflict()).unwrap();
        let mut s = Internals::new(&p.needs);
        let dark = [0.0; 3];
        let mut updates = 0;
        while s.failed(&p.needs, PaperArm::Cdm, true).is_none() {
            s.update(&p.needs, &dark);
            updates += 1;
            assert!(updates < 100);
        }
        // 5.0 − 49 × 0.1 = 0.1000025 in f32 (alive); the 50th update holds it at 0.01.
        assert_eq!(updates, 50);
        assert_eq!(s.values[1], 0.01);
        // `<` and `<=` fail on the same update.
        let mut t = Internals::new(&p.needs);
        for _ in 0..49 {
            t.update(&p.needs, &dark);
        }
        assert!(t.values[1] > 0.1);
        assert_eq!(t.failed(&p.needs, PaperArm::Threshold, true), None);
        assert_eq!(s.values[0], 10.0);
    }

    #[test]
    fn light_above_threshold_charges_and_heats() {
        let p = Params::new(&Config::conflict()).unwrap();
        let mut s = Internals::new(&p.needs);
        // Red 21 > 20: charging and heating; charge 5 − 0.1 + 0.3; temperature is held at its
        // minimum 10 after the fall (10 − 0.8) and only then rises: 10 + 1.3 = 11.3 (the
        // intended model's single clamp would give 10.5).
        s.update(&p.needs, &[21.0, 0.0, 0.0]);
        assert_eq!(s.values[0], 11.3);
        assert!((s.values[1] - 5.2).abs() < 1e-6);
        assert_eq!(s.in_zone, [true, true]);
        assert_eq!(s.met(&p.needs), [false, true]);
        // Red exactly 20: heating (> 10) but not charging (strict >).
        s.update(&p.needs, &[20.0, 0.0, 0.0]);
        assert_eq!(s.in_zone, [true, false]);
        assert_eq!(s.urgencies(&p.needs).unwrap()[0], 0.0);
        // The conflict charge urgency is max(20 / (2C) − 1, 0): 1 at C = 5.
        let fresh = Internals::new(&p.needs);
        assert_eq!(fresh.urgencies(&p.needs).unwrap(), [0.0, 1.0]);
    }

    #[test]
    fn temperature_fails_at_55_in_conflict_only() {
        let c = Params::new(&Config::conflict()).unwrap();
        let mut s = Internals::new(&c.needs);
        s.values[0] = 55.0;
        assert_eq!(s.failed(&c.needs, PaperArm::Cdm, true), Some(0));
        let h = Params::new(&Config::homeostasis()).unwrap();
        let mut s = Internals::new(&h.needs);
        s.values[0] = 60.0;
        assert_eq!(s.failed(&h.needs, PaperArm::Cdm, true), None);
    }
}
