//! The `cogsis-sim` command line end to end: success, determinism, and every bad-input case
//! (one line on stderr, exit code 2, no file written).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;
use std::process::Output;

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("cli", name)
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Exit code 2, exactly one line on stderr containing `needle`, nothing on stdout.
fn assert_bad(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert_eq!(
        stderr.lines().count(),
        1,
        "one line expected, got: {stderr:?}"
    );
    assert!(
        stderr.starts_with("cogsis-sim: error: "),
        "prefix missing: {stderr:?}"
    );
    assert!(
        stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{needle:?} not in {stderr:?}"
    );
    assert!(out.stdout.is_empty(), "stdout: {:?}", out.stdout);
}

#[test]
fn conflict_run_writes_every_file_and_the_table() {
    let dir = scratch("ok");
    let out_dir = dir.join("results");
    let out = run(&[
        "experiment",
        "conflict",
        "--replicates",
        "3",
        "--seed",
        "5",
        "--jobs",
        "2",
        "--model",
        "intended",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("conflict: 3 replicates per arm, seed 5"),
        "{stdout}"
    );
    assert!(stdout.contains("intended   p = "), "{stdout}");
    assert!(out.stderr.is_empty(), "quiet when stderr is not a terminal");
    assert_eq!(
        files_in(&out_dir),
        [
            "boxplot.svg",
            "replay.html",
            "summary.json",
            "survival.csv",
            "timeline.svg",
            "trace.svg"
        ]
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out_dir.join("summary.json")).unwrap()).unwrap();
    // serde_json's map is sorted: compare the key sets.
    let keys: Vec<&str> = summary
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "a_ci95",
            "arms",
            "cap_minutes",
            "cap_ticks",
            "experiment",
            "mann_whitney_p",
            "model",
            "paper",
            "replicates",
            "seed",
            "tick_seconds",
            "vargha_delaney_a"
        ]
    );
    assert_eq!(summary["experiment"], "conflict");
    assert_eq!(summary["replicates"], 3);
    assert_eq!(summary["cap_minutes"], 29.0);
    for arm in ["cdm", "threshold"] {
        let v = summary["arms"][arm]["survival_minutes"].as_array().unwrap();
        assert_eq!(v.len(), 3);
        assert!(
            v.iter()
                .all(|m| (0.0..=29.0).contains(&m.as_f64().unwrap()))
        );
    }
    let ci = summary["a_ci95"].as_array().unwrap();
    assert!(ci[0].as_f64().unwrap() <= ci[1].as_f64().unwrap());
    let csv = std::fs::read_to_string(out_dir.join("survival.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("arm,replicate,seed,survival_ticks,survival_minutes,cause,escapes")
    );
    assert_eq!(lines.count(), 6);
    for svg in ["boxplot.svg", "trace.svg", "timeline.svg"] {
        let text = std::fs::read_to_string(out_dir.join(svg)).unwrap();
        assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
        assert!(text.contains("<text"), "{svg} has labels");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 13: replay.html is one self-contained page replaying the first K replicates of each
/// arm; `--replay-replicates 0` writes none; more than 10 is refused.
#[test]
fn the_replay_page_is_self_contained_and_its_count_follows_the_flag() {
    let dir = scratch("replay");
    let out_dir = dir.join("r");
    let go = |k: &str| {
        run(&[
            "experiment",
            "conflict",
            "-n",
            "3",
            "--model",
            "published",
            "--replay-replicates",
            k,
            "-o",
            out_dir.to_str().unwrap(),
        ])
    };
    let out = go("3");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(out_dir.join("replay.html")).unwrap();
    assert!(html.starts_with("<!doctype html>"));
    for external in [
        "<link",
        "src=",
        "http://",
        "https://",
        "@import",
        "url(",
        "@font-face",
    ] {
        assert!(!html.contains(external), "{external} in replay.html");
    }
    let data = cogsis_sim::output::replay::embedded(&html).unwrap();
    let runs = data["runs"].as_array().unwrap();
    let arms: Vec<(&str, u64)> = runs
        .iter()
        .map(|r| (r["arm"].as_str().unwrap(), r["replicate"].as_u64().unwrap()))
        .collect();
    assert_eq!(
        arms,
        [
            ("cdm", 0),
            ("cdm", 1),
            ("cdm", 2),
            ("threshold", 0),
            ("threshold", 1),
            ("threshold", 2)
        ]
    );
    assert_eq!(data["model"], "published");
    // The embedded runs are the ones survival.csv reports.
    let csv = std::fs::read_to_string(out_dir.join("survival.csv")).unwrap();
    for (line, r) in csv.lines().skip(1).zip(runs) {
        let ticks: u64 = line.split(',').nth(3).unwrap().parse().unwrap();
        assert_eq!(r["ticks"].as_u64().unwrap(), ticks, "{line}");
    }
    // 0: no page; more than there are: the ones there are; more than 10: refused.
    assert!(go("0").status.success());
    assert!(!out_dir.join("replay.html").exists());
    assert!(go("7").status.success());
    let html = std::fs::read_to_string(out_dir.join("replay.html")).unwrap();
    let data = cogsis_sim::output::replay::embedded(&html).unwrap();
    assert_eq!(data["runs"].as_array().unwrap().len(), 6);
    let before = files_in(&out_dir);
    assert_bad(&go("11"), "--replay-replicates must be at most 10");
    assert_eq!(files_in(&out_dir), before);
    assert_bad(&go("x"), "--replay-replicates");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn results_do_not_depend_on_jobs() {
    let dir = scratch("jobs");
    let mut summaries = Vec::new();
    for jobs in ["1", "2"] {
        let d = dir.join(jobs);
        let out = run(&[
            "experiment",
            "homeostasis",
            "-n",
            "3",
            "-j",
            jobs,
            "-o",
            d.to_str().unwrap(),
        ]);
        assert!(out.status.success());
        for model in ["published", "intended"] {
            summaries.push(std::fs::read(d.join(model).join("summary.json")).unwrap());
            summaries.push(std::fs::read(d.join(model).join("survival.csv")).unwrap());
        }
    }
    assert_eq!(summaries[..4], summaries[4..]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn training_and_traversal_run() {
    let dir = scratch("other");
    let t = dir.join("training");
    let out = run(&[
        "experiment",
        "training",
        "-n",
        "2",
        "-o",
        t.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(t.join("summary.json")).unwrap()).unwrap();
    let keys: Vec<&str> = s.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "channels",
            "expected",
            "experiment",
            "learned",
            "needs",
            "replicates",
            "success_rate"
        ]
    );
    assert_eq!(s["expected"], serde_json::json!([[0, 0, 1], [1, 0, 0]]));
    let v = dir.join("traversal");
    let out = run(&[
        "experiment",
        "traversal",
        "-n",
        "2",
        "-o",
        v.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("traversal: 2 replicates per lamp"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn preset_round_trips_through_a_file() {
    let dir = scratch("preset");
    let file = dir.join("conflict.json");
    let out = run(&["preset", "conflict", "--out", file.to_str().unwrap()]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("\"setup\": \"conflict\""));
    let res = dir.join("res");
    let out = run(&[
        "experiment",
        "conflict",
        "-n",
        "1",
        "--config",
        file.to_str().unwrap(),
        "-o",
        res.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(files_in(&dir), ["conflict.json", "res"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn help_explains_every_option() {
    let out = run(&["experiment", "--help"]);
    assert!(out.status.success());
    let help = String::from_utf8_lossy(&out.stdout);
    for opt in [
        "--replicates",
        "--seed",
        "--out",
        "--config",
        "--jobs",
        "training",
        "traversal",
    ] {
        assert!(help.contains(opt), "{opt} missing in {help}");
    }
    let out = run(&["--help"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("preset"));
}

#[test]
fn bad_input_is_one_line_exit_2_and_writes_nothing() {
    let dir = scratch("bad");
    let out_dir = dir.join("out");
    let o = out_dir.to_str().unwrap();
    assert_bad(
        &run(&["experiment", "swim", "-o", o]),
        "invalid value 'swim'",
    );
    assert_bad(
        &run(&["experiment", "conflict", "-n", "abc", "-o", o]),
        "invalid value 'abc'",
    );
    assert_bad(&run(&["experiment", "conflict", "-n", "-3", "-o", o]), "-3");
    assert_bad(
        &run(&["experiment", "conflict", "-n", "0", "-o", o]),
        "--replicates",
    );
    assert_bad(
        &run(&["experiment", "conflict", "-j", "0", "-o", o]),
        "--jobs",
    );
    assert_bad(
        &run(&["experiment", "conflict", "--seed", "x", "-o", o]),
        "invalid value 'x'",
    );
    assert_bad(
        &run(&["experiment", "conflict", "--frobnicate", "-o", o]),
        "--frobnicate",
    );
    assert_bad(&run(&["bogus"]), "bogus");
    assert_bad(
        &run(&["experiment", "conflict", "-o", ""]),
        "a value is required",
    );
    assert_bad(&run(&["experiment"]), "required");
    assert_bad(&run(&[]), "a command is required");
    // Unreadable, malformed and invalid configurations.
    let missing = dir.join("missing.json");
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-c",
            missing.to_str().unwrap(),
            "-o",
            o,
        ]),
        "cannot read config",
    );
    let garbage = dir.join("garbage.json");
    std::fs::write(&garbage, "{ not json").unwrap();
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-c",
            garbage.to_str().unwrap(),
            "-o",
            o,
        ]),
        "invalid config",
    );
    let invalid = dir.join("invalid.json");
    let mut cfg: serde_json::Value =
        serde_json::from_str(&cogsis_sim::config::Config::conflict().to_json().unwrap()).unwrap();
    cfg["arena"]["width"] = serde_json::json!(-5.0);
    std::fs::write(&invalid, cfg.to_string()).unwrap();
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-c",
            invalid.to_str().unwrap(),
            "-o",
            o,
        ]),
        "arena.width",
    );
    // Unwritable output: a file where the folder should be, and a folder under a file.
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-n",
            "1",
            "-o",
            file.to_str().unwrap(),
        ]),
        "not a folder",
    );
    let under = file.join("sub");
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-n",
            "1",
            "-o",
            under.to_str().unwrap(),
        ]),
        "cannot create output folder",
    );
    let preset_under = file.join("p.json");
    assert_bad(
        &run(&[
            "preset",
            "homeostasis",
            "-o",
            preset_under.to_str().unwrap(),
        ]),
        "cannot write",
    );
    assert_bad(
        &run(&[
            "experiment",
            "traversal",
            "-n",
            "1",
            "-c",
            {
                let p = dir.join("conflict.json");
                std::fs::write(
                    &p,
                    cogsis_sim::config::Config::conflict().to_json().unwrap(),
                )
                .unwrap();
                p.to_str().unwrap().to_owned()
            }
            .as_str(),
            "-o",
            o,
        ]),
        "two lamps",
    );
    assert!(!out_dir.exists(), "nothing written on bad input");
    assert_eq!(
        files_in(&dir),
        ["a-file", "conflict.json", "garbage.json", "invalid.json"]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// An output folder that cannot be created, also for root (who ignores permissions, as CI
/// runs): `--out` below a regular file, so creating the folder fails with ENOTDIR. Every
/// experiment exits 2 with one line on stderr and writes nothing.
#[test]
fn output_folder_below_a_file_fails_for_root_too() {
    let dir = scratch("below-file");
    let file = dir.join("plain-file");
    std::fs::write(&file, "keep me").unwrap();
    // As the OS sees it: creating a folder under a file is refused (ENOTDIR), root or not.
    let os = std::fs::create_dir_all(file.join("x")).unwrap_err();
    assert_eq!(os.raw_os_error(), Some(20), "ENOTDIR expected: {os}");
    for experiment in ["conflict", "homeostasis", "training", "traversal"] {
        for out in [file.join("results"), file.join("a").join("b")] {
            assert_bad(
                &run(&[
                    "experiment",
                    experiment,
                    "-n",
                    "1",
                    "-o",
                    out.to_str().unwrap(),
                ]),
                "cannot create output folder",
            );
        }
    }
    assert_eq!(
        files_in(&dir),
        ["plain-file"],
        "nothing written beside the file"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A folder nobody can write to, root included: `/proc` refuses new files.
#[cfg(target_os = "linux")]
#[test]
fn output_folder_in_proc_fails_for_root_too() {
    let proc_dir = Path::new("/proc/self");
    if !proc_dir.is_dir() {
        return; // no procfs mounted: nothing to check against
    }
    let out = proc_dir.join("cogsis-results");
    assert_bad(
        &run(&[
            "experiment",
            "conflict",
            "-n",
            "1",
            "-o",
            out.to_str().unwrap(),
        ]),
        "cannot write to output folder",
    );
    assert!(!out.exists());
}

#[cfg(unix)]
#[test]
fn read_only_output_folder_leaves_nothing() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("ro");
    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root ignores permissions: only check when the folder is really read-only (the two
    // tests above fail for root too).
    if std::fs::write(ro.join("probe"), "x").is_err() {
        assert_bad(
            &run(&[
                "experiment",
                "conflict",
                "-n",
                "1",
                "-o",
                ro.to_str().unwrap(),
            ]),
            "cannot write to output folder",
        );
        assert!(files_in(&ro).is_empty());
    } else {
        let _ = std::fs::remove_file(ro.join("probe"));
    }
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

/// A configuration of another setup than the comparison (or the ablation's `--setup`) it is
/// given to is refused: its results would be filed under the wrong setup and set beside the
/// wrong paper figures.
#[test]
fn a_configuration_of_another_setup_is_refused_by_name() {
    let dir = scratch("setup");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let conflict = dir.join("conflict.json");
    std::fs::write(
        &conflict,
        cogsis_sim::config::Config::conflict().to_json().unwrap(),
    )
    .unwrap();
    let c = conflict.to_str().unwrap();
    assert_bad(
        &run(&["experiment", "homeostasis", "-n", "1", "-c", c, "-o", o]),
        "experiment homeostasis runs the homeostasis setup, but the configuration's setup is conflict",
    );
    assert_bad(
        &run(&["experiment", "triad", "-n", "1", "-c", c, "-o", o]),
        "experiment triad runs the triad setup, but the configuration's setup is conflict",
    );
    assert_bad(
        &run(&[
            "experiment",
            "ablation",
            "--setup",
            "homeostasis",
            "-n",
            "1",
            "-c",
            c,
            "-o",
            o,
        ]),
        "give --setup conflict",
    );
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
