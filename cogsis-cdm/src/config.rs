//! The flock's configuration: every parameter of the reference model (see
//! [the reference model, §1](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#1-the-decision-maker-world-and-flock)),
//! with `Default` = the reference model and [`FlockConfig::validate`] naming the bad field
//! and the value it was given.

use core::fmt;

use crate::attractor::{Attractor, ContextSampling};
use crate::decision::MAX_NEEDS;
use crate::flock::UpdateOrder;
use crate::habituation::Habituation;
use crate::motive::Motive;
use crate::neighbours::NeighbourSearch;
use crate::scalar::{Real, Vec2};

/// What is wrong with a configuration value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ConfigErrorKind {
    /// NaN or infinite.
    NotFinite,
    /// Outside the allowed range (the error's [`ConfigError::requirement`] says which).
    OutOfRange,
    /// More than fits: more needs than [`MAX_NEEDS`], more attractors than a flock's
    /// capacity, more agents than its indices or its world hold. (A flock of 0 agents is
    /// [`OutOfRange`](Self::OutOfRange): at least 1.)
    Capacity,
}

/// A configuration value that cannot be used: which field (and, in a list, which
/// [`index`](Self::index)), what kind of problem, the requirement it breaks and, where there
/// is one, the value it was given ([`value`](Self::value), or [`count`](Self::count) against
/// [`limit`](Self::limit)).
///
/// ```
/// use cogsis_cdm::{Flock, FlockConfig};
///
/// let three = FlockConfig::<f32>::with_needs(3)?; // 3 needs + the neutral attractor
/// let err = Flock::<f32, 15>::seeded(&three, 1).unwrap_err(); // room for 3 attractors only
/// assert_eq!((err.count(), err.limit()), (Some(4), Some(3)));
/// assert_eq!(
///     err.to_string(),
///     "flock config `needs` exceeds a capacity: must be at most the flock's attractor \
///      capacity ATTRACTORS (needs + the neutral attractor; attractors_for(needs) computes it); \
///      got 4, at most 3"
/// );
/// let mut bad = FlockConfig::<f32>::default();
/// bad.lattice.h = 1.5;
/// assert_eq!(bad.validate().unwrap_err().to_string(), "flock config `lattice.h` is out of range: must be in [0, 1); got 1.5");
/// # Ok::<(), cogsis_cdm::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ConfigError {
    field: &'static str,
    index: Option<usize>,
    kind: ConfigErrorKind,
    requirement: &'static str,
    given: Given,
}

/// What a [`ConfigError`] was given (private: read through its accessors).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Given {
    Nothing,
    /// A number, as its `f64` bits (so the error stays `Eq`).
    Value(u64),
    /// A count and the largest allowed.
    Count {
        count: usize,
        limit: usize,
    },
}

impl ConfigError {
    /// An error for `field` (a dotted path such as `"lattice.h"`).
    pub const fn new(
        field: &'static str,
        kind: ConfigErrorKind,
        requirement: &'static str,
    ) -> Self {
        ConfigError {
            field,
            index: None,
            kind,
            requirement,
            given: Given::Nothing,
        }
    }

    /// The same error, reporting the number `value` the field was given.
    pub const fn with_value(self, value: f64) -> Self {
        ConfigError {
            given: Given::Value(value.to_bits()),
            ..self
        }
    }

    /// The same error, for entry `index` of the list `field` names (a need of
    /// [`FlockConfig::needs`], an agent given to a flock): shown as `needs[2].sigma`.
    pub const fn with_index(self, index: usize) -> Self {
        ConfigError {
            index: Some(index),
            ..self
        }
    }

    /// The same error, reporting a count (`count` needs, agents, attractors) against the
    /// largest allowed, `limit`.
    pub const fn with_count(self, count: usize, limit: usize) -> Self {
        ConfigError {
            given: Given::Count { count, limit },
            ..self
        }
    }

