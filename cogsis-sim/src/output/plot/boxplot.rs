//! Box plots: survival minutes per arm ([`boxplot`], [`boxplot_wide`]) and traversal seconds
//! per target ([`boxplot_seconds`]), all drawn by one `boxplot_inner` with R's box statistics
//! ([`BoxStats`]), so that every experiment's boxes read the same way.

use plotters::prelude::*;

use super::{DARK_BLUE, DARK_RED, FAMILY, GREY, clip, err, register};
use crate::error::SimError;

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
