//! Turning an [`Outcome`] into its files, and writing files atomically.
//!
//! Every file is rendered in memory first; then each is written to a temporary file in the
//! target folder, and only when all temporary files are complete are they renamed into place.
//! An interrupted or failed run therefore never leaves a half-written file, and a failure
//! before the renames leaves no file at all.

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use crate::experiment::{Arm, Outcome, SimError, SimErrorKind};
use crate::plot;
use crate::run::RunResult;

/// A rendered output file: its name in the output folder and its contents.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct File {
    /// File name (no folder).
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

/// Renders every output file of `outcome`.
///
/// # Errors
/// Encoding or drawing errors.
pub fn render(outcome: &Outcome) -> Result<Vec<File>, SimError> {
    match outcome {
        Outcome::Comparison(c) => {
            let s = &c.summary;
            let title = format!(
                "{}: survival, {} replicates per arm",
                s.experiment, s.replicates
            );
            let p = if s.mann_whitney_p < 0.001 {
                format!("{:.1e}", s.mann_whitney_p)
            } else {
                format!("{:.3}", s.mann_whitney_p)
            };
            let sub = format!(
                "Mann–Whitney–Wilcoxon p = {p}, Vargha–Delaney A = {:.2} (95% CI {:.2}–{:.2}); seed {}; dashed: the cap",
                s.vargha_delaney_a, s.a_ci95[0], s.a_ci95[1], s.seed
            );
            let runs: Vec<(String, &RunResult)> = c
                .recorded
                .iter()
                .map(|(arm, r)| {
                    let label = match arm {
                        Arm::Cdm => "CDM, replicate 0",
                        Arm::Threshold => "threshold, replicate 0",
                    };
                    (label.to_string(), r)
                })
                .collect();
            Ok(vec![
                json("summary.json", &c.summary)?,
                csv("survival.csv", &c.rows)?,
                svg(
                    "boxplot.svg",
                    plot::boxplot(
                        &title,
                        &sub,
                        &[
                            ("cdm", &s.arms.cdm.survival_minutes),
                            ("threshold", &s.arms.threshold.survival_minutes),
                        ],
                        s.cap_minutes,
                    )?,
                ),
                svg(
                    "trace.svg",
                    plot::trace(
                        &format!("{}: robot path, coloured by behaviour", s.experiment),
                        &c.config,
                        &runs,
                    )?,
                ),
                svg(
                    "timeline.svg",
                    plot::timeline(
                        &format!("{}: internal sensors and decisions", s.experiment),
                        &c.config,
                        &runs,
                    )?,
                ),
            ])
        }
        Outcome::Training(t) => {
            let runs = vec![("training, replicate 0".to_string(), &t.recorded)];
            Ok(vec![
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
            ])
        }
        Outcome::Traversal(t) => {
            let arms: Vec<(String, &[f64])> = t
                .summary
                .targets
                .iter()
                .map(|a| {
                    (
                        format!("to {} ({})", crate::config::channel_name(a.channel), a.need),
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
            Ok(vec![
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
            ])
        }
    }
}

/// Writes `files` into `dir` atomically (see the module doc), creating `dir` if needed. If
/// anything fails before the renames, nothing is left behind (a folder created here is
/// removed again).
///
/// # Errors
/// [`SimErrorKind::Io`] with a message naming the folder or file.
pub fn write_all(dir: &Path, files: &[File]) -> Result<(), SimError> {
    let io = |what: String| {
        move |e: std::io::Error| SimError::new(SimErrorKind::Io, format!("{what}: {e}"))
    };
    let existed = dir.exists();
    if existed && !dir.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!("output folder {} is not a folder", dir.display()),
        ));
    }
    std::fs::create_dir_all(dir)
        .map_err(io(format!("cannot create output folder {}", dir.display())))?;
    let staged: Result<Vec<_>, SimError> = files
        .iter()
        .map(|f| {
            let prefix = format!(".{}.", f.name);
            let mut builder = tempfile::Builder::new();
            builder.prefix(&prefix).suffix(".tmp");
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                builder.permissions(std::fs::Permissions::from_mode(0o644));
            }
            let mut tmp = builder.tempfile_in(dir).map_err(io(format!(
                "cannot write to output folder {}",
                dir.display()
            )))?;
            tmp.write_all(&f.bytes)
                .and_then(|()| tmp.as_file().sync_all())
                .map_err(io(format!("cannot write {}", dir.join(&f.name).display())))?;
            Ok((tmp, f))
        })
        .collect();
    let staged = match staged {
        Ok(s) => s,
        Err(e) => {
            if !existed {
                let _ = std::fs::remove_dir(dir);
            }
            return Err(e);
        }
    };
    for (tmp, f) in staged {
        let target = dir.join(&f.name);
        tmp.persist(&target).map_err(|e| {
            SimError::new(
                SimErrorKind::Io,
                format!("cannot write {}: {}", target.display(), e.error),
            )
        })?;
    }
    Ok(())
}

/// Checks, without leaving anything behind, that `dir` can be written: it is a folder (or
/// does not exist yet and its nearest existing ancestor is a folder) and a temporary file can
/// be created there. Used before a long run so that a bad `--out` fails at once.
///
/// # Errors
/// [`SimErrorKind::Io`] naming the folder.
pub fn check_writable(dir: &Path) -> Result<(), SimError> {
    let mut probe = dir;
    while !probe.exists() {
        match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => probe = p,
            _ => {
                probe = Path::new(".");
                break;
            }
        }
    }
    if !probe.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            if probe == dir {
                format!("output folder {} is not a folder", dir.display())
            } else {
                format!(
                    "cannot create output folder {}: {} is not a folder",
                    dir.display(),
                    probe.display()
                )
            },
        ));
    }
    tempfile::Builder::new()
        .prefix(".cogsis-sim-probe.")
        .tempfile_in(probe)
        .map(drop)
        .map_err(|e| {
            SimError::new(
                SimErrorKind::Io,
                format!("cannot write to output folder {}: {e}", dir.display()),
            )
        })
}

/// Writes one file atomically (temporary file in the same folder, then rename).
///
/// # Errors
/// [`SimErrorKind::Io`] naming the path.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| {
            SimError::new(
                SimErrorKind::Io,
                format!("{} is not a file name", path.display()),
            )
        })?;
    if !dir.is_dir() {
        return Err(SimError::new(
            SimErrorKind::Io,
            format!(
                "cannot write {}: folder {} does not exist",
                path.display(),
                dir.display()
            ),
        ));
    }
    let files = [File {
        name,
        bytes: bytes.to_vec(),
    }];
    write_all(&dir, &files)
}
