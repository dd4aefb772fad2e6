//! Criterion benchmarks of the flocking CDM step (targets: 15 agents ≤ 1 µs, 1,000 agents
//! ≤ 100 µs, 10,000 agents ≤ 2 ms per step).
//!
//! `cargo bench -p cogsis-benches --bench flock`
//!
//! Every measurement but the `running` ones is one step from the same state: the flock is stepped 25 times (so the
//! virtual goals and average headings are set), then each iteration steps a clone of that
//! state (`iter_batched`, the clone is not timed). The mean number of neighbours per agent in
//! that state is printed, because the cost of a step is linear in it.
//!
//! - `flock/step/f32/15` and `flock/step/f64/15`: the reference flock (`Flock<_, 15>`, no
//!   heap, all pairs) in the reference world, stepped through `DecisionMaker::step` with
//!   urgencies `[0.5, 2.0]`.
//! - `flock/step/running/f32/15` and `.../f64/15`: the same flocks running, one live flock
//!   stepped on and on (the mean over the states it passes through while criterion measures).
//! - `flock/step/sequential/f32/15` and `flock/step/sequential/running/f32/15`: the same, with
//!   `FlockConfig::published()` (`UpdateOrder::Sequential`: agent by agent, in place, as the
//!   authors' C++ core), from its own state after 25 steps and running.
//! - `flock/step/f32/{100, 1000, 10000}`: `DynFlock<f32>`, automatic search (the grid from
//!   `AUTO_GRID_MIN_AGENTS` agents on), in a world scaled to keep the **reference world's
//!   density** (15 agents per 60 × 60): side `60 √(N/15)`, attractors and start moved with it,
//!   agents starting uniformly over the whole world (about one neighbour per agent).
//! - `flock/dense/f32/{1000, 10000}`: the worst case, a world of side `2.5 √N` (one agent per
//!   d² = 6.25 square units, the lattice spacing of a flock in formation: about 35 neighbours
//!   per agent).
//! - `flock/search/{all-pairs, grid}/N`: both strategies on the same flocks (25 to 1,000
//!   agents, reference density and dense) to show the crossover behind `AUTO_GRID_MIN_AGENTS`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use core::hint::black_box;
use core::time::Duration;

use cogsis_cdm::{DecisionMaker, DynFlock, Flock, FlockConfig, NeighbourSearch, Real, Vec2};
use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, criterion_group, criterion_main,
};
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);
const URGENCIES: [f32; 2] = [0.5, 2.0];

/// Side of the world that keeps the reference world's density (15 agents per 3,600).
fn reference_side(n: usize) -> f64 {
    60.0 * (n as f64 / 15.0).sqrt()
}

/// Side of the world with one agent per d² (a flock in formation).
fn dense_side(n: usize) -> f64 {
    2.5 * (n as f64).sqrt()
}

/// The reference model in a world of side `side`, agents spread over all of it.
fn scaled_config<T: Real>(side: f64, search: NeighbourSearch) -> FlockConfig<T> {
    let k = side / 60.0;
    let mut cfg = FlockConfig::<T>::reference();
    let scale =
        |v: Vec2<T>| Vec2::new(T::from_f64(v.x.to_f64() * k), T::from_f64(v.y.to_f64() * k));
    cfg.world_size = T::from_f64(side);
    for a in cfg.needs.iter_mut() {
        a.centre = scale(a.centre);
    }
    if let Some(a) = cfg.neutral.as_mut() {
        a.centre = scale(a.centre);
    }
    cfg.start.centre = Vec2::new(T::from_f64(side / 2.0), T::from_f64(side / 2.0));
    cfg.start.spread = T::from_f64(side / 2.0);
    // The neighbourhood may not exceed half the world (validated); only bites below ~45 agents.
    if cfg.neighbour_radius.to_f64() > side / 2.0 {
        cfg.neighbour_radius = T::from_f64(side / 2.0);
    }
    cfg.search = search;
    cfg
}

fn dyn_flock(n: usize, side: f64, search: NeighbourSearch) -> DynFlock<f32> {
    let cfg = scaled_config::<f32>(side, search);
    let mut f = DynFlock::new(&cfg, n, &mut rand_pcg::Pcg32::seed_from_u64(1)).unwrap();
    for _ in 0..25 {
        f.step(&URGENCIES, DT).unwrap();
    }
    f
}

/// Benchmarks one step from `state` (cloned per iteration, clone not timed).
fn bench_step<D: DecisionMaker + Clone>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    id: BenchmarkId,
    state: &D,
) {
    g.bench_function(id, |b| {
        b.iter_batched_ref(
            || state.clone(),
            |f| black_box(f.step(black_box(&URGENCIES), DT).ok()),
            BatchSize::SmallInput,
        )
    });
}

