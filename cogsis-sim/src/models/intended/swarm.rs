//! Several robots in one arena ([`crate::config::sharing`]): each with its own controller,
//! internal variables, sensors and start pose, stepped in robot order on the time base of
//! [`run`](super::run::run), and sharing their internal images when the configuration says so.
//!
//! **Seeds.** Robot `i` of a replicate seeded `s` has the seed [`robot_seed`]`(s, i)`: robot 0
//! has `s` itself (so one robot runs exactly as [`run`](super::run::run)), the others
//! SplitMix-derived streams of it. Its start pose is [`start_pose`] of that seed, its
//! flock [`crate::seed::flock_seed`] of it, its sensor faults draw from it.
//!
//! **Start.** A start pose whose disc overlaps an earlier robot's is drawn again from the
//! next seed of the robot's own stream ([`MAX_START_DRAWS`] draws at most; a typed error
//! beyond), so the start is deterministic and free of overlaps.
//!
//! **Order.** Each control tick, robot 0, then 1, … each does what the one robot of
//! [`run`](super::run::run) does in a tick (internal variables on a new period, senses,
//! controller, motion), seeing the others where they are at that moment (the earlier ones
//! already moved). Then the images are shared.
//!
//! **Contact rule.** Robots are discs of `robot.radius` r; walls stop a robot's centre, as
//! for one robot. A move (after the wall's stop) that would bring a robot's disc to overlap
//! another's is shortened to end where the two touch (centres 2 r apart, less 10⁻⁹ cm); a
//! robot already touching another may only move away from it. Robots never pass through
//! each other. The turn of a motion is always made.
//!
//! **Seeing each other.** The controller's proximity input (`Senses::nearest_wall`) is the
//! nearest of the walls and the other robots' disc edges (their centre distance less r) within
//! the proximity range, with its bearing; the eight-ray `Senses::proximity` ring still sees
//! the walls only.
//!
//! **Death.** A robot whose need fails is dead from that sensor period on: it stops, stays
//! where it is as an obstacle, and takes no further part in sharing (its image stays as it
//! was). The run ends when every robot is dead, or at the cap.
//!
//! **Sharing.** With policy `contact`, after every tick every pair of living robots whose
//! centres are within `sharing.range` OR-merge their images both ways (every tick, not once
//! per contact episode: OR is idempotent, and pairs whose images are equal are skipped);
//! with `broadcast`, the same every `sharing.every` seconds.

use crate::config::{Config, Policy};
use crate::error::{SimError, SimErrorKind};
use crate::models::Cause;
use crate::models::intended::brain::{Brain, BrainError, Senses};
use crate::models::intended::faults::Sensors;
use crate::models::intended::run::start_pose;
use crate::models::intended::world::{Internals, Pose, World, wrap_angle};
use crate::seed::mix;

/// Most start draws per robot before the start is given up.
pub const MAX_START_DRAWS: u64 = 10_000;
/// Most points of a recorded path (a longer run records every n-th tick).
pub const MAX_PATH_POINTS: u64 = 20_000;
/// Most knowledge samples (a longer run samples every n-th sensor period).
pub const MAX_SAMPLES: u64 = 10_000;
/// The gap left between two touching robots, cm.
pub const CONTACT_GAP: f64 = 1e-9;

/// The seed of robot `robot` in a replicate seeded `seed` (robot 0: `seed` itself).
pub fn robot_seed(seed: u64, robot: usize) -> u64 {
    if robot == 0 {
        seed
    } else {
        mix(seed ^ mix((robot as u64) ^ 0x5A4A_2D0B_0715_EED5))
    }
}

/// The start poses of `config.arena.robots` robots of the replicate seeded `seed`, free of
/// overlaps (module docs).
///
/// # Errors
/// No free start found within [`MAX_START_DRAWS`] draws for some robot.
pub fn start_poses(config: &Config, seed: u64) -> Result<Vec<Pose>, SimError> {
    let n = config.arena.robots as usize;
    let touch2 = (2.0 * config.robot.radius).powi(2);
    let mut poses: Vec<Pose> = Vec::with_capacity(n);
    for i in 0..n {
        let base = robot_seed(seed, i);
        let mut s = base;
        let mut draws = 0;
        let pose = loop {
            let p = start_pose(config, s);
            let free = poses
                .iter()
                .all(|q| (p.x - q.x).powi(2) + (p.y - q.y).powi(2) >= touch2);
            if free {
                break p;
            }
            draws += 1;
            if draws >= MAX_START_DRAWS {
                return Err(SimError::new(
                    SimErrorKind::Config,
                    format!(
                        "no start without overlap for robot {i} of arena.robots = {n} (robot.radius {} cm) in the start box (robot.start_half_width, robot.start_half_height)",
                        crate::config::num(config.robot.radius)
                    ),
                ));
            }
            s = mix(base ^ mix(draws));
        };
        poses.push(pose);
    }
    Ok(poses)
}

