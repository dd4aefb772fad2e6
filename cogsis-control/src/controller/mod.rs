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
//!    image; a need left unmet at its recalled colour for
//!    [`forget_after`](LearningConfig::forget_after) ticks forgets that colour.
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
//! # Forgetting
//!
//! A binary memory never forgets: when the charger is moved away or recoloured, the robot
//! keeps seeking the old colour and is never charged (a *stale* association). With
//! [`LearningConfig::forget_after`] `= Some(n)` the controller drops it. Each need `i` has a
//! counter ([`stale_ticks`](CogsisController::stale_ticks)), run once per tick after the
//! learning step:
//!
//! - it **counts** a tick when learning is on, need `i` is active (after the tick's last
//!   decision step), the image recalls at least one colour for `i` alone (unsigned
//!   [`InternalImage::recall`] of the one-hot motive `i`: for a binary CMM, row `i`), the
//!   robot is *at* those colours (every one of them is an external event: its cue detector is
//!   active, above [`cue_level`](LearningConfig::cue_level) and not yet fallen back by the
//!   hysteresis), and `i` had no internal event this tick;
//! - it is **reset to 0** on any other tick: an internal event of `i` (its value rose by
//!   `internal_rise[i]`, so the place works), `i` not active, the robot not at (one of) the
//!   colours, nothing recalled for `i`, or learning off;
//! - when it **reaches `n`**, the controller calls
//!   [`image.forget(one-hot i, those colours)`](InternalImage::forget), sets the counter back
//!   to 0 and reports `i` in [`TickRecord::forgot`]. The association is gone on the `n`-th such
//!   tick in a row; the next tick recalls nothing for `i`, so the robot wanders, and learns
//!   the new colour when `i` next rises under it (learning stays on).
//!
//! That is the default rule, [`ForgetRule::AllRecalled`]. It never fires for a need that
//! recalls two colours lit in different places: a robot that learned a moved charger's new
//! colour *beside* the old one seeks the first of them in channel order, the old one, and
//! stands at its lamp with the new colour dark. [`LearningConfig::forget_rule`]
//! `= `[`ForgetRule::Sought`] watches instead the one colour the controller steers by for the
//! need. The *colour sought for need `i`* in a tick is the channel `c` of the tick's
//! [`goal`](TickRecord::goal) (step 5, from the signed recall of all active needs) when
//! - the goal's direction is `i`'s polarity: [`Goal::Seek(c)`](Goal::Seek) for an
//!   [`Approach`](Polarity::Approach) need, [`Goal::Flee(c)`](Goal::Flee) for an
//!   [`Avoid`](Polarity::Avoid) need (fleeing the colour whose place raises its value), and
//! - the image recalls `c` for `i` alone (the unsigned one-hot recall above);
//!
//! otherwise (the goal is [`Wander`](Goal::Wander), or another need's colour, or the
//! opposite direction) `i` has no sought colour that tick. The goal is the tick's whether
//! the robot moves or dwells ([`TickRecord::behaviour`]), as the counter runs in both. Under
//! `Sought` the counter of need `i`
//! - **counts** a tick when learning is on, `i` is active, `i` has a sought colour `c`, the
//!   robot is at `c` (its cue detector active) and `i` had no internal event; a tick whose
//!   sought colour differs from the one the counter was counting starts a new run at 1;
//! - is **reset to 0** on any other tick: a rise of `i`, `i` inactive, no sought colour, not
//!   at it, or learning off;
//! - on **reaching `n`** calls [`image.forget(one-hot i, one-hot c)`](InternalImage::forget):
//!   only `c` goes, the need's other colours stay (the next tick seeks the next of them in
//!   channel order), and `i` is reported in [`TickRecord::forgot`] (the colour is that
//!   tick's goal).
//!
//! With one colour recalled for `i`, and the goal that colour whenever the robot is at it
//! (the only active need, or the first colour in the order), the two rules count, reset and
//! forget the same ticks and colours. They differ where another active need takes the goal:
//! `AllRecalled` counts at `i`'s colour whatever the robot steers by, `Sought` only while it
//! steers by that colour for `i`.
//!
//! The counter runs whatever the robot does, dwelling included: stopped at a stale charger is
//! exactly the failure it is there for. Needs are independent; a need forgotten and a need
//! learned in the same tick touch different rows. Both polarities use the same rules, as
//! learning does: the image holds the cue of the place that *raises* the value, so an avoided
//! need (heat) forgets a colour under which its value stops rising.
//!
//! Learning off (the paper's experiments, or [`set_learning(false)`](CogsisController::set_learning))
//! means no forgetting either: a hand-written memory is left as it is, and the counters stay
//! at 0, under either rule. `forget_after: None` (the default) runs none of this: no extra
//! recall, every record and command bit for bit as without the option; the default rule
//! `AllRecalled` is the only one before `Sought` existed, bit for bit. `Some(0)` is refused by
//! [`new`](CogsisController::new) ([`ConfigError`]), as is `Some(_)` with an image whose
//! [`can_forget`](InternalImage::can_forget) is `false` (a memory whose `forget` is the
//! trait's do-nothing default), and `forget_rule: Sought` with `forget_after: None` (a rule
//! with nothing to run).
//!
//! Choosing `n`: it counts control ticks, and must exceed the longest stretch a *working*
//! association legitimately spends in its colour's light without a rise, or the robot forgets
//! a good lamp (and relearns it at the next rise, having wandered meanwhile). That stretch is
//! the approach through the band between the cue level and the zone where the need is met,
//! plus the ticks between internal-sensor updates (the paper's sensors update every
//! [`TICKS_PER_SENSOR_PERIOD`](crate::paper::TICKS_PER_SENSOR_PERIOD) = 5 ticks). In the
//! paper's homeostasis arena (lamps as intended, cue level 10) blue passes the cue level within
//! 117 cm of the charger and charges within 91 cm, red passes it within 117 cm and warms within
//! 102 cm; with probing the robot can take ten ticks and more to cross such a band. Measured in
//! that arena with the threshold arm (`tests/forgetting.rs`): `n = 10` forgets a working
//! warmth lamp; `n = 20` and `n = 40` keep both working lamps for 29 minutes from five starts;
//! `n = 40` (18 s) forgets a dead charger well before the flat battery fails (it lasts 54 s
//! below the control threshold).
//!
//! ```
//! use cogsis_control::{paper, CogsisController, Goal, LastCommand, TickInput};
//!
//! // Threshold arm, homeostasis: warmth -> red, charge -> blue. The blue lamp has stopped
//! // charging: the robot sits in its light, needing charge, and the charge does not rise.
//! let mut config = paper::homeostasis_threshold_config();
//! config.learning.enabled = true;
//! config.learning.forget_after = Some(3);
//! let image = paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS))?;
//! let mut ctl = CogsisController::new(paper::homeostasis_threshold(), image, LastCommand::default(), config)?;
//! let at_blue = TickInput::new([22.0, 2.0], [0.0, 0.0, 50.0], paper::TICK);
//! for _ in 0..2 {
//!     let rec = ctl.tick(&at_blue)?;
//!     assert_eq!((rec.goal, rec.forgot.is_empty()), (Goal::Seek(2), true));
//! }
//! let rec = ctl.tick(&at_blue)?; // the third tick in a row: forget charge -> blue
//! assert!(rec.forgot.contains(paper::CHARGE));
//! assert_eq!(ctl.image().to_string(), "1 0 0\n0 0 0"); // warmth -> red is kept
//! assert_eq!(ctl.tick(&at_blue)?.goal, Goal::Wander);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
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

