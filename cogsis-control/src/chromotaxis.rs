//! Chromotaxis: seeking or fleeing one colour channel, as a tick-driven state machine.
//!
//! Each call to [`Chromotaxis::tick`] takes the current colour reading (measured where the
//! robot is now, after the previous tick's motion) and returns exactly one [`Motion`]; nothing
//! blocks. The behaviour is the published simulation's
//! ([reference model §5](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#5-robot-arena-and-time-base)):
//!
//! - **Seek** a channel: if the reading is at least the last one, go forward one step.
//!   Otherwise probe: 35° to the left by one step, back, 35° to the right by one step; take the
//!   better branch, or turn about when both are worse than where the robot stood.
//! - **Flee** a channel: the same with every comparison reversed (lower is better).
//! - **Wander** (nothing sought or fled): straight ahead.
//! - **Wall avoidance** overrides all of these: with an obstacle within
//!   [`wall_distance`](ChromotaxisConfig::wall_distance) in front (bearing within ±90°), the
//!   robot turns away from it and steps forward; any probe in progress is abandoned. How it
//!   turns is [`WallTurn`]: by default it *reflects* its heading off the obstacle like a
//!   billiard ball (turn `2·bearing + π`), keeping the along-wall part of its motion; or it
//!   turns to face directly away (turn `bearing + π`). Both turn about when the wall is dead
//!   ahead. The published description only says "turns away"; facing directly away can trap
//!   a robot fleeing a lamp against a wall (it turns about, walks back into the light, probes,
//!   turns about into the wall again). Reflection is trapped less often, so it is the
//!   default; neither is immune. In the conflict arena (red lamp on the west wall), fleeing
//!   red from 3,200 grid starts in the heating zone left the zone from 84.6 % of them with
//!   reflection and 70.9 % with face-away turns (`tests/chromotaxis_field.rs`); the rest were
//!   caught in that wall cycle. The paper reports real robots stuck in corners, too.
//!
//! # Tick timing
//!
//! The published simulation probes left and right *inside* one control tick. Here each
//! physical move is one tick, so a probe costs ticks (`h` = heading when the reading fell,
//! `a` = probe angle, `s` = step):
//!
//! | tick | motion | phase |
//! |---|---|---|
//! | 1 | turn `+a`, forward `s` (to the left probe point) | [`Phase::ProbeLeft`] |
//! | 2 | forward `−s` (back to the branch point) | [`Phase::ProbeReturn`] |
//! | 3 | turn `−2a`, forward `s` (to the right probe point) | [`Phase::ProbeRight`] |
//! | 4 | right best: forward `s` (on along the right branch) | [`Phase::Forward`] |
//! | 4 | left best or both worse: forward `−s` (back) | [`Phase::ReturnToBranch`] |
//! | 5 | left best: turn `+2a`, forward `s` | [`Phase::TakeLeft`] |
//! | 5 | both worse: turn `a − π` (to heading `h + π`), forward `s` | [`Phase::TurnAbout`] |
//!
//! So where the published simulation's probe ends one tick later on the chosen branch, this
//! one is on the right branch after 3 ticks and on the left branch (or turned about) after 5;
//! a robot at 5 cm per 0.45 s tick spends 1.35–2.25 s per probe instead of 0.45 s. Ties go to
//! the right branch (the robot is already there), and a branch equal to the branch point
//! counts as "not worse". No trigonometry is computed: the motions are fixed angles.
//!
//! With 5 cm steps and 35° probes the robot does not come to rest on a lamp's peak: it
//! circles it a few steps away. In a Gaussian field (the tests simulate 2,000 random starts
//! within 1.5 m) it comes within 16 cm and then stays within about 25 cm. The controller's
//! dwell is what holds it still while a need is being met.
//!
//! ```
//! use cogsis_control::{Chromotaxis, ChromotaxisConfig, Goal, Phase};
//!
//! let mut c = Chromotaxis::new(ChromotaxisConfig::PAPER)?;
//! let blue = Goal::Seek(2);
//! assert_eq!(c.tick(blue, &[0.0, 0.0, 10.0], None)?.phase, Phase::Forward);
//! assert_eq!(c.tick(blue, &[0.0, 0.0, 12.0], None)?.phase, Phase::Forward);
//! let probe = c.tick(blue, &[0.0, 0.0, 11.0], None)?; // darker: probe left
//! assert_eq!(probe.phase, Phase::ProbeLeft);
//! assert!((probe.motion.turn - 35f32.to_radians()).abs() < 1e-6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::f32::consts::{FRAC_PI_2, PI};

