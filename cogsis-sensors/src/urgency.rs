//! From a sensor value to a need's *urgency*, the input of a decision maker
//! ([reference model §2](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#2-from-sensor-values-to-urgency)).
//!
//! An urgency is a finite, non-negative number: `0` means the need is satisfied, larger means
//! more pressing. For the flocking CDM it is the strength of the need's attractor.
//!
//! | mapping | urgency | paper use |
//! |---|---|---|
//! | [`Deficit { baseline }`](UrgencyMapping::Deficit) | `max(baseline / (2v) − 1, 0)` | charge (baseline 20), warmth in the homeostasis setup (baseline 45) |
//! | [`Excess { baseline }`](UrgencyMapping::Excess) | `max(v / baseline − 1, 0)` | heat in the conflict setup (baseline 45) |
//! | [`Identity`](UrgencyMapping::Identity) | `v` | the threshold control arm (see below) |
//! | [`Custom(f)`](UrgencyMapping::Custom) | `f(v)` | your own |
//!
//! **The threshold arm uses `Identity`.** A decision maker only sees urgencies. The paper's
//! control case thresholds the *raw* sensor value (charge < 2.5, warmth < 20, heat > 25), and
//! the heat mapping `Excess { baseline: 45 }` is `0` for every temperature below 45, so a
//! threshold on urgency could not express "T > 25". The threshold arm is therefore configured
//! with `Identity` for every need, and its rules are written on the raw values.
//!
//! ```
//! use cogsis_sensors::{Urgency, UrgencyMapping};
//!
//! let charge = UrgencyMapping::CHARGE;
//! assert_eq!(charge.urgency(5.0)?, 1.0); // 20 / 10 - 1
//! assert_eq!(charge.urgency(12.0)?, 0.0); // satisfied
//! let heat = UrgencyMapping::HEAT;
//! assert_eq!(heat.urgency(30.0)?, 0.0);
//! assert!((heat.urgency(54.0)? - 0.2).abs() < 1e-6);
//! // A user's own mapping, e.g. a linear ramp:
//! let ramp = UrgencyMapping::Custom(|v| (3.0 - v).max(0.0));
//! assert_eq!(ramp.urgency(1.0)?, 2.0);
//! assert!(charge.urgency(f32::NAN).is_err());
//! # Ok::<(), cogsis_sensors::SensorError>(())
//! ```

use crate::error::{ErrorKind, SensorError, ValueName, finite};

/// The largest urgency [`UrgencyMapping::Deficit`] returns: the saturation for a value at or
/// near zero (an empty store). Above the paper's largest value, `20 / 0.02 − 1 = 999` at the
/// charge floor of 0.01.
pub const MAX_URGENCY: f32 = 1000.0;

/// Anything that maps a sensor value to an urgency. Implement it for your own mapping; the
/// controller of `cogsis-control` takes an [`UrgencyMapping`], whose
/// [`Custom`](UrgencyMapping::Custom) variant holds a plain function.
pub trait Urgency {
    /// The urgency of the need whose sensor reads `value`: finite and non-negative, or an
    /// error saying what was wrong (a NaN or infinite `value` is [`ErrorKind::NonFinite`]).
    fn urgency(&self, value: f32) -> Result<f32, SensorError>;
}

/// The mappings of the [reference model §2](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#2-from-sensor-values-to-urgency) and room for a user's own (see the
/// [module docs](self)).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum UrgencyMapping {
    /// A need to *restore* a deficit: `max(baseline / (2v) − 1, 0)`, zero once
    /// `v ≥ baseline / 2`. A value `v ≤ 0` (or one so small the quotient overflows)
    /// saturates at [`MAX_URGENCY`]; the result is always at most `MAX_URGENCY`.
    Deficit {
        /// Calibration baseline (`> 0`, finite): 20 for charge, 45 for temperature.
        baseline: f32,
    },
    /// A need to *avoid* an excess: `max(v / baseline − 1, 0)`, zero up to `v = baseline`.
    Excess {
        /// Calibration baseline (`> 0`, finite): 45 for temperature.
        baseline: f32,
    },
    /// The raw value itself, for decision makers that threshold raw values (the paper's
    /// control arm). A negative value is an error of kind [`ErrorKind::Negative`], since
    /// urgencies are non-negative: shift such a sensor with a `Custom` mapping.
    Identity,
    /// A user's function. Its result must be finite and non-negative, else the error kind
    /// is [`ErrorKind::InvalidUrgency`]. (Not serializable: skipped by serde.)
    #[cfg_attr(feature = "serde", serde(skip))]
    Custom(fn(f32) -> f32),
}

