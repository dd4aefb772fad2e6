//! The synchronous step of a small all-pairs flock (up to `DIAGONAL_MAX` agents): the
//! agents in lanes on the stack and the pairs scanned by diagonals (`DiagBatch`).

use crate::lanes::{LANES, Lanes, Pack};
use crate::lattice::LatticeForce;
#[cfg(doc)]
use crate::neighbours::AUTO_GRID_MIN_AGENTS;
use crate::scalar::{Real, Vec2};

use super::Core;
use super::agent::Agent;
use super::context::Sample;
use super::fixed::{HEADING_UNIT, unfix};
use super::pairs::{BATCH, TILE};
use super::update::{AgentPack, SumPack};

/// Agents up to which the all-pairs search scans by diagonals (`Core::step_small` and its
/// `Core::diagonals`; every flock below [`AUTO_GRID_MIN_AGENTS`] = 32).
pub(super) const DIAGONAL_MAX: usize = TILE;

/// The pairs of the diagonal scan within the lattice range, packed for the lane evaluation
/// of their forces, and the force sums of the (at most [`DIAGONAL_MAX`]) agents. A pair's
/// second agent is kept as the slot `l + k` of diagonal `k` (agent `(l + k) mod N`, below
/// `2 N`): the slots past N are folded onto their agents once, by [`fold`](Self::fold).
struct DiagBatch<T> {
    zx: [T; BATCH],
    zy: [T; BATCH],
    i: [u8; BATCH],
    j: [u8; BATCH],
    len: usize,
    fx: [i64; 2 * DIAGONAL_MAX],
    fy: [i64; 2 * DIAGONAL_MAX],
}

impl<T: Real> DiagBatch<T> {
    fn new() -> Self {
        DiagBatch {
            zx: [T::ZERO; BATCH],
            zy: [T::ZERO; BATCH],
            i: [0; BATCH],
            j: [0; BATCH],
            len: 0,
            fx: [0; 2 * DIAGONAL_MAX],
            fy: [0; 2 * DIAGONAL_MAX],
        }
    }

    /// Adds the sums of slots `n..2n` to agents `0..n` (and clears them).
    #[inline(always)]
    fn fold(&mut self, n: usize) {
        for m in n..(2 * n).min(2 * DIAGONAL_MAX) {
            self.fx[m - n] += core::mem::take(&mut self.fx[m]);
            self.fy[m - n] += core::mem::take(&mut self.fy[m]);
        }
    }

    /// Appends the pair `(i, j)` (agent `i` and slot `j`, both below 2 [`DIAGONAL_MAX`])
    /// with offset `(zx, zy)`; the caller flushes before the batch is full.
    #[inline(always)]
    fn push(&mut self, zx: T, zy: T, i: usize, j: usize) {
        let at = self.len % BATCH;
        self.zx[at] = zx;
        self.zy[at] = zy;
        self.i[at] = i as u8;
        self.j[at] = j as u8;
        self.len = at + 1;
    }

    /// Evaluates the batch's forces [`LANES`] at a time and adds each to agent i's sum and
    /// its negation to agent j's.
    #[inline(always)]
    fn flush(&mut self, lattice: &LatticeForce<T>, force_scale: T) {
        if lattice.is_even() {
            self.flush_as::<true>(lattice, force_scale);
        } else {
            self.flush_as::<false>(lattice, force_scale);
        }
    }

    /// [`flush`](Self::flush) for a lattice with `is_even() == EVEN`.
    #[inline(always)]
    fn flush_as<const EVEN: bool>(&mut self, lattice: &LatticeForce<T>, force_scale: T) {
        let scale = <T::Lanes as Pack<T>>::splat(force_scale);
        let len = self.len.min(BATCH);
        for k in (0..len).step_by(LANES) {
            let chunk = |a: &[T; BATCH]| {
                T::Lanes::from_array(a[k..].first_chunk().copied().unwrap_or([T::ZERO; LANES]))
            };
            let (zx, zy) = (chunk(&self.zx), chunk(&self.zy));
            let (fx, fy) = lattice.pair_term_lanes_as::<_, EVEN>(zx, zy);
            let tx = (fx * scale).trunc_i32();
            let ty = (fy * scale).trunc_i32();
            for l in 0..LANES.min(len - k) {
                let (i, j) = (
                    usize::from(self.i[k + l]) % (2 * DIAGONAL_MAX),
                    usize::from(self.j[k + l]) % (2 * DIAGONAL_MAX),
                );
                let (x, y) = (i64::from(tx[l]), i64::from(ty[l]));
                self.fx[i] += x;
                self.fy[i] += y;
                self.fx[j] -= x;
                self.fy[j] -= y;
            }
        }
        self.len = 0;
    }
}

