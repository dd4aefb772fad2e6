//! Attractors and the attraction (context) field.
//!
//! The field at a point p is `Σ_j m_j · gain · exp(−|p − μ_j|² / 2σ_j²) / (σ_j √(2π))`, with
//! `m_j` the attractor's strength (the need's urgency), `gain` = 20 in the reference model and
//! `|p − μ_j|` the torus distance. The context force is the field's slope as the plain
//! difference `f(x + 1, y) − f(x − 1, y)` (and along y; not halved) times the context
//! multiplier, sampled as chosen by [`ContextSampling`].

#[cfg(test)]
use crate::lanes::{LANES, Lanes};
use crate::lanes::{LaneExt, Pack};
use crate::scalar::{Real, Vec2};
use crate::world::World;

/// The largest number of attractors a flock holds: one per need plus the neutral one. This is
/// the capacity of [`DynFlock`] (feature `alloc`); a fixed-size [`Flock`](crate::Flock) has its
/// own capacity parameter (default [`DEFAULT_ATTRACTORS`]).
///
// Without `alloc` the link goes to docs.rs, whose build has every feature.
#[cfg_attr(feature = "alloc", doc = "[`DynFlock`]: crate::DynFlock")]
#[cfg_attr(
    not(feature = "alloc"),
    doc = "[`DynFlock`]: https://docs.rs/cogsis-cdm/latest/cogsis_cdm/flock/struct.DynFlock.html"
)]
pub const MAX_ATTRACTORS: usize = crate::decision::MAX_NEEDS + 1;

/// The default attractor capacity of a fixed-size [`Flock`](crate::Flock): 3, the reference
/// model's two needs plus the neutral attractor. A flock with more needs names its capacity,
/// e.g. `Flock<f32, 15, 0, { attractors_for(5) }>` (= 6) for five needs and the neutral
/// attractor.
pub const DEFAULT_ATTRACTORS: usize = attractors_for(2);

/// The attractor capacity a fixed-size [`Flock`](crate::Flock) needs for `needs` needs and
/// the neutral attractor: `needs + 1` (saturating). A configuration without the neutral
/// attractor needs one fewer.
///
/// ```
/// use cogsis_cdm::{attractors_for, Flock, FlockConfig};
///
/// let three = FlockConfig::<f32>::with_needs(3)?;
/// let flock = Flock::<f32, 15, 0, { attractors_for(3) }>::seeded(&three, 7)?;
/// assert_eq!(flock.attractor_count(), 4);
/// # Ok::<(), cogsis_cdm::ConfigError>(())
/// ```
pub const fn attractors_for(needs: usize) -> usize {
    needs.saturating_add(1)
}

/// One attractor of the flock's world: a Gaussian bump.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Attractor<T> {
    /// Centre μ (wrapped into the world when the flock is built).
    pub centre: Vec2<T>,
    /// Spread σ (> 0).
    pub sigma: T,
    /// Strength m. For a need's attractor this is only the initial value: each decision step
    /// sets it from the need's urgency. For the neutral attractor it is fixed.
    pub strength: T,
}

impl<T: Real> Attractor<T> {
    /// An attractor at `(x, y)` with spread `sigma` and strength `strength`.
    pub fn new(x: T, y: T, sigma: T, strength: T) -> Self {
        Attractor {
            centre: Vec2::new(x, y),
            sigma,
            strength,
        }
    }
}

/// Where the context force samples the field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ContextSampling {
    /// The published behaviour: the central difference at the agent's position rounded to the
    /// nearest integer lattice point (the simulation's "patches"); habituation reads the field
    /// at that lattice point too.
    #[default]
    Lattice,
    /// The central difference (step ±1, not halved) at the agent's true position.
    Position,
    /// The analytic gradient at the true position, times 2 so its scale matches the unhalved
    /// central difference of the other two modes.
    Analytic,
}

/// `e^x` by libm, flushed to zero below the smallest normal (see [`Real::EXP_MIN_NORMAL`]):
/// the tests' reference.
#[cfg(test)]
fn gauss<T: Real>(x: T) -> T {
    if x < T::EXP_MIN_NORMAL {
        T::ZERO
    } else {
        x.exp()
    }
}

