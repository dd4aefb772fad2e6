//! [`Ensemble`]: a [`DecisionMaker`] made of several decision makers whose decisions are
//! combined need by need, with no heap.
//!
//! The members are held by value in an array `[M; K]` (`K` makers of one type) or in a tuple
//! of 2, 3 or 4 makers of different types, e.g. `(Flock<f32, 15>, ThresholdControl<2>)`.
//! Every member is given the same urgencies and `dt` at each step, in member order, and the
//! ensemble's decision is their results combined by a [`Combine`] rule. All members must
//! serve the same number of needs ([`Ensemble::new`] checks it).
//!
//! | rule | need `i` is active when | [`support(i)`](DecisionMaker::support) |
//! |---|---|---|
//! | [`Any`](Combine::Any) | at least one member has it active (union) | share of members with `i` active |
//! | [`All`](Combine::All) | every member has it active (intersection) | share of members with `i` active |
//! | [`Majority`](Combine::Majority) | more than half the members have it active (`2·votes > K`) | share of members with `i` active |
//! | [`Weighted { threshold }`](Combine::Weighted) | the mean member support for `i` is `≥ threshold` | that mean |
//!
//! *Member support* (for `Weighted`, and [`Ensemble::mean_support`]) is the member's own
//! [`support(i)`](DecisionMaker::support) after its step, clamped to `[0, 1]` (NaN counts as
//! 0); a member that returns `None` counts `1.0` when `i` is in the [`NeedSet`] it returned and
//! `0.0` otherwise. The mean is the sum in member order divided by the number of members, so
//! it is deterministic. Before the first step every vote and mean is 0 and no need is active.
//!
//! Because every rule reads the same votes, `Any ⊇ Majority ⊇ All` holds at every step for
//! the same members; [`Ensemble::active_under`] evaluates another rule on the last step's
//! votes without stepping.
//!
//! # A failing member leaves every member unchanged
//!
//! The [`DecisionMaker`] contract says a failing step leaves the maker's state unchanged. An
//! ensemble keeps it for all its members: before stepping, it clones the members (the
//! [`Members`] bound requires `Clone`), steps the originals in place in member order, and if
//! member `j` fails it puts the copy back and returns [`EnsembleError::Member`] with index
//! `j` and the member's own error. The votes, means and decision of the ensemble are only
//! written after every member succeeded.
//!
//! *Why a copy rather than validating first:* the trait has no dry run, and a member may fail
//! for reasons the ensemble cannot foresee (its own configuration-dependent checks), so
//! checking the urgencies up front (with [`check_urgencies`](cogsis_cdm::check_urgencies))
//! could not guarantee the contract for every member. The copy is taken before stepping in
//! place, not stepped in place of the originals, so a successful step costs one copy of the
//! members and a failing one a second move. *Cost:* one `clone` of all members per step, and
//! as much stack while the step runs: for `(Flock<f32, 15>, ThresholdControl<2>)` about
//! 1.5 KB of `memcpy`, small beside the flock's step. An ensemble of one member takes no copy
//! (the member's own contract already suffices).
//!
//! ```
//! use core::time::Duration;
//! use cogsis_cdm::{DecisionMaker, Flock, FlockConfig};
//! use cogsis_control::{Combine, Ensemble, Rule, ThresholdControl};
//!
//! // The paper's flock and a threshold on the same urgencies: act when either decides.
//! let flock = Flock::<f32, 15>::seeded(&FlockConfig::default(), 1)?;
//! let threshold = ThresholdControl::new([Rule::above(2.0), Rule::above(2.0)])?;
//! let mut both = Ensemble::new((flock, threshold), Combine::Any)?;
//! let dt = Duration::from_millis(225);
//! let active = both.step(&[0.0, 3.0], dt)?;
//! assert!(active.contains(1)); // the threshold fires at once, the flock has not moved yet
//! assert_eq!(both.votes(1), Some(1));
//! assert_eq!(both.support(1), Some(0.5)); // one of two members
//!
//! // A member's error names the member; nothing changed.
//! let err = both.step(&[0.0, f32::NAN], dt).unwrap_err();
//! assert_eq!(err.member(), 0);
//! assert_eq!(err.to_string(), "ensemble member 0: need 1: urgency is NaN or infinite");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::fmt;
use core::time::Duration;

