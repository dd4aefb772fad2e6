//! Recall: the [`Threshold`]s, the integer and signed sums, and the recall paths (the
//! Willshaw AND, a fixed θ and signed seek/flee on bit-sliced counters, L-max by histogram
//! or binary search), all on the stack.

use super::CmmBase;
use super::active::{Active, for_each_nonzero};
use super::planes::{PLANE_BLOCK_WORDS, Planes, planes_for};
use crate::error::CmmError;
use crate::pattern::{Pattern, PatternMut, for_each_one, word_mask};
use crate::storage::Storage;

/// Output words per block in the Willshaw AND (a 128-byte stack buffer).
pub(super) const AND_BLOCK_WORDS: usize = 16;
/// Output words per block when sums are needed (256 outputs, a 1 KiB stack buffer).
const SUM_BLOCK_WORDS: usize = 4;
const SUM_BLOCK: usize = SUM_BLOCK_WORDS * 64;

/// How the integer sums of a recall become a binary output.
///
/// The sum of output `j` is the number of active cue inputs associated with `j`. An output
/// with sum `0` is never recalled, whatever the threshold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Threshold {
    /// Willshaw: θ = the number of active cue bits, i.e. an output is recalled when every
    /// active input is associated with it. Computed as the AND of the active rows (no sums).
    #[default]
    Willshaw,
    /// A fixed θ: an output is recalled when its sum ≥ θ (θ = 0 acts as θ = 1).
    Fixed(u32),
    /// L-max: the outputs with the L largest sums, ties kept (so possibly more than L);
    /// never an output with sum 0, so fewer than L when fewer than L sums are positive.
    /// `LMax(0)` recalls nothing.
    LMax(usize),
}

impl<S: Storage> CmmBase<S> {
    /// The integer sums of a binary cue: `sums[j]` = number of active inputs associated with
    /// output `j`. Returns the number of active inputs.
    ///
    /// # Errors
    /// [`CmmError::InputLength`], or [`CmmError::BufferLength`] if `sums.len() != outputs`.
    pub fn sums<P: Pattern + ?Sized>(&self, input: &P, sums: &mut [u32]) -> Result<u32, CmmError> {
        self.check_input(input)?;
        if sums.len() != self.outputs {
            return Err(CmmError::BufferLength {
                expected: self.outputs,
                found: sums.len(),
            });
        }
        sums.fill(0);
        let mut k = 0u32;
        for_each_one(input, self.inputs, |i| {
            k += 1;
            add_row_bits(self.row_words(i), sums, 1u32, u32::wrapping_add);
        });
        Ok(k)
    }

