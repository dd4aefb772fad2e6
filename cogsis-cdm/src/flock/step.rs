//! The general synchronous step: a snapshot of the agents (in cell order with the grid),
//! their neighbour sums from the grid or from all pairs, then the lane update.

use crate::lanes::LANES;
use crate::scalar::{Real, Vec2};

use super::Core;
use super::agent::Agent;
use super::context::Sample;
use super::fixed::{Acc, to_fixed};

impl<T: Real, const A: usize> Core<T, A> {
    /// One synchronous step over the given storage (all slices at least `agents.len()` long;
    /// `cells` at least the grid's cell count; `acc`, for the all-pairs search, at least
    /// `agents.len()` and zeroed).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step(
        &mut self,
        agents: &mut [Agent<T>],
        samples: &mut [Sample<T>],
        pos: &mut [Vec2<T>],
        dir: &mut [[i32; 2]],
        items: &mut [u32],
        cells: &mut [u32],
        acc: Option<&mut [Acc]>,
    ) {
        let n = agents.len();
        self.sample_context(agents, samples);
        let samples = &mut samples[..n];
        let pos = &mut pos[..n];
        let dir = &mut dir[..n];
        let items = &mut items[..n];
        let grid = self.grid;
        let hs = self.fixed.heading_scale;
        if let Some(g) = &grid {
            // The snapshot itself in cell order (a counting sort): a cell's agents are
            // contiguous in `pos`/`dir`, so the block scan reads consecutive memory;
            // `items[slot]` is the agent at that slot.
            g.count(agents.iter().map(|a| a.position), cells);
            for (i, a) in agents.iter().enumerate() {
                let s = g.take_slot(a.position, cells);
                if let (Some(p), Some(d), Some(it)) =
                    (pos.get_mut(s), dir.get_mut(s), items.get_mut(s))
                {
                    *p = a.position;
                    let h = a.heading + a.average_heading;
                    *d = [to_fixed(h.x * hs), to_fixed(h.y * hs)];
                    *it = i as u32;
                }
            }
        } else {
            for ((a, p), d) in agents.iter().zip(pos.iter_mut()).zip(dir.iter_mut()) {
                *p = a.position;
                let h = a.heading + a.average_heading;
                *d = [to_fixed(h.x * hs), to_fixed(h.y * hs)];
            }
        }
        let pos: &[Vec2<T>] = pos;
        let dir: &[[i32; 2]] = dir;
        let items: &[u32] = items;
        let recompute = self
            .steps
            .is_multiple_of(u64::from(self.motive.update_every));
        let mut occupancy = [0u32; A];
        let mut pairs = 0u64;
        match (&grid, acc) {
            (None, Some(acc)) => {
                // All pairs: every unordered pair once into the per-agent accumulators, then
                // the agents, `LANES` at a time.
                // (The callers hand in zeroed accumulators.)
                let acc = &mut acc[..n];
                self.pair_tiles(pos, dir, acc);
                for ((chunk, smp), accs) in agents
                    .chunks_mut(LANES)
                    .zip(samples.chunks_mut(LANES))
                    .zip(acc.chunks(LANES))
                {
                    let mut block = [Acc::default(); LANES];
                    for (b, a) in block.iter_mut().zip(accs) {
                        *b = *a;
                        pairs += u64::from(a.count);
                    }
                    let idx: [usize; LANES] = core::array::from_fn(|l| l);
                    let count = chunk.len();
                    self.update_lanes(chunk, smp, &idx, &block, count, recompute, &mut occupancy);
                }
            }
            (grid, _) => {
                // Blocks of `LANES` slots (cell order with the grid): their neighbour sums from
                // the snapshot, then their update. Without a grid (and without accumulators)
                // every other agent is a candidate.
                for (b, its) in (0..n).step_by(LANES).zip(items.chunks(LANES)) {
                    let mut block = [Acc::default(); LANES];
                    for (o, k) in block.iter_mut().zip(b..(b + LANES).min(n)) {
                        let qi = pos[k];
                        let mut visit = |lo: usize, hi: usize| {
                            for (s, (&qj, &dj)) in
                                (lo..hi).zip(pos[lo..hi].iter().zip(&dir[lo..hi]))
                            {
                                if s != k {
                                    self.accumulate(qi, qj, dj, o);
                                }
                            }
                        };
                        match grid {
                            Some(g) => g.for_each_range(qi, cells, visit),
                            None => visit(0, n),
                        }
                        pairs += u64::from(o.count);
                    }
                    let idx: [usize; LANES] = core::array::from_fn(|l| match grid {
                        Some(_) => its.get(l).map_or(0, |&i| i as usize),
                        None => b + l,
                    });
                    let count = (n - b).min(LANES);
                    self.update_lanes(
                        agents,
                        samples,
                        &idx,
                        &block,
                        count,
                        recompute,
                        &mut occupancy,
                    );
                }
            }
        }
        self.finish(pairs, occupancy);
    }
}