impl<T: Real, const A: usize> Core<T, A> {
    /// The synchronous step of an all-pairs flock of at most [`DIAGONAL_MAX`] agents (every
    /// flock below [`AUTO_GRID_MIN_AGENTS`] with the automatic search), from one snapshot of
    /// the agents in lanes on the stack: context samples, neighbour sums, update.
    ///
    /// The pairs are visited by diagonals, each unordered pair once: for `k = 1..=N/2`,
    /// lane `l` holds the pair `(l, (l + k) mod N)` (for even N the last diagonal only its
    /// first N/2 lanes), so the N(N − 1)/2 pairs fill ⌈N/8⌉ chunks of [`LANES`] per diagonal
    /// (14 chunks for the reference flock's 105 pairs). The pairs within the lattice range
    /// are packed into a batch whose forces are evaluated [`LANES`] at a time (7 chunks for
    /// the reference flock) and summed per agent in `i64`. The heading sums and counts start
    /// from everybody's (the total minus one's own, N − 1; below 2³⁰, so in `i32`) and take
    /// off the pairs beyond the neighbourhood radius, which in a flock are few. All sums are
    /// the exact sums of the general search ([`pair_tiles`](Self::pair_tiles)): the term for
    /// `(b, a)` is exactly the negated term for `(a, b)`, and each sum is of integers.
    pub(super) fn step_small(&mut self, agents: &mut [Agent<T>], samples: &mut [Sample<T>]) {
        type V<T> = <T as Real>::Lanes;
        /// Slots: `DIAGONAL_MAX` agents, the first half again, a chunk of slack.
        const W: usize = DIAGONAL_MAX + DIAGONAL_MAX / 2 + LANES;
        const D: usize = DIAGONAL_MAX;
        let n = agents.len().min(samples.len()).min(DIAGONAL_MAX);
        if n == 0 {
            return;
        }
        let s = <V<T> as Pack<T>>::splat;
        let pad = n.div_ceil(LANES) * LANES;
        let load = |a: &[T], c: usize| {
            V::<T>::from_array(
                a[c..]
                    .first_chunk::<LANES>()
                    .copied()
                    .unwrap_or([T::ZERO; LANES]),
            )
        };
        let load_i =
            |a: &[i32], c: usize| a[c..].first_chunk::<LANES>().copied().unwrap_or([0; LANES]);
        // The snapshot: agent m mod N at slot m (the diagonals read partners up to N/2
        // slots on; the update's padding lanes repeat agents from the first on).
        let (mut x, mut y) = ([T::ZERO; W], [T::ZERO; W]);
        let (mut hx, mut hy) = ([T::ZERO; D], [T::ZERO; D]);
        let (mut ax, mut ay) = ([T::ZERO; D], [T::ZERO; D]);
        let (mut gx, mut gy) = ([T::ZERO; D], [T::ZERO; D]);
        let mut dv = [T::ZERO; D];
        for (m, a) in agents[..n].iter().enumerate() {
            (x[m], y[m]) = (a.position.x, a.position.y);
            (hx[m], hy[m]) = (a.heading.x, a.heading.y);
            (ax[m], ay[m]) = (a.average_heading.x, a.average_heading.y);
            (gx[m], gy[m]) = (a.goal_offset.x, a.goal_offset.y);
            dv[m] = a.divisor;
        }
        for m in n..(pad + n / 2).min(W) {
            // Slot m − N is filled already (m − N < m).
            (x[m], y[m]) = (x[m - n], y[m - n]);
            if m < pad.min(D) {
                (hx[m], hy[m]) = (hx[m - n], hy[m - n]);
                (ax[m], ay[m]) = (ax[m - n], ay[m - n]);
                (gx[m], gy[m]) = (gx[m - n], gy[m - n]);
                dv[m] = dv[m - n];
            }
        }
        // Fixed-point heading terms θ + φ (as `to_fixed`: the values are within ±2²⁵).
        let (mut tx, mut ty) = ([0i32; D], [0i32; D]);
        let hs = s(self.fixed.heading_scale);
        for c in (0..pad).step_by(LANES) {
            let (vx, vy) = (
                ((load(&hx, c) + load(&ax, c)) * hs).trunc_i32(),
                ((load(&hy, c) + load(&ay, c)) * hs).trunc_i32(),
            );
            if let (Some(ox), Some(oy)) = (
                tx[c..].first_chunk_mut::<LANES>(),
                ty[c..].first_chunk_mut::<LANES>(),
            ) {
                (*ox, *oy) = (vx, vy);
            }
        }
        // Neighbour sums.
        let (total_x, total_y) = tx[..n]
            .iter()
            .zip(&ty[..n])
            .fold((0i32, 0i32), |(a, b), (&u, &v)| (a + u, b + v));
        let (mut sum_x, mut sum_y) = ([0i32; D], [0i32; D]);
        for l in 0..n {
            (sum_x[l], sum_y[l]) = (total_x - tx[l], total_y - ty[l]);
        }
        let mut count = [n as i32 - 1; D];
        let mut batch = DiagBatch::<T>::new();
        self.diagonals(&x, &y, n, &mut batch, |a, b| {
            // A pair beyond the radius (rare in a flock): off both agents' sums.
            sum_x[a] -= tx[b];
            sum_y[a] -= ty[b];
            sum_x[b] -= tx[a];
            sum_y[b] -= ty[a];
            count[a] -= 1;
            count[b] -= 1;
        });
        // The context samples (independent of the pairs) between the scan and the last
        // batch's forces.
        self.refresh_samples(&x, &y, n, samples);
        batch.flush(&self.lattice, self.fixed.force_scale);
        batch.fold(n);
        // The update, `LANES` agents at a time.
        let recompute = self
            .steps
            .is_multiple_of(u64::from(self.motive.update_every));
        let fu = self.fixed.force_unit;
        let hu = s(T::from_f64(HEADING_UNIT));
        let none = Sample::none();
        for c in (0..n).step_by(LANES) {
            let live = (n - c).min(LANES);
            let old = AgentPack {
                qx: load(&x, c),
                qy: load(&y, c),
                hx: load(&hx, c),
                hy: load(&hy, c),
                avx: load(&ax, c),
                avy: load(&ay, c),
                gx: load(&gx, c),
                gy: load(&gy, c),
                divisor: load(&dv, c),
            };
            // Padding lanes (past N) hold copies of agents and zero sums: finite, dropped.
            let sums = SumPack {
                fgx: V::<T>::from_fn(|l| unfix::<T>(batch.fx[(c + l) % D], fu)),
                fgy: V::<T>::from_fn(|l| unfix::<T>(batch.fy[(c + l) % D], fu)),
                // `unfix` in lanes: the i32 sum rounded to `T` once, then scaled by 2⁻²⁴
                // (exact), as `T::from_f64(v as f64 · 2⁻²⁴)`.
                sx: V::<T>::from_i32(load_i(&sum_x, c)) * hu,
                sy: V::<T>::from_i32(load_i(&sum_y, c)) * hu,
                isolated: V::<T>::from_i32(load_i(&count, c)).le(s(T::ZERO)),
            };
            let sample = |l: usize| samples.get(c + l).copied().unwrap_or(none);
            let ctx = (
                V::<T>::from_fn(|l| sample(l).value),
                V::<T>::from_fn(|l| sample(l).slope.x),
                V::<T>::from_fn(|l| sample(l).slope.y),
            );
            let new = self.advance(&old, &sums, ctx, recompute, u32::MAX >> (32 - live));
            let (px, py) = (new.qx.to_array(), new.qy.to_array());
            if let (Some(ox), Some(oy)) = (
                x[c..].first_chunk_mut::<LANES>(),
                y[c..].first_chunk_mut::<LANES>(),
            ) {
                (*ox, *oy) = (px, py);
            }
            let (nx, ny) = (new.hx.to_array(), new.hy.to_array());
            let (avx, avy) = (new.avx.to_array(), new.avy.to_array());
            let (ngx, ngy) = (new.gx.to_array(), new.gy.to_array());
            let divisor = new.divisor.to_array();
            for (l, ag) in agents[c..c + live].iter_mut().enumerate() {
                *ag = Agent {
                    position: Vec2::new(px[l], py[l]),
                    heading: Vec2::new(nx[l], ny[l]),
                    average_heading: Vec2::new(avx[l], avy[l]),
                    goal_offset: Vec2::new(ngx[l], ngy[l]),
                    divisor: divisor[l],
                };
            }
        }
        // Occupancy after the move, the padding slots repeating agents (a tight box).
        for m in n..pad {
            (x[m], y[m]) = (x[m - n], y[m - n]);
        }
        let occupancy = self.occupancy_of(&x[..pad], &y[..pad], n);
        let pairs = count[..n].iter().map(|&c| c as u64).sum();
        self.finish(pairs, occupancy);
    }

