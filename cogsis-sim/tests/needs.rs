//! Any number of needs and colour channels, the triad, and the arms beside the paper's two,
//! end to end through the library and the command line.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::{Config, Lamp, Need};
use cogsis_sim::experiments::{Experiment, Models, Options, Outcome, run_experiment};
use cogsis_sim::models::intended::world::World;
use cogsis_sim::models::{Arm, Cause, intended};

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("needs", name)
}

fn opts(config: Config, replicates: usize, arms: &[Arm]) -> Options {
    Options {
        replicates,
        seed: 3,
        jobs: 2,
        config: Some(config),
        models: Models::Intended,
        replays: 1,
        arms: arms.to_vec(),
    }
}

/// A configuration of `needs` restore needs on `channels` channels named `c0`, `c1`, ...,
/// each need under its own lamp (channel `need % channels`) along the bottom wall.
fn shaped(needs: usize, channels: usize) -> Config {
    let mut c = Config::homeostasis();
    c.channels = (0..channels).map(|j| format!("c{j}")).collect();
    let template: Need = c.needs[1].clone();
    c.lamps = (0..needs)
        .map(|i| Lamp {
            position: [224.0 * (i as f64 + 0.5) / needs as f64, 0.0],
            channel: format!("c{}", i % channels),
            peak: 159.6,
            spread: 30.0,
        })
        .collect();
    c.needs = (0..needs)
        .map(|i| Need {
            name: format!("need{i}"),
            zone_channel: format!("c{}", i % channels),
            ..template.clone()
        })
        .collect();
    c.memory = (0..needs)
        .map(|i| (0..channels).map(|j| j == i % channels).collect())
        .collect();
    c.timing.cap = 120.0;
    c
}

#[test]
fn every_shape_from_one_need_and_channel_to_eight_runs_every_arm() {
    for (needs, channels) in [(1, 1), (1, 4), (3, 2), (5, 8), (8, 8), (8, 3)] {
        let c = shaped(needs, channels);
        c.validate().unwrap();
        let world = World::new(&c);
        for arm in Arm::EVERY {
            let r = intended::run_arm(&c, &world, arm, 7, true).unwrap();
            assert!(r.ticks > 0, "{needs}x{channels} {arm:?}");
            assert_eq!(r.memory.len(), needs);
            assert!(r.memory.iter().all(|row| row.len() == channels));
            assert_eq!(
                r.memory, c.memory,
                "the trained image is the configured one"
            );
            if let Cause::Failed(i) = r.cause {
                assert!(i < needs);
            }
            assert!(r.timeline.iter().all(|p| p.values.len() == needs));
        }
    }
}

#[test]
fn every_experiment_runs_a_four_channel_two_need_config() {
    let mut c = shaped(2, 4);
    c.channels[3] = "ir".into();
    c.lamps[1].channel = "ir".into();
    c.needs[1].zone_channel = "ir".into();
    c.memory = vec![
        vec![true, false, false, false],
        vec![false, false, false, true],
    ];
    let cmp = run_experiment(
        Experiment::Homeostasis,
        &opts(c.clone(), 4, &[Arm::Wta, Arm::Ensemble]),
        &|| {},
    )
    .unwrap();
    let Outcome::Comparison(list) = cmp else {
        panic!("a comparison")
    };
    assert_eq!(list[0].summary.arms.list().len(), 4);
    assert_eq!(list[0].summary.pairs.len(), 6);
    let files = cogsis_sim::output::render(&Outcome::Comparison(list)).unwrap();
    let replay = files.iter().find(|f| f.name == "replay.html").unwrap();
    assert!(String::from_utf8_lossy(&replay.bytes).contains("seek ir"));
    for e in [Experiment::Training, Experiment::Traversal] {
        let out = run_experiment(e, &opts(c.clone(), 2, &[]), &|| {}).unwrap();
        cogsis_sim::output::render(&out).unwrap();
    }
}

