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

mod agent;
mod context;
mod fixed;
mod pairs;
mod sequential;
mod small;
mod start;
mod state;
mod step;
#[cfg(test)]
mod tests;
mod update;

use core::time::Duration;

use rand_core::Rng;

#[cfg(feature = "alloc")]
use crate::attractor::MAX_ATTRACTORS;
use crate::attractor::{Attractor, ContextSampling, DEFAULT_ATTRACTORS, Field};
#[cfg(any(doc, feature = "alloc"))]
use crate::config::ConfigErrorKind;
use crate::config::{ConfigError, FlockConfig, MotionConfig};
use crate::decision::{DecisionError, DecisionMaker, ErrorType, NeedSet};
use crate::habituation::Habituation;
#[cfg(doc)]
use crate::lanes::LANES;
use crate::lattice::LatticeForce;
use crate::motive::Motive;
use crate::neighbours::Grid;
use crate::scalar::{Real, Vec2};
use crate::world::World;

pub use agent::Agent;
pub use start::START_REFERENCE_AGENTS;

use context::Sample;
use fixed::{Acc, FixedPoint};
use small::DIAGONAL_MAX;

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

// `Core` is defined here, beside `Flock` and `DynFlock`, although its methods live in the
// files of their ideas: rustc puts a type's methods into the codegen unit of the module that
// defines the type, and the step is fast only if they share one with the flocks (in another
// module `Core::step_small` is no longer inlined into `Flock::advance` with N known, and the
// reference step takes 22 % more instructions).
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

        /// The attraction field at `p` (for plotting the CDM world): any point with finite
        /// coordinates, wrapped into the world first, so `p` and `p` plus a multiple of the
        /// world's side give the same value. NaN when a coordinate of `p` is NaN or infinite
        /// (such a point has no place on the torus).
        pub fn field_at(&self, p: Vec2<T>) -> T {
            if !p.is_finite() {
                return T::from_f64(f64::NAN);
            }
            self.core
                .field
                .value(&self.core.world, self.core.world.wrap(p))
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
        ///
        /// # Errors
        /// [`ErrorKind::NeedOutOfRange`](crate::decision::ErrorKind::NeedOutOfRange) when
        /// `need` is not one of the flock's needs, [`NonFiniteUrgency`] or
        /// [`NegativeUrgency`] for a strength that is NaN, infinite or negative; the flock is
        /// unchanged.
        ///
        /// [`NonFiniteUrgency`]: crate::decision::ErrorKind::NonFiniteUrgency
        /// [`NegativeUrgency`]: crate::decision::ErrorKind::NegativeUrgency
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

    /// A flock of the given agents (positions are wrapped into the world, headings and
    /// average headings normalised).
    ///
    /// # Errors
    /// As [`new`](Self::new); and for the first agent `i` that no step could use, an error
    /// on its field with [`ConfigError::index`] `i` (shown as `agents[i].position`): a
    /// position, heading, average heading, goal offset or divisor that is NaN or infinite
    /// ([`ConfigErrorKind::NotFinite`], with the value), a zero heading or average heading,
    /// or a negative divisor ([`ConfigErrorKind::OutOfRange`]).
    ///
    /// ```
    /// use cogsis_cdm::{Agent, Flock, FlockConfig, Vec2};
    ///
    /// let east = Vec2::new(1.0, 0.0);
    /// let agents = [Agent::new(Vec2::new(1.0, 2.0), east), Agent::new(Vec2::new(f32::NAN, 0.0), east)];
    /// let err = Flock::<f32, 2>::with_agents(&FlockConfig::default(), agents).unwrap_err();
    /// assert_eq!((err.field(), err.index()), ("agents.position", Some(1)));
    /// assert_eq!(err.to_string(), "flock config `agents[1].position` is not finite: must be finite; got NaN");
    /// ```
    pub fn with_agents(cfg: &FlockConfig<T>, agents: [Agent<T>; N]) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg)?;
        f.agents = agents;
        f.core.adopt(&mut f.agents)?;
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
    /// ([`FlockConfig::placement_capacity`]; a [`ConfigErrorKind::Capacity`] error on
    /// `agents` that gives both numbers): a 100,000-agent flock needs a world of side about
    /// 400 (with d = 2.5) and then steps in tens of milliseconds.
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

    /// A flock of the given agents (positions are wrapped into the world, headings and
    /// average headings normalised).
    ///
    /// # Errors
    /// As [`Flock::with_agents`]: an invalid configuration, no agents, or an agent that no
    /// step could use (an error on its field, with its index).
    pub fn from_agents(
        cfg: &FlockConfig<T>,
        agents: alloc::vec::Vec<Agent<T>>,
    ) -> Result<Self, ConfigError> {
        let mut f = Self::blank(cfg, agents.len())?;
        f.agents = agents;
        let mut a = core::mem::take(&mut f.agents);
        f.core.adopt(&mut a)?;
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