    /// The diagonal scan of [`step_small`](Self::step_small) over agents at `x[m mod N],
    /// y[m mod N]` (slots up to `pad + N/2` filled): calls `far(a, b)` for every pair beyond
    /// the neighbourhood radius and packs the pairs within the lattice range into `batch`
    /// (empty on entry), evaluated but for the last batch (the caller flushes it).
    #[inline(always)]
    fn diagonals(
        &self,
        x: &[T],
        y: &[T],
        n: usize,
        batch: &mut DiagBatch<T>,
        mut far: impl FnMut(usize, usize),
    ) {
        type V<T> = <T as Real>::Lanes;
        let s = <V<T> as Pack<T>>::splat;
        let image = |d: V<T>| self.world.image_lanes(d);
        let pos = |m: usize| {
            Vec2::new(
                x.get(m).copied().unwrap_or(T::ZERO),
                y.get(m).copied().unwrap_or(T::ZERO),
            )
        };
        let (compact, _) = self.shape_of((0..n).map(pos));
        let r_sq = s(self.r_sq);
        let range_sq = s(self.lattice.range_sq());
        // One diagonal's offsets, lane by lane.
        let mut zxs = [T::ZERO; DIAGONAL_MAX];
        let mut zys = [T::ZERO; DIAGONAL_MAX];
        for k in 1..=n / 2 {
            // For even N the diagonal k = N/2 meets each pair twice: only its first half.
            let valid_to = if 2 * k == n { k } else { n };
            let mut lattice_bits = 0u32;
            for c in (0..valid_to).step_by(LANES) {
                let (Some(xa), Some(ya), Some(xb), Some(yb)) = (
                    x[c..].first_chunk::<LANES>(),
                    y[c..].first_chunk::<LANES>(),
                    x[c + k..].first_chunk::<LANES>(),
                    y[c + k..].first_chunk::<LANES>(),
                ) else {
                    break;
                };
                let dx = V::<T>::from_array(*xb) - V::<T>::from_array(*xa);
                let dy = V::<T>::from_array(*yb) - V::<T>::from_array(*ya);
                let (zx, zy) = if compact {
                    (dx, dy)
                } else {
                    (image(dx), image(dy))
                };
                let z_sq = zx * zx + zy * zy;
                let valid = u32::MAX >> (32 - (valid_to - c).min(LANES));
                let near = V::<T>::mask_bits(z_sq.le(r_sq));
                let mut beyond = valid & !near;
                while beyond != 0 {
                    let l = beyond.trailing_zeros() as usize;
                    beyond &= beyond - 1;
                    let a = c + l;
                    far(a, if a + k >= n { a + k - n } else { a + k });
                }
                lattice_bits |= (valid & near & V::<T>::mask_bits(z_sq.le(range_sq))) << c;
                if let (Some(ox), Some(oy)) = (
                    zxs[c..].first_chunk_mut::<LANES>(),
                    zys[c..].first_chunk_mut::<LANES>(),
                ) {
                    *ox = zx.to_array();
                    *oy = zy.to_array();
                }
            }
            // The pairs within the lattice range into the batch, its forces by lanes.
            if batch.len + DIAGONAL_MAX > BATCH {
                batch.flush(&self.lattice, self.fixed.force_scale);
            }
            let mut bits = lattice_bits;
            while bits != 0 {
                let l = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                batch.push(zxs[l], zys[l], l, l + k);
            }
        }
    }
}
