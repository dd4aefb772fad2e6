//! Internal homeostatic variables: battery charge, temperature, anything a robot must keep
//! within limits.
//!
//! A [`HomeostaticVariable`] is updated once per *sensor period* (2.25 s on the paper's robot).
//! Each period it falls by [`fall`](HomeostaticConfig::fall); while its source acts (the robot
//! sits in the charging light, under the warming lamp) it also rises by
//! [`rise`](HomeostaticConfig::rise). The value is then clamped to the limits, and the variable
//! reports failure once its optional fail point is crossed. The fall applies *every* period,
//! also while the source acts, as in the paper's tables (charging adds the rise on top of the
//! drain).
//!
//! ```
//! use cogsis_sensors::{presets, HomeostaticVariable, Status};
//!
//! let mut charge = HomeostaticVariable::new(presets::HOMEOSTASIS_CHARGE)?;
//! assert_eq!(charge.value(), 5.0);
//! charge.step(true)?; // under the charging lamp: 5.0 - 0.1 + 0.8
//! assert!((charge.value() - 5.7).abs() < 1e-6);
//! // Away from the lamp the battery drains 0.1 per period and fails below 0.1.
//! let mut periods = 0;
//! while charge.step(false)? == Status::Alive {
//!     periods += 1;
//! }
//! assert_eq!(periods, 56);
//! assert!(charge.is_failed());
//! # Ok::<(), cogsis_sensors::SensorError>(())
//! ```

use crate::error::{SensorError, ValueName, finite};

/// On which side of its fail point a variable fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum FailDirection {
    /// Fails when the value is strictly below the fail point (charge `< 0.1`).
    Below,
    /// Fails when the value is at or above the fail point (temperature `≥ 55`).
    AtOrAbove,
}

/// A fail point: the value and the side on which the variable fails.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FailPoint {
    /// The fail point's value.
    pub value: f32,
    /// On which side the variable fails.
    pub direction: FailDirection,
}

impl FailPoint {
    /// Whether `v` is on the failing side of this point.
    pub fn fails(&self, v: f32) -> bool {
        match self.direction {
            FailDirection::Below => v < self.value,
            FailDirection::AtOrAbove => v >= self.value,
        }
    }
}

/// The parameters of a [`HomeostaticVariable`] (one column of the paper's tables).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HomeostaticConfig {
    /// The value at the start of a run.
    pub start: f32,
    /// Added per period while the variable's source acts (`+ve delta`); `≥ 0`.
    pub rise: f32,
    /// Subtracted every period (`-ve delta`); `≥ 0`.
    pub fall: f32,
    /// Lower limit: the value never goes below it.
    pub min: f32,
    /// Upper limit: the value never goes above it.
    pub max: f32,
    /// The optional fail point.
    pub fail: Option<FailPoint>,
}

impl HomeostaticConfig {
    /// Checks the configuration: every number finite, `rise, fall ≥ 0`, `min ≤ start ≤ max`.
    ///
    /// ```
    /// use cogsis_sensors::{error::ErrorKind, presets};
    /// let mut bad = presets::CONFLICT_TEMPERATURE;
    /// bad.min = 70.0; // above max
    /// assert_eq!(bad.validate().unwrap_err().kind(), ErrorKind::InvalidConfig);
    /// ```
    pub fn validate(&self) -> Result<(), SensorError> {
        finite(self.start, "start")?;
        finite(self.rise, "rise")?;
        finite(self.fall, "fall")?;
        finite(self.min, "min")?;
        finite(self.max, "max")?;
        if let Some(fp) = self.fail {
            finite(fp.value, "fail point")?;
        }
        if self.rise < 0.0 {
            return Err(SensorError::config("rise must be non-negative")
                .with_value(ValueName::Given, self.rise));
        }
        if self.fall < 0.0 {
            return Err(SensorError::config("fall must be non-negative")
                .with_value(ValueName::Given, self.fall));
        }
        if self.min > self.max {
            return Err(SensorError::config("limits: min above max")
                .with_value(ValueName::Min, self.min)
                .with_value(ValueName::Max, self.max));
        }
        if self.start < self.min || self.start > self.max {
            return Err(SensorError::config("start outside the limits")
                .with_value(ValueName::Start, self.start)
                .with_value(ValueName::Min, self.min)
                .with_value(ValueName::Max, self.max));
        }
        Ok(())
    }
}

