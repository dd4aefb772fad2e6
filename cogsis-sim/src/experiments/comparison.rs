//! `homeostasis` and `conflict`: the CDM arm against the threshold arm, in one model.

use rayon::prelude::*;
use serde::Serialize;

use crate::config::{Config, Setup};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::{Model, Options, Replayed, cause_name, recording, split_recorded};
use crate::models::intended::world::World;
use crate::models::{Arm, Recording, RunResult, intended, published};
use crate::seed::replicate_seed;
use crate::stats;

/// The paper's figures for a setup (published simulation): replicates per arm, p and A.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperFigures {
    /// Replicates per arm.
    pub replicates: usize,
    /// Two-sided Mann–Whitney–Wilcoxon p.
    pub p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub a: f64,
}

impl PaperFigures {
    /// The paper's simulated results for `setup` (`None` for a setup the paper did not run).
    pub const fn of(setup: Setup) -> Option<Self> {
        match setup {
            Setup::Homeostasis => Some(PaperFigures {
                replicates: 25,
                p: 0.005,
                a: 0.73,
            }),
            Setup::Conflict => Some(PaperFigures {
                replicates: 26,
                p: 0.002,
                a: 0.74,
            }),
            Setup::Triad => None,
        }
    }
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
    /// Survival, control ticks (the published model: loops).
    pub survival_ticks: u64,
    /// Survival, minutes (capped).
    pub survival_minutes: f64,
    /// `survived` (alive at the cap) or the failing need (`charge`, `temperature`).
    pub cause: String,
    /// Times the published wall rules would have let the robot leave the arena.
    pub escapes: u32,
}

/// One arm's survival times in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmSummary {
    /// Survival per replicate, minutes.
    pub survival_minutes: Vec<f64>,
    /// Survival per replicate, control ticks (the published model: loops).
    pub survival_ticks: Vec<u64>,
    /// Replicates still alive at the cap (censored).
    pub censored: usize,
    /// Wall escapes prevented, summed over the replicates.
    pub escapes: u64,
}

impl ArmSummary {
    /// The median survival, control ticks (loops).
    pub fn median_ticks(&self) -> f64 {
        let t: Vec<f64> = self.survival_ticks.iter().map(|&t| t as f64).collect();
        stats::median(&t)
    }

    fn new(runs: &[&RunResult]) -> Self {
        ArmSummary {
            survival_minutes: runs.iter().map(|r| r.seconds / 60.0).collect(),
            survival_ticks: runs.iter().map(|r| r.ticks).collect(),
            censored: runs.iter().filter(|r| r.censored).count(),
            escapes: runs.iter().map(|r| u64::from(r.escapes)).sum(),
        }
    }
}

/// The arms in `summary.json`: the paper's two always, the others when run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Arms {
    /// The CDM arm.
    pub cdm: ArmSummary,
    /// The threshold arm.
    pub threshold: ArmSummary,
    /// The support-weighted ensemble of flock and threshold, if run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ensemble: Option<ArmSummary>,
    /// The majority ensemble, if run.
    #[serde(rename = "ensemble-majority", skip_serializing_if = "Option::is_none")]
    pub ensemble_majority: Option<ArmSummary>,
    /// The motivation-based winner-take-all, if run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wta: Option<ArmSummary>,
}

impl Arms {
    /// The summary of `arm`, if it was run.
    pub fn get(&self, arm: Arm) -> Option<&ArmSummary> {
        match arm {
            Arm::Cdm => Some(&self.cdm),
            Arm::Threshold => Some(&self.threshold),
            Arm::Ensemble => self.ensemble.as_ref(),
            Arm::EnsembleMajority => self.ensemble_majority.as_ref(),
            Arm::Wta => self.wta.as_ref(),
        }
    }

    /// The arms run, in report order, with their summaries.
    pub fn list(&self) -> Vec<(Arm, &ArmSummary)> {
        Arm::EVERY
            .into_iter()
            .filter_map(|a| self.get(a).map(|s| (a, s)))
            .collect()
    }
}

