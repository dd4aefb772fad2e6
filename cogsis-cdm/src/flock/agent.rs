//! One agent of the flock: its position, heading, average heading, virtual goal and
//! habituation divisor.

use crate::config::{ConfigError, ConfigErrorKind};
use crate::scalar::{Real, Vec2};
use crate::world::World;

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
    /// An agent at `position` heading along `heading` (normalised: any finite non-zero
    /// vector). Its average heading starts equal to its heading, its virtual goal at its
    /// position, its habituation divisor at 0. The position is wrapped into the world when
    /// the agent joins a flock ([`Flock::with_agents`](super::Flock::with_agents)), which
    /// refuses an agent whose position is not finite or whose heading is zero or not finite
    /// (such a heading is kept here as given, so that the flock can say what it was).
    pub fn new(position: Vec2<T>, heading: Vec2<T>) -> Self {
        let heading = unit(heading).unwrap_or(heading);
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

impl<T: Real> Agent<T> {
    /// The agent as a flock in `world` holds it (position wrapped, headings normalised), or
    /// the first of its fields that no step could use (the caller adds the agent's index).
    pub(super) fn adopted(&self, world: &World<T>) -> Result<Self, ConfigError> {
        use ConfigErrorKind::{NotFinite, OutOfRange};
        let finite = |field: &'static str, v: Vec2<T>| {
            for c in [v.x, v.y] {
                if !c.is_finite() {
                    return Err(ConfigError::new(field, NotFinite, "finite").with_value(c.to_f64()));
                }
            }
            Ok(v)
        };
        // A direction: finite and not zero; stored as a unit vector.
        let direction = |field: &'static str, v: Vec2<T>| {
            unit(finite(field, v)?).ok_or(
                ConfigError::new(field, OutOfRange, "a non-zero vector (a direction)")
                    .with_value(0.0),
            )
        };
        let position = world.wrap(finite("agents.position", self.position)?);
        let heading = direction("agents.heading", self.heading)?;
        let average_heading = direction("agents.average_heading", self.average_heading)?;
        let goal_offset = finite("agents.goal_offset", self.goal_offset)?;
        let d = self.divisor;
        if !d.is_finite() {
            return Err(
                ConfigError::new("agents.divisor", NotFinite, "finite").with_value(d.to_f64())
            );
        }
        if d < T::ZERO {
            return Err(
                ConfigError::new("agents.divisor", OutOfRange, "non-negative")
                    .with_value(d.to_f64()),
            );
        }
        Ok(Agent {
            position,
            heading,
            average_heading,
            goal_offset,
            // -0.0 starts as 0, as a new agent's.
            divisor: if d > T::ZERO { d } else { T::ZERO },
        })
    }
}

/// `v` as a unit vector, for any finite non-zero `v`: also where its squared length
/// overflows or underflows (it is then first scaled by its largest component); `None` for a
/// zero or non-finite vector.
fn unit<T: Real>(v: Vec2<T>) -> Option<Vec2<T>> {
    v.normalized().or_else(|| {
        let (ax, ay) = (v.x.abs(), v.y.abs());
        let big = if ax > ay { ax } else { ay };
        if big > T::ZERO && big.is_finite() {
            Vec2::new(v.x / big, v.y / big).normalized()
        } else {
            None
        }
    })
}