/// Whether a variable is still within its fail point after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Status {
    /// The variable has never crossed its fail point.
    Alive,
    /// The variable crossed its fail point at this step or before (failure latches until
    /// [`HomeostaticVariable::reset`]).
    Failed,
}

/// A simulated internal sensor: a value that drains every period and is restored (or
/// driven up) while its source acts. See the [module docs](self).
///
/// With the `serde` feature, deserializing checks what [`new`](Self::new) and the steps
/// guarantee: a [valid](HomeostaticConfig::validate) configuration, a finite value within the
/// limits, and `failed` set if the value is past the fail point. A document that breaks one of
/// these is an error, never a variable that panics or turns NaN later.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "RawHomeostaticVariable"))]
pub struct HomeostaticVariable {
    config: HomeostaticConfig,
    value: f32,
    failed: bool,
}

/// The serialized form of a [`HomeostaticVariable`], checked before it becomes one.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(rename = "HomeostaticVariable")]
struct RawHomeostaticVariable {
    config: HomeostaticConfig,
    value: f32,
    failed: bool,
}

#[cfg(feature = "serde")]
impl TryFrom<RawHomeostaticVariable> for HomeostaticVariable {
    type Error = SensorError;

    fn try_from(raw: RawHomeostaticVariable) -> Result<Self, SensorError> {
        let mut v = HomeostaticVariable::new(raw.config)?;
        let value = finite(raw.value, "value")?;
        if value < raw.config.min || value > raw.config.max {
            return Err(SensorError::config("value outside the limits")
                .with_value(ValueName::Value, value)
                .with_value(ValueName::Min, raw.config.min)
                .with_value(ValueName::Max, raw.config.max));
        }
        v.value = value;
        v.failed = raw.failed;
        if let Some(fp) = raw.config.fail
            && !v.failed
            && fp.fails(value)
        {
            return Err(SensorError::config(
                "failed is false but the value is past the fail point",
            )
            .with_value(ValueName::Value, value)
            .with_value(ValueName::FailPoint, fp.value));
        }
        Ok(v)
    }
}

impl HomeostaticVariable {
    /// A variable at its start value; the configuration is [validated](HomeostaticConfig::validate).
    pub fn new(config: HomeostaticConfig) -> Result<Self, SensorError> {
        config.validate()?;
        let failed = config.fail.is_some_and(|fp| fp.fails(config.start));
        Ok(HomeostaticVariable {
            config,
            value: config.start,
            failed,
        })
    }

    /// The configuration.
    pub const fn config(&self) -> &HomeostaticConfig {
        &self.config
    }

    /// The current value.
    pub const fn value(&self) -> f32 {
        self.value
    }

    /// Whether the variable has crossed its fail point (latched).
    pub const fn is_failed(&self) -> bool {
        self.failed
    }

    /// The current status.
    pub const fn status(&self) -> Status {
        if self.failed {
            Status::Failed
        } else {
            Status::Alive
        }
    }

    /// Back to the start value, failure cleared.
    pub fn reset(&mut self) {
        self.value = self.config.start;
        self.failed = self.config.fail.is_some_and(|fp| fp.fails(self.value));
    }

    /// Sets the value (clamped to the limits), e.g. from a real sensor; a NaN or infinite
    /// value is an error and changes nothing. Returns the status after the change.
    pub fn set_value(&mut self, v: f32) -> Result<Status, SensorError> {
        let v = finite(v, "value")?;
        self.value = v.clamp(self.config.min, self.config.max);
        self.update_failure();
        Ok(self.status())
    }

