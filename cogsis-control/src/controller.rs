//! The CogSis controller: decision maker + internal image + chromotaxis + actuator.
//!
//! [`CogsisController`] runs one *control tick* per call to [`tick`](CogsisController::tick):
//!
//! 1. **Internal sensors → urgencies.** Each need's raw value goes through the need's
//!    [`UrgencyMapping`].
//! 2. **Decision.** The decision maker steps [`decision_steps`](ControllerConfig::decision_steps)
//!    times (default 2), each with `dt / decision_steps` (0.225 s for the paper's 0.45 s tick),
//!    and the last step's active needs are the decision.
//! 3. **Signed cue.** `+1` for an active need to [`Approach`](Polarity::Approach), `−1` for an
//!    active need to [`Avoid`](Polarity::Avoid), `0` for an inactive need.
//! 4. **Recall.** [`InternalImage::recall_signed`] gives `+1` (seek), `−1` (flee) or `0` per
//!    colour; opposite associations cancel.
//! 5. **Target, by priority.** The first colour to seek in channel order, else the first to
//!    flee, else wander: for RGB, *seek red, seek green, seek blue, flee red, flee green,
//!    flee blue*, the order of the published simulation
//!    ([reference model §3](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#3-the-internal-image)).
//! 6. **Dwell.** While an active need is *being met* the robot stops for
//!    [`dwell_ticks`](ControllerConfig::dwell_ticks) ticks (default 10) instead of moving.
//! 7. **Chromotaxis** toward the target ([`Chromotaxis`]), one motion per tick.
//! 8. **Learning** (when switched on): coincident internal and external events train the
//!    image.
//! 9. **Actuator.** The command (a [`Motion`] or a stop) goes to the [`Actuator`].
//!
//! The call returns a [`TickRecord`] with everything a simulator or a log wants to plot.
//!
//! # How the controller knows a need is being met
//!
//! Either the caller says so, or the controller infers it:
//! - [`TickInput::met`] `= Some(set)`: the needs the environment reports as being met now
//!   (the simulator knows the zones: "in the charging light").
//! - `None`: inferred from the sensor values. A need is being met when the last *change* of
//!   its raw value went the need's way: up for an `Approach` need (charging, warming), down
//!   for an `Avoid` need (cooling). Values that did not change since the previous tick (between
//!   sensor periods) keep the last trend.
//!
//! A dwell starts when no dwell is running and an *active* need is being met; it lasts
//! `dwell_ticks` ticks whatever happens meanwhile (the decision maker keeps stepping), and
//! restarts at once if the condition still holds. Dwelling resets chromotaxis.
//!
//! # Learning
//!
//! Off in the paper's experiments ([`LearningConfig::enabled`] `= false`), on for training.
//! - *Internal event* of need `i`: its raw value rose by at least
//!   [`internal_rise[i]`](LearningConfig::internal_rise) since its last event (a
//!   [`ChangeDetector`]): charge restored, temperature driven up. Both polarities use a rise:
//!   the image associates the need with the cue of the place that *raises* its value, and the
//!   cue's sign at recall decides between seeking and fleeing that place.
//! - *External event* of colour `c`: a [`ThresholdDetector`] on the channel
//!   ([`cue_level`](LearningConfig::cue_level), [`cue_hysteresis`](LearningConfig::cue_hysteresis))
//!   is active: the channel crossed its level and has not fallen back.
//! - On a tick with an internal event while some colour is active,
//!   `image.learn(needs with an event, colours active)`.
//!
//! The detectors run on every tick, learning on or off, so switching learning on mid-run
//! starts from the current state.
//!
//! ```
//! use core::time::Duration;
//! use cogsis_control::{paper, CogsisController, Command, Goal, LastCommand, TickInput};
//!
//! // The paper's threshold arm in the homeostasis setup, needs (temperature, charge), with a
//! // memory trained as after meeting both lamps (warmth -> red, charge -> blue).
//! let image = paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS))?;
//! let mut ctl = CogsisController::new(
//!     paper::homeostasis_threshold(),
//!     image,
//!     LastCommand::default(),
//!     paper::homeostasis_threshold_config(),
//! )?;
//! let input = TickInput::new([22.0, 2.0], [0.0, 0.0, 5.0], Duration::from_millis(450));
//! let rec = ctl.tick(&input)?; // warm enough, charge below 2.5
//! assert_eq!(rec.cue, [0, 1]);
//! assert_eq!(rec.recalled, [0, 0, 1]);
//! assert_eq!(rec.goal, Goal::Seek(2)); // seek blue
//! assert!(matches!(ctl.actuator().last, Some(Command::Move(_))));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::time::Duration;

