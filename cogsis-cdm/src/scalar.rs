//! The scalar type of the flock ([`Real`], implemented for `f32` and `f64`) and its 2-D vector
//! ([`Vec2`]).
//!
//! Whatever the build, the maths is the same: transcendental functions are `libm`'s or, for
//! the step's exponential and bump, polynomials of this crate; the square root is correctly
//! rounded (IEEE 754) whether `std`'s intrinsic or `libm`'s; floor and rounding are exact.
//! A flock stepped on a `no_std` robot and the same flock stepped in a `std` simulator give
//! bit-identical states for the same seed, and Cargo feature unification elsewhere in a
//! dependency graph cannot change that.
//!
//! [`Real`] is built on [`num_traits::float::FloatCore`] (re-exported as
//! [`cogsis_cdm::num_traits`](crate::num_traits)): generic code that already writes
//! num-traits bounds can take the flock's scalar as it is, and gets `floor`, `round`, `abs`,
//! `is_finite`, `min`, `max`, `epsilon()`, ... from there. `FloatCore` has no transcendental
//! functions; [`Real`] adds the few the model needs (`sqrt`, `exp`, `cos`, `sin`) from
//! `libm`, so they are the same functions with and without `std`. Everything `FloatCore`
//! supplies is exact (IEEE), so which of its implementations a build ends up with (num-traits'
//! `std` or `libm` one) cannot change a result either. A bound `T: Real + num_traits::Float`
//! makes `x.sqrt()` ambiguous; write `Real::sqrt(x)` there.

use core::fmt;
use core::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_traits::float::FloatCore;

