//! Readable text tables of an experiment's outcome (what the CLI prints).

use std::fmt::Write;
use std::time::Duration;

use crate::experiments::comparison::ArmSummary;
use crate::experiments::sweep::{SweepSummary, value_text};
use crate::experiments::{Ablation, Comparison, Outcome, Row};
use crate::stats::{self, Method};

/// p for a table: three decimals, or scientific below 0.001.
pub fn p_text(p: f64) -> String {
    if p < 0.001 {
        format!("{p:.1e}")
    } else {
        format!("{p:.3}")
    }
}

/// A with its 95 % interval, `A = 0.783 [0.735, 0.832]`.
fn a_text(a: f64, ci: [f64; 2]) -> String {
    format!("A = {a:.3} [{:.3}, {:.3}]", ci[0], ci[1])
}

fn causes(rows: &[Row], arm: &str) -> String {
    let mut causes: Vec<(String, usize)> = Vec::new();
    for r in rows.iter().filter(|r| r.arm == arm) {
        match causes.iter_mut().find(|c| c.0 == r.cause) {
            Some(c) => c.1 += 1,
            None => causes.push((r.cause.clone(), 1)),
        }
    }
    causes.sort();
    let causes: Vec<String> = causes.iter().map(|(c, n)| format!("{c} {n}")).collect();
    causes.join(", ")
}

fn arm_line(out: &mut String, model: &str, name: &str, arm: &ArmSummary, rows: &[Row]) {
    let m = &arm.survival_minutes;
    let q = stats::quartiles(m);
    let _ = writeln!(
        out,
        "  {model:<10} {name:<17} {:>7.2} {:>7.2} {:>7.2} {:>7.2} {:>7.2} {:>8.0} {:>5}   {}",
        m.iter().copied().fold(f64::INFINITY, f64::min),
        q[0],
        q[1],
        q[2],
        m.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        arm.median_ticks(),
        arm.censored,
        causes(rows, name)
    );
}

/// The side-by-side table of one or more models' comparisons.
fn comparisons(out: &mut String, list: &[Comparison], secs: f64, jobs: &str) {
    let Some(first) = list.first() else {
        return;
    };
    let s = &first.summary;
    let _ = writeln!(
        out,
        "{}: {} replicates per arm, seed {} ({secs:.2} s wall, {jobs})",
        s.experiment, s.replicates, s.seed
    );
    let _ = writeln!(
        out,
        "  {:<10} {:<17} {:>7} {:>7} {:>7} {:>7} {:>7} {:>8} {:>5}   end of run",
        "model", "arm", "min", "q1", "median", "q3", "max", "ticks", "cap"
    );
    for c in list {
        let s = &c.summary;
        for (arm, summary) in s.arms.list() {
            arm_line(out, &s.model, arm.name(), summary, &c.rows);
        }
    }
    let _ = writeln!(
        out,
        "  (survival in minutes; ticks: median control ticks; cap: runs alive at the cap)"
    );
    for c in list {
        let s = &c.summary;
        let method = match c.method {
            Method::Exact => "exact",
            Method::Normal => "normal approx.",
        };
        let ticks = |a: &ArmSummary| {
            stats::median(
                &a.survival_ticks
                    .iter()
                    .map(|&t| t as f64)
                    .collect::<Vec<_>>(),
            )
        };
        let ratio = ticks(&s.arms.cdm) / ticks(&s.arms.threshold);
        let escapes = s.arms.cdm.escapes + s.arms.threshold.escapes;
        let _ = writeln!(
            out,
            "  {:<10} p = {} ({method}), {}, median ratio cdm/threshold {:.2}; cap {:.0} ticks = {:.1} min{}",
            s.model,
            p_text(s.mann_whitney_p),
            a_text(s.vargha_delaney_a, s.a_ci95),
            ratio,
            s.cap_ticks as f64,
            s.cap_minutes,
            if escapes > 0 {
                format!("; {escapes} wall escapes prevented")
            } else {
                String::new()
            }
        );
    }
    for c in list.iter().filter(|c| !c.summary.pairs.is_empty()) {
        let _ = writeln!(
            out,
            "  {} model, every pair (A: X outlives Y; p Holm-corrected over the {} pairs):",
            c.summary.model,
            c.summary.pairs.len()
        );
        for q in &c.summary.pairs {
            let _ = writeln!(
                out,
                "    {:<18} vs {:<18} {}, p = {}, Holm p = {}",
                q.x,
                q.y,
                a_text(q.a, q.a_ci95),
                p_text(q.p),
                p_text(q.p_holm)
            );
        }
    }
    if let Some(p) = &s.paper {
        let _ = writeln!(
            out,
            "  paper (published simulation), {} per arm: p = {}, A = {:.2}",
            p.replicates, p.p, p.a
        );
    }
}