    /// The offending field, as a dotted path into [`FlockConfig`] without the list index
    /// (`needs[2].sigma` is `"needs.sigma"` with [`index`](Self::index) 2), `"agents"` for
    /// the flock size, or a field of a given agent (`"agents.position"`, with the agent's
    /// index).
    pub const fn field(&self) -> &'static str {
        self.field
    }

    /// Which entry of a list the error concerns: the need of `needs.*` errors, the agent of
    /// `agents.*` errors; `None` for any other field.
    pub const fn index(&self) -> Option<usize> {
        self.index
    }

    /// What is wrong.
    pub const fn kind(&self) -> ConfigErrorKind {
        self.kind
    }

    /// The rule the value breaks, e.g. `"in [0, 1)"`.
    pub const fn requirement(&self) -> &'static str {
        self.requirement
    }

    /// The number the field was given, where the error concerns one number.
    pub const fn value(&self) -> Option<f64> {
        match self.given {
            Given::Value(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// The count given (needs, agents, attractors), for a [`ConfigErrorKind::Capacity`] error.
    pub const fn count(&self) -> Option<usize> {
        match self.given {
            Given::Count { count, .. } => Some(count),
            _ => None,
        }
    }

    /// The largest count allowed, for a [`ConfigErrorKind::Capacity`] error.
    pub const fn limit(&self) -> Option<usize> {
        match self.given {
            Given::Count { limit, .. } => Some(limit),
            _ => None,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.kind {
            ConfigErrorKind::NotFinite => "is not finite",
            ConfigErrorKind::OutOfRange => "is out of range",
            ConfigErrorKind::Capacity => "exceeds a capacity",
        };
        f.write_str("flock config `")?;
        match (self.index, self.field.split_once('.')) {
            (None, _) => f.write_str(self.field)?,
            (Some(i), None) => write!(f, "{}[{i}]", self.field)?,
            (Some(i), Some((list, rest))) => write!(f, "{list}[{i}].{rest}")?,
        }
        write!(f, "` {what}: must be {}", self.requirement)?;
        match self.given {
            Given::Nothing => Ok(()),
            Given::Value(bits) => write!(f, "; got {}", f64::from_bits(bits)),
            Given::Count { count, limit } => write!(f, "; got {count}, at most {limit}"),
        }
    }
}

impl core::error::Error for ConfigError {}

impl crate::decision::Error for ConfigError {
    fn kind(&self) -> crate::decision::ErrorKind {
        crate::decision::ErrorKind::Other
    }
}

/// Parameters of the Olfati-Saber lattice force (see [`crate::lattice`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LatticeConfig<T> {
    /// σ-norm parameter ε (0.5).
    pub epsilon: T,
    /// φ parameter a (5), `0 < a ≤ b`.
    pub a: T,
    /// φ parameter b (5).
    pub b: T,
    /// Desired spacing d (2.5).
    pub d: T,
    /// Interaction range r (1.2 d = 3), `r > d`.
    pub r: T,
    /// Bump parameter h (0.5), in `[0, 1)`.
    pub h: T,
}

impl<T: Real> Default for LatticeConfig<T> {
    fn default() -> Self {
        LatticeConfig {
            epsilon: T::from_f64(0.5),
            a: T::from_f64(5.0),
            b: T::from_f64(5.0),
            d: T::from_f64(2.5),
            r: T::from_f64(3.0),
            h: T::from_f64(0.5),
        }
    }
}

/// Kinematic (unicycle) motion parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MotionConfig<T> {
    /// Largest heading change per step, radians (3.5° = 0.0611), in `(0, π]`.
    pub max_turn: T,
    /// Step length per unit of |u| (0.005).
    pub step_gain: T,
    /// Shortest step of an agent with neighbours (0.05).
    pub min_step: T,
    /// Shortest step of an agent without neighbours (0.1).
    pub min_step_isolated: T,
    /// Longest step (3.0), at least both minima.
    pub max_step: T,
}

impl<T: Real> Default for MotionConfig<T> {
    fn default() -> Self {
        MotionConfig {
            max_turn: T::from_f64(3.5f64.to_radians()),
            step_gain: T::from_f64(0.005),
            min_step: T::from_f64(0.05),
            min_step_isolated: T::from_f64(0.1),
            max_step: T::from_f64(3.0),
        }
    }
}

/// Initial placement.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StartConfig<T> {
    /// Centre of the start square ((15, 30)).
    pub centre: Vec2<T>,
    /// Half-width of the start square (2): each coordinate uniform in `centre ± spread`. A
    /// flock of more than 15 agents starts in a larger square, see
    /// [`FlockConfig::start_spread`].
    pub spread: T,
    /// Initial heading of every agent, radians (0 = east).
    pub heading: T,
}

