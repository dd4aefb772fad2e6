//! The robot's controller in the simulator: `cogsis-control`'s [`CogsisController`] with a
//! binary CMM from `cogsis-cmm` as its internal image and, as its decision maker, the
//! flocking CDM of `cogsis-cdm` (CDM arm) or the paper's [`ThresholdControl`] (threshold
//! arm), adapted to the simulator's [`Brain`] seam.
//!
//! Units: the world is in centimetres, the controller in metres (its step is 0.05 m, its
//! wall distance 0.10 m); the adapter converts. The controller is told which needs are being
//! met (`TickInput::met`): a need to restore while the robot is in its zone, a need to avoid
//! while it is out of it. Its proximity input is the nearest wall (distance and bearing)
//! within the configured sensor range.

use core::time::Duration;

use cogsis_cdm::{DecisionMaker, Flock, FlockConfig, NeedSet, attractors_for};
use cogsis_cmm::{FixedCmm, words_for};
use cogsis_control::{
    Behaviour as CtlBehaviour, ChromotaxisConfig, CogsisController, Combine, Command,
    ControllerConfig, Ensemble, ForgetRule as CtlForgetRule, Goal, LastCommand, LearningConfig,
    MotivationConfig, MotivationWta, NeedConfig, Obstacle, Polarity as CtlPolarity, Rule,
    ThresholdControl, WallTurn as CtlWallTurn,
};
use cogsis_sensors::UrgencyMapping;
use rand_core::SeedableRng;

use crate::config::{
    Channel, Config, ForgetRule, MAX_CHANNELS, MAX_NEEDS, Need, Polarity, WallTurn,
};
use crate::error::{SimError, SimErrorKind};
use crate::models::Behaviour;
use crate::models::intended::brain::{Act, Brain, BrainError, Senses};
use crate::models::intended::fixed::FixedDm;
use crate::models::intended::mapped::Mapped;
use crate::models::intended::world::Motion;

/// Colour channels the controller reads: [`MAX_CHANNELS`]; a configuration's channels come
/// first, the rest are dark and never cue (so a 3-channel configuration runs as before).
pub const COLOURS: usize = MAX_CHANNELS;
/// Agents in the CDM flock (the reference model).
pub const AGENTS: usize = 15;

/// The internal image: a binary CMM of up to [`MAX_NEEDS`] × [`COLOURS`] in one word, no
/// heap (sized to the configuration's needs and channels).
pub type Image = FixedCmm<{ words_for(MAX_NEEDS, COLOURS) }>;
/// The flocking CDM of the reference model, `f32`, 15 agents, room for up to
/// [`MAX_NEEDS`] needs' attractors (and the neutral one).
pub type Cdm = Flock<f32, AGENTS, 0, { attractors_for(MAX_NEEDS) }>;
/// The controller the simulator runs for `N` needs.
pub type Controller<D, const N: usize> = CogsisController<D, Image, LastCommand, N, COLOURS>;

/// A [`CogsisController`] for `N` needs driving the simulated robot.
#[derive(Debug, Clone)]
pub struct CogsisBrain<D, const N: usize> {
    ctl: Controller<D, N>,
    polarity: [Polarity; N],
    /// The configuration's channels (the memory's columns).
    channels: usize,
    /// Light that counts as a full cue ([`Cues::full`]).
    full: f64,
    dt: Duration,
    /// The decision maker as the reference flock, if it is one ([`Brain::flock`]).
    flock: fn(&D) -> Option<&Cdm>,
    /// Readies the decision maker for a tick from what the robot senses (the
    /// winner-take-all's cues); nothing by default.
    prepare: fn(&mut D, &Cues<'_>) -> Result<(), BrainError>,
}

/// What a decision maker may read before a tick beyond the urgencies: the light at the
/// robot, the internal image (which colours each need is associated with) and the light
/// level that counts as a full cue.
#[derive(Debug, Clone, Copy)]
pub struct Cues<'a> {
    /// The light per channel at the robot.
    pub light: &'a crate::config::Light,
    /// The internal image.
    pub image: &'a Image,
    /// The configuration's channel count.
    pub channels: usize,
    /// Light that counts as cue strength 1 (the brightest lamp's peak).
    pub full: f64,
}

