//! The CogSis controller as it would run on a microcontroller: fixed capacities, a fake robot,
//! no allocation.
//!
//! Everything in the `firmware` module uses `core` only (no `std`, no `alloc`, no `Vec`):
//! the controller, the paper's 15-agent flock with inline storage, a fixed 2 × 3 CMM, and a
//! fake robot whose "motor driver" keeps its pose and a fixed-size log of its last commands. This binary is a
//! normal `std` program only so that it can print the outcome; the `firmware` module would
//! compile unchanged in a `#![no_std]` crate (`.ci/no-std-check` proves the library crates
//! do). Run with
//!
//! ```sh
//! cargo run -p cogsis-examples --example no_std_controller
//! ```
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod firmware {
    use core::convert::Infallible;

    use cogsis_control::actuator::ErrorType;
    use cogsis_control::{
        Actuator, CogsisController, Command, ControlError, Motion, Obstacle, TickInput, TickRecord,
        paper,
    };
    use cogsis_sensors::{HomeostaticVariable, Status, Zone, presets};
    use rand_core::SeedableRng;

    /// The fake robot: a motor driver that integrates its pose (metres, radians; float maths
    /// through `libm`, as on a microcontroller) and keeps a ring buffer of its last `LOG`
    /// commands.
    #[derive(Debug)]
    pub(crate) struct FakeRobot<const LOG: usize> {
        pub(crate) x: f32,
        pub(crate) y: f32,
        pub(crate) heading: f32,
        pub(crate) log: [Option<Command>; LOG],
        pub(crate) next: usize,
        pub(crate) moves: u32,
        pub(crate) stops: u32,
    }

    impl<const LOG: usize> FakeRobot<LOG> {
        pub(crate) const fn new(x: f32, y: f32, heading: f32) -> Self {
            FakeRobot {
                x,
                y,
                heading,
                log: [None; LOG],
                next: 0,
                moves: 0,
                stops: 0,
            }
        }
        fn record(&mut self, c: Command) {
            self.log[self.next % LOG] = Some(c);
            self.next = (self.next + 1) % LOG;
        }
    }

    impl<const LOG: usize> ErrorType for FakeRobot<LOG> {
        type Error = Infallible;
    }

    impl<const LOG: usize> Actuator for FakeRobot<LOG> {
        fn execute(&mut self, m: Motion) -> Result<(), Infallible> {
            self.heading += m.turn;
            let (s, c) = (libm::sinf(self.heading), libm::cosf(self.heading));
            self.x = (self.x + m.forward * c).clamp(0.0, 2.24);
            self.y = (self.y + m.forward * s).clamp(0.0, 1.08);
            self.moves += 1;
            self.record(Command::Move(m));
            Ok(())
        }
        fn stop(&mut self) -> Result<(), Infallible> {
            self.stops += 1;
            self.record(Command::Stop);
            Ok(())
        }
    }

    /// The whole robot: the paper's CDM arm for the conflict setup (a 15-agent flock with
    /// inline storage, a fixed 2 x 3 CMM with both needs stored against the one red lamp,
    /// heat avoided, charge approached) driving the fake robot.
    pub(crate) type Robot = paper::CdmController<FakeRobot<16>>;

    /// Builds the robot; the flock's start is drawn from a seeded PCG (no_std, no heap).
    pub(crate) fn build(seed: u64) -> Robot {
        let mut rng = rand_pcg::Pcg32::seed_from_u64(seed);
        CogsisController::new(
            paper::flock(&mut rng).unwrap(),
            paper::memory(Some(&paper::CONFLICT_ASSOCIATIONS)).unwrap(),
            FakeRobot::new(1.12, 0.54, 2.5),
            paper::conflict_cdm_config(),
        )
        .unwrap()
    }

    /// Light of the red lamp at (0, 0.98): `159.6 · exp(−d² / 0.5)`.
    fn red_light(x: f32, y: f32) -> f32 {
        159.6 * libm::expf(-(x * x + (y - 0.98) * (y - 0.98)) / 0.5)
    }

    /// The nearest wall of the 2.24 × 1.08 m arena, relative to the robot's heading.
    fn nearest_wall(a: &FakeRobot<16>) -> Obstacle {
        use core::f32::consts::{FRAC_PI_2, PI};
        let walls = [
            (a.x, PI),
            (2.24 - a.x, 0.0),
            (a.y, -FRAC_PI_2),
            (1.08 - a.y, FRAC_PI_2),
        ];
        let mut nearest = walls[0];
        for w in walls {
            if w.0 < nearest.0 {
                nearest = w;
            }
        }
        Obstacle::new(nearest.0.max(0.0), nearest.1 - a.heading)
    }

    /// What a tick of [`Robot`] can fail with.
    pub(crate) type RobotError =
        ControlError<cogsis_cdm::DecisionError, cogsis_cmm::CmmError, Infallible>;

    /// Runs at most `ticks` control ticks; returns the tick at which a sensor failed (or
    /// `ticks`), and the last record.
    pub(crate) fn run(
        robot: &mut Robot,
        ticks: u32,
    ) -> Result<(u32, [f32; 2], Option<TickRecord<2, 3>>), RobotError> {
        let mut temp = HomeostaticVariable::new(presets::CONFLICT_TEMPERATURE).unwrap();
        let mut charge = HomeostaticVariable::new(presets::CONFLICT_CHARGE).unwrap();
        let mut last = None;
        for t in 0..ticks {
            let (x, y) = (robot.actuator().x, robot.actuator().y);
            let rgb = [red_light(x, y), 0.0, 0.0];
            if t % paper::TICKS_PER_SENSOR_PERIOD == 0 {
                let a = temp.step(
                    Zone::CONFLICT_HEATING
                        .contains(&rgb)
                        .map_err(ControlError::Input)?,
                );
                let b = charge.step(
                    Zone::CONFLICT_CHARGING
                        .contains(&rgb)
                        .map_err(ControlError::Input)?,
                );
                if a == Ok(Status::Failed) || b == Ok(Status::Failed) {
                    return Ok((t, [temp.value(), charge.value()], last));
                }
            }
            let mut input = TickInput::new([temp.value(), charge.value()], rgb, paper::TICK);
            input.obstacle = Some(nearest_wall(robot.actuator()));
            last = Some(robot.tick(&input)?);
        }
        Ok((ticks, [temp.value(), charge.value()], last))
    }
}

fn main() {
    let mut robot = firmware::build(7);
    println!(
        "controller: {} bytes, no heap (flock {}, memory {}, fake robot {})",
        core::mem::size_of::<firmware::Robot>(),
        core::mem::size_of::<cogsis_control::paper::CdmFlock>(),
        core::mem::size_of::<cogsis_control::paper::Memory>(),
        core::mem::size_of::<firmware::FakeRobot<16>>(),
    );
    let cap = 1740 * 1000 / cogsis_control::paper::TICK.as_millis() as u32;
    let (ticks, [temp, charge], last) = firmware::run(&mut robot, cap).unwrap();
    let a = robot.actuator();
    println!(
        "conflict setup, CDM arm: ran {ticks} of {cap} ticks ({:.0} s; temperature {temp:.1}, charge {charge:.2}); {} moves, {} stops; at ({:.2}, {:.2}) m",
        ticks as f32 * 0.45,
        a.moves,
        a.stops,
        a.x,
        a.y
    );
    if let Some(rec) = last {
        println!(
            "last tick: active {:?}, recalled {:?}, goal {:?}, {:?}",
            rec.active, rec.recalled, rec.goal, rec.behaviour
        );
    }
    println!("last commands (ring buffer): {:?}", &a.log[..4]);
}
