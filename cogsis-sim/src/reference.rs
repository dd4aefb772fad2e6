//! The simulator's own reference controller: the published simulation's control loop
//! (DESIGN.md §4.3–4.5) written against [`cogsis_cdm::DecisionMaker`], so any decision maker
//! (the flock, a threshold, a fixed need) can run the robot.
//!
//! Each tick: internal variables → decision inputs (urgencies for the CDM, threshold margins
//! for the threshold arm) → `cdm_steps_per_tick` decision steps → signed cue (+1 restore,
//! −1 avoid) → recall from the 2 × 3 internal image (sums ≥ 1 seek, ≤ −1 flee; first of seek
//! red, green, blue, flee red, green, blue) → dwell, wall avoidance or chromotaxis.
//!
//! Chromotaxis is tick-driven, one motion per tick: while the sought channel does not fall
//! the robot steps forward; when it falls the robot probes 35° left (1 tick), steps back
//! (1 tick), probes 35° right (1 tick) and then takes the better branch (from the right
//! branch: at once; to the left branch or turning about: 1 more tick back first). A probe
//! therefore costs 3–5 ticks (1.35–2.25 s), where the published simulation probed inside one
//! tick. Near a wall (the nearest of the eight proximity readings, quantised to 45°) it
//! turns away as configured ([`WallTurn`]).

use core::f64::consts::PI;
use core::time::Duration;

use cogsis_cdm::{DecisionError, DecisionMaker, ErrorType, NeedSet, check_urgencies};
use cogsis_sensors::{SensorError, Urgency, UrgencyMapping};

use crate::brain::{Act, Behaviour, Brain, BrainError, Senses};
use crate::config::{Channel, Config, Need, Polarity, WallTurn};
use crate::world::{Motion, PROXIMITY_ANGLES_DEG};

/// The threshold arm (the paper's control): need `i` is active while its input is > 0. With
/// [`Inputs::ThresholdMargin`] the input is how far the raw value is past the need's control
/// threshold.
#[derive(Debug, Clone)]
pub struct ThresholdDm {
    needs: usize,
}

impl ThresholdDm {
    /// A threshold decision maker for `needs` needs.
    pub fn new(needs: usize) -> Self {
        ThresholdDm { needs }
    }
}

impl ErrorType for ThresholdDm {
    type Error = DecisionError;
}

impl DecisionMaker for ThresholdDm {
    fn needs(&self) -> usize {
        self.needs
    }
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        Ok(urgencies
            .iter()
            .enumerate()
            .filter(|(_, u)| **u > 0.0)
            .map(|(i, _)| i)
            .collect())
    }
}

/// A decision maker that always answers the same set (the traversal experiment).
#[derive(Debug, Clone)]
pub struct FixedDm {
    needs: usize,
    active: NeedSet,
}

impl FixedDm {
    /// Always `active`, for a maker of `needs` needs.
    pub fn new(needs: usize, active: NeedSet) -> Self {
        FixedDm { needs, active }
    }
}

impl ErrorType for FixedDm {
    type Error = DecisionError;
}

impl DecisionMaker for FixedDm {
    fn needs(&self) -> usize {
        self.needs
    }
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        Ok(self.active)
    }
}

/// What the decision maker is fed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inputs {
    /// The urgency mappings of DESIGN.md §4.2 (the CDM arm).
    Urgency,
    /// max(threshold − value, 0) for a restore need, max(value − threshold, 0) for an avoid
    /// need; 0 for a need without control threshold (the threshold arm).
    ThresholdMargin,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Taxis {
    /// Going forward; `last` is the previous (signed) reading.
    Forward { last: f64 },
    /// Stepped out on the left probe; `reference` is the reading before probing.
    Left { reference: f64 },
    /// Back from the left probe, which read `left`.
    BackFromLeft { reference: f64, left: f64 },
    /// Stepped out on the right probe.
    Right { reference: f64, left: f64 },
    /// Back from the right probe, about to turn `turn` and go.
    Return { turn: f64 },
}

