//! Colour sensing: an RGB reading, per-channel thresholds that turn a reading into a binary
//! cue vector (the *context* a CMM learns), and zones ("in the charging light").
//!
//! Readings are in the colour sensor's own unit (the paper's "arbitrary colour unit" on the
//! TCS3472; light intensity in the simulator). Every function checks its input: a NaN or
//! infinite channel is an error of kind [`ErrorKind::NonFinite`], never a silent `false`.
//!
//! ```
//! use cogsis_sensors::{Channel, CueThresholds, Rgb, Zone};
//!
//! let under_blue = Rgb::new(0.2, 1.0, 80.0);
//! let cues = CueThresholds::uniform(10.0)?;
//! assert_eq!(cues.cues(&under_blue.to_array())?, [false, false, true]);
//! // Homeostasis setup: charging where blue > 30.
//! assert!(Zone::HOMEOSTASIS_CHARGING.contains(&under_blue.to_array())?);
//! assert!(!Zone::HOMEOSTASIS_WARMING.contains(&under_blue.to_array())?);
//! assert_eq!(under_blue.channel(Channel::Blue), 80.0);
//! assert!(cues.cues(&[f32::NAN, 0.0, 0.0]).is_err());
//! # Ok::<(), cogsis_sensors::SensorError>(())
//! ```

use crate::error::{ErrorKind, SensorError, ValueName, finite};

/// One colour channel of an [`Rgb`] reading; `as usize` gives its index (red 0, green 1,
/// blue 2), the column order of the paper's CMM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Channel {
    /// Red (index 0).
    Red = 0,
    /// Green (index 1).
    Green = 1,
    /// Blue (index 2).
    Blue = 2,
}

impl Channel {
    /// All channels in index order.
    pub const ALL: [Channel; 3] = [Channel::Red, Channel::Green, Channel::Blue];

    /// The channel's index in a reading array.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The channel with index `i`, if any.
    pub const fn from_index(i: usize) -> Option<Channel> {
        match i {
            0 => Some(Channel::Red),
            1 => Some(Channel::Green),
            2 => Some(Channel::Blue),
            _ => None,
        }
    }
}

/// A reading of an RGB colour sensor.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Rgb {
    /// Red channel.
    pub r: f32,
    /// Green channel.
    pub g: f32,
    /// Blue channel.
    pub b: f32,
}

impl Rgb {
    /// A reading from its three channels.
    pub const fn new(r: f32, g: f32, b: f32) -> Self {
        Rgb { r, g, b }
    }

    /// One channel.
    pub const fn channel(&self, c: Channel) -> f32 {
        match c {
            Channel::Red => self.r,
            Channel::Green => self.g,
            Channel::Blue => self.b,
        }
    }

    /// `[r, g, b]`, the layout the controller takes.
    pub const fn to_array(&self) -> [f32; 3] {
        [self.r, self.g, self.b]
    }

    /// Checks that every channel is finite.
    pub fn validate(&self) -> Result<(), SensorError> {
        check_finite(&self.to_array(), "colour reading").map(|_| ())
    }
}

impl From<[f32; 3]> for Rgb {
    fn from([r, g, b]: [f32; 3]) -> Self {
        Rgb { r, g, b }
    }
}

impl From<Rgb> for [f32; 3] {
    fn from(c: Rgb) -> Self {
        c.to_array()
    }
}

/// Checks that every value of `values` is finite; the error names `what`, the index of the
/// first value that is not and that value.
pub fn check_finite<'a>(values: &'a [f32], what: &'static str) -> Result<&'a [f32], SensorError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(values),
        Some(i) => Err(SensorError::non_finite(what)
            .with_index(i)
            .with_value(ValueName::Given, values[i])),
    }
}

/// Per-channel thresholds: a channel's cue is on when its reading is at or above its
/// threshold. Stateless; for an edge-triggered cue with hysteresis use
/// [`ThresholdDetector`](crate::ThresholdDetector) per channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CueThresholds<const C: usize = 3> {
    on: [f32; C],
}

impl<const C: usize> CueThresholds<C> {
    /// Thresholds per channel; each must be finite.
    pub fn new(on: [f32; C]) -> Result<Self, SensorError> {
        check_finite(&on, "cue threshold")?;
        Ok(CueThresholds { on })
    }

    /// The same threshold on every channel.
    pub fn uniform(on: f32) -> Result<Self, SensorError> {
        Self::new([finite(on, "cue threshold")?; C])
    }