use cogsis_cdm::{DecisionMaker, MAX_NEEDS, NeedSet};
use cogsis_cmm::InternalImage;
use cogsis_sensors::{
    Change, ChangeDetector, Crossing, ThresholdDetector, Urgency, UrgencyMapping, check_finite,
};

use crate::actuator::{Actuator, Command, Motion};
use crate::chromotaxis::{Chromotaxis, ChromotaxisConfig, Goal, Obstacle, Phase};
use crate::error::{ConfigError, ControlError};

/// Whether an active need makes the robot approach or avoid its associated cue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Polarity {
    /// Restore a deficit: seek the cue (cue sign `+1`): charge, warmth.
    Approach,
    /// Avoid an excess: flee the cue (cue sign `−1`): heat in the conflict setup.
    Avoid,
}

impl Polarity {
    /// The cue sign of an active need: `+1` or `−1`.
    pub const fn sign(self) -> i8 {
        match self {
            Polarity::Approach => 1,
            Polarity::Avoid => -1,
        }
    }
}

/// One need as the controller sees it.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NeedConfig {
    /// From the need's raw sensor value to its urgency.
    pub mapping: UrgencyMapping,
    /// Approach or avoid the associated cue.
    pub polarity: Polarity,
}

impl NeedConfig {
    /// A need from its mapping and polarity.
    pub const fn new(mapping: UrgencyMapping, polarity: Polarity) -> Self {
        NeedConfig { mapping, polarity }
    }
}

/// Online learning parameters (see the [module docs](self#learning)). With the `serde`
/// feature it is (de)serializable for `NEEDS, COLOURS ≤ 32` (serde's array limit).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct LearningConfig<const NEEDS: usize, const COLOURS: usize> {
    /// Learning on or off (off in the paper's experiments).
    pub enabled: bool,
    /// Per need: the rise of its raw value (`> 0`) that counts as an internal event.
    pub internal_rise: [f32; NEEDS],
    /// Per colour: the level the channel must exceed to count as an external event.
    pub cue_level: [f32; COLOURS],
    /// Per colour: how far (`≥ 0`) below its level the channel must fall to re-arm.
    pub cue_hysteresis: [f32; COLOURS],
}

impl<const NEEDS: usize, const COLOURS: usize> LearningConfig<NEEDS, COLOURS> {
    /// Learning off, with the defaults: internal rise 0.15 (below the smallest net rise of
    /// the paper's variables under their lamps, 0.2 for conflict charge, and above float
    /// noise), cue level 10 with hysteresis 2 (the lowest zone threshold of the published
    /// simulation, red > 10 for heating, in its light units).
    pub const DEFAULT: Self = LearningConfig {
        enabled: false,
        internal_rise: [0.15; NEEDS],
        cue_level: [10.0; COLOURS],
        cue_hysteresis: [2.0; COLOURS],
    };
}

