//! The binary Correlation Matrix Memory: [`CmmBase`] and its storages.

use core::fmt;

use bitvec::order::Lsb0;
use bitvec::slice::BitSlice;

use crate::error::CmmError;
use crate::pattern::{Pattern, PatternMut, for_each_one, word_mask};
use crate::storage::Storage;

use active::{Active, for_each_nonzero};
use planes::{PLANE_BLOCK_WORDS, Planes, planes_for};

#[cfg(feature = "alloc")]
pub use heap::{Cmm, MAX_HEAP_WORDS};

/// Output words per block in the Willshaw AND (a 128-byte stack buffer).
const AND_BLOCK_WORDS: usize = 16;
/// Output words per block when sums are needed (256 outputs, a 1 KiB stack buffer).
const SUM_BLOCK_WORDS: usize = 4;
const SUM_BLOCK: usize = SUM_BLOCK_WORDS * 64;

/// Words needed by an `inputs × outputs` memory: `inputs × ⌈outputs / 64⌉`
/// (`usize::MAX` if that overflows). Use it to size a [`FixedCmm`]:
///
/// ```
/// use cogsis_cmm::{FixedCmm, words_for};
/// let m = FixedCmm::<{ words_for(2, 3) }>::new(2, 3)?;
/// assert_eq!(m.capacity_words(), 2);
/// # Ok::<(), cogsis_cmm::CmmError>(())
/// ```
#[must_use]
pub const fn words_for(inputs: usize, outputs: usize) -> usize {
    match inputs.checked_mul(outputs.div_ceil(64)) {
        Some(w) => w,
        None => usize::MAX,
    }
}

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

/// A binary Correlation Matrix Memory of `inputs × outputs` bits over any [`Storage`].
///
/// Weights are bits, row-major: input row `i` is `⌈outputs / 64⌉` `u64` words, output `j` is
/// bit `j % 64` of word `j / 64`. Padding bits past the last output are always zero. Use it
/// through its aliases:
///
/// * [`FixedCmm<W>`]: no heap, `W` words of capacity, any shape with
///   [`words_for`]`(inputs, outputs) ≤ W` chosen at run time;
/// * [`Cmm`] (feature `alloc`): run-time sized, `Vec`-backed;
/// * [`CmmView`] / [`CmmViewMut`]: borrowed, so functions need not be generic over capacity
///   ([`as_view`](CmmBase::as_view), [`as_view_mut`](CmmBase::as_view_mut)).
///
/// All methods exist once, here, for every storage. None allocates or panics; bad input returns
/// a [`CmmError`].
#[derive(Clone, Copy)]
pub struct CmmBase<S> {
    inputs: usize,
    outputs: usize,
    wpr: usize,
    words: S,
}

