//! GVGAI's GridPhysics for one sprite: cooldown-gated moves by whole pixels, active (chosen) and passive
//! (along the orientation) movement, the start-of-tick bookkeeping and the screen-edge test for EOS. A
//! `physicstype=CONT` sprite's moves are handed to `contphysics.rs`.

use crate::actions;
use crate::contphysics;
use crate::def::{GameDef, Props};
use crate::state::{Sprite, State};
use crate::values::Dir;
use crate::world::{kill, props};

/// What an active move did.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Movement {
    Still,
    Rotate,
    Move,
}

/// `VGDLSprite._updatePos` (see [`contphysics::update_pos`]).
pub(crate) fn update_pos(def: &GameDef, s: &mut Sprite, dir: Dir, speed_px: i32) -> bool {
    contphysics::update_pos(props(def, s), s, dir, speed_px)
}

pub(crate) fn active_movement(def: &GameDef, s: &mut Sprite, dir: Dir, speed: f64) -> Movement {
    let p = props(def, s);
    if p.cont.on {
        return if contphysics::active_movement(p, s, dir, speed) { Movement::Move } else { Movement::Still };
    }
    grid_active_move(p, def.block_size, s, dir, speed)
}

/// GridPhysics' active movement of a sprite whose type's properties are `p` (`block`: the block size).
#[inline(always)]
pub(crate) fn grid_active_move(p: &Props, block: i32, s: &mut Sprite, dir: Dir, speed: f64) -> Movement {
    if p.stationary {
        return Movement::Still;
    }
    let mut speed = speed;
    if speed == 0.0 {
        speed = if s.speed <= 0.0 { 1.0 } else { s.speed };
    }
    if speed != 0.0 && !dir.is_none() {
        if p.rotate_in_place && p.is_oriented && s.ori != dir {
            s.ori = dir;
            return Movement::Rotate;
        }
        if contphysics::update_pos(p, s, dir, (speed * block as f64) as i32) {
            return Movement::Move;
        }
    }
    Movement::Still
}

pub(crate) fn passive_movement(def: &GameDef, s: &mut Sprite) {
    if s.has(Sprite::FIRST_TICK) {
        s.set(Sprite::FIRST_TICK, false);
        return;
    }
    let p = props(def, s);
    if p.cont.on {
        contphysics::passive_movement(p, s);
        return;
    }
    grid_passive_move(p, def.block_size, s);
}

/// GridPhysics' passive movement (after the first tick) of a sprite whose type's properties are `p`: along
/// its orientation at its speed (1 if unset).
#[inline(always)]
pub(crate) fn grid_passive_move(p: &Props, block: i32, s: &mut Sprite) {
    let speed = if s.speed == -1.0 { 1.0 } else { s.speed };
    if speed != 0.0 && p.is_oriented {
        let ori = s.ori;
        contphysics::update_pos(p, s, ori, (speed * block as f64) as i32);
    }
}

pub(crate) fn update_passive(def: &GameDef, s: &mut Sprite) {
    if props(def, s).moves_passively() {
        passive_movement(def, s);
    }
}

/// [`update_passive`] for a grid-physics sprite whose type's properties are `p` (`block`: the block size;
/// `moves`: `p.moves_passively()`, which a loop over one type's sprites reads once).
#[inline(always)]
pub(crate) fn grid_update_passive(p: &Props, moves: bool, block: i32, s: &mut Sprite) {
    if moves {
        if s.has(Sprite::FIRST_TICK) {
            s.set(Sprite::FIRST_TICK, false);
        } else {
            grid_passive_move(p, block, s);
        }
    }
}

/// [`base_update`] for a grid-physics sprite whose type's properties are `p`: the passive move, then the
/// time-to-live countdown. Returns whether its time is up (the caller kills it).
#[inline(always)]
pub(crate) fn grid_base_update(p: &Props, moves: bool, block: i32, s: &mut Sprite) -> bool {
    grid_update_passive(p, moves, block, s);
    if s.ttl > 0 {
        s.ttl -= 1;
        return false;
    }
    s.ttl == 0
}

/// `VGDLSprite.update`: passive movement, then the time-to-live countdown.
pub(crate) fn base_update(def: &GameDef, st: &mut State, i: u32) {
    let s = &mut st.sprites[i as usize];
    update_passive(def, s);
    if s.ttl > -1 {
        if s.ttl > 0 {
            s.ttl -= 1;
        } else {
            kill(def, st, i, false);
        }
    }
}

pub(crate) fn pre_movement(s: &mut Sprite) {
    s.lx = s.x;
    s.ly = s.y;
    s.lw = s.w;
    s.lh = s.h;
    s.lastmove += 1;
}

pub(crate) fn action_dir(action: u32) -> Dir {
    match action {
        actions::UP => Dir::UP,
        actions::DOWN => Dir::DOWN,
        actions::LEFT => Dir::LEFT,
        actions::RIGHT => Dir::RIGHT,
        _ => Dir::NONE,
    }
}
