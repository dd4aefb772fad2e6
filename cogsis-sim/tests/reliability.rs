//! Reliability (issue 10): the standing guard over the configuration space, and one
//! command-line case per item: every accepted configuration runs bounded and finite,
//! results are published all or nothing, and bad input is one readable line with exit 2.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use cogsis_sim::config::Config;
use cogsis_sim::experiments::{Model, Replayed};
use cogsis_sim::models::intended::run_arm;
use cogsis_sim::models::intended::world::World;
use cogsis_sim::models::record::RecordLimits;
use cogsis_sim::models::{Arm, Recording, RunResult};
use cogsis_sim::output::{plot, replay};
use proptest::prelude::*;

mod common;
use common::{bin, run};

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("rel", name)
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Every file under `dir` (recursively, `sub/name`) with its bytes, sorted.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(dir: &Path, prefix: &str, out: &mut Vec<(String, Vec<u8>)>) {
        for n in names_in(dir) {
            let p = dir.join(&n);
            if p.is_dir() {
                out.push((format!("{prefix}{n}/"), Vec::new()));
                walk(&p, &format!("{prefix}{n}/"), out);
            } else {
                out.push((
                    format!("{prefix}{n}"),
                    std::fs::read(&p).unwrap_or_default(),
                ));
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, "", &mut v);
    v.sort();
    v
}

/// A message for people: no Debug formatting, no number written out in more than 20 digits
/// (a shortest `f64` has at most 17; `1e308` written out has 309).
fn assert_readable(text: &str) {
    for debug in ["{ ", " }", "Some(", "Error {", "\\\""] {
        assert!(!text.contains(debug), "Debug text {debug:?} in {text:?}");
    }
    let longest = text
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 20, "a {longest}-digit number in {text:?}");
}

/// Exit code 2, one readable line on stderr containing `needle`, nothing on stdout.
fn assert_bad(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line expected: {stderr:?}");
    assert!(stderr.starts_with("cogsis-sim: error: "), "{stderr:?}");
    assert!(
        stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{needle:?} not in {stderr:?}"
    );
    assert_readable(&stderr);
    assert!(out.stdout.is_empty(), "stdout: {:?}", out.stdout);
}

/// The conflict preset as JSON with `edit` applied, written to `dir/name`.
fn config_file(dir: &Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let mut v: serde_json::Value =
        serde_json::from_str(&Config::conflict().to_json().unwrap()).unwrap();
    edit(&mut v);
    let p = dir.join(name);
    std::fs::write(&p, v.to_string()).unwrap();
    p
}

fn experiment(config: &Path, out: &Path) -> Output {
    run(&[
        "experiment",
        "conflict",
        "--model",
        "intended",
        "-n",
        "1",
        "-j",
        "1",
        "-c",
        config.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ])
}

