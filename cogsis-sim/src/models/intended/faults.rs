//! The robot's faulty sensors in a run ([`crate::config::faults`]): the readings the
//! controller gets, from the true light and internal values.

use rand_core::SeedableRng;
use rand_pcg::Pcg64;

use crate::config::{Config, Light, MAX_CHANNELS};
use crate::seed::{mix, unit};

/// The stream of a replicate's seed the faults draw from (apart from its start pose and its
/// flock).
const FAULT_STREAM: u64 = 0x6661_756c_7473_0001;

#[derive(Debug, Clone, Copy, Default)]
struct Channel {
    noise_sd: f64,
    dropout: f64,
    stuck: Option<(f64, f64)>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Internal {
    drift_per_second: f64,
    noise_sd: f64,
    min: f64,
    max: f64,
}

/// The faults of one run, with their random stream and the readings dropouts hold.
#[derive(Debug, Clone)]
pub struct Sensors {
    channels: [Channel; MAX_CHANNELS],
    internal: Vec<Internal>,
    held: Light,
    rng: Pcg64,
    any: bool,
}

impl Sensors {
    /// The faults of `config` for the replicate of `seed` (none: readings pass unchanged),
    /// of robot 0 (the one robot of a one-robot run).
    pub fn new(config: &Config, seed: u64) -> Self {
        Sensors::for_robot(config, 0, seed)
    }

    /// The faults of robot `robot` of `config` (those for it and those for every robot),
    /// drawing from `seed` (the robot's own).
    pub fn for_robot(config: &Config, robot: usize, seed: u64) -> Self {
        let mine = |r: Option<usize>| r.is_none_or(|k| k == robot);
        let mut channels = [Channel::default(); MAX_CHANNELS];
        for f in config.faults.light.iter().filter(|f| mine(f.robot)) {
            if let Some(c) = config.channel(&f.channel)
                && let Some(ch) = channels.get_mut(c.index())
            {
                ch.noise_sd = ch.noise_sd.max(f.noise_sd);
                ch.dropout = ch.dropout.max(f.dropout);
                if let Some(v) = f.stuck_at {
                    ch.stuck = Some((f.stuck_from, v));
                }
            }
        }
        let mut internal: Vec<Internal> = config
            .needs
            .iter()
            .map(|n| Internal {
                min: f64::from(n.min),
                max: f64::from(n.max),
                ..Internal::default()
            })
            .collect();
        let internal_faults = config.faults.internal.iter().filter(|f| mine(f.robot));
        let any = config.faults.light.iter().any(|f| mine(f.robot))
            || config.faults.internal.iter().any(|f| mine(f.robot));
        for f in internal_faults {
            if let Some(i) = config.needs.iter().position(|n| n.name == f.need) {
                internal[i].drift_per_second += f.drift_per_minute / 60.0;
                internal[i].noise_sd = internal[i].noise_sd.max(f.noise_sd);
            }
        }
        Sensors {
            channels,
            internal,
            held: [0.0; MAX_CHANNELS],
            rng: Pcg64::seed_from_u64(mix(seed ^ FAULT_STREAM)),
            any,
        }
    }

    /// A standard normal draw (Marsaglia's polar method: no trigonometry).
    fn normal(&mut self) -> f64 {
        loop {
            let u = 2.0 * unit(&mut self.rng) - 1.0;
            let v = 2.0 * unit(&mut self.rng) - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                return u * (-2.0 * s.ln() / s).sqrt();
            }
        }
    }

    /// The light the robot reads at time `t` (seconds) where the true light is `light`.
    pub fn light(&mut self, t: f64, light: &Light) -> Light {
        if !self.any {
            return *light;
        }
        let mut out = *light;
        for c in 0..MAX_CHANNELS {
            let f = self.channels[c];
            let mut v = light[c];
            if f.noise_sd > 0.0 {
                v = (v + f.noise_sd * self.normal()).max(0.0);
            }
            if f.dropout > 0.0 && unit(&mut self.rng) < f.dropout {
                v = self.held[c];
            }
            if let Some((from, at)) = f.stuck
                && t >= from
            {
                v = at;
            }
            self.held[c] = v;
            out[c] = v;
        }
        out
    }

