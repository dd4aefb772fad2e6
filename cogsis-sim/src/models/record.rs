//! Bounded recording of a run for its plots: a [`Recorder`] takes one [`TracePoint`] per
//! tick and one [`TimelinePoint`] per sensor period, and keeps at most a fixed number of
//! each ([`RecordLimits`]), whatever the cap.
//!
//! - The trace's first [`WINDOW_END`] seconds, where the trace plot's excerpt always lies
//!   (five minutes from 5.5 min, or the last five minutes of a shorter run), are kept tick
//!   by tick up to [`RecordLimits::window`] points; the rest of the run up to
//!   [`RecordLimits::rest`] points. The timeline keeps up to [`RecordLimits::timeline`].
//! - A part that outgrows its room is thinned by powers of two: every other point is
//!   dropped and the stride doubles, so the points kept stay evenly spaced, each standing
//!   for the `stride` ticks (or periods) from its own. A kept point's `active` is the union
//!   of the needs active over those ticks, so that no decision disappears from the plots;
//!   its other fields are those of its first tick.
//!
//! With the reference time base (0.45 s ticks, 2.25 s periods) nothing is thinned in a run
//! of up to 70 simulated minutes (the 29-minute runs of the paper are kept whole); a
//! recorded run takes at most about 0.6 MB, however long its cap.
//!
//! A replayed run ([`Recorder::replaying`], [`Recording::Replay`]) also keeps one
//! [`Replay`] frame per kept trace point: the robot's heading and the light it sensed, and
//! the flock's attractor strengths, occupancies and agents (position and heading),
//! quantised to integers ([`frame`]). The frames are thinned with the trace points they
//! belong to, so a replay holds at most 12,288 frames (55 integers each for the reference
//! flock: at most 2.7 MB), however long the run; only the ticks that are kept are
//! quantised, and a recorder that does not replay spends nothing on them.
//!
//! ```
//! use cogsis_sim::models::record::Recorder;
//! use cogsis_sim::models::{Behaviour, TimelinePoint, TracePoint};
//!
//! let mut rec = Recorder::new(true);
//! for k in 0..1_000_000u64 {
//!     let t = k as f64 * 0.45;
//!     rec.tick(TracePoint { t, x: 1.0, y: 2.0, behaviour: Behaviour::Wander, active: 0 });
//!     if k % 5 == 0 {
//!         rec.period(TimelinePoint { t, values: vec![1.0, 2.0], active: 0 });
//!     }
//! }
//! let (trace, timeline) = rec.finish();
//! assert!(trace.len() <= 4096 + 8192 && timeline.len() <= 4096);
//! assert_eq!(trace[1].t - trace[0].t, 0.45); // the plotted window: every tick
//! ```

use crate::models::intended::cogsis::Cdm;
use crate::models::{Recording, TimelinePoint, TracePoint};

/// Where the trace plot's excerpt starts at the latest, seconds (5.5 min).
pub const EXCERPT_START: f64 = 330.0;
/// The length of the trace plot's excerpt, seconds (5 min).
pub const EXCERPT_LENGTH: f64 = 300.0;
/// The end of the window the trace plot's excerpt lies in, seconds (10.5 min).
pub const WINDOW_END: f64 = EXCERPT_START + EXCERPT_LENGTH;

/// How many points a [`Recorder`] keeps (each at least 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RecordLimits {
    /// Trace points within the first [`WINDOW_END`] seconds.
    pub window: usize,
    /// Trace points after [`WINDOW_END`].
    pub rest: usize,
    /// Timeline points.
    pub timeline: usize,
}

impl RecordLimits {
    /// 4,096 window points, 8,192 more trace points, 4,096 timeline points.
    pub const DEFAULT: RecordLimits = RecordLimits {
        window: 4096,
        rest: 8192,
        timeline: 4096,
    };
}

impl Default for RecordLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Points kept evenly spaced within a capacity: see the [module docs](self). With a
/// `width`, each kept point also keeps a row of `width` integers (a replay frame), thinned
/// with it, so that row `i` always belongs to point `i`.
#[derive(Debug, Clone)]
struct Thinned<T> {
    points: Vec<T>,
    /// `width` integers per kept point (empty when `width` is 0).
    rows: Vec<i32>,
    width: usize,
    /// Pushes each kept point stands for.
    stride: u64,
    /// Pushes so far.
    seen: u64,
    capacity: usize,
}

