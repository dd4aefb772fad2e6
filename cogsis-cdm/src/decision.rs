//! The [`DecisionMaker`] trait: the part of CogSis that turns needs into decisions.
//!
//! A decision maker is given, once per decision step, the current *urgency* of each need (a
//! finite, non-negative real: 0 means "satisfied", larger means "more pressing") and the time
//! step, and answers with the set of needs that are *active* now. The flocking CDM of this
//! crate is one implementation; the threshold control of `cogsis-control` is another; robot
//! projects can write their own against this module alone, with no heap.
//!
//! Errors follow the embedded-hal pattern: [`ErrorType`] names an implementor's error type and
//! every error maps to a portable [`ErrorKind`] through the [`Error`] trait. The three live
//! here, under `cogsis_cdm::decision` (not at the crate root), so they do not clash with the
//! traits of the same names in `cogsis_cmm::image` and `cogsis_control::actuator`.
//! [`DecisionError`] is a ready-made error type and [`check_urgencies`] the shared input
//! validation, so an implementor need write neither.

use core::fmt;
use core::time::Duration;

/// The largest number of needs a [`NeedSet`] can hold (and so any decision maker can serve).
pub const MAX_NEEDS: usize = 32;

/// A fixed-size set of need indices (`0..MAX_NEEDS`), stored as a bit mask: no heap.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NeedSet {
    bits: u32,
}

impl NeedSet {
    /// The empty set.
    pub const EMPTY: NeedSet = NeedSet { bits: 0 };

    /// The empty set.
    pub const fn new() -> Self {
        Self::EMPTY
    }

    /// The set whose bit `i` is need `i`.
    pub const fn from_bits(bits: u32) -> Self {
        NeedSet { bits }
    }

    /// The bit mask: bit `i` set while need `i` is in the set.
    pub const fn bits(self) -> u32 {
        self.bits
    }

    /// Adds `need`; returns `false` (and changes nothing) when `need >= MAX_NEEDS`.
    pub fn insert(&mut self, need: usize) -> bool {
        if need < MAX_NEEDS {
            self.bits |= 1 << need;
            true
        } else {
            false
        }
    }

    /// Removes `need` (no effect if absent or out of range).
    pub fn remove(&mut self, need: usize) {
        if need < MAX_NEEDS {
            self.bits &= !(1 << need);
        }
    }

    /// Whether `need` is in the set (`false` for out-of-range indices).
    pub const fn contains(self, need: usize) -> bool {
        need < MAX_NEEDS && self.bits & (1 << need) != 0
    }

    /// Number of needs in the set.
    pub const fn len(self) -> usize {
        self.bits.count_ones() as usize
    }

    /// Whether the set is empty.
    pub const fn is_empty(self) -> bool {
        self.bits == 0
    }

    /// The needs in the set, in ascending order.
    pub fn iter(self) -> NeedSetIter {
        NeedSetIter { bits: self.bits }
    }
}

impl fmt::Debug for NeedSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_set().entries(self.iter()).finish()
    }
}

impl IntoIterator for NeedSet {
    type Item = usize;
    type IntoIter = NeedSetIter;
    fn into_iter(self) -> NeedSetIter {
        self.iter()
    }
}

impl FromIterator<usize> for NeedSet {
    /// Collects need indices; indices `>= MAX_NEEDS` are ignored.
    fn from_iter<I: IntoIterator<Item = usize>>(iter: I) -> Self {
        let mut set = NeedSet::new();
        for need in iter {
            set.insert(need);
        }
        set
    }
}

/// Iterator over the needs of a [`NeedSet`], ascending.
#[derive(Debug, Clone)]
pub struct NeedSetIter {
    bits: u32,
}

impl Iterator for NeedSetIter {
    type Item = usize;
    fn next(&mut self) -> Option<usize> {
        if self.bits == 0 {
            return None;
        }
        let need = self.bits.trailing_zeros() as usize;
        self.bits &= self.bits - 1;
        Some(need)
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.bits.count_ones() as usize;
        (n, Some(n))
    }
}

impl ExactSizeIterator for NeedSetIter {}

/// A portable classification of what went wrong in a [`DecisionMaker`] call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ErrorKind {
    /// The number of urgencies differs from the number of needs the maker serves.
    WrongNeedCount,
    /// An urgency is NaN or infinite.
    NonFiniteUrgency,
    /// An urgency is negative.
    NegativeUrgency,
    /// A need index (e.g. of [`Flock::set_strength`](crate::Flock::set_strength)) is not one
    /// of the maker's needs: it is at least [`DecisionMaker::needs`].
    NeedOutOfRange,
    /// Anything else, specific to the implementation.
    Other,
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::WrongNeedCount => "wrong number of urgencies",
            ErrorKind::NonFiniteUrgency => "urgency is NaN or infinite",
            ErrorKind::NegativeUrgency => "urgency is negative",
            ErrorKind::NeedOutOfRange => "need index out of range",
            ErrorKind::Other => "decision maker error",
        })
    }
}

/// An error of a [`DecisionMaker`] implementation, classified by [`Error::kind`].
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

/// Names the error type of a decision maker.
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

