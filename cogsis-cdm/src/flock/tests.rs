//! Unit tests of the flock: its size, the sequential order, the attractor capacity and the
//! checks on given agents.

use super::*;
use crate::neighbours::NeighbourSearch;
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);

#[test]
fn reference_flock_fits_the_controller_budget() {
    // The reference configuration: 15 agents, all pairs, 2 needs + neutral (the project's target:
    // the whole controller embedding it must stay within 2 KiB). 1,168 B before the
    // agents' context samples (20 B each) were kept from step to step.
    let size = core::mem::size_of::<Flock<f32, 15>>();
    std::println!("size_of::<Flock<f32, 15>>() = {size} B");
    assert!(size <= 1472, "{size} B");
    assert_eq!(
        size,
        core::mem::size_of::<Flock<f32, 15, 0, DEFAULT_ATTRACTORS>>()
    );
}

/// A flock of the published configuration stepped `steps` times from seed `seed`.
fn published_flock(seed: u64, steps: u32) -> Flock<f32, 15> {
    let mut f = Flock::<f32, 15>::new(
        &FlockConfig::published(),
        &mut rand_pcg::Pcg32::seed_from_u64(seed),
    )
    .unwrap();
    for _ in 0..steps {
        f.core.set_urgencies(&[0.22, 1.0]).unwrap();
        f.advance();
    }
    f
}

#[test]
fn sequential_step_is_agent_by_agent_in_place() {
    // Agent k after a sequential step is agent k after a synchronous step of the flock
    // whose agents 0..k have already moved: bit for bit, through goal re-projections
    // (steps 0 and 25) and habituation.
    for (seed, before) in [(1, 0), (2, 24), (3, 25), (4, 140)] {
        let start = published_flock(seed, before);
        assert_eq!(start.update_order(), UpdateOrder::Sequential);
        assert!(!start.uses_grid());
        let mut seq = start.clone();
        seq.core.set_urgencies(&[0.22, 1.0]).unwrap();
        seq.advance();
        let mut pairs = 0;
        for k in 0..15 {
            let mut sync = start.clone();
            sync.core.update = UpdateOrder::Synchronous;
            sync.agents[..k].copy_from_slice(&seq.agents[..k]);
            sync.core.set_urgencies(&[0.22, 1.0]).unwrap();
            sync.advance();
            assert_eq!(
                sync.agents[k], seq.agents[k],
                "seed {seed}, step {before}, agent {k}"
            );
            if k == 0 {
                // Agent 0 reads nobody's new state: a plain synchronous step.
                let mut plain = start.clone();
                plain.core.update = UpdateOrder::Synchronous;
                plain.core.set_urgencies(&[0.22, 1.0]).unwrap();
                plain.advance();
                assert_eq!(plain.agents[0], seq.agents[0]);
            }
            pairs += sync.neighbour_pairs();
        }
        assert_eq!(seq.steps(), before as u64 + 1);
        // Occupancies and the decision are counted after the whole step.
        let w = seq.world();
        for k in 0..seq.attractor_count() {
            let c = seq.attractor(k).unwrap().centre;
            let n = seq
                .agents()
                .iter()
                .filter(|a| w.distance_sq(a.position(), c) <= 49.0)
                .count();
            assert_eq!(seq.occupancy(k), Some(n as u32));
        }
        assert!(pairs > 0 && seq.neighbour_pairs() > 0);
    }
}

