//! The plots of a sweep: a heatmap of A over two varied fields, a line of A over one.
//!
//! A cell whose 95 % interval of A excludes 0.5 is marked: framed in black with a `*` after
//! its A in the heatmap, a filled dot on the line (a hollow dot where the interval holds
//! 0.5). Blue means the CDM arm survives longer (A > 0.5), red the threshold arm.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{DARK_BLUE, DARK_RED, FAMILY, GREY, err, register};
use crate::error::SimError;

/// A with its 95 % interval, one per cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Vargha–Delaney A.
    pub a: f64,
    /// Lower end of the interval.
    pub lo: f64,
    /// Upper end of the interval.
    pub hi: f64,
}

impl Estimate {
    /// Whether the interval excludes 0.5 (no difference).
    pub fn excludes_half(&self) -> bool {
        self.lo > 0.5 || self.hi < 0.5
    }
}

/// `v` in [0, 1] (NaN: 0.5).
fn unit(v: f64) -> f64 {
    if v.is_nan() { 0.5 } else { v.clamp(0.0, 1.0) }
}

/// The colour of A: white at 0.5, blue towards 1 (CDM better), red towards 0.
fn colour_of(a: f64) -> RGBColor {
    let t = (unit(a) - 0.5) * 2.0;
    let end = if t >= 0.0 { DARK_BLUE } else { DARK_RED };
    let k = t.abs().min(1.0);
    let mix = |c: u8| (255.0 + (f64::from(c) - 255.0) * k).round() as u8;
    RGBColor(mix(end.0), mix(end.1), mix(end.2))
}

/// A label at integer positions of a categorical axis.
fn category(labels: &[String]) -> impl Fn(&f64) -> String + '_ {
    move |x: &f64| {
        let i = x.round();
        if (x - i).abs() < 1e-6 && i >= 0.0 {
            labels.get(i as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    }
}

/// `text` at the largest font size from `size` down to `min` whose width fits `width`
/// pixels, cut with an ellipsis if it is still too wide at `min`: a sweep's title names its
/// fields and outgrows the plot with two or more (linked) fields per axis.
fn fitted<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    (size, min): (u32, u32),
    width: u32,
) -> (String, u32) {
    let fits = |t: &str, s: u32| {
        area.estimate_text_size(t, &(FAMILY, s).into_text_style(area))
            .is_ok_and(|(w, _)| w <= width)
    };
    if let Some(s) = (min..=size).rev().find(|&s| fits(text, s)) {
        return (text.to_string(), s);
    }
    let chars: Vec<char> = text.chars().collect();
    let mut n = chars.len();
    while n > 0 {
        let cut: String = chars[..n].iter().collect::<String>() + "…";
        if fits(&cut, min) {
            return (cut, min);
        }
        n -= 1;
    }
    (String::new(), min)
}

/// Draws a plot's title and subtitle into `top`, each fitted to `width` ([`fitted`]).
fn header<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    title: &str,
    subtitle: &str,
    width: u32,
    what: &'static str,
) -> Result<(), SimError> {
    let (t, ts) = fitted(top, title, (16, 10), width);
    top.draw_text(&t, &(FAMILY, ts).into_font().color(&BLACK), (14, 6))
        .map_err(err(what))?;
    let (s, ss) = fitted(top, subtitle, (11, 8), width);
    top.draw_text(&s, &(FAMILY, ss).into_font().color(&GREY), (14, 28))
        .map_err(err(what))?;
    Ok(())
}

