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
//! [`Replayed`]: crate::experiments::Replayed
//! [`frame`]: crate::models::record::frame
//
// The data's layout (`layout`: what the page's script decodes) is the contract with the
// template; building it from runs (`page_data`) and packing its columns (`pack`) can change
// behind it. This module puts the data into the template and reads it back out.

mod layout;
mod pack;
mod page_data;

pub use layout::{
    BehaviourStyle, FlockInfo, Grid, LampInfo, NeedInfo, POSITION_SCALE, PageData, RunData, SCALES,
    Scales, TIME_SCALE, TIMELINE_COLUMNS, TRACE_COLUMNS, VALUE_SCALE, VERSION, behaviour_code,
    behaviours,
};
pub use pack::{base64, pack, unpack};
pub use page_data::{page_data, run_data, timeline_columns, trace_columns};

use crate::error::{SimError, SimErrorKind};

/// The page's file name.
pub const FILE: &str = "replay.html";

/// The page's template: HTML with inline styles and script; [`DATA_MARK`] stands where the
/// data goes.
pub const TEMPLATE: &str = include_str!("replay.html");

/// The placeholder in [`TEMPLATE`] that [`page`] replaces by the data's JSON.
pub const DATA_MARK: &str = "\"__REPLAY_DATA__\"";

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
    use crate::config::Config;
    use crate::experiments::{Model, Replayed};
    use crate::models::RunResult;
    use crate::models::intended::run_arm;
    use crate::models::intended::world::World;
    use crate::models::{Arm, Recording, published};

    fn replayed(arm: Arm, run: RunResult) -> Replayed {
        Replayed {
            arm: arm.name().into(),
            replicate: 0,
            seed: 7,
            run,
        }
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
