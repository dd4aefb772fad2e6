//! `sweep`: the CDM arm against the threshold arm in every cell of a grid of configurations,
//! one model, one setup.
//!
//! A [`Plan`] names the varied fields and their values (see [`plan`] for `--vary` and
//! `--set`); every cell runs [`compare_with`] on its configuration, `replicates` paired
//! replicates per arm, and keeps both arms' medians and censored shares, the failures by
//! cause, Mann–Whitney p, Vargha–Delaney A and A's 95 % bootstrap interval.
//!
//! Cell `c` runs with the experiment seed [`cell_seed`]`(seed, c)`: its results depend on
//! the sweep seed and its index only, so a sweep run in shards ([`Shard`]: `--shard K/N`
//! runs the cells `c` with `c mod N = K − 1`) and joined with [`merge`] gives every cell
//! exactly as the unsharded run does, and the same output files byte for byte.

pub mod path;
pub mod plan;

use std::collections::BTreeMap;
use std::path::Path;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::{Config, json, kind_of, num};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::comparison::{Comparison, compare_with};
use crate::experiments::{Model, Models, Options, check_options, pool};
use crate::seed::cell_seed;
use crate::stats;

pub use plan::{
    Axis, MAX_CELLS, Plan, Setting, dimension_labels, dimension_name, dimensions, value_text,
};

/// The most shards a sweep may be cut into.
pub const MAX_SHARDS: usize = 100_000;

/// The largest `sweep.json` [`read_summary`] reads, bytes (256 MiB).
pub const SUMMARY_MAX_BYTES: u64 = 256 << 20;

fn invalid(msg: String) -> SimError {
    SimError::new(SimErrorKind::Invalid, msg)
}

/// One shard of a sweep: shard `index` of `count` (1-based) runs the cells `c` with
/// `c mod count = index − 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    /// Which shard, 1 to `count`.
    pub index: usize,
    /// How many shards.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N` (1 ≤ K ≤ N).
    ///
    /// # Errors
    /// [`SimErrorKind::Invalid`] naming the text.
    pub fn parse(text: &str) -> Result<Self, SimError> {
        let bad = || {
            invalid(format!(
                "--shard {text}: expected K/N with 1 ≤ K ≤ N ≤ {MAX_SHARDS} (shard K of N runs every N-th cell from cell K − 1)"
            ))
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n) = (
            k.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if k == 0 || k > n || n > MAX_SHARDS {
            return Err(bad());
        }
        Ok(Shard { index: k, count: n })
    }

    /// Whether this shard runs cell `cell`.
    pub fn holds(&self, cell: usize) -> bool {
        cell % self.count == self.index - 1
    }
}

/// Options of a sweep.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The model every cell runs.
    pub model: Model,
    /// Replicates per arm and cell (at least 1).
    pub replicates: usize,
    /// Sweep seed.
    pub seed: u64,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Run one shard only; `None` runs every cell.
    pub shard: Option<Shard>,
}

/// One cell's results: a row of `sweep.csv`, an entry of `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cell {
    /// The cell's index (the first varied field outermost).
    pub cell: usize,
    /// The varied fields' values, in `--vary` order.
    pub values: Vec<serde_json::Value>,
    /// The cell's experiment seed ([`cell_seed`]).
    pub seed: u64,
    /// The cap, minutes (the published model: its loops at 0.45 s).
    pub cap_minutes: f64,
    /// Median survival of the CDM arm, minutes.
    pub cdm_median_minutes: f64,
    /// Median survival of the threshold arm, minutes.
    pub threshold_median_minutes: f64,
    /// Share of CDM runs alive at the cap.
    pub cdm_censored: f64,
    /// Share of threshold runs alive at the cap.
    pub threshold_censored: f64,
    /// CDM runs ended by each need's failure.
    pub cdm_failures: BTreeMap<String, usize>,
    /// Threshold runs ended by each need's failure.
    pub threshold_failures: BTreeMap<String, usize>,
    /// Two-sided Mann–Whitney–Wilcoxon p.
    pub p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub a: f64,
    /// Lower end of A's 95 % bootstrap interval.
    pub a_lo: f64,
    /// Upper end of A's 95 % bootstrap interval.
    pub a_hi: f64,
    /// `cdm` where A's interval lies above 0.5, `threshold` where it lies below, else
    /// `neither`.
    pub better: String,
}

