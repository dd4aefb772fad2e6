//! The world: arena walls, lamp light, zones, the robot's body and its internal variables.
//!
//! The robot is a zero-mass point with a heading. It moves by [`Motion`] commands (turn, then
//! move straight); a move that would leave the arena stops at the wall. It senses the summed
//! lamp light per colour channel at its position, and the distance to the walls along eight
//! directions (a ring of proximity sensors, saturating at the configured range).

use cogsis_sensors::{HomeostaticVariable, SensorError, Status, Zone};

use crate::config::{Change, Config, Light, MAX_CHANNELS, Need};

/// Directions of the proximity sensors relative to the heading: 0°, ±45°, ±90°, ±135°, 180°
/// (index 0 ahead, then counter-clockwise).
pub const PROXIMITY_ANGLES_DEG: [f64; 8] = [0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -45.0];

/// A motion command: turn by `turn` radians (counter-clockwise positive), then move `forward`
/// cm along the new heading (negative moves backwards).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Turn, radians, applied first.
    pub turn: f64,
    /// Straight move after the turn, cm.
    pub forward: f64,
}

/// The robot's pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position x, cm.
    pub x: f64,
    /// Position y, cm.
    pub y: f64,
    /// Heading, radians, counter-clockwise from +x, kept in (−π, π].
    pub heading: f64,
}

/// Wraps an angle into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    if !a.is_finite() {
        return 0.0;
    }
    let mut r = a % TAU;
    if r <= -PI {
        r += TAU;
    } else if r > PI {
        r -= TAU;
    }
    r
}

/// How channel `name` (at `index` in the configuration's channels) is shown, as weights of
/// red, green and blue: `red`, `green` and `blue` as themselves, `ir` (infrared) as a dark
/// magenta, any other name by its index in a colour of its own.
pub fn display_weights(name: &str, index: usize) -> [f64; 3] {
    const OTHERS: [[f64; 3]; 5] = [
        [0.5, 0.0, 0.5],
        [0.0, 0.5, 0.5],
        [0.5, 0.5, 0.0],
        [0.6, 0.3, 0.0],
        [0.3, 0.3, 0.3],
    ];
    match name {
        "red" => [1.0, 0.0, 0.0],
        "green" => [0.0, 1.0, 0.0],
        "blue" => [0.0, 0.0, 1.0],
        "ir" => [0.5, 0.0, 0.5],
        _ => OTHERS[index % OTHERS.len()],
    }
}

/// The static world of one configuration, with precomputed lamp constants.
#[derive(Debug, Clone)]
pub struct World {
    width: f64,
    height: f64,
    /// (x, y, channel index, peak, 1 / (2 σ²)) per lamp.
    lamps: Vec<(f64, f64, usize, f64, f64)>,
    /// Each need's zone, channels resolved.
    zones: Vec<Zone>,
    /// Per need, the lamp its zone is tied to (`None`: its channel's light).
    zone_lamps: Vec<Option<usize>>,
    /// How much each channel adds to red, green and blue when the light is shown
    /// ([`World::display`]).
    display: [[f64; 3]; MAX_CHANNELS],
    proximity_range: f64,
    /// (cos, sin) of the proximity directions.
    ring: [(f64, f64); 8],
}

impl World {
    /// The world of a (validated) configuration.
    pub fn new(config: &Config) -> Self {
        let lamps = config
            .lamps
            .iter()
            .enumerate()
            .map(|(i, l)| {
                (
                    l.position[0],
                    l.position[1],
                    config.lamp_channel(i).map_or(usize::MAX, |c| c.index()),
                    l.peak,
                    1.0 / (2.0 * l.spread * l.spread),
                )
            })
            .collect();
        let mut ring = [(1.0, 0.0); 8];
        for (r, a) in ring.iter_mut().zip(PROXIMITY_ANGLES_DEG) {
            let (s, c) = a.to_radians().sin_cos();
            *r = (c, s);
        }
        World {
            width: config.arena.width,
            height: config.arena.height,
            lamps,
            zones: (0..config.needs.len())
                .filter_map(|i| config.zone(i))
                .collect(),
            zone_lamps: config.needs.iter().map(|n| n.zone_lamp).collect(),
            display: {
                let mut d = [[0.0; 3]; MAX_CHANNELS];
                for (i, (w, name)) in d.iter_mut().zip(&config.channels).enumerate() {
                    *w = display_weights(name, i);
                }
                d
            },
            proximity_range: config.robot.proximity_range,
            ring,
        }
    }

