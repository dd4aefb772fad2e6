//! Golden tests: the paper's trained 2×3 matrices and a hand-computed 10×7 example.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_cmm::{Cmm, CmmView, FixedCmm, InternalImage, Threshold, words_for};

/// Paper, § Self-organization. Rows as the paper prints them: charge c, temperature t;
/// columns: red, green, blue. (A controller's memory uses the need order of
/// `cogsis_control::paper`, temperature 0 and charge 1: the same matrix with the rows swapped,
/// `paper::HOMEOSTASIS_ASSOCIATIONS`.)
#[test]
fn paper_homeostasis_matrices() {
    let mut ii = FixedCmm::<{ words_for(2, 3) }>::new(2, 3).unwrap();
    assert_eq!(ii.to_string(), "0 0 0\n0 0 0");
    // Charge fell below its threshold while the blue channel was above its own.
    ii.learn(&[true, false], &[false, false, true]).unwrap();
    assert_eq!(ii.to_string(), "0 0 1\n0 0 0");
    let rows: Vec<Vec<bool>> = (0..2)
        .map(|i| (0..3).map(|j| ii.get(i, j).unwrap()).collect())
        .collect();
    assert_eq!(rows, [[false, false, true], [false, false, false]]);
    // Then warmth was needed under the red lamp.
    ii.learn(&[false, true], &[true, false, false]).unwrap();
    assert_eq!(ii.to_string(), "0 0 1\n1 0 0");
    assert_eq!(ii.associations().collect::<Vec<_>>(), [(0, 2), (1, 0)]);
    assert!((ii.density() - 2.0 / 6.0).abs() < 1e-12);

    let mut c = [false; 3];
    ii.recall(&[true, false], &mut c).unwrap();
    assert_eq!(c, [false, false, true]);
    ii.recall(&[false, true], &mut c).unwrap();
    assert_eq!(c, [true, false, false]);
    // Both needs at once: under Willshaw no single colour serves both...
    ii.recall(&[true, true], &mut c).unwrap();
    assert_eq!(c, [false, false, false]);
    // ...while the signed split (θ = 1) seeks both colours.
    let mut s = [0i8; 3];
    ii.recall_signed(&[1, 1], &mut s).unwrap();
    assert_eq!(s, [1, 0, 1]);
    ii.recall_signed(&[0, 0], &mut s).unwrap();
    assert_eq!(s, [0, 0, 0]);
    // Learning again changes nothing (idempotent).
    let before = ii;
    ii.learn(&[true, false], &[false, false, true]).unwrap();
    assert_eq!(ii, before);
}

/// Conflict setup: the red lamp is charger and heat source; both needs stored against red,
/// charge approached (+1), heat avoided (−1). Rows as the paper prints them: charge, heat.
#[test]
fn paper_conflict_cancels() {
    let mut ii = Cmm::new(2, 3).unwrap();
    ii.learn(&[true, false], &[true, false, false]).unwrap();
    ii.learn(&[false, true], &[true, false, false]).unwrap();
    assert_eq!(ii.to_string(), "1 0 0\n1 0 0");
    let mut s = [0i8; 3];
    ii.recall_signed(&[1, 0], &mut s).unwrap();
    assert_eq!(s, [1, 0, 0], "charge alone: seek red");
    ii.recall_signed(&[0, -1], &mut s).unwrap();
    assert_eq!(s, [-1, 0, 0], "heat alone: flee red");
    ii.recall_signed(&[1, -1], &mut s).unwrap();
    assert_eq!(s, [0, 0, 0], "both: the associations cancel");
    let mut sums = [0i32; 3];
    ii.signed_sums(&[1, -1], &mut sums).unwrap();
    assert_eq!(sums, [0, 0, 0]);
    let (mut seek, mut flee) = ([false; 3], [false; 3]);
    assert_eq!(
        ii.recall_seek_flee(&[1, -1], 1, &mut seek, &mut flee)
            .unwrap(),
        (0, 0)
    );
}

fn pattern(len: usize, ones: &[usize]) -> Vec<bool> {
    let mut p = vec![false; len];
    for &i in ones {
        p[i] = true;
    }
    p
}

fn ones(p: &[bool]) -> Vec<usize> {
    p.iter()
        .enumerate()
        .filter(|(_, b)| **b)
        .map(|(i, _)| i)
        .collect()
}