/// Item 1: `timing.cdm_step` = 1e20 panicked in the controller.
#[test]
fn a_huge_cdm_step_is_refused_by_its_field() {
    let dir = scratch("cdm-step");
    let out = dir.join("out");
    for (step, needle) in [("1e20", "timing.cdm_step"), ("1e-300", "timing.cdm_step")] {
        let c = config_file(&dir, "c.json", |v| {
            v["timing"]["cdm_step"] = serde_json::from_str(step).unwrap();
        });
        assert_bad(&experiment(&c, &out), needle);
    }
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 2: huge arenas panicked, aborted, or wrote a 430 MB trace.svg.
#[test]
fn huge_arenas_are_refused_or_plotted_small() {
    let dir = scratch("arena");
    let out = dir.join("out");
    for w in ["1e308", "100001"] {
        let c = config_file(&dir, "c.json", |v| {
            v["arena"]["width"] = serde_json::from_str(w).unwrap();
        });
        assert_bad(&experiment(&c, &out), "arena.width must lie in [1, 100000]");
    }
    assert!(!out.exists());
    for (w, h) in [(1e5, 1e5), (2e4, 2e3)] {
        let c = config_file(&dir, "c.json", |v| {
            v["arena"]["width"] = serde_json::json!(w);
            v["arena"]["height"] = serde_json::json!(h);
            v["timing"]["cap"] = serde_json::json!(20.0);
        });
        let o = experiment(&c, &out);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let size = std::fs::metadata(out.join("trace.svg")).unwrap().len();
        assert!(size < 3_000_000, "trace.svg of {w} × {h}: {size} bytes");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 3: 4294967295 CDM steps per tick ran for ever; so would a huge experiment.
#[test]
fn endless_work_is_refused_naming_the_fields() {
    let dir = scratch("work");
    let out = dir.join("out");
    let c = config_file(&dir, "c.json", |v| {
        v["timing"]["cdm_steps_per_tick"] = serde_json::json!(4_294_967_295u64);
    });
    assert_bad(&experiment(&c, &out), "timing.cdm_steps_per_tick");
    let c = config_file(&dir, "c.json", |v| {
        v["timing"]["cdm_steps_per_tick"] = serde_json::json!(10_000);
        v["timing"]["cdm_step"] = serde_json::json!(1e-6);
    });
    let o = experiment(&c, &out);
    assert_bad(&o, "timing.cdm_steps_per_tick");
    assert_bad(&o, "timing.cap");
    let c = config_file(&dir, "c.json", |v| {
        v["timing"]["cap"] = serde_json::json!(3480.0);
    });
    let o = run(&[
        "experiment",
        "conflict",
        "-n",
        "1000000",
        "-c",
        c.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_bad(&o, "--replicates");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 4: a failed write left a partial result set and `.tmp` litter. The default run
/// compares both models, in `published/` and `intended/`.
#[test]
fn a_failed_publish_leaves_the_previous_set_and_no_litter() {
    let dir = scratch("publish");
    let out = dir.join("out");
    let o = out.to_str().unwrap().to_owned();
    let args = |seed: &'static str| {
        let o = o.clone();
        move || {
            run(&[
                "experiment",
                "conflict",
                "-n",
                "2",
                "-j",
                "1",
                "--seed",
                seed,
                "-o",
                &o,
            ])
        }
    };
    let first = args("1")();
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let set = [
        "boxplot.svg",
        "replay.html",
        "summary.json",
        "survival.csv",
        "timeline.svg",
        "trace.svg",
    ];
    assert_eq!(names_in(&out), ["intended", "published"]);
    assert_eq!(names_in(&out.join("intended")), set);
    // A folder named trace.svg where the set's trace.svg was.
    let trace = out.join("intended").join("trace.svg");
    std::fs::remove_file(&trace).unwrap();
    std::fs::create_dir(&trace).unwrap();
    let before = contents(&out);
    assert_bad(&args("2")(), "intended/trace.svg, a folder");
    assert_eq!(contents(&out), before, "the previous set is intact");
    assert_eq!(names_in(&dir), ["out"], "no staging folder left");
    // A file of someone else's is never deleted either.
    std::fs::remove_dir(&trace).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    assert_bad(&args("2")(), "notes.txt");
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    // Replacing a complete set works and leaves no litter; a flat set replaces it too.
    assert!(args("2")().status.success());
    assert_eq!(names_in(&out.join("published")), set);
    assert_eq!(names_in(&dir), ["out"]);
    let flat = run(&[
        "experiment",
        "conflict",
        "--model",
        "intended",
        "-n",
        "1",
        "-o",
        &o,
    ]);
    assert!(flat.status.success());
    assert_eq!(names_in(&out), set);
    assert_eq!(names_in(&dir), ["out"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 4, signals: SIGTERM or SIGINT at any moment leaves the old set or the new one,
/// whole, and nothing else.
#[cfg(unix)]
#[test]
fn signals_never_leave_a_partial_set_or_litter() {
    let dir = scratch("signals");
    let out = dir.join("out");
    let reference = dir.join("reference");
    let cmd = |seed: &str, o: &Path| {
        let mut c = bin();
        c.args([
            "experiment",
            "conflict",
            "-n",
            "2",
            "-j",
            "1",
            "--seed",
            seed,
            "-o",
        ])
        .arg(o);
        c
    };
    assert!(cmd("1", &out).output().unwrap().status.success());
    let old = contents(&out);
    let started = Instant::now();
    assert!(cmd("2", &reference).output().unwrap().status.success());
    let took = started.elapsed();
    let new = contents(&reference);
    std::fs::remove_dir_all(&reference).unwrap();
    for i in 0..12u32 {
        let mut child = cmd("2", &out)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(took * i / 10);
        let signal = if i % 2 == 0 { "-TERM" } else { "-INT" };
        let _ = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status();
        let status = child.wait().unwrap();
        assert_eq!(names_in(&dir), ["out"], "litter after {signal} ({status})");
        let now = contents(&out);
        assert!(
            now == old || now == new,
            "a mixed set after {signal} ({status})"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 5: `preset --out` replaced whatever was at the path.
#[cfg(unix)]
#[test]
fn preset_out_replaces_only_a_regular_file() {
    let dir = scratch("preset");
    let folder = dir.join("folder");
    std::fs::create_dir(&folder).unwrap();
    let fifo = dir.join("fifo");
    let has_fifo = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    let socket = dir.join("socket");
    let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
    let device = dir.join("to-null");
    std::os::unix::fs::symlink("/dev/null", &device).unwrap();
    let dangling = dir.join("dangling");
    std::os::unix::fs::symlink(dir.join("nothing"), &dangling).unwrap();
    let mut cases = vec![
        (folder.clone(), "is a folder"),
        (socket.clone(), "is a socket"),
        (device.clone(), "a symbolic link to a character device"),
        (dangling.clone(), "a symbolic link to nothing"),
    ];
    if has_fifo {
        cases.push((fifo.clone(), "is a FIFO"));
    }
    for (path, what) in &cases {
        assert_bad(
            &run(&["preset", "conflict", "-o", path.to_str().unwrap()]),
            what,
        );
    }
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata(&folder).unwrap().is_dir());
    assert!(
        std::fs::symlink_metadata(&socket)
            .unwrap()
            .file_type()
            .is_socket()
    );
    assert!(
        std::fs::symlink_metadata(&device)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    assert!(
        std::fs::symlink_metadata(&dangling)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    if has_fifo {
        assert!(
            std::fs::symlink_metadata(&fifo)
                .unwrap()
                .file_type()
                .is_fifo()
        );
    }
    // A link to a regular file writes the file; the link stays.
    let file = dir.join("setup.json");
    std::fs::write(&file, "old").unwrap();
    let link = dir.join("link.json");
    std::os::unix::fs::symlink(&file, &link).unwrap();
    let o = run(&["preset", "homeostasis", "-o", link.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::read_to_string(&file)
            .unwrap()
            .contains("\"homeostasis\"")
    );
    let mut expected = vec![
        "dangling",
        "folder",
        "link.json",
        "setup.json",
        "socket",
        "to-null",
    ];
    if has_fifo {
        expected.insert(1, "fifo");
    }
    assert_eq!(names_in(&dir), expected, "no temporary file left");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 6: `--config /dev/zero` read without bound and a FIFO without a writer hung.
#[cfg(unix)]
#[test]
fn a_config_is_read_only_from_a_small_regular_file() {
    let dir = scratch("config");
    let out = dir.join("out");
    let big = dir.join("big.json");
    std::fs::write(&big, vec![b' '; 2 << 20]).unwrap();
    let fifo = dir.join("fifo.json");
    let has_fifo = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    let mut cases = vec![
        (
            PathBuf::from("/dev/zero"),
            "is a character device, not a regular file",
        ),
        (dir.clone(), "is a folder"),
        (big, "1 MiB"),
    ];
    if has_fifo {
        cases.push((fifo, "is a FIFO"));
    }
    for (path, what) in cases {
        let mut child = bin()
            .args(["experiment", "conflict", "-c"])
            .arg(&path)
            .arg("-o")
            .arg(&out)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let deadline = Instant::now() + Duration::from_secs(20);
        while child.try_wait().unwrap().is_none() {
            if Instant::now() > deadline {
                let _ = child.kill();
                panic!("reading {} hangs", path.display());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        assert_bad(&child.wait_with_output().unwrap(), what);
    }
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 7: values the controller rejected at run time with Debug text.
#[test]
fn values_a_run_rejects_are_refused_with_their_path() {
    let dir = scratch("values");
    let out = dir.join("out");
    type Edit = fn(&mut serde_json::Value);
    let cases: &[(&str, Edit)] = &[
        ("lamps[0].peak", |v| {
            v["lamps"][0]["peak"] = serde_json::json!(1e308)
        }),
        ("lamps[0].peak", |v| {
            v["lamps"][0]["peak"] = serde_json::json!(-1e308)
        }),
        ("colour_event_threshold", |v| {
            v["colour_event_threshold"] = serde_json::json!(1e308);
        }),
        ("colour_event_threshold", |v| {
            v["colour_event_threshold"] = serde_json::json!(-1e308);
        }),
        ("robot.probe_angle_deg", |v| {
            v["robot"]["probe_angle_deg"] = serde_json::json!(1e308);
        }),
        ("robot.step", |v| {
            v["robot"]["step"] = serde_json::json!(1e308)
        }),
        ("robot.step", |v| {
            v["robot"]["step"] = serde_json::json!(1e-300)
        }),
        ("robot.wall_margin", |v| {
            v["robot"]["wall_margin"] = serde_json::json!(1e308);
        }),
        ("needs must hold 1 to 8", |v| {
            v["needs"] = serde_json::json!([]);
            v["memory"] = serde_json::json!([]);
        }),
        ("memory must have one row per need", |v| {
            v["memory"].as_array_mut().unwrap().pop();
        }),
        ("memory[0] must have one entry per channel", |v| {
            v["memory"][0] = serde_json::json!([true]);
        }),
        ("lamps[0].channel must name one of the channels", |v| {
            v["lamps"][0]["channel"] = serde_json::json!("ir");
        }),
        ("needs[2].name must differ", |v| {
            let n = v["needs"][0].clone();
            v["needs"].as_array_mut().unwrap().push(n);
            v["memory"]
                .as_array_mut()
                .unwrap()
                .push(serde_json::json!([false, false, false]));
        }),
        ("needs[1].min", |v| {
            v["needs"][1]["min"] = serde_json::json!(-1.0)
        }),
    ];
    for (field, edit) in cases {
        let c = config_file(&dir, "c.json", edit);
        let o = experiment(&c, &out);
        assert_bad(&o, field);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(
            stderr.contains("1e308") || stderr.contains("1e-300") || !stderr.contains("e30"),
            "{stderr}"
        );
    }
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Item 8: a recorded replicate's memory grew with the cap.
#[test]
fn a_long_recorded_run_is_bounded() {
    let mut c = Config::homeostasis();
    c.timing.cap = 0.45 * 40_000.0; // 40,000 ticks, 5 simulated hours
    let world = World::new(&c);
    let r = run_arm(&c, &world, Arm::Threshold, 3, true).unwrap();
    let limits = RecordLimits::DEFAULT;
    assert!(
        r.trace.len() <= limits.window + limits.rest,
        "{}",
        r.trace.len()
    );
    assert!(r.timeline.len() <= limits.timeline, "{}", r.timeline.len());
    if r.ticks > 20_000 {
        assert!(r.trace.len() < r.ticks as usize);
    }
    // The plotted window is kept tick by tick.
    let window = r.trace.iter().filter(|p| p.t <= 630.0).count();
    assert_eq!(window as u64, r.ticks.min(1401));
}

/// Item 9: lamps far away and levels far off reach the plots clamped (the test binary is a
/// debug build: an overflow inside plotters panics).
#[test]
fn extreme_accepted_values_plot_without_overflow() {
    let dir = scratch("plots");
    let out = dir.join("out");
    let c = config_file(&dir, "c.json", |v| {
        v["lamps"][0]["position"] = serde_json::json!([-1e6, 1e6]);
        v["lamps"][0]["peak"] = serde_json::json!(1e6);
        v["needs"][0]["fail"]["value"] = serde_json::json!(1e6);
        v["needs"][0]["max"] = serde_json::json!(1e6);
        v["needs"][1]["control_threshold"] = serde_json::json!(-1e6);
        v["timing"]["cap"] = serde_json::json!(60.0);
    });
    let o = experiment(&c, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}

// The standing guard.

/// Configurations at the corners of the bounds: the largest urgencies (a tiny baseline, the
/// largest values), the largest and smallest arenas, steps and lamps.
#[test]
fn configs_at_the_bounds_run_bounded_and_finite() {
    use cogsis_sim::config::limits;
    type Edit = fn(&mut Config);
    let corners: &[Edit] = &[
        |c| {
            for n in &mut c.needs {
                n.baseline = limits::BASELINE_MIN as f32;
                n.max = limits::VALUE_MAX as f32;
                n.start = limits::VALUE_MAX as f32;
                n.fail = None;
            }
        },
        |c| {
            for n in &mut c.needs {
                n.baseline = limits::VALUE_MAX as f32;
                n.min = 0.0;
                n.start = 0.0;
                n.fall = limits::VALUE_MAX as f32;
                n.fail = None;
            }
        },
        |c| {
            c.arena.width = limits::ARENA_MAX;
            c.arena.height = limits::ARENA_MIN;
            c.robot.start_half_height = 0.5;
            c.robot.step = limits::ARENA_MAX;
            c.robot.wall_margin = limits::ARENA_MAX;
            c.robot.proximity_range = limits::COORDINATE_MAX;
        },
        |c| {
            c.arena.width = limits::ARENA_MIN;
            c.arena.height = limits::ARENA_MIN;
            c.robot.start_half_width = 0.0;
            c.robot.start_half_height = 0.0;
            c.robot.step = limits::STEP_MIN;
            c.robot.probe_angle_deg = limits::PROBE_MIN_DEG;
        },
        |c| {
            c.lamps = vec![c.lamps[0].clone(); limits::LAMPS_MAX];
            for (i, l) in c.lamps.iter_mut().enumerate() {
                l.peak = limits::LIGHT_MAX;
                l.spread = if i % 2 == 0 {
                    limits::SPREAD_MIN
                } else {
                    limits::SPREAD_MAX
                };
                l.position = [112.0, 54.0];
            }
            c.colour_event_threshold = -limits::LIGHT_MAX;
        },
    ];
    for (k, edit) in corners.iter().enumerate() {
        let mut c = Config::conflict();
        edit(&mut c);
        c.timing.cap = 90.0;
        c.validate().unwrap_or_else(|e| panic!("corner {k}: {e}"));
        let world = World::new(&c);
        for arm in Arm::ALL {
            let r = run_arm(&c, &world, arm, 11, Recording::Replay)
                .unwrap_or_else(|e| panic!("corner {k}, {arm:?}: {e}"));
            check_run(&c, &r).unwrap_or_else(|e| panic!("corner {k}, {arm:?}: {e}"));
        }
    }
}

type Set = fn(&mut Config, f64);

/// The configuration's numeric fields, by path, and how a value lands in each.
const FIELDS: &[(&str, Set)] = &[
    ("arena.width", |c, v| c.arena.width = v),
    ("arena.height", |c, v| c.arena.height = v),
    ("lamps[0].position[0]", |c, v| c.lamps[0].position[0] = v),
    ("lamps[0].position[1]", |c, v| c.lamps[0].position[1] = v),
    ("lamps[0].peak", |c, v| c.lamps[0].peak = v),
    ("lamps[0].spread", |c, v| c.lamps[0].spread = v),
    ("needs[0].start", |c, v| c.needs[0].start = v as f32),
    ("needs[1].start", |c, v| c.needs[1].start = v as f32),
    ("needs[0].rise", |c, v| c.needs[0].rise = v as f32),
    ("needs[1].fall", |c, v| c.needs[1].fall = v as f32),
    ("needs[0].min", |c, v| c.needs[0].min = v as f32),
    ("needs[1].max", |c, v| c.needs[1].max = v as f32),
    ("needs[0].fail.value", |c, v| {
        if let Some(f) = &mut c.needs[0].fail {
            f.value = v as f32;
        }
    }),
    ("needs[1].zone_threshold", |c, v| {
        c.needs[1].zone_threshold = v as f32
    }),
    ("needs[0].baseline", |c, v| c.needs[0].baseline = v as f32),
    ("needs[1].baseline", |c, v| c.needs[1].baseline = v as f32),
    ("needs[0].control_threshold", |c, v| {
        c.needs[0].control_threshold = Some(v as f32);
    }),
    ("colour_event_threshold", |c, v| {
        c.colour_event_threshold = v
    }),
    ("robot.step", |c, v| c.robot.step = v),
    ("robot.probe_angle_deg", |c, v| c.robot.probe_angle_deg = v),
    ("robot.wall_margin", |c, v| c.robot.wall_margin = v),
    ("robot.proximity_range", |c, v| c.robot.proximity_range = v),
    ("robot.dwell_ticks", |c, v| {
        c.robot.dwell_ticks = v.abs() as u32
    }),
    ("robot.start_half_width", |c, v| {
        c.robot.start_half_width = v
    }),
    ("timing.cdm_step", |c, v| c.timing.cdm_step = v),
    ("timing.cdm_steps_per_tick", |c, v| {
        c.timing.cdm_steps_per_tick = v.abs() as u32;
    }),
    ("timing.ticks_per_sensor_period", |c, v| {
        c.timing.ticks_per_sensor_period = v.abs() as u32;
    }),
];

/// Values from ordinary to absurd: small numbers, every magnitude of either sign, edges.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -300.0..300.0f64,
        2 => 0.0..2.0f64,
        3 => (-310i32..=308, any::<bool>(), 1.0..10.0f64).prop_map(|(e, neg, m)| {
            let v = m * 10f64.powi(e);
            if neg { -v } else { v }
        }),
        1 => prop::sample::select(vec![
            0.0, -0.0, 1.0, 90.0, 3600.0, 1e5, 1e6, 1e6 + 1.0, f64::from(f32::MAX),
            f64::MAX, f64::MIN_POSITIVE, 1e-300, f64::INFINITY, f64::NAN, 4_294_967_295.0,
        ]),
    ]
}

/// Everything a recorded run leaves is finite and inside the arena, and plots.
fn check_run(c: &Config, r: &RunResult) -> Result<(), TestCaseError> {
    let (w, h) = (c.arena.width, c.arena.height);
    prop_assert!(r.seconds.is_finite() && r.seconds >= 0.0);
    prop_assert!(r.seconds <= c.timing.cap + c.timing.tick());
    prop_assert!(r.ticks <= c.timing.cap_ticks());
    // Bounded work: the flock steps of the run are within the configuration's bound.
    prop_assert!(
        u128::from(r.ticks) * u128::from(c.timing.cdm_steps_per_tick)
            <= u128::from(c.cdm_steps_per_run())
    );
    let limits = RecordLimits::DEFAULT;
    prop_assert!(r.trace.len() <= limits.window + limits.rest);
    for p in &r.trace {
        prop_assert!(p.t.is_finite() && p.x.is_finite() && p.y.is_finite());
        prop_assert!((0.0..=w).contains(&p.x) && (0.0..=h).contains(&p.y));
    }
    for p in &r.timeline {
        prop_assert!(p.t.is_finite() && p.values.iter().all(|v| v.is_finite()));
    }
    let runs = [("run".to_string(), r)];
    let svg = plot::trace("guard", c, &runs).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(svg.len() < 5_000_000, "trace.svg of {} bytes", svg.len());
    let svg = plot::timeline("guard", c, &runs).map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(svg.len() < 5_000_000, "timeline.svg of {} bytes", svg.len());
    let minutes = [r.seconds / 60.0];
    plot::boxplot("guard", "", &[("a", &minutes)], c.timing.cap / 60.0)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    check_replay(c, Model::Intended, r)
}

/// A replayed run's page renders, bounded, with one frame per trace point (issue 13).
fn check_replay(c: &Config, model: Model, r: &RunResult) -> Result<(), TestCaseError> {
    if let Some(replay) = &r.replay {
        prop_assert_eq!(replay.len(), r.trace.len());
        let runs = [Replayed {
            arm: "cdm".into(),
            replicate: 0,
            seed: 1,
            run: r.clone(),
        }];
        let html = replay::page(&replay::page_data("guard", "", model, c, &runs))
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(
            html.len() < 5_000_000,
            "replay.html of {} bytes",
            html.len()
        );
        let data = replay::embedded(&html).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(
            data["runs"][0]["frames"].as_u64(),
            Some(r.trace.len() as u64)
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// Any configuration that validate() accepts runs both arms of the intended model to the
    /// end of a short capped run without error or panic, finite, within its bound of flock
    /// steps, and plots; any it refuses is refused in one readable line naming the field.
    #[test]
    fn accepted_configs_run_bounded_and_finite(
        homeostasis in any::<bool>(),
        edits in prop::collection::vec((0..FIELDS.len(), value()), 0..5),
        ticks in 0u32..120,
        seed in any::<u64>(),
    ) {
        let mut c = if homeostasis { Config::homeostasis() } else { Config::conflict() };
        for &(field, v) in &edits {
            (FIELDS[field].1)(&mut c, v);
        }
        // A short cap: at most 120 ticks and 20,000 flock steps.
        let steps = u64::from(c.timing.cdm_steps_per_tick.max(1));
        let ticks = u64::from(ticks).min(20_000 / steps);
        c.timing.cap = c.timing.tick() * (ticks as f64 + 0.5);
        match c.validate() {
            Err(e) => {
                let m = e.to_string();
                assert_readable(&m);
                let named = FIELDS.iter().any(|(f, _)| m.contains(f))
                    || ["timing.cap", "timing.cdm_step", "robot.start_half", "needs[", "arena.", "lamps["]
                        .iter()
                        .any(|f| m.contains(f));
                prop_assert!(named, "no field named in {m:?}");
            }
            Ok(()) => {
                let world = World::new(&c);
                for arm in Arm::ALL {
                    let r = run_arm(&c, &world, arm, seed, Recording::Replay);
                    let r = r.map_err(|e| TestCaseError::fail(format!("{arm:?}: {e} for {edits:?}")))?;
                    check_run(&c, &r)?;
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// The same guard for the published model, with any of its mechanisms switched off: an
    /// accepted configuration runs both arms to a short cap, finite, inside the arena, and
    /// plots.
    #[test]
    fn accepted_configs_run_the_published_model(
        homeostasis in any::<bool>(),
        edits in prop::collection::vec((0..FIELDS.len(), value()), 0..4),
        off in prop::collection::vec(any::<bool>(), 14),
        loops in 0u64..150,
        seed in any::<u64>(),
    ) {
        use cogsis_sim::models::published::{self, mechanisms::SWITCHES};
        let mut c = if homeostasis { Config::homeostasis() } else { Config::conflict() };
        for &(field, v) in &edits {
            (FIELDS[field].1)(&mut c, v);
        }
        for (s, &o) in SWITCHES.iter().zip(&off) {
            if o {
                s.turn_off(&mut c.published);
            }
        }
        c.published.cap_loops = loops;
        let steps = u64::from(c.timing.cdm_steps_per_tick.max(1));
        c.timing.cap = c.timing.tick() * ((loops.min(20_000 / steps)) as f64 + 0.5);
        if c.validate().is_ok() {
            let (cap, tick) = published::cap_and_tick(&c);
            for arm in Arm::ALL {
                let r = published::run_arm(&c, arm, seed, Recording::Replay)
                    .map_err(|e| TestCaseError::fail(format!("{arm:?}: {e} for {edits:?}")))?;
                prop_assert!(r.ticks <= cap);
                prop_assert!(r.seconds.is_finite() && (r.seconds - r.ticks as f64 * tick).abs() < 1e-6);
                for p in &r.trace {
                    prop_assert!((0.0..=c.arena.width).contains(&p.x));
                    prop_assert!((0.0..=c.arena.height).contains(&p.y));
                }
                for p in &r.timeline {
                    prop_assert!(p.values.iter().all(|v| v.is_finite()));
                }
                let runs = [("run".to_string(), &r)];
                plot::trace("guard", &c, &runs).map_err(|e| TestCaseError::fail(e.to_string()))?;
                plot::timeline("guard", &c, &runs).map_err(|e| TestCaseError::fail(e.to_string()))?;
                check_replay(&c, Model::Published, &r)?;
            }
        }
    }
}
