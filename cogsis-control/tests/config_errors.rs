//! Invalid controller configurations are refused by the constructor with a [`ConfigError`]
//! naming the field, the index and the value; they used to build and then fail every tick
//! (a bad urgency mapping), lose the field and value (learning parameters), or be accepted
//! whatever their cost (decision steps).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use core::error::Error as _;

use cogsis_cdm::NeedSet;
use cogsis_control::{
    CogsisController, ConfigError, ControllerConfig, LastCommand, MAX_DECISION_STEPS, paper,
};
use cogsis_sensors::UrgencyMapping;
use cogsis_sensors::error::ErrorKind;
use common::{Recording, Scripted, TinyMemory};

fn build(config: ControllerConfig<2, 3>) -> Result<(), ConfigError> {
    CogsisController::new(
        Scripted::always(NeedSet::EMPTY),
        TinyMemory::default(),
        Recording::default(),
        config,
    )
    .map(|_| ())
}

/// Was accepted, then every tick failed as bad *input* ("bad tick input: baseline must be
/// finite and positive: invalid configuration").
#[test]
fn invalid_urgency_mappings_are_config_errors_naming_the_need() {
    for (i, mapping, want) in [
        (
            1,
            UrgencyMapping::Deficit { baseline: f32::NAN },
            "invalid configuration: needs[1] urgency mapping: Deficit baseline must be finite \
             and positive: given NaN",
        ),
        (
            1,
            UrgencyMapping::Deficit { baseline: 0.0 },
            "invalid configuration: needs[1] urgency mapping: Deficit baseline must be finite \
             and positive: given 0",
        ),
        (
            0,
            UrgencyMapping::Excess { baseline: -45.0 },
            "invalid configuration: needs[0] urgency mapping: Excess baseline must be finite \
             and positive: given -45",
        ),
        (
            0,
            UrgencyMapping::Excess {
                baseline: f32::INFINITY,
            },
            "invalid configuration: needs[0] urgency mapping: Excess baseline must be finite \
             and positive: given inf",
        ),
    ] {
        let mut config = paper::conflict_cdm_config();
        config.needs[i].mapping = mapping;
        let err = build(config).unwrap_err();
        assert_eq!(err.to_string(), want);
        assert_eq!((err.field(), err.index()), (Some("needs"), Some(i)));
        let sensor = err.sensor_error().unwrap();
        assert_eq!(sensor.kind(), ErrorKind::InvalidConfig);
        assert!(err.source().is_some());
        // The real flock is refused the same way.
        let mut config = paper::conflict_cdm_config();
        config.needs[i].mapping = mapping;
        let flock = paper::seeded_flock(1).unwrap();
        let real = CogsisController::new(
            flock,
            paper::memory(None).unwrap(),
            LastCommand::default(),
            config,
        )
        .unwrap_err();
        assert_eq!(real, err);
    }
    // Valid mappings (the paper's, identity, custom) still build.
    for needs in [
        paper::homeostasis_cdm_needs(),
        paper::conflict_cdm_needs(),
        paper::homeostasis_threshold_needs(),
        paper::conflict_threshold_needs(),
    ] {
        build(ControllerConfig::new(needs)).unwrap();
    }
    let mut config = paper::conflict_cdm_config();
    config.needs[0].mapping = UrgencyMapping::Custom(|v| v * 2.0);
    build(config).unwrap();
}

/// Used to say "invalid configuration: min change must be positive", "invalid
/// configuration: min change" (the NaN dropped) and "invalid configuration: detector level".
#[test]
fn learning_errors_name_the_field_index_and_value() {
    let learning = |f: Edit| {
        let mut config = paper::homeostasis_cdm_config();
        f(&mut config);
        build(config).unwrap_err()
    };
    type Edit = fn(&mut ControllerConfig<2, 3>);
    let cases: [(Edit, &str, usize, &str); 7] = [
        (
            |c| c.learning.internal_rise = [-1.0, 0.1],
            "learning.internal_rise",
            0,
            "invalid configuration: learning.internal_rise[0] must be finite and positive: \
             given -1",
        ),
        (
            |c| c.learning.internal_rise = [f32::NAN, 0.1],
            "learning.internal_rise",
            0,
            "invalid configuration: learning.internal_rise[0] must be finite and positive: \
             given NaN",
        ),
        (
            |c| c.learning.internal_rise = [0.1, 0.0],
            "learning.internal_rise",
            1,
            "invalid configuration: learning.internal_rise[1] must be finite and positive: \
             given 0",
        ),
        (
            |c| c.learning.cue_level[0] = f32::NAN,
            "learning.cue_level",
            0,
            "invalid configuration: learning.cue_level[0] must be finite: given NaN",
        ),
        (
            |c| c.learning.cue_level[2] = f32::NEG_INFINITY,
            "learning.cue_level",
            2,
            "invalid configuration: learning.cue_level[2] must be finite: given -inf",
        ),
        (
            |c| c.learning.cue_hysteresis[1] = -2.0,
            "learning.cue_hysteresis",
            1,
            "invalid configuration: learning.cue_hysteresis[1] must be finite and \
             non-negative: given -2",
        ),
        (
            |c| c.learning.cue_hysteresis[2] = f32::INFINITY,
            "learning.cue_hysteresis",
            2,
            "invalid configuration: learning.cue_hysteresis[2] must be finite and \
             non-negative: given inf",
        ),
    ];
    for (edit, field, index, want) in cases {
        let err = learning(edit);
        assert_eq!(err.to_string(), want);
        assert_eq!((err.field(), err.index()), (Some(field), Some(index)));
        assert!(err.value().is_some());
    }
    // Learning switched off is checked all the same: switching it on later must not fail.
    let mut config = paper::homeostasis_cdm_config();
    config.learning.enabled = false;
    config.learning.internal_rise[1] = -1.0;
    assert!(build(config).is_err());
}

