//! Everything of a flock but its agents (`Core`, defined with the storage types): its
//! construction from a configuration (validation and the derived parameters), the attractor
//! strengths, and the end of a step (step counter, occupancies and decision).

use crate::attractor::{Attractor, Field};
use crate::config::{ConfigError, ConfigErrorKind, FlockConfig};
use crate::decision::{DecisionError, NeedSet, check_urgencies};
use crate::lattice::LatticeForce;
use crate::neighbours::{AUTO_GRID_MIN_AGENTS, Grid, NeighbourSearch};
use crate::scalar::Real;
use crate::world::World;

use super::fixed::FixedPoint;
use super::{Core, UpdateOrder};

impl<T: Real, const A: usize> Core<T, A> {
    /// Validates `cfg` for a flock of `agents` agents whose grid may use `cell_capacity`
    /// cells.
    pub(super) fn new(
        cfg: &FlockConfig<T>,
        agents: usize,
        cell_capacity: usize,
    ) -> Result<Self, ConfigError> {
        cfg.validate()?;
        if agents == 0 {
            return Err(ConfigError::new(
                "agents",
                ConfigErrorKind::OutOfRange,
                "at least 1 agent",
            )
            .with_value(0.0));
        }
        // The step indexes agents with `u32`.
        if agents > u32::MAX as usize {
            return Err(ConfigError::new(
                "agents",
                ConfigErrorKind::Capacity,
                "at most u32::MAX agents",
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

    pub(super) fn set_urgencies(&mut self, urgencies: &[f32]) -> Result<(), DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        for (k, &u) in urgencies.iter().enumerate() {
            let m = self.clamp_strength(T::from_f32(u));
            self.put_strength(k, m);
        }
        Ok(())
    }

    pub(super) fn set_strength(&mut self, need: usize, m: T) -> Result<(), DecisionError> {
        if need >= self.needs {
            return Err(DecisionError::need_out_of_range(need, self.needs));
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

    /// Ends a step: the neighbour count, the step counter, the occupancies and the decision.
    pub(super) fn finish(&mut self, pairs: u64, occupancy: [u32; A]) {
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

    pub(super) fn attractor(&self, k: usize) -> Option<Attractor<T>> {
        let centre = self.field.centre(k)?;
        Some(Attractor {
            centre,
            sigma: self.field.sigma(k)?,
            strength: self.field.strength(k)?,
        })
    }
}