impl UrgencyMapping {
    /// Charge in the paper: `Deficit { baseline: 20 }`.
    pub const CHARGE: UrgencyMapping = UrgencyMapping::Deficit { baseline: 20.0 };
    /// Warmth (homeostasis setup): `Deficit { baseline: 45 }`.
    pub const WARMTH: UrgencyMapping = UrgencyMapping::Deficit { baseline: 45.0 };
    /// Heat (conflict setup): `Excess { baseline: 45 }`.
    pub const HEAT: UrgencyMapping = UrgencyMapping::Excess { baseline: 45.0 };

    /// Checks the mapping's parameters: the `baseline` of [`Deficit`](Self::Deficit) and
    /// [`Excess`](Self::Excess) finite and `> 0`. [`Identity`](Self::Identity) and
    /// [`Custom`](Self::Custom) have none (a custom function's results are checked as it
    /// runs). [`urgency`](Urgency::urgency) makes the same check, so a mapping that passes
    /// fails only on the value it is given.
    ///
    /// ```
    /// use cogsis_sensors::{error::ErrorKind, UrgencyMapping};
    ///
    /// assert!(UrgencyMapping::CHARGE.validate().is_ok());
    /// let err = UrgencyMapping::Deficit { baseline: 0.0 }.validate().unwrap_err();
    /// assert_eq!((err.kind(), err.value()), (ErrorKind::InvalidConfig, Some(0.0)));
    /// assert_eq!(
    ///     err.to_string(),
    ///     "invalid configuration: urgency mapping: Deficit baseline must be finite and positive: given 0"
    /// );
    /// ```
    pub fn validate(&self) -> Result<(), SensorError> {
        match *self {
            UrgencyMapping::Deficit { baseline } => Self::check_baseline(
                baseline,
                "urgency mapping: Deficit baseline must be finite and positive",
            ),
            UrgencyMapping::Excess { baseline } => Self::check_baseline(
                baseline,
                "urgency mapping: Excess baseline must be finite and positive",
            ),
            UrgencyMapping::Identity | UrgencyMapping::Custom(_) => Ok(()),
        }
    }

    fn check_baseline(baseline: f32, what: &'static str) -> Result<(), SensorError> {
        if baseline.is_finite() && baseline > 0.0 {
            Ok(())
        } else {
            Err(SensorError::new(ErrorKind::InvalidConfig, what)
                .with_value(ValueName::Given, baseline))
        }
    }
}

impl Urgency for UrgencyMapping {
    fn urgency(&self, value: f32) -> Result<f32, SensorError> {
        let v = finite(value, "sensor value")?;
        self.validate()?;
        match *self {
            UrgencyMapping::Deficit { baseline: b } => {
                if v <= 0.0 {
                    return Ok(MAX_URGENCY);
                }
                let u = b / (2.0 * v) - 1.0;
                // `u` may be +inf for a subnormal `v`: saturate.
                Ok(u.clamp(0.0, MAX_URGENCY))
            }
            UrgencyMapping::Excess { baseline: b } => {
                // v and b finite, b > 0: v / b can still overflow for huge v / tiny b.
                Ok((v / b - 1.0).clamp(0.0, f32::MAX))
            }
            UrgencyMapping::Identity => {
                if v < 0.0 {
                    Err(
                        SensorError::new(ErrorKind::Negative, "sensor value (identity mapping)")
                            .with_value(ValueName::Given, v),
                    )
                } else {
                    Ok(v + 0.0) // -0.0 becomes +0.0
                }
            }
            UrgencyMapping::Custom(f) => {
                let u = f(v);
                if u.is_finite() && u >= 0.0 {
                    Ok(u + 0.0)
                } else {
                    Err(
                        SensorError::new(ErrorKind::InvalidUrgency, "custom mapping result")
                            .with_value(ValueName::SensorValue, v)
                            .with_value(ValueName::Result, u),
                    )
                }
            }
        }
    }
}

