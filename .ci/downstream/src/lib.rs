//! A firmware-style robot crate using the CogSis crates as their READMEs describe: no `std`, no
//! allocator, its own panic handler; three needs (charge, temperature, light exposure) and
//! four colour cues.
#![no_std]
#![deny(warnings, missing_docs)]

use core::time::Duration;

use cogsis_cdm::decision::ErrorType as DecisionErrorType;
use cogsis_cdm::{
    DecisionError, DecisionMaker, Flock, FlockConfig, NeedSet, attractors_for, check_urgencies,
};
use cogsis_cmm::{FixedCmm, InternalImage, words_for};
use cogsis_control::actuator::{self, ErrorType};
use cogsis_control::{
    Actuator, CogsisController, ControllerConfig, Motion, NeedConfig, Polarity, SetupError,
    TickInput,
};
use cogsis_sensors::UrgencyMapping;

/// Needs of this robot.
pub const NEEDS: usize = 3;
/// Colour cues of this robot (red, green, blue, ultraviolet).
pub const CUES: usize = 4;
/// One control tick.
pub const TICK: Duration = Duration::from_millis(450);

/// The robot's three-need flock: 15 agents, all pairs, room for 3 needs + the neutral
/// attractor.
pub type RobotFlock = Flock<f32, 15, 0, { attractors_for(NEEDS) }>;
/// A 3 × 4 binary memory, no heap.
pub type RobotMemory = FixedCmm<{ words_for(NEEDS, CUES) }>;

/// The robot's motor driver: a differential drive that keeps its odometry.
#[derive(Debug, Default)]
pub struct Motors {
    /// Heading, rad.
    pub heading: f32,
    /// Position east, m.
    pub x: f32,
    /// Position north, m.
    pub y: f32,
    /// Whether the wheels are stopped.
    pub stopped: bool,
}

impl ErrorType for Motors {
    type Error = actuator::ErrorKind;
}

impl Actuator for Motors {
    fn execute(&mut self, m: Motion) -> Result<(), Self::Error> {
        if !(m.turn.is_finite() && m.forward.is_finite()) || m.forward.abs() > 0.2 {
            return Err(actuator::ErrorKind::Unsupported);
        }
        self.heading += m.turn;
        self.x += m.forward * libm::cosf(self.heading);
        self.y += m.forward * libm::sinf(self.heading);
        self.stopped = false;
        Ok(())
    }

    fn stop(&mut self) -> Result<(), Self::Error> {
        self.stopped = true;
        Ok(())
    }
}

/// A decision maker of the robot's own: the most urgent need above a floor, with hysteresis.
#[derive(Debug, Clone)]
pub struct MostUrgent {
    floor: f32,
    active: NeedSet,
}

impl MostUrgent {
    /// Activates the most urgent need once its urgency exceeds `floor`.
    pub const fn new(floor: f32) -> Self {
        MostUrgent {
            floor,
            active: NeedSet::EMPTY,
        }
    }
}

impl DecisionErrorType for MostUrgent {
    type Error = DecisionError;
}

impl DecisionMaker for MostUrgent {
    fn needs(&self) -> usize {
        NEEDS
    }

    fn step(&mut self, urgencies: &[f32], _dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(NEEDS, urgencies)?;
        let mut best: Option<(usize, f32)> = None;
        for (need, &u) in urgencies.iter().enumerate() {
            let keep = self.active.contains(need) && u > 0.5 * self.floor;
            if (u > self.floor || keep) && best.is_none_or(|(_, b)| u > b) {
                best = Some((need, u));
            }
        }
        self.active = best.map(|(need, _)| need).into_iter().collect();
        Ok(self.active)
    }
}

/// The robot's needs: charge and light exposure to restore, heat to avoid.
pub const fn needs() -> [NeedConfig; NEEDS] {
    [
        NeedConfig::new(UrgencyMapping::CHARGE, Polarity::Approach),
        NeedConfig::new(UrgencyMapping::HEAT, Polarity::Avoid),
        NeedConfig::new(UrgencyMapping::Deficit { baseline: 10.0 }, Polarity::Approach),
    ]
}

/// The memory the robot starts with: charge under blue, heat under red, light under
/// ultraviolet.
pub fn memory() -> Result<RobotMemory, SetupError> {
    let mut m = RobotMemory::new(NEEDS, CUES)?;
    m.learn(&[true, false, false], &[false, false, true, false])?;
    m.learn(&[false, true, false], &[true, false, false, false])?;
    m.learn(&[false, false, true], &[false, false, false, true])?;
    Ok(m)
}

/// The CogSis controller with the flock.
pub type FlockRobot = CogsisController<RobotFlock, RobotMemory, Motors, NEEDS, CUES>;
/// The CogSis controller with the robot's own decision maker.
pub type OwnRobot = CogsisController<MostUrgent, RobotMemory, Motors, NEEDS, CUES>;

/// Builds the flock-driven controller; every constructor's error converts into
/// [`SetupError`].
pub fn flock_robot(seed: u64) -> Result<FlockRobot, SetupError> {
    let config = FlockConfig::<f32>::with_needs(NEEDS)?;
    let flock = RobotFlock::seeded(&config, seed)?;
    let controller = CogsisController::new(
        flock,
        memory()?,
        Motors::default(),
        ControllerConfig::new(needs()),
    )?;
    Ok(controller)
}

/// Builds the controller with the robot's own decision maker.
pub fn own_robot() -> Result<OwnRobot, SetupError> {
    Ok(CogsisController::new(
        MostUrgent::new(0.5),
        memory()?,
        Motors::default(),
        ControllerConfig::new(needs()),
    )?)
}

/// One control tick of the flock-driven robot from its raw readings; `false` on bad input
/// or a failed component.
pub fn flock_tick(robot: &mut FlockRobot, internal: [f32; NEEDS], colour: [f32; CUES]) -> bool {
    robot.tick(&TickInput::new(internal, colour, TICK)).is_ok()
}

/// One control tick of the robot with its own decision maker.
pub fn own_tick(robot: &mut OwnRobot, internal: [f32; NEEDS], colour: [f32; CUES]) -> bool {
    robot.tick(&TickInput::new(internal, colour, TICK)).is_ok()
}

/// A C entry point that runs a short session, so everything above is linked into the
/// staticlib: returns the number of ticks that succeeded, or -1 if setup failed.
#[unsafe(no_mangle)]
pub extern "C" fn robot_demo(seed: u64) -> i32 {
    let (Ok(mut a), Ok(mut b)) = (flock_robot(seed), own_robot()) else {
        return -1;
    };
    let mut ok = 0;
    for t in 0..20u8 {
        let charge = 5.0 - f32::from(t) * 0.2;
        let internal = [charge, 20.0, 8.0];
        let colour = [0.0, 0.0, f32::from(t), 0.0];
        ok += i32::from(flock_tick(&mut a, internal, colour));
        ok += i32::from(own_tick(&mut b, internal, colour));
    }
    ok
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