    /// One sensor period: `value ← clamp(value − fall + (source_present ? rise : 0))`, then the
    /// fail check. Returns [`Status::Failed`] from the step at which the fail point is
    /// crossed onwards; the value keeps evolving after a failure.
    ///
    /// The `Result` is for symmetry with [`step_scaled`](Self::step_scaled); with a validated
    /// configuration and a boolean source this step cannot fail.
    pub fn step(&mut self, source_present: bool) -> Result<Status, SensorError> {
        self.step_scaled(if source_present { 1.0 } else { 0.0 })
    }

    /// One sensor period with a graded source: `value ← clamp(value − fall + s · rise)`, for a
    /// source strength `s` in `[0, 1]` (a robot half in the light). `s` outside `[0, 1]` is
    /// clamped; NaN or infinite `s` is an error and changes nothing.
    ///
    /// Saturating: with a valid configuration the value stays finite and within the limits
    /// whatever the magnitudes. A sum beyond `f32`'s range (a rise of 3e38 near a maximum of
    /// 3e38) is clamped to the limit; an intermediate overflow whose true result is in range
    /// (`value − fall` below `−f32::MAX`, then a large rise) is recomputed as
    /// `value + (s · rise − fall)`, so it does not saturate early.
    pub fn step_scaled(&mut self, source: f32) -> Result<Status, SensorError> {
        let s = finite(source, "source strength")?.clamp(0.0, 1.0);
        let gain = s * self.config.rise; // in [0, rise]: finite
        let mut v = self.value - self.config.fall + gain;
        if !v.is_finite() {
            // `gain − fall` is a difference of two numbers in [0, f32::MAX], so finite; adding
            // the finite value gives a finite number, or ±∞ (never NaN) only when the exact
            // result lies beyond f32's range, which the clamp saturates to the limit.
            v = self.value + (gain - self.config.fall);
        }
        self.value = v.clamp(self.config.min, self.config.max);
        self.update_failure();
        Ok(self.status())
    }

    fn update_failure(&mut self) {
        if let Some(fp) = self.config.fail
            && fp.fails(self.value)
        {
            self.failed = true;
        }
    }
}

/// The paper's internal sensors (its two parameter tables; [reference model §4](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#4-internal-sensors)).
///
/// | | homeostasis: temperature | homeostasis: charge | conflict: temperature | conflict: charge |
/// |---|---|---|---|---|
/// | start | 10.0 | 5.0 | 10.0 | 5.0 |
/// | rise (under its lamp) | 1.8 | 0.8 | 1.3 | 0.3 |
/// | fall (every period) | 0.5 | 0.1 | 0.8 | 0.1 |
/// | fail point | — | < 0.1 | ≥ 55.0 | < 0.1 |
/// | limits | [10, 60] | [0.01, 15] | [10, 60] | [0.01, 15] |
///
/// The control thresholds of the same tables live with the threshold control in
/// `cogsis-control`.
pub mod presets {
    use super::{FailDirection, FailPoint, HomeostaticConfig};

    const CHARGE_FAIL: Option<FailPoint> = Some(FailPoint {
        value: 0.1,
        direction: FailDirection::Below,
    });

    /// Homeostasis experiment, temperature (warmed under the red lamp; no fail point).
    pub const HOMEOSTASIS_TEMPERATURE: HomeostaticConfig = HomeostaticConfig {
        start: 10.0,
        rise: 1.8,
        fall: 0.5,
        min: 10.0,
        max: 60.0,
        fail: None,
    };

    /// Homeostasis experiment, charge (charged under the blue lamp; fails below 0.1).
    pub const HOMEOSTASIS_CHARGE: HomeostaticConfig = HomeostaticConfig {
        start: 5.0,
        rise: 0.8,
        fall: 0.1,
        min: 0.01,
        max: 15.0,
        fail: CHARGE_FAIL,
    };

    /// Conflict experiment, temperature (heated under the red lamp; fails at 55 or above).
    pub const CONFLICT_TEMPERATURE: HomeostaticConfig = HomeostaticConfig {
        start: 10.0,
        rise: 1.3,
        fall: 0.8,
        min: 10.0,
        max: 60.0,
        fail: Some(FailPoint {
            value: 55.0,
            direction: FailDirection::AtOrAbove,
        }),
    };

