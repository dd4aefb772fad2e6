//! Several robots in one arena: one robot runs exactly as the one-robot loop, robots never
//! overlap, sharing passes a learned association on, bad values are refused by their path,
//! and `experiment sharing` writes its files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::{Config, Policy, Sharing};
use cogsis_sim::models::intended::brain::Brain;
use cogsis_sim::models::intended::cogsis::{self, Decider, Learning};
use cogsis_sim::models::intended::swarm::{SwarmSpec, robot_seed, run_swarm, start_poses};
use cogsis_sim::models::intended::world::{Pose, World};
use cogsis_sim::models::{Arm, intended::run_arm};
use cogsis_sim::seed::{flock_seed, replicate_seed};

mod common;
use common::run;

fn scratch(name: &str) -> std::path::PathBuf {
    common::scratch("sharing", name)
}

fn brains(
    config: &Config,
    seed: u64,
    decider: Option<Decider>,
    learning: Learning,
) -> Vec<Box<dyn Brain + Send>> {
    (0..config.arena.robots as usize)
        .map(|i| {
            let d = decider.unwrap_or(Decider::Cdm {
                flock_seed: flock_seed(robot_seed(seed, i)),
            });
            cogsis::brain(config, d, learning).unwrap()
        })
        .collect()
}

#[test]
fn one_robot_runs_bit_for_bit_as_the_one_robot_loop() {
    for config in [Config::homeostasis(), Config::conflict()] {
        let world = World::new(&config);
        for i in 0..4 {
            let seed = replicate_seed(7, i);
            for (arm, decider) in [
                (
                    Arm::Cdm,
                    Decider::Cdm {
                        flock_seed: flock_seed(seed),
                    },
                ),
                (Arm::Threshold, Decider::Threshold),
            ] {
                let one = run_arm(&config, &world, arm, seed, false).unwrap();
                let mut b = brains(&config, seed, Some(decider), Learning::Off);
                let poses = start_poses(&config, seed).unwrap();
                let spec = SwarmSpec {
                    seed,
                    ..SwarmSpec::default()
                };
                let s = run_swarm(&config, &world, &mut b, poses, &spec).unwrap();
                let r = &s.robots[0];
                assert_eq!(
                    (r.seconds.to_bits(), r.ticks, r.censored, r.cause, &r.memory),
                    (
                        one.seconds.to_bits(),
                        one.ticks,
                        one.censored,
                        one.cause,
                        &one.memory
                    ),
                    "{:?} {arm:?} replicate {i}",
                    config.setup
                );
            }
        }
    }
}

#[test]
fn sixteen_robots_never_overlap() {
    let mut config = Config::homeostasis();
    config.arena.robots = 16;
    config.sharing.policy = Policy::Contact;
    config.validate().unwrap();
    let world = World::new(&config);
    let seed = replicate_seed(3, 0);
    let mut b = brains(&config, seed, None, Learning::Online);
    let poses = start_poses(&config, seed).unwrap();
    let spec = SwarmSpec {
        seed,
        paths: true,
        ..SwarmSpec::default()
    };
    let s = run_swarm(&config, &world, &mut b, poses, &spec).unwrap();
    let paths: Vec<&Vec<(f64, f64)>> = s.robots.iter().map(|r| &r.path).collect();
    let longest = paths.iter().map(|p| p.len()).max().unwrap();
    assert!(longest > 1000, "{longest}");
    let min = 2.0 * config.robot.radius - 1e-6;
    let mut closest = f64::INFINITY;
    for t in 0..longest {
        // A dead robot stays where it was last.
        let at: Vec<(f64, f64)> = paths.iter().map(|p| p[t.min(p.len() - 1)]).collect();
        for i in 0..at.len() {
            for j in i + 1..at.len() {
                let d = ((at[i].0 - at[j].0).powi(2) + (at[i].1 - at[j].1).powi(2)).sqrt();
                closest = closest.min(d);
                assert!(d >= min, "robots {i} and {j} at {d} cm at tick {t}");
            }
        }
    }
    // They do meet.
    assert!(closest < 2.0 * config.robot.radius + 1.0, "{closest}");
}

