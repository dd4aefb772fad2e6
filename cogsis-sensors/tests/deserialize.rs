//! Deserializing a type with private state checks it as its constructor does: a hostile or
//! corrupt document is an error, never a value that panics or turns NaN later.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sensors::error::ErrorKind;
use cogsis_sensors::{
    ChangeDetector, Crossing, HomeostaticVariable, Status, ThresholdDetector, presets,
};

/// A `HomeostaticVariable` document with `config` fields and `value`/`failed` replaced.
fn variable_json(config: &str, value: f32, failed: bool) -> String {
    format!(r#"{{"config":{config},"value":{value},"failed":{failed}}}"#)
}

const CHARGE: &str = r#"{"start":5.0,"rise":0.3,"fall":0.1,"min":0.01,"max":15.0,"fail":{"value":0.1,"direction":"Below"}}"#;

#[test]
fn homeostatic_variable_round_trips() {
    let mut v = HomeostaticVariable::new(presets::CONFLICT_CHARGE).unwrap();
    for _ in 0..7 {
        v.step(true).unwrap();
    }
    let json = serde_json::to_string(&v).unwrap();
    let back: HomeostaticVariable = serde_json::from_str(&json).unwrap();
    assert_eq!(back, v);
    // A latched failure survives the round trip even once the value has recovered.
    v.set_value(0.0).unwrap();
    v.set_value(10.0).unwrap();
    assert!(v.is_failed());
    let back: HomeostaticVariable =
        serde_json::from_str(&serde_json::to_string(&v).unwrap()).unwrap();
    assert_eq!(back, v);
    let ok: HomeostaticVariable = serde_json::from_str(&variable_json(CHARGE, 7.0, false)).unwrap();
    assert_eq!((ok.value(), ok.status()), (7.0, Status::Alive));
}

/// Was accepted: `min > max` then panicked in `f32::clamp` on the first step, and a rise of
/// 1e39 (read as ∞) made the value NaN after two steps.
#[test]
fn homeostatic_variable_is_validated_on_deserialization() {
    let reversed = r#"{"start":5.0,"rise":0.3,"fall":0.1,"min":15.0,"max":0.01,"fail":null}"#;
    let infinite_rise = r#"{"start":5.0,"rise":1e39,"fall":0.1,"min":0.01,"max":15.0,"fail":null}"#;
    let negative_fall = r#"{"start":5.0,"rise":0.3,"fall":-1.0,"min":0.01,"max":15.0,"fail":null}"#;
    let huge_fail = r#"{"start":5.0,"rise":0.3,"fall":0.1,"min":0.01,"max":15.0,"fail":{"value":-1e39,"direction":"Below"}}"#;
    for (doc, what) in [
        (variable_json(reversed, 5.0, false), "limits: min above max"),
        (variable_json(infinite_rise, 5.0, false), "rise"),
        (
            variable_json(negative_fall, 5.0, false),
            "fall must be non-negative",
        ),
        (variable_json(huge_fail, 5.0, false), "fail point"),
        (
            variable_json(CHARGE, 20.0, false),
            "value outside the limits",
        ),
        (
            variable_json(CHARGE, -3.0, true),
            "value outside the limits",
        ),
        (variable_json(CHARGE, 0.05, false), "past the fail point"),
        (
            format!(r#"{{"config":{CHARGE},"value":1e39,"failed":false}}"#),
            "value",
        ),
    ] {
        let err = serde_json::from_str::<HomeostaticVariable>(&doc)
            .expect_err(&format!("accepted {doc}"));
        // A number beyond f32 is read as ∞ (and then refused by the validation) or, where a
        // dependent enables serde_json's `float_roundtrip` (the workspace's simulator does),
        // refused by the parser as out of range: refused either way.
        let out_of_range = doc.contains("1e39") && err.to_string().contains("out of range");
        assert!(
            err.to_string().contains(what) || out_of_range,
            "{doc}: {err}"
        );
    }
    // The same fields with a valid state are accepted (failed latched at a low value).
    let v: HomeostaticVariable = serde_json::from_str(&variable_json(CHARGE, 0.05, true)).unwrap();
    assert!(v.is_failed());
}

/// Was accepted: an infinite level, a negative hysteresis, a zero `min_change`, an infinite
/// reference.
#[test]
fn detectors_are_validated_on_deserialization() {
    let t = ThresholdDetector::new(Crossing::Below, 2.5, 0.5).unwrap();
    let back: ThresholdDetector =
        serde_json::from_str(&serde_json::to_string(&t).unwrap()).unwrap();
    assert_eq!(back, t);
    let mut c = ChangeDetector::new(0.5).unwrap();
    c.update(3.0).unwrap();
    let back: ChangeDetector = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);

    for doc in [
        r#"{"crossing":"Above","level":1e39,"hysteresis":0.0,"active":false}"#,
        r#"{"crossing":"Above","level":1.0,"hysteresis":-1.0,"active":true}"#,
        r#"{"crossing":"Below","level":1.0,"hysteresis":1e39,"active":false}"#,
    ] {
        assert!(
            serde_json::from_str::<ThresholdDetector>(doc).is_err(),
            "accepted {doc}"
        );
    }
    for doc in [
        r#"{"min_change":0.0,"reference":null}"#,
        r#"{"min_change":-1.0,"reference":1.0}"#,
        r#"{"min_change":1e39,"reference":null}"#,
        r#"{"min_change":1.0,"reference":-1e39}"#,
    ] {
        assert!(
            serde_json::from_str::<ChangeDetector>(doc).is_err(),
            "accepted {doc}"
        );
    }
    // The error is the constructor's.
    assert_eq!(
        ChangeDetector::new(0.0).unwrap_err().kind(),
        ErrorKind::InvalidConfig
    );
}
