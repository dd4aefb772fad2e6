//! The trace plot: the robot's path over the arena with its lamps and zones, one panel per
//! run. The replay page draws its arena on the same light grid ([`MAX_CELLS`]).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{
    DARK_BLUE, DARK_RED, FAMILY, GREY, behaviour_colour, bound, clip, err, legend, named_colour,
    register,
};
use crate::config::{Config, Light};
use crate::error::SimError;
use crate::models::intended::world::World;
use crate::models::record::{EXCERPT_LENGTH, EXCERPT_START};
use crate::models::{Behaviour, RunResult, TracePoint};

/// The most cells of the lamp-light background along the arena's longer side: the grid is
/// 4 cm cells up to a 512 cm side, coarser beyond, so a plot's size does not grow with the
/// arena.
pub const MAX_CELLS: usize = 128;

/// The part of a trace to draw: five minutes from 5.5 min (the paper's excerpt), or the
/// last five minutes of a shorter run.
pub fn excerpt(trace: &[TracePoint]) -> (f64, f64) {
    let end = trace.last().map_or(0.0, |p| p.t);
    let start = clip(end - EXCERPT_LENGTH, 0.0, EXCERPT_START);
    (start, (start + EXCERPT_LENGTH).min(end))
}

fn arena_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    config: &Config,
    label: &str,
    run: &RunResult,
    light: &dyn Fn(f64, f64) -> Light,
) -> Result<(), SimError> {
    let world = World::new(config);
    let (w, h) = (bound(config.arena.width), bound(config.arena.height));
    let (t0, t1) = excerpt(&run.trace);
    let caption = format!(
        "{label}: {:.1}–{:.1} min of a run that ended at {:.1} min",
        t0 / 60.0,
        t1 / 60.0,
        run.seconds / 60.0
    );
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (FAMILY, 15))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(48)
        .build_cartesian_2d(0.0..w, 0.0..h)
        .map_err(err("trace"))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .label_style((FAMILY, 11))
        .x_desc("x (cm)")
        .y_desc("y (cm)")
        .axis_desc_style((FAMILY, 12))
        .draw()
        .map_err(err("trace"))?;
    // Lamp light as a tinted background, 4 cm cells (coarser in a large arena).
    let cell = (w.max(h) / MAX_CELLS as f64).max(4.0);
    let (nx, ny) = ((w / cell).ceil() as usize, (h / cell).ceil() as usize);
    let mut cells = Vec::with_capacity(nx * ny);
    for i in 0..nx {
        for j in 0..ny {
            let (x, y) = (i as f64 * cell, j as f64 * cell);
            let rgb = world.display(&light(x + cell / 2.0, y + cell / 2.0));
            let f = |v: f64| (v / 160.0).clamp(0.0, 1.0);
            let (r, g, b) = (f(rgb[0]), f(rgb[1]), f(rgb[2]));
            let c = RGBColor(
                (255.0 * (1.0 - 0.55 * (g + b))).clamp(0.0, 255.0) as u8,
                (255.0 * (1.0 - 0.55 * (r + b))).clamp(0.0, 255.0) as u8,
                (255.0 * (1.0 - 0.55 * (r + g))).clamp(0.0, 255.0) as u8,
            );
            cells.push(Rectangle::new(
                [(x, y), ((x + cell).min(w), (y + cell).min(h))],
                c.filled(),
            ));
        }
    }
    chart.draw_series(cells).map_err(err("trace"))?;
    // Zone edges.
    for (i, (need, zone)) in config.needs.iter().zip(world.zones()).enumerate() {
        // A zone tied to a lamp (which events may move) has no fixed edge to draw.
        if world.zone_is_lamp(i) {
            continue;
        }
        let mut pts = Vec::new();
        for i in 0..=nx * 2 {
            for j in 0..=ny * 2 {
                let (x, y) = (i as f64 * cell / 2.0, j as f64 * cell / 2.0);
                let inside = World::in_zone(zone, &light(x, y));
                let right = World::in_zone(zone, &light(x + cell / 2.0, y));
                let up = World::in_zone(zone, &light(x, y + cell / 2.0));
                if inside != right || inside != up {
                    pts.push((x, y));
                }
            }
        }
        let colour = named_colour(config, &need.zone_channel);
        chart
            .draw_series(
                pts.into_iter()
                    .map(|p| Circle::new(p, 1, colour.mix(0.6).filled())),
            )
            .map_err(err("trace"))?;
    }
    // Path segments coloured by behaviour.
    let pts: Vec<&TracePoint> = run
        .trace
        .iter()
        .filter(|p| p.t >= t0 && p.t <= t1)
        .collect();
    for pair in pts.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let colour = behaviour_colour(config, a.behaviour);
        let style = if a.behaviour == Behaviour::Wander {
            colour.stroke_width(1)
        } else {
            colour.stroke_width(2)
        };
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![
                    (clip(a.x, 0.0, w), clip(a.y, 0.0, h)),
                    (clip(b.x, 0.0, w), clip(b.y, 0.0, h)),
                ],
                style,
            )))
            .map_err(err("trace"))?;
    }
    // Dwell points, start and end.
    chart
        .draw_series(
            pts.iter()
                .filter(|p| p.behaviour == Behaviour::Dwell)
                .map(|p| {
                    Circle::new(
                        (clip(p.x, 0.0, w), clip(p.y, 0.0, h)),
                        4,
                        BLACK.stroke_width(1),
                    )
                }),
        )
        .map_err(err("trace"))?;
    if let (Some(s), Some(e)) = (pts.first(), pts.last()) {
        let (s, e) = (
            (clip(s.x, 0.0, w), clip(s.y, 0.0, h)),
            (clip(e.x, 0.0, w), clip(e.y, 0.0, h)),
        );
        chart
            .draw_series([
                Circle::new(s, 6, start_colour(config).filled()),
                Circle::new(e, 6, WHITE.filled()),
            ])
            .map_err(err("trace"))?;
        chart
            .draw_series(std::iter::once(Circle::new(e, 6, BLACK.stroke_width(1))))
            .map_err(err("trace"))?;
    }
    // A lamp beyond the walls is drawn on them, towards where it stands.
    for lamp in &config.lamps {
        chart
            .draw_series(std::iter::once(TriangleMarker::new(
                (
                    clip(lamp.position[0], 0.0, w),
                    clip(lamp.position[1], 0.0, h),
                ),
                8,
                named_colour(config, &lamp.channel).filled(),
            )))
            .map_err(err("trace"))?;
    }
    Ok(())
}

