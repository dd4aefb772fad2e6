//! [`MotivationWta`]: motivation-based winner-take-all action selection, the field's standard
//! baseline (Cañamero 1997; Avila-García and Cañamero 2004, 2005), as a [`DecisionMaker`].
//!
//! Each need `i` has a *motivation*
//!
//! ```text
//! m_i = u_i · (β + α · c_i)
//! ```
//!
//! where `u_i` is the need's urgency (the deficit, as passed to
//! [`step`](DecisionMaker::step)) and `c_i` the strength of the need's *cue*: how strongly
//! the colour associated with the need is sensed now. With the defaults `α = 1`, `β = 1` this
//! is the literature's "intensity = deficit + deficit × α·cue"; `β = 0` gives the pure product
//! "deficit × cue" (a need is only motivated where its cue is seen). Cues are set by the
//! caller with [`set_cues`](MotivationWta::set_cues) before a step; they are finite and
//! non-negative on any scale (a normalised `[0, 1]` reading, or the raw light value: `α`
//! absorbs the scale), start at 0 and keep their value until set again. A product that
//! overflows `f32` saturates at `f32::MAX`.
//!
//! **Selection.** At most one need is active, the *winner*:
//!
//! 1. A need is *eligible* while `m_i > threshold` (strictly).
//! 2. With no incumbent (no winner at the last step, or the last winner no longer eligible),
//!    the winner is the eligible need of largest motivation; ties go to the lowest index.
//!    With no eligible need there is no winner.
//! 3. An eligible incumbent `w` keeps winning unless its strongest rival `r` (largest
//!    motivation among the other needs, lowest index on ties) leads it by more than the
//!    margin: `m_r − m_w > margin` switches to `r`. So the incumbent stays while its own
//!    motivation is above the threshold and no rival leads by more than `margin`; a tie
//!    never switches, even with `margin = 0`.
//!
//! Defaults ([`MotivationConfig::DEFAULT`]): `α = 1`, `β = 1`, `threshold = 0` (any positive
//! motivation is eligible), `margin = 0` (the plain winner-take-all, with ties kept by the
//! incumbent). A margin is in motivation units (urgency × factor).
//!
//! [`support(i)`](DecisionMaker::support) is the normalised motivation `m_i / Σ_j m_j` of the
//! last step (0 for every need while all motivations are 0, and before the first step).
//!
//! ```
//! use core::time::Duration;
//! use cogsis_cdm::DecisionMaker;
//! use cogsis_control::{MotivationConfig, MotivationWta};
//!
//! // Needs (temperature, charge); the charging light is seen strongly.
//! let mut wta = MotivationWta::<2>::new(MotivationConfig::DEFAULT.with_margin(0.5))?;
//! let dt = Duration::from_millis(225);
//! wta.set_cues(&[0.0, 1.0])?;
//! // m = [1.0 · 1, 1.5 · (1 + 1)] = [1.0, 3.0]: charge wins.
//! assert_eq!(wta.step(&[1.0, 1.5], dt)?.bits(), 0b10);
//! assert_eq!(wta.winner(), Some(1));
//! assert_eq!(wta.support(1), Some(0.75)); // 3 / (1 + 3)
//! // Temperature now leads by 0.25 < 0.5: charge keeps winning (no dithering) ...
//! assert_eq!(wta.step(&[3.25, 1.5], dt)?.bits(), 0b10);
//! // ... until the lead exceeds the margin.
//! assert_eq!(wta.step(&[3.75, 1.5], dt)?.bits(), 0b01);
//! // Bad input is refused and changes nothing.
//! assert!(wta.step(&[f32::NAN, 1.0], dt).is_err());
//! assert!(wta.set_cues(&[1.0]).is_err());
//! assert_eq!(wta.winner(), Some(0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::fmt;
use core::time::Duration;

use cogsis_cdm::decision::ErrorType;
use cogsis_cdm::{DecisionError, DecisionMaker, MAX_NEEDS, NeedSet, check_urgencies};

use crate::error::ConfigError;

/// Parameters of a [`MotivationWta`] (see the [module docs](self)); every value finite and
/// `≥ 0`.
///
/// ```
/// use cogsis_control::MotivationConfig;
/// let c = MotivationConfig::default();
/// assert_eq!((c.alpha, c.beta, c.threshold, c.margin), (1.0, 1.0, 0.0, 0.0));
/// assert_eq!(c.motivation(2.0, 0.5), 3.0); // 2 · (1 + 1 · 0.5)
/// assert_eq!(c.with_beta(0.0).motivation(2.0, 0.5), 1.0); // deficit × cue
/// assert!(c.with_margin(-1.0).validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MotivationConfig {
    /// Weight of the cue, `α` (default 1).
    pub alpha: f32,
    /// Weight of the urgency alone, `β` (default 1; 0 makes the motivation deficit × cue).
    pub beta: f32,
    /// A need is eligible while its motivation is above this (default 0).
    pub threshold: f32,
    /// The lead by which a rival must exceed the incumbent's motivation to take over
    /// (default 0).
    pub margin: f32,
}