/// A heatmap of A: `x` values across, `y` values up, `cells[i · |y| + j]` at (x i, y j).
///
/// # Errors
/// Drawing errors (not expected for a string backend).
pub fn heatmap(
    title: &str,
    subtitle: &str,
    x: (&str, &[String]),
    y: (&str, &[String]),
    cells: &[Estimate],
) -> Result<String, SimError> {
    register();
    let (nx, ny) = (x.1.len().max(1), y.1.len().max(1));
    let text = nx <= 12 && ny <= 16;
    let height = (150 + 40 * ny as u32).min(900);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err("heatmap"))?;
        let (top, body) = root.split_vertically(50);
        header(&top, title, subtitle, 760 - 28, "heatmap")?;
        let (plot, bar) = body.split_horizontally(680);
        let mut chart = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(110)
            .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
            .map_err(err("heatmap"))?;
        let (xf, yf) = (category(x.1), category(y.1));
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(nx * 2 + 1)
            .y_labels(ny * 2 + 1)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc(x.0)
            .y_desc(y.0)
            .label_style((FAMILY, 12))
            .axis_desc_style((FAMILY, 13))
            .draw()
            .map_err(err("heatmap"))?;
        for (k, e) in cells.iter().enumerate().take(nx * ny) {
            let (i, j) = ((k / ny) as f64, (k % ny) as f64);
            let corners = [(i - 0.5, j - 0.5), (i + 0.5, j + 0.5)];
            chart
                .draw_series([Rectangle::new(corners, colour_of(e.a).filled())])
                .map_err(err("heatmap"))?;
            if e.excludes_half() {
                let inset = [(i - 0.46, j - 0.44), (i + 0.46, j + 0.44)];
                chart
                    .draw_series([Rectangle::new(inset, BLACK.stroke_width(2))])
                    .map_err(err("heatmap"))?;
            }
            if text {
                let label = format!(
                    "{:.2}{}",
                    unit(e.a),
                    if e.excludes_half() { "*" } else { "" }
                );
                let ink = if (unit(e.a) - 0.5).abs() > 0.3 {
                    WHITE
                } else {
                    BLACK
                };
                let style = (FAMILY, 12).into_font().color(&ink).pos(
                    plotters::style::text_anchor::Pos::new(
                        plotters::style::text_anchor::HPos::Center,
                        plotters::style::text_anchor::VPos::Center,
                    ),
                );
                chart
                    .draw_series([Text::new(label, (i, j), style)])
                    .map_err(err("heatmap"))?;
            }
        }
        // The colour scale.
        let mut scale = ChartBuilder::on(&bar)
            .margin_top(12)
            .margin_bottom(56)
            .margin_right(34)
            .y_label_area_size(0)
            .right_y_label_area_size(30)
            .build_cartesian_2d(0.0..1.0, 0.0..1.0)
            .map_err(err("heatmap"))?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(5)
            .y_label_formatter(&|v: &f64| format!("{v:.2}"))
            .label_style((FAMILY, 11))
            .draw()
            .map_err(err("heatmap"))?;
        scale
            .draw_series((0..20).map(|s| {
                let (a, b) = (s as f64 / 20.0, (s + 1) as f64 / 20.0);
                Rectangle::new([(0.0, a), (1.0, b)], colour_of((a + b) / 2.0).filled())
            }))
            .map_err(err("heatmap"))?;
        root.present().map_err(err("heatmap"))?;
    }
    Ok(svg)
}

