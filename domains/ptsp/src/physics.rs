//! The ship's physics, one tick at a time, as the 2012 PTSP competition framework computes it.
//!
//! One tick of action `a` (see `/work/shared/notes/PTSP.md` §1.2 and the framework's `Ship.update`):
//! 1. Before the clock starts, action 0 does nothing; the first other action starts it.
//! 2. The heading turns by `turn(a) * STEER_STEP` (+ is clockwise on screen, `y` pointing down).
//! 3. `v' = (v + THRUST * d * thrust(a)) * FRICTION`, then `p' = p + v'`.
//! 4. `p'` is clamped into the map, one axis only (the framework's `else if` chain). A ship moving
//!    towards the map's edge always has a contact point outside it first, so the clamp hardly shows.
//! 5. The 16 contact points around the *unclamped* `p'` are tested: a point collides when its rounded
//!    pixel is an obstacle or outside the map, and it only counts when the direction from the clamped
//!    `p'` to it is within 60 degrees of `v'` (dot product of the unit vectors `> 0.5`), which lets the
//!    ship slide along walls. The first counting point decides: outside the map or an obstacle in a
//!    vertical wall (more obstacle neighbours above and below than left and right) negates the *old*
//!    `v.x`, any other obstacle negates the old `v.y`; then `v *= COLLISION_SPEED_RED` and the position
//!    stays. Without a collision, `p = p'` and `v = v'`.
//! 6. Waypoints within `WAYPOINT_PICKUP` (strictly) of the position are collected, each resetting the
//!    step counter; then the counters tick and the game ends when every waypoint is collected (won) or
//!    the counter reaches 0 (lost).
//!
//! On our maps this reproduces the framework's Java code bit for bit, tick by tick (see the crate's
//! README for how that was checked). Rounding is Java's `Math.round`, `floor(x + 0.5)`. The contact points keep the orientation they were
//! created with (the first straight up, then every 22.5 degrees clockwise), as the real game's ship does:
//! they do not turn with the heading.

use crate::map::PtspMap;

/// Radians turned per tick by a turning action (3 degrees).
pub const STEER_STEP: f64 = std::f64::consts::PI / 60.0;
/// Speed added per tick along the heading while thrusting (`T * 0.05 / 2` with `T = 1`).
pub const THRUST: f64 = 0.025;
/// The velocity is multiplied by this every tick.
pub const FRICTION: f64 = 0.99;
/// The old velocity is multiplied by this on a collision.
pub const COLLISION_SPEED_RED: f64 = 0.25;
/// The ship's radius in pixels.
pub const SHIP_RADIUS: f64 = 3.0;
/// A waypoint's radius in pixels.
pub const WAYPOINT_RADIUS: f64 = 4.0;
/// A waypoint is collected when the ship's centre is strictly closer than this.
pub const WAYPOINT_PICKUP: f64 = SHIP_RADIUS + WAYPOINT_RADIUS;
/// The radius of the ship's 16 contact points (1.5 ship radii).
pub const CONTACT_RADIUS: f64 = 1.5 * SHIP_RADIUS;
/// The number of contact points.
pub const CONTACT_POINTS: usize = 16;
/// The speed constant thrust tends to: `FRICTION * THRUST / (1 - FRICTION)`, 2.475 px/tick.
pub const TERMINAL_SPEED: f64 = FRICTION * THRUST / (1.0 - FRICTION);

/// The six actions, codes as in the framework's `Controller`.
pub const ACTION_NAMES: [&str; 6] = ["NO_FRONT", "NO_LEFT", "NO_RIGHT", "THR_FRONT", "THR_LEFT", "THR_RIGHT"];

/// The steps allowed to reach the next waypoint on a map with `waypoints` waypoints
/// (the framework's `getStepsPerWaypoints`: 700 for 30, 550 for 40, 400 for 50, 1000 otherwise).
pub fn steps_per_waypoint(waypoints: usize) -> i32 {
    match waypoints {
        30 => 700,
        40 => 550,
        50 => 400,
        _ => 1000,
    }
}

/// The turn of action `a`: -1 left, +1 right, 0 straight (codes outside `0..6` act as 0).
pub fn turn(a: u32) -> i32 {
    match a {
        1 | 4 => -1,
        2 | 5 => 1,
        _ => 0,
    }
}

/// Whether action `a` thrusts.
pub fn thrusts(a: u32) -> bool {
    matches!(a, 3..=5)
}

/// Java's `Math.round` for the coordinates that occur here.
#[inline]
pub fn java_round(x: f64) -> i64 {
    (x + 0.5).floor() as i64
}

