//! Errors of this crate: [`ConfigError`] for constructors, [`ControlError`] for a control tick,
//! and [`SetupError`], the one error a robot's setup code can `?` every CogSis constructor
//! into.

use core::fmt;

use cogsis_sensors::SensorError;
use cogsis_sensors::error::ErrorKind as SensorErrorKind;

use crate::ensemble::EnsembleConfigError;

/// An invalid configuration given to a constructor of this crate;
/// [`what`](ConfigError::what) says which parameter and what it must be, and, where the
/// error is about a count or a number, [`expected`](ConfigError::expected),
/// [`given`](ConfigError::given) and [`value`](ConfigError::value) say what was expected and
/// what was given. An error about one element of an array field (`needs[1]`,
/// `learning.internal_rise[0]`) names it with [`field`](ConfigError::field) and
/// [`index`](ConfigError::index); one found by a sensor check (a need's urgency mapping)
/// keeps that [`SensorError`] as its [`sensor_error`](ConfigError::sensor_error) and
/// [`source`](core::error::Error::source).
///
/// ```
/// use cogsis_cdm::{Flock, FlockConfig};
/// use cogsis_control::{paper, CogsisController, LastCommand};
///
/// // A three-need flock in a controller built for the paper's two needs.
/// let three = FlockConfig::<f32>::with_needs(3)?;
/// let flock = Flock::<f32, 15, 0, 4>::seeded(&three, 1)?;
/// let memory = paper::memory(None)?;
/// let err = CogsisController::new(flock, memory, LastCommand::default(), paper::conflict_cdm_config())
///     .unwrap_err();
/// assert_eq!((err.expected(), err.given()), (Some(2), Some(3)));
/// assert_eq!(
///     err.to_string(),
///     "invalid configuration: the decision maker's number of needs must equal the \
///      controller's NEEDS: expected 2, given 3"
/// );
/// # Ok::<(), cogsis_control::SetupError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfigError {
    what: &'static str,
    /// The array field and the element's index.
    element: Option<(&'static str, usize)>,
    given: Given,
}

/// What a [`ConfigError`] reports besides its text; one of them at most, which keeps the
/// error small (it is returned by value from every constructor).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Given {
    Nothing,
    Counts { expected: usize, given: usize },
    Value(f32),
    Sensor(SensorError),
}

impl ConfigError {
    /// An error about the parameter described by `what`.
    pub const fn new(what: &'static str) -> Self {
        ConfigError {
            what,
            element: None,
            given: Given::Nothing,
        }
    }

    /// An error about a count: `expected` was required, `given` was given.
    pub const fn counts(what: &'static str, expected: usize, given: usize) -> Self {
        ConfigError {
            given: Given::Counts { expected, given },
            ..Self::new(what)
        }
    }

    /// An error about a number: the parameter was given `value`.
    pub const fn value_of(what: &'static str, value: f32) -> Self {
        ConfigError {
            given: Given::Value(value),
            ..Self::new(what)
        }
    }

    /// An error about element `index` of the array field `field`, which was given `value`;
    /// `what` is what the element must be. Shown as `invalid configuration:
    /// learning.internal_rise[0] must be finite and positive: given -1`.
    pub const fn element(
        field: &'static str,
        index: usize,
        what: &'static str,
        value: f32,
    ) -> Self {
        Self::value_of(what, value).at(field, index)
    }

    /// A sensor check's error about element `index` of the array field `field` (a need's
    /// urgency mapping: `needs[1]`), kept as the [`sensor_error`](Self::sensor_error).
    pub const fn sensor_element(field: &'static str, index: usize, error: SensorError) -> Self {
        ConfigError {
            given: Given::Sensor(error),
            ..Self::new("")
        }
        .at(field, index)
    }

    /// The same error, about element `index` of the array field `field`.
    pub(crate) const fn at(self, field: &'static str, index: usize) -> Self {
        ConfigError {
            element: Some((field, index)),
            ..self
        }
    }