/// The reference controller, generic over the decision maker.
#[derive(Debug, Clone)]
pub struct ReferenceBrain<D> {
    dm: D,
    needs: Vec<Need>,
    inputs: Inputs,
    memory: Vec<[bool; 3]>,
    learning: bool,
    colour_event_threshold: f64,
    step: f64,
    probe: f64,
    wall_margin: f64,
    wall_turn: WallTurn,
    dwell_ticks: u32,
    cdm_steps: u32,
    cdm_dt: Duration,
    dwell_left: u32,
    taxis: Taxis,
    target: Option<(Channel, bool)>,
    active: NeedSet,
    buf: Vec<f32>,
    last_values: Vec<f32>,
    mappings: Vec<UrgencyMapping>,
}

impl<D: DecisionMaker> ReferenceBrain<D> {
    /// A controller for `config` deciding with `dm` on `inputs`; with `learning` the internal
    /// image starts empty and learns online, otherwise it holds `config.memory`.
    pub fn new(config: &Config, dm: D, inputs: Inputs, learning: bool) -> Self {
        let n = config.needs.len();
        ReferenceBrain {
            dm,
            needs: config.needs.clone(),
            inputs,
            memory: if learning {
                vec![[false; 3]; n]
            } else {
                config.memory.clone()
            },
            learning,
            colour_event_threshold: config.colour_event_threshold,
            step: config.robot.step,
            probe: config.robot.probe_angle_deg.to_radians(),
            wall_margin: config.robot.wall_margin,
            wall_turn: config.robot.wall_turn,
            dwell_ticks: config.robot.dwell_ticks,
            cdm_steps: config.timing.cdm_steps_per_tick,
            cdm_dt: Duration::from_secs_f64(config.timing.cdm_step.max(0.0)),
            dwell_left: 0,
            taxis: Taxis::Forward {
                last: f64::NEG_INFINITY,
            },
            target: None,
            active: NeedSet::new(),
            buf: vec![0.0; n],
            last_values: config.needs.iter().map(|n| n.start).collect(),
            mappings: config.needs.iter().map(Need::urgency_mapping).collect(),
        }
    }

    /// The decision maker.
    pub fn decision_maker(&self) -> &D {
        &self.dm
    }

    fn input(
        inputs: Inputs,
        need: &Need,
        mapping: &UrgencyMapping,
        v: f32,
    ) -> Result<f32, SensorError> {
        Ok(match inputs {
            Inputs::Urgency => mapping.urgency(v)?,
            Inputs::ThresholdMargin => match (need.control_threshold, need.polarity) {
                (Some(t), Polarity::Restore) => (t - v).max(0.0),
                (Some(t), Polarity::Avoid) => (v - t).max(0.0),
                (None, _) => 0.0,
            },
        })
    }

    fn learn(&mut self, senses: &Senses<'_>) {
        // Internal event: the variable rose this period (its source acted). External event:
        // a colour above the event threshold. Coincident events are stored.
        for (i, (&v, last)) in senses
            .internals
            .iter()
            .zip(self.last_values.iter_mut())
            .enumerate()
        {
            if v > *last
                && let Some(row) = self.memory.get_mut(i)
            {
                for (m, &c) in row.iter_mut().zip(&senses.rgb) {
                    if c > self.colour_event_threshold {
                        *m = true;
                    }
                }
            }
            *last = v;
        }
    }

    /// Seek/flee target from the active needs: the first of seek r, g, b, flee r, g, b.
    fn recall(&self) -> Option<(Channel, bool)> {
        let mut sums = [0i32; 3];
        for (i, (row, need)) in self.memory.iter().zip(&self.needs).enumerate() {
            if !self.active.contains(i) {
                continue;
            }
            let cue = match need.polarity {
                Polarity::Restore => 1,
                Polarity::Avoid => -1,
            };
            for (s, &m) in sums.iter_mut().zip(row) {
                if m {
                    *s += cue;
                }
            }
        }
        let seek = Channel::ALL
            .into_iter()
            .find(|c| sums[c.index()] >= 1)
            .map(|c| (c, true));
        seek.or_else(|| {
            Channel::ALL
                .into_iter()
                .find(|c| sums[c.index()] <= -1)
                .map(|c| (c, false))
        })
    }

    fn being_met(&self, senses: &Senses<'_>) -> bool {
        self.active.iter().any(|i| {
            let in_zone = senses.in_zone.get(i).copied().unwrap_or(false);
            match self.needs.get(i).map(|n| n.polarity) {
                Some(Polarity::Restore) => in_zone,
                Some(Polarity::Avoid) => !in_zone,
                None => false,
            }
        })
    }

    fn forward(&self) -> Motion {
        Motion {
            turn: 0.0,
            forward: self.step,
        }
    }

