//! `cogsis-sim sweep` and `cogsis-sim merge` end to end: the outputs, determinism, shards
//! merged byte for byte into the unsharded run's files, and every bad-input case (one line
//! on stderr naming the path, exit code 2, nothing written).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("sweep", name)
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Every file of `dir` with its bytes, sorted by name.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// A small grid: 3 × 2 cells of the conflict preset, a one-minute cap, 2 replicates.
fn grid(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "sweep",
        "--setup",
        "conflict",
        "--vary",
        "needs[1].zone_threshold=10:30:3",
        "--vary",
        "robot.wall_turn=reflect,face_away",
        "--set",
        "timing.cap=60",
        "-n",
        "2",
        "--seed",
        "9",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn a_grid_writes_its_table_csv_json_and_heatmap() {
    let dir = scratch("grid");
    let out = dir.join("r");
    let stdout = ok(&grid(&out, &["--jobs", "2"]));
    assert!(
        stdout.contains("sweep: conflict, intended model, 6 cells × 2 replicates per arm, seed 9"),
        "{stdout}"
    );
    assert!(stdout.contains("set timing.cap = 60.0"), "{stdout}");
    assert!(
        stdout.contains("wrote sweep.csv, sweep.json, heatmap.svg into"),
        "{stdout}"
    );
    let names: Vec<String> = contents(&out).into_iter().map(|f| f.0).collect();
    assert_eq!(names, ["heatmap.svg", "sweep.csv", "sweep.json"]);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "cell,needs[1].zone_threshold,robot.wall_turn,cdm_median_minutes,threshold_median_minutes,cdm_censored,threshold_censored,p,a,a_lo,a_hi,better,cdm_failures,threshold_failures"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 6);
    assert!(rows[3].starts_with("3,20.0,face_away,"), "{}", rows[3]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["cells_total"], 6);
    assert_eq!(json["base"]["timing"]["cap"], 60.0);
    assert_eq!(json["vary"][1]["values"][1], "face_away");
    assert!(json.get("shard").is_none());
    let svg = std::fs::read_to_string(out.join("heatmap.svg")).unwrap();
    assert!(svg.contains("needs[1].zone_threshold") && svg.contains("face_away"));
    // The same seed gives the same files, whatever the number of threads.
    let again = dir.join("again");
    ok(&grid(&again, &["--jobs", "1"]));
    assert_eq!(contents(&out), contents(&again));
}

