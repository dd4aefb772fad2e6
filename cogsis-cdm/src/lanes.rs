//! Lanes: eight values of the flock's scalar evaluated together, for the step's hot loops.
//!
//! The step updates agents and evaluates pair forces [`LANES`] at a time in straight-line
//! code: every case of the model is computed and the right one selected per lane. (The
//! context samples of at most four agents use a four-lane pack, `F32x4`, each half of an
//! `F32x8` lane for lane.) For `f32`
//! the lanes are [`wide::f32x8`] (SSE2/AVX on x86-64, NEON on aarch64, simd128 on wasm, plain
//! arrays elsewhere); for `f64` they are plain arrays ([`Arr`]), which the compiler may or
//! may not vectorise. Every operation is an exact IEEE operation (or, for
//! `Lanes::exp_fast` and `Lanes::bump_band`, the same sequence of them as the scalar
//! [`Real::exp_fast`] and [`Real::bump_band`]), never a fused multiply-add or an
//! approximate reciprocal, so a lane gives bit for bit what the scalar code gives, on every
//! target and with or without `std`, for every input the step produces (tested on the
//! host; NaN never reaches the lanes, and `min_fast`/`max_fast` treat it differently on x86,
//! NEON and wasm).

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};

use crate::scalar::Real;

/// Values per lane group.
pub const LANES: usize = 8;

/// A pack of [`WIDTH`](Pack::WIDTH) values of `T` evaluated together: the operations the
/// step's agent update, context and pair force need, generic over the width so that the
/// same code runs [`LANES`] agents at a time ([`Lanes`]) or one ([`One`], the sequential
/// update), bit for bit alike (internal to the step; public only because [`Real`] names
/// [`Lanes`]).
#[doc(hidden)]
pub trait Pack<T>:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// A per-lane condition.
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;
    /// Values in the pack (at most 32).
    const WIDTH: usize;
    /// Whether the lanes are SIMD registers (a mask to bits is one instruction; for
    /// plain arrays it is a loop over the lanes).
    const SIMD: bool;
    /// Every lane `v`.
    fn splat(v: T) -> Self;
    /// Lane `l` is `f(l)`.
    fn from_fn(f: impl FnMut(usize) -> T) -> Self;
    /// Lane `l` (`l < WIDTH`).
    fn lane(self, l: usize) -> T;
    /// Square root (correctly rounded).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Truncation toward zero (exact).
    fn trunc(self) -> Self;
    /// `self` if `self > o`, else `o` (one instruction; NaN gives `o` on x86 and is never
    /// an input here).
    fn max_fast(self, o: Self) -> Self;
    /// `self` if `self < o`, else `o`.
    fn min_fast(self, o: Self) -> Self;
    /// `self < o`.
    fn lt(self, o: Self) -> Self::Mask;
    /// `self <= o`.
    fn le(self, o: Self) -> Self::Mask;
    /// `self > o`.
    fn gt(self, o: Self) -> Self::Mask;
    /// `self >= o`.
    fn ge(self, o: Self) -> Self::Mask;
    /// `t` where `m`, else `f`.
    fn select(m: Self::Mask, t: Self, f: Self) -> Self;
    /// Whether any lane of `m` holds.
    fn any(m: Self::Mask) -> bool;
    /// `m` as bits, lane l in bit l.
    fn mask_bits(m: Self::Mask) -> u32;
    /// [`Real::exp_fast`] lane by lane (same operations).
    fn exp_fast(self) -> Self;
    /// [`Real::bump_band`] lane by lane.
    fn bump_band(self) -> Self;
    /// [`Real::neg_two_sinh`] lane by lane (same operations).
    fn neg_two_sinh(self) -> Self;
}

