//! The active inputs of a cue ([`Active`]), listed once per recall so the blocks of outputs
//! need not rescan it, and the scan of a signed cue's non-zero entries.

use crate::pattern::{Pattern, for_each_one};

/// Active inputs remembered once per recall, so the blocks of outputs need not rescan the
/// cue; cues with more than this many active inputs are rescanned per block instead.
const ACTIVE_CAP: usize = 64;

/// The active inputs of a cue, if there are at most [`ACTIVE_CAP`] of them.
pub(super) struct Active {
    idx: [u32; ACTIVE_CAP],
    sign: [i8; ACTIVE_CAP],
    len: usize,
    /// Active inputs in all, also past the cap.
    pub(super) count: usize,
    overflow: bool,
}

impl Active {
    #[inline]
    fn empty() -> Self {
        Self {
            idx: [0; ACTIVE_CAP],
            sign: [0; ACTIVE_CAP],
            len: 0,
            count: 0,
            overflow: false,
        }
    }

    #[inline]
    fn push(&mut self, i: usize, c: i8) {
        self.count += 1;
        match (
            u32::try_from(i),
            self.idx.get_mut(self.len),
            self.sign.get_mut(self.len),
        ) {
            (Ok(i), Some(slot), Some(sg)) => {
                *slot = i;
                *sg = c;
                self.len += 1;
            }
            _ => self.overflow = true,
        }
    }

    /// Adds the active inputs of a binary `input` of `len` positions. Filled in place rather
    /// than returned: a returned list (about 350 bytes) was copied out of the constructor,
    /// a memcpy that cost the 2 × 3 recall 15 % of its instructions.
    #[inline(always)]
    pub(super) fn fill_binary<P: Pattern + ?Sized>(&mut self, input: &P, len: usize) {
        for_each_one(input, len, |i| self.push(i, 1));
    }

    /// No active inputs yet (see [`fill_binary`](Self::fill_binary)).
    #[inline(always)]
    pub(super) fn new() -> Self {
        Self::empty()
    }

    #[inline]
    pub(super) fn signed(cue: &[i8]) -> Self {
        let mut a = Self::empty();
        for_each_nonzero(cue, |i, c| a.push(i, c));
        a
    }

    #[inline]
    pub(super) fn for_each_binary<P: Pattern + ?Sized>(
        &self,
        input: &P,
        len: usize,
        mut f: impl FnMut(usize),
    ) {
        if self.overflow {
            for_each_one(input, len, f);
        } else {
            for &i in self.idx.iter().take(self.len) {
                f(i as usize);
            }
        }
    }

    #[inline]
    pub(super) fn for_each_signed(&self, cue: &[i8], mut f: impl FnMut(usize, i8)) {
        if self.overflow {
            for_each_nonzero(cue, f);
        } else {
            for (&i, &c) in self.idx.iter().zip(&self.sign).take(self.len) {
                f(i as usize, c);
            }
        }
    }
}

/// Calls `f(i, cue[i])` for every non-zero entry, skipping zero runs eight at a time.
#[inline]
pub(super) fn for_each_nonzero(cue: &[i8], mut f: impl FnMut(usize, i8)) {
    let mut chunks = cue.chunks_exact(8);
    let mut base = 0;
    for ch in chunks.by_ref() {
        if ch.iter().fold(0u8, |acc, &c| acc | c as u8) != 0 {
            for (k, &c) in ch.iter().enumerate() {
                if c != 0 {
                    f(base + k, c);
                }
            }
        }
        base += 8;
    }
    for (k, &c) in chunks.remainder().iter().enumerate() {
        if c != 0 {
            f(base + k, c);
        }
    }
}
