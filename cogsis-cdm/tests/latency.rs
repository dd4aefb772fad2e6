//! Decision latency of the published flock against the authors' C++ CDM core (issue 9).
//!
//! The measurement: the reference flock from 30 seeds, constant urgencies, the number of steps
//! until a need's quorum (7 of 15 agents within 7 of its attractor). Four cases: charge
//! urgency 4 and 1 (temperature 0), and temperature ("heat") urgency 0.22 with charge 0, for
//! which both the heat quorum and the first quorum at the zero-urgency charge attractor, which
//! the flock drifts through on its way, are timed.
//!
//! Fixtures: the medians of the C++ core built from the authors' sources, 30 seeds:
//! 44, 86, 1,258 and 680 steps. `FlockConfig::published()` (the sequential update) measures
//! 42, 82, 1,266 and 672 here (seeds 0..30); the synchronous default measures 42, 84, 646 and
//! 452, which is the discrepancy the sequential update resolves.
//!
//! Tolerances: a 30-seed median is itself a random quantity, and the core has differences
//! this flock does not reproduce. Measured over 600 seeds (20 disjoint blocks of 30) for this
//! flock and for a re-typed copy of the core (outside this repository):
//! - the standard deviations of the 30-seed block medians are 0.6, 1.1, 2.5 and 3.0 steps
//!   here and 0.5, 0.8, 2.3 and 4.9 in the core (its drift-through times have a long tail: a
//!   quarter of its runs miss the charge quorum on the first pass), so the difference of two
//!   independent 30-seed medians has a standard deviation σ of 0.8, 1.3, 3.4 and 5.7 steps;
//! - the core with only its update order (sequential) and otherwise this flock's model
//!   measures this flock's 600-seed medians (43, 84, 1,269 and 669 against 43, 84, 1,268 and
//!   669 here); its other differences (one-sided torus wrap, a field that does not wrap, the
//!   goal held as a point, a re-projection on step 1) together shift them by 0, 0, −6 and
//!   +5 steps (to 43, 84, 1,263 and 674).
//!
//! Each tolerance is 4σ plus that shift, rounded up: 4, 6, 20 and 28 steps. The synchronous
//! update misses the weak-urgency fixtures by 612 and 228 steps.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::{DecisionMaker, Flock, FlockConfig, UpdateOrder};
use rand_core::SeedableRng;

const DT: Duration = Duration::from_millis(225);

/// One timed case: urgencies, the need whose quorum is timed, the core's median and the
/// tolerance (steps).
struct Case {
    name: &'static str,
    urgencies: [f32; 2],
    need: usize,
    core_median: f64,
    tolerance: f64,
}

const CASES: [Case; 3] = [
    Case {
        name: "charge 4",
        urgencies: [0.0, 4.0],
        need: 1,
        core_median: 44.0,
        tolerance: 4.0,
    },
    Case {
        name: "charge 1",
        urgencies: [0.0, 1.0],
        need: 1,
        core_median: 86.0,
        tolerance: 6.0,
    },
    Case {
        name: "heat 0.22",
        urgencies: [0.22, 0.0],
        need: 0,
        core_median: 1_258.0,
        tolerance: 20.0,
    },
];

/// The drift-through, timed in the heat case: the first quorum at the charge attractor.
const DRIFT_CORE_MEDIAN: f64 = 680.0;
const DRIFT_TOLERANCE: f64 = 28.0;

/// Steps are capped here (a run that never reaches its quorum counts as the cap).
const CAP: u32 = 4_000;

/// Steps until the first quorum of `case.need` and of the other need (each the cap if it
/// never comes).
fn run(cfg: &FlockConfig<f32>, seed: u64, case: &Case) -> (u32, u32) {
    let mut f = Flock::<f32, 15>::new(cfg, &mut rand_pcg::Pcg32::seed_from_u64(seed)).unwrap();
    let other = 1 - case.need;
    let (mut own, mut first_other) = (CAP, CAP);
    for t in 1..=CAP {
        let active = f.step(&case.urgencies, DT).unwrap();
        if active.contains(other) && first_other == CAP {
            first_other = t;
        }
        if active.contains(case.need) && own == CAP {
            own = t;
        }
        // The drift-through is timed in the heat case only.
        if own < CAP && (first_other < CAP || case.need == 1) {
            break;
        }
    }
    (own, first_other)
}

fn median(mut v: Vec<u32>) -> f64 {
    v.sort_unstable();
    let n = v.len();
    if n % 2 == 1 {
        f64::from(v[n / 2])
    } else {
        (f64::from(v[n / 2 - 1]) + f64::from(v[n / 2])) / 2.0
    }
}

/// Medians over `seeds`, in the order of [`CASES`], then the drift-through.
fn medians(cfg: &FlockConfig<f32>, seeds: core::ops::Range<u64>) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (k, case) in CASES.iter().enumerate() {
        let (t, other): (Vec<u32>, Vec<u32>) = seeds.clone().map(|s| run(cfg, s, case)).unzip();
        out[k] = median(t);
        if case.need == 0 {
            out[3] = median(other);
        }
    }
    out
}

fn check(got: [f64; 4]) {
    let expected = CASES
        .iter()
        .map(|c| (c.name, c.core_median, c.tolerance))
        .chain([(
            "charge drift-through at heat 0.22",
            DRIFT_CORE_MEDIAN,
            DRIFT_TOLERANCE,
        )]);
    for ((name, core, tol), got) in expected.zip(got) {
        assert!(
            (got - core).abs() <= tol,
            "{name}: median {got} steps, the C++ core's {core} ± {tol}"
        );
    }
}

/// The published flock's latencies over 30 seeds are the C++ core's (about 1 s at the test
/// profile's opt-level 1).
#[test]
fn published_flock_matches_the_cpp_core_latencies() {
    let cfg = FlockConfig::<f32>::published();
    assert_eq!(cfg.update, UpdateOrder::Sequential);
    let got = medians(&cfg, 0..30);
    std::println!("published, seeds 0..30: {got:?}");
    check(got);
}

/// The synchronous default agrees with the core for strong urgencies only: its weak-urgency
/// latencies are about half the core's (so the sequential update is what closes the gap).
#[test]
fn synchronous_default_is_faster_at_weak_urgencies() {
    let got = medians(&FlockConfig::<f32>::default(), 0..30);
    std::println!("synchronous, seeds 0..30: {got:?}");
    for (k, case) in CASES.iter().enumerate().take(2) {
        assert!(
            (got[k] - case.core_median).abs() <= case.tolerance,
            "{}: {}",
            case.name,
            got[k]
        );
    }
    assert!(got[2] < 0.6 * CASES[2].core_median, "heat {}", got[2]);
    assert!(got[3] < 0.75 * DRIFT_CORE_MEDIAN, "drift {}", got[3]);
}

/// The same for nine more seed blocks (seeds 30..300 in blocks of 30): every block's medians
/// within the tolerances (about 1.5 s at opt-level 1).
#[test]
fn published_flock_matches_the_cpp_core_latencies_in_nine_more_seed_blocks() {
    let cfg = FlockConfig::<f32>::published();
    for block in 1..10u64 {
        let seeds = 30 * block..30 * (block + 1);
        let got = medians(&cfg, seeds.clone());
        std::println!("published, seeds {seeds:?}: {got:?}");
        check(got);
    }
}
