//! Test doubles shared by the integration tests: a tiny 2×3 binary memory, a scripted
//! decision maker, a recording actuator, and a light field with a simulated robot.
#![allow(dead_code, unreachable_pub)]

use core::time::Duration;

use cogsis_cdm::{DecisionError, DecisionMaker, NeedSet, check_urgencies};
use cogsis_cmm::InternalImage;
use cogsis_cmm::image::ErrorKind;
use cogsis_control::{Actuator, CogsisController, Command, Motion, TickInput, paper};
use cogsis_sensors::{HomeostaticVariable, Zone, presets};

const T: usize = paper::TEMPERATURE;
const C: usize = paper::CHARGE;
const TICK: Duration = paper::TICK;

/// A 2×3 binary correlation matrix memory, `rows[need][colour]`, Willshaw recall for the
/// unsigned form and a thresholded signed sum (θ = 1) for the signed form.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct TinyMemory {
    pub rows: [[bool; 3]; 2],
}

impl cogsis_cmm::image::ErrorType for TinyMemory {
    type Error = ErrorKind;
}

impl InternalImage for TinyMemory {
    fn motive_len(&self) -> usize {
        2
    }
    fn context_len(&self) -> usize {
        3
    }
    fn learn(&mut self, motive: &[bool], context: &[bool]) -> Result<(), ErrorKind> {
        if motive.len() != 2 || context.len() != 3 {
            return Err(ErrorKind::DimensionMismatch);
        }
        for (row, &m) in self.rows.iter_mut().zip(motive) {
            for (w, &c) in row.iter_mut().zip(context) {
                *w |= m && c;
            }
        }
        Ok(())
    }
    fn recall(&self, motive: &[bool], context: &mut [bool]) -> Result<(), ErrorKind> {
        if motive.len() != 2 || context.len() != 3 {
            return Err(ErrorKind::DimensionMismatch);
        }
        let active = motive.iter().filter(|&&m| m).count();
        for (j, out) in context.iter_mut().enumerate() {
            let hits = self
                .rows
                .iter()
                .zip(motive)
                .filter(|(r, m)| **m && r[j])
                .count();
            *out = active > 0 && hits == active;
        }
        Ok(())
    }
    fn recall_signed(&self, motive: &[i8], context: &mut [i8]) -> Result<(), ErrorKind> {
        if motive.len() != 2 || context.len() != 3 {
            return Err(ErrorKind::DimensionMismatch);
        }
        if motive.iter().any(|&m| !(-1..=1).contains(&m)) {
            return Err(ErrorKind::InvalidCue);
        }
        for (j, out) in context.iter_mut().enumerate() {
            let sum: i32 = self
                .rows
                .iter()
                .zip(motive)
                .map(|(r, &m)| if r[j] { i32::from(m) } else { 0 })
                .sum();
            *out = if sum >= 1 {
                1
            } else if sum <= -1 {
                -1
            } else {
                0
            };
        }
        Ok(())
    }
}

/// Reads a memory's rows back through one-hot unsigned recall.
pub fn rows_of<I: InternalImage>(image: &I) -> [[bool; 3]; 2] {
    let mut out = [[false; 3]; 2];
    for (i, row) in out.iter_mut().enumerate() {
        let mut motive = [false; 2];
        motive[i] = true;
        image.recall(&motive, row).unwrap();
    }
    out
}

/// A decision maker that answers from a script (the last entry repeats), validating its
/// input like a real one and recording every `dt` it is given.
#[derive(Debug, Clone)]
pub struct Scripted {
    pub script: Vec<NeedSet>,
    pub steps: usize,
    pub dts: Vec<Duration>,
    pub last_urgencies: Vec<f32>,
}

impl Scripted {
    pub fn new(script: Vec<NeedSet>) -> Self {
        Scripted {
            script,
            steps: 0,
            dts: Vec::new(),
            last_urgencies: Vec::new(),
        }
    }
    pub fn always(set: NeedSet) -> Self {
        Self::new(vec![set])
    }
}

impl cogsis_cdm::decision::ErrorType for Scripted {
    type Error = DecisionError;
}

impl DecisionMaker for Scripted {
    fn needs(&self) -> usize {
        2
    }
    fn step(&mut self, urgencies: &[f32], dt: Duration) -> Result<NeedSet, DecisionError> {
        check_urgencies(2, urgencies)?;
        let out = self
            .script
            .get(self.steps)
            .or(self.script.last())
            .copied()
            .unwrap_or_default();
        self.steps += 1;
        self.dts.push(dt);
        self.last_urgencies = urgencies.to_vec();
        Ok(out)
    }
}

