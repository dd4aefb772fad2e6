//! Binary patterns the memories read ([`Pattern`]) and write ([`PatternMut`]).
//!
//! A pattern of length `len` is read 64 bits at a time, least significant bit first: word `w`
//! holds the pattern's positions `64 w .. 64 w + 63`. Implemented for
//!
//! * `[bool]` and `[bool; N]`: one `bool` per position; the length must equal the memory's;
//! * [`BitSlice<T, Lsb0>`](bitvec::slice::BitSlice): bit-packed, any length-matched slice
//!   (a `BitArray`/`BitVec` via `.as_bitslice()`);
//! * `[u64]` and `[u64; N]`: raw words in the memory's own layout, `⌈len / 64⌉` of them. Bits
//!   past `len` in the last word are ignored when read and written as zero. This is the fast
//!   path: no packing, and Willshaw recall ANDs rows straight into the output words.

use bitvec::field::BitField;
use bitvec::order::Lsb0;
use bitvec::slice::BitSlice;
use bitvec::store::BitStore;

/// Mask of the valid bits of word `w` in a pattern of `len` positions.
#[inline]
pub(crate) const fn word_mask(w: usize, len: usize) -> u64 {
    let start = w.saturating_mul(64);
    if start >= len {
        0
    } else if len - start >= 64 {
        !0
    } else {
        (1u64 << (len - start)) - 1
    }
}

/// A binary pattern a memory can read (an input cue, or an output to train).
pub trait Pattern {
    /// Whether this pattern fits a memory side of `len` positions.
    fn fits_len(&self, len: usize) -> bool;

    /// The length this pattern reports in errors (for word patterns, 64 × the word count).
    fn reported_len(&self) -> usize;

    /// Positions `64 w .. 64 w + 63` as a word, least significant bit first, bits at or past
    /// `len` cleared. Out-of-range `w` gives `0`; never panics.
    fn word(&self, w: usize, len: usize) -> u64;

    /// The pattern's raw words, if it is stored in the memory's word layout.
    #[inline]
    fn as_words(&self) -> Option<&[u64]> {
        None
    }
}

/// A binary pattern a memory can write (a recalled output).
pub trait PatternMut {
    /// Whether this pattern fits a memory side of `len` positions.
    fn fits_out_len(&self, len: usize) -> bool;

    /// The length this pattern reports in errors (for word patterns, 64 × the word count).
    fn reported_out_len(&self) -> usize;

    /// Writes positions `64 w .. 64 w + 63` from `bits`, least significant bit first, ignoring
    /// positions at or past `len`. Out-of-range `w` is ignored; never panics.
    fn set_word(&mut self, w: usize, len: usize, bits: u64);

    /// The pattern's raw words, if it is stored in the memory's word layout.
    #[inline]
    fn as_words_mut(&mut self) -> Option<&mut [u64]> {
        None
    }
}

impl Pattern for [bool] {
    #[inline]
    fn fits_len(&self, len: usize) -> bool {
        self.len() == len
    }
    #[inline]
    fn reported_len(&self) -> usize {
        self.len()
    }
    #[inline]
    fn word(&self, w: usize, len: usize) -> u64 {
        let start = w.saturating_mul(64);
        let end = start.saturating_add(64).min(len).min(self.len());
        let Some(bits) = self.get(start..end) else {
            return 0;
        };
        if bits.len() < 8 {
            // A few bools (the paper's 2 × 3 memory): the plain loop, inlined.
            return fold_bools(bits, 0);
        }
        pack_bools(bits)
    }
}

/// `bits` (at most 64) as a word, bit by bit from bit `from` on.
#[inline(always)]
fn fold_bools(bits: &[bool], from: usize) -> u64 {
    bits.iter()
        .enumerate()
        .fold(0u64, |acc, (b, &on)| acc | (u64::from(on) << (from + b)))
}

/// `bits` (at most 64) as a word, eight at a time. Out of line, so that the inlined
/// [`Pattern::word`] of a short pattern stays small.
#[inline(never)]
fn pack_bools(bits: &[bool]) -> u64 {
    let mut chunks = bits.chunks_exact(8);
    let mut word = 0u64;
    for (c, chunk) in chunks.by_ref().enumerate() {
        if let Ok(eight) = <&[bool; 8]>::try_from(chunk) {
            word |= pack8(eight) << (8 * c);
        }
    }
    let rest = chunks.remainder();
    word | fold_bools(rest, bits.len() - rest.len())
}

/// Eight `bool`s as the low byte of a word, the first in bit 0: the bools as bytes (0 or 1,
/// one load), times a constant that moves byte i's bit to bit 56 + i without carries.
#[inline(always)]
fn pack8(b: &[bool; 8]) -> u64 {
    let bytes = u64::from_le_bytes(b.map(u8::from));
    bytes.wrapping_mul(0x0102_0408_1020_4080) >> 56
}

