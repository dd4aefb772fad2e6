//! `replay.html`: a self-contained page that replays recorded runs — the flock deciding
//! beside the robot in its arena, the internal sensors and decisions below, with a time
//! cursor, play/pause, speed, a scrub bar, a run picker and keyboard controls.
//!
//! One page per model folder (`published/replay.html`, `intended/replay.html`, or
//! `replay.html` for one model), for the first [`Options::replays`] replicates of each arm
//! ([`Replayed`]). The page is one file: its script, styles and data are inline, it loads
//! nothing (no network, no fonts: it uses the system's sans-serif). The template is
//! `src/output/replay/replay.html`; [`page`] puts the data ([`PageData`], JSON) into it.
//!
//! The data is quantised to integers and packed by column ([`pack`]): each column is
//! delta-coded once or twice (whichever is shorter, or not at all), zig-zag mapped and
//! written as LEB128 varints, the bytes base64-encoded. Per run, the columns are the trace's
//! (time in ms, x and y in mm, [`behaviour_code`], active needs) followed by the replay
//! frame's ([`frame`]), one value per trace point; the timeline's are time (ms), active
//! needs and each internal variable (thousandths). The arena's light (as the robot senses
//! it, in tenths, on the grid of the trace plot) and each need's zone (as runs along the
//! rows of a grid four times finer) are packed the same way.
//!
//! Sizes (seed 1, `experiment conflict`, both models): see the crate README.
//!
//! [`Options::replays`]: crate::experiments::Options::replays

use serde::Serialize;

use crate::config::{Channel, Config, Polarity};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::{Model, Replayed, cause_name};
use crate::models::intended::world::World;
use crate::models::published::light::Light;
use crate::models::record::{FlockLayout, frame};
use crate::models::{Behaviour, RunResult};
use crate::output::plot::{self, MAX_CELLS};

/// The page's file name.
pub const FILE: &str = "replay.html";

/// The page's template: HTML with inline styles and script; [`DATA_MARK`] stands where the
/// data goes.
pub const TEMPLATE: &str = include_str!("replay.html");

/// The placeholder in [`TEMPLATE`] that [`page`] replaces by the data's JSON.
pub const DATA_MARK: &str = "\"__REPLAY_DATA__\"";

/// Version of the page's data layout.
pub const VERSION: u32 = 1;

/// Units per second of a time column (ms).
pub const TIME_SCALE: f64 = 1000.0;
/// Units per cm of the trace's positions (mm).
pub const POSITION_SCALE: f64 = 10.0;
/// Units per unit of an internal variable in the timeline.
pub const VALUE_SCALE: f64 = 1000.0;

/// Columns of the trace before the replay frame's: time, x, y, behaviour, active needs.
pub const TRACE_COLUMNS: usize = 5;
/// Columns of the timeline before the internal variables: time, active needs.
pub const TIMELINE_COLUMNS: usize = 2;

/// A behaviour as the page codes it, for a configuration of `channels` channels: 0 wander,
/// 1 dwell, 2 + channel seek, 2 + `channels` + channel flee (for the paper's red, green,
/// blue: seek 2–4, flee 5–7).
pub fn behaviour_code(b: Behaviour, channels: usize) -> i32 {
    let c = |ch: Channel| ch.index() as i32;
    match b {
        Behaviour::Wander => 0,
        Behaviour::Dwell => 1,
        Behaviour::Seek(ch) => 2 + c(ch),
        Behaviour::Flee(ch) => 2 + channels as i32 + c(ch),
    }
}

/// The behaviours in code order ([`behaviour_code`]) for `channels` channels.
pub fn behaviours(channels: usize) -> Vec<Behaviour> {
    let chans = || (0..channels).filter_map(Channel::from_index);
    [Behaviour::Wander, Behaviour::Dwell]
        .into_iter()
        .chain(chans().map(Behaviour::Seek))
        .chain(chans().map(Behaviour::Flee))
        .collect()
}

