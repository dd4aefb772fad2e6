//! The Olfati-Saber (2006) lattice force, algorithm 1 without the velocity-consensus term:
//! `f_g = Σ_{j∈N_i} φ_α(‖q_j − q_i‖_σ) n_ij`.
//!
//! - σ-norm `‖z‖_σ = (√(1 + ε‖z‖²) − 1)/ε` and `n_ij = (q_j − q_i)/√(1 + ε‖q_j − q_i‖²)`
//!   (the two share one square root);
//! - bump `ρ_h(z)` = 1 on `[0, h)`, `½[1 + cos(π (z − h)/(1 − h))]` on `[h, 1]`, 0 beyond (the
//!   cosine is evaluated only inside the band);
//! - `φ(z) = ½[(a + b) σ₁(z + c) + (a − b)]`, `σ₁(z) = z/√(1 + z²)`, `c = |a − b|/√(4ab)`;
//! - `φ_α(z) = ρ_h(z / r_α) φ(z − d_α)`, `r_α = ‖r‖_σ`, `d_α = ‖d‖_σ`.

use crate::lanes::Pack;
use crate::scalar::{Real, Vec2};

/// σ-norm of a vector whose squared length is `z_sq`.
#[inline]
pub fn sigma_norm<T: Real>(z_sq: T, epsilon: T) -> T {
    ((T::ONE + epsilon * z_sq).sqrt() - T::ONE) / epsilon
}

/// The bump function ρ_h.
///
/// Inside the band `[h, 1]`, `½[1 + cos(π t)]` with `t = (z − h)/(1 − h)` is evaluated as
/// `½[1 − sin(u)]`, `u = π (t − ½) ∈ [−π/2, π/2]`, with the Taylor polynomial of the sine
/// ([`Real::bump_band`]: degree 21 in `f64`, 13 in `f32`, truncation error far below the
/// type's rounding): no range reduction, no libm call, in the one place the step needs a
/// trigonometric function.
#[inline]
pub fn bump<T: Real>(z: T, h: T) -> T {
    if z >= h && z <= T::ONE {
        bump_band((z - h) / (T::ONE - h))
    } else {
        bump_outside(z, h)
    }
}

/// ρ_h outside the band `[h, 1]`.
#[inline]
fn bump_outside<T: Real>(z: T, h: T) -> T {
    // Negative z (never a σ-norm) takes the [0, h) branch.
    if z < h { T::ONE } else { T::ZERO }
}

/// ρ_h inside the band at `t = (z − h)/(1 − h) ∈ [0, 1]` ([`Real::bump_band`]).
#[inline]
fn bump_band<T: Real>(t: T) -> T {
    T::bump_band(t)
}

/// The uneven sigmoid φ with parameters `a`, `b` (`0 < a ≤ b`) and `c = |a − b|/√(4ab)`.
#[inline]
pub fn phi<T: Real>(z: T, a: T, b: T, c: T) -> T {
    let s = z + c;
    let sigma1 = s / (T::ONE + s * s).sqrt();
    T::from_f64(0.5) * ((a + b) * sigma1 + (a - b))
}

/// Precomputed lattice-force parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LatticeForce<T> {
    epsilon: T,
    c: T,
    h: T,
    r_alpha: T,
    d_alpha: T,
    inv_r_alpha: T,
    /// `1/ε`.
    inv_epsilon: T,
    /// `1/(1 − h)`, the bump band's scale.
    inv_band: T,
    /// `r²`: pairs farther than the interaction range `r` contribute nothing.
    r_sq: T,
    /// `½(a + b)` and `½(a − b)`.
    half_apb: T,
    half_amb: T,
}

impl<T: Real> LatticeForce<T> {
    /// From the model parameters ε, a, b, d (desired spacing), r (interaction range), h.
    /// The caller validates them (see [`LatticeConfig`](crate::config::LatticeConfig)).
    pub fn new(epsilon: T, a: T, b: T, d: T, r: T, h: T) -> Self {
        let c = (a - b).abs() / (T::from_f64(4.0) * a * b).sqrt();
        let r_alpha = sigma_norm(r * r, epsilon);
        LatticeForce {
            epsilon,
            c,
            h,
            r_alpha,
            d_alpha: sigma_norm(d * d, epsilon),
            inv_r_alpha: T::ONE / r_alpha,
            inv_epsilon: T::ONE / epsilon,
            inv_band: T::ONE / (T::ONE - h),
            r_sq: r * r,
            half_apb: T::from_f64(0.5) * (a + b),
            half_amb: T::from_f64(0.5) * (a - b),
        }
    }

    /// `r_α = ‖r‖_σ`.
    pub fn r_alpha(&self) -> T {
        self.r_alpha
    }

    /// `d_α = ‖d‖_σ`.
    pub fn d_alpha(&self) -> T {
        self.d_alpha
    }