#[test]
fn sequential_order_depends_on_storage_order_and_agrees_with_dyn_flock() {
    let cfg = FlockConfig::<f32>::published();
    let start = Flock::<f32, 15>::new(&cfg, &mut rand_pcg::Pcg32::seed_from_u64(5)).unwrap();
    let mut reversed = start.agents;
    reversed.reverse();
    let mut a = start.clone();
    let mut b = Flock::<f32, 15>::with_agents(&cfg, reversed).unwrap();
    let mut d = DynFlock::from_agents(&cfg, start.agents.to_vec()).unwrap();
    let mut grid_cfg = cfg.clone();
    grid_cfg.search = NeighbourSearch::Grid;
    let mut g = Flock::<f32, 15, 64>::with_agents(&grid_cfg, start.agents).unwrap();
    assert!(!g.uses_grid() && !d.uses_grid());
    let mut differs = false;
    for _ in 0..200 {
        let u = [0.22, 0.0];
        assert_eq!(a.step(&u, DT).unwrap(), d.step(&u, DT).unwrap());
        b.step(&u, DT).unwrap();
        g.step(&u, DT).unwrap();
        assert_eq!(a.agents(), d.agents());
        assert_eq!(a.agents(), g.agents());
        let mut back = b.agents;
        back.reverse();
        differs |= back != a.agents;
    }
    assert!(differs, "the sequential result depends on storage order");
}

#[test]
fn sequential_single_agent_is_the_synchronous_one() {
    // Nobody to read: both orders are the same step.
    let one = [Agent::new(Vec2::new(50.0, 5.0), Vec2::new(0.0, 1.0))];
    let mut s = Flock::<f32, 1>::with_agents(&FlockConfig::published(), one).unwrap();
    let mut y = Flock::<f32, 1>::with_agents(&FlockConfig::reference(), one).unwrap();
    for t in 0..600u32 {
        let u = [if t < 300 { 2.0 } else { 0.0 }, 0.5];
        assert_eq!(s.step(&u, DT), y.step(&u, DT));
        assert_eq!(s.agents(), y.agents(), "step {t}");
    }
}

#[test]
fn attractor_capacity_is_checked() {
    let mut rng = rand_pcg::Pcg32::seed_from_u64(1);
    let five = FlockConfig::<f32>::with_needs(5).unwrap();
    let e = Flock::<f32, 15>::new(&five, &mut rng).unwrap_err();
    assert_eq!((e.field(), e.kind()), ("needs", ConfigErrorKind::Capacity));
    assert!(
        Flock::<f32, 15, 0, 5>::new(&five, &mut rng).is_err(),
        "5 needs + neutral"
    );
    let f = Flock::<f32, 15, 0, 6>::new(&five, &mut rng).unwrap();
    assert_eq!(f.attractor_count(), 6);
    let two = FlockConfig::<f32> {
        neutral: None,
        ..FlockConfig::default()
    };
    assert!(Flock::<f32, 15, 0, 2>::new(&two, &mut rng).is_ok());
}

