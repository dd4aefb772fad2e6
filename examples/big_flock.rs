//! Times steps of a large run-time sized flock (the project's target: "a 100,000-agent flock from its
//! default start: one step in milliseconds, not quadratic").
//!
//! The flock is the reference configuration with `N` agents (default 100,000) in a world of
//! side `W` (default 1,000: the start square of 100,000 agents, half-side
//! `FlockConfig::start_spread` ≈ 395, needs a side of at least 791). Pass `W = 60` for the
//! reference world itself, which no start can keep sparse: 100,000 agents over 3,600 square
//! units are 28 per unit², about 6,000 neighbours per agent, and a step takes seconds.
//!
//! `cargo run --release -p cogsis-examples --example big_flock [N] [W]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;
use std::time::Instant;

use cogsis_cdm::{DecisionMaker, DynFlock, FlockConfig};
use rand_core::SeedableRng;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args
        .next()
        .map_or(100_000, |s| s.parse().expect("N: a number of agents"));
    let world: f32 = args
        .next()
        .map_or(1_000.0, |s| s.parse().expect("W: a world side"));
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.world_size = world;
    cfg.validate().expect("a valid configuration");
    let t = Instant::now();
    let mut flock = match DynFlock::new(&cfg, n, &mut rand_pcg::Pcg32::seed_from_u64(1)) {
        Ok(f) => f,
        Err(e) => {
            // e.g. 100,000 agents in the reference world of side 60 (at most 2,304 placed).
            eprintln!("big_flock: {e}");
            std::process::exit(2);
        }
    };
    println!(
        "{n} agents, world side {world}, start half-side {:.1} around ({}, {}); built in {:.1?}",
        cfg.start_spread(n),
        cfg.start.centre.x,
        cfg.start.centre.y,
        t.elapsed()
    );
    let mut times = Vec::new();
    for k in 0..7 {
        let t = Instant::now();
        flock.step(&[0.0, 1.0], Duration::from_millis(225)).unwrap();
        let dt = t.elapsed();
        println!(
            "step {k}: {:.2} ms, {:.1} neighbours per agent",
            dt.as_secs_f64() * 1e3,
            flock.neighbour_pairs() as f64 / n as f64
        );
        times.push(dt);
    }
    times.sort();
    println!(
        "median step: {:.2} ms",
        times[times.len() / 2].as_secs_f64() * 1e3
    );
}