/// A 10 × 7 memory with three stored pairs, every figure computed by hand.
///
/// ```text
/// pair A: inputs {0, 3, 7} -> outputs {1, 4}
/// pair B: inputs {3, 5}    -> outputs {0, 4, 6}
/// pair C: inputs {2, 8, 9} -> outputs {2, 5}
///
/// M (rows = inputs 0..9, columns = outputs 0..6); row 3 = A ∪ B:
/// 0: 0 1 0 0 1 0 0   (A)
/// 1: 0 0 0 0 0 0 0
/// 2: 0 0 1 0 0 1 0   (C)
/// 3: 1 1 0 0 1 0 1   (A, B)
/// 4: 0 0 0 0 0 0 0
/// 5: 1 0 0 0 1 0 1   (B)
/// 6: 0 0 0 0 0 0 0
/// 7: 0 1 0 0 1 0 0   (A)
/// 8: 0 0 1 0 0 1 0   (C)
/// 9: 0 0 1 0 0 1 0   (C)
/// ones = 2 + 2 + 4 + 3 + 2 + 2 + 2 = 17, density 17/70.
///
/// cue A {0,3,7}: sums = rows 0+3+7 = [1,3,0,0,3,0,1]; Willshaw θ=3 -> {1,4} (exact)
/// cue B {3,5}:   sums = rows 3+5   = [2,1,0,0,2,0,2]; Willshaw θ=2 -> {0,4,6} (exact)
/// cue C {2,8,9}: sums              = [0,0,3,0,0,3,0]; Willshaw θ=3 -> {2,5} (exact)
/// cue {3}:       sums = row 3      = [1,1,0,0,1,0,1]; Willshaw θ=1 -> {0,1,4,6}
/// cue {0,3,5}:   sums = rows 0+3+5 = [2,2,0,0,3,0,2];
///     Willshaw θ=3 -> {4}; Fixed(2) -> {0,1,4,6}; Fixed(3) -> {4}; Fixed(4) -> {}
///     L-max 1 -> {4}; L-max 2 -> 2nd largest sum is 2, ties kept -> {0,1,4,6}
/// signed cue +1 at 0, -1 at 5: sums = row0 - row5 = [-1,1,0,0,0,0,-1]
///     θ=1: seek {1}, flee {0,6}; output 4 cancels (1 - 1 = 0)
/// ```
#[test]
fn hand_computed_10x7() {
    let (n, m) = (10, 7);
    let mut cmm = FixedCmm::<{ words_for(10, 7) }>::new(n, m).unwrap();
    let a = (pattern(n, &[0, 3, 7]), pattern(m, &[1, 4]));
    let b = (pattern(n, &[3, 5]), pattern(m, &[0, 4, 6]));
    let c = (pattern(n, &[2, 8, 9]), pattern(m, &[2, 5]));
    for (i, o) in [&a, &b, &c] {
        cmm.train(&i[..], &o[..]).unwrap();
    }
    let expected = "0 1 0 0 1 0 0\n\
                    0 0 0 0 0 0 0\n\
                    0 0 1 0 0 1 0\n\
                    1 1 0 0 1 0 1\n\
                    0 0 0 0 0 0 0\n\
                    1 0 0 0 1 0 1\n\
                    0 0 0 0 0 0 0\n\
                    0 1 0 0 1 0 0\n\
                    0 0 1 0 0 1 0\n\
                    0 0 1 0 0 1 0";
    assert_eq!(cmm.to_string(), expected);
    assert_eq!(cmm.count_ones(), 17);
    assert!((cmm.density() - 17.0 / 70.0).abs() < 1e-12);
    assert_eq!(cmm.row(3).unwrap(), &[0b101_0011]); // bits 0, 1, 4, 6
    assert_eq!(
        cmm.row_bits(3).unwrap().iter_ones().collect::<Vec<_>>(),
        [0, 1, 4, 6]
    );
    assert_eq!(
        cmm.associations().collect::<Vec<_>>(),
        [
            (0, 1),
            (0, 4),
            (2, 2),
            (2, 5),
            (3, 0),
            (3, 1),
            (3, 4),
            (3, 6),
            (5, 0),
            (5, 4),
            (5, 6),
            (7, 1),
            (7, 4),
            (8, 2),
            (8, 5),
            (9, 2),
            (9, 5)
        ]
    );

    let mut sums = [0u32; 7];
    let cases: [(&[usize], [u32; 7], &[usize]); 5] = [
        (&[0, 3, 7], [1, 3, 0, 0, 3, 0, 1], &[1, 4]),
        (&[3, 5], [2, 1, 0, 0, 2, 0, 2], &[0, 4, 6]),
        (&[2, 8, 9], [0, 0, 3, 0, 0, 3, 0], &[2, 5]),
        (&[3], [1, 1, 0, 0, 1, 0, 1], &[0, 1, 4, 6]),
        (&[0, 3, 5], [2, 2, 0, 0, 3, 0, 2], &[4]),
    ];
    let mut out = [false; 7];
    for (cue, want_sums, want) in cases {
        let cue = pattern(n, cue);
        assert_eq!(
            cmm.sums(&cue[..], &mut sums).unwrap() as usize,
            ones(&cue).len()
        );
        assert_eq!(sums, want_sums);
        cmm.recall_with(&cue[..], Threshold::Willshaw, &mut out)
            .unwrap();
        assert_eq!(ones(&out), want);
    }
    let cue = pattern(n, &[0, 3, 5]);
    for (t, want) in [
        (Threshold::Fixed(2), &[0usize, 1, 4, 6][..]),
        (Threshold::Fixed(3), &[4]),
        (Threshold::Fixed(4), &[]),
        (Threshold::LMax(1), &[4]),
        (Threshold::LMax(2), &[0, 1, 4, 6]),
        (Threshold::LMax(0), &[]),
    ] {
        let count = cmm.recall_with(&cue[..], t, &mut out).unwrap();
        assert_eq!(ones(&out), want, "{t:?}");
        assert_eq!(count, want.len());
    }

    let mut signed = [0i8; 10];
    signed[0] = 1;
    signed[5] = -1;
    let mut ssum = [0i32; 7];
    cmm.signed_sums(&signed, &mut ssum).unwrap();
    assert_eq!(ssum, [-1, 1, 0, 0, 0, 0, -1]);
    let (mut seek, mut flee) = ([false; 7], [false; 7]);
    assert_eq!(
        cmm.recall_seek_flee(&signed, 1, &mut seek, &mut flee)
            .unwrap(),
        (1, 2)
    );
    assert_eq!(ones(&seek), [1]);
    assert_eq!(ones(&flee), [0, 6]);
    let mut s = [0i8; 7];
    cmm.recall_signed(&signed, &mut s).unwrap();
    assert_eq!(s, [-1, 1, 0, 0, 0, 0, -1]);

    // The same memory through a borrowed view and on the heap.
    let view = CmmView::from_words(n, m, cmm.as_words()).unwrap();
    assert_eq!(view.to_string(), expected);
    let heap = Cmm::from_memory(&view);
    assert_eq!(heap, cmm);
}

