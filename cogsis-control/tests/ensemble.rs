//! Properties of the two extra decision makers, checked with proptest: an [`Ensemble`] of one
//! is its member, `Any ⊇ Majority ⊇ All`, a member's error leaves every member unchanged,
//! needs counts are checked; [`MotivationWta`] has at most one winner, picks the argmax
//! above the threshold, keeps an incumbent within the margin and refuses bad input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::decision::{Error as _, ErrorKind, ErrorType};
use cogsis_cdm::{DecisionError, DecisionMaker, Flock, FlockConfig, NeedSet, check_urgencies};
use cogsis_control::{
    Combine, CueError, Ensemble, EnsembleConfigError, EnsembleError, MotivationConfig,
    MotivationWta, OneOf3, Rule, ThresholdControl, paper,
};
use proptest::prelude::*;

const DT: Duration = Duration::from_millis(225);

type PaperFlock = Flock<f32, 15>;

fn flock(seed: u64) -> PaperFlock {
    paper::seeded_flock(seed).unwrap()
}

fn threshold() -> ThresholdControl<2> {
    ThresholdControl::new([Rule::above(1.0).with_hysteresis(0.25), Rule::above(2.0)]).unwrap()
}

fn rule() -> impl Strategy<Value = Combine> {
    prop_oneof![
        Just(Combine::Any),
        Just(Combine::All),
        Just(Combine::Majority),
        (0.0f32..=1.0).prop_map(|threshold| Combine::Weighted { threshold }),
    ]
}

/// A schedule of urgency pairs, each held for a number of steps, so the flock has time to
/// move to an attractor and back.
fn schedule(max_hold: u32) -> impl Strategy<Value = Vec<([f32; 2], u32)>> {
    let u = prop_oneof![Just(0.0f32), 0.0f32..3.0, 3.0f32..10.0];
    prop::collection::vec(([u.clone(), u], 1..max_hold), 1..8)
}

/// A decision maker that refuses urgencies above `limit` (with [`DecisionError::other`]),
/// whatever the other members accept, and whose number of needs can be changed; it
/// counts its steps so that a restored state shows.
#[derive(Debug, Clone, PartialEq)]
struct Picky {
    needs: usize,
    limit: f32,
    steps: u32,
    active: NeedSet,
}

impl Picky {
    fn new(needs: usize, limit: f32) -> Self {
        Picky {
            needs,
            limit,
            steps: 0,
            active: NeedSet::EMPTY,
        }
    }
}

impl ErrorType for Picky {
    type Error = DecisionError;
}

