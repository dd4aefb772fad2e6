//! Bit-sliced counters: [`Planes`] holds one counter per output of a block, bit by bit in
//! planes, so a fixed-θ or signed recall adds whole rows with word operations.

/// Output words per block of bit-sliced counters.
pub(super) const PLANE_BLOCK_WORDS: usize = 2;
/// Bit planes of the counters (288 bytes of stack per counter): enough for cues with fewer
/// than 2¹⁶ active inputs; larger cues fall back to integer sums.
const MAX_PLANES: usize = 18;

/// Planes needed for counts and signed sums of `active` rows, shifted by a θ ≤ `active`:
/// values in [−2k, 2k] need bits(k) + 2 planes in two's complement.
pub(super) fn planes_for(active: usize) -> Option<usize> {
    let used = (usize::BITS - active.leading_zeros()) as usize + 2;
    (used <= MAX_PLANES).then_some(used)
}

/// Bit-sliced counters for a block of outputs: plane `p`, word `w` holds bit `p` (two's
/// complement) of the counters of outputs `64 w .. 64 w + 63` of the block.
pub(super) struct Planes {
    p: [[u64; PLANE_BLOCK_WORDS]; MAX_PLANES],
    used: usize,
}

impl Planes {
    #[inline]
    pub(super) fn new(used: usize) -> Self {
        Self {
            p: [[0; PLANE_BLOCK_WORDS]; MAX_PLANES],
            used: used.min(MAX_PLANES),
        }
    }

    /// Zeroes the planes in use (the others are never touched).
    #[inline]
    pub(super) fn zero(&mut self) {
        for plane in self.p.iter_mut().take(self.used) {
            *plane = [0; PLANE_BLOCK_WORDS];
        }
    }

    /// Adds 1 to the counters of the lanes set in `row` (up to one block of words).
    #[inline]
    pub(super) fn inc(&mut self, row: &[u64]) {
        let mut carry = [0u64; PLANE_BLOCK_WORDS];
        for (c, &x) in carry.iter_mut().zip(row) {
            *c = x;
        }
        for plane in self.p.iter_mut().take(self.used) {
            let mut any = 0;
            for (a, c) in plane.iter_mut().zip(carry.iter_mut()) {
                let t = *a & *c;
                *a ^= *c;
                *c = t;
                any |= t;
            }
            if any == 0 {
                break;
            }
        }
    }

    /// `self −= other`, lane by lane (bit-serial two's-complement subtraction).
    #[inline]
    pub(super) fn sub_assign(&mut self, other: &Planes) {
        let mut borrow = [0u64; PLANE_BLOCK_WORDS];
        for (plane, sub) in self.p.iter_mut().zip(&other.p).take(self.used) {
            for ((a, &b), br) in plane.iter_mut().zip(sub).zip(borrow.iter_mut()) {
                let d = *a ^ b ^ *br;
                *br = (!*a & b) | (!(*a ^ b) & *br);
                *a = d;
            }
        }
    }

    /// The lanes whose counter + `c` is negative (the sign plane of a bit-serial add of the
    /// constant), without changing the counters.
    #[inline]
    pub(super) fn negative_after_add(&self, c: i64) -> [u64; PLANE_BLOCK_WORDS] {
        let mut carry = [0u64; PLANE_BLOCK_WORDS];
        let mut sum = [0u64; PLANE_BLOCK_WORDS];
        for (p, plane) in self.p.iter().take(self.used).enumerate() {
            let cb = if (c >> p.min(63)) & 1 == 1 { !0 } else { 0 };
            for ((s, k), &a) in sum.iter_mut().zip(carry.iter_mut()).zip(plane) {
                *s = a ^ cb ^ *k;
                *k = (a & cb) | (*k & (a ^ cb));
            }
        }
        sum
    }
}
