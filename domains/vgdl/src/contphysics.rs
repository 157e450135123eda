//! GVGAI's `ContinuousPhysics` for one sprite: passive movement along the orientation at `(int) speed` pixels,
//! gravity and friction, and active movement that adds an acceleration to the velocity (orientation times
//! speed). `physics.rs` hands a `physicstype=CONT` sprite's moves to it; the rest of continuous physics (the
//! avatars, walkers and collision search) is in `continuous/`.

use crate::def::Props;
use crate::state::Sprite;
use crate::values::Dir;

/// How far outside the level a position may go (far beyond any level's pixels, far from overflow).
const POS_LIMIT: i64 = 1 << 30;

/// `VGDLSprite._updatePos`, which both physics use: a cooldown-gated translation by `speed_px` pixels (the
/// sprite's own speed if 0) along `dir`, each component truncated.
#[inline]
pub(crate) fn update_pos(p: &Props, s: &mut Sprite, dir: Dir, speed_px: i32) -> bool {
    let mut speed = speed_px;
    if speed == 0 {
        speed = s.speed as i32;
        if speed == 0 {
            return false;
        }
    }
    if p.cooldown <= s.lastmove && (dir.x.abs() + dir.y.abs() != 0.0) {
        // In i64 then clamped: a sprite that leaves the level with no EOS effect keeps moving, and
        // speeds are bounded but the moves per tick are not (effects may move sprites again).
        // A component of 0 (the other axis of every grid move) adds nothing to a position, which every
        // write keeps within the limit.
        if dir.x != 0.0 {
            s.x = (i64::from(s.x) + (dir.x * speed as f64) as i64).clamp(-POS_LIMIT, POS_LIMIT) as i32;
        }
        if dir.y != 0.0 {
            s.y = (i64::from(s.y) + (dir.y * speed as f64) as i64).clamp(-POS_LIMIT, POS_LIMIT) as i32;
        }
        s.lastmove = 0;
        return true;
    }
    false
}

/// The gravity `waterPhysics` gives a sprite (GVGAI's `unary/WaterPhysics`).
pub(crate) const WATER_GRAVITY: f64 = 0.2;

/// A sprite's gravity: its type's `gravity`, or [`WATER_GRAVITY`] once `waterPhysics` has run on it (GVGAI
/// keeps gravity per sprite; that effect is the only one that changes it).
#[inline]
pub(crate) fn gravity(p: &Props, s: &Sprite) -> f64 {
    if s.has(Sprite::WATER) { WATER_GRAVITY } else { p.cont.gravity }
}

/// `ContinuousPhysics.passiveMovement` after the first-tick check: move `(int) speed` pixels along the
/// orientation, then fall (gravity times mass, unless on the ground) and lose `friction` of the speed.
pub(crate) fn passive_movement(p: &Props, s: &mut Sprite) {
    if s.speed != 0.0 {
        let ori = s.ori;
        update_pos(p, s, ori, s.speed as i32);
        let c = &p.cont;
        let g = gravity(p, s);
        if g > 0.0 && c.mass > 0.0 && !s.has(Sprite::ON_GROUND) {
            active_movement(p, s, Dir { x: 0.0, y: g * c.mass }, 0.0);
        }
        s.speed *= 1.0 - c.friction;
    }
}

/// `ContinuousPhysics.activeMovement`: the velocity becomes `action / (float) mass + orientation * speed`;
/// its direction is the new orientation and its length (capped at `max_speed`) the new speed. Returns whether
/// it counts as a move (any action but none).
pub(crate) fn active_movement(p: &Props, s: &mut Sprite, action: Dir, speed: f64) -> bool {
    let mut speed = speed;
    if speed == 0.0 || speed == -1.0 {
        speed = s.speed;
    }
    // GVGAI divides by the mass cast to float.
    let mass = p.cont.mass as f32 as f64;
    let v = Dir { x: (action.x / mass) + (s.ori.x * speed), y: (action.y / mass) + (s.ori.y * speed) };
    let mag = (v.x * v.x + v.y * v.y).sqrt();
    let mut speed_d = mag;
    if p.cont.max_speed != -1.0 {
        speed_d = java_min(mag, p.cont.max_speed);
    }
    s.ori = v.normalised();
    s.speed = speed_d;
    action != Dir::NONE
}

/// Java's `Math.min` for doubles (NaN wins).
pub(crate) fn java_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() { f64::NAN } else { a.min(b) }
}