trait Merge {
    /// Folds a later point that is not kept into this one.
    fn merge(&mut self, later: &Self);
}

impl Merge for TracePoint {
    fn merge(&mut self, later: &Self) {
        self.active |= later.active;
    }
}

impl Merge for TimelinePoint {
    fn merge(&mut self, later: &Self) {
        self.active |= later.active;
    }
}

impl<T: Merge> Thinned<T> {
    fn new(capacity: usize, width: usize) -> Self {
        Thinned {
            points: Vec::new(),
            rows: Vec::new(),
            width,
            stride: 1,
            seen: 0,
            capacity: capacity.max(2),
        }
    }

    /// Pushes `p`; `fill` appends its row, and is called only if `p` is kept (and only
    /// with a `width`). A row `fill` leaves short is padded with zeros, a long one cut.
    fn push(&mut self, p: T, fill: impl FnOnce(&mut Vec<i32>)) {
        if self.seen.is_multiple_of(self.stride) {
            self.points.push(p);
            if self.width > 0 {
                let start = self.rows.len();
                fill(&mut self.rows);
                self.rows.resize(start + self.width, 0);
            }
        } else if let Some(last) = self.points.last_mut() {
            last.merge(&p);
        }
        self.seen += 1;
        if self.points.len() >= self.capacity {
            let old = std::mem::take(&mut self.points);
            let mut kept: Vec<T> = Vec::with_capacity(self.capacity / 2 + 1);
            for (i, p) in old.into_iter().enumerate() {
                match kept.last_mut() {
                    Some(k) if i % 2 == 1 => k.merge(&p),
                    _ => kept.push(p),
                }
            }
            self.points = kept;
            if self.width > 0 {
                let old = std::mem::take(&mut self.rows);
                self.rows = old
                    .chunks_exact(self.width)
                    .step_by(2)
                    .flatten()
                    .copied()
                    .collect();
            }
            self.stride *= 2;
        }
    }
}

/// Records a run for its plots within fixed bounds: see the [module docs](self).
///
/// Push the points in time order: [`tick`](Recorder::tick) once per control tick (loop),
/// [`period`](Recorder::period) once per sensor period, then [`finish`](Recorder::finish)
/// for [`RunResult::trace`](crate::models::RunResult::trace) and
/// [`RunResult::timeline`](crate::models::RunResult::timeline). A recorder made with
/// `Recorder::new(false)` keeps nothing (for the replicates that are not plotted).
///
/// A recorder made with [`replaying`](Recorder::replaying) also keeps one replay frame per
/// kept trace point ([`Replay`]): push with [`tick_with`](Recorder::tick_with), whose
/// closure writes the frame only for the ticks that are kept, and end with
/// [`finish_replay`](Recorder::finish_replay).
#[derive(Debug, Clone)]
pub struct Recorder {
    on: bool,
    window: Thinned<TracePoint>,
    rest: Thinned<TracePoint>,
    timeline: Thinned<TimelinePoint>,
    /// The replay's flock layout, and whether frames are kept at all.
    replay: Option<Option<FlockLayout>>,
}

impl Recorder {
    /// A recorder with the [`RecordLimits::DEFAULT`] limits; `on = false` records nothing.
    pub fn new(on: bool) -> Self {
        Recorder::with_limits(on, RecordLimits::DEFAULT)
    }

    /// A recorder with its own limits.
    pub fn with_limits(on: bool, limits: RecordLimits) -> Self {
        Recorder::build(on, limits, None)
    }

    /// A recorder (on, [`RecordLimits::DEFAULT`]) that also keeps a replay frame per kept
    /// trace point, for a run whose decision maker is the flock laid out as `flock` (or
    /// none).
    pub fn replaying(flock: Option<FlockLayout>) -> Self {
        Recorder::build(true, RecordLimits::DEFAULT, Some(flock))
    }