use cogsis_sensors::SensorError;
use cogsis_sensors::error::{ErrorKind, ValueName};

use crate::actuator::Motion;
use crate::error::ConfigError;

/// What chromotaxis pursues.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Goal {
    /// Nothing: wander straight ahead.
    #[default]
    Wander,
    /// Climb the light of this channel (index into the reading).
    Seek(usize),
    /// Descend the light of this channel.
    Flee(usize),
}

/// The nearest obstacle, from the robot's proximity sensors.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Obstacle {
    /// Distance to the obstacle, metres (`≥ 0`).
    pub distance: f32,
    /// Direction of the obstacle relative to the heading, radians, `> 0` to the left; any
    /// finite angle (it is wrapped).
    pub bearing: f32,
}

impl Obstacle {
    /// An obstacle at `distance` metres and `bearing` radians.
    pub const fn new(distance: f32, bearing: f32) -> Self {
        Obstacle { distance, bearing }
    }

    /// Checks that both fields are finite and the distance non-negative.
    pub fn validate(&self) -> Result<(), SensorError> {
        if !(self.distance.is_finite() && self.bearing.is_finite()) {
            return Err(SensorError::new(ErrorKind::NonFinite, "obstacle")
                .with_value(ValueName::Distance, self.distance)
                .with_value(ValueName::Bearing, self.bearing));
        }
        if self.distance < 0.0 {
            return Err(SensorError::new(ErrorKind::Negative, "obstacle distance")
                .with_value(ValueName::Given, self.distance));
        }
        Ok(())
    }
}

/// How [`Chromotaxis`] turns away from a near obstacle (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WallTurn {
    /// Mirror the heading off the obstacle: turn `2·bearing + π` (wrapped).
    #[default]
    Reflect,
    /// Face directly away from the obstacle: turn `bearing + π` (wrapped).
    FaceAway,
}

/// Parameters of [`Chromotaxis`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ChromotaxisConfig {
    /// Step length per tick, metres (`> 0`); the paper's robot: 0.05.
    pub step: f32,
    /// Probe angle, radians, in `(0, π/2]`; the paper: 35°.
    pub probe_angle: f32,
    /// Obstacles nearer than this (metres, `≥ 0`) in front are avoided; the paper: 0.10.
    pub wall_distance: f32,
    /// How to turn away from an obstacle.
    pub wall_turn: WallTurn,
}

impl ChromotaxisConfig {
    /// The published simulation: 5 cm steps, 35° probes, walls avoided within 10 cm (by
    /// reflection, our choice: see [`WallTurn`]).
    pub const PAPER: ChromotaxisConfig = ChromotaxisConfig {
        step: 0.05,
        probe_angle: 35.0 * PI / 180.0,
        wall_distance: 0.10,
        wall_turn: WallTurn::Reflect,
    };

    /// Checks the ranges documented on the fields.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(ConfigError::value_of(
                "chromotaxis step must be finite and positive",
                self.step,
            ));
        }
        if !(self.probe_angle > 0.0 && self.probe_angle <= FRAC_PI_2) {
            return Err(ConfigError::value_of(
                "probe angle must be in (0, pi/2]",
                self.probe_angle,
            ));
        }
        if !(self.wall_distance.is_finite() && self.wall_distance >= 0.0) {
            return Err(ConfigError::value_of(
                "wall distance must be finite and non-negative",
                self.wall_distance,
            ));
        }
        Ok(())
    }
}

impl Default for ChromotaxisConfig {
    fn default() -> Self {
        Self::PAPER
    }
}

