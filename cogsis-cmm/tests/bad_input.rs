//! Bad input returns typed errors and never panics.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_cmm::image::{Error, ErrorKind};
use cogsis_cmm::{
    Cmm, CmmError, CmmView, CmmViewMut, FixedCmm, InternalImage, Threshold, words_for,
};
use proptest::prelude::*;

#[test]
fn empty_and_oversized_shapes() {
    assert_eq!(
        Cmm::new(0, 3).unwrap_err(),
        CmmError::EmptyShape {
            inputs: 0,
            outputs: 3
        }
    );
    assert_eq!(Cmm::new(3, 0).unwrap_err().kind(), ErrorKind::EmptyShape);
    assert_eq!(
        FixedCmm::<4>::new(0, 0).unwrap_err().kind(),
        ErrorKind::EmptyShape
    );
    assert_eq!(
        FixedCmm::<1>::new(2, 3).unwrap_err(),
        CmmError::Capacity {
            inputs: 2,
            outputs: 3,
            needed_words: 2,
            capacity_words: 1
        }
    );
    assert_eq!(FixedCmm::<2>::new(1, 65).unwrap().capacity_words(), 2);
    assert_eq!(
        FixedCmm::<2>::new(2, 65).unwrap_err().kind(),
        ErrorKind::Capacity
    );
    assert_eq!(
        FixedCmm::<8>::new(usize::MAX, usize::MAX)
            .unwrap_err()
            .kind(),
        ErrorKind::Capacity
    );
    assert_eq!(
        Cmm::new(usize::MAX, 65).unwrap_err().kind(),
        ErrorKind::Capacity
    );
    assert_eq!(words_for(usize::MAX, 65), usize::MAX);
    let big = Cmm::new(2, 3).unwrap();
    assert_eq!(
        FixedCmm::<1>::from_memory(&big).unwrap_err().kind(),
        ErrorKind::Capacity
    );
}

/// Shapes too big for the heap are an error of kind `Capacity`: more words than a `Vec` may
/// hold (`CmmError::Capacity`; was a "capacity overflow" panic) and words the allocator
/// refuses (`CmmError::Allocation`; was an abort on a 512 GB allocation). The second case relies on the allocator refusing 512 GB, which
/// `malloc` does on any machine with less memory (Linux's default overcommit heuristic
/// refuses a single request larger than RAM + swap).
#[test]
fn heap_shapes_beyond_memory_are_capacity_errors() {
    let words = usize::MAX / 2;
    assert_eq!(
        Cmm::new(words, 64).unwrap_err(),
        CmmError::Capacity {
            inputs: words,
            outputs: 64,
            needed_words: words,
            capacity_words: cogsis_cmm::MAX_HEAP_WORDS,
        }
    );
    assert_eq!(cogsis_cmm::MAX_HEAP_WORDS, (isize::MAX as usize) / 8);
    assert!(Cmm::new(cogsis_cmm::MAX_HEAP_WORDS + 1, 64).is_err());
    let rows = 1usize << 36; // 2^36 words = 512 GiB
    let e = Cmm::new(rows, 64).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Capacity);
    assert_eq!(
        e,
        CmmError::Allocation {
            inputs: rows,
            outputs: 64,
            needed_words: rows,
        }
    );
    // A shape that fits still works, zeroed.
    let m = Cmm::new(1000, 640).unwrap();
    assert_eq!(m.as_words().len(), 10_000);
    assert!(m.as_words().iter().all(|&w| w == 0));
}

