//! Tests of the configuration: presets, file format, every bound `validate` holds.

use super::*;

#[test]
fn presets_are_valid_and_round_trip() {
    for s in [Setup::Homeostasis, Setup::Conflict] {
        let c = Config::preset(s);
        c.validate().unwrap();
        assert_eq!(Config::from_json(&c.to_json().unwrap()).unwrap(), c);
    }
}

#[test]
fn time_base() {
    let t = Config::conflict().timing;
    assert!((t.tick() - 0.45).abs() < 1e-12);
    assert!((t.sensor_period() - 2.25).abs() < 1e-12);
    assert_eq!(t.cap_ticks(), 3866);
}

#[test]
fn needs_are_the_sensor_presets() {
    use cogsis_sensors::Urgency;
    let c = Config::conflict();
    let (heat, charge) = (&c.needs[0], &c.needs[1]);
    assert_eq!(heat.homeostatic(), presets::CONFLICT_TEMPERATURE);
    assert_eq!(charge.homeostatic(), presets::CONFLICT_CHARGE);
    assert_eq!(heat.zone(&rgb_channels()), Zone::CONFLICT_HEATING);
    assert_eq!(charge.zone(&rgb_channels()), Zone::CONFLICT_CHARGING);
    let h = Config::homeostasis();
    assert_eq!(h.needs[0].homeostatic(), presets::HOMEOSTASIS_TEMPERATURE);
    assert_eq!(h.needs[1].homeostatic(), presets::HOMEOSTASIS_CHARGE);
    assert_eq!(h.needs[0].zone(&rgb_channels()), Zone::HOMEOSTASIS_WARMING);
    assert_eq!(h.needs[1].zone(&rgb_channels()), Zone::HOMEOSTASIS_CHARGING);
    assert_eq!(heat.control_threshold, Some(25.0));
    assert_eq!(charge.control_threshold, Some(2.5));
    assert_eq!(h.needs[0].control_threshold, Some(20.0));
    assert_eq!((heat.polarity, heat.baseline), (Polarity::Avoid, 45.0));
    assert_eq!(
        (charge.polarity, charge.baseline),
        (Polarity::Restore, 20.0)
    );
    // Polarity and baseline give the paper's mappings ([reference model §2](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#2-from-sensor-values-to-urgency)).
    for (need, paper) in [
        (heat, UrgencyMapping::HEAT),
        (charge, UrgencyMapping::CHARGE),
        (&h.needs[0], UrgencyMapping::WARMTH),
    ] {
        for v in [0.5f32, 2.5, 5.0, 30.0, 54.0] {
            assert_eq!(
                need.urgency_mapping().urgency(v).unwrap(),
                paper.urgency(v).unwrap()
            );
        }
    }
}

#[test]
fn fail_point_file_format() {
    let json = Config::conflict().to_json().unwrap();
    assert!(json.contains("\"at_or_above\": true"), "{json}");
    assert!(json.contains("\"at_or_above\": false"), "{json}");
    assert!(
        json.contains("\"fall\": 0.1,"),
        "f32 written shortest: {json}"
    );
    let mut c = Config::conflict();
    c.needs[1].start = 20.0; // above max 15
    let e = c.validate().unwrap_err();
    assert_eq!(e.kind(), ConfigErrorKind::Invalid);
    assert!(e.to_string().contains("needs[1] (charge)"), "{e}");
    let mut c = Config::conflict();
    c.needs[0].rise = -1.0;
    assert!(c.validate().is_err());
}

#[test]
fn invalid_values_are_named() {
    let mut c = Config::conflict();
    c.arena.width = -1.0;
    assert!(
        c.validate()
            .unwrap_err()
            .to_string()
            .contains("arena.width")
    );
    let mut c = Config::conflict();
    c.memory.pop();
    assert_eq!(c.validate().unwrap_err().kind(), ConfigErrorKind::Invalid);
    let mut c = Config::conflict();
    c.timing.ticks_per_sensor_period = 0;
    assert!(c.validate().is_err());
    assert_eq!(
        Config::from_json("{").unwrap_err().kind(),
        ConfigErrorKind::Parse
    );
    assert_eq!(
        Config::load(Path::new("/nonexistent/x.json"))
            .unwrap_err()
            .kind(),
        ConfigErrorKind::Io
    );
}