/// A no-heap memory holding up to `W` words (see [`words_for`]); usable on a microcontroller.
///
/// `FixedCmm<W>` is [`CmmBase`] over an inline `[u64; W]`, so its methods are listed on
/// [`CmmBase`]'s page (they exist once, for every storage). What it can do:
///
/// | to | call |
/// |---|---|
/// | make one (`inputs × ⌈outputs / 64⌉ ≤ W` words) | [`FixedCmm::new`](CmmBase::new), [`FixedCmm::from_memory`](CmmBase::from_memory) |
/// | learn an association (one-shot, `M \|= outer(input, output)`) | [`InternalImage::learn`](crate::InternalImage::learn), [`train`](CmmBase::train) (any [`Pattern`](crate::Pattern)) |
/// | forget an association (`M &= !outer(input, output)`) | [`InternalImage::forget`](crate::InternalImage::forget), [`untrain`](CmmBase::untrain) (any [`Pattern`](crate::Pattern)) |
/// | recall with the Willshaw threshold | [`InternalImage::recall`](crate::InternalImage::recall) |
/// | recall with a chosen [`Threshold`] (Willshaw, fixed θ, L-max) | [`recall_with`](CmmBase::recall_with) |
/// | signed recall (+1 approach, −1 avoid; seek/flee per cue) | [`InternalImage::recall_signed`](crate::InternalImage::recall_signed), [`recall_seek_flee`](CmmBase::recall_seek_flee), [`recall_signed_into`](CmmBase::recall_signed_into) |
/// | raw sums | [`sums`](CmmBase::sums), [`signed_sums`](CmmBase::signed_sums) |
/// | read or change bits | [`get`](CmmBase::get), [`set`](CmmBase::set), [`row`](CmmBase::row), [`row_bits`](CmmBase::row_bits), [`clear`](CmmBase::clear), [`merge`](CmmBase::merge) |
/// | inspect | [`shape`](CmmBase::shape), [`count_ones`](CmmBase::count_ones), [`density`](CmmBase::density), [`associations`](CmmBase::associations), `Display` (a 0/1 matrix) |
/// | hand it to code not generic over `W` | [`as_view`](CmmBase::as_view), [`as_view_mut`](CmmBase::as_view_mut) |
///
/// ```
/// use cogsis_cmm::{words_for, FixedCmm, InternalImage};
///
/// // 3 needs × 4 cues in the smallest inline storage that holds them.
/// let mut ii = FixedCmm::<{ words_for(3, 4) }>::new(3, 4)?;
/// ii.learn(&[false, true, false], &[false, false, true, false])?;
/// let mut cue = [false; 4];
/// ii.recall(&[false, true, false], &mut cue)?;
/// assert_eq!(cue, [false, false, true, false]);
/// assert_eq!((ii.shape(), ii.count_ones()), ((3, 4), 1));
/// # Ok::<(), cogsis_cmm::CmmError>(())
/// ```
pub type FixedCmm<const W: usize> = CmmBase<[u64; W]>;
/// A borrowed, read-only memory: recall without being generic over the storage.
pub type CmmView<'a> = CmmBase<&'a [u64]>;
/// A borrowed, writable memory: train without being generic over the storage.
pub type CmmViewMut<'a> = CmmBase<&'a mut [u64]>;

/// Checks a shape and returns (words per row, words needed).
fn shape_words(inputs: usize, outputs: usize, capacity: usize) -> Result<(usize, usize), CmmError> {
    if inputs == 0 || outputs == 0 {
        return Err(CmmError::EmptyShape { inputs, outputs });
    }
    let wpr = outputs.div_ceil(64);
    let needed = words_for(inputs, outputs);
    if needed > capacity {
        return Err(CmmError::Capacity {
            inputs,
            outputs,
            needed_words: needed,
            capacity_words: capacity,
        });
    }
    Ok((wpr, needed))
}

/// Checks raw words against a shape: count and padding bits.
fn check_words(inputs: usize, outputs: usize, wpr: usize, words: &[u64]) -> Result<(), CmmError> {
    let expected = inputs.saturating_mul(wpr);
    if words.len() != expected {
        return Err(CmmError::BadWords {
            expected_words: expected,
            found_words: words.len(),
            stray_bits_row: None,
        });
    }
    let last = wpr - 1;
    let mask = word_mask(last, outputs);
    for (row, r) in words.chunks_exact(wpr).enumerate() {
        if r.get(last).is_some_and(|&x| x & !mask != 0) {
            return Err(CmmError::BadWords {
                expected_words: expected,
                found_words: words.len(),
                stray_bits_row: Some(row),
            });
        }
    }
    Ok(())
}

impl<const W: usize> CmmBase<[u64; W]> {
    /// An empty `inputs × outputs` memory in `W` words of fixed storage.
    ///
    /// # Errors
    /// [`CmmError::EmptyShape`] if a side is zero; [`CmmError::Capacity`] if
    /// [`words_for`]`(inputs, outputs) > W`.
    pub fn new(inputs: usize, outputs: usize) -> Result<Self, CmmError> {
        let (wpr, _) = shape_words(inputs, outputs, W)?;
        Ok(Self {
            inputs,
            outputs,
            wpr,
            words: [0; W],
        })
    }

    /// A copy of any memory into fixed storage.
    ///
    /// # Errors
    /// [`CmmError::Capacity`] if the memory does not fit in `W` words.
    pub fn from_memory<T: Storage>(other: &CmmBase<T>) -> Result<Self, CmmError> {
        let mut m = Self::new(other.inputs, other.outputs)?;
        m.merge(other)?;
        Ok(m)
    }
}

