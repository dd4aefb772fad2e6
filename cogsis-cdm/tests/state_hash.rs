//! Pinned state hashes: every bit of every agent (and the occupancies, decisions and neighbour
//! counts of every step) of seeded runs across the step's code paths, hashed (FNV-1a over the
//! bits). A change to how the step is evaluated must leave them all as they are; a change of
//! the model or its numerics changes them, and then the new values are pinned deliberately
//! (with the reason in the commit). The same hashes hold on every target and with or without
//! `std` (the step's arithmetic is exact IEEE operations and the crate's own polynomials).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::{
    Agent, ContextSampling, DecisionMaker, DynFlock, Flock, FlockConfig, NeighbourSearch, Real,
    UpdateOrder, Vec2,
};
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);

struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn u64(&mut self, v: u64) {
        for b in v.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn real<T: Real>(&mut self, v: T) {
        // Exact in f64 for both scalars: distinct bits stay distinct.
        self.u64(v.to_f64().to_bits());
    }
    fn agent<T: Real>(&mut self, a: &Agent<T>) {
        for v in [
            a.position().x,
            a.position().y,
            a.heading().x,
            a.heading().y,
            a.average_heading().x,
            a.average_heading().y,
            a.goal_offset().x,
            a.goal_offset().y,
            a.divisor(),
        ] {
            self.real(v);
        }
    }
}

/// Urgencies at step `t`: toward charge, toward temperature, weak, balanced, none.
fn urgencies(t: u32) -> [f32; 2] {
    match t % 1500 {
        0..300 => [0.5, 2.0],
        300..600 => [3.0, 0.0],
        600..900 => [0.22, 0.0],
        900..1200 => [1.0, 1.0],
        _ => [0.0, 0.0],
    }
}

/// Steps `f` `steps` times and hashes what every step shows and the final agents.
fn run<D: DecisionMaker>(
    f: &mut D,
    steps: u32,
    observe: impl Fn(&D, &mut Fnv),
    agents: impl Fn(&D, &mut Fnv),
) -> u64 {
    let mut h = Fnv::new();
    for t in 0..steps {
        let d = f.step(&urgencies(t), DT).unwrap();
        h.u64(u64::from(d.contains(0)) | u64::from(d.contains(1)) << 1);
        observe(f, &mut h);
    }
    agents(f, &mut h);
    h.0
}

