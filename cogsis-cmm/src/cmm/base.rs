//! The memory itself: [`CmmBase`] and its aliases ([`FixedCmm`], [`CmmView`], [`CmmViewMut`]),
//! [`words_for`], the shape and word checks, the constructors of the fixed and borrowed
//! memories, read access, [`Associations`] and the `PartialEq`, `Debug` and `Display` impls.

use core::fmt;

use bitvec::order::Lsb0;
use bitvec::slice::BitSlice;

#[cfg(doc)]
#[cfg(feature = "alloc")]
use super::Cmm;
#[cfg(doc)]
use super::Threshold;
use crate::error::CmmError;
use crate::pattern::{Pattern, PatternMut, word_mask};
use crate::storage::Storage;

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
///
// Without `alloc` the link goes to docs.rs, whose build has every feature.
#[cfg_attr(feature = "alloc", doc = "[`Cmm`]: crate::Cmm")]
#[cfg_attr(
    not(feature = "alloc"),
    doc = "[`Cmm`]: https://docs.rs/cogsis-cmm/latest/cogsis_cmm/type.Cmm.html"
)]
#[derive(Clone, Copy)]
pub struct CmmBase<S> {
    pub(super) inputs: usize,
    pub(super) outputs: usize,
    pub(super) wpr: usize,
    pub(super) words: S,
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
pub(super) fn shape_words(
    inputs: usize,
    outputs: usize,
    capacity: usize,
) -> Result<(usize, usize), CmmError> {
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
pub(super) fn check_words(
    inputs: usize,
    outputs: usize,
    wpr: usize,
    words: &[u64],
) -> Result<(), CmmError> {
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
    pub(super) fn used(&self) -> &[u64] {
        let n = self.inputs * self.wpr;
        self.words.words().get(..n).unwrap_or(&[])
    }

    #[inline]
    pub(super) fn row_words(&self, i: usize) -> &[u64] {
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

    pub(super) fn check_input<P: Pattern + ?Sized>(&self, p: &P) -> Result<(), CmmError> {
        if p.fits_len(self.inputs) {
            Ok(())
        } else {
            Err(CmmError::InputLength {
                expected: self.inputs,
                found: p.reported_len(),
            })
        }
    }

    /// The output pattern of an association to train or untrain (read, not written).
    pub(super) fn check_taught_output<Q: Pattern + ?Sized>(&self, q: &Q) -> Result<(), CmmError> {
        if q.fits_len(self.outputs) {
            Ok(())
        } else {
            Err(CmmError::OutputLength {
                expected: self.outputs,
                found: q.reported_len(),
            })
        }
    }

    pub(super) fn check_output<O: PatternMut + ?Sized>(&self, o: &O) -> Result<(), CmmError> {
        if o.fits_out_len(self.outputs) {
            Ok(())
        } else {
            Err(CmmError::OutputLength {
                expected: self.outputs,
                found: o.reported_out_len(),
            })
        }
    }

    pub(super) fn check_cue(&self, cue: &[i8]) -> Result<(), CmmError> {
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
        // Named by its alias (`FixedCmm`, `Cmm`, `CmmView`, `CmmViewMut`).
        f.debug_struct(<S as crate::storage::sealed::Sealed>::ALIAS)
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
