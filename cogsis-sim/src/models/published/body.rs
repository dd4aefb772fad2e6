//! The robot's body in the published model: an arena-centred position in cm (y up), a logo
//! heading (degrees, 0 = north, clockwise, as the published turtle graphics keep it), turtle
//! moves, and the walls (mechanism 8).
//!
//! The published code has no hard wall. A soft box `wall_margin` inside the walls is checked
//! at the start of each tick and inside every forward or backward move, with a look-ahead
//! point whose axes are swapped relative to the logo heading (it steps by (cos h, sin h)
//! where the move goes (sin h, cos h)). Corners are tested first and set a fixed heading
//! (bottom-right 290°, top-right 200°, bottom-left 45°, top-left 135°) for some headings;
//! sides mirror the heading only if it points outwards; either is followed by an unchecked
//! step of the forward step's length, and the requested move is refused. A robot whose
//! heading is exactly 0 in a top corner box walks north for ever: here the robot is kept
//! inside the arena instead and each step it would have taken outside is counted as an
//! escape. Switched off, the walls are hard and the robot turns away within the margin as
//! `robot.wall_turn` says.

use crate::config::WallTurn;
use crate::models::published::mechanisms::Walls;

/// Wraps degrees into [0, 360), rounded to 1e-10 degrees as the turtle's `heading()`.
pub fn norm_deg(h: f64) -> f64 {
    if !h.is_finite() {
        return 0.0;
    }
    let r = (h.rem_euclid(360.0) * 1e10).round() / 1e10;
    if r >= 360.0 { r - 360.0 } else { r }
}

/// The robot's pose and its wall rules.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Position x, arena-centred cm.
    pub x: f64,
    /// Position y, arena-centred cm, up.
    pub y: f64,
    /// Logo heading, degrees in [0, 360): 0 north, 90 east.
    pub heading: f64,
    half: [f64; 2],
    margin: f64,
    step: f64,
    walls: Walls,
    turn: WallTurn,
    /// Unchecked steps that would have left the arena (the robot was kept inside).
    pub escapes: u32,
}

impl Body {
    /// A body at (x, y) with `heading`, in an arena `width` × `height` cm, with the wall
    /// margin, the forward step (the length of the walls' unchecked step) and the wall rules.
    pub fn new(
        pose: (f64, f64, f64),
        arena: [f64; 2],
        margin: f64,
        step: f64,
        walls: Walls,
        turn: WallTurn,
    ) -> Self {
        Body {
            x: pose.0,
            y: pose.1,
            heading: norm_deg(pose.2),
            half: [arena[0] / 2.0, arena[1] / 2.0],
            margin,
            step,
            walls,
            turn,
            escapes: 0,
        }
    }

    /// Turns left (counter-clockwise) by `deg`.
    pub fn lt(&mut self, deg: f64) {
        self.heading = norm_deg(self.heading - deg);
    }

    /// Turns right (clockwise) by `deg`.
    pub fn rt(&mut self, deg: f64) {
        self.heading = norm_deg(self.heading + deg);
    }

    /// Moves `d` cm along the heading (negative: backwards) with no wall check, kept inside
    /// the arena (a step that would leave it counts as an escape).
    pub fn raw_move(&mut self, d: f64) {
        let (s, c) = self.heading.to_radians().sin_cos();
        let (x, y) = (self.x + d * s, self.y + d * c);
        let (hx, hy) = (self.half[0], self.half[1]);
        if x.abs() > hx || y.abs() > hy {
            self.escapes = self.escapes.saturating_add(1);
        }
        self.x = x.clamp(-hx, hx);
        self.y = y.clamp(-hy, hy);
    }

    /// A forward move of `d` cm through the wall rules; `false` if the walls refused it.
    pub fn fd(&mut self, d: f64) -> bool {
        self.moved(d, false)
    }

    /// A backward move of `d` cm through the wall rules; `false` if the walls refused it.
    pub fn bk(&mut self, d: f64) -> bool {
        self.moved(d, true)
    }

    /// The wall check at the start of a tick (no look-ahead).
    pub fn check_walls(&mut self) {
        match self.walls {
            Walls::SoftBox => {
                self.soft_box(0.0, false);
            }
            Walls::Intended => self.turn_away(false),
        }
    }

    fn moved(&mut self, d: f64, back: bool) -> bool {
        match self.walls {
            Walls::SoftBox => {
                if self.soft_box(d, back) {
                    return false;
                }
                self.raw_move(if back { -d } else { d });
                true
            }
            Walls::Intended => {
                self.turn_away(back);
                self.hard_move(if back { -d } else { d });
                true
            }
        }
    }