    /// The recorder `recording` asks for: nothing, the plots' records, or those and a
    /// replay of a run decided by `flock` (called only then).
    pub fn for_recording(
        recording: Recording,
        flock: impl FnOnce() -> Option<FlockLayout>,
    ) -> Self {
        match recording {
            Recording::Off => Recorder::new(false),
            Recording::Plots => Recorder::new(true),
            Recording::Replay => Recorder::replaying(flock()),
        }
    }

    fn build(on: bool, limits: RecordLimits, replay: Option<Option<FlockLayout>>) -> Self {
        let width = replay.as_ref().map_or(0, |f| frame::width(f.as_ref()));
        Recorder {
            on,
            window: Thinned::new(limits.window, width),
            rest: Thinned::new(limits.rest, width),
            timeline: Thinned::new(limits.timeline, 0),
            replay,
        }
    }

    /// Whether this recorder keeps anything (to skip building points that it would drop).
    pub fn is_on(&self) -> bool {
        self.on
    }

    /// Whether this recorder keeps replay frames.
    pub fn is_replaying(&self) -> bool {
        self.replay.is_some()
    }

    /// One control tick.
    pub fn tick(&mut self, p: TracePoint) {
        self.tick_with(p, |_| {});
    }

    /// One control tick and its replay frame: `frame` appends the frame's integers
    /// ([`frame::push`]) and is called only when the recorder keeps replay frames and
    /// keeps this tick.
    pub fn tick_with(&mut self, p: TracePoint, frame: impl FnOnce(&mut Vec<i32>)) {
        if !self.on {
            return;
        }
        if p.t <= WINDOW_END {
            self.window.push(p, frame);
        } else {
            self.rest.push(p, frame);
        }
    }

    /// One sensor period.
    pub fn period(&mut self, p: TimelinePoint) {
        if self.on {
            self.timeline.push(p, |_| {});
        }
    }

    /// The trace and the timeline, in time order.
    pub fn finish(self) -> (Vec<TracePoint>, Vec<TimelinePoint>) {
        let (trace, timeline, _) = self.finish_replay();
        (trace, timeline)
    }

    /// The trace, the timeline and, for a replaying recorder, the replay (frame `i` is the
    /// state at `trace[i]`).
    pub fn finish_replay(self) -> (Vec<TracePoint>, Vec<TimelinePoint>, Option<Box<Replay>>) {
        let mut trace = self.window.points;
        trace.extend(self.rest.points);
        let replay = self.replay.map(|flock| {
            let mut frames = self.window.rows;
            frames.extend(self.rest.rows);
            Box::new(Replay { flock, frames })
        });
        (trace, self.timeline.points, replay)
    }
}

/// One attractor of a replayed flock, as it stays for the whole run.
#[derive(Debug, Clone, PartialEq)]
pub struct AttractorLayout {
    /// Centre in the flock's world.
    pub centre: [f64; 2],
    /// Spread σ.
    pub sigma: f64,
    /// The need it belongs to, `None` for the neutral attractor.
    pub need: Option<usize>,
}

/// What stays the same of a replayed flock for the whole run.
#[derive(Debug, Clone, PartialEq)]
pub struct FlockLayout {
    /// Side of its square periodic world.
    pub world: f64,
    /// Agents within this distance of a need's attractor count for it.
    pub radius: f64,
    /// Agents a need's attractor must hold to be active.
    pub quorum: u32,
    /// Number of agents.
    pub agents: usize,
    /// Its attractors, needs first (in need order), then the neutral one.
    pub attractors: Vec<AttractorLayout>,
}

impl FlockLayout {
    /// The layout of `flock`, a reference flock (its decision radius is the reference
    /// model's, [`FlockConfig::reference`](cogsis_cdm::FlockConfig::reference)).
    pub fn of(flock: &Cdm) -> Self {
        let needs = flock.attractor_count().saturating_sub(1);
        FlockLayout {
            world: f64::from(flock.world().size()),
            radius: f64::from(cogsis_cdm::FlockConfig::<f32>::reference().decision.radius),
            quorum: flock.quorum(),
            agents: flock.len(),
            attractors: (0..flock.attractor_count())
                .filter_map(|k| {
                    let a = flock.attractor(k)?;
                    Some(AttractorLayout {
                        centre: [f64::from(a.centre.x), f64::from(a.centre.y)],
                        sigma: f64::from(a.sigma),
                        need: (k < needs).then_some(k),
                    })
                })
                .collect(),
        }
    }
}

