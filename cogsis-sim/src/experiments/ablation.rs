//! `ablation`: the published model as is (row `none`), with each of its mechanisms switched
//! off alone (one row per switch, named after it), and with all of them off (row `all`).
//!
//! Every row runs the same replicate seeds, so rows differ only by their mechanisms.

use serde::Serialize;

use crate::config::Config;
use crate::error::SimError;
use crate::experiments::comparison::compare;
use crate::experiments::{Model, Options, Outcome, Replayed};
use crate::models::published::Mechanisms;
use crate::models::published::mechanisms::SWITCHES;

/// One row of `ablation.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AblationRow {
    /// `none`, a switch's name, or `all`.
    pub mechanism: String,
    /// Median survival of the CDM arm, loops.
    pub cdm_median_ticks: f64,
    /// Median survival of the threshold arm, loops.
    pub threshold_median_ticks: f64,
    /// Two-sided Mann–Whitney–Wilcoxon p.
    pub p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub a: f64,
    /// Lower end of A's 95 % bootstrap interval.
    pub a_lo: f64,
    /// Upper end of A's 95 % bootstrap interval.
    pub a_hi: f64,
    /// CDM runs alive at the cap.
    pub censored_cdm: usize,
    /// Threshold runs alive at the cap.
    pub censored_threshold: usize,
}

/// `summary.json` of `ablation`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AblationSummary {
    /// `"ablation"`.
    pub experiment: String,
    /// The setup.
    pub setup: String,
    /// Replicates per arm and row.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// The published model's cap, loops (rows that switch the clock off use the simulated
    /// cap instead).
    pub cap_ticks: u64,
    /// The rows, as in `ablation.csv`.
    pub rows: Vec<AblationRow>,
}

/// An ablation's outcome.
#[derive(Debug, Clone)]
pub struct Ablation {
    /// The configuration of row `none`.
    pub config: Config,
    /// `summary.json`.
    pub summary: AblationSummary,
    /// `ablation.csv`.
    pub rows: Vec<AblationRow>,
    /// The replayed runs of row `none` (the published model as is): the first
    /// [`Options::replays`] replicates of each arm.
    pub replays: Vec<Replayed>,
}

impl Ablation {
    /// The forest plot's title.
    pub fn title(&self) -> String {
        format!(
            "ablation of the published model, {} setup: A per mechanism switched off",
            self.summary.setup
        )
    }

    /// The forest plot's subtitle.
    pub fn subtitle(&self) -> String {
        format!(
            "Vargha–Delaney A (CDM vs threshold) with its 95% bootstrap interval; {} replicates per arm and row; seed {}; 0.5: no difference",
            self.summary.replicates, self.summary.seed
        )
    }
}

/// The number of rows: `none`, one per switch, `all`.
pub fn rows() -> usize {
    SWITCHES.len() + 2
}

/// The mechanisms of every row, with the row's name.
pub fn variants(base: Mechanisms) -> Vec<(String, Mechanisms)> {
    let mut v = vec![("none".to_string(), base)];
    for s in SWITCHES {
        let mut m = base;
        s.turn_off(&mut m);
        v.push((s.name.to_string(), m));
    }
    let mut all = base;
    for s in SWITCHES {
        s.turn_off(&mut all);
    }
    v.push(("all".to_string(), all));
    v
}

pub(crate) fn ablation(
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let mut rows = Vec::new();
    let mut cap_ticks = 0;
    let mut replays = Vec::new();
    // Only row `none` is replayed.
    let unreplayed = Options {
        replays: 0,
        arms: Vec::new(),
        ..opts.clone()
    };
    for (name, mechanisms) in variants(config.published) {
        let mut c = config.clone();
        c.published = mechanisms;
        let row_opts = if name == "none" { opts } else { &unreplayed };
        let cmp = compare(Model::Published, "ablation", c, row_opts, progress)?;
        let s = &cmp.summary;
        if name == "none" {
            cap_ticks = s.cap_ticks;
            replays = cmp.replays.clone();
        }
        rows.push(AblationRow {
            mechanism: name,
            cdm_median_ticks: s.arms.cdm.median_ticks(),
            threshold_median_ticks: s.arms.threshold.median_ticks(),
            p: s.mann_whitney_p,
            a: s.vargha_delaney_a,
            a_lo: s.a_ci95[0],
            a_hi: s.a_ci95[1],
            censored_cdm: s.arms.cdm.censored,
            censored_threshold: s.arms.threshold.censored,
        });
    }
    let summary = AblationSummary {
        experiment: "ablation".into(),
        setup: config.setup.name().into(),
        replicates: opts.replicates,
        seed: opts.seed,
        cap_ticks,
        rows: rows.clone(),
    };
    Ok(Outcome::Ablation(Box::new(Ablation {
        config,
        summary,
        rows,
        replays,
    })))
}
