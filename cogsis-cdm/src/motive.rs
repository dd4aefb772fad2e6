//! The motive force: virtual goals projected ahead of every agent.
//!
//! Each step an agent with neighbours takes as its average heading φ_i the circular mean of
//! its neighbours' headings and of their previous average headings (all unit vectors,
//! summed and normalised: no angles, no trigonometry). On the first step and every
//! `update_every` steps the virtual goal is re-projected: `G_i = q_i + distance · φ_i`, and
//! held in between. The force is `f_γ = c1 (q_i − G_i)` (`c1 = −1`: a pull toward the goal).
//!
//! The goal is tracked as the displacement `G_i − q_i`, reduced by the agent's own motion each
//! step: the pull is the straight vector to the goal even when the agent wraps across the
//! world's seam (the published code took the raw coordinate difference).

use crate::scalar::{Real, Vec2};

/// Motive parameters; `Default` is the reference model.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Motive<T> {
    /// Projection distance d of the virtual goal (30).
    pub distance: T,
    /// Goal update period G_update in steps (25, at least 1).
    pub update_every: u32,
    /// Gain c1 of `f_γ = c1 (q_i − G_i)` (−1).
    pub c1: T,
}

impl<T: Real> Default for Motive<T> {
    fn default() -> Self {
        Motive {
            distance: T::from_f64(30.0),
            update_every: 25,
            c1: -T::ONE,
        }
    }
}

/// The circular mean of a sum of unit vectors: the sum normalised, or `None` when it cancels.
#[inline]
pub fn circular_mean<T: Real>(sum: Vec2<T>) -> Option<Vec2<T>> {
    sum.normalized()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_mean_of_headings() {
        let e = Vec2::new(1.0f64, 0.0);
        let n = Vec2::new(0.0, 1.0);
        let m = circular_mean(e + n).unwrap();
        let h = core::f64::consts::FRAC_1_SQRT_2;
        assert!((m.x - h).abs() < 1e-15 && (m.y - h).abs() < 1e-15);
        assert_eq!(circular_mean(e + (-e)), None);
        // Across ±180°: the mean of 170° and −170° points west, not east.
        let a = 170f64.to_radians();
        let s = Vec2::new(a.cos(), a.sin()) + Vec2::new(a.cos(), -a.sin());
        assert!(circular_mean(s).unwrap().x < -0.99);
    }
}
