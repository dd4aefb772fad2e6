//! The [`Actuator`] trait: the robot's motion interface.
//!
//! **Convention: discrete steps, as the Pi-Swarm API does.** A [`Motion`] is "turn in place by
//! `turn` radians, then drive `forward` metres along the new heading". `turn > 0` is
//! counter-clockwise (to the left, seen from above with y up), `forward < 0` drives backwards.
//! [`Actuator::stop`] halts the robot. The controller sends exactly one command per control
//! tick; on the paper's robot a tick moves 5 cm.
//!
//! Errors follow the embedded-hal pattern: each implementor names its error type through
//! [`ErrorType`], and every error maps to a portable [`ErrorKind`]. They live here, under
//! `cogsis_control::actuator` (as `embedded_hal::digital::ErrorType` does), not at the crate
//! root. Forwarding impls for `&mut A` let a controller borrow a driver.
//!
//! ```
//! use cogsis_control::actuator::{self, ErrorType};
//! use cogsis_control::{Actuator, Motion};
//!
//! /// A differential-drive robot's driver (here it only tracks its pose: x, y in metres,
//! /// heading in rad). `libm` gives the trigonometry in a `no_std` build.
//! struct Odometry { x: f32, y: f32, heading: f32, max_step: f32 }
//!
//! impl ErrorType for Odometry {
//!     type Error = actuator::ErrorKind; // the portable kinds are an error type of their own
//! }
//!
//! impl Actuator for Odometry {
//!     fn execute(&mut self, m: Motion) -> Result<(), Self::Error> {
//!         if !(m.forward.abs() <= self.max_step) {
//!             return Err(actuator::ErrorKind::Unsupported);
//!         }
//!         self.heading += m.turn;
//!         self.x += m.forward * libm::cosf(self.heading);
//!         self.y += m.forward * libm::sinf(self.heading);
//!         Ok(())
//!     }
//!     fn stop(&mut self) -> Result<(), Self::Error> {
//!         Ok(())
//!     }
//! }
//!
//! let mut robot = Odometry { x: 0.0, y: 0.0, heading: 0.0, max_step: 0.1 };
//! robot.execute(Motion::forward(0.05))?;
//! robot.execute(Motion::new(core::f32::consts::FRAC_PI_2, 0.05))?;
//! assert!((robot.x - 0.05).abs() < 1e-6 && (robot.y - 0.05).abs() < 1e-6);
//! assert_eq!(robot.execute(Motion::forward(1.0)), Err(actuator::ErrorKind::Unsupported));
//! # Ok::<(), actuator::ErrorKind>(())
//! ```

use core::fmt;

/// One discrete motion step: turn in place, then drive (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Motion {
    /// Turn in place first, radians; `> 0` counter-clockwise (left).
    pub turn: f32,
    /// Then drive along the new heading, metres; `< 0` backwards.
    pub forward: f32,
}

impl Motion {
    /// A motion from its turn (rad) and forward distance (m).
    pub const fn new(turn: f32, forward: f32) -> Self {
        Motion { turn, forward }
    }

    /// Straight ahead by `metres`.
    pub const fn forward(metres: f32) -> Self {
        Motion {
            turn: 0.0,
            forward: metres,
        }
    }
}

/// What the controller sends the actuator in one tick.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Command {
    /// Stay still ([`Actuator::stop`]).
    Stop,
    /// Move ([`Actuator::execute`]).
    Move(Motion),
}

impl Command {
    /// Sends this command to `actuator`.
    pub fn send<A: Actuator + ?Sized>(self, actuator: &mut A) -> Result<(), A::Error> {
        match self {
            Command::Stop => actuator.stop(),
            Command::Move(m) => actuator.execute(m),
        }
    }

    /// The motion, if this is a move.
    pub const fn motion(self) -> Option<Motion> {
        match self {
            Command::Stop => None,
            Command::Move(m) => Some(m),
        }
    }
}

/// A portable classification of actuator errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum ErrorKind {
    /// The motors or their driver reported a fault.
    Hardware,
    /// The robot could not complete the motion (stalled, blocked, bumper hit).
    Blocked,
    /// The motion is outside what the robot can do (turn or distance out of range).
    Unsupported,
    /// Anything else.
    Other,
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::Hardware => "motor hardware fault",
            ErrorKind::Blocked => "motion blocked",
            ErrorKind::Unsupported => "motion not supported by this robot",
            ErrorKind::Other => "actuator error",
        })
    }
}

/// An actuator error, classified by [`Error::kind`].
pub trait Error: fmt::Debug {
    /// The portable kind of this error.
    fn kind(&self) -> ErrorKind;
}

impl Error for ErrorKind {
    fn kind(&self) -> ErrorKind {
        *self
    }
}

impl Error for core::convert::Infallible {
    fn kind(&self) -> ErrorKind {
        match *self {}
    }
}

/// Names the error type of an actuator.
pub trait ErrorType {
    /// The error returned by this actuator's methods.
    type Error: Error;
}

impl<T: ErrorType + ?Sized> ErrorType for &mut T {
    type Error = T::Error;
}

/// The robot's motion interface (see the [module docs](self) for the convention).
pub trait Actuator: ErrorType {
    /// Performs one motion step: turn in place by `motion.turn` radians (counter-clockwise
    /// positive), then drive `motion.forward` metres (negative: backwards). Returns once the
    /// command is accepted; a real robot may complete it asynchronously before the next tick.
    fn execute(&mut self, motion: Motion) -> Result<(), Self::Error>;

    /// Stops the robot (the controller's dwell).
    fn stop(&mut self) -> Result<(), Self::Error>;
}

impl<T: Actuator + ?Sized> Actuator for &mut T {
    fn execute(&mut self, motion: Motion) -> Result<(), Self::Error> {
        T::execute(self, motion)
    }
    fn stop(&mut self) -> Result<(), Self::Error> {
        T::stop(self)
    }
}

/// An actuator that remembers only the last command and never fails: for a simulator that
/// applies the [`TickRecord`](crate::TickRecord)'s command itself, or for tests.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LastCommand {
    /// The last command received, `None` before the first.
    pub last: Option<Command>,
    /// How many commands were received.
    pub count: u64,
}

impl ErrorType for LastCommand {
    type Error = core::convert::Infallible;
}

impl Actuator for LastCommand {
    fn execute(&mut self, motion: Motion) -> Result<(), Self::Error> {
        self.last = Some(Command::Move(motion));
        self.count += 1;
        Ok(())
    }
    fn stop(&mut self) -> Result<(), Self::Error> {
        self.last = Some(Command::Stop);
        self.count += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forwarding_and_send() {
        let mut a = LastCommand::default();
        {
            let mut r = &mut a;
            Command::Move(Motion::forward(0.05)).send(&mut r).unwrap();
        }
        assert_eq!(a.last, Some(Command::Move(Motion::new(0.0, 0.05))));
        Command::Stop.send(&mut a).unwrap();
        assert_eq!(a.last, Some(Command::Stop));
        assert_eq!(a.count, 2);
        assert_eq!(Command::Stop.motion(), None);
        assert_eq!(ErrorKind::Blocked.kind(), ErrorKind::Blocked);
    }
}
