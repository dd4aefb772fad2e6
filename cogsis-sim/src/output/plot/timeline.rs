//! The timeline plot: each run's internal variables over time, above the needs it had active.

use plotters::prelude::*;

use super::{FAMILY, bound, clip, err, legend, need_colours, register};
use crate::config::Config;
use crate::error::SimError;
use crate::models::RunResult;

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
    use crate::models::{Behaviour, TracePoint};
    use crate::output::plot::DARK_BLUE;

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
