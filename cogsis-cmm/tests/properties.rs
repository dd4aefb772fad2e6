//! Proptest properties of training and recall (issue 2, properties 1–6), plus agreement of
//! storages and pattern kinds.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_cmm::{Cmm, FixedCmm, InternalImage, Threshold};
use proptest::prelude::*;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Stored (input, output) pairs.
type Pairs = Vec<(Vec<bool>, Vec<bool>)>;

fn ones(p: &[bool]) -> Vec<usize> {
    p.iter()
        .enumerate()
        .filter(|(_, b)| **b)
        .map(|(i, _)| i)
        .collect()
}

/// A shape and up to `max_pairs` random (input, output) pairs of that shape.
fn shape_and_pairs(max_pairs: usize) -> impl Strategy<Value = (usize, usize, Pairs)> {
    (1usize..80, 1usize..150).prop_flat_map(move |(n, m)| {
        let pair = (
            prop::collection::vec(prop::bool::weighted(0.2), n),
            prop::collection::vec(prop::bool::weighted(0.2), m),
        );
        (Just(n), Just(m), prop::collection::vec(pair, 0..max_pairs))
    })
}

fn trained(n: usize, m: usize, pairs: &[(Vec<bool>, Vec<bool>)]) -> Cmm {
    let mut cmm = Cmm::new(n, m).unwrap();
    for (i, o) in pairs {
        cmm.train(&i[..], &o[..]).unwrap();
    }
    cmm
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// Property 1: no false negatives. For every stored pair with a non-empty input, Willshaw
    /// recall of its input contains its output.
    #[test]
    fn p1_no_false_negatives((n, m, pairs) in shape_and_pairs(12)) {
        let cmm = trained(n, m, &pairs);
        let mut out = vec![false; m];
        for (i, o) in &pairs {
            if !i.contains(&true) { continue; } // an empty cue recalls nothing by definition
            cmm.recall_with(&i[..], Threshold::Willshaw, &mut out[..]).unwrap();
            for j in ones(o) { prop_assert!(out[j], "output {j} lost"); }
        }
    }

    /// Property 2: exact recall when the stored inputs are pairwise disjoint.
    #[test]
    fn p2_exact_recall_disjoint_inputs(
        (n, m, owner, outs) in (1usize..80, 1usize..150, 1usize..8).prop_flat_map(|(n, m, p)| (
            Just(n), Just(m),
            prop::collection::vec(0..=p, n), // input i belongs to pair owner[i] (p = none)
            prop::collection::vec(prop::collection::vec(any::<bool>(), m), p),
        ))
    ) {
        let p = outs.len();
        let inputs: Vec<Vec<bool>> =
            (0..p).map(|k| owner.iter().map(|&o| o == k).collect()).collect();
        let mut cmm = Cmm::new(n, m).unwrap();
        for (i, o) in inputs.iter().zip(&outs) { cmm.train(&i[..], &o[..]).unwrap(); }
        let mut out = vec![false; m];
        for (i, o) in inputs.iter().zip(&outs) {
            if !i.contains(&true) { continue; }
            cmm.recall_with(&i[..], Threshold::Willshaw, &mut out[..]).unwrap();
            prop_assert_eq!(&out, o);
        }
    }

    /// Property 3: training never clears a bit, is idempotent and commutative (and equals the
    /// OR of the outer products).
    #[test]
    fn p3_train_monotone_idempotent_commutative((n, m, pairs) in shape_and_pairs(10)) {
        let mut cmm = Cmm::new(n, m).unwrap();
        for (i, o) in &pairs {
            let before = cmm.clone();
            cmm.train(&i[..], &o[..]).unwrap();
            for (&b, &a) in before.as_words().iter().zip(cmm.as_words()) {
                prop_assert_eq!(b & !a, 0, "a bit was cleared");
            }
            let once = cmm.clone();
            cmm.train(&i[..], &o[..]).unwrap();
            prop_assert_eq!(&cmm, &once, "not idempotent");
        }
        let reversed = trained(n, m, &pairs.iter().rev().cloned().collect::<Vec<_>>());
        prop_assert_eq!(&reversed, &cmm, "order matters");
        for r in 0..n {
            for c in 0..m {
                let want = pairs.iter().any(|(i, o)| i[r] && o[c]);
                prop_assert_eq!(cmm.get(r, c), Some(want));
            }
        }
    }

    /// Property 4: L-max returns ≥ L bits whenever ≥ L sums are positive, none on all-zero
    /// sums, and exactly the outputs whose sum reaches the L-th largest positive sum.
    #[test]
    fn p4_lmax((n, m, pairs) in shape_and_pairs(10), cue_seed in any::<u64>(), l in 0usize..20) {
        let cmm = trained(n, m, &pairs);
        let mut rng = Pcg64Mcg::seed_from_u64(cue_seed);
        let cue: Vec<bool> = (0..n).map(|_| rng.next_u32() % 4 == 0).collect();
        let mut sums = vec![0u32; m];
        cmm.sums(&cue[..], &mut sums).unwrap();
        let positive = sums.iter().filter(|&&s| s > 0).count();
        let mut out = vec![false; m];
        let got = cmm.recall_with(&cue[..], Threshold::LMax(l), &mut out[..]).unwrap();
        prop_assert_eq!(got, ones(&out).len());
        if positive == 0 || l == 0 { prop_assert_eq!(got, 0); }
        if positive >= l { prop_assert!(got >= l); }
        let mut sorted: Vec<u32> = sums.iter().copied().filter(|&s| s > 0).collect();
        sorted.sort_unstable_by(|a, b| b.cmp(a));
        let t = if l == 0 { None } else { sorted.get(l.min(sorted.len()).saturating_sub(1)).copied() };
        for j in 0..m {
            prop_assert_eq!(out[j], t.is_some_and(|t| sums[j] >= t), "output {}", j);
        }
        // The fixed threshold against the same sums (θ = 0 acts as θ = 1).
        let theta = l as u32;
        cmm.recall_with(&cue[..], Threshold::Fixed(theta), &mut out[..]).unwrap();
        for j in 0..m {
            prop_assert_eq!(out[j], sums[j] >= theta.max(1), "fixed θ = {}, output {}", theta, j);
        }
    }

    /// Property 5: a signed recall equals the difference of the two unsigned recalls of its
    /// parts (the +1 part and the −1 part), in the sums and in the seek/flee split.
    #[test]
    fn p5_signed_is_difference(
        (n, m, pairs) in shape_and_pairs(10), cue_seed in any::<u64>(), theta in 0u32..4
    ) {
        let cmm = trained(n, m, &pairs);
        let mut rng = Pcg64Mcg::seed_from_u64(cue_seed);
        let cue: Vec<i8> = (0..n).map(|_| (rng.next_u32() % 3) as i8 - 1).collect();
        let pos: Vec<bool> = cue.iter().map(|&c| c == 1).collect();
        let neg: Vec<bool> = cue.iter().map(|&c| c == -1).collect();
        let (mut sp, mut sn, mut ss) = (vec![0u32; m], vec![0u32; m], vec![0i32; m]);
        cmm.sums(&pos[..], &mut sp).unwrap();
        cmm.sums(&neg[..], &mut sn).unwrap();
        cmm.signed_sums(&cue, &mut ss).unwrap();
        let (mut seek, mut flee) = (vec![false; m], vec![false; m]);
        cmm.recall_seek_flee(&cue, theta, &mut seek[..], &mut flee[..]).unwrap();
        let mut as_i8 = vec![0i8; m];
        cmm.recall_signed(&cue, &mut as_i8).unwrap();
        let th = i64::from(theta.max(1));
        for j in 0..m {
            let d = i64::from(sp[j]) - i64::from(sn[j]);
            prop_assert_eq!(i64::from(ss[j]), d);
            prop_assert_eq!(seek[j], d >= th);
            prop_assert_eq!(flee[j], d <= -th);
            prop_assert_eq!(as_i8[j], i8::from(d >= 1) - i8::from(d <= -1));
        }
    }

    /// Every storage and every pattern kind gives the same memory and the same recalls.
    #[test]
    fn storages_and_pattern_kinds_agree((n, m, pairs) in shape_and_pairs(8), t in 0u32..4) {
        use bitvec::prelude::*;
        let heap = trained(n, m, &pairs);
        let mut fixed = FixedCmm::<{ 80 * 3 }>::new(n, m).unwrap();
        let mut words_in = Cmm::new(n, m).unwrap();
        let to_bits = |p: &[bool]| p.iter().copied().collect::<BitVec<u64, Lsb0>>();
        for (i, o) in &pairs {
            fixed.train(to_bits(i).as_bitslice(), to_bits(o).as_bitslice()).unwrap();
            words_in.as_view_mut().train(to_bits(i).as_raw_slice(), to_bits(o).as_raw_slice()).unwrap();
        }
        prop_assert_eq!(&fixed, &heap);
        prop_assert_eq!(&words_in, &heap);
        prop_assert_eq!(fixed.to_string(), heap.to_string());
        let listed: Vec<_> = heap.associations().collect();
        let mut expect = vec![];
        for r in 0..n { for c in 0..m { if heap.get(r, c) == Some(true) { expect.push((r, c)); } } }
        prop_assert_eq!(listed, expect);
        for (i, _) in &pairs {
            for th in [Threshold::Willshaw, Threshold::Fixed(t), Threshold::LMax(t as usize)] {
                let mut a = vec![false; m];
                let mut b = bitvec![u64, Lsb0; 0; m];
                let mut w = vec![0u64; m.div_ceil(64)];
                let na = heap.recall_with(&i[..], th, &mut a[..]).unwrap();
                let nb = fixed.as_view().recall_with(to_bits(i).as_bitslice(), th, b.as_mut_bitslice()).unwrap();
                let nw = heap.recall_with(to_bits(i).as_raw_slice(), th, &mut w[..]).unwrap();
                prop_assert_eq!(na, nb);
                prop_assert_eq!(na, nw);
                prop_assert_eq!(&to_bits(&a), &b);
                let packed = to_bits(&a);
                prop_assert_eq!(packed.as_raw_slice(), &w[..]);
            }
        }
    }
}

