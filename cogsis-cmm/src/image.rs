//! The [`InternalImage`] trait: what a controller needs of an associative memory.
//!
//! CogSis' internal image associates a *motive* pattern (which needs are active, one entry per
//! need) with a *context* pattern (which external cues were seen, one entry per cue channel,
//! e.g. red, green, blue). A controller teaches it coincident events and later recalls, from
//! the active needs, which cues to approach or avoid. Any associative memory with that shape can
//! implement the trait: the binary CMM of this crate, a counting CMM, a Hopfield network.
//!
//! Errors follow the embedded-hal pattern: each implementor picks its own error type through
//! [`ErrorType`], and every error maps to a portable [`ErrorKind`] so generic code can react
//! without knowing the implementor. The three live here, under `cogsis_cmm::image` (not at the
//! crate root), so they do not clash with the traits of the same names in
//! `cogsis_cdm::decision` and `cogsis_control::actuator`.

use core::fmt;

/// A portable classification of what went wrong in an [`InternalImage`] call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// A pattern's length differs from the memory's shape (inputs or outputs).
    DimensionMismatch,
    /// The requested shape does not fit the memory's fixed capacity.
    Capacity,
    /// A shape with zero inputs or zero outputs was requested.
    EmptyShape,
    /// A signed cue holds a value outside {−1, 0, +1}.
    InvalidCue,
    /// Anything else, specific to the implementation.
    Other,
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::DimensionMismatch => "pattern length does not match the memory's shape",
            ErrorKind::Capacity => "shape exceeds the memory's fixed capacity",
            ErrorKind::EmptyShape => "memory shape has zero inputs or zero outputs",
            ErrorKind::InvalidCue => "signed cue value outside {-1, 0, +1}",
            ErrorKind::Other => "internal image error",
        })
    }
}

/// An error of an [`InternalImage`] implementation, classified by [`Error::kind`].
pub trait Error: fmt::Debug {
    /// The portable kind of this error.
    fn kind(&self) -> ErrorKind;
}

impl Error for ErrorKind {
    fn kind(&self) -> ErrorKind {
        *self
    }
}

impl Error for core::convert::Infallible {
    fn kind(&self) -> ErrorKind {
        match *self {}
    }
}

/// Names the error type of an implementor; shared by all its traits.
pub trait ErrorType {
    /// The error returned by this implementor's fallible methods.
    type Error: Error;
}

impl<T: ErrorType + ?Sized> ErrorType for &mut T {
    type Error = T::Error;
}

#[cfg(feature = "alloc")]
impl<T: ErrorType + ?Sized> ErrorType for alloc::boxed::Box<T> {
    type Error = T::Error;
}

/// An associative memory from motive patterns (needs) to context patterns (cues).
///
/// Shapes are fixed when the memory is made: [`motive_len`](InternalImage::motive_len) inputs
/// and [`context_len`](InternalImage::context_len) outputs. Every method checks the lengths of
/// the slices it is given and returns an error of kind [`ErrorKind::DimensionMismatch`] instead
/// of panicking; no method allocates.
pub trait InternalImage: ErrorType {
    /// Number of motive inputs (needs).
    fn motive_len(&self) -> usize;

    /// Number of context outputs (cue channels).
    fn context_len(&self) -> usize;

    /// Learns that `motive` and `context` happened together.
    ///
    /// For a binary CMM this is `M |= outer(motive, context)`: one-shot, idempotent and
    /// independent of the order in which pairs are learned.
    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error>;

    /// Recalls the context associated with the active entries of `motive` into `context`,
    /// using the memory's own threshold (for a binary CMM, Willshaw: a cue channel is recalled
    /// when every active motive entry is associated with it).
    fn recall(&self, motive: &[bool], context: &mut [bool]) -> Result<(), Self::Error>;

    /// Recalls from a signed motive cue: `+1` for a need to approach, `-1` for a need to
    /// avoid, `0` for an inactive need. Writes `+1` (seek), `-1` (flee) or `0` (neither) per
    /// cue channel into `context`.
    ///
    /// Associations weighted by opposite signs cancel: two active needs stored against the
    /// same colour, one approached and one avoided, leave that colour at `0`. A value outside
    /// {−1, 0, +1} in `motive` is an error of kind [`ErrorKind::InvalidCue`].
    fn recall_signed(&self, motive: &[i8], context: &mut [i8]) -> Result<(), Self::Error>;