/// An `f32` as the `f64` its shortest decimal reads as (0.1, not 0.10000000149011612).
fn f32_value(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::from(v))
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// A behaviour's label and colour (the trace plot's).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BehaviourStyle {
    /// `seek red`, `wander`, …
    pub label: String,
    /// `#rrggbb`.
    pub colour: String,
}

/// A need as the page shows it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NeedInfo {
    /// `temperature`, `charge`, …
    pub name: String,
    /// Its colour in the plots, `#rrggbb`.
    pub colour: String,
    /// Its zone's channel (`red`, `green`, `blue`).
    pub channel: String,
    /// Light above which the robot is in the zone.
    pub zone_threshold: f64,
    /// `restore` (met inside its zone) or `avoid` (met outside).
    pub polarity: String,
    /// Lower and upper bound of the variable.
    pub range: [f64; 2],
    /// The fail point's value and whether it fails at or above it (below otherwise).
    pub fail: Option<(f64, bool)>,
    /// The threshold arm's control threshold.
    pub control_threshold: Option<f64>,
}

/// A lamp.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LampInfo {
    /// Position, cm from the bottom-left corner.
    pub position: [f64; 2],
    /// Its channel's colour, `#rrggbb`.
    pub colour: String,
}

/// A grid over the arena, packed: `nx × ny` cells of `cell` cm, row by row from the bottom
/// row, `channels` values per cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Grid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Side of a cell, cm.
    pub cell: f64,
    /// Values per column.
    pub values: usize,
    /// The packed columns ([`pack`]).
    pub data: String,
}

/// A replayed flock's geometry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlockInfo {
    /// Side of its periodic world.
    pub world: f64,
    /// Decision radius.
    pub radius: f64,
    /// Agents an attractor must hold for its need to be active.
    pub quorum: u32,
    /// Number of agents.
    pub agents: usize,
    /// Attractors: centre, σ and need (`None`: the neutral one).
    pub attractors: Vec<([f64; 2], f64, Option<usize>)>,
    /// Whether it decides for the arm (`false`: it runs in the background, as the published
    /// homeostasis threshold arm's, whose dwell reads it).
    pub decides: bool,
}

impl FlockInfo {
    fn new(f: &FlockLayout, decides: bool) -> Self {
        FlockInfo {
            world: f.world,
            radius: f.radius,
            quorum: f.quorum,
            agents: f.agents,
            attractors: f
                .attractors
                .iter()
                .map(|a| (a.centre, a.sigma, a.need))
                .collect(),
            decides,
        }
    }
}

/// One replayed run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunData {
    /// The arm.
    pub arm: String,
    /// Replicate index.
    pub replicate: usize,
    /// Replicate seed (a string: JavaScript numbers hold 53 bits).
    pub seed: String,
    /// Simulated seconds until the run ended.
    pub seconds: f64,
    /// Control ticks (published model: loops) until it ended.
    pub ticks: u64,
    /// Alive at the cap.
    pub censored: bool,
    /// `survived` or the failing need's name.
    pub cause: String,
    /// Wall escapes prevented (published model).
    pub escapes: u32,
    /// What decides: `flock` (the CDM arm), `thresholds` (the threshold arm, whose flock,
    /// if any, runs in the background), `fixed` (a fixed decision: traversal).
    pub decider: String,
    /// The flock, if one was recorded.
    pub flock: Option<FlockInfo>,
    /// Trace points (= replay frames).
    pub frames: usize,
    /// Columns of `trace`: [`TRACE_COLUMNS`] then the frame's ([`frame::width`]).
    pub columns: usize,
    /// The trace and frames, packed by column ([`pack`]).
    pub trace: String,
    /// Timeline points.
    pub periods: usize,
    /// The timeline, packed: time, active, then one column per need.
    pub timeline: String,
}

