//! The paper's experiments: `training`, `homeostasis`, `conflict` and `traversal`.
//!
//! Replicate `i` of an experiment with seed `s` uses the replicate seed
//! `mix(s ⊕ mix(i))` (SplitMix64), shared by both arms: paired replicates start from the same
//! pose. Replicates run in parallel on a rayon pool of `jobs` threads and are collected in
//! replicate order, so the results do not depend on `jobs`.

use core::fmt;

use cogsis_cdm::NeedSet;
use rayon::prelude::*;
use serde::Serialize;

use crate::brain::BrainError;
use crate::cogsis::{self, CogsisBrain};
use crate::config::{Channel, Config, ConfigError, Polarity, Setup, channel_name};
use crate::reference::{FixedDm, Inputs, ReferenceBrain, ThresholdDm};
use crate::run::{RunResult, RunSpec, mix, run, start_pose, unit};
use crate::stats::{self, Bootstrap, StatsError};
use crate::world::{Cause, Pose, World};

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
    /// Time to reach each lamp from the other one (the paper's appendix figure).
    Traversal,
}

impl Experiment {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            Experiment::Training => "training",
            Experiment::Homeostasis => "homeostasis",
            Experiment::Conflict => "conflict",
            Experiment::Traversal => "traversal",
        }
    }

    /// The setup whose preset the experiment uses unless given a configuration.
    pub const fn setup(self) -> Setup {
        match self {
            Experiment::Conflict => Setup::Conflict,
            _ => Setup::Homeostasis,
        }
    }

    /// The default number of replicates per arm (the paper's: 25 homeostasis, 26 conflict).
    pub const fn default_replicates(self) -> usize {
        match self {
            Experiment::Homeostasis => 25,
            Experiment::Conflict => 26,
            Experiment::Training => 10,
            Experiment::Traversal => 50,
        }
    }
}

/// The two arms of a comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Arm {
    /// The flocking CDM decides.
    Cdm,
    /// The paper's fixed thresholds decide.
    Threshold,
}

impl Arm {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            Arm::Cdm => "cdm",
            Arm::Threshold => "threshold",
        }
    }
}

/// What went wrong running an experiment.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SimErrorKind {
    /// A bad configuration.
    Config,
    /// A bad option (replicates, jobs, …).
    Invalid,
    /// The controller failed.
    Controller,
    /// The statistics could not be computed.
    Stats,
    /// A file could not be written.
    Io,
}

/// An error of the simulator: its kind and a one-line message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SimError {
    kind: SimErrorKind,
    message: String,
}

impl SimError {
    /// An error of `kind` with `message`.
    pub fn new(kind: SimErrorKind, message: impl Into<String>) -> Self {
        SimError {
            kind,
            message: message.into(),
        }
    }

    /// The kind of error.
    pub fn kind(&self) -> SimErrorKind {
        self.kind.clone()
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SimError {}

impl From<ConfigError> for SimError {
    fn from(e: ConfigError) -> Self {
        SimError::new(SimErrorKind::Config, e.to_string())
    }
}

impl From<BrainError> for SimError {
    fn from(e: BrainError) -> Self {
        SimError::new(SimErrorKind::Controller, e.to_string())
    }
}

impl From<StatsError> for SimError {
    fn from(e: StatsError) -> Self {
        SimError::new(SimErrorKind::Stats, format!("statistics: {e}"))
    }
}

/// Which controller runs the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// `cogsis-control`'s [`CogsisController`](cogsis_control::CogsisController) (the
    /// default): the crates under test.
    #[default]
    Cogsis,
    /// The simulator's own transcription of the published simulation's loop
    /// ([`ReferenceBrain`]): an independent implementation for comparison, which senses walls
    /// through its eight proximity readings and learns with a simpler rule.
    Reference,
}

impl ControllerKind {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            ControllerKind::Cogsis => "cogsis",
            ControllerKind::Reference => "reference",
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
    /// The controller.
    pub controller: ControllerKind,
}

/// One replicate's row of `survival.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Arm name.
    pub arm: String,
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed.
    pub seed: u64,
    /// Survival, minutes (capped).
    pub survival_minutes: f64,
    /// `survived` or the failing need (`charge`, `temperature`).
    pub cause: String,
}