impl DecisionMaker for Picky {
    fn needs(&self) -> usize {
        self.needs
    }
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        if urgencies.iter().any(|&u| u > self.limit) {
            return Err(DecisionError::other());
        }
        self.steps += 1;
        self.active = urgencies
            .iter()
            .enumerate()
            .filter(|&(_, &u)| u > self.limit / 2.0)
            .map(|(i, _)| i)
            .collect();
        Ok(self.active)
    }
    // No graded view: `Weighted` counts it 1/0 from its NeedSet.
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// An ensemble of one flock gives the flock's decision under `Any`, `All` and `Majority`
    /// (and its support under `Weighted`); `Weighted` at the flock's quorum share reproduces
    /// its decision too. The member inside stays in step with a standalone twin.
    #[test]
    fn an_ensemble_of_one_flock_is_the_flock(
        seed in any::<u64>(),
        steps in schedule(80),
    ) {
        let mut alone = flock(seed);
        let quorum = alone.quorum() as f32 / 15.0;
        let mut ensembles = [
            Ensemble::new([flock(seed)], Combine::Any).unwrap(),
            Ensemble::new([flock(seed)], Combine::All).unwrap(),
            Ensemble::new([flock(seed)], Combine::Majority).unwrap(),
            Ensemble::new([flock(seed)], Combine::weighted(quorum).unwrap()).unwrap(),
        ];
        for (u, n) in steps {
            for _ in 0..n {
                let want = alone.step(&u, DT).unwrap();
                for e in &mut ensembles {
                    prop_assert_eq!(e.step(&u, DT).unwrap(), want);
                }
                let weighted = &ensembles[3];
                for need in 0..3 {
                    prop_assert_eq!(weighted.support(need), alone.support(need));
                    prop_assert_eq!(weighted.mean_support(need), alone.support(need));
                }
            }
        }
        for e in &ensembles {
            prop_assert_eq!(format!("{:?}", e.members()[0]), format!("{alone:?}"));
        }
    }

    /// An ensemble of one threshold control is the control, under every rule, support
    /// included (its support is 1 or 0).
    #[test]
    fn an_ensemble_of_one_threshold_is_the_threshold(
        rule in rule().prop_filter("a weighted threshold of 0 activates every need", |r| {
            !matches!(r, Combine::Weighted { threshold } if *threshold == 0.0)
        }),
        steps in schedule(4),
    ) {
        let mut alone = threshold();
        let mut e = Ensemble::new([threshold()], rule).unwrap();
        for (u, n) in steps {
            for _ in 0..n {
                prop_assert_eq!(e.step(&u, DT).unwrap(), alone.step(&u, DT).unwrap());
                for need in 0..3 {
                    prop_assert_eq!(e.support(need), alone.support(need));
                }
            }
        }
        prop_assert_eq!(e.members()[0], alone);
    }

    /// For the same members and urgencies, `Any ⊇ Majority ⊇ All` at every step, and each
    /// separately stepped ensemble agrees with `active_under` of the others.
    #[test]
    fn any_contains_majority_contains_all(
        seeds in (any::<u64>(), any::<u64>()),
        steps in schedule(60),
    ) {
        let members = (flock(seeds.0), threshold(), flock(seeds.1));
        let mut any = Ensemble::new(members.clone(), Combine::Any).unwrap();
        let mut majority = Ensemble::new(members.clone(), Combine::Majority).unwrap();
        let mut all = Ensemble::new(members, Combine::All).unwrap();
        for (u, n) in steps {
            for _ in 0..n {
                let a = any.step(&u, DT).unwrap();
                let m = majority.step(&u, DT).unwrap();
                let l = all.step(&u, DT).unwrap();
                prop_assert_eq!(a.bits() & m.bits(), m.bits(), "any {:?} majority {:?}", a, m);
                prop_assert_eq!(m.bits() & l.bits(), l.bits(), "majority {:?} all {:?}", m, l);
                prop_assert_eq!(any.active_under(Combine::Majority).unwrap(), m);
                prop_assert_eq!(majority.active_under(Combine::All).unwrap(), l);
                prop_assert_eq!(all.active_under(Combine::Any).unwrap(), a);
                for need in 0..2 {
                    let votes = any.votes(need).unwrap();
                    prop_assert_eq!(any.support(need), Some(votes as f32 / 3.0));
                    prop_assert_eq!(a.contains(need), votes >= 1);
                    prop_assert_eq!(m.contains(need), votes >= 2);
                    prop_assert_eq!(l.contains(need), votes == 3);
                }
            }
        }
    }

    /// A member that fails (the last one, after the flock and the threshold have stepped)
    /// leaves every member, and the ensemble, as they were: equal to an untouched clone, and
    /// stepping on as that clone does.
    #[test]
    fn a_member_error_leaves_every_member_unchanged(
        seed in any::<u64>(),
        rule in rule(),
        steps in prop::collection::vec([0.0f32..6.0, 0.0f32..6.0], 1..120),
    ) {
        let mut e = Ensemble::new((flock(seed), threshold(), Picky::new(2, 5.0)), rule).unwrap();
        let mut stepped = 0;
        for u in steps {
            let before = e.clone();
            match e.step(&u, DT) {
                Ok(set) => {
                    stepped += 1;
                    prop_assert!(u.iter().all(|&x| x <= 5.0));
                    prop_assert_eq!(set, e.active());
                }
                Err(err) => {
                    stepped += 1; // the step after it, below
                    prop_assert!(u.iter().any(|&x| x > 5.0));
                    prop_assert_eq!(err.member(), 2);
                    prop_assert_eq!(err.kind(), ErrorKind::Other);
                    let third = matches!(err, EnsembleError::Member { error: OneOf3::M2(_), .. });
                    prop_assert!(third, "{:?}", err);
                    prop_assert_eq!(format!("{e:?}"), format!("{before:?}"));
                    // And it carries on exactly as the untouched clone does.
                    let mut twin = before;
                    let ok = [u[0].min(5.0), u[1].min(5.0)];
                    prop_assert_eq!(e.step(&ok, DT).unwrap(), twin.step(&ok, DT).unwrap());
                    prop_assert_eq!(format!("{e:?}"), format!("{twin:?}"));
                }
            }
        }
        prop_assert_eq!(e.members().2.steps, stepped);
    }

    /// In an array, the first failing member is named and the members before it restored.
    #[test]
    fn an_array_member_error_names_the_member(
        limits in prop::collection::vec(1.0f32..10.0, 4),
        u in [0.0f32..10.0, 0.0f32..10.0],
    ) {
        let members: [Picky; 4] = core::array::from_fn(|i| Picky::new(2, limits[i]));
        let mut e = Ensemble::new(members.clone(), Combine::Any).unwrap();
        let first_failing = limits.iter().position(|&l| u.iter().any(|&x| x > l));
        match (e.step(&u, DT), first_failing) {
            (Ok(_), None) => {
                prop_assert!(e.members().iter().all(|m| m.steps == 1));
            }
            (Err(err), Some(i)) => {
                prop_assert_eq!(err, EnsembleError::Member { member: i, error: DecisionError::other() });
                prop_assert_eq!(e.members(), &members);
            }
            (got, want) => prop_assert!(false, "{got:?} vs first failing {want:?}"),
        }
    }

    /// Members that disagree on the number of needs are refused, naming the first that
    /// differs from member 0 and both counts.
    #[test]
    fn mismatched_needs_counts_are_named(
        needs in prop::collection::vec(0usize..5, 2..6),
    ) {
        let members: [Picky; 5] =
            core::array::from_fn(|i| Picky::new(needs[i.min(needs.len() - 1)], 1.0));
        let first = members.iter().position(|m| m.needs != members[0].needs);
        match (Ensemble::new(members.clone(), Combine::Majority), first) {
            (Ok(e), None) => prop_assert_eq!(e.needs(), needs[0]),
            (Err(err), Some(i)) => prop_assert_eq!(
                err,
                EnsembleConfigError::NeedsMismatch {
                    member: i,
                    expected: members[0].needs,
                    given: members[i].needs,
                }
            ),
            (got, want) => prop_assert!(false, "{got:?} vs {want:?}"),
        }
    }
}