/// `json` with `edit` made to it, as text.
fn edited(json: &str, edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    edit(&mut v);
    serde_json::to_string_pretty(&v).unwrap()
}

/// A value serde cannot read is named by its path (list entries in brackets, as the
/// sweep's paths), with what is wrong and the line and column, on one line.
#[test]
fn parse_errors_name_the_path() {
    let json = Config::homeostasis().to_json().unwrap();
    for (edit, start) in [
        (
            edited(&json, |v| v["robot"]["wall_turn"] = "bogus".into()),
            "invalid config: robot.wall_turn: unknown variant `bogus`, expected `reflect` or `face_away` (line ",
        ),
        (
            edited(&json, |v| v["needs"][1]["zone_threshold"] = "x".into()),
            "invalid config: needs[1].zone_threshold: invalid type: string \"x\", expected f32 (line ",
        ),
        (
            edited(&json, |v| v["lamps"][0]["position"][1] = true.into()),
            "invalid config: lamps[0].position[1]: invalid type: boolean `true`, expected f64 (line ",
        ),
        (
            edited(&json, |v| v["robot"]["speeed"] = 5.into()),
            "invalid config: robot.speeed: unknown field `speeed`, expected one of `step`,",
        ),
        (
            edited(&json, |v| {
                v["robot"].as_object_mut().unwrap().remove("step");
            }),
            "invalid config: robot: missing field `step` (line ",
        ),
        (
            edited(&json, |v| v["needs"][0]["fail"]["value"] = "high".into()),
            "invalid config: needs[0].fail.value: invalid type: string \"high\"",
        ),
        (
            edited(&json, |v| v["robot"]["forget_rule"] = "sometimes".into()),
            "invalid config: robot.forget_rule: unknown variant `sometimes`, expected `all_recalled` or `sought` (line ",
        ),
        // The whole text: no path.
        (
            "{".to_string(),
            "invalid config: EOF while parsing an object (line 1, column 1)",
        ),
        (
            format!("{json} x"),
            "invalid config: trailing characters (line ",
        ),
    ] {
        let e = Config::from_json(&edit).unwrap_err();
        assert_eq!(e.kind(), ConfigErrorKind::Parse);
        let m = e.to_string();
        assert!(m.starts_with(start), "{start}\n{m}");
        assert!(!m.contains(" at line "), "{m}");
        assert_eq!(m.lines().count(), 1, "{m}");
    }
}

fn message(c: &Config) -> String {
    let e = c.validate().unwrap_err();
    assert_eq!(e.kind(), ConfigErrorKind::Invalid);
    e.to_string()
}

/// No Debug formatting, no number written out in more than 12 digits.
fn readable(msg: &str) {
    assert!(!msg.contains("{ ") && !msg.contains("Some("), "{msg}");
    let longest = msg
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 12, "{msg}");
}

#[test]
fn numbers_print_readably() {
    assert_eq!(num(1e308), "1e308");
    assert_eq!(num(-1e308), "-1e308");
    assert_eq!(num(1e-300), "1e-300");
    assert_eq!(num(0.225), "0.225");
    assert_eq!(num(1740.0), "1740");
    assert_eq!(num(0.0), "0");
    assert_eq!(num(f64::INFINITY), "inf");
    assert_eq!(wide(0.1), 0.1);
    assert_eq!(num(wide(1e30)), "1e30");
}

