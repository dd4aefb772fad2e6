//! The agent update in lanes: a pack of agents (`AgentPack`) and their neighbour sums
//! (`SumPack`) to their state after the step (`Core::advance`), for eight lanes or one, and
//! the count of the agents at the attractors.

use crate::lanes::{LANES, LaneExt, Lanes, One, Pack};
use crate::scalar::{Real, Vec2};

use super::Core;
use super::agent::Agent;
use super::context::Sample;
use super::fixed::{Acc, FixedPoint, HEADING_UNIT, unfix};

/// `sel(m, t(), f())`, but, for SIMD lanes and a nonzero `live`, only `t()` where `m` holds
/// in every lane set in `live` and only `f()` where it holds in none (the other lanes,
/// padding, take either side). Other packs always select: a pack of one lane would branch
/// per agent (mispredicted), and plain arrays select lane by lane anyway; `live = 0` asks
/// for the selects too (the grid's blocks of scattered agents, which are rarely uniform).
#[inline(always)]
fn choose<T: Real, P: Pack<T>, R>(
    m: P::Mask,
    live: u32,
    t: impl FnOnce() -> R,
    f: impl FnOnce() -> R,
    sel: impl FnOnce(P::Mask, R, R) -> R,
) -> R {
    if P::SIMD && live != 0 {
        let bits = P::mask_bits(m) & live;
        if bits == live {
            return t();
        }
        if bits == 0 {
            return f();
        }
    }
    sel(m, t(), f())
}

/// [`choose`] for a pair of packs.
#[inline(always)]
fn choose2<T: Real, P: Pack<T>>(
    live: u32,
    m: P::Mask,
    t: impl FnOnce() -> (P, P),
    f: impl FnOnce() -> (P, P),
) -> (P, P) {
    choose::<T, P, _>(m, live, t, f, |m, t, f| {
        (P::select(m, t.0, f.0), P::select(m, t.1, f.1))
    })
}

/// Forces whose largest component is below this (2⁻⁶⁴) are scaled up by its reciprocal
/// before their direction is taken (see `update_lanes`).
const TINY_FORCE: f64 = 5.421_010_862_427_522e-20;

/// Agents' state in a pack of lanes, one agent per lane (internal to the update).
#[derive(Clone, Copy)]
pub(super) struct AgentPack<P> {
    pub(super) qx: P,
    pub(super) qy: P,
    pub(super) hx: P,
    pub(super) hy: P,
    pub(super) avx: P,
    pub(super) avy: P,
    pub(super) gx: P,
    pub(super) gy: P,
    pub(super) divisor: P,
}

impl<P> AgentPack<P> {
    /// Lane `l` from `agent(l)`.
    #[inline(always)]
    fn gather<'a, T: Real>(agent: impl Fn(usize) -> &'a Agent<T>) -> Self
    where
        P: Pack<T>,
    {
        let f = |g: fn(&Agent<T>) -> T| P::from_fn(|l| g(agent(l)));
        AgentPack {
            qx: f(|a| a.position.x),
            qy: f(|a| a.position.y),
            hx: f(|a| a.heading.x),
            hy: f(|a| a.heading.y),
            avx: f(|a| a.average_heading.x),
            avy: f(|a| a.average_heading.y),
            gx: f(|a| a.goal_offset.x),
            gy: f(|a| a.goal_offset.y),
            divisor: f(|a| a.divisor),
        }
    }
}

/// Agents' neighbour sums in a pack of lanes, back from the fixed point.
pub(super) struct SumPack<P: Copy, M> {
    pub(super) fgx: P,
    pub(super) fgy: P,
    pub(super) sx: P,
    pub(super) sy: P,
    /// No neighbours.
    pub(super) isolated: M,
}