fn ablation(out: &mut String, a: &Ablation, secs: f64, jobs: &str) {
    let s = &a.summary;
    let _ = writeln!(
        out,
        "ablation, {}: published model, {} replicates per arm and row, seed {} ({secs:.2} s wall, {jobs})",
        s.setup, s.replicates, s.seed
    );
    let _ = writeln!(
        out,
        "  {:<22} {:>9} {:>9} {:>9} {:>6} {:>15} {:>6} {:>6}",
        "mechanism off", "cdm med", "thr med", "p", "A", "A 95% CI", "cens c", "cens t"
    );
    for r in &a.rows {
        let _ = writeln!(
            out,
            "  {:<22} {:>9.0} {:>9.0} {:>9} {:>6.3} {:>15} {:>6} {:>6}",
            r.mechanism,
            r.cdm_median_ticks,
            r.threshold_median_ticks,
            p_text(r.p),
            r.a,
            format!("[{:.3}, {:.3}]", r.a_lo, r.a_hi),
            r.censored_cdm,
            r.censored_threshold
        );
    }
    let _ = writeln!(
        out,
        "  (medians in loops of 0.45 s; cens: runs alive at the cap of {} loops)",
        s.cap_ticks
    );
}

/// The table for `outcome`, with the wall time of the run and its worker threads.
pub fn table(outcome: &Outcome, elapsed: Duration, jobs: usize) -> String {
    let mut out = String::new();
    let secs = elapsed.as_secs_f64();
    let jobs = format!("{jobs} jobs");
    match outcome {
        Outcome::Comparison(list) => comparisons(&mut out, list, secs, &jobs),
        Outcome::Ablation(a) => ablation(&mut out, a, secs, &jobs),
        Outcome::Relocation(r) => {
            let s = &r.summary;
            let _ = writeln!(
                out,
                "relocation: the charger moves at {} min; {} replicates per arm and memory, seed {} ({secs:.2} s wall, {jobs})",
                crate::config::num(s.move_minutes),
                s.replicates,
                s.seed
            );
            let _ = writeln!(
                out,
                "  {:<10} {:<25} {:>8} {:>5} {:>8} {:>10} {:>14}",
                "arm", "memory", "median", "cap", "dead", "relearned", "relearn (min)"
            );
            for g in &s.groups {
                let _ = writeln!(
                    out,
                    "  {:<10} {:<25} {:>8.2} {:>5} {:>8} {:>9.0}% {:>14.2}",
                    g.arm,
                    g.memory.label(),
                    g.median_minutes,
                    g.censored,
                    g.died_before_move,
                    100.0 * g.relearned_share,
                    g.median_relearn_minutes
                );
            }
            for e in &s.coping {
                let _ = writeln!(
                    out,
                    "  {:<10} {:<25} against never forgets: {}, p = {}",
                    e.arm,
                    e.memory.label(),
                    a_text(e.a, e.a_ci95),
                    p_text(e.p)
                );
            }
            let _ = writeln!(
                out,
                "  (median survival in minutes; cap: alive at the cap; dead: died before the move; relearned: share of those alive at the move whose memory came to hold charge -> amber, the new charger's colour)"
            );
        }
        Outcome::Sharing(r) => {
            let s = &r.summary;
            let _ = writeln!(
                out,
                "sharing: {} untrained robots per arena learning online (CDM), sharing {} within {} cm; {} replicates per condition, seed {} ({secs:.2} s wall, {jobs})",
                s.robots,
                s.policy,
                crate::config::num(s.range_cm),
                s.replicates,
                s.seed
            );
            let _ = writeln!(
                out,
                "  {:<10} {:>8} {:>6} {:>12} {:>7} {:>8}",
                "sharing", "median", "cap", "knows (min)", "knew", "merges"
            );
            for g in &s.groups {
                let _ = writeln!(
                    out,
                    "  {:<10} {:>8.2} {:>6} {:>12.2} {:>6.0}% {:>8.1}",
                    g.condition,
                    g.median_minutes,
                    g.censored,
                    g.median_knows_minutes,
                    100.0 * g.knew_share,
                    g.merges_per_replicate
                );
            }
            for e in &s.effects {
                let _ = writeln!(
                    out,
                    "  {:<13} sharing against not: {}, p = {}",
                    e.measure,
                    a_text(e.a, e.a_ci95),
                    p_text(e.p)
                );
            }
            let _ = writeln!(
                out,
                "  (per robot: median survival in minutes; cap: robots alive at the cap; knows: median minutes until its image held the charger's association, never counted as the cap; knew: share that ever did; merges: images changed by a merge per replicate)"
            );
        }
        Outcome::Faults(f) => {
            let s = &f.summary;
            let _ = writeln!(
                out,
                "faults, {}: intended model, {} replicates per arm and size, seed {} ({secs:.2} s wall, {jobs})",
                s.setup, s.replicates, s.seed
            );
            let _ = writeln!(
                out,
                "  {:<8} {:>6} {:>9} {:>9} {:>9} {:>6} {:>15} {:>6} {:>6}",
                "fault", "size", "cdm med", "thr med", "p", "A", "A 95% CI", "cap c", "cap t"
            );
            for r in &s.rows {
                let _ = writeln!(
                    out,
                    "  {:<8} {:>6} {:>9.2} {:>9.2} {:>9} {:>6.3} {:>15} {:>6} {:>6}",
                    r.fault,
                    crate::config::num(r.size),
                    r.cdm_median_minutes,
                    r.threshold_median_minutes,
                    p_text(r.p),
                    r.a,
                    format!("[{:.3}, {:.3}]", r.a_lo, r.a_hi),
                    r.censored_cdm,
                    r.censored_threshold
                );
            }
            let _ = writeln!(out, "  (medians in minutes; cap: runs alive at the cap)");
        }
        Outcome::Training(t) => {
            let s = &t.summary;
            let _ = writeln!(
                out,
                "training: {} replicates ({secs:.2} s wall, {jobs}); memory rows {}; columns {}",
                s.replicates,
                s.needs.join(", "),
                s.channels.join(", ")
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
                    format!("{} lamp ({})", a.channel, a.need),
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

/// The table of a sweep (or of one shard of it, or a merge when `elapsed` is `None`): one
/// line per cell, then how many cells favour each arm.
pub fn sweep_table(s: &SweepSummary, elapsed: Option<Duration>, jobs: usize) -> String {
    let mut out = String::new();
    let shard = s.shard.map_or(String::new(), |k| {
        format!(
            " (shard {}/{}: {} of them)",
            k.index,
            k.count,
            s.cells.len()
        )
    });
    let timing = elapsed.map_or(String::new(), |e| {
        format!(" ({:.2} s wall, {jobs} jobs)", e.as_secs_f64())
    });
    let _ = writeln!(
        out,
        "sweep: {}, {} model, {} cells{shard} × {} replicates per arm, seed {}{timing}",
        s.preset.as_deref().unwrap_or(&s.setup),
        s.model,
        s.cells_total,
        s.replicates,
        s.seed
    );
    for x in &s.set {
        let _ = writeln!(out, "  set {} = {}", x.path, value_text(&x.value));
    }
    let widths: Vec<usize> = s
        .vary
        .iter()
        .map(|a| {
            a.values
                .iter()
                .map(|v| value_text(v).len())
                .chain([a.path.len()])
                .max()
                .unwrap_or(1)
        })
        .collect();
    let mut head = format!("  {:>5}", "cell");
    for (a, w) in s.vary.iter().zip(&widths) {
        let _ = write!(head, "  {:<w$}", a.path);
    }
    let _ = writeln!(
        out,
        "{head}  {:>7} {:>7} {:>5} {:>5} {:>8} {:>6} {:>15}  better",
        "cdm", "thr", "cdm@", "thr@", "p", "A", "A 95% CI"
    );
    let mut counts = [0usize; 3];
    for c in &s.cells {
        let mut line = format!("  {:>5}", c.cell);
        for (v, w) in c.values.iter().zip(&widths) {
            let _ = write!(line, "  {:<w$}", value_text(v));
        }
        let _ = writeln!(
            out,
            "{line}  {:>7.2} {:>7.2} {:>4.0}% {:>4.0}% {:>8} {:>6.3} {:>15}  {}",
            c.cdm_median_minutes,
            c.threshold_median_minutes,
            100.0 * c.cdm_censored,
            100.0 * c.threshold_censored,
            p_text(c.p),
            c.a,
            format!("[{:.3}, {:.3}]", c.a_lo, c.a_hi),
            c.better
        );
        match c.better.as_str() {
            "cdm" => counts[0] += 1,
            "threshold" => counts[1] += 1,
            _ => counts[2] += 1,
        }
    }
    let _ = writeln!(
        out,
        "  (cdm, thr: median survival, minutes; @: share alive at the cap; better: the arm whose survival A's 95% interval favours)"
    );
    let _ = writeln!(
        out,
        "  CDM better in {} cells, threshold better in {}, neither in {}",
        counts[0], counts[1], counts[2]
    );
    out
}