/// `sweep.json`: what was swept and every cell's results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSummary {
    /// `"sweep"`.
    pub experiment: String,
    /// The preset the sweep started from (`homeostasis`, `conflict`, `lab`, …), or `None`
    /// for a configuration file.
    pub preset: Option<String>,
    /// The base configuration's setup.
    pub setup: String,
    /// `"intended"` or `"published"`.
    pub model: String,
    /// Replicates per arm and cell.
    pub replicates: usize,
    /// Sweep seed.
    pub seed: u64,
    /// The varied fields, outermost first.
    pub vary: Vec<Axis>,
    /// The fields fixed with `--set`.
    pub set: Vec<Setting>,
    /// Cells in the whole sweep.
    pub cells_total: usize,
    /// The shard these cells are, if the sweep ran in shards (absent once merged).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
    /// The base configuration (the preset with the `--set` values).
    pub base: Config,
    /// The cells run, in index order.
    pub cells: Vec<Cell>,
}

impl SweepSummary {
    /// Whether every cell of the sweep is here.
    pub fn complete(&self) -> bool {
        self.shard.is_none() && self.cells.len() == self.cells_total
    }

    /// The plot title.
    pub fn title(&self) -> String {
        let paths: Vec<String> = dimensions(&self.vary)
            .into_iter()
            .map(dimension_name)
            .collect();
        format!(
            "{}, {} model: A (CDM vs threshold) over {}",
            self.preset.as_deref().unwrap_or(&self.setup),
            self.model,
            paths.join(" × ")
        )
    }

    /// The plot subtitle.
    pub fn subtitle(&self) -> String {
        let mut s = format!(
            "Vargha–Delaney A with its 95% bootstrap interval; {} replicates per arm and cell; seed {}",
            self.replicates, self.seed
        );
        if !self.set.is_empty() {
            let sets: Vec<String> = self
                .set
                .iter()
                .map(|x| format!("{}={}", x.path, value_text(&x.value)))
                .collect();
            s.push_str(&format!("; {}", sets.join(", ")));
        }
        s
    }
}

/// The verdict of an interval: `cdm` above 0.5, `threshold` below, else `neither`.
pub fn better(lo: f64, hi: f64) -> &'static str {
    if lo > 0.5 {
        "cdm"
    } else if hi < 0.5 {
        "threshold"
    } else {
        "neither"
    }
}

/// The cells a sweep runs under `opts` (all, or its shard's).
pub fn cells_run(plan: &Plan, opts: &SweepOptions) -> Vec<usize> {
    (0..plan.cells())
        .filter(|&c| opts.shard.is_none_or(|s| s.holds(c)))
        .collect()
}

/// The number of runs a sweep makes (for a progress bar).
pub fn total_runs(plan: &Plan, opts: &SweepOptions) -> usize {
    cells_run(plan, opts).len() * 2 * opts.replicates
}

/// Refuses a sweep whose cells ask for more than
/// [`EXPERIMENT_CDM_STEPS_MAX`](crate::config::limits::EXPERIMENT_CDM_STEPS_MAX) CDM steps
/// in all.
fn check_work(plan: &Plan, opts: &SweepOptions, cells: &[usize]) -> Result<(), SimError> {
    use crate::config::limits::EXPERIMENT_CDM_STEPS_MAX;
    let mut total: u128 = 0;
    for &c in cells {
        let config = plan.config(c)?;
        let per_run = match opts.model {
            Model::Intended => config.cdm_steps_per_run(),
            Model::Published => config.published_cdm_steps_per_run(),
        };
        total += 2 * opts.replicates as u128 * u128::from(per_run);
    }
    if total <= u128::from(EXPERIMENT_CDM_STEPS_MAX) {
        return Ok(());
    }
    Err(SimError::new(
        SimErrorKind::Config,
        format!(
            "the sweep asks for {} CDM steps in all ({} cells × 2 arms × {} replicates, from --replicates, --vary and timing.cap), more than the {} one run of cogsis-sim may take: lower --replicates or cut it with --shard",
            num(total as f64),
            cells.len(),
            opts.replicates,
            num(EXPERIMENT_CDM_STEPS_MAX as f64)
        ),
    ))
}

