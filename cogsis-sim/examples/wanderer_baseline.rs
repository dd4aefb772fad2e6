//! How lenient is the arena? The `cogsis-control` controller with a decision maker that never
//! activates a need (so the robot only wanders and turns away from walls), 200 replicates of
//! each setup and both wall rules, on the experiments' seeds.
//!
//! ```sh
//! cargo run --release -p cogsis-sim --example wanderer_baseline
//! ```
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_cdm::NeedSet;
use cogsis_sim::config::{Config, WallTurn};
use cogsis_sim::models::intended::cogsis::CogsisBrain;
use cogsis_sim::models::intended::fixed::FixedDm;
use cogsis_sim::models::intended::run::{RunSpec, run, start_pose};
use cogsis_sim::models::intended::world::World;
use cogsis_sim::seed::replicate_seed;
use cogsis_sim::stats;

fn main() {
    for base in [Config::homeostasis(), Config::conflict()] {
        for wall_turn in [WallTurn::Reflect, WallTurn::FaceAway] {
            let mut config = base.clone();
            config.robot.wall_turn = wall_turn;
            let world = World::new(&config);
            let (mut minutes, mut in_zone, mut ticks) = (Vec::new(), 0usize, 0usize);
            for i in 0..200 {
                let seed = replicate_seed(1, i);
                let dm = FixedDm::new(config.needs.len(), NeedSet::EMPTY);
                let mut brain = CogsisBrain::<_, 2>::with_urgencies(&config, dm, false).unwrap();
                let spec = RunSpec {
                    record: true,
                    ..RunSpec::default()
                };
                let r = run(&config, &world, &mut brain, start_pose(&config, seed), spec).unwrap();
                minutes.push(r.seconds / 60.0);
                // Need 1 is charge in both presets.
                in_zone += r
                    .trace
                    .iter()
                    .filter(|p| World::in_zone(&world.zones()[1], &world.light(p.x, p.y)))
                    .count();
                ticks += r.trace.len();
            }
            let survived = minutes.iter().filter(|&&m| m >= 29.0).count();
            println!(
                "{:<11} walls {:<9}: survives 29 min in {survived}/200 runs (median {:.1} min), {:.0}% of the time in the charging zone",
                config.setup.name(),
                format!("{wall_turn:?}"),
                stats::median(&minutes),
                100.0 * in_zone as f64 / ticks.max(1) as f64
            );
        }
    }
}
