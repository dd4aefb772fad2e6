//! The experiments: `training`, `homeostasis`, `conflict`, `traversal` and `ablation`, one
//! module each, and the `sweep` of a comparison over a grid of configurations ([`sweep`]).
//!
//! Replicate `i` of an experiment with seed `s` uses the replicate seed
//! [`replicate_seed`](crate::seed::replicate_seed)`(s, i)`, shared by both arms: paired
//! replicates start from the same pose (unless the published model's start-pose mechanism
//! unpairs them). Replicates run in parallel on a rayon pool of `jobs` threads and are
//! collected in replicate order, so the results do not depend on `jobs`.

pub mod ablation;
pub mod comparison;
pub mod faults;
pub mod relocation;
pub mod sharing;
pub mod sweep;
pub mod training;
pub mod traversal;

use serde::Serialize;

use crate::config::{Config, Setup};
use crate::error::{SimError, SimErrorKind};
use crate::models::{Arm, Cause, Recording, RunResult};

pub use ablation::Ablation;
pub use comparison::{Comparison, Row};
pub use training::Training;
pub use traversal::Traversal;

/// The experiments the simulator runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Experiment {
    /// Online learning in the homeostasis arena: does the robot learn charge→blue and
    /// warmth→red? The robot roams for the whole cap with failures ignored (training is not
    /// a survival test; the paper's robot was taken out after roaming both lamps).
    Training,
    /// CDM vs threshold in the homeostasis setup.
    Homeostasis,
    /// CDM vs threshold in the conflict setup.
    Conflict,
    /// CDM vs threshold in the three-need setup ([`Config::triad`]; intended model).
    Triad,
    /// Time to reach each lamp from the other one (the paper's appendix figure).
    Traversal,
    /// The published model with each of its mechanisms switched off alone, in a setup.
    Ablation(Setup),
    /// Both arms under each kind of sensor fault at growing sizes (intended model), in the
    /// homeostasis setup unless given a configuration.
    Faults,
    /// The charger moves under a lamp of another colour; both arms with a memory that never
    /// forgets and with forgetting a stale association under each rule (intended model,
    /// homeostasis setup unless given a configuration).
    Relocation,
    /// Several untrained robots in one arena learning online, with and without sharing
    /// their internal images ([`sharing`]).
    Sharing,
}

impl Experiment {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            Experiment::Training => "training",
            Experiment::Homeostasis => "homeostasis",
            Experiment::Conflict => "conflict",
            Experiment::Triad => "triad",
            Experiment::Traversal => "traversal",
            Experiment::Ablation(_) => "ablation",
            Experiment::Faults => "faults",
            Experiment::Relocation => "relocation",
            Experiment::Sharing => "sharing",
        }
    }

    /// The setup whose preset the experiment uses unless given a configuration.
    pub const fn setup(self) -> Setup {
        match self {
            Experiment::Conflict => Setup::Conflict,
            Experiment::Triad => Setup::Triad,
            Experiment::Ablation(s) => s,
            _ => Setup::Homeostasis,
        }
    }

    /// Whether it is a comparison of arms (`homeostasis`, `conflict`, `triad`).
    pub const fn is_comparison(self) -> bool {
        matches!(
            self,
            Experiment::Homeostasis | Experiment::Conflict | Experiment::Triad
        )
    }

    /// The default number of replicates per arm (the paper's: 25 homeostasis, 26 conflict;
    /// 25 triad).
    pub const fn default_replicates(self) -> usize {
        match self {
            Experiment::Homeostasis | Experiment::Triad => 25,
            Experiment::Conflict => 26,
            Experiment::Training => 10,
            Experiment::Traversal => 50,
            Experiment::Ablation(_) => 200,
            Experiment::Faults | Experiment::Relocation => 100,
            Experiment::Sharing => 100,
        }
    }
}

/// Which world-and-robot model a comparison runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Model {
    /// The model as the paper intends it ([`crate::models::intended`]).
    Intended,
    /// The authors' published simulation ([`crate::models::published`]).
    Published,
}

impl Model {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            Model::Intended => "intended",
            Model::Published => "published",
        }
    }
}

/// Which models a comparison runs: one, or both side by side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Models {
    /// Only the intended model.
    Intended,
    /// Only the published model.
    Published,
    /// Both, published first (the default).
    #[default]
    Both,
}