use cogsis_cdm::decision::{Error, ErrorKind, ErrorType};
use cogsis_cdm::{DecisionMaker, MAX_NEEDS, NeedSet};

/// How an [`Ensemble`] combines its members' decisions (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Combine {
    /// A need is active when any member has it active (the union).
    Any,
    /// A need is active when every member has it active (the intersection).
    All,
    /// A need is active when more than half of the members have it active.
    Majority,
    /// A need is active when the mean member support for it is `≥ threshold`.
    Weighted {
        /// In `[0, 1]` and finite; `0` activates every need.
        threshold: f32,
    },
}

impl Combine {
    /// `Weighted { threshold }`, checked ([`validate`](Self::validate)).
    ///
    /// ```
    /// use cogsis_control::Combine;
    /// assert_eq!(Combine::weighted(0.5), Ok(Combine::Weighted { threshold: 0.5 }));
    /// assert!(Combine::weighted(1.5).is_err());
    /// assert!(Combine::weighted(f32::NAN).is_err());
    /// ```
    pub fn weighted(threshold: f32) -> Result<Combine, EnsembleConfigError> {
        let rule = Combine::Weighted { threshold };
        rule.validate()?;
        Ok(rule)
    }

    /// Checks the rule: a `Weighted` threshold must be finite and in `[0, 1]`.
    pub fn validate(&self) -> Result<(), EnsembleConfigError> {
        match *self {
            Combine::Weighted { threshold } if !(0.0..=1.0).contains(&threshold) => {
                Err(EnsembleConfigError::Threshold { threshold })
            }
            _ => Ok(()),
        }
    }

    /// Whether a need with `votes` of `members` members active and mean support `mean` is
    /// active under this rule.
    fn decides(&self, votes: u32, members: usize, mean: f32) -> bool {
        let votes = votes as usize;
        match *self {
            Combine::Any => votes >= 1,
            Combine::All => votes >= members,
            Combine::Majority => votes > members / 2,
            Combine::Weighted { threshold } => mean >= threshold,
        }
    }
}

/// An invalid [`Ensemble`] or [`Combine`] configuration.
///
/// ```
/// use cogsis_control::{Combine, Ensemble, EnsembleConfigError, Rule, ThresholdControl};
///
/// let two = ThresholdControl::new([Rule::below(1.0); 2])?;
/// let three = ThresholdControl::new([Rule::below(1.0); 3])?;
/// let err = Ensemble::new((two, two, three), Combine::Majority).unwrap_err();
/// assert_eq!(err, EnsembleConfigError::NeedsMismatch { member: 2, expected: 2, given: 3 });
/// assert_eq!(
///     err.to_string(),
///     "invalid ensemble: member 2 serves 3 needs, member 0 serves 2"
/// );
/// # Ok::<(), cogsis_control::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[non_exhaustive]
pub enum EnsembleConfigError {
    /// The ensemble has no members (an empty array).
    NoMembers,
    /// Member `member` serves `given` needs where member 0 serves `expected`.
    NeedsMismatch {
        /// Index of the first member that disagrees with member 0.
        member: usize,
        /// Member 0's number of needs.
        expected: usize,
        /// This member's number of needs.
        given: usize,
    },
    /// The members serve more needs than a [`NeedSet`] holds ([`MAX_NEEDS`]).
    TooManyNeeds {
        /// The members' number of needs.
        needs: usize,
    },
    /// A [`Combine::Weighted`] threshold that is NaN, infinite or outside `[0, 1]`.
    Threshold {
        /// The threshold given.
        threshold: f32,
    },
}

impl fmt::Display for EnsembleConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("invalid ensemble: ")?;
        match *self {
            EnsembleConfigError::NoMembers => f.write_str("no members"),
            EnsembleConfigError::NeedsMismatch {
                member,
                expected,
                given,
            } => write!(
                f,
                "member {member} serves {}, member 0 serves {expected}",
                crate::error::Count(given, "need")
            ),
            EnsembleConfigError::TooManyNeeds { needs } => write!(
                f,
                "the members serve {needs} needs, at most {MAX_NEEDS} are supported"
            ),
            EnsembleConfigError::Threshold { threshold } => write!(
                f,
                "the weighted threshold must be finite and in [0, 1]: given {threshold}"
            ),
        }
    }
}