/// The times (seconds) a full run of `config` samples the knowledge at
/// ([`SwarmResult::times`]; a run that ends early stops sampling there).
pub fn sample_times(config: &Config) -> Vec<f64> {
    let tick = config.timing.tick();
    let period = u64::from(config.timing.ticks_per_sensor_period.max(1));
    let cap_ticks = config.timing.cap_ticks();
    let stride = (cap_ticks / period / MAX_SAMPLES).max(1);
    (0..=cap_ticks / period)
        .filter(|p| p % stride == 0)
        .map(|p| (p * period) as f64 * tick)
        .collect()
}

/// What to run a swarm for.
#[derive(Debug, Clone, Default)]
pub struct SwarmSpec {
    /// The replicate seed (each robot's faults draw from [`robot_seed`] of it).
    pub seed: u64,
    /// Record each robot's path.
    pub paths: bool,
    /// Associations (need, channel) a robot must hold all of to "know" (e.g. the charger);
    /// empty: not tracked.
    pub knows: Vec<(usize, usize)>,
    /// Associations (need, channel) whose share of robots holding them is sampled every
    /// sensor period.
    pub track: Vec<(usize, usize)>,
}

/// One robot's result.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotResult {
    /// Survival, seconds (the cap if it survived).
    pub seconds: f64,
    /// Control ticks run.
    pub ticks: u64,
    /// Alive at the cap.
    pub censored: bool,
    /// Why it ended.
    pub cause: Cause,
    /// When (seconds; sampled at sensor periods) its image first held all of
    /// [`SwarmSpec::knows`].
    pub knows_at: Option<f64>,
    /// Its image at the end ([`Brain::memory`]).
    pub memory: Vec<Vec<bool>>,
    /// Its path (x, y), if recorded.
    pub path: Vec<(f64, f64)>,
}

/// A swarm run's result.
#[derive(Debug, Clone, PartialEq)]
pub struct SwarmResult {
    /// Per robot, in robot order.
    pub robots: Vec<RobotResult>,
    /// Sample times, seconds.
    pub times: Vec<f64>,
    /// Per sample, per tracked association: the share of all robots (dead ones keep their
    /// image) holding it.
    pub knowledge: Vec<Vec<f64>>,
    /// Image merges made (one per robot whose image a merge changed).
    pub merges: u64,
}

/// Shortens the move from (x0, y0) to `to` so that its disc (touching distance² `touch2`)
/// does not enter any disc of `others` (module docs, contact rule).
fn contact(x0: f64, y0: f64, to: &mut Pose, others: &[Pose], me: usize, touch2: f64) {
    let (mx, my) = (to.x - x0, to.y - y0);
    let d = (mx * mx + my * my).sqrt();
    if d <= 0.0 || d.is_nan() {
        return;
    }
    let (ux, uy) = (mx / d, my / d);
    let mut s_max = d;
    for (j, o) in others.iter().enumerate() {
        if j == me {
            continue;
        }
        let (wx, wy) = (x0 - o.x, y0 - o.y);
        let b = ux * wx + uy * wy;
        let c = wx * wx + wy * wy - touch2;
        if c <= 0.0 {
            // Touching (or, by rounding, a hair inside): only away from it.
            if b < 0.0 {
                s_max = 0.0;
            }
            continue;
        }
        let disc = b * b - c;
        if disc <= 0.0 {
            continue;
        }
        let s = -b - disc.sqrt();
        if s >= 0.0 && s < s_max {
            s_max = s;
        }
    }
    if s_max < d {
        let s = (s_max - CONTACT_GAP).max(0.0);
        to.x = x0 + ux * s;
        to.y = y0 + uy * s;
    }
}

/// The nearest of the walls and the other robots' disc edges within `range` from robot
/// `me`: distance and bearing relative to its heading.
fn nearest_obstacle(
    world: &World,
    poses: &[Pose],
    me: usize,
    radius: f64,
    range: f64,
) -> Option<(f64, f64)> {
    let p = poses[me];
    let mut best = world.nearest_wall(&p);
    for (j, o) in poses.iter().enumerate() {
        if j == me {
            continue;
        }
        let (dx, dy) = (o.x - p.x, o.y - p.y);
        let edge = ((dx * dx + dy * dy).sqrt() - radius).max(0.0);
        if edge <= range && best.is_none_or(|(d, _)| edge < d) {
            best = Some((edge, wrap_angle(dy.atan2(dx) - p.heading)));
        }
    }
    best
}

