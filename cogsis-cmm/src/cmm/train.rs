//! Writing a memory: [`train`](CmmBase::train) (`M |= outer(input, output)`),
//! [`untrain`](CmmBase::untrain) (forgetting, `M &= !outer(input, output)`), single bits,
//! clearing, merging, and the writable view.

use super::recall::AND_BLOCK_WORDS;
use super::{CmmBase, CmmViewMut};
use crate::error::CmmError;
#[cfg(doc)]
use crate::image::InternalImage;
use crate::pattern::{Pattern, for_each_one, word_mask};
use crate::storage::{Storage, StorageMut};

/// Applies `op(row_word, output_word)` to every active input's row of `words`
/// (`shape` = inputs, outputs, words per row), the output packed 1024 bits at a time (a block
/// with no active output is skipped): training ORs, forgetting clears. `#[inline]`: in its
/// own module it would otherwise be compiled apart from `train`, one call more per training.
#[inline]
fn apply_blocks<P, Q>(
    words: &mut [u64],
    (inputs, outputs, wpr): (usize, usize, usize),
    input: &P,
    output: &Q,
    op: impl Fn(&mut u64, u64),
) where
    P: Pattern + ?Sized,
    Q: Pattern + ?Sized,
{
    let mut w0 = 0;
    while w0 < wpr {
        let bw = AND_BLOCK_WORDS.min(wpr - w0);
        let mut buf = [0u64; AND_BLOCK_WORDS];
        for (k, b) in buf.iter_mut().take(bw).enumerate() {
            *b = output.word(w0 + k, outputs);
        }
        if buf.iter().any(|&b| b != 0) {
            for_each_one(input, inputs, |i| {
                let at = i * wpr + w0;
                if let Some(row) = words.get_mut(at..at + bw) {
                    for (r, &b) in row.iter_mut().zip(&buf) {
                        op(r, b);
                    }
                }
            });
        }
        w0 += bw;
    }
}

impl<S: StorageMut> CmmBase<S> {
    #[inline]
    fn used_mut(&mut self) -> &mut [u64] {
        let n = self.inputs * self.wpr;
        self.words.words_mut().get_mut(..n).unwrap_or(&mut [])
    }

    /// A borrowed writable view of this memory.
    #[must_use]
    pub fn as_view_mut(&mut self) -> CmmViewMut<'_> {
        let (inputs, outputs, wpr) = (self.inputs, self.outputs, self.wpr);
        CmmBase {
            inputs,
            outputs,
            wpr,
            words: self.used_mut(),
        }
    }

    /// Learns an association: `M |= outer(input, output)`. One-shot, idempotent and
    /// order-independent; never clears a bit.
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::OutputLength`] (the memory is then unchanged).
    pub fn train<P, Q>(&mut self, input: &P, output: &Q) -> Result<(), CmmError>
    where
        P: Pattern + ?Sized,
        Q: Pattern + ?Sized,
    {
        self.check_input(input)?;
        self.check_taught_output(output)?;
        let (inputs, outputs, wpr) = (self.inputs, self.outputs, self.wpr);
        let words = self.used_mut();
        let last_mask = word_mask(wpr - 1, outputs);
        if let Some(ow) = output.as_words() {
            for_each_one(input, inputs, |i| {
                if let Some(row) = words.get_mut(i * wpr..(i + 1) * wpr) {
                    for (r, &o) in row.iter_mut().zip(ow) {
                        *r |= o;
                    }
                    if let Some(last) = row.last_mut() {
                        *last &= last_mask; // padding bits stay zero
                    }
                }
            });
        } else {
            // Pack the output 1024 bits at a time, then OR the block into every active row.
            apply_blocks(words, (inputs, outputs, wpr), input, output, |r, b| *r |= b);
        }
        Ok(())
    }

    /// Forgets an association: `M &= !outer(input, output)`, the inverse of
    /// [`train`](Self::train). Clears the weight of every (active input, active output)
    /// pair and nothing else: never sets a bit, idempotent, order-independent, and a pair
    /// never trained (or a pattern with no active position) leaves the memory unchanged.
    /// This is [`InternalImage::forget`] for any [`Pattern`].
    ///
    /// ```
    /// use cogsis_cmm::{FixedCmm, InternalImage};
    ///
    /// let mut m = FixedCmm::<2>::new(2, 3)?;
    /// m.train(&[true, true], &[true, false, true])?;
    /// m.untrain(&[false, true], &[false, false, true])?; // only bit (1, 2)
    /// assert_eq!(m.to_string(), "1 0 1\n1 0 0");
    /// # Ok::<(), cogsis_cmm::CmmError>(())
    /// ```
    ///
    /// # Errors
    /// [`CmmError::InputLength`], [`CmmError::OutputLength`] (the memory is then unchanged).
    pub fn untrain<P, Q>(&mut self, input: &P, output: &Q) -> Result<(), CmmError>
    where
        P: Pattern + ?Sized,
        Q: Pattern + ?Sized,
    {
        self.check_input(input)?;
        self.check_taught_output(output)?;
        let shape = (self.inputs, self.outputs, self.wpr);
        let words = self.used_mut();
        // Bits past the last output read as zero, so the padding stays zero.
        apply_blocks(words, shape, input, output, |r, b| *r &= !b);
        Ok(())
    }

    /// Sets or clears the weight between input `i` and output `j`.
    ///
    /// # Errors
    /// [`CmmError::IndexOutOfRange`].
    pub fn set(&mut self, i: usize, j: usize, value: bool) -> Result<(), CmmError> {
        let shape = self.shape();
        if i >= self.inputs || j >= self.outputs {
            return Err(CmmError::IndexOutOfRange {
                input: i,
                output: j,
                shape,
            });
        }
        let at = i * self.wpr + j / 64;
        if let Some(x) = self.used_mut().get_mut(at) {
            let bit = 1u64 << (j % 64);
            if value { *x |= bit } else { *x &= !bit }
        }
        Ok(())
    }

    /// Forgets everything: all weights to zero (the shape stays).
    pub fn clear(&mut self) {
        self.words.words_mut().fill(0);
    }

    /// Merges (ORs) another memory of the same shape into this one, e.g. what another robot
    /// learned.
    ///
    /// # Errors
    /// [`CmmError::ShapeMismatch`] (this memory is then unchanged).
    pub fn merge<T: Storage>(&mut self, other: &CmmBase<T>) -> Result<(), CmmError> {
        if self.shape() != other.shape() {
            return Err(CmmError::ShapeMismatch {
                expected: self.shape(),
                found: other.shape(),
            });
        }
        for (a, &b) in self.used_mut().iter_mut().zip(other.used()) {
            *a |= b;
        }
        Ok(())
    }
}