fn failures(c: &Comparison, arm: &str) -> BTreeMap<String, usize> {
    let mut m = BTreeMap::new();
    for r in c
        .rows
        .iter()
        .filter(|r| r.arm == arm && r.cause != "survived")
    {
        *m.entry(r.cause.clone()).or_insert(0) += 1;
    }
    m
}

fn cell_of(cell: usize, values: Vec<serde_json::Value>, seed: u64, c: &Comparison) -> Cell {
    let s = &c.summary;
    let n = s.replicates.max(1) as f64;
    Cell {
        cell,
        values,
        seed,
        cap_minutes: s.cap_minutes,
        cdm_median_minutes: stats::median(&s.arms.cdm.survival_minutes),
        threshold_median_minutes: stats::median(&s.arms.threshold.survival_minutes),
        cdm_censored: s.arms.cdm.censored as f64 / n,
        threshold_censored: s.arms.threshold.censored as f64 / n,
        cdm_failures: failures(c, "cdm"),
        threshold_failures: failures(c, "threshold"),
        p: s.mann_whitney_p,
        a: s.vargha_delaney_a,
        a_lo: s.a_ci95[0],
        a_hi: s.a_ci95[1],
        better: better(s.a_ci95[0], s.a_ci95[1]).into(),
    }
}

/// Runs the sweep `plan` (started from the preset `preset`, or a configuration file for
/// `None`); `progress` is called once per finished replicate (from worker threads).
///
/// # Errors
/// Bad options, a sweep asking for too much work, a controller error, statistics on
/// degenerate data.
pub fn run(
    plan: &Plan,
    preset: Option<&str>,
    opts: &SweepOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<SweepSummary, SimError> {
    let experiment = Options {
        arms: Vec::new(),
        replicates: opts.replicates,
        seed: opts.seed,
        jobs: opts.jobs,
        config: None,
        models: match opts.model {
            Model::Intended => Models::Intended,
            Model::Published => Models::Published,
        },
        // A sweep writes no replay page (its cells record nothing).
        replays: 0,
    };
    check_options(&experiment)?;
    let cells = cells_run(plan, opts);
    check_work(plan, opts, &cells)?;
    let pool = pool(opts.jobs)?;
    let results: Vec<Result<Cell, SimError>> = pool.install(|| {
        cells
            .par_iter()
            .map(|&c| {
                let config = plan.config(c)?;
                let seed = cell_seed(opts.seed, c);
                let cell_opts = Options {
                    seed,
                    ..experiment.clone()
                };
                let cmp = compare_with(opts.model, "sweep", config, &cell_opts, false, progress)?;
                Ok(cell_of(c, plan.values(c), seed, &cmp))
            })
            .collect()
    });
    Ok(SweepSummary {
        experiment: "sweep".into(),
        preset: preset.map(str::to_string),
        setup: plan.base.setup.name().into(),
        model: opts.model.name().into(),
        replicates: opts.replicates,
        seed: opts.seed,
        vary: plan.axes.clone(),
        set: plan.sets.clone(),
        cells_total: plan.cells(),
        shard: opts.shard,
        base: plan.base.clone(),
        cells: results.into_iter().collect::<Result<Vec<_>, _>>()?,
    })
}

/// Checks a `--replay CELL` request before the sweep runs: the cell exists and the number of
/// replayed replicates is allowed.
///
/// # Errors
/// [`SimErrorKind::Invalid`] naming `--replay` or `--replay-replicates`.
pub fn check_replay(
    plan: &Plan,
    opts: &SweepOptions,
    cell: usize,
    replays: usize,
) -> Result<(), SimError> {
    if cell >= plan.cells() {
        return Err(invalid(format!(
            "--replay {cell}: the sweep has {} cells (0 to {})",
            plan.cells(),
            plan.cells().saturating_sub(1)
        )));
    }
    if replays == 0 || replays > crate::experiments::MAX_REPLAYS || replays > opts.replicates {
        return Err(invalid(format!(
            "--replay-replicates must lie between 1 and {} (and at most --replicates), got {replays}",
            crate::experiments::MAX_REPLAYS
        )));
    }
    Ok(())
}

/// Cell `cell`'s comparison run again with its first `replays` replicates of each arm
/// recorded for the replay page: the same configuration and seeds as its row, so the same
/// runs.
///
/// # Errors
/// A bad cell or count ([`check_replay`]), or a run's error.
pub fn replay_cell(
    plan: &Plan,
    opts: &SweepOptions,
    cell: usize,
    replays: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Comparison, SimError> {
    check_replay(plan, opts, cell, replays)?;
    let config = plan.config(cell)?;
    let cell_opts = Options {
        arms: Vec::new(),
        replicates: opts.replicates,
        seed: cell_seed(opts.seed, cell),
        jobs: opts.jobs,
        config: None,
        models: match opts.model {
            Model::Intended => Models::Intended,
            Model::Published => Models::Published,
        },
        replays,
    };
    check_options(&cell_opts)?;
    let pool = pool(opts.jobs)?;
    pool.install(|| compare_with(opts.model, "sweep", config, &cell_opts, true, progress))
}

/// Reads the `sweep.json` of the result folder `dir`: a regular file of at most
/// [`SUMMARY_MAX_BYTES`].
///
/// # Errors
/// [`SimErrorKind::Io`] or [`SimErrorKind::Invalid`] naming the file.
pub fn read_summary(dir: &Path) -> Result<SweepSummary, SimError> {
    let file = dir.join("sweep.json");
    let shown = file.display();
    let io =
        |e: std::io::Error| SimError::new(SimErrorKind::Io, format!("cannot read {shown}: {e}"));
    let meta = std::fs::metadata(&file).map_err(io)?;
    if !meta.is_file() {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!(
                "cannot read {shown}: it is {}, not a regular file",
                kind_of(meta.file_type())
            ),
        ));
    }
    if meta.len() > SUMMARY_MAX_BYTES {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!("cannot read {shown}: it holds more than {SUMMARY_MAX_BYTES} bytes"),
        ));
    }
    let text = std::fs::read_to_string(&file).map_err(io)?;
    let s: SweepSummary = json::from_str(&text)
        .map_err(|e| invalid(format!("{shown} is not a sweep's sweep.json: {e}")))?;
    if s.experiment != "sweep" {
        return Err(invalid(format!("{shown} is not a sweep's sweep.json")));
    }
    Ok(s)
}