/// The ship and the episode's counters: a flat `Copy` value of 80 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PtspState {
    /// Position in pixels.
    pub pos: [f64; 2],
    /// Velocity in pixels per tick.
    pub vel: [f64; 2],
    /// Heading, a unit vector; `(0, -1)` (up) at the start.
    pub dir: [f64; 2],
    /// Bit `i` is set once waypoint `i` (map order) is collected.
    pub collected: u64,
    /// Steps left to reach the next waypoint; the game is lost when it reaches 0.
    pub steps_left: i32,
    /// The competition's time: ticks since the clock started.
    pub time: u32,
    /// Ticks in which a collision happened.
    pub collisions: u32,
    /// Ticks played before the clock started (all with action 0).
    pub idle: u32,
    /// Whether the clock has started (the first action other than 0 starts it).
    pub started: bool,
    /// Whether the last tick collided.
    pub collided: bool,
    /// Whether the game is over.
    pub over: bool,
    /// Whether the game was won (all waypoints collected).
    pub won: bool,
}

impl PtspState {
    /// The number of waypoints collected.
    pub fn waypoints_collected(&self) -> u32 {
        self.collected.count_ones()
    }

    /// Whether waypoint `i` has been collected.
    pub fn is_collected(&self, i: usize) -> bool {
        i < 64 && self.collected & (1 << i) != 0
    }

    /// The speed in pixels per tick.
    pub fn speed(&self) -> f64 {
        (self.vel[0] * self.vel[0] + self.vel[1] * self.vel[1]).sqrt()
    }
}

/// A pixel's collision class, precomputed.
const FREE: u8 = 0;
/// Negates `v.x` (outside the map, or a vertical wall).
const FLIP_X: u8 = 1;
/// Negates `v.y`.
const FLIP_Y: u8 = 2;

/// Just above `WAYPOINT_PICKUP` squared: no distance whose square is beyond it can be below 7.
const PICKUP_SQUARED_BOUND: f64 = WAYPOINT_PICKUP * WAYPOINT_PICKUP * (1.0 + 1e-12);

/// The immutable part of the physics: the collision grid, the contact points and the waypoints.
#[derive(Clone, Debug)]
pub struct Physics {
    width: i64,
    height: i64,
    /// Collision class of each pixel, row-major.
    class: Vec<u8>,
    /// For a ship whose (unclamped) position rounds to this pixel, bit `i` is set when contact point `i`
    /// can land on an obstacle or outside the map; 0 means no collision is possible.
    near: Vec<u16>,
    contact: [[f64; 2]; CONTACT_POINTS],
    cos_steer: f64,
    sin_steer: f64,
    waypoints: Vec<[f64; 2]>,
    start: [f64; 2],
    steps_per_waypoint: i32,
}

impl Physics {
    /// The physics of `map`.
    pub fn new(map: &PtspMap) -> Physics {
        let (w, h) = (map.width() as i64, map.height() as i64);
        let mut class = vec![FREE; (w * h) as usize];
        for y in 0..h {
            for x in 0..w {
                if map.is_obstacle(x, y) {
                    // Map.isCollisionUpDown: neighbours inside the map only, the cell itself counted in both.
                    let inside = |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && map.is_obstacle(x, y);
                    let up_down = 1 + inside(x, y + 1) as u32 + inside(x, y - 1) as u32;
                    let left_right = 1 + inside(x + 1, y) as u32 + inside(x - 1, y) as u32;
                    class[(y * w + x) as usize] = if up_down > left_right { FLIP_X } else { FLIP_Y };
                }
            }
        }
        let mut contact = [[0.0; 2]; CONTACT_POINTS];
        contact[0] = [0.0 * CONTACT_RADIUS, -CONTACT_RADIUS];
        let angle = 2.0 * std::f64::consts::PI / CONTACT_POINTS as f64;
        let (c, s) = (angle.cos(), angle.sin());
        for i in 1..CONTACT_POINTS {
            let [x, y] = contact[i - 1];
            contact[i] = [x * c - y * s, x * s + y * c];
        }
        let near = near_masks(map, &contact);
        let waypoints = map.waypoints().iter().map(|&(x, y)| [x as f64, y as f64]).collect::<Vec<_>>();
        let (sx, sy) = map.start();
        Physics {
            width: w,
            height: h,
            class,
            near,
            contact,
            cos_steer: STEER_STEP.cos(),
            sin_steer: STEER_STEP.sin(),
            steps_per_waypoint: steps_per_waypoint(waypoints.len()),
            waypoints,
            start: [sx as f64, sy as f64],
        }
    }

