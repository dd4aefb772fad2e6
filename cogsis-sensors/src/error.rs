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

/// The most values a [`SensorError`] carries (a value and the two limits it broke).
pub const MAX_ERROR_VALUES: usize = 3;

/// What a value reported by a [`SensorError`] is: the value checked or a limit it was
/// checked against. A closed list rather than a string keeps the error small (it is returned
/// by value everywhere, and nested in other crates' errors).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ValueName {
    /// The value that was checked (`given`).
    Given,
    /// A lower limit (`min`).
    Min,
    /// An upper limit (`max`).
    Max,
    /// A start value (`start`).
    Start,
    /// A current value (`value`).
    Value,
    /// A fail point (`fail point`).
    FailPoint,
    /// The sensor value a mapping was given (`sensor value`).
    SensorValue,
    /// What a mapping returned (`result`).
    Result,
    /// The number of channels of a reading (`channels`).
    Channels,
    /// A distance (`distance`).
    Distance,
    /// A bearing (`bearing`).
    Bearing,
}

impl ValueName {
    /// The name as messages print it.
    pub const fn as_str(self) -> &'static str {
        match self {
            ValueName::Given => "given",
            ValueName::Min => "min",
            ValueName::Max => "max",
            ValueName::Start => "start",
            ValueName::Value => "value",
            ValueName::FailPoint => "fail point",
            ValueName::SensorValue => "sensor value",
            ValueName::Result => "result",
            ValueName::Channels => "channels",
            ValueName::Distance => "distance",
            ValueName::Bearing => "bearing",
        }
    }
}

impl fmt::Display for ValueName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An error of this crate: its [`kind`](SensorError::kind), a short static description of
/// *which* value or parameter was wrong (e.g. `"reading"`, `"limits: min above max"`), and,
/// where the check has them, the index of the offending element and the values involved.
///
/// `Display` puts the kind first, as the other CogSis crates do:
///
/// ```
/// use cogsis_sensors::presets;
///
/// let mut bad = presets::CONFLICT_TEMPERATURE;
/// bad.min = 70.0; // above max
/// assert_eq!(
///     bad.validate().unwrap_err().to_string(),
///     "invalid configuration: limits: min above max: min 70, max 60"
/// );
/// let err = cogsis_sensors::check_finite(&[1.0, f32::NAN], "colour reading").unwrap_err();
/// assert_eq!(err.to_string(), "value is NaN or infinite: colour reading[1]: given NaN");
/// assert_eq!(err.index(), Some(1));
/// ```
///
/// Equality compares the values bit for bit, so an error about a NaN equals itself.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SensorError {
    kind: ErrorKind,
    what: &'static str,
    index: Option<usize>,
    values: [Option<(ValueName, f32)>; MAX_ERROR_VALUES],
}

impl SensorError {
    /// An error of `kind` about the value or parameter named `what`.
    pub const fn new(kind: ErrorKind, what: &'static str) -> Self {
        SensorError {
            kind,
            what,
            index: None,
            values: [None; MAX_ERROR_VALUES],
        }
    }

    /// The same error, about element `index` of the slice or array named by `what`.
    #[must_use]
    pub const fn with_index(mut self, index: usize) -> Self {
        self.index = Some(index);
        self
    }

    /// The same error, also reporting `value` under `name` ([`ValueName::Given`] for the
    /// value that was checked, [`ValueName::Min`] and [`ValueName::Max`] for the limits it
    /// was checked against). Beyond [`MAX_ERROR_VALUES`] values, further ones are dropped.
    #[must_use]
    pub const fn with_value(mut self, name: ValueName, value: f32) -> Self {
        let mut i = 0;
        while i < MAX_ERROR_VALUES {
            if self.values[i].is_none() {
                self.values[i] = Some((name, value));
                return self;
            }
            i += 1;
        }
        self
    }

