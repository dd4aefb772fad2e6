//! One simulated run: a robot, a controller and the world, stepped on the time base of
//! the reference model until a failure, the cap, or an optional goal.

use rand_core::SeedableRng;
use rand_pcg::Pcg64;

use crate::config::Config;
use crate::models::intended::brain::{Brain, BrainError, Senses};
use crate::models::intended::faults::Sensors;
use crate::models::intended::world::{Internals, Pose, World};
use crate::models::record::{FlockLayout, Recorder, frame};
use crate::models::{Cause, Recording, RunResult, TimelinePoint, TracePoint};
use crate::seed::{mix, unit};

/// What to run for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RunSpec {
    /// Record the per-tick trace and per-period timeline (bounded: [`Recorder`]).
    pub record: bool,
    /// With `record`, also record the replay frames ([`Recorder::replaying`]: the robot's
    /// heading and sensed light, the flock's state if [`Brain::flock`] shows one).
    pub replay: bool,
    /// Stop as soon as the robot is in this need's zone (traversal); failures are then
    /// ignored.
    pub goal_zone: Option<usize>,
    /// Track when the controller's internal image first equals the configured memory.
    pub learning: bool,
    /// Keep running through failures (training roams the arena for the whole cap).
    pub ignore_failures: bool,
    /// The replicate seed the sensor faults draw from ([`Sensors`]; unused without faults).
    pub fault_seed: u64,
    /// Track when the internal image first holds this association (need, channel), from
    /// the start of a sensor period on (into [`RunResult::learned_at`]; `learning` takes
    /// precedence).
    pub watch: Option<(usize, usize)>,
}

/// The start pose of `seed`: uniform in the centre box of the configuration, random heading.
pub fn start_pose(config: &Config, seed: u64) -> Pose {
    let mut rng = Pcg64::seed_from_u64(mix(seed));
    let cx = config.arena.width / 2.0;
    let cy = config.arena.height / 2.0;
    let x = cx + (2.0 * unit(&mut rng) - 1.0) * config.robot.start_half_width;
    let y = cy + (2.0 * unit(&mut rng) - 1.0) * config.robot.start_half_height;
    let heading = crate::models::intended::world::wrap_angle(
        (2.0 * unit(&mut rng) - 1.0) * core::f64::consts::PI,
    );
    Pose { x, y, heading }
}

/// Runs `brain` in the world of `config` from `pose`.
///
/// Per control tick k (time k · tick): on every `ticks_per_sensor_period`-th tick (k > 0) the
/// internal variables are updated from the light at the robot, and a failure ends the run at
/// that time; then the controller gets its senses and its motion is applied. Without failure
/// the run ends at the cap.
///
/// # Errors
/// A controller error ends the run with it; invalid need parameters (not in a validated
/// configuration) end it before it starts.
pub fn run<B: Brain + ?Sized>(
    config: &Config,
    world: &World,
    brain: &mut B,
    mut pose: Pose,
    spec: RunSpec,
) -> Result<RunResult, BrainError> {
    let tick = config.timing.tick();
    let period = u64::from(config.timing.ticks_per_sensor_period.max(1));
    let cap_ticks = config.timing.cap_ticks();
    let mut internals = Internals::new(&config.needs)
        .map_err(|e| BrainError(format!("internal variables: {e}")))?;
    let mut in_zone = vec![false; config.needs.len()];
    let mut sensors = Sensors::new(config, spec.fault_seed);
    // Environment events change a copy of the world, in time order.
    let mut events: Vec<&crate::config::Event> = config.events.iter().collect();
    events.sort_by(|a, b| a.at.total_cmp(&b.at));
    let mut next_event = 0;
    let mut changed: Option<World> = None;
    let mut read = vec![0.0f32; config.needs.len()];
    let recording = match (spec.record, spec.replay) {
        (false, _) => Recording::Off,
        (true, false) => Recording::Plots,
        (true, true) => Recording::Replay,
    };
    let mut rec = Recorder::for_recording(recording, || brain.flock().map(FlockLayout::of));
    let mut learned_at = None;
    let result = |ticks: u64, cause, reached: bool, learned_at, brain: &B, rec: Recorder| {
        let (trace, timeline, replay) = rec.finish_replay();
        let censored = ticks >= cap_ticks && cause == Cause::Survived && !reached;
        RunResult {
            seconds: if censored {
                config.timing.cap
            } else {
                ticks as f64 * tick
            },
            ticks,
            censored,
            escapes: 0,
            cause,
            reached,
            learned_at,
            memory: brain.memory(),
            trace,
            timeline,
            replay,
        }
    };
    for k in 0..=cap_ticks {
        let t = k as f64 * tick;
        while let Some(e) = events.get(next_event)
            && e.at <= t
        {
            changed
                .get_or_insert_with(|| world.clone())
                .apply_change(config, &e.change);
            next_event += 1;
        }
        let world = changed.as_ref().unwrap_or(world);
        let light = world.light(pose.x, pose.y);
        let new_period = k > 0 && k % period == 0;
        world.zone_flags(pose.x, pose.y, &light, &mut in_zone);
        if new_period {
            let failed = internals.update(&in_zone);
            if let (Some(need), None, false) = (failed, spec.goal_zone, spec.ignore_failures) {
                return Ok(result(
                    k,
                    Cause::Failed(need),
                    false,
                    learned_at,
                    brain,
                    rec,
                ));
            }
        }
        if let Some(g) = spec.goal_zone
            && in_zone.get(g).copied().unwrap_or(false)
        {
            return Ok(result(k, Cause::Survived, true, learned_at, brain, rec));
        }
        if k == cap_ticks {
            break;
        }
        let light = sensors.light(t, &light);
        sensors.internals(t, internals.values(), &mut read);
        let senses = Senses {
            light,
            proximity: world.proximity(&pose),
            nearest_wall: world.nearest_wall(&pose),
            internals: &read,
            in_zone: &in_zone,
            new_period,
        };
        let act = brain.tick(&senses, t)?;
        if new_period && learned_at.is_none() {
            if spec.learning {
                if brain.memory() == config.memory {
                    learned_at = Some(t);
                }
            } else if let Some((need, channel)) = spec.watch
                && brain
                    .memory()
                    .get(need)
                    .and_then(|row| row.get(channel))
                    .copied()
                    .unwrap_or(false)
            {
                learned_at = Some(t);
            }
        }
        if rec.is_on() {
            let point = TracePoint {
                t,
                x: pose.x,
                y: pose.y,
                behaviour: act.behaviour,
                active: act.active.bits(),
            };
            rec.tick_with(point, |row| {
                frame::push(row, pose.heading, world.display(&light), brain.flock());
            });
            if new_period || k == 0 {
                rec.period(TimelinePoint {
                    t,
                    values: internals.values().iter().map(|&v| f64::from(v)).collect(),
                    active: act.active.bits(),
                });
            }
        }
        world.apply(&mut pose, act.motion);
    }
    Ok(result(
        cap_ticks,
        Cause::Survived,
        false,
        learned_at,
        brain,
        rec,
    ))
}