/// Issue 10, item 1: a CDM step no `Duration` holds panicked in the controller.
#[test]
fn timing_is_bounded() {
    for (step, steps) in [(1e20, 2), (1e-300, 2), (3601.0, 1), (2000.0, 2), (0.0, 2)] {
        let mut c = Config::conflict();
        c.timing.cdm_step = step;
        c.timing.cdm_steps_per_tick = steps;
        c.timing.cap = 1e6;
        let m = message(&c);
        assert!(m.contains("timing.cdm_step"), "{m}");
        readable(&m);
    }
    let mut c = Config::conflict();
    c.timing.cdm_step = 3600.0;
    c.timing.cdm_steps_per_tick = 1;
    c.timing.cap = 36_000.0;
    c.validate().unwrap();
    c.timing.cap = f64::INFINITY;
    assert!(message(&c).contains("timing.cap"));
}

/// Issue 10, item 2: arenas of 1e308 or 1e5 × 1e5 cm panicked or aborted.
#[test]
fn arena_is_bounded() {
    for (w, h, field) in [
        (1e308, 108.0, "arena.width"),
        (224.0, 1e308, "arena.height"),
        (1e5 + 1.0, 108.0, "arena.width"),
        (0.5, 108.0, "arena.width"),
        (f64::NAN, 108.0, "arena.width"),
    ] {
        let mut c = Config::conflict();
        c.arena = Arena {
            width: w,
            height: h,
            robots: 1,
        };
        let m = message(&c);
        assert!(m.contains(field) && m.contains("100000"), "{m}");
        readable(&m);
    }
    let mut c = Config::conflict();
    c.arena = Arena {
        width: 1e5,
        height: 1e5,
        robots: 1,
    };
    c.validate().unwrap();
}

/// Issue 10, item 3: 4294967295 CDM steps per tick ran for ever.
#[test]
fn work_is_bounded() {
    let mut c = Config::conflict();
    c.timing.cdm_steps_per_tick = u32::MAX;
    let m = message(&c);
    assert!(m.contains("timing.cdm_steps_per_tick"), "{m}");
    readable(&m);
    // More steps per tick than the controller takes.
    c.timing.cdm_steps_per_tick = cogsis_control::MAX_DECISION_STEPS + 1;
    let m = message(&c);
    assert!(
        m.contains("timing.cdm_steps_per_tick must be at most 10000") && m.contains("10001"),
        "{m}"
    );
    c.timing.cdm_steps_per_tick = cogsis_control::MAX_DECISION_STEPS;
    c.validate().unwrap();
    // 1e4 steps of 1 µs per tick: 174,000 ticks × 1e4 steps.
    let mut c = Config::conflict();
    c.timing.cdm_steps_per_tick = 10_000;
    c.timing.cdm_step = 1e-6;
    let m = message(&c);
    assert!(
        m.contains("timing.cdm_steps_per_tick")
            && m.contains("timing.cap")
            && m.contains("1.74e9 CDM steps"),
        "{m}"
    );
    readable(&m);
    // At the bounds: 1e8 ticks, of 5 steps.
    let mut c = Config::conflict();
    c.timing.cap = 0.45 * 1e8;
    c.validate().unwrap();
    c.timing.cap = 0.45 * 1e8 + 1.0;
    assert!(message(&c).contains("timing.cap"));
    c.timing.cdm_step = 0.09;
    c.timing.cdm_steps_per_tick = 5;
    c.timing.cap = 0.45 * 1e8;
    c.validate().unwrap();
    assert_eq!(c.cdm_steps_per_run(), limits::RUN_CDM_STEPS_MAX);
    c.timing.cdm_step = 0.075;
    c.timing.cdm_steps_per_tick = 6;
    let m = message(&c);
    assert!(m.contains("more than the 500000000 a run may take"), "{m}");
    let mut c = Config::conflict();
    c.published.cap_loops = u64::MAX;
    assert!(message(&c).contains("published.cap_loops"));
    c.published.cap_loops = 100_000_000;
    c.validate().unwrap();
    c.timing.cdm_steps_per_tick = 6;
    c.timing.cdm_step = 0.075;
    assert!(message(&c).contains("published.cap_loops"));
}