    /// Which parameter was wrong, and what it must be. For an error about an element of an
    /// array field, what the element must be (the field is [`field`](Self::field)); for one
    /// from a sensor check, the sensor error's [`what`](SensorError::what).
    pub const fn what(&self) -> &'static str {
        match (self.what.is_empty(), self.given) {
            (true, Given::Sensor(e)) => e.what(),
            _ => self.what,
        }
    }

    /// For an error about an element of an array field: the field (`"needs"`,
    /// `"learning.internal_rise"`).
    pub const fn field(&self) -> Option<&'static str> {
        match self.element {
            Some((field, _)) => Some(field),
            None => None,
        }
    }

    /// For an error about an element of an array field: the element's index.
    pub const fn index(&self) -> Option<usize> {
        match self.element {
            Some((_, index)) => Some(index),
            None => None,
        }
    }

    /// For an error found by a sensor check (a need's urgency mapping, or a [`SensorError`]
    /// converted with `From`): that error, with its kind and values.
    pub const fn sensor_error(&self) -> Option<SensorError> {
        match self.given {
            Given::Sensor(e) => Some(e),
            _ => None,
        }
    }

    /// For an error about a count: the count required.
    pub const fn expected(&self) -> Option<usize> {
        match self.given {
            Given::Counts { expected, .. } => Some(expected),
            _ => None,
        }
    }

    /// For an error about a count: the count given.
    pub const fn given(&self) -> Option<usize> {
        match self.given {
            Given::Counts { given, .. } => Some(given),
            _ => None,
        }
    }

    /// For an error about a number: the value given.
    pub const fn value(&self) -> Option<f32> {
        match self.given {
            Given::Value(v) => Some(v),
            _ => None,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("invalid configuration: ")?;
        let mut sep = "";
        if let Some((field, i)) = self.element {
            write!(f, "{field}[{i}]")?;
            sep = " ";
        }
        if !self.what.is_empty() {
            write!(f, "{sep}{}", self.what)?;
            sep = ": ";
        }
        match self.given {
            Given::Nothing => {}
            Given::Counts { expected, given } => write!(f, ": expected {expected}, given {given}")?,
            // As the sensor errors print values: short, or in exponent form.
            Given::Value(v) if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) => {
                write!(f, ": given {v}")?;
            }
            Given::Value(v) => write!(f, ": given {v:e}")?,
            Given::Sensor(e) => {
                f.write_str(sep)?;
                // "invalid configuration" is already said; any other kind is news.
                if e.kind() != SensorErrorKind::InvalidConfig {
                    write!(f, "{}: ", e.kind())?;
                }
                write!(f, "{}", e.detail())?;
            }
        }
        Ok(())
    }
}

impl core::error::Error for ConfigError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match &self.given {
            Given::Sensor(e) => Some(e),
            _ => None,
        }
    }
}

/// The fields as before (`what`, `expected`, `given`, `value`), then `field`, `index` and
/// `sensor`, each `null` when absent.
#[cfg(feature = "serde")]
impl serde::Serialize for ConfigError {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut s = serializer.serialize_struct("ConfigError", 7)?;
        s.serialize_field("what", self.what())?;
        s.serialize_field("expected", &self.expected())?;
        s.serialize_field("given", &self.given())?;
        s.serialize_field("value", &self.value())?;
        s.serialize_field("field", &self.field())?;
        s.serialize_field("index", &self.index())?;
        s.serialize_field("sensor", &self.sensor_error())?;
        s.end()
    }
}

/// Keeps the sensor error whole: its kind, what, index and values show in the message
/// (`invalid configuration: value is NaN or infinite: min change: given NaN`).
impl From<SensorError> for ConfigError {
    fn from(e: SensorError) -> Self {
        ConfigError {
            given: Given::Sensor(e),
            ..ConfigError::new("")
        }
    }
}