impl<T: Real> StartConfig<T> {
    /// The start of [`FlockConfig::with_needs`] for `n ≠ 2` needs in a world of side
    /// `world`: the square is centred on the world's centre (the neutral attractor), at
    /// `world / 4` from every need's attractor, and every agent heads along the bisector
    /// between the attractors of need `n − 1` and need 0 (angle `−90° − 180°/n`).
    fn clear_of_layout(n: usize, world: f64) -> Self {
        let heading = -core::f64::consts::FRAC_PI_2 - core::f64::consts::PI / n as f64;
        StartConfig {
            centre: Vec2::new(T::from_f64(world / 2.0), T::from_f64(world / 2.0)),
            spread: T::from_f64(2.0),
            heading: T::from_f64(heading),
        }
    }
}

impl<T: Real> Default for StartConfig<T> {
    fn default() -> Self {
        StartConfig {
            centre: Vec2::new(T::from_f64(15.0), T::from_f64(30.0)),
            spread: T::from_f64(2.0),
            heading: T::ZERO,
        }
    }
}

/// How the decision is read from the flock.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DecisionConfig<T> {
    /// Agents within this distance of a need's attractor centre count for it (7).
    pub radius: T,
    /// A need is active while at least `max(1, ⌊quorum · N⌋)` agents are there (0.5, so 7 of
    /// 15), in `(0, 1]`.
    pub quorum: T,
}

impl<T: Real> Default for DecisionConfig<T> {
    fn default() -> Self {
        DecisionConfig {
            radius: T::from_f64(7.0),
            quorum: T::from_f64(0.5),
        }
    }
}

/// Every parameter of the flocking CDM. `Default` is the reference model
/// ([reference model §1](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#1-the-decision-maker-world-and-flock))
/// with two needs: temperature (need 0) and charge (need 1).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FlockConfig<T> {
    /// Side of the square periodic world (60).
    pub world_size: T,
    /// One attractor per need, in need order; 0 to [`MAX_NEEDS`]. Their `strength` is the
    /// initial value only: [`DecisionMaker::step`](crate::DecisionMaker::step) sets it from
    /// the urgencies. A flock of no needs is valid and decides nothing: its `step` takes an
    /// empty slice of urgencies and returns the empty set, while the agents flock under the
    /// neutral attractor alone (or, without it, under the lattice and motive forces only).
    pub needs: heapless::Vec<Attractor<T>, MAX_NEEDS>,
    /// The neutral resting attractor with its fixed strength (at (30, 30), σ = 15, 0.5), or
    /// `None` for none.
    pub neutral: Option<Attractor<T>>,
    /// Field gain (20): the numerator of the Gaussian amplitude `gain / (σ √(2π))`.
    pub field_gain: T,
    /// Context multiplier `ctx_mult` (185).
    pub ctx_mult: T,
    /// Where the context force samples the field (rounded lattice points).
    pub sampling: ContextSampling,
    /// Habituation (on by default), or `None` to switch it off.
    pub habituation: Option<Habituation<T>>,
    /// Lattice-force parameters.
    pub lattice: LatticeConfig<T>,
    /// Neighbourhood radius for the lattice force and the motive (8.4; the paper rounds it
    /// to 8), at most half the world.
    pub neighbour_radius: T,
    /// Motive (virtual goal) parameters.
    pub motive: Motive<T>,
    /// Motion parameters.
    pub motion: MotionConfig<T>,
    /// Initial placement.
    pub start: StartConfig<T>,
    /// Decision read-out.
    pub decision: DecisionConfig<T>,
    /// Urgencies above this are saturated before they become attractor strengths (1e6), so
    /// no finite urgency can overflow the field. Positive.
    pub max_strength: T,
    /// Neighbour search strategy (automatic).
    pub search: NeighbourSearch,
    /// The order agents are updated in within a step: [`UpdateOrder::Synchronous`] (the
    /// default), or [`UpdateOrder::Sequential`], the authors' C++ core. Absent from a
    /// serialized configuration, it is the default.
    #[cfg_attr(feature = "serde", serde(default))]
    pub update: UpdateOrder,
}

