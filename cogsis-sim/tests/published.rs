//! The published model end to end: seeded snapshots of one run per setup and arm, the
//! `--model` and `ablation` command lines, and their bad input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Output;

use cogsis_sim::config::Config;
use cogsis_sim::models::published::run_arm;
use cogsis_sim::models::{Arm, Cause};
use cogsis_sim::seed::replicate_seed;

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("published", name)
}

/// Loops survived, cause, escapes and a checksum of the recorded path.
fn outline(config: &Config, arm: Arm, replicate: usize) -> (u64, Cause, u32, String) {
    let r = run_arm(config, arm, replicate_seed(7, replicate), true).unwrap();
    assert_eq!(r.trace.len() as u64, r.ticks, "one trace point per loop");
    let sum: f64 = r.trace.iter().map(|p| p.x + 2.0 * p.y).sum();
    (r.ticks, r.cause, r.escapes, format!("{sum:.3}"))
}

fn snapshot(config: &Config) -> Vec<(u64, Cause, u32, String)> {
    let got: Vec<_> = [Arm::Cdm, Arm::Threshold]
        .into_iter()
        .flat_map(|a| (0..2).map(move |i| (a, i)))
        .map(|(a, i)| outline(config, a, i))
        .collect();
    for g in &got {
        println!("{g:?}");
    }
    got
}

#[test]
fn conflict_snapshot() {
    assert_eq!(snapshot(&Config::conflict()), expected_conflict());
}

#[test]
fn homeostasis_snapshot() {
    assert_eq!(snapshot(&Config::homeostasis()), expected_homeostasis());
}

fn expected_conflict() -> Vec<(u64, Cause, u32, String)> {
    vec![
        (1441, Cause::Failed(0), 0, "277737.225".into()),
        (1311, Cause::Failed(1), 0, "262814.928".into()),
        (1151, Cause::Failed(0), 0, "204048.420".into()),
        (756, Cause::Failed(0), 0, "132097.157".into()),
    ]
}

fn expected_homeostasis() -> Vec<(u64, Cause, u32, String)> {
    vec![
        (195, Cause::Failed(1), 0, "42318.958".into()),
        (147, Cause::Failed(1), 0, "30485.692".into()),
        (131, Cause::Failed(1), 0, "27866.386".into()),
        (131, Cause::Failed(1), 0, "29709.586".into()),
    ]
}