    /// The portable kind of this error.
    pub const fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// Which value or parameter was wrong.
    pub const fn what(&self) -> &'static str {
        self.what
    }

    /// The index of the offending element, for a check over a slice or an array.
    pub const fn index(&self) -> Option<usize> {
        self.index
    }

    /// The values the check reports, each with its name, in order: first the value checked
    /// (usually [`ValueName::Given`]), then the limits it was checked against.
    pub fn values(&self) -> impl Iterator<Item = (ValueName, f32)> + '_ {
        self.values.iter().flatten().copied()
    }

    /// The value checked: the first of [`values`](Self::values), if any.
    pub const fn value(&self) -> Option<f32> {
        match self.values[0] {
            Some((_, v)) => Some(v),
            None => None,
        }
    }

    /// What was wrong without the kind: `what`, the index, the values
    /// (`"limits: min above max: min 70, max 60"`), for wrappers that print a kind of their
    /// own.
    pub fn detail(&self) -> impl fmt::Display + '_ {
        Detail(self)
    }

    pub(crate) const fn non_finite(what: &'static str) -> Self {
        Self::new(ErrorKind::NonFinite, what)
    }

    pub(crate) const fn config(what: &'static str) -> Self {
        Self::new(ErrorKind::InvalidConfig, what)
    }
}

impl PartialEq for SensorError {
    fn eq(&self, other: &Self) -> bool {
        // Bitwise on the values: an equivalence (NaN == NaN), hence `Eq`.
        let bits = |e: &SensorError| e.values.map(|v| v.map(|(n, x)| (n, x.to_bits())));
        self.kind == other.kind
            && self.what == other.what
            && self.index == other.index
            && bits(self) == bits(other)
    }
}

impl Eq for SensorError {}

/// [`SensorError::detail`].
struct Detail<'a>(&'a SensorError);

impl fmt::Display for Detail<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let e = self.0;
        f.write_str(e.what)?;
        if let Some(i) = e.index {
            write!(f, "[{i}]")?;
        }
        let mut sep = ": ";
        for (name, v) in e.values() {
            write!(f, "{sep}{name} ")?;
            write_number(f, v)?;
            sep = ", ";
        }
        Ok(())
    }
}

/// A value as messages show it: plain where that is short (`0.225`, `60`), in exponent form
/// otherwise (`1e-30`, `3.4028235e38`), never a 39-digit integer or 45 decimal places.
fn write_number(f: &mut fmt::Formatter<'_>, v: f32) -> fmt::Result {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&a) {
        write!(f, "{v}")
    } else {
        write!(f, "{v:e}")
    }
}

impl fmt::Display for SensorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.kind, self.detail())
    }
}

impl core::error::Error for SensorError {}