impl<T: Real> Default for FlockConfig<T> {
    fn default() -> Self {
        Self::reference()
    }
}

impl<T: Real> FlockConfig<T> {
    /// The reference model: two needs, temperature at (30, 15) and charge at (30, 45), σ = 7,
    /// and the neutral attractor at (30, 30), σ = 15, strength 0.5.
    pub fn reference() -> Self {
        let f = T::from_f64;
        let mut needs = heapless::Vec::new();
        let _ = needs.push(Attractor::new(f(30.0), f(15.0), f(7.0), T::ZERO));
        let _ = needs.push(Attractor::new(f(30.0), f(45.0), f(7.0), T::ZERO));
        FlockConfig {
            world_size: f(60.0),
            needs,
            neutral: Some(Attractor::new(f(30.0), f(30.0), f(15.0), f(0.5))),
            field_gain: f(20.0),
            ctx_mult: f(185.0),
            sampling: ContextSampling::Lattice,
            habituation: Some(Habituation::default()),
            lattice: LatticeConfig::default(),
            neighbour_radius: f(8.4),
            motive: Motive::default(),
            motion: MotionConfig::default(),
            start: StartConfig::default(),
            decision: DecisionConfig::default(),
            max_strength: f(1.0e6),
            search: NeighbourSearch::Auto,
            update: UpdateOrder::Synchronous,
        }
    }

    /// The reference model as the authors' C++ CDM core runs it: [`reference`](Self::reference)
    /// with [`UpdateOrder::Sequential`] (agents updated one after another, in place). That
    /// is the one difference from the core that changes the flock's decisions measurably:
    /// with it, the steps to a quorum match the core's for strong and weak urgencies alike
    /// (the `latency` tests). The core's other differences (it wraps only one sign of a
    /// difference on the torus, its field does not wrap, it holds the virtual goal as a point
    /// and re-projects it on step 1 too) are not reproduced; each alone moves those medians by
    /// less than their seed-to-seed spread.
    pub fn published() -> Self {
        FlockConfig {
            update: UpdateOrder::Sequential,
            ..Self::reference()
        }
    }