/// One arm's survival times in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmSummary {
    /// Survival per replicate, minutes.
    pub survival_minutes: Vec<f64>,
}

/// Both arms in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Arms {
    /// The CDM arm.
    pub cdm: ArmSummary,
    /// The threshold arm.
    pub threshold: ArmSummary,
}

/// `summary.json` of `homeostasis` and `conflict`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonSummary {
    /// Experiment name.
    pub experiment: String,
    /// Replicates per arm.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// The cap, minutes.
    pub cap_minutes: f64,
    /// Survival per arm.
    pub arms: Arms,
    /// Two-sided Mann–Whitney–Wilcoxon p, CDM vs threshold.
    pub mann_whitney_p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub vargha_delaney_a: f64,
    /// Percentile bootstrap 95 % interval of A (2,000 resamples, seeded by the experiment
    /// seed).
    pub a_ci95: [f64; 2],
}

/// A comparison's full outcome.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The configuration used.
    pub config: Config,
    /// `summary.json`.
    pub summary: ComparisonSummary,
    /// `survival.csv`, CDM rows first.
    pub rows: Vec<Row>,
    /// Recorded run of replicate 0, per arm (CDM, threshold).
    pub recorded: Vec<(Arm, RunResult)>,
    /// Which statistical method gave p.
    pub method: stats::Method,
}

/// `summary.json` of `training`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainingSummary {
    /// `"training"`.
    pub experiment: String,
    /// Replicates.
    pub replicates: usize,
    /// The learned internal image per replicate, in the paper's layout: rows charge,
    /// temperature (the config's needs in reverse order for the two-need presets), columns
    /// red, green, blue, entries 0/1.
    pub learned: Vec<Vec<[u8; 3]>>,
    /// The expected image in the same layout.
    pub expected: Vec<[u8; 3]>,
    /// Share of replicates whose final image equals the expected one.
    pub success_rate: f64,
}

/// One training replicate's row of `training.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainingRow {
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed.
    pub seed: u64,
    /// Whether the final image equals the expected one.
    pub learned: bool,
    /// When the image first equalled the expected one, minutes (empty if never).
    pub learned_minutes: Option<f64>,
}

/// A training outcome.
#[derive(Debug, Clone)]
pub struct Training {
    /// The configuration used.
    pub config: Config,
    /// `summary.json`.
    pub summary: TrainingSummary,
    /// `training.csv`.
    pub rows: Vec<TrainingRow>,
    /// Recorded run of replicate 0.
    pub recorded: RunResult,
}

/// One lamp target of the traversal experiment in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraversalArm {
    /// The need whose zone is the goal.
    pub need: String,
    /// The lamp's colour.
    #[serde(with = "crate::config::channel_format")]
    pub channel: Channel,
    /// Seconds to reach the zone per replicate (the cap when not reached).
    pub traversal_seconds: Vec<f64>,
    /// Replicates that reached the zone before the cap.
    pub reached: usize,
    /// Lower quartile, median, upper quartile of `traversal_seconds`.
    pub quartiles: [f64; 3],
}

/// `summary.json` of `traversal`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraversalSummary {
    /// `"traversal"`.
    pub experiment: String,
    /// Replicates per target.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// One entry per target lamp.
    pub targets: Vec<TraversalArm>,
    /// The paper's lab figure: upper quartile of the crossing time, 45 s.
    pub paper_upper_quartile_seconds: f64,
    /// The time the control threshold 2.5 leaves before the battery fails, 54 s.
    pub threshold_budget_seconds: f64,
}

/// A traversal outcome.
#[derive(Debug, Clone)]
pub struct Traversal {
    /// The configuration used.
    pub config: Config,
    /// `summary.json`.
    pub summary: TraversalSummary,
    /// Recorded run of replicate 0 per target.
    pub recorded: Vec<(String, RunResult)>,
}

/// The outcome of an experiment.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// `homeostasis` or `conflict`.
    Comparison(Box<Comparison>),
    /// `training`.
    Training(Box<Training>),
    /// `traversal`.
    Traversal(Box<Traversal>),
}

