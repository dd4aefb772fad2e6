//! A decision maker that always answers the same set of needs: the traversal experiment's
//! "go to this lamp" and the wanderer baseline's "nothing".

use core::time::Duration;

use cogsis_cdm::decision::ErrorType;
use cogsis_cdm::{DecisionError, DecisionMaker, NeedSet, check_urgencies};

/// Always the same active needs, whatever the urgencies (which are still checked).
#[derive(Debug, Clone)]
pub struct FixedDm {
    needs: usize,
    active: NeedSet,
}

impl FixedDm {
    /// Always `active`, for a maker of `needs` needs.
    pub fn new(needs: usize, active: NeedSet) -> Self {
        FixedDm { needs, active }
    }
}

impl ErrorType for FixedDm {
    type Error = DecisionError;
}

impl DecisionMaker for FixedDm {
    fn needs(&self) -> usize {
        self.needs
    }
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(self.needs, urgencies)?;
        Ok(self.active)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn answers_its_set_and_checks_urgencies() {
        let dt = Duration::from_millis(225);
        let mut f = FixedDm::new(2, NeedSet::from_bits(2));
        assert_eq!(f.step(&[9.0, 0.0], dt).unwrap(), NeedSet::from_bits(2));
        assert!(f.step(&[0.1], dt).is_err());
        assert!(f.step(&[f32::NAN, 0.0], dt).is_err());
    }
}