    /// Forgets that `motive` and `context` go together: the inverse of
    /// [`learn`](InternalImage::learn), used to drop a *stale* association (the charger was
    /// moved or recoloured, so the colour the image recalls for a need no longer meets it).
    ///
    /// For a binary CMM this is `M &= !outer(motive, context)`: every weight between an
    /// active motive entry and an active context entry is cleared, nothing else changes. It
    /// never sets a weight, is idempotent, and forgetting a pair never learned (or with an
    /// empty side) changes nothing. Because the weights are shared, forgetting
    /// `(need i, colour c)` also removes that bit from any other pair that stored it; a
    /// binary memory cannot tell who wrote a bit.
    ///
    /// An implementation checks lengths as in `learn`: a wrong length is an error of kind
    /// [`ErrorKind::DimensionMismatch`] and the memory is then unchanged.
    ///
    /// **Default: does nothing** and returns `Ok(())`, with
    /// [`can_forget`](InternalImage::can_forget) `false`, so memories written before this
    /// method existed keep compiling and keep everything they learned. (The default cannot
    /// return a "not supported" error: the trait's error type is the implementor's own and
    /// generic code has no way to build one.) An implementation that forgets overrides both
    /// methods; callers that rely on forgetting check `can_forget` first, as
    /// `cogsis_control::CogsisController::new` does.
    ///
    /// ```
    /// use cogsis_cmm::{FixedCmm, InternalImage};
    ///
    /// let mut ii = FixedCmm::<2>::new(2, 3)?;
    /// ii.learn(&[false, true], &[false, false, true])?; // charge -> blue
    /// ii.learn(&[true, false], &[true, false, false])?; // warmth -> red
    /// assert!(ii.can_forget());
    /// ii.forget(&[false, true], &[false, false, true])?; // blue no longer charges
    /// let mut colour = [false; 3];
    /// ii.recall(&[false, true], &mut colour)?;
    /// assert_eq!(colour, [false; 3]); // nothing recalled for charge
    /// ii.recall(&[true, false], &mut colour)?;
    /// assert_eq!(colour, [true, false, false]); // warmth -> red untouched
    /// # Ok::<(), cogsis_cmm::CmmError>(())
    /// ```
    fn forget(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error> {
        let _ = (motive, context);
        Ok(())
    }

    /// Whether [`forget`](InternalImage::forget) really clears associations. Default `false`
    /// (the default `forget` does nothing); every memory of this crate returns `true`.
    fn can_forget(&self) -> bool {
        false
    }
}

impl<T: InternalImage + ?Sized> InternalImage for &mut T {
    fn motive_len(&self) -> usize {
        T::motive_len(self)
    }
    fn context_len(&self) -> usize {
        T::context_len(self)
    }
    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error> {
        T::learn(self, motive, context)
    }
    fn recall(&self, motive: &[bool], context: &mut [bool]) -> Result<(), Self::Error> {
        T::recall(self, motive, context)
    }
    fn recall_signed(&self, motive: &[i8], context: &mut [i8]) -> Result<(), Self::Error> {
        T::recall_signed(self, motive, context)
    }
    fn forget(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error> {
        T::forget(self, motive, context)
    }
    fn can_forget(&self) -> bool {
        T::can_forget(self)
    }
}

#[cfg(feature = "alloc")]
impl<T: InternalImage + ?Sized> InternalImage for alloc::boxed::Box<T> {
    fn motive_len(&self) -> usize {
        T::motive_len(self)
    }
    fn context_len(&self) -> usize {
        T::context_len(self)
    }
    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error> {
        T::learn(self, motive, context)
    }
    fn recall(&self, motive: &[bool], context: &mut [bool]) -> Result<(), Self::Error> {
        T::recall(self, motive, context)
    }
    fn recall_signed(&self, motive: &[i8], context: &mut [i8]) -> Result<(), Self::Error> {
        T::recall_signed(self, motive, context)
    }
    fn forget(&mut self, motive: &[bool], context: &[bool]) -> Result<(), Self::Error> {
        T::forget(self, motive, context)
    }
    fn can_forget(&self) -> bool {
        T::can_forget(self)
    }
}
