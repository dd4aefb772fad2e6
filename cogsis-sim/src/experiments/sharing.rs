//! `sharing`: several untrained robots in one arena, learning online, with and without
//! sharing their experience (intended model).
//!
//! Each replicate runs the same `arena.robots` robots (8 unless the configuration sets more
//! than one; CDM arm, each an empty image learning online, [`Learning::Online`]) from the
//! same starts twice: with sharing off (policy `none`) and on (policy `contact`, or the
//! configuration's policy if it has one); see [`crate::models::intended::swarm`].
//!
//! Measured per robot: survival (minutes), and the time until it knows the charger: its
//! image holds every association of the need called `charge` in the configured memory
//! (sampled every sensor period; never: empty). Per replicate, the share of robots holding
//! each association of the configured memory, every sensor period. Sharing against not:
//! Mann–Whitney p and Vargha–Delaney A (X = sharing) of per-robot survival and of the time to
//! know the charger (never knowing counted as the cap; A < 0.5: sharing knows sooner).

use rayon::prelude::*;
use serde::Serialize;

use crate::config::{Config, Policy, Sharing};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::{Options, Outcome, cause_name};
use crate::models::intended::brain::Brain;
use crate::models::intended::cogsis::{self, Decider, Learning};
use crate::models::intended::swarm::{
    SwarmResult, SwarmSpec, robot_seed, run_swarm, sample_times, start_poses,
};
use crate::models::intended::world::World;
use crate::seed::{flock_seed, replicate_seed};
use crate::stats;

/// Robots per arena unless the configuration sets more than one.
pub const DEFAULT_ROBOTS: u32 = 8;

/// The two conditions of `base`: sharing off, sharing on (see the module docs).
///
/// # Errors
/// A configuration that does not validate with the robots and policy set.
pub fn conditions(base: &Config) -> Result<[Config; 2], SimError> {
    let mut off = base.clone();
    if off.arena.robots <= 1 {
        off.arena.robots = DEFAULT_ROBOTS;
    }
    off.sharing = Sharing::default();
    let mut on = off.clone();
    on.sharing = if base.sharing.policy == Policy::None {
        Sharing {
            policy: Policy::Contact,
            ..base.sharing
        }
    } else {
        base.sharing
    };
    off.validate()?;
    on.validate()?;
    Ok([off, on])
}

/// The associations (need, channel) of need `charge` in `config.memory`.
///
/// # Errors
/// No need called `charge`, or none of its memory row set.
pub fn charger(config: &Config) -> Result<Vec<(usize, usize)>, SimError> {
    let bad = |m: &str| SimError::new(SimErrorKind::Config, m.to_string());
    let c = config
        .needs
        .iter()
        .position(|n| n.name == "charge")
        .ok_or_else(|| bad("sharing measures when robots know the charger: the config needs a need called charge"))?;
    let row: Vec<(usize, usize)> = config
        .memory
        .get(c)
        .map(|r| {
            r.iter()
                .enumerate()
                .filter(|(_, on)| **on)
                .map(|(j, _)| (c, j))
                .collect()
        })
        .unwrap_or_default();
    if row.is_empty() {
        return Err(bad(
            "sharing measures when robots know the charger: memory's charge row must associate it with a colour",
        ));
    }
    Ok(row)
}

/// Every association (need, channel) of `config.memory`, with its label (`charge→blue`).
pub fn associations(config: &Config) -> Vec<((usize, usize), String)> {
    let mut v = Vec::new();
    for (i, row) in config.memory.iter().enumerate() {
        for (j, &on) in row.iter().enumerate() {
            if on {
                let need = config.needs.get(i).map_or("?", |n| n.name.as_str());
                let ch = config.channels.get(j).map_or("?", String::as_str);
                v.push(((i, j), format!("{need}→{ch}")));
            }
        }
    }
    v
}

/// One robot of one replicate: a row of `sharing.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SharingRow {
    /// `none` or the sharing policy.
    pub condition: String,
    /// Replicate index.
    pub replicate: usize,
    /// Robot index.
    pub robot: usize,
    /// Survival, minutes (capped).
    pub survival_minutes: f64,
    /// `survived` or the failing need.
    pub cause: String,
    /// Minutes until its image held the charger's associations (empty: never).
    pub knows_charger_minutes: Option<f64>,
}

/// One condition in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SharingGroup {
    /// `none` or the sharing policy.
    pub condition: String,
    /// Median per-robot survival, minutes.
    pub median_minutes: f64,
    /// Robots alive at the cap.
    pub censored: usize,
    /// Median minutes to know the charger (never knowing counted as the cap).
    pub median_knows_minutes: f64,
    /// Share of robots that ever knew the charger.
    pub knew_share: f64,
    /// Image merges per replicate, mean.
    pub merges_per_replicate: f64,
}

/// Sharing against not for one measure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SharingEffect {
    /// `survival` or `knows_charger`.
    pub measure: String,
    /// Two-sided Mann–Whitney p.
    pub p: f64,
    /// Vargha–Delaney A, X = sharing.
    pub a: f64,
    /// A's 95 % interval.
    pub a_ci95: [f64; 2],
}

/// `summary.json` of `sharing`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SharingSummary {
    /// `"sharing"`.
    pub experiment: String,
    /// Replicates per condition.
    pub replicates: usize,
    /// Robots per arena.
    pub robots: u32,
    /// Experiment seed.
    pub seed: u64,
    /// The sharing policy of the condition with sharing.
    pub policy: String,
    /// Its range, cm.
    pub range_cm: f64,
    /// Per condition (off, on).
    pub groups: Vec<SharingGroup>,
    /// Sharing against not, per measure.
    pub effects: Vec<SharingEffect>,
}