impl<'a> CmmBase<&'a [u64]> {
    /// A read-only memory over raw words in this crate's layout (e.g. from
    /// [`as_words`](CmmBase::as_words) of another memory).
    ///
    /// # Errors
    /// [`CmmError::EmptyShape`]; [`CmmError::BadWords`] if `words.len()` is not
    /// [`words_for`]`(inputs, outputs)` or a row has padding bits set.
    pub fn from_words(inputs: usize, outputs: usize, words: &'a [u64]) -> Result<Self, CmmError> {
        let (wpr, _) = shape_words(inputs, outputs, usize::MAX - 1)?;
        check_words(inputs, outputs, wpr, words)?;
        Ok(Self {
            inputs,
            outputs,
            wpr,
            words,
        })
    }
}

impl<'a> CmmBase<&'a mut [u64]> {
    /// A writable memory over raw words in this crate's layout.
    ///
    /// # Errors
    /// As [`CmmView::from_words`].
    pub fn from_words_mut(
        inputs: usize,
        outputs: usize,
        words: &'a mut [u64],
    ) -> Result<Self, CmmError> {
        let (wpr, _) = shape_words(inputs, outputs, usize::MAX - 1)?;
        check_words(inputs, outputs, wpr, words)?;
        Ok(Self {
            inputs,
            outputs,
            wpr,
            words,
        })
    }
}

impl<S: Storage> CmmBase<S> {
    /// Number of inputs (rows; needs, in CogSis).
    #[inline]
    #[must_use]
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Number of outputs (columns; cue channels, in CogSis).
    #[inline]
    #[must_use]
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// Shape as (inputs, outputs).
    #[inline]
    #[must_use]
    pub fn shape(&self) -> (usize, usize) {
        (self.inputs, self.outputs)
    }

    /// Words per input row, `⌈outputs / 64⌉`.
    #[inline]
    #[must_use]
    pub fn words_per_row(&self) -> usize {
        self.wpr
    }

    /// Words the storage holds (≥ the words in use).
    #[inline]
    #[must_use]
    pub fn capacity_words(&self) -> usize {
        self.words.words().len()
    }

    /// The words in use: `inputs` rows of [`words_per_row`](Self::words_per_row) words.
    #[inline]
    #[must_use]
    pub fn as_words(&self) -> &[u64] {
        self.used()
    }

    #[inline]
    fn used(&self) -> &[u64] {
        let n = self.inputs * self.wpr;
        self.words.words().get(..n).unwrap_or(&[])
    }

    #[inline]
    fn row_words(&self, i: usize) -> &[u64] {
        let start = i * self.wpr;
        self.words
            .words()
            .get(start..start + self.wpr)
            .unwrap_or(&[])
    }