    /// Conflict experiment, charge (charged under the red lamp; fails below 0.1).
    pub const CONFLICT_CHARGE: HomeostaticConfig = HomeostaticConfig {
        start: 5.0,
        rise: 0.3,
        fall: 0.1,
        min: 0.01,
        max: 15.0,
        fail: CHARGE_FAIL,
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;

    #[test]
    fn presets_are_valid() {
        for c in [
            presets::HOMEOSTASIS_TEMPERATURE,
            presets::HOMEOSTASIS_CHARGE,
            presets::CONFLICT_TEMPERATURE,
            presets::CONFLICT_CHARGE,
        ] {
            let v = HomeostaticVariable::new(c).unwrap();
            assert_eq!(v.status(), Status::Alive);
            assert_eq!(v.value(), c.start);
        }
    }

    #[test]
    fn limits_clamp() {
        let mut t = HomeostaticVariable::new(presets::HOMEOSTASIS_TEMPERATURE).unwrap();
        t.step(false).unwrap();
        assert_eq!(t.value(), 10.0, "clamped at the lower limit");
        for _ in 0..100 {
            assert_eq!(t.step(true).unwrap(), Status::Alive, "no fail point");
        }
        assert_eq!(t.value(), 60.0, "clamped at the upper limit");
    }

    #[test]
    fn conflict_temperature_fails_at_55() {
        let mut t = HomeostaticVariable::new(presets::CONFLICT_TEMPERATURE).unwrap();
        // +1.3 - 0.8 = +0.5 per period under the lamp: 10 -> 55 in 90 periods.
        let mut n = 0;
        while t.step(true).unwrap() == Status::Alive {
            n += 1;
            assert!(n < 200);
        }
        assert!(t.value() >= 55.0);
        assert!((89..=90).contains(&n), "{n}");
        // Failure latches even after cooling down.
        t.step(false).unwrap();
        assert!(t.is_failed());
        t.reset();
        assert!(!t.is_failed());
        assert_eq!(t.value(), 10.0);
    }

    #[test]
    fn charge_drains_while_charging_too() {
        let mut c = HomeostaticVariable::new(presets::CONFLICT_CHARGE).unwrap();
        c.step(true).unwrap();
        assert!((c.value() - 5.2).abs() < 1e-6);
        c.step_scaled(0.5).unwrap();
        assert!((c.value() - 5.25).abs() < 1e-5);
    }

    #[test]
    fn bad_input_changes_nothing() {
        let mut c = HomeostaticVariable::new(presets::CONFLICT_CHARGE).unwrap();
        assert_eq!(
            c.step_scaled(f32::NAN).unwrap_err().kind(),
            ErrorKind::NonFinite
        );
        assert_eq!(
            c.set_value(f32::INFINITY).unwrap_err().kind(),
            ErrorKind::NonFinite
        );
        assert_eq!(c.value(), 5.0);
        assert_eq!(c.set_value(-3.0).unwrap(), Status::Failed);
        assert_eq!(c.value(), 0.01);
    }

    proptest::proptest! {
        /// Any sequence of sources (including NaN/∞ strengths) keeps the value within the
        /// limits and finite; bad strengths are errors that change nothing; failure latches.
        #[test]
        fn stays_within_limits(sources in proptest::collection::vec(proptest::prelude::any::<u32>(), 0..300)) {
            for preset in [presets::HOMEOSTASIS_CHARGE, presets::CONFLICT_TEMPERATURE] {
                let mut v = HomeostaticVariable::new(preset).unwrap();
                let mut failed = false;
                for &bits in &sources {
                    let s = f32::from_bits(bits);
                    let before = v;
                    match v.step_scaled(s) {
                        Ok(status) => {
                            proptest::prop_assert!(s.is_finite());
                            failed |= status == Status::Failed;
                            proptest::prop_assert_eq!(status == Status::Failed, failed);
                        }
                        Err(e) => {
                            proptest::prop_assert!(!s.is_finite());
                            proptest::prop_assert_eq!(e.kind(), ErrorKind::NonFinite);
                            proptest::prop_assert_eq!(v, before);
                        }
                    }
                    proptest::prop_assert!(v.value().is_finite());
                    proptest::prop_assert!((preset.min..=preset.max).contains(&v.value()));
                }
            }
        }
    }

    /// Finite valid configurations at the edge of f32's range: a sum beyond the range
    /// saturates at the limit, and an intermediate overflow (`value − fall < −f32::MAX`)
    /// whose exact result is in range does not saturate early (it used to jump to `min`).
    #[test]
    fn extreme_configs_saturate_exactly() {
        let wide = HomeostaticConfig {
            start: f32::MAX,
            rise: f32::MAX,
            fall: 0.0,
            min: -f32::MAX,
            max: f32::MAX,
            fail: None,
        };
        let mut v = HomeostaticVariable::new(wide).unwrap();
        v.step(true).unwrap();
        assert_eq!(v.value(), f32::MAX, "rise beyond the range saturates");
        let mut v = HomeostaticVariable::new(HomeostaticConfig {
            start: 3e38,
            rise: 3e38,
            max: 3.2e38,
            ..wide
        })
        .unwrap();
        v.step(true).unwrap();
        assert_eq!(v.value(), 3.2e38);
        let mut v = HomeostaticVariable::new(HomeostaticConfig {
            start: -2e38,
            rise: 3e38,
            fall: 3e38,
            ..wide
        })
        .unwrap();
        v.step(true).unwrap();
        assert_eq!(v.value(), -2e38, "-2e38 - 3e38 + 3e38");
        v.step(false).unwrap();
        assert_eq!(v.value(), -f32::MAX, "fall beyond the range saturates");
    }

    /// A strategy for a limit or parameter, rich in the corners: ±f32::MAX, huge, subnormal,
    /// zero.
    fn edge_f32() -> impl proptest::strategy::Strategy<Value = f32> {
        use proptest::prelude::*;
        use std::vec; // prop_oneof! expands to vec! (this crate is no_std)
        prop_oneof![
            Just(0.0f32),
            Just(f32::MAX),
            Just(-f32::MAX),
            Just(3e38f32),
            Just(-3e38f32),
            Just(f32::MIN_POSITIVE),
            Just(1e-45f32),
            Just(-1e-45f32),
            -1e38f32..1e38,
            -100.0f32..100.0,
            any::<u32>()
                .prop_map(f32::from_bits)
                .prop_filter("finite", |v| v.is_finite()),
        ]
    }

    proptest::proptest! {
        /// Any finite valid configuration keeps the value finite and within the limits for
        /// any finite sources.
        #[test]
        fn valid_configs_stay_finite(
            a in edge_f32(), b in edge_f32(), c in edge_f32(),
            rise in edge_f32(), fall in edge_f32(),
            sources in proptest::collection::vec(0.0f32..=1.0, 1..40),
        ) {
            let mut lims = [a, b, c];
            lims.sort_by(f32::total_cmp);
            let config = HomeostaticConfig {
                start: lims[1],
                rise: rise.abs(),
                fall: fall.abs(),
                min: lims[0],
                max: lims[2],
                fail: None,
            };
            let mut v = HomeostaticVariable::new(config).unwrap();
            for s in sources {
                v.step_scaled(s).unwrap();
                proptest::prop_assert!(v.value().is_finite(), "{config:?}");
                proptest::prop_assert!((config.min..=config.max).contains(&v.value()));
            }
        }
    }

    #[test]
    fn invalid_configs() {
        let base = presets::HOMEOSTASIS_CHARGE;
        let cases = [
            HomeostaticConfig {
                start: f32::NAN,
                ..base
            },
            HomeostaticConfig { rise: -1.0, ..base },
            HomeostaticConfig { fall: -1.0, ..base },
            HomeostaticConfig {
                start: 20.0,
                ..base
            },
            HomeostaticConfig {
                min: 20.0,
                max: 10.0,
                ..base
            },
            HomeostaticConfig {
                fail: Some(FailPoint {
                    value: f32::INFINITY,
                    direction: FailDirection::Below,
                }),
                ..base
            },
        ];
        for c in cases {
            assert!(HomeostaticVariable::new(c).is_err(), "{c:?}");
        }
    }
}
