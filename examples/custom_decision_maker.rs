//! A third-party decision maker plugged into the CogSis controller.
//!
//! `Committed` is a winner-takes-all rule with commitment, written against the
//! `cogsis_cdm::DecisionMaker` trait alone: the most urgent need above `on` wins and keeps
//! the robot until its urgency falls below `off`, unless another need's urgency beats it by
//! `margin`. It replaces the flock in the paper's homeostasis setup (warmth under a red lamp,
//! charge under a blue lamp), with the paper's urgency mappings, sensors and CMM memory, in a
//! small simulated arena. Run with
//!
//! ```sh
//! cargo run -p cogsis-examples --example custom_decision_maker
//! ```
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use core::time::Duration;

use cogsis_cdm::decision::ErrorType;
use cogsis_cdm::{DecisionError, DecisionMaker, NeedSet, check_urgencies};
use cogsis_control::{Behaviour, CogsisController, Goal, LastCommand, Obstacle, TickInput, paper};
use cogsis_sensors::{HomeostaticVariable, Status, Zone, presets};

/// Winner-takes-all with commitment (see the file docs).
#[derive(Debug)]
struct Committed<const N: usize> {
    on: f32,
    off: f32,
    margin: f32,
    winner: Option<usize>,
}

impl<const N: usize> ErrorType for Committed<N> {
    type Error = DecisionError;
}

impl<const N: usize> DecisionMaker for Committed<N> {
    fn needs(&self) -> usize {
        N
    }

    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(N, urgencies)?; // wrong length, NaN, negative: typed error, no change
        let (best, &u_best) = urgencies
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .ok_or(DecisionError::other())?;
        self.winner = match self.winner {
            Some(w) if urgencies[w] < self.off => (u_best > self.on).then_some(best),
            Some(w) if u_best > urgencies[w] + self.margin => Some(best),
            Some(w) => Some(w),
            None => (u_best > self.on).then_some(best),
        };
        let mut set = NeedSet::new();
        if let Some(w) = self.winner {
            set.insert(w);
        }
        Ok(set)
    }
}

/// The paper's arena in metres: 2.24 × 1.08, red lamp at (0, 0.98), blue at (2.24, 0.58);
/// light `159.6 · exp(−d² / 0.5)` per lamp.
struct Arena {
    x: f32,
    y: f32,
    heading: f32,
}

impl Arena {
    const W: f32 = 2.24;
    const H: f32 = 1.08;
    const LAMPS: [(f32, f32, usize); 2] = [(0.0, 0.98, 0), (2.24, 0.58, 2)];

    fn light(&self) -> [f32; 3] {
        let mut rgb = [0.0; 3];
        for (lx, ly, ch) in Self::LAMPS {
            let d2 = (self.x - lx).powi(2) + (self.y - ly).powi(2);
            rgb[ch] += 159.6 * (-d2 / 0.5).exp();
        }
        rgb
    }

    /// The nearest wall as distance and bearing relative to the heading.
    fn nearest_wall(&self) -> Obstacle {
        let walls = [
            (self.x, core::f32::consts::PI),                  // west
            (Self::W - self.x, 0.0),                          // east
            (self.y, -core::f32::consts::FRAC_PI_2),          // south
            (Self::H - self.y, core::f32::consts::FRAC_PI_2), // north
        ];
        let (d, dir) = walls
            .into_iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        Obstacle::new(d.max(0.0), dir - self.heading)
    }

    fn apply(&mut self, robot: &LastCommand) {
        if let Some(cogsis_control::Command::Move(m)) = robot.last {
            self.heading += m.turn;
            self.x = (self.x + m.forward * self.heading.cos()).clamp(0.0, Self::W);
            self.y = (self.y + m.forward * self.heading.sin()).clamp(0.0, Self::H);
        }
    }
}

fn main() {
    // The paper's trained internal image (warmth -> red, charge -> blue), a fixed 2 x 3 CMM.
    let memory = paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap();
    let decision = Committed::<2> {
        on: 0.2,
        off: 0.05,
        margin: 1.0,
        winner: None,
    };
    let mut robot = CogsisController::new(
        decision,
        memory,
        LastCommand::default(),
        paper::homeostasis_cdm_config(), // the CDM arm's needs: warmth and charge deficits
    )
    .unwrap();
    let mut arena = Arena {
        x: 1.12,
        y: 0.54,
        heading: 0.3,
    };
    let mut temp = HomeostaticVariable::new(presets::HOMEOSTASIS_TEMPERATURE).unwrap();
    let mut charge = HomeostaticVariable::new(presets::HOMEOSTASIS_CHARGE).unwrap();

    let cap_ticks = 1740 * 1000 / paper::TICK.as_millis() as u64; // the 29-minute cap
    let (mut seek, mut dwell, mut wander) = ([0u64; 3], 0u64, 0u64);
    let mut survived = cap_ticks;
    for t in 0..cap_ticks {
        let rgb = arena.light();
        if t % u64::from(paper::TICKS_PER_SENSOR_PERIOD) == 0 {
            let warm = temp
                .step(Zone::HOMEOSTASIS_WARMING.contains(&rgb).unwrap())
                .unwrap();
            let alive = charge
                .step(Zone::HOMEOSTASIS_CHARGING.contains(&rgb).unwrap())
                .unwrap();
            if warm == Status::Failed || alive == Status::Failed {
                survived = t;
                break;
            }
        }
        let mut input = TickInput::new([temp.value(), charge.value()], rgb, paper::TICK);
        input.obstacle = Some(arena.nearest_wall());
        let rec = robot.tick(&input).unwrap();
        arena.apply(robot.actuator());
        match (rec.behaviour, rec.goal) {
            (Behaviour::Dwelling { .. }, _) => dwell += 1,
            (_, Goal::Seek(ch)) => seek[ch] += 1,
            _ => wander += 1,
        }
        if t % 400 == 0 {
            println!(
                "t = {:6.1} s  T = {:5.2}  C = {:5.2}  urgencies = [{:.2}, {:.2}]  active = {:?}  goal = {:?}",
                t as f32 * 0.45,
                temp.value(),
                charge.value(),
                rec.urgencies[0],
                rec.urgencies[1],
                rec.active,
                rec.goal
            );
        }
    }
    let secs = |n: u64| n as f32 * paper::TICK.as_secs_f32();
    println!(
        "survived {:.0} s of {:.0} s; seeking red {:.0} s, seeking blue {:.0} s, dwelling {:.0} s, wandering {:.0} s",
        secs(survived),
        secs(cap_ticks),
        secs(seek[0]),
        secs(seek[2]),
        secs(dwell),
        secs(wander)
    );
}
