//! Neighbour search on the torus: every other agent within the neighbourhood radius.
//!
//! Two strategies find the same neighbour sets; the flock accumulates neighbour sums exactly
//! (order-independent), so its state is bit-identical whichever is used:
//! - [`NeighbourSearch::AllPairs`]: test every pair, O(N²), fastest for small flocks;
//! - [`NeighbourSearch::Grid`]: a uniform grid (cell list) on the torus with cells at least
//!   as wide as the radius, rebuilt each step by a counting sort, O(N) at fixed density. Each
//!   agent scans its 3 × 3 block of cells.
//!
//! [`NeighbourSearch::Auto`] (the default) takes the grid from
//! [`AUTO_GRID_MIN_AGENTS`] agents on, when the world is at least 3 cells wide.

use crate::scalar::{Real, Vec2};
use crate::world::World;

/// How the flock finds each agent's neighbours.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NeighbourSearch {
    /// All pairs below [`AUTO_GRID_MIN_AGENTS`] agents, the grid from there on.
    #[default]
    Auto,
    /// Test every pair.
    AllPairs,
    /// Uniform grid; falls back to all pairs (same results) when the world is narrower than
    /// three cells of the radius or the flock has no room for the cell table.
    Grid,
}

/// Flock size from which [`NeighbourSearch::Auto`] uses the grid. Measured with
/// `cargo bench -p cogsis-benches --bench flock` (group `flock/search`, f32, one step; the
/// all-pairs search visits each pair once): the compact 15-agent reference flock is faster
/// with all pairs (2.0 µs against 3.6 µs with a 7 × 7 grid), and so are 25 agents spread at
/// the reference world's density (2.9 µs against 3.4 µs), while 50 agents are faster with the
/// grid (6.6 µs against 7.0 µs; 1,000 agents: 0.14 ms against 3.0 ms). The crossover
/// lies between, so the grid starts at 32.
pub const AUTO_GRID_MIN_AGENTS: usize = 32;

/// A grid planned for one world and radius.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid<T> {
    k: usize,
    /// Cells per unit of length, in `f64`: the cell index of an `f32` coordinate must not
    /// round across a cell boundary by more than the planning margin (in `f32`, `x · scale`
    /// rounds by up to `k · 2⁻²⁴` cells, which beats the 10⁻⁶ margin from 17 cells on).
    scale: f64,
    _scalar: core::marker::PhantomData<T>,
}

impl<T: Real> Grid<T> {
    /// The grid for `world` and neighbourhood `radius` using at most `capacity` cells, or
    /// `None` when fewer than 3 × 3 cells fit.
    pub(crate) fn plan(world: &World<T>, radius: T, capacity: usize) -> Option<Self> {
        // A hair wider than the radius so rounding can never put a neighbour two cells away.
        let per_side = libm::floor(world.size().to_f64() / radius.to_f64() * (1.0 - 1e-6));
        let by_capacity = isqrt(capacity);
        let k = if per_side >= by_capacity as f64 {
            by_capacity
        } else {
            per_side as usize
        };
        if k < 3 {
            return None;
        }
        Some(Grid {
            k,
            scale: k as f64 / world.size().to_f64(),
            _scalar: core::marker::PhantomData,
        })
    }

    /// Cells the grid uses.
    pub(crate) fn cells(&self) -> usize {
        self.k * self.k
    }

    #[inline]
    fn axis(&self, x: T) -> usize {
        let c = x.to_f64() * self.scale;
        // Saturating casts: negative/NaN → 0; clamp the top edge.
        let c = c as usize;
        if c >= self.k { self.k - 1 } else { c }
    }

    #[inline]
    fn cell(&self, p: Vec2<T>) -> (usize, usize) {
        (self.axis(p.x), self.axis(p.y))
    }

    /// First half of the counting sort: afterwards `cells[c]` is the start of cell c in the
    /// cell-ordered list of `positions` (the exclusive prefix sum of the cell counts).
    /// `cells` holds at least `self.cells()` entries.
    pub(crate) fn count(&self, positions: impl Iterator<Item = Vec2<T>>, cells: &mut [u32]) {
        let cells = &mut cells[..self.cells()];
        cells.fill(0);
        for p in positions {
            cells[self.index(p)] += 1;
        }
        let mut running = 0u32;
        for c in cells.iter_mut() {
            let n = *c;
            *c = running;
            running += n;
        }
    }