/// A ready-made decision error: its kind and, where it concerns one need, that need's index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DecisionError {
    kind: ErrorKind,
    need: Option<usize>,
    expected: usize,
    got: usize,
}

impl DecisionError {
    /// `got` urgencies were given to a maker of `expected` needs.
    pub const fn wrong_need_count(expected: usize, got: usize) -> Self {
        DecisionError {
            kind: ErrorKind::WrongNeedCount,
            need: None,
            expected,
            got,
        }
    }

    /// The urgency of `need` is NaN or infinite.
    pub const fn non_finite(need: usize) -> Self {
        DecisionError {
            kind: ErrorKind::NonFiniteUrgency,
            need: Some(need),
            expected: 0,
            got: 0,
        }
    }

    /// The urgency of `need` is negative.
    pub const fn negative(need: usize) -> Self {
        DecisionError {
            kind: ErrorKind::NegativeUrgency,
            need: Some(need),
            expected: 0,
            got: 0,
        }
    }

    /// `need` was given as a need index to a maker of `needs` needs (`need >= needs`).
    pub const fn need_out_of_range(need: usize, needs: usize) -> Self {
        DecisionError {
            kind: ErrorKind::NeedOutOfRange,
            need: Some(need),
            expected: needs,
            got: 0,
        }
    }

    /// An implementation-specific failure.
    pub const fn other() -> Self {
        DecisionError {
            kind: ErrorKind::Other,
            need: None,
            expected: 0,
            got: 0,
        }
    }

    /// The need the error concerns, if it concerns one (for [`ErrorKind::NeedOutOfRange`],
    /// the index given).
    pub const fn need(&self) -> Option<usize> {
        self.need
    }

    /// The portable kind (the same as [`Error::kind`], without importing the trait).
    pub const fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// For a [`ErrorKind::WrongNeedCount`] error: the number of needs the maker serves and
    /// the number of urgencies it was given.
    pub const fn counts(&self) -> Option<(usize, usize)> {
        match self.kind {
            ErrorKind::WrongNeedCount => Some((self.expected, self.got)),
            _ => None,
        }
    }

    /// The number of needs the maker serves, for the errors that compare with it
    /// ([`ErrorKind::WrongNeedCount`] and [`ErrorKind::NeedOutOfRange`]).
    pub const fn need_count(&self) -> Option<usize> {
        match self.kind {
            ErrorKind::WrongNeedCount | ErrorKind::NeedOutOfRange => Some(self.expected),
            _ => None,
        }
    }
}

impl Error for DecisionError {
    fn kind(&self) -> ErrorKind {
        self.kind
    }
}

impl fmt::Display for DecisionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.kind, self.need) {
            (ErrorKind::WrongNeedCount, _) => write!(
                f,
                "expected {} urgencies (one per need), got {}",
                self.expected, self.got
            ),
            (ErrorKind::NeedOutOfRange, need) => {
                let need = need.unwrap_or(0);
                match self.expected {
                    0 => write!(f, "need index {need} out of range: there are no needs"),
                    1 => write!(f, "need index {need} out of range: 1 need, index 0"),
                    n => write!(
                        f,
                        "need index {need} out of range: {n} needs, indices 0 to {}",
                        n - 1
                    ),
                }
            }
            (kind, Some(need)) => write!(f, "need {need}: {kind}"),
            (kind, None) => write!(f, "{kind}"),
        }
    }
}

impl core::error::Error for DecisionError {}

/// Checks a slice of urgencies for a maker of `needs` needs: the right count, every value
/// finite and non-negative. `-0.0` counts as zero. The first offending need is reported.
///
/// ```
/// use cogsis_cdm::check_urgencies;
/// use cogsis_cdm::decision::ErrorKind;
/// assert!(check_urgencies(2, &[0.0, 1.5]).is_ok());
/// assert_eq!(check_urgencies(2, &[0.0]).unwrap_err().kind(), ErrorKind::WrongNeedCount);
/// assert_eq!(check_urgencies(2, &[0.0, f32::NAN]).unwrap_err().need(), Some(1));
/// ```
pub fn check_urgencies(needs: usize, urgencies: &[f32]) -> Result<(), DecisionError> {
    if urgencies.len() != needs {
        return Err(DecisionError::wrong_need_count(needs, urgencies.len()));
    }
    for (need, &u) in urgencies.iter().enumerate() {
        if !u.is_finite() {
            return Err(DecisionError::non_finite(need));
        }
        if u < 0.0 {
            return Err(DecisionError::negative(need));
        }
    }
    Ok(())
}