/// The robot's path over the arena, one panel per recorded run, coloured by behaviour.
///
/// # Errors
/// Drawing errors.
pub fn trace(
    title: &str,
    config: &Config,
    runs: &[(String, &RunResult)],
) -> Result<String, SimError> {
    let world = World::new(config);
    trace_in(title, config, runs, &|x, y| world.light(x, y))
}

/// [`trace`] over the light as the robot senses it, `light(x, y)` per channel at the arena
/// point (x, y) (cm from the bottom-left corner): the background and the zone edges follow it
/// (the published model's sensing shrinks the zones).
///
/// # Errors
/// Drawing errors.
pub fn trace_in(
    title: &str,
    config: &Config,
    runs: &[(String, &RunResult)],
    light: &dyn Fn(f64, f64) -> Light,
) -> Result<String, SimError> {
    register();
    let panel_h = 330;
    let height = 40 + 24 + panel_h * runs.len().max(1) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err("trace"))?;
        let (top, rest) = root.split_vertically(40);
        top.draw_text(title, &(FAMILY, 18).into_font().color(&BLACK), (12, 10))
            .map_err(err("trace"))?;
        let (leg, body) = rest.split_vertically(24);
        legend(&leg, &trace_legend(config))?;
        let panels = body.split_evenly((runs.len().max(1), 1));
        for (area, (label, run)) in panels.iter().zip(runs) {
            arena_panel(area, config, label, run, light)?;
        }
        root.present().map_err(err("trace"))?;
    }
    Ok(svg)
}

/// The start marker's colour: green, or magenta where a channel is green (its seek colour).
fn start_colour(config: &Config) -> RGBColor {
    if config.channel("green").is_some() && !config.is_paper_shape() {
        RGBColor(200, 0, 160)
    } else {
        RGBColor(20, 170, 60)
    }
}

/// The trace plot's legend: seek (and, for needs to avoid, flee) the colour of each need's
/// zone, in need order without repeats, then wander, dwell and start.
/// The paper's two-need setups keep their fixed legend (seek red, seek blue, flee red).
fn trace_legend(config: &Config) -> Vec<(String, RGBColor)> {
    let mut items: Vec<(String, RGBColor)> = Vec::new();
    if config.is_paper_shape() {
        items = vec![
            ("seek red".into(), DARK_RED),
            ("seek blue".into(), DARK_BLUE),
            ("flee red".into(), RGBColor(230, 140, 0)),
        ];
    } else {
        let mut behaviours = Vec::new();
        for n in &config.needs {
            let c = config.channel(&n.zone_channel).unwrap_or_default();
            behaviours.push(Behaviour::Seek(c));
            if n.polarity == crate::config::Polarity::Avoid {
                behaviours.push(Behaviour::Flee(c));
            }
        }
        for b in behaviours {
            let label = b.label(&config.channels);
            if !items.iter().any(|(l, _)| *l == label) {
                items.push((label, behaviour_colour(config, b)));
            }
        }
    }
    items.extend([
        ("wander".into(), GREY),
        ("dwell (circles)".into(), BLACK),
        ("start".into(), start_colour(config)),
    ]);
    items
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::Arm;
    use crate::models::intended::run_arm;

    #[test]
    fn a_huge_arena_draws_a_bounded_grid() {
        let mut c = Config::conflict();
        c.arena.width = 2e4;
        c.arena.height = 2e3;
        c.timing.cap = 30.0;
        let world = World::new(&c);
        let run = run_arm(&c, &world, Arm::Threshold, 1, true).unwrap();
        let svg = trace("huge", &c, &[("run".into(), &run)]).unwrap();
        let cells = svg.matches("<rect").count();
        assert!(cells <= MAX_CELLS * MAX_CELLS + 100, "{cells} cells");
        assert!(svg.len() < 3_000_000, "{} bytes", svg.len());
        // The reference arena keeps its 4 cm cells: 56 × 27.
        let c = Config::conflict();
        let world = World::new(&c);
        let mut short = c.clone();
        short.timing.cap = 30.0;
        let run = run_arm(&short, &world, Arm::Threshold, 1, true).unwrap();
        let svg = trace("reference", &c, &[("run".into(), &run)]).unwrap();
        let cells = svg.matches("<rect").count();
        assert!((56 * 27..56 * 27 + 100).contains(&cells), "{cells} cells");
    }
}