impl core::error::Error for EnsembleConfigError {}

/// The error of an [`Ensemble`] step, generic over the members' error `E` (for an array
/// `[M; K]`, `M::Error`; for a tuple, [`OneOf2`], [`OneOf3`] or [`OneOf4`] of theirs).
///
/// Either way the step changed nothing: no member, and not the ensemble's decision.
///
/// ```
/// use core::time::Duration;
/// use cogsis_cdm::decision::ErrorKind;
/// use cogsis_cdm::DecisionMaker;
/// use cogsis_control::{Combine, Ensemble, EnsembleError, Rule, ThresholdControl};
///
/// let t = ThresholdControl::new([Rule::below(1.0)])?;
/// let mut e = Ensemble::new([t; 3], Combine::All)?;
/// let err = e.step(&[-1.0], Duration::ZERO).unwrap_err();
/// assert!(matches!(err, EnsembleError::Member { member: 0, .. }));
/// assert_eq!(cogsis_cdm::decision::Error::kind(&err), ErrorKind::NegativeUrgency);
/// assert_eq!(err.member_error().and_then(|e| e.need()), Some(0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum EnsembleError<E> {
    /// Member `member` failed its step with `error` (its own error).
    Member {
        /// Index of the failing member (array index or tuple position).
        member: usize,
        /// The member's error.
        error: E,
    },
    /// Member `member` no longer serves the ensemble's number of needs (it was replaced
    /// through [`Ensemble::members_mut`] by one of another size). Checked before any member
    /// steps.
    NeedsChanged {
        /// Index of the member.
        member: usize,
        /// The ensemble's number of needs.
        expected: usize,
        /// The member's number of needs now.
        given: usize,
    },
}

impl<E> EnsembleError<E> {
    /// Index of the member the error concerns.
    pub const fn member(&self) -> usize {
        match *self {
            EnsembleError::Member { member, .. } | EnsembleError::NeedsChanged { member, .. } => {
                member
            }
        }
    }

    /// The member's own error, for a [`Member`](EnsembleError::Member) error.
    pub const fn member_error(&self) -> Option<&E> {
        match self {
            EnsembleError::Member { error, .. } => Some(error),
            EnsembleError::NeedsChanged { .. } => None,
        }
    }
}

impl<E: Error> Error for EnsembleError<E> {
    /// The member's error kind; [`ErrorKind::Other`] for
    /// [`NeedsChanged`](EnsembleError::NeedsChanged).
    fn kind(&self) -> ErrorKind {
        match self {
            EnsembleError::Member { error, .. } => error.kind(),
            EnsembleError::NeedsChanged { .. } => ErrorKind::Other,
        }
    }
}

impl<E: fmt::Display> fmt::Display for EnsembleError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnsembleError::Member { member, error } => {
                write!(f, "ensemble member {member}: {error}")
            }
            EnsembleError::NeedsChanged {
                member,
                expected,
                given,
            } => write!(
                f,
                "ensemble member {member} serves {}, the ensemble {expected}",
                crate::error::Count(*given, "need")
            ),
        }
    }
}

impl<E: core::error::Error + 'static> core::error::Error for EnsembleError<E> {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            EnsembleError::Member { error, .. } => Some(error),
            EnsembleError::NeedsChanged { .. } => None,
        }
    }
}

mod sealed {
    #[allow(unreachable_pub)]
    pub trait Sealed {}
}

/// The members of an [`Ensemble`]: implemented for arrays `[M; K]` and for tuples of 2 to 4
/// decision makers, each `Clone` (see the [module docs](self) for why). Sealed: the ensemble
/// relies on these implementations stepping members in order.
pub trait Members: Clone + sealed::Sealed {
    /// The members' error: `M::Error` for an array, [`OneOf2`] / [`OneOf3`] / [`OneOf4`]
    /// of the members' errors for a tuple.
    type Error: Error;

    /// The number of members.
    fn count(&self) -> usize;

    /// The number of needs member `member` serves; `None` when `member >= count()`.
    fn needs_of(&self, member: usize) -> Option<usize>;