/// Joins the shards `parts` (each named, for messages, by its folder) into the whole sweep:
/// the same summary, cell for cell, as the unsharded run's.
///
/// # Errors
/// [`SimErrorKind::Invalid`]: no parts, parts of different sweeps (the message names the
/// first field that differs), a cell in two parts, a cell missing, a cell that does not
/// belong to the sweep.
pub fn merge(parts: &[(String, SweepSummary)]) -> Result<SweepSummary, SimError> {
    let Some((first_name, first)) = parts.first() else {
        return Err(invalid("merge needs at least one result folder".into()));
    };
    for (name, s) in &parts[1..] {
        let differs = [
            ("preset", s.preset == first.preset),
            ("setup", s.setup == first.setup),
            ("model", s.model == first.model),
            ("replicates", s.replicates == first.replicates),
            ("seed", s.seed == first.seed),
            ("vary", s.vary == first.vary),
            ("set", s.set == first.set),
            ("cells_total", s.cells_total == first.cells_total),
            ("base", s.base == first.base),
        ]
        .into_iter()
        .find(|(_, same)| !same);
        if let Some((field, _)) = differs {
            return Err(invalid(format!(
                "{name} is not a shard of the same sweep as {first_name}: they differ in {field}"
            )));
        }
    }
    let total = first.cells_total;
    let mut slots: Vec<Option<(&str, &Cell)>> = vec![None; total];
    for (name, s) in parts {
        for c in &s.cells {
            let slot = slots.get_mut(c.cell).ok_or_else(|| {
                invalid(format!(
                    "{name} holds cell {}, but the sweep has {total} cells",
                    c.cell
                ))
            })?;
            if let Some((other, _)) = slot {
                return Err(invalid(format!(
                    "cell {} is in both {other} and {name}",
                    c.cell
                )));
            }
            let expected: Vec<usize> = plan::coordinates(&first.vary, c.cell);
            let values: Vec<&serde_json::Value> = expected
                .iter()
                .zip(&first.vary)
                .filter_map(|(&i, a)| a.values.get(i))
                .collect();
            if values.len() != c.values.len() || values.iter().zip(&c.values).any(|(a, b)| *a != b)
            {
                return Err(invalid(format!(
                    "{name}: cell {} holds other values than the sweep gives it",
                    c.cell
                )));
            }
            *slot = Some((name.as_str(), c));
        }
    }
    let missing: Vec<usize> = (0..total).filter(|&i| slots[i].is_none()).collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(8).map(usize::to_string).collect();
        let more = if missing.len() > 8 { ", …" } else { "" };
        let hint = first.shard.map_or(String::new(), |s| {
            format!(" (the shards were cut {} ways: is one missing?)", s.count)
        });
        return Err(invalid(format!(
            "{} of the sweep's {total} cells are missing: cell {}{more}{hint}",
            missing.len(),
            shown.join(", ")
        )));
    }
    Ok(SweepSummary {
        shard: None,
        cells: slots
            .into_iter()
            .flatten()
            .map(|(_, c)| c.clone())
            .collect(),
        ..first.clone()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny_plan() -> Plan {
        let mut base = Config::conflict();
        base.timing.cap = 30.0;
        Plan::new(
            &base,
            &[],
            &[
                "robot.wall_turn=reflect,face_away".into(),
                "robot.dwell_ticks=0,10,20".into(),
            ],
        )
        .unwrap()
    }

    fn opts(shard: Option<Shard>) -> SweepOptions {
        SweepOptions {
            model: Model::Intended,
            replicates: 2,
            seed: 3,
            jobs: 2,
            shard,
        }
    }

    #[test]
    fn shards_parse_and_partition_the_cells() {
        assert_eq!(Shard::parse("2/4").unwrap(), Shard { index: 2, count: 4 });
        for bad in ["0/4", "5/4", "4", "a/b", "1/0", "-1/3", "1/100001"] {
            let m = Shard::parse(bad).unwrap_err().to_string();
            assert!(m.contains(&format!("--shard {bad}")), "{m}");
        }
        let plan = tiny_plan();
        let mut all: Vec<usize> = (1..=4)
            .flat_map(|k| cells_run(&plan, &opts(Some(Shard { index: k, count: 4 }))))
            .collect();
        all.sort_unstable();
        assert_eq!(all, (0..6).collect::<Vec<_>>());
    }

    #[test]
    fn shards_merge_into_the_unsharded_run() {
        let plan = tiny_plan();
        let whole = run(&plan, Some("conflict"), &opts(None), &|| {}).unwrap();
        assert!(whole.complete());
        assert_eq!(whole.cells.len(), 6);
        assert_eq!(whole.cells[4].values, plan.values(4));
        assert_eq!(whole.cells[4].seed, cell_seed(3, 4));
        let parts: Vec<(String, SweepSummary)> = [2, 1, 3]
            .into_iter()
            .map(|k| {
                let o = opts(Some(Shard { index: k, count: 3 }));
                (
                    format!("part{k}"),
                    run(&plan, Some("conflict"), &o, &|| {}).unwrap(),
                )
            })
            .collect();
        assert!(!parts[0].1.complete());
        assert_eq!(merge(&parts).unwrap(), whole);
        // Through JSON, as `merge` reads the shards, bit for bit.
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("sweep.json");
        let text = serde_json::to_string(&parts[0].1).unwrap();
        std::fs::write(&file, &text).unwrap();
        assert_eq!(read_summary(dir.path()).unwrap(), parts[0].1);
        // A bad value is named by its path.
        std::fs::write(&file, text.replace("\"reflect\"", "\"bounce\"")).unwrap();
        let m = read_summary(dir.path()).unwrap_err().to_string();
        assert!(
            m.contains(
                "is not a sweep's sweep.json: base.robot.wall_turn: unknown variant `bounce`"
            ),
            "{m}"
        );
        // A missing shard, a shard twice, a shard of another sweep.
        let m = merge(&parts[..2]).unwrap_err().to_string();
        assert!(
            m.contains("2 of the sweep's 6 cells are missing: cell 2, 5"),
            "{m}"
        );
        let twice = vec![parts[0].clone(), parts[0].clone()];
        assert!(
            merge(&twice)
                .unwrap_err()
                .to_string()
                .contains("is in both part2 and part2")
        );
        let mut other = parts.clone();
        other[1].1.seed = 4;
        let m = merge(&other).unwrap_err().to_string();
        assert!(
            m.contains("part1 is not a shard of the same sweep as part2: they differ in seed"),
            "{m}"
        );
        assert!(merge(&[]).is_err());
    }
}
