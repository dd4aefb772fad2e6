//! Event ("spike") detection, the trigger for learning ([reference model §3](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#3-the-internal-image)): the
//! internal image
//! learns an association when an *internal* event (a need's sensor rises) coincides with an
//! *external* event (a colour channel crosses its threshold).
//!
//! - [`ThresholdDetector`]: a level crossing with hysteresis. It reports the rising edge of
//!   "above the level" (or of "below the level") once, and re-arms only after the signal has
//!   gone back past the level by the hysteresis, so noise around the level does not chatter.
//! - [`ChangeDetector`]: a large-change detector. It reports when the signal has moved by at
//!   least `min_change` since the last event (or the first sample), and then takes the new
//!   value as its reference. Noise whose peak-to-peak amplitude stays below `min_change`
//!   never fires it.
//!
//! Both start with no history; both reject NaN or infinite samples with an error and leave
//! their state unchanged.
//!
//! ```
//! use cogsis_sensors::{Change, ChangeDetector, Crossing, ThresholdDetector};
//!
//! // Blue light crossing 10 with a hysteresis of 4: fires once on the way up.
//! let mut blue = ThresholdDetector::new(Crossing::Above, 10.0, 4.0)?;
//! let fired: Vec<bool> = [2.0, 11.0, 9.0, 12.0, 5.0, 11.0]
//!     .iter()
//!     .map(|&v| blue.update(v).unwrap())
//!     .collect();
//! assert_eq!(fired, [false, true, false, false, false, true]);
//!
//! // Charge rising by at least 0.5 since the last event.
//! let mut charge = ChangeDetector::new(0.5)?;
//! assert_eq!(charge.update(3.0)?, None); // first sample: the reference
//! assert_eq!(charge.update(3.3)?, None);
//! assert_eq!(charge.update(3.6)?, Some(Change::Increase));
//! # Ok::<(), cogsis_sensors::SensorError>(())
//! ```

use crate::error::{SensorError, ValueName, finite};

/// Which side of the level a [`ThresholdDetector`] watches for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Crossing {
    /// Active while the signal is above the level (`v > level`); released once
    /// `v ≤ level − hysteresis`.
    Above,
    /// Active while the signal is below the level (`v < level`); released once
    /// `v ≥ level + hysteresis`.
    Below,
}

/// A level-crossing detector with hysteresis (see the [module docs](self)).
///
/// With the `serde` feature, deserializing applies the checks of [`new`](Self::new): a
/// non-finite level or a negative or non-finite hysteresis is an error.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "RawThresholdDetector"))]
pub struct ThresholdDetector {
    crossing: Crossing,
    level: f32,
    hysteresis: f32,
    active: bool,
}

/// The serialized form of a [`ThresholdDetector`], checked before it becomes one.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(rename = "ThresholdDetector")]
struct RawThresholdDetector {
    crossing: Crossing,
    level: f32,
    hysteresis: f32,
    active: bool,
}

#[cfg(feature = "serde")]
impl TryFrom<RawThresholdDetector> for ThresholdDetector {
    type Error = SensorError;

    fn try_from(raw: RawThresholdDetector) -> Result<Self, SensorError> {
        let mut d = ThresholdDetector::new(raw.crossing, raw.level, raw.hysteresis)?;
        d.active = raw.active;
        Ok(d)
    }
}

impl ThresholdDetector {
    /// A detector for `crossing` of `level` with `hysteresis ≥ 0` (both finite). It starts
    /// inactive, so a first sample already past the level is reported as an edge.
    pub fn new(crossing: Crossing, level: f32, hysteresis: f32) -> Result<Self, SensorError> {
        finite(level, "detector level")?;
        finite(hysteresis, "detector hysteresis")?;
        if hysteresis < 0.0 {
            return Err(
                SensorError::config("detector hysteresis must be non-negative")
                    .with_value(ValueName::Given, hysteresis),
            );
        }
        Ok(ThresholdDetector {
            crossing,
            level,
            hysteresis,
            active: false,
        })
    }

    /// Feeds one sample; returns `true` exactly when the detector becomes active at it (the
    /// rising edge). A non-finite sample is an error and changes nothing.
    pub fn update(&mut self, v: f32) -> Result<bool, SensorError> {
        let v = finite(v, "detector sample")?;
        let was = self.active;
        self.active = match (self.crossing, was) {
            (Crossing::Above, false) => v > self.level,
            (Crossing::Above, true) => v > self.level - self.hysteresis,
            (Crossing::Below, false) => v < self.level,
            (Crossing::Below, true) => v < self.level + self.hysteresis,
        };
        Ok(self.active && !was)
    }

    /// Whether the detector is active (past the level and not yet released).
    pub const fn is_active(&self) -> bool {
        self.active
    }

    /// Forgets the history: inactive again.
    pub fn reset(&mut self) {
        self.active = false;
    }

    /// The level.
    pub const fn level(&self) -> f32 {
        self.level
    }

    /// The hysteresis.
    pub const fn hysteresis(&self) -> f32 {
        self.hysteresis
    }

    /// The crossing watched for.
    pub const fn crossing(&self) -> Crossing {
        self.crossing
    }
}

/// The direction of a change reported by a [`ChangeDetector`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Change {
    /// The signal rose by at least `min_change`.
    Increase,
    /// The signal fell by at least `min_change`.
    Decrease,
}

/// A large-change detector (see the [module docs](self)).
///
/// With the `serde` feature, deserializing applies the checks of [`new`](Self::new) and
/// [`update`](Self::update): `min_change` finite and positive, the reference (if any) finite.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "RawChangeDetector"))]
pub struct ChangeDetector {
    min_change: f32,
    reference: Option<f32>,
}

