//! [`Config::validate`]: every value held to the bounds of [`limits`], the shapes of needs,
//! channels, lamps and memory checked, each error naming its field by its path.

use super::{
    Channel, Config, ConfigError, ConfigErrorKind, ForgetRule, MAX_CHANNELS, MAX_NEEDS, limits,
    num, wide,
};

/// An invalid-value error with `msg`.
pub(super) fn bad(msg: String) -> Result<(), ConfigError> {
    Err(ConfigError::new(ConfigErrorKind::Invalid, msg))
}

/// `v` (the value of the field at `name`) must be a finite number in `[lo, hi]`.
pub(super) fn within(name: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        bad(format!(
            "{name} must lie in [{}, {}], got {}",
            num(lo),
            num(hi),
            num(v)
        ))
    }
}

/// `v` must be a finite number with `|v| ≤ max`.
pub(super) fn magnitude(name: &str, v: f64, max: f64) -> Result<(), ConfigError> {
    within(name, v, -max, max)
}

impl Config {
    /// Checks every value against the bounds of [`limits`]; the message names the first
    /// offending field by its path in a configuration file (`lamps[0].peak`), with its value.
    ///
    /// Every configuration this accepts runs to its cap: the controller and the world take
    /// every value it lets through, and the work a run asks for is bounded
    /// ([`Config::cdm_steps_per_run`]).
    ///
    /// # Errors
    /// [`ConfigErrorKind::Invalid`].
    pub fn validate(&self) -> Result<(), ConfigError> {
        use limits::*;
        within("arena.width", self.arena.width, ARENA_MIN, ARENA_MAX)?;
        within("arena.height", self.arena.height, ARENA_MIN, ARENA_MAX)?;
        self.validate_channels()?;
        self.validate_lamps()?;
        if !(1..=MAX_NEEDS).contains(&self.needs.len()) {
            return bad(format!(
                "needs must hold 1 to {MAX_NEEDS} needs, got {}",
                self.needs.len()
            ));
        }
        if self.memory.len() != self.needs.len() {
            return bad(format!(
                "memory must have one row per need ({}), got {}",
                self.needs.len(),
                self.memory.len()
            ));
        }
        for (i, row) in self.memory.iter().enumerate() {
            if row.len() != self.channels.len() {
                return bad(format!(
                    "memory[{i}] must have one entry per channel ({}: {}), got {}",
                    self.channels.len(),
                    self.channels.join(", "),
                    row.len()
                ));
            }
        }
        for (i, n) in self.needs.iter().enumerate() {
            let p = format!("needs[{i}]");
            if n.name.trim().is_empty() {
                return bad(format!("{p}.name must not be empty"));
            }
            if let Some(j) = self.needs[..i].iter().position(|m| m.name == n.name) {
                return bad(format!(
                    "{p}.name must differ from the other needs' names, got \"{}\" (also needs[{j}].name)",
                    n.name
                ));
            }
            self.named_channel(&format!("{p}.zone_channel"), &n.zone_channel)?;
            if let Some(k) = n.zone_lamp
                && k >= self.lamps.len()
            {
                return bad(format!(
                    "{p}.zone_lamp must index one of the {} lamps, got {k}",
                    self.lamps.len()
                ));
            }
            for (field, v) in [
                ("start", n.start),
                ("rise", n.rise),
                ("fall", n.fall),
                ("min", n.min),
                ("max", n.max),
            ] {
                magnitude(&format!("{p}.{field}"), wide(v), VALUE_MAX)?;
            }
            if let Some(f) = n.fail {
                magnitude(&format!("{p}.fail.value"), wide(f.value), VALUE_MAX)?;
            }
            if n.min < 0.0 {
                return bad(format!(
                    "{p}.min must not be negative (the threshold arm reads the value itself as its urgency, which cannot be negative), got {}",
                    num(wide(n.min))
                ));
            }
            n.homeostatic()
                .validate()
                .or_else(|e| bad(format!("{p} ({}): {e}", n.name)))?;
            magnitude(
                &format!("{p}.zone_threshold"),
                wide(n.zone_threshold),
                LIGHT_MAX,
            )?;
            within(
                &format!("{p}.baseline"),
                wide(n.baseline),
                BASELINE_MIN,
                VALUE_MAX,
            )?;
            if let Some(t) = n.control_threshold {
                magnitude(&format!("{p}.control_threshold"), wide(t), VALUE_MAX)?;
            }
        }
        self.validate_faults()?;
        self.validate_events()?;
        self.validate_swarm()?;
        magnitude(
            "colour_event_threshold",
            self.colour_event_threshold,
            LIGHT_MAX,
        )?;
        within("robot.step", self.robot.step, STEP_MIN, ARENA_MAX)?;
        within(
            "robot.probe_angle_deg",
            self.robot.probe_angle_deg,
            PROBE_MIN_DEG,
            90.0,
        )?;
        within("robot.wall_margin", self.robot.wall_margin, 0.0, ARENA_MAX)?;
        within(
            "robot.proximity_range",
            self.robot.proximity_range,
            STEP_MIN,
            COORDINATE_MAX,
        )?;
        for (f, v, lim) in [
            (
                "robot.start_half_width",
                self.robot.start_half_width,
                self.arena.width / 2.0,
            ),
            (
                "robot.start_half_height",
                self.robot.start_half_height,
                self.arena.height / 2.0,
            ),
        ] {
            if !(v.is_finite() && (0.0..=lim).contains(&v)) {
                return bad(format!(
                    "{f} must lie in [0, {}] (half the arena), got {}",
                    num(lim),
                    num(v)
                ));
            }
        }
        let t = &self.timing;
        within("timing.cdm_step", t.cdm_step, CDM_STEP_MIN, TICK_MAX)?;
        if self.robot.forget_after_ticks == Some(0) {
            return bad(
                "robot.forget_after_ticks must be at least 1 tick (leave it out never to forget), got 0"
                    .into(),
            );
        }
        if self.robot.forget_rule != ForgetRule::AllRecalled
            && self.robot.forget_after_ticks.is_none()
        {
            return bad(format!(
                "robot.forget_rule \"{}\" needs robot.forget_after_ticks (the ticks before forgetting): set it, or leave forget_rule out",
                self.robot.forget_rule.name()
            ));
        }
        if t.cdm_steps_per_tick == 0 {
            return bad("timing.cdm_steps_per_tick must be at least 1, got 0".into());
        }
        // The controller refuses more (a tick's work is bounded there too).
        if t.cdm_steps_per_tick > cogsis_control::MAX_DECISION_STEPS {
            return bad(format!(
                "timing.cdm_steps_per_tick must be at most {} (the controller's MAX_DECISION_STEPS), got {}",
                cogsis_control::MAX_DECISION_STEPS,
                t.cdm_steps_per_tick
            ));
        }
        if t.tick() > TICK_MAX {
            return bad(format!(
                "timing.cdm_step × timing.cdm_steps_per_tick (one control tick) must be at most {} s, got {} s",
                num(TICK_MAX),
                num(t.tick())
            ));
        }
        if t.ticks_per_sensor_period == 0 {
            return bad("timing.ticks_per_sensor_period must be at least 1, got 0".into());
        }
        if !(t.cap.is_finite() && t.cap > 0.0) {
            return bad(format!(
                "timing.cap must be a positive number of seconds, got {}",
                num(t.cap)
            ));
        }
        if t.cap_ticks() > CAP_TICKS_MAX {
            return bad(format!(
                "timing.cap is {} control ticks of {} s, more than the {} a run may take",
                num(t.cap_ticks() as f64),
                num(t.tick()),
                num(CAP_TICKS_MAX as f64)
            ));
        }
        if self.cdm_steps_per_run() > RUN_CDM_STEPS_MAX {
            return bad(format!(
                "a run asks for {} control ticks (timing.cap / tick) × {} CDM steps per tick (timing.cdm_steps_per_tick) = {} CDM steps, more than the {} a run may take",
                num(t.cap_ticks() as f64),
                t.cdm_steps_per_tick,
                num(self.cdm_steps_per_run() as f64),
                num(RUN_CDM_STEPS_MAX as f64)
            ));
        }
        let loops = self.published.cap_loops;
        if loops > CAP_TICKS_MAX {
            return bad(format!(
                "published.cap_loops must be at most {}, got {}",
                num(CAP_TICKS_MAX as f64),
                num(loops as f64)
            ));
        }
        if self.published_cdm_steps_per_run() > RUN_CDM_STEPS_MAX {
            return bad(format!(
                "a run of the published model asks for up to {} loops (published.cap_loops or timing.cap / tick) × {} CDM steps per loop (timing.cdm_steps_per_tick, at least {PUBLISHED_STEPS_PER_LOOP}) = {} CDM steps, more than the {} a run may take",
                num(loops.max(t.cap_ticks()) as f64),
                u64::from(t.cdm_steps_per_tick).max(PUBLISHED_STEPS_PER_LOOP),
                num(self.published_cdm_steps_per_run() as f64),
                num(RUN_CDM_STEPS_MAX as f64)
            ));
        }
        Ok(())
    }

