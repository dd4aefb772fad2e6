//! Tests of the sweep's plan: ranges, lists, linked axes, fields left out of the preset,
//! and every bad input named by its path.

use super::*;

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_string()).collect()
}

fn plan(sets: &[&str], vary: &[&str]) -> Result<Plan, SimError> {
    Plan::new(&Config::conflict(), &args(sets), &args(vary))
}

#[test]
fn ranges_lists_and_sets_give_the_cells() {
    let p = plan(
        &["robot.wall_turn=face_away", "timing.cap=60"],
        &[
            "needs[1].zone_threshold=10:30:5",
            "timing.cdm_steps_per_tick=1,2,5,10",
        ],
    )
    .unwrap();
    assert_eq!(p.cells(), 20);
    assert_eq!(
        p.axes[0].values,
        vec![
            Value::from(10.0),
            Value::from(15.0),
            Value::from(20.0),
            Value::from(25.0),
            Value::from(30.0)
        ]
    );
    assert_eq!(p.coordinates(7), vec![1, 3]);
    let c = p.config(7).unwrap();
    assert_eq!(c.needs[1].zone_threshold, 15.0);
    assert_eq!(c.timing.cdm_steps_per_tick, 10);
    assert_eq!(c.robot.wall_turn, crate::config::WallTurn::FaceAway);
    assert_eq!(c.timing.cap, 60.0);
    assert_eq!(p.base.timing.cap, 60.0);
    // Steps read as written, not 0.30000000000000004.
    let p = plan(&[], &["lamps[0].spread=0.1:0.5:5"]).unwrap();
    let texts: Vec<String> = p.axes[0].values.iter().map(value_text).collect();
    assert_eq!(texts, ["0.1", "0.2", "0.3", "0.4", "0.5"]);
    let p = plan(
        &[],
        &[
            "robot.dwell_ticks=0:20:5",
            "published.sensing=quarter_offset,true_position",
            "needs[0].control_threshold=25,null",
        ],
    )
    .unwrap();
    assert_eq!(p.cells(), 20);
    assert_eq!(p.config(19).unwrap().needs[0].control_threshold, None);
    assert_eq!(p.config(19).unwrap().robot.dwell_ticks, 20);
    assert_eq!(plan(&[], &["robot.step=5:5:1"]).unwrap().cells(), 1);
    let c = Plan::with_sets(&Config::conflict(), &args(&["robot.step=4"])).unwrap();
    assert_eq!(c.robot.step, 4.0);
    assert!(Plan::with_sets(&Config::conflict(), &args(&["robot.x=4"])).is_err());
}

#[test]
fn a_linked_axis_moves_with_the_one_before() {
    let p = plan(
        &["timing.cap=60"],
        &[
            "robot.step=2,5",
            "timing.cdm_steps_per_tick=1,2,5",
            "+timing.cdm_step=0.45,0.225,0.09",
        ],
    )
    .unwrap();
    assert_eq!(p.cells(), 6);
    assert_eq!(p.coordinates(5), vec![1, 2, 2]);
    let c = p.config(4).unwrap();
    assert_eq!(
        (c.robot.step, c.timing.cdm_steps_per_tick, c.timing.cdm_step),
        (5.0, 2, 0.225)
    );
    assert!((c.timing.tick() - 0.45).abs() < 1e-12);
    let d = dimensions(&p.axes);
    assert_eq!(d.len(), 2);
    assert_eq!(
        dimension_name(d[1]),
        "timing.cdm_steps_per_tick + timing.cdm_step"
    );
    assert_eq!(
        dimension_labels(d[1]),
        ["1 / 0.45", "2 / 0.225", "5 / 0.09"]
    );
    let m = plan(&[], &["robot.step=1,2", "+robot.wall_margin=5,10,15"])
        .unwrap_err()
        .to_string();
    assert!(m.contains("--vary +robot.wall_margin: it moves with robot.step, so it needs as many values (2), got 3"), "{m}");
    let m = plan(&[], &["+robot.step=1,2"]).unwrap_err().to_string();
    assert!(m.contains("and there is none"), "{m}");
}

