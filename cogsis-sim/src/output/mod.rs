//! What a run leaves behind: an [`Outcome`] rendered into its files (JSON, CSV, SVG plots,
//! the replay page [`replay`]), the tables printed on stdout ([`table`]), and the
//! all-or-nothing publishing of a result set ([`files`]).

use serde::Serialize;

pub mod files;
pub mod plot;
pub mod replay;
pub mod table;

pub use files::{check_writable, publish, write_all, write_file};

use crate::config::num;
use crate::error::{SimError, SimErrorKind};
use crate::experiments::relocation::Memory;
use crate::experiments::sweep::{self, SweepSummary};
use crate::experiments::{Ablation, Comparison, Model, Outcome, Replayed};
use crate::models::published::light::Light;
use crate::models::{Arm, RunResult};

/// The relocation box plot's width, px: six boxes with labels such as "threshold, all
/// recalled" (the other box plots are 560 px wide).
const RELOCATION_PLOT_WIDTH: u32 = 960;

/// A rendered output file: its name in the output folder and its contents.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct File {
    /// File name relative to the output folder (`summary.json`, `published/summary.json`).
    pub name: String,
    /// Contents.
    pub bytes: Vec<u8>,
}

fn json<T: Serialize>(name: &str, value: &T) -> Result<File, SimError> {
    let mut bytes = serde_json::to_vec_pretty(value)
        .map_err(|e| SimError::new(SimErrorKind::Io, format!("cannot encode {name}: {e}")))?;
    bytes.push(b'\n');
    Ok(File {
        name: name.into(),
        bytes,
    })
}

fn csv<T: Serialize>(name: &str, rows: &[T]) -> Result<File, SimError> {
    let e = |e: csv::Error| SimError::new(SimErrorKind::Io, format!("cannot encode {name}: {e}"));
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(e)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|x| SimError::new(SimErrorKind::Io, format!("cannot encode {name}: {x}")))?;
    Ok(File {
        name: name.into(),
        bytes,
    })
}

fn svg(name: &str, text: String) -> File {
    File {
        name: name.into(),
        bytes: text.into_bytes(),
    }
}

fn named(prefix: &str, name: &str) -> String {
    format!("{prefix}{name}")
}

/// The files of one model's comparison, their names under `prefix` (`""` or `"published/"`).
fn comparison_files(c: &Comparison, prefix: &str) -> Result<Vec<File>, SimError> {
    let s = &c.summary;
    let title = format!(
        "{}, {} model: survival, {} replicates per arm",
        s.experiment, s.model, s.replicates
    );
    let sub = format!(
        "p = {}, A = {:.2} (95% CI {:.2}–{:.2}){}; seed {}; dashed: cap",
        table::p_text(s.mann_whitney_p),
        s.vargha_delaney_a,
        s.a_ci95[0],
        s.a_ci95[1],
        s.paper
            .map_or(String::new(), |p| format!(", paper A = {:.2}", p.a)),
        s.seed
    );
    let runs: Vec<(String, &RunResult)> = c
        .recorded
        .iter()
        .map(|(arm, r)| {
            let label = match arm {
                Arm::Cdm => "CDM, replicate 0",
                Arm::Threshold => "threshold, replicate 0",
                Arm::Ensemble => "ensemble (support-weighted), replicate 0",
                Arm::EnsembleMajority => "ensemble (majority), replicate 0",
                Arm::Wta => "winner-take-all, replicate 0",
            };
            (label.to_string(), r)
        })
        .collect();
    Ok([
        json(&named(prefix, "summary.json"), &c.summary)?,
        csv(&named(prefix, "survival.csv"), &c.rows)?,
        svg(
            &named(prefix, "boxplot.svg"),
            plot::boxplot(
                &title,
                &sub,
                &s.arms
                    .list()
                    .into_iter()
                    .map(|(a, arm)| (a.name(), arm.survival_minutes.as_slice()))
                    .collect::<Vec<_>>(),
                s.cap_minutes,
            )?,
        ),
        svg(&named(prefix, "trace.svg"), {
            let title = format!(
                "{}, {} model: robot path over the light it senses, coloured by behaviour",
                s.experiment, s.model
            );
            match c.model {
                Model::Intended => plot::trace(&title, &c.config, &runs)?,
                Model::Published => {
                    let sensed = Light::new(&c.config);
                    let (cx, cy) = (c.config.arena.width / 2.0, c.config.arena.height / 2.0);
                    plot::trace_in(&title, &c.config, &runs, &|x, y| {
                        crate::config::rgb_light(sensed.read([x - cx, y - cy]))
                    })?
                }
            }
        }),
        svg(
            &named(prefix, "timeline.svg"),
            plot::timeline(
                &format!(
                    "{}, {} model: internal sensors and decisions",
                    s.experiment, s.model
                ),
                &c.config,
                &runs,
            )?,
        ),
    ]
    .into_iter()
    .chain(replay_file(
        prefix,
        &format!("{}, {} model: replay", s.experiment, s.model),
        &format!(
            "{} replicates per arm, seed {}; {}; p = {}, A = {:.2}",
            s.replicates,
            s.seed,
            replayed_text(&c.replays, "of each arm"),
            table::p_text(s.mann_whitney_p),
            s.vargha_delaney_a,
        ),
        c.model,
        &c.config,
        &c.replays,
    )?)
    .collect())
}