/// A refused allocation said "the storage holds 0"; counts of one said "1 words", "1 inputs".
#[test]
fn messages_say_what_failed_in_good_grammar() {
    let e = Cmm::new(1, usize::MAX).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Capacity);
    assert_eq!(
        e.to_string(),
        "a 1×18446744073709551615 memory needs 288230376151711744 words: the heap allocation \
         failed"
    );
    assert_eq!(
        FixedCmm::<1>::new(2, 3).unwrap_err().to_string(),
        "a 2×3 memory needs 2 words, the storage holds 1 word"
    );
    assert_eq!(
        FixedCmm::<0>::new(1, 3).unwrap_err().to_string(),
        "a 1×3 memory needs 1 word, the storage holds 0 words"
    );
    assert_eq!(
        Cmm::new(1usize << 61, 64).unwrap_err().to_string(),
        "a 2305843009213693952×64 memory needs 2305843009213693952 words, the storage holds \
         1152921504606846975 words"
    );
    let mut one = FixedCmm::<1>::new(1, 1).unwrap();
    assert_eq!(
        one.train(&[true; 2][..], &[true][..])
            .unwrap_err()
            .to_string(),
        "input pattern has length 2, the memory has 1 input"
    );
    assert_eq!(
        one.train(&[true][..], &[true; 2][..])
            .unwrap_err()
            .to_string(),
        "output pattern has length 2, the memory has 1 output"
    );
    assert_eq!(
        CmmView::from_words(2, 3, &[0u64][..])
            .unwrap_err()
            .to_string(),
        "got 1 word, the shape needs 2"
    );
    assert_eq!(
        CmmView::from_words(1, 3, &[0u64; 2][..])
            .unwrap_err()
            .to_string(),
        "got 2 words, the shape needs 1"
    );
}

#[test]
fn length_mismatches_leave_memory_unchanged() {
    let mut m = FixedCmm::<{ words_for(3, 70) }>::new(3, 70).unwrap();
    m.train(&[true, false, true][..], &[true; 70][..]).unwrap();
    let before = m;
    assert_eq!(
        m.train(&[true; 2][..], &[true; 70][..]).unwrap_err(),
        CmmError::InputLength {
            expected: 3,
            found: 2
        }
    );
    assert_eq!(
        m.train(&[true; 3][..], &[true; 69][..]).unwrap_err(),
        CmmError::OutputLength {
            expected: 70,
            found: 69
        }
    );
    // Word patterns need exactly ⌈len / 64⌉ words.
    assert_eq!(
        m.train(&[1u64][..], &[0u64][..]).unwrap_err(),
        CmmError::OutputLength {
            expected: 70,
            found: 64
        }
    );
    assert_eq!(m, before);

    let mut out = [false; 71];
    let e = m
        .recall_with(&[true; 3][..], Threshold::Willshaw, &mut out[..])
        .unwrap_err();
    assert_eq!(
        e,
        CmmError::OutputLength {
            expected: 70,
            found: 71
        }
    );
    let mut sums = [0u32; 3];
    assert_eq!(
        m.sums(&[true; 3][..], &mut sums).unwrap_err(),
        CmmError::BufferLength {
            expected: 70,
            found: 3
        }
    );
    let mut ssums = [0i32; 70];
    assert_eq!(
        m.signed_sums(&[1, 0], &mut ssums).unwrap_err().kind(),
        ErrorKind::DimensionMismatch
    );
    let mut ctx = [false; 3];
    assert_eq!(
        m.recall(&[true; 3], &mut ctx).unwrap_err().kind(),
        ErrorKind::DimensionMismatch
    );
    let mut sctx = [0i8; 70];
    assert_eq!(
        m.recall_signed(&[1, 1], &mut sctx).unwrap_err().kind(),
        ErrorKind::DimensionMismatch
    );

    // Forgetting checks lengths as learning does, and changes nothing on a mismatch.
    assert_eq!(
        m.forget(&[true; 2], &[true; 70]).unwrap_err(),
        CmmError::InputLength {
            expected: 3,
            found: 2
        }
    );
    assert_eq!(
        m.forget(&[true; 3], &[true; 71]).unwrap_err(),
        CmmError::OutputLength {
            expected: 70,
            found: 71
        }
    );
    assert_eq!(
        m.untrain(&[1u64][..], &[!0u64][..]).unwrap_err(),
        CmmError::OutputLength {
            expected: 70,
            found: 64
        }
    );
    assert_eq!(m, before);
}

#[test]
fn invalid_cue_values() {
    let m = Cmm::new(3, 3).unwrap();
    let mut out = [0i8; 3];
    for bad in [2i8, -2, i8::MIN, i8::MAX] {
        let e = m.recall_signed_into(&[0, 1, bad], 1, &mut out).unwrap_err();
        assert_eq!(
            e,
            CmmError::InvalidCue {
                index: 2,
                value: bad
            }
        );
        assert_eq!(e.kind(), ErrorKind::InvalidCue);
    }
    let (mut s, mut f) = ([false; 3], [false; 3]);
    assert_eq!(
        m.recall_seek_flee(&[5, 0, 0], 1, &mut s, &mut f)
            .unwrap_err()
            .kind(),
        ErrorKind::InvalidCue
    );
    let mut sums = [0i32; 3];
    assert_eq!(
        m.signed_sums(&[0, -3, 0], &mut sums).unwrap_err().kind(),
        ErrorKind::InvalidCue
    );
}