    /// Steps every member in order with `urgencies` and `dt`. After each member's successful
    /// step, calls `visit(index, active, support)` with the member's decision and a view of
    /// its [`support`](DecisionMaker::support). Stops at the first failing member and returns
    /// its index and error (the members before it have stepped: the ensemble restores them).
    fn step_each<F>(
        &mut self,
        urgencies: &[f32],
        dt: Duration,
        visit: F,
    ) -> Result<(), (usize, Self::Error)>
    where
        F: FnMut(usize, NeedSet, &dyn Fn(usize) -> Option<f32>);
}

impl<M: DecisionMaker + Clone, const K: usize> sealed::Sealed for [M; K] {}

impl<M: DecisionMaker + Clone, const K: usize> Members for [M; K] {
    type Error = M::Error;

    fn count(&self) -> usize {
        K
    }

    fn needs_of(&self, member: usize) -> Option<usize> {
        self.get(member).map(DecisionMaker::needs)
    }

    fn step_each<F>(
        &mut self,
        urgencies: &[f32],
        dt: Duration,
        mut visit: F,
    ) -> Result<(), (usize, M::Error)>
    where
        F: FnMut(usize, NeedSet, &dyn Fn(usize) -> Option<f32>),
    {
        for (i, m) in self.iter_mut().enumerate() {
            let active = m.step(urgencies, dt).map_err(|e| (i, e))?;
            let view = |need: usize| m.support(need);
            visit(i, active, &view);
        }
        Ok(())
    }
}

/// Replaces a token by a type (for the homogeneous `into_inner` of the `OneOf` errors).
macro_rules! same {
    ($_t:ident, $sub:ty) => {
        $sub
    };
}

macro_rules! one_of {
    ($name:ident, $n:literal; $($idx:tt $v:ident $e:ident $m:ident),+) => {
        #[doc = concat!(
            "The error of a ", stringify!($n), "-tuple [`Ensemble`]: the variant is the ",
            "position of the failing member and holds that member's error. Display and ",
            "[`kind`](Error::kind) are the member's own."
        )]
        ///
        /// When every member has the same error type, [`into_inner`](Self::into_inner)
        /// gives it back as that type.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $name<$($e),+> {
            $(
                #[doc = concat!("Member ", stringify!($idx), " failed.")]
                $v($e),
            )+
        }

        impl<$($e),+> $name<$($e),+> {
            /// The position of the failing member in the tuple.
            pub const fn position(&self) -> usize {
                match self {
                    $($name::$v(_) => $idx,)+
                }
            }
        }

        impl<E> $name<$(same!($e, E)),+> {
            /// The member's error, when all members share one error type.
            pub fn into_inner(self) -> E {
                match self {
                    $($name::$v(e) => e,)+
                }
            }
        }

        impl<$($e: Error),+> Error for $name<$($e),+> {
            fn kind(&self) -> ErrorKind {
                match self {
                    $($name::$v(e) => e.kind(),)+
                }
            }
        }

        impl<$($e: fmt::Display),+> fmt::Display for $name<$($e),+> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                match self {
                    $($name::$v(e) => fmt::Display::fmt(e, f),)+
                }
            }
        }

        impl<$($e: core::error::Error),+> core::error::Error for $name<$($e),+> {
            fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
                match self {
                    $($name::$v(e) => e.source(),)+
                }
            }
        }

        impl<$($m: DecisionMaker + Clone),+> sealed::Sealed for ($($m,)+) {}

        impl<$($m: DecisionMaker + Clone),+> Members for ($($m,)+) {
            type Error = $name<$(<$m as ErrorType>::Error),+>;

            fn count(&self) -> usize {
                $n
            }

            fn needs_of(&self, member: usize) -> Option<usize> {
                match member {
                    $($idx => Some(self.$idx.needs()),)+
                    _ => None,
                }
            }

            fn step_each<F>(
                &mut self,
                urgencies: &[f32],
                dt: Duration,
                mut visit: F,
            ) -> Result<(), (usize, Self::Error)>
            where
                F: FnMut(usize, NeedSet, &dyn Fn(usize) -> Option<f32>),
            {
                $(
                    let active = self.$idx
                        .step(urgencies, dt)
                        .map_err(|e| ($idx, $name::$v(e)))?;
                    let m = &self.$idx;
                    visit($idx, active, &|need: usize| m.support(need));
                )+
                Ok(())
            }
        }
    };
}

