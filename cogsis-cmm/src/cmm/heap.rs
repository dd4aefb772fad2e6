//! The run-time sized memory (feature `alloc`): [`Cmm`], `Vec`-backed, and its
//! constructors. Its allocation is fallible: a shape the heap cannot hold is an error.

use super::CmmBase;
#[cfg(doc)]
use super::CmmView;
#[cfg(feature = "serde")]
use super::base::check_words;
use super::base::shape_words;
use crate::error::CmmError;
use crate::storage::Storage;

/// A run-time sized, heap-backed memory.
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub type Cmm = CmmBase<alloc::vec::Vec<u64>>;

/// The most words a heap-backed [`Cmm`] can ask for: a `Vec<u64>` may not exceed
/// `isize::MAX` bytes.
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub const MAX_HEAP_WORDS: usize = isize::MAX.unsigned_abs() / core::mem::size_of::<u64>();

impl CmmBase<alloc::vec::Vec<u64>> {
    /// An empty `inputs × outputs` memory on the heap.
    ///
    /// The allocation is fallible: a shape the heap cannot hold is an error, never a panic or
    /// an abort.
    ///
    /// # Errors
    /// [`CmmError::EmptyShape`] if a side is zero; [`CmmError::Capacity`] if the word count
    /// overflows `usize` or exceeds [`MAX_HEAP_WORDS`] (then `capacity_words` is
    /// [`MAX_HEAP_WORDS`]); [`CmmError::Allocation`] if the allocator refuses the words. Both
    /// are of kind [`ErrorKind::Capacity`](crate::image::ErrorKind::Capacity).
    pub fn new(inputs: usize, outputs: usize) -> Result<Self, CmmError> {
        let (wpr, needed) = shape_words(inputs, outputs, MAX_HEAP_WORDS)?;
        let mut words = alloc::vec::Vec::new();
        if words.try_reserve_exact(needed).is_err() {
            return Err(CmmError::Allocation {
                inputs,
                outputs,
                needed_words: needed,
            });
        }
        words.resize(needed, 0);
        Ok(Self {
            inputs,
            outputs,
            wpr,
            words,
        })
    }

    /// Wraps raw words after the checks of [`CmmView::from_words`].
    #[cfg(feature = "serde")]
    pub(crate) fn from_raw_words(
        inputs: usize,
        outputs: usize,
        words: alloc::vec::Vec<u64>,
    ) -> Result<Self, CmmError> {
        let (wpr, _) = shape_words(inputs, outputs, usize::MAX - 1)?;
        check_words(inputs, outputs, wpr, &words)?;
        Ok(Self {
            inputs,
            outputs,
            wpr,
            words,
        })
    }

    /// A heap copy of any memory.
    #[must_use]
    pub fn from_memory<T: Storage>(other: &CmmBase<T>) -> Self {
        Self {
            inputs: other.inputs,
            outputs: other.outputs,
            wpr: other.wpr,
            words: other.used().to_vec(),
        }
    }
}
