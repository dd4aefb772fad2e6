//! The agents' context samples (`Sample`): the field and its slope at each agent's sampling
//! point, taken afresh only where the point moved or the strengths changed.

use crate::attractor::ContextSampling;
use crate::lanes::{LANES, LaneExt, Lanes, Pack};
use crate::scalar::{Real, Vec2};

use super::Core;
use super::agent::Agent;

/// An agent's context sample: the field at its sampling point (for habituation) and the
/// field's unscaled slope there, kept from step to step and taken afresh only when the
/// agent's sampling point or the strengths change. With [`ContextSampling::Lattice`] (the
/// default) the point is the agent's position rounded to the integer lattice, which a slow
/// agent keeps for several steps: in the running reference flock 84 % of the agents sample
/// where they sampled the step before. Reusing a sample changes nothing: it depends on the
/// point and the strengths alone, and the lanes give every agent's sample the same bits
/// whatever its lane-mates (see `Field::context_lanes`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Sample<T> {
    /// Where it was taken (NaN: not yet).
    pub(super) point: Vec2<T>,
    pub(super) value: T,
    pub(super) slope: Vec2<T>,
}

impl<T: Real> Sample<T> {
    /// No sample yet.
    pub(super) fn none() -> Self {
        Sample {
            point: Vec2::new(T::nan(), T::nan()),
            value: T::ZERO,
            slope: Vec2::ZERO,
        }
    }
}

impl<T: Real, const A: usize> Core<T, A> {
    /// Takes the context sample of every agent whose sampling point moved (or of every
    /// agent if the strengths changed), [`LANES`] at a time. Whatever the update order, an
    /// agent samples at its own position before its update, which nobody else changes.
    pub(super) fn sample_context(&mut self, agents: &[Agent<T>], samples: &mut [Sample<T>]) {
        let all = core::mem::take(&mut self.resample);
        let n = agents.len().min(samples.len());
        let mut idx = [0usize; LANES];
        let mut k = 0;
        for b in (0..n).step_by(LANES) {
            let at = |l: usize| agents.get(b + l).map_or(Vec2::ZERO, |a| a.position);
            let (px, py) = self.sampling_point(
                T::Lanes::from_fn(|l| at(l).x),
                T::Lanes::from_fn(|l| at(l).y),
            );
            let (px, py) = (px.to_array(), py.to_array());
            for l in 0..LANES.min(n - b) {
                let i = b + l;
                let p = Vec2::new(px[l], py[l]);
                if all || samples[i].point != p {
                    samples[i].point = p;
                    idx[k] = i;
                    k += 1;
                    if k == LANES {
                        self.sample_block(agents, samples, &idx, k);
                        k = 0;
                    }
                }
            }
        }
        if k > 0 {
            self.sample_block(agents, samples, &idx, k);
        }
    }

    /// Where the context samples the field for agents at `(qx, qy)`.
    #[inline(always)]
    fn sampling_point<P: Pack<T>>(&self, qx: P, qy: P) -> (P, P) {
        if self.sampling == ContextSampling::Lattice {
            (qx.round_even(), qy.round_even())
        } else {
            (qx, qy)
        }
    }

    /// The context samples of agents `idx[..count]` in one pack of lanes (padding lanes
    /// repeat the first agent, which keeps the lanes' bounding box tight).
    #[inline(always)]
    fn sample_block(
        &self,
        agents: &[Agent<T>],
        samples: &mut [Sample<T>],
        idx: &[usize; LANES],
        count: usize,
    ) {
        let at = |l: usize| {
            let i = if l < count { idx[l] } else { idx[0] };
            agents.get(i).map_or(Vec2::ZERO, |a| a.position)
        };
        let qx = T::Lanes::from_fn(|l| at(l).x);
        let qy = T::Lanes::from_fn(|l| at(l).y);
        let (value, gx, gy) = self.field.context_lanes(&self.world, self.sampling, qx, qy);
        let (value, gx, gy) = (value.to_array(), gx.to_array(), gy.to_array());
        for (l, &i) in idx.iter().enumerate().take(count) {
            if let Some(s) = samples.get_mut(i) {
                s.value = value[l];
                s.slope = Vec2::new(gx[l], gy[l]);
            }
        }
    }