impl Cues<'_> {
    /// The strength of need `need`'s cue: the brightest of the colours the image associates
    /// with it, over [`Cues::full`], in `[0, 1]` (0 for a need associated with no colour).
    pub fn strength(&self, need: usize) -> f32 {
        let mut best = 0.0f64;
        for (j, &v) in self.light.iter().enumerate().take(self.channels) {
            if self.image.get(need, j).unwrap_or(false) && v > best {
                best = v;
            }
        }
        if self.full > 0.0 {
            (best / self.full).clamp(0.0, 1.0) as f32
        } else {
            0.0
        }
    }
}

fn no_prepare<D>(_: &mut D, _: &Cues<'_>) -> Result<(), BrainError> {
    Ok(())
}

fn no_flock<D>(_: &D) -> Option<&Cdm> {
    None
}

fn bad(msg: impl Into<String>) -> SimError {
    SimError::new(SimErrorKind::Config, msg)
}

fn need_count<const N: usize>(config: &Config) -> Result<(), SimError> {
    if config.needs.len() == N && config.channels.len() <= COLOURS {
        Ok(())
    } else {
        Err(bad(format!(
            "this controller is built for {N} needs and at most {COLOURS} channels; the config has {} needs and {} channels",
            config.needs.len(),
            config.channels.len()
        )))
    }
}

fn controller_config<const N: usize>(
    config: &Config,
    mapping: impl Fn(&Need) -> UrgencyMapping,
    learning: bool,
    dwells: bool,
) -> ControllerConfig<N, COLOURS> {
    let need = |i: usize| {
        let n = &config.needs[i];
        let polarity = match n.polarity {
            Polarity::Restore => CtlPolarity::Approach,
            Polarity::Avoid => CtlPolarity::Avoid,
        };
        NeedConfig::new(mapping(n), polarity)
    };
    // The dark channels past the configuration's never reach their cue level.
    let mut cue_level = [f32::MAX; COLOURS];
    for c in cue_level.iter_mut().take(config.channels.len()) {
        *c = config.colour_event_threshold as f32;
    }
    ControllerConfig {
        needs: core::array::from_fn(need),
        decision_steps: config.timing.cdm_steps_per_tick,
        dwell_ticks: if dwells { config.robot.dwell_ticks } else { 0 },
        chromotaxis: ChromotaxisConfig {
            step: (config.robot.step / 100.0) as f32,
            probe_angle: config.robot.probe_angle_deg.to_radians() as f32,
            wall_distance: (config.robot.wall_margin / 100.0) as f32,
            wall_turn: match config.robot.wall_turn {
                WallTurn::Reflect => CtlWallTurn::Reflect,
                WallTurn::FaceAway => CtlWallTurn::FaceAway,
            },
        },
        learning: LearningConfig {
            enabled: learning,
            cue_level,
            forget_after: config.robot.forget_after_ticks,
            forget_rule: match config.robot.forget_rule {
                ForgetRule::AllRecalled => CtlForgetRule::AllRecalled,
                ForgetRule::Sought => CtlForgetRule::Sought,
            },
            ..LearningConfig::DEFAULT
        },
    }
}

fn image(config: &Config, learning: bool) -> Result<Image, SimError> {
    let mut img =
        Image::new(config.needs.len(), COLOURS).map_err(|e| bad(format!("internal image: {e}")))?;
    if !learning {
        for (i, row) in config.memory.iter().enumerate() {
            for (j, &on) in row.iter().enumerate() {
                img.set(i, j, on)
                    .map_err(|e| bad(format!("internal image: {e}")))?;
            }
        }
    }
    Ok(img)
}

fn polarity<const N: usize>(config: &Config) -> [Polarity; N] {
    core::array::from_fn(|i| {
        config
            .needs
            .get(i)
            .map_or(Polarity::Restore, |n| n.polarity)
    })
}