use cogsis_cdm::{DecisionMaker, MAX_NEEDS, NeedSet};
use cogsis_cmm::InternalImage;
#[cfg(doc)]
use cogsis_sensors::UrgencyMapping;
use cogsis_sensors::{Change, ChangeDetector, Crossing, ThresholdDetector, Urgency, check_finite};

#[cfg(doc)]
use crate::actuator::Motion;
use crate::actuator::{Actuator, Command};
use crate::chromotaxis::{Chromotaxis, Goal};
use crate::error::{ConfigError, ControlError};

mod config;
mod tick;

pub use config::{
    ControllerConfig, ForgetRule, LearningConfig, MAX_DECISION_STEPS, NeedConfig, Polarity,
};
pub use tick::{Behaviour, TickInput, TickRecord};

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
    /// `forget_after`, 0 for never.
    forget_after: u32,
    /// What the counters watch and forget.
    forget_rule: ForgetRule,
    /// Per need: consecutive ticks at its recalled colours (or its sought colour) without an
    /// internal event.
    stale_ticks: [u32; NEEDS],
    /// Per need, with [`ForgetRule::Sought`]: the colour its counter is counting (meaningful
    /// while the counter is above 0).
    stale_colour: [usize; NEEDS],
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
    /// `1 ≤ decision_steps ≤` [`MAX_DECISION_STEPS`], each need's urgency mapping
    /// ([`UrgencyMapping::validate`]: a `Deficit` or `Excess` baseline finite and `> 0`), and
    /// the chromotaxis and learning parameters: every `internal_rise` finite and `> 0`, every
    /// `cue_level` finite, every `cue_hysteresis` finite and `≥ 0`, and with
    /// [`forget_after`](LearningConfig::forget_after) `Some(n)`, `n ≥ 1` and an image that
    /// can forget ([`InternalImage::can_forget`]).
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first check that fails, with the field, index and value
    /// where it has them:
    ///
    /// ```
    /// use cogsis_control::{paper, CogsisController, LastCommand};
    /// use cogsis_sensors::UrgencyMapping;
    ///
    /// let mut config = paper::conflict_cdm_config();
    /// config.needs[paper::CHARGE].mapping = UrgencyMapping::Deficit { baseline: f32::NAN };
    /// let flock = paper::seeded_flock(1)?;
    /// let err = CogsisController::new(flock, paper::memory(None)?, LastCommand::default(), config)
    ///     .unwrap_err();
    /// assert_eq!((err.field(), err.index()), (Some("needs"), Some(1)));
    /// assert_eq!(
    ///     err.to_string(),
    ///     "invalid configuration: needs[1] urgency mapping: Deficit baseline must be finite \
    ///      and positive: given NaN"
    /// );
    /// # Ok::<(), cogsis_control::SetupError>(())
    /// ```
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
            return Err(ConfigError::counts(
                "decision_steps (decision steps per tick) must be at least 1",
                1,
                0,
            ));
        }
        if config.decision_steps > MAX_DECISION_STEPS {
            return Err(ConfigError::counts(
                "decision_steps (decision steps per tick) must be at most MAX_DECISION_STEPS",
                MAX_DECISION_STEPS as usize,
                config.decision_steps as usize,
            ));
        }
        for (i, need) in config.needs.iter().enumerate() {
            need.mapping
                .validate()
                .map_err(|e| ConfigError::sensor_element("needs", i, e))?;
        }
        let chromotaxis = Chromotaxis::new(config.chromotaxis)?;
        let lc = &config.learning;
        // Checked here, not by the detectors, so the error names the field and index.
        for (i, &rise) in lc.internal_rise.iter().enumerate() {
            if !(rise.is_finite() && rise > 0.0) {
                return Err(ConfigError::element(
                    "learning.internal_rise",
                    i,
                    "must be finite and positive",
                    rise,
                ));
            }
        }
        for (i, &level) in lc.cue_level.iter().enumerate() {
            if !level.is_finite() {
                return Err(ConfigError::element(
                    "learning.cue_level",
                    i,
                    "must be finite",
                    level,
                ));
            }
        }
        for (i, &h) in lc.cue_hysteresis.iter().enumerate() {
            if !(h.is_finite() && h >= 0.0) {
                return Err(ConfigError::element(
                    "learning.cue_hysteresis",
                    i,
                    "must be finite and non-negative",
                    h,
                ));
            }
        }
        let forget_after = match lc.forget_after {
            None => 0,
            Some(0) => {
                return Err(ConfigError::counts(
                    "forget_after must be at least 1 tick (None never forgets)",
                    1,
                    0,
                ));
            }
            Some(_) if !image.can_forget() => {
                return Err(ConfigError::new(
                    "forget_after needs an internal image that can forget (InternalImage::can_forget)",
                ));
            }
            Some(n) => n,
        };
        if forget_after == 0 && lc.forget_rule != ForgetRule::AllRecalled {
            return Err(ConfigError::new(
                "forget_rule Sought needs forget_after Some(n) (without it nothing is forgotten)",
            ));
        }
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
            forget_after,
            forget_rule: lc.forget_rule,
            stale_ticks: [0; NEEDS],
            stale_colour: [0; NEEDS],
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
        // 8b. Forgetting a stale association.
        let forgot = if self.forget_after > 0 {
            self.forget_stale(active, &events, &context, goal)
                .map_err(ControlError::Image)?
        } else {
            NeedSet::EMPTY
        };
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
            forgot,
        };
        self.ticks += 1;
        Ok(record)
    }

    /// Step 8b (only with `forget_after` set): runs each need's stale-association counter
    /// under the configured [`ForgetRule`] and forgets for every need whose counter reaches
    /// `forget_after`: all its recalled colours ([`ForgetRule::AllRecalled`]) or the colour it
    /// was counting at ([`ForgetRule::Sought`]).
    fn forget_stale(
        &mut self,
        active: NeedSet,
        events: &[bool; NEEDS],
        context: &[bool; COLOURS],
        goal: Goal,
    ) -> Result<NeedSet, I::Error> {
        let mut forgot = NeedSet::EMPTY;
        for (i, ((count, colour), &event)) in self
            .stale_ticks
            .iter_mut()
            .zip(&mut self.stale_colour)
            .zip(events)
            .enumerate()
        {
            let mut motive = [false; NEEDS];
            motive[i] = true;
            let mut recalled = [false; COLOURS];
            let counts = self.learning && active.contains(i) && !event;
            // The colours to forget at `forget_after`, if this tick counts.
            let watched = match self.forget_rule {
                ForgetRule::AllRecalled => {
                    let at_colour = if counts {
                        self.image.recall(&motive, &mut recalled)?;
                        recalled.iter().any(|&r| r)
                            && recalled.iter().zip(context).all(|(&r, &c)| c || !r)
                    } else {
                        false
                    };
                    at_colour.then_some(recalled)
                }
                ForgetRule::Sought => {
                    let polarity = self.needs.get(i).map(|n| n.polarity);
                    let sought = match (goal, polarity) {
                        (Goal::Seek(c), Some(Polarity::Approach))
                        | (Goal::Flee(c), Some(Polarity::Avoid)) => Some(c),
                        _ => None,
                    };
                    match sought {
                        Some(c) if counts && context.get(c) == Some(&true) => {
                            self.image.recall(&motive, &mut recalled)?;
                            (recalled.get(c) == Some(&true)).then(|| {
                                let mut one = [false; COLOURS];
                                if let Some(o) = one.get_mut(c) {
                                    *o = true;
                                }
                                if *count > 0 && *colour != c {
                                    // A new colour sought: its run starts here.
                                    *count = 0;
                                }
                                *colour = c;
                                one
                            })
                        }
                        _ => None,
                    }
                }
            };
            let Some(colours) = watched else {
                *count = 0;
                continue;
            };
            *count = count.saturating_add(1);
            if *count >= self.forget_after {
                self.image.forget(&motive, &colours)?;
                *count = 0;
                forgot.insert(i);
            }
        }
        Ok(forgot)
    }

    /// Switches online learning on or off. Forgetting runs only while learning is on; switching
    /// learning off stops the stale-association counters (they restart from 0).
    pub fn set_learning(&mut self, on: bool) {
        self.learning = on;
    }

    /// The forgetting delay in ticks ([`LearningConfig::forget_after`]); `None` never forgets.
    pub const fn forget_after(&self) -> Option<u32> {
        if self.forget_after == 0 {
            None
        } else {
            Some(self.forget_after)
        }
    }

    /// What the stale-association counters watch and forget ([`LearningConfig::forget_rule`]).
    pub const fn forget_rule(&self) -> ForgetRule {
        self.forget_rule
    }

    /// Per need: the consecutive ticks it has been active at its recalled colours
    /// ([`ForgetRule::AllRecalled`]) or at its sought colour ([`ForgetRule::Sought`]) without
    /// an internal event (the stale-association counter of the
    /// [module docs](self#forgetting)); all 0 with `forget_after: None`.
    pub const fn stale_ticks(&self) -> &[u32; NEEDS] {
        &self.stale_ticks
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

    /// Forgets the controller's own history (chromotaxis, dwell, trends, event detectors,
    /// stale-association counters, tick count). The decision maker and the image are left as
    /// they are.
    pub fn reset(&mut self) {
        self.stale_ticks = [0; NEEDS];
        self.stale_colour = [0; NEEDS];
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
