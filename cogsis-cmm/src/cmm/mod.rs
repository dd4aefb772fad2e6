//! The binary Correlation Matrix Memory: [`CmmBase`] and its storages, one idea a file:
//!
//! * `base.rs`: the memory itself ([`CmmBase`], its aliases, checks, the fixed and borrowed
//!   constructors, read access);
//! * `heap.rs`: the run-time sized [`Cmm`] (feature `alloc`);
//! * `recall.rs`: [`Threshold`], the sums and every recall path, on top of
//!   `planes.rs` (bit-sliced counters) and `active.rs` (the active inputs of a cue);
//! * `train.rs`: writing (train, untrain, set, clear, merge);
//! * `internal_image.rs`: the [`InternalImage`](crate::InternalImage) impl;
//! * `tests.rs`: unit tests of the private recall paths.

// Rustdoc lists `CmmBase`'s inherent impls module by module in declaration order (before
// any in this file): `base` before `heap` keeps `CmmBase::new` and `from_memory` (the links
// `#method.new`, `#method.from_memory`) on the fixed memory's, `-1` on the heap's, as before.
mod base;
#[cfg(feature = "alloc")]
mod heap;
mod recall;
mod train;

mod active;
mod internal_image;
mod planes;
#[cfg(test)]
#[cfg(feature = "alloc")]
mod tests;

pub use base::{Associations, CmmBase, CmmView, CmmViewMut, FixedCmm, words_for};
#[cfg(feature = "alloc")]
pub use heap::{Cmm, MAX_HEAP_WORDS};
pub use recall::Threshold;
