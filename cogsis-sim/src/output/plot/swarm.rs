//! The `sharing` experiment's plots: every robot's path over the arena, and the share of
//! robots knowing each association over time.

use plotters::prelude::*;

use super::{DARK_BLUE, FAMILY, bound, clip, err, register};
use crate::config::Config;
use crate::error::SimError;

/// A distinct colour for robot `i` (a fixed palette of 16, repeated).
fn robot_colour(i: usize) -> RGBColor {
    const P: [RGBColor; 16] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
        RGBColor(0, 0, 128),
        RGBColor(128, 0, 0),
        RGBColor(0, 128, 0),
        RGBColor(128, 128, 0),
        RGBColor(0, 128, 128),
        RGBColor(64, 64, 64),
    ];
    P[i % P.len()]
}

/// Every robot's path (one colour each) over the arena with its lamps; a robot's start is
/// a ring, its end a dot.
///
/// # Errors
/// Drawing errors.
pub fn paths(title: &str, config: &Config, paths: &[Vec<(f64, f64)>]) -> Result<String, SimError> {
    register();
    let (w, h) = (config.arena.width, config.arena.height);
    let width = 760u32;
    let height = 60 + ((f64::from(width - 60) * bound(h) / bound(w)).clamp(100.0, 900.0) as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err("paths"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FAMILY, 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..bound(w), 0.0..bound(h))
            .map_err(err("paths"))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (cm)")
            .y_desc("y (cm)")
            .label_style((FAMILY, 11))
            .draw()
            .map_err(err("paths"))?;
        for (i, l) in config.lamps.iter().enumerate() {
            let c = config
                .lamp_channel(i)
                .map_or(RGBColor(120, 120, 120), |ch| {
                    super::channel_colour(config, ch)
                });
            let at = (clip(l.position[0], 0.0, w), clip(l.position[1], 0.0, h));
            chart
                .draw_series([Circle::new(at, 8, c.filled())])
                .map_err(err("paths"))?;
        }
        for (i, p) in paths.iter().enumerate() {
            let c = robot_colour(i);
            let pts: Vec<(f64, f64)> = p
                .iter()
                .map(|&(x, y)| (clip(x, 0.0, w), clip(y, 0.0, h)))
                .collect();
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(1)))
                .map_err(err("paths"))?;
            if let (Some(&s), Some(&e)) = (pts.first(), pts.last()) {
                chart
                    .draw_series([
                        Circle::new(s, 4, c.stroke_width(2)),
                        Circle::new(e, 3, c.filled()),
                    ])
                    .map_err(err("paths"))?;
            }
        }
        root.present().map_err(err("paths"))?;
    }
    Ok(svg)
}

/// The share of robots knowing each association over time: one line per association and
/// condition (solid: sharing, dashed: not), in the colour of the association's channel
/// (`labels` read `need→channel`).
///
/// # Errors
/// Drawing errors.
pub fn knowledge(
    title: &str,
    config: &Config,
    labels: &[String],
    times: &[f64],
    conditions: &[(&str, &[Vec<f64>])],
) -> Result<String, SimError> {
    register();
    let t_max = bound(times.last().copied().unwrap_or(1.0) / 60.0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(err("knowledge"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FAMILY, 16))
            .margin(12)
            .x_label_area_size(34)
            .y_label_area_size(46)
            .build_cartesian_2d(0.0..t_max, 0.0..1.0)
            .map_err(err("knowledge"))?;
        chart
            .configure_mesh()
            .x_desc("simulated minutes")
            .y_desc("share of robots knowing")
            .label_style((FAMILY, 11))
            .draw()
            .map_err(err("knowledge"))?;
        for (k, (name, rows)) in conditions.iter().enumerate() {
            for (a, label) in labels.iter().enumerate() {
                let c = label
                    .rsplit_once('→')
                    .map_or(DARK_BLUE, |(_, ch)| super::named_colour(config, ch));
                let pts: Vec<(f64, f64)> = times
                    .iter()
                    .zip(rows.iter())
                    .map(|(&t, r)| {
                        (
                            clip(t / 60.0, 0.0, t_max),
                            clip(r.get(a).copied().unwrap_or(0.0), 0.0, 1.0),
                        )
                    })
                    .collect();
                let style = c.stroke_width(if k == 0 { 1 } else { 2 });
                let legend = format!("{label}, {name}");
                if k == 0 {
                    chart
                        .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                        .map_err(err("knowledge"))?
                        .label(legend)
                        .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
                } else {
                    chart
                        .draw_series(LineSeries::new(pts, style))
                        .map_err(err("knowledge"))?
                        .label(legend)
                        .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
                }
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FAMILY, 11))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err("knowledge"))?;
        root.present().map_err(err("knowledge"))?;
    }
    Ok(svg)
}
