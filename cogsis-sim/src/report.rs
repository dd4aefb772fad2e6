//! Readable text tables of an experiment's outcome (what the CLI prints).

use std::fmt::Write;
use std::time::Duration;

use crate::experiment::{Outcome, Row};
use crate::stats::{self, Method};

fn arm_line(out: &mut String, name: &str, minutes: &[f64], rows: &[Row], arm: &str) {
    let q = stats::quartiles(minutes);
    let mut causes: Vec<(String, usize)> = Vec::new();
    for r in rows.iter().filter(|r| r.arm == arm) {
        match causes.iter_mut().find(|c| c.0 == r.cause) {
            Some(c) => c.1 += 1,
            None => causes.push((r.cause.clone(), 1)),
        }
    }
    causes.sort();
    let causes: Vec<String> = causes.iter().map(|(c, n)| format!("{c} {n}")).collect();
    let _ = writeln!(
        out,
        "  {name:<10} {:>7.2} {:>7.2} {:>7.2} {:>7.2} {:>7.2}   {}",
        minutes.iter().copied().fold(f64::INFINITY, f64::min),
        q[0],
        q[1],
        q[2],
        minutes.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        causes.join(", ")
    );
}

/// The table for `outcome`, with the wall time of the run, its worker threads and the
/// controller's name.
pub fn table(outcome: &Outcome, elapsed: Duration, jobs: usize, controller: &str) -> String {
    let mut out = String::new();
    let secs = elapsed.as_secs_f64();
    let jobs = format!("{jobs} jobs, {controller} controller");
    match outcome {
        Outcome::Comparison(c) => {
            let s = &c.summary;
            let _ = writeln!(
                out,
                "{}: {} replicates per arm, seed {}, cap {} min ({secs:.2} s wall, {jobs})",
                s.experiment, s.replicates, s.seed, s.cap_minutes
            );
            let _ = writeln!(
                out,
                "  {:<10} {:>7} {:>7} {:>7} {:>7} {:>7}   end of run",
                "arm", "min", "q1", "median", "q3", "max"
            );
            arm_line(
                &mut out,
                "cdm",
                &s.arms.cdm.survival_minutes,
                &c.rows,
                "cdm",
            );
            arm_line(
                &mut out,
                "threshold",
                &s.arms.threshold.survival_minutes,
                &c.rows,
                "threshold",
            );
            let method = match c.method {
                Method::Exact => "exact",
                Method::Normal => "normal approx., tie + continuity corrected",
            };
            let _ = writeln!(
                out,
                "  Mann-Whitney-Wilcoxon p = {:.4} ({method}); Vargha-Delaney A = {:.3}, 95% bootstrap CI [{:.3}, {:.3}]",
                s.mann_whitney_p, s.vargha_delaney_a, s.a_ci95[0], s.a_ci95[1]
            );
            let paper = match s.experiment.as_str() {
                "homeostasis" => Some("25 per arm: p = 0.005, A = 0.73"),
                "conflict" => Some("26 per arm: p = 0.002, A = 0.74"),
                _ => None,
            };
            if let Some(p) = paper {
                let _ = writeln!(out, "  paper (published simulation), {p}");
            }
        }
        Outcome::Training(t) => {
            let s = &t.summary;
            let _ = writeln!(
                out,
                "training: {} replicates ({secs:.2} s wall, {jobs}); memory rows charge, temperature; columns r g b",
                s.replicates
            );
            let _ = writeln!(out, "  expected {:?}", s.expected);
            for (r, m) in t.rows.iter().zip(&s.learned) {
                let when = r
                    .learned_minutes
                    .map_or("never".to_string(), |m| format!("{m:.2} min"));
                let _ = writeln!(
                    out,
                    "  replicate {:>3}: {:?} {} (learned at {when})",
                    r.replicate,
                    m,
                    if r.learned { "ok" } else { "WRONG" },
                );
            }
            let times: Vec<f64> = t.rows.iter().filter_map(|r| r.learned_minutes).collect();
            let _ = writeln!(
                out,
                "  success rate {:.2}; median time to learn {:.2} min",
                s.success_rate,
                stats::median(&times)
            );
        }
        Outcome::Traversal(t) => {
            let s = &t.summary;
            let _ = writeln!(
                out,
                "traversal: {} replicates per lamp, seed {} ({secs:.2} s wall, {jobs})",
                s.replicates, s.seed
            );
            let _ = writeln!(
                out,
                "  {:<22} {:>7} {:>7} {:>7} {:>8}",
                "target", "q1 (s)", "median", "q3", "reached"
            );
            for a in &s.targets {
                let _ = writeln!(
                    out,
                    "  {:<22} {:>7.1} {:>7.1} {:>7.1} {:>4}/{}",
                    format!(
                        "{} lamp ({})",
                        crate::config::channel_name(a.channel),
                        a.need
                    ),
                    a.quartiles[0],
                    a.quartiles[1],
                    a.quartiles[2],
                    a.reached,
                    s.replicates
                );
            }
            let _ = writeln!(
                out,
                "  paper (lab): upper quartile {} s; the control threshold 2.5 leaves {} s",
                s.paper_upper_quartile_seconds, s.threshold_budget_seconds
            );
        }
    }
    out
}