    /// The signed sums of a signed cue ({−1, 0, +1} per input): `sums[j]` = Σᵢ cueᵢ·Mᵢⱼ.
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::InvalidCue`], [`CmmError::BufferLength`].
    pub fn signed_sums(&self, cue: &[i8], sums: &mut [i32]) -> Result<(), CmmError> {
        self.check_cue(cue)?;
        if sums.len() != self.outputs {
            return Err(CmmError::BufferLength {
                expected: self.outputs,
                found: sums.len(),
            });
        }
        sums.fill(0);
        for (i, &c) in cue.iter().enumerate() {
            if c != 0 {
                add_row_bits(self.row_words(i), sums, i32::from(c), i32::wrapping_add);
            }
        }
        Ok(())
    }

    /// Recalls from a binary cue under `threshold` into `out`; returns the number of outputs
    /// recalled. A cue with no active input recalls nothing. Needs no buffer and no heap:
    ///
    /// * Willshaw is the AND of the active rows (straight into `out` when it is a word pattern);
    /// * a fixed θ counts with bit-sliced counters, 128 outputs at a time on the stack;
    /// * L-max takes one pass of integer sums for a histogram (exact while sums are below 64,
    ///   else a binary search over θ with more passes), then the fixed-θ path.
    ///
    /// Word patterns (`[u64]`) are the fastest; `[bool]` and `BitSlice` are packed on the fly.
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::OutputLength`].
    pub fn recall_with<P, O>(
        &self,
        input: &P,
        threshold: Threshold,
        out: &mut O,
    ) -> Result<usize, CmmError>
    where
        P: Pattern + ?Sized,
        O: PatternMut + ?Sized,
    {
        self.check_input(input)?;
        self.check_output(out)?;
        match threshold {
            Threshold::Willshaw => Ok(self.willshaw(input, out)),
            Threshold::Fixed(theta) => Ok(self.fixed(input, theta.max(1), out)),
            Threshold::LMax(l) => Ok(self.lmax(input, l, out)),
        }
    }

    /// Recalls from a signed cue ({−1, 0, +1} per input): outputs with signed sum ≥ +θ go to
    /// `seek`, those with sum ≤ −θ to `flee` (θ = 0 acts as θ = 1). Returns the number of
    /// (seek, flee) outputs. Opposite associations to one output cancel.
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::InvalidCue`], [`CmmError::OutputLength`].
    pub fn recall_seek_flee<O1, O2>(
        &self,
        cue: &[i8],
        theta: u32,
        seek: &mut O1,
        flee: &mut O2,
    ) -> Result<(usize, usize), CmmError>
    where
        O1: PatternMut + ?Sized,
        O2: PatternMut + ?Sized,
    {
        self.check_cue(cue)?;
        self.check_output(seek)?;
        self.check_output(flee)?;
        let (mut ns, mut nf) = (0, 0);
        self.signed(cue, theta.max(1), |w, s, f| {
            ns += s.count_ones() as usize;
            nf += f.count_ones() as usize;
            seek.set_word(w, self.outputs, s);
            flee.set_word(w, self.outputs, f);
        });
        Ok((ns, nf))
    }

    /// Signed recall written as one value per output: `+1` seek, `-1` flee, `0` neither
    /// (see [`recall_seek_flee`](Self::recall_seek_flee)).
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::InvalidCue`], [`CmmError::OutputLength`].
    pub fn recall_signed_into(
        &self,
        cue: &[i8],
        theta: u32,
        out: &mut [i8],
    ) -> Result<(), CmmError> {
        self.check_cue(cue)?;
        if out.len() != self.outputs {
            return Err(CmmError::OutputLength {
                expected: self.outputs,
                found: out.len(),
            });
        }
        self.signed(cue, theta.max(1), |w, seek, flee| {
            let start = w * 64;
            let end = (start + 64).min(out.len());
            if let Some(chunk) = out.get_mut(start..end) {
                if seek | flee == 0 {
                    chunk.fill(0);
                } else {
                    for (b, o) in chunk.iter_mut().enumerate() {
                        *o = ((seek >> b) & 1) as i8 - ((flee >> b) & 1) as i8;
                    }
                }
            }
        });
        Ok(())
    }

    /// At most 64 inputs and 64 outputs: one word per row and sums that fit a byte.
    #[inline]
    fn is_small(&self) -> bool {
        self.inputs <= 64 && self.outputs <= 64
    }

    /// Set bits in row `i`.
    #[inline]
    fn row_ones(&self, i: usize) -> usize {
        self.row_words(i)
            .iter()
            .map(|x| x.count_ones() as usize)
            .sum()
    }

    fn willshaw<P, O>(&self, input: &P, out: &mut O) -> usize
    where
        P: Pattern + ?Sized,
        O: PatternMut + ?Sized,
    {
        if let Some(ow) = out.as_words_mut() {
            ow.fill(!0);
            let mut any = false;
            for_each_one(input, self.inputs, |i| {
                any = true;
                for (o, &r) in ow.iter_mut().zip(self.row_words(i)) {
                    *o &= r;
                }
            });
            if !any {
                ow.fill(0);
            }
            return ow.iter().map(|x| x.count_ones() as usize).sum();
        }
        let mut active = Active::new();
        active.fill_binary(input, self.inputs);
        let mut n = 0;
        let mut w0 = 0;
        while w0 < self.wpr {
            let bw = AND_BLOCK_WORDS.min(self.wpr - w0);
            let mut buf = [!0u64; AND_BLOCK_WORDS];
            let mut any = false;
            active.for_each_binary(input, self.inputs, |i| {
                any = true;
                let row = self.row_words(i).get(w0..w0 + bw).unwrap_or(&[]);
                for (o, &r) in buf.iter_mut().zip(row) {
                    *o &= r;
                }
            });
            for (k, &x) in buf.iter().take(bw).enumerate() {
                let x = if any { x } else { 0 };
                n += x.count_ones() as usize;
                out.set_word(w0 + k, self.outputs, x);
            }
            w0 += bw;
        }
        n
    }

    /// Calls `f(first_word, sums)` for each block of up to 256 outputs with the binary sums.
    /// Returns the largest sum seen.
    pub(super) fn binary_sum_blocks<P: Pattern + ?Sized>(
        &self,
        input: &P,
        mut f: impl FnMut(usize, &[u32]),
    ) -> u32 {
        let mut active = Active::new();
        active.fill_binary(input, self.inputs);
        let mut max = 0;
        let mut w0 = 0;
        while w0 < self.wpr {
            let bw = SUM_BLOCK_WORDS.min(self.wpr - w0);
            let mut sums = [0u32; SUM_BLOCK];
            active.for_each_binary(input, self.inputs, |i| {
                let row = self.row_words(i).get(w0..w0 + bw).unwrap_or(&[]);
                add_row_bits(row, &mut sums, 1u32, u32::wrapping_add);
            });
            let width = (self.outputs - w0 * 64).min(SUM_BLOCK);
            let block = sums.get(..width).unwrap_or(&[]);
            max = block.iter().copied().fold(max, u32::max);
            f(w0, block);
            w0 += bw;
        }
        max
    }

    /// As [`binary_sum_blocks`](Self::binary_sum_blocks), for a checked signed cue.
    pub(super) fn signed_sum_blocks(&self, cue: &[i8], mut f: impl FnMut(usize, &[i32])) {
        let mut w0 = 0;
        while w0 < self.wpr {
            let bw = SUM_BLOCK_WORDS.min(self.wpr - w0);
            let mut sums = [0i32; SUM_BLOCK];
            for (i, &c) in cue.iter().enumerate() {
                if c != 0 {
                    let row = self.row_words(i).get(w0..w0 + bw).unwrap_or(&[]);
                    add_row_bits(row, &mut sums, i32::from(c), i32::wrapping_add);
                }
            }
            let width = (self.outputs - w0 * 64).min(SUM_BLOCK);
            f(w0, sums.get(..width).unwrap_or(&[]));
            w0 += bw;
        }
    }

    /// Fixed threshold `theta ≥ 1` with bit-sliced counters: per block of 128 outputs, each
    /// active row is added into the counters' bit planes (a ripple-carry increment, amortized
    /// two word operations per row word), then `count − θ` is formed bit-serially and its sign
    /// plane gives the outputs below θ. No per-output work at all.
    pub(super) fn fixed<P, O>(&self, input: &P, theta: u32, out: &mut O) -> usize
    where
        P: Pattern + ?Sized,
        O: PatternMut + ?Sized,
    {
        if self.is_small() && {
            let mut work = 0;
            for_each_one(input, self.inputs, |i| work += self.row_ones(i));
            work <= SMALL_WORK
        } {
            // A few set bits in a memory up to 64 × 64 (CogSis' 2 × 3): byte sums beat
            // setting up bit planes.
            let mut sums = [0u8; 64];
            for_each_one(input, self.inputs, |i| {
                add_row_bits(self.row_words(i), &mut sums, 1u8, u8::wrapping_add);
            });
            let t = u8::try_from(theta).unwrap_or(u8::MAX);
            let bits = sums
                .iter()
                .take(self.outputs)
                .enumerate()
                .fold(0u64, |acc, (j, &s)| {
                    acc | (u64::from(theta <= 64 && s >= t) << j)
                });
            out.set_word(0, self.outputs, bits);
            return bits.count_ones() as usize;
        }
        let mut active = Active::new();
        active.fill_binary(input, self.inputs);
        if theta as usize > active.count {
            // No sum can reach θ (and −θ might not fit the planes).
            for w in 0..self.wpr {
                out.set_word(w, self.outputs, 0);
            }
            return 0;
        }
        let Some(used) = planes_for(active.count) else {
            let mut n = 0;
            self.binary_sum_blocks(input, |w0, sums| {
                n += write_block(out, w0, self.outputs, sums, |s| s >= theta);
            });
            return n;
        };
        let mut planes = Planes::new(used);
        let mut n = 0;
        let mut w0 = 0;
        while w0 < self.wpr {
            let bw = PLANE_BLOCK_WORDS.min(self.wpr - w0);
            planes.zero();
            active.for_each_binary(input, self.inputs, |i| {
                planes.inc(self.row_words(i).get(w0..w0 + bw).unwrap_or(&[]));
            });
            let below = planes.negative_after_add(-i64::from(theta));
            for (k, &x) in below.iter().take(bw).enumerate() {
                let bits = !x & word_mask(w0 + k, self.outputs);
                n += bits.count_ones() as usize;
                out.set_word(w0 + k, self.outputs, bits);
            }
            w0 += bw;
        }
        n
    }

    /// Signed recall with bit-sliced two's-complement counters; calls `f(word, seek, flee)`
    /// for every output word. `theta ≥ 1`.
    pub(super) fn signed(&self, cue: &[i8], theta: u32, mut f: impl FnMut(usize, u64, u64)) {
        if self.is_small() && {
            let mut work = 0;
            for_each_nonzero(cue, |i, _| work += self.row_ones(i));
            work <= SMALL_WORK
        } {
            let mut sums = [0i8; 64];
            for (i, &c) in cue.iter().enumerate() {
                if c != 0 {
                    add_row_bits(self.row_words(i), &mut sums, c, i8::wrapping_add);
                }
            }
            let t = i64::from(theta);
            let (mut seek, mut flee) = (0u64, 0u64);
            for (j, &s) in sums.iter().take(self.outputs).enumerate() {
                seek |= u64::from(i64::from(s) >= t) << j;
                flee |= u64::from(i64::from(s) <= -t) << j;
            }
            f(0, seek, flee);
            return;
        }
        let active = Active::signed(cue);
        if theta as usize > active.count {
            // |sum| ≤ active inputs < θ: neither seek nor flee anywhere.
            for w in 0..self.wpr {
                f(w, 0, 0);
            }
            return;
        }
        let Some(used) = planes_for(active.count) else {
            let theta = i64::from(theta);
            self.signed_sum_blocks(cue, |w0, sums| {
                for (k, chunk) in sums.chunks(64).enumerate() {
                    let (mut seek, mut flee) = (0u64, 0u64);
                    for (b, &s) in chunk.iter().enumerate() {
                        seek |= u64::from(i64::from(s) >= theta) << b;
                        flee |= u64::from(i64::from(s) <= -theta) << b;
                    }
                    f(w0 + k, seek, flee);
                }
            });
            return;
        };
        let t = i64::from(theta);
        // Two increment-only counters (a mixed-sign ripple would carry through every plane).
        let mut pos = Planes::new(used);
        let mut neg = Planes::new(used);
        let mut w0 = 0;
        while w0 < self.wpr {
            let bw = PLANE_BLOCK_WORDS.min(self.wpr - w0);
            pos.zero();
            neg.zero();
            active.for_each_signed(cue, |i, c| {
                let row = self.row_words(i).get(w0..w0 + bw).unwrap_or(&[]);
                if c > 0 {
                    pos.inc(row);
                } else {
                    neg.inc(row);
                }
            });
            pos.sub_assign(&neg); // s = pos − neg
            // seek: s − θ ≥ 0; flee: s ≤ −θ ⇔ s + θ − 1 < 0.
            let below = pos.negative_after_add(-t);
            let flee = pos.negative_after_add(t - 1);
            for (k, (&b, &fl)) in below.iter().zip(&flee).take(bw).enumerate() {
                let mask = word_mask(w0 + k, self.outputs);
                f(w0 + k, !b & mask, fl & mask);
            }
            w0 += bw;
        }
    }

    fn lmax<P, O>(&self, input: &P, l: usize, out: &mut O) -> usize
    where
        P: Pattern + ?Sized,
        O: PatternMut + ?Sized,
    {
        if l == 0 {
            return self.fixed(input, u32::MAX, out);
        }
        // One pass: a histogram of the sums (exact while they stay below HIST).
        const HIST: usize = 64;
        let mut hist = [0usize; HIST];
        let max = self.binary_sum_blocks(input, |_, sums| {
            // Zero sums (most of them) are skipped: hist[0] is never read.
            for &s in sums.iter().filter(|&&s| s > 0) {
                if let Some(h) = hist.get_mut((s as usize).min(HIST - 1)) {
                    *h += 1;
                }
            }
        });
        if (max as usize) < HIST {
            // Largest t ≥ 1 with #(sum ≥ t) ≥ l, else t = 1 (all positive sums).
            let mut above = 0;
            let mut theta = 1;
            for t in (1..=max as usize).rev() {
                above += hist.get(t).copied().unwrap_or(0);
                if above >= l {
                    theta = t;
                    break;
                }
            }
            // max = 0 (all sums zero): θ = 1 recalls nothing.
            return self.fixed(input, theta as u32, out);
        }
        let count_at = |t: u32| {
            let mut c = 0usize;
            let max = self.binary_sum_blocks(input, |_, sums| {
                c += sums.iter().filter(|&&s| s >= t).count();
            });
            (c, max)
        };
        let (positive, max) = count_at(1);
        // (l = 0 returned above.)
        let theta = if positive == 0 {
            u32::MAX // nothing is recalled
        } else if positive <= l {
            1
        } else {
            // Largest t in [1, max] with count(sum ≥ t) ≥ l; count is non-increasing in t.
            let (mut lo, mut hi) = (1u32, max);
            while lo < hi {
                let mid = lo + (hi - lo).div_ceil(2);
                if count_at(mid).0 >= l {
                    lo = mid;
                } else {
                    hi = mid - 1;
                }
            }
            lo
        };
        self.fixed(input, theta, out)
    }
}