    /// Arena width, cm.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Arena height, cm.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The light per channel (in the configuration's `channels` order) at (x, y).
    pub fn light(&self, x: f64, y: f64) -> Light {
        let mut rgb = [0.0; MAX_CHANNELS];
        for &(lx, ly, ch, peak, k) in &self.lamps {
            let d2 = (x - lx) * (x - lx) + (y - ly) * (y - ly);
            if let Some(v) = rgb.get_mut(ch) {
                *v += peak * (-d2 * k).exp();
            }
        }
        rgb
    }

    /// The light as red, green and blue for the plots and the replay: the channels named
    /// `red`, `green` and `blue` as themselves, any other channel in a colour of its own
    /// ([`display_weights`]).
    pub fn display(&self, light: &Light) -> [f64; 3] {
        let mut rgb = [0.0; 3];
        for (w, &v) in self.display.iter().zip(light) {
            for (o, &k) in rgb.iter_mut().zip(w) {
                if k != 0.0 {
                    *o += k * v;
                }
            }
        }
        rgb
    }

    /// Whether the robot at (x, y), where the light is `light` (the world's own,
    /// [`World::light`]), is in each need's zone, into `in_zone` (need order): a channel
    /// zone by its channel's light, a zone tied to a lamp by that lamp's light alone.
    pub fn zone_flags(&self, x: f64, y: f64, light: &Light, in_zone: &mut [bool]) {
        for (i, z) in in_zone.iter_mut().enumerate() {
            let Some(zone) = self.zones.get(i) else {
                *z = false;
                continue;
            };
            *z = match self.zone_lamps.get(i).copied().flatten() {
                None => World::in_zone(zone, light),
                Some(k) => self.lamps.get(k).is_some_and(|&(lx, ly, _, peak, w)| {
                    let d2 = (x - lx) * (x - lx) + (y - ly) * (y - ly);
                    ((peak * (-d2 * w).exp()) as f32) > zone.above
                }),
            };
        }
    }

    /// Whether need `need`'s zone is tied to a lamp (the plots then draw no edge for it).
    pub fn zone_is_lamp(&self, need: usize) -> bool {
        self.zone_lamps.get(need).copied().flatten().is_some()
    }

    /// Applies an environment event of `config` ([`crate::config::events`]): a lamp moves,
    /// changes colour, goes out, or a new one appears (and may become a need's zone).
    pub fn apply_change(&mut self, config: &Config, change: &Change) {
        match change {
            Change::MoveLamp { lamp, to } => {
                if let Some(l) = self.lamps.get_mut(*lamp) {
                    l.0 = to[0];
                    l.1 = to[1];
                }
            }
            Change::Recolour { lamp, channel } => {
                if let (Some(l), Some(c)) = (self.lamps.get_mut(*lamp), config.channel(channel)) {
                    l.2 = c.index();
                }
            }
            Change::LampOff { lamp } => {
                if let Some(l) = self.lamps.get_mut(*lamp) {
                    l.3 = 0.0;
                }
            }
            Change::AddLamp { lamp, zone_of } => {
                self.lamps.push((
                    lamp.position[0],
                    lamp.position[1],
                    config
                        .channel(&lamp.channel)
                        .map_or(usize::MAX, |c| c.index()),
                    lamp.peak,
                    1.0 / (2.0 * lamp.spread * lamp.spread),
                ));
                if let Some(need) = zone_of
                    && let Some(i) = config.needs.iter().position(|n| n.name == *need)
                    && let Some(z) = self.zone_lamps.get_mut(i)
                {
                    *z = Some(self.lamps.len() - 1);
                }
            }
        }
    }

