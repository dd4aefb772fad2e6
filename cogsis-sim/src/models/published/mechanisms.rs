//! The published simulation's mechanisms, one switch each.
//!
//! Every field of [`Mechanisms`] names one way the authors' published simulation differs
//! from the model the paper describes (the reference model document, "the published
//! simulation, mechanism by mechanism"). Its first value is the published behaviour (the
//! default); its second switches that mechanism alone back to the intended behaviour. In a
//! configuration file they sit under `"published"`, e.g.
//! `"published": { "sensing": "true_position" }`; fields left out keep the published value.

use serde::{Deserialize, Serialize};

/// Declares a two-valued switch: the published behaviour first (the default), then the
/// intended one, with their names in configuration files.
macro_rules! switch {
    ($(#[$doc:meta])* $name:ident { $(#[$pdoc:meta])* $published:ident = $pname:literal,
      $(#[$idoc:meta])* $intended:ident = $iname:literal $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
        pub enum $name {
            $(#[$pdoc])*
            #[default]
            #[serde(rename = $pname)]
            $published,
            $(#[$idoc])*
            #[serde(rename = $iname)]
            $intended,
        }

        impl $name {
            /// Whether this is the published behaviour.
            pub const fn is_published(self) -> bool {
                matches!(self, $name::$published)
            }

            /// The value's name in configuration files.
            pub const fn name(self) -> &'static str {
                match self {
                    $name::$published => $pname,
                    $name::$intended => $iname,
                }
            }

            /// Both names, the published one first.
            pub const NAMES: [&'static str; 2] = [$pname, $iname];

            /// The published behaviour.
            pub const DEFAULT: Self = $name::$published;
        }
    };
}

switch!(
    /// 1. Where the robot senses the light.
    Sensing {
        /// The scaling slip: the image is built at 4 px/cm but the position in cm is used as
        /// a pixel offset from the image centre, so the robot at arena-centred position p
        /// senses the light at p / 4.
        QuarterOffset = "quarter_offset",
        /// At the robot's true position.
        TruePosition = "true_position",
    }
);

switch!(
    /// 2. Light values.
    LightValues {
        /// Integers: the image adds each lamp's light and rounds; zone tests and
        /// chromotaxis compare integers.
        Integer = "integer",
        /// Real numbers.
        Real = "real",
    }
);

switch!(
    /// 3. The loop schedule.
    Schedule {
        /// Each loop the CDM steps k times, then the robot takes one tick (conflict: k = 2,
        /// 5 cm forward steps; homeostasis: k = 5, 7 cm); the internal variables update
        /// every 10 CDM steps from the last light reading polled, and the charging/cooling
        /// flags refresh only then.
        Loops = "loops",
        /// The intended time base: the configuration's CDM steps per tick and step length,
        /// internal variables updated every sensor period from the light at the robot then.
        Ticks = "ticks",
    }
);

switch!(
    /// 4. Start values of the internal variables.
    StartValues {
        /// As published: homeostasis temperature starts at 30 (the paper's table: 10).
        Published = "published",
        /// The paper's tables (the configuration's `start`).
        Paper = "paper",
    }
);

switch!(
    /// 5. The urgency calibration (sensor value to attractor strength).
    Calibration {
        /// As published: conflict heat max(T/45 − 1, 0), charge max(20/(2C) − 1, 0);
        /// homeostasis warmth max(15/(2T) − 1, 0) (zero for every T ≥ 10), charge
        /// max(5/(2C) − 1, 0).
        Published = "published",
        /// The configuration's urgency mappings (the conflict code's baselines in both
        /// setups).
        Reference = "reference",
    }
);

switch!(
    /// 6. The dwell of a tick.
    Dwell {
        /// Sleeping 10 loops means 9 idle loops and a normal one, after which the sleep can
        /// re-arm; the sleep is armed after the tick's move when a need is being met.
        Published = "published",
        /// The configuration's `dwell_ticks` idle ticks, armed at the start of a tick in
        /// which a need is being met.
        Intended = "intended",
    }
);

switch!(
    /// 7. Chromotaxis probing.
    Probing {
        /// Inside one tick: poll, probe left, back, probe right, then choose, every poll
        /// re-sending the light to the CDM and checking failure; a tick after wandering
        /// probes at once.
        InTick = "in_tick",
        /// One motion per tick: the probe is spread over the following ticks.
        OverTicks = "over_ticks",
    }
);

switch!(
    /// 8. Walls.
    Walls {
        /// A soft box 10 cm inside the walls with a look-ahead whose axes are swapped
        /// relative to the logo heading, mirror turns at the sides, fixed headings in the
        /// corners, unchecked extra steps; no hard wall (escapes are counted and prevented).
        SoftBox = "soft_box",
        /// Hard walls; within the wall margin the robot turns away as
        /// `robot.wall_turn` says.
        Intended = "intended",
    }
);

switch!(
    /// 9. The threshold arm in the conflict setup.
    ThresholdConflict {
        /// Charge < 2.5 seeks red, temperature > 25 flees red, seek wins over flee (the CMM's
        /// recall is discarded), and the arm never dwells.
        Published = "published",
        /// Its decisions go through the internal image like the CDM's (opposite cues cancel)
        /// and it dwells while a need is being met.
        Intended = "intended",
    }
);

switch!(
    /// 10. The threshold arm in the homeostasis setup.
    ThresholdHomeostasis {
        /// Its dwell reads the decisions of a CDM left running in the background.
        Published = "published",
        /// It dwells on its own decisions.
        Intended = "intended",
    }
);

switch!(
    /// 11. Failure checks.
    Failure {
        /// At every poll: charge < 0.1 (CDM arm) or ≤ 0.1 (threshold arm); temperature ≥ 55
        /// in the conflict setup only.
        EveryPoll = "every_poll",
        /// After each update of the internal variables, with the configuration's fail
        /// points for both arms.
        AtUpdate = "at_update",
    }
);

switch!(
    /// 12. The start pose.
    StartPose {
        /// Drawn independently for each arm (the arms are not paired).
        Unpaired = "unpaired",
        /// The same pose for both arms of a replicate.
        Paired = "paired",
    }
);

switch!(
    /// 13. The clock.
    Clock {
        /// Loops counted at 0.45 s each, capped at `cap_loops`.
        Loops = "loops",
        /// Simulated time of the CDM steps (the configuration's `timing.cdm_step` each),
        /// capped at `timing.cap`.
        Simulated = "simulated",
    }
);

switch!(
    /// 14. The flock's update order.
    FlockOrder {
        /// As the authors' C++ core: agents updated one after another, in place (each sees
        /// the earlier agents' new headings and positions); `cogsis-cdm`'s
        /// `UpdateOrder::Sequential`. It is what makes the flock's latency at weak urgencies
        /// (the conflict setup's heat) match the core's.
        Sequential = "sequential",
        /// Every agent reads the same snapshot of the previous step (`cogsis-cdm`'s
        /// reference flock).
        Synchronous = "synchronous",
    }
);

/// Every mechanism of the published simulation, each switchable alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Mechanisms {
    /// 1. Where the robot senses the light.
    pub sensing: Sensing,
    /// 2. Integer or real light values.
    pub light: LightValues,
    /// 3. The loop schedule.
    pub schedule: Schedule,
    /// 4. Start values.
    pub start_values: StartValues,
    /// 5. Urgency calibration.
    pub calibration: Calibration,
    /// 6. The dwell.
    pub dwell: Dwell,
    /// 7. Chromotaxis probing.
    pub probing: Probing,
    /// 8. Walls.
    pub walls: Walls,
    /// 9. The threshold arm, conflict setup.
    pub threshold_conflict: ThresholdConflict,
    /// 10. The threshold arm, homeostasis setup.
    pub threshold_homeostasis: ThresholdHomeostasis,
    /// 11. Failure checks.
    pub failure: Failure,
    /// 12. Start pose.
    pub start_pose: StartPose,
    /// 13. The clock.
    pub clock: Clock,
    /// 14. The flock's update order.
    pub flock: FlockOrder,
    /// The cap in loops with the published clock (default 20,000 loops, 150 minutes at
    /// 0.45 s per loop).
    pub cap_loops: u64,
}

/// The default cap of the published model, loops.
pub const CAP_LOOPS: u64 = 20_000;

/// Seconds per loop of the published clock (the authors' logs come to about 0.45 s per loop).
pub const LOOP_SECONDS: f64 = 0.45;

impl Default for Mechanisms {
    fn default() -> Self {
        Mechanisms::PUBLISHED
    }
}

/// One switch, by its configuration name, for the ablation and the command line.
#[derive(Debug, Clone, Copy)]
pub struct Switch {
    /// The field's name (`"sensing"`).
    pub name: &'static str,
    /// Its published and intended values' names.
    pub values: [&'static str; 2],
    set_intended: fn(&mut Mechanisms),
}

impl Switch {
    /// Switches this mechanism alone to its intended behaviour.
    pub fn turn_off(&self, m: &mut Mechanisms) {
        (self.set_intended)(m);
    }
}

macro_rules! switches {
    ($($field:ident : $ty:ident :: $off:ident),* $(,)?) => {
        /// Every switch, in the order of the reference model's table.
        pub const SWITCHES: &[Switch] = &[$(Switch {
            name: stringify!($field),
            values: $ty::NAMES,
            set_intended: |m| m.$field = $ty::$off,
        }),*];

        impl Mechanisms {
            /// Every mechanism as published.
            pub const PUBLISHED: Mechanisms = Mechanisms {
                $($field: $ty::DEFAULT,)*
                cap_loops: CAP_LOOPS,
            };

            /// Every mechanism switched off: the intended behaviour throughout.
            pub const INTENDED: Mechanisms = Mechanisms {
                $($field: $ty::$off,)*
                cap_loops: CAP_LOOPS,
            };

            /// The names of the switches that are off (intended), in table order.
            pub fn off(&self) -> Vec<&'static str> {
                let mut v = Vec::new();
                $(if !self.$field.is_published() { v.push(stringify!($field)); })*
                v
            }
        }
    };
}

switches!(
    sensing: Sensing::TruePosition,
    light: LightValues::Real,
    schedule: Schedule::Ticks,
    start_values: StartValues::Paper,
    calibration: Calibration::Reference,
    dwell: Dwell::Intended,
    probing: Probing::OverTicks,
    walls: Walls::Intended,
    threshold_conflict: ThresholdConflict::Intended,
    threshold_homeostasis: ThresholdHomeostasis::Intended,
    failure: Failure::AtUpdate,
    start_pose: StartPose::Paired,
    clock: Clock::Simulated,
    flock: FlockOrder::Synchronous,
);

/// The switch called `name`.
pub fn switch(name: &str) -> Option<&'static Switch> {
    SWITCHES.iter().find(|s| s.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_switch_turns_off_alone() {
        for s in SWITCHES {
            let mut m = Mechanisms::PUBLISHED;
            s.turn_off(&mut m);
            assert_eq!(m.off(), vec![s.name]);
        }
        let mut m = Mechanisms::PUBLISHED;
        for s in SWITCHES {
            s.turn_off(&mut m);
        }
        assert_eq!(m, Mechanisms::INTENDED);
        assert_eq!(SWITCHES.len(), 14);
    }

    #[test]
    fn config_names_round_trip() {
        let m: Mechanisms = serde_json::from_str(r#"{"sensing": "true_position"}"#).unwrap();
        assert_eq!(m.sensing, Sensing::TruePosition);
        assert_eq!(m.off(), vec!["sensing"]);
        assert!(serde_json::from_str::<Mechanisms>(r#"{"sensing": "half"}"#).is_err());
        assert!(serde_json::from_str::<Mechanisms>(r#"{"sensng": "true_position"}"#).is_err());
        let text = serde_json::to_string(&Mechanisms::PUBLISHED).unwrap();
        assert!(text.contains(r#""sensing":"quarter_offset""#), "{text}");
    }
}