/// Most set bits (over the active rows) for which a small memory uses per-bit byte sums
/// instead of bit-sliced counters.
const SMALL_WORK: usize = 64;

/// Adds `step` to `sums[64 w + b]` for every set bit `b` of word `w` of `row`.
#[inline]
fn add_row_bits<T: Copy>(row: &[u64], sums: &mut [T], step: T, add: fn(T, T) -> T) {
    for (w, &x) in row.iter().enumerate() {
        let mut x = x;
        let base = w * 64;
        while x != 0 {
            if let Some(s) = sums.get_mut(base + x.trailing_zeros() as usize) {
                *s = add(*s, step);
            }
            x &= x - 1;
        }
    }
}

/// Writes the block of outputs starting at word `w0` from `sums` through `keep`; returns the
/// number of outputs kept.
#[inline]
pub(super) fn write_block<T: Copy, O: PatternMut + ?Sized>(
    out: &mut O,
    w0: usize,
    len: usize,
    sums: &[T],
    keep: impl Fn(T) -> bool,
) -> usize {
    let mut n = 0;
    for (k, chunk) in sums.chunks(64).enumerate() {
        let bits = chunk
            .iter()
            .enumerate()
            .fold(0u64, |acc, (b, &s)| acc | (u64::from(keep(s)) << b));
        n += bits.count_ones() as usize;
        out.set_word(w0 + k, len, bits);
    }
    n
}
