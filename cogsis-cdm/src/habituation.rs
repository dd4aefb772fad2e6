//! Habituation (the published "refractory period"): what makes the flock leave an attractor
//! after dwelling on it.
//!
//! Each agent keeps a divisor D, starting at 0. Each step, if the field at the agent is at
//! least `threshold` then `D = min(D + rise, max)`, else `D = max(D − decay, 0)`. The context
//! multiplier is `ctx_mult / D` while `D ≥ engage`, else `ctx_mult`. The divisor is updated
//! before the multiplier is taken, in the same step.

use crate::scalar::Real;

/// Habituation parameters; `Default` is the reference model.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Habituation<T> {
    /// Field level at or above which the agent habituates (0.3).
    pub threshold: T,
    /// Increase of D per step at or above the threshold (0.0025).
    pub rise: T,
    /// Decrease of D per step below the threshold (0.05).
    pub decay: T,
    /// Upper bound of D (5).
    pub max: T,
    /// D from which the multiplier is divided (1).
    pub engage: T,
}

impl<T: Real> Default for Habituation<T> {
    fn default() -> Self {
        Habituation {
            threshold: T::from_f64(0.3),
            rise: T::from_f64(0.0025),
            decay: T::from_f64(0.05),
            max: T::from_f64(5.0),
            engage: T::ONE,
        }
    }
}

impl<T: Real> Habituation<T> {
    /// The divisor after one step in a field of value `field`.
    #[inline]
    pub fn update(&self, divisor: T, field: T) -> T {
        if field >= self.threshold {
            let d = divisor + self.rise;
            if d > self.max { self.max } else { d }
        } else {
            let d = divisor - self.decay;
            if d < T::ZERO { T::ZERO } else { d }
        }
    }

    /// The effective context multiplier for `divisor`.
    #[inline]
    pub fn multiplier(&self, ctx_mult: T, divisor: T) -> T {
        if divisor >= self.engage {
            ctx_mult / divisor
        } else {
            ctx_mult
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rises_saturates_and_decays() {
        let h = Habituation::<f64>::default();
        assert_eq!(h.update(0.0, 0.3), 0.0025);
        assert_eq!(h.update(0.0, 0.29), 0.0);
        assert_eq!(h.update(4.999, 1.0), 5.0);
        assert_eq!(h.update(1.0, 0.0), 0.95);
        assert_eq!(h.multiplier(185.0, 0.99), 185.0);
        assert_eq!(h.multiplier(185.0, 2.0), 92.5);
        // 400 steps in the field engage the divisor.
        let d = (0..400).fold(0.0, |d, _| h.update(d, 1.0));
        assert!((d - 1.0).abs() < 1e-9);
    }
}
