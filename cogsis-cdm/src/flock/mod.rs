//! The flock: agents, the synchronous step, fixed-capacity and run-time sized storage, and the
//! [`DecisionMaker`] implementation.
//!
//! # The step
//!
//! All agents read the same snapshot of positions and headings taken at the start of the step
//! (a *synchronous* update). The published code updated agents one after another in place,
//! so later agents saw earlier agents' new positions; the synchronous update is the
//! deliberate deviation that makes the result independent of storage order.
//!
//! [`UpdateOrder::Sequential`] (see [`FlockConfig::update`], and [`FlockConfig::published`])
//! reproduces the published order instead: agents are updated one at a time in storage order,
//! in place, each reading the positions, headings and average headings that the agents before
//! it already have after their update in the same step.
//!
//! For each agent i, with neighbours N_i (the other agents within the neighbourhood radius,
//! minimum-image distance):
//! 1. lattice force `f_g = Σ φ_α(‖q_j − q_i‖_σ) n_ij` and the heading sum
//!    `Σ (θ_j + φ_j)` (unit vectors) over N_i;
//! 2. if N_i is not empty: average heading φ_i = the normalised heading sum; on the first
//!    step and every `update_every` steps the virtual goal is re-projected `distance` ahead;
//! 3. the field f and its slope at the sampling point; habituation updates the divisor D;
//!    `f_context = slope · ctx_mult / D` (or `· ctx_mult` while D < 1);
//! 4. `u = f_g + f_γ + f_context`, or `u = f_context` for an agent without neighbours;
//! 5. the heading turns toward u by at most `max_turn` (dot and cross products against the
//!    precomputed cosine and sine of the largest turn: no atan2), the agent moves
//!    `clamp(step_gain · |u|, min, max_step)` along it and wraps on the torus.
//!
//! Neighbour sums are exact: each term is truncated toward zero to a multiple of 2⁻ᵏ (an
//! `i32`; see `FixedPoint`, k = 28 for the lattice force of the reference model, 24 for the
//! heading sums) and the integers are summed, so the sums do not depend on the order
//! neighbours are visited in: the grid and all-pairs searches give bit-identical states, and
//! permuting the agents' storage permutes the result.
//!
//! # How it is evaluated
//!
//! Agents are updated [`LANES`] at a time in straight-line lane code
//! (`wide::f32x8` for `f32`): every case of the model (isolated or not, within the turn
//! bound or not, ...) is computed and selected per lane. The all-pairs search visits each
//! unordered pair once, eight pairs at a time; the pairs within the lattice range are packed
//! into a stack batch whose forces are evaluated eight at a time. `step` allocates nothing
//! and evaluates no trigonometric function (the bump's cosine is a polynomial, the turn uses
//! the precomputed cosine and sine of the largest turn). Stack use during a step: about
//! 3 KiB of tiles, batches and lane arrays plus, for an all-pairs [`Flock`], 40 bytes per
//! agent.

use core::time::Duration;

use rand_core::Rng;

#[cfg(feature = "alloc")]
use crate::attractor::MAX_ATTRACTORS;
use crate::attractor::{Attractor, ContextSampling, DEFAULT_ATTRACTORS, Field};
use crate::config::{ConfigError, ConfigErrorKind, FlockConfig, LatticeConfig, MotionConfig};
use crate::decision::{DecisionError, DecisionMaker, ErrorType, NeedSet, check_urgencies};
use crate::habituation::Habituation;
use crate::lanes::{LANES, LaneExt, Lanes, One, Pack};
use crate::lattice::LatticeForce;
use crate::motive::Motive;
use crate::neighbours::{AUTO_GRID_MIN_AGENTS, Grid, NeighbourSearch};
use crate::scalar::{Real, Vec2};
use crate::world::World;

/// In which order the agents of a step are updated ([`FlockConfig::update`]).
///
/// Measured on the reference flock (seeds 0..30, constant urgencies, steps until 7 of 15
/// agents are within 7 of the need's attractor), the order does not matter for strong
/// urgencies (charge urgency 4: a median 42 steps in both orders, the authors' C++ core 44)
/// but does for weak ones: with only the temperature urgency at 0.22 its quorum takes 646
/// steps synchronously and 1,266 sequentially (the core: 1,258), and the flock drifts
/// through the zero-urgency charge attractor after 452 and 672 steps (the core: 680). A
/// sequential flock's average headings already include the headings its earlier agents took
/// in the same step, so its heading follows the context force with less lag: it turns
/// faster, orbits the temperature attractor on its first pass without a quorum and comes
/// back only after a loop through the charge attractor and round the world (the
/// `latency` tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum UpdateOrder {
    /// All agents read the same snapshot of the previous step (the default). The result does
    /// not depend on storage order: permuting the agents permutes the result, bit for bit.
    /// Evaluated [`LANES`] agents at a time.
    #[default]
    Synchronous,
    /// The authors' C++ core (`CDM::go`): one agent after another in storage order, in place.
    /// Agent i's neighbour sums read agents `0..i` as they are after their update in this
    /// step and agents `i+1..` as they were before it; agent 0 therefore moves exactly as in
    /// a synchronous step. Everything else (the model, its arithmetic and the exact neighbour
    /// sums) is that of the synchronous step. The neighbours are searched among all pairs
    /// (the positions change during the step, so a cell list would go stale), `O(N²)` per
    /// step whatever [`FlockConfig::search`] says, and the agents are updated one at a time
    /// (one lane of the synchronous step's lane update), so the step is several times
    /// slower than the synchronous one (`cargo bench -p cogsis-benches --bench flock`,
    /// `flock/step/sequential`). Allocation-free like the synchronous step. The permutation
    /// property of the synchronous order does not hold: the result depends on storage order.
    Sequential,
}

/// One agent of the flock.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Agent<T> {
    position: Vec2<T>,
    heading: Vec2<T>,
    average_heading: Vec2<T>,
    goal_offset: Vec2<T>,
    divisor: T,
}