impl MotivationConfig {
    /// `α = 1`, `β = 1`, `threshold = 0`, `margin = 0`.
    pub const DEFAULT: MotivationConfig = MotivationConfig {
        alpha: 1.0,
        beta: 1.0,
        threshold: 0.0,
        margin: 0.0,
    };

    /// The same configuration with cue weight `alpha`.
    pub const fn with_alpha(self, alpha: f32) -> Self {
        MotivationConfig { alpha, ..self }
    }

    /// The same configuration with urgency weight `beta`.
    pub const fn with_beta(self, beta: f32) -> Self {
        MotivationConfig { beta, ..self }
    }

    /// The same configuration with activation threshold `threshold`.
    pub const fn with_threshold(self, threshold: f32) -> Self {
        MotivationConfig { threshold, ..self }
    }

    /// The same configuration with switching margin `margin`.
    pub const fn with_margin(self, margin: f32) -> Self {
        MotivationConfig { margin, ..self }
    }

    /// Checks that `alpha`, `beta`, `threshold` and `margin` are finite and `≥ 0`; the error
    /// names the first that is not and gives its value.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let fields = [
            (
                self.alpha,
                "motivation alpha must be finite and non-negative",
            ),
            (self.beta, "motivation beta must be finite and non-negative"),
            (
                self.threshold,
                "motivation threshold must be finite and non-negative",
            ),
            (
                self.margin,
                "motivation margin must be finite and non-negative",
            ),
        ];
        for (value, what) in fields {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ConfigError::value_of(what, value));
            }
        }
        Ok(())
    }

    /// The motivation `urgency · (β + α · cue)` for a finite, non-negative urgency and cue,
    /// saturated at `f32::MAX` (never NaN for such inputs: a zero urgency gives 0).
    pub fn motivation(&self, urgency: f32, cue: f32) -> f32 {
        let factor = (self.beta + self.alpha * cue).min(f32::MAX);
        (urgency * factor).min(f32::MAX)
    }
}

impl Default for MotivationConfig {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A cue vector refused by [`MotivationWta::set_cues`]; the cues are unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum CueError {
    /// `given` cues for a maker of `expected` needs.
    WrongCount {
        /// The number of needs.
        expected: usize,
        /// The number of cues given.
        given: usize,
    },
    /// The cue of `need` is NaN or infinite.
    NonFinite {
        /// The need.
        need: usize,
    },
    /// The cue of `need` is negative.
    Negative {
        /// The need.
        need: usize,
    },
}

impl fmt::Display for CueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CueError::WrongCount { expected, given } => {
                write!(
                    f,
                    "expected {} (one per need), got {given}",
                    crate::error::Count(expected, "cue")
                )
            }
            CueError::NonFinite { need } => write!(f, "need {need}: cue is NaN or infinite"),
            CueError::Negative { need } => write!(f, "need {need}: cue is negative"),
        }
    }
}

impl core::error::Error for CueError {}

/// Motivation-based winner-take-all for `N` needs (see the [module docs](self) for the
/// exact rules). No heap; the state is the cues, the last step's motivations and the winner.
/// Serializable with the `serde` feature for `N ≤ 32` (serde's array limit).
///
/// ```
/// use core::time::Duration;
/// use cogsis_cdm::DecisionMaker;
/// use cogsis_control::{MotivationConfig, MotivationWta};
///
/// let mut wta = MotivationWta::<3>::new(MotivationConfig::DEFAULT.with_threshold(0.5))?;
/// let dt = Duration::from_millis(225);
/// assert!(wta.step(&[0.2, 0.4, 0.1], dt)?.is_empty()); // nothing above 0.5
/// assert_eq!(wta.step(&[0.2, 0.6, 0.9], dt)?.bits(), 0b100); // the argmax
/// assert_eq!(wta.motivations(), &[0.2, 0.6, 0.9]); // cues 0: m = β · u
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(bound(serialize = "[f32; N]: serde::Serialize"))
)]
pub struct MotivationWta<const N: usize> {
    config: MotivationConfig,
    cues: [f32; N],
    motivations: [f32; N],
    winner: Option<usize>,
}

