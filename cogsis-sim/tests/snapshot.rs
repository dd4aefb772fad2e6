//! Seeded snapshots of short runs: the same seed gives the same run, and these numbers only
//! change when the model (or a crate it runs on) changes. Update them deliberately.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_sim::config::Config;
use cogsis_sim::models::intended::run_arm;
use cogsis_sim::models::intended::world::World;
use cogsis_sim::models::{Arm, Cause};
use cogsis_sim::seed::replicate_seed;

/// Survival (s), cause, and a checksum of the recorded path.
fn outline(config: &Config, arm: Arm, replicate: usize) -> (f64, Cause, usize, String) {
    let world = World::new(config);
    let r = run_arm(config, &world, arm, replicate_seed(7, replicate), true).unwrap();
    let sum: f64 = r.trace.iter().map(|p| p.x + 2.0 * p.y).sum();
    (r.seconds, r.cause, r.trace.len(), format!("{sum:.3}"))
}

fn short(mut c: Config) -> Config {
    c.timing.cap = 240.0;
    c
}

#[test]
fn conflict_snapshot() {
    let c = short(Config::conflict());
    let got: Vec<_> = [Arm::Cdm, Arm::Threshold]
        .into_iter()
        .flat_map(|a| (0..3).map(move |i| (a, i)))
        .map(|(a, i)| outline(&c, a, i))
        .collect();
    for g in &got {
        println!("{g:?}");
    }
    assert_eq!(got, expected_conflict());
}

#[test]
fn homeostasis_snapshot() {
    let c = short(Config::homeostasis());
    let got: Vec<_> = [Arm::Cdm, Arm::Threshold]
        .into_iter()
        .flat_map(|a| (0..3).map(move |i| (a, i)))
        .map(|(a, i)| outline(&c, a, i))
        .collect();
    for g in &got {
        println!("{g:?}");
    }
    assert_eq!(got, expected_homeostasis());
}

#[test]
fn conflict_face_away_snapshot() {
    // Turning to face away from walls traps fleeing robots in the heat (see the README).
    let mut c = short(Config::conflict());
    c.robot.wall_turn = cogsis_sim::config::WallTurn::FaceAway;
    let got: Vec<_> = [Arm::Cdm, Arm::Threshold]
        .into_iter()
        .flat_map(|a| (0..3).map(move |i| (a, i)))
        .map(|(a, i)| outline(&c, a, i))
        .collect();
    for g in &got {
        println!("{g:?}");
    }
    assert_eq!(got, expected_face_away());
}

#[test]
fn same_seed_same_run_different_seed_different_run() {
    let c = short(Config::conflict());
    let w = World::new(&c);
    let a = run_arm(&c, &w, Arm::Cdm, 11, true).unwrap();
    let b = run_arm(&c, &w, Arm::Cdm, 11, true).unwrap();
    let d = run_arm(&c, &w, Arm::Cdm, 12, true).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.trace, d.trace);
    // Paired arms start from the same pose.
    let t = run_arm(&c, &w, Arm::Threshold, 11, true).unwrap();
    assert_eq!((a.trace[0].x, a.trace[0].y), (t.trace[0].x, t.trace[0].y));
}

fn expected_conflict() -> Vec<(f64, Cause, usize, String)> {
    vec![
        (240.0, Cause::Survived, 533, "97002.437".into()),
        (240.0, Cause::Survived, 533, "108422.391".into()),
        (240.0, Cause::Survived, 533, "115092.181".into()),
        (240.0, Cause::Survived, 533, "126079.432".into()),
        (240.0, Cause::Survived, 533, "119251.871".into()),
        (240.0, Cause::Survived, 533, "115055.783".into()),
    ]
}

fn expected_homeostasis() -> Vec<(f64, Cause, usize, String)> {
    vec![
        (240.0, Cause::Survived, 533, "117393.850".into()),
        (240.0, Cause::Survived, 533, "115124.734".into()),
        (240.0, Cause::Survived, 533, "116223.447".into()),
        (240.0, Cause::Survived, 533, "114380.818".into()),
        (240.0, Cause::Survived, 533, "113810.510".into()),
        (240.0, Cause::Survived, 533, "114774.348".into()),
    ]
}

fn expected_face_away() -> Vec<(f64, Cause, usize, String)> {
    vec![
        (227.25, Cause::Failed(0), 505, "89224.363".into()),
        (236.25, Cause::Failed(0), 525, "74737.188".into()),
        (238.5, Cause::Failed(0), 530, "103726.375".into()),
        (240.0, Cause::Survived, 533, "66069.091".into()),
        (240.0, Cause::Survived, 533, "85994.858".into()),
        (240.0, Cause::Survived, 533, "101017.571".into()),
    ]
}