impl<T: Real> Agent<T> {
    /// An agent at `position` heading along `heading` (normalised; a zero or non-finite
    /// heading means east). Its average heading starts equal to its heading, its virtual goal
    /// at its position, its habituation divisor at 0. The position is wrapped into the world
    /// when the agent joins a flock (non-finite coordinates become 0).
    pub fn new(position: Vec2<T>, heading: Vec2<T>) -> Self {
        let heading = heading.normalized().unwrap_or(Vec2::new(T::ONE, T::ZERO));
        Agent {
            position,
            heading,
            average_heading: heading,
            goal_offset: Vec2::ZERO,
            divisor: T::ZERO,
        }
    }

    /// Position q_i in the world.
    pub fn position(&self) -> Vec2<T> {
        self.position
    }

    /// Heading θ_i, a unit vector.
    pub fn heading(&self) -> Vec2<T> {
        self.heading
    }

    /// Average heading φ_i of the neighbourhood (unit vector), as of the last step.
    pub fn average_heading(&self) -> Vec2<T> {
        self.average_heading
    }

    /// The vector from the agent to its virtual goal, `G_i − q_i` (not wrapped).
    pub fn goal_offset(&self) -> Vec2<T> {
        self.goal_offset
    }

    /// Habituation divisor D.
    pub fn divisor(&self) -> T {
        self.divisor
    }
}

/// Exact (order-independent) accumulator for the neighbour sums: integer sums of terms each
/// rounded toward zero to a multiple of 2⁻ᵏ (see [`FixedPoint`]).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Acc {
    fg: [i64; 2],
    dir: [i64; 2],
    count: u32,
}

/// Fraction bits of a heading-sum term (`θ_j + φ_j`, each coordinate within ±2): `TILE`
/// terms of up to 2 · 2²⁴ still fit an `i32` lane.
const HEADING_BITS: i32 = 24;
/// 2⁻²⁴, the heading sums' unit.
const HEADING_UNIT: f64 = 1.0 / 16_777_216.0;

/// The fixed point of the neighbour sums. Each term is multiplied by 2ᵏ and truncated toward
/// zero to an `i32`, and the integers are summed exactly, so the sums do not depend on the
/// order the neighbours are visited in (the grid and all-pairs searches, and any permutation
/// of the agents' storage, give bit-identical states). The conversion must be odd, because
/// the all-pairs search gives agent j the negation of agent i's term: it is, as long as no
/// term saturates (NaN, which a σ-norm overflowing to ∞ could give, becomes 0 on both
/// sides). The bound below keeps every finite term in range, and validation keeps `a + b`
/// finite, so no term is infinite.
///
/// A lattice term is bounded by `|φ_α n_ij| ≤ max(a, b) · min(r, 1/√ε)` (|φ| ≤ max(a, b),
/// |n_ij| = |z|/√(1 + ε|z|²) < min(|z|, 1/√ε) and only pairs within r count) and is widened to
/// `i64` on its own, so `k = ⌊log₂(2³¹ (1 − 2⁻¹⁰) / bound)⌋` (within −1000..=40): 28 in the
/// reference model, a quantum of 3.7 × 10⁻⁹ (k is not bounded below: for absurd
/// parameters the terms get coarse, in `f32` down to 0, rather than saturate). Heading terms (each coordinate within ±2) use
/// [`HEADING_BITS`] = 24 so that the all-pairs search can sum `TILE` of them in an `i32`
/// lane. For `f64` flocks these quanta are the precision of the sums.
#[derive(Clone, Copy, Debug)]
struct FixedPoint<T> {
    force_scale: T,
    force_unit: f64,
    heading_scale: T,
}

impl<T: Real> FixedPoint<T> {
    fn new(lattice: &LatticeConfig<T>) -> Self {
        let (a, b, eps, r) = (
            lattice.a.to_f64(),
            lattice.b.to_f64(),
            lattice.epsilon.to_f64(),
            lattice.r.to_f64(),
        );
        let bound = a.max(b) * r.min(1.0 / eps.sqrt());
        // A margin of 2⁻¹⁰ over the bound absorbs the rounding of the terms themselves; for
        // absurd parameters k goes negative (coarser terms) as far as it must.
        let room = 2_147_483_648.0 * (1.0 - 1.0 / 1024.0) / bound;
        let k = libm::floor(libm::log2(room));
        // 2⁻¹⁰⁰⁰ keeps the unit 2⁻ᵏ finite in f64 (an f32 scale is then 0: no lattice force).
        let k = if k.is_nan() {
            -1000.0
        } else {
            k.clamp(-1000.0, 40.0)
        };
        let scale = libm::exp2(k);
        FixedPoint {
            force_scale: T::from_f64(scale),
            force_unit: 1.0 / scale,
            heading_scale: T::from_f64(libm::exp2(f64::from(HEADING_BITS))),
        }
    }
}

/// `x` (already scaled) truncated toward zero to an `i32` (NaN to 0, saturating), the same
/// as the lanes' [`Lanes::trunc_i32`].
#[inline(always)]
fn to_fixed<T: Real>(x: T) -> i32 {
    x.to_f64() as i32
}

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

/// A fixed-point sum back to `T`: `v · unit`, exact in `f64` while |v| < 2^53 and rounded
/// once to `T`.
#[inline]
fn unfix<T: Real>(v: i64, unit: f64) -> T {
    T::from_f64(v as f64 * unit)
}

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

/// Agents per snapshot tile of the all-pairs search (stack arrays of `TILE + LANES`; the
/// reference flock fits in one).
const TILE: usize = 32;

/// Agents up to which the all-pairs search scans by diagonals (`Core::pair_diagonal`; every
/// flock below [`AUTO_GRID_MIN_AGENTS`] = 32).
const DIAGONAL_MAX: usize = TILE;

/// Pairs per force batch of the all-pairs search (the reference flock's ≈ 56 pairs within
/// the lattice range fit in one).
const BATCH: usize = 64;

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

/// Agents that start in the configured square as they are (the reference flock).
pub const START_REFERENCE_AGENTS: usize = 15;