impl<P: Copy, M> SumPack<P, M> {
    /// Lane `l` from `acc(l)`.
    #[inline(always)]
    fn gather<'a, T: Real>(acc: impl Fn(usize) -> &'a Acc, fixed: &FixedPoint<T>) -> Self
    where
        P: Pack<T, Mask = M>,
    {
        let (fu, hu) = (fixed.force_unit, HEADING_UNIT);
        let zero = P::splat(T::ZERO);
        let isolated = P::from_fn(|l| if acc(l).count == 0 { T::ONE } else { T::ZERO });
        SumPack {
            fgx: P::from_fn(|l| unfix::<T>(acc(l).fg[0], fu)),
            fgy: P::from_fn(|l| unfix::<T>(acc(l).fg[1], fu)),
            sx: P::from_fn(|l| unfix::<T>(acc(l).dir[0], hu)),
            sy: P::from_fn(|l| unfix::<T>(acc(l).dir[1], hu)),
            isolated: isolated.gt(zero),
        }
    }
}

impl<T: Real, const A: usize> Core<T, A> {
    /// Updates up to [`LANES`] agents, `agents[idx[l]]` for `l < count`, from their
    /// neighbour sums `acc[l]` (positions are still the snapshot's), and counts them at the
    /// attractors afterwards: [`advance`](Self::advance) in [`LANES`] lanes. Padding lanes
    /// repeat the first agent (keeps the lanes' bounding box tight) and are dropped.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn update_lanes(
        &self,
        agents: &mut [Agent<T>],
        samples: &[Sample<T>],
        idx: &[usize; LANES],
        acc: &[Acc; LANES],
        count: usize,
        recompute: bool,
        occupancy: &mut [u32; A],
    ) {
        let pad = idx
            .first()
            .and_then(|&i| agents.get(i))
            .copied()
            .unwrap_or(Agent::new(Vec2::ZERO, Vec2::new(T::ONE, T::ZERO)));
        let a: [Agent<T>; LANES] = core::array::from_fn(|l| {
            if l < count {
                agents.get(idx[l]).copied().unwrap_or(pad)
            } else {
                pad
            }
        });
        let old = AgentPack::<T::Lanes>::gather(|l| &a[l]);
        let sums = SumPack::gather(|l| &acc[l], &self.fixed);
        let none = Sample::none();
        let sample: [Sample<T>; LANES] = core::array::from_fn(|l| {
            let i = if l < count { idx[l] } else { idx[0] };
            samples.get(i).copied().unwrap_or(none)
        });
        let ctx = (
            T::Lanes::from_fn(|l| sample[l].value),
            T::Lanes::from_fn(|l| sample[l].slope.x),
            T::Lanes::from_fn(|l| sample[l].slope.y),
        );
        // No shortcuts (`live` 0): a block of the grid's scattered agents is rarely uniform.
        let new = self.advance(&old, &sums, ctx, recompute, 0);
        // Occupancy after the move (lanes past `count` are padding).
        let real = u32::MAX >> (32 - count.clamp(1, LANES));
        self.count_occupancy(new.qx, new.qy, real, occupancy);
        let (px, py) = (new.qx.to_array(), new.qy.to_array());
        let (nx, ny) = (new.hx.to_array(), new.hy.to_array());
        let (avx, avy) = (new.avx.to_array(), new.avy.to_array());
        let (gx, gy) = (new.gx.to_array(), new.gy.to_array());
        let divisor = new.divisor.to_array();
        for (l, &i) in idx.iter().enumerate().take(count) {
            if let Some(ag) = agents.get_mut(i) {
                *ag = Agent {
                    position: Vec2::new(px[l], py[l]),
                    heading: Vec2::new(nx[l], ny[l]),
                    average_heading: Vec2::new(avx[l], avy[l]),
                    goal_offset: Vec2::new(gx[l], gy[l]),
                    divisor: divisor[l],
                };
            }
        }
    }

    /// Updates agent `i` alone from its neighbour sums, in place, and counts it at the
    /// attractors: [`advance`](Self::advance) in one lane ([`One`]), bit for bit one lane of
    /// [`update_lanes`](Self::update_lanes).
    #[inline(always)]
    pub(super) fn update_one(
        &self,
        agent: &mut Agent<T>,
        sample: &Sample<T>,
        acc: &Acc,
        recompute: bool,
        occupancy: &mut [u32; A],
    ) {
        let old = AgentPack::<One<T>>::gather(|_| &*agent);
        let sums = SumPack::gather(|_| acc, &self.fixed);
        let ctx = (One(sample.value), One(sample.slope.x), One(sample.slope.y));
        let new = self.advance(&old, &sums, ctx, recompute, 1);
        self.count_occupancy(new.qx, new.qy, 1, occupancy);
        *agent = Agent {
            position: Vec2::new(new.qx.0, new.qy.0),
            heading: Vec2::new(new.hx.0, new.hy.0),
            average_heading: Vec2::new(new.avx.0, new.avy.0),
            goal_offset: Vec2::new(new.gx.0, new.gy.0),
            divisor: new.divisor.0,
        };
    }

    /// The agent update, for a pack of agents at once (eight lanes in the synchronous step,
    /// one in the sequential): from each agent's state and neighbour sums (positions are
    /// the snapshot's), its state after the step. Straight-line code: every case of the model
    /// is computed and selected per lane, so a lane of any width gives the same bits. `live`
    /// (the lanes that are agents, the others padding; 0: no shortcuts) lets a condition
    /// that holds in all of them or in none evaluate one side only ([`choose`]).
    #[inline(always)]
    pub(super) fn advance<P: Pack<T>>(
        &self,
        a: &AgentPack<P>,
        sums: &SumPack<P, P::Mask>,
        (value, slx, sly): (P, P, P),
        recompute: bool,
        live: u32,
    ) -> AgentPack<P> {
        let s = P::splat;
        let (qx, qy, hx, hy) = (a.qx, a.qy, a.hx, a.hy);
        let zero = s(T::ZERO);
        let one = s(T::ONE);
        let isolated = sums.isolated;
        let social = !isolated;
        // Where a condition holds in every live lane (or in none) only its side is
        // evaluated (`choose`): the same bits in the live lanes.
        let choose1 = |m: P::Mask, t: P, f: P| choose::<T, P, _>(m, live, || t, || f, P::select);
        // 1. Average heading: the normalised heading sum.
        let (sx, sy) = (sums.sx, sums.sy);
        let sn = (sx * sx + sy * sy).sqrt();
        // (The sums are finite, fixed-point sums back from integers, and so is `sn`.)
        let mean_ok = social & sn.gt(zero);
        let (avx, avy) = choose2::<T, P>(
            live,
            mean_ok,
            || {
                let inv_sn = one / sn;
                (sx * inv_sn, sy * inv_sn)
            },
            || (a.avx, a.avy),
        );
        // 2. Virtual goal, re-projected on update steps.
        let (gx, gy) = (a.gx, a.gy);
        let (gx, gy) = if recompute {
            let d = s(self.motive.distance);
            choose2::<T, P>(live, social, || (avx * d, avy * d), || (gx, gy))
        } else {
            (gx, gy)
        };
        // 3. Habituation and the context force (from the agents' context samples).
        let ctx = s(self.ctx_mult);
        let divisor = a.divisor;
        let (divisor, mult) = match &self.habituation {
            Some(h) => {
                let up = divisor + s(h.rise);
                let up = P::select(up.gt(s(h.max)), s(h.max), up);
                let down = divisor - s(h.decay);
                let down = P::select(down.lt(zero), zero, down);
                let d = P::select(value.ge(s(h.threshold)), up, down);
                (d, P::select(d.ge(s(h.engage)), ctx / d, ctx))
            }
            None => (divisor, ctx),
        };
        // 4. u = f_g + f_γ + f_context (f_context alone for an isolated agent).
        let ux = slx * mult;
        let uy = sly * mult;
        let pull = s(-self.motive.c1);
        let (ux, uy) = choose2::<T, P>(
            live,
            social,
            || (ux + sums.fgx + gx * pull, uy + sums.fgy + gy * pull),
            || (ux, uy),
        );
        // 5. Turn toward u by at most max_turn, step along the new heading. u is scaled by
        // its largest component first, so neither tiny nor huge forces lose the unit length
        // of the heading to underflow or overflow of |u|². A largest component below 2⁻⁶⁴
        // (a subnormal force, whose reciprocal would overflow to ∞) is first scaled up by
        // 2⁶⁴, exactly: the same direction, and the same bits wherever 1/big was finite. A
        // non-finite u (an overflowing force) does not move the agent, as u = 0.
        // `|ux| > |uy| ? |ux| : |uy|` (a NaN lane does not move, whatever `big` is there).
        let big = ux.abs().max_fast(uy.abs());
        let moving = big.gt(zero) & ux.finite() & uy.finite();
        let tiny = big.lt(s(T::from_f64(TINY_FORCE)));
        let (vx, vy) = if P::SIMD && live != 0 && P::mask_bits(tiny) & live == 0 {
            // No live lane tiny: the scale is 1 (`x · 1 = x` for every number; a NaN lane
            // does not move, whatever its direction).
            let inv_big = one / big;
            (ux * inv_big, uy * inv_big)
        } else {
            let up = P::select(tiny, s(T::from_f64(1.0 / TINY_FORCE)), one);
            let inv_big = one / (big * up);
            ((ux * up) * inv_big, (uy * up) * inv_big)
        };
        let vn = (vx * vx + vy * vy).sqrt();
        let un = big * vn;
        let cos = s(self.cos_turn);
        let within = (hx * vx + hy * vy).ge(vn * cos);
        let (nx, ny) = choose2::<T, P>(
            live,
            within,
            || {
                let inv_vn = one / vn;
                (vx * inv_vn, vy * inv_vn)
            },
            || {
                let sin = P::select(
                    (hx * vy - hy * vx).ge(zero),
                    s(self.sin_turn),
                    s(-self.sin_turn),
                );
                let (rx, ry) = (hx * cos - hy * sin, hx * sin + hy * cos);
                let rn = (rx * rx + ry * ry).sqrt();
                let inv_rn = one / rn;
                let rot_ok = rn.gt(zero) & rn.finite();
                (
                    P::select(rot_ok, rx * inv_rn, hx),
                    P::select(rot_ok, ry * inv_rn, hy),
                )
            },
        );
        let (nx, ny) = choose2::<T, P>(live, moving, || (nx, ny), || (hx, hy));
        let un = choose1(moving, un, zero);
        let m = &self.motion;
        let lo = choose1(isolated, s(m.min_step_isolated), s(m.min_step));
        let len = s(m.step_gain) * un;
        // NaN (0 · ∞: no gain, an overflowing |u|) becomes the shortest step.
        let len = choose1(len.ge(lo), len, lo);
        // `len > max ? max : len` (`len` is a number by now).
        let len = len.min_fast(s(m.max_step));
        let (stx, sty) = (nx * len, ny * len);
        // Wrap onto the torus (as `World::wrap1`).
        let size = s(self.world.size());
        let wrap = |x: P| {
            let kept = x.ge(zero) & x.lt(size);
            if P::mask_bits(kept) == u32::MAX >> (32 - P::WIDTH) {
                // Nobody crossed the seam (the common case): nothing to wrap.
                return x;
            }
            let r = x - size * (x / size).floor();
            let r = P::select(r.ge(zero) & r.lt(size), r, zero);
            P::select(kept, x, r)
        };
        let (px, py) = (wrap(qx + stx), wrap(qy + sty));
        // The goal offset is reduced by the step; a reduction that would overflow (a step
        // and an offset near the type's largest value) leaves the offset as it was.
        let (gx2, gy2) = (gx - stx, gy - sty);
        AgentPack {
            qx: px,
            qy: py,
            hx: nx,
            hy: ny,
            avx,
            avy,
            gx: choose1(gx2.finite(), gx2, gx),
            gy: choose1(gy2.finite(), gy2, gy),
            divisor,
        }
    }

    /// Counts the agents at `(px, py)` (the lanes whose bit is set in `real`) within the
    /// decision radius of each attractor.
    #[inline(always)]
    fn count_occupancy<P: Pack<T>>(&self, px: P, py: P, real: u32, occupancy: &mut [u32; A]) {
        let s = P::splat;
        let radius_sq = s(self.decision_r_sq);
        // As in the context: a bounding box within half a world of the centre needs no image.
        let ((x_lo, x_hi), (y_lo, y_hi)) = (px.bounds(), py.bounds());
        let h = self.world.size() * T::from_f64(0.5);
        let near = |lo: T, hi: T, c: T| lo - c >= -h && hi - c <= h;
        for k in 0..self.field.len() {
            if let (Some(c), Some(occ)) = (self.field.centre(k), occupancy.get_mut(k)) {
                let (dx, dy) = (px - s(c.x), py - s(c.y));
                let (dx, dy) = if near(x_lo, x_hi, c.x) && near(y_lo, y_hi, c.y) {
                    (dx, dy)
                } else {
                    (self.world.image_lanes(dx), self.world.image_lanes(dy))
                };
                let inside = P::mask_bits((dx * dx + dy * dy).le(radius_sq));
                *occ += (inside & real).count_ones();
            }
        }
    }

    /// The agents at `(x[i], y[i])`, `i < n`, within the decision radius of each attractor
    /// (`x` and `y` padded to whole chunks with copies of those agents).
    pub(super) fn occupancy_of(&self, x: &[T], y: &[T], n: usize) -> [u32; A] {
        type V<T> = <T as Real>::Lanes;
        let s = <V<T> as Pack<T>>::splat;
        let chunks = || x.chunks_exact(LANES).zip(y.chunks_exact(LANES));
        let lanes =
            |a: &[T]| V::<T>::from_array(a.first_chunk().copied().unwrap_or([T::ZERO; LANES]));
        // The flock's bounding box: within half a world of a centre, no image is needed.
        let (mut lo_x, mut lo_y) = (s(T::from_f64(f64::INFINITY)), s(T::from_f64(f64::INFINITY)));
        let (mut hi_x, mut hi_y) = (
            s(T::from_f64(f64::NEG_INFINITY)),
            s(T::from_f64(f64::NEG_INFINITY)),
        );
        for (cx, cy) in chunks() {
            let (vx, vy) = (lanes(cx), lanes(cy));
            (lo_x, hi_x) = (lo_x.min_fast(vx), hi_x.max_fast(vx));
            (lo_y, hi_y) = (lo_y.min_fast(vy), hi_y.max_fast(vy));
        }
        let ((x_lo, _), (_, x_hi)) = (lo_x.bounds(), hi_x.bounds());
        let ((y_lo, _), (_, y_hi)) = (lo_y.bounds(), hi_y.bounds());
        let h = self.world.size() * T::from_f64(0.5);
        let near = |lo: T, hi: T, c: T| lo - c >= -h && hi - c <= h;
        let radius_sq = s(self.decision_r_sq);
        let mut occupancy = [0u32; A];
        for (k, occ) in occupancy.iter_mut().enumerate().take(self.field.len()) {
            let Some(c) = self.field.centre(k) else {
                continue;
            };
            let plain = near(x_lo, x_hi, c.x) && near(y_lo, y_hi, c.y);
            for (b, (cx, cy)) in chunks().enumerate() {
                let (dx, dy) = (lanes(cx) - s(c.x), lanes(cy) - s(c.y));
                let (dx, dy) = if plain {
                    (dx, dy)
                } else {
                    (self.world.image_lanes(dx), self.world.image_lanes(dy))
                };
                // The chunks cover `n` rounded up to whole chunks: each holds a live agent.
                let live = n.saturating_sub(b * LANES).clamp(1, LANES);
                let inside = V::<T>::mask_bits((dx * dx + dy * dy).le(radius_sq));
                *occ += (inside & (u32::MAX >> (32 - live))).count_ones();
            }
        }
        occupancy
    }
}
