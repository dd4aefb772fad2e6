//! Where a memory keeps its words: [`Storage`] and [`StorageMut`].

/// Read access to a memory's words (row-major, `⌈outputs / 64⌉` words per input row).
///
/// Implemented for `[u64; N]` (the no-heap [`FixedCmm`](crate::FixedCmm)), `&[u64]` (the
/// borrowed [`CmmView`](crate::CmmView)), `&mut [u64]` ([`CmmViewMut`](crate::CmmViewMut)) and,
/// with `alloc`, `Vec<u64>` ([`Cmm`]). The trait is sealed: the memories rely on
/// its length never changing behind their back.
///
// Without `alloc` the link goes to docs.rs, whose build has every feature.
#[cfg_attr(feature = "alloc", doc = "[`Cmm`]: crate::Cmm")]
#[cfg_attr(
    not(feature = "alloc"),
    doc = "[`Cmm`]: https://docs.rs/cogsis-cmm/latest/cogsis_cmm/type.Cmm.html"
)]
pub trait Storage: sealed::Sealed {
    /// All the words of the storage (a memory may use only a prefix).
    fn words(&self) -> &[u64];
}

/// Write access to a memory's words.
pub trait StorageMut: Storage {
    /// All the words of the storage, mutably.
    fn words_mut(&mut self) -> &mut [u64];
}

pub(crate) mod sealed {
    /// Keeps [`Storage`](super::Storage) to this crate's storages.
    pub trait Sealed {
        /// The name of the memory over this storage, for `Debug`.
        const ALIAS: &'static str;
    }
    impl<const N: usize> Sealed for [u64; N] {
        const ALIAS: &'static str = "FixedCmm";
    }
    impl Sealed for &[u64] {
        const ALIAS: &'static str = "CmmView";
    }
    impl Sealed for &mut [u64] {
        const ALIAS: &'static str = "CmmViewMut";
    }
    #[cfg(feature = "alloc")]
    impl Sealed for alloc::vec::Vec<u64> {
        const ALIAS: &'static str = "Cmm";
    }
}

impl<const N: usize> Storage for [u64; N] {
    #[inline]
    fn words(&self) -> &[u64] {
        self
    }
}
impl<const N: usize> StorageMut for [u64; N] {
    #[inline]
    fn words_mut(&mut self) -> &mut [u64] {
        self
    }
}
impl Storage for &[u64] {
    #[inline]
    fn words(&self) -> &[u64] {
        self
    }
}
impl Storage for &mut [u64] {
    #[inline]
    fn words(&self) -> &[u64] {
        self
    }
}
impl StorageMut for &mut [u64] {
    #[inline]
    fn words_mut(&mut self) -> &mut [u64] {
        self
    }
}
#[cfg(feature = "alloc")]
impl Storage for alloc::vec::Vec<u64> {
    #[inline]
    fn words(&self) -> &[u64] {
        self
    }
}
#[cfg(feature = "alloc")]
impl StorageMut for alloc::vec::Vec<u64> {
    #[inline]
    fn words_mut(&mut self) -> &mut [u64] {
        self
    }
}
