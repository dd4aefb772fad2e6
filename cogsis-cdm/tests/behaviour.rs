//! Seeded end-to-end behaviour of the flocking CDM (docs/reference-model.md §1): quorum,
//! switching, habituation, grid vs all-pairs, bad input, the start of other need counts.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::decision::ErrorKind;
use cogsis_cdm::{
    Agent, ConfigErrorKind, DecisionMaker, DynFlock, Flock, FlockConfig, NeighbourSearch, Real,
    Vec2, attractors_for,
};
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);

fn rng(seed: u64) -> rand_pcg::Pcg32 {
    rand_pcg::Pcg32::seed_from_u64(seed)
}

/// Steps with fixed urgencies until `need` is active; the number of steps, or `None`.
fn steps_to_quorum<D: DecisionMaker>(dm: &mut D, u: &[f32], need: usize, max: u32) -> Option<u32> {
    (1..=max).find(|_| dm.step(u, DT).ok().unwrap().contains(need))
}

fn quorum_and_switch<T: Real>() {
    for seed in 0..4 {
        let cfg = FlockConfig::<T>::default();
        let mut f = Flock::<T, 15>::new(&cfg, &mut rng(seed)).unwrap();
        assert_eq!(f.quorum(), 7);
        // One strong attractor (charge): quorum there, and only there, within 200 steps
        // (measured: 36-40 steps from the reference start).
        let t = steps_to_quorum(&mut f, &[0.0, 5.0], 1, 200);
        assert!(t.is_some(), "seed {seed}: no quorum at charge in 200 steps");
        assert!(!f.decision().contains(0));
        assert!(f.support(1).unwrap() >= 7.0 / 15.0);
        // Swap the urgencies: the decision switches to temperature within 1,000 steps
        // (measured: 200-460).
        let s = steps_to_quorum(&mut f, &[5.0, 0.0], 0, 1_000);
        assert!(s.is_some(), "seed {seed}: no switch in 1,000 steps");
        assert!(f.decision().contains(0) && !f.decision().contains(1));
    }
}

#[test]
fn strong_attractor_reaches_quorum_and_swapped_urgencies_switch_f32() {
    quorum_and_switch::<f32>();
}

#[test]
fn strong_attractor_reaches_quorum_and_swapped_urgencies_switch_f64() {
    quorum_and_switch::<f64>();
}

/// With urgency 1 on charge and habituation off, the flock settles on the attractor and holds
/// the quorum; with habituation on it leaves after dwelling there (the divisor builds up).
#[test]
fn habituation_makes_the_flock_leave_after_dwelling() {
    for seed in 0..3 {
        let mut off = FlockConfig::<f32>::reference();
        off.habituation = None;
        let mut f = Flock::<f32, 15>::new(&off, &mut rng(seed)).unwrap();
        for _ in 0..500 {
            f.step(&[0.0, 1.0], DT).unwrap();
        }
        for t in 500..3_000 {
            assert!(
                f.step(&[0.0, 1.0], DT).unwrap().contains(1),
                "seed {seed}: without habituation the flock stays (left at {t})"
            );
        }

        let on = FlockConfig::<f32>::reference();
        let mut f = Flock::<f32, 15>::new(&on, &mut rng(seed)).unwrap();
        let mut dwelt = 0u32;
        let mut left_after = None;
        for t in 0..3_000 {
            let active = f.step(&[0.0, 1.0], DT).unwrap().contains(1);
            if active {
                dwelt += 1;
            } else if dwelt >= 300 {
                left_after = Some(t);
                break;
            }
        }
        assert!(
            left_after.is_some(),
            "seed {seed}: habituated flock never left"
        );
        let d = f
            .agents()
            .iter()
            .map(|a| a.divisor())
            .fold(0.0f32, f32::max);
        assert!(d >= 1.0, "the divisor engaged (max D = {d})");
    }
}

