#![doc = include_str!("../README.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod cmm;
mod error;
pub mod image;
pub mod pattern;
#[cfg(feature = "serde")]
mod serde_impl;
mod storage;

/// The `bitvec` crate this one is built with, so bit patterns come from the same version.
pub use bitvec;
pub use cmm::{Associations, CmmBase, CmmView, CmmViewMut, FixedCmm, Threshold, words_for};
#[cfg(feature = "alloc")]
pub use cmm::{Cmm, MAX_HEAP_WORDS};
pub use error::CmmError;
pub use image::{Error, ErrorKind, ErrorType, InternalImage};
pub use pattern::{Pattern, PatternMut};
pub use storage::{Storage, StorageMut};
