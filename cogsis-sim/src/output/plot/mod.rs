//! SVG plots of an experiment (plotters' SVG backend; text laid out with the embedded DejaVu
//! Sans, see `assets/LICENSE-DejaVu.txt`).
//!
//! - [`boxplot`]: survival per arm, as the paper's figures;
//! - [`trace`]: the robot's path over the arena and its lamps, coloured by behaviour;
//! - [`timeline`]: the internal variables (top) and the decisions (bottom) over time;
//! - [`forest`]: the ablation's A per row with its 95% interval;
//! - [`sweep::heatmap`], [`sweep::line`]: a sweep's A over its varied fields.

pub mod swarm;
pub mod sweep;

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::config::{Channel, Config, Light};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::ablation::AblationRow;
use crate::models::intended::world::World;
use crate::models::intended::world::display_weights;
use crate::models::record::{EXCERPT_LENGTH, EXCERPT_START};
use crate::models::{Behaviour, RunResult, TracePoint};

static FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

const FAMILY: &str = "sans-serif";

fn register() {
    REGISTER.call_once(|| {
        // The embedded font is valid; a failure would only leave text unmeasured.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

fn err<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> SimError + '_ {
    move |e| SimError::new(SimErrorKind::Io, format!("cannot draw {what}: {e}"))
}

const DARK_RED: RGBColor = RGBColor(200, 30, 30);
const DARK_BLUE: RGBColor = RGBColor(30, 70, 200);
const GREY: RGBColor = RGBColor(120, 120, 120);

/// The most cells of the lamp-light background along the arena's longer side: the grid is
/// 4 cm cells up to a 512 cm side, coarser beyond, so a plot's size does not grow with the
/// arena.
pub const MAX_CELLS: usize = 128;

/// `v` clamped into `[lo, hi]` (NaN to `lo`): whatever reaches a chart lies within its
/// ranges, so that no pixel coordinate overflows.
fn clip(v: f64, lo: f64, hi: f64) -> f64 {
    if v.is_nan() { lo } else { v.clamp(lo, hi) }
}

/// A chart's upper bound: `v` if finite and positive, else 1.
fn bound(v: f64) -> f64 {
    if v.is_finite() && v > 0.0 { v } else { 1.0 }
}

/// The colour channel `c` of `config` is drawn in: red, green and blue as themselves, any
/// other channel in its display colour ([`display_weights`]).
pub(crate) fn channel_colour(config: &Config, c: Channel) -> RGBColor {
    match config.channel_name(c) {
        "red" => DARK_RED,
        "green" => RGBColor(30, 150, 50),
        "blue" => DARK_BLUE,
        name => {
            let [r, g, b] = display_weights(name, c.index()).map(|w| (w * 220.0) as u8);
            RGBColor(r, g, b)
        }
    }
}

/// The colour of the channel named `name` ([`channel_colour`]).
pub(crate) fn named_colour(config: &Config, name: &str) -> RGBColor {
    channel_colour(config, config.channel(name).unwrap_or_default())
}

/// Box plots of survival minutes per arm with the replicates as dots.
///
/// # Errors
/// Drawing errors (not expected for a string backend).
pub fn boxplot(
    title: &str,
    subtitle: &str,
    arms: &[(&str, &[f64])],
    cap_minutes: f64,
) -> Result<String, SimError> {
    boxplot_inner(
        title,
        subtitle,
        arms,
        cap_minutes * 1.05,
        "survival (simulated minutes)",
        "decision maker",
        &[cap_minutes],
        BOXPLOT_WIDTH,
    )
}

/// [`boxplot`] `width` px wide (for more or longer labels than 560 px hold), the x axis
/// named "arm, memory" (relocation).
///
/// # Errors
/// Drawing errors.
pub fn boxplot_wide(
    title: &str,
    subtitle: &str,
    arms: &[(&str, &[f64])],
    cap_minutes: f64,
    width: u32,
) -> Result<String, SimError> {
    boxplot_inner(
        title,
        subtitle,
        arms,
        cap_minutes * 1.05,
        "survival (simulated minutes)",
        "arm, memory",
        &[cap_minutes],
        width,
    )
}

/// A forest plot of the ablation: one row per mechanism switched off, A as a dot with its
/// 95 % interval as a bar, 0.5 (no difference) dashed.
///
/// # Errors
/// Drawing errors.
pub fn forest(title: &str, subtitle: &str, rows: &[AblationRow]) -> Result<String, SimError> {
    register();
    let mut svg = String::new();
    {
        let height = 110 + 26 * rows.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut svg, (720, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err("forest plot"))?;
        let (top, body) = root.split_vertically(46);
        top.draw_text(title, &(FAMILY, 17).into_font().color(&BLACK), (14, 6))
            .map_err(err("forest plot"))?;
        top.draw_text(subtitle, &(FAMILY, 11).into_font().color(&GREY), (14, 28))
            .map_err(err("forest plot"))?;
        let n = rows.len().max(1);
        let names: Vec<String> = rows.iter().map(|r| r.mechanism.clone()).collect();
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(170)
            .build_cartesian_2d(0.0..1.0, -0.5..n as f64 - 0.5)
            .map_err(err("forest plot"))?;
        // Row 0 at the top.
        let label = |y: &f64| {
            let i = y.round();
            if (y - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < n {
                let name = names.get(n - 1 - i as usize).cloned().unwrap_or_default();
                match name.as_str() {
                    "none" => "none (as published)".into(),
                    "all" => "all (every switch off)".into(),
                    _ => format!("{name} off"),
                }
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_labels(n * 2 + 1)
            .y_label_formatter(&label)
            .x_desc("Vargha–Delaney A (CDM vs threshold)")
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 13))
            .draw()
            .map_err(err("forest plot"))?;
        chart
            .draw_series(DashedLineSeries::new(
                [(0.5, -0.5), (0.5, n as f64 - 0.5)],
                5,
                4,
                GREY.stroke_width(1),
            ))
            .map_err(err("forest plot"))?;
        let clamp = |v: f64| {
            if v.is_finite() {
                v.clamp(0.0, 1.0)
            } else {
                0.5
            }
        };
        for (k, r) in rows.iter().enumerate() {
            let y = (n - 1 - k) as f64;
            let excludes = r.a_lo > 0.5 || r.a_hi < 0.5;
            let colour = if excludes { DARK_BLUE } else { GREY };
            chart
                .draw_series([PathElement::new(
                    vec![(clamp(r.a_lo), y), (clamp(r.a_hi), y)],
                    colour.stroke_width(2),
                )])
                .map_err(err("forest plot"))?;
            chart
                .draw_series([Circle::new((clamp(r.a), y), 5, colour.filled())])
                .map_err(err("forest plot"))?;
        }
        root.present().map_err(err("forest plot"))?;
    }
    Ok(svg)
}

/// Box plots of traversal seconds per target, with the paper's 45 s (upper quartile in the
/// lab) and 54 s (the threshold's budget) as reference lines.
///
/// # Errors
/// Drawing errors.
pub fn boxplot_seconds(
    title: &str,
    subtitle: &str,
    arms: &[(&str, &[f64])],
    max_seconds: f64,
) -> Result<String, SimError> {
    boxplot_inner(
        title,
        subtitle,
        arms,
        max_seconds.max(60.0) * 1.05,
        "time to reach the lamp (simulated seconds)",
        "target",
        &[45.0, 54.0],
        BOXPLOT_WIDTH,
    )
}

/// Tukey box statistics as R's `boxplot` draws them: quartiles (type 7), whiskers to the
/// most extreme values within 1.5 IQR of the box, the values beyond as outliers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxStats {
    /// Lower quartile, median, upper quartile.
    pub quartiles: [f64; 3],
    /// Lower and upper whisker ends.
    pub whiskers: [f64; 2],
}

impl BoxStats {
    /// The statistics of `data` (`None` when empty).
    pub fn new(data: &[f64]) -> Option<Self> {
        if data.is_empty() {
            return None;
        }
        let q = crate::stats::quartiles(data);
        let iqr = q[2] - q[0];
        let (lo_fence, hi_fence) = (q[0] - 1.5 * iqr, q[2] + 1.5 * iqr);
        let lo = data
            .iter()
            .copied()
            .filter(|&v| v >= lo_fence)
            .fold(f64::INFINITY, f64::min);
        let hi = data
            .iter()
            .copied()
            .filter(|&v| v <= hi_fence)
            .fold(f64::NEG_INFINITY, f64::max);
        Some(BoxStats {
            quartiles: q,
            whiskers: [lo.min(q[0]), hi.max(q[2])],
        })
    }
}

/// The box plots' width, px, unless wider is asked for ([`boxplot_wide`]).
const BOXPLOT_WIDTH: u32 = 560;

#[allow(clippy::too_many_arguments)]
fn boxplot_inner(
    title: &str,
    subtitle: &str,
    arms: &[(&str, &[f64])],
    ymax: f64,
    y_desc: &str,
    x_desc: &str,
    lines: &[f64],
    width: u32,
) -> Result<String, SimError> {
    register();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, 460)).into_drawing_area();
        root.fill(&WHITE).map_err(err("boxplot"))?;
        let (top, body) = root.split_vertically(46);
        top.draw_text(title, &(FAMILY, 19).into_font().color(&BLACK), (14, 6))
            .map_err(err("boxplot"))?;
        top.draw_text(subtitle, &(FAMILY, 12).into_font().color(&GREY), (14, 28))
            .map_err(err("boxplot"))?;
        let n = arms.len().max(1);
        let ymax = if ymax.is_finite() { ymax.max(1.0) } else { 1.0 };
        let names: Vec<String> = arms.iter().map(|a| a.0.to_string()).collect();
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(-0.5..n as f64 - 0.5, 0.0..ymax)
            .map_err(err("boxplot"))?;
        let label = |x: &f64| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                names.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n * 2 + 1)
            .x_label_formatter(&label)
            .y_desc(y_desc)
            .x_desc(x_desc)
            .label_style((FAMILY, 14))
            .axis_desc_style((FAMILY, 14))
            .draw()
            .map_err(err("boxplot"))?;
        for &level in lines.iter().filter(|l| (0.0..=ymax).contains(*l)) {
            chart
                .draw_series(DashedLineSeries::new(
                    [(-0.5, level), (n as f64 - 0.5, level)],
                    5,
                    4,
                    GREY.stroke_width(1),
                ))
                .map_err(err("boxplot"))?;
        }
        for (i, (_, data)) in arms.iter().enumerate() {
            let Some(b) = BoxStats::new(data) else {
                continue;
            };
            // The paper's two arms blue and red, the others a colour each (a sixth box,
            // relocation's, grey-blue).
            let colour = [
                DARK_BLUE,
                DARK_RED,
                RGBColor(0, 140, 110),
                RGBColor(150, 100, 0),
                RGBColor(130, 50, 160),
                RGBColor(70, 110, 130),
            ][i % 6];
            let x = i as f64;
            let (w, cap) = (0.28, 0.12);
            let [q1, med, q3] = b.quartiles.map(|v| clip(v, 0.0, ymax));
            let [lo, hi] = b.whiskers.map(|v| clip(v, 0.0, ymax));
            // Replicates as faint dots, spread deterministically across the box.
            chart
                .draw_series(data.iter().enumerate().map(|(k, &v)| {
                    let jitter = (((k as f64 * 0.618_034) % 1.0) - 0.5) * 1.6 * w;
                    Circle::new(
                        (x + jitter, clip(v, 0.0, ymax)),
                        2,
                        colour.mix(0.4).filled(),
                    )
                }))
                .map_err(err("boxplot"))?;
            chart
                .draw_series([
                    Rectangle::new([(x - w, q1), (x + w, q3)], colour.stroke_width(2)),
                    Rectangle::new([(x - w, q1), (x + w, q3)], colour.mix(0.08).filled()),
                ])
                .map_err(err("boxplot"))?;
            chart
                .draw_series([
                    PathElement::new(vec![(x - w, med), (x + w, med)], colour.stroke_width(4)),
                    PathElement::new(vec![(x, q3), (x, hi)], colour.stroke_width(2)),
                    PathElement::new(vec![(x, q1), (x, lo)], colour.stroke_width(2)),
                    PathElement::new(vec![(x - cap, hi), (x + cap, hi)], colour.stroke_width(2)),
                    PathElement::new(vec![(x - cap, lo), (x + cap, lo)], colour.stroke_width(2)),
                ])
                .map_err(err("boxplot"))?;
            // Outliers, R style.
            chart
                .draw_series(
                    data.iter()
                        .map(|&v| clip(v, 0.0, ymax))
                        .filter(|&v| v < lo || v > hi)
                        .map(|v| Circle::new((x, v), 4, colour.stroke_width(1))),
                )
                .map_err(err("boxplot"))?;
        }
        root.present().map_err(err("boxplot"))?;
    }
    Ok(svg)
}