    /// The state at the start of an episode: at the start pixel, at rest, heading up, clock stopped.
    pub fn initial_state(&self) -> PtspState {
        PtspState {
            pos: self.start,
            vel: [0.0, 0.0],
            dir: [0.0, -1.0],
            collected: 0,
            steps_left: self.steps_per_waypoint,
            time: 0,
            collisions: 0,
            idle: 0,
            started: false,
            collided: false,
            over: false,
            won: false,
        }
    }

    /// The waypoint positions in pixels, in the map's order.
    pub fn waypoints(&self) -> &[[f64; 2]] {
        &self.waypoints
    }

    /// The steps allowed per waypoint on this map.
    pub fn steps_per_waypoint(&self) -> i32 {
        self.steps_per_waypoint
    }

    /// A bit mask with one bit per waypoint.
    pub fn all_collected(&self) -> u64 {
        if self.waypoints.len() >= 64 { u64::MAX } else { (1u64 << self.waypoints.len()) - 1 }
    }

    /// Plays one physics tick of action `a` (codes `0..6`; others act as 0). Does nothing once over.
    ///
    /// Before the clock starts, action 0 only counts an idle tick; after `steps_per_waypoint` idle ticks
    /// the game is lost. (The framework waits forever for the first move; the cap is ours, so that an
    /// episode always ends.)
    pub fn step(&self, s: &mut PtspState, a: u32) {
        if s.over {
            return;
        }
        let a = if a < 6 { a } else { 0 };
        if !s.started {
            if a == 0 {
                s.idle += 1;
                if s.idle as i64 >= self.steps_per_waypoint as i64 {
                    s.over = true;
                }
                return;
            }
            s.started = true;
        }
        let t = turn(a);
        if t != 0 {
            let sin = if t > 0 { self.sin_steer } else { -self.sin_steer };
            let [x, y] = s.dir;
            s.dir = [x * self.cos_steer - y * sin, x * sin + y * self.cos_steer];
        }
        let mut v = s.vel;
        if thrusts(a) {
            v[0] += s.dir[0] * THRUST;
            v[1] += s.dir[1] * THRUST;
        }
        v[0] *= FRICTION;
        v[1] *= FRICTION;
        let raw = [s.pos[0] + v[0], s.pos[1] + v[1]];
        let mut p = raw;
        let (max_x, max_y) = ((self.width - 1) as f64, (self.height - 1) as f64);
        if p[0] > max_x {
            p[0] = max_x;
        } else if p[0] < 0.0 {
            p[0] = 0.0;
        } else if p[1] > max_y {
            p[1] = max_y;
        } else if p[1] < 0.0 {
            p[1] = 0.0;
        }
        match self.collision(raw, p, v) {
            FREE => {
                s.pos = p;
                s.vel = v;
                s.collided = false;
            }
            class => {
                if class == FLIP_X {
                    s.vel[0] = -s.vel[0];
                } else {
                    s.vel[1] = -s.vel[1];
                }
                s.vel[0] *= COLLISION_SPEED_RED;
                s.vel[1] *= COLLISION_SPEED_RED;
                s.collided = true;
                s.collisions += 1;
            }
        }
        let mut left = self.all_collected() & !s.collected;
        while left != 0 {
            let i = left.trailing_zeros() as usize;
            left &= left - 1;
            let [wx, wy] = self.waypoints[i];
            let (dx, dy) = (wx - s.pos[0], wy - s.pos[1]);
            let d2 = dx * dx + dy * dy;
            // The square filters cheaply; the root decides exactly as the framework does.
            if d2 < PICKUP_SQUARED_BOUND && d2.sqrt() < WAYPOINT_PICKUP {
                s.collected |= 1 << i;
                s.steps_left = self.steps_per_waypoint;
            }
        }
        s.steps_left -= 1;
        s.time += 1;
        if s.collected == self.all_collected() {
            s.over = true;
            s.won = true;
        } else if s.steps_left <= 0 {
            s.over = true;
        }
    }

    /// The collision class of the move to `raw` (unclamped) / `p` (clamped) with velocity `v`.
    #[inline]
    fn collision(&self, raw: [f64; 2], p: [f64; 2], v: [f64; 2]) -> u8 {
        let (cx, cy) = (java_round(raw[0]), java_round(raw[1]));
        let candidates = if cx >= 0 && cy >= 0 && cx < self.width && cy < self.height {
            self.near[(cy * self.width + cx) as usize]
        } else {
            u16::MAX
        };
        if candidates == 0 {
            return FREE;
        }
        let speed = (v[0] * v[0] + v[1] * v[1]).sqrt();
        if speed == 0.0 {
            // The framework normalises a zero vector to NaN, and a NaN dot product never counts.
            return FREE;
        }
        let vn = [v[0] / speed, v[1] / speed];
        // The points that cannot touch anything are skipped; the others go in the framework's order.
        let mut bits = candidates;
        while bits != 0 {
            let r = &self.contact[bits.trailing_zeros() as usize];
            bits &= bits - 1;
            let q = [r[0] + raw[0], r[1] + raw[1]];
            let class = self.class_at(java_round(q[0]), java_round(q[1]));
            if class == FREE {
                continue;
            }
            let to = [q[0] - p[0], q[1] - p[1]];
            let m = (to[0] * to[0] + to[1] * to[1]).sqrt();
            let tn = [to[0] / m, to[1] / m];
            if vn[0] * tn[0] + vn[1] * tn[1] > 0.5 {
                return class;
            }
        }
        FREE
    }