    /// Second half, one agent at a time: the slot of the next agent at `p` in the
    /// cell-ordered list. After every agent has taken its slot, `cells[c]` is the end of
    /// cell c.
    #[inline]
    pub(crate) fn take_slot(&self, p: Vec2<T>, cells: &mut [u32]) -> usize {
        let slot = &mut cells[self.index(p)];
        let s = *slot as usize;
        *slot += 1;
        s
    }

    /// Counting sort of the agents into cells. Afterwards `items` lists agent indices cell
    /// by cell and `cells[c]` is the end of cell c in `items`. `items` holds at least
    /// `pos.len()` entries, `cells` at least `self.cells()`.
    #[cfg(test)]
    pub(crate) fn build(&self, pos: &[Vec2<T>], items: &mut [u32], cells: &mut [u32]) {
        self.count(pos.iter().copied(), cells);
        for (i, p) in pos.iter().enumerate() {
            items[self.take_slot(*p, cells)] = i as u32;
        }
    }

    #[inline]
    fn index(&self, p: Vec2<T>) -> usize {
        let (cx, cy) = self.cell(p);
        cy * self.k + cx
    }

    /// Calls `visit(lo, hi)` for the ranges of `items` holding the agents in the 3 × 3
    /// block of cells around `q` (a superset of the agents within the radius of `q`,
    /// including the agent at `q` itself): one range per row of the block, two where the row
    /// wraps. Inlined into the caller's loop (no range array is built and copied back).
    #[inline(always)]
    pub(crate) fn for_each_range(
        &self,
        q: Vec2<T>,
        cells: &[u32],
        mut visit: impl FnMut(usize, usize),
    ) {
        let (cx, cy) = self.cell(q);
        let k = self.k;
        let start = |c: usize| if c == 0 { 0 } else { cells[c - 1] as usize };
        let end = |c: usize| cells[c] as usize;
        for dy in [k - 1, 0, 1] {
            let row = ((cy + dy) % k) * k;
            if cx >= 1 && cx + 1 < k {
                visit(start(row + cx - 1), end(row + cx + 1));
            } else if cx == 0 {
                visit(start(row), end(row + 1));
                visit(start(row + k - 1), end(row + k - 1));
            } else {
                visit(start(row), end(row));
                visit(start(row + k - 2), end(row + k - 1));
            }
        }
    }

    /// Calls `visit(j)` for every agent j in the 3 × 3 block of cells around `q`.
    #[cfg(test)]
    pub(crate) fn for_each_candidate(
        &self,
        q: Vec2<T>,
        items: &[u32],
        cells: &[u32],
        mut visit: impl FnMut(usize),
    ) {
        self.for_each_range(q, cells, |a, b| {
            for &j in &items[a..b] {
                visit(j as usize);
            }
        });
    }
}

fn isqrt(n: usize) -> usize {
    let mut r = libm::sqrt(n as f64) as usize;
    while r * r > n {
        r -= 1;
    }
    while (r + 1) * (r + 1) <= n {
        r += 1;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_finds_the_same_neighbours_as_all_pairs() {
        let w = World::new(60.0f32).unwrap();
        let mut pos = [Vec2::ZERO; 200];
        let mut s = 12345u32;
        for p in pos.iter_mut() {
            s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let x = (s >> 8) as f32 / (1u32 << 24) as f32 * 60.0;
            s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let y = (s >> 8) as f32 / (1u32 << 24) as f32 * 60.0;
            *p = Vec2::new(x, y);
        }
        let g = Grid::plan(&w, 8.4, 1000).unwrap();
        assert_eq!(g.cells(), 49);
        let (mut items, mut cells) = ([0u32; 200], [0u32; 49]);
        g.build(&pos, &mut items, &mut cells);
        let r_sq = 8.4f32 * 8.4;
        for (i, &qi) in pos.iter().enumerate() {
            let near = |j: &usize| *j != i && w.distance_sq(qi, pos[*j]) <= r_sq;
            let a: std::vec::Vec<usize> = (0..pos.len()).filter(near).collect();
            let mut b = std::vec::Vec::new();
            g.for_each_candidate(qi, &items, &cells, |j| b.push(j));
            let total = b.len();
            b.sort_unstable();
            b.dedup();
            assert_eq!(total, b.len(), "no agent visited twice");
            b.retain(near);
            assert_eq!(a, b, "agent {i}");
        }
        assert!(Grid::plan(&w, 25.0, 1000).is_none(), "2 cells per side");
        assert_eq!(Grid::plan(&w, 1.0, 8).map(|g| g.cells()), None);
        assert_eq!(Grid::plan(&w, 1.0, 10).map(|g| g.cells()), Some(9));
        assert_eq!(isqrt(48), 6);
        assert_eq!(isqrt(49), 7);
    }
}