/// A real number type the flock can be computed in: `f32` or `f64`.
///
/// A [`FloatCore`] (num-traits, `no_std`, no transcendental functions: `floor`, `round`,
/// `abs`, `is_finite`, `min`, `max`, ... come from there) with the handful of functions the
/// model needs on top; all of them are `libm`, exact IEEE operations or fixed polynomials, so
/// results do not depend on `std`.
///
/// ```
/// use cogsis_cdm::Real;
/// use cogsis_cdm::num_traits::float::FloatCore;
///
/// // Generic code with the num-traits bound it already has...
/// fn clamp_unit<T: FloatCore>(x: T) -> T {
///     x.max(T::zero()).min(T::one())
/// }
/// // ...takes the flock's scalar as it is.
/// fn spread<T: Real>(a: T, b: T) -> T {
///     clamp_unit((a - b).abs()) + Real::sqrt(T::ONE)
/// }
/// assert_eq!(spread(0.25f32, 1.0), 1.75);
/// ```
pub trait Real:
    FloatCore
    + Default
    + fmt::Debug
    + fmt::Display
    + Send
    + Sync
    + 'static
    + AddAssign
    + SubAssign
    + MulAssign
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// The most negative argument whose exponential is still a normal number of this type
    /// (about −87.3 for `f32`, −708.4 for `f64`). Gaussian terms with a more negative exponent
    /// are flushed to zero: they are below `1.2e-38` (f32) times the attractor's peak, and
    /// subnormal arithmetic would make far-away agents hundreds of times slower.
    const EXP_MIN_NORMAL: Self;
    /// The nearest value to `v` (rounds for `f32`).
    fn from_f64(v: f64) -> Self;
    /// `v`, widened or kept.
    fn from_f32(v: f32) -> Self;
    /// The value as `f64` (exact).
    fn to_f64(self) -> f64;
    /// The value as `f32` (rounds for `f64`).
    fn to_f32(self) -> f32;
    /// Square root.
    fn sqrt(self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Cosine (radians).
    fn cos(self) -> Self;
    /// Sine (radians).
    fn sin(self) -> Self;
    /// Largest integer not above `self`, exact and branch-free (the same value as
    /// [`FloatCore::floor`] for every input): the step's own.
    #[doc(hidden)]
    fn floor_exact(self) -> Self;
    /// e^self as the step's hot loops evaluate it: straight-line code, deterministic (plain
    /// IEEE operations, no fused multiply-add) and identical with and without `std` and in
    /// the SIMD lanes. For `f32` a Cephes-style reduction and degree-6 polynomial, within
    /// 2 ulp of the correctly rounded value on `[−87.33, 88]` (tested against `libm`); the
    /// argument is clamped to that range first (the result stays a normal number; the
    /// caller flushes tiny Gaussian terms, see [`EXP_MIN_NORMAL`](Self::EXP_MIN_NORMAL)),
    /// and NaN is not an input. The default (used for `f64`) is [`exp`](Self::exp).
    #[inline]
    fn exp_fast(self) -> Self {
        self.exp()
    }
    /// 2^(mantissa bits): from here on every value is an integer, and below it
    /// `(|x| + M) − M` rounds `|x|` to one, ties to even.
    #[doc(hidden)]
    const ROUND_MAGIC: Self;
    /// Nearest integer, ties to even, branch-free: `(|x| + M) − M` with the sign of `x`
    /// put back ([`ROUND_MAGIC`](Self::ROUND_MAGIC) = M); values of at least M and NaN are
    /// returned as they are. The step's lattice sampling, the same in the lanes.
    #[inline]
    fn round_even(self) -> Self {
        let m = Self::ROUND_MAGIC;
        let a = FloatCore::abs(self);
        let r = (a + m) - m;
        let r = if self < Self::ZERO { Self::ZERO - r } else { r };
        if a < m { r } else { self }
    }
    /// The step's lane type ([`LANES`](crate::lanes::LANES) values evaluated together);
    /// internal.
    #[doc(hidden)]
    type Lanes: crate::lanes::Lanes<Self>;
    /// A narrower pack for a few values (at most [`LANES`](crate::lanes::LANES); for `f32`
    /// four lanes in one SSE2/NEON register), lane for lane the same operations as
    /// [`Lanes`](Self::Lanes); internal.
    #[doc(hidden)]
    type Few: crate::lanes::Pack<Self>;
    /// `e^{−x} − e^{x}` (= −2 sinh x) for `|x| ≤ 1` by the Taylor polynomial of sinh (degree 11
    /// in `f32`, 17 in `f64`: truncation below 2 × 10⁻¹⁰ and 10⁻¹⁷ relative): the central
    /// difference's factor `A − 1/A` without exponentials or a division.
    #[doc(hidden)]
    #[inline]
    fn neg_two_sinh(x: Self) -> Self {
        let z = x * x;
        let c = |k: f64| Self::from_f64(k);
        // sinh x = x (1 + z/3! + z²/5! + ... + z⁸/17!), z = x².
        let p = c(1.0 / 355_687_428_096_000.0);
        let p = p * z + c(1.0 / 1_307_674_368_000.0);
        let p = p * z + c(1.0 / 6_227_020_800.0);
        let p = p * z + c(1.0 / 39_916_800.0);
        let p = p * z + c(1.0 / 362_880.0);
        let p = p * z + c(1.0 / 5_040.0);
        let p = p * z + c(1.0 / 120.0);
        let p = p * z + c(1.0 / 6.0);
        let p = p * z + Self::ONE;
        c(-2.0) * (x * p)
    }
    /// The lattice bump inside its band, `½[1 + cos(π t)]` for `t ∈ [0, 1]`, evaluated as
    /// `½[1 − sin(π (t − ½))]` by the sine's Taylor polynomial (degree 21 in `f64`, degree 13
    /// in `f32`: truncation errors below 1.2 × 10⁻¹⁸ and 6.6 × 10⁻¹⁰): no range reduction, no
    /// call, no branch. (The default widens to `f64`.)
    #[inline]
    fn bump_band(t: Self) -> Self {
        Self::from_f64(bump_band_f64(t.to_f64()))
    }
}