/// The seed of replicate `i`.
pub fn replicate_seed(seed: u64, i: usize) -> u64 {
    mix(seed ^ mix(i as u64))
}

/// The seed of the CDM flock's start in replicate `seed` (a separate stream from the start
/// pose).
pub fn flock_seed(seed: u64) -> u64 {
    mix(seed ^ 0xC0D5_15F1_0C4E_D00D)
}

/// Runs one replicate of `arm` with the `cogsis-control` controller.
///
/// # Errors
/// A controller error.
pub fn run_arm(
    config: &Config,
    world: &World,
    arm: Arm,
    seed: u64,
    record: bool,
) -> Result<RunResult, SimError> {
    run_arm_with(ControllerKind::Cogsis, config, world, arm, seed, record)
}

/// Runs one replicate of `arm` with the given controller: the CDM arm decides with the
/// reference flock (its start seeded by [`flock_seed`]), the threshold arm with the paper's
/// thresholds.
///
/// # Errors
/// A controller error.
pub fn run_arm_with(
    kind: ControllerKind,
    config: &Config,
    world: &World,
    arm: Arm,
    seed: u64,
    record: bool,
) -> Result<RunResult, SimError> {
    let pose = start_pose(config, seed);
    let spec = RunSpec {
        record,
        ..RunSpec::default()
    };
    let r = match (kind, arm) {
        (ControllerKind::Cogsis, Arm::Cdm) => {
            let dm = cogsis::cdm(flock_seed(seed))?;
            let mut b = CogsisBrain::with_urgencies(config, dm, false)?;
            run(config, world, &mut b, pose, spec)?
        }
        (ControllerKind::Cogsis, Arm::Threshold) => {
            let dm = cogsis::threshold(config)?;
            let mut b = CogsisBrain::with_raw_values(config, dm)?;
            run(config, world, &mut b, pose, spec)?
        }
        (ControllerKind::Reference, Arm::Cdm) => {
            let dm = cogsis::cdm(flock_seed(seed))?;
            let mut b = ReferenceBrain::new(config, dm, Inputs::Urgency, false);
            run(config, world, &mut b, pose, spec)?
        }
        (ControllerKind::Reference, Arm::Threshold) => {
            let dm = ThresholdDm::new(config.needs.len());
            let mut b = ReferenceBrain::new(config, dm, Inputs::ThresholdMargin, false);
            run(config, world, &mut b, pose, spec)?
        }
    };
    Ok(r)
}

fn cause_name(config: &Config, cause: Cause) -> String {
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
    let pool = pool(opts.jobs)?;
    pool.install(|| match experiment {
        Experiment::Homeostasis | Experiment::Conflict => {
            comparison(experiment, config, opts, progress)
        }
        Experiment::Training => training(config, opts, progress),
        Experiment::Traversal => traversal(config, opts, progress),
    })
}

/// The number of arms times replicates an experiment runs (for a progress bar).
pub fn total_runs(experiment: Experiment, opts: &Options) -> usize {
    let per = match experiment {
        Experiment::Training => 1,
        Experiment::Traversal => opts.config.as_ref().map_or(2, |c| c.lamps.len().max(1)),
        _ => 2,
    };
    per * opts.replicates
}