fn fixed<T: Real, const N: usize>(cfg: &FlockConfig<T>, seed: u64, steps: u32) -> u64 {
    let mut f = Flock::<T, N>::new(cfg, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
    run(
        &mut f,
        steps,
        |f, h| {
            h.u64(f.neighbour_pairs());
            for &o in f.occupancies() {
                h.u64(u64::from(o));
            }
        },
        |f, h| f.agents().iter().for_each(|a| h.agent(a)),
    )
}

fn dynamic<T: Real>(cfg: &FlockConfig<T>, n: usize, seed: u64, steps: u32) -> u64 {
    let mut f = DynFlock::new(cfg, n, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
    run(
        &mut f,
        steps,
        |f, h| {
            h.u64(f.neighbour_pairs());
            for &o in f.occupancies() {
                h.u64(u64::from(o));
            }
        },
        |f, h| f.agents().iter().for_each(|a| h.agent(a)),
    )
}

/// The reference model in a world of side `side` (attractors moved with it), agents spread
/// over the whole world (the benches' scaled flocks).
fn scaled<T: Real>(side: f64, search: NeighbourSearch) -> FlockConfig<T> {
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
    cfg.search = search;
    cfg
}

/// A start across the world's corner: the pair scan needs the minimum image.
fn seam<T: Real>() -> FlockConfig<T> {
    let mut cfg = FlockConfig::<T>::reference();
    cfg.start.centre = Vec2::new(T::from_f64(0.5), T::from_f64(59.5));
    cfg.start.spread = T::from_f64(3.0);
    cfg
}

/// Uneven sigmoid (a < b), sampling at the true position, no habituation.
fn variant<T: Real>(sampling: ContextSampling) -> FlockConfig<T> {
    let mut cfg = FlockConfig::<T>::reference();
    cfg.lattice.a = T::from_f64(3.0);
    cfg.sampling = sampling;
    cfg.habituation = None;
    cfg
}

fn sequential<T: Real>(mut cfg: FlockConfig<T>) -> FlockConfig<T> {
    cfg.update = UpdateOrder::Sequential;
    cfg
}

#[test]
fn reference_flocks() {
    let r32 = FlockConfig::<f32>::reference();
    let r64 = FlockConfig::<f64>::reference();
    let got = [
        fixed::<f32, 15>(&r32, 1, 1500),
        fixed::<f32, 15>(&r32, 2, 1500),
        fixed::<f64, 15>(&r64, 1, 1500),
        fixed::<f32, 15>(&FlockConfig::published(), 1, 1500),
        fixed::<f32, 15>(&FlockConfig::published(), 3, 1500),
        fixed::<f64, 15>(&FlockConfig::published(), 1, 600),
    ];
    std::println!("{got:#018x?}");
    assert_eq!(
        got,
        [
            0xd29d6a52e4a7dbef,
            0xe05a6f53d6412430,
            0x008a7c767ea92c41,
            0x1f0dcb71ae24e916,
            0x0051ed40d849be2e,
            0x667429b87bb51fe8,
        ]
    );
}

#[test]
fn other_sizes_and_paths() {
    let r32 = FlockConfig::<f32>::reference();
    let got = [
        fixed::<f32, 1>(&r32, 1, 300),
        fixed::<f32, 2>(&r32, 1, 300),
        fixed::<f32, 3>(&r32, 1, 300),
        fixed::<f32, 8>(&r32, 1, 600),
        fixed::<f32, 9>(&r32, 1, 600),
        fixed::<f32, 16>(&r32, 1, 600),
        fixed::<f32, 31>(&r32, 1, 600),
        fixed::<f32, 32>(&r32, 1, 300),
        fixed::<f32, 15>(&seam(), 1, 600),
        fixed::<f64, 15>(&seam(), 1, 300),
        fixed::<f32, 15>(&variant(ContextSampling::Position), 1, 600),
        fixed::<f64, 15>(&variant(ContextSampling::Analytic), 1, 300),
        fixed::<f32, 15>(&sequential(seam()), 1, 600),
        fixed::<f32, 15>(&sequential(variant(ContextSampling::Position)), 1, 300),
        fixed::<f32, 16>(&FlockConfig::published(), 1, 300),
        fixed::<f32, 2>(&FlockConfig::published(), 1, 300),
    ];
    std::println!("{got:#018x?}");
    assert_eq!(
        got,
        [
            0xbec1077c03e1f2d2,
            0x03ce3677cd1fee12,
            0x71f36229268318d0,
            0x590cfdf27051d443,
            0xfba73f38f16893ea,
            0x794abd0210ecd504,
            0xf33c17bfade26f9c,
            0x3cb12df6db79a480,
            0x768dcefd9831907c,
            0xd898d25f6a105fe4,
            0x494fa48d340b941d,
            0x2b844956dc6a8b9c,
            0x82e66da9d097f0c3,
            0x52c00e81d38372c0,
            0xc90cb48db1bf18bc,
            0xbdd89895090561aa,
        ]
    );
}

#[test]
fn run_time_sized_flocks() {
    let all = |n: usize| scaled::<f32>(60.0 * (n as f64 / 15.0).sqrt(), NeighbourSearch::AllPairs);
    let auto = |n: usize| scaled::<f32>(60.0 * (n as f64 / 15.0).sqrt(), NeighbourSearch::Auto);
    let mut dense = scaled::<f32>(2.5 * 300f64.sqrt(), NeighbourSearch::Auto);
    dense.neighbour_radius = 8.4;
    let got = [
        dynamic(&FlockConfig::<f32>::reference(), 15, 1, 600),
        dynamic(&all(40), 40, 1, 300),
        dynamic(&all(70), 70, 1, 100),
        dynamic(&auto(100), 100, 1, 100),
        dynamic(&auto(1000), 1000, 1, 30),
        dynamic(&dense, 300, 1, 30),
        dynamic(&sequential(FlockConfig::<f32>::reference()), 20, 1, 300),
        dynamic(&sequential(all(40)), 40, 1, 200),
        dynamic(&sequential(FlockConfig::<f64>::reference()), 33, 1, 100),
    ];
    std::println!("{got:#018x?}");
    assert_eq!(
        got,
        [
            0x585ecfaf688e446d,
            0x4594e569321164b2,
            0x8f30d50b89c4f081,
            0xe1780595255342be,
            0x38abbb7d2f228289,
            0xcbd6185657a639d2,
            0xbef7a25e873da1c9,
            0xb291678603b77bc6,
            0xf68c39ddab43b905,
        ]
    );
}