/// A group of [`LANES`] values of `T`: a [`Pack`] that also converts to and from arrays and
/// to `i32` lanes (the pair scans' fixed point).
#[doc(hidden)]
pub trait Lanes<T>: Pack<T> {
    /// From an array.
    fn from_array(a: [T; LANES]) -> Self;
    /// To an array.
    fn to_array(self) -> [T; LANES];
    /// `m` as booleans.
    fn mask_to_array(m: Self::Mask) -> [bool; LANES];
    /// Truncation toward zero to `i32`, NaN to 0, for values within the `i32` range (as
    /// `as i32`; beyond the range the result is unspecified).
    fn trunc_i32(self) -> [i32; LANES];
    /// `m` as `i32` lanes: −1 (all bits) where it holds, else 0.
    fn mask_to_i32(m: Self::Mask) -> [i32; LANES];
    /// Each value rounded to `T` (to nearest, ties to even: `T::from_f64(v as f64)`).
    fn from_i32(v: [i32; LANES]) -> Self;
}

/// Lane helpers built from the [`Pack`] operations.
pub(crate) trait LaneExt<T: Real>: Pack<T> {
    /// Largest integer not above (exact, as [`Real::floor`] for finite values).
    #[inline(always)]
    fn floor(self) -> Self {
        let t = self.trunc();
        Self::select(t.gt(self), t - Self::splat(T::ONE), t)
    }

    /// Nearest integer, ties to even ([`Real::round_even`]).
    #[inline(always)]
    fn round_even(self) -> Self {
        let m = Self::splat(T::ROUND_MAGIC);
        let zero = Self::splat(T::ZERO);
        let r = (self.abs() + m) - m;
        let r = Self::select(self.lt(zero), zero - r, r);
        Self::select(self.abs().lt(m), r, self)
    }

    /// The smallest and the largest lane (NaN-free lanes).
    #[inline(always)]
    fn bounds(self) -> (T, T) {
        let first = self.lane(0);
        (1..Self::WIDTH).fold((first, first), |(lo, hi), l| {
            let x = self.lane(l);
            (if x < lo { x } else { lo }, if x > hi { x } else { hi })
        })
    }

    /// Neither NaN nor infinite.
    #[inline(always)]
    fn finite(self) -> Self::Mask {
        self.abs().lt(Self::splat(T::from_f64(f64::INFINITY)))
    }
}

impl<T: Real, V: Pack<T>> LaneExt<T> for V {}