#[test]
fn mismatched_needs_in_a_tuple() {
    let three = FlockConfig::<f32>::with_needs(3).unwrap();
    let flock3 = Flock::<f32, 15, 0, 4>::seeded(&three, 1).unwrap();
    let err = Ensemble::new((threshold(), flock(1), flock3), Combine::Any).unwrap_err();
    assert_eq!(
        err,
        EnsembleConfigError::NeedsMismatch {
            member: 2,
            expected: 2,
            given: 3
        }
    );
    let err = Ensemble::new((flock(1), Picky::new(1, 1.0)), Combine::Any).unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid ensemble: member 1 serves 1 need, member 0 serves 2"
    );
    // It converts into the setup error.
    let setup: cogsis_control::SetupError = err.into();
    assert!(core::error::Error::source(&setup).is_some());
}

/// A member replaced through `members_mut` by one of another size is refused at the next
/// step, before anything steps.
#[test]
fn a_member_changed_to_another_size_is_refused() {
    let mut e = Ensemble::new([Picky::new(2, 9.0), Picky::new(2, 9.0)], Combine::All).unwrap();
    e.step(&[6.0, 1.0], DT).unwrap();
    e.members_mut()[1].needs = 3;
    let before = e.clone();
    assert_eq!(
        e.step(&[6.0, 1.0], DT).unwrap_err(),
        EnsembleError::NeedsChanged {
            member: 1,
            expected: 2,
            given: 3
        }
    );
    assert_eq!(e, before);
}

/// The simulator's pairing, the flock and the threshold arm, and a motivation selector
/// inside an ensemble, its cues set through `members_mut`.
#[test]
fn mixed_ensembles() {
    let mut e = Ensemble::new((flock(7), paper::conflict_threshold()), Combine::Any).unwrap();
    assert_eq!(e.needs(), 2);
    // The threshold arm reads raw values (heat > 25, charge < 2.5): temperature 30 is hot.
    let set = e.step(&[30.0, 5.0], DT).unwrap();
    assert!(set.contains(paper::TEMPERATURE));
    assert_eq!(e.support(paper::TEMPERATURE), Some(0.5));

    let wta = MotivationWta::<2>::new(MotivationConfig::DEFAULT.with_beta(0.0)).unwrap();
    let mut e = Ensemble::new((wta, threshold()), Combine::weighted(0.5).unwrap()).unwrap();
    // β = 0 and no cue: the selector is silent; the threshold alone gives a mean of 0.5.
    assert_eq!(e.step(&[1.5, 1.5], DT).unwrap().bits(), 0b01);
    e.members_mut().0.set_cues(&[0.0, 1.0]).unwrap();
    // Now the selector backs charge (support 1) and the threshold temperature: 0.5 each.
    assert_eq!(e.step(&[1.5, 1.5], DT).unwrap().bits(), 0b11);
    assert_eq!(e.mean_support(1), Some(0.5));
}