impl<const N: usize> MotivationWta<N> {
    /// A winner-take-all selector for `N ≤ MAX_NEEDS` needs, cues 0, no winner.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first parameter that is NaN, infinite or negative (with
    /// its value), or the count when `N > MAX_NEEDS`.
    pub fn new(config: MotivationConfig) -> Result<Self, ConfigError> {
        if N > MAX_NEEDS {
            return Err(ConfigError::counts(
                "N must be at most cogsis_cdm::MAX_NEEDS",
                MAX_NEEDS,
                N,
            ));
        }
        config.validate()?;
        Ok(MotivationWta {
            config,
            cues: [0.0; N],
            motivations: [0.0; N],
            winner: None,
        })
    }

    /// The configuration.
    pub const fn config(&self) -> &MotivationConfig {
        &self.config
    }

    /// Sets every need's cue strength for the next steps (they stay until set again).
    ///
    /// # Errors
    /// Wrong count, or a cue NaN, infinite or negative (the first offending need); the cues
    /// are then unchanged.
    pub fn set_cues(&mut self, cues: &[f32]) -> Result<(), CueError> {
        if cues.len() != N {
            return Err(CueError::WrongCount {
                expected: N,
                given: cues.len(),
            });
        }
        for (need, &c) in cues.iter().enumerate() {
            if !c.is_finite() {
                return Err(CueError::NonFinite { need });
            }
            if c < 0.0 {
                return Err(CueError::Negative { need });
            }
        }
        // `-0.0` is stored as 0.
        for (dst, &c) in self.cues.iter_mut().zip(cues) {
            *dst = c + 0.0;
        }
        Ok(())
    }

    /// The cue strengths the next step uses.
    pub const fn cues(&self) -> &[f32; N] {
        &self.cues
    }

    /// The motivations of the last step (all 0 before the first).
    pub const fn motivations(&self) -> &[f32; N] {
        &self.motivations
    }

    /// The winner of the last step, if any.
    pub const fn winner(&self) -> Option<usize> {
        self.winner
    }

    /// The active needs after the last step: the winner alone, or none.
    pub fn active(&self) -> NeedSet {
        let mut set = NeedSet::EMPTY;
        if let Some(w) = self.winner {
            set.insert(w);
        }
        set
    }

    /// Releases the winner and zeroes the motivations; the cues are kept.
    pub fn reset(&mut self) {
        self.winner = None;
        self.motivations = [0.0; N];
    }
}

/// The first index of largest motivation among those `> threshold`, skipping `skip`.
fn strongest(m: &[f32], skip: Option<usize>, threshold: f32) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &v) in m.iter().enumerate() {
        if Some(i) == skip || v <= threshold {
            continue;
        }
        if best.is_none_or(|b| v > m[b]) {
            best = Some(i);
        }
    }
    best
}

/// The winner for motivations `m` given the last winner (see the module docs).
fn select(config: &MotivationConfig, m: &[f32], incumbent: Option<usize>) -> Option<usize> {
    let threshold = config.threshold;
    match incumbent.filter(|&w| m.get(w).is_some_and(|&v| v > threshold)) {
        Some(w) => match strongest(m, Some(w), threshold) {
            Some(r) if m[r] - m[w] > config.margin => Some(r),
            _ => Some(w),
        },
        None => strongest(m, None, threshold),
    }
}

impl<const N: usize> ErrorType for MotivationWta<N> {
    type Error = DecisionError;
}

impl<const N: usize> DecisionMaker for MotivationWta<N> {
    fn needs(&self) -> usize {
        N
    }

