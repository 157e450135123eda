//! GVGAI's `AlternateChaser` family. AlternateChaser and RandomAltChaser step towards the nearest sprites of
//! `stype1`. PathAltChaser and RandomPathAltChaser (with the path finder) chase the nearest (or a random)
//! sprite of `stype1` along GVGAI's shortest paths, remember that target while it is out of reach, and fall
//! back to its last known position when no path leads to it.
//!
//! With several `stype1` types GVGAI picks the one to chase each tick with an unseeded `java.util.Random`,
//! which no seed reproduces; Rhea draws it from the game's generator instead (one draw, only when there are
//! several), so such games are repeatable and pick uniformly, but cannot match a GVGAI run.

use rand::RngCore;

use super::Scratch;
use crate::def::GameDef;
use crate::java_random::JavaDraws;
use crate::physics::{active_movement, update_passive};
use crate::state::{AltMemory, NONE, STATIC, State};
use crate::values::Dir;
use crate::world::{group_into, num_sprites, props, rect};

/// The rectangle of the sprite with GVGAI id `id` now, if it is still in the game.
fn rect_of_id(def: &GameDef, st: &State, id: u32) -> Option<(i32, i32, i32, i32)> {
    if let Ok(k) = st.sprites.binary_search_by_key(&id, |s| s.id) {
        return Some(rect(def, st, k as u32));
    }
    def.statics.iter().position(|s| s.id == id).map(|k| rect(def, st, STATIC | k as u32))
}

/// AWT `Rectangle.contains(Rectangle)` for rectangles of positive size.
fn contains(a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)) -> bool {
    b.0 >= a.0 && b.1 >= a.1 && b.0 + b.2 <= a.0 + a.2 && b.1 + b.3 <= a.1 + a.3
}

/// `physics.distance` between two top-left corners: GridPhysics' city-block distance, or ContinuousPhysics'
/// straight line for a sprite with `physicstype=CONT`.
#[inline]
pub(super) fn distance(cont: bool, a: (i32, i32), b: (i32, i32)) -> f64 {
    let (dy, dx) = ((a.1 - b.1) as f64, (a.0 - b.0) as f64);
    if cont { (dy * dy + dx * dx).sqrt() } else { dy.abs() + dx.abs() }
}

/// Keeps in `targets` the candidates at the smallest distance seen so far: candidate `j` at distance `d`
/// replaces them when nearer and joins them when as near (ties stay in visiting order, as GVGAI lists them).
#[inline(always)]
pub(super) fn keep_nearest(targets: &mut Vec<u32>, best: &mut f64, j: u32, d: f64) {
    if d < *best {
        *best = d;
        targets.clear();
        targets.push(j);
    } else if d == *best {
        targets.push(j);
    }
}

/// The chasers' update functions.
type Update = fn(&GameDef, &mut State, u32, &mut dyn RngCore, &mut Scratch);

/// RandomAltChaser and RandomPathAltChaser: with probability `epsilon` a random move, else `chase`'s (an
/// AlternateChaser's or a PathAltChaser's).
pub(super) fn epsilon_update(
    def: &GameDef,
    st: &mut State,
    i: u32,
    rng: &mut dyn RngCore,
    sc: &mut Scratch,
    chase: Update,
) {
    let epsilon = props(def, &st.sprites[i as usize]).epsilon;
    if rng.java_next_double() < epsilon {
        random_step(def, &mut st.sprites[i as usize], rng);
    } else {
        chase(def, st, i, rng, sc);
    }
}

/// A passive move, then an active one in a random base direction (the game's generator).
fn random_step(def: &GameDef, s: &mut crate::state::Sprite, rng: &mut dyn RngCore) {
    update_passive(def, s);
    let act = Dir::BASE[rng.java_next_int(4) as usize];
    let speed = s.speed;
    active_movement(def, s, act, speed);
}

/// AlternateChaser's `update`: a passive move, then one of the moves that bring it closer to one of the
/// nearest `stype1` sprites, or a random base direction when none does (not RandomNPC's `cons` repeats).
/// GVGAI's `fleeing` never applies: it is reset whenever there is a target (see [`closest_targets`]).
pub(super) fn alt_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, sc: &mut Scratch) {
    update_passive(def, &mut st.sprites[i as usize]);
    let me = st.sprites[i as usize];
    let cont = props(def, &me).cont.on;
    let Scratch { targets, group, dirs, .. } = sc;
    closest_targets(def, st, &me, rng, false, targets, group);
    dirs.clear();
    for &j in targets.iter() {
        let t = rect(def, st, j);
        let dist = distance(cont, (me.x, me.y), (t.0, t.1));
        for d in Dir::BASE {
            if dist > distance(cont, (me.x + d.x as i32, me.y + d.y as i32), (t.0, t.1)) {
                dirs.push(d);
            }
        }
    }
    let act = if dirs.is_empty() {
        Dir::BASE[rng.java_next_int(4) as usize]
    } else {
        dirs[rng.java_next_int(dirs.len() as i32) as usize]
    };
    let s = &mut st.sprites[i as usize];
    let speed = s.speed;
    active_movement(def, s, act, speed);
}

