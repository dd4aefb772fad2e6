//! How long do the decision makers hold a decision? For each setup, wall rule and arm: the
//! median and upper quartile of the length of each need's activation episodes over 50
//! replicates, beside the time a robot needs to reach each lamp from the other one.
//!
//! ```sh
//! cargo run --release -p cogsis-sim --example decision_durations
//! ```
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::{Config, WallTurn};
use cogsis_sim::experiments::{Experiment, Models, Options, Outcome};
use cogsis_sim::models::Arm;
use cogsis_sim::models::intended::run_arm;
use cogsis_sim::models::intended::world::World;
use cogsis_sim::seed::replicate_seed;
use cogsis_sim::stats;

fn main() {
    for wall_turn in [WallTurn::Reflect, WallTurn::FaceAway] {
        for base in [Config::homeostasis(), Config::conflict()] {
            let mut config = base.clone();
            config.robot.wall_turn = wall_turn;
            let world = World::new(&config);
            for arm in [Arm::Cdm, Arm::Threshold] {
                let mut episodes = vec![Vec::new(); config.needs.len()];
                for i in 0..50 {
                    let r = run_arm(&config, &world, arm, replicate_seed(1, i), true).unwrap();
                    for (need, eps) in episodes.iter_mut().enumerate() {
                        let mut start = None;
                        for p in &r.trace {
                            match (p.active & (1 << need) != 0, start) {
                                (true, None) => start = Some(p.t),
                                (false, Some(s)) => {
                                    eps.push(p.t - s);
                                    start = None;
                                }
                                _ => {}
                            }
                        }
                    }
                }
                let text: Vec<String> = episodes
                    .iter()
                    .zip(&config.needs)
                    .map(|(e, n)| {
                        let q = stats::quartiles(e);
                        format!(
                            "{} {} episodes, median {:.1} s, q3 {:.1} s",
                            n.name,
                            e.len(),
                            q[1],
                            q[2]
                        )
                    })
                    .collect();
                println!(
                    "{:<11} walls {:<9} {:<9}: {}",
                    config.setup.name(),
                    format!("{wall_turn:?}"),
                    arm.name(),
                    text.join("; ")
                );
            }
        }
        let opts = Options {
            replicates: 50,
            seed: 1,
            jobs: 2,
            config: Some({
                let mut c = Config::homeostasis();
                c.robot.wall_turn = wall_turn;
                c
            }),
            models: Models::Intended,
            replays: 0,
            arms: Vec::new(),
        };
        if let Outcome::Traversal(t) =
            cogsis_sim::experiments::run_experiment(Experiment::Traversal, &opts, &|| {}).unwrap()
        {
            for a in &t.summary.targets {
                println!(
                    "traversal   walls {:<9} to the {} lamp: median {:.1} s, q3 {:.1} s",
                    format!("{wall_turn:?}"),
                    a.channel,
                    a.quartiles[1],
                    a.quartiles[2]
                );
            }
        }
    }
}
