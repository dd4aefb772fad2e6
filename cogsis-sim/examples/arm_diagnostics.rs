//! Why does one arm outlive the other in a configuration? For each arm of the intended
//! model, over recorded replicates: survival, how long its decisions last, how long a trip to
//! a zone takes once decided and how many trips it abandons, and where its time goes (in each
//! need's zone, dwelling, seeking, fleeing, wandering). The sensitivity atlas quotes it for
//! the cells it explains.
//!
//! ```sh
//! cargo run --release -p cogsis-sim --example arm_diagnostics -- conflict [-n 100] [--set PATH=VALUE ...]
//! ```
//! The first argument is a preset (`homeostasis`, `conflict`, `lab`, `lab-conflict`); `--set`
//! takes the sweep's `PATH=VALUE`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::{Config, Polarity};
use cogsis_sim::experiments::sweep::Plan;
use cogsis_sim::models::intended::run_arm;
use cogsis_sim::models::intended::world::World;
use cogsis_sim::models::{Arm, Behaviour, Cause, RunResult};
use cogsis_sim::seed::replicate_seed;
use cogsis_sim::stats;

/// Per need: decision episodes (s), trips (s from deciding to reaching the goal: inside a
/// restore need's zone, outside an avoid need's), and trips abandoned.
#[derive(Default)]
struct NeedStats {
    episodes: Vec<f64>,
    trips: Vec<f64>,
    abandoned: usize,
}

fn main() {
    let mut args = std::env::args().skip(1);
    let preset = args.next().unwrap_or_else(|| "conflict".into());
    let base = match preset.as_str() {
        "homeostasis" => Config::homeostasis(),
        "conflict" => Config::conflict(),
        "lab" => Config::lab(),
        "lab-conflict" => Config::lab_conflict(),
        other => panic!("unknown preset {other}"),
    };
    let (mut n, mut sets) = (100usize, Vec::new());
    while let Some(a) = args.next() {
        match a.as_str() {
            "-n" => n = args.next().unwrap().parse().unwrap(),
            "--set" => sets.push(args.next().unwrap()),
            other => panic!("unknown argument {other}"),
        }
    }
    let config = Plan::with_sets(&base, &sets).unwrap_or_else(|e| panic!("{e}"));
    let world = World::new(&config);
    let tick = config.timing.tick();
    println!("{preset} {} ({n} replicates, seed 1)", sets.join(" "));
    for arm in Arm::ALL {
        let mut minutes = Vec::new();
        let mut failed = vec![0usize; config.needs.len()];
        let mut needs: Vec<NeedStats> = config.needs.iter().map(|_| NeedStats::default()).collect();
        let (mut ticks, mut in_zone) = (0usize, vec![0usize; config.needs.len()]);
        let mut behaviour = [0usize; 4]; // dwell, seek, flee, wander
        for i in 0..n {
            let r: RunResult = run_arm(&config, &world, arm, replicate_seed(1, i), true).unwrap();
            minutes.push(r.seconds / 60.0);
            if let Cause::Failed(k) = r.cause {
                failed[k] += 1;
            }
            assert!(
                r.trace.len() as u64 + 1 >= r.ticks,
                "thinned trace: lower timing.cap"
            );
            for (k, (need, s)) in config.needs.iter().zip(&mut needs).enumerate() {
                let zone = world.zones()[k];
                let goal = |x: f64, y: f64| {
                    let inside = World::in_zone(&zone, &world.light(x, y));
                    match need.polarity {
                        Polarity::Restore => inside,
                        Polarity::Avoid => !inside,
                    }
                };
                // (start, reached) of the open episode.
                let mut open: Option<(f64, Option<f64>, bool)> = None;
                for p in &r.trace {
                    let active = p.active & (1 << k) != 0;
                    open = match (open, active) {
                        (None, true) => Some((p.t, None, goal(p.x, p.y))),
                        (Some((t0, reached, at_goal)), true) => {
                            let reached =
                                reached.or_else(|| (!at_goal && goal(p.x, p.y)).then_some(p.t));
                            Some((t0, reached, at_goal))
                        }
                        (Some((t0, reached, at_goal)), false) => {
                            s.episodes.push(p.t - t0);
                            if !at_goal {
                                match reached {
                                    Some(t) => s.trips.push(t - t0),
                                    None => s.abandoned += 1,
                                }
                            }
                            None
                        }
                        (None, false) => None,
                    };
                }
                if let Some((t0, Some(t), false)) = open {
                    s.trips.push(t - t0);
                }
            }
            for p in &r.trace {
                ticks += 1;
                let rgb = world.light(p.x, p.y);
                for (z, zone) in in_zone.iter_mut().zip(world.zones()) {
                    *z += usize::from(World::in_zone(zone, &rgb));
                }
                behaviour[match p.behaviour {
                    Behaviour::Dwell => 0,
                    Behaviour::Seek(_) => 1,
                    Behaviour::Flee(_) => 2,
                    Behaviour::Wander => 3,
                }] += 1;
            }
        }
        let share = |c: usize| 100.0 * c as f64 / ticks.max(1) as f64;
        let q = stats::quartiles(&minutes);
        let capped = minutes
            .iter()
            .filter(|&&m| m * 60.0 >= config.timing.cap - tick)
            .count();
        println!(
            "  {:<9} survival median {:.2} min (q1 {:.2}, q3 {:.2}), {capped}/{n} at the cap, failed: {}",
            arm.name(),
            q[1],
            q[0],
            q[2],
            config
                .needs
                .iter()
                .zip(&failed)
                .map(|(nd, f)| format!("{} {f}", nd.name))
                .collect::<Vec<_>>()
                .join(", ")
        );
        for (need, s) in config.needs.iter().zip(&needs) {
            let e = stats::quartiles(&s.episodes);
            let t = stats::quartiles(&s.trips);
            let trips = s.trips.len() + s.abandoned;
            println!(
                "    {:<11} decisions {:>4} (median {:>5.1} s, q3 {:>5.1} s); trips to the goal {:>4}: reached in median {:>5.1} s (q3 {:>5.1}), abandoned {:>3.0}%",
                need.name,
                s.episodes.len(),
                e[1],
                e[2],
                trips,
                t[1],
                t[2],
                100.0 * s.abandoned as f64 / trips.max(1) as f64
            );
        }
        println!(
            "    time: {} ; dwell {:.0}%, seek {:.0}%, flee {:.0}%, wander {:.0}%",
            config
                .needs
                .iter()
                .zip(&in_zone)
                .map(|(nd, &z)| format!("in {} zone {:.0}%", nd.name, share(z)))
                .collect::<Vec<_>>()
                .join(", "),
            share(behaviour[0]),
            share(behaviour[1]),
            share(behaviour[2]),
            share(behaviour[3])
        );
    }
}