#[test]
fn addresses_shapes_and_raw_words() {
    let mut a = Cmm::new(2, 3).unwrap();
    assert_eq!(a.get(2, 0), None);
    assert_eq!(a.get(0, 3), None);
    assert_eq!(a.row(2), None);
    assert_eq!(a.row_bits(2), None);
    assert_eq!(
        a.set(0, 3, true).unwrap_err(),
        CmmError::IndexOutOfRange {
            input: 0,
            output: 3,
            shape: (2, 3)
        }
    );
    let b = Cmm::new(3, 2).unwrap();
    assert_eq!(
        a.merge(&b).unwrap_err(),
        CmmError::ShapeMismatch {
            expected: (2, 3),
            found: (3, 2)
        }
    );
    assert_eq!(
        a.merge(&b).unwrap_err().kind(),
        ErrorKind::DimensionMismatch
    );
    assert_eq!(
        CmmView::from_words(2, 3, &[0]).unwrap_err(),
        CmmError::BadWords {
            expected_words: 2,
            found_words: 1,
            stray_bits_row: None
        }
    );
    assert_eq!(
        CmmView::from_words(2, 3, &[0b111, 0b1000]).unwrap_err(),
        CmmError::BadWords {
            expected_words: 2,
            found_words: 2,
            stray_bits_row: Some(1)
        }
    );
    let mut raw = [0u64; 2];
    assert!(CmmViewMut::from_words_mut(0, 3, &mut raw).is_err());
    let mut v = CmmViewMut::from_words_mut(2, 3, &mut raw).unwrap();
    v.learn(&[true, true], &[false, true, false]).unwrap();
    assert_eq!(raw, [0b010, 0b010]);
}

#[test]
fn errors_display_what_was_wrong() {
    let all = [
        CmmError::InputLength {
            expected: 3,
            found: 2,
        },
        CmmError::OutputLength {
            expected: 3,
            found: 2,
        },
        CmmError::BufferLength {
            expected: 3,
            found: 2,
        },
        CmmError::ShapeMismatch {
            expected: (1, 2),
            found: (2, 1),
        },
        CmmError::IndexOutOfRange {
            input: 9,
            output: 0,
            shape: (2, 3),
        },
        CmmError::InvalidCue { index: 1, value: 7 },
        CmmError::Capacity {
            inputs: 2,
            outputs: 3,
            needed_words: 2,
            capacity_words: 1,
        },
        CmmError::EmptyShape {
            inputs: 0,
            outputs: 3,
        },
        CmmError::BadWords {
            expected_words: 2,
            found_words: 2,
            stray_bits_row: Some(1),
        },
    ];
    for e in all {
        let text = e.to_string();
        assert!(!text.is_empty());
        assert_ne!(e.kind().to_string(), "");
        let _: &dyn core::error::Error = &e;
    }
    assert_eq!(
        CmmError::InvalidCue { index: 1, value: 7 }.to_string(),
        "signed cue value 7 at index 1 is outside {-1, 0, +1}"
    );
}

/// Generic code sees only the trait and the error kind.
fn learn_and_recall<I: InternalImage>(
    ii: &mut I,
    motive: &[bool],
    context: &[bool],
) -> Result<Vec<bool>, ErrorKind> {
    ii.learn(motive, context).map_err(|e| e.kind())?;
    let mut out = vec![false; ii.context_len()];
    ii.recall(motive, &mut out).map_err(|e| e.kind())?;
    Ok(out)
}

