//! The exact neighbour sums: the fixed point their terms are truncated to (`FixedPoint`),
//! the integer accumulator (`Acc`) and the conversions to and from it.

use crate::config::LatticeConfig;
#[cfg(doc)]
use crate::lanes::Lanes;
use crate::scalar::Real;

/// Exact (order-independent) accumulator for the neighbour sums: integer sums of terms each
/// rounded toward zero to a multiple of 2⁻ᵏ (see [`FixedPoint`]).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Acc {
    pub(super) fg: [i64; 2],
    pub(super) dir: [i64; 2],
    pub(super) count: u32,
}

/// Fraction bits of a heading-sum term (`θ_j + φ_j`, each coordinate within ±2): `TILE`
/// terms of up to 2 · 2²⁴ still fit an `i32` lane.
const HEADING_BITS: i32 = 24;
/// 2⁻²⁴, the heading sums' unit.
pub(super) const HEADING_UNIT: f64 = 1.0 / 16_777_216.0;

/// The fixed point of the neighbour sums. Each term is multiplied by 2ᵏ and truncated toward
/// zero to an `i32`, and the integers are summed exactly, so the sums do not depend on the
/// order the neighbours are visited in (the grid and all-pairs searches, and any permutation
/// of the agents' storage, give bit-identical states). The conversion must be odd, because
/// the all-pairs search gives agent j the negation of agent i's term: it is, as long as no
/// term saturates (NaN, which a σ-norm overflowing to ∞ could give, becomes 0 on both
/// sides). The bound below keeps every finite term in range, and validation keeps `a + b`
/// finite, so no term is infinite.
///
/// A lattice term is bounded by `|φ_α n_ij| ≤ max(a, b) · min(r, 1/√ε)` (|φ| ≤ max(a, b),
/// |n_ij| = |z|/√(1 + ε|z|²) < min(|z|, 1/√ε) and only pairs within r count) and is widened to
/// `i64` on its own, so `k = ⌊log₂(2³¹ (1 − 2⁻¹⁰) / bound)⌋` (within −1000..=40): 28 in the
/// reference model, a quantum of 3.7 × 10⁻⁹ (k is not bounded below: for absurd
/// parameters the terms get coarse, in `f32` down to 0, rather than saturate). Heading
/// terms (each coordinate within ±2) use [`HEADING_BITS`] = 24 so that the all-pairs search
/// can sum `TILE` of them in an `i32` lane. For `f64` flocks these quanta are the precision of the sums.
#[derive(Clone, Copy, Debug)]
pub(super) struct FixedPoint<T> {
    pub(super) force_scale: T,
    pub(super) force_unit: f64,
    pub(super) heading_scale: T,
}

impl<T: Real> FixedPoint<T> {
    pub(super) fn new(lattice: &LatticeConfig<T>) -> Self {
        let (a, b, eps, r) = (
            lattice.a.to_f64(),
            lattice.b.to_f64(),
            lattice.epsilon.to_f64(),
            lattice.r.to_f64(),
        );
        let bound = a.max(b) * r.min(1.0 / eps.sqrt());
        // A margin of 2⁻¹⁰ over the bound absorbs the rounding of the terms themselves; for
        // absurd parameters k goes negative (coarser terms) as far as it must.
        let room = 2_147_483_648.0 * (1.0 - 1.0 / 1024.0) / bound;
        let k = libm::floor(libm::log2(room));
        // 2⁻¹⁰⁰⁰ keeps the unit 2⁻ᵏ finite in f64 (an f32 scale is then 0: no lattice force).
        let k = if k.is_nan() {
            -1000.0
        } else {
            k.clamp(-1000.0, 40.0)
        };
        let scale = libm::exp2(k);
        FixedPoint {
            force_scale: T::from_f64(scale),
            force_unit: 1.0 / scale,
            heading_scale: T::from_f64(libm::exp2(f64::from(HEADING_BITS))),
        }
    }
}

/// `x` (already scaled) truncated toward zero to an `i32` (NaN to 0, saturating), the same
/// as the lanes' [`Lanes::trunc_i32`].
#[inline(always)]
pub(super) fn to_fixed<T: Real>(x: T) -> i32 {
    x.to_f64() as i32
}

/// A fixed-point sum back to `T`: `v · unit`, exact in `f64` while |v| < 2^53 and rounded
/// once to `T`.
#[inline]
pub(super) fn unfix<T: Real>(v: i64, unit: f64) -> T {
    T::from_f64(v as f64 * unit)
}