/// Defines a SIMD pack of `f32` over a `wide` vector type (and its mask and `u32` twin):
/// every operation is the one `wide` instruction sequence for the width, so a pack of four
/// and a pack of eight give each lane the same bits (without AVX `f32x8` is two `f32x4`).
macro_rules! simd_f32_pack {
    ($(#[$doc:meta])* $ty:ident, $(#[$mdoc:meta])* $mask:ident, $wide:ident, $uint:ident, $width:expr) => {
        $(#[$doc])*
        #[doc(hidden)]
        #[derive(Clone, Copy, Debug)]
        pub struct $ty(wide::$wide);

        $(#[$mdoc])*
        #[doc(hidden)]
        #[derive(Clone, Copy, Debug)]
        pub struct $mask(wide::$wide);

        binop!($ty, Add, add);
        binop!($ty, Sub, sub);
        binop!($ty, Mul, mul);
        binop!($ty, Div, div);
        binop!($mask, BitAnd, bitand);
        binop!($mask, BitOr, bitor);

        impl Not for $mask {
            type Output = Self;
            #[inline(always)]
            fn not(self) -> Self {
                $mask(!self.0)
            }
        }

        impl Pack<f32> for $ty {
            type Mask = $mask;
            const WIDTH: usize = $width;
            const SIMD: bool = true;
            #[inline(always)]
            fn splat(v: f32) -> Self {
                $ty(wide::$wide::splat(v))
            }
            #[inline(always)]
            fn from_fn(f: impl FnMut(usize) -> f32) -> Self {
                $ty(wide::$wide::from(core::array::from_fn::<f32, $width, _>(f)))
            }
            #[inline(always)]
            fn lane(self, l: usize) -> f32 {
                self.0.to_array()[l]
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $ty(self.0.sqrt())
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $ty(self.0.abs())
            }
            #[inline(always)]
            fn trunc(self) -> Self {
                $ty(self.0.trunc())
            }
            #[inline(always)]
            fn max_fast(self, o: Self) -> Self {
                $ty(self.0.fast_max(o.0))
            }
            #[inline(always)]
            fn min_fast(self, o: Self) -> Self {
                $ty(self.0.fast_min(o.0))
            }
            #[inline(always)]
            fn lt(self, o: Self) -> $mask {
                $mask(self.0.simd_lt(o.0))
            }
            #[inline(always)]
            fn le(self, o: Self) -> $mask {
                $mask(self.0.simd_le(o.0))
            }
            #[inline(always)]
            fn gt(self, o: Self) -> $mask {
                $mask(self.0.simd_gt(o.0))
            }
            #[inline(always)]
            fn ge(self, o: Self) -> $mask {
                $mask(self.0.simd_ge(o.0))
            }
            #[inline(always)]
            fn select(m: $mask, t: Self, f: Self) -> Self {
                $ty(m.0.select(t.0, f.0))
            }
            #[inline(always)]
            fn any(m: $mask) -> bool {
                m.0.any()
            }
            #[inline(always)]
            fn mask_bits(m: $mask) -> u32 {
                m.0.to_bitmask()
            }
            #[inline(always)]
            fn exp_fast(self) -> Self {
                use crate::scalar::exp32 as k;
                let s = Self::splat;
                let c = self.min_fast(s(k::HI)).max_fast(s(k::LO));
                let t = c * s(k::LOG2E) + s(k::ROUND);
                let n = t - s(k::ROUND);
                // 2^n from the low mantissa bits of t: (bits(t) − bits(ROUND) + 127) << 23.
                let bits = t.0.to_bits() - wide::$uint::splat(k::ROUND.to_bits())
                    + wide::$uint::splat(127);
                let scale = $ty(wide::$wide::from_bits(bits << 23));
                let r = c - n * s(k::LN2_HI) - n * s(k::LN2_LO);
                let z = r * r;
                let p = ((((s(k::P[0]) * r + s(k::P[1])) * r + s(k::P[2])) * r + s(k::P[3]))
                    * r
                    + s(k::P[4]))
                    * r
                    + s(k::P[5]);
                let y = p * z + r + s(1.0);
                y * scale
            }
            #[inline(always)]
            fn neg_two_sinh(self) -> Self {
                use crate::scalar::sinh32::C;
                let s = Self::splat;
                let z = self * self;
                let p = ((((s(C[0]) * z + s(C[1])) * z + s(C[2])) * z + s(C[3])) * z + s(C[4]))
                    * z
                    + s(1.0);
                s(-2.0) * (self * p)
            }
            #[inline(always)]
            fn bump_band(self) -> Self {
                use crate::scalar::band32 as k;
                let s = Self::splat;
                let u = s(core::f32::consts::PI) * (self - s(0.5));
                let x = u * u;
                let x2 = x * x;
                let p = (s(k::C[0]) + s(k::C[1]) * x)
                    + (s(k::C[2]) + s(k::C[3]) * x) * x2
                    + (s(k::C[4]) + s(k::C[5]) * x) * (x2 * x2);
                s(0.5) * (s(1.0) - (u + u * x * p))
            }
        }
    };
}

macro_rules! binop {
    ($ty:ident, $tr:ident, $f:ident) => {
        impl $tr for $ty {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                $ty(self.0.$f(o.0))
            }
        }
    };
}

simd_f32_pack!(
    /// `f32` lanes: [`wide::f32x8`].
    F32x8,
    /// A mask of [`F32x8`] (all bits set in a true lane).
    M32x8,
    f32x8,
    u32x8,
    LANES
);

simd_f32_pack!(
    /// Four `f32` lanes, [`wide::f32x4`]: half of [`F32x8`] (one SSE2 register), for the
    /// context samples of at most four agents. Lane for lane the same operations as
    /// [`F32x8`], so the same bits.
    F32x4,
    /// A mask of [`F32x4`].
    M32x4,
    f32x4,
    u32x4,
    4
);

impl Lanes<f32> for F32x8 {
    #[inline(always)]
    fn from_array(a: [f32; LANES]) -> Self {
        F32x8(wide::f32x8::from(a))
    }
    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        self.0.to_array()
    }
    #[inline(always)]
    fn mask_to_array(m: M32x8) -> [bool; LANES] {
        let bits = m.0.to_bitmask();
        core::array::from_fn(|l| bits & (1 << l) != 0)
    }
    #[inline(always)]
    fn trunc_i32(self) -> [i32; LANES] {
        // NaN to 0, as `as i32`; callers keep values within the i32 range, so the plain
        // conversion needs none of `trunc_int`'s saturation fix-ups.
        let numbers = self.0 & self.0.simd_eq(self.0);
        numbers.fast_trunc_int().to_array()
    }
    #[inline(always)]
    fn mask_to_i32(m: M32x8) -> [i32; LANES] {
        wide::bytemuck::cast::<wide::f32x8, wide::i32x8>(m.0).to_array()
    }
    #[inline(always)]
    fn from_i32(v: [i32; LANES]) -> Self {
        F32x8(wide::i32x8::from(v).round_float())
    }
}

/// Lanes as a plain array, each operation lane by lane with the scalar's own (for `f64`, and
/// as the reference the SIMD lanes are tested against).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub struct Arr<T>([T; LANES]);

/// A mask of [`Arr`].
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub struct ArrMask([bool; LANES]);

macro_rules! arr_binop {
    ($tr:ident, $f:ident) => {
        impl<T: Real> $tr for Arr<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Arr(core::array::from_fn(|l| self.0[l].$f(o.0[l])))
            }
        }
    };
}
arr_binop!(Add, add);
arr_binop!(Sub, sub);
arr_binop!(Mul, mul);
arr_binop!(Div, div);