#[test]
fn trait_forwarding_through_mut_and_box() {
    let mut a = FixedCmm::<2>::new(2, 3).unwrap();
    assert_eq!(
        learn_and_recall(&mut &mut a, &[true, false], &[true, false, true]),
        Ok(vec![true, false, true])
    );
    let mut boxed: Box<Cmm> = Box::new(Cmm::new(2, 3).unwrap());
    assert_eq!(
        learn_and_recall(&mut boxed, &[true], &[true, false, true]),
        Err(ErrorKind::DimensionMismatch)
    );
    let forwarded: &mut FixedCmm<2> = &mut a;
    assert_eq!(InternalImage::motive_len(&forwarded), 2);
    assert_eq!(InternalImage::context_len(&forwarded), 3);

    // forget forwards too, errors included.
    let mut forwarded = &mut a;
    assert!(InternalImage::can_forget(&forwarded));
    InternalImage::forget(&mut forwarded, &[true, false], &[true, false, false]).unwrap();
    assert_eq!(a.to_string(), "0 0 1\n0 0 0");
    assert_eq!(
        boxed.forget(&[true; 2], &[true; 2]).unwrap_err().kind(),
        ErrorKind::DimensionMismatch
    );
    assert!(boxed.can_forget());
}

/// A memory written before `forget` existed: it inherits the defaults.
#[derive(Debug, Default)]
struct Remembers([[bool; 2]; 1]);

impl cogsis_cmm::image::ErrorType for Remembers {
    type Error = ErrorKind;
}

impl InternalImage for Remembers {
    fn motive_len(&self) -> usize {
        1
    }
    fn context_len(&self) -> usize {
        2
    }
    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), ErrorKind> {
        for (w, &c) in self.0[0].iter_mut().zip(context) {
            *w |= motive.first() == Some(&true) && c;
        }
        Ok(())
    }
    fn recall(&self, _: &[bool], context: &mut [bool]) -> Result<(), ErrorKind> {
        context.copy_from_slice(&self.0[0]);
        Ok(())
    }
    fn recall_signed(&self, _: &[i8], _: &mut [i8]) -> Result<(), ErrorKind> {
        Ok(())
    }
}

#[test]
fn default_forget_does_nothing_and_says_so() {
    let mut m = Remembers::default();
    m.learn(&[true], &[false, true]).unwrap();
    assert!(!m.can_forget());
    assert_eq!(m.forget(&[true], &[true, true]), Ok(()));
    assert_eq!(m.0, [[false, true]]);
    let mut boxed: Box<dyn InternalImage<Error = ErrorKind>> = Box::new(m);
    assert!(!boxed.can_forget());
    assert_eq!(boxed.forget(&[true], &[true, true]), Ok(()));
}

#[derive(Debug, Clone)]
enum Op {
    Train(usize, usize, u64),
    Forget(usize, usize, u64),
    TrainWords(usize, usize),
    Recall(usize, usize, u8, u32),
    Signed(Vec<i8>, usize, u32),
    Sums(usize, usize),
    Set(usize, usize, bool),
    Merge(usize, usize),
    FromWords(usize, usize, Vec<u64>),
}

fn op() -> impl Strategy<Value = Op> {
    let len = prop_oneof![0usize..140, Just(usize::MAX)];
    prop_oneof![
        (len.clone(), len.clone(), any::<u64>()).prop_map(|(a, b, s)| Op::Train(a, b, s)),
        (len.clone(), len.clone(), any::<u64>()).prop_map(|(a, b, s)| Op::Forget(a, b, s)),
        (0usize..4, 0usize..4).prop_map(|(a, b)| Op::TrainWords(a, b)),
        (0usize..140, 0usize..140, any::<u8>(), any::<u32>())
            .prop_map(|(a, b, t, v)| Op::Recall(a, b, t, v)),
        (
            prop::collection::vec(-3i8..=3, 0..140),
            0usize..140,
            any::<u32>()
        )
            .prop_map(|(c, b, t)| Op::Signed(c, b, t)),
        (0usize..140, 0usize..140).prop_map(|(a, b)| Op::Sums(a, b)),
        (any::<usize>(), any::<usize>(), any::<bool>()).prop_map(|(a, b, v)| Op::Set(
            a % 200,
            b % 200,
            v
        )),
        (0usize..140, 0usize..140).prop_map(|(a, b)| Op::Merge(a, b)),
        (
            0usize..140,
            0usize..140,
            prop::collection::vec(any::<u64>(), 0..8)
        )
            .prop_map(|(a, b, w)| Op::FromWords(a, b, w)),
    ]
}

