//! The published model: the authors' published simulation, mechanism by mechanism.
//!
//! One module per part of the published loop, each mechanism findable in one place:
//! [`mechanisms`] (the switches), [`light`] (sensing and integer light, mechanisms 1–2),
//! [`body`] (the robot's pose, logo headings and the soft wall box, mechanism 8),
//! [`internals`] (start values, calibration, the update cadence and failure checks,
//! mechanisms 3–5 and 11), [`tick`] (the robot's tick, the in-tick probing and both
//! threshold arms, mechanisms 6–7 and 9–10, and the flock's update order, mechanism 14) and
//! [`run`] (the loop, the start pose and the clock, mechanisms 3, 12–13).

pub mod body;
pub mod internals;
pub mod light;
pub mod mechanisms;
pub mod params;
pub mod run;
pub mod tick;

pub use mechanisms::Mechanisms;

use crate::config::Config;
use crate::error::{SimError, SimErrorKind};
use crate::models::{Arm, Recording, RunResult};

/// The arms the published simulation has: the paper's two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperArm {
    /// [`Arm::Cdm`].
    Cdm,
    /// [`Arm::Threshold`].
    Threshold,
}

impl PaperArm {
    /// The published arm of `arm`, if it has one.
    pub const fn of(arm: Arm) -> Option<PaperArm> {
        match arm {
            Arm::Cdm => Some(PaperArm::Cdm),
            Arm::Threshold => Some(PaperArm::Threshold),
            Arm::Ensemble | Arm::EnsembleMajority | Arm::Wta => None,
        }
    }
}

/// The cap (loops) and the seconds per loop of the published model under `config` (0 loops
/// for a configuration it cannot run).
pub fn cap_and_tick(config: &Config) -> (u64, f64) {
    params::Params::new(config).map_or((0, mechanisms::LOOP_SECONDS), |p| {
        (p.cap_loops, p.loop_seconds)
    })
}

/// Runs one replicate of `arm` in the published model ([`run::run`]).
///
/// # Errors
/// A configuration the published model cannot run, or an arm it does not have (the paper's
/// two only).
pub fn run_arm(
    config: &Config,
    arm: Arm,
    seed: u64,
    record: impl Into<Recording>,
) -> Result<RunResult, SimError> {
    let arm = PaperArm::of(arm).ok_or_else(|| {
        SimError::new(
            SimErrorKind::Config,
            format!(
                "the published model has the paper's arms cdm and threshold only, not {}",
                arm.name()
            ),
        )
    })?;
    run::run(config, arm, seed, record)
}