    /// The thresholds.
    pub const fn thresholds(&self) -> &[f32; C] {
        &self.on
    }

    /// The binary cue vector of `reading`: `reading[i] ≥ threshold[i]`. A non-finite reading
    /// is an error.
    pub fn cues(&self, reading: &[f32; C]) -> Result<[bool; C], SensorError> {
        check_finite(reading, "colour reading")?;
        let mut out = [false; C];
        for ((o, &r), &t) in out.iter_mut().zip(reading).zip(&self.on) {
            *o = r >= t;
        }
        Ok(out)
    }
}

/// A region of the arena recognised by the light in one channel: the robot is in the zone
/// while that channel's reading is strictly above the zone's level
/// ([reference model §5](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#5-robot-arena-and-time-base)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Zone {
    /// Index of the channel (red 0, green 1, blue 2 for an [`Rgb`] reading).
    pub channel: usize,
    /// The level the reading must exceed.
    pub above: f32,
}

impl Zone {
    /// Homeostasis setup: charging where blue > 30.
    pub const HOMEOSTASIS_CHARGING: Zone = Zone {
        channel: 2,
        above: 30.0,
    };
    /// Homeostasis setup: warming where red > 20.
    pub const HOMEOSTASIS_WARMING: Zone = Zone {
        channel: 0,
        above: 20.0,
    };
    /// Conflict setup: charging where red > 20.
    pub const CONFLICT_CHARGING: Zone = Zone {
        channel: 0,
        above: 20.0,
    };
    /// Conflict setup: heating where red > 10.
    pub const CONFLICT_HEATING: Zone = Zone {
        channel: 0,
        above: 10.0,
    };

    /// Whether `reading` is in the zone. A channel index out of range is an error of kind
    /// [`ErrorKind::DimensionMismatch`]; a non-finite reading of the zone's channel, or a
    /// non-finite level, is [`ErrorKind::NonFinite`].
    pub fn contains(&self, reading: &[f32]) -> Result<bool, SensorError> {
        let r = reading.get(self.channel).copied().ok_or(
            SensorError::new(ErrorKind::DimensionMismatch, "zone channel")
                .with_value(ValueName::Given, self.channel as f32)
                .with_value(ValueName::Channels, reading.len() as f32),
        )?;
        let r = finite(r, "colour reading")?;
        let level = finite(self.above, "zone level")?;
        Ok(r > level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn channels_roundtrip() {
        for c in Channel::ALL {
            assert_eq!(Channel::from_index(c.index()), Some(c));
        }
        assert_eq!(Channel::from_index(3), None);
        let rgb = Rgb::from([1.0, 2.0, 3.0]);
        assert_eq!(<[f32; 3]>::from(rgb), [1.0, 2.0, 3.0]);
        assert_eq!(rgb.channel(Channel::Green), 2.0);
    }

    #[test]
    fn zones() {
        assert!(Zone::CONFLICT_HEATING.contains(&[15.0, 0.0, 0.0]).unwrap());
        assert!(!Zone::CONFLICT_CHARGING.contains(&[15.0, 0.0, 0.0]).unwrap());
        assert!(
            !Zone::CONFLICT_HEATING.contains(&[10.0, 0.0, 0.0]).unwrap(),
            "strict"
        );
        let far = Zone {
            channel: 5,
            above: 1.0,
        };
        assert_eq!(
            far.contains(&[0.0; 3]).unwrap_err().kind(),
            ErrorKind::DimensionMismatch
        );
        assert!(CueThresholds::<3>::uniform(f32::NAN).is_err());
    }

    proptest! {
        /// Non-finite readings are errors everywhere; finite ones never are.
        #[test]
        fn non_finite_readings_are_errors(r in any::<u32>(), g in -1e6f32..1e6, b in -1e6f32..1e6) {
            let r = f32::from_bits(r);
            let reading = [r, g, b];
            let cues = CueThresholds::<3>::uniform(10.0).unwrap();
            let zone = Zone::HOMEOSTASIS_WARMING;
            prop_assert_eq!(cues.cues(&reading).is_err(), !r.is_finite());
            prop_assert_eq!(zone.contains(&reading).is_err(), !r.is_finite());
            prop_assert_eq!(Rgb::from(reading).validate().is_err(), !r.is_finite());
            if let Ok(c) = cues.cues(&reading) {
                prop_assert_eq!(c, [r >= 10.0, g >= 10.0, b >= 10.0]);
            }
        }
    }
}