/// Turns the urgencies of a robot's needs into the set of needs to act on now.
///
/// A call to [`step`](DecisionMaker::step) advances the maker by one decision step of length
/// `dt` (the maker may ignore `dt`, as the flock does: its step is discrete) and reports the
/// active needs. Implementations must not panic on bad input: a wrong number of urgencies, or
/// an urgency that is NaN, infinite or negative, returns an error whose kind says which
/// ([`check_urgencies`] does the checking), and leaves the maker's state unchanged.
///
/// A custom maker, a threshold with hysteresis, written against this trait alone:
///
/// ```
/// use core::time::Duration;
/// use cogsis_cdm::decision::ErrorType;
/// use cogsis_cdm::{check_urgencies, DecisionError, DecisionMaker, NeedSet};
///
/// /// Activates a need above `on`, releases it below `off`.
/// struct Hysteresis<const N: usize> {
///     on: f32,
///     off: f32,
///     active: NeedSet,
/// }
///
/// impl<const N: usize> ErrorType for Hysteresis<N> {
///     type Error = DecisionError;
/// }
///
/// impl<const N: usize> DecisionMaker for Hysteresis<N> {
///     fn needs(&self) -> usize {
///         N
///     }
///     fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
///         check_urgencies(N, urgencies)?;
///         for (need, &u) in urgencies.iter().enumerate() {
///             if u > self.on {
///                 self.active.insert(need);
///             } else if u < self.off {
///                 self.active.remove(need);
///             }
///         }
///         Ok(self.active)
///     }
/// }
///
/// let mut dm = Hysteresis::<2> { on: 1.0, off: 0.5, active: NeedSet::new() };
/// let dt = Duration::from_millis(225);
/// assert!(dm.step(&[1.2, 0.0], dt)?.contains(0));
/// assert!(dm.step(&[0.8, 0.0], dt)?.contains(0)); // still inside the hysteresis band
/// assert!(dm.step(&[0.4, 0.0], dt)?.is_empty());
/// assert!(dm.step(&[0.4], dt).is_err());
/// # Ok::<(), DecisionError>(())
/// ```
pub trait DecisionMaker: ErrorType {
    /// The number of needs this maker serves: the length `step` expects.
    fn needs(&self) -> usize;

    /// Advances one decision step of length `dt` with the current urgency of each need and
    /// returns the needs active now.
    fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, Self::Error>;

    /// Graded information, for makers that have it: the support for `need` after the last
    /// step, in `[0, 1]` (for the flock, the share of agents at the need's attractor).
    /// `None` when the maker has no graded view or `need` is out of range.
    fn support(&self, need: usize) -> Option<f32> {
        let _ = need;
        None
    }
}

impl<T: DecisionMaker + ?Sized> DecisionMaker for &mut T {
    fn needs(&self) -> usize {
        T::needs(self)
    }
    fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, Self::Error> {
        T::step(self, urgencies, dt)
    }
    fn support(&self, need: usize) -> Option<f32> {
        T::support(self, need)
    }
}

#[cfg(feature = "alloc")]
impl<T: DecisionMaker + ?Sized> DecisionMaker for alloc::boxed::Box<T> {
    fn needs(&self) -> usize {
        T::needs(self)
    }
    fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, Self::Error> {
        T::step(self, urgencies, dt)
    }
    fn support(&self, need: usize) -> Option<f32> {
        T::support(self, need)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn need_set_basics() {
        let mut s = NeedSet::new();
        assert!(s.is_empty());
        assert!(s.insert(3));
        assert!(s.insert(0));
        assert!(!s.insert(MAX_NEEDS));
        assert_eq!(s.len(), 2);
        assert!(s.contains(3) && s.contains(0) && !s.contains(1) && !s.contains(99));
        let mut it = s.iter();
        assert_eq!(it.len(), 2);
        assert_eq!((it.next(), it.next(), it.next()), (Some(0), Some(3), None));
        s.remove(3);
        s.remove(99);
        assert_eq!(s.bits(), 1);
        assert_eq!(
            [1usize, 31, 40].into_iter().collect::<NeedSet>().bits(),
            (1 << 1) | (1 << 31)
        );
    }

    #[test]
    fn check_urgencies_kinds() {
        assert!(check_urgencies(0, &[]).is_ok());
        assert_eq!(check_urgencies(1, &[-0.0]), Ok(()));
        assert_eq!(
            check_urgencies(1, &[-1.0]).unwrap_err().kind(),
            ErrorKind::NegativeUrgency
        );
        assert_eq!(
            check_urgencies(2, &[f32::INFINITY, 0.0]).unwrap_err(),
            DecisionError::non_finite(0)
        );
        assert_eq!(
            check_urgencies(3, &[0.0]).unwrap_err().kind(),
            ErrorKind::WrongNeedCount
        );
    }

    #[test]
    fn need_out_of_range_names_the_index_and_the_needs() {
        let e = DecisionError::need_out_of_range(5, 3);
        assert_eq!(
            (e.kind(), e.need(), e.need_count(), e.counts()),
            (ErrorKind::NeedOutOfRange, Some(5), Some(3), None)
        );
        assert_eq!(
            std::format!("{e}"),
            "need index 5 out of range: 3 needs, indices 0 to 2"
        );
        assert_eq!(
            std::format!("{}", DecisionError::need_out_of_range(1, 1)),
            "need index 1 out of range: 1 need, index 0"
        );
        assert_eq!(
            std::format!("{}", DecisionError::need_out_of_range(0, 0)),
            "need index 0 out of range: there are no needs"
        );
        assert_eq!(DecisionError::wrong_need_count(2, 3).need_count(), Some(2));
        assert_eq!(DecisionError::negative(0).need_count(), None);
    }
}