/// Everything the page shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PageData {
    /// [`VERSION`].
    pub version: u32,
    /// The page's heading.
    pub title: String,
    /// A line under it.
    pub subtitle: String,
    /// `intended` or `published`.
    pub model: String,
    /// The arena's width and height, cm.
    pub arena: [f64; 2],
    /// The cap, simulated seconds.
    pub cap_seconds: f64,
    /// Seconds per control tick (loop).
    pub tick_seconds: f64,
    /// The needs, in need order (bit i of `active` is need i).
    pub needs: Vec<NeedInfo>,
    /// The lamps.
    pub lamps: Vec<LampInfo>,
    /// Styles of the behaviour codes ([`behaviour_code`]).
    pub behaviours: Vec<BehaviourStyle>,
    /// The light as the robot senses it, tenths, three columns (red, green, blue) over the
    /// cells.
    pub light: Grid,
    /// Per need, its zone: one column of run lengths along the cells (row by row from the
    /// bottom), alternating outside and inside (starting outside).
    pub zones: Vec<Grid>,
    /// Scales of the packed integers: units per second, cm, light, strength, …
    pub scales: Scales,
    /// The runs: arm by arm, replicate by replicate.
    pub runs: Vec<RunData>,
}

/// Units per unit of each quantity the page decodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scales {
    /// Time (per second).
    pub time: f64,
    /// Trace position (per cm).
    pub position: f64,
    /// Robot heading (per degree).
    pub heading: f64,
    /// Light.
    pub light: f64,
    /// Attractor strength.
    pub strength: f64,
    /// Agent position (per unit of the flock's world).
    pub agent: f64,
    /// Internal variable.
    pub value: f64,
}

