//! The robot of the published model and its tick: polling, the dwell (mechanism 6), the
//! internal image's recall, both threshold arms (mechanisms 9 and 10), and chromotaxis with
//! its probe inside one tick (mechanism 7) or spread over ticks.
//!
//! A published tick: a sleeping robot only counts down (9 idle loops of a sleep of 10, then
//! a normal tick); otherwise it polls (reads the light, hands it to the CDM for its next
//! update of the internal variables, reads the CDM's decisions and the charging/cooling
//! flags, checks failure), checks the walls, recalls the colour to seek or flee from the
//! internal image with the signed cue (+1 restore, −1 avoid), acts on the first of seek red,
//! green, blue, flee red, green, blue (or wanders one step), and finally sleeps 10 loops if
//! a need is being met. Every poll inside the tick (the probe's included) checks failure.

use core::time::Duration;

use cogsis_cdm::{DecisionMaker, FlockConfig, UpdateOrder};
use rand_core::SeedableRng;

use crate::config::{Channel, Config, Polarity};
use crate::error::{SimError, SimErrorKind};
use crate::models::Behaviour;
use crate::models::intended::cogsis::Cdm;
use crate::models::published::PaperArm;
use crate::models::published::body::Body;
use crate::models::published::internals::Internals;
use crate::models::published::light::Light;
use crate::models::published::mechanisms::{
    Dwell, Failure, FlockOrder, Probing, Schedule, ThresholdConflict, ThresholdHomeostasis,
};
use crate::models::published::params::PaperSetup;
use crate::models::published::params::{BRANCH_LENGTH, Params};

/// The CDM's time step (it does not depend on it).
const CDM_DT: Duration = Duration::from_millis(225);

/// What the robot acts on: a channel to seek (`true`) or flee (`false`).
pub type Target = Option<(Channel, bool)>;

/// The tick-driven probe (mechanism 7 switched off): one motion per tick.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Taxis {
    /// Going forward; `last` is the previous signed reading.
    Forward { last: f64 },
    /// Out on the left branch; `reference` is the reading before probing.
    Left { reference: f64 },
    /// Back from the left branch, which read `left`.
    BackFromLeft { reference: f64, left: f64 },
    /// Out on the right branch.
    Right { reference: f64, left: f64 },
    /// Back from the right branch; turn left (`true`) by twice the probe angle, or about.
    Return { left: bool },
}

const FRESH: Taxis = Taxis::Forward {
    last: f64::NEG_INFINITY,
};

/// One robot of the published model with everything it carries.
#[derive(Debug, Clone)]
pub struct Robot<'a> {
    p: &'a Params,
    light: &'a Light,
    memory: [[bool; 3]; 2],
    arm: PaperArm,
    /// Its body.
    pub body: Body,
    /// Its internal variables.
    pub internals: Internals,
    /// The flock: the CDM arm's decision maker, or the threshold arm's background CDM where
    /// its dwell reads it (`None` where nothing reads it).
    flock: Option<Cdm>,
    /// The flock's decisions after its last step (temperature need, charge need).
    cdm_decisions: [bool; 2],
    cdm_steps: u64,
    /// The last two polls.
    rgb: [f64; 3],
    last_rgb: [f64; 3],
    /// The reading the next update of the internal variables uses.
    pending: [f64; 3],
    sleep_left: u32,
    sleeping: bool,
    wandering: bool,
    taxis: Taxis,
    target: Target,
    ticks: u64,
    /// Polls so far (the two at the centre before the start included).
    pub polls: u64,
    /// The first need found failed, if any.
    pub failed: Option<usize>,
    /// What the last tick did, for the trace.
    pub behaviour: Behaviour,
}

fn bad(msg: String) -> SimError {
    SimError::new(SimErrorKind::Controller, msg)
}

/// The reference flock (15 agents, `f32`) in the update order of mechanism 14, its start
/// drawn from `seed`.
///
/// # Errors
/// Not for the reference parameters.
pub fn flock(order: FlockOrder, seed: u64) -> Result<Cdm, SimError> {
    let config = FlockConfig {
        update: match order {
            FlockOrder::Sequential => UpdateOrder::Sequential,
            FlockOrder::Synchronous => UpdateOrder::Synchronous,
        },
        ..FlockConfig::reference()
    };
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    Cdm::new(&config, &mut rng).map_err(|e| bad(format!("CDM: {e}")))
}