impl PatternMut for [bool] {
    #[inline]
    fn fits_out_len(&self, len: usize) -> bool {
        self.len() == len
    }
    #[inline]
    fn reported_out_len(&self) -> usize {
        self.len()
    }
    #[inline]
    fn set_word(&mut self, w: usize, len: usize, bits: u64) {
        let start = w.saturating_mul(64);
        let end = start.saturating_add(64).min(len).min(self.len());
        let Some(out) = self.get_mut(start..end) else {
            return;
        };
        if out.len() < 8 {
            // A few bools (the paper's 2 × 3 memory): the plain loop, inlined.
            return unfold_bools(out, bits, 0);
        }
        unpack_bools(out, bits);
    }
}

/// Writes `out` (at most 64) from `bits`, bit by bit from bit `from` on.
#[inline(always)]
fn unfold_bools(out: &mut [bool], bits: u64, from: usize) {
    for (b, o) in out.iter_mut().enumerate() {
        *o = (bits >> (from + b)) & 1 == 1;
    }
}

/// Writes `out` (at most 64) from `bits`, eight at a time. Out of line, so that the inlined
/// [`PatternMut::set_word`] of a short pattern stays small.
#[inline(never)]
fn unpack_bools(out: &mut [bool], bits: u64) {
    let len = out.len();
    let mut chunks = out.chunks_exact_mut(8);
    for (c, chunk) in chunks.by_ref().enumerate() {
        if let Ok(eight) = <&mut [bool; 8]>::try_from(chunk) {
            *eight = unpack8(bits >> (8 * c));
        }
    }
    let rest = chunks.into_remainder();
    let from = len - rest.len();
    unfold_bools(rest, bits, from);
}

/// The low byte of `bits` as eight `bool`s, bit 0 first: the byte in every byte of a word,
/// byte i keeping its bit i, and that bit carried to the byte's top (no carry crosses bytes).
#[inline(always)]
fn unpack8(bits: u64) -> [bool; 8] {
    let spread = ((bits & 0xff).wrapping_mul(0x0101_0101_0101_0101)) & 0x8040_2010_0804_0201;
    let tops = (spread + 0x7f7f_7f7f_7f7f_7f7f) & 0x8080_8080_8080_8080;
    tops.to_le_bytes().map(|b| b != 0)
}

impl<const N: usize> Pattern for [bool; N] {
    #[inline]
    fn fits_len(&self, len: usize) -> bool {
        N == len
    }
    #[inline]
    fn reported_len(&self) -> usize {
        N
    }
    #[inline]
    fn word(&self, w: usize, len: usize) -> u64 {
        self[..].word(w, len)
    }
}

impl<const N: usize> PatternMut for [bool; N] {
    #[inline]
    fn fits_out_len(&self, len: usize) -> bool {
        N == len
    }
    #[inline]
    fn reported_out_len(&self) -> usize {
        N
    }
    #[inline]
    fn set_word(&mut self, w: usize, len: usize, bits: u64) {
        self[..].set_word(w, len, bits);
    }
}

impl Pattern for [u64] {
    #[inline]
    fn fits_len(&self, len: usize) -> bool {
        self.len() == len.div_ceil(64)
    }
    #[inline]
    fn reported_len(&self) -> usize {
        self.len().saturating_mul(64)
    }
    #[inline]
    fn word(&self, w: usize, len: usize) -> u64 {
        self.get(w).map_or(0, |&x| x & word_mask(w, len))
    }
    #[inline]
    fn as_words(&self) -> Option<&[u64]> {
        Some(self)
    }
}

impl PatternMut for [u64] {
    #[inline]
    fn fits_out_len(&self, len: usize) -> bool {
        self.len() == len.div_ceil(64)
    }
    #[inline]
    fn reported_out_len(&self) -> usize {
        self.len().saturating_mul(64)
    }
    #[inline]
    fn set_word(&mut self, w: usize, len: usize, bits: u64) {
        if let Some(x) = self.get_mut(w) {
            *x = bits & word_mask(w, len);
        }
    }
    #[inline]
    fn as_words_mut(&mut self) -> Option<&mut [u64]> {
        Some(self)
    }
}

impl<const N: usize> Pattern for [u64; N] {
    #[inline]
    fn fits_len(&self, len: usize) -> bool {
        self[..].fits_len(len)
    }
    #[inline]
    fn reported_len(&self) -> usize {
        self[..].reported_len()
    }
    #[inline]
    fn word(&self, w: usize, len: usize) -> u64 {
        self[..].word(w, len)
    }
    #[inline]
    fn as_words(&self) -> Option<&[u64]> {
        Some(&self[..])
    }
}

impl<const N: usize> PatternMut for [u64; N] {
    #[inline]
    fn fits_out_len(&self, len: usize) -> bool {
        self[..].fits_out_len(len)
    }
    #[inline]
    fn reported_out_len(&self) -> usize {
        self[..].reported_out_len()
    }
    #[inline]
    fn set_word(&mut self, w: usize, len: usize, bits: u64) {
        self[..].set_word(w, len, bits);
    }
    #[inline]
    fn as_words_mut(&mut self) -> Option<&mut [u64]> {
        Some(&mut self[..])
    }
}

