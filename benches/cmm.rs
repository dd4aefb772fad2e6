//! Criterion benches of the binary CMM (`cogsis-cmm`): train and recall for 2×3, 64×64,
//! 1024×1024 and 4096×4096 with 16 active cue bits, for every threshold, beside naive
//! per-bit baselines measured in the same run. Target: Willshaw recall at
//! 4096×4096 with 16 active inputs ≤ 1 µs.
//!
//! Run: `cargo bench -p cogsis-benches --bench cmm` (add `-- --warm-up-time 1
//! --measurement-time 3` for a quick pass, or a filter such as `-- 4096`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::hint::black_box;

use cogsis_cmm::bitvec::prelude::*;
use cogsis_cmm::{Cmm, InternalImage, Threshold};
use criterion::{Criterion, criterion_group, criterion_main};
use rand_pcg::Pcg64Mcg;
use rand_pcg::rand_core::{Rng, SeedableRng};

/// Active bits per cue and per stored output.
const ACTIVE: usize = 16;

/// (inputs, outputs, stored random pairs): the loads give densities of roughly 50 %, 40 %,
/// 11 % and 3 %, a working memory rather than an empty one.
const SIZES: [(usize, usize, usize); 4] = [
    (2, 3, 1),
    (64, 64, 8),
    (1024, 1024, 500),
    (4096, 4096, 2000),
];

fn fixed_weight(rng: &mut Pcg64Mcg, len: usize, k: usize) -> BitVec<u64, Lsb0> {
    let mut p = bitvec![u64, Lsb0; 0; len];
    let k = k.min(len);
    while p.count_ones() < k {
        let i = (rng.next_u64() % len as u64) as usize;
        p.set(i, true);
    }
    p
}

/// The baseline a first implementation would write: one `bool` per weight.
struct NaiveCmm {
    rows: Vec<Vec<bool>>,
}

impl NaiveCmm {
    fn train(&mut self, input: &[bool], output: &[bool]) {
        for (row, &on) in self.rows.iter_mut().zip(input) {
            if on {
                for (w, &o) in row.iter_mut().zip(output) {
                    *w |= o;
                }
            }
        }
    }

    /// Willshaw by per-bit sums over the active rows.
    fn recall_willshaw(&self, input: &[bool], sums: &mut [u32], out: &mut [bool]) {
        sums.fill(0);
        let mut k = 0;
        for (row, &on) in self.rows.iter().zip(input) {
            if on {
                k += 1;
                for (s, &w) in sums.iter_mut().zip(row) {
                    *s += u32::from(w);
                }
            }
        }
        for (o, &s) in out.iter_mut().zip(sums.iter()) {
            *o = k > 0 && s == k;
        }
    }
}

/// The same memory in one bitvec, used bit by bit (`BitSlice` indexing) and through
/// bitvec's own bulk `&=`.
struct BitvecCmm {
    bits: BitVec<u64, Lsb0>,
    outputs: usize,
}

impl BitvecCmm {
    fn recall_per_bit(&self, active: &[usize], out: &mut BitSlice<u64, Lsb0>) {
        for j in 0..self.outputs {
            let all = active.iter().all(|&i| self.bits[i * self.outputs + j]);
            out.set(j, !active.is_empty() && all);
        }
    }

    fn recall_bulk_and(&self, active: &[usize], out: &mut BitSlice<u64, Lsb0>) {
        out.fill(true);
        for &i in active {
            *out &= &self.bits[i * self.outputs..(i + 1) * self.outputs];
        }
    }
}

struct Fixture {
    cmm: Cmm,
    naive: NaiveCmm,
    bitvec: BitvecCmm,
    cue: BitVec<u64, Lsb0>,
    cue_bools: Vec<bool>,
    cue_active: Vec<usize>,
    signed: Vec<i8>,
    pair_out: BitVec<u64, Lsb0>,
    pair_out_bools: Vec<bool>,
}

fn fixture(n: usize, m: usize, pairs: usize) -> Fixture {
    let mut rng = Pcg64Mcg::seed_from_u64(0xC0_65_15);
    let mut cmm = Cmm::new(n, m).unwrap();
    let mut naive = NaiveCmm {
        rows: vec![vec![false; m]; n],
    };
    let mut first = None;
    for _ in 0..pairs {
        let i = fixed_weight(&mut rng, n, ACTIVE);
        let o = fixed_weight(&mut rng, m, ACTIVE);
        cmm.train(i.as_raw_slice(), o.as_raw_slice()).unwrap();
        let (ib, ob): (Vec<bool>, Vec<bool>) =
            (i.iter().by_vals().collect(), o.iter().by_vals().collect());
        naive.train(&ib, &ob);
        first.get_or_insert((i, o));
    }
    let (cue, pair_out) = first.unwrap();
    let mut bits = bitvec![u64, Lsb0; 0; n * m];
    for (i, j) in cmm.associations() {
        bits.set(i * m + j, true);
    }
    // Signed cue: the stored cue with every other active input avoided (−1).
    let signed: Vec<i8> = (0..n)
        .map(|i| {
            if cue[i] {
                if cue[..i].count_ones() % 2 == 0 {
                    1
                } else {
                    -1
                }
            } else {
                0
            }
        })
        .collect();
    Fixture {
        naive,
        bitvec: BitvecCmm { bits, outputs: m },
        cue_bools: cue.iter().by_vals().collect(),
        cue_active: cue.iter_ones().collect(),
        cue,
        signed,
        pair_out_bools: pair_out.iter().by_vals().collect(),
        pair_out,
        cmm,
    }
}