/// Robot 0 starts trained (it knows charge → blue), robot 1 empty and learning, both far
/// from the blue lamp for a run too short to reach it: only sharing can teach robot 1.
#[test]
fn sharing_teaches_a_robot_the_charger_it_never_visited() {
    let mut config = Config::homeostasis();
    config.arena.robots = 2;
    config.timing.cap = 5.0;
    let poses = vec![
        Pose {
            x: 20.0,
            y: 20.0,
            heading: 0.0,
        },
        Pose {
            x: 20.0,
            y: 40.0,
            heading: 0.0,
        },
    ];
    let blue = config.channel("blue").unwrap().index();
    let mut learned = Vec::new();
    for policy in [Policy::None, Policy::Contact, Policy::Broadcast] {
        config.sharing = Sharing {
            policy,
            ..Sharing::default()
        };
        config.validate().unwrap();
        let world = World::new(&config);
        let mut b: Vec<Box<dyn Brain + Send>> = vec![
            cogsis::brain(&config, Decider::Cdm { flock_seed: 1 }, Learning::Continued).unwrap(),
            cogsis::brain(&config, Decider::Cdm { flock_seed: 2 }, Learning::Online).unwrap(),
        ];
        let spec = SwarmSpec {
            seed: 5,
            knows: vec![(1, blue)],
            paths: true,
            ..SwarmSpec::default()
        };
        let s = run_swarm(&config, &world, &mut b, poses.clone(), &spec).unwrap();
        // Robot 1 stayed out of the blue lamp's reach (cue level 20 within ~102 cm).
        assert!(s.robots[1].path.iter().all(|&(x, _)| x < 100.0));
        learned.push((s.robots[1].memory[1][blue], s.merges, s.robots[1].knows_at));
    }
    assert_eq!(learned[0], (false, 0, None), "no sharing, no charger");
    for l in &learned[1..] {
        assert!(l.0 && l.1 > 0 && l.2.is_some(), "{learned:?}");
    }
}

#[test]
fn bad_swarm_values_are_refused_by_their_path() {
    let dir = scratch("bad");
    for (field, value, path) in [
        ("arena", ("robots", serde_json::json!(0)), "arena.robots"),
        ("arena", ("robots", serde_json::json!(65)), "arena.robots"),
        ("robot", ("radius", serde_json::json!(-1.0)), "robot.radius"),
        (
            "robot",
            ("radius", serde_json::json!(100.0)),
            "robot.radius",
        ),
        (
            "sharing",
            ("range", serde_json::json!(-5.0)),
            "sharing.range",
        ),
        (
            "sharing",
            ("every", serde_json::json!(0.0)),
            "sharing.every",
        ),
    ] {
        let mut v: serde_json::Value =
            serde_json::from_str(&Config::homeostasis().to_json().unwrap()).unwrap();
        if v.get(field).is_none() {
            v[field] = serde_json::json!({"policy": "contact"});
        }
        v[field][value.0] = value.1.clone();
        let file = dir.join("c.json");
        std::fs::write(&file, serde_json::to_string(&v).unwrap()).unwrap();
        let o = run(&[
            "experiment",
            "sharing",
            "-n",
            "2",
            "-c",
            file.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{path}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(path), "{path}: {err}");
    }
    // Experiments of one robot refuse several.
    let mut v: serde_json::Value =
        serde_json::from_str(&Config::homeostasis().to_json().unwrap()).unwrap();
    v["arena"]["robots"] = serde_json::json!(4);
    let file = dir.join("four.json");
    std::fs::write(&file, serde_json::to_string(&v).unwrap()).unwrap();
    let o = run(&[
        "experiment",
        "homeostasis",
        "-n",
        "2",
        "-c",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("arena.robots"));
    // Too many robots for the start box.
    let mut c = Config::homeostasis();
    c.arena.robots = 64;
    c.robot.radius = 20.0;
    assert!(
        c.validate()
            .unwrap_err()
            .to_string()
            .contains("arena.robots")
    );
    // Defaults stay out of files; the published model refuses several robots and sharing.
    let json = Config::homeostasis().to_json().unwrap();
    assert!(!json.contains("robots") && !json.contains("radius") && !json.contains("sharing"));
    let mut two = Config::homeostasis();
    two.arena.robots = 2;
    assert_eq!(Config::from_json(&two.to_json().unwrap()).unwrap(), two);
    let e = cogsis_sim::models::published::run_arm(&two, Arm::Cdm, 1, false).unwrap_err();
    assert!(e.to_string().contains("arena.robots"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_sharing_experiment_writes_its_files() {
    let dir = scratch("exp");
    let out = dir.join("out");
    let o = run(&[
        "experiment",
        "sharing",
        "-n",
        "2",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("sharing against not"), "{table}");
    let csv = std::fs::read_to_string(out.join("sharing.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 2 * 8);
    assert!(
        csv.starts_with("condition,replicate,robot,survival_minutes,cause,knows_charger_minutes")
    );
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["groups"].as_array().unwrap().len(), 2);
    assert_eq!(s["robots"], 8);
    for f in ["paths.svg", "knowledge.svg"] {
        assert!(
            std::fs::read_to_string(out.join(f))
                .unwrap()
                .contains("<svg"),
            "{f}"
        );
    }
    // The same seed gives the same files.
    let again = dir.join("again");
    let o = run(&[
        "experiment",
        "sharing",
        "-n",
        "2",
        "-j",
        "1",
        "-o",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(
        csv,
        std::fs::read_to_string(again.join("sharing.csv")).unwrap()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