/// The serialized form of a [`ChangeDetector`], checked before it becomes one.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
#[serde(rename = "ChangeDetector")]
struct RawChangeDetector {
    min_change: f32,
    reference: Option<f32>,
}

#[cfg(feature = "serde")]
impl TryFrom<RawChangeDetector> for ChangeDetector {
    type Error = SensorError;

    fn try_from(raw: RawChangeDetector) -> Result<Self, SensorError> {
        let mut d = ChangeDetector::new(raw.min_change)?;
        if let Some(r) = raw.reference {
            d.reference = Some(finite(r, "detector reference")?);
        }
        Ok(d)
    }
}

impl ChangeDetector {
    /// A detector firing on changes of at least `min_change` (finite, `> 0`).
    pub fn new(min_change: f32) -> Result<Self, SensorError> {
        let m = finite(min_change, "min change")?;
        if m <= 0.0 {
            return Err(
                SensorError::config("min change must be positive").with_value(ValueName::Given, m)
            );
        }
        Ok(ChangeDetector {
            min_change: m,
            reference: None,
        })
    }

    /// Feeds one sample. The first sample only sets the reference. Afterwards, when the
    /// sample differs from the reference by at least `min_change`, the change is reported and
    /// the sample becomes the new reference. A non-finite sample is an error and changes
    /// nothing.
    pub fn update(&mut self, v: f32) -> Result<Option<Change>, SensorError> {
        let v = finite(v, "detector sample")?;
        let Some(r) = self.reference else {
            self.reference = Some(v);
            return Ok(None);
        };
        let change = if v - r >= self.min_change {
            Some(Change::Increase)
        } else if r - v >= self.min_change {
            Some(Change::Decrease)
        } else {
            None
        };
        if change.is_some() {
            self.reference = Some(v);
        }
        Ok(change)
    }

    /// The current reference (the value at the last event or the first sample).
    pub const fn reference(&self) -> Option<f32> {
        self.reference
    }

    /// The smallest change reported.
    pub const fn min_change(&self) -> f32 {
        self.min_change
    }

    /// Forgets the reference.
    pub fn reset(&mut self) {
        self.reference = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;
    use proptest::prelude::*;

    #[test]
    fn below_crossing() {
        let mut d = ThresholdDetector::new(Crossing::Below, 2.5, 0.5).unwrap();
        let seq = [5.0, 2.6, 2.4, 2.2, 2.9, 3.0, 2.4];
        let out: [bool; 7] = core::array::from_fn(|i| d.update(seq[i]).unwrap());
        assert_eq!(out, [false, false, true, false, false, false, true]);
    }

    #[test]
    fn errors() {
        assert_eq!(
            ThresholdDetector::new(Crossing::Above, 1.0, -1.0)
                .unwrap_err()
                .kind(),
            ErrorKind::InvalidConfig
        );
        assert!(ThresholdDetector::new(Crossing::Above, f32::NAN, 0.0).is_err());
        assert!(ChangeDetector::new(0.0).is_err());
        assert!(ChangeDetector::new(f32::INFINITY).is_err());
        let mut d = ChangeDetector::new(1.0).unwrap();
        d.update(1.0).unwrap();
        assert_eq!(d.update(f32::NAN).unwrap_err().kind(), ErrorKind::NonFinite);
        assert_eq!(d.reference(), Some(1.0));
        assert_eq!(d.update(-0.5).unwrap(), Some(Change::Decrease));
        d.reset();
        assert_eq!(d.update(100.0).unwrap(), None);
    }

    proptest! {
        /// Noise of amplitude below half the hysteresis around the level gives at most one edge.
        #[test]
        fn threshold_does_not_chatter(
            level in -100.0f32..100.0,
            hyst in 0.1f32..10.0,
            noise in prop::collection::vec(-1.0f32..1.0, 1..200),
        ) {
            for crossing in [Crossing::Above, Crossing::Below] {
                let mut d = ThresholdDetector::new(crossing, level, hyst).unwrap();
                let amp = 0.49 * hyst;
                let edges = noise.iter().filter(|&&n| d.update(level + amp * n).unwrap()).count();
                prop_assert!(edges <= 1, "{edges} edges");
            }
        }

        /// Noise with peak-to-peak below `min_change` never fires a change detector.
        #[test]
        fn change_does_not_chatter(
            base in -100.0f32..100.0,
            min_change in 0.1f32..10.0,
            noise in prop::collection::vec(-1.0f32..1.0, 1..200),
        ) {
            let mut d = ChangeDetector::new(min_change).unwrap();
            let amp = 0.49 * min_change;
            for n in noise {
                prop_assert_eq!(d.update(base + amp * n).unwrap(), None);
            }
        }

        /// Non-finite samples are errors and leave the detectors unchanged.
        #[test]
        fn non_finite_samples(bits in any::<u32>(), prior in -10.0f32..10.0) {
            let v = f32::from_bits(bits);
            let mut t = ThresholdDetector::new(Crossing::Above, 0.0, 1.0).unwrap();
            let mut c = ChangeDetector::new(1.0).unwrap();
            t.update(prior).unwrap();
            c.update(prior).unwrap();
            let (t0, c0) = (t, c);
            prop_assert_eq!(t.update(v).is_err(), !v.is_finite());
            prop_assert_eq!(c.update(v).is_err(), !v.is_finite());
            if !v.is_finite() {
                prop_assert_eq!(t, t0);
                prop_assert_eq!(c, c0);
            }
        }
    }
}