    /// The internal readings at time `t` of the true `values`, into `out` (same length),
    /// each kept within its variable's range.
    pub fn internals(&mut self, t: f64, values: &[f32], out: &mut [f32]) {
        for (i, (o, &v)) in out.iter_mut().zip(values).enumerate() {
            let Some(f) = self.internal.get(i).copied() else {
                *o = v;
                continue;
            };
            if f.drift_per_second == 0.0 && f.noise_sd == 0.0 {
                *o = v;
                continue;
            }
            let mut r = f64::from(v) + f.drift_per_second * t;
            if f.noise_sd > 0.0 {
                r += f.noise_sd * self.normal();
            }
            *o = r.clamp(f.min, f.max) as f32;
        }
    }

    /// Whether the robot has any fault (else every reading is the truth).
    pub fn any(&self) -> bool {
        self.any
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{InternalFault, LightFault};

    fn faulty(edit: impl FnOnce(&mut Config)) -> Sensors {
        let mut c = Config::homeostasis();
        edit(&mut c);
        c.validate().unwrap();
        Sensors::new(&c, 5)
    }

    #[test]
    fn no_faults_pass_the_truth_and_faults_change_it() {
        let mut s = faulty(|_| {});
        let mut l = [0.0; MAX_CHANNELS];
        l[2] = 80.0;
        assert_eq!(s.light(10.0, &l), l);
        let mut out = [0.0f32; 2];
        s.internals(60.0, &[10.0, 5.0], &mut out);
        assert_eq!(out, [10.0, 5.0]);

        let mut s = faulty(|c| {
            c.faults.light.push(LightFault {
                channel: "blue".into(),
                stuck_at: Some(0.0),
                stuck_from: 30.0,
                ..LightFault::default()
            });
            c.faults.internal.push(InternalFault {
                need: "charge".into(),
                drift_per_minute: 1.0,
                ..InternalFault::default()
            });
        });
        assert_eq!(s.light(10.0, &l)[2], 80.0);
        assert_eq!(s.light(30.0, &l)[2], 0.0);
        s.internals(120.0, &[10.0, 5.0], &mut out);
        assert_eq!(out, [10.0, 7.0]);
        s.internals(6000.0, &[10.0, 5.0], &mut out);
        assert_eq!(out[1], 15.0, "kept within the variable's range");
    }

    #[test]
    fn noise_has_its_spread_and_dropout_holds_the_last_reading() {
        let mut s = faulty(|c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                noise_sd: 10.0,
                ..LightFault::default()
            });
        });
        let mut l = [0.0; MAX_CHANNELS];
        l[0] = 100.0;
        let xs: Vec<f64> = (0..20_000).map(|_| s.light(0.0, &l)[0]).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64).sqrt();
        assert!(
            (mean - 100.0).abs() < 0.3 && (sd - 10.0).abs() < 0.3,
            "{mean} {sd}"
        );

        let mut s = faulty(|c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                dropout: 1.0,
                ..LightFault::default()
            });
        });
        assert_eq!(s.light(0.0, &l)[0], 0.0, "nothing read yet: 0 held");
        let mut s = faulty(|c| {
            c.faults.light.push(LightFault {
                channel: "red".into(),
                dropout: 0.5,
                ..LightFault::default()
            });
        });
        let mut changed = 0;
        let mut prev = s.light(0.0, &l)[0];
        for k in 1..1000 {
            let mut m = l;
            m[0] = f64::from(k);
            let v = s.light(0.0, &m)[0];
            if v == f64::from(k) {
                changed += 1;
            } else {
                assert_eq!(v, prev, "a dropout holds the last reading");
            }
            prev = v;
        }
        assert!((400..600).contains(&changed), "{changed}");
    }

    #[test]
    fn the_same_seed_draws_the_same_faults() {
        let edit = |c: &mut Config| {
            c.faults.light.push(LightFault {
                channel: "blue".into(),
                noise_sd: 5.0,
                dropout: 0.3,
                ..LightFault::default()
            });
        };
        let (mut a, mut b) = (faulty(edit), faulty(edit));
        let l = [50.0; MAX_CHANNELS];
        for _ in 0..100 {
            assert_eq!(a.light(0.0, &l), b.light(0.0, &l));
        }
    }
}
