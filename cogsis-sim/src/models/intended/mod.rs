//! The intended model: the arena, lamps and robot as the paper describes them, with
//! `cogsis-control`'s [`CogsisController`](cogsis_control::CogsisController) driving the
//! robot through the [`brain::Brain`] seam, stepped on the simulated time base by [`run`](mod@run).

pub mod brain;
pub mod cogsis;
pub mod faults;
pub mod fixed;
pub mod mapped;
pub mod run;
pub mod swarm;
pub mod world;

use crate::config::Config;
use crate::error::SimError;
use crate::models::{Arm, Recording, RunResult};
use crate::seed::flock_seed;
use run::{RunSpec, run, start_pose};
use world::World;

/// Runs one replicate of `arm` in the intended model, with `cogsis-control`'s controller:
/// the CDM arm decides with the reference flock (its start seeded by [`flock_seed`]), the
/// threshold arm with the paper's thresholds. With `record` ([`Recording::Plots`], or
/// `true`) the run keeps its trace and timeline for the plots; with [`Recording::Replay`]
/// also its replay frames.
///
/// # Errors
/// A controller error.
pub fn run_arm(
    config: &Config,
    world: &World,
    arm: Arm,
    seed: u64,
    record: impl Into<Recording>,
) -> Result<RunResult, SimError> {
    let record = record.into();
    let pose = start_pose(config, seed);
    let spec = RunSpec {
        record: record != Recording::Off,
        replay: record == Recording::Replay,
        fault_seed: seed,
        ..RunSpec::default()
    };
    let decider = match arm {
        Arm::Cdm => cogsis::Decider::Cdm {
            flock_seed: flock_seed(seed),
        },
        Arm::Threshold => cogsis::Decider::Threshold,
        Arm::Ensemble => cogsis::Decider::Ensemble {
            flock_seed: flock_seed(seed),
            rule: cogsis_control::Combine::Weighted { threshold: 0.5 },
        },
        Arm::EnsembleMajority => cogsis::Decider::Ensemble {
            flock_seed: flock_seed(seed),
            rule: cogsis_control::Combine::Majority,
        },
        Arm::Wta => cogsis::Decider::Wta,
    };
    let mut b = cogsis::brain(config, decider, cogsis::Learning::Off)?;
    Ok(run(config, world, &mut *b, pose, spec)?)
}
