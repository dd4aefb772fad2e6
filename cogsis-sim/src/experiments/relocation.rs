//! `relocation`: the charger moves, and the robot's memory goes stale (intended model).
//!
//! The robot starts trained (the configured memory: in the homeostasis preset charge → blue,
//! warmth → red) and keeps learning. At [`MOVE_AT`] seconds the charger moves: a spot lamp
//! (the lab's, spread [`LAB_SPREAD`] = 16 cm, so a charging zone of 29 cm radius) of a new
//! colour, [`NEW_CHANNEL`], appears at the bottom of the arena's middle, (width / 2, 0), and
//! the charge need's zone is its light from then on; the blue lamp stays lit, now only a
//! decoy ([`relocated`]). The new colour is a channel after the configuration's: the
//! controller seeks the first recalled colour in channel order, so learning charge → amber
//! beside the stale charge → blue does not by itself turn the robot to the new charger (a
//! new colour earlier in the order would, and the stale association would not matter). A binary
//! memory never forgets, so the robot keeps seeking blue when its charge runs low. Each arm
//! runs with three memories ([`Memory`]): one that never forgets, and two that forget,
//! `robot.forget_after_ticks` = [`FORGET_AFTER`] (the controller drops an association after
//! that many ticks at a colour without the need's value rising, and can then learn the new
//! one) under each `robot.forget_rule`: `all_recalled` (forget while at every colour
//! recalled for the need) and `sought` (forget the colour being sought, alone).
//!
//! Reported per arm and memory: survival, and the time from the move until the memory holds
//! charge → amber (relearned), with the share of replicates that relearned at all; per arm
//! and forgetting memory, p and A against the memory that never forgets (X = forgetting).

use rayon::prelude::*;
use serde::Serialize;

use crate::config::lab::LAB_SPREAD;
use crate::config::{Change, Config, Event, ForgetRule, Lamp};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::{Options, Outcome, cause_name};
use crate::models::intended::cogsis::{self, Decider, Learning};
use crate::models::intended::run::{RunSpec, run, start_pose};
use crate::models::intended::world::World;
use crate::models::{Arm, RunResult};
use crate::seed::{flock_seed, replicate_seed};
use crate::stats;

/// When the charger moves, seconds.
pub const MOVE_AT: f64 = 300.0;
/// The new charger's colour, appended to the configuration's channels.
pub const NEW_CHANNEL: &str = "amber";

/// The forgetting memories' patience, control ticks (18 s at the reference 0.45 s tick): long
/// enough not to drop a working lamp while still approaching it (`cogsis-control`'s
/// forgetting tests: 10 ticks drops a working warming lamp on the way in).
pub const FORGET_AFTER: u32 = 40;

/// The robot's memory in one option of the experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Memory {
    /// Never forgets (`robot.forget_after_ticks` left out).
    Never,
    /// Forgets after [`FORGET_AFTER`] ticks under `robot.forget_rule` `all_recalled`.
    AllRecalled,
    /// Forgets after [`FORGET_AFTER`] ticks under `robot.forget_rule` `sought`.
    Sought,
}

impl Memory {
    /// The three, in the order of the outputs.
    pub const ALL: [Memory; 3] = [Memory::Never, Memory::AllRecalled, Memory::Sought];

    /// The name in `relocation.csv` and `summary.json`.
    pub const fn name(self) -> &'static str {
        match self {
            Memory::Never => "never",
            Memory::AllRecalled => "all_recalled",
            Memory::Sought => "sought",
        }
    }

    /// The name in the table.
    pub const fn label(self) -> &'static str {
        match self {
            Memory::Never => "never forgets",
            Memory::AllRecalled => "forgets (all recalled)",
            Memory::Sought => "forgets the sought colour",
        }
    }

    /// The forgetting rule, `None` for a memory that never forgets.
    pub const fn rule(self) -> Option<ForgetRule> {
        match self {
            Memory::Never => None,
            Memory::AllRecalled => Some(ForgetRule::AllRecalled),
            Memory::Sought => Some(ForgetRule::Sought),
        }
    }
}

