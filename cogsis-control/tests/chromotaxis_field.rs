//! Chromotaxis in a synthetic smooth light field, with the robot's motion simulated here:
//! it climbs to the peak from any start and flees to low light.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use cogsis_control::{Chromotaxis, ChromotaxisConfig, Goal, Obstacle, Phase, WallTurn};
use proptest::prelude::*;

/// A Gaussian lamp: `peak · exp(−d² / spread)`, d in metres (the published lamp has
/// peak 159.6 and spread 0.5 m², i.e. 5000 cm²).
#[derive(Clone, Copy, Debug)]
struct Lamp {
    x: f32,
    y: f32,
    peak: f32,
    spread: f32,
}

impl Lamp {
    fn light(&self, x: f32, y: f32) -> f32 {
        let d2 = (x - self.x).powi(2) + (y - self.y).powi(2);
        self.peak * (-d2 / self.spread).exp()
    }
    fn dist(&self, x: f32, y: f32) -> f32 {
        ((x - self.x).powi(2) + (y - self.y).powi(2)).sqrt()
    }
}

/// Runs `ticks` ticks of `goal` on channel 0 from pose (x, y, heading); returns the
/// distances to the lamp after each tick.
fn run(lamp: Lamp, goal: Goal, mut x: f32, mut y: f32, mut h: f32, ticks: usize) -> Vec<f32> {
    let mut c = Chromotaxis::new(ChromotaxisConfig::PAPER).unwrap();
    let mut out = Vec::with_capacity(ticks);
    for _ in 0..ticks {
        let step = c.tick(goal, &[lamp.light(x, y)], None).unwrap();
        h += step.motion.turn;
        x += step.motion.forward * h.cos();
        y += step.motion.forward * h.sin();
        out.push(lamp.dist(x, y));
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// From any start within 1.5 m (any heading) the robot reaches the peak and stays around
    /// it: within 20 cm (4 steps) at some tick, and within 30 cm over the last 200 of 600
    /// ticks. With 5 cm steps and 35° probes the robot does not settle on the peak itself: it
    /// circles it at a few steps' distance (over 2,000 random starts the closest approach was
    /// at most 16 cm and the late excursions at most 24 cm; the slowest start needed 203
    /// ticks to come within 20 cm).
    #[test]
    fn climbs_to_the_peak(
        r in 0.0f32..1.5,
        bearing in -3.2f32..3.2,
        heading in -3.2f32..3.2,
        lx in -1.0f32..1.0,
        ly in -1.0f32..1.0,
        spread in 0.3f32..2.0,
    ) {
        let lamp = Lamp { x: lx, y: ly, peak: 159.6, spread };
        let d = run(lamp, Goal::Seek(0), lx + r * bearing.cos(), ly + r * bearing.sin(), heading, 600);
        let closest = d.iter().cloned().fold(f32::MAX, f32::min);
        prop_assert!(closest < 0.20, "never within 20 cm; closest {closest}");
        let worst_late = d[400..].iter().cloned().fold(0.0, f32::max);
        prop_assert!(worst_late < 0.30, "drifted to {worst_late} m");
    }

    /// From any start within 0.5 m of the peak, fleeing takes the robot to low light (< 1 % of
    /// the peak) and it never comes back.
    #[test]
    fn flees_to_low_light(
        r in 0.0f32..0.5,
        bearing in -3.2f32..3.2,
        heading in -3.2f32..3.2,
        spread in 0.3f32..2.0,
    ) {
        let lamp = Lamp { x: 0.0, y: 0.0, peak: 159.6, spread };
        let d = run(lamp, Goal::Flee(0), r * bearing.cos(), r * bearing.sin(), heading, 800);
        let dark = (spread * 100f32.ln()).sqrt(); // distance where light = 1 % of the peak
        let first = d.iter().position(|&v| v > dark);
        prop_assert!(first.is_some(), "never reached low light");
        let first = first.unwrap();
        prop_assert!(d[first..].iter().all(|&v| v > dark * 0.9), "came back toward the lamp");
    }
}

/// Wandering goes straight; a wall ahead is turned away from on the same tick.
#[test]
fn wanders_straight_and_avoids_walls() {
    let mut c = Chromotaxis::new(ChromotaxisConfig::PAPER).unwrap();
    for _ in 0..10 {
        let s = c.tick(Goal::Wander, &[0.0, 0.0, 0.0], None).unwrap();
        assert_eq!(s.phase, Phase::Wander);
        assert_eq!((s.motion.turn, s.motion.forward), (0.0, 0.05));
    }
    // A robot heading east toward a wall at x = 1: it must never pass the wall.
    let (mut x, mut y, mut h) = (0.0f32, 0.0f32, 0.0f32);
    let mut avoided = 0;
    for _ in 0..200 {
        let gap = 1.0 - x;
        // Bearing of the wall's nearest point (straight east) relative to the heading.
        let obstacle = Some(Obstacle::new(gap, -h));
        let s = c.tick(Goal::Wander, &[0.0; 3], obstacle).unwrap();
        if s.phase == Phase::AvoidWall {
            avoided += 1;
        }
        h += s.motion.turn;
        x += s.motion.forward * h.cos();
        y += s.motion.forward * h.sin();
        assert!(x < 1.0, "crossed the wall at tick with x = {x}, y = {y}");
    }
    assert_eq!(avoided, 1, "one turn about, then wandering west");
}

/// Flees red in the conflict arena (2.24 × 1.08 m, red lamp at (0, 0.98), walls all round)
/// from a start pose; returns whether the robot left the heating zone (red ≤ 10) within 2000
/// ticks. Panics if the robot ever leaves the arena.
fn flee_in_arena(x0: f32, y0: f32, h0: f32, wall_turn: WallTurn) -> bool {
    use core::f32::consts::{FRAC_PI_2, PI};
    let lamp = Lamp {
        x: 0.0,
        y: 0.98,
        peak: 159.6,
        spread: 0.5,
    };
    let (w, hgt) = (2.24f32, 1.08f32);
    let (mut x, mut y, mut h) = (x0, y0, h0);
    let mut c = Chromotaxis::new(ChromotaxisConfig {
        wall_turn,
        ..ChromotaxisConfig::PAPER
    })
    .unwrap();
    for _ in 0..2000 {
        if lamp.light(x, y) <= 10.0 {
            return true;
        }
        let walls = [(x, PI), (w - x, 0.0), (y, -FRAC_PI_2), (hgt - y, FRAC_PI_2)];
        let (d, dir) = walls
            .into_iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        let s = c
            .tick(
                Goal::Flee(0),
                &[lamp.light(x, y)],
                Some(Obstacle::new(d.max(0.0), dir - h)),
            )
            .unwrap();
        h += s.motion.turn;
        x += s.motion.forward * h.cos();
        y += s.motion.forward * h.sin();
        assert!(
            (-0.06..w + 0.06).contains(&x) && (-0.06..hgt + 0.06).contains(&y),
            "left the arena: ({x}, {y})"
        );
    }
    false
}

/// Fleeing past walls: the published algorithm (probe ±35°, turn away within 10 cm) can be
/// trapped against a wall when the light falls off *into* the wall: it turns away from the
/// wall, finds both probes brighter, turns about, meets the wall again. Over a grid of 3,200
/// starts in the heating zone's part of the arena (20 × 20 positions in x 0.05–1.15 m,
/// y 0.05–1.05 m, 8 headings) the robot left the zone from 84.6 % with reflection and 70.9 %
/// with face-away turns. The test pins reflection at ≥ 80 % and checks it stays in the arena.
#[test]
fn flees_out_of_the_heating_zone_past_walls() {
    let mut escaped = [0usize; 2];
    for (n, wt) in [WallTurn::Reflect, WallTurn::FaceAway]
        .into_iter()
        .enumerate()
    {
        for i in 0..20 {
            for j in 0..20 {
                for k in 0..8 {
                    let (x, y, h) = (
                        0.05 + 1.1 * i as f32 / 20.0,
                        0.05 + j as f32 / 20.0,
                        k as f32 * 0.785,
                    );
                    escaped[n] += usize::from(flee_in_arena(x, y, h, wt));
                }
            }
        }
    }
    let frac = escaped.map(|e| e as f32 / 3200.0);
    assert!(frac[0] >= 0.80, "reflection: {frac:?}");
    assert!(frac[1] >= 0.60, "face away: {frac:?}");
}