impl<T: Real> FlockConfig<T> {
    /// The most agents [`DynFlock::new`] places in this world: four per d² lattice cell
    /// (`⌊4 · world_size² / d²⌋`; 2,304 in the reference world of side 60 with d = 2.5).
    /// Beyond it no start can keep the flock sparse: every agent would neighbour hundreds of
    /// others wherever it starts and a step would be quadratic in practice (100,000 agents in
    /// the reference world: about 6,000 neighbours each, 10 s a step). A larger flock needs a
    /// larger world (`world_size`); a flock given agent by agent (`DynFlock::from_agents`) is
    /// not limited.
    ///
    /// ```
    /// use cogsis_cdm::FlockConfig;
    /// let mut c = FlockConfig::<f32>::reference();
    /// assert_eq!(c.placement_capacity(), 2_304);
    /// c.world_size = 400.0;
    /// assert_eq!(c.placement_capacity(), 102_400);
    /// ```
    pub fn placement_capacity(&self) -> usize {
        let side = self.world_size.to_f64();
        let d = self.lattice.d.to_f64();
        let cells = 4.0 * side * side / (d * d);
        if cells.is_finite() && cells >= 0.0 {
            // Saturating float-to-int conversion.
            cells as usize
        } else {
            usize::MAX
        }
    }

    /// The half-side of the start square for a flock of `agents` agents: each coordinate of
    /// a new agent is uniform in `start.centre ± start_spread(agents)`.
    ///
    /// Up to [`START_REFERENCE_AGENTS`] (15, the reference flock) it is `start.spread`
    /// itself. A larger flock would pile up in that square (100,000 agents in ±2 would all be
    /// neighbours: a quadratic step), so each agent beyond the fifteenth adds one cell of the
    /// α-lattice, `lattice.d²` (6.25 square units), to the square's area:
    /// `√(spread² + (d/2)² · (agents − 15))`. A large flock then starts at about the spacing
    /// of a flock in formation (one agent per d², about 35 neighbours each in the reference
    /// model), and a step costs in proportion to the number of agents. The square never
    /// exceeds the world: the half-side is at most `world_size / 2` (a uniform start over the
    /// whole torus), unless `start.spread` is larger. A world too small for the agents at that
    /// spacing (more than about 590 agents in the reference 60 × 60 world) is dense whatever
    /// the start, and its step is as slow as its density makes it.
    ///
    /// ```
    /// use cogsis_cdm::FlockConfig;
    /// let mut c = FlockConfig::<f32>::reference();
    /// assert_eq!(c.start_spread(15), 2.0); // the reference start, unchanged
    /// assert_eq!(c.start_spread(1_000), 30.0); // the whole reference world
    /// c.world_size = 1_000.0;
    /// assert!((c.start_spread(100_000) - 395.3).abs() < 0.1); // √(2² + 1.25² · 99,985)
    /// ```
    pub fn start_spread(&self, agents: usize) -> T {
        let spread = self.start.spread;
        if agents <= START_REFERENCE_AGENTS {
            return spread;
        }
        let half_d = self.lattice.d.to_f64() * 0.5;
        let s0 = spread.to_f64();
        let extra = (agents - START_REFERENCE_AGENTS) as f64;
        let grown = libm::sqrt(s0 * s0 + half_d * half_d * extra);
        let half_world = self.world_size.to_f64() * 0.5;
        // Not NaN: every term is finite or +∞ and non-negative.
        let s = if grown < half_world {
            grown
        } else {
            half_world
        };
        if s > s0 { T::from_f64(s) } else { spread }
    }
}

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
    point: Vec2<T>,
    value: T,
    slope: Vec2<T>,
}

impl<T: Real> Sample<T> {
    /// No sample yet.
    fn none() -> Self {
        Sample {
            point: Vec2::new(T::nan(), T::nan()),
            value: T::ZERO,
            slope: Vec2::ZERO,
        }
    }
}

/// Agents' state in a pack of lanes, one agent per lane (internal to the update).
#[derive(Clone, Copy)]
struct AgentPack<P> {
    qx: P,
    qy: P,
    hx: P,
    hy: P,
    avx: P,
    avy: P,
    gx: P,
    gy: P,
    divisor: P,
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
struct SumPack<P: Copy, M> {
    fgx: P,
    fgy: P,
    sx: P,
    sy: P,
    /// No neighbours.
    isolated: M,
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

/// Everything but the agents: derived parameters and the decision state, for up to `A`
/// attractors. No heap.
#[derive(Clone, Debug)]
pub(crate) struct Core<T, const A: usize> {
    world: World<T>,
    field: Field<T, A>,
    needs: usize,
    lattice: LatticeForce<T>,
    habituation: Option<Habituation<T>>,
    ctx_mult: T,
    sampling: ContextSampling,
    r_sq: T,
    motive: Motive<T>,
    motion: MotionConfig<T>,
    cos_turn: T,
    sin_turn: T,
    decision_r_sq: T,
    quorum: u32,
    max_strength: T,
    grid: Option<Grid<T>>,
    update: UpdateOrder,
    fixed: FixedPoint<T>,
    steps: u64,
    occupancy: [u32; A],
    active: NeedSet,
    pairs: u64,
    /// The strengths changed since the agents' context samples were taken.
    resample: bool,
}

impl<T: Real, const A: usize> Core<T, A> {
    /// Validates `cfg` for a flock of `agents` agents whose grid may use `cell_capacity`
    /// cells.
    fn new(cfg: &FlockConfig<T>, agents: usize, cell_capacity: usize) -> Result<Self, ConfigError> {
        cfg.validate()?;
        if agents == 0 || agents > u32::MAX as usize {
            return Err(ConfigError::new(
                "agents",
                ConfigErrorKind::Capacity,
                "between 1 and u32::MAX agents",
            )
            .with_count(agents, u32::MAX as usize));
        }
        let attractors = cfg.needs.len() + usize::from(cfg.neutral.is_some());
        if attractors > A {
            return Err(ConfigError::new(
                "needs",
                ConfigErrorKind::Capacity,
                "at most the flock's attractor capacity ATTRACTORS (needs + the neutral \
                 attractor; attractors_for(needs) computes it)",
            )
            .with_count(attractors, A));
        }
        let world = World::new(cfg.world_size).ok_or(ConfigError::new(
            "world_size",
            ConfigErrorKind::OutOfRange,
            "positive",
        ))?;
        let l = &cfg.lattice;
        let field = Field::new(
            &world,
            cfg.field_gain,
            cfg.needs.iter().copied().chain(cfg.neutral),
        );
        let quorum = libm::floor(cfg.decision.quorum.to_f64() * agents as f64);
        let quorum = if quorum < 1.0 { 1 } else { quorum as u32 };
        // The sequential update searches all pairs (positions change during its step).
        let use_grid = cfg.update == UpdateOrder::Synchronous
            && match cfg.search {
                NeighbourSearch::AllPairs => false,
                NeighbourSearch::Grid => true,
                NeighbourSearch::Auto => agents >= AUTO_GRID_MIN_AGENTS,
            };
        let grid = if use_grid {
            Grid::plan(&world, cfg.neighbour_radius, cell_capacity)
        } else {
            None
        };
        let mut core = Core {
            world,
            field,
            needs: cfg.needs.len(),
            lattice: LatticeForce::new(l.epsilon, l.a, l.b, l.d, l.r, l.h),
            habituation: cfg.habituation,
            ctx_mult: cfg.ctx_mult,
            sampling: cfg.sampling,
            r_sq: cfg.neighbour_radius * cfg.neighbour_radius,
            motive: cfg.motive,
            motion: cfg.motion,
            cos_turn: cfg.motion.max_turn.cos(),
            sin_turn: cfg.motion.max_turn.sin(),
            decision_r_sq: cfg.decision.radius * cfg.decision.radius,
            quorum,
            max_strength: cfg.max_strength,
            grid,
            update: cfg.update,
            fixed: FixedPoint::new(&cfg.lattice),
            steps: 0,
            occupancy: [0; A],
            active: NeedSet::new(),
            pairs: 0,
            resample: true,
        };
        for k in 0..core.needs {
            let m = core.clamp_strength(core.field.strength(k).unwrap_or(T::ZERO));
            core.field.set_strength(k, m);
        }
        Ok(core)
    }

