//! The neighbour sums over all pairs: the tiled search of every unordered pair once
//! (`pair_tiles`, with its batch of pairs within the lattice range), one agent's row
//! (`row_sums`), one pair (`accumulate`), and the shape of the flock (`shape`).

use crate::lanes::{LANES, Lanes, Pack};
use crate::lattice::LatticeForce;
use crate::scalar::{Real, Vec2};

use super::Core;
use super::fixed::{Acc, to_fixed};

/// The smaller of two values (NaN-free inputs).
#[inline(always)]
fn min<T: Real>(a: T, b: T) -> T {
    if a < b { a } else { b }
}

/// The larger of two values (NaN-free inputs).
#[inline(always)]
fn max<T: Real>(a: T, b: T) -> T {
    if a > b { a } else { b }
}

/// Agents per snapshot tile of the all-pairs search (stack arrays of `TILE + LANES`; the
/// reference flock fits in one).
pub(super) const TILE: usize = 32;

/// Pairs per force batch of the all-pairs search (the reference flock's ≈ 56 pairs within
/// the lattice range fit in one).
pub(super) const BATCH: usize = 64;

/// Pairs within the lattice range, packed for the lane evaluation of their forces.
struct PairBatch<T> {
    zx: [T; BATCH],
    zy: [T; BATCH],
    i: [u32; BATCH],
    j: [u32; BATCH],
    len: usize,
}

impl<T: Real> PairBatch<T> {
    fn new() -> Self {
        PairBatch {
            zx: [T::ZERO; BATCH],
            zy: [T::ZERO; BATCH],
            i: [0; BATCH],
            j: [0; BATCH],
            len: 0,
        }
    }

    /// Appends the lanes whose bit is set in `keep`: pairs `(i, j0 + l)` with offsets
    /// `(zx[l], zy[l])`. The caller leaves room for [`LANES`] more.
    #[inline(always)]
    fn push_lanes(&mut self, zx: [T; LANES], zy: [T; LANES], keep: u32, i: usize, j0: usize) {
        let mut bits = keep;
        while bits != 0 {
            let l = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let at = self.len;
            if let (Some(x), Some(y), Some(pi), Some(pj), Some(&zxl), Some(&zyl)) = (
                self.zx.get_mut(at),
                self.zy.get_mut(at),
                self.i.get_mut(at),
                self.j.get_mut(at),
                zx.get(l),
                zy.get(l),
            ) {
                *x = zxl;
                *y = zyl;
                *pi = i as u32;
                *pj = (j0 + l) as u32;
                self.len = at + 1;
            }
        }
    }

    /// Evaluates the batch's forces [`LANES`] at a time and adds each to agent i's sum and
    /// its negation to agent j's.
    #[inline(always)]
    fn flush(&mut self, lattice: &LatticeForce<T>, force_scale: T, acc: &mut [Acc]) {
        let scale = <T::Lanes as Pack<T>>::splat(force_scale);
        let mut k = 0;
        while k < self.len {
            let (Some(zx), Some(zy)) = (
                self.zx[k..].first_chunk::<LANES>(),
                self.zy[k..].first_chunk::<LANES>(),
            ) else {
                // The tail: pad a copy (its extra lanes are dropped).
                let mut zx = [T::ZERO; LANES];
                let mut zy = [T::ZERO; LANES];
                let rest = self.len - k;
                zx[..rest].copy_from_slice(&self.zx[k..self.len]);
                zy[..rest].copy_from_slice(&self.zy[k..self.len]);
                self.scatter(lattice, scale, zx, zy, k, acc);
                break;
            };
            self.scatter(lattice, scale, *zx, *zy, k, acc);
            k += LANES;
        }
        self.len = 0;
    }

    #[inline(always)]
    fn scatter(
        &self,
        lattice: &LatticeForce<T>,
        scale: T::Lanes,
        zx: [T; LANES],
        zy: [T; LANES],
        k: usize,
        acc: &mut [Acc],
    ) {
        let (fx, fy) = lattice.pair_term_lanes(T::Lanes::from_array(zx), T::Lanes::from_array(zy));
        let fx = (fx * scale).trunc_i32();
        let fy = (fy * scale).trunc_i32();
        // Pairs come row by row: agent i's share is summed while i repeats and stored once
        // (consecutive read-modify-writes of one accumulator would chain through memory).
        let mut row = usize::MAX;
        let mut own = [0i64; 2];
        for l in 0..LANES.min(self.len - k) {
            let (i, j) = (self.i[k + l] as usize, self.j[k + l] as usize);
            let (x, y) = (i64::from(fx[l]), i64::from(fy[l]));
            if i != row {
                if let Some(a) = acc.get_mut(row) {
                    a.fg[0] += own[0];
                    a.fg[1] += own[1];
                }
                row = i;
                own = [0, 0];
            }
            own[0] += x;
            own[1] += y;
            if let Some(b) = acc.get_mut(j) {
                b.fg[0] -= x;
                b.fg[1] -= y;
            }
        }
        if let Some(a) = acc.get_mut(row) {
            a.fg[0] += own[0];
            a.fg[1] += own[1];
        }
    }
}