/// The field, precomputed for fast evaluation: centres, `1/(2σ²)` and amplitudes, for up to
/// `A` attractors.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Field<T, const A: usize> {
    centre: [Vec2<T>; A],
    inv_two_var: [T; A],
    /// gain / (σ √(2π)).
    amp: [T; A],
    /// m_j · amp_j: the peak height, refreshed when strengths change.
    peak: [T; A],
    strength: [T; A],
    sigma: [T; A],
    /// e^{−w}, w = 1/(2σ²).
    exp_neg_w: [T; A],
    len: usize,
}

impl<T: Real, const A: usize> Field<T, A> {
    /// Built from validated attractors (at most `A`; extra ones are ignored).
    pub(crate) fn new(
        world: &World<T>,
        gain: T,
        attractors: impl Iterator<Item = Attractor<T>>,
    ) -> Self {
        let mut f = Field {
            centre: [Vec2::ZERO; A],
            inv_two_var: [T::ZERO; A],
            amp: [T::ZERO; A],
            peak: [T::ZERO; A],
            strength: [T::ZERO; A],
            sigma: [T::ZERO; A],
            exp_neg_w: [T::ZERO; A],
            len: 0,
        };
        let sqrt_2pi = T::from_f64(libm::sqrt(2.0 * core::f64::consts::PI));
        for (k, a) in attractors.take(A).enumerate() {
            f.centre[k] = world.wrap(a.centre);
            f.inv_two_var[k] = T::ONE / (T::from_f64(2.0) * a.sigma * a.sigma);
            f.amp[k] = gain / (a.sigma * sqrt_2pi);
            f.sigma[k] = a.sigma;
            f.exp_neg_w[k] = (-f.inv_two_var[k]).exp();
            f.len = k + 1;
            f.set_strength(k, a.strength);
        }
        f
    }

    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn centre(&self, k: usize) -> Option<Vec2<T>> {
        self.centre.get(k).copied().filter(|_| k < self.len)
    }

    pub(crate) fn sigma(&self, k: usize) -> Option<T> {
        self.sigma.get(k).copied().filter(|_| k < self.len)
    }

    pub(crate) fn strength(&self, k: usize) -> Option<T> {
        self.strength.get(k).copied().filter(|_| k < self.len)
    }

    pub(crate) fn set_strength(&mut self, k: usize, m: T) {
        if k < self.len {
            self.strength[k] = m;
            self.peak[k] = m * self.amp[k];
        }
    }

    /// The field at `p` (a point anywhere; differences are taken as minimum images), with the
    /// step's exponential ([`Real::exp_fast`]), so at an agent's sampling point it is the
    /// value the agent's habituation read.
    #[inline]
    pub(crate) fn value(&self, world: &World<T>, p: Vec2<T>) -> T {
        let mut f = T::ZERO;
        for k in 0..self.len {
            let peak = self.peak[k];
            // An attractor of strength 0 contributes exactly 0: skip its exponential.
            if peak != T::ZERO {
                let d = world.delta(self.centre[k], p);
                let x = T::ZERO - (d.x * d.x + d.y * d.y) * self.inv_two_var[k];
                f += peak
                    * if x < T::EXP_MIN_NORMAL {
                        T::ZERO
                    } else {
                        x.exp_fast()
                    };
            }
        }
        f
    }