/// A run's replay: what the replay page shows beyond the trace, one frame per trace point
/// (frame `i` is the state at [`RunResult::trace`](crate::models::RunResult::trace)`[i]`,
/// thinned with it), quantised to integers as [`frame`] lays them out.
#[derive(Debug, Clone, PartialEq)]
pub struct Replay {
    /// The flock deciding the run (or, in the published homeostasis threshold arm, running
    /// in the background), `None` if there is none.
    pub flock: Option<FlockLayout>,
    /// The frames, [`frame::width`] integers each, one after the other.
    pub frames: Vec<i32>,
}

impl Replay {
    /// Integers per frame.
    pub fn width(&self) -> usize {
        frame::width(self.flock.as_ref())
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len() / self.width().max(1)
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Frame `i`.
    pub fn frame(&self, i: usize) -> Option<Frame<'_>> {
        let w = self.width();
        let row = self.frames.get(i * w..(i + 1) * w)?;
        Some(Frame {
            row,
            attractors: self.flock.as_ref().map_or(0, |f| f.attractors.len()),
        })
    }
}

/// One replay frame, read back in the units of the run ([`frame`] has the scales).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame<'a> {
    row: &'a [i32],
    attractors: usize,
}

impl Frame<'_> {
    /// The integers as recorded.
    pub fn raw(&self) -> &[i32] {
        self.row
    }

    /// The robot's heading, degrees counter-clockwise from +x, in [0, 360).
    pub fn heading(&self) -> f64 {
        f64::from(self.row[frame::HEADING]) / frame::HEADING_SCALE
    }

    /// The light the robot sensed, red, green, blue.
    pub fn light(&self) -> [f64; 3] {
        [0, 1, 2].map(|c| f64::from(self.row[frame::LIGHT + c]) / frame::LIGHT_SCALE)
    }

    /// Attractor `k`'s strength (the need's urgency) and its occupancy (agents within the
    /// decision radius).
    pub fn attractor(&self, k: usize) -> Option<(f64, u32)> {
        if k >= self.attractors {
            return None;
        }
        let i = frame::ATTRACTORS + 2 * k;
        Some((
            f64::from(self.row[i]) / frame::STRENGTH_SCALE,
            u32::try_from(self.row[i + 1]).unwrap_or(0),
        ))
    }

    /// Agent `j`'s position and heading (degrees counter-clockwise from +x, whole degrees).
    pub fn agent(&self, j: usize) -> Option<([f64; 2], f64)> {
        let i = frame::ATTRACTORS + 2 * self.attractors + 3 * j;
        let a = self.row.get(i..i + 3)?;
        Some((
            [
                f64::from(a[0]) / frame::AGENT_SCALE,
                f64::from(a[1]) / frame::AGENT_SCALE,
            ],
            f64::from(a[2]),
        ))
    }
}

/// The layout of a replay frame: integers, quantised.
///
/// | index | what | unit |
/// |---|---|---|
/// | [`HEADING`](frame::HEADING) | the robot's heading, counter-clockwise from +x, in [0, 3600) | 0.1° |
/// | [`LIGHT`](frame::LIGHT) .. +3 | the light the robot sensed, red, green, blue | 0.1 |
/// | [`ATTRACTORS`](frame::ATTRACTORS) + 2k, + 2k + 1 | attractor k's strength; its occupancy | 0.001; agents |
/// | then 3 per agent | x, y in the flock's world; heading in [0, 360) | 0.01; 1° |
///
/// A value beyond `i32` saturates; NaN is 0.
pub mod frame {
    use super::{Cdm, FlockLayout};