fn spread_config(search: NeighbourSearch) -> FlockConfig<f32> {
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.start.centre = cogsis_cdm::Vec2::new(30.0, 30.0);
    cfg.start.spread = 30.0; // the whole world
    cfg.search = search;
    cfg
}

#[test]
fn grid_and_all_pairs_agree_step_for_step() {
    // A run-time flock of 300 agents over the whole world, crossing the seams.
    let mut a = DynFlock::new(&spread_config(NeighbourSearch::AllPairs), 300, &mut rng(9)).unwrap();
    let mut g = DynFlock::new(&spread_config(NeighbourSearch::Grid), 300, &mut rng(9)).unwrap();
    assert!(!a.uses_grid() && g.uses_grid());
    for t in 0..300u32 {
        let u = [(t % 97) as f32 / 20.0, ((t * 7) % 61) as f32 / 10.0];
        assert_eq!(a.step(&u, DT), g.step(&u, DT));
        assert_eq!(a.agents(), g.agents(), "step {t}");
        assert_eq!(a.neighbour_pairs(), g.neighbour_pairs());
        assert_eq!(a.occupancies(), g.occupancies());
    }
    assert!(a.neighbour_pairs() > 0);

    // The fixed-capacity reference flock with a 7 × 7 grid against all pairs.
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.search = NeighbourSearch::Grid;
    let mut fg = Flock::<f32, 15, 64>::new(&cfg, &mut rng(3)).unwrap();
    cfg.search = NeighbourSearch::AllPairs;
    let mut fa = Flock::<f32, 15, 64>::new(&cfg, &mut rng(3)).unwrap();
    assert!(fg.uses_grid() && !fa.uses_grid());
    for t in 0..2_000u32 {
        let u = [0.0, if t < 1_000 { 3.0 } else { 0.0 }];
        fg.step(&u, DT).unwrap();
        fa.step(&u, DT).unwrap();
        assert_eq!(fg.agents(), fa.agents(), "step {t}");
    }
}

#[test]
fn auto_search_switches_at_the_documented_size() {
    let cfg = spread_config(NeighbourSearch::Auto);
    let small = DynFlock::new(&cfg, cogsis_cdm::AUTO_GRID_MIN_AGENTS - 1, &mut rng(1)).unwrap();
    let large = DynFlock::new(&cfg, cogsis_cdm::AUTO_GRID_MIN_AGENTS, &mut rng(1)).unwrap();
    assert!(!small.uses_grid() && large.uses_grid());
    // No cell table in a default fixed flock: all pairs, whatever the setting.
    let mut grid = cfg.clone();
    grid.search = NeighbourSearch::Grid;
    assert!(
        !Flock::<f32, 100>::new(&grid, &mut rng(1))
            .unwrap()
            .uses_grid()
    );
}

