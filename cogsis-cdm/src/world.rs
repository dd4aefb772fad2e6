//! The flock's periodic world: a square torus of side `size` with the minimum-image
//! convention for every difference and distance.
//!
//! The published simulation wrapped only one sign of a coordinate difference; here both signs
//! wrap, so the difference between two points is always the shortest one on the torus.

use crate::lanes::Pack;
use crate::scalar::{Real, Vec2};

/// A square periodic world `[0, size) × [0, size)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct World<T> {
    size: T,
    half: T,
}

impl<T: Real> World<T> {
    /// A world of side `size`; `None` unless `size` is finite and positive.
    pub fn new(size: T) -> Option<Self> {
        if size.is_finite() && size > T::ZERO {
            Some(World {
                size,
                half: size * T::from_f64(0.5),
            })
        } else {
            None
        }
    }

    /// The side length.
    pub fn size(&self) -> T {
        self.size
    }

    /// `x` wrapped into `[0, size)`. Non-finite input maps to 0 (it cannot arise from a
    /// validated flock, but the state must never hold a NaN).
    #[inline]
    pub fn wrap1(&self, x: T) -> T {
        if x >= T::ZERO && x < self.size {
            return x;
        }
        let r = x - self.size * (x / self.size).floor_exact();
        // Rounding can land exactly on `size` (e.g. x = -1e-9); NaN fails both comparisons.
        if r >= T::ZERO && r < self.size {
            r
        } else {
            T::ZERO
        }
    }

    /// `p` wrapped into the world.
    #[inline]
    pub fn wrap(&self, p: Vec2<T>) -> Vec2<T> {
        Vec2::new(self.wrap1(p.x), self.wrap1(p.y))
    }

    /// The minimum image of a coordinate difference `d` with `|d| < 1.5 size` (true for any
    /// two wrapped coordinates): the representative in `[-size/2, size/2]`.
    #[inline]
    pub fn image1(&self, d: T) -> T {
        if d > self.half {
            d - self.size
        } else if d < -self.half {
            d + self.size
        } else {
            d
        }
    }

    /// [`image1`](Self::image1) for a group of lanes, bit for bit.
    #[inline(always)]
    pub(crate) fn image_lanes<P: Pack<T>>(&self, d: P) -> P {
        let s = P::splat;
        let (half, size) = (s(self.half), s(self.size));
        let wrapped_up = P::select(d.lt(s(T::ZERO) - half), d + size, d);
        P::select(d.gt(half), d - size, wrapped_up)
    }

    /// The shortest vector from `from` to `to` on the torus (both points inside the world).
    #[inline]
    pub fn delta(&self, from: Vec2<T>, to: Vec2<T>) -> Vec2<T> {
        Vec2::new(self.image1(to.x - from.x), self.image1(to.y - from.y))
    }

    /// Squared torus distance between two points of the world.
    #[inline]
    pub fn distance_sq(&self, a: Vec2<T>, b: Vec2<T>) -> T {
        self.delta(a, b).norm_sq()
    }

    /// Torus distance between two points of the world.
    #[inline]
    pub fn distance(&self, a: Vec2<T>, b: Vec2<T>) -> T {
        self.distance_sq(a, b).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimum_image_across_the_wrap() {
        let w = World::new(60.0f64).unwrap();
        let a = Vec2::new(1.0, 59.0);
        let b = Vec2::new(59.0, 1.0);
        // Straight across the seam both ways: 2 units, not 58.
        assert_eq!(w.delta(a, b), Vec2::new(-2.0, 2.0));
        assert_eq!(w.delta(b, a), Vec2::new(2.0, -2.0));
        assert!((w.distance(a, b) - 8.0f64.sqrt()).abs() < 1e-12);
        // Inside, nothing changes.
        assert_eq!(
            w.delta(Vec2::new(10.0, 10.0), Vec2::new(13.0, 14.0)),
            Vec2::new(3.0, 4.0)
        );
        assert_eq!(
            w.distance(Vec2::new(10.0, 10.0), Vec2::new(13.0, 14.0)),
            5.0
        );
        // Exactly half the world stays as it is.
        assert_eq!(w.image1(30.0), 30.0);
        assert_eq!(w.image1(-30.0), -30.0);
        let w32 = World::new(60.0f32).unwrap();
        assert_eq!(w32.delta(Vec2::new(0.5, 0.0), Vec2::new(59.5, 0.0)).x, -1.0);
    }

    #[test]
    fn wrap_into_world() {
        let w = World::new(60.0f32).unwrap();
        assert_eq!(w.wrap1(61.0), 1.0);
        assert_eq!(w.wrap1(-1.0), 59.0);
        assert_eq!(w.wrap1(60.0), 0.0);
        assert_eq!(w.wrap1(-1e-9), 0.0); // would round to 60.0
        assert_eq!(w.wrap1(f32::NAN), 0.0);
        assert_eq!(w.wrap1(-600.5), 59.5);
        assert!(World::new(0.0f32).is_none());
        assert!(World::new(f32::INFINITY).is_none());
    }
}