fn bench_cmm(c: &mut Criterion) {
    for (n, m, pairs) in SIZES {
        let f = fixture(n, m, pairs);
        let id = format!("{n}x{m}");
        let wpr = m.div_ceil(64);

        let mut g = c.benchmark_group(format!("cmm_train/{id}"));
        let mut cmm = f.cmm.clone();
        g.bench_function("words", |b| {
            b.iter(|| {
                cmm.train(
                    black_box(f.cue.as_raw_slice()),
                    black_box(f.pair_out.as_raw_slice()),
                )
                .unwrap()
            });
        });
        g.bench_function("bitslice", |b| {
            b.iter(|| {
                cmm.train(
                    black_box(f.cue.as_bitslice()),
                    black_box(f.pair_out.as_bitslice()),
                )
                .unwrap()
            });
        });
        g.bench_function("bools", |b| {
            b.iter(|| {
                cmm.train(
                    black_box(&f.cue_bools[..]),
                    black_box(&f.pair_out_bools[..]),
                )
                .unwrap()
            });
        });
        let mut naive = NaiveCmm {
            rows: f.naive.rows.clone(),
        };
        g.bench_function("naive_vec_vec_bool", |b| {
            b.iter(|| naive.train(black_box(&f.cue_bools), black_box(&f.pair_out_bools)));
        });
        drop(naive);
        g.finish();

        let mut g = c.benchmark_group(format!("cmm_recall/{id}"));
        let mut words = vec![0u64; wpr];
        let mut bits = bitvec![u64, Lsb0; 0; m];
        let mut bools = vec![false; m];
        let mut signed_out = vec![0i8; m];
        let mut flee = vec![0u64; wpr];
        let mut sums = vec![0u32; m];
        for (name, t) in [
            ("willshaw_words", Threshold::Willshaw),
            (
                "fixed8_words",
                Threshold::Fixed(8.min(f.cue_active.len() as u32)),
            ),
            ("lmax16_words", Threshold::LMax(ACTIVE)),
        ] {
            g.bench_function(name, |b| {
                b.iter(|| {
                    f.cmm
                        .recall_with(
                            black_box(f.cue.as_raw_slice()),
                            t,
                            black_box(&mut words[..]),
                        )
                        .unwrap()
                });
            });
        }
        g.bench_function("willshaw_bitslice", |b| {
            b.iter(|| {
                f.cmm
                    .recall_with(
                        black_box(f.cue.as_bitslice()),
                        Threshold::Willshaw,
                        black_box(bits.as_mut_bitslice()),
                    )
                    .unwrap()
            });
        });
        g.bench_function("willshaw_bools_trait", |b| {
            b.iter(|| {
                f.cmm
                    .recall(black_box(&f.cue_bools), black_box(&mut bools))
                    .unwrap()
            });
        });
        g.bench_function("signed_seek_flee_words", |b| {
            b.iter(|| {
                f.cmm
                    .recall_seek_flee(
                        black_box(&f.signed),
                        1,
                        black_box(&mut words[..]),
                        black_box(&mut flee[..]),
                    )
                    .unwrap()
            });
        });
        g.bench_function("signed_i8_trait", |b| {
            b.iter(|| {
                f.cmm
                    .recall_signed(black_box(&f.signed), black_box(&mut signed_out))
                    .unwrap()
            });
        });
        g.bench_function("baseline_naive_vec_vec_bool", |b| {
            b.iter(|| {
                f.naive
                    .recall_willshaw(black_box(&f.cue_bools), &mut sums, black_box(&mut bools))
            });
        });
        g.bench_function("baseline_bitvec_per_bit", |b| {
            b.iter(|| {
                f.bitvec
                    .recall_per_bit(black_box(&f.cue_active), black_box(bits.as_mut_bitslice()))
            });
        });
        g.bench_function("baseline_bitvec_bulk_and", |b| {
            b.iter(|| {
                f.bitvec
                    .recall_bulk_and(black_box(&f.cue_active), black_box(bits.as_mut_bitslice()))
            });
        });
        g.finish();

        // All paths agree (checked once, outside the timings).
        f.cmm
            .recall_with(f.cue.as_raw_slice(), Threshold::Willshaw, &mut words[..])
            .unwrap();
        f.bitvec
            .recall_bulk_and(&f.cue_active, bits.as_mut_bitslice());
        assert_eq!(bits.as_raw_slice(), &words[..]);
        f.naive.recall_willshaw(&f.cue_bools, &mut sums, &mut bools);
        assert_eq!(bools.iter().by_val_collect(), bits);
    }
}

trait ByValCollect {
    fn by_val_collect(self) -> BitVec<u64, Lsb0>;
}

impl<'a, I: Iterator<Item = &'a bool>> ByValCollect for I {
    fn by_val_collect(self) -> BitVec<u64, Lsb0> {
        self.copied().collect()
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2))
        .sample_size(40);
    targets = bench_cmm
}
criterion_main!(benches);