/// Records every command and integrates the robot's pose (metres, radians).
#[derive(Debug, Clone, Default)]
pub struct Recording {
    pub commands: Vec<Command>,
    pub x: f32,
    pub y: f32,
    pub heading: f32,
}

impl Recording {
    pub fn at(x: f32, y: f32, heading: f32) -> Self {
        Recording {
            commands: Vec::new(),
            x,
            y,
            heading,
        }
    }
}

impl cogsis_control::actuator::ErrorType for Recording {
    type Error = cogsis_control::actuator::ErrorKind;
}

impl Actuator for Recording {
    fn execute(&mut self, m: Motion) -> Result<(), Self::Error> {
        self.commands.push(Command::Move(m));
        self.heading += m.turn;
        self.x += m.forward * self.heading.cos();
        self.y += m.forward * self.heading.sin();
        Ok(())
    }
    fn stop(&mut self) -> Result<(), Self::Error> {
        self.commands.push(Command::Stop);
        Ok(())
    }
}

/// A lamp of the published simulation in metres: `159.6 · exp(−d² / 0.5)` in one channel.
#[derive(Debug, Clone, Copy)]
pub struct Lamp {
    pub x: f32,
    pub y: f32,
    pub channel: usize,
}

impl Lamp {
    pub fn light(lamps: &[Lamp], x: f32, y: f32) -> [f32; 3] {
        let mut rgb = [0.0; 3];
        for l in lamps {
            let d2 = (x - l.x).powi(2) + (y - l.y).powi(2);
            rgb[l.channel] += 159.6 * (-d2 / 0.5).exp();
        }
        rgb
    }
    pub fn dist(&self, x: f32, y: f32) -> f32 {
        ((x - self.x).powi(2) + (y - self.y).powi(2)).sqrt()
    }
}

pub fn set(needs: &[usize]) -> NeedSet {
    needs.iter().copied().collect()
}

/// A scripted tour of the homeostasis arena with the paper's sensors: wander under the blue
/// lamp (charging), then under the red lamp (warming); returns the image and the number of
/// ticks that learned. Needs (temperature, charge).
pub fn homeostasis_tour<I: InternalImage + core::fmt::Debug>(
    image: I,
    learning: bool,
) -> (I, usize) {
    let mut config = paper::homeostasis_cdm_config();
    config.learning.enabled = learning;
    let mut ctl = CogsisController::new(
        Scripted::always(NeedSet::EMPTY),
        image,
        Recording::default(),
        config,
    )
    .unwrap();
    let mut temp = HomeostaticVariable::new(presets::HOMEOSTASIS_TEMPERATURE).unwrap();
    let mut charge = HomeostaticVariable::new(presets::HOMEOSTASIS_CHARGE).unwrap();
    // Light along the tour: dark, blue lamp, dark, red lamp, dark (100 ticks each).
    let light = |t: usize| -> [f32; 3] {
        let bump = 150.0 * (core::f32::consts::PI * (t % 100) as f32 / 100.0).sin();
        match t / 100 {
            1 => [0.5, 0.5, bump],
            3 => [bump, 0.5, 0.5],
            _ => [0.5, 0.5, 0.5],
        }
    };
    let mut learned_ticks = 0;
    for t in 0..500 {
        let rgb = light(t);
        if t % paper::TICKS_PER_SENSOR_PERIOD as usize == 0 {
            temp.step(Zone::HOMEOSTASIS_WARMING.contains(&rgb).unwrap())
                .unwrap();
            charge
                .step(Zone::HOMEOSTASIS_CHARGING.contains(&rgb).unwrap())
                .unwrap();
        }
        let rec = ctl
            .tick(&TickInput::new([temp.value(), charge.value()], rgb, TICK))
            .unwrap();
        if !rec.learned_needs.is_empty() {
            learned_ticks += 1;
            // Only coincident events: the need that rose, the colour that was on.
            if rec.learned_needs.contains(C) {
                assert_eq!(rec.learned_colours, [false, false, true], "tick {t}");
            }
            if rec.learned_needs.contains(T) {
                assert_eq!(rec.learned_colours, [true, false, false], "tick {t}");
            }
        }
    }
    (ctl.into_parts().1, learned_ticks)
}