#[test]
fn merge_is_or_and_clear_empties() {
    let mut a = Cmm::new(2, 3).unwrap();
    let mut b = FixedCmm::<2>::new(2, 3).unwrap();
    a.learn(&[true, false], &[false, false, true]).unwrap();
    b.learn(&[false, true], &[true, false, false]).unwrap();
    a.merge(&b).unwrap();
    assert_eq!(a.to_string(), "0 0 1\n1 0 0");
    a.set(0, 1, true).unwrap();
    assert_eq!(a.get(0, 1), Some(true));
    a.set(0, 1, false).unwrap();
    assert_eq!(a.to_string(), "0 0 1\n1 0 0");
    a.as_view_mut().clear();
    assert_eq!(a.count_ones(), 0);
    assert_eq!(a.associations().next(), None);
}

#[test]
fn serde_round_trip() {
    let mut a = FixedCmm::<{ words_for(10, 70) }>::new(10, 70).unwrap();
    a.train(
        &[
            true, false, true, false, false, false, false, false, false, true,
        ][..],
        &{
            let mut o = [false; 70];
            o[3] = true;
            o[69] = true;
            o
        },
    )
    .unwrap();
    let json = serde_json::to_string(&a).unwrap();
    let back: FixedCmm<{ words_for(10, 70) }> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, a);
    let heap: Cmm = serde_json::from_str(&json).unwrap();
    assert_eq!(heap, a);
    // Too small a capacity, a wrong word count, stray padding bits: errors, not bad memories.
    assert!(serde_json::from_str::<FixedCmm<4>>(&json).is_err());
    assert!(serde_json::from_str::<Cmm>(r#"{"inputs":2,"outputs":3,"words":[1]}"#).is_err());
    assert!(serde_json::from_str::<Cmm>(r#"{"inputs":1,"outputs":3,"words":[8]}"#).is_err());
    assert!(serde_json::from_str::<Cmm>(r#"{"inputs":0,"outputs":3,"words":[]}"#).is_err());
    let ok: Cmm = serde_json::from_str(r#"{"outputs":3,"words":[4],"inputs":1}"#).unwrap();
    assert_eq!(ok.to_string(), "0 0 1");
}