    fn chromotaxis(&mut self, reading: f64) -> Motion {
        let (next, motion) = match self.taxis {
            Taxis::Forward { last } => {
                if reading >= last {
                    (Taxis::Forward { last: reading }, self.forward())
                } else {
                    (
                        Taxis::Left { reference: last },
                        Motion {
                            turn: self.probe,
                            forward: self.step,
                        },
                    )
                }
            }
            Taxis::Left { reference } => (
                Taxis::BackFromLeft {
                    reference,
                    left: reading,
                },
                Motion {
                    turn: 0.0,
                    forward: -self.step,
                },
            ),
            Taxis::BackFromLeft { reference, left } => (
                Taxis::Right { reference, left },
                Motion {
                    turn: -2.0 * self.probe,
                    forward: self.step,
                },
            ),
            Taxis::Right { reference, left } => {
                let right = reading;
                if right >= left && right >= reference {
                    (Taxis::Forward { last: right }, self.forward())
                } else {
                    let turn = if left >= reference {
                        2.0 * self.probe
                    } else {
                        // Turn about: the original heading + π.
                        self.probe + PI
                    };
                    (
                        Taxis::Return { turn },
                        Motion {
                            turn: 0.0,
                            forward: -self.step,
                        },
                    )
                }
            }
            Taxis::Return { turn } => (
                Taxis::Forward {
                    last: f64::NEG_INFINITY,
                },
                Motion {
                    turn,
                    forward: self.step,
                },
            ),
        };
        self.taxis = next;
        motion
    }

    fn avoid_wall(&self, proximity: &[f64; 8]) -> Option<Motion> {
        // Ahead and the two front diagonals (projected on the heading).
        let front = proximity[0]
            .min(proximity[1] * core::f64::consts::FRAC_1_SQRT_2)
            .min(proximity[7] * core::f64::consts::FRAC_1_SQRT_2);
        if front >= self.wall_margin {
            return None;
        }
        // The nearest reading points along the wall's normal, at α from the heading. Mirror
        // reflection (the published simulation) turns by π + 2α; facing away by π + α.
        let mut nearest = 0;
        for (i, &d) in proximity.iter().enumerate() {
            if d < proximity[nearest] - 1e-9 {
                nearest = i;
            }
        }
        let alpha = PROXIMITY_ANGLES_DEG[nearest].to_radians();
        let turn = match self.wall_turn {
            WallTurn::Reflect => PI + 2.0 * alpha,
            WallTurn::FaceAway => PI + alpha,
        };
        Some(Motion {
            turn: crate::world::wrap_angle(turn),
            forward: self.step,
        })
    }
}

impl<D: DecisionMaker> Brain for ReferenceBrain<D> {
    fn tick(&mut self, senses: &Senses<'_>, _now: f64) -> Result<Act, BrainError> {
        if self.learning && senses.new_period {
            self.learn(senses);
        }
        for ((b, (need, mapping)), &v) in self
            .buf
            .iter_mut()
            .zip(self.needs.iter().zip(&self.mappings))
            .zip(senses.internals)
        {
            *b = Self::input(self.inputs, need, mapping, v)
                .map_err(|e| BrainError(format!("urgency of {}: {e}", need.name)))?;
        }
        for _ in 0..self.cdm_steps {
            self.active = self
                .dm
                .step(&self.buf, self.cdm_dt)
                .map_err(|e| BrainError(format!("{e:?}")))?;
        }
        let target = self.recall();
        if target != self.target {
            self.target = target;
            self.taxis = Taxis::Forward {
                last: f64::NEG_INFINITY,
            };
        }
        let behaviour = match target {
            Some((c, true)) => Behaviour::Seek(c),
            Some((c, false)) => Behaviour::Flee(c),
            None => Behaviour::Wander,
        };
        if self.dwell_left > 0 || self.being_met(senses) {
            if self.dwell_left == 0 {
                self.dwell_left = self.dwell_ticks;
            }
            self.dwell_left = self.dwell_left.saturating_sub(1);
            self.taxis = Taxis::Forward {
                last: f64::NEG_INFINITY,
            };
            return Ok(Act {
                motion: Motion::default(),
                behaviour: Behaviour::Dwell,
                active: self.active,
            });
        }
        let motion = if let Some(m) = self.avoid_wall(&senses.proximity) {
            self.taxis = Taxis::Forward {
                last: f64::NEG_INFINITY,
            };
            m
        } else {
            match target {
                Some((c, seek)) => {
                    let r = senses.rgb[c.index()];
                    self.chromotaxis(if seek { r } else { -r })
                }
                None => self.forward(),
            }
        };
        Ok(Act {
            motion,
            behaviour,
            active: self.active,
        })
    }

