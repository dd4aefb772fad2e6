//! One agent of the flock: its position, heading, average heading, virtual goal and
//! habituation divisor.

use crate::scalar::{Real, Vec2};

/// One agent of the flock.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Agent<T> {
    pub(super) position: Vec2<T>,
    pub(super) heading: Vec2<T>,
    pub(super) average_heading: Vec2<T>,
    pub(super) goal_offset: Vec2<T>,
    pub(super) divisor: T,
}

impl<T: Real> Agent<T> {
    /// An agent at `position` heading along `heading` (normalised; a zero or non-finite
    /// heading means east). Its average heading starts equal to its heading, its virtual goal
    /// at its position, its habituation divisor at 0. The position is wrapped into the world
    /// when the agent joins a flock (non-finite coordinates become 0).
    pub fn new(position: Vec2<T>, heading: Vec2<T>) -> Self {
        let heading = heading.normalized().unwrap_or(Vec2::new(T::ONE, T::ZERO));
        Agent {
            position,
            heading,
            average_heading: heading,
            goal_offset: Vec2::ZERO,
            divisor: T::ZERO,
        }
    }

    /// Position q_i in the world.
    pub fn position(&self) -> Vec2<T> {
        self.position
    }

    /// Heading θ_i, a unit vector.
    pub fn heading(&self) -> Vec2<T> {
        self.heading
    }

    /// Average heading φ_i of the neighbourhood (unit vector), as of the last step.
    pub fn average_heading(&self) -> Vec2<T> {
        self.average_heading
    }

    /// The vector from the agent to its virtual goal, `G_i − q_i` (not wrapped).
    pub fn goal_offset(&self) -> Vec2<T> {
        self.goal_offset
    }

    /// Habituation divisor D.
    pub fn divisor(&self) -> T {
        self.divisor
    }
}
