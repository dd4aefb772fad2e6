//! One run of the published model: the start pose (mechanism 12), the loop (mechanism 3)
//! and the clock (mechanism 13).
//!
//! Each loop the CDM steps `cdm_steps` times (updating the internal variables every
//! `update_every` steps), then the robot takes one tick. The run ends after the loop in
//! which a failure was found, or at the cap.

use rand_core::SeedableRng;
use rand_pcg::Pcg64;

use crate::config::Config;
use crate::error::SimError;
use crate::models::published::PaperArm;
use crate::models::published::light::Light;
use crate::models::published::mechanisms::StartPose;
use crate::models::published::params::Params;
use crate::models::published::tick::Robot;
use crate::models::record::{FlockLayout, Recorder, frame};
use crate::models::{Cause, Recording, RunResult, TimelinePoint, TracePoint};
use crate::seed::{flock_seed, mix, unit};

/// Streams that unpair the arms' start poses and flocks.
const ARM_STREAM: [u64; 2] = [0x0A11_CE5E_ED00_0001, 0x0A11_CE5E_ED00_0002];

/// The start pose of `arm` in replicate `seed`: x uniform in ±`start_half[0]`, y in
/// ±`start_half[1]` about the arena centre, logo heading uniform in [0, 360); the same for
/// both arms when they are paired. Returns the pose and the flock's seed.
pub fn start(p: &Params, arm: PaperArm, seed: u64) -> ((f64, f64, f64), u64) {
    let s = match p.mechanisms.start_pose {
        StartPose::Paired => seed,
        StartPose::Unpaired => {
            seed ^ ARM_STREAM[match arm {
                PaperArm::Cdm => 0,
                PaperArm::Threshold => 1,
            }]
        }
    };
    let mut rng = Pcg64::seed_from_u64(mix(s));
    let x = (2.0 * unit(&mut rng) - 1.0) * p.start_half[0];
    let y = (2.0 * unit(&mut rng) - 1.0) * p.start_half[1];
    let h = unit(&mut rng) * 360.0;
    ((x, y, h), flock_seed(s))
}

/// Runs one replicate of `arm` in the published model of `config`, from replicate seed
/// `seed`; with `record` ([`Recording::Plots`], or `true`) it keeps the trace (one point
/// per loop) and the timeline (one point per update of the internal variables), bounded by
/// a [`Recorder`]; with [`Recording::Replay`] also the replay frames (the robot's heading
/// and last poll, the flock it carries).
///
/// # Errors
/// A configuration the published model cannot run.
pub fn run(
    config: &Config,
    arm: PaperArm,
    seed: u64,
    record: impl Into<Recording>,
) -> Result<RunResult, SimError> {
    let p = Params::new(config)?;
    let light = Light::new(config);
    let (pose, fseed) = start(&p, arm, seed);
    let mut robot = Robot::new(config, &p, &light, arm, pose, fseed)?;
    let (cx, cy) = (p.arena[0] / 2.0, p.arena[1] / 2.0);
    let mut rec = Recorder::for_recording(record.into(), || robot.flock().map(FlockLayout::of));
    let mut loops = 0u64;
    while loops < p.cap_loops {
        let t = loops as f64 * p.loop_seconds;
        for _ in 0..p.cdm_steps {
            robot.cdm_step()?;
            if robot.stopped() {
                break;
            }
        }
        if !robot.stopped() {
            robot.tick();
        }
        loops += 1;
        if rec.is_on() {
            let a = robot.active();
            let bits = u32::from(a[0]) | u32::from(a[1]) << 1;
            let point = TracePoint {
                t,
                x: robot.body.x + cx,
                y: robot.body.y + cy,
                behaviour: robot.behaviour,
                active: bits,
            };
            rec.tick_with(point, |row| {
                // The logo heading (0 north, clockwise) counter-clockwise from +x.
                let heading = (90.0 - robot.body.heading).to_radians();
                frame::push(row, heading, robot.sensed(), robot.flock());
            });
            if loops == 1 || robot.updated_in_last_steps(p.cdm_steps) {
                rec.period(TimelinePoint {
                    t,
                    values: robot
                        .internals
                        .values
                        .iter()
                        .map(|&v| f64::from(v))
                        .collect(),
                    active: bits,
                });
            }
        }
        if robot.stopped() {
            break;
        }
    }
    let censored = robot.failed.is_none();
    let (trace, timeline, replay) = rec.finish_replay();
    Ok(RunResult {
        seconds: loops as f64 * p.loop_seconds,
        ticks: loops,
        censored,
        escapes: robot.body.escapes,
        cause: robot.failed.map_or(Cause::Survived, Cause::Failed),
        reached: false,
        learned_at: None,
        memory: config.memory.clone(),
        trace,
        timeline,
        replay,
    })
}
