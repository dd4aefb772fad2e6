//! The simulator's error: what went wrong running an experiment, as one line.

use core::fmt;

use crate::config::ConfigError;
use crate::models::intended::brain::BrainError;
use crate::stats::StatsError;

/// What went wrong running an experiment.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SimErrorKind {
    /// A bad configuration.
    Config,
    /// A bad option (replicates, jobs, …).
    Invalid,
    /// The controller failed.
    Controller,
    /// The statistics could not be computed.
    Stats,
    /// A file could not be written.
    Io,
}

/// An error of the simulator: its kind and a one-line message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SimError {
    kind: SimErrorKind,
    message: String,
}

impl SimError {
    /// An error of `kind` with `message`.
    pub fn new(kind: SimErrorKind, message: impl Into<String>) -> Self {
        SimError {
            kind,
            message: message.into(),
        }
    }

    /// The kind of error.
    pub fn kind(&self) -> SimErrorKind {
        self.kind.clone()
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SimError {}

impl From<ConfigError> for SimError {
    fn from(e: ConfigError) -> Self {
        SimError::new(SimErrorKind::Config, e.to_string())
    }
}

impl From<BrainError> for SimError {
    fn from(e: BrainError) -> Self {
        SimError::new(SimErrorKind::Controller, e.to_string())
    }
}

impl From<StatsError> for SimError {
    fn from(e: StatsError) -> Self {
        SimError::new(SimErrorKind::Stats, format!("statistics: {e}"))
    }
}