impl Models {
    /// The models to run, in report order.
    pub fn list(self) -> &'static [Model] {
        match self {
            Models::Intended => &[Model::Intended],
            Models::Published => &[Model::Published],
            Models::Both => &[Model::Published, Model::Intended],
        }
    }
}

/// Options of an experiment run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Replicates per arm (at least 1).
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Configuration; `None` takes the experiment's preset.
    pub config: Option<Config>,
    /// Which models `homeostasis` and `conflict` run.
    pub models: Models,
    /// Replicates per arm replayed on the replay page (the first ones; 0: no replay
    /// page), at most [`MAX_REPLAYS`].
    pub replays: usize,
    /// Arms of a comparison beside the paper's two, which always run
    /// ([`comparison::arm_list`]); empty or [`Arm::ALL`] for the paper's comparison.
    pub arms: Vec<Arm>,
}

/// The most replicates per arm an experiment replays (`--replay-replicates`).
pub const MAX_REPLAYS: usize = 10;

/// The default number of replicates per arm replayed (`--replay-replicates`).
pub const DEFAULT_REPLAYS: usize = 2;

/// One replayed run: the first [`Options::replays`] replicates of each arm.
#[derive(Debug, Clone)]
pub struct Replayed {
    /// The arm (`cdm`, `threshold`; traversal: the need sought; training: `cdm`).
    pub arm: String,
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed.
    pub seed: u64,
    /// The run, its trace, timeline and replay recorded.
    pub run: RunResult,
}

/// What replicate `i` records when the first `replays` are replayed and replicate 0 is
/// plotted.
pub fn recording(i: usize, replays: usize) -> Recording {
    if i < replays {
        Recording::Replay
    } else if i == 0 {
        Recording::Plots
    } else {
        Recording::Off
    }
}

/// Replicate `i`'s run recorded as [`recording`] said, split into the plots' copy (for
/// replicate 0, without the replay frames) and the replayed run (for `i < replays`).
pub(crate) fn split_recorded(
    i: usize,
    replays: usize,
    mut r: RunResult,
) -> (Option<RunResult>, Option<RunResult>) {
    match (i == 0, i < replays) {
        (true, false) => (Some(r), None),
        (true, true) => {
            let replay = r.replay.take();
            let plotted = r.clone();
            r.replay = replay;
            (Some(plotted), Some(r))
        }
        (false, true) => (None, Some(r)),
        (false, false) => (None, None),
    }
}

/// The outcome of an experiment.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// `homeostasis` or `conflict`: one comparison per model, in report order.
    Comparison(Vec<Comparison>),
    /// `training`.
    Training(Box<Training>),
    /// `traversal`.
    Traversal(Box<Traversal>),
    /// `ablation`.
    Ablation(Box<Ablation>),
    /// `faults`.
    Faults(Box<faults::Faults>),
    /// `relocation`.
    Relocation(Box<relocation::Relocation>),
    /// `sharing`.
    Sharing(Box<sharing::SharingOutcome>),
}

/// The name of a run's end in the result tables: `survived` or the failing need's name.
pub fn cause_name(config: &Config, cause: Cause) -> String {
    match cause {
        Cause::Survived => "survived".into(),
        Cause::Failed(i) => config
            .needs
            .get(i)
            .map_or_else(|| format!("need {i}"), |n| n.name.clone()),
    }
}

fn pool(jobs: usize) -> Result<rayon::ThreadPool, SimError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| {
            SimError::new(
                SimErrorKind::Invalid,
                format!("cannot start {jobs} threads: {e}"),
            )
        })
}

fn check_options(opts: &Options) -> Result<(), SimError> {
    if opts.replicates == 0 {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            "--replicates must be at least 1",
        ));
    }
    if opts.replicates > 1_000_000 {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            "--replicates must be at most 1000000",
        ));
    }
    if opts.replays > MAX_REPLAYS {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            format!("--replay-replicates must be at most {MAX_REPLAYS}"),
        ));
    }
    if opts.jobs == 0 || opts.jobs > 1024 {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            "--jobs must lie between 1 and 1024",
        ));
    }
    Ok(())
}