/// PathAltChaser's `update`.
pub(super) fn path_alt_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, sc: &mut Scratch) {
    update_passive(def, &mut st.sprites[i as usize]);
    let me = st.sprites[i as usize];
    let p = props(def, &me);
    let slot = match st.memory.iter().position(|m| m.id == me.id) {
        Some(k) => k,
        None => {
            st.memory.push(AltMemory { id: me.id, target: NONE, fleeing: p.fleeing, ..AltMemory::default() });
            st.memory.len() - 1
        }
    };
    let mut mem = st.memory[slot];
    let cont = p.cont.on;
    let my_rect = (me.x, me.y, me.w, me.h);
    let targets = &mut sc.targets;
    if mem.target != NONE {
        // A target that left the game keeps the rectangle it had (GVGAI holds on to the object).
        if let Some(r) = rect_of_id(def, st, mem.target) {
            mem.trect = r;
        }
    }
    // The targets this tick: the closest list, or the remembered target alone.
    let from_list = mem.target == NONE || contains(my_rect, mem.trect);
    if from_list && closest_targets(def, st, &me, rng, p.random_target, targets, &mut sc.group) {
        mem.fleeing = false;
    }
    let first = if from_list { targets.first().map(|&j| rect(def, st, j)) } else { Some(mem.trect) };
    let act;
    match first {
        Some(t) if !mem.fleeing => {
            if from_list {
                mem.target = crate::world::sprite(def, st, targets[0]).id;
            }
            mem.trect = t;
            let paths = def.paths.as_ref();
            let step = |to: (i32, i32)| paths.map_or(Dir::NONE, |pf| pf.first_step((me.x, me.y), to, def.block_size));
            let mut d = step((t.0, t.1));
            // `getPath` gives no path both when none exists and from a cell to itself.
            if d.is_none()
                && let Some(k) = mem.known
            {
                d = step(k);
            } else {
                mem.known = Some((t.0, t.1));
            }
            act = d;
        }
        _ => {
            let dirs = &mut sc.dirs;
            dirs.clear();
            let listed: &[u32] = if from_list { targets } else { &[] };
            let remembered = (!from_list).then_some(mem.trect);
            for t in listed.iter().map(|&j| rect(def, st, j)).chain(remembered) {
                let dist = distance(cont, (me.x, me.y), (t.0, t.1));
                for d in Dir::BASE {
                    let nd = distance(cont, (me.x + d.x as i32, me.y + d.y as i32), (t.0, t.1));
                    if (mem.fleeing && dist < nd) || (!mem.fleeing && dist > nd) {
                        dirs.push(d);
                    }
                }
            }
            act = if dirs.is_empty() {
                Dir::BASE[rng.java_next_int(4) as usize]
            } else {
                dirs[rng.java_next_int(dirs.len() as i32) as usize]
            };
        }
    }
    st.memory[slot] = mem;
    let s = &mut st.sprites[i as usize];
    let speed = s.speed;
    active_movement(def, s, act, speed);
}

/// `AlternateChaser.closestTargets`: chase `stype1` while any exist (GVGAI's count of `stype2` is never
/// taken, so it never flees: the caller resets `fleeing` when this returns true); the nearest of its sprites
/// (own group, then each subtype's, as `getSubSpritesGroup` lists them), or one at random with
/// `random_target`. With several `stype1` types one is drawn (see the module's note).
fn closest_targets(
    def: &GameDef,
    st: &State,
    me: &crate::state::Sprite,
    rng: &mut dyn RngCore,
    random_target: bool,
    targets: &mut Vec<u32>,
    group: &mut Vec<u32>,
) -> bool {
    let p = props(def, me);
    let cont = p.cont.on;
    targets.clear();
    let types = &p.shoot_types;
    let chasing: usize = types.iter().map(|&t| num_sprites(def, st, t)).sum();
    if chasing == 0 {
        return false;
    }
    let target_type = match types.len() {
        1 => types[0],
        n => types[rng.java_next_int(n as i32) as usize],
    };
    group.clear();
    group_into(def, st, target_type, group);
    for &sub in def.subtypes.of(target_type) {
        group_into(def, st, sub, group);
    }
    let mut best = f64::MAX;
    for &j in group.iter() {
        if random_target {
            targets.push(j);
            continue;
        }
        let r = rect(def, st, j);
        keep_nearest(targets, &mut best, j, distance(cont, (me.x, me.y), (r.0, r.1)));
    }
    if random_target && !targets.is_empty() {
        let pick = targets[rng.java_next_int(targets.len() as i32) as usize];
        targets.clear();
        targets.push(pick);
    }
    true
}