/// Which part of the behaviour a tick's motion belongs to (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Phase {
    /// Wandering straight ahead (nothing sought).
    Wander,
    /// Going forward along the gradient.
    Forward,
    /// Probe tick 1: to the left probe point.
    ProbeLeft,
    /// Probe tick 2: back from the left probe point.
    ProbeReturn,
    /// Probe tick 3: to the right probe point.
    ProbeRight,
    /// Back from the right probe point, to take the left branch or turn about.
    ReturnToBranch,
    /// Onto the left branch.
    TakeLeft,
    /// Turned about (both branches worse).
    TurnAbout,
    /// Turned away from an obstacle.
    AvoidWall,
}

/// One tick's output.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Step {
    /// The motion to perform.
    pub motion: Motion,
    /// What it is for.
    pub phase: Phase,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum State {
    /// No reading yet for the current goal.
    Idle,
    Forward {
        last: f32,
    },
    ProbedLeft {
        base: f32,
    },
    ReturnedFromLeft {
        base: f32,
        left: f32,
    },
    ProbedRight {
        base: f32,
        left: f32,
    },
    ReturningToLeft {
        left: f32,
    },
    ReturningToTurnAbout {
        base: f32,
    },
}

/// The chromotaxis state machine (see the [module docs](self)). No heap, a few words of state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chromotaxis {
    config: ChromotaxisConfig,
    goal: Goal,
    state: State,
}

/// Wraps an angle into `(−π, π]`, for finite input.
pub(crate) fn wrap_angle(a: f32) -> f32 {
    let two_pi = 2.0 * PI;
    let mut a = a % two_pi; // (-2π, 2π)
    if a > PI {
        a -= two_pi;
    } else if a <= -PI {
        a += two_pi;
    }
    a
}

impl Chromotaxis {
    /// A state machine with `config` ([validated](ChromotaxisConfig::validate)), wandering.
    pub fn new(config: ChromotaxisConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(Chromotaxis {
            config,
            goal: Goal::Wander,
            state: State::Idle,
        })
    }

    /// The configuration.
    pub const fn config(&self) -> &ChromotaxisConfig {
        &self.config
    }

    /// The goal of the last tick.
    pub const fn goal(&self) -> Goal {
        self.goal
    }

    /// Forgets the last reading and any probe in progress; the next tick starts afresh (a
    /// step forward that records the reading).
    pub fn reset(&mut self) {
        self.state = State::Idle;
    }