    /// The reference model with `n` needs (`0..=MAX_NEEDS`) in the default layout: need k's
    /// attractor (σ = 7) sits on the circle of radius `world_size / 4` (15) around the
    /// world's centre at angle `−90° + k · 360°/n`; the neutral attractor stays at the centre.
    /// For `n = 2` that is exactly the reference model, start included (attractors at
    /// (30, 15) and (30, 45), agents starting near (15, 30) heading east); for `n = 1` a
    /// single attractor at (30, 15); for `n = 0` none, only the neutral attractor, and the
    /// reference start (a flock that decides nothing, see [`needs`](Self::needs)). With many
    /// needs the attractors overlap (their spacing on the circle is `2π · 15 / n`).
    ///
    /// **The start for `n ≠ 0, 2`.** The reference start square (15, 30) lies on the circle,
    /// so with other counts it would sit on or near an attractor (with four needs, on need
    /// 3's) and report that need active at zero urgency. For those `n` the start square is
    /// therefore centred on the world's centre (30, 30), 15 units from every need's attractor
    /// (at least 12 for an agent of the ±2 square, beyond the decision radius 7), and the
    /// agents head along the bisector between the attractors of need `n − 1` and need 0
    /// (angle `−90° − 180°/n`), out through the widest gap. With every urgency 0, no need is
    /// active in the first 50 steps for `n = 1..=8` (a test holds this for several seeds).
    ///
    /// # Errors
    /// More than [`MAX_NEEDS`] needs: a [`ConfigErrorKind::Capacity`] error on `"needs"`
    /// with the count and the limit.
    pub fn with_needs(n: usize) -> Result<Self, ConfigError> {
        if n > MAX_NEEDS {
            return Err(ConfigError::new(
                "needs",
                ConfigErrorKind::Capacity,
                "at most MAX_NEEDS needs",
            )
            .with_count(n, MAX_NEEDS));
        }
        let mut cfg = Self::reference();
        if n == 2 {
            return Ok(cfg);
        }
        cfg.needs.clear();
        if n == 0 {
            // Nothing to keep clear of: the reference start stays.
            return Ok(cfg);
        }
        let c = 30.0;
        for k in 0..n {
            let (x, y) = if k == 0 {
                (c, 15.0)
            } else {
                let a = -core::f64::consts::FRAC_PI_2
                    + k as f64 * 2.0 * core::f64::consts::PI / n as f64;
                (c + 15.0 * libm::cos(a), c + 15.0 * libm::sin(a))
            };
            let _ = cfg.needs.push(Attractor::new(
                T::from_f64(x),
                T::from_f64(y),
                T::from_f64(7.0),
                T::ZERO,
            ));
        }
        cfg.start = StartConfig::clear_of_layout(n, 60.0);
        Ok(cfg)
    }