    /// Index of the robot's heading.
    pub const HEADING: usize = 0;
    /// Index of the sensed red light (green and blue follow).
    pub const LIGHT: usize = 1;
    /// Index of the first attractor's strength.
    pub const ATTRACTORS: usize = 4;
    /// Units per degree of the robot's heading.
    pub const HEADING_SCALE: f64 = 10.0;
    /// Units per unit of light.
    pub const LIGHT_SCALE: f64 = 10.0;
    /// Units per unit of attractor strength.
    pub const STRENGTH_SCALE: f64 = 1000.0;
    /// Units per unit of the flock's world.
    pub const AGENT_SCALE: f64 = 100.0;

    /// Integers per frame of a run decided by `flock`.
    pub fn width(flock: Option<&FlockLayout>) -> usize {
        ATTRACTORS + flock.map_or(0, |f| 2 * f.attractors.len() + 3 * f.agents)
    }

    /// `v · scale`, rounded, saturated into `i32` (NaN: 0).
    pub fn quantise(v: f64, scale: f64) -> i32 {
        let q = (v * scale).round();
        if q.is_nan() {
            0
        } else {
            // Saturating: `as` clamps a float into the integer's range.
            q as i32
        }
    }

    /// An angle in degrees, wrapped into [0, 360) and quantised at `scale` units per degree
    /// (the rounding wraps too).
    fn angle(deg: f64, scale: f64) -> i32 {
        let full = quantise(360.0, scale);
        quantise(deg.rem_euclid(360.0), scale).rem_euclid(full.max(1))
    }