    /// Checks `lamps`: at most [`limits::LAMPS_MAX`], positions, peaks and spreads in range,
    /// channels by name.
    pub(super) fn validate_lamps(&self) -> Result<(), ConfigError> {
        use limits::*;
        if self.lamps.len() > LAMPS_MAX {
            return bad(format!(
                "lamps must hold at most {LAMPS_MAX} lamps, got {}",
                self.lamps.len()
            ));
        }
        for (i, l) in self.lamps.iter().enumerate() {
            magnitude(
                &format!("lamps[{i}].position[0]"),
                l.position[0],
                COORDINATE_MAX,
            )?;
            magnitude(
                &format!("lamps[{i}].position[1]"),
                l.position[1],
                COORDINATE_MAX,
            )?;
            magnitude(&format!("lamps[{i}].peak"), l.peak, LIGHT_MAX)?;
            within(
                &format!("lamps[{i}].spread"),
                l.spread,
                SPREAD_MIN,
                SPREAD_MAX,
            )?;
            self.named_channel(&format!("lamps[{i}].channel"), &l.channel)?;
        }
        Ok(())
    }

    /// Checks `channels`: 1 to [`MAX_CHANNELS`] distinct, non-empty names.
    fn validate_channels(&self) -> Result<(), ConfigError> {
        let bad = |msg: String| Err(ConfigError::new(ConfigErrorKind::Invalid, msg));
        if !(1..=MAX_CHANNELS).contains(&self.channels.len()) {
            return bad(format!(
                "channels must name 1 to {MAX_CHANNELS} colour channels, got {}",
                self.channels.len()
            ));
        }
        for (i, c) in self.channels.iter().enumerate() {
            if c.trim().is_empty() || c.len() > 32 {
                return bad(format!(
                    "channels[{i}] must be a name of 1 to 32 bytes, got \"{c}\""
                ));
            }
            if self.channels[..i].contains(c) {
                return bad(format!("channels[{i}] names \"{c}\" twice"));
            }
        }
        Ok(())
    }

    /// `name` (the value of the field at `path`) must be one of `channels`.
    pub(super) fn named_channel(&self, path: &str, name: &str) -> Result<Channel, ConfigError> {
        self.channel(name).ok_or_else(|| {
            ConfigError::new(
                ConfigErrorKind::Invalid,
                format!(
                    "{path} must name one of the channels ({}), got \"{name}\"",
                    self.channels.join(", ")
                ),
            )
        })
    }
}