one_of!(OneOf2, 2; 0 M0 E0 A, 1 M1 E1 B);
one_of!(OneOf3, 3; 0 M0 E0 A, 1 M1 E1 B, 2 M2 E2 C);
one_of!(OneOf4, 4; 0 M0 E0 A, 1 M1 E1 B, 2 M2 E2 C, 3 M3 E3 D);

/// Several decision makers as one (see the [module docs](self)): the members' decisions
/// combined need by need by a [`Combine`] rule. No heap: the members are held by value
/// (`Ms` is an array or a tuple, see [`Members`]), and the ensemble adds the rule, the
/// decision and, per need, the last step's votes and mean support (280 bytes on a 64-bit
/// target).
///
/// ```
/// use core::time::Duration;
/// use cogsis_cdm::DecisionMaker;
/// use cogsis_control::{Combine, Ensemble, Rule, ThresholdControl};
///
/// // Three thresholds on one need, at 1, 2 and 3: a majority needs two of them.
/// let t = |level| ThresholdControl::new([Rule::above(level)]);
/// let mut e = Ensemble::new([t(1.0)?, t(2.0)?, t(3.0)?], Combine::Majority)?;
/// let dt = Duration::from_millis(225);
/// assert!(e.step(&[1.5], dt)?.is_empty()); // one vote of three
/// assert!(e.step(&[2.5], dt)?.contains(0)); // two votes
/// assert_eq!(e.votes(0), Some(2));
/// assert!(e.active_under(Combine::All)?.is_empty());
/// assert!(e.active_under(Combine::Any)?.contains(0));
/// // Weighted: the mean of the thresholds' 0/1 supports, 2/3 here.
/// assert!(e.active_under(Combine::weighted(0.6)?)?.contains(0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Ensemble<Ms> {
    members: Ms,
    rule: Combine,
    needs: usize,
    active: NeedSet,
    votes: [u32; MAX_NEEDS],
    means: [f32; MAX_NEEDS],
}

impl<Ms: Members> Ensemble<Ms> {
    /// An ensemble of `members` combined by `rule`.
    ///
    /// # Errors
    /// [`NoMembers`](EnsembleConfigError::NoMembers) for an empty array;
    /// [`NeedsMismatch`](EnsembleConfigError::NeedsMismatch) naming the first member whose
    /// number of needs differs from member 0's (and both counts);
    /// [`TooManyNeeds`](EnsembleConfigError::TooManyNeeds) beyond [`MAX_NEEDS`];
    /// [`Threshold`](EnsembleConfigError::Threshold) for an invalid `Weighted` threshold.
    pub fn new(members: Ms, rule: Combine) -> Result<Self, EnsembleConfigError> {
        rule.validate()?;
        let needs = members.needs_of(0).ok_or(EnsembleConfigError::NoMembers)?;
        for member in 1..members.count() {
            let given = members.needs_of(member).unwrap_or(0);
            if given != needs {
                return Err(EnsembleConfigError::NeedsMismatch {
                    member,
                    expected: needs,
                    given,
                });
            }
        }
        if needs > MAX_NEEDS {
            return Err(EnsembleConfigError::TooManyNeeds { needs });
        }
        Ok(Ensemble {
            members,
            rule,
            needs,
            active: NeedSet::EMPTY,
            votes: [0; MAX_NEEDS],
            means: [0.0; MAX_NEEDS],
        })
    }

    /// The members.
    pub const fn members(&self) -> &Ms {
        &self.members
    }

    /// The members, mutably (e.g. to set a [`MotivationWta`](crate::MotivationWta)'s cues
    /// before a step). A member replaced by one serving another number of needs makes the
    /// next step fail with [`EnsembleError::NeedsChanged`].
    pub fn members_mut(&mut self) -> &mut Ms {
        &mut self.members
    }

    /// The members, giving up the ensemble.
    pub fn into_members(self) -> Ms {
        self.members
    }

    /// The number of members.
    pub fn member_count(&self) -> usize {
        self.members.count()
    }

    /// The combination rule.
    pub const fn rule(&self) -> Combine {
        self.rule
    }

    /// Sets the combination rule and recombines the last step's votes with it, so that
    /// [`active`](Self::active) and [`support`](DecisionMaker::support) follow the new rule
    /// at once. An invalid rule changes nothing.
    pub fn set_rule(&mut self, rule: Combine) -> Result<(), EnsembleConfigError> {
        self.active = self.active_under(rule)?;
        self.rule = rule;
        Ok(())
    }

