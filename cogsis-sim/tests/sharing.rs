//! Several robots in one arena: one robot runs exactly as the one-robot loop, robots never
//! overlap, sharing passes a learned association on, bad values are refused by their path,
//! and `experiment sharing` writes its files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;
use std::process::{Command, Output};

use cogsis_sim::config::{Config, Policy, Sharing};
use cogsis_sim::models::intended::brain::Brain;
use cogsis_sim::models::intended::cogsis::{self, Decider, Learning};
use cogsis_sim::models::intended::swarm::{SwarmSpec, robot_seed, run_swarm, start_poses};
use cogsis_sim::models::intended::world::{Pose, World};
use cogsis_sim::models::{Arm, intended::run_arm};
use cogsis_sim::seed::{flock_seed, replicate_seed};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cogsis-sim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("cogsis-sim-sharing-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn brains(config: &Config, seed: u64, decider: Option<Decider>, learning: Learning) -> Vec<Box<dyn Brain + Send>> {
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
                    (one.seconds.to_bits(), one.ticks, one.censored, one.cause, &one.memory),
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