/// The control tick as a [`Duration`]; a tick no `Duration` holds (not in a validated
/// configuration) is an error, not a panic.
fn dt(config: &Config) -> Result<Duration, SimError> {
    let tick = config.timing.tick();
    Duration::try_from_secs_f64(tick).map_err(|_| {
        bad(format!(
            "timing.cdm_step × timing.cdm_steps_per_tick (one control tick) must be a non-negative number of seconds a run can count, got {}",
            crate::config::num(tick)
        ))
    })
}

/// A controller error in words, without Debug formatting: the input's message, or the
/// kind of a component's error.
fn control_error<D: DecisionMaker>(
    e: &cogsis_control::ControlError<
        D::Error,
        <Image as cogsis_cmm::image::ErrorType>::Error,
        core::convert::Infallible,
    >,
) -> String {
    use cogsis_cdm::decision::Error as _;
    match e {
        cogsis_control::ControlError::Input(s) => format!("bad tick input: {s}"),
        cogsis_control::ControlError::Decision(d) => format!("decision maker: {}", d.kind()),
        cogsis_control::ControlError::Image(i) => format!("internal image: {}", i.kind()),
        cogsis_control::ControlError::Actuator(a) => match *a {},
    }
}

/// The flocking CDM of the reference model for `needs` needs (the reference layout,
/// [`FlockConfig::with_needs`]; for two needs exactly the reference flock), its agents
/// placed by `seed`.
///
/// # Errors
/// A need count the flock does not take (0 or more than [`MAX_NEEDS`]).
pub fn cdm_for(needs: usize, seed: u64) -> Result<Cdm, SimError> {
    let cfg = if needs == 2 {
        FlockConfig::reference()
    } else {
        FlockConfig::with_needs(needs).map_err(|e| bad(format!("CDM: {e}")))?
    };
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    Cdm::new(&cfg, &mut rng).map_err(|e| bad(format!("CDM: {e}")))
}

/// The flocking CDM of the reference model (two needs), its agents placed by `seed`.
///
/// # Errors
/// The flock rejects its configuration (not expected for the reference).
pub fn cdm(seed: u64) -> Result<Cdm, SimError> {
    cdm_for(2, seed)
}

/// The threshold rule of each need: a restore need is active below its control threshold,
/// an avoid need above it; a need without a threshold never is.
fn rules<const N: usize>(config: &Config) -> [Rule; N] {
    core::array::from_fn(|i| match config.needs.get(i) {
        Some(n) => match (n.control_threshold, n.polarity) {
            (Some(t), Polarity::Restore) => Rule::below(t),
            (Some(t), Polarity::Avoid) => Rule::above(t),
            (None, _) => Rule::below(f32::MIN),
        },
        None => Rule::below(f32::MIN),
    })
}

/// The paper's threshold control for `config`'s `N` needs: a restore need is active below
/// its control threshold, an avoid need above it; a need without a threshold never is.
///
/// # Errors
/// A threshold the control rejects, or a configuration without `N` needs.
pub fn threshold<const N: usize>(config: &Config) -> Result<ThresholdControl<N>, SimError> {
    need_count::<N>(config)?;
    ThresholdControl::new(rules::<N>(config)).map_err(|e| bad(format!("threshold control: {e}")))
}

impl<D: DecisionMaker, const N: usize> CogsisBrain<D, N> {
    /// The controller for the CDM arm (or any decision maker fed urgencies): each need's
    /// urgency mapping from its polarity and baseline ([`Need::urgency_mapping`]); it dwells
    /// unless `robot.dwell_arms` leaves the CDM arm out.
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_urgencies(config: &Config, dm: D, learning: bool) -> Result<Self, SimError> {
        let mode = if learning {
            Learning::Online
        } else {
            Learning::Off
        };
        Self::with_urgencies_in(config, dm, mode)
    }