/// `base` with the charger relocated at [`MOVE_AT`] (see the module docs), and the robot's
/// memory `memory`.
///
/// # Errors
/// A configuration without a need called `charge`, or with a channel called amber or no
/// room for another channel.
pub fn relocated(base: &Config, memory: Memory) -> Result<Config, SimError> {
    let bad = |m: &str| SimError::new(SimErrorKind::Config, m.to_string());
    let charge = base
        .needs
        .iter()
        .find(|n| n.name == "charge")
        .ok_or_else(|| bad("relocation moves the charger: it needs a need called charge"))?;
    if base.channel(NEW_CHANNEL).is_some() || base.channels.len() >= crate::config::MAX_CHANNELS {
        return Err(bad(
            "relocation adds a channel called amber for the new charger: the configuration must not have one and must have room for it",
        ));
    }
    let peak = base.lamps.first().map_or(159.6, |l| l.peak);
    let mut c = base.clone();
    c.channels.push(NEW_CHANNEL.into());
    for row in &mut c.memory {
        row.push(false);
    }
    c.events.push(Event {
        at: MOVE_AT,
        change: Change::AddLamp {
            lamp: Lamp {
                position: [base.arena.width / 2.0, 0.0],
                channel: NEW_CHANNEL.into(),
                peak,
                spread: LAB_SPREAD,
            },
            zone_of: Some(charge.name.clone()),
        },
    });
    c.robot.forget_after_ticks = memory.rule().map(|_| FORGET_AFTER);
    c.robot.forget_rule = memory.rule().unwrap_or_default();
    c.validate()?;
    Ok(c)
}

/// One replicate: a row of `relocation.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RelocationRow {
    /// `cdm` or `threshold`.
    pub arm: String,
    /// `never`, `all_recalled` or `sought`.
    pub memory: Memory,
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed.
    pub seed: u64,
    /// Survival, minutes (capped).
    pub survival_minutes: f64,
    /// `survived` or the failing need.
    pub cause: String,
    /// Minutes from the move until the memory held charge → amber (empty: never).
    pub relearned_minutes: Option<f64>,
}

/// One arm and option in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RelocationGroup {
    /// `cdm` or `threshold`.
    pub arm: String,
    /// `never`, `all_recalled` or `sought`.
    pub memory: Memory,
    /// Median survival, minutes.
    pub median_minutes: f64,
    /// Replicates alive at the cap.
    pub censored: usize,
    /// Replicates that died before the move (the move cannot matter to them).
    pub died_before_move: usize,
    /// Share of replicates alive at the move that relearned charge → amber.
    pub relearned_share: f64,
    /// Median minutes from the move to relearning, over those that did (NaN: none).
    pub median_relearn_minutes: f64,
}

/// A forgetting memory against the one that never forgets, per arm.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CopingEffect {
    /// `cdm` or `threshold`.
    pub arm: String,
    /// The forgetting memory: `all_recalled` or `sought`.
    pub memory: Memory,
    /// Two-sided Mann–Whitney p, survival with this memory against the one that never
    /// forgets.
    pub p: f64,
    /// Vargha–Delaney A, X = this memory.
    pub a: f64,
    /// A's 95 % interval.
    pub a_ci95: [f64; 2],
}

/// `summary.json` of `relocation`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RelocationSummary {
    /// `"relocation"`.
    pub experiment: String,
    /// Replicates per arm and memory.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// When the charger moved, minutes.
    pub move_minutes: f64,
    /// The forgetting memories' patience, ticks.
    pub forget_after_ticks: u32,
    /// Per arm and memory.
    pub groups: Vec<RelocationGroup>,
    /// Per arm and forgetting memory, against the memory that never forgets.
    pub coping: Vec<CopingEffect>,
}

/// A relocation outcome.
#[derive(Debug, Clone)]
pub struct Relocation {
    /// The configuration before the move, as given (its memory never forgets unless it says so).
    pub config: Config,
    /// `summary.json`.
    pub summary: RelocationSummary,
    /// `relocation.csv`.
    pub rows: Vec<RelocationRow>,
}