impl BitAnd for ArrMask {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        ArrMask(core::array::from_fn(|l| self.0[l] & o.0[l]))
    }
}

impl BitOr for ArrMask {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        ArrMask(core::array::from_fn(|l| self.0[l] | o.0[l]))
    }
}

impl Not for ArrMask {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        ArrMask(self.0.map(|b| !b))
    }
}

/// Scalar versions of the pack operations, shared by [`Arr`] and [`One`] (the same
/// operations as the SIMD lanes, lane by lane).
mod scalar_ops {
    use crate::scalar::Real;

    #[inline(always)]
    pub(super) fn trunc<T: Real>(x: T) -> T {
        // |x| < 1 truncates to 0; beyond, floor or ceiling toward zero.
        if x < T::ZERO {
            -((-x).floor_exact())
        } else {
            x.floor_exact()
        }
    }

    #[inline(always)]
    pub(super) fn max_fast<T: Real>(a: T, b: T) -> T {
        if a > b { a } else { b }
    }

    #[inline(always)]
    pub(super) fn min_fast<T: Real>(a: T, b: T) -> T {
        if a < b { a } else { b }
    }
}

impl<T: Real> Pack<T> for Arr<T> {
    type Mask = ArrMask;
    const WIDTH: usize = LANES;
    const SIMD: bool = false;
    #[inline(always)]
    fn splat(v: T) -> Self {
        Arr([v; LANES])
    }
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> T) -> Self {
        Arr(core::array::from_fn(f))
    }
    #[inline(always)]
    fn lane(self, l: usize) -> T {
        self.0[l]
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Arr(self.0.map(T::sqrt))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Arr(self.0.map(T::abs))
    }
    #[inline(always)]
    fn trunc(self) -> Self {
        Arr(self.0.map(scalar_ops::trunc))
    }
    #[inline(always)]
    fn max_fast(self, o: Self) -> Self {
        Arr(core::array::from_fn(|l| {
            scalar_ops::max_fast(self.0[l], o.0[l])
        }))
    }
    #[inline(always)]
    fn min_fast(self, o: Self) -> Self {
        Arr(core::array::from_fn(|l| {
            scalar_ops::min_fast(self.0[l], o.0[l])
        }))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> ArrMask {
        ArrMask(core::array::from_fn(|l| self.0[l] < o.0[l]))
    }
    #[inline(always)]
    fn le(self, o: Self) -> ArrMask {
        ArrMask(core::array::from_fn(|l| self.0[l] <= o.0[l]))
    }
    #[inline(always)]
    fn gt(self, o: Self) -> ArrMask {
        ArrMask(core::array::from_fn(|l| self.0[l] > o.0[l]))
    }
    #[inline(always)]
    fn ge(self, o: Self) -> ArrMask {
        ArrMask(core::array::from_fn(|l| self.0[l] >= o.0[l]))
    }
    #[inline(always)]
    fn select(m: ArrMask, t: Self, f: Self) -> Self {
        Arr(core::array::from_fn(
            |l| if m.0[l] { t.0[l] } else { f.0[l] },
        ))
    }
    #[inline(always)]
    fn any(m: ArrMask) -> bool {
        m.0.iter().any(|&b| b)
    }
    #[inline(always)]
    fn mask_bits(m: ArrMask) -> u32 {
        m.0.iter()
            .enumerate()
            .fold(0, |b, (l, &v)| b | (u32::from(v) << l))
    }
    #[inline(always)]
    fn exp_fast(self) -> Self {
        Arr(self.0.map(T::exp_fast))
    }
    #[inline(always)]
    fn bump_band(self) -> Self {
        Arr(self.0.map(T::bump_band))
    }
    #[inline(always)]
    fn neg_two_sinh(self) -> Self {
        Arr(self.0.map(T::neg_two_sinh))
    }
}

