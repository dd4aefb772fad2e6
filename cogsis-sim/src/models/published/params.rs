//! The published model's parameters for one run: the configuration's values with the
//! published constants laid over them as the mechanism switches say.
//!
//! The published code's own constants (the loop's CDM steps and forward step, the
//! homeostasis start temperature, the calibration baselines) live here, each beside the
//! switch that selects it.

use cogsis_sensors::UrgencyMapping;

use crate::config::{Config, Polarity, Setup};
use crate::error::{SimError, SimErrorKind};
use crate::models::published::mechanisms::{
    Calibration, Clock, LOOP_SECONDS, Mechanisms, Schedule, StartValues,
};

/// The setups the published simulation has: the paper's two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperSetup {
    /// [`Setup::Homeostasis`].
    Homeostasis,
    /// [`Setup::Conflict`].
    Conflict,
}

impl PaperSetup {
    /// The published setup of `setup`, if it has one.
    pub const fn of(setup: Setup) -> Option<PaperSetup> {
        match setup {
            Setup::Homeostasis => Some(PaperSetup::Homeostasis),
            Setup::Conflict => Some(PaperSetup::Conflict),
            Setup::Triad => None,
        }
    }
}

/// CDM steps per loop and forward step (cm) of the published loop (mechanism 3).
pub const fn published_loop(setup: PaperSetup) -> (u32, f64) {
    match setup {
        PaperSetup::Conflict => (2, 5.0),
        PaperSetup::Homeostasis => (5, 7.0),
    }
}

/// The published homeostasis code starts the temperature at 30 (mechanism 4; the paper's
/// table says 10).
pub const PUBLISHED_HOMEOSTASIS_START_TEMPERATURE: f32 = 30.0;

/// The published calibration baselines (mechanism 5), per need of the two-need presets
/// (temperature, charge).
pub const fn published_baselines(setup: PaperSetup) -> [f32; 2] {
    match setup {
        PaperSetup::Conflict => [45.0, 20.0],
        PaperSetup::Homeostasis => [15.0, 5.0],
    }
}

/// The published code probes with branches of 5 cm at 35° (both setups); the configuration's
/// `robot.probe_angle_deg` gives the angle.
pub const BRANCH_LENGTH: f64 = 5.0;

/// The image of the published code has 4 pixels per cm (mechanism 1).
pub const PIXELS_PER_CM: f64 = 4.0;

/// One need as the published model runs it.
#[derive(Debug, Clone, Copy)]
pub struct NeedParams {
    /// Start value.
    pub start: f32,
    /// Added per update in the zone (the decimal value of the configuration's `f32`, as the
    /// published C++ code's `double` literals).
    pub rise: f64,
    /// Subtracted every update (likewise).
    pub fall: f64,
    /// Lower limit.
    pub min: f32,
    /// Upper limit.
    pub max: f32,
    /// Zone channel index (0 red, 1 green, 2 blue).
    pub zone_channel: usize,
    /// The zone: light strictly above this.
    pub zone_threshold: f32,
    /// Restore or avoid.
    pub polarity: Polarity,
    /// The CDM arm's urgency mapping.
    pub urgency: UrgencyMapping,
    /// The threshold arm's control threshold.
    pub control_threshold: Option<f32>,
    /// The configuration's fail point (the intended failure rule).
    pub fail: Option<cogsis_sensors::FailPoint>,
}

/// Everything one published run needs, derived once from the configuration.
#[derive(Debug, Clone)]
pub struct Params {
    /// The setup.
    pub setup: PaperSetup,
    /// The switches.
    pub mechanisms: Mechanisms,
    /// Arena width and height, cm.
    pub arena: [f64; 2],
    /// CDM steps per loop.
    pub cdm_steps: u32,
    /// Forward step, cm (also the unchecked step of the wall rules).
    pub step: f64,
    /// CDM steps between updates of the internal variables.
    pub update_every: u64,
    /// The needs, temperature then charge.
    pub needs: [NeedParams; 2],
    /// Probe angle, degrees.
    pub probe_deg: f64,
    /// Distance of the soft wall box (and of the intended turn-away) from the walls, cm.
    pub wall_margin: f64,
    /// Idle ticks of a dwell.
    pub dwell_ticks: u32,
    /// Start box half-sizes, cm.
    pub start_half: [f64; 2],
    /// Loops until the cap.
    pub cap_loops: u64,
    /// Seconds per loop of the clock.
    pub loop_seconds: f64,
}

/// The `f64` nearest the shortest decimal that reads back as `v` (0.1f32 → 0.1), so that a
/// delta given as 0.1 is the C++ code's `double` 0.1, not 0.100000001490116.
fn decimal(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::from(v))
}

fn bad(msg: String) -> SimError {
    SimError::new(SimErrorKind::Config, msg)
}