    /// The context sample for [`LANES`] agents at once, as the step evaluates it: the field
    /// value (for habituation) and its unscaled slope at each agent's sampling point (its
    /// position rounded to the integer lattice, ties to even, its position, or the analytic gradient there,
    /// as `sampling` says). Straight-line lane code, exponentials by [`Real::exp_fast`];
    /// agents within one unit of the half-world seam of an attractor take the five-point
    /// formula (the cheap one assumes no wrap between `x − 1` and `x + 1`).
    #[inline(always)]
    pub(crate) fn context_lanes<P: Pack<T>>(
        &self,
        world: &World<T>,
        sampling: ContextSampling,
        qx: P,
        qy: P,
    ) -> (P, P, P) {
        let s = P::splat;
        let (px, py) = if sampling == ContextSampling::Lattice {
            (qx.round_even(), qy.round_even())
        } else {
            (qx, qy)
        };
        let zero = s(T::ZERO);
        let one = s(T::ONE);
        let size = s(world.size());
        let image = |d: P| world.image_lanes(d);
        let min_normal = s(T::EXP_MIN_NORMAL);
        let gauss = |x: P| P::select(x.lt(min_normal), zero, x.exp_fast());
        let limit = s(T::from_f64(40.0));
        let edge = s(world.size() * T::from_f64(0.5) - T::ONE);
        // The lanes' bounding box: an attractor whose offsets all lie within `edge` of it
        // needs neither the minimum image (it would change nothing) nor the seam test.
        let ((x_lo, x_hi), (y_lo, y_hi)) = (px.bounds(), py.bounds());
        let edge_t = world.size() * T::from_f64(0.5) - T::ONE;
        let mut f = zero;
        let mut gx = zero;
        let mut gy = zero;
        for k in 0..self.len {
            let peak = self.peak[k];
            // An attractor of strength 0 contributes exactly 0.
            if peak == T::ZERO {
                continue;
            }
            let pk = s(peak);
            let w = s(self.inv_two_var[k]);
            let two_w = w + w;
            let c = self.centre[k];
            // Clear of the seam, and every |2 w d| at most 1 (the factor's polynomial).
            let inside = |lo: T, hi: T, c: T| {
                let (a, b) = (lo - c, hi - c);
                let m = if -a > b { -a } else { b };
                a >= -edge_t
                    && b <= edge_t
                    && m * (self.inv_two_var[k] + self.inv_two_var[k]) <= T::ONE
            };
            if sampling != ContextSampling::Analytic
                && inside(x_lo, x_hi, c.x)
                && inside(y_lo, y_hi, c.y)
            {
                // Every lane takes the three-exponential formula; no wrap anywhere.
                let dx = px - s(c.x);
                let dy = py - s(c.y);
                let e0 = pk * gauss(zero - (dx * dx + dy * dy) * w);
                let ec = e0 * s(self.exp_neg_w[k]);
                f = f + e0;
                gx = gx + ec * (dx * two_w).neg_two_sinh();
                gy = gy + ec * (dy * two_w).neg_two_sinh();
                continue;
            }
            let dx = image(px - s(c.x));
            let dy = image(py - s(c.y));
            if sampling == ContextSampling::Analytic {
                let e = pk * gauss(zero - (dx * dx + dy * dy) * w);
                f = f + e;
                // d/dx exp(-|d|² w) = -2 w dx e; times 2 for the unhalved scale.
                let four_w = two_w + two_w;
                gx = gx - dx * (four_w * e);
                gy = gy - dy * (four_w * e);
                continue;
            }
            // f(x ± 1, y) = e0 · e^{−w} · e^{∓2 w dx}: three exponentials for five samples.
            let (ax, ay) = (dx * two_w, dy * two_w);
            // Where A = e^{−2 w d} could leave the normal range, the five samples directly.
            let cheap = ax.abs().lt(limit) & ay.abs().lt(limit);
            let e0 = pk * gauss(zero - (dx * dx + dy * dy) * w);
            let ec = e0 * s(self.exp_neg_w[k]);
            f = f + e0;
            let e = |dx: P, dy: P| pk * gauss(zero - (dx * dx + dy * dy) * w);
            // The factor A − 1/A = e^{−2wd} − e^{2wd}: its polynomial where |2 w d| ≤ 1 (every
            // lane of the reference model), the exponential elsewhere. One sample of an agent
            // within a unit of the half-world seam wraps: for d > edge the sample at d + 1 is
            // the image d + 1 − size (and for d < −edge the one at d − 1 is d − 1 + size); it
            // alone is evaluated directly.
            let seam_fix = |d: P, ad: P, other: P, is_x: bool| {
                let small = ad.abs().le(one);
                let (hi, lo) = (d.gt(edge), d.lt(zero - edge));
                let near = hi | lo;
                let poly = ad.neg_two_sinh();
                if !P::any(near | !small) {
                    return ec * poly;
                }
                let ed = (zero - ad).exp_fast();
                let plain = ec * P::select(small, poly, ed - one / ed);
                if !P::any(near) {
                    return plain;
                }
                let v = P::select(hi, d + one - size, d - one + size);
                let wrapped = if is_x { e(v, other) } else { e(other, v) };
                let seam = P::select(hi, wrapped - ec / ed, ec * ed - wrapped);
                P::select(near, seam, plain)
            };
            let sx = seam_fix(dx, ax, dy, true);
            let sy = seam_fix(dy, ay, dx, false);
            gx = P::select(cheap, gx + sx, gx);
            gy = P::select(cheap, gy + sy, gy);
            if P::any(!cheap) {
                let sx = e(image(dx + one), dy) - e(image(dx - one), dy);
                let sy = e(dx, image(dy + one)) - e(dx, image(dy - one));
                gx = P::select(cheap, gx, gx + sx);
                gy = P::select(cheap, gy, gy + sy);
            }
        }
        (f, gx, gy)
    }