/// `Ok(v)` if `v` is finite, else a [`ErrorKind::NonFinite`] error about `what`, giving `v`.
pub(crate) fn finite(v: f32, what: &'static str) -> Result<f32, SensorError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(SensorError::non_finite(what).with_value(ValueName::Given, v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        ChangeDetector, Crossing, HomeostaticConfig, ThresholdDetector, Urgency, UrgencyMapping,
        Zone, presets,
    };
    use std::string::{String, ToString};

    fn text(e: SensorError) -> String {
        e.to_string()
    }

    /// Kind first, as in the other CogSis crates, then what was wrong with its values (the
    /// kind used to come last and the values were missing).
    #[test]
    fn messages_put_the_kind_first_and_give_the_values() {
        let base = presets::CONFLICT_TEMPERATURE;
        let cases: [(HomeostaticConfig, &str); 6] = [
            (
                HomeostaticConfig { min: 70.0, ..base },
                "invalid configuration: limits: min above max: min 70, max 60",
            ),
            (
                HomeostaticConfig { start: 5.0, ..base },
                "invalid configuration: start outside the limits: start 5, min 10, max 60",
            ),
            (
                HomeostaticConfig { rise: -1.0, ..base },
                "invalid configuration: rise must be non-negative: given -1",
            ),
            (
                HomeostaticConfig { fall: -2.5, ..base },
                "invalid configuration: fall must be non-negative: given -2.5",
            ),
            (
                HomeostaticConfig {
                    max: f32::INFINITY,
                    ..base
                },
                "value is NaN or infinite: max: given inf",
            ),
            (
                HomeostaticConfig {
                    start: f32::NAN,
                    ..base
                },
                "value is NaN or infinite: start: given NaN",
            ),
        ];
        for (config, want) in cases {
            assert_eq!(text(config.validate().unwrap_err()), want);
        }
        assert_eq!(
            text(ChangeDetector::new(-1.0).unwrap_err()),
            "invalid configuration: min change must be positive: given -1"
        );
        assert_eq!(
            text(ChangeDetector::new(f32::NAN).unwrap_err()),
            "value is NaN or infinite: min change: given NaN"
        );
        assert_eq!(
            text(ThresholdDetector::new(Crossing::Above, 1.0, -0.5).unwrap_err()),
            "invalid configuration: detector hysteresis must be non-negative: given -0.5"
        );
        assert_eq!(
            text(
                UrgencyMapping::Excess { baseline: -3.0 }
                    .urgency(1.0)
                    .unwrap_err()
            ),
            "invalid configuration: urgency mapping: Excess baseline must be finite and positive: given -3"
        );
        assert_eq!(
            text(UrgencyMapping::Identity.urgency(-2.0).unwrap_err()),
            "value is negative: sensor value (identity mapping): given -2"
        );
        assert_eq!(
            text(UrgencyMapping::Custom(|v| -v).urgency(4.0).unwrap_err()),
            "mapping produced an urgency that is not finite and non-negative: \
             custom mapping result: sensor value 4, result -4"
        );
        let far = Zone {
            channel: 5,
            above: 1.0,
        };
        assert_eq!(
            text(far.contains(&[0.0; 3]).unwrap_err()),
            "wrong length or index out of range: zone channel: given 5, channels 3"
        );
        let e = crate::check_finite(&[1.0, 2.0, f32::NEG_INFINITY], "colour reading").unwrap_err();
        assert_eq!(
            text(e),
            "value is NaN or infinite: colour reading[2]: given -inf"
        );
        assert_eq!((e.index(), e.value()), (Some(2), Some(f32::NEG_INFINITY)));
        assert_eq!(e.detail().to_string(), "colour reading[2]: given -inf");
        // Extreme values print in exponent form, never as 39 digits.
        let e = ChangeDetector::new(-3e38).unwrap_err();
        assert_eq!(
            text(e),
            "invalid configuration: min change must be positive: given -3e38"
        );
        let tiny = HomeostaticConfig {
            start: 1e-30,
            min: 1e-30,
            max: 1e-31,
            ..base
        };
        assert_eq!(
            text(tiny.validate().unwrap_err()),
            "invalid configuration: limits: min above max: min 1e-30, max 1e-31"
        );
    }

    #[test]
    fn values_and_equality() {
        let e = SensorError::new(ErrorKind::InvalidConfig, "x")
            .with_value(ValueName::Given, 1.0)
            .with_value(ValueName::Min, f32::NAN)
            .with_value(ValueName::Max, 3.0)
            .with_value(ValueName::Value, 4.0);
        assert_eq!(
            e.values().collect::<std::vec::Vec<_>>().len(),
            MAX_ERROR_VALUES
        );
        assert_eq!(
            e.to_string(),
            "invalid configuration: x: given 1, min NaN, max 3"
        );
        assert_eq!(e, e, "NaN values compare bit for bit");
        assert_ne!(e, e.with_index(0));
        assert_ne!(e, SensorError::new(ErrorKind::InvalidConfig, "x"));
        assert_eq!(SensorError::new(ErrorKind::NonFinite, "y").value(), None);
    }

    #[test]
    fn mapping_validation() {
        for good in [
            UrgencyMapping::CHARGE,
            UrgencyMapping::WARMTH,
            UrgencyMapping::HEAT,
            UrgencyMapping::Identity,
            UrgencyMapping::Custom(|v| v),
        ] {
            assert!(good.validate().is_ok(), "{good:?}");
        }
        for baseline in [0.0, -1.0, f32::NAN, f32::INFINITY, -0.0] {
            for m in [
                UrgencyMapping::Deficit { baseline },
                UrgencyMapping::Excess { baseline },
            ] {
                let e = m.validate().unwrap_err();
                assert_eq!(e.kind(), ErrorKind::InvalidConfig, "{m:?}");
                assert_eq!(e.value().map(f32::to_bits), Some(baseline.to_bits()));
                // urgency() refuses the same mapping with the same error.
                assert_eq!(m.urgency(1.0).unwrap_err(), e);
            }
        }
    }
}