    /// [`with_urgencies`](CogsisBrain::with_urgencies), the image and learning as `mode`.
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_urgencies_in(config: &Config, dm: D, mode: Learning) -> Result<Self, SimError> {
        need_count::<N>(config)?;
        let dwells = config.robot.dwell_arms.cdm();
        let cfg = controller_config::<N>(config, Need::urgency_mapping, mode.learns(), dwells);
        Self::build(config, dm, mode, cfg)
    }

    /// The controller for the threshold arm (or any decision maker fed raw values); it
    /// dwells unless `robot.dwell_arms` leaves the threshold arm out.
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_raw_values(config: &Config, dm: D) -> Result<Self, SimError> {
        Self::with_raw_values_in(config, dm, Learning::Off)
    }

    /// [`with_raw_values`](CogsisBrain::with_raw_values), the image and learning as `mode`.
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_raw_values_in(config: &Config, dm: D, mode: Learning) -> Result<Self, SimError> {
        need_count::<N>(config)?;
        let dwells = config.robot.dwell_arms.threshold();
        let cfg =
            controller_config::<N>(config, |_| UrgencyMapping::Identity, mode.learns(), dwells);
        Self::build(config, dm, mode, cfg)
    }

    fn build(
        config: &Config,
        dm: D,
        mode: Learning,
        cfg: ControllerConfig<N, COLOURS>,
    ) -> Result<Self, SimError> {
        let empty = mode == Learning::Online;
        let ctl = CogsisController::new(dm, image(config, empty)?, LastCommand::default(), cfg)
            .map_err(|e| bad(format!("controller: {e}")))?;
        Ok(CogsisBrain {
            ctl,
            polarity: polarity::<N>(config),
            channels: config.channels.len(),
            full: config.lamps.iter().map(|l| l.peak).fold(0.0, f64::max),
            dt: dt(config)?,
            flock: no_flock::<D>,
            prepare: no_prepare::<D>,
        })
    }

    /// The controller.
    pub fn controller(&self) -> &Controller<D, N> {
        &self.ctl
    }
}

impl<const N: usize> CogsisBrain<Cdm, N> {
    /// [`with_urgencies`](CogsisBrain::with_urgencies) with the reference flock, which
    /// [`Brain::flock`] then shows to the replay (the CDM arm).
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_flock(config: &Config, flock: Cdm, learning: bool) -> Result<Self, SimError> {
        let mode = if learning {
            Learning::Online
        } else {
            Learning::Off
        };
        Self::with_flock_in(config, flock, mode)
    }

    /// [`with_flock`](CogsisBrain::with_flock), the image and learning as `mode`.
    ///
    /// # Errors
    /// A configuration the controller rejects.
    pub fn with_flock_in(config: &Config, flock: Cdm, mode: Learning) -> Result<Self, SimError> {
        let mut b = CogsisBrain::with_urgencies_in(config, flock, mode)?;
        b.flock = |d| Some(d);
        Ok(b)
    }
}

fn channel(i: usize) -> Channel {
    Channel::from_index(i).unwrap_or_default()
}

impl<D: DecisionMaker, const N: usize> Brain for CogsisBrain<D, N> {
    fn tick(&mut self, senses: &Senses<'_>, _now: f64) -> Result<Act, BrainError> {
        // The image is copied out (one word): `prepare` borrows the decision maker mutably.
        let image = *self.ctl.image();
        let cues = Cues {
            light: &senses.light,
            image: &image,
            channels: self.channels,
            full: self.full,
        };
        (self.prepare)(self.ctl.decision_mut(), &cues)?;
        let mut internal = [0.0f32; N];
        for (d, &v) in internal.iter_mut().zip(senses.internals) {
            *d = v;
        }
        let colour = senses.light.map(|v| v as f32);
        let mut met = NeedSet::new();
        for (i, (&z, p)) in senses.in_zone.iter().zip(&self.polarity).enumerate() {
            let meeting = match p {
                Polarity::Restore => z,
                Polarity::Avoid => !z,
            };
            if meeting {
                met.insert(i);
            }
        }
        let obstacle = senses
            .nearest_wall
            .map(|(d, bearing)| Obstacle::new((d / 100.0) as f32, bearing as f32));
        let input = cogsis_control::TickInput {
            internal,
            colour,
            obstacle,
            met: Some(met),
            dt: self.dt,
        };
        let rec = self
            .ctl
            .tick(&input)
            .map_err(|e| BrainError(control_error::<D>(&e)))?;
        let motion = match rec.command {
            Command::Stop => Motion::default(),
            Command::Move(m) => Motion {
                turn: f64::from(m.turn),
                forward: f64::from(m.forward) * 100.0,
            },
        };
        let behaviour = match (rec.behaviour, rec.goal) {
            (CtlBehaviour::Dwelling { .. }, _) => Behaviour::Dwell,
            (_, Goal::Seek(c)) => Behaviour::Seek(channel(c)),
            (_, Goal::Flee(c)) => Behaviour::Flee(channel(c)),
            (_, Goal::Wander) => Behaviour::Wander,
        };
        Ok(Act {
            motion,
            behaviour,
            active: rec.active,
        })
    }