#[test]
fn bad_input_is_an_error_and_changes_nothing() {
    let mut f = Flock::<f64, 15>::new(&FlockConfig::default(), &mut rng(5)).unwrap();
    f.step(&[0.5, 0.5], DT).unwrap();
    let before = f.clone();
    for (u, kind) in [
        (&[0.0, f32::NAN][..], ErrorKind::NonFiniteUrgency),
        (&[f32::INFINITY, 0.0][..], ErrorKind::NonFiniteUrgency),
        (&[-1.0, 0.0][..], ErrorKind::NegativeUrgency),
        (&[0.0][..], ErrorKind::WrongNeedCount),
        (&[0.0, 0.0, 0.0][..], ErrorKind::WrongNeedCount),
    ] {
        assert_eq!(f.step(u, DT).unwrap_err().kind(), kind);
    }
    assert_eq!(f.agents(), before.agents());
    assert_eq!(f.steps(), before.steps());
    assert_eq!(f.attractor(0), before.attractor(0));
    // A need index past the last need says the index and the number of needs.
    let e = f.set_strength(2, 1.0).unwrap_err();
    assert_eq!(
        (e.kind(), e.need(), e.need_count()),
        (ErrorKind::NeedOutOfRange, Some(2), Some(2))
    );
    assert_eq!(
        e.to_string(),
        "need index 2 out of range: 2 needs, indices 0 to 1"
    );
    assert_eq!(
        f.set_strength(usize::MAX, 1.0).unwrap_err().to_string(),
        "need index 18446744073709551615 out of range: 2 needs, indices 0 to 1"
    );
    assert_eq!(
        f.set_strength(0, f64::NAN).unwrap_err().kind(),
        ErrorKind::NonFiniteUrgency
    );
    assert!(f.support(2).is_none());

    // Invalid configurations name the field; a flock of no agents is refused.
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.motion.max_turn = -1.0;
    let e = Flock::<f32, 15>::new(&cfg, &mut rng(0)).unwrap_err();
    assert_eq!(
        (e.field(), e.kind()),
        ("motion.max_turn", ConfigErrorKind::OutOfRange)
    );
    let e = Flock::<f32, 0>::new(&FlockConfig::default(), &mut rng(0)).unwrap_err();
    assert_eq!(
        (e.field(), e.kind(), e.value()),
        ("agents", ConfigErrorKind::OutOfRange, Some(0.0))
    );
    assert_eq!(
        e.to_string(),
        "flock config `agents` is out of range: must be at least 1 agent; got 0"
    );
    for e in [
        DynFlock::<f32>::new(&FlockConfig::default(), 0, &mut rng(0)).unwrap_err(),
        DynFlock::<f32>::from_agents(&FlockConfig::default(), Vec::new()).unwrap_err(),
        Flock::<f32, 0>::with_agents(&FlockConfig::default(), []).unwrap_err(),
    ] {
        assert_eq!(
            e.to_string(),
            "flock config `agents` is out of range: must be at least 1 agent; got 0"
        );
    }
}

#[test]
fn a_flock_of_no_needs_flocks_and_decides_nothing() {
    // `with_needs(0)` and a cleared `needs` are the same configuration, and valid.
    let mut cleared = FlockConfig::<f32>::reference();
    cleared.needs.clear();
    let none = FlockConfig::<f32>::with_needs(0).unwrap();
    assert_eq!(none, cleared);
    for cfg in [
        none.clone(),
        FlockConfig {
            neutral: None,
            ..none.clone()
        },
        FlockConfig {
            update: cogsis_cdm::UpdateOrder::Sequential,
            ..none.clone()
        },
    ] {
        let mut f = Flock::<f32, 15>::seeded(&cfg, 3).unwrap();
        let mut d = DynFlock::<f32>::seeded(&cfg, 40, 3).unwrap();
        assert_eq!((f.needs(), d.needs()), (0, 0));
        let start = f.agents()[0];
        for _ in 0..200 {
            assert!(f.step(&[], DT).unwrap().is_empty());
            assert!(d.step(&[], DT).unwrap().is_empty());
        }
        assert_ne!(f.agents()[0], start, "the agents still move");
        assert!(f.agents().iter().all(|a| a.position().is_finite()));
        assert_eq!(f.support(0), None);
        assert_eq!(
            f.step(&[0.0], DT).unwrap_err().kind(),
            ErrorKind::WrongNeedCount
        );
        let e = f.set_strength(0, 1.0).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::NeedOutOfRange);
        assert_eq!(
            e.to_string(),
            "need index 0 out of range: there are no needs"
        );
        assert_eq!(f.attractor_count(), usize::from(cfg.neutral.is_some()));
    }
}