impl<'a> Robot<'a> {
    /// A robot for `arm` at `pose` ((x, y) arena-centred cm, logo heading), its flock (if
    /// any) started from `flock_seed`. As the published code, it polls twice at the arena
    /// centre before it is put at its start pose.
    ///
    /// # Errors
    /// A memory that is not 2 × 3, or a flock that cannot be built.
    pub fn new(
        config: &Config,
        p: &'a Params,
        light: &'a Light,
        arm: PaperArm,
        pose: (f64, f64, f64),
        flock_seed: u64,
    ) -> Result<Self, SimError> {
        let row = |r: &[bool]| <[bool; 3]>::try_from(r).ok();
        let memory = match config.memory.as_slice() {
            [a, b] if config.is_paper_shape() => row(a).zip(row(b)).map(|(a, b)| [a, b]),
            _ => None,
        }
        .ok_or_else(|| {
            bad(
                "the published model is the paper's: 2 needs and the channels red, green, blue"
                    .into(),
            )
        })?;
        let m = p.mechanisms;
        let needs_flock = match arm {
            PaperArm::Cdm => true,
            PaperArm::Threshold => {
                p.setup == PaperSetup::Homeostasis
                    && m.threshold_homeostasis == ThresholdHomeostasis::Published
            }
        };
        let flock = if needs_flock {
            Some(flock(m.flock, flock_seed)?)
        } else {
            None
        };
        let mut r = Robot {
            p,
            light,
            memory,
            arm,
            body: Body::new(
                (0.0, 0.0, 0.0),
                p.arena,
                p.wall_margin,
                p.step,
                m.walls,
                config.robot.wall_turn,
            ),
            internals: Internals::new(&p.needs),
            flock,
            cdm_decisions: [false; 2],
            cdm_steps: 0,
            rgb: [0.0; 3],
            last_rgb: [0.0; 3],
            pending: [0.0; 3],
            sleep_left: 0,
            sleeping: false,
            wandering: false,
            taxis: FRESH,
            target: None,
            ticks: 0,
            polls: 0,
            failed: None,
            behaviour: Behaviour::Wander,
        };
        r.poll();
        r.poll();
        r.body = Body::new(
            pose,
            p.arena,
            p.wall_margin,
            p.step,
            m.walls,
            config.robot.wall_turn,
        );
        Ok(r)
    }

    /// The flock it carries: the CDM arm's decision maker, or the homeostasis threshold
    /// arm's background CDM (`None` where nothing reads one).
    pub fn flock(&self) -> Option<&Cdm> {
        self.flock.as_ref()
    }

    /// The light of its last poll, red, green, blue.
    pub fn sensed(&self) -> [f64; 3] {
        self.rgb
    }

    /// The needs the arm's decision maker has active (temperature need bit 0, charge bit 1).
    pub fn active(&self) -> [bool; 2] {
        match self.arm {
            PaperArm::Cdm => self.cdm_decisions,
            PaperArm::Threshold => self.threshold_decisions(),
        }
    }

    /// The threshold arm's decisions: a need to restore below its control threshold, one to
    /// avoid above it.
    fn threshold_decisions(&self) -> [bool; 2] {
        [0, 1].map(|i| {
            let n = &self.p.needs[i];
            let v = self.internals.values[i];
            match (n.control_threshold, n.polarity) {
                (Some(t), Polarity::Restore) => v < t,
                (Some(t), Polarity::Avoid) => v > t,
                (None, _) => false,
            }
        })
    }

    /// One CDM step: every `update_every` steps the internal variables update first (from
    /// the last polled reading with the published schedule, from the light at the robot
    /// otherwise); then the urgencies set the attractors and the flock steps.
    ///
    /// # Errors
    /// The flock rejects the urgencies (not for a valid configuration).
    pub fn cdm_step(&mut self) -> Result<(), SimError> {
        let p = self.p;
        if self.update_due(self.cdm_steps) {
            let reading = match p.mechanisms.schedule {
                Schedule::Loops => self.pending,
                Schedule::Ticks => self.light.read([self.body.x, self.body.y]),
            };
            self.internals.update(&p.needs, &reading);
            if p.mechanisms.failure == Failure::AtUpdate && self.failed.is_none() {
                self.failed = self.internals.failed(&p.needs, self.arm, false);
            }
        }
        if let Some(flock) = &mut self.flock {
            let u = self.internals.urgencies(&p.needs)?;
            let d = flock
                .step(&u, CDM_DT)
                .map_err(|e| bad(format!("CDM: {e}")))?;
            self.cdm_decisions = [d.contains(0), d.contains(1)];
        }
        self.cdm_steps += 1;
        Ok(())
    }