    /// The needs active after the last step (empty before the first).
    pub const fn active(&self) -> NeedSet {
        self.active
    }

    /// The last step's members' decisions combined by `rule` instead of the ensemble's
    /// own, without stepping.
    pub fn active_under(&self, rule: Combine) -> Result<NeedSet, EnsembleConfigError> {
        rule.validate()?;
        Ok(decide(
            rule,
            self.needs,
            self.members.count(),
            &self.votes,
            &self.means,
        ))
    }

    /// How many members had `need` active at the last step; `None` for a need out of range.
    pub fn votes(&self, need: usize) -> Option<usize> {
        (need < self.needs).then(|| self.votes[need] as usize)
    }

    /// The mean member support for `need` at the last step (see the [module docs](self));
    /// `None` for a need out of range.
    pub fn mean_support(&self, need: usize) -> Option<f32> {
        (need < self.needs).then(|| self.means[need])
    }
}

/// A member's support for one need as `Weighted` counts it.
fn member_support(support: Option<f32>, active: bool) -> f32 {
    match support {
        Some(s) if s >= 0.0 => s.min(1.0),
        Some(_) => 0.0, // negative or NaN
        None => {
            if active {
                1.0
            } else {
                0.0
            }
        }
    }
}

fn decide(
    rule: Combine,
    needs: usize,
    members: usize,
    votes: &[u32; MAX_NEEDS],
    means: &[f32; MAX_NEEDS],
) -> NeedSet {
    let mut set = NeedSet::EMPTY;
    for need in 0..needs.min(MAX_NEEDS) {
        if rule.decides(votes[need], members, means[need]) {
            set.insert(need);
        }
    }
    set
}

impl<Ms: Members> ErrorType for Ensemble<Ms> {
    type Error = EnsembleError<Ms::Error>;
}

impl<Ms: Members> DecisionMaker for Ensemble<Ms> {
    fn needs(&self) -> usize {
        self.needs
    }

    /// Steps every member in order with the same `urgencies` and `dt` and combines their
    /// decisions. On a member's error every member is restored to its state before the call
    /// and the ensemble's own state is untouched (see the [module docs](self)).
    fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, Self::Error> {
        let count = self.members.count();
        for member in 0..count {
            let given = self.members.needs_of(member).unwrap_or(0);
            if given != self.needs {
                return Err(EnsembleError::NeedsChanged {
                    member,
                    expected: self.needs,
                    given,
                });
            }
        }
        let needs = self.needs.min(MAX_NEEDS);
        let backup = (count > 1).then(|| self.members.clone());
        let mut votes = [0u32; MAX_NEEDS];
        let mut sums = [0.0f32; MAX_NEEDS];
        let stepped = self.members.step_each(urgencies, dt, |_, active, support| {
            for need in 0..needs {
                let on = active.contains(need);
                votes[need] += u32::from(on);
                sums[need] += member_support(support(need), on);
            }
        });
        if let Err((member, error)) = stepped {
            if let Some(backup) = backup {
                self.members = backup;
            }
            return Err(EnsembleError::Member { member, error });
        }
        let k = count as f32;
        let mut means = [0.0f32; MAX_NEEDS];
        for (mean, sum) in means.iter_mut().zip(&sums).take(needs) {
            *mean = (sum / k).min(1.0);
        }
        self.votes = votes;
        self.means = means;
        self.active = decide(self.rule, needs, count, &votes, &means);
        Ok(self.active)
    }

