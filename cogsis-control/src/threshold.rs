//! The paper's control arm: a [`DecisionMaker`] that activates a need when its value crosses a
//! fixed threshold, with optional hysteresis.
//!
//! **It thresholds whatever the controller passes as urgency.** To reproduce the paper's
//! control (charge < 2.5, warmth < 20, heat > 25, all on the *raw* sensor values), configure
//! every need of the controller with [`UrgencyMapping::Identity`](cogsis_sensors::UrgencyMapping::Identity),
//! so the "urgency" the controller hands over is the raw value. The CDM's heat mapping
//! (`Excess { baseline: 45 }`) is zero for every temperature below 45 and could not express
//! "T > 25". [`paper`](crate::paper) builds both arms ready-made.
//!
//! | rule | becomes active when | is released when |
//! |---|---|---|
//! | `Below { level, hysteresis }` | `v < level` | `v ≥ level + hysteresis` |
//! | `Above { level, hysteresis }` | `v > level` | `v ≤ level − hysteresis` |
//! | `Never` | never | — |
//!
//! With `hysteresis = 0` the need is active exactly while the value is past the level, as in
//! the paper.
//!
//! ```
//! use core::time::Duration;
//! use cogsis_cdm::DecisionMaker;
//! use cogsis_control::{Rule, ThresholdControl};
//!
//! // Conflict setup, needs (temperature, charge): flee heat above 25, seek charge below 2.5.
//! let mut control = ThresholdControl::new([Rule::above(25.0), Rule::below(2.5)])?;
//! let dt = Duration::from_millis(225);
//! assert!(control.step(&[20.0, 3.0], dt)?.is_empty());
//! let active = control.step(&[30.0, 2.0], dt)?;
//! assert!(active.contains(0) && active.contains(1));
//! assert!(control.step(&[f32::NAN, 2.0], dt).is_err());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::time::Duration;

use cogsis_cdm::decision::ErrorType;
use cogsis_cdm::{DecisionError, DecisionMaker, MAX_NEEDS, NeedSet, check_urgencies};

use crate::error::ConfigError;

/// When a [`ThresholdControl`] need is active (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Rule {
    /// Active while the value is below `level`; released at `level + hysteresis`.
    Below {
        /// The threshold.
        level: f32,
        /// Release margin, `≥ 0`.
        hysteresis: f32,
    },
    /// Active while the value is above `level`; released at `level − hysteresis`.
    Above {
        /// The threshold.
        level: f32,
        /// Release margin, `≥ 0`.
        hysteresis: f32,
    },
    /// Never active (a need this arm ignores).
    Never,
}

impl Rule {
    /// `Below { level, hysteresis: 0 }`.
    pub const fn below(level: f32) -> Rule {
        Rule::Below {
            level,
            hysteresis: 0.0,
        }
    }

    /// `Above { level, hysteresis: 0 }`.
    pub const fn above(level: f32) -> Rule {
        Rule::Above {
            level,
            hysteresis: 0.0,
        }
    }

    /// The same rule with release margin `hysteresis` (no effect on `Never`).
    pub const fn with_hysteresis(self, hysteresis: f32) -> Rule {
        match self {
            Rule::Below { level, .. } => Rule::Below { level, hysteresis },
            Rule::Above { level, .. } => Rule::Above { level, hysteresis },
            Rule::Never => Rule::Never,
        }
    }

    fn validate(&self) -> Result<(), ConfigError> {
        match *self {
            Rule::Below { level, hysteresis } | Rule::Above { level, hysteresis } => {
                if !level.is_finite() {
                    return Err(ConfigError::value_of(
                        "threshold level must be finite",
                        level,
                    ));
                }
                if !(hysteresis.is_finite() && hysteresis >= 0.0) {
                    return Err(ConfigError::value_of(
                        "threshold hysteresis must be finite and non-negative",
                        hysteresis,
                    ));
                }
                Ok(())
            }
            Rule::Never => Ok(()),
        }
    }

    /// The next activation state for value `v` given the current state `active`.
    pub fn next(&self, active: bool, v: f32) -> bool {
        match (*self, active) {
            (Rule::Below { level, .. }, false) => v < level,
            (Rule::Below { level, hysteresis }, true) => v < level + hysteresis,
            (Rule::Above { level, .. }, false) => v > level,
            (Rule::Above { level, hysteresis }, true) => v > level - hysteresis,
            (Rule::Never, _) => false,
        }
    }
}

/// The threshold decision maker for `N` needs (see the [module docs](self)). No heap; the
/// state is the set of active needs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ThresholdControl<const N: usize> {
    #[cfg_attr(feature = "serde", serde(skip))]
    rules: [Rule; N],
    active: NeedSet,
}

impl<const N: usize> ThresholdControl<N> {
    /// A threshold control with one rule per need; every level finite, every hysteresis
    /// finite and `≥ 0`, and `N ≤ MAX_NEEDS`. A bad rule's error names it, with its value:
    /// `invalid configuration: rules[1] threshold level must be finite: given NaN`.
    pub fn new(rules: [Rule; N]) -> Result<Self, ConfigError> {
        if N > MAX_NEEDS {
            return Err(ConfigError::counts(
                "N must be at most cogsis_cdm::MAX_NEEDS",
                MAX_NEEDS,
                N,
            ));
        }
        for (i, r) in rules.iter().enumerate() {
            r.validate().map_err(|e| e.at("rules", i))?;
        }
        Ok(ThresholdControl {
            rules,
            active: NeedSet::EMPTY,
        })
    }

    /// For rules known valid at compile time (the [`paper`](crate::paper) presets).
    pub(crate) const fn from_valid(rules: [Rule; N]) -> Self {
        ThresholdControl {
            rules,
            active: NeedSet::EMPTY,
        }
    }