    /// Whether the run is over after this loop.
    pub fn stopped(&self) -> bool {
        self.failed.is_some()
    }

    /// Whether the internal variables update before CDM step `step` (the published C++ code
    /// updates on its very first step; the intended time base after each whole period).
    fn update_due(&self, step: u64) -> bool {
        let every = self.p.update_every;
        match self.p.mechanisms.schedule {
            Schedule::Loops => step.is_multiple_of(every),
            Schedule::Ticks => step > 0 && step.is_multiple_of(every),
        }
    }

    /// Whether the internal variables updated in the last `steps` CDM steps (the timeline).
    pub fn updated_in_last_steps(&self, steps: u32) -> bool {
        let first = self.cdm_steps.saturating_sub(u64::from(steps));
        (first..self.cdm_steps).any(|s| self.update_due(s))
    }

    /// A poll: read the light, hand it to the CDM side, check failure.
    fn poll(&mut self) {
        self.polls += 1;
        self.last_rgb = self.rgb;
        self.rgb = self.light.read([self.body.x, self.body.y]);
        self.pending = self.rgb;
        if self.p.mechanisms.schedule == Schedule::Ticks {
            // The intended robot senses its zones continuously.
            for (i, n) in self.p.needs.iter().enumerate() {
                self.internals.in_zone[i] = self
                    .rgb
                    .get(n.zone_channel)
                    .is_some_and(|&l| l > f64::from(n.zone_threshold));
            }
        }
        if self.p.mechanisms.failure == Failure::EveryPoll && self.failed.is_none() {
            self.failed = self.internals.failed(&self.p.needs, self.arm, true);
        }
    }

    fn colour(&mut self, c: Channel) -> f64 {
        self.poll();
        self.rgb[c.index()]
    }

    /// The decisions the arm's dwell reads, or `None` if the arm never dwells.
    fn dwell_decisions(&self) -> Option<[bool; 2]> {
        let m = &self.p.mechanisms;
        match (self.arm, self.p.setup) {
            (PaperArm::Cdm, _) => Some(self.cdm_decisions),
            (PaperArm::Threshold, PaperSetup::Conflict) => match m.threshold_conflict {
                ThresholdConflict::Published => None,
                ThresholdConflict::Intended => Some(self.threshold_decisions()),
            },
            (PaperArm::Threshold, PaperSetup::Homeostasis) => match m.threshold_homeostasis {
                ThresholdHomeostasis::Published => Some(self.cdm_decisions),
                ThresholdHomeostasis::Intended => Some(self.threshold_decisions()),
            },
        }
    }

    /// Whether an active need is being met (the dwell condition).
    fn being_met(&self) -> bool {
        let Some(d) = self.dwell_decisions() else {
            return false;
        };
        let met = self.internals.met(&self.p.needs);
        (d[1] && met[1]) || (d[0] && met[0])
    }

    /// The internal image's recall for the active needs `d`: the first of seek red, green,
    /// blue (sum ≥ 1), flee red, green, blue (sum ≤ −1).
    fn recall(&self, d: [bool; 2]) -> Target {
        let mut sums = [0i32; 3];
        for (i, row) in self.memory.iter().enumerate() {
            if !d[i] {
                continue;
            }
            let cue = match self.p.needs[i].polarity {
                Polarity::Restore => 1,
                Polarity::Avoid => -1,
            };
            for (s, &m) in sums.iter_mut().zip(row) {
                *s += cue * i32::from(m);
            }
        }
        first(|c| sums[c.index()] >= 1, |c| sums[c.index()] <= -1)
    }

    /// The published threshold arm's direct rule: seek the zone channel of an active need to
    /// restore, flee that of one to avoid; seeking first, in channel order.
    fn direct(&self, d: [bool; 2]) -> Target {
        let wants = |c: Channel, p: Polarity| {
            (0..2).any(|i| {
                d[i] && self.p.needs[i].polarity == p && self.p.needs[i].zone_channel == c.index()
            })
        };
        first(
            |c| wants(c, Polarity::Restore),
            |c| wants(c, Polarity::Avoid),
        )
    }