fn comparison(
    experiment: Experiment,
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let world = World::new(&config);
    let n = opts.replicates;
    let jobs: Vec<(Arm, usize)> = [Arm::Cdm, Arm::Threshold]
        .into_iter()
        .flat_map(|a| (0..n).map(move |i| (a, i)))
        .collect();
    let results: Vec<Result<RunResult, SimError>> = jobs
        .par_iter()
        .map(|&(arm, i)| {
            let seed = replicate_seed(opts.seed, i);
            let r = run_arm_with(opts.controller, &config, &world, arm, seed, i == 0);
            progress();
            r
        })
        .collect();
    let mut rows = Vec::with_capacity(results.len());
    let mut recorded = Vec::new();
    let (mut cdm, mut thr) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (&(arm, i), r) in jobs.iter().zip(results) {
        let mut r = r?;
        let minutes = r.seconds / 60.0;
        rows.push(Row {
            arm: arm.name().into(),
            replicate: i,
            seed: replicate_seed(opts.seed, i),
            survival_minutes: minutes,
            cause: cause_name(&config, r.cause),
        });
        match arm {
            Arm::Cdm => cdm.push(minutes),
            Arm::Threshold => thr.push(minutes),
        }
        if i == 0 {
            recorded.push((arm, core::mem::replace(&mut r, empty_result())));
        }
    }
    let mw = stats::mann_whitney(&cdm, &thr)?;
    let a = stats::vargha_delaney_a(&cdm, &thr)?;
    let ci = stats::bootstrap_a(
        &cdm,
        &thr,
        Bootstrap {
            seed: opts.seed,
            ..Bootstrap::default()
        },
    )?;
    let summary = ComparisonSummary {
        experiment: experiment.name().into(),
        replicates: n,
        seed: opts.seed,
        cap_minutes: config.timing.cap / 60.0,
        arms: Arms {
            cdm: ArmSummary {
                survival_minutes: cdm,
            },
            threshold: ArmSummary {
                survival_minutes: thr,
            },
        },
        mann_whitney_p: mw.p,
        vargha_delaney_a: a,
        a_ci95: ci,
    };
    Ok(Outcome::Comparison(Box::new(Comparison {
        config,
        summary,
        rows,
        recorded,
        method: mw.method,
    })))
}

fn empty_result() -> RunResult {
    RunResult {
        seconds: 0.0,
        cause: Cause::Survived,
        reached: false,
        learned_at: None,
        memory: Vec::new(),
        trace: Vec::new(),
        timeline: Vec::new(),
    }
}

/// The paper's layout: rows charge then temperature, i.e. the needs in reverse order.
fn paper_layout(m: &[[bool; 3]]) -> Vec<[u8; 3]> {
    m.iter()
        .rev()
        .map(|r| [u8::from(r[0]), u8::from(r[1]), u8::from(r[2])])
        .collect()
}

fn training(
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let world = World::new(&config);
    let results: Vec<Result<RunResult, SimError>> = (0..opts.replicates)
        .into_par_iter()
        .map(|i| {
            let seed = replicate_seed(opts.seed, i);
            let dm = cogsis::cdm(flock_seed(seed))?;
            let spec = RunSpec {
                record: i == 0,
                learning: true,
                ignore_failures: true,
                ..RunSpec::default()
            };
            let pose = start_pose(&config, seed);
            let r = match opts.controller {
                ControllerKind::Cogsis => {
                    let mut b = CogsisBrain::with_urgencies(&config, dm, true)?;
                    run(&config, &world, &mut b, pose, spec)?
                }
                ControllerKind::Reference => {
                    let mut b = ReferenceBrain::new(&config, dm, Inputs::Urgency, true);
                    run(&config, &world, &mut b, pose, spec)?
                }
            };
            progress();
            Ok(r)
        })
        .collect();
    let mut rows = Vec::new();
    let mut learned = Vec::new();
    let mut recorded = None;
    for (i, r) in results.into_iter().enumerate() {
        let r = r?;
        let ok = r.memory == config.memory;
        learned.push(paper_layout(&r.memory));
        rows.push(TrainingRow {
            replicate: i,
            seed: replicate_seed(opts.seed, i),
            learned: ok,
            learned_minutes: r.learned_at.map(|t| t / 60.0),
        });
        if i == 0 {
            recorded = Some(r);
        }
    }
    let successes = rows.iter().filter(|r| r.learned).count();
    let summary = TrainingSummary {
        experiment: "training".into(),
        replicates: opts.replicates,
        learned,
        expected: paper_layout(&config.memory),
        success_rate: successes as f64 / opts.replicates as f64,
    };
    Ok(Outcome::Training(Box::new(Training {
        config,
        summary,
        rows,
        recorded: recorded.unwrap_or_else(empty_result),
    })))
}

