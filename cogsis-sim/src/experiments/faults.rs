//! `faults`: both arms under each kind of sensor fault ([`crate::config::faults`]) at
//! growing sizes, in the intended model: where does the CDM keep its robot alive longer than
//! the threshold control, and where does a fault hurt one arm more than the other?
//!
//! Every kind is applied to every channel (light faults) or every need's sensor (internal
//! faults) of the configuration, one kind at a time, at [`LEVELS`]' sizes; size 0 is the
//! configuration without the fault. Every level runs the same replicate seeds (paired across
//! levels as across arms), so the size-0 rows of all kinds are the same runs.

use serde::Serialize;

use crate::config::{Config, InternalFault, LightFault};
use crate::error::SimError;
use crate::experiments::comparison::compare_with;
use crate::experiments::{Model, Options, Outcome};
use crate::stats;

/// The fault kinds and the sizes each is run at.
///
/// - `noise`: Gaussian noise on every light channel, σ in light units (a lamp gives 159.6).
/// - `dropout`: probability that a light reading is missing (the last one is held).
/// - `stuck`: minutes before the cap from which every light channel reads 0 (0: never).
/// - `drift`: every internal sensor drifts up, units of its variable per minute (charge and
///   temperature are read as higher than they are).
pub const LEVELS: [(&str, &str, [f64; 5]); 4] = [
    (
        "noise",
        "light noise σ (light units)",
        [0.0, 10.0, 20.0, 40.0, 80.0],
    ),
    (
        "dropout",
        "light dropout (probability per reading)",
        [0.0, 0.25, 0.5, 0.75, 0.9],
    ),
    (
        "stuck",
        "light stuck at 0 for the last … minutes of the cap",
        [0.0, 5.0, 10.0, 20.0, 29.0],
    ),
    (
        "drift",
        "internal sensors drift up (units per minute)",
        [0.0, 0.05, 0.1, 0.2, 0.4],
    ),
];

/// One kind at one size: a row of `faults.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultRow {
    /// The kind (`noise`, `dropout`, `stuck`, `drift`).
    pub fault: String,
    /// Its size (see [`LEVELS`]).
    pub size: f64,
    /// Median survival of the CDM arm, minutes.
    pub cdm_median_minutes: f64,
    /// Median survival of the threshold arm, minutes.
    pub threshold_median_minutes: f64,
    /// CDM replicates alive at the cap.
    pub censored_cdm: usize,
    /// Threshold replicates alive at the cap.
    pub censored_threshold: usize,
    /// Two-sided Mann–Whitney p.
    pub p: f64,
    /// Vargha–Delaney A, X = CDM.
    pub a: f64,
    /// Lower end of A's 95 % interval.
    pub a_lo: f64,
    /// Upper end.
    pub a_hi: f64,
}

/// `summary.json` of `faults`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultsSummary {
    /// `"faults"`.
    pub experiment: String,
    /// The setup of the configuration.
    pub setup: String,
    /// `"intended"`.
    pub model: String,
    /// Replicates per arm and row.
    pub replicates: usize,
    /// Experiment seed.
    pub seed: u64,
    /// The rows of `faults.csv`.
    pub rows: Vec<FaultRow>,
}

/// A faults outcome.
#[derive(Debug, Clone)]
pub struct Faults {
    /// The configuration without faults.
    pub config: Config,
    /// `summary.json`.
    pub summary: FaultsSummary,
}

/// `base` with the fault `kind` at `size` on every channel or need sensor.
///
/// # Errors
/// An unknown kind (not in [`LEVELS`]).
pub fn with_fault(base: &Config, kind: &str, size: f64) -> Result<Config, SimError> {
    let mut c = base.clone();
    if size == 0.0 {
        return Ok(c);
    }
    let light = |f: &dyn Fn(&str) -> LightFault| -> Vec<LightFault> {
        base.channels.iter().map(|ch| f(ch)).collect()
    };
    match kind {
        "noise" => {
            c.faults.light.extend(light(&|ch| LightFault {
                channel: ch.into(),
                noise_sd: size,
                ..LightFault::default()
            }));
        }
        "dropout" => {
            c.faults.light.extend(light(&|ch| LightFault {
                channel: ch.into(),
                dropout: size,
                ..LightFault::default()
            }));
        }
        "stuck" => {
            let from = (base.timing.cap - size * 60.0).max(0.0);
            c.faults.light.extend(light(&|ch| LightFault {
                channel: ch.into(),
                stuck_at: Some(0.0),
                stuck_from: from,
                ..LightFault::default()
            }));
        }
        "drift" => {
            c.faults
                .internal
                .extend(base.needs.iter().map(|n| InternalFault {
                    need: n.name.clone(),
                    drift_per_minute: size,
                    ..InternalFault::default()
                }));
        }
        other => {
            return Err(SimError::new(
                crate::error::SimErrorKind::Invalid,
                format!("unknown fault kind {other}"),
            ));
        }
    }
    c.validate()?;
    Ok(c)
}

pub(crate) fn faults(
    config: Config,
    opts: &Options,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome, SimError> {
    let mut rows = Vec::new();
    let quiet = Options {
        replays: 0,
        arms: Vec::new(),
        ..opts.clone()
    };
    for (kind, _, sizes) in LEVELS {
        for size in sizes {
            let c = with_fault(&config, kind, size)?;
            let cmp = compare_with(Model::Intended, "faults", c, &quiet, false, progress)?;
            let s = &cmp.summary;
            rows.push(FaultRow {
                fault: kind.into(),
                size,
                cdm_median_minutes: stats::median(&s.arms.cdm.survival_minutes),
                threshold_median_minutes: stats::median(&s.arms.threshold.survival_minutes),
                censored_cdm: s.arms.cdm.censored,
                censored_threshold: s.arms.threshold.censored,
                p: s.mann_whitney_p,
                a: s.vargha_delaney_a,
                a_lo: s.a_ci95[0],
                a_hi: s.a_ci95[1],
            });
        }
    }
    let summary = FaultsSummary {
        experiment: "faults".into(),
        setup: config.setup.name().into(),
        model: "intended".into(),
        replicates: opts.replicates,
        seed: opts.seed,
        rows,
    };
    Ok(Outcome::Faults(Box::new(Faults { config, summary })))
}

/// The runs `faults` makes: both arms at every size of every kind.
pub fn runs(replicates: usize) -> usize {
    2 * LEVELS.iter().map(|l| l.2.len()).sum::<usize>() * replicates
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faults_are_applied_to_every_channel_and_need() {
        let base = Config::homeostasis();
        assert_eq!(with_fault(&base, "noise", 0.0).unwrap(), base);
        let c = with_fault(&base, "dropout", 0.5).unwrap();
        assert_eq!(c.faults.light.len(), 3);
        assert!(c.faults.light.iter().all(|f| f.dropout == 0.5));
        let c = with_fault(&base, "stuck", 10.0).unwrap();
        assert!(c.faults.light.iter().all(|f| f.stuck_from == 1140.0));
        let c = with_fault(&base, "drift", 0.1).unwrap();
        assert_eq!(c.faults.internal.len(), 2);
        assert!(with_fault(&base, "gremlins", 1.0).is_err());
        assert_eq!(runs(10), 2 * 20 * 10);
    }
}
