//! `training`: online learning of the internal image in the homeostasis arena.

use rayon::prelude::*;
use serde::Serialize;

use crate::config::Config;
use crate::error::SimError;
use crate::experiments::{Options, Outcome, Replayed, split_recorded};
use crate::models::RunResult;
use crate::models::intended::cogsis;
use crate::models::intended::run::{RunSpec, run, start_pose};
use crate::models::intended::world::World;
use crate::seed::{flock_seed, replicate_seed};

/// `summary.json` of `training`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainingSummary {
    /// `"training"`.
    pub experiment: String,
    /// Replicates.
    pub replicates: usize,
    /// The rows of the images below: the needs in the paper's layout, the configuration's
    /// needs in reverse order (charge, temperature for the two-need presets).
    pub needs: Vec<String>,
    /// The columns: the configuration's channels, in order.
    pub channels: Vec<String>,
    /// The learned internal image per replicate, rows [`needs`](Self::needs), columns
    /// [`channels`](Self::channels), entries 0/1.
    pub learned: Vec<Vec<Vec<u8>>>,
    /// The expected image in the same layout.
    pub expected: Vec<Vec<u8>>,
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
    /// The replayed runs: the first [`Options::replays`] replicates (arm `cdm`).
    pub replays: Vec<Replayed>,
}

pub(crate) fn training(
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let world = World::new(&config);
    let results: Vec<Result<RunResult, SimError>> = (0..opts.replicates)
        .into_par_iter()
        .map(|i| {
            let seed = replicate_seed(opts.seed, i);
            let spec = RunSpec {
                record: i == 0 || i < opts.replays,
                replay: i < opts.replays,
                learning: true,
                ignore_failures: true,
                fault_seed: seed,
                ..RunSpec::default()
            };
            let pose = start_pose(&config, seed);
            let decider = cogsis::Decider::Cdm {
                flock_seed: flock_seed(seed),
            };
            let mut b = cogsis::brain(&config, decider, cogsis::Learning::Online)?;
            let r = run(&config, &world, &mut *b, pose, spec)?;
            progress();
            Ok(r)
        })
        .collect();
    let mut rows = Vec::new();
    let mut learned = Vec::new();
    let mut recorded = None;
    let mut replays = Vec::new();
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
        let (plotted, replayed) = split_recorded(i, opts.replays, r);
        if plotted.is_some() {
            recorded = plotted;
        }
        if let Some(run) = replayed {
            replays.push(Replayed {
                arm: "cdm".into(),
                replicate: i,
                seed: replicate_seed(opts.seed, i),
                run,
            });
        }
    }
    let successes = rows.iter().filter(|r| r.learned).count();
    let summary = TrainingSummary {
        experiment: "training".into(),
        replicates: opts.replicates,
        needs: config.needs.iter().rev().map(|n| n.name.clone()).collect(),
        channels: config.channels.clone(),
        learned,
        expected: paper_layout(&config.memory),
        success_rate: successes as f64 / opts.replicates as f64,
    };
    Ok(Outcome::Training(Box::new(Training {
        config,
        summary,
        rows,
        recorded: recorded.unwrap_or_else(RunResult::empty),
        replays,
    })))
}

/// The paper's layout: the needs in reverse order (rows charge then temperature for the
/// two-need presets), entries 0/1.
fn paper_layout(m: &[Vec<bool>]) -> Vec<Vec<u8>> {
    m.iter()
        .rev()
        .map(|r| r.iter().map(|&b| u8::from(b)).collect())
        .collect()
}