impl Params {
    /// The parameters of `config` (a validated configuration of one of the two paper
    /// setups: two needs, temperature then charge).
    ///
    /// # Errors
    /// A configuration the published model cannot run (not two needs).
    pub fn new(config: &Config) -> Result<Self, SimError> {
        let m = config.published;
        let setup = PaperSetup::of(config.setup).ok_or_else(|| {
            bad(format!(
                "the published model runs the paper's two setups (homeostasis, conflict), not {}",
                config.setup.name()
            ))
        })?;
        if !config.robot.forget_rule.is_default() {
            return Err(bad(format!(
                "the published model does not learn, so it has no forgetting rule: robot.forget_rule \"{}\" is the intended model's (leave it out, or run the intended model)",
                config.robot.forget_rule.name()
            )));
        }
        if let Some(n) = config.robot.forget_after_ticks {
            return Err(bad(format!(
                "the published model does not learn, so it does not forget: robot.forget_after_ticks {n} is the intended model's (leave it out, or run the intended model)"
            )));
        }
        if config.uses_intended_only() {
            return Err(bad(
                "the published model has no sensor faults, environment events, zones tied to a lamp, several robots or sharing (faults, events, needs[].zone_lamp, arena.robots, sharing): run the intended model".into(),
            ));
        }
        if !config.is_paper_shape() {
            return Err(bad(format!(
                "the published model runs the paper's two needs and its channels red, green, blue; the config has {} needs and the channels {}",
                config.needs.len(),
                config.channels.join(", ")
            )));
        }
        let [t, c] = config.needs.as_slice() else {
            return Err(bad(format!(
                "the published model runs the paper's two needs (temperature, charge); needs holds {}",
                config.needs.len()
            )));
        };
        let (cdm_steps, step) = if m.schedule == Schedule::Loops {
            published_loop(setup)
        } else {
            (config.timing.cdm_steps_per_tick, config.robot.step)
        };
        let update_every = if m.schedule == Schedule::Loops {
            10
        } else {
            u64::from(config.timing.cdm_steps_per_tick)
                * u64::from(config.timing.ticks_per_sensor_period)
        };
        let baselines = published_baselines(setup);
        let need = |n: &crate::config::Need, i: usize| {
            let urgency = match (m.calibration, n.polarity) {
                (Calibration::Reference, _) => n.urgency_mapping(),
                (Calibration::Published, Polarity::Restore) => UrgencyMapping::Deficit {
                    baseline: baselines[i],
                },
                (Calibration::Published, Polarity::Avoid) => UrgencyMapping::Excess {
                    baseline: baselines[i],
                },
            };
            NeedParams {
                start: n.start,
                rise: decimal(n.rise),
                fall: decimal(n.fall),
                min: n.min,
                max: n.max,
                zone_channel: n.zone(&config.channels).channel,
                zone_threshold: n.zone_threshold,
                polarity: n.polarity,
                urgency,
                control_threshold: n.control_threshold,
                fail: n.fail,
            }
        };
        let mut needs = [need(t, 0), need(c, 1)];
        if m.start_values == StartValues::Published && setup == PaperSetup::Homeostasis {
            needs[0].start = PUBLISHED_HOMEOSTASIS_START_TEMPERATURE;
        }
        let (cap_loops, loop_seconds) = match m.clock {
            Clock::Loops => (m.cap_loops, LOOP_SECONDS),
            Clock::Simulated => {
                let loop_seconds = config.timing.cdm_step * f64::from(cdm_steps);
                let cap = if loop_seconds > 0.0 {
                    (config.timing.cap / loop_seconds + 1e-9).floor() as u64
                } else {
                    0
                };
                (cap, loop_seconds)
            }
        };
        Ok(Params {
            setup,
            mechanisms: m,
            arena: [config.arena.width, config.arena.height],
            cdm_steps,
            step,
            update_every: update_every.max(1),
            needs,
            probe_deg: config.robot.probe_angle_deg,
            wall_margin: config.robot.wall_margin,
            dwell_ticks: config.robot.dwell_ticks,
            start_half: [
                config.robot.start_half_width,
                config.robot.start_half_height,
            ],
            cap_loops,
            loop_seconds,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_constants_per_setup() {
        let h = Params::new(&Config::homeostasis()).unwrap();
        assert_eq!((h.cdm_steps, h.step, h.update_every), (5, 7.0, 10));
        assert_eq!(h.needs[0].start, 30.0);
        assert!(
            matches!(h.needs[0].urgency, UrgencyMapping::Deficit { baseline } if baseline == 15.0)
        );
        assert!(
            matches!(h.needs[1].urgency, UrgencyMapping::Deficit { baseline } if baseline == 5.0)
        );
        assert_eq!(h.needs[1].fall, 0.1);
        assert_eq!((h.cap_loops, h.loop_seconds), (20_000, 0.45));
        let c = Params::new(&Config::conflict()).unwrap();
        assert_eq!((c.cdm_steps, c.step), (2, 5.0));
        assert_eq!(c.needs[0].start, 10.0);
        assert!(
            matches!(c.needs[0].urgency, UrgencyMapping::Excess { baseline } if baseline == 45.0)
        );
        let mut off = Config::homeostasis();
        off.published = Mechanisms::INTENDED;
        let o = Params::new(&off).unwrap();
        assert_eq!((o.cdm_steps, o.step, o.update_every), (2, 5.0, 10));
        assert_eq!(o.needs[0].start, 10.0);
        assert!(
            matches!(o.needs[0].urgency, UrgencyMapping::Deficit { baseline } if baseline == 45.0)
        );
        // 29 minutes of 0.45 s ticks.
        assert_eq!((o.cap_loops, o.loop_seconds), (3866, 0.45));
        let mut one = Config::conflict();
        one.needs.pop();
        assert!(Params::new(&one).is_err());
    }

    /// Forgetting is the intended model's (the published model does not learn): a delay or
    /// a rule other than the default is refused by name, not ignored.
    #[test]
    fn forgetting_is_refused() {
        let mut c = Config::homeostasis();
        assert!(Params::new(&c).is_ok());
        c.robot.forget_after_ticks = Some(40);
        let e = Params::new(&c).unwrap_err().to_string();
        assert!(
            e.contains("robot.forget_after_ticks 40") && e.contains("intended model"),
            "{e}"
        );
        c.robot.forget_rule = crate::config::ForgetRule::Sought;
        let e = Params::new(&c).unwrap_err().to_string();
        assert!(
            e.contains("robot.forget_rule \"sought\"") && e.contains("intended model"),
            "{e}"
        );
    }
}