#[test]
fn other_need_counts_start_clear_of_every_attractor() {
    for n in 1..=8 {
        let cfg = FlockConfig::<f32>::with_needs(n).unwrap();
        let world = cogsis_cdm::World::new(cfg.world_size).unwrap();
        for a in &cfg.needs {
            // Every corner of the start square is beyond the decision radius.
            let d = world.distance(cfg.start.centre, a.centre) - 2.0 * 2f32.sqrt();
            assert!(d > cfg.decision.radius, "n = {n}: {d}");
        }
        for seed in 0..8 {
            let zero = [0.0; 8];
            let mut f = DynFlock::seeded(&cfg, 15, seed).unwrap();
            for step in 1..=50 {
                let active = f.step(&zero[..n], DT).unwrap();
                assert!(
                    active.is_empty(),
                    "n = {n}, seed {seed}: {active:?} at step {step}"
                );
            }
            // An urgent need is still decided promptly.
            let mut u = [0.0; 8];
            u[n - 1] = 3.0;
            let mut f = DynFlock::seeded(&cfg, 15, seed).unwrap();
            assert!(
                steps_to_quorum(&mut f, &u[..n], n - 1, 1_000).is_some(),
                "n = {n}, seed {seed}"
            );
        }
    }
    // Two needs keep the reference start.
    let two = FlockConfig::<f32>::with_needs(2).unwrap();
    assert_eq!(two.start, FlockConfig::<f32>::reference().start);
}

#[test]
fn seeded_needs_no_rng_crate_and_is_reproducible() {
    let cfg = FlockConfig::<f32>::with_needs(3).unwrap();
    let mut a = Flock::<f32, 15, 0, { attractors_for(3) }>::seeded(&cfg, 11).unwrap();
    let mut b = Flock::<f32, 15, 0, { attractors_for(3) }>::seeded(&cfg, 11).unwrap();
    let c = Flock::<f32, 15, 0, { attractors_for(3) }>::seeded(&cfg, 12).unwrap();
    assert_eq!(a.agents(), b.agents());
    assert_ne!(a.agents(), c.agents());
    for _ in 0..20 {
        assert_eq!(a.step(&[0.0, 1.0, 0.0], DT), b.step(&[0.0, 1.0, 0.0], DT));
    }
    assert_eq!(a.agents(), b.agents());
    let d = DynFlock::seeded(&cfg, 15, 11).unwrap();
    let e = Flock::<f32, 15, 0, 4>::seeded(&cfg, 11).unwrap();
    assert_eq!(d.agents(), e.agents());
}

#[test]
fn many_needs_and_no_neutral() {
    let mut cfg = FlockConfig::<f32>::with_needs(5).unwrap();
    cfg.neutral = None;
    let mut f = Flock::<f32, 15, 0, 5>::new(&cfg, &mut rng(4)).unwrap();
    assert_eq!((f.needs(), f.attractor_count()), (5, 5));
    let mut u = [0.0; 5];
    u[0] = 5.0;
    assert!(steps_to_quorum(&mut f, &u, 0, 1_000).is_some());
    assert_eq!(f.decision().len(), 1);
}

#[test]
fn observability_and_snapshot_round_trip() {
    let mut f = Flock::<f32, 15>::new(&FlockConfig::default(), &mut rng(8)).unwrap();
    for _ in 0..30 {
        f.step(&[0.2, 2.0], DT).unwrap();
    }
    let s = f.snapshot();
    assert_eq!(s.agents.len(), 15);
    assert_eq!(s.attractors.len(), 3);
    assert_eq!(s.attractors[2].need, None);
    assert_eq!(s.attractors[1].attractor.strength, 2.0);
    assert_eq!(s.step, 30);
    for (i, a) in s.agents.iter().enumerate() {
        assert_eq!(Some(a.virtual_goal), f.virtual_goal(i));
        assert!((a.heading.norm() - 1.0).abs() < 1e-5);
    }
    let occ: u32 = s.attractors.iter().map(|a| a.occupancy).sum();
    assert_eq!(occ, f.occupancies().iter().sum::<u32>());
    assert!(
        f.field_at(cogsis_cdm::Vec2::new(30.0, 45.0)) > f.field_at(cogsis_cdm::Vec2::new(0.0, 0.0))
    );
    #[cfg(feature = "serde")]
    {
        let json = serde_json::to_string(&s).unwrap();
        let back: cogsis_cdm::FlockSnapshot<f32> = serde_json::from_str(&json).unwrap();
        assert_eq!(back, s);
        let cfg_json = serde_json::to_string(&FlockConfig::<f64>::default()).unwrap();
        let cfg: FlockConfig<f64> = serde_json::from_str(&cfg_json).unwrap();
        assert_eq!(cfg, FlockConfig::default());
    }
    // Forwarding impls.
    let mut boxed: Box<dyn DecisionMaker<Error = cogsis_cdm::DecisionError>> = Box::new(f.clone());
    assert!(boxed.step(&[0.0, 0.0], DT).is_ok());
    let r = &mut f;
    assert_eq!(DecisionMaker::needs(&r), 2);
}