/// Issue 10, item 7: every value a run rejects is rejected here, by its path.
#[test]
fn every_value_a_run_rejects_is_named_by_its_path() {
    type Edit = fn(&mut Config);
    let cases: &[(&str, Edit)] = &[
        ("lamps[0].peak", |c| c.lamps[0].peak = 1e308),
        ("lamps[0].peak", |c| c.lamps[0].peak = -1e308),
        ("lamps[0].position[1]", |c| c.lamps[0].position[1] = 1e308),
        ("lamps[0].spread", |c| c.lamps[0].spread = 1e-300),
        ("colour_event_threshold", |c| {
            c.colour_event_threshold = 1e308
        }),
        ("colour_event_threshold", |c| {
            c.colour_event_threshold = -1e308;
        }),
        ("robot.probe_angle_deg", |c| c.robot.probe_angle_deg = 1e308),
        ("robot.probe_angle_deg", |c| c.robot.probe_angle_deg = 91.0),
        ("robot.probe_angle_deg", |c| c.robot.probe_angle_deg = 0.0),
        ("robot.step", |c| c.robot.step = 1e308),
        ("robot.step", |c| c.robot.step = 1e-300),
        ("robot.wall_margin", |c| c.robot.wall_margin = 1e308),
        ("robot.proximity_range", |c| c.robot.proximity_range = 1e308),
        ("needs must hold 1 to 8", |c| {
            c.needs.clear();
            c.memory.clear();
        }),
        ("needs must hold 1 to 8", |c| {
            for i in 0..7 {
                let mut n = c.needs[0].clone();
                n.name = format!("extra{i}");
                c.needs.push(n);
                c.memory.push(vec![false; 3]);
            }
        }),
        ("needs[2].name must differ", |c| {
            c.needs.push(c.needs[0].clone());
            c.memory.push(vec![false; 3]);
        }),
        (
            "lamps[0].channel must name one of the channels (red, green, blue)",
            |c| {
                c.lamps[0].channel = "ir".into();
            },
        ),
        ("needs[1].zone_channel", |c| {
            c.needs[1].zone_channel = "Red".into()
        }),
        (
            "memory[1] must have one entry per channel (3: red, green, blue), got 2",
            |c| {
                c.memory[1].pop();
            },
        ),
        ("channels[3] names \"red\" twice", |c| {
            c.channels.push("red".into())
        }),
        ("channels must name 1 to 8", |c| c.channels.clear()),
        ("needs[1].min", |c| {
            c.needs[1].min = -1.0;
        }),
        ("needs[0].baseline", |c| c.needs[0].baseline = 1e-30),
        ("needs[0].fail.value", |c| {
            c.needs[0].fail = Some(cogsis_sensors::FailPoint {
                value: 1e30,
                direction: cogsis_sensors::FailDirection::AtOrAbove,
            });
        }),
        ("needs[0].control_threshold", |c| {
            c.needs[0].control_threshold = Some(-1e30);
        }),
        ("needs[1].zone_threshold", |c| {
            c.needs[1].zone_threshold = 1e30
        }),
        ("needs[0].max", |c| c.needs[0].max = f32::MAX),
        ("lamps must hold at most 64", |c| {
            c.lamps = vec![c.lamps[0].clone(); 65];
        }),
    ];
    for (field, edit) in cases {
        let mut c = Config::conflict();
        edit(&mut c);
        let m = message(&c);
        assert!(m.contains(field), "{field}: {m}");
        readable(&m);
    }
}

