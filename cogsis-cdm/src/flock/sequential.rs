//! The sequential step ([`UpdateOrder::Sequential`]): agent by agent in storage
//! order, in place.

use crate::lanes::LANES;
use crate::scalar::{Real, Vec2};

use super::Core;
#[cfg(doc)]
use super::UpdateOrder;
use super::agent::Agent;
use super::context::Sample;
use super::fixed::to_fixed;
use super::small::DIAGONAL_MAX;

impl<T: Real, const A: usize> Core<T, A> {
    /// One sequential step ([`UpdateOrder::Sequential`]): agent by agent in storage order, in
    /// place. `pos` and `dir` (at least `agents.len()` long) hold each agent's position and
    /// fixed-point heading sum as they are now, refreshed after each agent's update; agent i's
    /// neighbour sums are taken from them (all pairs, the same arithmetic as the grid
    /// search's pairs) and its update is the synchronous step's lane update for one lane.
    pub(super) fn step_sequential(
        &mut self,
        agents: &mut [Agent<T>],
        samples: &mut [Sample<T>],
        pos: &mut [Vec2<T>],
        dir: &mut [[i32; 2]],
    ) {
        self.sample_context(agents, samples);
        let n = agents
            .len()
            .min(pos.len())
            .min(dir.len())
            .min(samples.len());
        let hs = self.fixed.heading_scale;
        let fixed_heading = |a: &Agent<T>| {
            let h = a.heading + a.average_heading;
            [to_fixed(h.x * hs), to_fixed(h.y * hs)]
        };
        for ((a, p), d) in agents.iter().zip(pos.iter_mut()).zip(dir.iter_mut()) {
            *p = a.position;
            *d = fixed_heading(a);
        }
        let recompute = self
            .steps
            .is_multiple_of(u64::from(self.motive.update_every));
        let mut occupancy = [0u32; A];
        let mut pairs = 0u64;
        if n <= DIAGONAL_MAX {
            // A small flock: the snapshot as lanes on the stack, refreshed agent by agent.
            const W: usize = DIAGONAL_MAX + LANES;
            let (mut xs, mut ys) = ([T::ZERO; W], [T::ZERO; W]);
            let (mut hxs, mut hys) = ([0i32; W], [0i32; W]);
            for (k, (p, d)) in pos[..n].iter().zip(&dir[..n]).enumerate() {
                (xs[k], ys[k], hxs[k], hys[k]) = (p.x, p.y, d[0], d[1]);
            }
            for i in 0..n {
                let chunk = |j: usize| {
                    (
                        xs[j..].first_chunk::<LANES>().copied().unwrap_or_default(),
                        ys[j..].first_chunk::<LANES>().copied().unwrap_or_default(),
                        hxs[j..].first_chunk::<LANES>().copied().unwrap_or_default(),
                        hys[j..].first_chunk::<LANES>().copied().unwrap_or_default(),
                    )
                };
                let sums = self.row_sums(i, Vec2::new(xs[i], ys[i]), n, chunk);
                pairs += u64::from(sums.count);
                if let (Some(a), Some(smp)) = (agents.get_mut(i), samples.get_mut(i)) {
                    self.update_one(a, smp, &sums, recompute, &mut occupancy);
                    let d = fixed_heading(a);
                    (xs[i], ys[i], hxs[i], hys[i]) = (a.position.x, a.position.y, d[0], d[1]);
                }
            }
        } else {
            for i in 0..n {
                let chunk = |j: usize| {
                    let get = |l: usize| pos.get(j + l).zip(dir.get(j + l));
                    (
                        core::array::from_fn(|l| get(l).map_or(T::ZERO, |(p, _)| p.x)),
                        core::array::from_fn(|l| get(l).map_or(T::ZERO, |(p, _)| p.y)),
                        core::array::from_fn(|l| get(l).map_or(0, |(_, d)| d[0])),
                        core::array::from_fn(|l| get(l).map_or(0, |(_, d)| d[1])),
                    )
                };
                let sums = self.row_sums(i, pos[i], n, chunk);
                pairs += u64::from(sums.count);
                if let (Some(a), Some(smp)) = (agents.get_mut(i), samples.get_mut(i)) {
                    self.update_one(a, smp, &sums, recompute, &mut occupancy);
                    pos[i] = a.position;
                    dir[i] = fixed_heading(a);
                }
            }
        }
        self.finish(pairs, occupancy);
    }
}