    /// Checks every field; the first bad one is reported by name.
    pub fn validate(&self) -> Result<(), ConfigError> {
        use ConfigErrorKind::{NotFinite, OutOfRange};
        fn finite<T: Real>(field: &'static str, v: T) -> Result<T, ConfigError> {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(ConfigError::new(field, NotFinite, "finite").with_value(v.to_f64()))
            }
        }
        fn positive<T: Real>(field: &'static str, v: T) -> Result<T, ConfigError> {
            if finite(field, v)? > T::ZERO {
                Ok(v)
            } else {
                Err(ConfigError::new(field, OutOfRange, "positive").with_value(v.to_f64()))
            }
        }
        fn non_negative<T: Real>(field: &'static str, v: T) -> Result<T, ConfigError> {
            if finite(field, v)? >= T::ZERO {
                Ok(v)
            } else {
                Err(ConfigError::new(field, OutOfRange, "non-negative").with_value(v.to_f64()))
            }
        }
        let w = positive("world_size", self.world_size)?;
        for (k, a) in self.needs.iter().enumerate() {
            let need = |e: ConfigError| e.with_index(k);
            finite("needs.centre", a.centre.x).map_err(need)?;
            finite("needs.centre", a.centre.y).map_err(need)?;
            positive("needs.sigma", a.sigma).map_err(need)?;
            non_negative("needs.strength", a.strength).map_err(need)?;
        }
        if let Some(a) = &self.neutral {
            finite("neutral.centre", a.centre.x)?;
            finite("neutral.centre", a.centre.y)?;
            positive("neutral.sigma", a.sigma)?;
            non_negative("neutral.strength", a.strength)?;
        }
        non_negative("field_gain", self.field_gain)?;
        non_negative("ctx_mult", self.ctx_mult)?;
        if let Some(h) = &self.habituation {
            finite("habituation.threshold", h.threshold)?;
            non_negative("habituation.rise", h.rise)?;
            non_negative("habituation.decay", h.decay)?;
            non_negative("habituation.max", h.max)?;
            positive("habituation.engage", h.engage)?;
        }
        let l = &self.lattice;
        positive("lattice.epsilon", l.epsilon)?;
        let a = positive("lattice.a", l.a)?;
        if finite("lattice.b", l.b)? < a {
            return Err(
                ConfigError::new("lattice.b", OutOfRange, "at least lattice.a")
                    .with_value(l.b.to_f64()),
            );
        }
        // φ uses a + b: it must be a number of the flock's type (keeps every lattice term
        // finite, which the exact neighbour sums rely on).
        if !(l.a + l.b).is_finite() {
            return Err(ConfigError::new(
                "lattice.b",
                OutOfRange,
                "lattice.a + lattice.b finite",
            ));
        }
        let d = positive("lattice.d", l.d)?;
        if finite("lattice.r", l.r)? <= d {
            return Err(
                ConfigError::new("lattice.r", OutOfRange, "greater than lattice.d")
                    .with_value(l.r.to_f64()),
            );
        }
        let h = finite("lattice.h", l.h)?;
        if !(h >= T::ZERO && h < T::ONE) {
            return Err(
                ConfigError::new("lattice.h", OutOfRange, "in [0, 1)").with_value(h.to_f64())
            );
        }
        let r = positive("neighbour_radius", self.neighbour_radius)?;
        if r > w * T::from_f64(0.5) {
            return Err(ConfigError::new(
                "neighbour_radius",
                OutOfRange,
                "at most half the world size",
            )
            .with_value(r.to_f64()));
        }
        finite("motive.distance", self.motive.distance)?;
        finite("motive.c1", self.motive.c1)?;
        if self.motive.update_every == 0 {
            return Err(
                ConfigError::new("motive.update_every", OutOfRange, "at least 1").with_value(0.0),
            );
        }
        let m = &self.motion;
        let turn = positive("motion.max_turn", m.max_turn)?;
        if turn > T::from_f64(core::f64::consts::PI) {
            return Err(ConfigError::new("motion.max_turn", OutOfRange, "in (0, π]")
                .with_value(turn.to_f64()));
        }
        non_negative("motion.step_gain", m.step_gain)?;
        let lo = non_negative("motion.min_step", m.min_step)?;
        let lo_iso = non_negative("motion.min_step_isolated", m.min_step_isolated)?;
        let hi = finite("motion.max_step", m.max_step)?;
        if hi < lo || hi < lo_iso {
            return Err(ConfigError::new(
                "motion.max_step",
                OutOfRange,
                "at least motion.min_step and motion.min_step_isolated",
            )
            .with_value(hi.to_f64()));
        }
        finite("start.centre", self.start.centre.x)?;
        finite("start.centre", self.start.centre.y)?;
        let s = non_negative("start.spread", self.start.spread)?;
        if s > w {
            return Err(
                ConfigError::new("start.spread", OutOfRange, "at most the world size")
                    .with_value(s.to_f64()),
            );
        }
        finite("start.heading", self.start.heading)?;
        positive("decision.radius", self.decision.radius)?;
        let q = positive("decision.quorum", self.decision.quorum)?;
        if q > T::ONE {
            return Err(
                ConfigError::new("decision.quorum", OutOfRange, "in (0, 1]").with_value(q.to_f64())
            );
        }
        let max_m = positive("max_strength", self.max_strength)?;
        // `update`: every `UpdateOrder` is valid with every other field (the sequential
        // order searches all pairs whatever `search` says), so there is nothing to check.
        // Derived values must stay finite for every allowed strength: the precision
        // 1/(2σ²) and the context force's bound 2 · m · gain / (σ √(2π)) · ctx_mult summed
        // over all attractors.
        let sqrt_2pi = T::from_f64(2.506_628_274_631_000_2);
        let count = T::from_f64((self.needs.len() + 1) as f64);
        let bound = |a: &Attractor<T>, m: T| {
            let precision = T::ONE / (T::from_f64(2.0) * a.sigma * a.sigma);
            let force = T::from_f64(2.0) * m * self.field_gain / (a.sigma * sqrt_2pi)
                * self.ctx_mult
                * count;
            precision.is_finite() && force.is_finite()
        };
        for (k, a) in self.needs.iter().enumerate() {
            if !bound(a, max_m) {
                return Err(ConfigError::new(
                    "needs.sigma",
                    OutOfRange,
                    "large enough that the field and its force at max_strength stay finite",
                )
                .with_value(a.sigma.to_f64())
                .with_index(k));
            }
        }
        if let Some(a) = &self.neutral
            && !bound(a, a.strength)
        {
            return Err(ConfigError::new(
                "neutral.sigma",
                OutOfRange,
                "large enough that the field and its force stay finite",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_is_valid_and_bad_fields_are_named() {
        let c = FlockConfig::<f32>::default();
        assert_eq!(c.validate(), Ok(()));
        let mut bad = c.clone();
        bad.lattice.h = 1.0;
        let e = bad.validate().unwrap_err();
        assert_eq!(
            (e.field(), e.kind()),
            ("lattice.h", ConfigErrorKind::OutOfRange)
        );
        let mut bad = c.clone();
        bad.world_size = f32::NAN;
        assert_eq!(bad.validate().unwrap_err().field(), "world_size");
        let mut bad = c.clone();
        bad.needs[1].sigma = 0.0;
        assert_eq!(bad.validate().unwrap_err().field(), "needs.sigma");
        let mut bad = c.clone();
        bad.neighbour_radius = 31.0;
        assert_eq!(bad.validate().unwrap_err().field(), "neighbour_radius");
        let mut bad = c.clone();
        bad.motive.update_every = 0;
        assert_eq!(bad.validate().unwrap_err().field(), "motive.update_every");
        let mut bad = c.clone();
        bad.decision.quorum = 1.5;
        assert_eq!(bad.validate().unwrap_err().field(), "decision.quorum");
        let mut bad = c.clone();
        bad.needs[0].sigma = 1e-30;
        assert_eq!(bad.validate().unwrap_err().field(), "needs.sigma");
        let mut bad = c.clone();
        bad.neutral = Some(Attractor::new(30.0, 30.0, 1e-20, 1e30));
        assert_eq!(bad.validate().unwrap_err().field(), "neutral.sigma");
        let mut bad = c;
        bad.motion.max_step = 0.01;
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field(), "motion.max_step");
        assert!(std::format!("{e}").contains("motion.max_step"));
    }

    #[test]
    fn a_need_is_named_by_its_index() {
        let c = FlockConfig::<f32>::with_needs(3).unwrap();
        let mut bad = c.clone();
        bad.needs[1].centre.y = f32::NAN;
        let e = bad.validate().unwrap_err();
        assert_eq!(
            (e.field(), e.index(), e.kind()),
            ("needs.centre", Some(1), ConfigErrorKind::NotFinite)
        );
        assert_eq!(
            std::format!("{e}"),
            "flock config `needs[1].centre` is not finite: must be finite; got NaN"
        );
        let mut bad = c.clone();
        bad.needs[2].sigma = -1.0;
        assert_eq!(
            std::format!("{}", bad.validate().unwrap_err()),
            "flock config `needs[2].sigma` is out of range: must be positive; got -1"
        );
        let mut bad = c.clone();
        bad.needs[0].strength = f32::INFINITY;
        assert_eq!(bad.validate().unwrap_err().index(), Some(0));
        let mut bad = c.clone();
        bad.needs[2].sigma = 1e-30;
        let e = bad.validate().unwrap_err();
        assert_eq!((e.field(), e.index()), ("needs.sigma", Some(2)));
        assert!(std::format!("{e}").starts_with("flock config `needs[2].sigma` is out of range"));
        // Fields outside the list have no index.
        let mut bad = c;
        bad.neutral = Some(Attractor::new(f32::NAN, 30.0, 15.0, 0.5));
        let e = bad.validate().unwrap_err();
        assert_eq!((e.field(), e.index()), ("neutral.centre", None));
        assert_eq!(
            std::format!("{e}"),
            "flock config `neutral.centre` is not finite: must be finite; got NaN"
        );
        // An index on a field of one segment follows it.
        let e = ConfigError::new("agents", ConfigErrorKind::OutOfRange, "positive").with_index(4);
        assert_eq!(
            std::format!("{e}"),
            "flock config `agents[4]` is out of range: must be positive"
        );
    }

    #[test]
    fn published_is_the_reference_updated_sequentially() {
        let p = FlockConfig::<f32>::published();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(p.update, UpdateOrder::Sequential);
        assert_eq!(
            FlockConfig::<f32>::default().update,
            UpdateOrder::Synchronous
        );
        assert_eq!(
            FlockConfig {
                update: UpdateOrder::Synchronous,
                ..p
            },
            FlockConfig::reference()
        );
    }

    #[cfg(feature = "serde")]
    #[test]
    fn update_order_serializes_and_defaults_when_absent() {
        let p = FlockConfig::<f64>::published();
        let json = serde_json::to_string(&p).unwrap();
        assert!(json.contains("\"update\":\"Sequential\""), "{json}");
        assert_eq!(serde_json::from_str::<FlockConfig<f64>>(&json).unwrap(), p);
        // A configuration written before the field existed reads as synchronous.
        let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
        v.as_object_mut().unwrap().remove("update");
        let old: FlockConfig<f64> = serde_json::from_value(v).unwrap();
        assert_eq!(old, FlockConfig::reference());
        assert!(serde_json::from_str::<UpdateOrder>("\"InPlace\"").is_err());
    }

    #[test]
    fn default_layouts() {
        let two = FlockConfig::<f64>::with_needs(2).unwrap();
        assert_eq!(two, FlockConfig::reference());
        assert_eq!(two.needs[0].centre, Vec2::new(30.0, 15.0));
        assert_eq!(two.needs[1].centre, Vec2::new(30.0, 45.0));
        let four = FlockConfig::<f64>::with_needs(4).unwrap();
        assert_eq!(four.needs.len(), 4);
        assert!((four.needs[1].centre.x - 45.0).abs() < 1e-12);
        assert!((four.needs[2].centre.y - 45.0).abs() < 1e-12);
        assert!(four.validate().is_ok());
        // No needs: the reference without the needs' attractors, as valid as validate says.
        let none = FlockConfig::<f32>::with_needs(0).unwrap();
        assert!(none.needs.is_empty());
        assert_eq!(none.validate(), Ok(()));
        assert_eq!(
            FlockConfig {
                needs: FlockConfig::reference().needs,
                ..none
            },
            FlockConfig::reference()
        );
        let e = FlockConfig::<f32>::with_needs(MAX_NEEDS + 1).unwrap_err();
        assert_eq!(
            (e.field(), e.kind(), e.count(), e.limit()),
            ("needs", ConfigErrorKind::Capacity, Some(33), Some(32))
        );
        assert_eq!(
            std::format!("{e}"),
            "flock config `needs` exceeds a capacity: must be at most MAX_NEEDS needs; got 33, \
             at most 32"
        );
        assert_eq!(
            FlockConfig::<f32>::with_needs(MAX_NEEDS)
                .unwrap()
                .needs
                .len(),
            MAX_NEEDS
        );
    }
}