/// Runs `experiment`; `progress` is called once per finished replicate (from worker
/// threads).
///
/// # Errors
/// Bad options or configuration, a controller error, or statistics on degenerate data.
pub fn run_experiment(
    experiment: Experiment,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    check_options(opts)?;
    let config = match &opts.config {
        Some(c) => {
            c.validate()?;
            c.clone()
        }
        None => Config::preset(experiment.setup()),
    };
    check_setup(experiment, &config)?;
    check_swarm(experiment, &config)?;
    check_work(experiment, opts, &config)?;
    let pool = pool(opts.jobs)?;
    pool.install(|| match experiment {
        Experiment::Homeostasis | Experiment::Conflict | Experiment::Triad => opts
            .models
            .list()
            .iter()
            .map(|&m| comparison::compare(m, experiment.name(), config.clone(), opts, progress))
            .collect::<Result<Vec<_>, _>>()
            .map(Outcome::Comparison),
        Experiment::Training => training::training(config, opts, progress),
        Experiment::Traversal => traversal::traversal(config, opts, progress),
        Experiment::Ablation(_) => ablation::ablation(config, opts, progress),
        Experiment::Faults => faults::faults(config, opts, progress),
        Experiment::Relocation => relocation::relocation(config, opts, progress),
        Experiment::Sharing => sharing::sharing(config, opts, progress),
    })
}

/// The CDM steps an experiment takes at most under `config`: its runs, each bounded by
/// [`Config::cdm_steps_per_run`] (intended model) or [`Config::published_cdm_steps_per_run`]
/// (published model).
pub fn total_cdm_steps(experiment: Experiment, opts: &Options, config: &Config) -> u128 {
    let replicates = opts.replicates as u128;
    let intended = u128::from(config.cdm_steps_per_run());
    let published = u128::from(config.published_cdm_steps_per_run());
    match experiment {
        Experiment::Training => replicates * intended,
        Experiment::Traversal => replicates * config.lamps.len() as u128 * intended,
        Experiment::Ablation(_) => replicates * 2 * ablation::rows() as u128 * published,
        Experiment::Faults => faults::runs(opts.replicates) as u128 * intended,
        Experiment::Relocation => 6 * replicates * intended,
        Experiment::Sharing => {
            let robots = match config.arena.robots {
                0 | 1 => sharing::DEFAULT_ROBOTS,
                n => n,
            };
            let robots = u128::from(robots);
            2 * replicates * robots * intended
        }
        Experiment::Homeostasis | Experiment::Conflict | Experiment::Triad => opts
            .models
            .list()
            .iter()
            .map(|&m| {
                let arms = comparison::arm_list(m, &opts.arms).map_or(2, |a| a.len()) as u128;
                match m {
                    Model::Intended => arms * replicates * intended,
                    Model::Published => arms * replicates * published,
                }
            })
            .sum(),
    }
}

/// Refuses a configuration of another setup than the comparison or ablation it is given to:
/// their outputs are named after the experiment's setup and set beside that setup's paper
/// figures, so `experiment homeostasis` with a conflict configuration would file the conflict
/// runs as homeostasis. (The other experiments run in whatever arena they are given.)
pub(crate) fn check_setup(experiment: Experiment, config: &Config) -> Result<(), SimError> {
    let named = experiment.is_comparison() || matches!(experiment, Experiment::Ablation(_));
    if !named || config.setup == experiment.setup() {
        return Ok(());
    }
    let (wants, has) = (experiment.setup().name(), config.setup.name());
    let fix = match experiment {
        Experiment::Ablation(_) => format!("give --setup {has}"),
        _ => format!("run experiment {has}"),
    };
    Err(SimError::new(
        SimErrorKind::Config,
        format!(
            "{} runs the {wants} setup, but the configuration's setup is {has}: {fix}, or set `setup` in the file",
            match experiment {
                Experiment::Ablation(_) => format!("ablation --setup {wants}"),
                e => format!("experiment {}", e.name()),
            }
        ),
    ))
}

/// Refuses several robots (`arena.robots` > 1) or sharing in an experiment other than
/// `sharing`, whose runs have one robot each and would silently ignore them.
pub(crate) fn check_swarm(experiment: Experiment, config: &Config) -> Result<(), SimError> {
    if experiment == Experiment::Sharing || (config.arena.robots <= 1 && config.sharing.is_none()) {
        return Ok(());
    }
    Err(SimError::new(
        SimErrorKind::Config,
        format!(
            "{} runs one robot: arena.robots (got {}) and sharing go with experiment sharing",
            experiment.name(),
            config.arena.robots
        ),
    ))
}