/// Draws a pattern with exactly `k` of `len` bits set, as words.
fn fixed_weight(rng: &mut Pcg64Mcg, len: usize, k: usize, words: &mut [u64]) {
    words.fill(0);
    let mut set = 0;
    while set < k {
        let i = (rng.next_u64() % len as u64) as usize;
        let (w, b) = (i / 64, 1u64 << (i % 64));
        if words[w] & b == 0 {
            words[w] |= b;
            set += 1;
        }
    }
}

/// (n, m, k, l, N): inputs, outputs, input weight, output weight, stored pairs.
type Regime = (usize, usize, usize, usize, usize);

/// Mean and standard error of the per-trial mean false-positive count.
fn measure_fp(seed: u64, regime: Regime, trials: usize, probes: usize) -> (f64, f64) {
    let (n, m, k, l, pairs) = regime;
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut cmm = Cmm::new(n, m).unwrap();
    let (wi, wo) = (n.div_ceil(64), m.div_ceil(64));
    let mut ins = vec![0u64; pairs * wi];
    let mut outs = vec![0u64; pairs * wo];
    let mut got = vec![0u64; wo];
    let mut means = Vec::with_capacity(trials);
    for _ in 0..trials {
        cmm.clear();
        for p in 0..pairs {
            fixed_weight(&mut rng, n, k, &mut ins[p * wi..(p + 1) * wi]);
            fixed_weight(&mut rng, m, l, &mut outs[p * wo..(p + 1) * wo]);
            cmm.train(&ins[p * wi..(p + 1) * wi], &outs[p * wo..(p + 1) * wo])
                .unwrap();
        }
        let mut fp = 0usize;
        for _ in 0..probes {
            let p = (rng.next_u64() % pairs as u64) as usize;
            cmm.recall_with(
                &ins[p * wi..(p + 1) * wi],
                Threshold::Willshaw,
                &mut got[..],
            )
            .unwrap();
            fp += got
                .iter()
                .zip(&outs[p * wo..(p + 1) * wo])
                .map(|(g, o)| (g & !o).count_ones() as usize)
                .sum::<usize>();
        }
        means.push(fp as f64 / probes as f64);
    }
    let t = trials as f64;
    let mean = means.iter().sum::<f64>() / t;
    let var = means.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (t - 1.0);
    (mean, (var / t).sqrt())
}