    /// The share of members with `need` active at the last step (`votes / K`) for `Any`,
    /// `All` and `Majority`; the mean member support for `Weighted`. `Some(0.0)` before the
    /// first step; `None` for a need out of range.
    fn support(&self, need: usize) -> Option<f32> {
        if need >= self.needs {
            return None;
        }
        Some(match self.rule {
            Combine::Weighted { .. } => self.means[need],
            _ => self.votes[need] as f32 / self.members.count() as f32,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::threshold::{Rule, ThresholdControl};
    use cogsis_cdm::DecisionError;

    const DT: Duration = Duration::from_millis(225);

    fn above(level: f32) -> ThresholdControl<2> {
        ThresholdControl::new([Rule::above(level), Rule::above(level)]).unwrap()
    }

    #[test]
    fn rules_on_three_votes() {
        let mut e = Ensemble::new([above(1.0), above(2.0), above(3.0)], Combine::Any).unwrap();
        // need 0 has one vote (1.5 > 1), need 1 has three (4 > 3).
        e.step(&[1.5, 4.0], DT).unwrap();
        assert_eq!(
            (e.votes(0), e.votes(1), e.votes(2)),
            (Some(1), Some(3), None)
        );
        let under = |r| e.active_under(r).unwrap().bits();
        assert_eq!(under(Combine::Any), 0b11);
        assert_eq!(under(Combine::Majority), 0b10);
        assert_eq!(under(Combine::All), 0b10);
        assert_eq!(under(Combine::Weighted { threshold: 0.3 }), 0b11);
        assert_eq!(under(Combine::Weighted { threshold: 0.4 }), 0b10);
        assert_eq!(under(Combine::Weighted { threshold: 0.0 }), 0b11);
        assert_eq!(e.support(0), Some(1.0 / 3.0));
        e.set_rule(Combine::All).unwrap();
        assert_eq!(e.active().bits(), 0b10);
        assert!(e.set_rule(Combine::Weighted { threshold: -0.1 }).is_err());
        assert_eq!(e.rule(), Combine::All);
    }

    #[test]
    fn majority_of_an_even_ensemble_needs_more_than_half() {
        let mut e = Ensemble::new(
            [above(1.0), above(1.0), above(3.0), above(3.0)],
            Combine::Majority,
        )
        .unwrap();
        assert!(e.step(&[2.0, 0.0], DT).unwrap().is_empty()); // 2 of 4
        let mut e3 = Ensemble::new(
            [above(1.0), above(1.0), above(1.0), above(3.0)],
            Combine::Majority,
        )
        .unwrap();
        assert!(e3.step(&[2.0, 0.0], DT).unwrap().contains(0)); // 3 of 4
    }

    #[test]
    fn construction_errors() {
        let one = ThresholdControl::new([Rule::Never]).unwrap();
        assert_eq!(
            Ensemble::new((above(1.0), one), Combine::Any).unwrap_err(),
            EnsembleConfigError::NeedsMismatch {
                member: 1,
                expected: 2,
                given: 1
            }
        );
        assert_eq!(
            Ensemble::<[ThresholdControl<2>; 0]>::new([], Combine::Any).unwrap_err(),
            EnsembleConfigError::NoMembers
        );
        for t in [f32::NAN, f32::INFINITY, -0.5, 1.0001] {
            assert!(matches!(
                Ensemble::new([above(1.0)], Combine::Weighted { threshold: t }),
                Err(EnsembleConfigError::Threshold { .. })
            ));
        }
        assert!(Ensemble::new([above(1.0)], Combine::Weighted { threshold: 1.0 }).is_ok());
    }

    #[test]
    fn tuple_errors_name_the_position() {
        let mut e = Ensemble::new((above(1.0), above(2.0), above(3.0)), Combine::Any).unwrap();
        let err = e.step(&[1.0], DT).unwrap_err();
        assert_eq!(err.member(), 0);
        let EnsembleError::Member { error, .. } = err else {
            panic!("{err:?}")
        };
        assert_eq!(error.position(), 0);
        assert_eq!(error.into_inner(), DecisionError::wrong_need_count(2, 1));
        assert_eq!(error.kind(), ErrorKind::WrongNeedCount);
    }

    #[test]
    fn a_refused_step_changes_nothing() {
        let mut e = Ensemble::new([above(1.0), above(1.0)], Combine::Any).unwrap();
        e.step(&[2.0, 2.0], DT).unwrap();
        let before = e.clone();
        assert!(e.step(&[f32::INFINITY, 0.0], DT).is_err());
        assert_eq!(e, before);
    }

    #[test]
    fn member_support_rules() {
        assert_eq!(member_support(Some(0.25), false), 0.25);
        assert_eq!(member_support(Some(2.0), false), 1.0);
        assert_eq!(member_support(Some(f32::NAN), true), 0.0);
        assert_eq!(member_support(Some(-1.0), true), 0.0);
        assert_eq!(member_support(None, true), 1.0);
        assert_eq!(member_support(None, false), 0.0);
    }
}
