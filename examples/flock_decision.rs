//! Drives the flocking CDM with a scripted urgency schedule and prints the decision timeline.
//!
//! Charge falls from full (C = 20) to nearly empty, then recovers on the charger; meanwhile
//! the temperature rises from 30 to 70 degrees. Urgencies follow docs/reference-model.md §2: heat (need 0,
//! to avoid) `max(T/45 − 1, 0)`, charge (need 1, to restore) `max(20/(2C) − 1, 0)`.
//!
//! `cargo run -p cogsis-examples --example flock_decision`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::{DecisionMaker, Flock, FlockConfig, NeedSet};
use rand_core::SeedableRng;

const STEPS: u32 = 6_000;

/// Charge: falls 20 → 1 over the first third, stays low, then recovers to 20.
fn charge(t: u32) -> f32 {
    let x = t as f32 / STEPS as f32;
    if x < 0.3 {
        20.0 - 19.0 * x / 0.3
    } else if x < 0.45 {
        1.0
    } else if x < 0.6 {
        1.0 + 19.0 * (x - 0.45) / 0.15
    } else {
        20.0
    }
}

/// Temperature: 30 until half-way, then rising to 70.
fn temperature(t: u32) -> f32 {
    let x = t as f32 / STEPS as f32;
    if x < 0.5 {
        30.0
    } else {
        30.0 + 40.0 * (x - 0.5) / 0.5
    }
}

fn names(s: NeedSet) -> String {
    let v: Vec<&str> = s
        .iter()
        .map(|n| if n == 0 { "avoid-heat" } else { "charge" })
        .collect();
    if v.is_empty() {
        "-".into()
    } else {
        v.join("+")
    }
}

fn main() {
    let config = FlockConfig::<f32>::default();
    let mut rng = rand_pcg::Pcg32::seed_from_u64(2022);
    let mut cdm = Flock::<f32, 15>::new(&config, &mut rng).unwrap();
    let dt = Duration::from_millis(225);
    println!("step   T(°C)  C     u_heat u_charge | at heat  at charge  at neutral | decision");
    let mut last = NeedSet::new();
    for t in 0..STEPS {
        let (temp, c) = (temperature(t), charge(t));
        let heat = (temp / 45.0 - 1.0).max(0.0);
        let chg = if c <= 0.0 {
            1e6
        } else {
            (20.0 / (2.0 * c) - 1.0).max(0.0)
        };
        let active = cdm.step(&[heat, chg], dt).unwrap();
        let o = cdm.occupancies();
        if t % 250 == 0 || active != last {
            println!(
                "{t:5}  {temp:5.1}  {c:5.2} {heat:6.3} {chg:8.3} | {:7}  {:9}  {:10} | {}{}",
                o[0],
                o[1],
                o[2],
                names(active),
                if active != last { "   <- switch" } else { "" }
            );
        }
        last = active;
    }
}
