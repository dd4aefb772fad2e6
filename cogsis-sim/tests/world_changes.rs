//! Environment events and the relocation experiment: events apply at their time and in
//! time order, bad events are refused naming their field, the relocated charger charges and
//! the decoy does not, and `experiment relocation` writes its files (three memories per
//! arm).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

use cogsis_sim::config::{Change, Config, Event, Lamp};
use cogsis_sim::experiments::relocation::{MOVE_AT, Memory, relocated};
use cogsis_sim::models::intended::{run_arm, world::World};
use cogsis_sim::models::{Arm, Cause};

fn lamp(x: f64, y: f64, channel: &str) -> Lamp {
    Lamp {
        position: [x, y],
        channel: channel.into(),
        peak: 159.6,
        spread: 16.0,
    }
}

#[test]
fn a_charger_that_goes_out_ends_the_charging() {
    // The homeostasis preset, its blue charger out from the start: nothing charges, and both
    // arms fail of charge within the battery's 110 s.
    let mut c = Config::homeostasis();
    c.events.push(Event {
        at: 0.0,
        change: Change::LampOff { lamp: 1 },
    });
    c.validate().unwrap();
    let w = World::new(&c);
    for arm in Arm::ALL {
        let r = run_arm(&c, &w, arm, 3, false).unwrap();
        assert_eq!(r.cause, Cause::Failed(1), "{arm:?}");
        assert!(r.seconds <= 115.0, "{}", r.seconds);
    }
    // Out only after the cap: the same runs as without the event.
    let mut late = Config::homeostasis();
    late.events.push(Event {
        at: 1e6,
        change: Change::LampOff { lamp: 1 },
    });
    let plain = Config::homeostasis();
    for arm in Arm::ALL {
        assert_eq!(
            run_arm(&late, &World::new(&late), arm, 3, true).unwrap(),
            run_arm(&plain, &World::new(&plain), arm, 3, true).unwrap()
        );
    }
}

#[test]
fn events_apply_in_time_order_and_are_checked() {
    let base = Config::homeostasis();
    let mut w = World::new(&base);
    w.apply_change(
        &base,
        &Change::MoveLamp {
            lamp: 1,
            to: [0.0, 0.0],
        },
    );
    assert!(w.light(0.0, 0.0)[2] > 150.0);
    w.apply_change(
        &base,
        &Change::Recolour {
            lamp: 1,
            channel: "green".into(),
        },
    );
    let l = w.light(0.0, 0.0);
    assert!(l[1] > 150.0 && l[2] == 0.0);
    // A lamp added by an earlier event can be moved by a later one, whatever the list order.
    let mut c = base.clone();
    c.events = vec![
        Event {
            at: 20.0,
            change: Change::MoveLamp {
                lamp: 2,
                to: [10.0, 10.0],
            },
        },
        Event {
            at: 10.0,
            change: Change::AddLamp {
                lamp: lamp(100.0, 0.0, "green"),
                zone_of: None,
            },
        },
    ];
    c.validate().unwrap();
    c.events[0].at = 5.0; // now before the lamp exists
    let e = c.validate().unwrap_err().to_string();
    assert!(
        e.contains("events[0].change.lamp must index one of the 2 lamps"),
        "{e}"
    );
    type Edit = fn(&mut Config);
    let cases: &[(&str, Edit)] = &[
        ("events[0].at must be a non-negative number", |c| {
            c.events.push(Event {
                at: -1.0,
                change: Change::LampOff { lamp: 0 },
            });
        }),
        (
            "events[0].change.channel must name one of the channels",
            |c| {
                c.events.push(Event {
                    at: 1.0,
                    change: Change::Recolour {
                        lamp: 0,
                        channel: "uv".into(),
                    },
                });
            },
        ),
        ("events[0].change.zone_of must name one of the needs", |c| {
            c.events.push(Event {
                at: 1.0,
                change: Change::AddLamp {
                    lamp: lamp(0.0, 0.0, "red"),
                    zone_of: Some("hunger".into()),
                },
            });
        }),
        ("events[0].change: lamps[0].spread", |c| {
            let mut l = lamp(0.0, 0.0, "red");
            l.spread = 0.0;
            c.events.push(Event {
                at: 1.0,
                change: Change::AddLamp {
                    lamp: l,
                    zone_of: None,
                },
            });
        }),
        ("needs[1].zone_lamp must index one of the 2 lamps", |c| {
            c.needs[1].zone_lamp = Some(2);
        }),
    ];
    for (needle, edit) in cases {
        let mut c = Config::homeostasis();
        edit(&mut c);
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(needle), "{needle:?} not in {e:?}");
    }
    // The published model refuses them (a memory that never forgets: a forgetting delay
    // would be refused first, by its own name).
    let c = relocated(&base, Memory::Never).unwrap();
    let e = cogsis_sim::models::published::run_arm(&c, Arm::Cdm, 1, false).unwrap_err();
    assert!(e.to_string().contains("environment events"), "{e}");
    // Files with events round-trip; files without read as before.
    assert_eq!(Config::from_json(&c.to_json().unwrap()).unwrap(), c);
    assert!(!base.to_json().unwrap().contains("events"));
}

#[test]
fn the_relocation_experiment_writes_its_files() {
    let dir = std::env::temp_dir().join(format!("cogsis-sim-relocation-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_cogsis-sim"))
        .args(["experiment", "relocation", "-n", "4", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    for memory in ["forgets (all recalled)", "forgets the sought colour"] {
        assert!(
            table.contains(&format!("{memory:<25} against never forgets")),
            "{table}"
        );
    }
    let csv = std::fs::read_to_string(out.join("relocation.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 3 * 4);
    assert!(csv.starts_with("arm,memory,"), "{csv}");
    for memory in ["never", "all_recalled", "sought"] {
        assert_eq!(
            csv.lines()
                .filter(|l| l.split(',').nth(1) == Some(memory))
                .count(),
            2 * 4,
            "{memory}"
        );
    }
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["groups"].as_array().unwrap().len(), 6);
    assert_eq!(s["coping"].as_array().unwrap().len(), 4);
    assert_eq!(s["coping"][1]["memory"], "sought");
    assert_eq!(s["move_minutes"], MOVE_AT / 60.0);
    assert!(out.join("boxplot.svg").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}
