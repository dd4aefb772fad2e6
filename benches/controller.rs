//! The CogSis controller's per-tick cost: chromotaxis alone, the threshold decision maker
//! alone, and the whole controller tick (threshold arm; CDM arm once the flock is available)
//! in the same run, so the ratios show what the controller adds around its components.
//!
//! `cargo bench -p cogsis-benches --bench controller`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

use std::hint::black_box;

use cogsis_cdm::DecisionMaker;
use cogsis_cmm::InternalImage;
use cogsis_control::{
    Chromotaxis, ChromotaxisConfig, CogsisController, Goal, LastCommand, TickInput, paper,
};
use cogsis_sensors::Urgency;
use criterion::{Criterion, criterion_group, criterion_main};
use rand_core::SeedableRng;

/// A 2 × 3 binary memory (the bench's stand-in for a trained internal image).
#[derive(Debug, Default)]
struct Memory([[bool; 3]; 2]);

impl cogsis_cmm::image::ErrorType for Memory {
    type Error = cogsis_cmm::image::ErrorKind;
}

impl InternalImage for Memory {
    fn motive_len(&self) -> usize {
        2
    }
    fn context_len(&self) -> usize {
        3
    }
    fn learn(&mut self, m: &[bool], c: &[bool]) -> Result<(), Self::Error> {
        for (row, &on) in self.0.iter_mut().zip(m) {
            for (w, &x) in row.iter_mut().zip(c) {
                *w |= on && x;
            }
        }
        Ok(())
    }
    fn recall(&self, _: &[bool], _: &mut [bool]) -> Result<(), Self::Error> {
        Ok(())
    }
    fn recall_signed(&self, m: &[i8], c: &mut [i8]) -> Result<(), Self::Error> {
        for (j, out) in c.iter_mut().enumerate() {
            let s: i32 = self
                .0
                .iter()
                .zip(m)
                .map(|(r, &q)| if r[j] { i32::from(q) } else { 0 })
                .sum();
            *out = s.signum() as i8;
        }
        Ok(())
    }
}

/// 256 scripted inputs: charge sweeping through the 2.5 threshold, a wavy blue reading.
fn inputs() -> Vec<TickInput<2, 3>> {
    (0..256)
        .map(|i| {
            let f = i as f32 / 256.0;
            let blue = 50.0 + 40.0 * (f * 37.0).sin();
            TickInput::new([22.0, 1.0 + 3.0 * f], [0.5, 0.5, blue], paper::TICK)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let inputs = inputs();
    let mut g = c.benchmark_group("control");

    let mut chromo = Chromotaxis::new(ChromotaxisConfig::PAPER).unwrap();
    let mut i = 0usize;
    g.bench_function("chromotaxis_tick", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            black_box(
                chromo
                    .tick(Goal::Seek(2), black_box(&inputs[i].colour), None)
                    .unwrap(),
            )
        })
    });

    let mut threshold = paper::homeostasis_threshold();
    let mut i = 0usize;
    g.bench_function("threshold_decision_2_steps", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            let v = black_box(&inputs[i].internal);
            threshold.step(v, paper::DECISION_STEP).unwrap();
            black_box(threshold.step(v, paper::DECISION_STEP).unwrap())
        })
    });

    let mut memory = Memory::default();
    paper::train(&mut memory, &paper::HOMEOSTASIS_ASSOCIATIONS).unwrap();
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        memory,
        LastCommand::default(),
        paper::homeostasis_threshold_config(),
    )
    .unwrap();
    let mut i = 0usize;
    g.bench_function("controller_tick_threshold_arm", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            black_box(ctl.tick(black_box(&inputs[i])).unwrap())
        })
    });

    let mut config = paper::homeostasis_threshold_config();
    config.learning.enabled = true;
    let mut ctl = CogsisController::new(
        paper::homeostasis_threshold(),
        Memory::default(),
        LastCommand::default(),
        config,
    )
    .unwrap();
    let mut i = 0usize;
    g.bench_function("controller_tick_threshold_arm_learning", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            black_box(ctl.tick(black_box(&inputs[i])).unwrap())
        })
    });
    // The CDM arm: the real flock and CMM. Baseline: the flock's two decision steps alone.
    let mut rng = rand_pcg::Pcg32::seed_from_u64(3);
    let mut flock = paper::flock(&mut rng).unwrap();
    let urgencies: Vec<[f32; 2]> = inputs
        .iter()
        .map(|inp| {
            [
                cogsis_sensors::UrgencyMapping::WARMTH
                    .urgency(inp.internal[0])
                    .unwrap(),
                cogsis_sensors::UrgencyMapping::CHARGE
                    .urgency(inp.internal[1])
                    .unwrap(),
            ]
        })
        .collect();
    let mut i = 0usize;
    g.bench_function("flock_2_steps", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            let u = black_box(&urgencies[i]);
            flock.step(u, paper::DECISION_STEP).unwrap();
            black_box(flock.step(u, paper::DECISION_STEP).unwrap())
        })
    });
    let mut rng = rand_pcg::Pcg32::seed_from_u64(3);
    let mut ctl = CogsisController::new(
        paper::flock(&mut rng).unwrap(),
        paper::memory(Some(&paper::HOMEOSTASIS_ASSOCIATIONS)).unwrap(),
        LastCommand::default(),
        paper::homeostasis_cdm_config(),
    )
    .unwrap();
    let mut i = 0usize;
    g.bench_function("controller_tick_cdm_arm", |b| {
        b.iter(|| {
            i = (i + 1) & 255;
            black_box(ctl.tick(black_box(&inputs[i])).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