impl<const NEEDS: usize, const COLOURS: usize> Default for LearningConfig<NEEDS, COLOURS> {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Everything a [`CogsisController`] is built from, besides its three components.
/// (De)serializable with the `serde` feature for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[NeedConfig; NEEDS]: serde::Serialize, [f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[NeedConfig; NEEDS]: serde::Deserialize<'de>, [f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct ControllerConfig<const NEEDS: usize, const COLOURS: usize> {
    /// One entry per need, in the decision maker's need order.
    pub needs: [NeedConfig; NEEDS],
    /// Decision steps per control tick (`≥ 1`); the published simulation: 2.
    pub decision_steps: u32,
    /// Ticks to stop for while a need is being met; the published simulation: 10.
    pub dwell_ticks: u32,
    /// Chromotaxis parameters.
    pub chromotaxis: ChromotaxisConfig,
    /// Online learning.
    pub learning: LearningConfig<NEEDS, COLOURS>,
}

impl<const NEEDS: usize, const COLOURS: usize> ControllerConfig<NEEDS, COLOURS> {
    /// The published simulation's schedule for these needs: 2 decision steps per tick, a
    /// 10-tick dwell, [`ChromotaxisConfig::PAPER`], learning off with the default
    /// parameters.
    pub const fn new(needs: [NeedConfig; NEEDS]) -> Self {
        ControllerConfig {
            needs,
            decision_steps: 2,
            dwell_ticks: 10,
            chromotaxis: ChromotaxisConfig::PAPER,
            learning: LearningConfig::DEFAULT,
        }
    }
}

/// The input of one control tick: what the robot senses now, and how long the tick lasts.
/// (De)serializable with the `serde` feature for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [f32; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [f32; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct TickInput<const NEEDS: usize, const COLOURS: usize> {
    /// Raw internal sensor values, one per need (charge, temperature, ...), in the decision
    /// maker's need order.
    pub internal: [f32; NEEDS],
    /// The colour reading, one value per channel (`[r, g, b]`), measured where the robot is
    /// now.
    pub colour: [f32; COLOURS],
    /// The nearest obstacle, if the proximity sensors see one.
    pub obstacle: Option<Obstacle>,
    /// The needs the environment reports as being met now; `None` lets the controller infer
    /// it from the sensor values (see the [module docs](self#how-the-controller-knows-a-need-is-being-met)).
    pub met: Option<NeedSet>,
    /// Length of this control tick; each decision step gets `dt / decision_steps`.
    pub dt: Duration,
}

impl<const NEEDS: usize, const COLOURS: usize> TickInput<NEEDS, COLOURS> {
    /// An input with no obstacle and `met` inferred.
    pub const fn new(internal: [f32; NEEDS], colour: [f32; COLOURS], dt: Duration) -> Self {
        TickInput {
            internal,
            colour,
            obstacle: None,
            met: None,
            dt,
        }
    }
}

/// What the robot did in a tick, besides moving.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Behaviour {
    /// Chromotaxis (or wandering, or wall avoidance) in this phase.
    Moving(Phase),
    /// Stopped while a need is being met; `remaining` ticks of the dwell are left after this
    /// one.
    Dwelling {
        /// Ticks of the dwell left after this one.
        remaining: u32,
    },
}

/// The observable record of one control tick. (De)serializable with the `serde` feature
/// for `NEEDS, COLOURS ≤ 32`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        serialize = "[f32; NEEDS]: serde::Serialize, [i8; NEEDS]: serde::Serialize, [i8; COLOURS]: serde::Serialize, [bool; COLOURS]: serde::Serialize",
        deserialize = "[f32; NEEDS]: serde::Deserialize<'de>, [i8; NEEDS]: serde::Deserialize<'de>, [i8; COLOURS]: serde::Deserialize<'de>, [bool; COLOURS]: serde::Deserialize<'de>"
    ))
)]
pub struct TickRecord<const NEEDS: usize, const COLOURS: usize> {
    /// Index of this tick, from 0.
    pub tick: u64,
    /// The urgency of each need passed to the decision maker.
    pub urgencies: [f32; NEEDS],
    /// The needs active after the tick's last decision step.
    pub active: NeedSet,
    /// The signed cue given to the image (`+1` approach, `−1` avoid, `0` inactive).
    pub cue: [i8; NEEDS],
    /// The image's answer per colour (`+1` seek, `−1` flee, `0` neither).
    pub recalled: [i8; COLOURS],
    /// The target chosen by priority.
    pub goal: Goal,
    /// The needs being met (given or inferred).
    pub met: NeedSet,
    /// Moving or dwelling.
    pub behaviour: Behaviour,
    /// The command sent to the actuator.
    pub command: Command,
    /// The needs whose internal event was learned this tick (empty if nothing was learned).
    pub learned_needs: NeedSet,
    /// The colours they were associated with this tick.
    pub learned_colours: [bool; COLOURS],
}

