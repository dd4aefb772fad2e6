//! `traversal`: time to reach each lamp's zone from the other lamp.

use cogsis_cdm::NeedSet;
use rayon::prelude::*;
use serde::Serialize;

use crate::config::{Config, Polarity};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::{Options, Outcome, Replayed, split_recorded};
use crate::models::RunResult;
use crate::models::intended::cogsis;
use crate::models::intended::run::{RunSpec, run};
use crate::models::intended::world::{Pose, World};
use crate::seed::{mix, replicate_seed, unit};
use crate::stats;

/// One lamp target of the traversal experiment in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraversalArm {
    /// The need whose zone is the goal.
    pub need: String,
    /// The lamp's colour (its channel's name).
    pub channel: String,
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
    /// The replayed runs: the first [`Options::replays`] replicates per target (arm: `to
    /// red (temperature)`).
    pub replays: Vec<Replayed>,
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

pub(crate) fn traversal(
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
    // Each lamp that lights the zone of a need to restore is a target (the first such need
    // in need order); lamps of needs to avoid (the triad's heat lamp) are not. The start is
    // at the previous target lamp (cyclically).
    let mut targets = Vec::new();
    for lamp in &config.lamps {
        if let Some(need) = config
            .needs
            .iter()
            .position(|n| n.zone_channel == lamp.channel && n.polarity == Polarity::Restore)
        {
            targets.push((need, lamp.channel.clone(), lamp.position));
        }
    }
    if targets.len() < 2 {
        return Err(SimError::new(
            SimErrorKind::Config,
            format!(
                "the traversal experiment needs at least two lamps that light the zone of a need to restore (the homeostasis setup); this configuration has {}",
                targets.len()
            ),
        ));
    }
    let starts: Vec<[f64; 2]> = (0..targets.len())
        .map(|t| targets[(t + targets.len() - 1) % targets.len()].2)
        .collect();
    for (t, from) in targets.iter_mut().zip(starts) {
        t.2 = from;
    }
    let world = World::new(&config);
    let jobs: Vec<(usize, usize)> = (0..targets.len())
        .flat_map(|t| (0..opts.replicates).map(move |i| (t, i)))
        .collect();
    let results: Vec<Result<RunResult, SimError>> = jobs
        .par_iter()
        .map(|&(t, i)| {
            let (need, _, from) = targets[t].clone();
            let seed = replicate_seed(opts.seed, i);
            let mut set = NeedSet::new();
            set.insert(need);
            let mut b = cogsis::brain(&config, cogsis::Decider::Fixed(set), cogsis::Learning::Off)?;
            let spec = RunSpec {
                record: i == 0 || i < opts.replays,
                goal_zone: Some(need),
                learning: false,
                ignore_failures: true,
                replay: i < opts.replays,
                fault_seed: seed,
                watch: None,
            };
            let r = run(
                &config,
                &world,
                &mut *b,
                traversal_start(&config, from, seed),
                spec,
            )?;
            progress();
            Ok(r)
        })
        .collect();
    let mut per: Vec<(Vec<f64>, usize)> = vec![(Vec::new(), 0); targets.len()];
    let mut recorded = Vec::new();
    let mut replays = Vec::new();
    for (&(t, i), r) in jobs.iter().zip(results) {
        let r = r?;
        if let Some(p) = per.get_mut(t) {
            p.0.push(r.seconds);
            p.1 += usize::from(r.reached);
        }
        let name = config
            .needs
            .get(targets[t].0)
            .map_or(String::new(), |n| n.name.clone());
        let (plotted, replayed) = split_recorded(i, opts.replays, r);
        if let Some(run) = replayed {
            replays.push(Replayed {
                arm: format!("to {} ({name})", targets[t].1),
                replicate: i,
                seed: replicate_seed(opts.seed, i),
                run,
            });
        }
        if let Some(r) = plotted {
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
            .map(|(&(need, ref channel, _), (secs, reached))| TraversalArm {
                need: config
                    .needs
                    .get(need)
                    .map_or(String::new(), |n| n.name.clone()),
                channel: channel.clone(),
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
        replays,
    })))
}
