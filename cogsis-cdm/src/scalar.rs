//! The scalar type of the flock ([`Real`], implemented for `f32` and `f64`) and its 2-D vector
//! ([`Vec2`]).
//!
//! Every transcendental function goes through `libm`, whatever the build: a flock stepped on
//! a `no_std` robot and the same flock stepped in a `std` simulator give bit-identical states
//! for the same seed, and Cargo feature unification elsewhere in a dependency graph cannot
//! change that.

use core::fmt;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real number type the flock can be computed in: `f32` or `f64`.
///
/// The methods are the handful the model needs; all of them are implemented with `libm` (or
/// exact IEEE operations), so results do not depend on `std`.
pub trait Real:
    Copy
    + Default
    + PartialOrd
    + fmt::Debug
    + fmt::Display
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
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
    /// Largest integer not above `self`.
    fn floor(self) -> Self;
    /// Nearest integer, halves away from zero.
    fn round(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Neither NaN nor infinite.
    fn is_finite(self) -> bool;
}

macro_rules! impl_real {
    ($t:ty, $min:expr, $sqrt:path, $exp:path, $cos:path, $sin:path, $floor:path, $round:path) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const EXP_MIN_NORMAL: Self = $min;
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
                $sqrt(self)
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
            fn floor(self) -> Self {
                $floor(self)
            }
            #[inline]
            fn round(self) -> Self {
                $round(self)
            }
            #[inline]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}

impl_real!(
    f32,
    -87.33,
    libm::sqrtf,
    libm::expf,
    libm::cosf,
    libm::sinf,
    libm::floorf,
    libm::roundf
);
impl_real!(
    f64,
    -708.39,
    libm::sqrt,
    libm::exp,
    libm::cos,
    libm::sin,
    libm::floor,
    libm::round
);

/// A 2-D vector or point of the flock's world. Converts to and from `nalgebra::Vector2`.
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

impl<T: Real + nalgebra::Scalar> From<Vec2<T>> for nalgebra::Vector2<T> {
    fn from(v: Vec2<T>) -> Self {
        nalgebra::Vector2::new(v.x, v.y)
    }
}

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
    fn vector_ops() {
        let a = Vec2::new(3.0f64, 4.0);
        assert_eq!(a.norm(), 5.0);
        assert_eq!(a.dot(Vec2::new(1.0, 0.0)), 3.0);
        assert_eq!(Vec2::new(1.0f32, 0.0).cross(Vec2::new(0.0, 1.0)), 1.0);
        assert_eq!(a.normalized(), Some(Vec2::new(0.6, 0.8)));
        assert_eq!(Vec2::<f32>::ZERO.normalized(), None);
        let v: nalgebra::Vector2<f64> = a.into();
        assert_eq!(Vec2::from(v), a);
        assert_eq!(f32::from_f64(0.5).round(), 1.0);
        assert_eq!((-0.5f64).round(), -1.0);
        assert!(f32::EXP_MIN_NORMAL.exp() >= f32::MIN_POSITIVE);
        assert!((f32::EXP_MIN_NORMAL - 0.1).exp() < f32::MIN_POSITIVE);
        assert!(f64::EXP_MIN_NORMAL.exp() >= f64::MIN_POSITIVE);
        assert!((f64::EXP_MIN_NORMAL - 0.1).exp() < f64::MIN_POSITIVE);
    }
}
