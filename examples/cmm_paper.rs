//! The paper's internal image, step by step: a 2 × 3 CMM (needs in `cogsis_control::paper`'s
//! order: temperature, charge; colours: red, green, blue) learns from coincident events, then tells the robot what to seek
//! or flee, in the homeostasis and the conflict setups.
//!
//! Run: `cargo run -p cogsis-examples --example cmm_paper`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_cmm::{CmmError, FixedCmm, InternalImage, words_for};

const NEEDS: [&str; 2] = ["temperature", "charge"];
const COLOURS: [&str; 3] = ["red", "green", "blue"];

fn describe(act: &[i8]) -> String {
    let mut parts = Vec::new();
    for (c, &a) in COLOURS.iter().zip(act) {
        match a {
            1 => parts.push(format!("seek {c}")),
            -1 => parts.push(format!("flee {c}")),
            _ => {}
        }
    }
    if parts.is_empty() {
        "neither seek nor flee".into()
    } else {
        parts.join(", ")
    }
}

fn main() -> Result<(), CmmError> {
    println!("Homeostasis setup: rows {NEEDS:?}, columns {COLOURS:?}\n");
    let mut ii = FixedCmm::<{ words_for(2, 3) }>::new(2, 3)?;
    println!("empty:\n{ii}\n");
    // An internal event (charge fell below its threshold) coincides with an external one
    // (the blue channel rose above its own): one-shot learning.
    ii.learn(&[false, true], &[false, false, true])?;
    println!("after the blue charging lamp:\n{ii}\n");
    ii.learn(&[true, false], &[true, false, false])?;
    println!("after the red warming lamp too:\n{ii}\n");

    for (cue, what) in [
        ([0i8, 1], "charge urgent"),
        ([1, 0], "warmth urgent"),
        ([1, 1], "both urgent"),
    ] {
        let mut act = [0i8; 3];
        ii.recall_signed(&cue, &mut act)?;
        println!("{what:>14} -> {act:?}: {}", describe(&act));
    }

    println!("\nConflict setup: the red lamp charges and heats.\n");
    let mut conflict = FixedCmm::<2>::new(2, 3)?;
    conflict.learn(&[true, true], &[true, false, false])?;
    println!("{conflict}\n");
    for (cue, what) in [
        ([0i8, 1], "charge urgent"),
        ([-1, 0], "heat urgent"),
        ([-1, 1], "both urgent"),
    ] {
        let mut act = [0i8; 3];
        conflict.recall_signed(&cue, &mut act)?;
        println!("{what:>14} -> {act:?}: {}", describe(&act));
    }

    // Bad input is an error with a kind, never a panic.
    let err = ii.recall_signed(&[2, 0], &mut [0; 3]).unwrap_err();
    println!("\nbad cue: {err}");
    Ok(())
}
