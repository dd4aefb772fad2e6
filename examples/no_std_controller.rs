//! The CogSis controller as it would run on a microcontroller: fixed capacities, a fake robot,
//! no allocation.
//!
//! Everything in the `firmware` module uses `core` only (no `std`, no `alloc`, no `Vec`):
//! the controller, its threshold decision maker, a fixed 2 × 3 memory and a fake robot whose
//! "motor driver" keeps its pose and a fixed-size log of its last commands. This binary is a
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

    use cogsis_cmm::{ErrorType as ImageErrorType, InternalImage};
    use cogsis_control::{
        Actuator, CogsisController, Command, ControlError, ErrorType, Motion, Obstacle,
        ThresholdControl, TickInput, TickRecord, paper,
    };
    use cogsis_sensors::{HomeostaticVariable, Status, Zone, presets};

    /// A 2 × 3 binary memory in six bits.
    #[derive(Debug, Default)]
    pub(crate) struct Memory {
        bits: u8,
    }

    impl ImageErrorType for Memory {
        type Error = cogsis_cmm::ErrorKind;
    }

    impl InternalImage for Memory {
        fn motive_len(&self) -> usize {
            2
        }
        fn context_len(&self) -> usize {
            3
        }
        fn learn(&mut self, m: &[bool], c: &[bool]) -> Result<(), Self::Error> {
            if m.len() != 2 || c.len() != 3 {
                return Err(cogsis_cmm::ErrorKind::DimensionMismatch);
            }
            for (i, &mi) in m.iter().enumerate() {
                for (j, &cj) in c.iter().enumerate() {
                    if mi && cj {
                        self.bits |= 1 << (3 * i + j);
                    }
                }
            }
            Ok(())
        }
        fn recall(&self, m: &[bool], c: &mut [bool]) -> Result<(), Self::Error> {
            if m.len() != 2 || c.len() != 3 {
                return Err(cogsis_cmm::ErrorKind::DimensionMismatch);
            }
            let k = m.iter().filter(|&&b| b).count();
            for (j, out) in c.iter_mut().enumerate() {
                let hits = (0..2)
                    .filter(|&i| m[i] && self.bits & (1 << (3 * i + j)) != 0)
                    .count();
                *out = k > 0 && hits == k;
            }
            Ok(())
        }
        fn recall_signed(&self, m: &[i8], c: &mut [i8]) -> Result<(), Self::Error> {
            if m.len() != 2 || c.len() != 3 {
                return Err(cogsis_cmm::ErrorKind::DimensionMismatch);
            }
            if m.iter().any(|q| !(-1..=1).contains(q)) {
                return Err(cogsis_cmm::ErrorKind::InvalidCue);
            }
            for (j, out) in c.iter_mut().enumerate() {
                let s: i32 = (0..2)
                    .map(|i| {
                        if self.bits & (1 << (3 * i + j)) != 0 {
                            i32::from(m[i])
                        } else {
                            0
                        }
                    })
                    .sum();
                *out = s.signum() as i8;
            }
            Ok(())
        }
    }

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

    /// The whole robot: the paper's threshold arm for the conflict setup (flee heat above 25,
    /// seek charge below 2.5, both stored against the one red lamp).
    pub(crate) type Robot = CogsisController<ThresholdControl<2>, Memory, FakeRobot<16>, 2, 3>;

    pub(crate) fn build() -> Robot {
        let mut memory = Memory::default();
        paper::train(&mut memory, &paper::CONFLICT_ASSOCIATIONS).unwrap();
        CogsisController::new(
            paper::conflict_threshold(),
            memory,
            FakeRobot::new(1.12, 0.54, 2.5),
            paper::conflict_threshold_config(),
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
        ControlError<cogsis_cdm::DecisionError, cogsis_cmm::ErrorKind, Infallible>;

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
    let mut robot = firmware::build();
    println!(
        "controller: {} bytes on the stack (decision maker {}, memory {}, robot {})",
        core::mem::size_of::<firmware::Robot>(),
        core::mem::size_of::<cogsis_control::ThresholdControl<2>>(),
        core::mem::size_of::<firmware::Memory>(),
        core::mem::size_of::<firmware::FakeRobot<16>>(),
    );
    let cap = 1740 * 1000 / cogsis_control::paper::TICK.as_millis() as u32;
    let (ticks, [temp, charge], last) = firmware::run(&mut robot, cap).unwrap();
    let a = robot.actuator();
    println!(
        "conflict setup, threshold arm: ran {ticks} of {cap} ticks ({:.0} s; temperature {temp:.1}, charge {charge:.2}); {} moves, {} stops; at ({:.2}, {:.2}) m",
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