    fn clamp_strength(&self, m: T) -> T {
        if m > self.max_strength {
            self.max_strength
        } else if m > T::ZERO {
            m
        } else {
            T::ZERO
        }
    }

    /// Places `agents` uniformly in the start square (of half-side
    /// [`FlockConfig::start_spread`]), all with the start heading.
    fn place<R: Rng + ?Sized>(&self, cfg: &FlockConfig<T>, rng: &mut R, agents: &mut [Agent<T>]) {
        let s = cfg.start;
        let spread = cfg.start_spread(agents.len());
        let heading = Vec2::new(s.heading.cos(), s.heading.sin());
        let mut uniform = || {
            // 53 random bits → [0, 1) → [-1, 1).
            let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
            T::from_f64(2.0 * u - 1.0) * spread
        };
        for a in agents.iter_mut() {
            let x = s.centre.x + uniform();
            let y = s.centre.y + uniform();
            *a = Agent::new(self.world.wrap(Vec2::new(x, y)), heading);
        }
    }

    /// Wraps positions of user-supplied agents and repairs non-unit headings.
    fn adopt(&self, agents: &mut [Agent<T>]) {
        for a in agents.iter_mut() {
            let mut b = Agent::new(self.world.wrap(a.position), a.heading);
            if let Some(avg) = a.average_heading.normalized() {
                b.average_heading = avg;
            }
            if a.goal_offset.is_finite() {
                b.goal_offset = a.goal_offset;
            }
            if a.divisor.is_finite() && a.divisor > T::ZERO {
                b.divisor = a.divisor;
            }
            *a = b;
        }
    }

    fn set_urgencies(&mut self, urgencies: &[f32]) -> Result<(), DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        for (k, &u) in urgencies.iter().enumerate() {
            let m = self.clamp_strength(T::from_f32(u));
            self.put_strength(k, m);
        }
        Ok(())
    }

    fn set_strength(&mut self, need: usize, m: T) -> Result<(), DecisionError> {
        if need >= self.needs {
            return Err(DecisionError::wrong_need_count(
                self.needs,
                need.saturating_add(1),
            ));
        }
        if !m.is_finite() {
            return Err(DecisionError::non_finite(need));
        }
        if m < T::ZERO {
            return Err(DecisionError::negative(need));
        }
        let m = self.clamp_strength(m);
        self.put_strength(need, m);
        Ok(())
    }

    /// Sets need `k`'s strength; a change makes the agents take fresh context samples.
    fn put_strength(&mut self, k: usize, m: T) {
        if self.field.strength(k) != Some(m) {
            self.field.set_strength(k, m);
            self.resample = true;
        }
    }