    /// The rules.
    pub const fn rules(&self) -> &[Rule; N] {
        &self.rules
    }

    /// The needs active after the last step.
    pub const fn active(&self) -> NeedSet {
        self.active
    }

    /// Releases every need.
    pub fn reset(&mut self) {
        self.active = NeedSet::EMPTY;
    }
}

impl<const N: usize> ErrorType for ThresholdControl<N> {
    type Error = DecisionError;
}

impl<const N: usize> DecisionMaker for ThresholdControl<N> {
    fn needs(&self) -> usize {
        N
    }

    /// Applies each need's rule to its value; `dt` is ignored. Errors (wrong count, NaN,
    /// infinite, negative) leave the state unchanged.
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(N, urgencies)?;
        let mut next = NeedSet::EMPTY;
        for (need, (rule, &v)) in self.rules.iter().zip(urgencies).enumerate() {
            if rule.next(self.active.contains(need), v) {
                next.insert(need);
            }
        }
        self.active = next;
        Ok(next)
    }

    /// `1` for an active need, `0` otherwise.
    fn support(&self, need: usize) -> Option<f32> {
        (need < N).then(|| if self.active.contains(need) { 1.0 } else { 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cogsis_cdm::decision::ErrorKind;

    const DT: Duration = Duration::from_millis(225);

    /// The truth table of the paper's control: (temperature, charge) → active needs, for the
    /// homeostasis arm (warmth < 20, charge < 2.5) and the conflict arm (heat > 25, charge < 2.5).
    #[test]
    fn paper_truth_table() {
        let cases: [(f32, f32, bool, bool, bool); 8] = [
            // temperature, charge, warmth?, heat?, charge?
            (10.0, 5.0, true, false, false),
            (19.9, 2.5, true, false, false),
            (20.0, 2.49, false, false, true),
            (25.0, 2.6, false, false, false),
            (25.1, 2.4, false, true, true),
            (54.0, 0.05, false, true, true),
            (22.0, 15.0, false, false, false),
            (10.0, 0.01, true, false, true),
        ];
        for (t, c, warmth, heat, charge) in cases {
            let mut homeo = ThresholdControl::new([Rule::below(20.0), Rule::below(2.5)]).unwrap();
            let mut conflict =
                ThresholdControl::new([Rule::above(25.0), Rule::below(2.5)]).unwrap();
            let h = homeo.step(&[t, c], DT).unwrap();
            let k = conflict.step(&[t, c], DT).unwrap();
            assert_eq!(
                (h.contains(0), h.contains(1)),
                (warmth, charge),
                "homeo {t} {c}"
            );
            assert_eq!(
                (k.contains(0), k.contains(1)),
                (heat, charge),
                "conflict {t} {c}"
            );
            assert_eq!(
                h.len() + k.len(),
                [warmth, charge, heat, charge]
                    .iter()
                    .filter(|b| **b)
                    .count()
            );
        }
    }

    #[test]
    fn hysteresis_band() {
        let mut c = ThresholdControl::new([Rule::below(2.5).with_hysteresis(1.0)]).unwrap();
        let seq = [
            (3.0, false),
            (2.4, true),
            (3.0, true),
            (3.49, true),
            (3.5, false),
            (3.0, false),
        ];
        for (v, want) in seq {
            assert_eq!(c.step(&[v], DT).unwrap().contains(0), want, "{v}");
        }
        let mut h =
            ThresholdControl::new([Rule::above(25.0).with_hysteresis(5.0), Rule::Never]).unwrap();
        let seq = [
            (26.0, true),
            (21.0, true),
            (20.0, false),
            (24.0, false),
            (25.5, true),
        ];
        for (v, want) in seq {
            let s = h.step(&[v, 100.0], DT).unwrap();
            assert_eq!(s.contains(0), want, "{v}");
            assert!(!s.contains(1));
            assert_eq!(h.support(0), Some(if want { 1.0 } else { 0.0 }));
        }
        assert_eq!(h.support(2), None);
    }

    #[test]
    fn bad_input_leaves_state() {
        let mut c = ThresholdControl::new([Rule::below(2.5), Rule::above(25.0)]).unwrap();
        c.step(&[1.0, 30.0], DT).unwrap();
        let before = c.active();
        assert_eq!(
            c.step(&[1.0], DT).unwrap_err().kind(),
            ErrorKind::WrongNeedCount
        );
        assert_eq!(
            c.step(&[f32::NAN, 1.0], DT).unwrap_err().kind(),
            ErrorKind::NonFiniteUrgency
        );
        assert_eq!(
            c.step(&[1.0, -1.0], DT).unwrap_err().kind(),
            ErrorKind::NegativeUrgency
        );
        assert_eq!(c.active(), before);
        c.reset();
        assert!(c.active().is_empty());
    }

    #[test]
    fn invalid_rules() {
        assert!(ThresholdControl::new([Rule::below(f32::NAN)]).is_err());
        assert!(ThresholdControl::new([Rule::above(1.0).with_hysteresis(-1.0)]).is_err());
        assert!(ThresholdControl::new([Rule::Never; 33]).is_err());
    }

    /// The error names the rule by index and gives the value (it named neither).
    #[test]
    fn invalid_rule_errors_name_the_rule() {
        use std::string::ToString;
        let e = ThresholdControl::new([Rule::below(1.0), Rule::above(f32::NAN)]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid configuration: rules[1] threshold level must be finite: given NaN"
        );
        assert_eq!((e.field(), e.index()), (Some("rules"), Some(1)));
        let e = ThresholdControl::new([Rule::above(1.0).with_hysteresis(-0.5), Rule::Never])
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid configuration: rules[0] threshold hysteresis must be finite and \
             non-negative: given -0.5"
        );
    }
}