    /// One attractor as configured (tests build fields from others).
    #[cfg(test)]
    fn attractor_for_test(&self, k: usize) -> Attractor<T> {
        Attractor {
            centre: self.centre[k],
            sigma: self.sigma[k],
            strength: self.strength[k],
        }
    }

    /// The field and its (unhalved) central-difference slope at `p`, one point at a time
    /// with libm's exponential: the reference the lanes are tested against.
    ///
    /// Five samples per attractor, but three exponentials: with `d = p − μ` and
    /// `w = 1/(2σ²)`, `g(d ± e_x) = g(d) · e^{−w} · A^{±1}` with `A = e^{−2 d_x w}` (and the
    /// same along y), so `g(d + e_x) − g(d − e_x) = g(d) e^{−w} (A − 1/A)`. Where a sample
    /// would wrap across the seam, or A could leave the normal range, the five samples are
    /// evaluated directly. An attractor whose centre sample `g(d)` is 0 (flushed or of
    /// strength 0) contributes exactly 0 and is skipped.
    #[cfg(test)]
    pub(crate) fn value_and_difference(&self, world: &World<T>, p: Vec2<T>) -> (T, Vec2<T>) {
        self.value_and_difference_with(world, p, |_, _, ax| {
            let a = (-ax).exp();
            a - T::ONE / a
        })
    }

    /// [`value_and_difference`](Self::value_and_difference) with the factors `A − 1/A` from
    /// `factor(attractor, d, 2 d w)`.
    #[cfg(test)]
    fn value_and_difference_with<F: FnMut(usize, T, T) -> T>(
        &self,
        world: &World<T>,
        p: Vec2<T>,
        mut factor: F,
    ) -> (T, Vec2<T>) {
        let mut f = T::ZERO;
        let mut g = Vec2::ZERO;
        let one = T::ONE;
        let limit = T::from_f64(40.0);
        let edge = world.size() * T::from_f64(0.5) - one;
        for k in 0..self.len {
            let peak = self.peak[k];
            if peak == T::ZERO {
                continue;
            }
            let w = self.inv_two_var[k];
            let d = world.delta(self.centre[k], p);
            let two_w = w + w;
            let (ax, ay) = (d.x * two_w, d.y * two_w);
            if ax.abs() < limit && ay.abs() < limit && d.x.abs() <= edge && d.y.abs() <= edge {
                let e0 = peak * gauss(-(d.norm_sq() * w));
                if e0 == T::ZERO {
                    continue;
                }
                let ec = e0 * self.exp_neg_w[k];
                f += e0;
                g.x += ec * factor(k, d.x, ax);
                g.y += ec * factor(k, d.y, ay);
            } else {
                let e = |dx: T, dy: T| peak * gauss(-((dx * dx + dy * dy) * w));
                f += e(d.x, d.y);
                g.x += e(world.image1(d.x + one), d.y) - e(world.image1(d.x - one), d.y);
                g.y += e(d.x, world.image1(d.y + one)) - e(d.x, world.image1(d.y - one));
            }
        }
        (f, g)
    }

    /// The five samples evaluated directly (reference for the tests).
    #[cfg(test)]
    pub(crate) fn value_and_difference_direct(&self, world: &World<T>, p: Vec2<T>) -> (T, Vec2<T>) {
        let mut f = T::ZERO;
        let mut g = Vec2::ZERO;
        let one = T::ONE;
        for k in 0..self.len {
            let peak = self.peak[k];
            let w = self.inv_two_var[k];
            let d = world.delta(self.centre[k], p);
            let e = |dx: T, dy: T| peak * gauss(-((dx * dx + dy * dy) * w));
            f += e(d.x, d.y);
            g.x += e(world.image1(d.x + one), d.y) - e(world.image1(d.x - one), d.y);
            g.y += e(d.x, world.image1(d.y + one)) - e(d.x, world.image1(d.y - one));
        }
        (f, g)
    }