macro_rules! impl_real {
    ($t:ty, $int:ty, $int_limit:expr, $min:expr, $sqrt:path, $exp:path, $cos:path, $sin:path, $band:path, $lanes:ty, $few:ty, { $($extra:tt)* }) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const EXP_MIN_NORMAL: Self = $min;
            const ROUND_MAGIC: Self = $int_limit;
            #[inline]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline]
            fn from_f32(v: f32) -> Self {
                v as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn to_f32(self) -> f32 {
                self as f32
            }
            #[inline]
            fn sqrt(self) -> Self {
                // Correctly rounded by IEEE 754 either way: `std`'s is an LLVM intrinsic that
                // loops vectorise (`sqrtps`), `libm`'s is inline assembly they cannot.
                #[cfg(feature = "std")]
                {
                    <$t>::sqrt(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    $sqrt(self)
                }
            }
            #[inline]
            fn exp(self) -> Self {
                $exp(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline]
            fn floor_exact(self) -> Self {
                // Exact and branch-free (a loop over agents vectorises it); identical to
                // `libm`'s floor for every input, signed zeros and NaN included.
                let t = self.trunc_small();
                let f = if t > self { t - 1.0 } else { t };
                if <$t>::abs(self) < $int_limit { f.copysign(self) } else { self }
            }
            #[inline]
            fn bump_band(t: Self) -> Self {
                $band(t)
            }
            type Lanes = $lanes;
            type Few = $few;
            $($extra)*
        }

        impl TruncSmall for $t {
            /// Truncation toward zero for `|self| <` the type's integer limit (exact there;
            /// the caller keeps `self` beyond it).
            #[inline]
            fn trunc_small(self) -> Self {
                (self as $int) as $t
            }
        }
    };
}

/// Truncation through an integer conversion (internal to `floor_exact`).
trait TruncSmall {
    fn trunc_small(self) -> Self;
}

impl_real!(
    f32,
    i32,
    8_388_608.0, // 2^23: from here on every f32 is an integer
    -87.33,
    libm::sqrtf,
    libm::expf,
    libm::cosf,
    libm::sinf,
    bump_band_f32,
    crate::lanes::F32x8,
    crate::lanes::F32x4,
    {
        #[inline]
        fn exp_fast(self) -> Self {
            exp_f32(self)
        }
        #[inline]
        fn neg_two_sinh(x: Self) -> Self {
            neg_two_sinh_f32(x)
        }
    }
);
impl_real!(
    f64,
    i64,
    4_503_599_627_370_496.0, // 2^52
    -708.39,
    libm::sqrt,
    libm::exp,
    libm::cos,
    libm::sin,
    bump_band_f64,
    crate::lanes::Arr<f64>,
    crate::lanes::Arr<f64>,
    {}
);

/// Constants of the `f32` exponential (shared by the scalar and the lane versions).
pub(crate) mod exp32 {
    pub(crate) const LOG2E: f32 = core::f32::consts::LOG2_E;
    /// ln 2 split so that n · LN2_HI is exact for |n| < 2^9.
    pub(crate) const LN2_HI: f32 = 0.693_359_4;
    pub(crate) const LN2_LO: f32 = -2.121_944_4e-4;
    pub(crate) const P: [f32; 6] = [
        1.987_569_1e-4,
        1.398_2e-3,
        8.333_452e-3,
        4.166_579_6e-2,
        1.666_666_5e-1,
        0.5,
    ];
    /// 1.5 · 2^23: adding it rounds to an integer held in the low mantissa bits.
    pub(crate) const ROUND: f32 = 12_582_912.0;
    /// Argument range kept: e^88 is finite, and from the smallest normal's exponent −87.33
    /// down the result is flushed to 0 anyway. Clamping there (rather than lower) keeps
    /// `y · 2^n` a normal number in the lanes that are discarded: a subnormal product costs
    /// a microcode assist of a hundred cycles or more.
    pub(crate) const HI: f32 = 88.0;
    pub(crate) const LO: f32 = -87.33;
}

/// Coefficients of the `f32` bump polynomial: 1/(2k+1)! for k = 1..=6, alternating signs.
pub(crate) mod band32 {
    pub(crate) const C: [f32; 6] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5_040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
    ];
}

/// e^x in `f32` without branches (Cephes `expf`: x = n ln 2 + r, |r| ≤ ½ ln 2, degree-6
/// polynomial for e^r, then the exponent bits of 2^n). The lane version
/// (`Lanes::exp_fast`) is the same sequence of operations.
#[inline(always)]
fn exp_f32(x: f32) -> f32 {
    use exp32::*;
    // As the lanes' min/max instructions: `a < b ? a : b`, `a > b ? a : b`.
    let c = if x < HI { x } else { HI };
    let c = if c > LO { c } else { LO };
    let t = c * LOG2E + ROUND;
    let n = t - ROUND;
    let bits = t.to_bits().wrapping_sub(ROUND.to_bits()).wrapping_add(127);
    let scale = f32::from_bits(bits << 23);
    let r = c - n * LN2_HI - n * LN2_LO;
    let z = r * r;
    let p = ((((P[0] * r + P[1]) * r + P[2]) * r + P[3]) * r + P[4]) * r + P[5];
    let y = p * z + r + 1.0;
    y * scale
}