    /// Each need's zone ([`Config::zone`]), in need order.
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }

    /// Whether light `light` puts the robot in `zone` (compared in `f32` as a robot's colour
    /// sensor reads it); a NaN reading is in no zone.
    pub fn in_zone(zone: &Zone, light: &Light) -> bool {
        light
            .get(zone.channel)
            .is_some_and(|&v| (v as f32) > zone.above)
    }

    /// Distance from (x, y) along unit direction (dx, dy) to the nearest wall.
    fn ray(&self, x: f64, y: f64, dx: f64, dy: f64) -> f64 {
        let mut t = f64::INFINITY;
        if dx > 1e-12 {
            t = t.min((self.width - x) / dx);
        } else if dx < -1e-12 {
            t = t.min(-x / dx);
        }
        if dy > 1e-12 {
            t = t.min((self.height - y) / dy);
        } else if dy < -1e-12 {
            t = t.min(-y / dy);
        }
        t.max(0.0)
    }

    /// The proximity ring at `pose`: distance to the walls along [`PROXIMITY_ANGLES_DEG`],
    /// saturated at the configured range.
    pub fn proximity(&self, pose: &Pose) -> [f64; 8] {
        let (s, c) = pose.heading.sin_cos();
        let mut out = [0.0; 8];
        for (o, &(rc, rs)) in out.iter_mut().zip(&self.ring) {
            // Rotate the sensor direction by the heading.
            let dx = c * rc - s * rs;
            let dy = s * rc + c * rs;
            *o = self.ray(pose.x, pose.y, dx, dy).min(self.proximity_range);
        }
        out
    }

    /// The nearest wall within the proximity range: its distance (cm) and the bearing of the
    /// nearest point on it relative to the heading (radians in (−π, π], counter-clockwise
    /// positive).
    pub fn nearest_wall(&self, pose: &Pose) -> Option<(f64, f64)> {
        use core::f64::consts::{FRAC_PI_2, PI};
        let walls = [
            (pose.x, PI),
            (self.width - pose.x, 0.0),
            (pose.y, -FRAC_PI_2),
            (self.height - pose.y, FRAC_PI_2),
        ];
        let mut best = walls[0];
        for w in walls {
            if w.0 < best.0 {
                best = w;
            }
        }
        (best.0 <= self.proximity_range)
            .then(|| (best.0.max(0.0), wrap_angle(best.1 - pose.heading)))
    }

    /// Applies `m` to `pose`: turn, then move straight, stopping at a wall.
    pub fn apply(&self, pose: &mut Pose, m: Motion) {
        let turn = if m.turn.is_finite() { m.turn } else { 0.0 };
        let forward = if m.forward.is_finite() {
            m.forward
        } else {
            0.0
        };
        pose.heading = wrap_angle(pose.heading + turn);
        let (s, c) = pose.heading.sin_cos();
        let (dx, dy) = if forward >= 0.0 { (c, s) } else { (-c, -s) };
        let free = self.ray(pose.x, pose.y, dx, dy);
        let d = forward.abs().min(free);
        pose.x = (pose.x + dx * d).clamp(0.0, self.width);
        pose.y = (pose.y + dy * d).clamp(0.0, self.height);
    }
}

/// The internal (homeostatic) variables of the robot, one
/// [`cogsis_sensors::HomeostaticVariable`] per need, stepped once per sensor period
/// ([reference model §4](https://github.com/cogsis-rs/cogsis/blob/main/docs/reference-model.md#4-internal-sensors)) with whether the robot is in the need's zone.
#[derive(Debug, Clone)]
pub struct Internals {
    variables: Vec<HomeostaticVariable>,
    values: Vec<f32>,
}

impl Internals {
    /// Every variable at its start value.
    ///
    /// # Errors
    /// A need's variable parameters are invalid.
    pub fn new(needs: &[Need]) -> Result<Self, SensorError> {
        let variables = needs
            .iter()
            .map(Need::variable)
            .collect::<Result<Vec<_>, _>>()?;
        let values = variables.iter().map(HomeostaticVariable::value).collect();
        Ok(Internals { variables, values })
    }