/// The scales the data is quantised with.
pub const SCALES: Scales = Scales {
    time: TIME_SCALE,
    position: POSITION_SCALE,
    heading: frame::HEADING_SCALE,
    light: frame::LIGHT_SCALE,
    strength: frame::STRENGTH_SCALE,
    agent: frame::AGENT_SCALE,
    value: VALUE_SCALE,
};

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for (k, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if k <= chunk.len() {
                out.push(char::from(B64[(n >> shift & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn base64_decode(text: &str) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let digits: Vec<u32> = text
        .bytes()
        .filter(|&c| c != b'=')
        .map(|c| B64.iter().position(|&d| d == c).map(|p| p as u32))
        .collect::<Option<_>>()?;
    for chunk in digits.chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &d)| n | d << (18 - 6 * k));
        for k in 0..chunk.len().saturating_sub(1) {
            out.push((n >> (16 - 8 * k) & 0xff) as u8);
        }
    }
    Some(out)
}

fn varint(out: &mut Vec<u8>, v: i64) {
    let mut z = ((v << 1) ^ (v >> 63)) as u64;
    loop {
        let byte = (z & 0x7f) as u8;
        z >>= 7;
        if z == 0 {
            out.push(byte);
            return;
        }
        out.push(byte | 0x80);
    }
}

fn differences(v: &[i64]) -> Vec<i64> {
    let mut prev = 0;
    v.iter()
        .map(|&x| {
            let d = x - prev;
            prev = x;
            d
        })
        .collect()
}

/// Packs integer columns (all of one length) for the page: per column one byte, the order
/// of differences taken (0, 1 or 2: whichever codes shortest), then its values so
/// differenced, zig-zag mapped, as LEB128 varints; the bytes base64-encoded.
pub fn pack(columns: &[Vec<i64>]) -> String {
    let mut out = Vec::new();
    for col in columns {
        let d1 = differences(col);
        let d2 = differences(&d1);
        let mut best: Option<(u8, Vec<u8>)> = None;
        for (order, values) in [(0u8, col), (1, &d1), (2, &d2)] {
            let mut bytes = Vec::with_capacity(values.len());
            for &v in values.iter() {
                varint(&mut bytes, v);
            }
            if best.as_ref().is_none_or(|(_, b)| bytes.len() < b.len()) {
                best = Some((order, bytes));
            }
        }
        if let Some((order, bytes)) = best {
            out.push(order);
            out.extend(bytes);
        }
    }
    base64(&out)
}

/// Unpacks `columns` columns of `n` values each from [`pack`]'s text (as the page does).
///
/// # Errors
/// [`SimErrorKind::Invalid`] for text that is not such a packing.
pub fn unpack(text: &str, n: usize, columns: usize) -> Result<Vec<Vec<i64>>, SimError> {
    let bad = || SimError::new(SimErrorKind::Invalid, "not a packed replay column set");
    let bytes = base64_decode(text).ok_or_else(bad)?;
    let mut p = 0;
    let mut out = Vec::with_capacity(columns);
    for _ in 0..columns {
        let order = *bytes.get(p).ok_or_else(bad)?;
        p += 1;
        let mut col = Vec::with_capacity(n);
        for _ in 0..n {
            let mut z = 0u64;
            let mut shift = 0;
            loop {
                let b = *bytes.get(p).ok_or_else(bad)?;
                p += 1;
                z |= u64::from(b & 0x7f).checked_shl(shift).ok_or_else(bad)?;
                shift += 7;
                if b & 0x80 == 0 {
                    break;
                }
            }
            col.push((z >> 1) as i64 ^ -((z & 1) as i64));
        }
        for _ in 0..order {
            let mut sum = 0i64;
            for v in &mut col {
                sum += *v;
                *v = sum;
            }
        }
        out.push(col);
    }
    if p == bytes.len() {
        Ok(out)
    } else {
        Err(bad())
    }
}

fn q(v: f64, scale: f64) -> i64 {
    i64::from(frame::quantise(v, scale))
}

/// The trace's and the replay frames' columns of `run` ([`RunData::trace`]), unpacked.
pub fn trace_columns(run: &RunResult, channels: usize) -> Vec<Vec<i64>> {
    let width = run
        .replay
        .as_ref()
        .map_or(frame::width(None), |r| r.width());
    let n = run.trace.len();
    let mut cols: Vec<Vec<i64>> = (0..TRACE_COLUMNS + width)
        .map(|_| Vec::with_capacity(n))
        .collect();
    for (i, p) in run.trace.iter().enumerate() {
        cols[0].push(q(p.t, TIME_SCALE));
        cols[1].push(q(p.x, POSITION_SCALE));
        cols[2].push(q(p.y, POSITION_SCALE));
        cols[3].push(i64::from(behaviour_code(p.behaviour, channels)));
        cols[4].push(i64::from(p.active));
        let row = run.replay.as_ref().and_then(|r| r.frame(i));
        for (k, col) in cols[TRACE_COLUMNS..].iter_mut().enumerate() {
            col.push(row.map_or(0, |f| i64::from(f.raw()[k])));
        }
    }
    cols
}

/// The timeline's columns of `run` ([`RunData::timeline`]) for `needs` needs, unpacked.
pub fn timeline_columns(run: &RunResult, needs: usize) -> Vec<Vec<i64>> {
    let n = run.timeline.len();
    let mut cols: Vec<Vec<i64>> = (0..TIMELINE_COLUMNS + needs)
        .map(|_| Vec::with_capacity(n))
        .collect();
    for p in &run.timeline {
        cols[0].push(q(p.t, TIME_SCALE));
        cols[1].push(i64::from(p.active));
        for (k, col) in cols[TIMELINE_COLUMNS..].iter_mut().enumerate() {
            col.push(p.values.get(k).map_or(0, |&v| q(v, VALUE_SCALE)));
        }
    }
    cols
}

/// What decides in a replayed run ([`RunData::decider`]).
fn decider(r: &Replayed) -> &'static str {
    let flock = r.run.replay.as_ref().is_some_and(|p| p.flock.is_some());
    match (r.arm.as_str(), flock) {
        ("threshold", _) => "thresholds",
        (_, true) => "flock",
        (_, false) => "fixed",
    }
}

/// A replayed run's data.
pub fn run_data(config: &Config, r: &Replayed) -> RunData {
    let run = &r.run;
    let trace = trace_columns(run, config.channels.len());
    let timeline = timeline_columns(run, config.needs.len());
    RunData {
        arm: r.arm.clone(),
        replicate: r.replicate,
        seed: r.seed.to_string(),
        seconds: run.seconds,
        ticks: run.ticks,
        censored: run.censored,
        cause: cause_name(config, run.cause),
        escapes: run.escapes,
        decider: decider(r).into(),
        flock: run
            .replay
            .as_ref()
            .and_then(|p| p.flock.as_ref())
            .map(|f| FlockInfo::new(f, decider(r) == "flock")),
        frames: run.trace.len(),
        columns: trace.len(),
        trace: pack(&trace),
        periods: run.timeline.len(),
        timeline: pack(&timeline),
    }
}

/// The arena's light grid (the trace plot's cells, at most [`MAX_CELLS`] a side) and each
/// need's zone on a grid four times finer, under `light(x, y)`.
fn grids(config: &Config, light: &dyn Fn(f64, f64) -> crate::config::Light) -> (Grid, Vec<Grid>) {
    let world = World::new(config);
    let w = if config.arena.width > 0.0 {
        config.arena.width
    } else {
        1.0
    };
    let h = if config.arena.height > 0.0 {
        config.arena.height
    } else {
        1.0
    };
    let cell = (w.max(h) / MAX_CELLS as f64).max(4.0);
    let (nx, ny) = ((w / cell).ceil() as usize, (h / cell).ceil() as usize);
    let mut cols = (0..3)
        .map(|_| Vec::with_capacity(nx * ny))
        .collect::<Vec<Vec<i64>>>();
    for j in 0..ny {
        for i in 0..nx {
            let rgb = world.display(&light((i as f64 + 0.5) * cell, (j as f64 + 0.5) * cell));
            for (c, col) in cols.iter_mut().enumerate() {
                col.push(q(rgb[c], frame::LIGHT_SCALE));
            }
        }
    }
    let light_grid = Grid {
        nx,
        ny,
        cell,
        values: nx * ny,
        data: pack(&cols),
    };
    let fine = cell / 4.0;
    let (fx, fy) = ((w / fine).ceil() as usize, (h / fine).ceil() as usize);
    let zones = world
        .zones()
        .iter()
        .enumerate()
        .map(|(i, zone)| {
            // A zone tied to a lamp (which events may move) is drawn as no zone.
            let never = cogsis_sensors::Zone {
                channel: usize::MAX,
                above: 0.0,
            };
            let zone = if world.zone_is_lamp(i) { &never } else { zone };
            let mut runs = Vec::new();
            let (mut inside, mut len) = (false, 0i64);
            for j in 0..fy {
                for i in 0..fx {
                    let rgb = light((i as f64 + 0.5) * fine, (j as f64 + 0.5) * fine);
                    if World::in_zone(zone, &rgb) != inside {
                        runs.push(len);
                        inside = !inside;
                        len = 0;
                    }
                    len += 1;
                }
            }
            runs.push(len);
            Grid {
                nx: fx,
                ny: fy,
                cell: fine,
                values: runs.len(),
                data: pack(&[runs]),
            }
        })
        .collect();
    (light_grid, zones)
}

/// The page's data for `runs` of `model` under `config`.
pub fn page_data(
    title: &str,
    subtitle: &str,
    model: Model,
    config: &Config,
    runs: &[Replayed],
) -> PageData {
    let (cap_seconds, tick_seconds) = match model {
        Model::Intended => (config.timing.cap, config.timing.tick()),
        Model::Published => {
            let (ticks, tick) = crate::models::published::cap_and_tick(config);
            (ticks as f64 * tick, tick)
        }
    };
    let (light, zones) = match model {
        Model::Intended => {
            let world = World::new(config);
            grids(config, &|x, y| world.light(x, y))
        }
        Model::Published => {
            let sensed = Light::new(config);
            let (cx, cy) = (config.arena.width / 2.0, config.arena.height / 2.0);
            grids(config, &|x, y| {
                crate::config::rgb_light(sensed.read([x - cx, y - cy]))
            })
        }
    };
    let colours = plot::need_colours(config);
    PageData {
        version: VERSION,
        title: title.into(),
        subtitle: subtitle.into(),
        model: model.name().into(),
        arena: [config.arena.width, config.arena.height],
        cap_seconds,
        tick_seconds,
        needs: config
            .needs
            .iter()
            .zip(&colours)
            .map(|(n, &c)| NeedInfo {
                name: n.name.clone(),
                colour: hex(c),
                channel: n.zone_channel.clone(),
                zone_threshold: f32_value(n.zone_threshold),
                polarity: match n.polarity {
                    Polarity::Restore => "restore",
                    Polarity::Avoid => "avoid",
                }
                .into(),
                range: [f32_value(n.min), f32_value(n.max)],
                fail: n.fail.map(|f| {
                    (
                        f32_value(f.value),
                        f.direction == cogsis_sensors::FailDirection::AtOrAbove,
                    )
                }),
                control_threshold: n.control_threshold.map(f32_value),
            })
            .collect(),
        lamps: config
            .lamps
            .iter()
            .map(|l| LampInfo {
                position: l.position,
                colour: hex(plot::named_colour(config, &l.channel)),
            })
            .collect(),
        behaviours: behaviours(config.channels.len())
            .into_iter()
            .map(|b| BehaviourStyle {
                label: b.label(&config.channels),
                colour: hex(plot::behaviour_colour(config, b)),
            })
            .collect(),
        light,
        zones,
        scales: SCALES,
        runs: runs.iter().map(|r| run_data(config, r)).collect(),
    }
}

/// The page for `data`: the template with the data's JSON in place of [`DATA_MARK`] (every
/// `<` escaped, so no string can end the script element).
///
/// # Errors
/// An encoding error (not expected).
pub fn page(data: &PageData) -> Result<String, SimError> {
    let json = serde_json::to_string(data)
        .map_err(|e| SimError::new(SimErrorKind::Io, format!("cannot encode {FILE}: {e}")))?;
    let json = json.replace('<', "\\u003c");
    Ok(TEMPLATE.replacen(DATA_MARK, &json, 1))
}

/// The embedded data of a page made by [`page`] (for tests and tools).
///
/// # Errors
/// [`SimErrorKind::Invalid`] for text that holds no such data.
pub fn embedded(html: &str) -> Result<serde_json::Value, SimError> {
    let bad = |m: &str| SimError::new(SimErrorKind::Invalid, format!("no replay data: {m}"));
    let open = "<script type=\"application/json\" id=\"replay-data\">";
    let start = html.find(open).ok_or_else(|| bad("no data element"))? + open.len();
    let len = html[start..]
        .find("</script>")
        .ok_or_else(|| bad("unterminated data element"))?;
    serde_json::from_str(&html[start..start + len]).map_err(|e| bad(&e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiments::Model;
    use crate::models::intended::run_arm;
    use crate::models::{Arm, Recording, published};

    fn replayed(arm: Arm, run: RunResult) -> Replayed {
        Replayed {
            arm: arm.name().into(),
            replicate: 0,
            seed: 7,
            run,
        }
    }

    #[test]
    fn base64_and_packing_round_trip() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
        let cols = vec![
            vec![0, 450, 900, 1350, 1800],
            vec![i64::from(i32::MIN), i64::from(i32::MAX), 0, -1, 1],
            vec![5, 5, 5, 5, 5],
        ];
        let text = pack(&cols);
        assert_eq!(unpack(&text, 5, 3).unwrap(), cols);
        assert!(unpack(&text, 5, 4).is_err());
        assert!(unpack("!!", 1, 1).is_err());
        // An evenly spaced column codes as second differences: one byte a value.
        let even: Vec<i64> = (0..1000).map(|k| k * 450).collect();
        assert!(base64_decode(&pack(&[even])).unwrap().len() < 1010);
    }

    /// What is embedded in the page equals the run's trace, frames and timeline.
    fn check_embedded(model: Model, config: &Config, runs: &[Replayed]) -> usize {
        let data = page_data("t", "s", model, config, runs);
        let html = page(&data).unwrap();
        let json = embedded(&html).unwrap();
        assert_eq!(json["version"], VERSION);
        for (k, r) in runs.iter().enumerate() {
            let j = &json["runs"][k];
            let run = &r.run;
            let n = j["frames"].as_u64().unwrap() as usize;
            let columns = j["columns"].as_u64().unwrap() as usize;
            assert_eq!(n, run.trace.len());
            let replay = run.replay.as_ref().unwrap();
            assert_eq!(replay.len(), n);
            assert_eq!(columns, TRACE_COLUMNS + replay.width());
            let cols = unpack(j["trace"].as_str().unwrap(), n, columns).unwrap();
            for (i, p) in run.trace.iter().enumerate() {
                assert_eq!(cols[0][i], (p.t * 1000.0).round() as i64);
                assert_eq!(cols[1][i], (p.x * 10.0).round() as i64);
                assert_eq!(cols[2][i], (p.y * 10.0).round() as i64);
                assert_eq!(cols[3][i], i64::from(behaviour_code(p.behaviour, 3)));
                assert_eq!(cols[4][i], i64::from(p.active));
                let f = replay.frame(i).unwrap();
                for (c, &v) in f.raw().iter().enumerate() {
                    assert_eq!(cols[TRACE_COLUMNS + c][i], i64::from(v));
                }
            }
            let periods = j["periods"].as_u64().unwrap() as usize;
            assert_eq!(periods, run.timeline.len());
            let needs = config.needs.len();
            let tl = unpack(
                j["timeline"].as_str().unwrap(),
                periods,
                TIMELINE_COLUMNS + needs,
            )
            .unwrap();
            for (i, p) in run.timeline.iter().enumerate() {
                assert_eq!(tl[0][i], (p.t * 1000.0).round() as i64);
                assert_eq!(tl[1][i], i64::from(p.active));
                for (c, &v) in p.values.iter().enumerate() {
                    assert_eq!(tl[2 + c][i], (v * 1000.0).round() as i64);
                }
            }
            assert_eq!(j["seconds"], run.seconds);
        }
        html.len()
    }

    #[test]
    fn the_page_embeds_the_intended_runs_exactly() {
        let mut c = Config::conflict();
        c.timing.cap = 120.0;
        let world = World::new(&c);
        let cdm = run_arm(&c, &world, Arm::Cdm, 3, Recording::Replay).unwrap();
        let thr = run_arm(&c, &world, Arm::Threshold, 3, Recording::Replay).unwrap();
        // The frames read back what the flock and the robot had.
        let replay = cdm.replay.as_ref().unwrap();
        let flock = replay.flock.as_ref().unwrap();
        assert_eq!(
            (flock.agents, flock.attractors.len(), flock.quorum),
            (15, 3, 7)
        );
        assert_eq!(flock.attractors[2].need, None);
        let f = replay.frame(replay.len() - 1).unwrap();
        assert!(f.agent(14).is_some() && f.agent(15).is_none());
        let ([x, y], h) = f.agent(0).unwrap();
        assert!(
            (0.0..=60.0).contains(&x) && (0.0..=60.0).contains(&y) && (0.0..360.0).contains(&h)
        );
        assert!((0.0..360.0).contains(&f.heading()));
        assert_eq!(
            f.attractor(2).unwrap().0,
            0.5,
            "the neutral attractor's strength"
        );
        assert!(thr.replay.as_ref().unwrap().flock.is_none());
        // Recording the replay changes nothing else.
        let plain = run_arm(&c, &world, Arm::Cdm, 3, true).unwrap();
        assert_eq!(
            RunResult {
                replay: None,
                ..cdm.clone()
            },
            plain
        );
        let runs = [replayed(Arm::Cdm, cdm), replayed(Arm::Threshold, thr)];
        check_embedded(Model::Intended, &c, &runs);
    }

    #[test]
    fn the_page_embeds_the_published_runs_exactly() {
        let c = Config::homeostasis();
        let mut short = c.clone();
        short.published.cap_loops = 300;
        let cdm = published::run_arm(&short, Arm::Cdm, 5, Recording::Replay).unwrap();
        let thr = published::run_arm(&short, Arm::Threshold, 5, Recording::Replay).unwrap();
        // The homeostasis threshold arm's dwell reads a background flock: it is replayed.
        assert!(thr.replay.as_ref().unwrap().flock.is_some());
        let plain = published::run_arm(&short, Arm::Cdm, 5, true).unwrap();
        assert_eq!(
            RunResult {
                replay: None,
                ..cdm.clone()
            },
            plain
        );
        let runs = [replayed(Arm::Cdm, cdm), replayed(Arm::Threshold, thr)];
        let data = page_data("t", "s", Model::Published, &short, &runs);
        assert!(data.runs[0].flock.as_ref().unwrap().decides);
        assert!(!data.runs[1].flock.as_ref().unwrap().decides);
        check_embedded(Model::Published, &short, &runs);
    }

    #[test]
    fn zones_and_light_grids_cover_the_arena() {
        let c = Config::homeostasis();
        let data = page_data("t", "s", Model::Intended, &c, &[]);
        let g = &data.light;
        assert_eq!((g.nx, g.ny), (56, 27));
        let light = unpack(&g.data, g.nx * g.ny, 3).unwrap();
        let world = World::new(&c);
        let rgb = world.light(2.0, 2.0);
        assert_eq!(light[0][0], (rgb[0] * 10.0).round() as i64);
        for (z, need) in data.zones.iter().zip(&c.needs) {
            let lengths = &unpack(&z.data, z.values, 1).unwrap()[0];
            assert_eq!(lengths.iter().sum::<i64>() as usize, z.nx * z.ny);
            // The cell at the lamp of the need's channel is inside the zone.
            let lamp = c
                .lamps
                .iter()
                .find(|l| l.channel == need.zone_channel)
                .unwrap();
            let (i, j) = (
                ((lamp.position[0] / z.cell) as usize).min(z.nx - 1),
                ((lamp.position[1] / z.cell) as usize).min(z.ny - 1),
            );
            let at = j * z.nx + i;
            let (mut pos, mut inside) = (0usize, false);
            for &l in lengths {
                if at < pos + l as usize {
                    break;
                }
                pos += l as usize;
                inside = !inside;
            }
            assert!(inside, "{}", need.name);
        }
    }

    /// The page's size: a 29-minute replicate adds at most 1.5 MB, and a published run to
    /// its 20,000-loop cap is bounded by the recorder's thinning.
    #[test]
    fn replays_are_small() {
        let c = Config::conflict();
        let world = World::new(&c);
        let empty = page(&page_data("t", "s", Model::Intended, &c, &[]))
            .unwrap()
            .len();
        let mut full = RunResult::empty();
        // A CDM run that lives to the cap (29 min, 3866 ticks).
        for seed in 1..40 {
            let r = run_arm(&c, &world, Arm::Cdm, seed, Recording::Replay).unwrap();
            if r.censored {
                full = r;
                break;
            }
        }
        assert_eq!(full.trace.len(), 3866);
        let one = check_embedded(Model::Intended, &c, &[replayed(Arm::Cdm, full)]) - empty;
        println!("29-minute intended replicate: {one} bytes");
        assert!(one <= 1_500_000, "{one} bytes");
        // A published run that never fails lives to the cap of 20,000 loops.
        let mut p = Config::conflict();
        for n in &mut p.needs {
            n.fail = None;
        }
        p.published.failure = crate::models::published::mechanisms::Failure::AtUpdate;
        let long = published::run_arm(&p, Arm::Cdm, 1, Recording::Replay).unwrap();
        assert_eq!(long.ticks, 20_000);
        let frames = long.trace.len();
        assert!(frames < 8_000, "{frames}");
        let empty = page(&page_data("t", "s", Model::Published, &p, &[]))
            .unwrap()
            .len();
        let bytes = check_embedded(Model::Published, &p, &[replayed(Arm::Cdm, long)]) - empty;
        println!(
            "150-minute published replicate ({frames} frames): {bytes} bytes; empty page {empty} bytes"
        );
        assert!(bytes <= 1_500_000, "{bytes} bytes");
    }
}