/// [`Real::neg_two_sinh`] for `f32` (the lane version is the same sequence of operations).
#[inline(always)]
fn neg_two_sinh_f32(x: f32) -> f32 {
    use sinh32::C;
    let z = x * x;
    let p = ((((C[0] * z + C[1]) * z + C[2]) * z + C[3]) * z + C[4]) * z + 1.0;
    -2.0 * (x * p)
}

/// Coefficients of the `f32` sinh polynomial: 1/11!, 1/9!, ..., 1/3!.
pub(crate) mod sinh32 {
    pub(crate) const C: [f32; 5] = [
        1.0 / 39_916_800.0,
        1.0 / 362_880.0,
        1.0 / 5_040.0,
        1.0 / 120.0,
        1.0 / 6.0,
    ];
}

/// [`Real::bump_band`] for `f64`.
#[inline(always)]
fn bump_band_f64(t: f64) -> f64 {
    // 1/(2k+1)! for k = 1..=10, alternating signs.
    const C: [f64; 10] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5_040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
        -1.0 / 121_645_100_408_832_000.0,
        1.0 / 51_090_942_171_709_440_000.0,
    ];
    let u = core::f64::consts::PI * (t - 0.5);
    // Estrin's scheme (same polynomial as Horner's, a third of its dependency chain).
    let x = u * u;
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let q0 = C[0] + C[1] * x;
    let q1 = C[2] + C[3] * x;
    let q2 = C[4] + C[5] * x;
    let q3 = C[6] + C[7] * x;
    let q4 = C[8] + C[9] * x;
    let p = (q0 + q1 * x2) + (q2 + q3 * x2) * x4 + q4 * x8;
    0.5 * (1.0 - (u + u * x * p))
}

/// [`Real::bump_band`] for `f32` (the lane version is the same sequence of operations).
#[inline(always)]
fn bump_band_f32(t: f32) -> f32 {
    use band32::C;
    let u = core::f32::consts::PI * (t - 0.5);
    let x = u * u;
    let x2 = x * x;
    let p = (C[0] + C[1] * x) + (C[2] + C[3] * x) * x2 + (C[4] + C[5] * x) * (x2 * x2);
    0.5 * (1.0 - (u + u * x * p))
}

/// A 2-D vector or point of the flock's world. Converts from `[T; 2]`, and to and from
/// `nalgebra::Vector2` with the `nalgebra` feature.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Vec2<T> {
    /// x (east).
    pub x: T,
    /// y (north).
    pub y: T,
}

impl<T: Real> Vec2<T> {
    /// The zero vector.
    pub const ZERO: Self = Vec2 {
        x: T::ZERO,
        y: T::ZERO,
    };

    /// `(x, y)`.
    #[inline]
    pub const fn new(x: T, y: T) -> Self {
        Vec2 { x, y }
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y
    }

    /// z-component of the cross product (positive when `o` is counter-clockwise of `self`).
    #[inline]
    pub fn cross(self, o: Self) -> T {
        self.x * o.y - self.y * o.x
    }

    /// Squared length.
    #[inline]
    pub fn norm_sq(self) -> T {
        self.dot(self)
    }

    /// Length.
    #[inline]
    pub fn norm(self) -> T {
        self.norm_sq().sqrt()
    }

    /// Both components finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// The unit vector along `self`, or `None` for a zero or non-finite vector.
    #[inline]
    pub fn normalized(self) -> Option<Self> {
        let n = self.norm();
        if n > T::ZERO && n.is_finite() {
            Some(Vec2::new(self.x / n, self.y / n))
        } else {
            None
        }
    }
}

impl<T: Real> Add for Vec2<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl<T: Real> Sub for Vec2<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl<T: Real> Mul<T> for Vec2<T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Vec2::new(self.x * k, self.y * k)
    }
}

impl<T: Real> Neg for Vec2<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Vec2::new(-self.x, -self.y)
    }
}

impl<T: Real> AddAssign for Vec2<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        self.x += o.x;
        self.y += o.y;
    }
}

impl<T: Real> SubAssign for Vec2<T> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        self.x -= o.x;
        self.y -= o.y;
    }
}

#[cfg(feature = "nalgebra")]
#[cfg_attr(docsrs, doc(cfg(feature = "nalgebra")))]
impl<T: Real + nalgebra::Scalar> From<Vec2<T>> for nalgebra::Vector2<T> {
    fn from(v: Vec2<T>) -> Self {
        nalgebra::Vector2::new(v.x, v.y)
    }
}

