//! With the `serde` feature, tick inputs, records and configurations round-trip through JSON
//! (`cargo test -p cogsis-control --features serde`, or the workspace test, which turns the
//! feature on through the examples package).
#![cfg(feature = "serde")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use cogsis_control::{CogsisController, ControllerConfig, TickInput, TickRecord, paper};
use common::{Recording, TinyMemory};

#[test]
fn records_round_trip() {
    let mut mem = TinyMemory::default();
    paper::train(&mut mem, &paper::HOMEOSTASIS_ASSOCIATIONS).unwrap();
    let config = paper::homeostasis_threshold_config();
    let json = serde_json::to_string(&config).unwrap();
    let back: ControllerConfig<2, 3> = serde_json::from_str(&json).unwrap();
    assert_eq!(back.decision_steps, config.decision_steps);
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        mem,
        Recording::default(),
        back,
    )
    .unwrap();
    let input = TickInput::new([22.0, 2.0], [0.0, 0.0, 5.0], paper::TICK);
    let json = serde_json::to_string(&input).unwrap();
    let input_back: TickInput<2, 3> = serde_json::from_str(&json).unwrap();
    assert_eq!(input_back, input);
    let rec = ctl.tick(&input).unwrap();
    let json = serde_json::to_string(&rec).unwrap();
    let rec_back: TickRecord<2, 3> = serde_json::from_str(&json).unwrap();
    assert_eq!(rec_back, rec);
}

#[test]
fn ensemble_and_motivation_configs_round_trip() {
    use cogsis_cdm::DecisionMaker;
    use cogsis_control::{Combine, CueError, MotivationConfig, MotivationWta};

    for rule in [
        Combine::Any,
        Combine::All,
        Combine::Majority,
        Combine::Weighted { threshold: 0.25 },
    ] {
        let json = serde_json::to_string(&rule).unwrap();
        assert_eq!(serde_json::from_str::<Combine>(&json).unwrap(), rule);
    }
    let config = MotivationConfig::DEFAULT.with_alpha(2.0).with_margin(0.5);
    let json = serde_json::to_string(&config).unwrap();
    assert_eq!(
        serde_json::from_str::<MotivationConfig>(&json).unwrap(),
        config
    );
    let err = CueError::Negative { need: 1 };
    let json = serde_json::to_string(&err).unwrap();
    assert_eq!(serde_json::from_str::<CueError>(&json).unwrap(), err);
    // The selector's state serializes (for records); it is built through `new`, not read back.
    let mut wta = MotivationWta::<2>::new(config).unwrap();
    wta.set_cues(&[0.5, 0.0]).unwrap();
    wta.step(&[1.0, 1.0], paper::DECISION_STEP).unwrap();
    let json = serde_json::to_string(&wta).unwrap();
    assert!(json.contains("\"winner\":0"), "{json}");
}

/// `forget_after` and `forgot` round-trip, and data written before they existed still reads
/// (as `None` and an empty set).
#[test]
fn forgetting_fields_round_trip_and_default() {
    let mut config = paper::homeostasis_threshold_config();
    config.learning.forget_after = Some(40);
    let json = serde_json::to_string(&config.learning).unwrap();
    assert!(json.contains("\"forget_after\":40"), "{json}");
    let back: cogsis_control::LearningConfig<2, 3> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, config.learning);
    let old = json.replace(",\"forget_after\":40", "");
    assert!(!old.contains("forget_after"), "{old}");
    let back: cogsis_control::LearningConfig<2, 3> = serde_json::from_str(&old).unwrap();
    assert_eq!(back.forget_after, None);

    let mut mem = TinyMemory::default();
    paper::train(&mut mem, &paper::HOMEOSTASIS_ASSOCIATIONS).unwrap();
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        mem,
        Recording::default(),
        paper::homeostasis_threshold_config(),
    )
    .unwrap();
    let rec = ctl
        .tick(&TickInput::new([22.0, 2.0], [0.0, 0.0, 5.0], paper::TICK))
        .unwrap();
    let json = serde_json::to_string(&rec).unwrap();
    let old = json.replace(",\"forgot\":{\"bits\":0}", "");
    assert!(!old.contains("forgot"), "{json}");
    let back: TickRecord<2, 3> = serde_json::from_str(&old).unwrap();
    assert_eq!(back, rec);
}

/// `forget_rule` round-trips, and a learning configuration written before it existed reads
/// as the default rule, `AllRecalled`.
#[test]
fn forget_rule_round_trips_and_defaults() {
    use cogsis_control::{ForgetRule, LearningConfig};
    let mut config = paper::homeostasis_threshold_config();
    config.learning.forget_after = Some(40);
    config.learning.forget_rule = ForgetRule::Sought;
    let json = serde_json::to_string(&config.learning).unwrap();
    assert!(json.contains("\"forget_rule\":\"Sought\""), "{json}");
    let back: LearningConfig<2, 3> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, config.learning);
    let old = json.replace(",\"forget_rule\":\"Sought\"", "");
    assert!(!old.contains("forget_rule"), "{old}");
    let back: LearningConfig<2, 3> = serde_json::from_str(&old).unwrap();
    assert_eq!(back.forget_rule, ForgetRule::AllRecalled);
}