    fn flock(&self) -> Option<&Cdm> {
        (self.flock)(self.ctl.decision())
    }

    fn image(&self) -> Option<Image> {
        Some(*self.ctl.image())
    }

    fn merge_image(&mut self, other: &Image) -> Result<(), BrainError> {
        self.ctl
            .image_mut()
            .merge(other)
            .map_err(|e| BrainError(format!("merging an internal image: {e}")))
    }

    fn memory(&self) -> Vec<Vec<bool>> {
        let img = self.ctl.image();
        (0..N)
            .map(|i| {
                (0..self.channels)
                    .map(|j| img.get(i, j).unwrap_or(false))
                    .collect()
            })
            .collect()
    }
}

/// What the internal image starts with and whether it learns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Learning {
    /// The configured memory, no learning (the paper's comparisons).
    #[default]
    Off,
    /// An empty image that learns online (training).
    Online,
    /// The configured memory, learning on from there (a robot trained before the run,
    /// still learning: relocation).
    Continued,
}

impl Learning {
    /// Whether the controller learns.
    pub const fn learns(self) -> bool {
        !matches!(self, Learning::Off)
    }
}

/// Which decision maker drives a [`brain`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Decider {
    /// The reference flock for the configuration's needs, placed by this seed (the CDM arm).
    Cdm {
        /// The flock's seed ([`crate::seed::flock_seed`]).
        flock_seed: u64,
    },
    /// The paper's thresholds (the threshold arm).
    Threshold,
    /// Always the same needs ([`FixedDm`]), fed urgencies (traversal, wandering).
    Fixed(NeedSet),
    /// The flock (on urgencies, [`Mapped`]) and the threshold control (on raw values) as one
    /// [`Ensemble`] combined by `rule`; it dwells when the threshold arm does.
    Ensemble {
        /// The flock's seed.
        flock_seed: u64,
        /// The combination rule.
        rule: Combine,
    },
    /// The motivation-based winner-take-all ([`MotivationWta`], defaults), on urgencies,
    /// its cues the light of each need's associated colour ([`Cues::strength`]).
    Wta,
}

/// Expands `$body` with `$n` bound as a `const` to the configuration's need count (1 to
/// [`MAX_NEEDS`]): the one place the run-time count meets the controllers' const sizes.
macro_rules! with_needs {
    ($count:expr, $n:ident => $body:expr) => {
        match $count {
            1 => {
                const $n: usize = 1;
                $body
            }
            2 => {
                const $n: usize = 2;
                $body
            }
            3 => {
                const $n: usize = 3;
                $body
            }
            4 => {
                const $n: usize = 4;
                $body
            }
            5 => {
                const $n: usize = 5;
                $body
            }
            6 => {
                const $n: usize = 6;
                $body
            }
            7 => {
                const $n: usize = 7;
                $body
            }
            8 => {
                const $n: usize = 8;
                $body
            }
            n => Err(bad(format!(
                "needs must hold 1 to {MAX_NEEDS} needs, got {n}"
            ))),
        }
    };
}