    /// Computes the motivations from `urgencies` and the cues and selects the winner; `dt`
    /// is ignored. Errors (wrong count, NaN, infinite, negative) leave the state unchanged.
    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(N, urgencies)?;
        let mut m = [0.0f32; N];
        for ((m, &u), &c) in m.iter_mut().zip(urgencies).zip(&self.cues) {
            // `+ 0.0` turns an urgency of -0.0 into 0.
            *m = self.config.motivation(u + 0.0, c);
        }
        self.winner = select(&self.config, &m, self.winner);
        self.motivations = m;
        Ok(self.active())
    }

    /// `m_i / Σ_j m_j` of the last step (summed in `f64`, so it never overflows), 0 while
    /// every motivation is 0; `None` for `need >= N`.
    fn support(&self, need: usize) -> Option<f32> {
        let m = *self.motivations.get(need)?;
        let total: f64 = self.motivations.iter().map(|&v| f64::from(v)).sum();
        Some(if total > 0.0 {
            (f64::from(m) / total) as f32
        } else {
            0.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cogsis_cdm::decision::ErrorKind;

    const DT: Duration = Duration::from_millis(225);

    fn wta<const N: usize>(config: MotivationConfig) -> MotivationWta<N> {
        MotivationWta::new(config).unwrap()
    }

    #[test]
    fn argmax_with_ties_to_the_lowest_index() {
        let mut w = wta::<3>(MotivationConfig::DEFAULT);
        assert_eq!(w.step(&[1.0, 2.0, 2.0], DT).unwrap().bits(), 0b010);
        w.reset();
        assert_eq!(w.step(&[0.0, 0.0, 0.0], DT).unwrap(), NeedSet::EMPTY);
        assert_eq!(w.support(0), Some(0.0));
        assert_eq!(w.support(3), None);
    }

    #[test]
    fn cue_weighting() {
        let mut w = wta::<2>(MotivationConfig::DEFAULT.with_alpha(2.0).with_beta(0.0));
        w.set_cues(&[0.0, 0.25]).unwrap();
        // β = 0: need 0 has no cue, so no motivation however urgent.
        w.step(&[100.0, 1.0], DT).unwrap();
        assert_eq!(w.motivations(), &[0.0, 0.5]);
        assert_eq!(w.winner(), Some(1));
        assert_eq!(w.support(1), Some(1.0));
    }

    #[test]
    fn incumbent_stays_within_the_margin_and_above_threshold() {
        let mut w = wta::<2>(
            MotivationConfig::DEFAULT
                .with_threshold(1.0)
                .with_margin(0.5),
        );
        let seq: [([f32; 2], Option<usize>); 7] = [
            ([0.5, 0.9], None),      // nothing above 1
            ([1.2, 1.1], Some(0)),   // argmax
            ([1.25, 1.75], Some(0)), // a lead of 0.5 is not more than 0.5
            ([1.25, 1.8], Some(1)),
            ([1.6, 1.5], Some(1)), // trailing by less than the margin: kept
            ([3.0, 0.9], Some(0)), // incumbent fell to the threshold: released
            ([1.0, 1.0], None),    // nothing strictly above 1
        ];
        for (u, want) in seq {
            w.step(&u, DT).unwrap();
            assert_eq!(w.winner(), want, "{u:?}");
        }
    }

    #[test]
    fn saturation_never_gives_nan() {
        let mut w = wta::<2>(MotivationConfig::DEFAULT.with_alpha(f32::MAX));
        w.set_cues(&[f32::MAX, 0.0]).unwrap();
        w.step(&[0.0, f32::MAX], DT).unwrap();
        assert_eq!(w.motivations(), &[0.0, f32::MAX]);
        w.step(&[f32::MAX, f32::MAX], DT).unwrap();
        assert_eq!(w.motivations(), &[f32::MAX, f32::MAX]);
        assert_eq!(w.support(0), Some(0.5));
    }

    #[test]
    fn bad_input_leaves_state() {
        let mut w = wta::<2>(MotivationConfig::DEFAULT);
        w.set_cues(&[0.5, 0.0]).unwrap();
        w.step(&[1.0, 1.2], DT).unwrap();
        let before = w;
        assert_eq!(
            w.step(&[1.0], DT).unwrap_err().kind(),
            ErrorKind::WrongNeedCount
        );
        assert_eq!(
            w.step(&[1.0, f32::INFINITY], DT).unwrap_err(),
            DecisionError::non_finite(1)
        );
        assert_eq!(
            w.step(&[-1.0, 0.0], DT).unwrap_err(),
            DecisionError::negative(0)
        );
        assert_eq!(
            w.set_cues(&[0.0, 0.0, 0.0]),
            Err(CueError::WrongCount {
                expected: 2,
                given: 3
            })
        );
        assert_eq!(
            w.set_cues(&[0.0, f32::NAN]),
            Err(CueError::NonFinite { need: 1 })
        );
        assert_eq!(
            w.set_cues(&[-0.1, 0.0]),
            Err(CueError::Negative { need: 0 })
        );
        assert_eq!(w, before);
    }

    #[test]
    fn invalid_configs() {
        for c in [
            MotivationConfig::DEFAULT.with_alpha(f32::NAN),
            MotivationConfig::DEFAULT.with_beta(-1.0),
            MotivationConfig::DEFAULT.with_threshold(f32::INFINITY),
            MotivationConfig::DEFAULT.with_margin(-0.1),
        ] {
            let err = MotivationWta::<2>::new(c).unwrap_err();
            assert!(err.value().is_some(), "{err}");
        }
        let err = MotivationWta::<33>::new(MotivationConfig::DEFAULT).unwrap_err();
        assert_eq!((err.expected(), err.given()), (Some(32), Some(33)));
    }
}