/// A sharing outcome.
#[derive(Debug, Clone)]
pub struct SharingOutcome {
    /// The configuration with sharing on.
    pub config: Config,
    /// `summary.json`.
    pub summary: SharingSummary,
    /// `sharing.csv`.
    pub rows: Vec<SharingRow>,
    /// The associations tracked (labels, in [`SharingOutcome::knowledge`]'s column order).
    pub labels: Vec<String>,
    /// Sample times, seconds.
    pub times: Vec<f64>,
    /// Per condition (off, on), per sample, per association: the share of robots holding
    /// it, mean over replicates.
    pub knowledge: [Vec<Vec<f64>>; 2],
    /// Replicate 0 with sharing on: each robot's path.
    pub paths: Vec<Vec<(f64, f64)>>,
}

/// The runs of one replicate in one condition.
fn replicate(
    config: &Config,
    world: &World,
    seed: u64,
    spec: &SwarmSpec,
) -> Result<SwarmResult, SimError> {
    let n = config.arena.robots as usize;
    let mut brains: Vec<Box<dyn Brain + Send>> = Vec::with_capacity(n);
    for i in 0..n {
        let d = Decider::Cdm {
            flock_seed: flock_seed(robot_seed(seed, i)),
        };
        brains.push(cogsis::brain(config, d, Learning::Online)?);
    }
    let poses = start_poses(config, seed)?;
    Ok(run_swarm(config, world, &mut brains, poses, spec)?)
}

pub(crate) fn sharing(
    base: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let configs = conditions(&base)?;
    let knows = charger(&base)?;
    let assoc = associations(&base);
    let worlds = [World::new(&configs[0]), World::new(&configs[1])];
    let jobs: Vec<(usize, usize)> = (0..2)
        .flat_map(|c| (0..opts.replicates).map(move |i| (c, i)))
        .collect();
    let results: Vec<Result<SwarmResult, SimError>> = jobs
        .par_iter()
        .map(|&(c, i)| {
            let seed = replicate_seed(opts.seed, i);
            let spec = SwarmSpec {
                seed,
                paths: c == 1 && i == 0,
                knows: knows.clone(),
                track: assoc.iter().map(|(a, _)| *a).collect(),
            };
            let r = replicate(&configs[c], &worlds[c], seed, &spec)?;
            progress();
            Ok(r)
        })
        .collect();
    let cap = base.timing.cap / 60.0;
    let mut rows = Vec::new();
    let times = sample_times(&base);
    let width = assoc.len();
    let mut knowledge: [Vec<Vec<f64>>; 2] = [
        vec![vec![0.0; width]; times.len()],
        vec![vec![0.0; width]; times.len()],
    ];
    let mut merges = [0u64; 2];
    let mut paths = Vec::new();
    for (&(c, i), r) in jobs.iter().zip(results) {
        let r = r?;
        let condition = configs[c].sharing.policy.name();
        for (k, robot) in r.robots.iter().enumerate() {
            rows.push(SharingRow {
                condition: condition.into(),
                replicate: i,
                robot: k,
                survival_minutes: robot.seconds / 60.0,
                cause: cause_name(&base, robot.cause),
                knows_charger_minutes: robot.knows_at.map(|t| t / 60.0),
            });
        }
        merges[c] += r.merges;
        // A replicate whose robots all died early keeps its last shares.
        let zero = vec![0.0; width];
        let last = r.knowledge.last().unwrap_or(&zero);
        for (s, row) in knowledge[c].iter_mut().enumerate() {
            let v = r.knowledge.get(s).unwrap_or(last);
            for (a, x) in row.iter_mut().zip(v) {
                *a += x / opts.replicates as f64;
            }
        }
        if c == 1 && i == 0 {
            paths = r.robots.iter().map(|x| x.path.clone()).collect();
        }
    }
    let mut groups = Vec::new();
    let mut survival = Vec::new();
    let mut know = Vec::new();
    for (c, config) in configs.iter().enumerate() {
        let name = config.sharing.policy.name();
        let g: Vec<&SharingRow> = rows.iter().filter(|r| r.condition == name).collect();
        let minutes: Vec<f64> = g.iter().map(|r| r.survival_minutes).collect();
        let knows_min: Vec<f64> = g
            .iter()
            .map(|r| r.knows_charger_minutes.unwrap_or(cap))
            .collect();
        groups.push(SharingGroup {
            condition: name.into(),
            median_minutes: stats::median(&minutes),
            censored: g.iter().filter(|r| r.cause == "survived").count(),
            median_knows_minutes: stats::median(&knows_min),
            knew_share: g
                .iter()
                .filter(|r| r.knows_charger_minutes.is_some())
                .count() as f64
                / g.len().max(1) as f64,
            merges_per_replicate: merges[c] as f64 / opts.replicates as f64,
        });
        survival.push(minutes);
        know.push(knows_min);
    }
    let mut effects = Vec::new();
    for (measure, v) in [("survival", &survival), ("knows_charger", &know)] {
        let (off, on) = (&v[0], &v[1]);
        let e = stats::effect(on, off, opts.seed)?;
        effects.push(SharingEffect {
            measure: measure.into(),
            p: e.mann_whitney.p,
            a: e.a,
            a_ci95: e.a_ci95,
        });
    }
    let [_, on] = configs;
    let summary = SharingSummary {
        experiment: "sharing".into(),
        replicates: opts.replicates,
        robots: on.arena.robots,
        seed: opts.seed,
        policy: on.sharing.policy.name().into(),
        range_cm: on.sharing.range_in(&on),
        groups,
        effects,
    };
    Ok(Outcome::Sharing(Box::new(SharingOutcome {
        config: on,
        summary,
        rows,
        labels: assoc.into_iter().map(|(_, l)| l).collect(),
        times,
        knowledge,
        paths,
    })))
}