fn ablation_files(a: &Ablation) -> Result<Vec<File>, SimError> {
    let mut files = vec![
        json("summary.json", &a.summary)?,
        csv("ablation.csv", &a.rows)?,
        svg(
            "ablation.svg",
            plot::forest(&a.title(), &a.subtitle(), &a.rows)?,
        ),
    ];
    files.extend(replay_file(
        "",
        &format!(
            "ablation, {} setup: replay of row none (the published model as is)",
            a.summary.setup
        ),
        &format!(
            "{} replicates per arm and row, seed {}",
            a.summary.replicates, a.summary.seed
        ),
        Model::Published,
        &a.config,
        &a.replays,
    )?);
    Ok(files)
}

fn faults_files(f: &crate::experiments::faults::Faults) -> Result<Vec<File>, SimError> {
    use crate::experiments::faults::LEVELS;
    use plot::sweep::{Estimate, line};
    let s = &f.summary;
    let mut files = vec![json("summary.json", s)?, csv("faults.csv", &s.rows)?];
    for (kind, desc, _) in LEVELS {
        let rows: Vec<_> = s.rows.iter().filter(|r| r.fault == kind).collect();
        let sizes: Vec<f64> = rows.iter().map(|r| r.size).collect();
        let labels: Vec<String> = sizes.iter().map(|&v| num(v)).collect();
        let cells: Vec<Estimate> = rows
            .iter()
            .map(|r| Estimate {
                a: r.a,
                lo: r.a_lo,
                hi: r.a_hi,
            })
            .collect();
        let title = format!("faults, {} setup, intended model: {kind}", s.setup);
        let sub = format!(
            "A (CDM vs threshold) with its 95% interval; {} replicates per arm and size, seed {}",
            s.replicates, s.seed
        );
        files.push(svg(
            &format!("faults-{kind}.svg"),
            line(&title, &sub, desc, &labels, Some(&sizes), &cells)?,
        ));
    }
    Ok(files)
}

/// `replay.html` of one sweep cell (`sweep --replay CELL`), its varied values in the title.
///
/// # Errors
/// Encoding errors.
pub fn cell_replay(
    c: &Comparison,
    cell: usize,
    values: &[serde_json::Value],
) -> Result<Option<File>, SimError> {
    let s = &c.summary;
    let shown: Vec<String> = values.iter().map(sweep::value_text).collect();
    replay_file(
        "",
        &format!(
            "sweep, {} model: replay of cell {cell} ({})",
            s.model,
            shown.join(", ")
        ),
        &format!(
            "{} replicates per arm, cell seed {}; {}; p = {}, A = {:.2}",
            s.replicates,
            s.seed,
            replayed_text(&c.replays, "of each arm"),
            table::p_text(s.mann_whitney_p),
            s.vargha_delaney_a,
        ),
        c.model,
        &c.config,
        &c.replays,
    )
}

/// `replay.html` under `prefix` for `runs` (none if there are none to replay).
fn replay_file(
    prefix: &str,
    title: &str,
    subtitle: &str,
    model: Model,
    config: &crate::config::Config,
    runs: &[Replayed],
) -> Result<Option<File>, SimError> {
    if runs.is_empty() {
        return Ok(None);
    }
    let data = replay::page_data(title, subtitle, model, config, runs);
    Ok(Some(File {
        name: named(prefix, replay::FILE),
        bytes: replay::page(&data)?.into_bytes(),
    }))
}

/// "replicates 0–1 of each arm", "replicate 0", …
fn replayed_text(runs: &[Replayed], per: &str) -> String {
    let last = runs.iter().map(|r| r.replicate).max().unwrap_or(0);
    let which = if last == 0 {
        "replayed: replicate 0".to_string()
    } else {
        format!("replayed: replicates 0–{last}")
    };
    if per.is_empty() {
        which
    } else {
        format!("{which} {per}")
    }
}

