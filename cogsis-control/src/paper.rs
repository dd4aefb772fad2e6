//! The paper's setups, ready-made: need order, both decision arms' needs, the threshold
//! control's rules, controller configurations and the trained memory contents.
//!
//! **Need order: `TEMPERATURE = 0`, `CHARGE = 1`**, the attractor order of the flocking CDM
//! ([reference model §1](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#1-the-decision-maker-world-and-flock)). Tick inputs, urgencies, cues and memory rows all follow it. (The paper
//! prints its memory with charge first; [`HOMEOSTASIS_ASSOCIATIONS`] is the same matrix with
//! the rows in this order.) Colours are `[red, green, blue]`.
//!
//! | setup | arm | decision maker | temperature need | charge need |
//! |---|---|---|---|---|
//! | homeostasis | CDM | the flock | `WARMTH` (deficit, 45), approach | `CHARGE` (deficit, 20), approach |
//! | homeostasis | threshold | [`homeostasis_threshold`] | `Identity`, approach, `T < 20` | `Identity`, approach, `C < 2.5` |
//! | conflict | CDM | the flock | `HEAT` (excess, 45), avoid | `CHARGE` (deficit, 20), approach |
//! | conflict | threshold | [`conflict_threshold`] | `Identity`, avoid, `T > 25` | `Identity`, approach, `C < 2.5` |
//!
//! The threshold arm's needs use [`UrgencyMapping::Identity`] because its rules are on the
//! raw values (see [`threshold`](crate::threshold)).
//!
//! Building both arms of the conflict experiment with the real flock and CMM:
//!
//! ```
//! use cogsis_control::{paper, LastCommand, CogsisController};
//! use rand_core::SeedableRng;
//!
//! let mut rng = rand_pcg::Pcg32::seed_from_u64(1);
//! let memory = paper::memory(Some(&paper::CONFLICT_ASSOCIATIONS))?;
//! let cdm: paper::CdmController<LastCommand> = CogsisController::new(
//!     paper::flock(&mut rng)?,
//!     memory.clone(),
//!     LastCommand::default(),
//!     paper::conflict_cdm_config(),
//! )?;
//! let threshold: paper::ThresholdController<LastCommand> = CogsisController::new(
//!     paper::conflict_threshold(),
//!     memory,
//!     LastCommand::default(),
//!     paper::conflict_threshold_config(),
//! )?;
//! # let _ = (cdm, threshold);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ```
//! use cogsis_control::{paper, Polarity};
//! let needs = paper::conflict_cdm_needs();
//! assert_eq!(needs[paper::TEMPERATURE].polarity, Polarity::Avoid);
//! let config = paper::conflict_threshold_config();
//! assert_eq!(config.decision_steps, 2);
//! assert_eq!(paper::TICK.as_millis(), 450);
//! ```

use core::time::Duration;

use cogsis_cdm::{Flock, FlockConfig};
use cogsis_cmm::{CmmError, FixedCmm, InternalImage, words_for};
use cogsis_sensors::UrgencyMapping;
use rand_core::Rng;

use crate::controller::{CogsisController, ControllerConfig, NeedConfig, Polarity};
use crate::threshold::{Rule, ThresholdControl};

/// Number of agents of the paper's flock.
pub const AGENTS: usize = 15;

/// The paper's internal image: a 2 × 3 binary CMM with inline storage (no heap).
pub type Memory = FixedCmm<{ words_for(NEEDS, COLOURS) }>;

/// The paper's CDM: the reference flock of 15 agents in `f32`, inline storage (no heap).
pub type CdmFlock = Flock<f32, AGENTS>;

/// The CDM arm: flock, CMM, your actuator `A`.
pub type CdmController<A> = CogsisController<CdmFlock, Memory, A, NEEDS, COLOURS>;

/// The threshold (control) arm: threshold control, CMM, your actuator `A`.
pub type ThresholdController<A> =
    CogsisController<ThresholdControl<NEEDS>, Memory, A, NEEDS, COLOURS>;

/// An empty paper memory, or one trained with `rows` (e.g. [`HOMEOSTASIS_ASSOCIATIONS`]).
pub fn memory(rows: Option<&[[bool; COLOURS]; NEEDS]>) -> Result<Memory, CmmError> {
    let mut m = Memory::new(NEEDS, COLOURS)?;
    if let Some(rows) = rows {
        train(&mut m, rows)?;
    }
    Ok(m)
}

/// The reference flock (`FlockConfig::default()`, [reference model §1](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#1-the-decision-maker-world-and-flock)), agents placed from
/// `rng`.
pub fn flock<R: Rng + ?Sized>(rng: &mut R) -> Result<CdmFlock, cogsis_cdm::ConfigError> {
    Flock::new(&FlockConfig::default(), rng)
}

/// The reference flock placed by the flock's built-in generator seeded with `seed`
/// ([`Flock::seeded`]): no RNG crate needed.
pub fn seeded_flock(seed: u64) -> Result<CdmFlock, cogsis_cdm::ConfigError> {
    Flock::seeded(&FlockConfig::default(), seed)
}

/// Index of the temperature need (the CDM's need 0).
pub const TEMPERATURE: usize = 0;
/// Index of the charge need (the CDM's need 1).
pub const CHARGE: usize = 1;
/// Number of needs.
pub const NEEDS: usize = 2;
/// Number of colour channels (red, green, blue).
pub const COLOURS: usize = 3;

