//! The error type of this crate: [`SensorError`], classified by [`ErrorKind`].

use core::fmt;

/// A portable classification of what went wrong with a sensor value or configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ErrorKind {
    /// A reading or a parameter is NaN or infinite.
    NonFinite,
    /// A value is negative where only non-negative values make sense.
    Negative,
    /// A configuration is inconsistent (limits reversed, a non-positive baseline, ...).
    InvalidConfig,
    /// A slice has the wrong length, or an index is out of range.
    DimensionMismatch,
    /// A user mapping returned an urgency that is NaN, infinite or negative.
    InvalidUrgency,
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::NonFinite => "value is NaN or infinite",
            ErrorKind::Negative => "value is negative",
            ErrorKind::InvalidConfig => "invalid configuration",
            ErrorKind::DimensionMismatch => "wrong length or index out of range",
            ErrorKind::InvalidUrgency => {
                "mapping produced an urgency that is not finite and non-negative"
            }
        })
    }
}

/// An error of this crate: its [`kind`](SensorError::kind) and a short static description of
/// *which* value or parameter was wrong (e.g. `"reading"`, `"limits"`, `"baseline"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SensorError {
    kind: ErrorKind,
    what: &'static str,
}

impl SensorError {
    /// An error of `kind` about the value or parameter named `what`.
    pub const fn new(kind: ErrorKind, what: &'static str) -> Self {
        SensorError { kind, what }
    }

    /// The portable kind of this error.
    pub const fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// Which value or parameter was wrong.
    pub const fn what(&self) -> &'static str {
        self.what
    }

    pub(crate) const fn non_finite(what: &'static str) -> Self {
        Self::new(ErrorKind::NonFinite, what)
    }

    pub(crate) const fn config(what: &'static str) -> Self {
        Self::new(ErrorKind::InvalidConfig, what)
    }
}

impl fmt::Display for SensorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.what, self.kind)
    }
}

impl core::error::Error for SensorError {}

/// `Ok(v)` if `v` is finite, else a [`ErrorKind::NonFinite`] error about `what`.
pub(crate) fn finite(v: f32, what: &'static str) -> Result<f32, SensorError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(SensorError::non_finite(what))
    }
}