/// Runs `brains` (one per robot, in robot order) in the world of `config` from `poses`
/// (see the module docs).
///
/// # Errors
/// A controller error ends the run with it; `brains` and `poses` of different lengths, or
/// invalid need parameters (not in a validated configuration), end it before it starts.
pub fn run_swarm(
    config: &Config,
    world: &World,
    brains: &mut [Box<dyn Brain + Send>],
    mut poses: Vec<Pose>,
    spec: &SwarmSpec,
) -> Result<SwarmResult, BrainError> {
    let n = brains.len();
    if poses.len() != n {
        return Err(BrainError(format!(
            "{n} controllers for {} start poses",
            poses.len()
        )));
    }
    let tick = config.timing.tick();
    let period = u64::from(config.timing.ticks_per_sensor_period.max(1));
    let cap_ticks = config.timing.cap_ticks();
    let needs = config.needs.len();
    let radius = config.robot.radius;
    let touch2 = (2.0 * radius).powi(2);
    let range = config.robot.proximity_range;
    let share_range2 = config.sharing.range_in(config).powi(2);
    let share_every = match config.sharing.policy {
        Policy::None => None,
        Policy::Contact => Some(1),
        Policy::Broadcast => Some(config.sharing.every_ticks(config)),
    };
    let path_stride = (cap_ticks / MAX_PATH_POINTS).max(1);
    let sample_stride = (cap_ticks / period / MAX_SAMPLES).max(1);
    let mut internals = Vec::with_capacity(n);
    let mut sensors = Vec::with_capacity(n);
    for i in 0..n {
        internals.push(
            Internals::new(&config.needs)
                .map_err(|e| BrainError(format!("internal variables: {e}")))?,
        );
        sensors.push(Sensors::for_robot(config, i, robot_seed(spec.seed, i)));
    }
    let mut in_zone = vec![false; needs];
    let mut read = vec![0.0f32; needs];
    let mut alive = vec![true; n];
    let mut out: Vec<RobotResult> = (0..n)
        .map(|_| RobotResult {
            seconds: config.timing.cap,
            ticks: cap_ticks,
            censored: true,
            cause: Cause::Survived,
            knows_at: None,
            memory: Vec::new(),
            path: Vec::new(),
        })
        .collect();
    let mut events: Vec<&crate::config::Event> = config.events.iter().collect();
    events.sort_by(|a, b| a.at.total_cmp(&b.at));
    let mut next_event = 0;
    let mut changed: Option<World> = None;
    let mut times = Vec::new();
    let mut knowledge = Vec::new();
    let mut merges = 0u64;
    let holds = |b: &dyn Brain, set: &[(usize, usize)]| -> bool {
        b.image()
            .is_some_and(|img| set.iter().all(|&(i, j)| img.get(i, j).unwrap_or(false)))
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
        let new_period = k > 0 && k % period == 0;
        for i in 0..n {
            if !alive[i] {
                continue;
            }
            let pose = poses[i];
            if spec.paths && k % path_stride == 0 {
                out[i].path.push((pose.x, pose.y));
            }
            let light = world.light(pose.x, pose.y);
            world.zone_flags(pose.x, pose.y, &light, &mut in_zone);
            if new_period && let Some(need) = internals[i].update(&in_zone) {
                alive[i] = false;
                out[i].seconds = t;
                out[i].ticks = k;
                out[i].censored = false;
                out[i].cause = Cause::Failed(need);
                continue;
            }
            if k == cap_ticks {
                continue;
            }
            let light = sensors[i].light(t, &light);
            sensors[i].internals(t, internals[i].values(), &mut read);
            let senses = Senses {
                light,
                proximity: world.proximity(&pose),
                nearest_wall: nearest_obstacle(world, &poses, i, radius, range),
                internals: &read,
                in_zone: &in_zone,
                new_period,
            };
            let act = brains[i].tick(&senses, t)?;
            let mut to = pose;
            world.apply(&mut to, act.motion);
            if n > 1 {
                contact(pose.x, pose.y, &mut to, &poses, i, touch2);
            }
            poses[i] = to;
        }
        if let Some(every) = share_every
            && k < cap_ticks
            && k % every == 0
        {
            for i in 0..n {
                for j in i + 1..n {
                    if !(alive[i] && alive[j]) {
                        continue;
                    }
                    let (dx, dy) = (poses[i].x - poses[j].x, poses[i].y - poses[j].y);
                    if dx * dx + dy * dy > share_range2 {
                        continue;
                    }
                    let (Some(a), Some(b)) = (brains[i].image(), brains[j].image()) else {
                        continue;
                    };
                    if a == b {
                        continue;
                    }
                    brains[i].merge_image(&b)?;
                    brains[j].merge_image(&a)?;
                    merges += 2;
                }
            }
        }
        if (new_period || k == 0) && !spec.track.is_empty() && (k / period) % sample_stride == 0 {
            times.push(t);
            knowledge.push(
                spec.track
                    .iter()
                    .map(|&a| {
                        brains.iter().filter(|b| holds(&***b, &[a])).count() as f64 / n as f64
                    })
                    .collect(),
            );
        }
        if new_period && !spec.knows.is_empty() {
            for (i, b) in brains.iter().enumerate() {
                if alive[i] && out[i].knows_at.is_none() && holds(&**b, &spec.knows) {
                    out[i].knows_at = Some(t);
                }
            }
        }
        if !alive.iter().any(|&a| a) {
            break;
        }
    }
    for (o, b) in out.iter_mut().zip(brains.iter()) {
        o.memory = b.memory();
    }
    Ok(SwarmResult {
        robots: out,
        times,
        knowledge,
        merges,
    })
}