fn report(name: &str, world: f32, grid: bool, pairs: u64, n: usize) {
    eprintln!(
        "{name}: world side {world:.1}, grid {grid}, {:.2} neighbours per agent",
        pairs as f64 / n as f64
    );
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("flock/step");
    let mut f = Flock::<f32, 15>::new(
        &FlockConfig::default(),
        &mut rand_pcg::Pcg32::seed_from_u64(1),
    )
    .unwrap();
    let mut d = Flock::<f64, 15>::new(
        &FlockConfig::default(),
        &mut rand_pcg::Pcg32::seed_from_u64(1),
    )
    .unwrap();
    for _ in 0..25 {
        f.step(&URGENCIES, DT).unwrap();
        d.step(&URGENCIES, DT).unwrap();
    }
    report(
        "flock/step/f32/15",
        60.0,
        f.uses_grid(),
        f.neighbour_pairs(),
        15,
    );
    eprintln!(
        "size_of::<Flock<f32, 15>>() = {} B",
        core::mem::size_of::<Flock<f32, 15>>()
    );
    bench_step(&mut g, BenchmarkId::new("f32", 15), &f);
    bench_step(&mut g, BenchmarkId::new("f64", 15), &d);
    // The same flocks running: one live flock stepped for as long as criterion measures
    // (millions of steps, through settling at the attractor, habituation and leaving), so
    // this is the mean cost of a step in operation rather than of the compressed early state.
    let mut running = f.clone();
    g.bench_function(BenchmarkId::new("running/f32", 15), |b| {
        b.iter(|| black_box(running.step(black_box(&URGENCIES), DT).ok()))
    });
    let mut running = d.clone();
    g.bench_function(BenchmarkId::new("running/f64", 15), |b| {
        b.iter(|| black_box(running.step(black_box(&URGENCIES), DT).ok()))
    });
    // The sequential update (the published order).
    let mut seq = Flock::<f32, 15>::new(
        &FlockConfig::published(),
        &mut rand_pcg::Pcg32::seed_from_u64(1),
    )
    .unwrap();
    for _ in 0..25 {
        seq.step(&URGENCIES, DT).unwrap();
    }
    report(
        "flock/step/sequential/f32/15",
        60.0,
        seq.uses_grid(),
        seq.neighbour_pairs(),
        15,
    );
    bench_step(&mut g, BenchmarkId::new("sequential/f32", 15), &seq);
    let mut running = seq.clone();
    g.bench_function(BenchmarkId::new("sequential/running/f32", 15), |b| {
        b.iter(|| black_box(running.step(black_box(&URGENCIES), DT).ok()))
    });
    for n in [100usize, 1_000, 10_000] {
        let f = dyn_flock(n, reference_side(n), NeighbourSearch::Auto);
        report(
            &format!("flock/step/f32/{n}"),
            f.world().size(),
            f.uses_grid(),
            f.neighbour_pairs(),
            n,
        );
        bench_step(&mut g, BenchmarkId::new("f32", n), &f);
    }
    g.finish();
    let mut g = c.benchmark_group("flock/dense");
    for n in [1_000usize, 10_000] {
        let f = dyn_flock(n, dense_side(n), NeighbourSearch::Auto);
        report(
            &format!("flock/dense/f32/{n}"),
            f.world().size(),
            f.uses_grid(),
            f.neighbour_pairs(),
            n,
        );
        bench_step(&mut g, BenchmarkId::new("f32", n), &f);
    }
    g.finish();
}

fn search(c: &mut Criterion) {
    let mut g = c.benchmark_group("flock/search");
    // The reference flock itself (15 agents, 60 × 60, compact): a 7 × 7 grid against all pairs.
    for (name, s) in [
        ("all-pairs", NeighbourSearch::AllPairs),
        ("grid", NeighbourSearch::Grid),
    ] {
        let cfg = FlockConfig::<f32> {
            search: s,
            ..FlockConfig::reference()
        };
        let mut f =
            Flock::<f32, 15, 64>::new(&cfg, &mut rand_pcg::Pcg32::seed_from_u64(1)).unwrap();
        for _ in 0..25 {
            f.step(&URGENCIES, DT).unwrap();
        }
        bench_step(
            &mut g,
            BenchmarkId::new(format!("reference-flock/{name}"), 15),
            &f,
        );
    }
    for (density, side) in [
        ("reference", reference_side as fn(usize) -> f64),
        ("dense", dense_side),
    ] {
        for n in [25usize, 50, 100, 200, 1_000] {
            for (name, s) in [
                ("all-pairs", NeighbourSearch::AllPairs),
                ("grid", NeighbourSearch::Grid),
            ] {
                let f = dyn_flock(n, side(n), s);
                if name == "grid" && !f.uses_grid() {
                    continue; // world narrower than 3 cells
                }
                if name == "grid" {
                    report(
                        &format!("flock/search/{density}/{n}"),
                        f.world().size(),
                        true,
                        f.neighbour_pairs(),
                        n,
                    );
                }
                bench_step(&mut g, BenchmarkId::new(format!("{density}/{name}"), n), &f);
            }
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(30);
    targets = step, search
}
criterion_main!(benches);
