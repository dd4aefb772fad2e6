#![doc = include_str!("../README.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod colour;
pub mod error;
pub mod event;
pub mod homeostatic;
pub mod urgency;

pub use colour::{Channel, CueThresholds, Rgb, Zone, check_finite};
pub use error::{ErrorKind, SensorError};
pub use event::{Change, ChangeDetector, Crossing, ThresholdDetector};
pub use homeostatic::{
    FailDirection, FailPoint, HomeostaticConfig, HomeostaticVariable, Status, presets,
};
pub use urgency::{MAX_URGENCY, Urgency, UrgencyMapping};