    fn choose(&self) -> Target {
        match (self.arm, self.p.setup) {
            (PaperArm::Cdm, _) => self.recall(self.cdm_decisions),
            (PaperArm::Threshold, PaperSetup::Conflict)
                if self.p.mechanisms.threshold_conflict == ThresholdConflict::Intended =>
            {
                self.recall(self.threshold_decisions())
            }
            (PaperArm::Threshold, _) => self.direct(self.threshold_decisions()),
        }
    }

    /// One robot tick (one loop's robot half).
    pub fn tick(&mut self) {
        let m = self.p.mechanisms;
        if m.dwell == Dwell::Published && self.sleeping && self.sleep_left > 0 {
            self.sleep_left -= 1;
            if self.sleep_left == 0 {
                self.sleeping = false;
            } else {
                self.behaviour = Behaviour::Dwell;
                return;
            }
        }
        self.poll();
        if self.ticks > 5 && self.failed.is_some() {
            return;
        }
        if m.dwell == Dwell::Intended {
            if self.sleep_left == 0 && self.being_met() {
                self.sleep_left = self.p.dwell_ticks;
            }
            if self.sleep_left > 0 {
                self.sleep_left -= 1;
                self.behaviour = Behaviour::Dwell;
                self.taxis = FRESH;
                self.ticks += 1;
                return;
            }
        }
        self.body.check_walls();
        let target = self.choose();
        if target != self.target {
            self.target = target;
            self.taxis = FRESH;
        }
        match target {
            Some((c, seek)) => {
                self.behaviour = if seek {
                    Behaviour::Seek(c)
                } else {
                    Behaviour::Flee(c)
                };
                match m.probing {
                    Probing::InTick => self.seek_in_tick(c, !seek),
                    Probing::OverTicks => self.seek_over_ticks(c, !seek),
                }
                self.wandering = false;
            }
            None => {
                self.behaviour = Behaviour::Wander;
                self.body.fd(self.p.step);
                self.wandering = true;
            }
        }
        self.ticks += 1;
        if m.dwell == Dwell::Published && self.being_met() {
            self.sleep_left += self.p.dwell_ticks;
            self.sleeping = true;
        }
    }

    /// The published chromotaxis: compare with the previous tick's last poll, and probe
    /// inside this tick when the reading got worse (at once after a wandering tick, in the
    /// CDM arm).
    fn seek_in_tick(&mut self, c: Channel, invert: bool) {
        if self.arm == PaperArm::Cdm && self.wandering {
            self.probe(c, invert);
            return;
        }
        let last = self.last_rgb[c.index()];
        let now = self.colour(c);
        if (!invert && now >= last) || (invert && now <= last) {
            self.body.fd(self.p.step);
        } else {
            self.probe(c, invert);
        }
    }

    /// Probe left and right by one branch, then take the best way (ties never count as
    /// better).
    fn probe(&mut self, c: Channel, invert: bool) {
        let a = self.p.probe_deg;
        let start = self.colour(c);
        self.body.lt(a);
        if !self.body.fd(BRANCH_LENGTH) {
            return;
        }
        let left = self.colour(c);
        self.body.bk(BRANCH_LENGTH);
        self.body.rt(2.0 * a);
        if !self.body.fd(BRANCH_LENGTH) {
            self.poll();
            self.poll();
            return;
        }
        let right = self.colour(c);
        let better = |x: f64, y: f64| if invert { x < y } else { x > y };
        if better(start, left) && better(start, right) {
            self.body.bk(BRANCH_LENGTH);
            self.body.rt(180.0 - a);
        } else if better(left, right) {
            self.body.bk(BRANCH_LENGTH);
            self.body.lt(2.0 * a);
        }
        self.body.fd(self.p.step);
    }

    /// The tick-driven chromotaxis: one motion per tick on this tick's reading.
    fn seek_over_ticks(&mut self, c: Channel, invert: bool) {
        let raw = self.rgb[c.index()];
        let reading = if invert { -raw } else { raw };
        let a = self.p.probe_deg;
        self.taxis = match self.taxis {
            Taxis::Forward { last } => {
                if reading >= last {
                    self.body.fd(self.p.step);
                    Taxis::Forward { last: reading }
                } else {
                    self.body.lt(a);
                    self.body.fd(BRANCH_LENGTH);
                    Taxis::Left { reference: last }
                }
            }
            Taxis::Left { reference } => {
                self.body.bk(BRANCH_LENGTH);
                Taxis::BackFromLeft {
                    reference,
                    left: reading,
                }
            }
            Taxis::BackFromLeft { reference, left } => {
                self.body.rt(2.0 * a);
                self.body.fd(BRANCH_LENGTH);
                Taxis::Right { reference, left }
            }
            Taxis::Right { reference, left } => {
                if reading >= left && reading >= reference {
                    self.body.fd(self.p.step);
                    Taxis::Forward { last: reading }
                } else {
                    self.body.bk(BRANCH_LENGTH);
                    Taxis::Return {
                        left: left >= reference,
                    }
                }
            }
            Taxis::Return { left } => {
                if left {
                    self.body.lt(2.0 * a);
                } else {
                    self.body.rt(180.0 - a);
                }
                self.body.fd(self.p.step);
                FRESH
            }
        };
    }
}