    #[inline]
    fn class_at(&self, x: i64, y: i64) -> u8 {
        if x < 0 || y < 0 || x >= self.width || y >= self.height {
            FLIP_X
        } else {
            self.class[(y * self.width + x) as usize]
        }
    }

    /// Whether a ship centred at `(x, y)` touches nothing with any of its contact points, ignoring the
    /// direction test (the framework's `checkCollisionInPosition`, negated).
    pub fn is_clear(&self, x: f64, y: f64) -> bool {
        self.contact.iter().all(|r| self.class_at(java_round(r[0] + x), java_round(r[1] + y)) == FREE)
    }

    /// Width of the map in pixels.
    pub fn width(&self) -> usize {
        self.width as usize
    }

    /// Height of the map in pixels.
    pub fn height(&self) -> usize {
        self.height as usize
    }
}

/// For each pixel `c`, the contact points that can land on an obstacle or outside the map when the
/// ship's position rounds to `c`.
///
/// With `round(x) = floor(x + 0.5)`, `round(a + r) - round(a)` is `floor(r)` or `floor(r) + 1`, so contact
/// point `r` lands in one of four pixels around `c + floor(r)`; the point is a candidate when any of them
/// is an obstacle or outside.
fn near_masks(map: &PtspMap, contact: &[[f64; 2]; CONTACT_POINTS]) -> Vec<u16> {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let offsets: Vec<(i64, i64)> = contact.iter().map(|r| (r[0].floor() as i64, r[1].floor() as i64)).collect();
    let mut out = vec![0u16; (w * h) as usize];
    for y in 0..h {
        for x in 0..w {
            let mut mask = 0u16;
            for (i, &(ox, oy)) in offsets.iter().enumerate() {
                let hit =
                    [(0, 0), (1, 0), (0, 1), (1, 1)].iter().any(|&(dx, dy)| map.is_obstacle(x + ox + dx, y + oy + dy));
                if hit {
                    mask |= 1 << i;
                }
            }
            out[(y * w + x) as usize] = mask;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The framework's test over all 16 points, without the candidate masks.
    fn collision_reference(ph: &Physics, raw: [f64; 2], p: [f64; 2], v: [f64; 2]) -> u8 {
        let speed = (v[0] * v[0] + v[1] * v[1]).sqrt();
        if speed == 0.0 {
            return FREE;
        }
        let vn = [v[0] / speed, v[1] / speed];
        for r in &ph.contact {
            let q = [r[0] + raw[0], r[1] + raw[1]];
            let class = ph.class_at(java_round(q[0]), java_round(q[1]));
            if class == FREE {
                continue;
            }
            let to = [q[0] - p[0], q[1] - p[1]];
            let m = (to[0] * to[0] + to[1] * to[1]).sqrt();
            if vn[0] * (to[0] / m) + vn[1] * (to[1] / m) > 0.5 {
                return class;
            }
        }
        FREE
    }

    #[test]
    fn candidate_masks_never_change_the_collision_test() {
        let mut map = PtspMap::blank(60, 50).unwrap();
        map.fill_rect(20, 10, 26, 40, b'@');
        map.fill_rect(30, 20, 50, 24, b'T');
        map.set(40, 35, b'@');
        let ph = Physics::new(&map);
        // A fixed, dense sweep of positions (fractional offsets included) and directions.
        let mut checked = 0;
        for yi in 0..520 {
            for xi in 0..620 {
                let raw = [xi as f64 * 0.1 - 1.0, yi as f64 * 0.1 - 1.0];
                let k = (xi * 7 + yi * 13) % 16;
                let angle = k as f64 * std::f64::consts::PI / 8.0 + 0.1;
                let v = [angle.cos() * 1.5, angle.sin() * 1.5];
                let p = [raw[0].clamp(0.0, 59.0), raw[1]];
                assert_eq!(ph.collision(raw, p, v), collision_reference(&ph, raw, p, v), "at {raw:?} v {v:?}");
                checked += 1;
            }
        }
        assert_eq!(checked, 520 * 620);
    }
}