    /// Takes the context sample of every agent whose sampling point moved (or of every
    /// agent if the strengths changed), [`LANES`] at a time. Whatever the update order, an
    /// agent samples at its own position before its update, which nobody else changes.
    fn sample_context(&mut self, agents: &[Agent<T>], samples: &mut [Sample<T>]) {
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

    /// One synchronous step over the given storage (all slices at least `agents.len()` long;
    /// `cells` at least the grid's cell count; `acc`, for the all-pairs search, at least
    /// `agents.len()` and zeroed).
    #[allow(clippy::too_many_arguments)]
    fn step(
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

    /// Ends a step: the neighbour count, the step counter, the occupancies and the decision.
    fn finish(&mut self, pairs: u64, occupancy: [u32; A]) {
        self.pairs = pairs;
        self.steps += 1;
        let mut active = NeedSet::new();
        for (k, &occ) in occupancy.iter().enumerate().take(self.needs) {
            if occ >= self.quorum {
                active.insert(k);
            }
        }
        self.occupancy = occupancy;
        self.active = active;
    }

    /// One sequential step ([`UpdateOrder::Sequential`]): agent by agent in storage order, in
    /// place. `pos` and `dir` (at least `agents.len()` long) hold each agent's position and
    /// fixed-point heading sum as they are now, refreshed after each agent's update; agent i's
    /// neighbour sums are taken from them (all pairs, the same arithmetic as the grid
    /// search's pairs) and its update is the synchronous step's lane update for one lane.
    fn step_sequential(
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

    /// Agent i's neighbour sums over agents `0..n` (all pairs but itself), [`LANES`] at a
    /// time: `chunk(j)` gives the positions and fixed-point headings of agents `j..j + LANES`
    /// (lanes past `n` are ignored). The same exact sums as pair by pair
    /// ([`accumulate`](Self::accumulate)); force terms are summed as their high and low 16
    /// bits in `i32` lanes, moved to `i64` every 32 chunks (no lane overflows).
    #[inline(always)]
    fn row_sums(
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
    fn accumulate(&self, qi: Vec2<T>, qj: Vec2<T>, dj: [i32; 2], acc: &mut Acc) {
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
    fn shape_of(&self, mut pos: impl Iterator<Item = Vec2<T>>) -> (bool, bool) {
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
    fn step_small(&mut self, agents: &mut [Agent<T>], samples: &mut [Sample<T>]) {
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

    /// The agents at `(x[i], y[i])`, `i < n`, within the decision radius of each attractor
    /// (`x` and `y` padded to whole chunks with copies of those agents).
    fn occupancy_of(&self, x: &[T], y: &[T], n: usize) -> [u32; A] {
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

    /// Takes afresh the context samples of the agents (at `x[i], y[i]`, `i < n`) whose
    /// sampling point moved, or of all of them if the strengths changed, [`LANES`] at a
    /// time.
    fn refresh_samples(&mut self, x: &[T], y: &[T], n: usize, samples: &mut [Sample<T>]) {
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
    fn pair_tiles(&self, pos: &[Vec2<T>], dir: &[[i32; 2]], acc: &mut [Acc]) {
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

    /// Updates up to [`LANES`] agents, `agents[idx[l]]` for `l < count`, from their
    /// neighbour sums `acc[l]` (positions are still the snapshot's), and counts them at the
    /// attractors afterwards: [`advance`](Self::advance) in [`LANES`] lanes. Padding lanes
    /// repeat the first agent (keeps the lanes' bounding box tight) and are dropped.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn update_lanes(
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
    fn update_one(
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
    fn advance<P: Pack<T>>(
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

    fn attractor(&self, k: usize) -> Option<Attractor<T>> {
        let centre = self.field.centre(k)?;
        Some(Attractor {
            centre,
            sigma: self.field.sigma(k)?,
            strength: self.field.strength(k)?,
        })
    }
}

/// Methods shared by [`Flock`] and [`DynFlock`].
macro_rules! common_methods {
    () => {
        /// The agents, in storage order.
        pub fn agents(&self) -> &[Agent<T>] {
            &self.agents[..]
        }

        /// Number of agents.
        pub fn len(&self) -> usize {
            self.agents().len()
        }

        /// Whether the flock has no agents (never: a flock has at least one).
        pub fn is_empty(&self) -> bool {
            self.agents().is_empty()
        }

        /// The periodic world.
        pub fn world(&self) -> World<T> {
            self.core.world
        }

        /// Steps taken so far.
        pub fn steps(&self) -> u64 {
            self.core.steps
        }

        /// Number of attractors: one per need, plus the neutral one if configured (last).
        pub fn attractor_count(&self) -> usize {
            self.core.field.len()
        }

        /// Attractor `k` (needs first, in need order, then the neutral one) with its current
        /// strength and its centre wrapped into the world.
        pub fn attractor(&self, k: usize) -> Option<Attractor<T>> {
            self.core.attractor(k)
        }

        /// Agents within the decision radius of attractor `k` after the last step.
        pub fn occupancy(&self, k: usize) -> Option<u32> {
            self.core.occupancy[..self.core.field.len()].get(k).copied()
        }

        /// Occupancy of every attractor (same order as [`attractor`](Self::attractor)).
        pub fn occupancies(&self) -> &[u32] {
            &self.core.occupancy[..self.core.field.len()]
        }

        /// The agents a need's attractor must hold to be active: `max(1, ⌊quorum · N⌋)`.
        pub fn quorum(&self) -> u32 {
            self.core.quorum
        }

        /// The active needs after the last step.
        pub fn decision(&self) -> NeedSet {
            self.core.active
        }

        /// Agent `i`'s virtual goal G_i, wrapped into the world.
        pub fn virtual_goal(&self, i: usize) -> Option<Vec2<T>> {
            let a = self.agents().get(i)?;
            Some(self.core.world.wrap(a.position + a.goal_offset))
        }

        /// The attraction field at `p` (for plotting the CDM world).
        pub fn field_at(&self, p: Vec2<T>) -> T {
            self.core.field.value(&self.core.world, p)
        }

        /// Ordered neighbour relations found in the last step (Σ_i |N_i|); divide by
        /// [`len`](Self::len) for the mean number of neighbours per agent.
        pub fn neighbour_pairs(&self) -> u64 {
            self.core.pairs
        }

        /// Whether the step uses the grid (cell list) rather than all pairs (never with
        /// [`UpdateOrder::Sequential`]).
        pub fn uses_grid(&self) -> bool {
            self.core.grid.is_some()
        }

        /// The order the agents are updated in within a step ([`FlockConfig::update`]).
        pub fn update_order(&self) -> UpdateOrder {
            self.core.update
        }

        /// Sets a need's attractor strength directly (saturated at `max_strength`).
        pub fn set_strength(&mut self, need: usize, strength: T) -> Result<(), DecisionError> {
            self.core.set_strength(need, strength)
        }

        /// A serializable copy of the whole observable state.
        #[cfg(feature = "alloc")]
        pub fn snapshot(&self) -> FlockSnapshot<T> {
            FlockSnapshot {
                step: self.core.steps,
                world_size: self.core.world.size(),
                active: self.core.active,
                quorum: self.core.quorum,
                attractors: (0..self.attractor_count())
                    .filter_map(|k| {
                        Some(AttractorState {
                            attractor: self.attractor(k)?,
                            occupancy: self.occupancy(k)?,
                            need: (k < self.core.needs).then_some(k),
                        })
                    })
                    .collect(),
                agents: self
                    .agents()
                    .iter()
                    .map(|a| AgentView {
                        position: a.position,
                        heading: a.heading,
                        average_heading: a.average_heading,
                        virtual_goal: self.core.world.wrap(a.position + a.goal_offset),
                        divisor: a.divisor,
                    })
                    .collect(),
            }
        }
    };
}

/// A flock of exactly `N` agents with all storage inline: no heap. `CELLS` is the capacity of
/// the grid's cell table (0 by default: all-pairs search, right for robot-sized flocks; give
/// e.g. 64 to allow the reference world's 7 × 7 grid). A grid that needs more cells than
/// `CELLS` uses coarser cells; fewer than 3 × 3 cells fall back to all pairs (same results).
/// `ATTRACTORS` is the attractor capacity, needs plus the neutral attractor
/// ([`DEFAULT_ATTRACTORS`] = 3 by default: the reference model's two needs and the neutral
/// one); a configuration with more attractors is rejected with a
/// [`ConfigErrorKind::Capacity`] error on field `"needs"` that reports both numbers. For five
/// needs and the neutral attractor write `Flock<f32, 15, 0, { attractors_for(5) }>`
/// ([`attractors_for`](crate::attractors_for)).
///
/// The reference configuration `Flock<f32, 15>` takes 1,472 bytes (`size_of`, checked by a
/// unit test).
///
/// ```
/// use cogsis_cdm::{DecisionMaker, Flock, FlockConfig};
/// use core::time::Duration;
/// use rand_pcg::Pcg32;
/// use rand_core::SeedableRng;
///
/// let mut flock = Flock::<f32, 15>::new(&FlockConfig::default(), &mut Pcg32::seed_from_u64(1))?;
/// let active = flock.step(&[0.0, 2.0], Duration::from_millis(225)).unwrap();
/// assert!(!active.contains(0));
/// # Ok::<(), cogsis_cdm::ConfigError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Flock<
    T: Real,
    const N: usize,
    const CELLS: usize = 0,
    const ATTRACTORS: usize = DEFAULT_ATTRACTORS,
> {
    core: Core<T, ATTRACTORS>,
    agents: [Agent<T>; N],
    samples: [Sample<T>; N],
    pos: [Vec2<T>; N],
    dir: [[i32; 2]; N],
    items: [u32; N],
    cells: [u32; CELLS],
}

impl<T: Real, const N: usize, const CELLS: usize, const ATTRACTORS: usize>
    Flock<T, N, CELLS, ATTRACTORS>
{
    /// A flock placed by `rng` in the configured start square (for `N > 15` a larger one,
    /// see [`FlockConfig::start_spread`]). Fails (naming the field) on an invalid
    /// configuration, or with field `"agents"` when `N == 0`.
    pub fn new<R: Rng + ?Sized>(cfg: &FlockConfig<T>, rng: &mut R) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg)?;
        f.core.place(cfg, rng, &mut f.agents);
        Ok(f)
    }

    /// A flock placed in the configured start square by a generator seeded with `seed`
    /// (SplitMix64, built in): no RNG crate needed. The same seed gives the same flock on
    /// every target and build.
    pub fn seeded(cfg: &FlockConfig<T>, seed: u64) -> Result<Self, ConfigError> {
        Self::new(cfg, &mut crate::seed::SplitMix64::new(seed))
    }

    /// A flock of the given agents (positions are wrapped into the world).
    pub fn with_agents(cfg: &FlockConfig<T>, agents: [Agent<T>; N]) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg)?;
        f.agents = agents;
        f.core.adopt(&mut f.agents);
        Ok(f)
    }

    fn blank(cfg: &FlockConfig<T>) -> Result<Self, ConfigError> {
        Ok(Flock {
            core: Core::new(cfg, N, CELLS)?,
            agents: [Agent::default(); N],
            samples: [Sample::none(); N],
            pos: [Vec2::ZERO; N],
            dir: [[0; 2]; N],
            items: [0; N],
            cells: [0; CELLS],
        })
    }

    /// Advances one step with the current strengths; returns the active needs.
    ///
    /// Without the grid the step visits each pair once and keeps one accumulator per agent
    /// on the stack (`40 · N` bytes during the step).
    pub fn advance(&mut self) -> NeedSet {
        if self.core.update == UpdateOrder::Sequential {
            self.core.step_sequential(
                &mut self.agents,
                &mut self.samples,
                &mut self.pos,
                &mut self.dir,
            );
        } else if self.core.grid.is_none() && N <= DIAGONAL_MAX {
            self.core.step_small(&mut self.agents, &mut self.samples);
        } else if self.core.grid.is_none() {
            self.advance_all_pairs();
        } else {
            self.core.step(
                &mut self.agents,
                &mut self.samples,
                &mut self.pos,
                &mut self.dir,
                &mut self.items,
                &mut self.cells,
                None,
            );
        }
        self.core.active
    }

    #[inline(never)]
    fn advance_all_pairs(&mut self) {
        let mut acc = [Acc::default(); N];
        self.core.step(
            &mut self.agents,
            &mut self.samples,
            &mut self.pos,
            &mut self.dir,
            &mut self.items,
            &mut self.cells,
            Some(&mut acc),
        );
    }

    common_methods!();
}

/// A flock whose size is chosen at run time (feature `alloc`). Same model and results as
/// [`Flock`]; the grid's cell table is sized for the world (up to 4 cells per agent).
#[cfg(feature = "alloc")]
#[derive(Clone, Debug)]
pub struct DynFlock<T: Real> {
    core: Core<T, MAX_ATTRACTORS>,
    agents: alloc::vec::Vec<Agent<T>>,
    samples: alloc::vec::Vec<Sample<T>>,
    pos: alloc::vec::Vec<Vec2<T>>,
    dir: alloc::vec::Vec<[i32; 2]>,
    items: alloc::vec::Vec<u32>,
    cells: alloc::vec::Vec<u32>,
    /// Per-agent accumulators of the all-pairs search (empty with the grid).
    acc: alloc::vec::Vec<Acc>,
}

#[cfg(feature = "alloc")]
impl<T: Real> DynFlock<T> {
    /// A flock of `agents` agents placed by `rng` in the start square, whose half-side grows
    /// with the number of agents beyond 15 ([`FlockConfig::start_spread`]), so that a large
    /// flock starts at about the spacing of a flock in formation rather than piled up in the
    /// reference square (where every agent would neighbour every other: a quadratic step).
    ///
    /// # Errors
    /// An invalid configuration, or more agents than the world holds at the lattice spacing
    /// ([`FlockConfig::placement_capacity`]; a [`ConfigErrorKind::Capacity`] error on `agents` that gives
    /// both numbers): a 100,000-agent flock needs a world of side about 400 (with d = 2.5)
    /// and then steps in tens of milliseconds.
    pub fn new<R: Rng + ?Sized>(
        cfg: &FlockConfig<T>,
        agents: usize,
        rng: &mut R,
    ) -> Result<Self, ConfigError> {
        let limit = cfg.placement_capacity();
        if agents > limit {
            return Err(ConfigError::new(
                "agents",
                ConfigErrorKind::Capacity,
                "at most 4 · world_size² / d² agents (four per lattice cell; enlarge world_size)",
            )
            .with_count(agents, limit));
        }
        let mut f = Self::blank(cfg, agents)?;
        let mut a = core::mem::take(&mut f.agents);
        f.core.place(cfg, rng, &mut a);
        f.agents = a;
        Ok(f)
    }

    /// A flock of `agents` agents placed by a generator seeded with `seed`, as
    /// [`Flock::seeded`].
    pub fn seeded(cfg: &FlockConfig<T>, agents: usize, seed: u64) -> Result<Self, ConfigError> {
        Self::new(cfg, agents, &mut crate::seed::SplitMix64::new(seed))
    }

    /// A flock of the given agents (positions are wrapped into the world).
    pub fn from_agents(
        cfg: &FlockConfig<T>,
        agents: alloc::vec::Vec<Agent<T>>,
    ) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg, agents.len())?;
        f.agents = agents;
        let mut a = core::mem::take(&mut f.agents);
        f.core.adopt(&mut a);
        f.agents = a;
        Ok(f)
    }

    fn blank(cfg: &FlockConfig<T>, n: usize) -> Result<Self, ConfigError> {
        let capacity = n.saturating_mul(4).clamp(64, 1 << 22);
        let core = Core::new(cfg, n, capacity)?;
        let cells = core.grid.map_or(0, |g| g.cells());
        let grid = core.grid.is_some();
        Ok(DynFlock {
            core,
            agents: alloc::vec![Agent::default(); n],
            samples: alloc::vec![Sample::none(); n],
            pos: alloc::vec![Vec2::ZERO; n],
            dir: alloc::vec![[0; 2]; n],
            items: alloc::vec![0; n],
            cells: alloc::vec![0; cells],
            acc: if grid {
                alloc::vec::Vec::new()
            } else {
                alloc::vec![Acc::default(); n]
            },
        })
    }

    /// Advances one step with the current strengths; returns the active needs.
    pub fn advance(&mut self) -> NeedSet {
        if self.core.update == UpdateOrder::Sequential {
            self.core.step_sequential(
                &mut self.agents,
                &mut self.samples,
                &mut self.pos,
                &mut self.dir,
            );
            return self.core.active;
        }
        if self.core.grid.is_none() && self.agents.len() <= DIAGONAL_MAX {
            self.core.step_small(&mut self.agents, &mut self.samples);
            return self.core.active;
        }
        let acc = if self.core.grid.is_none() {
            self.acc.fill(Acc::default());
            Some(&mut self.acc[..])
        } else {
            None
        };
        self.core.step(
            &mut self.agents,
            &mut self.samples,
            &mut self.pos,
            &mut self.dir,
            &mut self.items,
            &mut self.cells,
            acc,
        );
        self.core.active
    }

    common_methods!();
}

macro_rules! decision_impl {
    ($ty:ty, $($gen:tt)*) => {
        impl<$($gen)*> ErrorType for $ty {
            type Error = DecisionError;
        }

        impl<$($gen)*> DecisionMaker for $ty {
            fn needs(&self) -> usize {
                self.core.needs
            }

            /// Sets each need's attractor strength to its urgency (saturated at
            /// `max_strength`) and advances the flock one step. `dt` is not used: the flock's
            /// step is discrete (one call, one step).
            fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, DecisionError> {
                let _ = dt;
                self.core.set_urgencies(urgencies)?;
                Ok(self.advance())
            }

            /// The share of agents within the decision radius of the need's attractor.
            fn support(&self, need: usize) -> Option<f32> {
                if need >= self.core.needs {
                    return None;
                }
                let occ = self.occupancy(need)?;
                Some(occ as f32 / self.len() as f32)
            }
        }
    };
}

decision_impl!(
    Flock<T, N, CELLS, ATTRACTORS>,
    T: Real, const N: usize, const CELLS: usize, const ATTRACTORS: usize
);
#[cfg(feature = "alloc")]
decision_impl!(DynFlock<T>, T: Real);

/// One agent as a snapshot shows it (feature `alloc`).
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AgentView<T> {
    /// Position.
    pub position: Vec2<T>,
    /// Heading (unit vector).
    pub heading: Vec2<T>,
    /// Average heading of the neighbourhood (unit vector).
    pub average_heading: Vec2<T>,
    /// Virtual goal, wrapped into the world.
    pub virtual_goal: Vec2<T>,
    /// Habituation divisor.
    pub divisor: T,
}

/// One attractor as a snapshot shows it (feature `alloc`).
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AttractorState<T> {
    /// Centre, spread and current strength.
    pub attractor: Attractor<T>,
    /// Agents within the decision radius.
    pub occupancy: u32,
    /// The need it belongs to, `None` for the neutral attractor.
    pub need: Option<usize>,
}

/// The observable state of a flock after a step, serializable (feature `alloc`).
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FlockSnapshot<T> {
    /// Steps taken.
    pub step: u64,
    /// World side.
    pub world_size: T,
    /// Active needs.
    pub active: NeedSet,
    /// Agents needed at an attractor for its need to be active.
    pub quorum: u32,
    /// Attractors, needs first then the neutral one.
    pub attractors: alloc::vec::Vec<AttractorState<T>>,
    /// Agents in storage order.
    pub agents: alloc::vec::Vec<AgentView<T>>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_core::SeedableRng;

    const DT: Duration = Duration::from_millis(225);

    #[test]
    fn reference_flock_fits_the_controller_budget() {
        // The reference configuration: 15 agents, all pairs, 2 needs + neutral (the project's target:
        // the whole controller embedding it must stay within 2 KiB). 1,168 B before the
        // agents' context samples (20 B each) were kept from step to step.
        let size = core::mem::size_of::<Flock<f32, 15>>();
        std::println!("size_of::<Flock<f32, 15>>() = {size} B");
        assert!(size <= 1472, "{size} B");
        assert_eq!(
            size,
            core::mem::size_of::<Flock<f32, 15, 0, DEFAULT_ATTRACTORS>>()
        );
    }

    /// A flock of the published configuration stepped `steps` times from seed `seed`.
    fn published_flock(seed: u64, steps: u32) -> Flock<f32, 15> {
        let mut f = Flock::<f32, 15>::new(
            &FlockConfig::published(),
            &mut rand_pcg::Pcg32::seed_from_u64(seed),
        )
        .unwrap();
        for _ in 0..steps {
            f.core.set_urgencies(&[0.22, 1.0]).unwrap();
            f.advance();
        }
        f
    }

    #[test]
    fn sequential_step_is_agent_by_agent_in_place() {
        // Agent k after a sequential step is agent k after a synchronous step of the flock
        // whose agents 0..k have already moved: bit for bit, through goal re-projections
        // (steps 0 and 25) and habituation.
        for (seed, before) in [(1, 0), (2, 24), (3, 25), (4, 140)] {
            let start = published_flock(seed, before);
            assert_eq!(start.update_order(), UpdateOrder::Sequential);
            assert!(!start.uses_grid());
            let mut seq = start.clone();
            seq.core.set_urgencies(&[0.22, 1.0]).unwrap();
            seq.advance();
            let mut pairs = 0;
            for k in 0..15 {
                let mut sync = start.clone();
                sync.core.update = UpdateOrder::Synchronous;
                sync.agents[..k].copy_from_slice(&seq.agents[..k]);
                sync.core.set_urgencies(&[0.22, 1.0]).unwrap();
                sync.advance();
                assert_eq!(
                    sync.agents[k], seq.agents[k],
                    "seed {seed}, step {before}, agent {k}"
                );
                if k == 0 {
                    // Agent 0 reads nobody's new state: a plain synchronous step.
                    let mut plain = start.clone();
                    plain.core.update = UpdateOrder::Synchronous;
                    plain.core.set_urgencies(&[0.22, 1.0]).unwrap();
                    plain.advance();
                    assert_eq!(plain.agents[0], seq.agents[0]);
                }
                pairs += sync.neighbour_pairs();
            }
            assert_eq!(seq.steps(), before as u64 + 1);
            // Occupancies and the decision are counted after the whole step.
            let w = seq.world();
            for k in 0..seq.attractor_count() {
                let c = seq.attractor(k).unwrap().centre;
                let n = seq
                    .agents()
                    .iter()
                    .filter(|a| w.distance_sq(a.position(), c) <= 49.0)
                    .count();
                assert_eq!(seq.occupancy(k), Some(n as u32));
            }
            assert!(pairs > 0 && seq.neighbour_pairs() > 0);
        }
    }

    #[test]
    fn sequential_order_depends_on_storage_order_and_agrees_with_dyn_flock() {
        let cfg = FlockConfig::<f32>::published();
        let start = Flock::<f32, 15>::new(&cfg, &mut rand_pcg::Pcg32::seed_from_u64(5)).unwrap();
        let mut reversed = start.agents;
        reversed.reverse();
        let mut a = start.clone();
        let mut b = Flock::<f32, 15>::with_agents(&cfg, reversed).unwrap();
        let mut d = DynFlock::from_agents(&cfg, start.agents.to_vec()).unwrap();
        let mut grid_cfg = cfg.clone();
        grid_cfg.search = NeighbourSearch::Grid;
        let mut g = Flock::<f32, 15, 64>::with_agents(&grid_cfg, start.agents).unwrap();
        assert!(!g.uses_grid() && !d.uses_grid());
        let mut differs = false;
        for _ in 0..200 {
            let u = [0.22, 0.0];
            assert_eq!(a.step(&u, DT).unwrap(), d.step(&u, DT).unwrap());
            b.step(&u, DT).unwrap();
            g.step(&u, DT).unwrap();
            assert_eq!(a.agents(), d.agents());
            assert_eq!(a.agents(), g.agents());
            let mut back = b.agents;
            back.reverse();
            differs |= back != a.agents;
        }
        assert!(differs, "the sequential result depends on storage order");
    }

    #[test]
    fn sequential_single_agent_is_the_synchronous_one() {
        // Nobody to read: both orders are the same step.
        let one = [Agent::new(Vec2::new(50.0, 5.0), Vec2::new(0.0, 1.0))];
        let mut s = Flock::<f32, 1>::with_agents(&FlockConfig::published(), one).unwrap();
        let mut y = Flock::<f32, 1>::with_agents(&FlockConfig::reference(), one).unwrap();
        for t in 0..600u32 {
            let u = [if t < 300 { 2.0 } else { 0.0 }, 0.5];
            assert_eq!(s.step(&u, DT), y.step(&u, DT));
            assert_eq!(s.agents(), y.agents(), "step {t}");
        }
    }

    #[test]
    fn attractor_capacity_is_checked() {
        let mut rng = rand_pcg::Pcg32::seed_from_u64(1);
        let five = FlockConfig::<f32>::with_needs(5).unwrap();
        let e = Flock::<f32, 15>::new(&five, &mut rng).unwrap_err();
        assert_eq!((e.field(), e.kind()), ("needs", ConfigErrorKind::Capacity));
        assert!(
            Flock::<f32, 15, 0, 5>::new(&five, &mut rng).is_err(),
            "5 needs + neutral"
        );
        let f = Flock::<f32, 15, 0, 6>::new(&five, &mut rng).unwrap();
        assert_eq!(f.attractor_count(), 6);
        let two = FlockConfig::<f32> {
            neutral: None,
            ..FlockConfig::default()
        };
        assert!(Flock::<f32, 15, 0, 2>::new(&two, &mut rng).is_ok());
    }
}
