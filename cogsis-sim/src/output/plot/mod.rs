//! SVG plots of an experiment (plotters' SVG backend; text laid out with the embedded DejaVu
//! Sans, see `assets/LICENSE-DejaVu.txt`).
//!
//! - [`boxplot`]: survival per arm, as the paper's figures;
//! - [`trace`]: the robot's path over the arena and its lamps, coloured by behaviour;
//! - [`timeline`]: the internal variables (top) and the decisions (bottom) over time;
//! - [`forest`]: the ablation's A per row with its 95% interval;
//! - [`sweep::heatmap`], [`sweep::line`]: a sweep's A over its varied fields.
//
// Each kind of plot is drawn in a module of its own (`boxplot`, `forest`, `trace`,
// `timeline`, `swarm`, `sweep`); this one holds what they share, so that they look alike:
// the font, the palette (also the replay page's), clipping to a chart and the legend row.

mod boxplot;
mod forest;
pub mod swarm;
pub mod sweep;
mod timeline;
mod trace;

pub use boxplot::{BoxStats, boxplot, boxplot_seconds, boxplot_wide};
pub use forest::forest;
pub use timeline::timeline;
pub use trace::{MAX_CELLS, excerpt, trace, trace_in};

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::config::{Channel, Config};
use crate::error::{SimError, SimErrorKind};
use crate::models::Behaviour;
use crate::models::intended::world::display_weights;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{RunResult, TimelinePoint, TracePoint};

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
}
