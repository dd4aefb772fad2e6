//! Invariants of the flocking CDM, checked with proptest: positions stay in the world, no NaN
//! for any finite urgency, determinism, and storage-order independence.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::{Agent, DecisionMaker, DynFlock, Flock, FlockConfig, Real, Vec2};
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