#[test]
fn triad_runs_with_every_arm_and_holm_corrected_pairs() {
    let dir = scratch("triad");
    let out = dir.join("out");
    let o = run(&[
        "experiment",
        "triad",
        "-n",
        "6",
        "--arms",
        "ensemble,wta,ensemble-majority",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(
        table.contains("Holm-corrected over the 10 pairs"),
        "{table}"
    );
    // One model: the files at the top of the folder.
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    let arms: Vec<&str> = s["arms"]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(arms.len(), 5, "{arms:?}");
    let pairs = s["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 10);
    let raw: Vec<f64> = pairs.iter().map(|p| p["p"].as_f64().unwrap()).collect();
    let holm = cogsis_sim::stats::holm(&raw);
    for (p, h) in pairs.iter().zip(holm) {
        let (p0, ph) = (p["p"].as_f64().unwrap(), p["p_holm"].as_f64().unwrap());
        assert!(ph >= p0 && ph <= 1.0, "{p}");
        assert_eq!(ph, h);
    }
    assert!(s["paper"].is_null());
    assert_eq!(s["model"], "intended");
    let csv = std::fs::read_to_string(out.join("survival.csv")).unwrap();
    assert!(csv.lines().any(|l| l.starts_with("wta,")));
    assert!(csv.lines().any(|l| l.starts_with("ensemble-majority,")));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn training_on_the_triad_reports_its_three_by_three_image() {
    let dir = scratch("training");
    let out = dir.join("out");
    let o = run(&[
        "experiment",
        "training",
        "--setup",
        "triad",
        "-n",
        "2",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        s["needs"],
        serde_json::json!(["repair", "charge", "temperature"])
    );
    assert_eq!(s["channels"], serde_json::json!(["red", "green", "blue"]));
    assert_eq!(
        s["expected"],
        serde_json::json!([[0, 1, 0], [0, 0, 1], [1, 0, 0]])
    );
    for img in s["learned"].as_array().unwrap() {
        let rows = img.as_array().unwrap();
        assert_eq!(rows.len(), 3);
        assert!(rows.iter().all(|r| r.as_array().unwrap().len() == 3));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn shapes_that_disagree_are_refused_naming_the_field() {
    let dir = scratch("bad");
    let out = dir.join("out");
    type Edit = fn(&mut Config);
    let cases: &[(&str, Edit)] = &[
        ("channels must name 1 to 8", |c| {
            c.channels = (0..9).map(|j| format!("c{j}")).collect();
        }),
        ("needs must hold 1 to 8", |c| {
            *c = shaped(9, 2);
        }),
        (
            "memory[0] must have one entry per channel (4: red, green, blue, ir)",
            |c| {
                c.channels.push("ir".into());
            },
        ),
        ("needs[1].zone_channel must name one of the channels", |c| {
            c.needs[1].zone_channel = "uv".into();
        }),
        ("channels[1] must be a name", |c| c.channels[1] = " ".into()),
    ];
    for (needle, edit) in cases {
        let mut c = Config::conflict();
        edit(&mut c);
        let file = dir.join("c.json");
        std::fs::write(&file, serde_json::to_string(&c).unwrap()).unwrap();
        let o = run(&[
            "experiment",
            "conflict",
            "--model",
            "intended",
            "-c",
            file.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{needle}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(needle), "{needle:?} not in {stderr:?}");
        assert!(!out.exists());
    }
    // The published model runs the paper's shape only.
    let mut c = shaped(3, 3);
    c.setup = cogsis_sim::config::Setup::Conflict;
    let e = cogsis_sim::models::published::run_arm(&c, Arm::Cdm, 1, false).unwrap_err();
    assert!(e.to_string().contains("the paper's two needs"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The winner-take-all weighs each need's deficit by how strongly its colour is seen.
#[test]
fn the_winner_take_all_follows_the_cue_it_sees() {
    use cogsis_sim::config::{Channel, MAX_CHANNELS};
    use cogsis_sim::models::Behaviour;
    use cogsis_sim::models::intended::brain::Senses;
    use cogsis_sim::models::intended::cogsis::{Decider, Learning, brain};
    let c = Config::homeostasis();
    // Temperature 10: warmth urgency 45 / 20 − 1 = 1.25; charge 5: 20 / 10 − 1 = 1.
    let internals = [10.0f32, 5.0];
    let in_zone = [false, false];
    let senses = |blue: f64| {
        let mut light = [0.0; MAX_CHANNELS];
        light[2] = blue;
        Senses {
            light,
            proximity: [30.0; 8],
            nearest_wall: None,
            internals: &internals,
            in_zone: &in_zone,
            new_period: false,
        }
    };
    // In the dark the larger deficit wins: warmth, seek red.
    let mut b = brain(&c, Decider::Wta, Learning::Off).unwrap();
    let act = b.tick(&senses(0.0), 0.0).unwrap();
    assert_eq!(act.active.bits(), 0b01);
    assert_eq!(act.behaviour, Behaviour::Seek(Channel::RED));
    // Under the full blue lamp charge's motivation doubles (1 · (1 + 1) = 2 > 1.25).
    let mut b = brain(&c, Decider::Wta, Learning::Off).unwrap();
    let act = b.tick(&senses(159.6), 0.0).unwrap();
    assert_eq!(act.active.bits(), 0b10);
    assert_eq!(act.behaviour, Behaviour::Seek(Channel::BLUE));
    // A majority ensemble of flock and threshold acts only where both do: at the start the
    // flock has decided nothing, so nothing is active although the threshold's rule fires.
    let mut e = brain(
        &c,
        Decider::Ensemble {
            flock_seed: 1,
            rule: cogsis_control::Combine::Majority,
        },
        Learning::Off,
    )
    .unwrap();
    let low = [10.0f32, 2.0]; // both below their control thresholds (20, 2.5)
    let s = Senses {
        internals: &low,
        ..senses(0.0)
    };
    assert!(e.tick(&s, 0.0).unwrap().active.is_empty());
    let mut any = brain(
        &c,
        Decider::Ensemble {
            flock_seed: 1,
            rule: cogsis_control::Combine::Any,
        },
        Learning::Off,
    )
    .unwrap();
    assert_eq!(any.tick(&s, 0.0).unwrap().active.bits(), 0b11);
    assert_eq!(
        Arm::from_name("ensemble-majority"),
        Some(Arm::EnsembleMajority)
    );
}

/// Traversal takes the lamps of needs to restore as its targets (the triad's heat lamp is
/// none), and every other experiment of the intended model runs the triad too.
#[test]
fn every_intended_experiment_runs_the_triad() {
    let mut c = Config::triad();
    c.timing.cap = 300.0;
    for e in [
        Experiment::Triad,
        Experiment::Training,
        Experiment::Traversal,
        Experiment::Faults,
        Experiment::Relocation,
    ] {
        let out = run_experiment(e, &opts(c.clone(), 2, &[Arm::Wta]), &|| {})
            .unwrap_or_else(|err| panic!("{e:?}: {err}"));
        if let Outcome::Traversal(t) = &out {
            let names: Vec<&str> = t.summary.targets.iter().map(|a| a.need.as_str()).collect();
            assert_eq!(names, ["charge", "repair"]);
        }
        cogsis_sim::output::render(&out).unwrap();
    }
    let one = Config::conflict();
    let e = run_experiment(Experiment::Traversal, &opts(one, 2, &[]), &|| {}).unwrap_err();
    assert!(e.to_string().contains("at least two lamps"), "{e}");
}