/// `u32::MAX` decision steps were accepted (a tick would run for hours).
#[test]
fn decision_steps_are_bounded() {
    let with = |steps| {
        let mut config = paper::homeostasis_cdm_config();
        config.decision_steps = steps;
        build(config)
    };
    build(paper::homeostasis_cdm_config()).unwrap();
    with(MAX_DECISION_STEPS).unwrap();
    let err = with(MAX_DECISION_STEPS + 1).unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid configuration: decision_steps (decision steps per tick) must be at most \
         MAX_DECISION_STEPS: expected 10000, given 10001"
    );
    let err = with(u32::MAX).unwrap_err();
    assert_eq!(
        (err.expected(), err.given()),
        (Some(10_000), Some(4_294_967_295))
    );
    let err = with(0).unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid configuration: decision_steps (decision steps per tick) must be at least 1: \
         expected 1, given 0"
    );
}

/// A `SensorError` converted with `From` keeps its kind, what, index and values.
#[test]
fn sensor_errors_convert_whole() {
    let nan = cogsis_sensors::ChangeDetector::new(f32::NAN).unwrap_err();
    let err = ConfigError::from(nan);
    assert_eq!(
        err.to_string(),
        "invalid configuration: value is NaN or infinite: min change: given NaN"
    );
    assert_eq!(err.what(), "min change");
    assert_eq!(err.sensor_error(), Some(nan));
    let neg = cogsis_sensors::ChangeDetector::new(-1.0).unwrap_err();
    assert_eq!(
        ConfigError::from(neg).to_string(),
        "invalid configuration: min change must be positive: given -1"
    );
    // Errors of this crate's own kinds are unchanged.
    assert_eq!(
        ConfigError::value_of("chromotaxis step must be finite and positive", -1.0).to_string(),
        "invalid configuration: chromotaxis step must be finite and positive: given -1"
    );
    assert!(ConfigError::new("x").source().is_none());
    // Extreme values print in exponent form, never as 39 digits.
    assert_eq!(
        ConfigError::value_of("chromotaxis step must be finite and positive", -3e38).to_string(),
        "invalid configuration: chromotaxis step must be finite and positive: given -3e38"
    );
}

/// Counts of one used to read "serves 1 needs", "expected 1 cues".
#[test]
fn messages_count_in_good_grammar() {
    use cogsis_control::{CueError, EnsembleError};
    let e = CueError::WrongCount {
        expected: 1,
        given: 3,
    };
    assert_eq!(e.to_string(), "expected 1 cue (one per need), got 3");
    let e = CueError::WrongCount {
        expected: 2,
        given: 1,
    };
    assert_eq!(e.to_string(), "expected 2 cues (one per need), got 1");
    let e = EnsembleError::<core::convert::Infallible>::NeedsChanged {
        member: 1,
        expected: 2,
        given: 1,
    };
    assert_eq!(
        e.to_string(),
        "ensemble member 1 serves 1 need, the ensemble 2"
    );
    let e = EnsembleError::<core::convert::Infallible>::NeedsChanged {
        member: 1,
        expected: 1,
        given: 3,
    };
    assert_eq!(
        e.to_string(),
        "ensemble member 1 serves 3 needs, the ensemble 1"
    );
}

/// Every constructor returns the error by value: it stays small (clippy's
/// `result_large_err` bound is 128 bytes).
#[test]
fn errors_stay_small() {
    use core::mem::size_of;
    assert!(
        size_of::<ConfigError>() <= 112,
        "{}",
        size_of::<ConfigError>()
    );
    assert!(size_of::<cogsis_sensors::SensorError>() <= 64);
}