/// A field the preset's JSON leaves out at its default is varied and set like the
/// others, its kind found by reading values back; an unknown one is still refused.
#[test]
fn fields_left_out_of_the_preset_are_varied() {
    use crate::config::ForgetRule;
    let h = Config::homeostasis();
    let p = Plan::new(
        &h,
        &args(&["robot.forget_after_ticks=40"]),
        &args(&[
            "robot.forget_rule=all_recalled,sought",
            "robot.radius=4:8:3",
        ]),
    )
    .unwrap();
    assert_eq!(p.cells(), 6);
    assert_eq!(p.base.robot.forget_after_ticks, Some(40));
    assert_eq!(
        p.config(0).unwrap().robot.forget_rule,
        ForgetRule::AllRecalled
    );
    let c = p.config(5).unwrap();
    assert_eq!(
        (c.robot.forget_rule, c.robot.radius),
        (ForgetRule::Sought, 8.0)
    );
    assert_eq!(
        p.axes[1].values,
        [Value::from(4.0), Value::from(6.0), Value::from(8.0)]
    );
    // A whole-number field takes a range of whole numbers, and null (never forget).
    let p = Plan::new(&h, &[], &args(&["robot.forget_after_ticks=20:60:3"])).unwrap();
    assert_eq!(
        p.axes[0].values,
        [Value::from(20), Value::from(40), Value::from(60)]
    );
    assert_eq!(p.config(2).unwrap().robot.forget_after_ticks, Some(60));
    let p = Plan::new(&h, &[], &args(&["robot.forget_after_ticks=null,100"])).unwrap();
    assert_eq!(p.config(0).unwrap().robot.forget_after_ticks, None);
    assert_eq!(
        Plan::with_sets(&h, &args(&["needs[1].zone_lamp=1"]))
            .unwrap()
            .needs[1]
            .zone_lamp,
        Some(1)
    );
    for (sets, vary, needle) in [
        (
            &[][..],
            &["robot.forget_rules=sought"][..],
            "unknown path robot.forget_rules: robot has no field forget_rules (its fields: dwell_arms, dwell_ticks, forget_after_ticks, forget_rule, probe_angle_deg,",
        ),
        (
            &["robot.colour=1"],
            &["robot.step=1,2"],
            "unknown path robot.colour",
        ),
        (
            &[],
            &["robot.forget_rule=3"],
            "--vary robot.forget_rule=3: robot.forget_rule holds a name, not a number",
        ),
        (
            &[],
            &["robot.forget_rule=sought"],
            "cell 0 (robot.forget_rule=sought): robot.forget_rule \"sought\" needs robot.forget_after_ticks",
        ),
        (
            &[],
            &["robot.forget_after_ticks=2.5"],
            "robot.forget_after_ticks holds whole numbers",
        ),
        (
            &[],
            &["robot.forget_after_ticks=0,10"],
            "robot.forget_after_ticks must be at least 1 tick",
        ),
        (
            &[],
            &["faults=1,2"],
            "path faults names a group of fields, not one value, and the base configuration leaves it out",
        ),
        (
            &[],
            &["events=1"],
            "path events names a list, not one value",
        ),
    ] {
        let m = Plan::new(&h, &args(sets), &args(vary))
            .unwrap_err()
            .to_string();
        assert!(m.contains(needle), "{needle}: {m}");
        assert_eq!(m.lines().count(), 1, "{m}");
    }
}

#[test]
fn bad_input_names_the_path() {
    for (sets, vary, needle) in [
        (
            &[][..],
            &["needs[3].zone_threshold=1:2:2"][..],
            "needs[3].zone_threshold",
        ),
        (
            &[],
            &["robot.wall_turn=0:1:2"],
            "robot.wall_turn is not numeric",
        ),
        (
            &[],
            &["robot.step=1:5:0"],
            "robot.step=1:5:0: STEPS must be",
        ),
        (
            &[],
            &["robot.step=5:1:3"],
            "robot.step=5:1:3: LO (5) is above HI (1)",
        ),
        (&[], &["robot.step=1:5"], "a range is LO:HI:STEPS"),
        (&[], &["robot.step=1:5:1"], "STEPS = 1"),
        (
            &[],
            &["robot.dwell_ticks=0:10:4"],
            "robot.dwell_ticks holds whole numbers",
        ),
        (
            &[],
            &["robot.dwell_ticks=2.5"],
            "robot.dwell_ticks holds whole numbers",
        ),
        (
            &[],
            &["robot.wall_turn=reflect,sideways"],
            "robot.wall_turn=sideways: unknown variant `sideways`",
        ),
        (&[], &["robot.step"], "--vary robot.step: expected PATH="),
        (
            &["robot.step=4"],
            &["robot.step=1:5:3"],
            "robot.step is given to both --set and --vary",
        ),
        (
            &[],
            &["robot.step=1,2", "robot.step=3,4"],
            "--vary names robot.step twice",
        ),
        (
            &["robot.step=1,2"],
            &["lamps[0].spread=1,2"],
            "--set takes one value",
        ),
        (
            &[],
            &["needs[0].start=10,100"],
            "cell 1 (needs[0].start=100.0): needs[0] (temperature)",
        ),
        (&[], &["robot.step=x"], "robot.step holds numbers"),
        (
            &[],
            &["robot.dwell_ticks=-1"],
            "--vary robot.dwell_ticks=-1: invalid value",
        ),
        (&[], &["robot=1,2"], "names a group of fields"),
        (&[], &[], "at least one --vary"),
    ] {
        let e = plan(sets, vary).unwrap_err();
        let m = e.to_string();
        assert!(m.contains(needle), "{needle}: {m}");
        assert_eq!(m.lines().count(), 1, "{m}");
    }
    // A value given as JSON is named down to the field inside it that is wrong.
    let e = Plan::with_sets(
        &Config::homeostasis(),
        &args(&[r#"needs[0].fail={"value": "hot", "at_or_above": true}"#]),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains(
            r#"--set needs[0].fail={"at_or_above":true,"value":"hot"}: needs[0].fail.value: invalid type: string "hot", expected f32"#
        ),
        "{e}"
    );
    let e = plan(&[], &["robot.step=1:2:1000", "lamps[0].spread=1:2:1000"]).unwrap_err();
    assert!(e.to_string().contains("more than 100000 cells"), "{e}");
}