/// One CDM step (our time base, [reference model §5](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#5-robot-arena-and-time-base)).
pub const DECISION_STEP: Duration = Duration::from_millis(225);
/// One control tick: two CDM steps.
pub const TICK: Duration = Duration::from_millis(450);
/// One internal-sensor period: 5 control ticks, 10 CDM steps.
pub const SENSOR_PERIOD: Duration = Duration::from_millis(2250);
/// Control ticks per sensor period.
pub const TICKS_PER_SENSOR_PERIOD: u32 = 5;

/// Control threshold on charge (both setups): active while `C < 2.5`.
pub const CONTROL_CHARGE: f32 = 2.5;
/// Control threshold on warmth (homeostasis setup): active while `T < 20`.
pub const CONTROL_WARMTH: f32 = 20.0;
/// Control threshold on heat (conflict setup): active while `T > 25`.
pub const CONTROL_HEAT: f32 = 25.0;

/// Memory after meeting both lamps of the homeostasis setup: warmth → red, charge → blue
/// (rows: temperature, charge; columns: r, g, b).
pub const HOMEOSTASIS_ASSOCIATIONS: [[bool; COLOURS]; NEEDS] =
    [[true, false, false], [false, false, true]];
/// Memory after meeting only the blue charging lamp: charge → blue.
pub const BLUE_ONLY_ASSOCIATIONS: [[bool; COLOURS]; NEEDS] =
    [[false, false, false], [false, false, true]];
/// Conflict setup: both needs stored against red (the cue signs differ at recall).
pub const CONFLICT_ASSOCIATIONS: [[bool; COLOURS]; NEEDS] =
    [[true, false, false], [true, false, false]];

/// Writes `rows` into `image`: for each need `i`, `learn(one-hot(i), rows[i])`. Rows with no
/// colour are skipped.
pub fn train<I: InternalImage, const N: usize, const C: usize>(
    image: &mut I,
    rows: &[[bool; C]; N],
) -> Result<(), I::Error> {
    for (i, row) in rows.iter().enumerate() {
        if row.iter().any(|&b| b) {
            let mut motive = [false; N];
            motive[i] = true;
            image.learn(&motive, row)?;
        }
    }
    Ok(())
}

/// CDM arm, homeostasis: warmth and charge, both deficits to restore.
pub const fn homeostasis_cdm_needs() -> [NeedConfig; NEEDS] {
    [
        NeedConfig::new(UrgencyMapping::WARMTH, Polarity::Approach),
        NeedConfig::new(UrgencyMapping::CHARGE, Polarity::Approach),
    ]
}

/// CDM arm, conflict: heat to avoid, charge to restore.
pub const fn conflict_cdm_needs() -> [NeedConfig; NEEDS] {
    [
        NeedConfig::new(UrgencyMapping::HEAT, Polarity::Avoid),
        NeedConfig::new(UrgencyMapping::CHARGE, Polarity::Approach),
    ]
}

/// Threshold arm, homeostasis: raw values, both approached.
pub const fn homeostasis_threshold_needs() -> [NeedConfig; NEEDS] {
    [
        NeedConfig::new(UrgencyMapping::Identity, Polarity::Approach),
        NeedConfig::new(UrgencyMapping::Identity, Polarity::Approach),
    ]
}

/// Threshold arm, conflict: raw values, heat avoided, charge approached.
pub const fn conflict_threshold_needs() -> [NeedConfig; NEEDS] {
    [
        NeedConfig::new(UrgencyMapping::Identity, Polarity::Avoid),
        NeedConfig::new(UrgencyMapping::Identity, Polarity::Approach),
    ]
}

/// The homeostasis threshold control: warmth while `T < 20`, charge while `C < 2.5`.
pub const fn homeostasis_threshold() -> ThresholdControl<NEEDS> {
    ThresholdControl::from_valid([Rule::below(CONTROL_WARMTH), Rule::below(CONTROL_CHARGE)])
}

/// The conflict threshold control: heat while `T > 25`, charge while `C < 2.5`.
pub const fn conflict_threshold() -> ThresholdControl<NEEDS> {
    ThresholdControl::from_valid([Rule::above(CONTROL_HEAT), Rule::below(CONTROL_CHARGE)])
}

/// Controller configuration, CDM arm, homeostasis setup (published schedule, learning off).
pub const fn homeostasis_cdm_config() -> ControllerConfig<NEEDS, COLOURS> {
    ControllerConfig::new(homeostasis_cdm_needs())
}

/// Controller configuration, CDM arm, conflict setup.
pub const fn conflict_cdm_config() -> ControllerConfig<NEEDS, COLOURS> {
    ControllerConfig::new(conflict_cdm_needs())
}

/// Controller configuration, threshold arm, homeostasis setup.
pub const fn homeostasis_threshold_config() -> ControllerConfig<NEEDS, COLOURS> {
    ControllerConfig::new(homeostasis_threshold_needs())
}

/// Controller configuration, threshold arm, conflict setup.
pub const fn conflict_threshold_config() -> ControllerConfig<NEEDS, COLOURS> {
    ControllerConfig::new(conflict_threshold_needs())
}
