#![doc = include_str!("../README.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod actuator;
pub mod chromotaxis;
pub mod controller;
pub mod error;
pub mod paper;
pub mod threshold;

pub use actuator::{Actuator, Command, Error, ErrorKind, ErrorType, LastCommand, Motion};
pub use chromotaxis::{Chromotaxis, ChromotaxisConfig, Goal, Obstacle, Phase, Step, WallTurn};
pub use controller::{
    Behaviour, CogsisController, ControllerConfig, LearningConfig, NeedConfig, Polarity, TickInput,
    TickRecord,
};
pub use error::{ConfigError, ControlError, ControlErrorKind};
pub use threshold::{Rule, ThresholdControl};