pub(crate) fn relocation(
    base: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let configs = [
        relocated(&base, Memory::Never)?,
        relocated(&base, Memory::AllRecalled)?,
        relocated(&base, Memory::Sought)?,
    ];
    let amber = configs[0]
        .channel(NEW_CHANNEL)
        .map_or(usize::MAX, |c| c.index());
    let charge = base
        .needs
        .iter()
        .position(|n| n.name == "charge")
        .unwrap_or(usize::MAX);
    let worlds = configs.each_ref().map(World::new);
    let jobs: Vec<(Arm, usize, usize)> = Arm::ALL
        .into_iter()
        .flat_map(|a| (0..Memory::ALL.len()).map(move |k| (a, k)))
        .flat_map(|(a, k)| (0..opts.replicates).map(move |i| (a, k, i)))
        .collect();
    let results: Vec<Result<RunResult, SimError>> = jobs
        .par_iter()
        .map(|&(arm, k, i)| {
            let (config, world) = (&configs[k], &worlds[k]);
            let seed = replicate_seed(opts.seed, i);
            let decider = match arm {
                Arm::Cdm => Decider::Cdm {
                    flock_seed: flock_seed(seed),
                },
                _ => Decider::Threshold,
            };
            let mut b = cogsis::brain(config, decider, Learning::Continued)?;
            let spec = RunSpec {
                fault_seed: seed,
                watch: Some((charge, amber)),
                ..RunSpec::default()
            };
            let r = run(config, world, &mut *b, start_pose(config, seed), spec)?;
            progress();
            Ok(r)
        })
        .collect();
    let mut rows = Vec::with_capacity(jobs.len());
    for (&(arm, k, i), r) in jobs.iter().zip(results) {
        let r = r?;
        rows.push(RelocationRow {
            arm: arm.name().into(),
            memory: Memory::ALL[k],
            replicate: i,
            seed: replicate_seed(opts.seed, i),
            survival_minutes: r.seconds / 60.0,
            cause: cause_name(&base, r.cause),
            relearned_minutes: r
                .learned_at
                .filter(|&t| t >= MOVE_AT)
                .map(|t| (t - MOVE_AT) / 60.0),
        });
    }
    let group = |arm: Arm, memory: Memory| -> Vec<&RelocationRow> {
        rows.iter()
            .filter(|r| r.arm == arm.name() && r.memory == memory)
            .collect()
    };
    let mut groups = Vec::new();
    let mut effects = Vec::new();
    for arm in Arm::ALL {
        let mut survival = Vec::new();
        for memory in Memory::ALL {
            let g = group(arm, memory);
            let minutes: Vec<f64> = g.iter().map(|r| r.survival_minutes).collect();
            let alive = g
                .iter()
                .filter(|r| r.survival_minutes * 60.0 > MOVE_AT)
                .count();
            let relearn: Vec<f64> = g.iter().filter_map(|r| r.relearned_minutes).collect();
            groups.push(RelocationGroup {
                arm: arm.name().into(),
                memory,
                median_minutes: stats::median(&minutes),
                censored: g.iter().filter(|r| r.cause == "survived").count(),
                died_before_move: g.len() - alive,
                relearned_share: if alive > 0 {
                    relearn.len() as f64 / alive as f64
                } else {
                    0.0
                },
                median_relearn_minutes: stats::median(&relearn),
            });
            survival.push(minutes);
        }
        let without = &survival[0];
        for (memory, with) in Memory::ALL.into_iter().zip(&survival).skip(1) {
            let e = stats::effect(with, without, opts.seed)?;
            effects.push(CopingEffect {
                arm: arm.name().into(),
                memory,
                p: e.mann_whitney.p,
                a: e.a,
                a_ci95: e.a_ci95,
            });
        }
    }
    let summary = RelocationSummary {
        experiment: "relocation".into(),
        replicates: opts.replicates,
        seed: opts.seed,
        move_minutes: MOVE_AT / 60.0,
        forget_after_ticks: FORGET_AFTER,
        groups,
        coping: effects,
    };
    Ok(Outcome::Relocation(Box::new(Relocation {
        config: base,
        summary,
        rows,
    })))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_charger_moves_under_a_new_colour_and_the_blue_lamp_stays() {
        let base = Config::homeostasis();
        let c = relocated(&base, Memory::AllRecalled).unwrap();
        assert_eq!(c.robot.forget_after_ticks, Some(FORGET_AFTER));
        assert_eq!(c.robot.forget_rule, ForgetRule::AllRecalled);
        let sought = relocated(&base, Memory::Sought).unwrap();
        assert_eq!(
            (sought.robot.forget_after_ticks, sought.robot.forget_rule),
            (Some(FORGET_AFTER), ForgetRule::Sought)
        );
        let mut same = sought.clone();
        same.robot.forget_rule = ForgetRule::AllRecalled;
        assert_eq!(
            same, c,
            "the two forgetting memories differ in the rule alone"
        );
        assert_eq!(c.lamps.len(), 2);
        assert_eq!(c.events.len(), 1);
        let mut w = World::new(&c);
        let mut z = [false; 2];
        // Before the move: charging under blue.
        w.zone_flags(224.0, 58.0, &w.light(224.0, 58.0), &mut z);
        assert!(z[1]);
        w.apply_change(&c, &c.events[0].change);
        w.zone_flags(224.0, 58.0, &w.light(224.0, 58.0), &mut z);
        assert!(!z[1], "the blue lamp no longer charges");
        w.zone_flags(112.0, 0.0, &w.light(112.0, 0.0), &mut z);
        assert!(z[1], "the new one does");
        assert!(
            w.light(112.0, 0.0)[3] > 150.0,
            "under amber, the fourth channel"
        );
        assert_eq!(c.memory[1], [false, false, true, false]);
        assert!(w.light(224.0, 58.0)[2] > 150.0, "the decoy is still lit");
        let never = relocated(&base, Memory::Never).unwrap();
        assert_eq!(
            (never.robot.forget_after_ticks, never.robot.forget_rule),
            (None, ForgetRule::AllRecalled)
        );
        let mut has_amber = base.clone();
        has_amber.channels[1] = NEW_CHANNEL.into();
        assert!(relocated(&has_amber, Memory::Never).is_err());
    }
}