impl<T: Real, const A: usize> Core<T, A> {
    /// Agent i's neighbour sums over agents `0..n` (all pairs but itself), [`LANES`] at a
    /// time: `chunk(j)` gives the positions and fixed-point headings of agents `j..j + LANES`
    /// (lanes past `n` are ignored). The same exact sums as pair by pair
    /// ([`accumulate`](Self::accumulate)); force terms are summed as their high and low 16
    /// bits in `i32` lanes, moved to `i64` every 32 chunks (no lane overflows).
    #[inline(always)]
    pub(super) fn row_sums(
        &self,
        i: usize,
        qi: Vec2<T>,
        n: usize,
        chunk: impl Fn(usize) -> ([T; LANES], [T; LANES], [i32; LANES], [i32; LANES]),
    ) -> Acc {
        type V<T> = <T as Real>::Lanes;
        use wide::i32x8;
        let s = <V<T> as Pack<T>>::splat;
        let lane_index = V::<T>::from_array(core::array::from_fn(|l| T::from_f64(l as f64)));
        let (r_sq, range_sq) = (s(self.r_sq), s(self.lattice.range_sq()));
        let scale = s(self.fixed.force_scale);
        let (qx, qy) = (s(qi.x), s(qi.y));
        let low = i32x8::splat(0xffff);
        let zero = i32x8::splat(0);
        let mut acc = Acc::default();
        // [heading x, heading y, −count, force x high, low, force y high, low]
        let mut lanes = [zero; 7];
        let flush = |lanes: &mut [i32x8; 7], acc: &mut Acc| {
            let sum = |v: i32x8| v.to_array().iter().map(|&x| i64::from(x)).sum::<i64>();
            acc.dir[0] += sum(lanes[0]);
            acc.dir[1] += sum(lanes[1]);
            acc.count += (-sum(lanes[2])) as u32;
            acc.fg[0] += sum(lanes[3]) * 65_536 + sum(lanes[4]);
            acc.fg[1] += sum(lanes[5]) * 65_536 + sum(lanes[6]);
            *lanes = [zero; 7];
        };
        for (c, j) in (0..n).step_by(LANES).enumerate() {
            if c % 32 == 31 {
                flush(&mut lanes, &mut acc);
            }
            let (xs, ys, hx, hy) = chunk(j);
            let dx = self.world.image_lanes(V::<T>::from_array(xs) - qx);
            let dy = self.world.image_lanes(V::<T>::from_array(ys) - qy);
            let z_sq = dx * dx + dy * dy;
            let mut valid = lane_index.lt(s(T::from_f64((n - j).min(LANES) as f64)));
            if (j..j + LANES).contains(&i) {
                let me = s(T::from_f64((i - j) as f64));
                valid = valid & (lane_index.lt(me) | lane_index.gt(me));
            }
            let near = valid & z_sq.le(r_sq);
            let lat = near & z_sq.le(range_sq);
            let near = i32x8::from(V::<T>::mask_to_i32(near));
            lanes[0] += i32x8::from(hx) & near;
            lanes[1] += i32x8::from(hy) & near;
            lanes[2] += near;
            if V::<T>::any(lat) {
                let lat = i32x8::from(V::<T>::mask_to_i32(lat));
                let (fx, fy) = self.lattice.pair_term_lanes(dx, dy);
                let tx = i32x8::from((fx * scale).trunc_i32()) & lat;
                let ty = i32x8::from((fy * scale).trunc_i32()) & lat;
                lanes[3] += tx >> 16;
                lanes[4] += tx & low;
                lanes[5] += ty >> 16;
                lanes[6] += ty & low;
            }
        }
        flush(&mut lanes, &mut acc);
        acc
    }