impl<T: Real> Lanes<T> for Arr<T> {
    #[inline(always)]
    fn from_array(a: [T; LANES]) -> Self {
        Arr(a)
    }
    #[inline(always)]
    fn to_array(self) -> [T; LANES] {
        self.0
    }
    #[inline(always)]
    fn mask_to_array(m: ArrMask) -> [bool; LANES] {
        m.0
    }
    #[inline(always)]
    fn trunc_i32(self) -> [i32; LANES] {
        self.0.map(|x| x.to_f64() as i32)
    }
    #[inline(always)]
    fn mask_to_i32(m: ArrMask) -> [i32; LANES] {
        m.0.map(|b| -i32::from(b))
    }
    #[inline(always)]
    fn from_i32(v: [i32; LANES]) -> Self {
        Arr(v.map(|x| T::from_f64(f64::from(x))))
    }
}

/// One value as a pack of width 1: the scalar operations, bit for bit one lane of
/// [`Lanes`] (the sequential update runs the lane update through it).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub struct One<T>(pub(crate) T);

macro_rules! one_binop {
    ($tr:ident, $f:ident) => {
        impl<T: Real> $tr for One<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                One(self.0.$f(o.0))
            }
        }
    };
}
one_binop!(Add, add);
one_binop!(Sub, sub);
one_binop!(Mul, mul);
one_binop!(Div, div);