/// A controller for `config`'s needs and channels, driven by `decider`, its image and
/// learning as `learning` says.
///
/// # Errors
/// A configuration the controller rejects (more needs than [`MAX_NEEDS`] among them).
pub fn brain(
    config: &Config,
    decider: Decider,
    learning: Learning,
) -> Result<Box<dyn Brain + Send>, SimError> {
    with_needs!(config.needs.len(), N => build::<N>(config, decider, learning))
}

fn build<const N: usize>(
    config: &Config,
    decider: Decider,
    mode: Learning,
) -> Result<Box<dyn Brain + Send>, SimError> {
    let learning = mode;
    Ok(match decider {
        Decider::Cdm { flock_seed } => {
            let dm = cdm_for(N, flock_seed)?;
            Box::new(CogsisBrain::<Cdm, N>::with_flock_in(config, dm, learning)?)
        }
        Decider::Threshold => Box::new(CogsisBrain::<_, N>::with_raw_values_in(
            config,
            threshold::<N>(config)?,
            learning,
        )?),
        Decider::Fixed(set) => Box::new(CogsisBrain::<_, N>::with_urgencies_in(
            config,
            FixedDm::new(N, set),
            learning,
        )?),
        Decider::Ensemble { flock_seed, rule } => {
            let flock = Mapped::<_, N>::new(
                cdm_for(N, flock_seed)?,
                core::array::from_fn(|i| config.needs[i].urgency_mapping()),
            );
            let members = (flock, threshold::<N>(config)?);
            let dm = Ensemble::new(members, rule).map_err(|e| bad(format!("ensemble: {e}")))?;
            let mut b = CogsisBrain::<_, N>::with_raw_values_in(config, dm, learning)?;
            b.flock = |e| Some(e.members().0.inner());
            Box::new(b)
        }
        Decider::Wta => {
            let dm = MotivationWta::<N>::new(MotivationConfig::DEFAULT)
                .map_err(|e| bad(format!("winner-take-all: {e}")))?;
            let mut b = CogsisBrain::<_, N>::with_urgencies_in(config, dm, learning)?;
            b.prepare = |wta, cues| {
                let c: [f32; N] = core::array::from_fn(|i| cues.strength(i));
                wta.set_cues(&c)
                    .map_err(|e| BrainError(format!("winner-take-all cues: {e}")))
            };
            Box::new(b)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::intended::brain::test_senses as senses;

    #[test]
    fn threshold_arm_seeks_blue_in_centimetres() {
        let c = Config::homeostasis();
        let mut b = CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).unwrap();
        assert_eq!(b.memory(), c.memory);
        let act = b
            .tick(&senses([0.0, 0.0, 5.0], &[25.0, 2.0], &[false, false]), 0.0)
            .unwrap();
        assert_eq!(act.behaviour, Behaviour::Seek(Channel::BLUE));
        assert_eq!(act.active, NeedSet::from_bits(2));
        assert!((act.motion.forward - 5.0).abs() < 1e-5, "{:?}", act.motion);
        let act = b
            .tick(
                &senses([0.0, 0.0, 50.0], &[25.0, 2.0], &[false, true]),
                0.45,
            )
            .unwrap();
        assert_eq!(
            (act.behaviour, act.motion),
            (Behaviour::Dwell, Motion::default())
        );
    }

    #[test]
    fn conflict_cue_cancels_and_bad_input_is_an_error() {
        let c = Config::conflict();
        let mut b = CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).unwrap();
        let act = b
            .tick(&senses([15.0, 0.0, 0.0], &[30.0, 2.0], &[true, false]), 0.0)
            .unwrap();
        assert_eq!(act.active, NeedSet::from_bits(3));
        assert_eq!(act.behaviour, Behaviour::Wander);
        assert!(
            b.tick(
                &senses([f64::NAN, 0.0, 0.0], &[30.0, 2.0], &[true, false]),
                0.0
            )
            .is_err()
        );
    }

    #[test]
    fn need_without_threshold_never_activates_and_counts_are_checked() {
        let mut c = Config::homeostasis();
        c.needs[0].control_threshold = None;
        let mut t = threshold::<2>(&c).unwrap();
        let a = t.step(&[0.0, 0.0], Duration::from_millis(225)).unwrap();
        assert!(!a.contains(0) && a.contains(1));
        let mut one = Config::homeostasis();
        one.needs.pop();
        one.memory.pop();
        assert!(threshold::<2>(&one).is_err());
        assert!(CogsisBrain::<_, 2>::with_urgencies(&one, cdm(1).unwrap(), false).is_err());
    }

    /// Issue 10, item 1: a tick no `Duration` holds panicked here.
    #[test]
    fn a_tick_no_duration_holds_is_an_error() {
        let mut c = Config::conflict();
        c.timing.cdm_step = 1e20;
        let e = CogsisBrain::<_, 2>::with_urgencies(&c, cdm(1).unwrap(), false).unwrap_err();
        assert!(
            e.to_string().contains("timing.cdm_step") && e.to_string().contains("2e20"),
            "{e}"
        );
        assert!(CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).is_err());
    }

    #[test]
    fn dwell_arms_leave_an_arm_moving_while_its_need_is_met() {
        use crate::config::DwellArms;
        // Charge low and inside the charging zone: an arm that dwells stops.
        let met = senses([0.0, 0.0, 50.0], &[25.0, 2.0], &[false, true]);
        for (arms, cdm_dwells, threshold_dwells) in [
            (DwellArms::Both, true, true),
            (DwellArms::Cdm, true, false),
            (DwellArms::Threshold, false, true),
            (DwellArms::None, false, false),
        ] {
            assert_eq!(
                (arms.cdm(), arms.threshold()),
                (cdm_dwells, threshold_dwells)
            );
            let mut c = Config::homeostasis();
            c.robot.dwell_arms = arms;
            let mut b =
                CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).unwrap();
            let act = b.tick(&met, 0.0).unwrap();
            assert_eq!(
                act.behaviour == Behaviour::Dwell,
                threshold_dwells,
                "{arms:?}"
            );
            let cdm_cfg = controller_config::<2>(&c, Need::urgency_mapping, false, arms.cdm());
            assert_eq!(
                cdm_cfg.dwell_ticks,
                if cdm_dwells { 10 } else { 0 },
                "{arms:?}"
            );
        }
        // Older files without the field read as both arms dwelling.
        let mut v: serde_json::Value =
            serde_json::from_str(&Config::homeostasis().to_json().unwrap()).unwrap();
        v["robot"].as_object_mut().unwrap().remove("dwell_arms");
        let c: Config = serde_json::from_value(v).unwrap();
        assert_eq!(c.robot.dwell_arms, DwellArms::Both);
    }

    /// `robot.forget_after_ticks` and `robot.forget_rule` reach the controller's learning
    /// configuration.
    #[test]
    fn the_forgetting_rule_reaches_the_controller() {
        let mut c = Config::homeostasis();
        let l = controller_config::<2>(&c, Need::urgency_mapping, true, true).learning;
        assert_eq!(
            (l.forget_after, l.forget_rule),
            (None, CtlForgetRule::AllRecalled)
        );
        c.robot.forget_after_ticks = Some(40);
        for (rule, ctl) in [
            (ForgetRule::AllRecalled, CtlForgetRule::AllRecalled),
            (ForgetRule::Sought, CtlForgetRule::Sought),
        ] {
            c.robot.forget_rule = rule;
            let l = controller_config::<2>(&c, Need::urgency_mapping, true, true).learning;
            assert_eq!((l.forget_after, l.forget_rule), (Some(40), ctl));
            assert!(CogsisBrain::<_, 2>::with_urgencies(&c, cdm(1).unwrap(), true).is_ok());
        }
    }

    #[test]
    fn online_learning_starts_empty() {
        let c = Config::homeostasis();
        let b = CogsisBrain::<_, 2>::with_urgencies(&c, cdm(3).unwrap(), true).unwrap();
        assert_eq!(b.memory(), vec![[false; 3]; 2]);
    }
}
