//! The continuous-physics avatars (`ontology/avatar/oriented/*`): aiming, flapping, steering, landing,
//! jumping and flying, each in the order its Java `updateAvatar` runs (super class first).

use std::f64::consts::PI;

use crate::actions;
use crate::classes::SpriteClass;
use crate::contphysics::update_pos;
use crate::def::GameDef;
use crate::jmath;
use crate::physics::{Movement, action_dir, active_movement, update_passive};
use crate::shooting::{has_ammo, shoot, shoot_along};
use crate::state::{Sprite, State};
use crate::values::{Dir, Step};
use crate::world::{add_sprite, props};

/// `Math.toRadians(180)`: GVGAI turns a heading around by adding it.
const HALF_TURN: f64 = 180.0 * (PI / 180.0);

/// Updates an avatar of a continuous-only class; `false` for any other class (the grid code handles it).
pub(crate) fn update(def: &GameDef, st: &mut State, i: u32, class: SpriteClass, action: u32) -> bool {
    use SpriteClass::*;
    let dir = action_dir(action);
    let use_key = action == actions::USE;
    match class {
        AimedAvatar => {
            let s = &mut st.sprites[i as usize];
            moving_update(def, s);
            let mv = active_movement(def, s, dir, s.speed);
            if mv == Movement::Move && !props(def, s).cont.on {
                // OrientedAvatar on the grid faces where it moved.
                s.ori = s.last_direction().normalised();
            }
            // ShootAvatar's update uses when it did not move, then AimedAvatar's own update uses again.
            if mv == Movement::Still && use_key {
                shoot_first(def, st, i, false);
            }
            if use_key {
                shoot_first(def, st, i, false);
            }
            let s = &mut st.sprites[i as usize];
            aim(def, s, dir);
            thrust(def, s, dir, true);
        }
        BirdAvatar => {
            let s = &mut st.sprites[i as usize];
            moving_update(def, s);
            active_movement(def, s, dir, s.speed);
            let action2 = if s.ori.x.abs() < 0.5 { Dir::RIGHT } else { Dir::NONE };
            if use_key {
                let jump = Dir { x: 0.0, y: -props(def, s).cont.jump_strength };
                s.ori = Dir { x: s.ori.x, y: 0.0 };
                active_movement(def, s, jump, s.speed);
            }
            active_movement(def, s, action2, s.speed);
            s.rotation = jmath::atan2(s.ori.y, s.ori.x);
        }
        CarAvatar => {
            let s = &mut st.sprites[i as usize];
            moving_update(def, s);
            steer(def, s, dir);
            if dir == Dir::UP {
                s.counter = 0;
            } else if dir == Dir::DOWN {
                s.counter = 1;
            }
            let a = s.rotation + (s.counter as f64 * HALF_TURN);
            active_movement(def, s, Dir { x: a.cos(), y: a.sin() }, 5.0);
        }
        LanderAvatar | SpaceshipAvatar => {
            let s = &mut st.sprites[i as usize];
            moving_update(def, s);
            if class == SpaceshipAvatar && use_key {
                // ShootAvatar's update (it never moved) and SpaceshipAvatar's own both use.
                shoot_first(def, st, i, true);
                shoot_first(def, st, i, true);
            }
            let s = &mut st.sprites[i as usize];
            steer(def, s, dir);
            thrust(def, s, dir, class == SpaceshipAvatar);
        }
        PlatformerAvatar | WizardAvatar => platformer(def, st, i, class, dir, use_key),
        _ => return false,
    }
    true
}

/// `MovingAvatar.applyMovement`'s first half: a CONT avatar moves passively before it acts.
fn moving_update(def: &GameDef, s: &mut Sprite) {
    if props(def, s).cont.on {
        update_passive(def, s);
    }
}

/// The `move` of the aiming and flying avatars: UP thrusts along the rotation, DOWN (if `reverse`) against it.
fn thrust(def: &GameDef, s: &mut Sprite, dir: Dir, reverse: bool) {
    if dir == Dir::UP {
        let f = Dir { x: s.rotation.cos(), y: s.rotation.sin() };
        active_movement(def, s, f, s.speed);
    } else if dir == Dir::DOWN && reverse {
        let f = Dir { x: (s.rotation + HALF_TURN).cos(), y: (s.rotation + HALF_TURN).sin() };
        active_movement(def, s, f, s.speed);
    }
}