impl<T: Real> Pack<T> for One<T> {
    type Mask = bool;
    const WIDTH: usize = 1;
    const SIMD: bool = false;
    #[inline(always)]
    fn splat(v: T) -> Self {
        One(v)
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> T) -> Self {
        One(f(0))
    }
    #[inline(always)]
    fn lane(self, _: usize) -> T {
        self.0
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        One(self.0.sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        One(self.0.abs())
    }
    #[inline(always)]
    fn trunc(self) -> Self {
        One(scalar_ops::trunc(self.0))
    }
    #[inline(always)]
    fn max_fast(self, o: Self) -> Self {
        One(scalar_ops::max_fast(self.0, o.0))
    }
    #[inline(always)]
    fn min_fast(self, o: Self) -> Self {
        One(scalar_ops::min_fast(self.0, o.0))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self.0 < o.0
    }
    #[inline(always)]
    fn le(self, o: Self) -> bool {
        self.0 <= o.0
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self.0 > o.0
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self.0 >= o.0
    }
    #[inline(always)]
    fn select(m: bool, t: Self, f: Self) -> Self {
        if m { t } else { f }
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn mask_bits(m: bool) -> u32 {
        u32::from(m)
    }
    #[inline(always)]
    fn exp_fast(self) -> Self {
        One(self.0.exp_fast())
    }
    #[inline(always)]
    fn bump_band(self) -> Self {
        One(T::bump_band(self.0))
    }
    #[inline(always)]
    fn neg_two_sinh(self) -> Self {
        One(T::neg_two_sinh(self.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn both(
        a: [f32; LANES],
        f: impl Fn(F32x8) -> F32x8,
        g: impl Fn(Arr<f32>) -> Arr<f32>,
    ) -> ([u32; LANES], [u32; LANES]) {
        let x = f(F32x8::from_array(a)).to_array().map(f32::to_bits);
        let y = g(Arr::from_array(a)).to_array().map(f32::to_bits);
        (x, y)
    }

    #[test]
    fn simd_lanes_are_the_scalar_operations_bit_for_bit() {
        let mut s = 0x1234_5678u32;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        for round in 0..20_000 {
            let a: [f32; LANES] = core::array::from_fn(|_| {
                let u = next() as f32 / u32::MAX as f32;
                match round % 5 {
                    0 => 200.0 * u - 100.0,
                    1 => u,
                    2 => 1.0e4 * (u - 0.5),
                    3 => (next() as i32 % 64) as f32 * 0.5,
                    _ => (next() % (1 << 24)) as f32 * 0.5 - 4_194_304.0,
                }
            });
            let b: [f32; LANES] = core::array::from_fn(|_| next() as f32 / u32::MAX as f32 + 0.25);
            let (x, y) = both(a, |v| v.exp_fast(), |v| v.exp_fast());
            assert_eq!(x, y, "exp {a:?}");
            let t = a.map(|v| v.clamp(0.0, 1.0));
            let (x, y) = both(t, |v| v.bump_band(), |v| v.bump_band());
            assert_eq!(x, y, "bump {t:?}");
            let t1 = a.map(|v| v.clamp(-1.0, 1.0));
            let (x, y) = both(t1, |v| v.neg_two_sinh(), |v| v.neg_two_sinh());
            assert_eq!(x, y, "sinh {t1:?}");
            let (x, y) = both(a, |v| v.floor(), |v| v.floor());
            assert_eq!(x, y, "floor {a:?}");
            let (x, y) = both(a, |v| v.round_even(), |v| v.round_even());
            assert_eq!(x, y, "round {a:?}");
            let (x, y) = both(
                a,
                |v| (v * v + F32x8::from_array(b)).sqrt() / F32x8::from_array(b),
                |v| (v * v + Arr::from_array(b)).sqrt() / Arr::from_array(b),
            );
            assert_eq!(x, y, "sqrt/div {a:?}");
            // The four-lane pack: lane for lane the eight-lane pack's bits.
            let four = |f: fn(F32x4) -> F32x4, g: fn(F32x8) -> F32x8, v: [f32; LANES]| {
                let wide = g(F32x8::from_array(v)).to_array();
                for h in 0..2 {
                    let p = f(F32x4::from_fn(|l| v[4 * h + l]));
                    for l in 0..4 {
                        assert_eq!(p.lane(l).to_bits(), wide[4 * h + l].to_bits(), "{v:?}");
                    }
                }
            };
            four(|v| v.exp_fast(), |v| v.exp_fast(), a);
            four(|v| v.bump_band(), |v| v.bump_band(), t);
            four(|v| v.neg_two_sinh(), |v| v.neg_two_sinh(), t1);
            four(|v| v.floor(), |v| v.floor(), a);
            four(|v| v.round_even(), |v| v.round_even(), a);
            four(
                |v| (v * v + v).sqrt() / (v.abs() + F32x4::splat(1.0)),
                |v| (v * v + v).sqrt() / (v.abs() + F32x8::splat(1.0)),
                a,
            );
            for l in 0..LANES {
                assert_eq!(F32x8::from_array(a).floor().to_array()[l], a[l].floor());
                let r = F32x8::from_array(a).round_even().to_array()[l];
                assert!(r == a[l].round_even(), "{} {}", a[l], r);
                let d = (r - a[l]).abs();
                assert!(d < 0.5 || (d == 0.5 && r % 2.0 == 0.0), "{} {}", a[l], r);
            }
        }
    }
}