#[cfg(feature = "nalgebra")]
#[cfg_attr(docsrs, doc(cfg(feature = "nalgebra")))]
impl<T: Real + nalgebra::Scalar> From<nalgebra::Vector2<T>> for Vec2<T> {
    fn from(v: nalgebra::Vector2<T>) -> Self {
        Vec2::new(v.x, v.y)
    }
}

impl<T: Real> From<[T; 2]> for Vec2<T> {
    fn from(v: [T; 2]) -> Self {
        Vec2::new(v[0], v[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_exp_is_within_two_ulp_of_libm() {
        let ulps = |a: f32, b: f32| (a.to_bits() as i64 - b.to_bits() as i64).abs();
        let mut worst = 0;
        let n = 2_000_000;
        for k in 0..=n {
            let x = -87.33 + (88.0 + 87.33) * (k as f64 / n as f64);
            let x = x as f32;
            let (got, want) = (x.exp_fast(), libm::expf(x));
            assert!(got.is_normal(), "{x}");
            worst = worst.max(ulps(got, want));
        }
        assert!(worst <= 2, "worst {worst} ulp");
        // Clamped outside the range, never subnormal or infinite.
        assert_eq!((-1000.0f32).exp_fast(), (-87.33f32).exp_fast());
        assert!((1000.0f32).exp_fast().is_finite());
        assert_eq!(0.0f64.exp_fast(), 1.0);
    }

    #[test]
    fn exact_floor_round_and_round_even() {
        for x in [
            -2.5f32,
            -1.5,
            -0.5,
            -0.3,
            -0.0,
            0.0,
            0.3,
            0.5,
            1.5,
            2.5,
            1e7,
            -8_388_609.0,
            3.0e9,
        ] {
            assert_eq!(x.floor_exact().to_bits(), libm::floorf(x).to_bits(), "{x}");
            assert_eq!(
                FloatCore::floor(x).to_bits(),
                libm::floorf(x).to_bits(),
                "{x}"
            );
            assert_eq!(
                FloatCore::round(x).to_bits(),
                libm::roundf(x).to_bits(),
                "{x}"
            );
        }
        assert_eq!(4_194_304.5f32.round_even(), 4_194_304.0);
        assert_eq!(8_388_607.5f32.round_even(), 8_388_608.0);
        assert_eq!((-6_291_456.5f32).round_even(), -6_291_456.0);
        for (x, r) in [
            (-2.5f32, -2.0),
            (-1.5, -2.0),
            (0.5, 0.0),
            (1.5, 2.0),
            (2.5, 2.0),
            (2.6, 3.0),
        ] {
            assert_eq!(x.round_even(), r, "{x}");
        }
        assert!(f32::NAN.floor_exact().is_nan() && f64::NAN.round_even().is_nan());
        assert_eq!((-0.5f64).floor_exact(), -1.0);
    }

    #[test]
    fn vector_ops() {
        let a = Vec2::new(3.0f64, 4.0);
        assert_eq!(a.norm(), 5.0);
        assert_eq!(a.dot(Vec2::new(1.0, 0.0)), 3.0);
        assert_eq!(Vec2::new(1.0f32, 0.0).cross(Vec2::new(0.0, 1.0)), 1.0);
        assert_eq!(a.normalized(), Some(Vec2::new(0.6, 0.8)));
        assert_eq!(Vec2::<f32>::ZERO.normalized(), None);
        #[cfg(feature = "nalgebra")]
        {
            let v: nalgebra::Vector2<f64> = a.into();
            assert_eq!(Vec2::from(v), a);
        }
        assert_eq!(Vec2::from([3.0, 4.0]), a);
        assert_eq!(f32::from_f64(0.5).round(), 1.0);
        assert_eq!((-0.5f64).round(), -1.0);
        assert!(f32::EXP_MIN_NORMAL.exp() >= f32::MIN_POSITIVE);
        assert!((f32::EXP_MIN_NORMAL - 0.1).exp() < f32::MIN_POSITIVE);
        assert!(f64::EXP_MIN_NORMAL.exp() >= f64::MIN_POSITIVE);
        assert!((f64::EXP_MIN_NORMAL - 0.1).exp() < f64::MIN_POSITIVE);
    }
}