    fn memory(&self) -> Vec<[bool; 3]> {
        self.memory.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brain::test_senses as senses;

    #[test]
    fn threshold_and_fixed_truth_tables() {
        let dt = Duration::from_millis(225);
        let mut t = ThresholdDm::new(2);
        assert_eq!(t.step(&[0.0, 0.0], dt).unwrap(), NeedSet::EMPTY);
        assert_eq!(t.step(&[0.1, 0.0], dt).unwrap(), NeedSet::from_bits(1));
        assert_eq!(t.step(&[0.1, 2.0], dt).unwrap(), NeedSet::from_bits(3));
        assert!(t.step(&[0.1], dt).is_err());
        assert!(t.step(&[f32::NAN, 0.0], dt).is_err());
        let mut f = FixedDm::new(2, NeedSet::from_bits(2));
        assert_eq!(f.step(&[9.0, 0.0], dt).unwrap(), NeedSet::from_bits(2));
    }

    #[test]
    fn low_charge_seeks_blue_then_dwells_in_the_zone() {
        let c = Config::homeostasis();
        let mut b = ReferenceBrain::new(&c, ThresholdDm::new(2), Inputs::ThresholdMargin, false);
        // Warm enough (25 > 20), charge low (2 < 2.5): seek blue.
        let act = b
            .tick(&senses([0.0, 0.0, 5.0], &[25.0, 2.0], &[false, false]), 0.0)
            .unwrap();
        assert_eq!(act.behaviour, Behaviour::Seek(Channel::Blue));
        assert_eq!(act.active, NeedSet::from_bits(2));
        assert_eq!(act.motion.forward, 5.0);
        // In the charging zone: stop for 10 ticks.
        for _ in 0..10 {
            let act = b
                .tick(&senses([0.0, 0.0, 50.0], &[25.0, 2.0], &[false, true]), 0.0)
                .unwrap();
            assert_eq!(
                (act.behaviour, act.motion),
                (Behaviour::Dwell, Motion::default())
            );
        }
    }

    #[test]
    fn conflict_cues_cancel_and_walls_reflect() {
        let c = Config::conflict();
        let mut b = ReferenceBrain::new(&c, ThresholdDm::new(2), Inputs::ThresholdMargin, false);
        // Hot (30 > 25) and low charge (2 < 2.5): charge seeks red, heat flees red: cancel.
        let act = b
            .tick(&senses([15.0, 0.0, 0.0], &[30.0, 2.0], &[true, false]), 0.0)
            .unwrap();
        assert_eq!(act.active, NeedSet::from_bits(3));
        assert_eq!(act.behaviour, Behaviour::Wander);
        // A wall dead ahead: turn about (mirror at normal incidence).
        let mut s = senses([0.0; 3], &[10.0, 5.0], &[false, false]);
        s.proximity[0] = 4.0;
        let act = b.tick(&s, 0.0).unwrap();
        assert!((act.motion.turn.abs() - PI).abs() < 1e-9);
        // A wall front-left at 45°: turn right by 90°.
        let mut s = senses([0.0; 3], &[10.0, 5.0], &[false, false]);
        s.proximity[1] = 5.0;
        let act = b.tick(&s, 0.0).unwrap();
        assert!(
            (act.motion.turn + PI / 2.0).abs() < 1e-9,
            "{}",
            act.motion.turn
        );
    }

    #[test]
    fn learning_associates_rising_need_with_bright_colour() {
        let c = Config::homeostasis();
        let dm = FixedDm::new(2, NeedSet::EMPTY);
        let mut b = ReferenceBrain::new(&c, dm, Inputs::Urgency, true);
        assert_eq!(b.memory(), vec![[false; 3]; 2]);
        let mut s = senses([0.0, 0.0, 80.0], &[10.0, 5.7], &[false, true]);
        s.new_period = true;
        b.tick(&s, 2.25).unwrap();
        assert_eq!(b.memory(), vec![[false; 3], [false, false, true]]);
    }
}
