//! Invariants of the flocking CDM, checked with proptest: positions stay in the world, no NaN
//! for any finite urgency, determinism, and storage-order independence.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::{
    Agent, Attractor, ContextSampling, DecisionMaker, DynFlock, Flock, FlockConfig, Habituation,
    LatticeConfig, MotionConfig, NeighbourSearch, Real, UpdateOrder, Vec2,
};
use proptest::prelude::*;
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);

fn sane<T: Real>(agents: &[Agent<T>], world: T) {
    for a in agents {
        let p = a.position();
        assert!(p.is_finite() && a.heading().is_finite() && a.average_heading().is_finite());
        assert!(a.goal_offset().is_finite() && a.divisor().is_finite());
        assert!(
            p.x >= T::ZERO && p.x < world && p.y >= T::ZERO && p.y < world,
            "{p:?}"
        );
        let n = a.heading().norm().to_f64();
        assert!((n - 1.0).abs() < 1e-4, "heading stays a unit vector: {n}");
    }
}

fn urgency() -> impl Strategy<Value = f32> {
    prop_oneof![
        0.0f32..1e6,
        0.0f32..10.0,
        Just(0.0),
        Just(f32::MAX),
        1e6f32..f32::MAX
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn state_stays_finite_and_in_the_world(
        seed in any::<u64>(),
        schedule in prop::collection::vec((urgency(), urgency(), 1u32..60), 1..8),
    ) {
        let mut f = Flock::<f32, 15>::new(&FlockConfig::default(), &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
        let mut d = Flock::<f64, 15>::new(&FlockConfig::default(), &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
        for (a, b, n) in schedule {
            for _ in 0..n {
                f.step(&[a, b], DT).unwrap();
                d.step(&[a, b], DT).unwrap();
                sane(f.agents(), 60.0);
                sane(d.agents(), 60.0);
            }
        }
        for s in [f.support(0), f.support(1)] {
            let s = s.unwrap();
            prop_assert!((0.0..=1.0).contains(&s));
        }
    }

    #[test]
    fn any_valid_configuration_keeps_the_state_finite(
        seed in any::<u64>(),
        world in 10.0f32..1e4,
        sigma in prop_oneof![1e-3f32..1.0, 1.0f32..1e3],
        ctx_mult in 0.0f32..1e6,
        gain in 0.0f32..1e3,
        distance in 0.0f32..1e4,
        epsilon in 1e-3f32..10.0,
        spread_frac in 0.0f32..1.0,
        u in (urgency(), urgency()),
    ) {
        let mut cfg = FlockConfig::<f32>::reference();
        cfg.world_size = world;
        cfg.neighbour_radius = cfg.neighbour_radius.min(world / 2.0);
        for a in cfg.needs.iter_mut() {
            a.sigma = sigma;
        }
        cfg.ctx_mult = ctx_mult;
        cfg.field_gain = gain;
        cfg.motive.distance = distance;
        cfg.lattice.epsilon = epsilon;
        cfg.start.spread = spread_frac * world;
        prop_assert_eq!(cfg.validate(), Ok(()));
        let mut f = Flock::<f32, 15>::new(&cfg, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
        for _ in 0..60 {
            f.step(&[u.0, u.1], DT).unwrap();
            sane(f.agents(), world);
        }
    }

    #[test]
    fn permuting_storage_permutes_the_result(
        seed in any::<u64>(),
        perm_seed in any::<u64>(),
        u in (0.0f32..6.0, 0.0f32..6.0),
    ) {
        let mut cfg = FlockConfig::<f32>::reference();
        cfg.start.spread = 6.0;
        let base = DynFlock::new(&cfg, 40, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
        let agents = base.agents().to_vec();
        // A seeded Fisher-Yates permutation.
        let mut perm: Vec<usize> = (0..agents.len()).collect();
        let mut s = perm_seed | 1;
        for i in (1..perm.len()).rev() {
            s ^= s << 13; s ^= s >> 7; s ^= s << 17;
            perm.swap(i, (s % (i as u64 + 1)) as usize);
        }
        let permuted: Vec<Agent<f32>> = perm.iter().map(|&i| agents[i]).collect();
        let mut a = DynFlock::from_agents(&cfg, agents).unwrap();
        let mut b = DynFlock::from_agents(&cfg, permuted).unwrap();
        for _ in 0..150 {
            prop_assert_eq!(a.step(&[u.0, u.1], DT), b.step(&[u.0, u.1], DT));
        }
        for (k, &i) in perm.iter().enumerate() {
            prop_assert_eq!(b.agents()[k], a.agents()[i]);
        }
        prop_assert_eq!(a.occupancies(), b.occupancies());
    }
}

fn determinism<T: Real>() {
    let run = || {
        let mut f = Flock::<T, 15>::new(
            &FlockConfig::default(),
            &mut rand_pcg::Pcg32::seed_from_u64(42),
        )
        .unwrap();
        let mut decisions = 0u64;
        for t in 0..10_000u32 {
            let heat = if (3_000..6_000).contains(&t) {
                2.0
            } else {
                0.1
            };
            let charge = (t % 2_500) as f32 / 1_000.0;
            decisions += u64::from(f.step(&[heat, charge], DT).unwrap().bits());
        }
        (f, decisions)
    };
    let (a, da) = run();
    let (b, db) = run();
    assert_eq!(a.agents(), b.agents());
    assert_eq!(da, db);
    assert_eq!(a.steps(), 10_000);
    sane(a.agents(), T::from_f64(60.0));
}

#[test]
fn same_seed_same_state_after_10000_steps_f32() {
    determinism::<f32>();
}

#[test]
fn same_seed_same_state_after_10000_steps_f64() {
    determinism::<f64>();
}

#[test]
fn different_seeds_differ() {
    let a = Flock::<f32, 15>::new(
        &FlockConfig::default(),
        &mut rand_pcg::Pcg32::seed_from_u64(1),
    )
    .unwrap();
    let b = Flock::<f32, 15>::new(
        &FlockConfig::default(),
        &mut rand_pcg::Pcg32::seed_from_u64(2),
    )
    .unwrap();
    assert_ne!(a.agents(), b.agents());
    for x in a.agents() {
        let p = x.position();
        assert!(
            (p.x - 15.0).abs() <= 2.0 && (p.y - 30.0).abs() <= 2.0,
            "start square"
        );
        assert_eq!(x.heading(), Vec2::new(1.0, 0.0));
    }
}

/// A positive finite `f32`, rich in the corners where arithmetic breaks: the smallest
/// subnormals, the smallest normal, tiny, ordinary, huge and the largest values.
fn corner_positive() -> BoxedStrategy<f32> {
    prop_oneof![
        3 => prop_oneof![
            Just(1e-45f32),
            Just(1e-44),
            Just(1e-40),
            Just(f32::MIN_POSITIVE),
            Just(1e-30),
            Just(1e6),
            Just(1e30),
            Just(3e38),
            Just(f32::MAX),
        ],
        2 => 1e-3f32..10.0,
        1 => 10.0f32..1e4,
        1 => any::<u32>().prop_map(|b| f32::from_bits(b & 0x7fff_ffff)).prop_filter("finite, > 0", |v| v.is_finite() && *v > 0.0),
    ]
    .boxed()
}

fn corner_non_negative() -> BoxedStrategy<f32> {
    prop_oneof![1 => Just(0.0f32), 6 => corner_positive()].boxed()
}

fn corner_finite() -> BoxedStrategy<f32> {
    (corner_non_negative(), any::<bool>())
        .prop_map(|(v, neg)| if neg { -v } else { v })
        .boxed()
}

/// A value of the reference model or a corner (half and half).
fn near(reference: f32, corner: impl Strategy<Value = f32> + 'static) -> BoxedStrategy<f32> {
    prop_oneof![Just(reference), corner].boxed()
}

/// A configuration with every numeric field drawn from the corners (or left at the
/// reference), repaired field by field toward the reference until `validate()` accepts it.
fn corner_config() -> impl Strategy<Value = FlockConfig<f32>> {
    let world = (
        near(60.0, corner_positive()),
        near(8.4, corner_positive()),
        prop::array::uniform2((
            corner_finite(),
            corner_finite(),
            near(7.0, corner_positive()),
            corner_non_negative(),
        )),
        prop::option::of((
            corner_finite(),
            near(15.0, corner_positive()),
            near(0.5, corner_non_negative()),
        )),
        near(20.0, corner_non_negative()),
        near(185.0, corner_non_negative()),
        prop_oneof![
            Just(ContextSampling::Lattice),
            Just(ContextSampling::Position),
            Just(ContextSampling::Analytic)
        ],
        near(1e6, corner_positive()),
    );
    let agents = (
        prop::option::of((
            corner_finite(),
            corner_non_negative(),
            corner_non_negative(),
            corner_non_negative(),
            near(1.0, corner_positive()),
        )),
        (
            near(0.5, corner_positive()),
            near(5.0, corner_positive()),
            corner_non_negative(),
            near(2.5, corner_positive()),
            corner_non_negative(),
            0.0f32..1.0,
        ),
        (
            near(30.0, corner_finite()),
            near(-1.0, corner_finite()),
            prop_oneof![Just(1u32), Just(25), Just(u32::MAX), any::<u32>()],
        ),
        (
            near(0.061, corner_positive()),
            near(0.005, corner_non_negative()),
            near(0.05, corner_non_negative()),
            near(0.1, corner_non_negative()),
            near(3.0, corner_non_negative()),
        ),
        (
            near(2.0, corner_non_negative()),
            corner_finite(),
            near(7.0, corner_positive()),
            near(0.5, 1e-3f32..=1.0),
        ),
    );
    (world, agents).prop_map(|(w, a)| {
        let mut c = FlockConfig::<f32>::reference();
        let (world_size, radius, needs, neutral, gain, ctx, sampling, max_strength) = w;
        let (habituation, lattice, motive, motion, start) = a;
        c.world_size = world_size;
        c.neighbour_radius = radius;
        for (n, (x, y, sigma, strength)) in c.needs.iter_mut().zip(needs) {
            *n = Attractor::new(x, y, sigma, strength);
        }
        c.neutral = neutral.map(|(x, sigma, strength)| Attractor::new(x, x, sigma, strength));
        c.field_gain = gain;
        c.ctx_mult = ctx;
        c.sampling = sampling;
        c.max_strength = max_strength;
        c.habituation = habituation.map(|(threshold, rise, decay, max, engage)| Habituation {
            threshold,
            rise,
            decay,
            max,
            engage,
        });
        let (epsilon, la, extra_b, d, extra_r, h) = lattice;
        c.lattice = LatticeConfig {
            epsilon,
            a: la,
            b: la + extra_b,
            d,
            r: d + extra_r,
            h,
        };
        (c.motive.distance, c.motive.c1, c.motive.update_every) = motive;
        let (max_turn, step_gain, min_step, min_step_isolated, max_step) = motion;
        c.motion = MotionConfig {
            max_turn: max_turn.min(core::f32::consts::PI),
            step_gain,
            min_step,
            min_step_isolated,
            max_step: max_step.max(min_step).max(min_step_isolated),
        };
        let (spread, centre, radius, quorum) = start;
        c.start.spread = spread;
        c.start.centre = Vec2::new(centre, -centre);
        c.decision.radius = radius;
        c.decision.quorum = quorum;
        repair(c)
    })
}

/// Resets the field `validate()` names (and, if that does not help, what it depends on) to
/// the reference until the configuration is valid.
fn repair(mut c: FlockConfig<f32>) -> FlockConfig<f32> {
    let r = FlockConfig::<f32>::reference();
    let mut sigma_fixes = 0;
    for _ in 0..64 {
        let Err(e) = c.validate() else {
            return c;
        };
        let field = e.field();
        match field {
            "world_size" => c.world_size = r.world_size,
            "neighbour_radius" => c.neighbour_radius = c.neighbour_radius.min(c.world_size / 2.0),
            "needs.sigma" | "neutral.sigma" => {
                sigma_fixes += 1;
                match sigma_fixes {
                    1 if field == "needs.sigma" => c.needs.iter_mut().for_each(|n| n.sigma = 7.0),
                    1 => c.neutral = r.neutral,
                    2 => c.max_strength = r.max_strength,
                    _ => (c.field_gain, c.ctx_mult) = (r.field_gain, r.ctx_mult),
                }
            }
            f if f.starts_with("needs") => c.needs = r.needs.clone(),
            f if f.starts_with("neutral") => c.neutral = r.neutral,
            f if f.starts_with("habituation") => c.habituation = r.habituation,
            f if f.starts_with("lattice") => c.lattice = r.lattice,
            f if f.starts_with("motive") => c.motive = r.motive,
            f if f.starts_with("motion") => c.motion = r.motion,
            f if f.starts_with("start") => c.start = r.start,
            f if f.starts_with("decision") => c.decision = r.decision,
            "field_gain" => c.field_gain = r.field_gain,
            "ctx_mult" => c.ctx_mult = r.ctx_mult,
            "max_strength" => c.max_strength = r.max_strength,
            _ => return r,
        }
    }
    r
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Issue 10 item 10: any configuration `validate()` accepts, fed any finite urgencies,
    /// keeps every number of the state finite (positions in the world, unit headings) for
    /// 60 steps. The strategy is built from the corners that used to break it: subnormal
    /// forces (`ctx_mult = 0` with `motive.c1 = -1e-45`, urgencies of 1e-44), whose
    /// reciprocal overflowed, and huge steps (`step_gain` 4610 with `max_step = f32::MAX`),
    /// whose goal offsets overflowed.
    #[test]
    fn valid_config_and_finite_urgencies_keep_the_state_finite(
        cfg in corner_config(),
        seed in any::<u64>(),
        grid in any::<bool>(),
        sequential in any::<bool>(),
        schedule in prop::collection::vec((corner_non_negative(), corner_non_negative()), 1..4),
    ) {
        prop_assert_eq!(cfg.validate(), Ok(()));
        let mut cfg = cfg;
        if grid {
            cfg.search = NeighbourSearch::Grid;
        }
        if sequential {
            cfg.update = UpdateOrder::Sequential;
        }
        let mut f = Flock::<f32, 15, 64>::new(&cfg, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
        let w = f.world().size();
        for (k, &(a, b)) in schedule.iter().cycle().take(60).enumerate() {
            f.step(&[a, b], DT).unwrap();
            for (i, ag) in f.agents().iter().enumerate() {
                prop_assert!(
                    ag.position().is_finite() && ag.heading().is_finite()
                        && ag.average_heading().is_finite() && ag.goal_offset().is_finite()
                        && ag.divisor().is_finite(),
                    "step {k}, agent {i}: {ag:?}"
                );
                let p = ag.position();
                prop_assert!(p.x >= 0.0 && p.x < w && p.y >= 0.0 && p.y < w, "{p:?}");
                let n = ag.heading().norm();
                prop_assert!((n - 1.0).abs() < 1e-4, "heading norm {n}");
            }
        }
    }
}

/// The cases of issue 10 item 10, one by one (each put NaN or ±∞ into the state before):
/// a subnormal force (`ctx_mult = 0`, `motive.c1 = -1e-45`; urgencies of 1e-44) whose
/// reciprocal overflowed, huge steps whose goal offsets overflowed (`step_gain` 4610 with
/// `max_step = f32::MAX`), and a force just below `f32::MAX` per component with no step gain
/// (`|u|` overflowed and `0 · ∞` made the step length NaN).
#[test]
fn reported_non_finite_cases_stay_finite() {
    let mut failures = Vec::new();
    let mut check =
        |name: &str, cfg: &FlockConfig<f32>, agents: Option<[Agent<f32>; 15]>, u: [f32; 2]| {
            assert_eq!(cfg.validate(), Ok(()), "{name}");
            for seed in 0..8 {
                let mut f = match agents {
                    Some(a) => Flock::<f32, 15>::with_agents(cfg, a).unwrap(),
                    None => Flock::<f32, 15>::new(cfg, &mut rand_pcg::Pcg32::seed_from_u64(seed))
                        .unwrap(),
                };
                for k in 0..300 {
                    f.step(&u, DT).unwrap();
                    if let Some(a) = f.agents().iter().find(|a| {
                        !(a.position().is_finite()
                            && a.heading().is_finite()
                            && a.average_heading().is_finite()
                            && a.goal_offset().is_finite()
                            && a.divisor().is_finite())
                    }) {
                        failures.push(format!("{name}, seed {seed}, step {k}: {a:?}"));
                        return;
                    }
                }
            }
        };
    let r = FlockConfig::<f32>::reference();
    let mut c = r.clone();
    c.ctx_mult = 0.0;
    c.motive.c1 = -1e-45;
    check("ctx_mult 0, c1 -1e-45", &c, None, [0.0, 0.0]);
    let mut c = r.clone();
    c.ctx_mult = 0.0;
    c.field_gain = 1e-30;
    c.neutral = None;
    c.motive.c1 = 0.0;
    check("urgencies 1e-44", &c, None, [1e-44, 1e-44]);
    let mut c = r.clone();
    c.motion.step_gain = 4610.0;
    c.motion.max_step = f32::MAX;
    check("step_gain 4610, max_step MAX", &c, None, [1.0, 0.0]);
    // Diagonal headings, a goal 30 ahead and c1 = -1.3e37: each component of u is about
    // 2.8e38, |u| overflows to ∞ and a step gain of 0 made the step length 0 · ∞ = NaN.
    let mut c = r;
    c.motion.step_gain = 0.0;
    c.motive.c1 = -1.3e37;
    c.motive.update_every = 1;
    c.ctx_mult = 0.0;
    let h = Vec2::new(1.0f32, 1.0);
    let agents: [Agent<f32>; 15] = core::array::from_fn(|i| {
        Agent::new(
            Vec2::new(15.0 + (i % 4) as f32 * 0.2, 30.0 + (i / 4) as f32 * 0.2),
            h,
        )
    });
    check("step_gain 0, |u| beyond MAX", &c, Some(agents), [0.0, 0.0]);
    assert!(failures.is_empty(), "{failures:#?}");
    // With no step gain every step is a shortest one (0.05 with neighbours), not a jump.
    let mut f = Flock::<f32, 15>::with_agents(&c, agents).unwrap();
    for _ in 0..20 {
        let before: Vec<Vec2<f32>> = f.agents().iter().map(|a| a.position()).collect();
        f.step(&[0.0, 0.0], DT).unwrap();
        for (a, p) in f.agents().iter().zip(before) {
            let moved = f.world().distance(a.position(), p);
            assert!(moved <= 0.1001, "moved {moved}: {a:?}");
        }
    }
}
