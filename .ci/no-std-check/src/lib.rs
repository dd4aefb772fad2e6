//! Links every CogSis library crate into a `no_std` staticlib.
#![no_std]

use core::panic::PanicInfo;

// Keep one item of each crate reachable so nothing is optimised out before linking.
pub use cogsis_cdm::NeedSet;

/// Instantiates the flocking CDM step so it is compiled and linked without std.
pub fn cdm_step(flock: &mut cogsis_cdm::Flock<f32, 15>) -> u32 {
    flock.advance().bits()
}
pub use cogsis_cmm::image::ErrorKind as CmmErrorKind;
pub use cogsis_control::{CogsisController, ThresholdControl};
pub use cogsis_sensors::{HomeostaticVariable, UrgencyMapping};

/// Instantiates a CogSis controller tick (CDM arm: flock, fixed CMM) so it links without std.
pub fn control_tick(
    c: &mut cogsis_control::paper::CdmController<cogsis_control::LastCommand>,
    input: &cogsis_control::TickInput<2, 3>,
) -> bool {
    c.tick(input).is_ok()
}
pub type CmmFixed2x3 = cogsis_cmm::FixedCmm<2>;

/// Instantiates an ensemble step (the flock and the threshold arm, restored from a copy on a
/// member's error) and a winner-take-all step so they link without std.
pub fn ensemble_step(
    e: &mut cogsis_control::Ensemble<(
        cogsis_control::paper::CdmFlock,
        cogsis_control::ThresholdControl<2>,
    )>,
    wta: &mut cogsis_control::MotivationWta<2>,
    urgencies: &[f32; 2],
) -> u32 {
    use cogsis_cdm::DecisionMaker;
    let dt = cogsis_control::paper::DECISION_STEP;
    let a = e.step(urgencies, dt).map_or(0, |s| s.bits());
    let b = wta.step(urgencies, dt).map_or(0, |s| s.bits());
    a | b
}

#[panic_handler]
fn panic(_: &PanicInfo<'_>) -> ! {
    loop {}
}