/// The rows of `sweep.csv`: `cell`, one column per varied field (named by its path), both
/// arms' medians (minutes) and censored shares, p, A, its interval, the verdict, and the
/// failures per arm (`charge:3 temperature:1`).
fn sweep_csv(s: &SweepSummary) -> Result<File, SimError> {
    let e =
        |e: csv::Error| SimError::new(SimErrorKind::Io, format!("cannot encode sweep.csv: {e}"));
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["cell".to_string()];
    header.extend(s.vary.iter().map(|a| a.path.clone()));
    header.extend(
        [
            "cdm_median_minutes",
            "threshold_median_minutes",
            "cdm_censored",
            "threshold_censored",
            "p",
            "a",
            "a_lo",
            "a_hi",
            "better",
            "cdm_failures",
            "threshold_failures",
        ]
        .map(String::from),
    );
    w.write_record(&header).map_err(e)?;
    let failures = |m: &std::collections::BTreeMap<String, usize>| {
        m.iter()
            .map(|(k, v)| format!("{k}:{v}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for c in &s.cells {
        let mut row = vec![c.cell.to_string()];
        row.extend(c.values.iter().map(sweep::value_text));
        row.extend(
            [
                c.cdm_median_minutes,
                c.threshold_median_minutes,
                c.cdm_censored,
                c.threshold_censored,
                c.p,
                c.a,
                c.a_lo,
                c.a_hi,
            ]
            .map(num),
        );
        row.push(c.better.clone());
        row.push(failures(&c.cdm_failures));
        row.push(failures(&c.threshold_failures));
        w.write_record(&row).map_err(e)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|x| SimError::new(SimErrorKind::Io, format!("cannot encode sweep.csv: {x}")))?;
    Ok(File {
        name: "sweep.csv".into(),
        bytes,
    })
}

/// Renders the files of a sweep: `sweep.csv` and `sweep.json`, and once every cell is there
/// (not for a shard) `heatmap.svg` of A over two varied fields or `line.svg` over one (more
/// fields: no plot).
///
/// # Errors
/// Encoding or drawing errors.
pub fn render_sweep(s: &SweepSummary) -> Result<Vec<File>, SimError> {
    use plot::sweep::{Estimate, heatmap, line};
    let mut files = vec![sweep_csv(s)?, json("sweep.json", s)?];
    if !s.complete() {
        return Ok(files);
    }
    let estimates: Vec<Estimate> = s
        .cells
        .iter()
        .map(|c| Estimate {
            a: c.a,
            lo: c.a_lo,
            hi: c.a_hi,
        })
        .collect();
    let (name, labels) = (sweep::dimension_name, sweep::dimension_labels);
    match sweep::dimensions(&s.vary).as_slice() {
        [x] => {
            let numeric: Option<Vec<f64>> =
                x[0].values.iter().map(serde_json::Value::as_f64).collect();
            files.push(svg(
                "line.svg",
                line(
                    &s.title(),
                    &s.subtitle(),
                    &name(x),
                    &labels(x),
                    numeric.as_deref(),
                    &estimates,
                )?,
            ));
        }
        [x, y] => {
            let sub = format!(
                "{}; framed, *: the interval excludes 0.5; blue: CDM longer",
                s.subtitle()
            );
            files.push(svg(
                "heatmap.svg",
                heatmap(
                    &s.title(),
                    &sub,
                    (&name(x), &labels(x)),
                    (&name(y), &labels(y)),
                    &estimates,
                )?,
            ));
        }
        _ => {}
    }
    Ok(files)
}

/// Renders every output file of `outcome`.
///
/// # Errors
/// Encoding or drawing errors.
pub fn render(outcome: &Outcome) -> Result<Vec<File>, SimError> {
    match outcome {
        Outcome::Comparison(list) => {
            let mut files = Vec::new();
            let nested = list.len() > 1;
            for c in list {
                let prefix = if nested {
                    format!("{}/", c.model.name())
                } else {
                    String::new()
                };
                files.extend(comparison_files(c, &prefix)?);
            }
            Ok(files)
        }
        Outcome::Ablation(a) => ablation_files(a),
        Outcome::Faults(f) => faults_files(f),
        Outcome::Relocation(r) => {
            let s = &r.summary;
            let groups: Vec<(String, Vec<f64>)> = s
                .groups
                .iter()
                .map(|g| {
                    let memory = match g.memory {
                        Memory::Never => "never",
                        Memory::AllRecalled => "all recalled",
                        Memory::Sought => "sought",
                    };
                    let label = format!("{}, {memory}", g.arm);
                    let v = r
                        .rows
                        .iter()
                        .filter(|x| x.arm == g.arm && x.memory == g.memory)
                        .map(|x| x.survival_minutes)
                        .collect();
                    (label, v)
                })
                .collect();
            let arms: Vec<(&str, &[f64])> = groups
                .iter()
                .map(|(l, v)| (l.as_str(), v.as_slice()))
                .collect();
            let cap = r.config.timing.cap / 60.0;
            Ok(vec![
                json("summary.json", s)?,
                csv("relocation.csv", &r.rows)?,
                svg(
                    "boxplot.svg",
                    plot::boxplot_wide(
                        &format!(
                            "relocation, intended model: the charger moves at {} min",
                            num(s.move_minutes)
                        ),
                        &format!(
                            "survival, {} replicates per arm and memory, seed {}; forgetting after {} ticks at every recalled colour (all recalled) or at the sought one (sought); dashed: cap",
                            s.replicates, s.seed, s.forget_after_ticks
                        ),
                        &arms,
                        cap,
                        RELOCATION_PLOT_WIDTH,
                    )?,
                ),
            ])
        }
        Outcome::Sharing(r) => {
            let s = &r.summary;
            Ok(vec![
                json("summary.json", s)?,
                csv("sharing.csv", &r.rows)?,
                svg(
                    "paths.svg",
                    plot::swarm::paths(
                        &format!(
                            "sharing ({}), replicate 0: {} robots' paths",
                            s.policy, s.robots
                        ),
                        &r.config,
                        &r.paths,
                    )?,
                ),
                svg(
                    "knowledge.svg",
                    plot::swarm::knowledge(
                        &format!(
                            "share of {} robots knowing each association, mean of {} replicates",
                            s.robots, s.replicates
                        ),
                        &r.config,
                        &r.labels,
                        &r.times,
                        &[
                            ("no sharing", r.knowledge[0].as_slice()),
                            (s.policy.as_str(), r.knowledge[1].as_slice()),
                        ],
                    )?,
                ),
            ])
        }
        Outcome::Training(t) => {
            let runs = vec![("training, replicate 0".to_string(), &t.recorded)];
            Ok([
                json("summary.json", &t.summary)?,
                csv("training.csv", &t.rows)?,
                svg(
                    "trace.svg",
                    plot::trace("training: robot path, online learning on", &t.config, &runs)?,
                ),
                svg(
                    "timeline.svg",
                    plot::timeline("training: internal sensors and decisions", &t.config, &runs)?,
                ),
            ]
            .into_iter()
            .chain(replay_file(
                "",
                "training: replay (online learning on)",
                &format!(
                    "{} replicates; {}",
                    t.summary.replicates,
                    replayed_text(&t.replays, "")
                ),
                Model::Intended,
                &t.config,
                &t.replays,
            )?)
            .collect())
        }
        Outcome::Traversal(t) => {
            let arms: Vec<(String, &[f64])> = t
                .summary
                .targets
                .iter()
                .map(|a| {
                    (
                        format!("to {} ({})", a.channel, a.need),
                        a.traversal_seconds.as_slice(),
                    )
                })
                .collect();
            let arm_refs: Vec<(&str, &[f64])> =
                arms.iter().map(|(n, d)| (n.as_str(), *d)).collect();
            let cap = arms
                .iter()
                .flat_map(|a| a.1.iter().copied())
                .fold(60.0f64, f64::max);
            let runs: Vec<(String, &RunResult)> = t
                .recorded
                .iter()
                .map(|(n, r)| (format!("seeking the {n} zone, replicate 0"), r))
                .collect();
            let sub = format!(
                "seconds to reach the lamp's zone from the other lamp; paper: upper quartile 45 s, budget 54 s; seed {}",
                t.summary.seed
            );
            Ok([
                json("summary.json", &t.summary)?,
                svg(
                    "boxplot.svg",
                    plot::boxplot_seconds(
                        &format!("traversal: {} replicates per lamp", t.summary.replicates),
                        &sub,
                        &arm_refs,
                        cap,
                    )?,
                ),
                svg(
                    "trace.svg",
                    plot::trace("traversal: robot path", &t.config, &runs)?,
                ),
            ]
            .into_iter()
            .chain(replay_file(
                "",
                "traversal: replay",
                &format!(
                    "{} replicates per lamp, seed {}; {}",
                    t.summary.replicates,
                    t.summary.seed,
                    replayed_text(&t.replays, "per lamp")
                ),
                Model::Intended,
                &t.config,
                &t.replays,
            )?)
            .collect())
        }
    }
}