// --- MotivationWta ---

fn config() -> impl Strategy<Value = MotivationConfig> {
    (
        0.0f32..3.0,
        prop_oneof![Just(0.0f32), 0.0f32..2.0],
        prop_oneof![Just(0.0f32), 0.0f32..2.0],
        prop_oneof![Just(0.0f32), 0.0f32..1.0],
    )
        .prop_map(|(alpha, beta, threshold, margin)| MotivationConfig {
            alpha,
            beta,
            threshold,
            margin,
        })
}

fn levels() -> impl Strategy<Value = [f32; 4]> {
    let v = prop_oneof![Just(0.0f32), Just(1.0f32), 0.0f32..4.0];
    [v.clone(), v.clone(), v.clone(), v]
}

/// The reference rule, written out: eligible above the threshold; a fresh pick is the first
/// largest eligible; an eligible incumbent yields only to a lead above the margin.
fn reference(c: &MotivationConfig, m: &[f32; 4], incumbent: Option<usize>) -> Option<usize> {
    let eligible: Vec<usize> = (0..4).filter(|&i| m[i] > c.threshold).collect();
    let first_max = |pool: &[usize]| {
        pool.iter()
            .copied()
            .fold(None, |best: Option<usize>, i| match best {
                Some(b) if m[b] >= m[i] => Some(b),
                _ => Some(i),
            })
    };
    match incumbent {
        Some(w) if eligible.contains(&w) => {
            let rivals: Vec<usize> = eligible.iter().copied().filter(|&i| i != w).collect();
            match first_max(&rivals) {
                Some(r) if m[r] - m[w] > c.margin => Some(r),
                _ => Some(w),
            }
        }
        _ => first_max(&eligible),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Over random cue and urgency sequences: at most one need active, the winner; the
    /// motivations follow the formula; the winner is the reference rule's; supports are
    /// shares of the total; and, with an eligible incumbent and no rival leading by more
    /// than the margin, there is no switch.
    #[test]
    fn wta_follows_its_rules(
        c in config(),
        steps in prop::collection::vec((levels(), levels()), 1..40),
    ) {
        let mut wta = MotivationWta::<4>::new(c).unwrap();
        for (cues, u) in steps {
            let incumbent = wta.winner();
            wta.set_cues(&cues).unwrap();
            let set = wta.step(&u, DT).unwrap();
            prop_assert!(set.len() <= 1);
            prop_assert_eq!(set.iter().next(), wta.winner());
            let m: [f32; 4] = core::array::from_fn(|i| u[i] * (c.beta + c.alpha * cues[i]));
            prop_assert_eq!(wta.motivations(), &m);
            prop_assert_eq!(wta.winner(), reference(&c, &m, incumbent));
            if let Some(w) = incumbent {
                let lead = (0..4).filter(|&i| i != w).map(|i| m[i] - m[w]).fold(f32::MIN, f32::max);
                if m[w] > c.threshold && lead <= c.margin {
                    prop_assert_eq!(wta.winner(), Some(w), "lead {} margin {}", lead, c.margin);
                }
            }
            let total: f32 = m.iter().sum();
            let shares: f32 = (0..4).map(|i| wta.support(i).unwrap()).sum();
            for i in 0..4 {
                prop_assert!((0.0..=1.0).contains(&wta.support(i).unwrap()));
            }
            if total > 0.0 {
                prop_assert!((shares - 1.0).abs() < 1e-5, "{}", shares);
            } else {
                prop_assert_eq!(shares, 0.0);
            }
        }
    }

    /// Without an incumbent the winner is the largest motivation above the threshold (the
    /// first on ties), or none.
    #[test]
    fn wta_without_incumbent_is_the_argmax(c in config(), cues in levels(), u in levels()) {
        let mut wta = MotivationWta::<4>::new(c).unwrap();
        wta.set_cues(&cues).unwrap();
        wta.step(&u, DT).unwrap();
        let m = *wta.motivations();
        let mut want = None;
        for i in 0..4 {
            if m[i] > c.threshold && want.is_none_or(|w: usize| m[i] > m[w]) {
                want = Some(i);
            }
        }
        prop_assert_eq!(wta.winner(), want);
        if let Some(w) = want {
            prop_assert!(m.iter().all(|&x| x <= m[w]));
        }
    }

    /// An incumbent whose rival leads by less than the margin keeps winning.
    #[test]
    fn wta_does_not_switch_within_the_margin(
        margin in 0.01f32..2.0,
        base in 0.1f32..4.0,
        frac in 0.0f32..0.99,
        rival in 0usize..3,
    ) {
        let mut wta = MotivationWta::<3>::new(MotivationConfig::DEFAULT.with_margin(margin)).unwrap();
        let mut first = [0.0; 3];
        first[2] = base;
        wta.step(&first, DT).unwrap();
        prop_assert_eq!(wta.winner(), Some(2));
        let mut second = [base * 0.5; 3];
        second[2] = base;
        if rival != 2 {
            second[rival] = base + frac * margin;
        }
        wta.step(&second, DT).unwrap();
        prop_assert_eq!(wta.winner(), Some(2));
        // A lead beyond the margin does switch.
        let mut third = second;
        third[0] = base + margin * 1.01 + 1e-3;
        wta.step(&third, DT).unwrap();
        prop_assert_eq!(wta.winner(), Some(0));
    }

    /// Bad urgencies or cues are refused with a typed error and change nothing.
    #[test]
    fn wta_refuses_bad_input_and_keeps_its_state(
        c in config(),
        cues in levels(),
        u in levels(),
        bad in prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY), -10.0f32..-1e-6],
        at in 0usize..4,
        len in prop_oneof![0usize..4, 5usize..8],
    ) {
        let mut wta = MotivationWta::<4>::new(c).unwrap();
        wta.set_cues(&cues).unwrap();
        wta.step(&u, DT).unwrap();
        let before = wta;
        let mut bad_u = u;
        bad_u[at] = bad;
        let err = wta.step(&bad_u, DT).unwrap_err();
        prop_assert_eq!(err.need(), Some(at));
        prop_assert!(matches!(err.kind(), ErrorKind::NonFiniteUrgency | ErrorKind::NegativeUrgency));
        let short = vec![1.0; len];
        prop_assert_eq!(wta.step(&short, DT).unwrap_err(), DecisionError::wrong_need_count(4, len));
        let cue_err = wta.set_cues(&bad_u).unwrap_err();
        let named = matches!(cue_err, CueError::NonFinite { need } | CueError::Negative { need } if need == at);
        prop_assert!(named, "{:?}", cue_err);
        prop_assert_eq!(wta.set_cues(&short), Err(CueError::WrongCount { expected: 4, given: len }));
        prop_assert_eq!(wta, before);
    }
}