/// The first channel to seek, else the first to flee.
fn first(seek: impl Fn(Channel) -> bool, flee: impl Fn(Channel) -> bool) -> Target {
    Channel::RGB
        .into_iter()
        .find(|&c| seek(c))
        .map(|c| (c, true))
        .or_else(|| {
            Channel::RGB
                .into_iter()
                .find(|&c| flee(c))
                .map(|c| (c, false))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::published::Mechanisms;

    fn near(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    /// Red rising to the east (x), nothing else.
    fn east(p: [f64; 2]) -> [f64; 3] {
        [50.0 + p[0], 0.0, 0.0]
    }

    /// A threshold robot in the conflict setup with a flat battery (seeks red), heading
    /// `h` at the centre, in `field`.
    fn seeker(config: &Config, p: &'static Params, l: &'static Light, h: f64) -> Robot<'static> {
        let mut r = Robot::new(config, p, l, PaperArm::Threshold, (0.0, 0.0, h), 1).unwrap();
        r.internals.values[1] = 2.0; // charge < 2.5
        r
    }

    fn leak<T>(t: T) -> &'static T {
        Box::leak(Box::new(t))
    }

    #[test]
    fn in_tick_probe_moves_and_polls() {
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        let l = leak(Light::scripted(&c, east));
        // Heading north (0): the reading does not change going north, so a forward tick.
        let mut r = seeker(&c, p, l, 0.0);
        assert_eq!(r.polls, 2, "two polls at the centre before the start");
        r.tick();
        // P0 and P1 (now ≥ last: forward one 5 cm step north).
        assert_eq!(r.polls, 4);
        assert!(near(r.body.x, 0.0) && near(r.body.y, 5.0));
        assert_eq!(r.behaviour, Behaviour::Seek(Channel::RED));
        // Heading west (270): red falls, so the next tick probes inside the tick.
        r.body.heading = 270.0;
        r.tick(); // forward west (the last reading was from the same spot)
        assert!(near(r.body.x, -5.0));
        let polls = r.polls;
        r.tick();
        // P0 (x = −5, red 45 < 50 at the previous tick's last poll): P1, start (45), left
        // (35° left of west = 235°) and right (305°) both at x = −5 − 5·sin 55° (40.9): the
        // start beats both, so back and turn about (305 + 145 = 90, east), one step.
        assert_eq!(r.polls - polls, 5);
        assert!(near(r.body.heading, 90.0), "{}", r.body.heading);
        assert!(near(r.body.x, 0.0) && near(r.body.y, 5.0));
        // Heading 30: left (355°) reads less than right (65°), which beats the start: on
        // along the right branch, 5 cm out and one more step.
        let mut r = seeker(&c, p, l, 30.0);
        r.rgb = [1000.0, 0.0, 0.0];
        r.tick(); // P0 then P1 < 1000: probe
        assert!(near(r.body.heading, 65.0), "{}", r.body.heading);
        let (s, co) = 65f64.to_radians().sin_cos();
        assert!(near(r.body.x, 10.0 * s) && near(r.body.y, 10.0 * co));
    }

    #[test]
    fn probe_turns_about_when_start_is_best() {
        // A peak at the start point: both branches read less, so the robot turns about.
        fn peak(p: [f64; 2]) -> [f64; 3] {
            [100.0 - (p[0] * p[0] + p[1] * p[1]), 0.0, 0.0]
        }
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        let l = leak(Light::scripted(&c, peak));
        let mut r = seeker(&c, p, l, 90.0);
        r.last_rgb = [1000.0, 0.0, 0.0];
        r.rgb = [1000.0, 0.0, 0.0]; // the previous tick's last poll read more
        r.tick();
        // Heading 90 + 180 = 270 after the probe, one step from the start point.
        assert!(near(r.body.heading, 270.0), "{}", r.body.heading);
        assert!(near(r.body.x, -5.0) && near(r.body.y, 0.0));
    }

    #[test]
    fn cdm_arm_probes_at_once_after_wandering() {
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        let l = leak(Light::scripted(&c, east));
        let mut r = Robot::new(&c, p, l, PaperArm::Cdm, (0.0, 0.0, 0.0), 1).unwrap();
        r.wandering = true;
        r.cdm_decisions = [false, true]; // wants charge: seek red
        let before = r.polls;
        r.tick();
        // P0, then straight into the probe: start, left, right (no P1).
        assert_eq!(r.polls - before, 4);
        assert!(!r.wandering);
    }

    #[test]
    fn sleep_is_nine_idle_loops_then_a_normal_tick() {
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        let l = leak(Light::scripted(&c, east));
        let mut r = Robot::new(&c, p, l, PaperArm::Cdm, (0.0, 0.0, 0.0), 1).unwrap();
        // Wants charge while charging: the tick sleeps 10 after its move.
        r.cdm_decisions = [false, true];
        r.internals.in_zone = [true, true];
        r.tick();
        assert!(r.sleeping);
        let polls = r.polls;
        for _ in 0..9 {
            r.tick();
            assert_eq!(r.behaviour, Behaviour::Dwell);
        }
        assert_eq!(r.polls, polls, "no poll while asleep");
        r.tick(); // the 10th loop: a normal tick, which re-arms the sleep
        assert!(r.polls > polls && r.sleeping && r.sleep_left == 10);
    }

    #[test]
    fn updates_every_ten_cdm_steps_from_the_last_poll_across_a_sleep() {
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        // Red 30 everywhere: charging and heating.
        fn lit(_: [f64; 2]) -> [f64; 3] {
            [30.0, 0.0, 0.0]
        }
        let l = leak(Light::scripted(&c, lit));
        let mut r = Robot::new(&c, p, l, PaperArm::Cdm, (0.0, 0.0, 0.0), 1).unwrap();
        // The first CDM step updates (C++ timestep 0), from the centre polls' reading.
        r.cdm_step().unwrap();
        assert!((r.internals.values[1] - 5.2).abs() < 1e-6);
        // Nine more steps: no update; the 11th updates again.
        for _ in 0..9 {
            r.cdm_step().unwrap();
        }
        assert!((r.internals.values[1] - 5.2).abs() < 1e-6);
        // A sleeping robot does not poll; the update reads the last poll before the sleep.
        r.pending = [0.0; 3];
        r.sleeping = true;
        r.sleep_left = 5;
        r.tick();
        r.cdm_step().unwrap();
        assert!(
            (r.internals.values[1] - 5.1).abs() < 1e-6,
            "dark last poll: no charge"
        );
        assert_eq!(r.internals.in_zone, [false, false]);
    }

    #[test]
    fn threshold_arms_as_published() {
        // Conflict: hot and flat seeks red (seek wins) and never sleeps.
        let c = Config::conflict();
        let p = leak(Params::new(&c).unwrap());
        let l = leak(Light::scripted(&c, east));
        let mut r = seeker(&c, p, l, 0.0);
        r.internals.values[0] = 30.0;
        r.internals.in_zone = [false, true];
        assert_eq!(r.choose(), Some((Channel::RED, true)));
        r.tick();
        assert!(!r.sleeping);
        // With the switch off, the cues cancel (wander) and it can sleep.
        let mut off = c.clone();
        off.published = Mechanisms {
            threshold_conflict: ThresholdConflict::Intended,
            ..Mechanisms::PUBLISHED
        };
        let p2 = leak(Params::new(&off).unwrap());
        let mut r = seeker(&off, p2, l, 0.0);
        r.internals.values[0] = 30.0;
        assert_eq!(r.choose(), None);
        // Homeostasis: cold and flat seeks red (warmth first); its dwell reads the CDM.
        let h = Config::homeostasis();
        let ph = leak(Params::new(&h).unwrap());
        let mut r = Robot::new(&h, ph, l, PaperArm::Threshold, (0.0, 0.0, 0.0), 1).unwrap();
        r.internals.values = [15.0, 2.0];
        assert_eq!(r.choose(), Some((Channel::RED, true)));
        r.internals.in_zone = [true, false];
        assert!(
            !r.being_met(),
            "its own decision wants warmth, but the CDM's does not"
        );
        r.cdm_decisions = [true, false];
        assert!(r.being_met());
    }
}