#[test]
fn grid_and_all_pairs_agree_in_f64_and_for_extreme_lattices() {
    let spread = |search, lattice: Option<(f64, f64, f64)>| {
        let mut cfg = FlockConfig::<f64>::reference();
        cfg.start.centre = cogsis_cdm::Vec2::new(30.0, 30.0);
        cfg.start.spread = 30.0;
        cfg.search = search;
        if let Some((a, b, epsilon)) = lattice {
            cfg.lattice.a = a;
            cfg.lattice.b = b;
            cfg.lattice.epsilon = epsilon;
        }
        cfg
    };
    // f64 flocks, and lattices whose force bound b/√ε is far beyond the reference (the fixed
    // point then uses coarser terms; it must neither overflow nor differ between searches).
    for lattice in [
        None,
        Some((5.0, 5.0e6, 0.5)),
        Some((1.0e30, 1.0e30, 1.0e-30)),
    ] {
        let mut a = DynFlock::new(
            &spread(NeighbourSearch::AllPairs, lattice),
            120,
            &mut rng(4),
        )
        .unwrap();
        let mut g =
            DynFlock::new(&spread(NeighbourSearch::Grid, lattice), 120, &mut rng(4)).unwrap();
        for t in 0..150u32 {
            let u = [(t % 13) as f32 / 4.0, ((t * 5) % 11) as f32 / 3.0];
            assert_eq!(a.step(&u, DT), g.step(&u, DT));
            assert_eq!(a.agents(), g.agents(), "{lattice:?} step {t}");
        }
        assert!(
            a.agents()
                .iter()
                .all(|x| x.position().is_finite() && x.heading().is_finite())
        );
    }
    // The same for f32, where the lattice lanes are SIMD and the grid's pairs scalar.
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.start.spread = 30.0;
    cfg.start.centre = cogsis_cdm::Vec2::new(30.0, 30.0);
    cfg.lattice.b = 1.0e30;
    cfg.lattice.epsilon = 1.0e-30;
    let mut fa = cfg.clone();
    fa.search = NeighbourSearch::AllPairs;
    cfg.search = NeighbourSearch::Grid;
    let mut a = DynFlock::new(&fa, 120, &mut rng(5)).unwrap();
    let mut g = DynFlock::new(&cfg, 120, &mut rng(5)).unwrap();
    for t in 0..150u32 {
        let u = [1.0, (t % 7) as f32];
        a.step(&u, DT).unwrap();
        g.step(&u, DT).unwrap();
        assert_eq!(a.agents(), g.agents(), "f32 step {t}");
    }
}

