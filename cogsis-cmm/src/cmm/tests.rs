//! Unit tests of the private recall paths: the bit-sliced counters against integer sums,
//! L-max's binary search, the integer-sum fallback past the planes, the non-zero scan.

use super::active::for_each_nonzero;
use super::planes::planes_for;
use super::recall::write_block;
use super::*;
use alloc::vec;
use alloc::vec::Vec;

/// A deterministic dense memory (xorshift), `inputs × outputs`.
fn dense(inputs: usize, outputs: usize, seed: u64) -> Cmm {
    let mut x = seed | 1;
    let mut m = Cmm::new(inputs, outputs).unwrap();
    for i in 0..inputs {
        for j in 0..outputs {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            m.set(i, j, !x.is_multiple_of(3)).unwrap();
        }
    }
    m
}

fn ones(p: &[bool]) -> Vec<usize> {
    p.iter()
        .enumerate()
        .filter(|(_, b)| **b)
        .map(|(i, _)| i)
        .collect()
}

#[test]
fn bit_sliced_fixed_matches_integer_sums() {
    let m = dense(150, 300, 7);
    let cue: Vec<bool> = (0..150).map(|i| i % 2 == 0).collect(); // 75 active: sums ≥ 64
    let mut sums = vec![0u32; 300];
    m.sums(&cue[..], &mut sums).unwrap();
    for theta in [1, 2, 30, 49, 50, 51, 75, 76, 150, 151, u32::MAX] {
        let mut a = vec![false; 300];
        let mut b = vec![false; 300];
        m.fixed(&cue[..], theta, &mut a[..]);
        m.binary_sum_blocks(&cue[..], |w0, s| {
            write_block(&mut b[..], w0, 300, s, |v| v >= theta);
        });
        assert_eq!(a, b, "θ = {theta}");
        let want: Vec<usize> = (0..300).filter(|&j| sums[j] >= theta).collect();
        assert_eq!(ones(&a), want);
    }
}

#[test]
fn bit_sliced_signed_matches_integer_sums() {
    let m = dense(150, 130, 11);
    let cue: Vec<i8> = (0..150).map(|i| [1, -1, 0, 1, 1][i % 5]).collect();
    let mut sums = vec![0i32; 130];
    m.signed_sums(&cue, &mut sums).unwrap();
    for theta in [1u32, 2, 10, 30, 60, 150, 151, u32::MAX] {
        let (mut seek, mut flee) = ([0u64; 3], [0u64; 3]);
        m.signed(&cue, theta, |w, s, f| {
            seek[w] = s;
            flee[w] = f;
        });
        let (mut seek2, mut flee2) = ([0u64; 3], [0u64; 3]);
        m.signed_sum_blocks(&cue, |w0, s| {
            write_block(&mut seek2[..], w0, 130, s, |v| {
                i64::from(v) >= i64::from(theta)
            });
            write_block(&mut flee2[..], w0, 130, s, |v| {
                i64::from(v) <= -i64::from(theta)
            });
        });
        assert_eq!((seek, flee), (seek2, flee2), "θ = {theta}");
        for (j, &s) in sums.iter().enumerate() {
            assert_eq!(
                (seek[j / 64] >> (j % 64)) & 1 == 1,
                i64::from(s) >= i64::from(theta)
            );
        }
    }
}

#[test]
fn lmax_with_large_sums_uses_binary_search() {
    let m = dense(200, 100, 3);
    let cue = [true; 200]; // sums ≈ 133, beyond the histogram
    let mut sums = vec![0u32; 100];
    m.sums(&cue, &mut sums).unwrap();
    let mut sorted = sums.clone();
    sorted.sort_unstable_by(|a, b| b.cmp(a));
    for l in [1, 5, 50, 100, 150] {
        let t = sorted[l.min(100) - 1];
        let mut out = [false; 100];
        let n = m.recall_with(&cue, Threshold::LMax(l), &mut out).unwrap();
        let want: Vec<usize> = (0..100).filter(|&j| sums[j] >= t && sums[j] > 0).collect();
        assert_eq!(ones(&out), want, "L = {l}");
        assert_eq!(n, want.len());
    }
}

#[test]
fn cues_beyond_the_planes_fall_back_to_integer_sums() {
    let n = 1 << 16; // 65 536 active inputs need 19 planes
    let mut m = Cmm::new(n, 2).unwrap();
    for i in 0..n {
        m.set(i, 0, true).unwrap();
        m.set(i, 1, i < n / 4).unwrap();
    }
    let cue = vec![true; n];
    let mut out = [false; 2];
    assert_eq!(
        m.recall_with(&cue[..], Threshold::Fixed(40_000), &mut out)
            .unwrap(),
        1
    );
    assert_eq!(out, [true, false]);
    assert_eq!(
        m.recall_with(&cue[..], Threshold::Willshaw, &mut out)
            .unwrap(),
        1
    );
    let signed: Vec<i8> = (0..n).map(|i| if i < n / 2 { 1 } else { -1 }).collect();
    let mut s = [0i8; 2];
    m.recall_signed_into(&signed, 1, &mut s).unwrap();
    assert_eq!(s, [0, 1]); // sums: n/2 − n/2 = 0 and n/4
}

#[test]
fn planes_cover_every_practical_shape() {
    assert_eq!(planes_for(1), Some(3));
    assert_eq!(planes_for(4096), Some(15));
    assert_eq!(planes_for((1 << 16) - 1), Some(18));
    assert_eq!(planes_for(1 << 16), None);
}

#[test]
fn nonzero_scan_finds_every_entry() {
    let mut cue = [0i8; 21];
    cue[0] = 1;
    cue[9] = -1;
    cue[20] = 1;
    let mut seen = Vec::new();
    for_each_nonzero(&cue, |i, c| seen.push((i, c)));
    assert_eq!(seen, [(0, 1), (9, -1), (20, 1)]);
}

#[test]
fn debug_names_the_storage() {
    use alloc::format;
    let mut heap = Cmm::new(2, 3).unwrap();
    heap.set(1, 2, true).unwrap();
    let want = "{ inputs: 2, outputs: 3, ones: 1, capacity_words: ";
    assert_eq!(format!("{heap:?}"), format!("Cmm {want}2 }}"));
    assert_eq!(
        format!("{:?}", heap.as_view()),
        format!("CmmView {want}2 }}")
    );
    assert_eq!(
        format!("{:?}", heap.as_view_mut()),
        format!("CmmViewMut {want}2 }}")
    );
    let mut fixed = FixedCmm::<4>::new(2, 3).unwrap();
    fixed.set(1, 2, true).unwrap();
    assert_eq!(format!("{fixed:?}"), format!("FixedCmm {want}4 }}"));
}