/// One pair of arms compared, for a comparison of more than the paper's two.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairStats {
    /// The arm whose survival is X in A (the earlier in report order).
    pub x: String,
    /// The other arm.
    pub y: String,
    /// Two-sided Mann–Whitney–Wilcoxon p, uncorrected.
    pub p: f64,
    /// p after Holm's step-down correction over every pair of the comparison
    /// ([`stats::holm`]).
    pub p_holm: f64,
    /// Vargha–Delaney A, the probability that X outlives Y (ties half).
    pub a: f64,
    /// Percentile bootstrap 95 % interval of A.
    pub a_ci95: [f64; 2],
}

/// `summary.json` of `homeostasis` and `conflict` (one per model).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonSummary {
    /// Experiment name.
    pub experiment: String,
    /// `"intended"` or `"published"`.
    pub model: String,
    /// Replicates per arm.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// The cap, minutes.
    pub cap_minutes: f64,
    /// The cap, control ticks.
    pub cap_ticks: u64,
    /// Seconds per control tick (the published model: per loop).
    pub tick_seconds: f64,
    /// Survival per arm.
    pub arms: Arms,
    /// Two-sided Mann–Whitney–Wilcoxon p, CDM vs threshold.
    pub mann_whitney_p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub vargha_delaney_a: f64,
    /// Percentile bootstrap 95 % interval of A (2,000 resamples, seeded by the experiment
    /// seed).
    pub a_ci95: [f64; 2],
    /// The paper's figures for the setup (`null` for a setup the paper did not run).
    pub paper: Option<PaperFigures>,
    /// With more than the paper's two arms: every pair's p (uncorrected and corrected by
    /// Holm's method over all pairs) and A (absent with two arms).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pairs: Vec<PairStats>,
}

/// A comparison's full outcome.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The model it ran.
    pub model: Model,
    /// The configuration used.
    pub config: Config,
    /// `summary.json`.
    pub summary: ComparisonSummary,
    /// `survival.csv`, CDM rows first.
    pub rows: Vec<Row>,
    /// Recorded run of replicate 0, per arm (CDM, threshold).
    pub recorded: Vec<(Arm, RunResult)>,
    /// The replayed runs: the first [`Options::replays`] replicates of each arm, CDM first.
    pub replays: Vec<Replayed>,
    /// Which statistical method gave p.
    pub method: stats::Method,
}

/// The arms a comparison in `model` runs for `--arms` `requested`: the paper's two always
/// (first), the others in report order, each once.
///
/// # Errors
/// The published model asked for an arm it does not have.
pub fn arm_list(model: Model, requested: &[Arm]) -> Result<Vec<Arm>, SimError> {
    let mut arms: Vec<Arm> = Arm::ALL.to_vec();
    for &a in requested {
        if !arms.contains(&a) {
            arms.push(a);
        }
    }
    arms.sort();
    if model == Model::Published
        && let Some(a) = arms.iter().find(|a| !a.in_published())
    {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            format!(
                "the published model has the paper's arms cdm and threshold only, not {} (run --model intended)",
                a.name()
            ),
        ));
    }
    Ok(arms)
}

/// Every pair of the arms run: p, Holm's corrected p over all pairs, A and its interval.
fn pair_stats(arms: &Arms, seed: u64) -> Result<Vec<PairStats>, SimError> {
    let list = arms.list();
    let mut pairs = Vec::new();
    for (i, (xa, x)) in list.iter().enumerate() {
        for (ya, y) in &list[i + 1..] {
            let e = stats::effect(&x.survival_minutes, &y.survival_minutes, seed)?;
            pairs.push(PairStats {
                x: xa.name().into(),
                y: ya.name().into(),
                p: e.mann_whitney.p,
                p_holm: 0.0,
                a: e.a,
                a_ci95: e.a_ci95,
            });
        }
    }
    let p: Vec<f64> = pairs.iter().map(|q| q.p).collect();
    for (q, h) in pairs.iter_mut().zip(stats::holm(&p)) {
        q.p_holm = h;
    }
    Ok(pairs)
}

/// Runs one replicate of `arm` in `model`.
///
/// # Errors
/// A controller error.
pub fn run_replicate(
    model: Model,
    config: &Config,
    world: &World,
    arm: Arm,
    seed: u64,
    record: impl Into<Recording>,
) -> Result<RunResult, SimError> {
    match model {
        Model::Intended => intended::run_arm(config, world, arm, seed, record),
        Model::Published => published::run_arm(config, arm, seed, record),
    }
}