    /// The field and twice its analytic gradient at `p`.
    #[cfg(test)]
    pub(crate) fn value_and_gradient(&self, world: &World<T>, p: Vec2<T>) -> (T, Vec2<T>) {
        let mut f = T::ZERO;
        let mut g = Vec2::ZERO;
        for k in 0..self.len {
            let peak = self.peak[k];
            if peak != T::ZERO {
                let w = self.inv_two_var[k];
                let d = world.delta(self.centre[k], p);
                let e = peak * gauss(-(d.norm_sq() * w));
                f += e;
                // d/dx exp(-|d|² w) = -2 w dx e; times 2 for the unhalved scale.
                g -= d * (T::from_f64(4.0) * w * e);
            }
        }
        (f, g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference_field() -> (World<f64>, Field<f64, 3>) {
        let w = World::new(60.0).unwrap();
        let f = Field::new(
            &w,
            20.0,
            [
                Attractor::new(30.0, 15.0, 7.0, 1.0),
                Attractor::new(30.0, 45.0, 7.0, 0.0),
                Attractor::new(30.0, 30.0, 15.0, 0.5),
            ]
            .into_iter(),
        );
        (w, f)
    }

    #[test]
    fn gaussian_values_by_hand() {
        let (w, f) = reference_field();
        // At (30, 15): attractor 0 peak 20/(7√(2π)) plus the neutral at distance 15.
        let p0 = 20.0 / (7.0 * (2.0 * core::f64::consts::PI).sqrt());
        let n = 0.5 * 20.0 / (15.0 * (2.0 * core::f64::consts::PI).sqrt())
            * (-(225.0) / (2.0 * 225.0f64)).exp();
        assert!((f.value(&w, Vec2::new(30.0, 15.0)) - (p0 + n)).abs() < 1e-12);
        // Minimum image: (30, 15) seen from (30, 75) is the same point.
        let a = f.value(&w, Vec2::new(30.0, 15.0 + 60.0));
        assert!((a - (p0 + n)).abs() < 1e-12);
    }

    #[test]
    fn difference_points_uphill_and_matches_analytic_scale() {
        let (w, f) = reference_field();
        let p = Vec2::new(33.0, 18.0);
        let (_, d) = f.value_and_difference(&w, p);
        let (_, g) = f.value_and_gradient(&w, p);
        assert!(d.x < 0.0 && d.y < 0.0, "uphill is toward (30, 15)");
        // The central difference approximates twice the derivative.
        assert!((d.x - g.x).abs() < 0.05 * g.x.abs());
        assert!((d.y - g.y).abs() < 0.05 * g.y.abs());
        assert_eq!(f.value_and_difference(&w, p).0, f.value(&w, p));
    }

    #[test]
    fn lanes_match_the_scalar_samples() {
        // f64 (exponentials by libm in both): the lanes are the scalar formulas exactly.
        let (w, f) = reference_field();
        let many: Field<f64, 6> = Field::new(
            &w,
            20.0,
            (0..6).map(|k| Attractor::new(5.0 + 9.0 * k as f64, 30.0, 7.0, 1.0)),
        );
        let mut pts = std::vec::Vec::new();
        for x in -3..63 {
            for y in 0..60 {
                pts.push(w.wrap(Vec2::new(x as f64, y as f64)));
                pts.push(w.wrap(Vec2::new(x as f64 + 0.37, 59.0 - y as f64 * 0.99)));
            }
        }
        type V = <f64 as Real>::Lanes;
        let run = |f: &Field<f64, 6>, sampling, qx: [f64; LANES], qy: [f64; LANES]| {
            let (v, gx, gy) = f.context_lanes(&w, sampling, V::from_array(qx), V::from_array(qy));
            (v.to_array(), gx.to_array(), gy.to_array())
        };
        let f6: Field<f64, 6> = Field::new(&w, 20.0, (0..3).map(|k| f.attractor_for_test(k)));
        let (mut seam_differs, mut exact) = (0usize, 0usize);
        for chunk in pts.chunks_exact(LANES) {
            let qx: [f64; LANES] = core::array::from_fn(|l| chunk[l].x);
            let qy: [f64; LANES] = core::array::from_fn(|l| chunk[l].y);
            let pos = run(&f6, ContextSampling::Position, qx, qy);
            let lat = run(&f6, ContextSampling::Lattice, qx, qy);
            let ana = run(&f6, ContextSampling::Analytic, qx, qy);
            let six = run(&many, ContextSampling::Position, qx, qy);
            for (l, p) in chunk.iter().enumerate() {
                let r = Vec2::new(p.x.round_even(), p.y.round_even());
                for ((v, g), got) in [
                    (
                        f.value_and_difference(&w, *p),
                        (pos.0[l], pos.1[l], pos.2[l]),
                    ),
                    (
                        f.value_and_difference(&w, r),
                        (lat.0[l], lat.1[l], lat.2[l]),
                    ),
                    (f.value_and_gradient(&w, *p), (ana.0[l], ana.1[l], ana.2[l])),
                    (
                        many.value_and_difference(&w, *p),
                        (six.0[l], six.1[l], six.2[l]),
                    ),
                ] {
                    // The value bit for bit; the slope within 1e-12 of the scalar's (the
                    // lanes take the factor's polynomial, and within a unit of an attractor's
                    // half-world seam the wrapped sample alone directly).
                    assert_eq!(v, got.0, "{p:?}");
                    let scale = 2.0 * 20.0 / (7.0 * (2.0 * core::f64::consts::PI).sqrt());
                    assert!(
                        (g.x - got.1).abs() <= 1e-12 * scale,
                        "{p:?}: {} {}",
                        g.x,
                        got.1
                    );
                    assert!(
                        (g.y - got.2).abs() <= 1e-12 * scale,
                        "{p:?}: {} {}",
                        g.y,
                        got.2
                    );
                    seam_differs += usize::from((g.x, g.y) != (got.1, got.2));
                    exact += usize::from((g.x, g.y) == (got.1, got.2));
                }
            }
        }
        // (The lanes take the factor's polynomial where |2 w d| ≤ 1, so most differ in the
        // last bits; all are within 1e-12.)
        assert!(exact + seam_differs > 0);
        // f32 (the lanes' own exponential): within a few ulp of the field's scale.
        let wf = World::new(60.0f32).unwrap();
        let ff: Field<f32, 3> = Field::new(
            &wf,
            20.0,
            [
                Attractor::new(30.0, 15.0, 7.0, 1.0),
                Attractor::new(30.0, 45.0, 7.0, 2.0),
                Attractor::new(30.0, 30.0, 15.0, 0.5),
            ]
            .into_iter(),
        );
        let scale = 2.0 * 20.0 / (7.0 * (2.0 * core::f32::consts::PI).sqrt());
        type W = <f32 as Real>::Lanes;
        for chunk in pts.chunks_exact(LANES) {
            let qx: [f32; LANES] = core::array::from_fn(|l| chunk[l].x as f32);
            let qy: [f32; LANES] = core::array::from_fn(|l| chunk[l].y as f32);
            let (v, gx, gy) = ff.context_lanes(
                &wf,
                ContextSampling::Lattice,
                W::from_array(qx),
                W::from_array(qy),
            );
            let (v, gx, gy) = (v.to_array(), gx.to_array(), gy.to_array());
            for l in 0..LANES {
                let r = Vec2::new(qx[l].round_even(), qy[l].round_even());
                let (v0, g0) = ff.value_and_difference(&wf, r);
                for (a, b) in [(v[l], v0), (gx[l], g0.x), (gy[l], g0.y)] {
                    assert!(
                        (a - b).abs() <= 8.0 * f32::EPSILON * scale,
                        "{a} vs {b} at {r:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn three_exponential_difference_matches_five_samples() {
        let (w, f) = reference_field();
        for x in 0..60 {
            for y in 0..60 {
                let p = Vec2::new(x as f64, y as f64);
                let (v, d) = f.value_and_difference(&w, p);
                let (v0, d0) = f.value_and_difference_direct(&w, p);
                assert_eq!(v, v0);
                let scale = v0.abs().max(1e-300);
                assert!(
                    (d.x - d0.x).abs() <= 1e-12 * scale,
                    "{p:?}: {d:?} vs {d0:?}"
                );
                assert!((d.y - d0.y).abs() <= 1e-12 * scale, "{p:?}");
            }
        }
        // Across the seam (the far side of the torus from (30, 15) is y = 45 ± 1).
        for y in [44.6, 45.0, 45.4] {
            let p = Vec2::new(30.0, y);
            let (d, d0) = (
                f.value_and_difference(&w, p).1,
                f.value_and_difference_direct(&w, p).1,
            );
            assert!((d - d0).norm() <= 1e-12 * d0.norm().max(1e-300), "{p:?}");
        }
    }
}