    /// The action function φ_α at σ-distance `z`.
    #[inline]
    pub fn phi_alpha(&self, z: T) -> T {
        let s = z - self.d_alpha + self.c;
        let sigma1 = s / (T::ONE + s * s).sqrt();
        // ½[(a + b) σ₁ + (a − b)], the halves precomputed (exact: ½ is a power of two).
        bump(z * self.inv_r_alpha, self.h) * (self.half_apb * sigma1 + self.half_amb)
    }

    /// `r²`, the squared interaction range: pairs farther apart feel no lattice force.
    #[inline]
    pub fn range_sq(&self) -> T {
        self.r_sq
    }

    /// The force on agent i from a neighbour at offset `z = q_j − q_i`:
    /// `φ_α(‖z‖_σ) n_ij`. Zero (without evaluating anything) beyond the range r.
    #[inline]
    pub fn pair_force(&self, z: Vec2<T>) -> Vec2<T> {
        if z.norm_sq() > self.r_sq {
            return Vec2::ZERO;
        }
        let (x, y) = self.pair_term(z.x, z.y);
        Vec2::new(x, y)
    }

    /// [`pair_force`](Self::pair_force) for an offset within the range r, as straight-line
    /// code (the bump's cases are selects) so that a loop over pairs vectorises; the step
    /// evaluates every pair through this one function, so lanes and single pairs agree bit
    /// for bit. Beyond r the value is meaningless (the caller masks it).
    ///
    /// With `s = √(1 + ε‖z‖²)`: `‖z‖_σ = (s − 1)/ε`, `n_ij = z/s` and, with
    /// `x = ‖z‖_σ − d_α + c` and `q = √(1 + x²)`, `φ = ½[(a + b) x/q + (a − b)]`, so the
    /// force is `z · ρ_h · ½[(a + b) x + (a − b) q] / (q s)`: two square roots, one division.
    #[inline(always)]
    pub(crate) fn pair_term(&self, zx: T, zy: T) -> (T, T) {
        let z_sq = zx * zx + zy * zy;
        let s = (T::ONE + self.epsilon * z_sq).sqrt();
        // `· 1/ε` for `/ ε`: identical for the reference ε = 0.5 (a power of two).
        let zs = (s - T::ONE) * self.inv_epsilon;
        let zr = zs * self.inv_r_alpha;
        let t = (zr - self.h) * self.inv_band;
        // Clamped to [0, 1] as the lanes' max/min instructions do (`a > b ? a : b`).
        let t = if t > T::ZERO { t } else { T::ZERO };
        let t = if t < T::ONE { t } else { T::ONE };
        let band = T::bump_band(t);
        let rho = if zr < self.h {
            T::ONE
        } else if zr <= T::ONE {
            band
        } else {
            T::ZERO
        };
        let x = zs - self.d_alpha + self.c;
        let q = (T::ONE + x * x).sqrt();
        // For a = b (the reference model) φ has no constant term; skipping `0 · q` changes
        // at most the sign of a zero weight, never a fixed-point term.
        let num = if self.half_amb == T::ZERO {
            self.half_apb * x
        } else {
            self.half_apb * x + self.half_amb * q
        };
        let w = rho * num / (q * s);
        (zx * w, zy * w)
    }

    /// [`pair_term`](Self::pair_term) for [`LANES`](crate::lanes::LANES) offsets at once:
    /// the same operations in the same order, so each lane is bit-identical to it.
    #[inline(always)]
    pub(crate) fn pair_term_lanes<P: Pack<T>>(&self, zx: P, zy: P) -> (P, P) {
        if self.is_even() {
            self.pair_term_lanes_as::<P, true>(zx, zy)
        } else {
            self.pair_term_lanes_as::<P, false>(zx, zy)
        }
    }

    /// Whether `a = b` (the reference model): φ has no constant term.
    #[inline(always)]
    pub(crate) fn is_even(&self) -> bool {
        self.half_amb == T::ZERO
    }