    /// Adds neighbour j (at `qj`, fixed-point heading sum `dj`) to agent i's sums if it is
    /// within the neighbourhood radius (the grid search's pairs, one at a time; the same
    /// arithmetic as the all-pairs lanes).
    #[inline(always)]
    pub(super) fn accumulate(&self, qi: Vec2<T>, qj: Vec2<T>, dj: [i32; 2], acc: &mut Acc) {
        let z = self.world.delta(qi, qj);
        let z_sq = z.norm_sq();
        if z_sq <= self.r_sq {
            // Beyond the lattice range the force is exactly 0: only the heading sum counts.
            if z_sq <= self.lattice.range_sq() {
                let (fx, fy) = self.lattice.pair_term(z.x, z.y);
                let scale = self.fixed.force_scale;
                acc.fg[0] += i64::from(to_fixed(fx * scale));
                acc.fg[1] += i64::from(to_fixed(fy * scale));
            }
            acc.dir[0] += i64::from(dj[0]);
            acc.dir[1] += i64::from(dj[1]);
            acc.count += 1;
        }
    }

    /// Whether the flock at `pos` is compact (its bounding box at most half the world on
    /// each axis, so no difference needs the minimum image) and whether it is one
    /// neighbourhood (the box's diagonal within the neighbourhood radius, so everybody is
    /// everybody's neighbour).
    fn shape(&self, pos: &[Vec2<T>]) -> (bool, bool) {
        self.shape_of(pos.iter().copied())
    }

    /// [`shape`](Self::shape) of the points `pos`.
    #[inline(always)]
    pub(super) fn shape_of(&self, mut pos: impl Iterator<Item = Vec2<T>>) -> (bool, bool) {
        // Computed in `T`: rounding is monotone, so every rounded difference is within half
        // the world too, and `image1` would return every difference unchanged.
        let first = pos.next().unwrap_or(Vec2::ZERO);
        let (lo, hi) = pos.fold((first, first), |(lo, hi), p| {
            (
                Vec2::new(min(lo.x, p.x), min(lo.y, p.y)),
                Vec2::new(max(hi.x, p.x), max(hi.y, p.y)),
            )
        });
        let h = self.world.size() * T::from_f64(0.5);
        let (wx, wy) = (hi.x - lo.x, hi.y - lo.y);
        let compact = wx <= h && wy <= h;
        // And when even the box's diagonal is within the neighbourhood radius (squared as
        // the pairs' distances are, so by monotone rounding every pair's is at most it),
        // everybody is everybody's neighbour: the heading sums are the total minus one's
        // own, the counts N − 1, exactly as pair by pair.
        (compact, compact && wx * wx + wy * wy <= self.r_sq)
    }