/// The independence approximation of the expected false positives of one probe:
/// E[fp] = (m − l)(1 − (1 − kl/(nm))^N)^k.
fn fp_independence(n: usize, m: usize, k: usize, l: usize, pairs: usize) -> f64 {
    let kl = (k * l) as f64 / (n * m) as f64;
    (m - l) as f64 * (1.0 - (1.0 - kl).powi(pairs as i32)).powi(k as i32)
}

/// The exact expectation under the same random model. For an output c outside the probe's
/// output, the other N − 1 pairs hold c in their output independently with probability l/m, so
/// the column's load L_c ~ Binomial(N − 1, l/m); each loading pair's input is an independent
/// uniform k-subset, and c is a false positive iff those subsets cover the probe's k inputs:
/// P(cover | L_c) = Σ_j (−1)^j C(k, j) (C(n − j, k) / C(n, k))^{L_c} (inclusion–exclusion).
fn fp_exact(n: usize, m: usize, k: usize, l: usize, pairs: usize) -> f64 {
    let q = l as f64 / m as f64;
    let trials = pairs - 1;
    let miss: Vec<f64> = (0..=k)
        .map(|j| {
            (0..k)
                .map(|t| (n - j - t) as f64 / (n - t) as f64)
                .product()
        })
        .collect();
    let binom =
        |a: usize, b: usize| (0..b).fold(1.0, |acc, t| acc * (a - t) as f64 / (t + 1) as f64);
    let mut pmf = (1.0 - q).powi(trials as i32);
    let mut total = 0.0;
    for load in 0..=trials {
        let cover: f64 = (0..=k)
            .map(|j| if j % 2 == 0 { 1.0 } else { -1.0 } * binom(k, j) * miss[j].powi(load as i32))
            .sum();
        total += pmf * cover;
        pmf *= (trials - load) as f64 / (load + 1) as f64 * q / (1.0 - q);
    }
    (m - l) as f64 * total
}