    /// [`pair_term_lanes`](Self::pair_term_lanes) for a lattice with `is_even() == EVEN`
    /// (so that a loop over packs need not test it in every iteration).
    #[inline(always)]
    pub(crate) fn pair_term_lanes_as<P: Pack<T>, const EVEN: bool>(&self, zx: P, zy: P) -> (P, P) {
        let v = P::splat;
        let one = v(T::ONE);
        let zero = v(T::ZERO);
        let z_sq = zx * zx + zy * zy;
        let s = (one + v(self.epsilon) * z_sq).sqrt();
        let zs = (s - one) * v(self.inv_epsilon);
        let zr = zs * v(self.inv_r_alpha);
        let t = (zr - v(self.h)) * v(self.inv_band);
        let t = t.max_fast(zero).min_fast(one);
        let band = t.bump_band();
        let rho = P::select(zr.lt(v(self.h)), one, P::select(zr.le(one), band, zero));
        let x = zs - v(self.d_alpha) + v(self.c);
        let q = (one + x * x).sqrt();
        let num = if EVEN {
            v(self.half_apb) * x
        } else {
            v(self.half_apb) * x + v(self.half_amb) * q
        };
        let w = rho * num / (q * s);
        (zx * w, zy * w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> LatticeForce<f64> {
        LatticeForce::new(0.5, 5.0, 5.0, 2.5, 3.0, 0.5)
    }

    #[test]
    fn sigma_norm_by_hand() {
        // ε = 0.5, |z| = 2: (√(1 + 0.5·4) − 1)/0.5 = 2(√3 − 1).
        assert!((sigma_norm(4.0, 0.5) - 2.0 * (3.0f64.sqrt() - 1.0)).abs() < 1e-15);
        assert_eq!(sigma_norm(0.0, 0.5), 0.0);
        let l = reference();
        assert!((l.r_alpha() - 2.0 * (5.5f64.sqrt() - 1.0)).abs() < 1e-15);
        assert!((l.d_alpha() - 2.0 * (4.125f64.sqrt() - 1.0)).abs() < 1e-15);
        assert!((sigma_norm(4.0f32, 0.5) - 1.464_101_6).abs() < 1e-6);
    }

    #[test]
    fn bump_by_hand() {
        assert_eq!(bump(0.0, 0.5), 1.0);
        assert_eq!(bump(0.49, 0.5), 1.0);
        assert!((bump(0.5f64, 0.5) - 1.0).abs() < 1e-15);
        // Halfway through the band: ½(1 + cos(π/2)) = ½.
        assert!((bump(0.75f64, 0.5) - 0.5).abs() < 1e-15);
        assert!(bump(1.0f64, 0.5).abs() < 1e-15);
        assert_eq!(bump(1.01, 0.5), 0.0);
        // cos(π/4) at a quarter.
        let q = 0.5 * (1.0 + (core::f64::consts::FRAC_PI_4).cos());
        assert!((bump(0.625, 0.5) - q).abs() < 1e-15);
    }

    #[test]
    fn band_sine_matches_libm() {
        for k in 0..=1000 {
            let u = -core::f64::consts::FRAC_PI_2 + core::f64::consts::PI * k as f64 / 1000.0;
            let t = u / core::f64::consts::PI + 0.5;
            let want = 0.5 * (1.0 - u.sin());
            assert!((f64::bump_band(t) - want).abs() < 4e-16, "u = {u}");
            assert!(
                (f32::bump_band(t as f32) - want as f32).abs() <= 2.0 * f32::EPSILON,
                "u = {u}"
            );
        }
        for k in 0..=100 {
            let z = 0.5 + 0.5 * k as f64 / 100.0;
            let want = 0.5 * (1.0 + (core::f64::consts::PI * (z - 0.5) / 0.5).cos());
            assert!((bump(z, 0.5) - want).abs() < 4e-16);
            assert!((bump(z as f32, 0.5) - want as f32).abs() <= f32::EPSILON);
        }
    }

    #[test]
    fn phi_alpha_shape() {
        let l = reference();
        // a = b: c = 0 and φ(z) = 5 z/√(1+z²).
        assert_eq!(phi(0.0, 5.0, 5.0, 0.0), 0.0);
        assert!((phi(1.0, 5.0, 5.0, 0.0) - 5.0 / 2.0f64.sqrt()).abs() < 1e-15);
        assert_eq!(l.phi_alpha(l.d_alpha()), 0.0);
        assert!(l.phi_alpha(0.5 * l.d_alpha()) < 0.0, "repulsive below d_α");
        assert!(l.phi_alpha(1.1 * l.d_alpha()) > 0.0, "attractive above d_α");
        assert_eq!(l.phi_alpha(l.r_alpha() * 1.0001), 0.0, "zero past r_α");
        // By hand at z = 1 (< h r_α, so ρ = 1): 5 (1 − d_α)/√(1 + (1 − d_α)²).
        let x = 1.0 - l.d_alpha();
        assert!((l.phi_alpha(1.0) - 5.0 * x / (1.0 + x * x).sqrt()).abs() < 1e-14);
        // Pair force: a neighbour 1 unit east is pushed away (force on i points west).
        let f = l.pair_force(Vec2::new(1.0, 0.0));
        assert!(f.x < 0.0 && f.y == 0.0);
        let far = l.pair_force(Vec2::new(2.9, 0.0));
        assert!(far.x > 0.0, "attractive between d and r");
        assert_eq!(l.pair_force(Vec2::new(3.01, 0.0)), Vec2::ZERO);
        // The spacing d = 2.5 is the equilibrium.
        assert!(l.pair_force(Vec2::new(0.0, 2.5)).norm() < 1e-12);
    }
}
