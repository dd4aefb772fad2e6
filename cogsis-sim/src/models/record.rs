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

use crate::models::{TimelinePoint, TracePoint};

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

/// Points kept evenly spaced within a capacity: see the [module docs](self).
#[derive(Debug, Clone)]
struct Thinned<T> {
    points: Vec<T>,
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
    fn new(capacity: usize) -> Self {
        Thinned {
            points: Vec::new(),
            stride: 1,
            seen: 0,
            capacity: capacity.max(2),
        }
    }

    fn push(&mut self, p: T) {
        if self.seen.is_multiple_of(self.stride) {
            self.points.push(p);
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
#[derive(Debug, Clone)]
pub struct Recorder {
    on: bool,
    window: Thinned<TracePoint>,
    rest: Thinned<TracePoint>,
    timeline: Thinned<TimelinePoint>,
}

impl Recorder {
    /// A recorder with the [`RecordLimits::DEFAULT`] limits; `on = false` records nothing.
    pub fn new(on: bool) -> Self {
        Recorder::with_limits(on, RecordLimits::DEFAULT)
    }

    /// A recorder with its own limits.
    pub fn with_limits(on: bool, limits: RecordLimits) -> Self {
        Recorder {
            on,
            window: Thinned::new(limits.window),
            rest: Thinned::new(limits.rest),
            timeline: Thinned::new(limits.timeline),
        }
    }

    /// Whether this recorder keeps anything (to skip building points that it would drop).
    pub fn is_on(&self) -> bool {
        self.on
    }

    /// One control tick.
    pub fn tick(&mut self, p: TracePoint) {
        if !self.on {
            return;
        }
        if p.t <= WINDOW_END {
            self.window.push(p);
        } else {
            self.rest.push(p);
        }
    }

    /// One sensor period.
    pub fn period(&mut self, p: TimelinePoint) {
        if self.on {
            self.timeline.push(p);
        }
    }

    /// The trace and the timeline, in time order.
    pub fn finish(self) -> (Vec<TracePoint>, Vec<TimelinePoint>) {
        let mut trace = self.window.points;
        trace.extend(self.rest.points);
        (trace, self.timeline.points)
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