    /// Takes afresh the context samples of the agents (at `x[i], y[i]`, `i < n`) whose
    /// sampling point moved, or of all of them if the strengths changed, [`LANES`] at a
    /// time.
    pub(super) fn refresh_samples(
        &mut self,
        x: &[T],
        y: &[T],
        n: usize,
        samples: &mut [Sample<T>],
    ) {
        type V<T> = <T as Real>::Lanes;
        let all = core::mem::take(&mut self.resample);
        let n = n.min(samples.len()).min(x.len()).min(y.len());
        let mut idx = [0usize; LANES];
        let mut k = 0;
        let lanes = |a: &[T], c: usize| {
            V::<T>::from_array(a[c..].first_chunk().copied().unwrap_or([T::ZERO; LANES]))
        };
        for c in (0..n).step_by(LANES) {
            let live = (n - c).min(LANES);
            let (px, py) = self.sampling_point(lanes(x, c), lanes(y, c));
            let key = |l: usize, f: fn(&Vec2<T>) -> T| {
                samples.get(c + l).map_or(T::ZERO, |s| f(&s.point))
            };
            let (kx, ky) = (
                V::<T>::from_fn(|l| key(l, |p| p.x)),
                V::<T>::from_fn(|l| key(l, |p| p.y)),
            );
            // A NaN key (no sample yet) is never the same.
            let same = V::<T>::mask_bits(px.le(kx) & px.ge(kx) & py.le(ky) & py.ge(ky));
            let mut moved = if all { u32::MAX } else { !same } & (u32::MAX >> (32 - live));
            if moved == 0 {
                continue;
            }
            let (px, py) = (px.to_array(), py.to_array());
            while moved != 0 {
                let l = moved.trailing_zeros() as usize;
                moved &= moved - 1;
                if let Some(s) = samples.get_mut(c + l) {
                    s.point = Vec2::new(px[l], py[l]);
                }
                idx[k] = c + l;
                k += 1;
                if k == LANES {
                    self.sample_at::<T::Lanes>(x, y, samples, &idx, k);
                    k = 0;
                }
            }
        }
        if k > 0 {
            if k <= <T::Few as Pack<T>>::WIDTH {
                // A few agents (the common case: 2.4 of 15 a step in the running reference
                // flock): a narrower pack, the same bits per lane at half the work for f32.
                self.sample_at::<T::Few>(x, y, samples, &idx, k);
            } else {
                self.sample_at::<T::Lanes>(x, y, samples, &idx, k);
            }
        }
    }

    /// The context samples of agents `idx[..count]` (at `x[i], y[i]`; `count` at most
    /// `P::WIDTH`) in one pack `P` (padding lanes repeat the first agent, which keeps the
    /// lanes' bounding box tight). A lane's sample does not depend on the pack's width or
    /// its lane-mates (see `Field::context_lanes`).
    #[inline(always)]
    fn sample_at<P: Pack<T>>(
        &self,
        x: &[T],
        y: &[T],
        samples: &mut [Sample<T>],
        idx: &[usize; LANES],
        count: usize,
    ) {
        let at = |a: &[T], l: usize| {
            let i = if l < count { idx[l] } else { idx[0] };
            a.get(i).copied().unwrap_or(T::ZERO)
        };
        let qx = P::from_fn(|l| at(x, l));
        let qy = P::from_fn(|l| at(y, l));
        let (value, gx, gy) = self.field.context_lanes(&self.world, self.sampling, qx, qy);
        for (l, &i) in idx.iter().enumerate().take(count.min(P::WIDTH)) {
            if let Some(s) = samples.get_mut(i) {
                s.value = value.lane(l);
                s.slope = Vec2::new(gx.lane(l), gy.lane(l));
            }
        }
    }
}