#[test]
fn given_agents_that_no_step_could_use_are_refused_by_name() {
    let cfg = FlockConfig::<f32>::default();
    let good = Agent::new(Vec2::new(1.0, 2.0), Vec2::new(0.0, 3.0));
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    let mut cases: std::vec::Vec<(Agent<f32>, &str, ConfigErrorKind, std::string::String)> =
        std::vec::Vec::new();
    let mut case = |a: Agent<f32>, field, kind, text: &str| {
        cases.push((a, field, kind, std::string::String::from(text)))
    };
    use ConfigErrorKind::{NotFinite, OutOfRange};
    let at = |x, y| Agent::new(Vec2::new(x, y), Vec2::new(1.0, 0.0));
    case(
        at(nan, 0.0),
        "agents.position",
        NotFinite,
        "`agents[1].position` is not finite: must be finite; got NaN",
    );
    case(
        at(inf, 0.0),
        "agents.position",
        NotFinite,
        "`agents[1].position` is not finite: must be finite; got inf",
    );
    case(
        at(0.0, -inf),
        "agents.position",
        NotFinite,
        "`agents[1].position` is not finite: must be finite; got -inf",
    );
    let heading = |x, y| Agent::new(Vec2::new(1.0, 1.0), Vec2::new(x, y));
    case(
        heading(nan, 0.0),
        "agents.heading",
        NotFinite,
        "`agents[1].heading` is not finite: must be finite; got NaN",
    );
    case(
        heading(0.0, inf),
        "agents.heading",
        NotFinite,
        "`agents[1].heading` is not finite: must be finite; got inf",
    );
    case(
        heading(0.0, 0.0),
        "agents.heading",
        OutOfRange,
        "`agents[1].heading` is out of range: must be a non-zero vector (a direction); got 0",
    );
    let with = |f: &dyn Fn(&mut Agent<f32>)| {
        let mut a = good;
        f(&mut a);
        a
    };
    case(
        with(&|a| a.average_heading = Vec2::new(nan, 1.0)),
        "agents.average_heading",
        NotFinite,
        "`agents[1].average_heading` is not finite: must be finite; got NaN",
    );
    case(
        with(&|a| a.average_heading = Vec2::ZERO),
        "agents.average_heading",
        OutOfRange,
        "`agents[1].average_heading` is out of range: must be a non-zero vector (a direction); got 0",
    );
    case(
        with(&|a| a.goal_offset = Vec2::new(1.0, -inf)),
        "agents.goal_offset",
        NotFinite,
        "`agents[1].goal_offset` is not finite: must be finite; got -inf",
    );
    case(
        with(&|a| a.divisor = nan),
        "agents.divisor",
        NotFinite,
        "`agents[1].divisor` is not finite: must be finite; got NaN",
    );
    case(
        with(&|a| a.divisor = -0.5),
        "agents.divisor",
        OutOfRange,
        "`agents[1].divisor` is out of range: must be non-negative; got -0.5",
    );
    for (bad, field, kind, text) in cases {
        let e = Flock::<f32, 3>::with_agents(&cfg, [good, bad, good]).unwrap_err();
        assert_eq!(
            (e.field(), e.index(), e.kind()),
            (field, Some(1), kind),
            "{text}"
        );
        assert_eq!(std::format!("{e}"), std::format!("flock config {text}"));
        let d = DynFlock::from_agents(&cfg, std::vec![good, bad, good]).unwrap_err();
        assert_eq!(d, e);
    }
    // The first bad agent is the one reported.
    let e = Flock::<f32, 3>::with_agents(&cfg, [good, at(0.0, nan), at(nan, 0.0)]).unwrap_err();
    assert_eq!(e.index(), Some(1));

    // Any finite non-zero direction is a heading, even one whose squared length over- or
    // underflows; positions are wrapped; a divisor of -0 is 0.
    let mut odd = Agent::new(Vec2::new(-1.0, 61.0), Vec2::new(3e30, 0.0));
    odd.average_heading = Vec2::new(0.0, -1e-40);
    odd.goal_offset = Vec2::new(5.0, 6.0);
    odd.divisor = -0.0;
    let f = Flock::<f32, 3>::with_agents(&cfg, [good, odd, good]).unwrap();
    let a = f.agents()[1];
    assert_eq!(a.position(), Vec2::new(59.0, 1.0));
    assert_eq!(a.heading(), Vec2::new(1.0, 0.0));
    assert_eq!(a.average_heading(), Vec2::new(0.0, -1.0));
    assert_eq!(a.goal_offset(), Vec2::new(5.0, 6.0));
    assert_eq!(a.divisor().to_bits(), 0);
    assert_eq!(f.agents()[0].heading(), Vec2::new(0.0, 1.0));
}

#[test]
fn the_field_at_a_point_wraps_it_and_is_nan_off_the_torus() {
    let mut f = Flock::<f32, 15>::seeded(&FlockConfig::default(), 1).unwrap();
    f.set_strength(0, 1.0).unwrap();
    let centre = f.field_at(Vec2::new(30.0, 15.0));
    // The peak: need 0 at (30, 15), plus the neutral attractor's tail.
    assert!(centre > 1.0 && centre < 1.4, "{centre}");
    for p in [(150.0, 15.0), (-90.0, 15.0), (30.0, 195.0), (30.0, -45.0)] {
        assert_eq!(f.field_at(Vec2::new(p.0, p.1)), centre, "{p:?}");
    }
    for p in [
        (f32::NAN, 0.0),
        (0.0, f32::NAN),
        (f32::INFINITY, 0.0),
        (0.0, f32::NEG_INFINITY),
    ] {
        assert!(f.field_at(Vec2::new(p.0, p.1)).is_nan(), "{p:?}");
    }
}