#[test]
fn wta_config_is_validated() {
    for (c, what) in [
        (MotivationConfig::DEFAULT.with_alpha(-1.0), "alpha"),
        (MotivationConfig::DEFAULT.with_beta(f32::NAN), "beta"),
        (MotivationConfig::DEFAULT.with_threshold(-0.5), "threshold"),
        (
            MotivationConfig::DEFAULT.with_margin(f32::INFINITY),
            "margin",
        ),
    ] {
        let err = MotivationWta::<2>::new(c).unwrap_err();
        assert!(err.what().contains(what), "{err}");
    }
}

/// A long seeded run in which the flock does decide (the proptest schedules are short), the
/// ensemble of one following it step by step, `Weighted` at the quorum share included.
#[test]
fn an_ensemble_of_one_flock_follows_a_long_run() {
    let mut alone = flock(3);
    let quorum = alone.quorum() as f32 / 15.0;
    let mut any = Ensemble::new([flock(3)], Combine::Any).unwrap();
    let mut weighted = Ensemble::new([flock(3)], Combine::weighted(quorum).unwrap()).unwrap();
    let mut active_steps = [0u32; 2];
    for t in 0..3_000u32 {
        let u = if (t / 1_000) % 2 == 0 {
            [0.0, 2.0]
        } else {
            [2.0, 0.0]
        };
        let want = alone.step(&u, DT).unwrap();
        assert_eq!(any.step(&u, DT).unwrap(), want, "step {t}");
        assert_eq!(weighted.step(&u, DT).unwrap(), want, "step {t}");
        assert_eq!(weighted.support(1), alone.support(1));
        for (need, n) in active_steps.iter_mut().enumerate() {
            *n += u32::from(want.contains(need));
        }
    }
    assert!(active_steps.iter().all(|&n| n > 100), "{active_steps:?}");
}
