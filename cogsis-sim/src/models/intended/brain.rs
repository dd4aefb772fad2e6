//! The seam between the world and the robot's controller.
//!
//! Each control tick the world hands the controller a [`Senses`] (colour sensor, proximity
//! ring, internal variables, zone contacts) and gets back an [`Act`]: one [`Motion`] plus what
//! the controller was doing (its [`Behaviour`] and active needs, for the plots). Anything that
//! implements [`Brain`] can run the robot.

use cogsis_cdm::NeedSet;

use crate::config::Light;
use crate::models::Behaviour;
use crate::models::intended::cogsis::{Cdm, Image};
use crate::models::intended::world::Motion;

/// What the robot senses at the start of a control tick.
#[derive(Debug, Clone, Copy)]
pub struct Senses<'a> {
    /// Light per channel (the configuration's `channels`, in order) at the robot.
    pub light: Light,
    /// Distances to the walls along [`crate::models::intended::world::PROXIMITY_ANGLES_DEG`], saturated at the
    /// sensor range.
    pub proximity: [f64; 8],
    /// The nearest wall within the proximity range: distance (cm) and bearing relative to
    /// the heading (radians, counter-clockwise positive), or `None` when none is in range.
    pub nearest_wall: Option<(f64, f64)>,
    /// Internal variables, in need order (`f32`, as `cogsis_sensors` keeps them).
    pub internals: &'a [f32],
    /// Per need: whether the robot is in the need's zone now (the charging contact, the
    /// heat sensor).
    pub in_zone: &'a [bool],
    /// Whether the internal variables were updated just before this tick.
    pub new_period: bool,
}

/// A controller's answer for one tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Act {
    /// The motion to carry out.
    pub motion: Motion,
    /// What the controller was doing.
    pub behaviour: Behaviour,
    /// The needs its decision maker had active.
    pub active: NeedSet,
}

/// An error from a controller, reported by the run that hit it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BrainError(pub String);

impl core::fmt::Display for BrainError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "controller error: {}", self.0)
    }
}

impl std::error::Error for BrainError {}

/// A robot controller driven by the simulator, one call per control tick.
pub trait Brain {
    /// One control tick at simulated time `now` (seconds since the start).
    ///
    /// # Errors
    /// Whatever the controller reports; the run stops with it.
    fn tick(&mut self, senses: &Senses<'_>, now: f64) -> Result<Act, BrainError>;

    /// The internal image's contents, one row per need, one column per channel of the
    /// configuration.
    fn memory(&self) -> Vec<Vec<bool>>;

    /// The reference flock deciding for this controller, if it has one, for the replay
    /// ([`crate::models::record::Replay`]); `None` by default.
    fn flock(&self) -> Option<&Cdm> {
        None
    }

    /// A copy of the internal image, if the controller has one the simulator can share
    /// between robots ([`crate::config::sharing`]); `None` by default.
    fn image(&self) -> Option<Image> {
        None
    }

    /// ORs `other` into the internal image (sharing of experience); a no-op by default.
    ///
    /// # Errors
    /// An image of another shape.
    fn merge_image(&mut self, other: &Image) -> Result<(), BrainError> {
        let _ = other;
        Ok(())
    }
}

impl<B: Brain + ?Sized> Brain for Box<B> {
    fn tick(&mut self, senses: &Senses<'_>, now: f64) -> Result<Act, BrainError> {
        B::tick(self, senses, now)
    }
    fn memory(&self) -> Vec<Vec<bool>> {
        B::memory(self)
    }
    fn flock(&self) -> Option<&Cdm> {
        B::flock(self)
    }
    fn image(&self) -> Option<Image> {
        B::image(self)
    }
    fn merge_image(&mut self, other: &Image) -> Result<(), BrainError> {
        B::merge_image(self, other)
    }
}

/// Senses in open space (no wall within range, not a new period), for unit tests.
#[cfg(test)]
pub(crate) fn test_senses<'a>(
    rgb: [f64; 3],
    internals: &'a [f32],
    in_zone: &'a [bool],
) -> Senses<'a> {
    let mut light = [0.0; crate::config::MAX_CHANNELS];
    light[..3].copy_from_slice(&rgb);
    Senses {
        light,
        proximity: [30.0; 8],
        nearest_wall: None,
        internals,
        in_zone,
        new_period: false,
    }
}