    /// Current values, in need order.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// One sensor period, `in_zone[i]` saying whether the robot is in need `i`'s zone;
    /// returns the first need that has failed.
    pub fn update(&mut self, in_zone: &[bool]) -> Option<usize> {
        let mut failed = None;
        for (i, ((var, value), &z)) in self
            .variables
            .iter_mut()
            .zip(&mut self.values)
            .zip(in_zone)
            .enumerate()
        {
            // A boolean step of a validated variable cannot fail.
            let status = var.step(z).unwrap_or(Status::Alive);
            *value = var.value();
            if failed.is_none() && status == Status::Failed {
                failed = Some(i);
            }
        }
        failed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lamp_light_matches_reference_formula() {
        let c = Config::homeostasis();
        let w = World::new(&c);
        let at_red = w.light(0.0, 98.0);
        assert!((at_red[0] - 159.6).abs() < 1e-9);
        assert!(at_red[2] < 0.01); // the blue lamp is 227 cm away
        // I(d) = 159.6 exp(-d^2/5000) at d = 50.
        let r = w.light(30.0, 58.0); // d^2 = 900 + 1600 = 2500
        assert!((r[0] - 159.6 * (-0.5f64).exp()).abs() < 1e-9);
        // Charging zone radius: blue > 30 where d < sqrt(5000 ln(159.6/30)) ≈ 91.4 cm.
        assert!(World::in_zone(&w.zones()[1], &w.light(224.0 - 91.0, 58.0)));
        assert!(!World::in_zone(&w.zones()[1], &w.light(224.0 - 92.0, 58.0)));
    }

    #[test]
    fn walls_stop_motion_and_proximity_sees_them() {
        let w = World::new(&Config::conflict());
        let mut p = Pose {
            x: 5.0,
            y: 50.0,
            heading: core::f64::consts::PI,
        };
        let prox = w.proximity(&p);
        let (d, bearing) = w.nearest_wall(&p).unwrap();
        assert!((d - 5.0).abs() < 1e-9 && bearing.abs() < 1e-9); // dead ahead
        let centre = Pose {
            x: 112.0,
            y: 54.0,
            heading: 0.0,
        };
        assert_eq!(w.nearest_wall(&centre), None);
        assert!((prox[0] - 5.0).abs() < 1e-9); // wall ahead at 5 cm
        assert!((prox[4] - 30.0).abs() < 1e-9); // behind: saturated
        w.apply(
            &mut p,
            Motion {
                turn: 0.0,
                forward: 20.0,
            },
        );
        assert!(p.x.abs() < 1e-9 && (p.y - 50.0).abs() < 1e-9);
        w.apply(
            &mut p,
            Motion {
                turn: f64::NAN,
                forward: -3.0,
            },
        );
        assert!((p.x - 3.0).abs() < 1e-9);
    }

    #[test]
    fn internals_follow_table_and_fail() {
        let c = Config::conflict();
        let mut s = Internals::new(&c.needs).unwrap();
        let w = World::new(&c);
        let zones = |rgb: &Light| {
            [
                World::in_zone(&w.zones()[0], rgb),
                World::in_zone(&w.zones()[1], rgb),
            ]
        };
        let dark = zones(&[0.0; MAX_CHANNELS]);
        assert_eq!(dark, [false, false]);
        // Charge 5.0 drains 0.1 per period and fails below 0.1 (in f32 after 49 periods).
        let mut periods = 0;
        while s.update(&dark).is_none() {
            periods += 1;
            assert!(periods < 100);
        }
        assert_eq!(s.update(&dark), Some(1));
        assert!((48..=49).contains(&periods), "{periods}");
        assert_eq!(s.values()[0], 10.0); // clamped at the lower limit
        // Under the lamp: charge +0.3 - 0.1, temperature +1.3 - 0.8.
        let mut s = Internals::new(&c.needs).unwrap();
        let mut red = [0.0; MAX_CHANNELS];
        red[0] = 159.6;
        let lit = zones(&red);
        assert_eq!(lit, [true, true]);
        s.update(&lit);
        assert!((s.values()[1] - 5.2).abs() < 1e-6);
        assert!((s.values()[0] - 10.5).abs() < 1e-6);
        let mut bad = c.needs.clone();
        bad[0].min = 70.0;
        assert!(Internals::new(&bad).is_err());
    }

    #[test]
    fn wrap() {
        use core::f64::consts::PI;
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert_eq!(wrap_angle(f64::INFINITY), 0.0);
    }
}