#[test]
fn grid_finds_neighbours_across_cell_boundaries_at_powers_of_two() {
    // A 100 × 100 grid: in f32, `x · scale` near cell 64 rounds by more than the planning
    // margin; the cell index is taken in f64, so the grid still sees this pair.
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.world_size = 192.727_17;
    cfg.neighbour_radius = 1.927_269_7;
    cfg.search = NeighbourSearch::Grid;
    let agents = [
        Agent::new(Vec2::new(123.345_38, 50.0), Vec2::new(0.0, 1.0)),
        Agent::new(Vec2::new(125.272_65, 50.0), Vec2::new(0.0, 1.0)),
    ];
    let mut g = Flock::<f32, 2, 10_000>::with_agents(&cfg, agents).unwrap();
    cfg.search = NeighbourSearch::AllPairs;
    let mut a = Flock::<f32, 2, 10_000>::with_agents(&cfg, agents).unwrap();
    assert!(g.uses_grid() && !a.uses_grid());
    for t in 0..5 {
        g.step(&[0.0, 0.0], DT).unwrap();
        a.step(&[0.0, 0.0], DT).unwrap();
        if t == 0 {
            assert_eq!(a.neighbour_pairs(), 2, "the two agents are neighbours");
        }
        assert_eq!(g.neighbour_pairs(), a.neighbour_pairs());
        assert_eq!(g.agents(), a.agents());
    }
}

#[test]
fn saturated_lattice_terms_stay_antisymmetric() {
    // Forces far beyond the reference (validation accepts any a ≤ b with a finite sum): the
    // fixed point takes coarser terms instead of saturating, so grid, all pairs and any
    // storage order still agree bit for bit.
    fn line<T: cogsis_cdm::Real>(order: [usize; 3]) -> [Agent<T>; 3] {
        let xs = [10.0, 11.0, 12.0];
        core::array::from_fn(|k| {
            Agent::new(
                Vec2::new(T::from_f64(xs[order[k]]), T::from_f64(10.0)),
                Vec2::new(T::ZERO, T::ONE),
            )
        })
    }
    fn run<T: cogsis_cdm::Real>(ab: f64) {
        let mut cfg = FlockConfig::<T>::reference();
        cfg.lattice.a = T::from_f64(ab);
        cfg.lattice.b = T::from_f64(ab);
        let mut results = std::vec::Vec::new();
        for (search, order) in [
            (NeighbourSearch::AllPairs, [0, 1, 2]),
            (NeighbourSearch::Grid, [0, 1, 2]),
            (NeighbourSearch::AllPairs, [1, 0, 2]),
            (NeighbourSearch::Grid, [2, 1, 0]),
        ] {
            cfg.search = search;
            let mut f = Flock::<T, 3, 64>::with_agents(&cfg, line::<T>(order)).unwrap();
            for _ in 0..3 {
                f.step(&[0.5, 0.5], DT).unwrap();
            }
            // Back to the order [0, 1, 2] (by starting x).
            let mut by_x = [Agent::<T>::default(); 3];
            for (k, a) in f.agents().iter().enumerate() {
                by_x[order[k]] = *a;
            }
            results.push(by_x);
        }
        assert!(results.iter().all(|r| r == &results[0]), "a = b = {ab}");
        assert!(results[0].iter().all(|a| a.position().is_finite()));
    }
    run::<f64>(1.0e40);
    run::<f64>(1.0e300);
    run::<f32>(1.0e38);
    run::<f32>(1.0e30);
    // a + b must be a number of the flock's type.
    let mut cfg = FlockConfig::<f32>::reference();
    cfg.lattice.a = 2.0e38;
    cfg.lattice.b = 2.0e38;
    let e = Flock::<f32, 3>::new(&cfg, &mut rng(1)).unwrap_err();
    assert_eq!(
        (e.field(), e.kind()),
        ("lattice.b", ConfigErrorKind::OutOfRange)
    );
}

