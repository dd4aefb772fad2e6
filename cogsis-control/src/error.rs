//! Errors of this crate: [`ConfigError`] for constructors, [`ControlError`] for a control tick.

use core::fmt;

use cogsis_sensors::SensorError;

/// An invalid configuration given to a constructor; [`what`](ConfigError::what) says which
/// parameter and why.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ConfigError {
    what: &'static str,
}

impl ConfigError {
    /// An error about the parameter described by `what`.
    pub const fn new(what: &'static str) -> Self {
        ConfigError { what }
    }

    /// Which parameter was wrong, and why.
    pub const fn what(&self) -> &'static str {
        self.what
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid configuration: {}", self.what)
    }
}

impl core::error::Error for ConfigError {}

impl From<SensorError> for ConfigError {
    fn from(e: SensorError) -> Self {
        ConfigError::new(e.what())
    }
}

/// A portable classification of [`ControlError`]s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ControlErrorKind {
    /// The tick input was bad (a NaN or infinite value, an invalid obstacle, a value the need's
    /// urgency mapping rejects). Nothing changed.
    Input,
    /// The decision maker failed.
    Decision,
    /// The internal image failed.
    Image,
    /// The actuator failed.
    Actuator,
}

/// What went wrong in a control tick, generic over the errors of the decision maker (`DE`),
/// the internal image (`IE`) and the actuator (`AE`).
///
/// An [`Input`](ControlError::Input) error is detected before anything changes. A component
/// error leaves the components that ran before it advanced (the decision maker steps before the
/// image is read, the actuator is driven last).
#[derive(Debug, Clone, PartialEq)]
pub enum ControlError<DE, IE, AE> {
    /// Bad tick input.
    Input(SensorError),
    /// The decision maker's error.
    Decision(DE),
    /// The internal image's error.
    Image(IE),
    /// The actuator's error.
    Actuator(AE),
}

impl<DE, IE, AE> ControlError<DE, IE, AE> {
    /// The portable kind.
    pub const fn kind(&self) -> ControlErrorKind {
        match self {
            ControlError::Input(_) => ControlErrorKind::Input,
            ControlError::Decision(_) => ControlErrorKind::Decision,
            ControlError::Image(_) => ControlErrorKind::Image,
            ControlError::Actuator(_) => ControlErrorKind::Actuator,
        }
    }
}

impl<DE: fmt::Debug, IE: fmt::Debug, AE: fmt::Debug> fmt::Display for ControlError<DE, IE, AE> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::Input(e) => write!(f, "bad tick input: {e}"),
            ControlError::Decision(e) => write!(f, "decision maker: {e:?}"),
            ControlError::Image(e) => write!(f, "internal image: {e:?}"),
            ControlError::Actuator(e) => write!(f, "actuator: {e:?}"),
        }
    }
}

impl<DE: fmt::Debug, IE: fmt::Debug, AE: fmt::Debug> core::error::Error
    for ControlError<DE, IE, AE>
{
}
