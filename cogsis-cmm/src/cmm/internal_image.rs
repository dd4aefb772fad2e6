//! The memory as CogSis' internal image: the [`ErrorType`] and [`InternalImage`] impls of
//! [`CmmBase`] (motive = inputs, context = outputs).

use super::{CmmBase, Threshold};
use crate::error::CmmError;
use crate::image::{ErrorType, InternalImage};
use crate::storage::StorageMut;

impl<S> ErrorType for CmmBase<S> {
    type Error = CmmError;
}

/// The CMM as CogSis' internal image: motive = inputs (needs), context = outputs (cues).
/// `recall` uses the Willshaw threshold; `recall_signed` the seek/flee split with θ = 1.
impl<S: StorageMut> InternalImage for CmmBase<S> {
    fn motive_len(&self) -> usize {
        self.inputs
    }

    fn context_len(&self) -> usize {
        self.outputs
    }

    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), CmmError> {
        self.train(motive, context)
    }

    fn recall(&self, motive: &[bool], context: &mut [bool]) -> Result<(), CmmError> {
        self.recall_with(motive, Threshold::Willshaw, context)
            .map(|_| ())
    }

    fn recall_signed(&self, motive: &[i8], context: &mut [i8]) -> Result<(), CmmError> {
        self.recall_signed_into(motive, 1, context)
    }

    fn forget(&mut self, motive: &[bool], context: &[bool]) -> Result<(), CmmError> {
        self.untrain(motive, context)
    }

    fn can_forget(&self) -> bool {
        true
    }
}
