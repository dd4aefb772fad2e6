//! Sensor faults: a configuration without faults runs as before, faults change runs
//! deterministically (the same in both arms' replicate seeds), bad fault entries are refused
//! naming their field, and `experiment faults` writes its files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::{Config, InternalFault, LightFault};
use cogsis_sim::experiments::faults::with_fault;
use cogsis_sim::models::Arm;
use cogsis_sim::models::intended::{run_arm, world::World};

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("faults", name)
}

fn lab_short() -> Config {
    let mut c = Config::lab();
    c.timing.cap = 600.0;
    c
}

#[test]
fn faults_change_runs_deterministically_and_none_change_nothing() {
    let base = lab_short();
    let world = World::new(&base);
    // A fault of size 0 is no fault: the same runs, bit for bit.
    let zero = with_fault(&base, "noise", 0.0).unwrap();
    assert!(zero.faults.is_empty());
    for arm in Arm::ALL {
        let a = run_arm(&base, &world, arm, 11, true).unwrap();
        let b = run_arm(&zero, &World::new(&zero), arm, 11, true).unwrap();
        assert_eq!(a, b);
    }
    // A blind robot (every channel stuck at 0 from the start) still seeks (its goal is
    // the recalled colour) but climbs no gradient: its path differs from the sighted one's,
    // while the world (its charge, its failure) is the same.
    let blind = with_fault(&base, "stuck", base.timing.cap / 60.0).unwrap();
    let r = run_arm(&blind, &World::new(&blind), Arm::Threshold, 11, true).unwrap();
    let sighted = run_arm(&base, &world, Arm::Threshold, 11, true).unwrap();
    assert_eq!(r.trace[0], sighted.trace[0]);
    assert_ne!(r.trace, sighted.trace);
    // Noise changes runs, the same way every time for the same seed.
    let noisy = with_fault(&base, "noise", 40.0).unwrap();
    let w = World::new(&noisy);
    let (x, y) = (
        run_arm(&noisy, &w, Arm::Cdm, 11, true).unwrap(),
        run_arm(&noisy, &w, Arm::Cdm, 11, true).unwrap(),
    );
    assert_eq!(x, y);
    let clean = run_arm(&base, &world, Arm::Cdm, 11, true).unwrap();
    assert_ne!(x.trace, clean.trace);
}

#[test]
fn fault_entries_are_checked_by_their_path() {
    type Edit = fn(&mut Config);
    let cases: &[(&str, Edit)] = &[
        (
            "faults.light[0].channel must name one of the channels",
            |c| {
                c.faults.light.push(LightFault {
                    channel: "uv".into(),
                    ..LightFault::default()
                });
            },
        ),
        ("faults.light[0].dropout must lie in [0, 1]", |c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                dropout: 1.5,
                ..LightFault::default()
            });
        }),
        ("faults.light[0].noise_sd", |c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                noise_sd: f64::NAN,
                ..LightFault::default()
            });
        }),
        ("faults.internal[0].need must name one of the needs", |c| {
            c.faults.internal.push(InternalFault {
                need: "hunger".into(),
                ..InternalFault::default()
            });
        }),
        ("faults.light[0].stuck_from", |c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                stuck_at: Some(1.0),
                stuck_from: -1.0,
                ..LightFault::default()
            });
        }),
    ];
    for (needle, edit) in cases {
        let mut c = Config::homeostasis();
        edit(&mut c);
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(needle), "{needle:?} not in {e:?}");
    }
    // Files without faults read as before; files with them round-trip.
    let mut c = Config::homeostasis();
    assert!(!c.to_json().unwrap().contains("faults"));
    c.faults.internal.push(InternalFault {
        need: "charge".into(),
        drift_per_minute: -0.2,
        noise_sd: 0.1,
        robot: None,
    });
    assert_eq!(Config::from_json(&c.to_json().unwrap()).unwrap(), c);
}

#[test]
fn the_faults_experiment_writes_its_table_and_plots() {
    let dir = scratch("cli");
    let out = dir.join("out");
    let cfg = dir.join("lab.json");
    std::fs::write(&cfg, lab_short().to_json().unwrap()).unwrap();
    let o = run(&[
        "experiment",
        "faults",
        "-n",
        "3",
        "-c",
        cfg.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut files: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "faults-drift.svg",
            "faults-dropout.svg",
            "faults-noise.svg",
            "faults-stuck.svg",
            "faults.csv",
            "summary.json"
        ]
    );
    let csv = std::fs::read_to_string(out.join("faults.csv")).unwrap();
    assert_eq!(csv.lines().count(), 21, "a header and 4 kinds × 5 sizes");
    // Size 0 of every kind is the same runs.
    let zero: Vec<&str> = csv
        .lines()
        .filter(|l| l.split(',').nth(1) == Some("0.0"))
        .map(|l| l.split_once(',').unwrap().1)
        .collect();
    assert_eq!(zero.len(), 4);
    assert!(zero.windows(2).all(|w| w[0] == w[1]), "{zero:?}");
    // --setup and --config together, and --model published, are refused.
    let o = run(&[
        "experiment",
        "faults",
        "--setup",
        "triad",
        "-c",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["experiment", "faults", "--model", "published"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_fault_may_be_one_robots_only() {
    use cogsis_sim::config::MAX_CHANNELS;
    use cogsis_sim::models::intended::faults::Sensors;
    let mut c = Config::homeostasis();
    c.arena.robots = 2;
    c.faults.light.push(LightFault {
        channel: "blue".into(),
        stuck_at: Some(0.0),
        robot: Some(1),
        ..LightFault::default()
    });
    c.validate().unwrap();
    let light = [80.0; MAX_CHANNELS];
    let (mut r0, mut r1) = (Sensors::for_robot(&c, 0, 1), Sensors::for_robot(&c, 1, 2));
    assert!(!r0.any() && r1.any());
    assert_eq!(r0.light(0.0, &light)[2], 80.0);
    assert_eq!(r1.light(0.0, &light)[2], 0.0);
    c.faults.light[0].robot = Some(2);
    let e = c.validate().unwrap_err().to_string();
    assert!(
        e.contains("faults.light[0].robot must index one of the 2 robots (arena.robots), got 2"),
        "{e}"
    );
}