    /// The published soft box: `true` if it took over (turned, stepped unchecked) and the
    /// requested move is refused.
    fn soft_box(&mut self, distance: f64, invert: bool) -> bool {
        let right = self.half[0] - self.margin;
        let (left, top) = (-right, self.half[1] - self.margin);
        let bottom = -top;
        let mut hd = self.heading;
        if invert {
            hd += 180.0;
            if hd > 360.0 {
                hd -= 360.0;
            }
        }
        // The look-ahead with the axes swapped relative to the logo heading.
        let (s, c) = hd.to_radians().sin_cos();
        let (x, y) = (self.x + distance * c, self.y + distance * s);
        let step = if invert { -self.step } else { self.step };
        // Corners first.
        let corner = if x > right && y < bottom {
            Some((0.0 < hd && hd < 270.0, 290.0))
        } else if x > right && y > top {
            Some((hd > 270.0 || (0.0 < hd && hd < 180.0), 200.0))
        } else if x < left && y < bottom {
            Some((hd > 90.0, 45.0))
        } else if x < left && y > top {
            Some((hd > 270.0, 135.0))
        } else {
            None
        };
        if let Some((reset, heading)) = corner {
            if reset {
                self.heading = heading;
            }
            self.raw_move(step);
            return true;
        }
        // Sides: mirror only a heading that points outwards.
        if x > right && 0.0 < hd && hd < 180.0 {
            if hd <= 90.0 {
                self.lt(2.0 * hd);
            } else {
                self.rt(2.0 * (180.0 - hd));
            }
        } else if x < left && 180.0 < hd && hd < 360.0 {
            if hd <= 270.0 {
                self.lt(2.0 * (hd - 180.0));
            } else {
                self.rt(2.0 * (360.0 - hd));
            }
        } else if y < bottom && 90.0 < hd && hd < 270.0 {
            if hd > 180.0 {
                self.rt(2.0 * (270.0 - hd));
            } else {
                self.lt(2.0 * (hd - 90.0));
            }
        } else if y > top && !(90.0..=270.0).contains(&hd) {
            if hd < 90.0 {
                self.rt(2.0 * (90.0 - hd));
            } else {
                self.lt(2.0 * (hd - 270.0));
            }
        } else {
            return false;
        }
        self.raw_move(step);
        true
    }

    /// The intended walls: within the margin of a wall that the motion points at, turn away
    /// (mirror or face away).
    fn turn_away(&mut self, back: bool) {
        let motion = if back {
            norm_deg(self.heading + 180.0)
        } else {
            self.heading
        };
        let (s, c) = motion.to_radians().sin_cos();
        let (hx, hy) = (self.half[0], self.half[1]);
        // (near the wall, moving towards it, mirror axis vertical?, inward normal heading)
        let walls = [
            (self.x > hx - self.margin, s > 1e-12, true, 270.0),
            (self.x < -hx + self.margin, s < -1e-12, true, 90.0),
            (self.y > hy - self.margin, c > 1e-12, false, 180.0),
            (self.y < -hy + self.margin, c < -1e-12, false, 0.0),
        ];
        for (near, towards, vertical, inward) in walls {
            if near && towards {
                self.heading = match self.turn {
                    WallTurn::Reflect if vertical => norm_deg(360.0 - self.heading),
                    WallTurn::Reflect => norm_deg(180.0 - self.heading),
                    WallTurn::FaceAway if back => norm_deg(inward + 180.0),
                    WallTurn::FaceAway => inward,
                };
                return;
            }
        }
    }