impl<T: BitStore> Pattern for BitSlice<T, Lsb0>
where
    BitSlice<T, Lsb0>: BitField,
{
    #[inline]
    fn fits_len(&self, len: usize) -> bool {
        self.len() == len
    }
    #[inline]
    fn reported_len(&self) -> usize {
        self.len()
    }
    #[inline]
    fn word(&self, w: usize, len: usize) -> u64 {
        let start = w.saturating_mul(64);
        let end = start.saturating_add(64).min(len).min(self.len());
        match self.get(start..end) {
            Some(bits) if !bits.is_empty() => bits.load_le::<u64>(),
            _ => 0,
        }
    }
}

impl<T: BitStore> PatternMut for BitSlice<T, Lsb0>
where
    BitSlice<T, Lsb0>: BitField,
{
    #[inline]
    fn fits_out_len(&self, len: usize) -> bool {
        self.len() == len
    }
    #[inline]
    fn reported_out_len(&self) -> usize {
        self.len()
    }
    #[inline]
    fn set_word(&mut self, w: usize, len: usize, bits: u64) {
        let start = w.saturating_mul(64);
        let end = start.saturating_add(64).min(len).min(self.len());
        if let Some(out) = self.get_mut(start..end)
            && !out.is_empty()
        {
            out.store_le::<u64>(bits);
        }
    }
}

/// Calls `f` with every set position of `p` (a pattern of `len` positions), in increasing
/// order.
#[inline]
pub(crate) fn for_each_one<P: Pattern + ?Sized>(p: &P, len: usize, mut f: impl FnMut(usize)) {
    let words = len.div_ceil(64);
    if let Some(ws) = p.as_words() {
        for (w, &x) in ws.iter().enumerate().take(words) {
            let mut x = x & word_mask(w, len);
            while x != 0 {
                f(w * 64 + x.trailing_zeros() as usize);
                x &= x - 1;
            }
        }
    } else {
        for w in 0..words {
            let mut x = p.word(w, len);
            while x != 0 {
                f(w * 64 + x.trailing_zeros() as usize);
                x &= x - 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bitvec::prelude::*;

    #[test]
    fn bools_pack_like_the_bit_by_bit_fold() {
        for v in 0..=255u8 {
            let b: [bool; 8] = core::array::from_fn(|i| (v >> i) & 1 == 1);
            assert_eq!(pack8(&b), u64::from(v));
            assert_eq!(unpack8(u64::from(v) | 0xabcd_ef00), b);
        }
        // Every length up to three words and every word, against the plain fold.
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        let bools: [bool; 192] = core::array::from_fn(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x & 1 == 1
        });
        for len in 0..=192 {
            let p = &bools[..len];
            for w in 0..4 {
                let start = (w * 64).min(len);
                let end = (w * 64 + 64).min(len);
                let want = p[start..end]
                    .iter()
                    .enumerate()
                    .fold(0u64, |acc, (b, &on)| acc | (u64::from(on) << b));
                assert_eq!(p.word(w, len), want, "len {len}, word {w}");
                // And back: set_word writes exactly the positions of word w.
                let mut out = [true; 192];
                out[..len].set_word(w, len, want);
                assert_eq!(out[start..end], p[start..end], "len {len}, word {w}");
                assert!(out[..start].iter().chain(&out[end..]).all(|&o| o));
            }
        }
    }

    #[test]
    fn masks() {
        assert_eq!(word_mask(0, 3), 0b111);
        assert_eq!(word_mask(0, 64), !0);
        assert_eq!(word_mask(1, 64), 0);
        assert_eq!(word_mask(1, 70), 0b11_1111);
        assert_eq!(word_mask(usize::MAX, 70), 0);
    }

    #[test]
    fn pattern_kinds_agree() {
        let bools = [true, false, true, true, false];
        let mut bits = bitarr![u64, Lsb0; 0; 5];
        for (i, &b) in bools.iter().enumerate() {
            bits.set(i, b);
        }
        let words = [0b01101u64 | (1 << 40)]; // bit 40 is padding and must be ignored
        assert_eq!(bools.word(0, 5), 0b01101);
        assert_eq!(bits[..5].word(0, 5), 0b01101);
        assert_eq!(words.word(0, 5), 0b01101);
        let mut ones = [0usize; 3];
        let mut n = 0;
        for_each_one(&words, 5, |i| {
            ones[n] = i;
            n += 1;
        });
        assert_eq!(ones, [0, 2, 3]);
        let mut out = [false; 5];
        out.set_word(0, 5, !0);
        assert_eq!(out, [true; 5]);
        let mut outw = [0u64; 1];
        outw.set_word(0, 5, !0);
        assert_eq!(outw, [0b11111]);
        let mut outb = bitarr![u64, Lsb0; 0; 70];
        outb[..70].set_word(1, 70, !0);
        assert_eq!(outb[..70].count_ones(), 6);
    }
}