    /// Appends one frame: the robot's heading (radians, counter-clockwise from +x), the
    /// light it sensed, and the flock's state (nothing if `None`).
    pub fn push(row: &mut Vec<i32>, heading: f64, light: [f64; 3], flock: Option<&Cdm>) {
        row.push(angle(heading.to_degrees(), HEADING_SCALE));
        row.extend(light.map(|v| quantise(v, LIGHT_SCALE)));
        if let Some(f) = flock {
            for k in 0..f.attractor_count() {
                let s = f.attractor(k).map_or(0.0, |a| f64::from(a.strength));
                row.push(quantise(s, STRENGTH_SCALE));
                row.push(
                    f.occupancy(k)
                        .map_or(0, |o| i32::try_from(o).unwrap_or(i32::MAX)),
                );
            }
            for a in f.agents() {
                let (p, h) = (a.position(), a.heading());
                row.push(quantise(f64::from(p.x), AGENT_SCALE));
                row.push(quantise(f64::from(p.y), AGENT_SCALE));
                row.push(angle(
                    f64::from(h.y).atan2(f64::from(h.x)).to_degrees(),
                    1.0,
                ));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::Behaviour;

    fn point(k: u64, tick: f64) -> TracePoint {
        TracePoint {
            t: k as f64 * tick,
            x: k as f64,
            y: 0.0,
            behaviour: Behaviour::Wander,
            active: u32::from(k == 777_777),
        }
    }

    #[test]
    fn memory_is_bounded_and_the_window_is_kept_tick_by_tick() {
        let limits = RecordLimits::DEFAULT;
        let mut rec = Recorder::new(true);
        for k in 0..2_000_000 {
            rec.tick(point(k, 0.45));
            if k % 5 == 0 {
                rec.period(TimelinePoint {
                    t: k as f64 * 0.45,
                    values: vec![0.0; 2],
                    active: 0,
                });
            }
        }
        let (trace, timeline) = rec.finish();
        assert!(
            trace.len() <= limits.window + limits.rest,
            "{}",
            trace.len()
        );
        assert!(timeline.len() <= limits.timeline);
        // The window, every tick: 0 ..= 630 s is 1401 ticks.
        assert!(trace.windows(2).all(|w| w[0].t < w[1].t));
        assert_eq!(trace.iter().filter(|p| p.t <= WINDOW_END).count(), 1401);
        assert!((1..1401).all(|i| trace[i].x == i as f64));
        // The rest, thinned evenly, and the one active tick survives the thinning.
        let rest: Vec<_> = trace.iter().filter(|p| p.t > WINDOW_END).collect();
        let stride = rest[1].x - rest[0].x;
        assert!(stride >= 128.0, "{stride}");
        assert!(rest.windows(2).all(|w| w[1].x - w[0].x == stride));
        assert_eq!(rest.iter().filter(|p| p.active == 1).count(), 1);
        assert!(rest.last().unwrap().x > 1_990_000.0);
    }

    #[test]
    fn a_reference_run_is_kept_whole_and_off_keeps_nothing() {
        let mut rec = Recorder::new(true);
        let mut off = Recorder::new(false);
        let ticks = (70.0 * 60.0 / 0.45) as u64;
        for k in 0..ticks {
            rec.tick(point(k, 0.45));
            off.tick(point(k, 0.45));
        }
        let (trace, _) = rec.finish();
        assert_eq!(trace.len() as u64, ticks);
        assert!(!off.is_on());
        assert_eq!(off.finish().0.len(), 0);
    }

    #[test]
    fn replay_frames_are_thinned_with_their_points_and_built_only_when_kept() {
        let mut rec = Recorder::replaying(None);
        assert!(rec.is_on() && rec.is_replaying());
        let mut built = 0u64;
        for k in 0..1_000_000u64 {
            rec.tick_with(point(k, 0.45), |row| {
                built += 1;
                // A short row is padded, so the frames stay aligned.
                row.push(i32::try_from(k).unwrap());
            });
        }
        let (trace, _, replay) = rec.finish_replay();
        let replay = replay.unwrap();
        assert_eq!(replay.width(), frame::width(None));
        assert_eq!(replay.len(), trace.len());
        for (i, p) in trace.iter().enumerate() {
            let f = replay.frame(i).unwrap();
            assert_eq!(f64::from(f.raw()[0]), p.x, "frame {i}");
            assert_eq!(f.raw()[1..], [0, 0, 0]);
        }
        // Only the kept ticks were quantised: far fewer than a million.
        assert!(built < 40_000, "{built}");
        // A recorder that does not replay keeps no frames and builds none.
        let mut plain = Recorder::new(true);
        plain.tick_with(point(0, 0.45), |_| panic!("built"));
        assert!(plain.finish_replay().2.is_none());
        let off = Recorder::for_recording(Recording::Off, || panic!("asked"));
        assert!(!off.is_on());
    }

    #[test]
    fn frames_quantise_and_wrap() {
        let mut row = Vec::new();
        frame::push(
            &mut row,
            -core::f64::consts::FRAC_PI_2,
            [1.04, f64::NAN, 1e300],
            None,
        );
        assert_eq!(row, [2700, 10, 0, i32::MAX]);
        row.clear();
        // 359.96° rounds to 3600 tenths, which wraps to 0.
        frame::push(&mut row, 359.96f64.to_radians(), [0.0; 3], None);
        assert_eq!(row[0], 0);
        let flock = crate::models::intended::cogsis::cdm(1).unwrap();
        row.clear();
        frame::push(&mut row, 0.0, [0.0; 3], Some(&flock));
        let layout = FlockLayout::of(&flock);
        assert_eq!(row.len(), frame::width(Some(&layout)));
        assert_eq!(layout.attractors[0].centre, [30.0, 15.0]);
        let replay = Replay {
            flock: Some(layout),
            frames: row,
        };
        let f = replay.frame(0).unwrap();
        let ([x, y], _) = f.agent(0).unwrap();
        let a = flock.agents()[0].position();
        assert!((x - f64::from(a.x)).abs() <= 0.005 && (y - f64::from(a.y)).abs() <= 0.005);
        assert_eq!(f.attractor(2), Some((0.5, flock.occupancy(2).unwrap())));
        assert!(replay.frame(1).is_none());
    }

    #[test]
    fn a_tiny_tick_thins_the_window_too() {
        let limits = RecordLimits {
            window: 8,
            rest: 4,
            timeline: 2,
        };
        let mut rec = Recorder::with_limits(true, limits);
        for k in 0..1000 {
            rec.tick(point(k, 1.0));
        }
        let (trace, _) = rec.finish();
        let window: Vec<f64> = trace
            .iter()
            .filter(|p| p.t <= WINDOW_END)
            .map(|p| p.t)
            .collect();
        assert!(window.len() < 8 && window.len() >= 4, "{window:?}");
        assert!(trace.len() < 12);
        assert_eq!(window[0], 0.0);
    }
}
