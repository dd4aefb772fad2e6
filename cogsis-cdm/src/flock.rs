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
//! Neighbour sums are accumulated exactly, in 32.32 fixed point (`i64`), so they do not
//! depend on the order neighbours are visited: the grid and all-pairs searches give
//! bit-identical states, and permuting the agents' storage permutes the result. Each term is
//! rounded to a multiple of 2⁻³² (≈ 2.3 × 10⁻¹⁰) before summing.
//!
//! `step` allocates nothing and evaluates no trigonometric function except the bump's
//! cosine for the pairs in its `[h, 1]` band.

use core::time::Duration;

use rand_core::Rng;

#[cfg(feature = "alloc")]
use crate::attractor::MAX_ATTRACTORS;
use crate::attractor::{Attractor, ContextSampling, DEFAULT_ATTRACTORS, DiffCache, Field};
use crate::config::{ConfigError, ConfigErrorKind, FlockConfig, MotionConfig};
use crate::decision::{DecisionError, DecisionMaker, ErrorType, NeedSet, check_urgencies};
use crate::habituation::Habituation;
use crate::lattice::LatticeForce;
use crate::motive::{Motive, circular_mean};
use crate::neighbours::{AUTO_GRID_MIN_AGENTS, Grid, NeighbourSearch};
use crate::scalar::{Real, Vec2};
use crate::world::World;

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

/// Exact (order-independent) accumulator for the neighbour sums: 32.32 fixed point.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Acc {
    fg: [i64; 2],
    dir: [i64; 2],
    count: u32,
}

const FIX: f64 = 4_294_967_296.0; // 2^32
const UNFIX: f64 = 1.0 / FIX;
/// 1.5 · 2^52: adding it to an f64 below 2^51 in magnitude leaves the value rounded to an
/// integer in the low mantissa bits (branch-free round-to-nearest-even conversion).
const MAGIC: f64 = 6_755_399_441_055_744.0;

#[inline]
fn fix<T: Real>(v: T) -> i64 {
    // Terms are bounded (|φ_α n_ij| ≤ b · min(r, 1/√ε), heading sums ≤ 2) and in practice
    // far below the 2^19 this conversion is exact for; the branch-free clamp (min/max
    // instructions, NaN → the lower bound) keeps even absurd configurations in range.
    #[allow(clippy::manual_clamp)] // max/min map NaN to a bound; clamp would keep the NaN
    let x = (v.to_f64() * FIX).max(-1.0e15).min(1.0e15);
    ((x + MAGIC).to_bits() as i64) - (MAGIC.to_bits() as i64)
}

#[inline]
fn unfix<T: Real>(v: [i64; 2]) -> Vec2<T> {
    Vec2::new(
        T::from_f64(v[0] as f64 * UNFIX),
        T::from_f64(v[1] as f64 * UNFIX),
    )
}

