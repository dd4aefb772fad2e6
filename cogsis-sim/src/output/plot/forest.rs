//! The ablation's forest plot: a chart of its own, one row of A per mechanism switched off
//! rather than one box per arm.

use plotters::prelude::*;

use super::{DARK_BLUE, FAMILY, GREY, err, register};
use crate::error::SimError;
use crate::experiments::ablation::AblationRow;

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