/// What validate() accepts, the intended model's controller accepts: at the bounds.
#[test]
fn values_at_the_bounds_build_both_controllers() {
    use crate::models::intended::cogsis::{CogsisBrain, cdm, threshold};
    let mut c = Config::conflict();
    c.lamps[0].peak = -limits::LIGHT_MAX;
    c.colour_event_threshold = limits::LIGHT_MAX;
    c.robot.probe_angle_deg = 90.0;
    c.robot.step = limits::STEP_MIN;
    c.robot.wall_margin = limits::ARENA_MAX;
    c.needs[1].min = 0.0;
    c.validate().unwrap();
    CogsisBrain::<_, 2>::with_urgencies(&c, cdm(1).unwrap(), true).unwrap();
    CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).unwrap();
    c.robot.probe_angle_deg = limits::PROBE_MIN_DEG;
    c.robot.step = limits::ARENA_MAX;
    c.timing.cdm_step = limits::CDM_STEP_MIN;
    c.timing.cap = 1.0;
    c.validate().unwrap();
    CogsisBrain::<_, 2>::with_urgencies(&c, cdm(1).unwrap(), false).unwrap();
    CogsisBrain::<_, 2>::with_raw_values(&c, threshold::<2>(&c).unwrap()).unwrap();
}

/// Issue 10, item 6: `/dev/zero` read without bound, a FIFO without a writer hung.
#[cfg(unix)]
#[test]
fn config_files_are_regular_and_small() {
    let dir = std::env::temp_dir().join(format!("cogsis-sim-config-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.json");
    std::fs::write(&big, vec![b' '; (limits::FILE_MAX_BYTES + 1) as usize]).unwrap();
    let fifo = dir.join("fifo.json");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    let mut cases = vec![
        (Path::new("/dev/zero").to_path_buf(), "a character device"),
        (dir.clone(), "a folder"),
        (big, "1 MiB"),
    ];
    if made.is_ok_and(|s| s.success()) {
        cases.push((fifo, "a FIFO"));
    }
    for (path, what) in cases {
        let e = Config::load(&path).unwrap_err();
        assert_eq!(e.kind(), ConfigErrorKind::Io);
        assert!(e.to_string().contains(what), "{e}");
    }
    // A link to a regular file is read.
    let file = dir.join("c.json");
    std::fs::write(&file, Config::conflict().to_json().unwrap()).unwrap();
    let link = dir.join("link.json");
    std::os::unix::fs::symlink(&file, &link).unwrap();
    assert_eq!(Config::load(&link).unwrap(), Config::conflict());
    let _ = std::fs::remove_dir_all(&dir);
}

/// `robot.forget_rule`: left out of files at its default (every preset's file as before),
/// `sought` round-trips, a bad value is named by its path, and `sought` without
/// `robot.forget_after_ticks` is refused.
#[test]
fn forget_rule_is_left_out_at_its_default_and_named_when_bad() {
    for s in [Setup::Homeostasis, Setup::Conflict, Setup::Triad] {
        let c = Config::preset(s);
        assert_eq!(c.robot.forget_rule, ForgetRule::AllRecalled);
        let json = c.to_json().unwrap();
        assert!(!json.contains("forget_rule"), "{json}");
    }
    let mut c = Config::homeostasis();
    c.robot.forget_after_ticks = Some(40);
    c.robot.forget_rule = ForgetRule::Sought;
    let json = c.to_json().unwrap();
    assert!(json.contains("\"forget_rule\": \"sought\""), "{json}");
    assert_eq!(Config::from_json(&json).unwrap(), c);
    let written = json.replace("\"sought\"", "\"all_recalled\"");
    assert_eq!(
        Config::from_json(&written).unwrap().robot.forget_rule,
        ForgetRule::AllRecalled
    );
    for bad in ["\"forgetful\"", "\"Sought\"", "3", "null"] {
        let text = json.replace("\"sought\"", bad);
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.kind(), ConfigErrorKind::Parse, "{bad}");
        let m = e.to_string();
        assert!(m.contains("robot.forget_rule"), "{bad}: {m}");
        assert!(
            m.contains("expected `all_recalled` or `sought`"),
            "{bad}: {m}"
        );
    }
    c.robot.forget_after_ticks = None;
    let m = message(&c);
    readable(&m);
    assert_eq!(
        m,
        "robot.forget_rule \"sought\" needs robot.forget_after_ticks (the ticks before forgetting): set it, or leave forget_rule out"
    );
    assert!(c.uses_intended_only());
    assert!(!Config::homeostasis().uses_intended_only());
}
