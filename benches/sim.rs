//! One replicate of the simulated conflict experiment (29-minute cap, 3,866 control ticks,
//! 7,732 CDM steps), per arm, against a baseline in the same run: the same world loop
//! driven by a controller that only steps forward (the cost of the world and the run loop
//! alone).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::hint::black_box;

use cogsis_sim::config::Config;
use cogsis_sim::models::intended::brain::{Act, Brain, BrainError, Senses};
use cogsis_sim::models::intended::run::{RunSpec, run, start_pose};
use cogsis_sim::models::intended::run_arm;
use cogsis_sim::models::intended::world::{Motion, World};
use cogsis_sim::models::{Arm, Behaviour};
use cogsis_sim::seed::replicate_seed;
use criterion::{Criterion, criterion_group, criterion_main};

/// Baseline: straight ahead, turning about at walls.
struct Forward;

impl Brain for Forward {
    fn tick(&mut self, s: &Senses<'_>, _now: f64) -> Result<Act, BrainError> {
        let turn = if s.proximity[0] < 10.0 { 3.0 } else { 0.0 };
        Ok(Act {
            motion: Motion { turn, forward: 5.0 },
            behaviour: Behaviour::Wander,
            active: Default::default(),
        })
    }
    fn memory(&self) -> Vec<Vec<bool>> {
        Vec::new()
    }
}

fn bench(c: &mut Criterion) {
    // A config whose runs all last the full 29 minutes: nothing fails.
    let mut config = Config::conflict();
    for n in &mut config.needs {
        n.fail = None;
    }
    let world = World::new(&config);
    let seed = replicate_seed(1, 0);
    let mut g = c.benchmark_group("conflict replicate, 29 min");
    g.sample_size(20);
    g.bench_function("baseline: world + run loop, forward-only controller", |b| {
        b.iter(|| {
            let mut brain = Forward;
            let pose = start_pose(&config, seed);
            black_box(run(&config, &world, &mut brain, pose, RunSpec::default()).unwrap())
        })
    });
    for arm in [Arm::Cdm, Arm::Threshold] {
        g.bench_function(
            format!("{} arm (cogsis-control controller)", arm.name()),
            |b| {
                b.iter(|| black_box(run_arm(&config, &world, arm, black_box(seed), false).unwrap()))
            },
        );
    }
    g.finish();

    // The published model, 2,000 loops with failures switched off (the needs' fail points
    // removed, so every run lasts the same number of loops): 4,000 sequential flock steps in
    // the CDM arm, none in the conflict threshold arm (its background CDM is read by nobody).
    let mut published = Config::conflict();
    for n in &mut published.needs {
        n.fail = None;
    }
    published.published.cap_loops = 2_000;
    let mut g = c.benchmark_group("published conflict replicate, 2,000 loops");
    g.sample_size(20);
    for arm in [Arm::Cdm, Arm::Threshold] {
        g.bench_function(format!("{} arm", arm.name()), |b| {
            b.iter(|| {
                black_box(
                    cogsis_sim::models::published::run_arm(&published, arm, black_box(seed), false)
                        .unwrap(),
                )
            })
        });
    }
    g.finish();
}

/// Sixteen robots in the homeostasis arena for the 29-minute cap, CDM controllers learning
/// online, contact sharing (issue 15's speed target: at most 0.5 s on one core).
fn swarm(c: &mut Criterion) {
    use cogsis_sim::config::Policy;
    use cogsis_sim::models::intended::cogsis::{self, Decider, Learning};
    use cogsis_sim::models::intended::swarm::{SwarmSpec, robot_seed, run_swarm, start_poses};
    use cogsis_sim::seed::flock_seed;
    let mut config = Config::homeostasis();
    config.arena.robots = 16;
    config.sharing.policy = Policy::Contact;
    config.validate().unwrap();
    let world = World::new(&config);
    let seed = replicate_seed(1, 0);
    let mut g = c.benchmark_group("swarm, 16 robots, 29 min");
    g.sample_size(10);
    g.bench_function("cdm arm, online learning, contact sharing", |b| {
        b.iter(|| {
            let mut brains: Vec<Box<dyn Brain + Send>> = (0..16)
                .map(|i| {
                    let d = Decider::Cdm {
                        flock_seed: flock_seed(robot_seed(seed, i)),
                    };
                    cogsis::brain(&config, d, Learning::Online).unwrap()
                })
                .collect();
            let poses = start_poses(&config, seed).unwrap();
            let spec = SwarmSpec {
                seed,
                ..SwarmSpec::default()
            };
            black_box(run_swarm(&config, &world, &mut brains, poses, &spec).unwrap())
        });
    });
    g.finish();
}

criterion_group!(benches, bench, swarm);
criterion_main!(benches);