/// AimedAvatar's `aim`: UP and DOWN turn the orientation by `angle_diff`; the rotation follows it.
fn aim(def: &GameDef, s: &mut Sprite, dir: Dir) {
    let d = props(def, s).cont.angle_diff;
    let angle = if dir == Dir::UP {
        -d
    } else if dir == Dir::DOWN {
        d
    } else {
        0.0
    };
    let (ox, oy) = (s.ori.x, s.ori.y);
    let nx = ox * angle.cos() - oy * angle.sin();
    let ny = ox * angle.sin() + oy * angle.cos();
    s.ori = Dir { x: nx, y: ny };
    s.rotation = jmath::atan2(s.ori.y, s.ori.x);
}

/// The steering avatars' `aim`: LEFT and RIGHT change the rotation by `angle_diff`.
fn steer(def: &GameDef, s: &mut Sprite, dir: Dir) {
    let d = props(def, s).cont.angle_diff;
    let mut angle = s.rotation;
    if dir == Dir::LEFT {
        angle -= d;
    } else if dir == Dir::RIGHT {
        angle += d;
    }
    s.rotation = angle;
}

/// ShootAvatar's `updateUse`: fires the first weapon it has ammunition for. `along_rotation`: the
/// SpaceshipAvatar's `shoot`, which aims along the rotation instead of the orientation.
fn shoot_first(def: &GameDef, st: &mut State, i: u32, along_rotation: bool) {
    let me = st.sprites[i as usize];
    let Some(k) = (0..props(def, &me).shoot_types.len()).find(|&k| has_ammo(def, st, i, &me, k)) else { return };
    if along_rotation {
        shoot_along(def, st, i, k, Dir { x: me.rotation.cos(), y: me.rotation.sin() });
    } else {
        shoot(def, st, i, k);
    }
}

/// PlatformerAvatar and WizardAvatar: run (slower in the air), jump from the ground, and for the wizard
/// place blocks on UP; the on-ground flag is cleared for the next tick's collisions to set.
fn platformer(def: &GameDef, st: &mut State, i: u32, class: SpriteClass, dir: Dir, use_key: bool) {
    let tick = st.tick;
    let s = &mut st.sprites[i as usize];
    let p = props(def, s);
    let c = p.cont;
    moving_update(def, s);
    if dir.x != 0.0 || dir.y != 0.0 {
        let mut a = Dir { x: dir.x * c.ground_speedup, y: dir.y };
        if !s.has(Sprite::ON_GROUND) {
            a = Dir { x: dir.x / c.air_slowdown, y: dir.y };
        }
        active_movement(def, s, a, s.speed);
    }
    if use_key && s.has(Sprite::ON_GROUND) {
        s.ori = Dir { x: s.ori.x, y: 0.0 };
        active_movement(def, s, Dir { x: 0.0, y: -c.jump_strength }, s.speed);
        s.lastmove = p.cooldown;
        update_pos(p, s, Dir::UP, 5);
    }
    if class == SpriteClass::WizardAvatar {
        if dir == Dir::UP && s.start.saturating_add(5) <= tick {
            active_movement(def, s, Dir::DOWN, -1.0);
            let me = *s;
            for &t in &p.shoot_types {
                let facing = me.prev.dir();
                let x = me.x as f64 + facing.x * me.lw as f64 * 1.2;
                let y = me.y as f64 + facing.y * me.lh as f64;
                add_sprite(def, st, t, x, y, false);
            }
            st.sprites[i as usize].start = tick;
        }
        let s = &mut st.sprites[i as usize];
        if dir == Dir::LEFT {
            s.prev = Step::Left;
        } else if dir == Dir::RIGHT {
            s.prev = Step::Right;
        }
    }
    st.sprites[i as usize].set(Sprite::ON_GROUND, false);
}