/// Regimes (n, m, k, l, N) where the independence approximation is within 3 % of the exact
/// expectation (checked in the test): many pairs per output column keep the column loads
/// concentrated, which is what the approximation neglects.
const REGIMES: [Regime; 3] = [
    (256, 64, 3, 2, 2000),
    (512, 64, 4, 2, 3000),
    (256, 256, 2, 2, 8000),
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, ..ProptestConfig::default() })]

    /// Property 6: false positives of Willshaw recall on random fixed-weight patterns.
    ///
    /// Model: N pairs, each input a uniform random k-of-n pattern and each output a uniform
    /// random l-of-m pattern, all independent; a probe is the input of a stored pair chosen
    /// uniformly; a false positive is a recalled output outside that pair's output.
    ///
    /// Tolerance: each of T = 200 trials trains a fresh memory and averages 20 probes; the trial
    /// means are i.i.d., so by the central limit theorem their mean lies within 6 standard
    /// errors (SE, estimated from the trials) of the true expectation except with probability
    /// ≈ 2·10⁻⁹. The true expectation is `fp_exact` (derived below); the formula
    /// `fp_independence` differs from it by < 3 % in these regimes (asserted). Hence the check
    /// |measured − E_indep| ≤ 6 SE + 0.03 E_indep, and the sharper |measured − E_exact| ≤ 6 SE.
    #[test]
    fn p6_false_positives_match_model(seed in any::<u64>(), regime in 0usize..REGIMES.len()) {
        let (n, m, k, l, pairs) = REGIMES[regime];
        let e_indep = fp_independence(n, m, k, l, pairs);
        let e_exact = fp_exact(n, m, k, l, pairs);
        prop_assert!((e_indep - e_exact).abs() <= 0.03 * e_indep, "approximation off: {e_indep} vs {e_exact}");
        let (mean, se) = measure_fp(seed, REGIMES[regime], 200, 20);
        prop_assert!(se > 0.0);
        prop_assert!((mean - e_exact).abs() <= 6.0 * se, "measured {mean} ± {se}, exact {e_exact}");
        prop_assert!((mean - e_indep).abs() <= 6.0 * se + 0.03 * e_indep,
            "measured {mean} ± {se}, independence model {e_indep}");
    }
}