/// A line of A over one varied field with its interval as a band and 0.5 dashed: at the
/// numbers `numeric` if the field is numeric, else evenly spaced at the `labels`.
///
/// # Errors
/// Drawing errors.
pub fn line(
    title: &str,
    subtitle: &str,
    x_desc: &str,
    labels: &[String],
    numeric: Option<&[f64]>,
    cells: &[Estimate],
) -> Result<String, SimError> {
    register();
    let n = cells.len().max(1);
    let xs: Vec<f64> = match numeric {
        Some(v) if v.len() == cells.len() && v.iter().all(|x| x.is_finite()) => v.to_vec(),
        _ => (0..cells.len()).map(|i| i as f64).collect(),
    };
    let numeric = numeric.is_some() && xs.len() == cells.len();
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        let pad = (hi - lo) * 0.04;
        (lo - pad, hi + pad)
    } else if lo.is_finite() {
        (lo - 0.5, lo + 0.5)
    } else {
        (-0.5, 0.5)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(err("line plot"))?;
        let (top, body) = root.split_vertically(50);
        header(&top, title, subtitle, 720 - 28, "line plot")?;
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(lo..hi, 0.0..1.0)
            .map_err(err("line plot"))?;
        let cat = category(labels);
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(x_desc)
            .y_desc("Vargha–Delaney A (CDM vs threshold)")
            .label_style((FAMILY, 12))
            .axis_desc_style((FAMILY, 13));
        if !numeric {
            mesh.disable_x_mesh()
                .x_labels(n * 2 + 1)
                .x_label_formatter(&cat);
        }
        mesh.draw().map_err(err("line plot"))?;
        let mut band: Vec<(f64, f64)> = xs
            .iter()
            .zip(cells)
            .map(|(&x, e)| (x, unit(e.hi)))
            .collect();
        band.extend(xs.iter().zip(cells).rev().map(|(&x, e)| (x, unit(e.lo))));
        chart
            .draw_series([Polygon::new(band, DARK_BLUE.mix(0.15).filled())])
            .map_err(err("line plot"))?;
        chart
            .draw_series(DashedLineSeries::new(
                [(lo, 0.5), (hi, 0.5)],
                5,
                4,
                GREY.stroke_width(1),
            ))
            .map_err(err("line plot"))?;
        chart
            .draw_series(LineSeries::new(
                xs.iter().zip(cells).map(|(&x, e)| (x, unit(e.a))),
                DARK_BLUE.stroke_width(2),
            ))
            .map_err(err("line plot"))?;
        chart
            .draw_series(xs.iter().zip(cells).map(|(&x, e)| {
                let style = if e.excludes_half() {
                    DARK_BLUE.filled()
                } else {
                    WHITE.filled()
                };
                Circle::new((x, unit(e.a)), 5, style)
            }))
            .map_err(err("line plot"))?;
        chart
            .draw_series(
                xs.iter()
                    .zip(cells)
                    .map(|(&x, e)| Circle::new((x, unit(e.a)), 5, DARK_BLUE.stroke_width(2))),
            )
            .map_err(err("line plot"))?;
        root.present().map_err(err("line plot"))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(a: f64, lo: f64, hi: f64) -> Estimate {
        Estimate { a, lo, hi }
    }

    #[test]
    fn colours_run_from_red_through_white_to_blue() {
        assert_eq!(colour_of(0.5), WHITE);
        assert_eq!(colour_of(1.0), DARK_BLUE);
        assert_eq!(colour_of(0.0), DARK_RED);
        assert_eq!(colour_of(f64::NAN), WHITE);
    }

    #[test]
    fn plots_mark_the_cells_whose_interval_excludes_half() {
        let labels = |v: &[&str]| v.iter().map(|s| (*s).to_string()).collect::<Vec<_>>();
        let cells = [
            e(0.8, 0.7, 0.9),
            e(0.5, 0.4, 0.6),
            e(0.2, 0.1, 0.3),
            e(f64::NAN, 0.0, 1.0),
        ];
        let svg = heatmap(
            "t",
            "s",
            ("x", &labels(&["a", "b"])),
            ("y", &labels(&["1", "2"])),
            &cells,
        )
        .unwrap();
        assert!(svg.contains("0.80*") && svg.contains("0.20*") && !svg.contains("0.50*"));
        assert!(svg.len() < 40_000, "{}", svg.len());
        let svg = line(
            "t",
            "s",
            "x",
            &labels(&["1", "2", "4", "8"]),
            Some(&[1.0, 2.0, 4.0, 8.0]),
            &cells,
        )
        .unwrap();
        assert!(svg.contains("<polygon"), "{svg}");
        let svg = line("t", "s", "x", &labels(&["a", "b"]), None, &cells[..2]).unwrap();
        assert!(svg.contains("\na\n") && svg.contains("\nb\n"), "{svg}");
        // Degenerate input draws.
        line("t", "s", "x", &[], None, &[]).unwrap();
        heatmap("t", "s", ("x", &[]), ("y", &[]), &[]).unwrap();
    }

    #[test]
    fn long_titles_shrink_to_fit_the_plot() {
        let labels = |v: &[&str]| v.iter().map(|s| (*s).to_string()).collect::<Vec<_>>();
        let cells = [e(0.8, 0.7, 0.9), e(0.5, 0.4, 0.6)];
        // The font size of the text element that holds `text` (plotters writes each on a
        // line of its own, scaled from the requested size by the same factor for all).
        let size_of = |svg: &str, text: &str| -> f64 {
            let at = svg
                .find(&format!(">\n{text}\n<"))
                .unwrap_or_else(|| panic!("{text}: {svg}"));
            let open = &svg[svg[..at].rfind("<text").unwrap()..at];
            let s = &open[open.find("font-size=\"").unwrap() + 11..];
            s[..s.find('"').unwrap()].parse::<f64>().unwrap()
        };
        let short = "conflict, intended model: A";
        let long = "homeostasis, intended model: A (CDM vs threshold) over needs[0].zone_threshold + needs[1].zone_threshold × lamps[0].spread + lamps[1].spread";
        for (short_svg, long_svg) in [
            (
                heatmap(
                    short,
                    "s",
                    ("x", &labels(&["a", "b"])),
                    ("y", &labels(&["1"])),
                    &cells,
                ),
                heatmap(
                    long,
                    "s",
                    ("x", &labels(&["a", "b"])),
                    ("y", &labels(&["1"])),
                    &cells,
                ),
            ),
            (
                line(short, "s", "x", &labels(&["1", "2"]), None, &cells),
                line(long, "s", "x", &labels(&["1", "2"]), None, &cells),
            ),
        ] {
            let (short_svg, long_svg) = (short_svg.unwrap(), long_svg.unwrap());
            let (full, fitted) = (size_of(&short_svg, short), size_of(&long_svg, long));
            assert!(
                fitted < full && fitted >= full * 10.0 / 16.0 - 1e-9,
                "{fitted} {full}"
            );
        }
        // Longer than fits at the smallest size: cut with an ellipsis.
        let huge = "x".repeat(400);
        let svg = heatmap(
            &huge,
            "s",
            ("x", &labels(&["a"])),
            ("y", &labels(&["1"])),
            &cells[..1],
        )
        .unwrap();
        assert!(!svg.contains(&huge) && svg.contains("x…\n<"), "{svg}");
    }
}