    /// One tick: the motion for `goal` given the current `reading` (one value per colour
    /// channel) and the nearest obstacle, if any.
    ///
    /// A change of goal restarts the state machine. Errors (a sought channel outside
    /// `reading`, a NaN or infinite reading of that channel, an invalid obstacle) change
    /// nothing.
    pub fn tick(
        &mut self,
        goal: Goal,
        reading: &[f32],
        obstacle: Option<Obstacle>,
    ) -> Result<Step, SensorError> {
        let level = match goal {
            Goal::Wander => None,
            Goal::Seek(ch) | Goal::Flee(ch) => {
                let v = reading.get(ch).copied().ok_or(
                    SensorError::new(ErrorKind::DimensionMismatch, "chromotaxis channel")
                        .with_value(ValueName::Given, ch as f32)
                        .with_value(ValueName::Channels, reading.len() as f32),
                )?;
                if !v.is_finite() {
                    return Err(SensorError::new(ErrorKind::NonFinite, "colour reading")
                        .with_index(ch)
                        .with_value(ValueName::Given, v));
                }
                Some(v)
            }
        };
        if let Some(o) = obstacle {
            o.validate()?;
        }
        if goal != self.goal {
            self.goal = goal;
            self.state = State::Idle;
        }
        let step = self.config.step;
        if let Some(o) = obstacle {
            let bearing = wrap_angle(o.bearing);
            if o.distance < self.config.wall_distance && bearing.abs() < FRAC_PI_2 {
                self.state = State::Idle;
                let turn = match self.config.wall_turn {
                    WallTurn::Reflect => wrap_angle(2.0 * bearing + PI),
                    WallTurn::FaceAway => wrap_angle(bearing + PI),
                };
                return Ok(Step {
                    motion: Motion::new(turn, step),
                    phase: Phase::AvoidWall,
                });
            }
        }
        let (Some(x), seek) = (level, matches!(goal, Goal::Seek(_))) else {
            self.state = State::Idle;
            return Ok(Step {
                motion: Motion::forward(step),
                phase: Phase::Wander,
            });
        };
        // `better_eq(a, b)`: a is at least as good as b.
        let better_eq = |a: f32, b: f32| if seek { a >= b } else { a <= b };
        let a = self.config.probe_angle;
        let (motion, phase, next) = match self.state {
            State::Idle => (
                Motion::forward(step),
                Phase::Forward,
                State::Forward { last: x },
            ),
            State::Forward { last } => {
                if better_eq(x, last) {
                    (
                        Motion::forward(step),
                        Phase::Forward,
                        State::Forward { last: x },
                    )
                } else {
                    (
                        Motion::new(a, step),
                        Phase::ProbeLeft,
                        State::ProbedLeft { base: x },
                    )
                }
            }
            State::ProbedLeft { base } => (
                Motion::forward(-step),
                Phase::ProbeReturn,
                State::ReturnedFromLeft { base, left: x },
            ),
            State::ReturnedFromLeft { base, left } => (
                Motion::new(-2.0 * a, step),
                Phase::ProbeRight,
                State::ProbedRight { base, left },
            ),
            State::ProbedRight { base, left } => {
                let right = x;
                if better_eq(right, left) && better_eq(right, base) {
                    (
                        Motion::forward(step),
                        Phase::Forward,
                        State::Forward { last: right },
                    )
                } else if better_eq(left, base) {
                    (
                        Motion::forward(-step),
                        Phase::ReturnToBranch,
                        State::ReturningToLeft { left },
                    )
                } else {
                    (
                        Motion::forward(-step),
                        Phase::ReturnToBranch,
                        State::ReturningToTurnAbout { base },
                    )
                }
            }
            State::ReturningToLeft { left } => (
                Motion::new(2.0 * a, step),
                Phase::TakeLeft,
                State::Forward { last: left },
            ),
            State::ReturningToTurnAbout { base } => (
                Motion::new(a - PI, step),
                Phase::TurnAbout,
                State::Forward { last: base },
            ),
        };
        self.state = next;
        Ok(Step { motion, phase })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-5);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-6);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-7);
        assert!((wrap_angle(-7.0) + 7.0 - 2.0 * PI).abs() < 1e-5);
    }

    #[test]
    fn probe_sequences() {
        let cfg = ChromotaxisConfig::PAPER;
        let a = cfg.probe_angle;
        let g = Goal::Seek(0);
        // Right branch best.
        let mut c = Chromotaxis::new(cfg).unwrap();
        let phases: [(f32, Phase, Motion); 6] = [
            (5.0, Phase::Forward, Motion::forward(0.05)),
            (4.0, Phase::ProbeLeft, Motion::new(a, 0.05)),
            (4.5, Phase::ProbeReturn, Motion::forward(-0.05)),
            (4.0, Phase::ProbeRight, Motion::new(-2.0 * a, 0.05)),
            (4.8, Phase::Forward, Motion::forward(0.05)),
            (4.9, Phase::Forward, Motion::forward(0.05)),
        ];
        for (x, p, m) in phases {
            let s = c.tick(g, &[x], None).unwrap();
            assert_eq!((s.phase, s.motion), (p, m), "{x}");
        }
        // Left branch best.
        let mut c = Chromotaxis::new(cfg).unwrap();
        for (x, p) in [
            (5.0, Phase::Forward),
            (4.0, Phase::ProbeLeft),
            (4.9, Phase::ProbeReturn),
            (4.0, Phase::ProbeRight),
            (4.5, Phase::ReturnToBranch),
            (4.0, Phase::TakeLeft),
            (4.9, Phase::Forward),
        ] {
            assert_eq!(c.tick(g, &[x], None).unwrap().phase, p, "{x}");
        }
        // Both worse: turn about to heading h + π.
        let mut c = Chromotaxis::new(cfg).unwrap();
        let mut heading = 0.0f32;
        for (x, p) in [
            (5.0, Phase::Forward),
            (4.0, Phase::ProbeLeft),
            (3.0, Phase::ProbeReturn),
            (4.0, Phase::ProbeRight),
            (3.5, Phase::ReturnToBranch),
            (4.0, Phase::TurnAbout),
        ] {
            let s = c.tick(g, &[x], None).unwrap();
            assert_eq!(s.phase, p, "{x}");
            heading += s.motion.turn;
        }
        assert!((wrap_angle(heading) - PI).abs() < 1e-5, "{heading}");
        // Fleeing reverses the comparisons: a brighter reading triggers the probe.
        let mut c = Chromotaxis::new(cfg).unwrap();
        let f = Goal::Flee(0);
        assert_eq!(c.tick(f, &[5.0], None).unwrap().phase, Phase::Forward);
        assert_eq!(c.tick(f, &[4.0], None).unwrap().phase, Phase::Forward);
        assert_eq!(c.tick(f, &[4.5], None).unwrap().phase, Phase::ProbeLeft);
    }

    #[test]
    fn walls_and_goal_changes() {
        let mut c = Chromotaxis::new(ChromotaxisConfig::PAPER).unwrap();
        let s = c
            .tick(Goal::Wander, &[], Some(Obstacle::new(0.05, 0.0)))
            .unwrap();
        assert_eq!(s.phase, Phase::AvoidWall);
        assert!((s.motion.turn.abs() - PI).abs() < 1e-6);
        // A wall ahead-left at bearing 1 rad: reflect (turn 2 - π) or face away (turn 1 - π);
        // both turn right.
        let s = c
            .tick(Goal::Wander, &[], Some(Obstacle::new(0.05, 1.0)))
            .unwrap();
        assert!(
            (s.motion.turn - (2.0 - PI)).abs() < 1e-6,
            "{}",
            s.motion.turn
        );
        let face = ChromotaxisConfig {
            wall_turn: WallTurn::FaceAway,
            ..ChromotaxisConfig::PAPER
        };
        let mut f = Chromotaxis::new(face).unwrap();
        let s = f
            .tick(Goal::Wander, &[], Some(Obstacle::new(0.05, 1.0)))
            .unwrap();
        assert!(
            (s.motion.turn - (1.0 - PI)).abs() < 1e-6,
            "{}",
            s.motion.turn
        );
        // Behind, or far: ignored.
        let s = c
            .tick(Goal::Wander, &[], Some(Obstacle::new(0.05, 3.0)))
            .unwrap();
        assert_eq!(s.phase, Phase::Wander);
        let s = c
            .tick(Goal::Wander, &[], Some(Obstacle::new(0.5, 0.0)))
            .unwrap();
        assert_eq!(s.phase, Phase::Wander);
        // Goal change restarts.
        c.tick(Goal::Seek(1), &[0.0, 5.0], None).unwrap();
        c.tick(Goal::Seek(1), &[0.0, 4.0], None).unwrap(); // probe left
        assert_eq!(
            c.tick(Goal::Seek(0), &[1.0, 4.0], None).unwrap().phase,
            Phase::Forward
        );
        assert_eq!(c.goal(), Goal::Seek(0));
    }

    #[test]
    fn bad_input_changes_nothing() {
        let mut c = Chromotaxis::new(ChromotaxisConfig::PAPER).unwrap();
        c.tick(Goal::Seek(0), &[5.0], None).unwrap();
        let before = c;
        assert_eq!(
            c.tick(Goal::Seek(3), &[5.0], None).unwrap_err().kind(),
            ErrorKind::DimensionMismatch
        );
        assert_eq!(
            c.tick(Goal::Seek(0), &[f32::NAN], None).unwrap_err().kind(),
            ErrorKind::NonFinite
        );
        assert_eq!(
            c.tick(Goal::Seek(0), &[1.0], Some(Obstacle::new(-1.0, 0.0)))
                .unwrap_err()
                .kind(),
            ErrorKind::Negative
        );
        assert!(
            c.tick(
                Goal::Seek(0),
                &[1.0],
                Some(Obstacle::new(0.1, f32::INFINITY))
            )
            .is_err()
        );
        assert_eq!(c, before);
        let bad = ChromotaxisConfig {
            probe_angle: 2.0,
            ..ChromotaxisConfig::PAPER
        };
        assert!(Chromotaxis::new(bad).is_err());
        let bad = ChromotaxisConfig {
            step: 0.0,
            ..ChromotaxisConfig::PAPER
        };
        assert!(Chromotaxis::new(bad).is_err());
    }
}