/// The part of a trace to draw: five minutes from 5.5 min (the paper's excerpt), or the
/// last five minutes of a shorter run.
pub fn excerpt(trace: &[TracePoint]) -> (f64, f64) {
    let end = trace.last().map_or(0.0, |p| p.t);
    let start = clip(end - EXCERPT_LENGTH, 0.0, EXCERPT_START);
    (start, (start + EXCERPT_LENGTH).min(end))
}

pub(crate) fn behaviour_colour(config: &Config, b: Behaviour) -> RGBColor {
    match b {
        Behaviour::Seek(c) => channel_colour(config, c),
        Behaviour::Flee(c) => match config.channel_name(c) {
            "red" => RGBColor(230, 140, 0),
            "green" => RGBColor(120, 200, 120),
            "blue" => RGBColor(120, 180, 255),
            _ => {
                let RGBColor(r, g, b) = channel_colour(config, c);
                let lighter = |v: u8| v / 2 + 120;
                RGBColor(lighter(r), lighter(g), lighter(b))
            }
        },
        Behaviour::Wander => GREY,
        Behaviour::Dwell => BLACK,
    }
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

fn legend(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    items: &[(String, RGBColor)],
) -> Result<(), SimError> {
    let mut x = 12;
    for (label, colour) in items {
        area.draw(&Rectangle::new([(x, 8), (x + 22, 12)], colour.filled()))
            .map_err(err("legend"))?;
        area.draw_text(label, &(FAMILY, 12).into_font().color(&BLACK), (x + 27, 3))
            .map_err(err("legend"))?;
        x += 36 + 7 * label.len() as i32;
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

/// Each need's colour in the timeline (and the replay page): its zone's channel, except that
/// temperature is red and charge blue (in the conflict setup both live under red).
pub(crate) fn need_colours(config: &Config) -> Vec<RGBColor> {
    config
        .needs
        .iter()
        .map(|n| match n.name.as_str() {
            "temperature" => DARK_RED,
            "charge" => DARK_BLUE,
            _ => named_colour(config, &n.zone_channel),
        })
        .collect()
}

/// Internal variables (top) and active needs (bottom) over time, one pair of panels per run.
///
/// # Errors
/// Drawing errors.
pub fn timeline(
    title: &str,
    config: &Config,
    runs: &[(String, &RunResult)],
) -> Result<String, SimError> {
    register();
    let block = 300;
    let height = 40 + 24 + block * runs.len().max(1) as u32;
    let mut svg = String::new();
    let colours = need_colours(config);
    {
        let root = SVGBackend::with_string(&mut svg, (760, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err("timeline"))?;
        let (top, rest) = root.split_vertically(40);
        top.draw_text(title, &(FAMILY, 18).into_font().color(&BLACK), (12, 10))
            .map_err(err("timeline"))?;
        let (leg, body) = rest.split_vertically(24);
        let items: Vec<(String, RGBColor)> = config
            .needs
            .iter()
            .zip(&colours)
            .map(|(n, &c)| (n.name.clone(), c))
            .collect();
        legend(&leg, &items)?;
        let blocks = body.split_evenly((runs.len().max(1), 1));
        for (area, (label, run)) in blocks.iter().zip(runs) {
            let (upper, lower) = area.split_vertically(block * 2 / 3);
            let t_end = bound(run.seconds / 60.0).max(0.1);
            let vmax = bound(
                config
                    .needs
                    .iter()
                    .map(|n| f64::from(n.fail.map_or(n.max, |f| f.value.max(n.start))))
                    .fold(1.0f64, f64::max)
                    * 1.05,
            );
            let mut chart = ChartBuilder::on(&upper)
                .caption(
                    format!("{label}: internal sensors (run ended at {t_end:.1} min)"),
                    (FAMILY, 14),
                )
                .margin(8)
                .x_label_area_size(20)
                .y_label_area_size(80)
                .build_cartesian_2d(0.0..t_end, 0.0..vmax)
                .map_err(err("timeline"))?;
            chart
                .configure_mesh()
                .label_style((FAMILY, 11))
                .y_desc("value")
                .axis_desc_style((FAMILY, 12))
                .draw()
                .map_err(err("timeline"))?;
            for (i, &c) in colours.iter().enumerate() {
                chart
                    .draw_series(LineSeries::new(
                        run.timeline.iter().filter_map(|p| {
                            p.values
                                .get(i)
                                .map(|&v| (clip(p.t / 60.0, 0.0, t_end), clip(v, 0.0, vmax)))
                        }),
                        c.stroke_width(2),
                    ))
                    .map_err(err("timeline"))?;
                // Fail point and control threshold, dashed.
                let need = config.needs.get(i);
                for (level, alpha) in [
                    (need.and_then(|n| n.fail.map(|f| f64::from(f.value))), 0.9),
                    (need.and_then(|n| n.control_threshold.map(f64::from)), 0.4),
                ] {
                    // A level outside the chart is not drawn.
                    if let Some(level) = level.filter(|l| (0.0..=vmax).contains(l)) {
                        chart
                            .draw_series(DashedLineSeries::new(
                                [(0.0, level), (t_end, level)],
                                4,
                                4,
                                c.mix(alpha).stroke_width(1),
                            ))
                            .map_err(err("timeline"))?;
                    }
                }
            }
            let n = config.needs.len();
            let row_label = |y: &f64| {
                let row = y - 0.5;
                if (row - row.round()).abs() < 1e-6 && row >= 0.0 {
                    config
                        .needs
                        .get(row.round() as usize)
                        .map(|n| n.name.clone())
                        .unwrap_or_default()
                } else {
                    String::new()
                }
            };
            let mut chart = ChartBuilder::on(&lower)
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(80)
                .build_cartesian_2d(0.0..t_end, 0.0..n as f64)
                .map_err(err("timeline"))?;
            chart
                .configure_mesh()
                .disable_mesh()
                .label_style((FAMILY, 11))
                .x_desc("time (simulated minutes)")
                .y_desc("active")
                .y_labels(2 * n + 1)
                .y_label_formatter(&row_label)
                .axis_desc_style((FAMILY, 12))
                .draw()
                .map_err(err("timeline"))?;
            for (i, &c) in colours.iter().enumerate() {
                let bit = u32::try_from(i)
                    .ok()
                    .and_then(|i| 1u32.checked_shl(i))
                    .unwrap_or(0);
                // Merge consecutive active points into bands. A point stands for the time
                // up to the next one (one tick, or more where a long run's record is
                // thinned); the last for as long as the one before it.
                let trace = &run.trace;
                let span = |k: usize| {
                    let gap = |a: usize, b: usize| trace[b].t - trace[a].t;
                    if k + 1 < trace.len() {
                        gap(k, k + 1)
                    } else if k > 0 {
                        gap(k - 1, k)
                    } else {
                        config.timing.tick()
                    }
                };
                let mut bands: Vec<(f64, f64)> = Vec::new();
                for (k, p) in trace.iter().enumerate() {
                    if p.active & bit == 0 {
                        continue;
                    }
                    let (t, s) = (p.t / 60.0, span(k) / 60.0);
                    match bands.last_mut() {
                        Some(b) if t - b.1 < s * 1.5 => b.1 = t + s,
                        _ => bands.push((t, t + s)),
                    }
                }
                let bands: Vec<(f64, f64)> = bands
                    .into_iter()
                    .map(|(a, b)| (clip(a, 0.0, t_end), clip(b, 0.0, t_end)))
                    .collect();
                chart
                    .draw_series(bands.into_iter().map(|(a, b)| {
                        Rectangle::new([(a, i as f64 + 0.1), (b, i as f64 + 0.9)], c.filled())
                    }))
                    .map_err(err("timeline"))?;
            }
        }
        root.present().map_err(err("timeline"))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::intended::run_arm;
    use crate::models::{Arm, TimelinePoint};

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

    /// Extreme values (not in a validated configuration) reach the plots clamped: no
    /// overflow inside plotters in a debug build.
    #[test]
    fn extreme_lamps_and_levels_do_not_overflow() {
        for big in [1e308, -1e308, 1e30, -1e30] {
            let mut c = Config::homeostasis();
            c.lamps[0].position = [big, -big];
            c.lamps[1].peak = big;
            c.needs[0].fail = Some(cogsis_sensors::FailPoint {
                value: big as f32,
                direction: cogsis_sensors::FailDirection::AtOrAbove,
            });
            c.needs[1].control_threshold = Some(big as f32);
            c.needs[0].max = (big as f32).abs();
            let mut run = RunResult::empty();
            run.seconds = 90.0;
            run.trace = (0..200)
                .map(|k| TracePoint {
                    t: f64::from(k) * 0.45,
                    x: if k == 7 { big } else { 100.0 },
                    y: 50.0,
                    behaviour: Behaviour::Seek(Channel::RED),
                    active: 1,
                })
                .collect();
            run.timeline = (0..40)
                .map(|k| TimelinePoint {
                    t: f64::from(k) * 2.25,
                    values: vec![big, -big],
                    active: 1,
                })
                .collect();
            let runs = [("run".to_string(), &run)];
            trace("extreme", &c, &runs).unwrap();
            timeline("extreme", &c, &runs).unwrap();
            boxplot("extreme", "", &[("a", &[big, 1.0, -big])], 29.0).unwrap();
            boxplot_seconds("extreme", "", &[("a", &[big, f64::NAN])], big).unwrap();
        }
    }

    #[test]
    fn thinned_records_draw_bands_over_their_spans() {
        // Points 10 ticks apart (a thinned record), all active: one band, not 20.
        let c = Config::conflict();
        let mut run = RunResult::empty();
        run.seconds = 90.0;
        run.trace = (0..20)
            .map(|k| TracePoint {
                t: f64::from(k) * 4.5,
                x: 100.0,
                y: 50.0,
                behaviour: Behaviour::Wander,
                active: 2,
            })
            .collect();
        let svg = timeline("bands", &c, &[("run".to_string(), &run)]).unwrap();
        let blue = format!(
            "fill=\"#{:02X}{:02X}{:02X}\"",
            DARK_BLUE.0, DARK_BLUE.1, DARK_BLUE.2
        );
        assert_eq!(svg.matches(&blue).count(), 1 + 1, "{svg}");
    }
}