    /// A move stopped by the hard walls.
    fn hard_move(&mut self, d: f64) {
        let (s, c) = self.heading.to_radians().sin_cos();
        let (hx, hy) = (self.half[0], self.half[1]);
        self.x = (self.x + d * s).clamp(-hx, hx);
        self.y = (self.y + d * c).clamp(-hy, hy);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(x: f64, y: f64, h: f64) -> Body {
        Body::new(
            (x, y, h),
            [224.0, 108.0],
            10.0,
            5.0,
            Walls::SoftBox,
            WallTurn::Reflect,
        )
    }

    fn near(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn logo_headings_move_north_and_east() {
        let mut b = body(0.0, 0.0, 0.0);
        b.raw_move(5.0);
        assert!(near(b.x, 0.0) && near(b.y, 5.0));
        b.rt(90.0);
        b.raw_move(5.0);
        assert!(near(b.x, 5.0) && near(b.y, 5.0));
        b.lt(180.0);
        assert!(near(b.heading, 270.0));
        assert!(near(norm_deg(-35.0), 325.0) && norm_deg(360.0) == 0.0);
    }

    #[test]
    fn look_ahead_axes_are_swapped() {
        // Heading east (90°) at x = 100 (2 cm from the box edge at 102): the true step of 5 cm
        // would cross the edge, but the look-ahead goes north (cos 90° = 0 in x) and sees
        // nothing: the move happens, past the box edge.
        let mut b = body(100.0, 0.0, 90.0);
        assert!(b.fd(5.0));
        assert!(near(b.x, 105.0));
        // Heading north at y = 40 below the top edge (44): the look-ahead steps (cos 0, sin 0)
        // = (1, 0) in x, so it misses the top edge and the robot steps to 45.
        let mut b = body(0.0, 40.0, 0.0);
        assert!(b.fd(5.0));
        assert!(near(b.y, 45.0));
        // Now inside the box at y = 45 heading north: the top side mirrors the heading to 180
        // and steps 5 cm south unchecked; the move is refused.
        assert!(!b.fd(5.0));
        assert!(near(b.heading, 180.0) && near(b.y, 40.0));
    }

    #[test]
    fn sides_mirror_only_outward_headings() {
        // Right side, heading 60 (outwards): mirrored to 300, then an unchecked step.
        let mut b = body(105.0, 0.0, 60.0);
        assert!(!b.fd(5.0));
        assert!(near(b.heading, 300.0));
        assert!(near(b.x, 105.0 + 5.0 * 300f64.to_radians().sin()));
        // Right side, heading 240 (inwards): no rule fires, the move happens.
        let mut b = body(105.0, 0.0, 240.0);
        assert!(b.fd(5.0));
        // Left side heading 200 → 160; bottom heading 135 → 45; top heading 300 → 240.
        let mut b = body(-105.0, 0.0, 200.0);
        b.check_walls();
        assert!(near(b.heading, 160.0));
        let mut b = body(0.0, -50.0, 135.0);
        b.check_walls();
        assert!(near(b.heading, 45.0));
        let mut b = body(0.0, 50.0, 300.0);
        b.check_walls();
        assert!(near(b.heading, 240.0));
    }

    #[test]
    fn corner_boxes_set_fixed_headings() {
        for (x, y, h, want) in [
            (105.0, -50.0, 100.0, 290.0), // bottom-right
            (105.0, 50.0, 10.0, 200.0),   // top-right
            (-105.0, -50.0, 180.0, 45.0), // bottom-left
            (-105.0, 50.0, 300.0, 135.0), // top-left
        ] {
            let mut b = body(x, y, h);
            b.check_walls();
            assert!(near(b.heading, want), "{x} {y}: {}", b.heading);
        }
        // Headings the corner keeps: top-right [180, 270] and exactly 0.
        let mut b = body(105.0, 50.0, 225.0);
        b.check_walls();
        assert!(near(b.heading, 225.0));
    }

    #[test]
    fn heading_zero_in_a_top_corner_escapes_and_is_kept_inside() {
        // The corner rule fires before the top side and keeps heading 0: every check steps
        // north unchecked. The robot stays inside and the escapes are counted.
        let mut b = body(108.0, 45.0, 0.0);
        for _ in 0..5 {
            b.check_walls();
        }
        assert!(near(b.heading, 0.0));
        assert!(near(b.y, 54.0) && b.escapes == 4, "{} {}", b.y, b.escapes);
    }

    #[test]
    fn backward_moves_reverse_the_tested_heading() {
        // Heading 270 (west) backing towards the right side: tested as 90, mirrored on the
        // real heading to 90, and the unchecked step is backwards (west, away from the wall).
        let mut b = body(105.0, 0.0, 270.0);
        assert!(!b.bk(5.0));
        assert!(near(b.heading, 90.0) && near(b.x, 100.0));
    }

    #[test]
    fn intended_walls_are_hard_and_turn_away() {
        let mut b = Body::new(
            (108.0, 0.0, 90.0),
            [224.0, 108.0],
            10.0,
            5.0,
            Walls::Intended,
            WallTurn::Reflect,
        );
        assert!(b.fd(10.0));
        assert!(near(b.heading, 270.0) && near(b.x, 98.0));
        let mut b = Body::new(
            (0.0, 50.0, 30.0),
            [224.0, 108.0],
            10.0,
            5.0,
            Walls::Intended,
            WallTurn::FaceAway,
        );
        b.check_walls();
        assert!(near(b.heading, 180.0));
        let mut b = Body::new(
            (0.0, 40.0, 0.0),
            [224.0, 108.0],
            10.0,
            5.0,
            Walls::Intended,
            WallTurn::Reflect,
        );
        assert!(b.fd(30.0));
        assert!(near(b.y, 54.0), "stopped at the wall: {}", b.y);
    }
}