    /// The all-pairs search, each unordered pair once: `φ_α(‖z‖_σ) n_ij` is antisymmetric
    /// (the term for j is exactly the negated term for i, and truncation toward zero is
    /// odd), and each agent's heading sum is added to the other, so the exact sums are those
    /// of visiting every ordered pair.
    ///
    /// The snapshot is taken `TILE` agents at a time into padded stack arrays. Agent i meets
    /// the tile's later agents [`LANES`] at a time: offsets, the neighbourhood and lattice
    /// tests and the heading sums are lane code; the pairs within the lattice range (about
    /// half of the neighbours in a flock) are packed into a batch without branches, and the
    /// batch's forces are evaluated lanes at a time when it fills, then scattered.
    pub(super) fn pair_tiles(&self, pos: &[Vec2<T>], dir: &[[i32; 2]], acc: &mut [Acc]) {
        type V<T> = <T as Real>::Lanes;
        use wide::i32x8;
        let n = pos.len().min(dir.len());
        let s = <V<T> as Pack<T>>::splat;
        let image = |d: V<T>| self.world.image_lanes(d);
        let (compact, one_neighbourhood) = self.shape(pos);
        let r_sq = s(self.r_sq);
        let range_sq = s(self.lattice.range_sq());
        let lane_index = V::<T>::from_array(core::array::from_fn(|l| T::from_f64(l as f64)));
        let mut batch = PairBatch::<T>::new();
        let mut ts = 0;
        while ts < n {
            let te = (ts + TILE).min(n);
            let m = te - ts;
            let mut tx = [T::ZERO; TILE + LANES];
            let mut ty = [T::ZERO; TILE + LANES];
            let mut thx = [0i32; TILE + LANES];
            let mut thy = [0i32; TILE + LANES];
            for (k, (p, d)) in pos[ts..te].iter().zip(&dir[ts..te]).enumerate() {
                tx[k] = p.x;
                ty[k] = p.y;
                thx[k] = d[0];
                thy[k] = d[1];
            }
            // Rows (earlier agents and the tile's own) in blocks of `TILE`, so that what a
            // tile agent receives within a block (at most `TILE` terms) fits its i32 lane.
            let mut rs = 0;
            while rs < te {
                let re = (rs + TILE).min(te);
                let mut odx = [0i32; TILE + LANES];
                let mut ody = [0i32; TILE + LANES];
                let mut ocount = [0i32; TILE + LANES];
                for (i, (&qi, &di)) in (rs..re).zip(pos[rs..re].iter().zip(&dir[rs..re])) {
                    // Tile slots after agent i, in chunks aligned to `LANES` (so that a chunk
                    // of the `o*` arrays is stored and reloaded at the same address: a
                    // misaligned overlap would defeat store-to-load forwarding).
                    let first = (i + 1).saturating_sub(ts);
                    let mut c = first - first % LANES;
                    let lo = s(T::from_f64(first as f64));
                    let mut own = [i32x8::splat(0); 3];
                    let (qx, qy) = (s(qi.x), s(qi.y));
                    let (dix, diy) = (i32x8::splat(di[0]), i32x8::splat(di[1]));
                    while c < m {
                        let (Some(xs), Some(ys), Some(hx), Some(hy)) = (
                            tx[c..].first_chunk::<LANES>(),
                            ty[c..].first_chunk::<LANES>(),
                            thx[c..].first_chunk::<LANES>(),
                            thy[c..].first_chunk::<LANES>(),
                        ) else {
                            break;
                        };
                        let (dx, dy) = (V::<T>::from_array(*xs) - qx, V::<T>::from_array(*ys) - qy);
                        let (zx, zy) = if compact {
                            (dx, dy)
                        } else {
                            (image(dx), image(dy))
                        };
                        let z_sq = zx * zx + zy * zy;
                        let slot = lane_index + s(T::from_f64(c as f64));
                        let valid = slot.ge(lo) & slot.lt(s(T::from_f64(m as f64)));
                        let near = valid & z_sq.le(r_sq);
                        let lat = V::<T>::mask_bits(near & z_sq.le(range_sq));
                        if !one_neighbourhood {
                            let near = i32x8::from(V::<T>::mask_to_i32(near));
                            own[0] += i32x8::from(*hx) & near;
                            own[1] += i32x8::from(*hy) & near;
                            own[2] -= near;
                            let (Some(dx_out), Some(dy_out), Some(n_out)) = (
                                odx[c..].first_chunk_mut::<LANES>(),
                                ody[c..].first_chunk_mut::<LANES>(),
                                ocount[c..].first_chunk_mut::<LANES>(),
                            ) else {
                                break;
                            };
                            *dx_out = (i32x8::from(*dx_out) + (dix & near)).to_array();
                            *dy_out = (i32x8::from(*dy_out) + (diy & near)).to_array();
                            *n_out = (i32x8::from(*n_out) - near).to_array();
                        }
                        if batch.len + LANES > BATCH {
                            batch.flush(&self.lattice, self.fixed.force_scale, acc);
                        }
                        if lat != 0 {
                            batch.push_lanes(zx.to_array(), zy.to_array(), lat, i, ts + c);
                        }
                        c += LANES;
                    }
                    if let Some(a) = acc.get_mut(i) {
                        // Each lane holds at most TILE / LANES terms below 2²⁵, so the
                        // lane sum fits an i32 (< 2³⁰).
                        a.dir[0] += i64::from(own[0].reduce_add());
                        a.dir[1] += i64::from(own[1].reduce_add());
                        a.count += own[2].reduce_add() as u32;
                    }
                }
                for (k, a) in acc[ts..te].iter_mut().enumerate() {
                    a.dir[0] += i64::from(odx[k]);
                    a.dir[1] += i64::from(ody[k]);
                    a.count += ocount[k] as u32;
                }
                rs = re;
            }
            ts = te;
        }
        batch.flush(&self.lattice, self.fixed.force_scale, acc);
        if one_neighbourhood {
            let total = dir.iter().fold([0i64; 2], |t, d| {
                [t[0] + i64::from(d[0]), t[1] + i64::from(d[1])]
            });
            let others = (n as u32).saturating_sub(1);
            for (a, d) in acc.iter_mut().zip(dir) {
                a.dir = [total[0] - i64::from(d[0]), total[1] - i64::from(d[1])];
                a.count = others;
            }
        }
    }
}
