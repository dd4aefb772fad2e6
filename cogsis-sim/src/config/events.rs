//! Environment events (intended model): changes of the arena at a set time — a lamp moves,
//! changes colour, goes out, or a new lamp appears, which may become a need's zone (a charger
//! relocated under a light of another colour).
//!
//! A need's zone is normally where its channel's light exceeds its threshold
//! ([`super::Need::zone_channel`]); with [`super::Need::zone_lamp`] it is where one lamp's
//! own light does, whatever its colour: the resource is at the lamp, and the lamp's colour is
//! only the cue. An [`Change::AddLamp`] with `zone_of` moves a need's zone to the new lamp,
//! leaving the old lamp lit as a decoy.
//!
//! ```json
//! "events": [
//!   {"at": 300.0, "change": {"kind": "add_lamp", "zone_of": "charge",
//!     "lamp": {"position": [112.0, 0.0], "channel": "green", "peak": 159.6, "spread": 50.0}}},
//!   {"at": 900.0, "change": {"kind": "lamp_off", "lamp": 0}}
//! ]
//! ```

use serde::{Deserialize, Serialize};

use super::{Config, ConfigError, ConfigErrorKind, Lamp, limits, num};

/// One change of the arena.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Change {
    /// Lamp `lamp` moves to `to`.
    MoveLamp {
        /// Index of the lamp (lamps added by earlier events count on from the configured
        /// ones).
        lamp: usize,
        /// New position, cm.
        to: [f64; 2],
    },
    /// Lamp `lamp` lights `channel` from now on.
    Recolour {
        /// Index of the lamp.
        lamp: usize,
        /// The channel's name.
        channel: String,
    },
    /// Lamp `lamp` goes out (its light, and a zone tied to it, are gone).
    LampOff {
        /// Index of the lamp.
        lamp: usize,
    },
    /// A new lamp appears; with `zone_of`, that need's zone is its light from now on.
    AddLamp {
        /// The lamp.
        lamp: Lamp,
        /// The need whose zone moves to the new lamp (its threshold unchanged).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        zone_of: Option<String>,
    },
}

/// A change at a time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Event {
    /// When, seconds from the start (applied at the first control tick at or after it).
    pub at: f64,
    /// What changes.
    pub change: Change,
}

/// Most events a configuration may list.
pub const EVENTS_MAX: usize = 64;

impl Config {
    /// Checks [`Config::events`] in time order: times finite and non-negative, lamp indices
    /// of lamps that exist by then, channels and needs by name, new lamps as the configured
    /// ones, at most [`limits::LAMPS_MAX`] lamps in all.
    pub(super) fn validate_events(&self) -> Result<(), ConfigError> {
        use super::validate::bad;
        if self.events.len() > EVENTS_MAX {
            return bad(format!(
                "events may list at most {EVENTS_MAX} events, got {}",
                self.events.len()
            ));
        }
        let mut order: Vec<usize> = (0..self.events.len()).collect();
        for (i, e) in self.events.iter().enumerate() {
            if !(e.at.is_finite() && e.at >= 0.0) {
                return bad(format!(
                    "events[{i}].at must be a non-negative number of seconds, got {}",
                    num(e.at)
                ));
            }
        }
        order.sort_by(|&a, &b| self.events[a].at.total_cmp(&self.events[b].at));
        let mut lamps = self.lamps.len();
        for i in order {
            let p = format!("events[{i}].change");
            let lamp_ok = |k: usize, lamps: usize| {
                if k < lamps {
                    Ok(())
                } else {
                    bad(format!(
                        "{p}.lamp must index one of the {lamps} lamps there are by then, got {k}"
                    ))
                }
            };
            match &self.events[i].change {
                Change::MoveLamp { lamp, to } => {
                    lamp_ok(*lamp, lamps)?;
                    for (j, &v) in to.iter().enumerate() {
                        if !(v.is_finite() && v.abs() <= limits::COORDINATE_MAX) {
                            return bad(format!(
                                "{p}.to[{j}] must lie in [-{0}, {0}], got {1}",
                                num(limits::COORDINATE_MAX),
                                num(v)
                            ));
                        }
                    }
                }
                Change::Recolour { lamp, channel } => {
                    lamp_ok(*lamp, lamps)?;
                    self.named_channel(&format!("{p}.channel"), channel)?;
                }
                Change::LampOff { lamp } => lamp_ok(*lamp, lamps)?,
                Change::AddLamp { lamp, zone_of } => {
                    let mut one = self.clone();
                    one.lamps = vec![lamp.clone()];
                    one.events.clear();
                    one.validate_lamps().map_err(|e| {
                        ConfigError::new(ConfigErrorKind::Invalid, format!("{p}: {e}"))
                    })?;
                    if let Some(n) = zone_of
                        && !self.needs.iter().any(|m| m.name == *n)
                    {
                        return bad(format!(
                            "{p}.zone_of must name one of the needs, got \"{n}\""
                        ));
                    }
                    lamps += 1;
                    if lamps > limits::LAMPS_MAX {
                        return bad(format!(
                            "events add lamps beyond the {} a configuration may hold",
                            limits::LAMPS_MAX
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}