#[test]
fn fp_models_agree_with_hand_values() {
    // Values computed independently (Python, log-gamma binomial) for (256, 256, 4, 4, 2000).
    assert!((fp_independence(256, 256, 4, 4, 2000) - 5.6150).abs() < 1e-3);
    assert!((fp_exact(256, 256, 4, 4, 2000) - 6.0842).abs() < 1e-3);
}

/// A random (input, output) pair of shape `n × m` (each bit set with probability 0.3).
fn pair(n: usize, m: usize) -> impl Strategy<Value = (Vec<bool>, Vec<bool>)> {
    (
        prop::collection::vec(prop::bool::weighted(0.3), n),
        prop::collection::vec(prop::bool::weighted(0.3), m),
    )
}

/// A memory trained with up to 10 pairs, and one more pair of its shape (the pair to forget).
fn memory_and_pair() -> impl Strategy<Value = (usize, usize, Pairs, (Vec<bool>, Vec<bool>))> {
    shape_and_pairs(10).prop_flat_map(|(n, m, pairs)| (Just(n), Just(m), Just(pairs), pair(n, m)))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// Forgetting: learn a pair then forget it, and no weight of its outer product is left,
    /// so neither recall of its input finds any of its outputs; everything else is as
    /// before the pair was learned, minus that outer product.
    #[test]
    fn forget_after_learn_leaves_no_association((n, m, pairs, (fi, fo)) in memory_and_pair()) {
        let mut cmm = trained(n, m, &pairs);
        let before = cmm.clone();
        cmm.learn(&fi, &fo).unwrap();
        cmm.forget(&fi, &fo).unwrap();
        for (r, &fr) in fi.iter().enumerate() {
            for (c, &fc) in fo.iter().enumerate() {
                let want = before.get(r, c).unwrap() && !(fr && fc);
                prop_assert_eq!(cmm.get(r, c), Some(want), "bit ({}, {})", r, c);
            }
        }
        if fi.contains(&true) {
            let mut out = vec![false; m];
            cmm.recall(&fi, &mut out).unwrap();
            prop_assert!(out.iter().zip(&fo).all(|(&r, &o)| !(r && o)), "a forgotten output is recalled");
            let cue: Vec<i8> = fi.iter().map(|&b| i8::from(b)).collect();
            let mut signed = vec![0i8; m];
            cmm.recall_signed(&cue, &mut signed).unwrap();
            prop_assert!(signed.iter().zip(&fo).all(|(&s, &o)| !(s != 0 && o)));
        }
    }

    /// Forgetting never sets a bit, clears exactly `outer(input, output)` (rows of inactive
    /// inputs and columns of inactive outputs untouched), and is idempotent.
    #[test]
    fn forget_only_clears_its_outer_product((n, m, pairs, (fi, fo)) in memory_and_pair()) {
        let mut cmm = trained(n, m, &pairs);
        let before = cmm.clone();
        cmm.forget(&fi, &fo).unwrap();
        for (&b, &a) in before.as_words().iter().zip(cmm.as_words()) {
            prop_assert_eq!(a & !b, 0, "a bit was set");
        }
        for (r, &fr) in fi.iter().enumerate() {
            if !fr {
                prop_assert_eq!(cmm.row(r), before.row(r), "row {} of an inactive input changed", r);
            }
            for (c, &fc) in fo.iter().enumerate() {
                if !fc {
                    prop_assert_eq!(cmm.get(r, c), before.get(r, c), "column {} of an inactive output changed", c);
                }
            }
        }
        let once = cmm.clone();
        cmm.forget(&fi, &fo).unwrap();
        prop_assert_eq!(&cmm, &once, "not idempotent");
        // An empty side forgets nothing.
        let mut empty = before.clone();
        empty.forget(&vec![false; n], &fo).unwrap();
        empty.forget(&fi, &vec![false; m]).unwrap();
        prop_assert_eq!(&empty, &before);
    }

    /// Forgetting a pair never learned leaves the memory unchanged: each stored pair shares
    /// rows or columns with the forgotten one, but never an (input, output) weight.
    #[test]
    fn forget_of_a_pair_never_learned_changes_nothing(
        (n, m, pairs, (fi, fo)) in memory_and_pair(), sides in prop::collection::vec(any::<bool>(), 10)
    ) {
        // Make every stored pair miss the forgotten outer product, by its input or its output.
        let pairs: Pairs = pairs
            .into_iter()
            .zip(&sides)
            .map(|((mut i, mut o), &by_input)| {
                if by_input {
                    i.iter_mut().zip(&fi).for_each(|(x, &f)| *x &= !f);
                } else {
                    o.iter_mut().zip(&fo).for_each(|(x, &f)| *x &= !f);
                }
                (i, o)
            })
            .collect();
        let mut cmm = trained(n, m, &pairs);
        let before = cmm.clone();
        cmm.forget(&fi, &fo).unwrap();
        prop_assert_eq!(&cmm, &before);
    }

    /// `forget` is the same through every storage, pattern kind and forwarding impl.
    #[test]
    fn forget_agrees_across_storages((n, m, pairs, (fi, fo)) in memory_and_pair()) {
        use bitvec::prelude::*;
        let to_bits = |p: &[bool]| p.iter().copied().collect::<BitVec<u64, Lsb0>>();
        let mut heap = trained(n, m, &pairs);
        let mut fixed = FixedCmm::<{ 80 * 3 }>::from_memory(&heap).unwrap();
        let mut words = heap.clone();
        let mut boxed: Box<dyn InternalImage<Error = cogsis_cmm::CmmError>> = Box::new(heap.clone());
        heap.forget(&fi, &fo).unwrap();
        InternalImage::forget(&mut &mut fixed, &fi, &fo).unwrap(); // the `&mut T` forwarding
        words.as_view_mut().untrain(to_bits(&fi).as_raw_slice(), to_bits(&fo).as_raw_slice()).unwrap();
        boxed.forget(&fi, &fo).unwrap();
        prop_assert!(boxed.can_forget());
        prop_assert_eq!(&fixed, &heap);
        prop_assert_eq!(&words, &heap);
        if fi.contains(&true) {
            let (mut a, mut b) = (vec![false; m], vec![false; m]);
            heap.recall(&fi, &mut a).unwrap();
            boxed.recall(&fi, &mut b).unwrap();
            prop_assert_eq!(a, b);
        }
    }
}