fn bools(len: usize, seed: u64) -> Vec<bool> {
    (0..len.min(1 << 12))
        .map(|i| (seed.rotate_left(i as u32 % 64) & 1) == 1)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Arbitrary shapes and arbitrary calls: every call returns Ok or Err (never panics), and
    /// returns Ok exactly when its input is valid.
    #[test]
    fn arbitrary_calls_never_panic(n in 0usize..140, m in 0usize..140, ops in prop::collection::vec(op(), 0..24)) {
        let heap = Cmm::new(n, m);
        let fixed = FixedCmm::<64>::new(n, m);
        prop_assert_eq!(heap.is_ok(), n > 0 && m > 0);
        prop_assert_eq!(fixed.is_ok(), n > 0 && m > 0 && words_for(n, m) <= 64);
        let Ok(mut cmm) = heap else { return Ok(()) };
        for op in ops {
            match op {
                Op::Train(a, b, s) => {
                    let r = cmm.train(&bools(a, s)[..], &bools(b, !s)[..]);
                    prop_assert_eq!(r.is_ok(), a == n && b == m);
                }
                Op::Forget(a, b, s) => {
                    let before = cmm.count_ones();
                    let r = cmm.forget(&bools(a, s), &bools(b, !s));
                    prop_assert_eq!(r.is_ok(), a == n && b == m);
                    prop_assert!(cmm.count_ones() <= before);
                }
                Op::TrainWords(a, b) => {
                    let (i, o) = (vec![!0u64; a], vec![!0u64; b]);
                    let r = cmm.train(&i[..], &o[..]);
                    prop_assert_eq!(r.is_ok(), a == n.div_ceil(64) && b == m.div_ceil(64));
                    if r.is_ok() { prop_assert_eq!(cmm.count_ones(), n * m); }
                }
                Op::Recall(a, b, t, v) => {
                    let th = match t % 3 { 0 => Threshold::Willshaw, 1 => Threshold::Fixed(v), _ => Threshold::LMax(v as usize) };
                    let mut out = vec![false; b];
                    let r = cmm.recall_with(&bools(a, u64::from(v))[..], th, &mut out[..]);
                    prop_assert_eq!(r.is_ok(), a == n && b == m);
                    let mut w = vec![0u64; b];
                    let r = cmm.recall_with(&bools(a, 7)[..], th, &mut w[..]);
                    prop_assert_eq!(r.is_ok(), a == n && b == m.div_ceil(64));
                }
                Op::Signed(c, b, t) => {
                    let valid = c.len() == n && c.iter().all(|v| (-1..=1).contains(v));
                    let mut out = vec![0i8; b];
                    prop_assert_eq!(cmm.recall_signed_into(&c, t, &mut out).is_ok(), valid && b == m);
                    let (mut s, mut f) = (vec![false; b], vec![false; m]);
                    prop_assert_eq!(cmm.recall_seek_flee(&c, t, &mut s[..], &mut f[..]).is_ok(), valid && b == m);
                    let mut sums = vec![0i32; b];
                    prop_assert_eq!(cmm.signed_sums(&c, &mut sums).is_ok(), valid && b == m);
                }
                Op::Sums(a, b) => {
                    let mut sums = vec![0u32; b];
                    prop_assert_eq!(cmm.sums(&bools(a, 3)[..], &mut sums).is_ok(), a == n && b == m);
                }
                Op::Set(i, j, v) => {
                    prop_assert_eq!(cmm.set(i, j, v).is_ok(), i < n && j < m);
                    prop_assert_eq!(cmm.get(i, j).is_some(), i < n && j < m);
                }
                Op::Merge(a, b) => {
                    if let Ok(other) = Cmm::new(a, b) {
                        prop_assert_eq!(cmm.merge(&other).is_ok(), (a, b) == (n, m));
                    }
                }
                Op::FromWords(a, b, w) => {
                    let r = CmmView::from_words(a, b, &w);
                    if let Ok(v) = r {
                        prop_assert_eq!(v.as_words(), &w[..]);
                        prop_assert!(v.to_string().len() >= a * b);
                    } else {
                        let e = r.unwrap_err();
                        prop_assert!(matches!(e.kind(), ErrorKind::EmptyShape | ErrorKind::Other | ErrorKind::Capacity));
                    }
                }
            }
        }
        let _ = cmm.to_string();
        prop_assert_eq!(cmm.associations().count(), cmm.count_ones());
        prop_assert!((0.0..=1.0).contains(&cmm.density()));
    }
}
