//! Building the page's data from a configuration and its replayed runs: the runs' columns
//! quantised and packed, the arena's light and zones on grids, the needs, lamps and
//! behaviours in the plots' colours.

use super::layout::{
    BehaviourStyle, FlockInfo, Grid, LampInfo, NeedInfo, POSITION_SCALE, PageData, RunData, SCALES,
    TIME_SCALE, TIMELINE_COLUMNS, TRACE_COLUMNS, VALUE_SCALE, VERSION, behaviour_code, behaviours,
};
use super::pack::pack;
use crate::config::{Config, Polarity};
use crate::experiments::{Model, Replayed, cause_name};
use crate::models::RunResult;
use crate::models::intended::world::World;
use crate::models::published::light::Light;
use crate::models::record::{FlockLayout, frame};
use crate::output::plot::{self, MAX_CELLS};

/// An `f32` as the `f64` its shortest decimal reads as (0.1, not 0.10000000149011612).
fn f32_value(v: f32) -> f64 {
    v.to_string().parse().unwrap_or(f64::from(v))
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::replay::unpack;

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
}
