//! The `triad` preset: three needs, each with its own lamp, placed so that serving one need
//! costs another (the paper's discussion: robots with more needs than two).
//!
//! - **temperature** (avoid, as in the conflict setup): heats under the red lamp at (0, 98)
//!   where red > 10, the conflict setup's variable, fail point (55) and urgency calibration.
//! - **charge** (restore): charges under the blue lamp at (40, 108) where blue > 30, at the
//!   conflict setup's slow rate (+0.3 per sensor period); the charger stands in the red
//!   lamp's heat, so charging costs temperature, as in the conflict setup.
//! - **repair** (restore): a third variable that wears down half as fast as charge (−0.05 per
//!   period, +0.5 in its zone) and is restored under the green lamp at the far corner
//!   (224, 10) where green > 30; repairing costs charge (a crossing of about 1.5 arena
//!   widths from the charger), charging costs repair.
//!
//! Lamps as the reference (peak 159.6, σ 50 cm); the arena, robot and time base as the
//! reference model; the trained memory temperature → red, charge → blue, repair → green.
//! Nothing here was fitted to a survival figure.

use cogsis_control::paper;
use cogsis_sensors::{FailDirection, FailPoint, HomeostaticConfig, UrgencyMapping, Zone, presets};

use super::{Config, Lamp, Need, PEAK, SPREAD, Setup};

/// The repair variable: starts at 5, wears down by 0.05 per sensor period, +0.5 in the
/// green lamp's zone, fails below 0.1 (the charge's fail point).
pub const REPAIR: HomeostaticConfig = HomeostaticConfig {
    start: 5.0,
    rise: 0.5,
    fall: 0.05,
    min: 0.01,
    max: 15.0,
    fail: Some(FailPoint {
        value: 0.1,
        direction: FailDirection::Below,
    }),
};

impl Config {
    /// The three-need setup (see the [module docs](self)).
    pub fn triad() -> Self {
        let lamp = |x: f64, y: f64, channel: &str| Lamp {
            position: [x, y],
            channel: channel.into(),
            peak: PEAK,
            spread: SPREAD,
        };
        let lamps = vec![
            lamp(0.0, 98.0, "red"),
            lamp(40.0, 108.0, "blue"),
            lamp(224.0, 10.0, "green"),
        ];
        let needs = vec![
            Need::from_preset(
                "temperature",
                presets::CONFLICT_TEMPERATURE,
                Zone::CONFLICT_HEATING,
                UrgencyMapping::HEAT,
                paper::CONTROL_HEAT,
            ),
            Need::from_preset(
                "charge",
                presets::CONFLICT_CHARGE,
                Zone::HOMEOSTASIS_CHARGING,
                UrgencyMapping::CHARGE,
                paper::CONTROL_CHARGE,
            ),
            Need::from_preset(
                "repair",
                REPAIR,
                Zone {
                    channel: 1,
                    above: 30.0,
                },
                UrgencyMapping::CHARGE,
                paper::CONTROL_CHARGE,
            ),
        ];
        Config::base(
            Setup::Triad,
            lamps,
            needs,
            vec![
                vec![true, false, false],
                vec![false, false, true],
                vec![false, true, false],
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triad_is_valid_and_its_zones_are_apart() {
        let c = Config::triad();
        c.validate().unwrap();
        assert_eq!(c.needs.len(), 3);
        assert_eq!(c.setup, Setup::Triad);
        assert_eq!(
            c.needs
                .iter()
                .map(|n| n.zone_channel.as_str())
                .collect::<Vec<_>>(),
            ["red", "blue", "green"]
        );
        assert_eq!(Config::from_json(&c.to_json().unwrap()).unwrap(), c);
    }
}
