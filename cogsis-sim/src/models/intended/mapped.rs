//! A decision maker fed raw internal values that decides on urgencies: each need's value goes
//! through its urgency mapping before the inner maker steps.
//!
//! The ensemble arm joins the flock (which decides on urgencies) and the threshold control
//! (which decides on raw values, the paper's thresholds) in one controller. The controller
//! passes raw values; the flock's member is wrapped in [`Mapped`], so each member sees what it
//! sees in its own arm.

use core::time::Duration;

use cogsis_cdm::decision::ErrorType;
use cogsis_cdm::{DecisionError, DecisionMaker, NeedSet, check_urgencies};
use cogsis_sensors::{Urgency, UrgencyMapping};

/// `inner`, fed `mapping[i](v_i)` for the raw values `v` it is stepped with.
#[derive(Debug, Clone)]
pub struct Mapped<D, const N: usize> {
    inner: D,
    mapping: [UrgencyMapping; N],
}

impl<D, const N: usize> Mapped<D, N> {
    /// `inner` behind `mapping`.
    pub fn new(inner: D, mapping: [UrgencyMapping; N]) -> Self {
        Mapped { inner, mapping }
    }

    /// The inner decision maker.
    pub fn inner(&self) -> &D {
        &self.inner
    }
}

impl<D: DecisionMaker<Error = DecisionError>, const N: usize> ErrorType for Mapped<D, N> {
    type Error = DecisionError;
}

impl<D: DecisionMaker<Error = DecisionError>, const N: usize> DecisionMaker for Mapped<D, N> {
    fn needs(&self) -> usize {
        N
    }

    /// Checks the raw values (finite, non-negative, `N` of them), maps them, and steps the
    /// inner maker; a value the mapping refuses is reported as non-finite, nothing stepped.
    fn step(&mut self, values: &[f32], dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(N, values)?;
        let mut u = [0.0f32; N];
        for (i, ((o, m), &v)) in u.iter_mut().zip(&self.mapping).zip(values).enumerate() {
            *o = m.urgency(v).map_err(|_| DecisionError::non_finite(i))?;
        }
        self.inner.step(&u, dt)
    }

    fn support(&self, need: usize) -> Option<f32> {
        self.inner.support(need)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::intended::fixed::FixedDm;

    #[test]
    fn maps_then_steps_and_refuses_bad_values() {
        let dt = Duration::from_millis(225);
        let mut m = Mapped::new(
            FixedDm::new(2, NeedSet::from_bits(1)),
            [UrgencyMapping::HEAT, UrgencyMapping::CHARGE],
        );
        assert_eq!(m.step(&[30.0, 2.0], dt).unwrap(), NeedSet::from_bits(1));
        assert!(m.step(&[f32::NAN, 2.0], dt).is_err());
        assert!(m.step(&[-1.0, 2.0], dt).is_err());
        assert!(m.step(&[1.0], dt).is_err());
        assert_eq!(m.needs(), 2);
    }
}