/// Adds neighbour j (at `qj`, fixed-point heading sum `dj`) to agent i's sums if it is within the
/// neighbourhood radius.
#[inline(always)]
fn accumulate<T: Real>(
    world: &World<T>,
    lattice: &LatticeForce<T>,
    r_sq: T,
    qi: Vec2<T>,
    qj: Vec2<T>,
    dj: [i64; 2],
    acc: &mut Acc,
) {
    let z = world.delta(qi, qj);
    let z_sq = z.norm_sq();
    if z_sq <= r_sq {
        // Beyond the lattice range the force is exactly 0: only the heading sum counts.
        if z_sq <= lattice.range_sq() {
            let f = lattice.pair_force(z);
            acc.fg[0] += fix(f.x);
            acc.fg[1] += fix(f.y);
        }
        acc.dir[0] += dj[0];
        acc.dir[1] += dj[1];
        acc.count += 1;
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
    steps: u64,
    occupancy: [u32; A],
    active: NeedSet,
    pairs: u64,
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
            ));
        }
        if cfg.needs.len() + usize::from(cfg.neutral.is_some()) > A {
            return Err(ConfigError::new(
                "needs",
                ConfigErrorKind::Capacity,
                "at most the flock's attractor capacity A (needs + neutral)",
            ));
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
        let quorum = (cfg.decision.quorum.to_f64() * agents as f64).floor();
        let quorum = if quorum < 1.0 { 1 } else { quorum as u32 };
        let use_grid = match cfg.search {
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
            steps: 0,
            occupancy: [0; A],
            active: NeedSet::new(),
            pairs: 0,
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

    /// Places `agents` uniformly in the start square, all with the start heading.
    fn place<R: Rng + ?Sized>(&self, cfg: &FlockConfig<T>, rng: &mut R, agents: &mut [Agent<T>]) {
        let s = cfg.start;
        let heading = Vec2::new(s.heading.cos(), s.heading.sin());
        let mut uniform = || {
            // 53 random bits → [0, 1) → [-1, 1).
            let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
            T::from_f64(2.0 * u - 1.0) * s.spread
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
            self.field.set_strength(k, m);
        }
        Ok(())
    }

    fn set_strength(&mut self, need: usize, m: T) -> Result<(), DecisionError> {
        if need >= self.needs {
            return Err(DecisionError::wrong_need_count(self.needs, need + 1));
        }
        if !m.is_finite() {
            return Err(DecisionError::non_finite(need));
        }
        if m < T::ZERO {
            return Err(DecisionError::negative(need));
        }
        let m = self.clamp_strength(m);
        self.field.set_strength(need, m);
        Ok(())
    }

    /// The context sample: field value (for habituation) and slope (unscaled).
    #[inline]
    fn context(&self, q: Vec2<T>, cache: &mut DiffCache<T>) -> (T, Vec2<T>) {
        match self.sampling {
            ContextSampling::Lattice => self.field.value_and_difference_cached(
                &self.world,
                Vec2::new(q.x.round(), q.y.round()),
                cache,
            ),
            ContextSampling::Position => self.field.value_and_difference(&self.world, q),
            ContextSampling::Analytic => self.field.value_and_gradient(&self.world, q),
        }
    }

    /// One synchronous step over the given storage (all slices at least `agents.len()` long;
    /// `cells` at least the grid's cell count).
    fn step(
        &mut self,
        agents: &mut [Agent<T>],
        pos: &mut [Vec2<T>],
        dir: &mut [[i64; 2]],
        items: &mut [u32],
        cells: &mut [u32],
        acc: Option<&mut [Acc]>,
    ) {
        let n = agents.len();
        let pos = &mut pos[..n];
        let dir = &mut dir[..n];
        let items = &mut items[..n];
        let grid = self.grid;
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
                    *d = [fix(h.x), fix(h.y)];
                    *it = i as u32;
                }
            }
        } else {
            for ((a, p), d) in agents.iter().zip(pos.iter_mut()).zip(dir.iter_mut()) {
                *p = a.position;
                let h = a.heading + a.average_heading;
                *d = [fix(h.x), fix(h.y)];
            }
        }
        let pos: &[Vec2<T>] = pos;
        let dir: &[[i64; 2]] = dir;
        let items: &[u32] = items;
        let recompute = self
            .steps
            .is_multiple_of(u64::from(self.motive.update_every));
        let world = self.world;
        let r_sq = self.r_sq;
        let lattice = self.lattice;
        let mut cache = DiffCache::new();
        if let (None, Some(acc)) = (&grid, acc) {
            self.pairs_once(agents, pos, dir, acc, recompute, &mut cache);
            self.steps += 1;
            self.count(agents);
            return;
        }
        let mut pairs = 0u64;
        match &grid {
            Some(g) => {
                // Agents in cell order: slot k holds agent items[k].
                for (k, (&qi, &i)) in pos.iter().zip(items).enumerate() {
                    let mut acc = Acc::default();
                    g.for_each_range(qi, cells, |lo, hi| {
                        for (s, (&qj, &dj)) in (lo..hi).zip(pos[lo..hi].iter().zip(&dir[lo..hi])) {
                            if s != k {
                                accumulate(&world, &lattice, r_sq, qi, qj, dj, &mut acc);
                            }
                        }
                    });
                    pairs += u64::from(acc.count);
                    if let Some(a) = agents.get_mut(i as usize) {
                        self.update_agent(a, qi, &acc, recompute, &mut cache);
                    }
                }
            }
            None => {
                for (i, a) in agents.iter_mut().enumerate() {
                    let qi = pos[i];
                    let mut acc = Acc::default();
                    for (j, (&qj, &dj)) in pos.iter().zip(dir.iter()).enumerate() {
                        if j != i {
                            accumulate(&world, &lattice, r_sq, qi, qj, dj, &mut acc);
                        }
                    }
                    pairs += u64::from(acc.count);
                    self.update_agent(a, qi, &acc, recompute, &mut cache);
                }
            }
        }
        self.pairs = pairs;
        self.steps += 1;
        self.count(agents);
    }

    /// The all-pairs search visiting each unordered pair once: `φ_α(‖z‖_σ) n_ij` is
    /// antisymmetric (the term for j is exactly the negated term for i, and the fixed-point
    /// conversion is odd), and each agent's heading sum is added to the other, so the exact
    /// sums are the same as visiting every ordered pair. Agent i's sums are complete once the
    /// outer loop reaches it (pairs with earlier agents were added to its accumulator before),
    /// so it is updated right away; later agents read the snapshot `pos`/`dir`.
    fn pairs_once(
        &mut self,
        agents: &mut [Agent<T>],
        pos: &[Vec2<T>],
        dir: &[[i64; 2]],
        acc: &mut [Acc],
        recompute: bool,
        cache: &mut DiffCache<T>,
    ) {
        let n = agents.len();
        let acc = &mut acc[..n];
        acc.fill(Acc::default());
        let world = self.world;
        let r_sq = self.r_sq;
        let lattice = self.lattice;
        let range_sq = lattice.range_sq();
        let mut pairs = 0u64;
        for (i, a) in agents.iter_mut().enumerate() {
            let qi = pos[i];
            let di = dir[i];
            let (head, tail) = acc.split_at_mut(i + 1);
            let mut own = head[i].fg;
            let mut own_dir = head[i].dir;
            let mut own_count = head[i].count;
            for ((&qj, &dj), other) in pos[i + 1..].iter().zip(&dir[i + 1..]).zip(tail) {
                let z = world.delta(qi, qj);
                let z_sq = z.norm_sq();
                if z_sq <= r_sq {
                    if z_sq <= range_sq {
                        let f = lattice.pair_force(z);
                        let (fx, fy) = (fix(f.x), fix(f.y));
                        own[0] += fx;
                        own[1] += fy;
                        other.fg[0] -= fx;
                        other.fg[1] -= fy;
                    }
                    own_dir[0] += dj[0];
                    own_dir[1] += dj[1];
                    other.dir[0] += di[0];
                    other.dir[1] += di[1];
                    own_count += 1;
                    other.count += 1;
                }
            }
            let done = Acc {
                fg: own,
                dir: own_dir,
                count: own_count,
            };
            pairs += u64::from(own_count);
            self.update_agent(a, qi, &done, recompute, cache);
        }
        self.pairs = pairs;
    }

    #[inline]
    fn update_agent(
        &self,
        a: &mut Agent<T>,
        qi: Vec2<T>,
        acc: &Acc,
        recompute: bool,
        cache: &mut DiffCache<T>,
    ) {
        let isolated = acc.count == 0;
        if !isolated {
            if let Some(m) = circular_mean(unfix::<T>(acc.dir)) {
                a.average_heading = m;
            }
            if recompute {
                a.goal_offset = a.average_heading * self.motive.distance;
            }
        }
        let (value, slope) = self.context(qi, cache);
        let mult = match &self.habituation {
            Some(h) => {
                a.divisor = h.update(a.divisor, value);
                h.multiplier(self.ctx_mult, a.divisor)
            }
            None => self.ctx_mult,
        };
        let mut u = slope * mult;
        if !isolated {
            u += unfix::<T>(acc.fg);
            u += a.goal_offset * (-self.motive.c1);
        }
        let m = &self.motion;
        let h = a.heading;
        // Scale u by its largest component first, so neither tiny nor huge forces lose the
        // unit length of the heading to underflow or overflow of |u|².
        let big = if u.x.abs() > u.y.abs() {
            u.x.abs()
        } else {
            u.y.abs()
        };
        let (heading, un) = if big > T::ZERO && big.is_finite() {
            let v = u * (T::ONE / big);
            let vn = v.norm();
            let un = big * vn;
            if h.dot(v) >= vn * self.cos_turn {
                (v * (T::ONE / vn), un)
            } else {
                let s = if h.cross(v) >= T::ZERO {
                    self.sin_turn
                } else {
                    -self.sin_turn
                };
                let c = self.cos_turn;
                let r = Vec2::new(h.x * c - h.y * s, h.x * s + h.y * c);
                (r.normalized().unwrap_or(h), un)
            }
        } else {
            (h, T::ZERO)
        };
        let lo = if isolated {
            m.min_step_isolated
        } else {
            m.min_step
        };
        let mut len = m.step_gain * un;
        if len < lo {
            len = lo;
        }
        if len > m.max_step {
            len = m.max_step;
        }
        let step = heading * len;
        a.heading = heading;
        a.position = self.world.wrap(qi + step);
        a.goal_offset -= step;
    }

    /// Per-attractor occupancy and the active needs.
    fn count(&mut self, agents: &[Agent<T>]) {
        let mut active = NeedSet::new();
        for k in 0..self.field.len() {
            let c = match self.field.centre(k) {
                Some(c) => c,
                None => break,
            };
            let r_sq = self.decision_r_sq;
            let occ = agents
                .iter()
                .filter(|a| self.world.distance_sq(c, a.position) <= r_sq)
                .count() as u32;
            self.occupancy[k] = occ;
            if k < self.needs && occ >= self.quorum {
                active.insert(k);
            }
        }
        self.active = active;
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

        /// Whether the step uses the grid (cell list) rather than all pairs.
        pub fn uses_grid(&self) -> bool {
            self.core.grid.is_some()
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
/// [`ConfigErrorKind::Capacity`] error on field `"needs"`. For five needs and the neutral
/// attractor write `Flock<f32, 15, 0, 6>`.
///
/// The reference configuration `Flock<f32, 15>` takes 1,272 bytes (`size_of`, checked by a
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
    pos: [Vec2<T>; N],
    dir: [[i64; 2]; N],
    items: [u32; N],
    cells: [u32; CELLS],
}

impl<T: Real, const N: usize, const CELLS: usize, const ATTRACTORS: usize>
    Flock<T, N, CELLS, ATTRACTORS>
{
    /// A flock placed by `rng` in the configured start square. Fails (naming the field) on an
    /// invalid configuration, or with field `"agents"` when `N == 0`.
    pub fn new<R: Rng + ?Sized>(cfg: &FlockConfig<T>, rng: &mut R) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg)?;
        f.core.place(cfg, rng, &mut f.agents);
        Ok(f)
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
        if self.core.grid.is_none() {
            self.advance_all_pairs();
        } else {
            self.core.step(
                &mut self.agents,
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
    pos: alloc::vec::Vec<Vec2<T>>,
    dir: alloc::vec::Vec<[i64; 2]>,
    items: alloc::vec::Vec<u32>,
    cells: alloc::vec::Vec<u32>,
    /// Per-agent accumulators of the all-pairs search (empty with the grid).
    acc: alloc::vec::Vec<Acc>,
}

#[cfg(feature = "alloc")]
impl<T: Real> DynFlock<T> {
    /// A flock of `agents` agents placed by `rng`.
    pub fn new<R: Rng + ?Sized>(
        cfg: &FlockConfig<T>,
        agents: usize,
        rng: &mut R,
    ) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg, agents)?;
        let mut a = core::mem::take(&mut f.agents);
        f.core.place(cfg, rng, &mut a);
        f.agents = a;
        Ok(f)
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
        let acc = if self.core.grid.is_none() {
            Some(&mut self.acc[..])
        } else {
            None
        };
        self.core.step(
            &mut self.agents,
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

    #[test]
    fn reference_flock_fits_the_controller_budget() {
        // The reference configuration: 15 agents, all pairs, 2 needs + neutral (DESIGN.md §5:
        // the whole controller embedding it must stay within 2 KiB).
        let size = core::mem::size_of::<Flock<f32, 15>>();
        std::println!("size_of::<Flock<f32, 15>>() = {size} B");
        assert!(size <= 1272, "{size} B");
        assert_eq!(
            size,
            core::mem::size_of::<Flock<f32, 15, 0, DEFAULT_ATTRACTORS>>()
        );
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
