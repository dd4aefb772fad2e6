//! Where a flock starts: the start square for a number of agents, the most agents a world
//! places, and the placement or adoption of the agents.

use rand_core::Rng;

use crate::config::{ConfigError, FlockConfig};
use crate::scalar::{Real, Vec2};

use super::Core;
use super::agent::Agent;

/// Agents that start in the configured square as they are (the reference flock).
pub const START_REFERENCE_AGENTS: usize = 15;

impl<T: Real> FlockConfig<T> {
    /// The most agents [`DynFlock::new`] (feature `alloc`) places in this world: four per d²
    /// lattice cell (`⌊4 · world_size² / d²⌋`; 2,304 in the reference world of side 60 with
    /// d = 2.5).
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
    ///
    // Without `alloc` the link goes to docs.rs, whose build has every feature.
    #[cfg_attr(feature = "alloc", doc = "[`DynFlock::new`]: super::DynFlock::new")]
    #[cfg_attr(
        not(feature = "alloc"),
        doc = "[`DynFlock::new`]: https://docs.rs/cogsis-cdm/latest/cogsis_cdm/flock/struct.DynFlock.html#method.new"
    )]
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

impl<T: Real, const A: usize> Core<T, A> {
    /// Places `agents` uniformly in the start square (of half-side
    /// [`FlockConfig::start_spread`]), all with the start heading.
    pub(super) fn place<R: Rng + ?Sized>(
        &self,
        cfg: &FlockConfig<T>,
        rng: &mut R,
        agents: &mut [Agent<T>],
    ) {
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

    /// Checks user-supplied agents, wraps their positions and normalises their headings; the
    /// first bad agent is reported with its index.
    pub(super) fn adopt(&self, agents: &mut [Agent<T>]) -> Result<(), ConfigError> {
        for (i, a) in agents.iter_mut().enumerate() {
            *a = a.adopted(&self.world).map_err(|e| e.with_index(i))?;
        }
        Ok(())
    }
}