#[test]
fn shards_merge_byte_for_byte_into_the_unsharded_run() {
    let dir = scratch("shards");
    let whole = dir.join("whole");
    ok(&grid(&whole, &[]));
    let shards: Vec<PathBuf> = (1..=4).map(|k| dir.join(format!("part{k}"))).collect();
    for (k, d) in shards.iter().enumerate() {
        let spec = format!("{}/4", k + 1);
        let stdout = ok(&grid(d, &["--shard", &spec]));
        assert!(stdout.contains(&format!("(shard {spec}:")), "{stdout}");
        // A shard writes its cells only; the plot waits for the merge.
        let names: Vec<String> = contents(d).into_iter().map(|f| f.0).collect();
        assert_eq!(names, ["sweep.csv", "sweep.json"]);
    }
    let merged = dir.join("merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    // In any order.
    for d in shards.iter().rev() {
        args.push(d.to_str().unwrap());
    }
    let stdout = ok(&run(&args));
    assert!(stdout.contains("merged 4 shards"), "{stdout}");
    assert_eq!(contents(&merged), contents(&whole));
    // A shard missing, or given twice: refused, nothing written.
    let fresh = dir.join("fresh");
    let o = run(&[
        "merge",
        "-o",
        fresh.to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
    ]);
    assert_bad(&o, "2 of the sweep's 6 cells are missing: cell 2, 3");
    let o = run(&[
        "merge",
        "-o",
        fresh.to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
        shards[2].to_str().unwrap(),
        shards[3].to_str().unwrap(),
    ]);
    assert_bad(&o, "cell 0 is in both");
    // Into one of the shards (spelled another way): refused, the shard left as it was.
    let before = contents(&shards[1]);
    let mut args = vec!["merge", "-o"];
    let into = format!("{}/../part2", shards[1].display());
    args.push(&into);
    for d in &shards {
        args.push(d.to_str().unwrap());
    }
    assert_bad(&run(&args), "is one of the shards being merged");
    assert_eq!(contents(&shards[1]), before);
    // A shard of another sweep.
    let other = dir.join("other");
    ok(&grid(&other, &["--shard", "2/4", "--set", "robot.step=4"]));
    let o = run(&[
        "merge",
        "-o",
        fresh.to_str().unwrap(),
        shards[0].to_str().unwrap(),
        other.to_str().unwrap(),
    ]);
    assert_bad(&o, "they differ in set");
    let o = run(&[
        "merge",
        "-o",
        fresh.to_str().unwrap(),
        dir.to_str().unwrap(),
    ]);
    assert_bad(&o, "sweep.json");
    assert!(!fresh.exists());
}

#[test]
fn one_field_draws_a_line_and_the_published_model_sweeps_its_switches() {
    let dir = scratch("line");
    let out = dir.join("r");
    let stdout = ok(&run(&[
        "sweep",
        "--setup",
        "homeostasis",
        "--vary",
        "timing.cdm_steps_per_tick=1,2,5",
        "--vary",
        "+timing.cdm_step=0.45,0.225,0.09",
        "--set",
        "timing.cap=30",
        "-n",
        "2",
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(
        stdout.contains("wrote sweep.csv, sweep.json, line.svg"),
        "{stdout}"
    );
    let svg = std::fs::read_to_string(out.join("line.svg")).unwrap();
    assert!(svg.contains("timing.cdm_steps_per_tick + timing.cdm_step"));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert!(csv.contains("\n2,5,0.09,"), "{csv}");
    let out = dir.join("p");
    let stdout = ok(&run(&[
        "sweep",
        "--setup",
        "conflict",
        "--model",
        "published",
        "--vary",
        "published.sensing=quarter_offset,true_position",
        "--vary",
        "published.threshold_conflict=published,intended",
        "--set",
        "published.cap_loops=100",
        "-n",
        "2",
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(
        stdout.contains("conflict, published model, 4 cells"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert!(csv.contains("\n3,true_position,intended,"), "{csv}");
    // The lab preset, three fields: a table, no plot.
    let out = dir.join("lab");
    let stdout = ok(&run(&[
        "sweep",
        "--setup",
        "lab",
        "--vary",
        "robot.dwell_arms=both,none",
        "--vary",
        "robot.dwell_ticks=5,10",
        "--vary",
        "robot.step=4,5",
        "--set",
        "timing.cap=20",
        "-n",
        "1",
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(
        stdout.contains("sweep: lab, intended model, 8 cells"),
        "{stdout}"
    );
    assert!(
        stdout.contains("wrote sweep.csv, sweep.json into"),
        "{stdout}"
    );
}

/// Fields the preset's JSON leaves out at their default (`robot.forget_rule`,
/// `robot.forget_after_ticks`) are varied like the others, labelled with their values, and
/// their shards merge byte for byte.
#[test]
fn fields_left_out_of_the_preset_are_varied_and_merge() {
    let dir = scratch("absent");
    let sweep = |out: &Path, extra: &[&str]| {
        let mut args = vec![
            "sweep",
            "--setup",
            "homeostasis",
            "--vary",
            "robot.forget_rule=all_recalled,sought",
            "--vary",
            "robot.forget_after_ticks=20:60:3",
            "--set",
            "timing.cap=60",
            "-n",
            "2",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        run(&args)
    };
    let whole = dir.join("whole");
    ok(&sweep(&whole, &[]));
    let csv = std::fs::read_to_string(whole.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(
        rows[0].starts_with("cell,robot.forget_rule,robot.forget_after_ticks,"),
        "{}",
        rows[0]
    );
    assert_eq!(rows.len(), 7);
    assert!(rows[1].starts_with("0,all_recalled,20,"), "{}", rows[1]);
    assert!(rows[6].starts_with("5,sought,60,"), "{}", rows[6]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(whole.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(
        json["vary"][0]["values"],
        serde_json::json!(["all_recalled", "sought"])
    );
    assert_eq!(json["vary"][1]["values"], serde_json::json!([20, 40, 60]));
    // The base is still the preset: the varied fields stay left out of it.
    assert!(json["base"]["robot"].get("forget_rule").is_none());
    let parts: Vec<PathBuf> = (1..=2).map(|k| dir.join(format!("part{k}"))).collect();
    for (k, d) in parts.iter().enumerate() {
        ok(&sweep(d, &["--shard", &format!("{}/2", k + 1)]));
    }
    let merged = dir.join("merged");
    ok(&run(&[
        "merge",
        parts[0].to_str().unwrap(),
        parts[1].to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]));
    assert_eq!(contents(&merged), contents(&whole));
}

/// Exit code 2, exactly one line on stderr containing `needle`, nothing on stdout.
fn assert_bad(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line expected: {stderr:?}");
    assert!(stderr.starts_with("cogsis-sim: error: "), "{stderr:?}");
    assert!(stderr.contains(needle), "{needle:?} not in {stderr:?}");
    assert!(out.stdout.is_empty(), "stdout: {:?}", out.stdout);
}

#[test]
fn bad_input_exits_2_naming_the_path_and_writes_nothing() {
    let dir = scratch("bad");
    let out = dir.join("never");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["--vary", "needs[2].zone_threshold=1:2:2"],
            "unknown path needs[2].zone_threshold: needs holds 2 entries",
        ),
        (
            &["--vary", "robot.wheels=1:2:2"],
            "unknown path robot.wheels: robot has no field wheels",
        ),
        (
            &["--vary", "robot.forget_rules=sought"],
            "unknown path robot.forget_rules: robot has no field forget_rules (its fields: dwell_arms, dwell_ticks, forget_after_ticks, forget_rule,",
        ),
        (
            &[
                "--vary",
                "robot.step=1,2",
                "--set",
                "robot.forget_rule=sometimes",
            ],
            "--set robot.forget_rule=sometimes: unknown variant `sometimes`, expected `all_recalled` or `sought`",
        ),
        (
            &["--vary", "robot.wall_turn=0:1:2"],
            "--vary robot.wall_turn=0:1:2: robot.wall_turn is not numeric",
        ),
        (
            &["--vary", "published.sensing=1:2:3"],
            "published.sensing is not numeric",
        ),
        (
            &["--vary", "lamps[0].spread=10:50:0"],
            "--vary lamps[0].spread=10:50:0: STEPS must be a whole number of at least 1",
        ),
        (
            &["--vary", "lamps[0].spread=50:10:3"],
            "--vary lamps[0].spread=50:10:3: LO (50) is above HI (10)",
        ),
        (
            &[
                "--vary",
                "lamps[0].spread=10:50:3",
                "--set",
                "lamps[0].spread=20",
            ],
            "lamps[0].spread is given to both --set and --vary",
        ),
        (
            &["--vary", "robot.wall_turn=reflect,bounce"],
            "--vary robot.wall_turn=bounce: unknown variant `bounce`",
        ),
        (
            &["--vary", "robot.step=1,2", "--set", "robot.wheels=3"],
            "unknown path robot.wheels",
        ),
        (
            &["--vary", "needs[0].start=10,70"],
            "cell 1 (needs[0].start=70.0): needs[0] (temperature)",
        ),
        (
            &["--vary", "robot.step=1,2", "--shard", "3/2"],
            "--shard 3/2: expected K/N",
        ),
        (
            &["--vary", "robot.step=1,2", "-n", "0"],
            "--replicates must be at least 1",
        ),
        (&["--vary", "robot.step=1,2", "--model", "both"], "--model"),
        (&[], "--vary"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["sweep", "--setup", "conflict", "--out", o];
        args.extend_from_slice(extra);
        assert_bad(&run(&args), needle);
        assert!(!out.exists(), "{extra:?} wrote {out:?}");
    }
    assert_bad(
        &run(&["sweep", "--vary", "robot.step=1,2", "--out", o]),
        "--setup",
    );
}

#[test]
fn replay_of_one_cell() {
    let dir = scratch("replay-cell");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let args = [
        "sweep",
        "--setup",
        "conflict",
        "--vary",
        "needs[1].zone_threshold=10:30:3",
        "-n",
        "3",
        "--replay",
        "1",
        "--replay-replicates",
        "1",
        "-o",
        o,
    ];
    let stdout = ok(&run(&args));
    assert!(stdout.contains("replay.html"), "{stdout}");
    let page = std::fs::read_to_string(out.join("replay.html")).unwrap();
    assert!(
        page.contains("replay of cell 1 (20"),
        "the cell's values in the title"
    );
    // The cell's rows are the same runs with or without the replay.
    let with = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let plain = dir.join("plain");
    let mut args_plain: Vec<&str> = args[..7].to_vec();
    args_plain.extend(["-o", plain.to_str().unwrap()]);
    ok(&run(&args_plain));
    assert_eq!(
        with,
        std::fs::read_to_string(plain.join("sweep.csv")).unwrap()
    );
    // A cell that does not exist: exit 2, one line, nothing written.
    let bad = dir.join("bad");
    let mut args_bad: Vec<&str> = args[..7].to_vec();
    args_bad.extend(["--replay", "3", "-o", bad.to_str().unwrap()]);
    let r = run(&args_bad);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--replay 3: the sweep has 3 cells"), "{err}");
    assert!(!bad.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
