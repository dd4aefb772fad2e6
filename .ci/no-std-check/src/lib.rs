//! Links every CogSis library crate into a `no_std` staticlib.
#![no_std]

use core::panic::PanicInfo;

// Keep one item of each crate reachable so nothing is optimised out before linking.
pub use cogsis_cdm::NeedSet;
pub use cogsis_cmm::ErrorKind as CmmErrorKind;
pub use cogsis_control::{CogsisController, ThresholdControl};
pub use cogsis_sensors::{HomeostaticVariable, UrgencyMapping};

#[panic_handler]
fn panic(_: &PanicInfo<'_>) -> ! {
    loop {}
}