/// Any error a robot's setup can meet building the CogSis parts: the flock's
/// ([`cogsis_cdm::ConfigError`]), the memory's ([`cogsis_cmm::CmmError`]), a sensor's
/// ([`SensorError`]) or this crate's ([`ConfigError`], [`EnsembleConfigError`]). Each converts with `From`, so setup
/// code can `?` every constructor into it; [`source`](core::error::Error::source) gives the
/// original.
///
/// ```
/// use cogsis_cdm::{Flock, FlockConfig};
/// use cogsis_cmm::FixedCmm;
/// use cogsis_control::{paper, CogsisController, LastCommand, SetupError};
/// use cogsis_sensors::HomeostaticVariable;
///
/// fn setup() -> Result<paper::CdmController<LastCommand>, SetupError> {
///     let flock = Flock::<f32, 15>::seeded(&FlockConfig::default(), 1)?; // cogsis_cdm::ConfigError
///     let memory = FixedCmm::<2>::new(2, 3)?; // cogsis_cmm::CmmError
///     let _charge = HomeostaticVariable::new(cogsis_sensors::presets::CONFLICT_CHARGE)?; // SensorError
///     let config = paper::conflict_cdm_config();
///     Ok(CogsisController::new(flock, memory, LastCommand::default(), config)?) // ConfigError
/// }
/// assert!(setup().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum SetupError {
    /// The flock's configuration ([`cogsis_cdm::Flock::new`], `FlockConfig::validate`, ...).
    Flock(cogsis_cdm::ConfigError),
    /// The internal image's shape or contents ([`cogsis_cmm::FixedCmm::new`], `learn`, ...).
    Memory(cogsis_cmm::CmmError),
    /// A sensor's configuration ([`cogsis_sensors::HomeostaticVariable::new`], ...).
    Sensor(SensorError),
    /// A configuration of this crate (the controller, chromotaxis, threshold rules, the
    /// motivation selector).
    Control(ConfigError),
    /// An ensemble's members or rule ([`Ensemble::new`](crate::Ensemble::new),
    /// [`Combine::weighted`](crate::Combine::weighted)).
    Ensemble(EnsembleConfigError),
}

impl fmt::Display for SetupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SetupError::Flock(e) => write!(f, "setup: {e}"),
            SetupError::Memory(e) => write!(f, "setup: internal image: {e}"),
            SetupError::Sensor(e) => write!(f, "setup: sensor: {e}"),
            SetupError::Control(e) => write!(f, "setup: {e}"),
            SetupError::Ensemble(e) => write!(f, "setup: {e}"),
        }
    }
}

impl core::error::Error for SetupError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        Some(match self {
            SetupError::Flock(e) => e,
            SetupError::Memory(e) => e,
            SetupError::Sensor(e) => e,
            SetupError::Control(e) => e,
            SetupError::Ensemble(e) => e,
        })
    }
}

impl From<cogsis_cdm::ConfigError> for SetupError {
    fn from(e: cogsis_cdm::ConfigError) -> Self {
        SetupError::Flock(e)
    }
}

impl From<cogsis_cmm::CmmError> for SetupError {
    fn from(e: cogsis_cmm::CmmError) -> Self {
        SetupError::Memory(e)
    }
}

impl From<SensorError> for SetupError {
    fn from(e: SensorError) -> Self {
        SetupError::Sensor(e)
    }
}

impl From<ConfigError> for SetupError {
    fn from(e: ConfigError) -> Self {
        SetupError::Control(e)
    }
}

impl From<EnsembleConfigError> for SetupError {
    fn from(e: EnsembleConfigError) -> Self {
        SetupError::Ensemble(e)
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

/// `n` and `noun`, plural unless `n` is 1: "1 need", "2 needs".
pub(crate) struct Count(pub(crate) usize, pub(crate) &'static str);

impl fmt::Display for Count {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.0 == 1 { "" } else { "s" };
        write!(f, "{} {}{s}", self.0, self.1)
    }
}