/// The 15-agent reference start is exactly the published placement: each coordinate
/// `centre + (2u − 1) · 2` from 53 random bits, in draw order, for `f32` and `f64`.
#[test]
fn reference_start_is_unchanged() {
    fn check<T: Real>() {
        let cfg = FlockConfig::<T>::default();
        assert_eq!(cfg.start_spread(15), cfg.start.spread);
        for seed in 0..4 {
            let f = Flock::<T, 15>::new(&cfg, &mut rng(seed)).unwrap();
            let mut r = rng(seed);
            let mut uniform = || {
                let u =
                    (rand_core::Rng::next_u64(&mut r) >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                T::from_f64(2.0 * u - 1.0) * cfg.start.spread
            };
            for a in f.agents() {
                let x = cfg.start.centre.x + uniform();
                let y = cfg.start.centre.y + uniform();
                assert_eq!(a.position(), Vec2::new(x, y));
            }
        }
    }
    check::<f32>();
    check::<f64>();
    // Fewer agents, or a configured square already large enough, start as configured.
    let mut cfg = FlockConfig::<f32>::default();
    assert_eq!(cfg.start_spread(1), 2.0);
    cfg.start.spread = 30.0;
    assert_eq!(cfg.start_spread(1_000), 30.0);
    cfg.start.spread = 0.0;
    assert_eq!(cfg.start_spread(15), 0.0);
}

/// Issue 10 item 13: 20,000 agents from the reference start used to pile up in ±2 (every
/// agent the neighbour of every other, 6.7 s per step). The square now grows by one lattice
/// cell (d² = 6.25) per agent beyond 15, capped by the world: in a world of side 1,000 the
/// half-side is √(4 + 1.5625 · 19,985) ≈ 176.8 and an agent has tens of neighbours, not
/// 19,999. (Speed itself is measured by `cargo run --release -p cogsis-examples --example
/// big_flock`.)
#[test]
fn large_flocks_start_spread_out() {
    let cfg = FlockConfig::<f32> {
        world_size: 1_000.0,
        ..FlockConfig::default()
    };
    let n = 20_000;
    let spread = cfg.start_spread(n);
    assert!((spread - 176.8).abs() < 0.1, "{spread}");
    let mut f = DynFlock::new(&cfg, n, &mut rng(1)).unwrap();
    let c = cfg.start.centre;
    let w = f.world();
    let mut far = 0;
    for a in f.agents() {
        let d = w.delta(c, a.position());
        assert!(
            d.x.abs() <= spread + 1e-3 && d.y.abs() <= spread + 1e-3,
            "{d:?}"
        );
        far += usize::from(d.x.abs() > 0.9 * spread);
    }
    assert!(far > n / 20, "the whole square is used: {far}");
    f.step(&[0.0, 1.0], DT).unwrap();
    let per_agent = f.neighbour_pairs() as f64 / n as f64;
    assert!(
        (5.0..60.0).contains(&per_agent),
        "{per_agent} neighbours per agent"
    );
    // In the reference world the same flock covers the whole torus (half-side 30).
    assert_eq!(FlockConfig::<f32>::default().start_spread(n), 30.0);
}

#[test]
fn a_world_holds_a_documented_number_of_placed_agents() {
    use cogsis_cdm::ConfigErrorKind;
    let reference = FlockConfig::<f32>::default();
    // Four per lattice cell: 4 · 60² / 2.5² = 2,304.
    assert_eq!(reference.placement_capacity(), 2_304);
    assert!(DynFlock::new(&reference, 2_304, &mut rng(1)).is_ok());
    let e = DynFlock::new(&reference, 100_000, &mut rng(1)).unwrap_err();
    assert_eq!(e.kind(), ConfigErrorKind::Capacity);
    assert_eq!(
        (e.field(), e.count(), e.limit()),
        ("agents", Some(100_000), Some(2_304))
    );
    let text = e.to_string();
    assert!(
        text.contains("got 100000, at most 2304") && text.contains("world_size"),
        "{text}"
    );
    // A world of side 400 holds 102,400: a 100,000-agent flock is placed there.
    let big = FlockConfig::<f32> {
        world_size: 400.0,
        ..FlockConfig::default()
    };
    assert_eq!(big.placement_capacity(), 102_400);
}