/// Start pose for a traversal towards `target`: uniform in a 30 × 30 cm box centred 30 cm
/// inside the arena from the *other* lamp (its y clamped 20 cm from the walls), random
/// heading.
fn traversal_start(config: &Config, from: [f64; 2], seed: u64) -> Pose {
    let mut rng = <rand_pcg::Pcg64 as rand_core::SeedableRng>::seed_from_u64(mix(seed));
    let (w, h) = (config.arena.width, config.arena.height);
    let cx = if from[0] > w / 2.0 {
        from[0] - 30.0
    } else {
        from[0] + 30.0
    }
    .clamp(0.0, w);
    let cy = from[1].clamp(20.0_f64.min(h / 2.0), (h - 20.0).max(h / 2.0));
    Pose {
        x: (cx + (2.0 * unit(&mut rng) - 1.0) * 15.0).clamp(0.0, w),
        y: (cy + (2.0 * unit(&mut rng) - 1.0) * 15.0).clamp(0.0, h),
        heading: (2.0 * unit(&mut rng) - 1.0) * core::f64::consts::PI,
    }
}

fn traversal(
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    if config.lamps.len() < 2 {
        return Err(SimError::new(
            SimErrorKind::Config,
            "the traversal experiment needs a configuration with at least two lamps (the homeostasis setup)",
        ));
    }
    // Each lamp is a target: the restore need whose zone lies in the lamp's channel; the
    // start is at the previous lamp (cyclically).
    let mut targets = Vec::new();
    for (li, lamp) in config.lamps.iter().enumerate() {
        let need = config
            .needs
            .iter()
            .position(|n| n.zone_channel == lamp.channel && n.polarity == Polarity::Restore)
            .ok_or_else(|| {
                SimError::new(
                    SimErrorKind::Config,
                    format!(
                        "no need to restore has its zone in lamp {li}'s {} light",
                        channel_name(lamp.channel)
                    ),
                )
            })?;
        let from = config.lamps[(li + config.lamps.len() - 1) % config.lamps.len()].position;
        targets.push((need, lamp.channel, from));
    }
    let world = World::new(&config);
    let jobs: Vec<(usize, usize)> = (0..targets.len())
        .flat_map(|t| (0..opts.replicates).map(move |i| (t, i)))
        .collect();
    let results: Vec<Result<RunResult, SimError>> = jobs
        .par_iter()
        .map(|&(t, i)| {
            let (need, _, from) = targets[t];
            let seed = replicate_seed(opts.seed, i);
            let mut set = NeedSet::new();
            set.insert(need);
            let dm = FixedDm::new(config.needs.len(), set);
            let mut b = CogsisBrain::with_urgencies(&config, dm, false)?;
            let spec = RunSpec {
                record: i == 0,
                goal_zone: Some(need),
                learning: false,
                ignore_failures: true,
            };
            let r = run(
                &config,
                &world,
                &mut b,
                traversal_start(&config, from, seed),
                spec,
            )?;
            progress();
            Ok(r)
        })
        .collect();
    let mut per: Vec<(Vec<f64>, usize)> = vec![(Vec::new(), 0); targets.len()];
    let mut recorded = Vec::new();
    for (&(t, i), r) in jobs.iter().zip(results) {
        let r = r?;
        if let Some(p) = per.get_mut(t) {
            p.0.push(r.seconds);
            p.1 += usize::from(r.reached);
        }
        if i == 0 {
            let name = config
                .needs
                .get(targets[t].0)
                .map_or(String::new(), |n| n.name.clone());
            recorded.push((name, r));
        }
    }
    let summary = TraversalSummary {
        experiment: "traversal".into(),
        replicates: opts.replicates,
        seed: opts.seed,
        targets: targets
            .iter()
            .zip(per)
            .map(|(&(need, channel, _), (secs, reached))| TraversalArm {
                need: config
                    .needs
                    .get(need)
                    .map_or(String::new(), |n| n.name.clone()),
                channel,
                quartiles: stats::quartiles(&secs),
                traversal_seconds: secs,
                reached,
            })
            .collect(),
        paper_upper_quartile_seconds: 45.0,
        threshold_budget_seconds: 54.0,
    };
    Ok(Outcome::Traversal(Box::new(Traversal {
        config,
        summary,
        recorded,
    })))
}