#[test]
fn both_models_side_by_side() {
    let dir = scratch("both");
    let out = run(&[
        "experiment",
        "conflict",
        "-n",
        "3",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("published  cdm"), "{stdout}");
    assert!(stdout.contains("intended   threshold"), "{stdout}");
    assert!(stdout.contains("paper (published simulation), 26 per arm"));
    for model in ["published", "intended"] {
        let s: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join(model).join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(s["model"], model);
        for arm in ["cdm", "threshold"] {
            let ticks = s["arms"][arm]["survival_ticks"].as_array().unwrap();
            let minutes = s["arms"][arm]["survival_minutes"].as_array().unwrap();
            assert_eq!((ticks.len(), minutes.len()), (3, 3));
        }
        for f in ["survival.csv", "boxplot.svg", "trace.svg", "timeline.svg"] {
            assert!(dir.join(model).join(f).is_file(), "{model}/{f}");
        }
    }
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("published/summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["cap_ticks"], 20_000);
    assert_eq!(s["tick_seconds"], 0.45);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn one_model_writes_at_the_top() {
    let dir = scratch("one");
    let out = run(&[
        "experiment",
        "homeostasis",
        "--model",
        "published",
        "-n",
        "2",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["model"], "published");
    assert!(!dir.join("intended").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ablation_writes_a_row_per_switch() {
    let dir = scratch("ablation");
    let out = run(&[
        "experiment",
        "ablation",
        "--setup",
        "conflict",
        "-n",
        "3",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("ablation.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some(
            "mechanism,cdm_median_ticks,threshold_median_ticks,p,a,a_lo,a_hi,censored_cdm,censored_threshold"
        )
    );
    let names: Vec<&str> = lines.map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(names.first(), Some(&"none"));
    assert_eq!(names.last(), Some(&"all"));
    assert!(names.contains(&"sensing") && names.contains(&"threshold_conflict"));
    assert_eq!(names.len(), 16);
    let svg = std::fs::read_to_string(dir.join("ablation.svg")).unwrap();
    assert!(svg.contains("sensing off"));
    assert!(dir.join("summary.json").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Exit code 2, one line on stderr containing `needle`, nothing written to `dir`.
fn assert_refused(out: &Output, needle: &str, dir: &std::path::Path) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(
        stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{needle:?} not in {stderr:?}"
    );
    assert!(!dir.exists(), "nothing written");
}

#[test]
fn bad_models_and_mechanisms_are_refused() {
    let dir = scratch("bad");
    let out_dir = dir.join("out");
    let o = out_dir.to_str().unwrap();
    assert_refused(
        &run(&["experiment", "conflict", "--model", "magic", "-o", o]),
        "invalid value 'magic'",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "ablation", "-o", o]),
        "ablation needs --setup",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "training", "--model", "published", "-o", o]),
        "training runs the intended model only",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "conflict", "--setup", "conflict", "-o", o]),
        "--setup goes with ablation, training, traversal, faults, relocation and sharing",
        &out_dir,
    );
    // The published model has the paper's two setups and arms only.
    assert_refused(
        &run(&["experiment", "triad", "--model", "published", "-o", o]),
        "triad runs the intended model only",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "ablation", "--setup", "triad", "-o", o]),
        "the paper's two setups",
        &out_dir,
    );
    assert_refused(
        &run(&[
            "experiment",
            "conflict",
            "--model",
            "published",
            "--arms",
            "wta",
            "-o",
            o,
        ]),
        "the published model has the paper's arms cdm and threshold only, not wta",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "training", "--arms", "wta", "-o", o]),
        "--arms goes with homeostasis, conflict and triad",
        &out_dir,
    );
    assert_refused(
        &run(&["experiment", "conflict", "--arms", "cdm,oracle", "-o", o]),
        "invalid value 'oracle'",
        &out_dir,
    );
    // An unknown mechanism value and an unknown mechanism name in a configuration.
    let mut value: serde_json::Value =
        serde_json::from_str(&Config::conflict().to_json().unwrap()).unwrap();
    value["published"]["sensing"] = "half_offset".into();
    let file = dir.join("bad-value.json");
    std::fs::write(&file, value.to_string()).unwrap();
    assert_refused(
        &run(&[
            "experiment",
            "conflict",
            "-c",
            file.to_str().unwrap(),
            "-o",
            o,
        ]),
        "half_offset",
        &out_dir,
    );
    let mut name: serde_json::Value =
        serde_json::from_str(&Config::conflict().to_json().unwrap()).unwrap();
    name["published"]["sensingg"] = "true_position".into();
    let file = dir.join("bad-name.json");
    std::fs::write(&file, name.to_string()).unwrap();
    assert_refused(
        &run(&[
            "experiment",
            "conflict",
            "-c",
            file.to_str().unwrap(),
            "-o",
            o,
        ]),
        "sensingg",
        &out_dir,
    );
    // Forgetting is the intended model's: a rule, or a delay on its own, is named (not
    // ignored) when the published model is asked.
    let published_with = |cfg: &serde_json::Value, name: &str| {
        let file = dir.join(name);
        std::fs::write(&file, cfg.to_string()).unwrap();
        run(&[
            "experiment",
            "homeostasis",
            "--model",
            "published",
            "-c",
            file.to_str().unwrap(),
            "-o",
            o,
        ])
    };
    let mut rule: serde_json::Value =
        serde_json::from_str(&Config::homeostasis().to_json().unwrap()).unwrap();
    rule["robot"]["forget_after_ticks"] = 40.into();
    let delay = rule.clone();
    rule["robot"]["forget_rule"] = "sought".into();
    assert_refused(
        &published_with(&rule, "forget-rule.json"),
        "robot.forget_rule \"sought\" is the intended model's",
        &out_dir,
    );
    assert_refused(
        &published_with(&delay, "forget-delay.json"),
        "robot.forget_after_ticks 40 is the intended model's",
        &out_dir,
    );
    let file = dir.join("forget-rule.json");
    // And a bad value is named by its path.
    rule["robot"]["forget_rule"] = "forgetful".into();
    std::fs::write(&file, rule.to_string()).unwrap();
    assert_refused(
        &run(&[
            "experiment",
            "homeostasis",
            "-c",
            file.to_str().unwrap(),
            "-o",
            o,
        ]),
        "robot.forget_rule: unknown variant `forgetful`, expected `all_recalled` or `sought`",
        &out_dir,
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_switch_in_the_config_changes_the_published_run() {
    let mut c = Config::conflict();
    let seed = replicate_seed(3, 0);
    let published = run_arm(&c, Arm::Threshold, seed, false).unwrap();
    c.published.sensing = cogsis_sim::models::published::mechanisms::Sensing::TruePosition;
    let corrected = run_arm(&c, Arm::Threshold, seed, false).unwrap();
    // With the true light the zones are large: the threshold arm lives much longer.
    assert!(
        corrected.ticks > 2 * published.ticks,
        "{corrected:?} vs {published:?}"
    );
}
