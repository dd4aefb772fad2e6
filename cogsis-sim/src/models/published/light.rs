//! What light the robot senses (mechanisms 1 and 2).
//!
//! The published code renders the lamps into an image at 4 pixels per cm and reads the pixel
//! at the robot's position — but it uses the position in cm as a pixel offset from the image
//! centre, so a robot at arena-centred position p senses the light the image holds for p / 4
//! ([`Sensing::QuarterOffset`]). The image holds integers: each lamp's light is added to its
//! channel and rounded (half to even, as Python's `round`), and the pixel read is the one at
//! the rounded position ([`LightValues::Integer`]). Switched off, the robot senses the real
//! light of the reference model at its true position.

use crate::config::Config;
use crate::models::published::mechanisms::{LightValues, Sensing};
use crate::models::published::params::PIXELS_PER_CM;

/// The lamps, precomputed: (x, y) in arena-centred cm, channel, peak, 1 / (2σ²).
#[derive(Debug, Clone)]
pub struct Light {
    lamps: Vec<([f64; 2], usize, f64, f64)>,
    sensing: Sensing,
    values: LightValues,
    /// A field given by a function of the (true) position, for tests of what reads it.
    #[cfg(test)]
    scripted: Option<fn([f64; 2]) -> [f64; 3]>,
}

impl Light {
    /// The light of `config`'s lamps, sensed as its mechanisms say.
    pub fn new(config: &Config) -> Self {
        let (cx, cy) = (config.arena.width / 2.0, config.arena.height / 2.0);
        Light {
            lamps: config
                .lamps
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    (
                        [l.position[0] - cx, l.position[1] - cy],
                        config.lamp_channel(i).map_or(usize::MAX, |c| c.index()),
                        l.peak,
                        1.0 / (2.0 * l.spread * l.spread),
                    )
                })
                .collect(),
            sensing: config.published.sensing,
            values: config.published.light,
            #[cfg(test)]
            scripted: None,
        }
    }

    /// A light that reads `field` at the robot's true position (tests).
    #[cfg(test)]
    pub fn scripted(config: &Config, field: fn([f64; 2]) -> [f64; 3]) -> Self {
        Light {
            scripted: Some(field),
            ..Light::new(config)
        }
    }

    /// The reference model's light per channel at arena-centred point `p` (cm).
    pub fn true_light(&self, p: [f64; 2]) -> [f64; 3] {
        let mut rgb = [0.0; 3];
        for &(l, ch, peak, k) in &self.lamps {
            let d2 = (p[0] - l[0]) * (p[0] - l[0]) + (p[1] - l[1]) * (p[1] - l[1]);
            if let Some(v) = rgb.get_mut(ch) {
                *v += peak * (-d2 * k).exp();
            }
        }
        rgb
    }

    /// The point whose light the robot at arena-centred `p` (cm) senses.
    pub fn sensed_point(&self, p: [f64; 2]) -> [f64; 2] {
        match (self.sensing, self.values) {
            // The pixel at the rounded cm offset: light of round(p) / 4.
            (Sensing::QuarterOffset, LightValues::Integer) => {
                p.map(|v| v.round_ties_even() / PIXELS_PER_CM)
            }
            (Sensing::QuarterOffset, LightValues::Real) => p.map(|v| v / PIXELS_PER_CM),
            // A correctly scaled image: the pixel nearest the true position.
            (Sensing::TruePosition, LightValues::Integer) => {
                p.map(|v| (v * PIXELS_PER_CM).round_ties_even() / PIXELS_PER_CM)
            }
            (Sensing::TruePosition, LightValues::Real) => p,
        }
    }

    /// What the robot at arena-centred `p` (cm) reads, per channel.
    pub fn read(&self, p: [f64; 2]) -> [f64; 3] {
        #[cfg(test)]
        if let Some(f) = self.scripted {
            return f(p);
        }
        let q = self.sensed_point(p);
        match self.values {
            LightValues::Integer => {
                // Each lamp is added to its channel and the pixel rounded after each addition.
                let mut rgb = [0.0f64; 3];
                for &(l, ch, peak, k) in &self.lamps {
                    let d2 = (q[0] - l[0]) * (q[0] - l[0]) + (q[1] - l[1]) * (q[1] - l[1]);
                    if let Some(v) = rgb.get_mut(ch) {
                        *v = (*v + peak * (-d2 * k).exp()).round_ties_even();
                    }
                }
                rgb
            }
            LightValues::Real => self.true_light(q),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::published::Mechanisms;

    fn light(sensing: Sensing, values: LightValues) -> Light {
        let mut c = Config::homeostasis();
        c.published = Mechanisms {
            sensing,
            light: values,
            ..Mechanisms::PUBLISHED
        };
        Light::new(&c)
    }

    #[test]
    fn quarter_offset_senses_a_quarter_of_the_offset() {
        let l = light(Sensing::QuarterOffset, LightValues::Real);
        // At the centre both agree; 100 cm left of it the robot senses the light 25 cm left.
        assert_eq!(l.read([0.0, 0.0]), l.true_light([0.0, 0.0]));
        assert_eq!(l.read([-100.0, 20.0]), l.true_light([-25.0, 5.0]));
        // Hand-computed: the red lamp is at centred (−112, 44); at centred (−100, 20) the
        // robot senses d² = 87² + 39² = 9090, 159.6·exp(−9090/5000) = 25.91.
        let r = l.read([-100.0, 20.0])[0];
        assert!(
            (r - 159.6 * (-9090.0f64 / 5000.0).exp()).abs() < 1e-9,
            "{r}"
        );
        assert!((r - 25.91).abs() < 0.01);
        // At the true position it would read 159.6·exp(−(144 + 576)/5000) = 138.2.
        let t = light(Sensing::TruePosition, LightValues::Real).read([-100.0, 20.0])[0];
        assert!((t - 138.2).abs() < 0.05, "{t}");
    }

    #[test]
    fn integer_light_rounds_position_and_value() {
        let l = light(Sensing::QuarterOffset, LightValues::Integer);
        // (−100.4, 20.5) rounds to (−100, 20) (half to even): red 25.91 rounds to 26; blue,
        // from (112, 4): d² = 137² + 1² = 18770, 159.6·exp(−3.754) = 3.74 → 4.
        assert_eq!(l.read([-100.4, 20.5]), [26.0, 0.0, 4.0]);
        // Blue lamp at centred (112, 4): at the centre d² = 112² + 4² = 12560,
        // 159.6·exp(−2.512) = 12.94 → 13; red: 112² + 44² = 14480 → 8.83 → 9.
        assert_eq!(l.read([0.0, 0.0]), [9.0, 0.0, 13.0]);
        // Sensed ranges over the arena: red about 2–32, blue 3–39 (intended 0–160).
        let (mut rmax, mut bmax, mut rmin) = (0.0f64, 0.0f64, f64::MAX);
        for i in 0..=224 {
            for j in 0..=108 {
                let v = l.read([f64::from(i) - 112.0, f64::from(j) - 54.0]);
                rmax = rmax.max(v[0]);
                rmin = rmin.min(v[0]);
                bmax = bmax.max(v[2]);
            }
        }
        assert_eq!((rmin, rmax, bmax), (2.0, 32.0, 39.0));
    }
}