/// Runs `replicates` paired replicates of both arms in `model` and compares them; replicate
/// 0 of each arm is recorded for the plots.
///
/// # Errors
/// A controller error, or statistics on degenerate data.
pub fn compare(
    model: Model,
    experiment: &str,
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Comparison, SimError> {
    compare_with(model, experiment, config, opts, true, progress)
}

/// [`compare`], recording replicate 0 of each arm only if `record` (a sweep draws no
/// paths: its [`Comparison::recorded`] runs then hold no trace).
///
/// # Errors
/// As [`compare`].
pub fn compare_with(
    model: Model,
    experiment: &str,
    config: Config,
    opts: &Options,
    record: bool,
    progress: &(dyn Fn() + Sync),
) -> Result<Comparison, SimError> {
    let world = World::new(&config);
    let n = opts.replicates;
    let arms = arm_list(model, &opts.arms)?;
    let jobs: Vec<(Arm, usize)> = arms
        .iter()
        .flat_map(|&a| (0..n).map(move |i| (a, i)))
        .collect();
    let results: Vec<Result<RunResult, SimError>> = jobs
        .par_iter()
        .map(|&(arm, i)| {
            let seed = replicate_seed(opts.seed, i);
            let rec = if record {
                recording(i, opts.replays)
            } else {
                Recording::Off
            };
            let r = run_replicate(model, &config, &world, arm, seed, rec);
            progress();
            r
        })
        .collect();
    let mut rows = Vec::with_capacity(results.len());
    let mut runs = Vec::with_capacity(results.len());
    for (&(arm, i), r) in jobs.iter().zip(results) {
        let r = r?;
        rows.push(Row {
            arm: arm.name().into(),
            replicate: i,
            seed: replicate_seed(opts.seed, i),
            survival_ticks: r.ticks,
            survival_minutes: r.seconds / 60.0,
            cause: cause_name(&config, r.cause),
            escapes: r.escapes,
        });
        runs.push((arm, i, r));
    }
    let of = |a: Arm| -> Vec<&RunResult> {
        runs.iter()
            .filter(|(arm, _, _)| *arm == a)
            .map(|(_, _, r)| r)
            .collect()
    };
    let summary_of = |a: Arm| arms.contains(&a).then(|| ArmSummary::new(&of(a)));
    let (cdm, thr) = (
        ArmSummary::new(&of(Arm::Cdm)),
        ArmSummary::new(&of(Arm::Threshold)),
    );
    let all = Arms {
        cdm,
        threshold: thr,
        ensemble: summary_of(Arm::Ensemble),
        ensemble_majority: summary_of(Arm::EnsembleMajority),
        wta: summary_of(Arm::Wta),
    };
    let pairs = if arms.len() > 2 {
        pair_stats(&all, opts.seed)?
    } else {
        Vec::new()
    };
    let Arms {
        cdm,
        threshold: thr,
        ..
    } = &all;
    let effect = stats::effect(&cdm.survival_minutes, &thr.survival_minutes, opts.seed)?;
    let (cap_ticks, tick_seconds, cap_seconds) = match model {
        Model::Intended => (
            config.timing.cap_ticks(),
            config.timing.tick(),
            config.timing.cap,
        ),
        Model::Published => {
            let (ticks, tick) = published::cap_and_tick(&config);
            (ticks, tick, ticks as f64 * tick)
        }
    };
    let summary = ComparisonSummary {
        experiment: experiment.into(),
        model: model.name().into(),
        replicates: n,
        seed: opts.seed,
        cap_minutes: cap_seconds / 60.0,
        cap_ticks,
        tick_seconds,
        mann_whitney_p: effect.mann_whitney.p,
        vargha_delaney_a: effect.a,
        a_ci95: effect.a_ci95,
        paper: PaperFigures::of(config.setup),
        pairs,
        arms: all,
    };
    let mut recorded = Vec::new();
    let mut replays = Vec::new();
    for (arm, i, r) in runs {
        let (plotted, replayed) = split_recorded(i, opts.replays, r);
        if let Some(r) = plotted {
            recorded.push((arm, r));
        }
        if let Some(run) = replayed {
            replays.push(Replayed {
                arm: arm.name().into(),
                replicate: i,
                seed: replicate_seed(opts.seed, i),
                run,
            });
        }
    }
    Ok(Comparison {
        model,
        config,
        summary,
        rows,
        recorded,
        replays,
        method: effect.mann_whitney.method,
    })
}