impl<T: Urgency + ?Sized> Urgency for &T {
    fn urgency(&self, value: f32) -> Result<f32, SensorError> {
        T::urgency(self, value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn paper_values() {
        let c = UrgencyMapping::CHARGE;
        assert_eq!(c.urgency(10.0).unwrap(), 0.0);
        assert_eq!(c.urgency(2.5).unwrap(), 3.0);
        assert!((c.urgency(0.01).unwrap() - 999.0).abs() < 0.01);
        assert_eq!(c.urgency(0.0).unwrap(), MAX_URGENCY);
        assert_eq!(c.urgency(-1.0).unwrap(), MAX_URGENCY);
        assert_eq!(c.urgency(1e-30).unwrap(), MAX_URGENCY);
        let w = UrgencyMapping::WARMTH;
        assert_eq!(w.urgency(10.0).unwrap(), 1.25);
        assert_eq!(w.urgency(22.5).unwrap(), 0.0);
        let h = UrgencyMapping::HEAT;
        assert_eq!(h.urgency(45.0).unwrap(), 0.0);
        assert_eq!(h.urgency(90.0).unwrap(), 1.0);
        assert_eq!(UrgencyMapping::Identity.urgency(2.5).unwrap(), 2.5);
    }

    #[test]
    fn error_kinds() {
        let bad = UrgencyMapping::Deficit { baseline: 0.0 };
        assert_eq!(
            bad.urgency(1.0).unwrap_err().kind(),
            ErrorKind::InvalidConfig
        );
        let bad = UrgencyMapping::Excess { baseline: f32::NAN };
        assert_eq!(
            bad.urgency(1.0).unwrap_err().kind(),
            ErrorKind::InvalidConfig
        );
        assert_eq!(
            UrgencyMapping::Identity.urgency(-1.0).unwrap_err().kind(),
            ErrorKind::Negative
        );
        let nan = UrgencyMapping::Custom(|_| f32::NAN);
        assert_eq!(
            nan.urgency(1.0).unwrap_err().kind(),
            ErrorKind::InvalidUrgency
        );
        let neg = UrgencyMapping::Custom(|v| -v);
        assert_eq!(
            neg.urgency(1.0).unwrap_err().kind(),
            ErrorKind::InvalidUrgency
        );
        assert_eq!(
            UrgencyMapping::HEAT
                .urgency(f32::NEG_INFINITY)
                .unwrap_err()
                .kind(),
            ErrorKind::NonFinite
        );
    }

    fn mappings() -> [UrgencyMapping; 5] {
        [
            UrgencyMapping::CHARGE,
            UrgencyMapping::WARMTH,
            UrgencyMapping::HEAT,
            UrgencyMapping::Identity,
            UrgencyMapping::Custom(|v| v * v),
        ]
    }

    proptest! {
        /// Every mapping gives either an error or a finite, non-negative urgency, for any f32
        /// bit pattern (NaN, ±∞, subnormals included); non-finite inputs are always errors.
        #[test]
        fn any_input_is_finite_or_error(bits in any::<u32>()) {
            let v = f32::from_bits(bits);
            for m in mappings() {
                match m.urgency(v) {
                    Ok(u) => prop_assert!(u.is_finite() && u >= 0.0 && u.is_sign_positive(), "{m:?} {v} -> {u}"),
                    Err(e) => prop_assert!(
                        !v.is_finite() || v < 0.0 || e.kind() == ErrorKind::InvalidUrgency,
                        "{m:?} {v}: {e}"
                    ),
                }
                if !v.is_finite() {
                    prop_assert_eq!(m.urgency(v).unwrap_err().kind(), ErrorKind::NonFinite);
                }
            }
        }

        /// Deficit urgency falls as the value rises; excess urgency rises with it.
        #[test]
        fn monotone(a in 0.0f32..100.0, b in 0.0f32..100.0) {
            let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
            let c = UrgencyMapping::CHARGE;
            prop_assert!(c.urgency(lo).unwrap() >= c.urgency(hi).unwrap());
            let h = UrgencyMapping::HEAT;
            prop_assert!(h.urgency(lo).unwrap() <= h.urgency(hi).unwrap());
        }
    }
}