/// The CogSis controller (see the [module docs](self)).
///
/// Generic over the decision maker `D`, the internal image `I`, the actuator `A`, the number
/// of needs `NEEDS` (≤ [`MAX_NEEDS`]) and of colour channels `COLOURS`. No heap: its size is
/// that of its parts plus a few words per need and colour.
#[derive(Debug, Clone)]
pub struct CogsisController<D, I, A, const NEEDS: usize, const COLOURS: usize> {
    decision: D,
    image: I,
    actuator: A,
    needs: [NeedConfig; NEEDS],
    decision_steps: u32,
    dwell_ticks: u32,
    learning: bool,
    chromotaxis: Chromotaxis,
    internal_events: [ChangeDetector; NEEDS],
    cue_detectors: [ThresholdDetector; COLOURS],
    previous: Option<[f32; NEEDS]>,
    improving: NeedSet,
    dwell_left: u32,
    ticks: u64,
}

impl<D, I, A, const NEEDS: usize, const COLOURS: usize> CogsisController<D, I, A, NEEDS, COLOURS>
where
    D: DecisionMaker,
    I: InternalImage,
    A: Actuator,
{
    /// Builds a controller. Checks that the decision maker serves `NEEDS` needs, the image
    /// has `NEEDS` motive inputs and `COLOURS` context outputs, `NEEDS ≤ MAX_NEEDS`,
    /// `decision_steps ≥ 1`, and the chromotaxis and learning parameters.
    pub fn new(
        decision: D,
        image: I,
        actuator: A,
        config: ControllerConfig<NEEDS, COLOURS>,
    ) -> Result<Self, ConfigError> {
        if NEEDS > MAX_NEEDS {
            return Err(ConfigError::counts(
                "NEEDS must be at most cogsis_cdm::MAX_NEEDS",
                MAX_NEEDS,
                NEEDS,
            ));
        }
        if decision.needs() != NEEDS {
            return Err(ConfigError::counts(
                "the decision maker's number of needs must equal the controller's NEEDS",
                NEEDS,
                decision.needs(),
            ));
        }
        if image.motive_len() != NEEDS {
            return Err(ConfigError::counts(
                "the internal image's motive inputs must equal the controller's NEEDS",
                NEEDS,
                image.motive_len(),
            ));
        }
        if image.context_len() != COLOURS {
            return Err(ConfigError::counts(
                "the internal image's context outputs must equal the controller's COLOURS",
                COLOURS,
                image.context_len(),
            ));
        }
        if config.decision_steps == 0 {
            return Err(ConfigError::new(
                "decision steps per tick must be at least 1",
            ));
        }
        let chromotaxis = Chromotaxis::new(config.chromotaxis)?;
        let lc = &config.learning;
        let mut internal_events = [ChangeDetector::new(1.0)?; NEEDS];
        for (d, &rise) in internal_events.iter_mut().zip(&lc.internal_rise) {
            *d = ChangeDetector::new(rise)?;
        }
        let mut cue_detectors = [ThresholdDetector::new(Crossing::Above, 0.0, 0.0)?; COLOURS];
        for ((d, &level), &h) in cue_detectors
            .iter_mut()
            .zip(&lc.cue_level)
            .zip(&lc.cue_hysteresis)
        {
            *d = ThresholdDetector::new(Crossing::Above, level, h)?;
        }
        Ok(CogsisController {
            decision,
            image,
            actuator,
            needs: config.needs,
            decision_steps: config.decision_steps,
            dwell_ticks: config.dwell_ticks,
            learning: lc.enabled,
            chromotaxis,
            internal_events,
            cue_detectors,
            previous: None,
            improving: NeedSet::EMPTY,
            dwell_left: 0,
            ticks: 0,
        })
    }

    /// One control tick (see the [module docs](self)).
    ///
    /// Errors: a NaN or infinite internal value or colour, an invalid obstacle, or a value the
    /// need's mapping rejects is [`ControlError::Input`], detected before anything changes;
    /// component failures are passed on as [`ControlError::Decision`], [`ControlError::Image`]
    /// or [`ControlError::Actuator`].
    #[allow(clippy::type_complexity)]
    pub fn tick(
        &mut self,
        input: &TickInput<NEEDS, COLOURS>,
    ) -> Result<TickRecord<NEEDS, COLOURS>, ControlError<D::Error, I::Error, A::Error>> {
        // 0. Validate everything before changing anything.
        check_finite(&input.internal, "internal sensor value").map_err(ControlError::Input)?;
        check_finite(&input.colour, "colour reading").map_err(ControlError::Input)?;
        if let Some(o) = input.obstacle {
            o.validate().map_err(ControlError::Input)?;
        }
        // 1. Urgencies.
        let mut urgencies = [0.0f32; NEEDS];
        for ((u, need), &v) in urgencies.iter_mut().zip(&self.needs).zip(&input.internal) {
            *u = need.mapping.urgency(v).map_err(ControlError::Input)?;
        }
        // 2. Decision.
        let step_dt = input.dt / self.decision_steps;
        let mut active = NeedSet::EMPTY;
        for _ in 0..self.decision_steps {
            active = self
                .decision
                .step(&urgencies, step_dt)
                .map_err(ControlError::Decision)?;
        }
        // 3. Signed cue.
        let mut cue = [0i8; NEEDS];
        for (i, (c, need)) in cue.iter_mut().zip(&self.needs).enumerate() {
            if active.contains(i) {
                *c = need.polarity.sign();
            }
        }
        // 4. Recall.
        let mut recalled = [0i8; COLOURS];
        self.image
            .recall_signed(&cue, &mut recalled)
            .map_err(ControlError::Image)?;
        // 5. Target by priority: seek in channel order, then flee in channel order.
        let goal = if let Some(ch) = recalled.iter().position(|&r| r > 0) {
            Goal::Seek(ch)
        } else if let Some(ch) = recalled.iter().position(|&r| r < 0) {
            Goal::Flee(ch)
        } else {
            Goal::Wander
        };
        // 6. Being met: given, or the trend of each value.
        if let Some(prev) = self.previous {
            for (i, ((&v, &p), need)) in input
                .internal
                .iter()
                .zip(&prev)
                .zip(&self.needs)
                .enumerate()
            {
                if v != p {
                    let up = v > p;
                    let good = match need.polarity {
                        Polarity::Approach => up,
                        Polarity::Avoid => !up,
                    };
                    if good {
                        self.improving.insert(i);
                    } else {
                        self.improving.remove(i);
                    }
                }
            }
        }
        self.previous = Some(input.internal);
        let met = input.met.unwrap_or(self.improving);
        // Dwell, else chromotaxis.
        if self.dwell_left == 0 && self.dwell_ticks > 0 && (met.bits() & active.bits()) != 0 {
            self.dwell_left = self.dwell_ticks;
        }
        let (command, behaviour) = if self.dwell_left > 0 {
            self.dwell_left -= 1;
            self.chromotaxis.reset();
            (
                Command::Stop,
                Behaviour::Dwelling {
                    remaining: self.dwell_left,
                },
            )
        } else {
            let step = self
                .chromotaxis
                .tick(goal, &input.colour, input.obstacle)
                .map_err(ControlError::Input)?;
            (Command::Move(step.motion), Behaviour::Moving(step.phase))
        };
        // 8. Events and learning.
        let mut learned_needs = NeedSet::EMPTY;
        let mut learned_colours = [false; COLOURS];
        let mut events = [false; NEEDS];
        for ((e, d), &v) in events
            .iter_mut()
            .zip(&mut self.internal_events)
            .zip(&input.internal)
        {
            *e = d.update(v).map_err(ControlError::Input)? == Some(Change::Increase);
        }
        let mut context = [false; COLOURS];
        for ((c, d), &v) in context
            .iter_mut()
            .zip(&mut self.cue_detectors)
            .zip(&input.colour)
        {
            d.update(v).map_err(ControlError::Input)?;
            *c = d.is_active();
        }
        if self.learning && events.iter().any(|&e| e) && context.iter().any(|&c| c) {
            self.image
                .learn(&events, &context)
                .map_err(ControlError::Image)?;
            learned_needs = events
                .iter()
                .enumerate()
                .filter_map(|(i, &e)| e.then_some(i))
                .collect();
            learned_colours = context;
        }
        // 9. Act.
        command
            .send(&mut self.actuator)
            .map_err(ControlError::Actuator)?;
        let record = TickRecord {
            tick: self.ticks,
            urgencies,
            active,
            cue,
            recalled,
            goal,
            met,
            behaviour,
            command,
            learned_needs,
            learned_colours,
        };
        self.ticks += 1;
        Ok(record)
    }

    /// Switches online learning on or off.
    pub fn set_learning(&mut self, on: bool) {
        self.learning = on;
    }

    /// Whether online learning is on.
    pub const fn learning(&self) -> bool {
        self.learning
    }

    /// Ticks run so far.
    pub const fn ticks(&self) -> u64 {
        self.ticks
    }

    /// The needs' configuration.
    pub const fn needs(&self) -> &[NeedConfig; NEEDS] {
        &self.needs
    }

    /// The decision maker.
    pub const fn decision(&self) -> &D {
        &self.decision
    }

    /// The decision maker, mutably.
    pub fn decision_mut(&mut self) -> &mut D {
        &mut self.decision
    }

    /// The internal image.
    pub const fn image(&self) -> &I {
        &self.image
    }

    /// The internal image, mutably (to train it offline, or load a trained one).
    pub fn image_mut(&mut self) -> &mut I {
        &mut self.image
    }

    /// The actuator.
    pub const fn actuator(&self) -> &A {
        &self.actuator
    }

    /// The actuator, mutably.
    pub fn actuator_mut(&mut self) -> &mut A {
        &mut self.actuator
    }

    /// The chromotaxis state machine.
    pub const fn chromotaxis(&self) -> &Chromotaxis {
        &self.chromotaxis
    }

    /// Takes the controller apart.
    pub fn into_parts(self) -> (D, I, A) {
        (self.decision, self.image, self.actuator)
    }

    /// Forgets the controller's own history (chromotaxis, dwell, trends, event detectors, tick
    /// count). The decision maker and the image are left as they are.
    pub fn reset(&mut self) {
        self.chromotaxis.reset();
        for d in &mut self.internal_events {
            d.reset();
        }
        for d in &mut self.cue_detectors {
            d.reset();
        }
        self.previous = None;
        self.improving = NeedSet::EMPTY;
        self.dwell_left = 0;
        self.ticks = 0;
    }
}

impl<const NEEDS: usize, const COLOURS: usize> TickRecord<NEEDS, COLOURS> {
    /// The motion of this tick, `None` while dwelling.
    pub const fn motion(&self) -> Option<Motion> {
        self.command.motion()
    }
}