/// Refuses an experiment that asks for more than
/// [`EXPERIMENT_CDM_STEPS_MAX`](crate::config::limits::EXPERIMENT_CDM_STEPS_MAX) CDM steps.
fn check_work(experiment: Experiment, opts: &Options, config: &Config) -> Result<(), SimError> {
    use crate::config::{limits::EXPERIMENT_CDM_STEPS_MAX, num};
    let total = total_cdm_steps(experiment, opts, config);
    if total <= u128::from(EXPERIMENT_CDM_STEPS_MAX) {
        return Ok(());
    }
    Err(SimError::new(
        SimErrorKind::Config,
        format!(
            "{} asks for {} CDM steps in all ({} runs, from --replicates; each up to timing.cap / tick × timing.cdm_steps_per_tick steps), more than the {} an experiment may take: lower --replicates or timing.cap",
            experiment.name(),
            num(total as f64),
            total_runs(experiment, opts),
            num(EXPERIMENT_CDM_STEPS_MAX as f64)
        ),
    ))
}

/// The number of runs an experiment makes (for a progress bar).
pub fn total_runs(experiment: Experiment, opts: &Options) -> usize {
    let per = match experiment {
        Experiment::Training => 1,
        Experiment::Traversal => opts.config.as_ref().map_or(2, |c| c.lamps.len().max(1)),
        Experiment::Ablation(_) => 2 * ablation::rows(),
        Experiment::Faults => faults::runs(1),
        Experiment::Relocation => 6,
        Experiment::Sharing => 2,
        _ => opts
            .models
            .list()
            .iter()
            .map(|&m| comparison::arm_list(m, &opts.arms).map_or(2, |a| a.len()))
            .sum(),
    };
    per * opts.replicates
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 10, item 3: the work of a whole experiment is bounded too.
    #[test]
    fn an_experiment_asking_too_much_is_refused_before_it_runs() {
        let mut config = Config::conflict();
        config.timing.cap *= 2.0;
        let opts = |replicates| Options {
            replicates,
            seed: 1,
            jobs: 1,
            config: Some(config.clone()),
            models: Models::Intended,
            replays: 0,
            arms: Vec::new(),
        };
        let e = run_experiment(Experiment::Conflict, &opts(1_000_000), &|| {}).unwrap_err();
        assert_eq!(e.kind(), SimErrorKind::Config);
        let m = e.to_string();
        assert!(
            m.contains("--replicates") && m.contains("timing.cap") && m.contains("2e10"),
            "{m}"
        );
        assert_eq!(
            total_cdm_steps(Experiment::Conflict, &opts(10), &config),
            10 * 2 * 7733 * 2
        );
    }

    /// A configuration of another setup is refused by comparisons and the ablation (their
    /// outputs carry the experiment's setup and its paper figures), not by the others.
    #[test]
    fn a_configuration_of_another_setup_is_refused_where_the_setup_names_the_results() {
        let opts = |config: Config| Options {
            replicates: 1,
            seed: 1,
            jobs: 1,
            config: Some(config),
            models: Models::Intended,
            replays: 0,
            arms: Vec::new(),
        };
        let conflict = Config::conflict();
        for (experiment, want) in [
            (
                Experiment::Homeostasis,
                "experiment homeostasis runs the homeostasis setup, but the configuration's setup is conflict: run experiment conflict, or set `setup` in the file",
            ),
            (
                Experiment::Triad,
                "experiment triad runs the triad setup, but the configuration's setup is conflict: run experiment conflict, or set `setup` in the file",
            ),
            (
                Experiment::Ablation(Setup::Homeostasis),
                "ablation --setup homeostasis runs the homeostasis setup, but the configuration's setup is conflict: give --setup conflict, or set `setup` in the file",
            ),
        ] {
            let e = run_experiment(experiment, &opts(conflict.clone()), &|| {}).unwrap_err();
            assert_eq!(e.kind(), SimErrorKind::Config);
            assert!(e.to_string().contains(want), "{e}");
        }
        // Matching setups, and an experiment that runs in any arena, pass the check.
        assert!(check_setup(Experiment::Conflict, &conflict).is_ok());
        assert!(check_setup(Experiment::Ablation(Setup::Conflict), &conflict).is_ok());
        assert!(check_setup(Experiment::Training, &conflict).is_ok());
        assert!(check_setup(Experiment::Relocation, &conflict).is_ok());
    }
}