    /// A borrowed read-only view of this memory.
    #[inline]
    #[must_use]
    pub fn as_view(&self) -> CmmView<'_> {
        CmmBase {
            inputs: self.inputs,
            outputs: self.outputs,
            wpr: self.wpr,
            words: self.used(),
        }
    }

    /// Input row `i` as words (`None` if `i ≥ inputs`). Padding bits are zero.
    #[must_use]
    pub fn row(&self, i: usize) -> Option<&[u64]> {
        if i < self.inputs {
            Some(self.row_words(i))
        } else {
            None
        }
    }

    /// Input row `i` as exactly `outputs` bits (`None` if `i ≥ inputs`).
    #[must_use]
    pub fn row_bits(&self, i: usize) -> Option<&BitSlice<u64, Lsb0>> {
        self.row(i)
            .and_then(|r| BitSlice::<u64, Lsb0>::from_slice(r).get(..self.outputs))
    }

    /// The weight between input `i` and output `j` (`None` outside the memory).
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> Option<bool> {
        if i >= self.inputs || j >= self.outputs {
            return None;
        }
        self.row_words(i)
            .get(j / 64)
            .map(|&x| (x >> (j % 64)) & 1 == 1)
    }

    /// Number of set weights (stored associations).
    #[must_use]
    pub fn count_ones(&self) -> usize {
        self.used().iter().map(|x| x.count_ones() as usize).sum()
    }

    /// Fraction of set weights, in `[0, 1]`.
    #[must_use]
    pub fn density(&self) -> f64 {
        self.count_ones() as f64 / (self.inputs as f64 * self.outputs as f64)
    }

    /// Iterates over the set weights as `(input, output)` pairs, row by row.
    pub fn associations(&self) -> Associations<'_> {
        Associations {
            words: self.used(),
            wpr: self.wpr,
            pos: 0,
            cur: self.used().first().copied().unwrap_or(0),
        }
    }

    fn check_input<P: Pattern + ?Sized>(&self, p: &P) -> Result<(), CmmError> {
        if p.fits_len(self.inputs) {
            Ok(())
        } else {
            Err(CmmError::InputLength {
                expected: self.inputs,
                found: p.reported_len(),
            })
        }
    }

    fn check_output<O: PatternMut + ?Sized>(&self, o: &O) -> Result<(), CmmError> {
        if o.fits_out_len(self.outputs) {
            Ok(())
        } else {
            Err(CmmError::OutputLength {
                expected: self.outputs,
                found: o.reported_out_len(),
            })
        }
    }

    fn check_cue(&self, cue: &[i8]) -> Result<(), CmmError> {
        if cue.len() != self.inputs {
            return Err(CmmError::InputLength {
                expected: self.inputs,
                found: cue.len(),
            });
        }
        match cue.iter().position(|&v| !(-1..=1).contains(&v)) {
            Some(index) => Err(CmmError::InvalidCue {
                index,
                value: cue[index],
            }),
            None => Ok(()),
        }
    }

    /// Whether two memories hold the same shape and weights, whatever their storages.
    #[must_use]
    pub fn same_as<T: Storage>(&self, other: &CmmBase<T>) -> bool {
        self.shape() == other.shape() && self.used() == other.used()
    }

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
        let active = Active::binary(input, self.inputs);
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
    fn binary_sum_blocks<P: Pattern + ?Sized>(
        &self,
        input: &P,
        mut f: impl FnMut(usize, &[u32]),
    ) -> u32 {
        let active = Active::binary(input, self.inputs);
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
    fn signed_sum_blocks(&self, cue: &[i8], mut f: impl FnMut(usize, &[i32])) {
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
    fn fixed<P, O>(&self, input: &P, theta: u32, out: &mut O) -> usize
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
        let active = Active::binary(input, self.inputs);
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
    fn signed(&self, cue: &[i8], theta: u32, mut f: impl FnMut(usize, u64, u64)) {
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
        let theta = if l == 0 || positive == 0 {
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
fn write_block<T: Copy, O: PatternMut + ?Sized>(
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

/// Iterator over the set weights of a memory as `(input, output)` pairs; see
/// [`CmmBase::associations`].
#[derive(Debug, Clone)]
pub struct Associations<'a> {
    words: &'a [u64],
    wpr: usize,
    pos: usize,
    cur: u64,
}

impl Iterator for Associations<'_> {
    type Item = (usize, usize);

    fn next(&mut self) -> Option<(usize, usize)> {
        loop {
            if self.cur != 0 {
                let b = self.cur.trailing_zeros() as usize;
                self.cur &= self.cur - 1;
                let (i, w) = (self.pos / self.wpr, self.pos % self.wpr);
                return Some((i, w * 64 + b));
            }
            self.pos += 1;
            self.cur = *self.words.get(self.pos)?;
        }
    }
}

impl<S: Storage, T: Storage> PartialEq<CmmBase<T>> for CmmBase<S> {
    fn eq(&self, other: &CmmBase<T>) -> bool {
        self.same_as(other)
    }
}

impl<S: Storage> Eq for CmmBase<S> {}

impl<S: Storage> fmt::Debug for CmmBase<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Cmm")
            .field("inputs", &self.inputs)
            .field("outputs", &self.outputs)
            .field("ones", &self.count_ones())
            .field("capacity_words", &self.capacity_words())
            .finish()
    }
}

/// The weights as a 0/1 matrix like the paper's figures: one input row per line, outputs
/// separated by spaces, no trailing newline (e.g. `"0 0 1\n1 0 0"`).
impl<S: Storage> fmt::Display for CmmBase<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for i in 0..self.inputs {
            if i > 0 {
                f.write_str("\n")?;
            }
            for j in 0..self.outputs {
                if j > 0 {
                    f.write_str(" ")?;
                }
                f.write_str(if self.get(i, j) == Some(true) {
                    "1"
                } else {
                    "0"
                })?;
            }
        }
        Ok(())
    }
}

#[cfg(feature = "alloc")]
mod heap;

mod active;
mod internal_image;
mod planes;
mod train;

#[cfg(test)]
#[cfg(feature = "alloc")]
mod tests;
