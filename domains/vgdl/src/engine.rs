//! One GVGAI game cycle on the flat state: movement (GridPhysics), sprite updates, TIME/EOS/pair effects,
//! the kill list, terminations and the time limit, in GVGAI's order (`ENGINE-NOTES.md` §4.3-4.5, §4.9).
//!
//! Every random draw happens at the point and in the order GVGAI makes it, through [`JavaDraws`], so a game
//! driven by `JavaRandom::new(seed)` replays the Java engine exactly.

use rand::RngCore;

use crate::classes::SpriteClass;
use crate::def::StaticSprite;
use crate::def::{GameDef, MAX_SPRITES, MAX_TIMESTEPS, Props, TermKind};
use crate::effects::EffectKind;
use crate::game::actions;
use crate::java_random::JavaDraws;
use crate::state::{NO_RES, NONE, STATIC, Sprite, State, Winner};
use crate::values::Dir;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Movement {
    Still,
    Rotate,
    Move,
}

/// Builds the state after GVGAI's `buildStringLevel` and `prepareGame`: level sprites, the avatar, TIME queue.
pub(crate) fn initial_state(def: &GameDef) -> State {
    let ntypes = def.types.len();
    let mut st = State {
        avatar: NONE,
        tick: -1,
        last_action: -1,
        type_off: vec![0; ntypes + 1],
        static_live: vec![0; ntypes],
        ..State::default()
    };
    st.sprites.reserve(def.level_sprites.len() * 2 + 64);
    let mut avatars_seen = 0usize;
    for &(ty, x, y) in &def.level_sprites {
        if let Some(i) = add_sprite(def, &mut st, ty, x as f64, y as f64, false) {
            let is_av = def.types[ty as usize].class.is_some_and(|c| c.is_avatar());
            if is_av {
                avatars_seen += 1;
                if avatars_seen > 1 {
                    // GVGAI removes avatars beyond the number of players from their groups.
                    st.sprites[i as usize].set(Sprite::KILLED, true);
                }
            }
        }
    }
    if avatars_seen > 1 {
        // GVGAI does not decrement num_sprites for these.
        st.sprites.retain(|s| !s.has(Sprite::KILLED));
        st.rebuild_order(ntypes);
    }
    // createAvatars: collect avatars scanning the sprite order from the end down to index 1, reverse, take
    // the first: the last avatar of the lowest-index type (> 0) that has any.
    let mut found = NONE;
    for idx in 1..def.sprite_order.len() {
        let t = def.sprite_order[idx];
        for &i in st.of_type(t) {
            if def.types[st.sprites[i as usize].ty as usize].class.is_some_and(|c| c.is_avatar()) {
                found = i;
            }
        }
        if found != NONE {
            break;
        }
    }
    st.avatar = found;
    for (i, te) in def.time_effects.iter().enumerate() {
        queue_time(&mut st, te.first, i as u16);
    }
    st
}

/// Moves the level sprites of inert types out of the state into `def.statics` (grouped by type, creation
/// order kept) and indexes them by cell; the state keeps one alive bit per static sprite.
pub(crate) fn split_statics(def: &mut GameDef, st: &mut State) {
    let ntypes = def.types.len();
    let mut statics: Vec<StaticSprite> = Vec::new();
    for t in 0..ntypes as u16 {
        def.static_off[t as usize] = statics.len() as u32;
        if def.types[t as usize].inert {
            for &i in st.of_type(t) {
                let s = &st.sprites[i as usize];
                statics.push(StaticSprite { ty: t, x: s.x, y: s.y, id: s.id });
            }
        }
    }
    def.static_off[ntypes] = statics.len() as u32;
    let avatar_id = st.avatar().map(|a| a.id);
    st.sprites.retain(|s| !def.types[s.ty as usize].inert);
    st.avatar = avatar_id.and_then(|id| st.sprites.iter().position(|s| s.id == id)).map_or(NONE, |i| i as u32);
    st.rebuild_order(ntypes);
    let (gw, gh) = def.grid;
    let bs = def.block_size;
    let cell = |s: &StaticSprite| -> Option<usize> {
        let (cx, cy) = (s.x.div_euclid(bs), s.y.div_euclid(bs));
        (cx >= 0 && cy >= 0 && (cx as usize) < gw && (cy as usize) < gh).then(|| cy as usize * gw + cx as usize)
    };
    // Per type, a CSR list of its statics per cell: offsets at `t * (cells + 1) + c`.
    let ncells = gw * gh;
    // Only types that have static sprites get a slot, so big levels with many types stay small.
    let mut slot_of = vec![u16::MAX; ntypes];
    let mut nslots = 0usize;
    for (t, slot) in slot_of.iter_mut().enumerate() {
        if def.static_off[t + 1] > def.static_off[t] {
            *slot = nslots as u16;
            nslots += 1;
        }
    }
    let mut offs = vec![0u32; nslots * (ncells + 1)];
    let mut items = vec![0u32; 0];
    for (t, &slot) in slot_of.iter().enumerate() {
        if slot == u16::MAX {
            continue;
        }
        let base = slot as usize * (ncells + 1);
        let range = def.static_off[t] as usize..def.static_off[t + 1] as usize;
        let start = items.len() as u32;
        let mut counts = vec![0u32; ncells + 1];
        for s in &statics[range.clone()] {
            if let Some(c) = cell(s) {
                counts[c + 1] += 1;
            }
        }
        for c in 0..ncells {
            counts[c + 1] += counts[c];
        }
        let mut cursor = counts.clone();
        items.resize(start as usize + counts[ncells] as usize, 0);
        for k in range {
            if let Some(c) = cell(&statics[k]) {
                items[start as usize + cursor[c] as usize] = k as u32;
                cursor[c] += 1;
            }
        }
        for c in 0..=ncells {
            offs[base + c] = start + counts[c];
        }
    }
    def.static_slot = slot_of;
    def.cell_off = offs;
    def.static_cells = items;
    let words = statics.len().div_ceil(64);
    st.static_alive = vec![0; words];
    for k in 0..statics.len() {
        st.static_alive[k >> 6] |= 1 << (k & 63);
    }
    st.static_killed = vec![0; words];
    st.static_live = (0..ntypes).map(|t| def.static_off[t + 1] - def.static_off[t]).collect();
    def.statics = statics;
}

/// Files a TIME effect into the queue as GVGAI's TreeSet does: before the first entry due at or after it.
fn queue_time(st: &mut State, next: i32, idx: u16) {
    let at = st.time_queue.iter().position(|&(n, _)| n >= next).unwrap_or(st.time_queue.len());
    st.time_queue.insert(at, (next, idx));
}

#[inline]
fn props<'a>(def: &'a GameDef, s: &Sprite) -> &'a Props {
    &def.types[s.ty as usize].props
}

#[inline]
fn class_of(def: &GameDef, s: &Sprite) -> Option<SpriteClass> {
    def.types[s.ty as usize].class
}

#[inline]
fn is_avatar_sprite(def: &GameDef, s: &Sprite) -> bool {
    class_of(def, s).is_some_and(|c| c.is_avatar())
}

/// A copy of the sprite `r` refers to (a static sprite is its type's template at its position).
#[inline]
pub(crate) fn sprite(def: &GameDef, st: &State, r: u32) -> Sprite {
    if r & STATIC != 0 {
        let k = (r & !STATIC) as usize;
        let Some(ss) = def.statics.get(k) else { return Sprite::default() };
        let mut s = def.types[ss.ty as usize].template;
        s.x = ss.x;
        s.y = ss.y;
        s.lx = ss.x;
        s.ly = ss.y;
        s.id = ss.id;
        if st.static_is_killed(k) {
            s.flags |= Sprite::KILLED;
        }
        s
    } else {
        st.sprites.get(r as usize).copied().unwrap_or_default()
    }
}

/// The sprite `r` refers to, for writing. Static sprites are never written (the compiler only makes types
/// static when no effect modifies them); a write aimed at one lands in a dummy.
#[inline]
fn sprite_mut(st: &mut State, r: u32) -> &mut Sprite {
    if r & STATIC != 0 || r as usize >= st.sprites.len() {
        st.dummy = Sprite::default();
        &mut st.dummy
    } else {
        &mut st.sprites[r as usize]
    }
}

/// The rectangle of sprite `r`.
#[inline]
fn rect(def: &GameDef, st: &State, r: u32) -> (i32, i32, i32, i32) {
    if r & STATIC != 0 {
        match def.statics.get((r & !STATIC) as usize) {
            Some(ss) => (ss.x, ss.y, def.block_size, def.block_size),
            None => (0, 0, 0, 0),
        }
    } else {
        match st.sprites.get(r as usize) {
            Some(s) => (s.x, s.y, s.w, s.h),
            None => (0, 0, 0, 0),
        }
    }
}

#[inline]
fn rects_intersect(a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)) -> bool {
    a.2 > 0 && a.3 > 0 && b.2 > 0 && b.3 > 0 && a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
}

#[inline]
fn is_killed(st: &State, r: u32) -> bool {
    if r & STATIC != 0 {
        let k = (r & !STATIC) as usize;
        k < st.static_killed.len() * 64 && st.static_is_killed(k)
    } else {
        st.sprites.get(r as usize).is_some_and(|s| s.has(Sprite::KILLED))
    }
}

/// Appends type `t`'s own sprite group (static sprites first, then moving ones, each in creation order).
pub(crate) fn group_into(def: &GameDef, st: &State, t: u16, out: &mut Vec<u32>) {
    if st.static_live[t as usize] > 0 {
        for k in def.static_off[t as usize]..def.static_off[t as usize + 1] {
            if st.static_is_alive(k as usize) {
                out.push(STATIC | k);
            }
        }
    }
    out.extend_from_slice(st.of_type(t));
}

/// The size of type `t`'s own group.
#[inline]
pub(crate) fn group_len(st: &State, t: u16) -> usize {
    st.static_live[t as usize] as usize + st.type_len(t)
}

/// The `n`th sprite of type `t`'s own group.
fn group_nth(def: &GameDef, st: &State, t: u16, n: usize) -> u32 {
    let live = st.static_live[t as usize] as usize;
    if n < live {
        let mut seen = 0;
        for k in def.static_off[t as usize]..def.static_off[t as usize + 1] {
            if st.static_is_alive(k as usize) {
                if seen == n {
                    return STATIC | k;
                }
                seen += 1;
            }
        }
        NONE
    } else {
        st.type_nth(t, n - live)
    }
}

/// GVGAI `getNumSprites`: sprites of `t` and its subtypes.
fn num_sprites(def: &GameDef, st: &State, t: u16) -> usize {
    def.types[t as usize].subtypes.iter().map(|&s| group_len(st, s)).sum()
}

/// GVGAI `addSprite`: refuses beyond the sprite limit or when a singleton (or singleton parent) exists.
pub(crate) fn add_sprite(def: &GameDef, st: &mut State, ty: u16, x: f64, y: f64, force: bool) -> Option<u32> {
    if st.num_sprites > MAX_SPRITES {
        return None;
    }
    let td = &def.types[ty as usize];
    td.class?;
    if !force {
        for &t in &td.itypes {
            if def.types[t as usize].singleton && num_sprites(def, st, t) > 0 {
                return None;
            }
        }
    }
    let mut s = td.template;
    s.x = x as i32;
    s.y = y as i32;
    s.lx = s.x;
    s.ly = s.y;
    s.id = st.next_id;
    st.next_id += 1;
    st.num_sprites += 1;
    Some(st.push_sprite(s))
}

/// GVGAI `killSprite`: an avatar not killed by a transform is only disabled.
fn kill(def: &GameDef, st: &mut State, i: u32, transformed: bool) {
    if i == NONE {
        return;
    }
    if i & STATIC != 0 {
        let k = (i & !STATIC) as usize;
        if k >= def.statics.len() {
            return;
        }
        st.static_killed[k >> 6] |= 1 << (k & 63);
        st.any_killed = true;
        return;
    }
    let s = &mut st.sprites[i as usize];
    if !transformed && def.types[s.ty as usize].class.is_some_and(|c| c.is_avatar()) {
        s.set(Sprite::DISABLED, true);
    } else {
        s.set(Sprite::KILLED, true);
        st.any_killed = true;
    }
}

fn update_pos(def: &GameDef, s: &mut Sprite, dir: Dir, speed_px: i32) -> bool {
    let p = props(def, s);
    let mut speed = speed_px;
    if speed == 0 {
        speed = p.speed as i32;
        if speed == 0 {
            return false;
        }
    }
    if p.cooldown <= s.lastmove && (dir.x.abs() + dir.y.abs() != 0.0) {
        s.x += (dir.x * speed as f64) as i32;
        s.y += (dir.y * speed as f64) as i32;
        s.lastmove = 0;
        return true;
    }
    false
}

fn active_movement(def: &GameDef, s: &mut Sprite, dir: Dir, speed: f64) -> Movement {
    let p = props(def, s);
    if p.stationary {
        return Movement::Still;
    }
    let mut speed = speed;
    if speed == 0.0 {
        speed = if p.speed <= 0.0 { 1.0 } else { p.speed };
    }
    if speed != 0.0 && !dir.is_none() {
        if p.rotate_in_place && p.is_oriented && s.ori != dir {
            s.ori = dir;
            return Movement::Rotate;
        }
        if update_pos(def, s, dir, (speed * def.block_size as f64) as i32) {
            return Movement::Move;
        }
    }
    Movement::Still
}

fn passive_movement(def: &GameDef, s: &mut Sprite) {
    if s.has(Sprite::FIRST_TICK) {
        s.set(Sprite::FIRST_TICK, false);
        return;
    }
    let p = props(def, s);
    let speed = if p.speed == -1.0 { 1.0 } else { p.speed };
    if speed != 0.0 && p.is_oriented {
        let ori = s.ori;
        update_pos(def, s, ori, (speed * def.block_size as f64) as i32);
    }
}

fn update_passive(def: &GameDef, s: &mut Sprite) {
    let p = props(def, s);
    if !p.is_static && !p.only_active {
        passive_movement(def, s);
    }
}

/// `VGDLSprite.update`: passive movement, then the time-to-live countdown.
fn base_update(def: &GameDef, st: &mut State, i: u32) {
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

fn random_move(def: &GameDef, s: &mut Sprite, rng: &mut dyn RngCore) -> Dir {
    let cons = props(def, s).cons;
    if s.counter < cons {
        s.counter += 1;
        s.prev
    } else {
        let d = Dir::BASE[rng.java_next_int(4) as usize];
        s.prev = d;
        s.counter = 0;
        d
    }
}

#[inline]
fn manhattan(ax: i32, ay: i32, bx: i32, by: i32) -> f64 {
    ((ay - by).abs() + (ax - bx).abs()) as f64
}

fn chaser_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore) {
    update_passive(def, &mut st.sprites[i as usize]);
    let me = st.sprites[i as usize];
    let p = props(def, &me);
    let Some(target) = p.itype else { return };
    // closestTargets: the target type's own group, or its subtypes' groups when it is empty.
    let mut targets = std::mem::take(&mut st.scratch_targets);
    targets.clear();
    let mut best = f64::MAX;
    let mut group = std::mem::take(&mut st.scratch_group);
    group.clear();
    if group_len(st, target) > 0 {
        group_into(def, st, target, &mut group);
    } else {
        for &sub in &def.types[target as usize].subtypes {
            group_into(def, st, sub, &mut group);
        }
    }
    for &j in &group {
        let (x, y, _, _) = rect(def, st, j);
        let d = manhattan(me.x, me.y, x, y);
        if d < best {
            best = d;
            targets.clear();
            targets.push(j);
        } else if d == best {
            targets.push(j);
        }
    }
    st.scratch_group = group;
    let mut dirs = std::mem::take(&mut st.scratch_dirs);
    dirs.clear();
    for &j in &targets {
        let (tx, ty, _, _) = rect(def, st, j);
        let dist = manhattan(me.x, me.y, tx, ty);
        if p.max_distance != -1.0 && dist > p.max_distance as f32 as f64 {
            continue;
        }
        for d in Dir::BASE {
            let nd = manhattan(me.x + d.x as i32, me.y + d.y as i32, tx, ty);
            if (p.fleeing && dist < nd) || (!p.fleeing && dist > nd) {
                dirs.push(d);
            }
        }
    }
    let s = &mut st.sprites[i as usize];
    let act =
        if dirs.is_empty() { random_move(def, s, rng) } else { dirs[rng.java_next_int(dirs.len() as i32) as usize] };
    let speed = props(def, s).speed;
    active_movement(def, s, act, speed);
    st.scratch_targets = targets;
    st.scratch_dirs = dirs;
}

fn spawn_point_update(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore, itype: Option<u16>) {
    let tick = st.tick;
    {
        let s = &mut st.sprites[i as usize];
        if s.start == -1 {
            s.start = tick;
        }
    }
    let roll = rng.java_next_float();
    let s = st.sprites[i as usize];
    let p = props(def, &s);
    if (s.start + tick) % p.cooldown == 0
        && (roll as f64) < p.prob
        && let Some(t) = itype
        && let Some(n) = add_sprite(def, st, t, s.x as f64, s.y as f64, false)
    {
        st.sprites[i as usize].counter += 1;
        let ns = &mut st.sprites[n as usize];
        if !p.spawn_orientation.is_none() {
            ns.ori = p.spawn_orientation;
        } else if ns.ori.is_none() {
            ns.ori = s.ori;
        }
    }
    base_update(def, st, i);
    let s = &st.sprites[i as usize];
    if p.total > 0 && s.counter >= p.total {
        kill(def, st, i, false);
    }
}

fn update_sprite(def: &GameDef, st: &mut State, i: u32, rng: &mut dyn RngCore) {
    let Some(class) = class_of(def, &st.sprites[i as usize]) else { return };
    use SpriteClass::*;
    match class {
        Immovable | Passive | Door | Resource | ResourcePack | Conveyor | Missile | Portal => base_update(def, st, i),
        Flicker | OrientedFlicker => {
            base_update(def, st, i);
            let limit = props(def, &st.sprites[i as usize]).limit;
            if st.sprites[i as usize].age > limit {
                kill(def, st, i, false);
            }
            st.sprites[i as usize].age += 1;
        }
        RandomNPC => {
            let s = &mut st.sprites[i as usize];
            update_passive(def, s);
            let d = random_move(def, s, rng);
            let speed = props(def, s).speed;
            active_movement(def, s, d, speed);
        }
        Chaser | Fleeing => chaser_update(def, st, i, rng),
        Spreader => {
            base_update(def, st, i);
            let limit = props(def, &st.sprites[i as usize]).limit;
            if st.sprites[i as usize].age > limit {
                kill(def, st, i, false);
            }
            st.sprites[i as usize].age += 1;
            let me = st.sprites[i as usize];
            if me.age == 2 {
                let p = props(def, &me);
                for u in Dir::BASE {
                    if rng.java_next_double() < p.prob {
                        let t = p.itype.unwrap_or(me.ty);
                        let x = me.lx as f64 + u.x * me.lw as f64;
                        let y = me.ly as f64 + u.y * me.lh as f64;
                        add_sprite(def, st, t, x, y, false);
                    }
                }
            }
        }
        RandomMissile => {
            let s = &mut st.sprites[i as usize];
            if s.ori == (Dir { x: -1.0, y: -1.0 }) {
                s.ori = Dir::BASE[rng.java_next_int(4) as usize];
            }
            update_passive(def, s);
        }
        SpawnPoint | Bomber => {
            let t = props(def, &st.sprites[i as usize]).itype;
            spawn_point_update(def, st, i, rng, t);
        }
        BomberRandomMissile => {
            let list = &props(def, &st.sprites[i as usize]).shoot_types;
            let t = if list.is_empty() { None } else { Some(list[rng.java_next_int(list.len() as i32) as usize]) };
            spawn_point_update(def, st, i, rng, t);
        }
        RandomBomber => {
            let d = Dir::BASE[rng.java_next_int(4) as usize];
            let s = &mut st.sprites[i as usize];
            let speed = props(def, s).speed;
            active_movement(def, s, d, speed);
            let t = props(def, &st.sprites[i as usize]).itype;
            spawn_point_update(def, st, i, rng, t);
        }
        MovingAvatar | OrientedAvatar | HorizontalAvatar | VerticalAvatar | NullAvatar | ShootAvatar | FlakAvatar
        | MissileAvatar | OngoingAvatar | OngoingShootAvatar | ShootOnlyAvatar => {}
    }
}

fn pre_movement(s: &mut Sprite) {
    s.lx = s.x;
    s.ly = s.y;
    s.lw = s.w;
    s.lh = s.h;
    s.lastmove += 1;
}

fn action_dir(action: u32) -> Dir {
    match action {
        actions::UP => Dir::UP,
        actions::DOWN => Dir::DOWN,
        actions::LEFT => Dir::LEFT,
        actions::RIGHT => Dir::RIGHT,
        _ => Dir::NONE,
    }
}

fn modify_resource(def: &GameDef, s: &mut Sprite, res: u16, delta: i32) {
    let slot = def.resource_slot_of[res as usize];
    if slot == NO_RES {
        return;
    }
    let next = (s.amount(slot) + delta).max(0);
    s.res[slot as usize] = next;
}

/// ShootAvatar's `hasAmmo(k)`: weapon `k` needs the (single) ammo resource only when it is weapon 0.
fn has_ammo(def: &GameDef, me: &Sprite, k: usize) -> bool {
    match props(def, me).ammo {
        Some(a) if k == 0 => {
            let slot = def.resource_slot_of[a as usize];
            me.res.get(slot as usize).is_some_and(|&v| v != i32::MIN && v > 0)
        }
        _ => true,
    }
}

/// ShootAvatar's `shoot(k)`: weapon `k`'s type one cell ahead, facing the avatar's way.
fn shoot(def: &GameDef, st: &mut State, i: u32, k: usize) {
    let me = st.sprites[i as usize];
    let p = props(def, &me);
    let Some(&t) = p.shoot_types.get(k) else { return };
    let d = me.ori.normalised();
    let x = me.x as f64 + d.x * me.lw as f64;
    let y = me.y as f64 + d.y * me.lh as f64;
    if let Some(n) = add_sprite(def, st, t, x, y, false) {
        let ns = &mut st.sprites[n as usize];
        if props(def, ns).is_oriented {
            ns.ori = d;
        }
        ns.set(Sprite::FROM_AVATAR, true);
        if let Some(a) = p.ammo
            && k == 0
        {
            let slot = def.resource_slot_of[a as usize] as usize;
            let av = &mut st.sprites[i as usize];
            if av.res[slot] != i32::MIN {
                av.res[slot] -= 1;
            }
        }
    }
}

fn update_avatar(def: &GameDef, st: &mut State, i: u32, action: u32) {
    let Some(class) = class_of(def, &st.sprites[i as usize]) else { return };
    use SpriteClass::*;
    let dir = action_dir(action);
    let s = &mut st.sprites[i as usize];
    match class {
        MissileAvatar => {
            // It asks for an action (logged) but only flies on.
            update_passive(def, s);
            return;
        }
        OngoingAvatar | OngoingShootAvatar => {
            // An action only turns it; it always moves on along its orientation.
            if !dir.is_none() && props(def, s).is_oriented {
                s.ori = dir;
            }
            update_passive(def, s);
            if class == OngoingShootAvatar && dir.is_none() && action == actions::USE {
                let me = *s;
                if let Some(k) = (0..props(def, &me).shoot_types.len()).find(|&k| has_ammo(def, &me, k)) {
                    shoot(def, st, i, k);
                }
            }
            return;
        }
        ShootOnlyAvatar => {
            // No movement; the action's index in [LEFT, UP, RIGHT, DOWN, USE] picks the weapon.
            let k = class.avatar_actions().iter().position(|&a| a == action);
            let me = *s;
            if let Some(k) = k
                && k < props(def, &me).shoot_types.len()
                && has_ammo(def, &me, k)
            {
                shoot(def, st, i, k);
            }
            return;
        }
        _ => {}
    }
    let speed = props(def, s).speed;
    let mv = active_movement(def, s, dir, speed);
    if matches!(class, OrientedAvatar | ShootAvatar) && mv == Movement::Move {
        s.ori = s.last_direction().normalised();
    }
    if mv != Movement::Still || action != actions::USE {
        return;
    }
    let me = *s;
    let p = props(def, &me);
    match class {
        ShootAvatar => {
            if let Some(k) = (0..p.shoot_types.len()).find(|&k| has_ammo(def, &me, k)) {
                shoot(def, st, i, k);
            }
        }
        FlakAvatar => {
            let has_ammo = match p.ammo {
                None => true,
                Some(a) => {
                    let v = me.res[def.resource_slot_of[a as usize] as usize];
                    v != i32::MIN && if p.min_ammo > -1 { v > p.min_ammo } else { v > 0 }
                }
            };
            if has_ammo
                && let Some(t) = p.itype
                && let Some(n) = add_sprite(def, st, t, me.x as f64, me.y as f64, false)
            {
                st.sprites[n as usize].set(Sprite::FROM_AVATAR, true);
                if let Some(a) = p.ammo {
                    let slot = def.resource_slot_of[a as usize] as usize;
                    let av = &mut st.sprites[i as usize];
                    if av.res[slot] != i32::MIN {
                        av.res[slot] -= p.ammo_cost;
                    }
                }
            }
        }
        _ => {}
    }
}

/// One game cycle with the avatar's `action` (GVGAI `gameCycle`/`ForwardModel.advance`).
pub(crate) fn step(def: &GameDef, st: &mut State, action: u32, rng: &mut dyn RngCore) {
    if st.ended {
        return;
    }
    st.tick += 1;
    // Avatar first.
    st.last_action = -1;
    let av = st.avatar;
    if av != NONE && !st.sprites[av as usize].has(Sprite::DISABLED) {
        let legal = class_of(def, &st.sprites[av as usize]).map(|c| c.avatar_actions()).unwrap_or(&[]);
        let applied = if legal.contains(&action) { action } else { actions::NIL };
        st.last_action = applied as i8;
        pre_movement(&mut st.sprites[av as usize]);
        update_avatar(def, st, av, applied);
    }
    // Other sprites, reverse draw order, creation order within a type.
    for oi in (0..def.sprite_order.len()).rev() {
        let t = def.sprite_order[oi];
        if def.types[t as usize].inert {
            continue;
        }
        let mut k = 0;
        while k < st.type_len(t) {
            let i = st.type_nth(t, k);
            k += 1;
            let s = &mut st.sprites[i as usize];
            if s.has(Sprite::DISABLED) || is_avatar_sprite(def, s) {
                continue;
            }
            pre_movement(s);
            update_sprite(def, st, i, rng);
        }
    }
    event_handling(def, st, rng);
    clear_all(def, st);
    termination_handling(def, st);
    if st.tick >= MAX_TIMESTEPS {
        st.ended = true;
        if st.winner != Winner::Wins {
            st.winner = Winner::Loses;
        }
    }
}

fn at_edge(def: &GameDef, s: &Sprite) -> bool {
    let (w, h) = def.screen_size();
    !(s.x >= 0 && s.y >= 0 && s.x + s.w <= w && s.y + s.h <= h)
}

fn event_handling(def: &GameDef, st: &mut State, rng: &mut dyn RngCore) {
    // TIME effects due now.
    while let Some(&(next, ti)) = st.time_queue.first() {
        if next > st.tick {
            break;
        }
        st.time_queue.remove(0);
        let te = &def.time_effects[ti as usize];
        match te.itype {
            None => {
                run_effect(def, st, te.effect, NONE, NONE, rng);
                st.score += te.score as f64;
            }
            Some(t) => {
                for &sub in &def.types[t as usize].subtypes {
                    let mut k = 0;
                    while k < st.type_len(sub) {
                        let i = st.type_nth(sub, k);
                        k += 1;
                        let s = &st.sprites[i as usize];
                        if !s.has(Sprite::KILLED) && !s.has(Sprite::DISABLED) {
                            run_effect(def, st, te.effect, i, NONE, rng);
                            st.score += te.score as f64;
                        }
                    }
                }
            }
        }
        // A repeating effect is rescheduled from this tick whether or not it found sprites.
        if te.repeating {
            queue_time(st, st.tick + te.timer, ti);
        }
    }
    // EOS effects (a type listed once per EOS line).
    for &t in &def.eos_order {
        for &e in &def.eos_effects[t as usize] {
            for &sub in &def.types[t as usize].subtypes {
                let mut k = 0;
                while k < st.type_len(sub) {
                    let i = st.type_nth(sub, k);
                    k += 1;
                    let s = &st.sprites[i as usize];
                    if at_edge(def, s) && !s.has(Sprite::KILLED) && !s.has(Sprite::DISABLED) {
                        let sc = run_effect(def, st, e, i, NONE, rng);
                        st.score += sc;
                    }
                }
            }
        }
    }
    // Pair effects, grouped by pair in order of first definition. The second list is a snapshot of the
    // groups when the effect starts: moving sprites by their count then, static ones through the cell grid.
    let mut first = std::mem::take(&mut st.scratch_a);
    let mut hits = std::mem::take(&mut st.scratch_hits);
    let mut lens = std::mem::take(&mut st.scratch_lens);
    let mut sweep = std::mem::take(&mut st.scratch_sweep);
    let mut cand = std::mem::take(&mut st.scratch_cand);
    let mut near = std::mem::take(&mut st.scratch_near);
    let bs = def.block_size;
    let div_m = (1u64 << 40) / bs as u64 + 1;
    let (gw, gh) = (def.grid.0 as i32, def.grid.1 as i32);
    for (a, b, efs) in &def.pairs {
        let subs_b = &def.types[*b as usize].subtypes;
        let subs_a = &def.types[*a as usize].subtypes;
        for &e in efs {
            if !st.shields.is_empty() && st.shields.contains(&(*a, *b, def.effects[e].name_id)) {
                continue;
            }
            lens.clear();
            let mut any_second = false;
            let mut any_static = false;
            for &sub in subs_b {
                lens.push(st.type_len(sub) as u32);
                any_second |= st.type_len(sub) > 0 || st.static_live[sub as usize] > 0;
                any_static |= st.static_live[sub as usize] > 0;
            }
            if !any_second {
                continue;
            }
            first.clear();
            let first_static_only = subs_a.iter().all(|&t| st.type_len(t) == 0);
            if first_static_only && !any_static && !matches!(def.effects[e].kind, EffectKind::UndoAll { .. }) {
                // Static first sprites against moving second ones: only statics that some second sprite
                // overlaps now can collide, because nothing this effect does moves a second sprite or a
                // static one. Find them through the grid, then visit them in group order as GVGAI does.
                near.clear();
                for (rank, &sub) in subs_b.iter().enumerate() {
                    for kk in 0..lens[rank] as usize {
                        let r2 = rect(def, st, st.type_nth(sub, kk));
                        if r2.2 <= 0 || r2.3 <= 0 {
                            continue;
                        }
                        let cx0 = cell_of(r2.0, bs, div_m).max(0);
                        let cx1 = cell_of(r2.0 + r2.2 - 1, bs, div_m).min(gw - 1);
                        let cy0 = cell_of(r2.1, bs, div_m).max(0);
                        let cy1 = cell_of(r2.1 + r2.3 - 1, bs, div_m).min(gh - 1);
                        for cy in cy0..=cy1 {
                            for cx in cx0..=cx1 {
                                let c = (cy * gw + cx) as usize;
                                for (ra, &ta) in subs_a.iter().enumerate() {
                                    for &k in cell_items(def, ta, c) {
                                        if st.static_is_alive(k as usize) {
                                            near.push((ra as u32, k));
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
                near.sort_unstable();
                near.dedup();
                first.extend(near.iter().map(|&(_, k)| STATIC | k));
            } else {
                for &sub in subs_a {
                    group_into(def, st, sub, &mut first);
                }
                let undo = matches!(def.effects[e].kind, EffectKind::UndoAll { .. });
                let first_dynamic_only = subs_a.iter().all(|&t| st.static_live[t as usize] == 0);
                let disjoint = !subs_a.iter().any(|&t| group_len(st, t) > 0 && subs_b.contains(&t));
                if first.len() >= SWEEP_MIN && first_dynamic_only && !any_static && !undo && disjoint {
                    // Many moving first sprites, a moving second list of other types: an effect moves only
                    // its own first sprite, so only first sprites that some second sprite overlaps now can
                    // collide. Find them with an x-sorted sweep and keep them in group order.
                    sweep.clear();
                    let mut w1 = 0;
                    for (pos, &r) in first.iter().enumerate() {
                        let (x, _, w, _) = rect(def, st, r);
                        w1 = w1.max(w);
                        sweep.push((x, pos as u32));
                    }
                    sweep.sort_unstable();
                    cand.clear();
                    for (rank, &sub) in subs_b.iter().enumerate() {
                        for kk in 0..lens[rank] as usize {
                            let r2 = rect(def, st, st.type_nth(sub, kk));
                            let lo = sweep.partition_point(|e| e.0 <= r2.0 - w1);
                            for &(x, pos) in &sweep[lo..] {
                                if x >= r2.0 + r2.2 {
                                    break;
                                }
                                if rects_intersect(rect(def, st, first[pos as usize]), r2) {
                                    cand.push(pos);
                                }
                            }
                        }
                    }
                    cand.sort_unstable();
                    cand.dedup();
                    near.clear();
                    near.extend(cand.iter().map(|&pos| (0, first[pos as usize])));
                    first.clear();
                    first.extend(near.iter().map(|&(_, r)| r));
                }
            }
            if first.is_empty() {
                continue;
            }
            let sweep_rank = lens.iter().position(|&n| n as usize >= SWEEP_MIN).unwrap_or(usize::MAX);
            let mut dirty = true;
            let mut max_w = 0;
            for &s1 in &first {
                hits.clear();
                let r1 = rect(def, st, s1);
                let mut cells = (i32::MIN, 0, 0, 0);
                for (rank, &sub) in subs_b.iter().enumerate() {
                    if any_static && st.static_live[sub as usize] > 0 && r1.2 > 0 && r1.3 > 0 {
                        if cells.0 == i32::MIN {
                            cells = (
                                cell_of(r1.0, bs, div_m).max(0),
                                cell_of(r1.0 + r1.2 - 1, bs, div_m).min(gw - 1),
                                cell_of(r1.1, bs, div_m).max(0),
                                cell_of(r1.1 + r1.3 - 1, bs, div_m).min(gh - 1),
                            );
                        }
                        let (cx0, cx1, cy0, cy1) = cells;
                        for cy in cy0..=cy1 {
                            for cx in cx0..=cx1 {
                                let c = (cy * gw + cx) as usize;
                                // A static sprite fills its cell, so every one in an overlapped cell collides.
                                for &k in cell_items(def, sub, c) {
                                    let r = STATIC | k;
                                    if r != s1 && st.static_is_alive(k as usize) {
                                        hits.push(r);
                                    }
                                }
                            }
                        }
                    }
                    let n = lens[rank] as usize;
                    if rank == sweep_rank {
                        // Many moving candidates: search a list sorted by x (rebuilt after any effect ran,
                        // since effects move sprites), then restore the group order of the hits.
                        if dirty {
                            sweep.clear();
                            max_w = 0;
                            for k in 0..n {
                                let (x, _, w, _) = rect(def, st, st.type_nth(sub, k));
                                max_w = max_w.max(w);
                                sweep.push((x, k as u32));
                            }
                            sweep.sort_unstable();
                            dirty = false;
                        }
                        let lo = sweep.partition_point(|e| e.0 <= r1.0 - max_w);
                        cand.clear();
                        for &(x, k) in &sweep[lo..] {
                            if x >= r1.0 + r1.2 {
                                break;
                            }
                            let s2 = st.type_nth(sub, k as usize);
                            if s1 != s2 && rects_intersect(r1, rect(def, st, s2)) {
                                cand.push(k);
                            }
                        }
                        cand.sort_unstable();
                        for &k in &cand {
                            hits.push(st.type_nth(sub, k as usize));
                        }
                    } else {
                        for k in 0..n {
                            let s2 = st.type_nth(sub, k);
                            if s1 != s2 && rects_intersect(r1, rect(def, st, s2)) {
                                hits.push(s2);
                            }
                        }
                    }
                }
                for &s2 in &hits {
                    if !is_killed(st, s1) && rects_intersect(rect(def, st, s1), rect(def, st, s2)) {
                        let sc = run_effect(def, st, e, s1, s2, rng);
                        st.score += sc;
                        dirty = true;
                    }
                }
            }
        }
    }
    st.scratch_a = first;
    st.scratch_hits = hits;
    st.scratch_lens = lens;
    st.scratch_sweep = sweep;
    st.scratch_cand = cand;
    st.scratch_near = near;
}

/// Type `t`'s static sprites in cell `c`.
#[inline]
fn cell_items(def: &GameDef, t: u16, c: usize) -> &[u32] {
    let slot = def.static_slot.get(t as usize).copied().unwrap_or(u16::MAX);
    if slot == u16::MAX {
        return &[];
    }
    let base = slot as usize * (def.grid.0 * def.grid.1 + 1);
    match (def.cell_off.get(base + c), def.cell_off.get(base + c + 1)) {
        (Some(&a), Some(&b)) => &def.static_cells[a as usize..b as usize],
        _ => &[],
    }
}

/// `floor(v / bs)` for the cell grid without a division in the common case (`m = 2^40 / bs + 1`); any
/// negative `v` gives -1, which the callers' clamping treats like every other cell left of or above the grid.
#[inline]
fn cell_of(v: i32, bs: i32, m: u64) -> i32 {
    if v < 0 {
        -1
    } else if v < (1 << 20) {
        ((v as u64 * m) >> 40) as i32
    } else {
        v / bs
    }
}

/// Second lists with at least this many moving sprites of one type are searched through an x-sorted sweep.
const SWEEP_MIN: usize = 12;

/// Runs one effect on (s1, s2) (`NONE` for EOS/TIME) and returns the score it adds.
fn run_effect(def: &GameDef, st: &mut State, e: usize, s1: u32, s2: u32, rng: &mut dyn RngCore) -> f64 {
    let ef = &def.effects[e];
    let mut score = ef.score;
    let apply = execute(def, st, &ef.kind, ef.prob, s1, s2, &mut score, rng);
    if apply { score as f64 } else { 0.0 }
}

fn transform_into(def: &GameDef, st: &mut State, n: Option<u32>, s1: u32, s2: u32, kill_second: bool, force: bool) {
    let Some(n) = n else { return };
    let old = sprite(def, st, s1);
    {
        let new_oriented = props(def, &sprite(def, st, n)).is_oriented;
        let old_oriented = props(def, &old).is_oriented;
        let ns = sprite_mut(st, n);
        if force || (new_oriented && old_oriented && ns.ori.is_none()) {
            ns.ori = old.ori;
        }
        ns.lx = old.lx;
        ns.ly = old.ly;
        ns.lw = old.lw;
        ns.lh = old.lh;
    }
    for (slot, &res) in def.resource_slots.iter().enumerate() {
        if old.res[slot] != i32::MIN {
            modify_resource(def, sprite_mut(st, n), res, old.res[slot]);
        }
    }
    let mut transformed = true;
    if is_avatar_sprite(def, &old) {
        if is_avatar_sprite(def, &sprite(def, st, n)) {
            st.avatar = n;
        } else {
            transformed = false;
        }
    }
    sprite_mut(st, n).hp = old.hp;
    kill(def, st, s1, transformed);
    if kill_second && s2 != NONE {
        kill(def, st, s2, true);
    }
}

fn pixel_perfect(a: &Sprite, b: &Sprite) -> (i32, i32, i32, i32) {
    let v = Dir {
        x: (a.x as f64 + a.w as f64 / 2.0) - (a.lx as f64 + a.lw as f64 / 2.0),
        y: (a.y as f64 + a.h as f64 / 2.0) - (a.ly as f64 + a.lh as f64 / 2.0),
    }
    .normalised();
    if v == Dir::DOWN {
        let overlay = (a.y + a.h) - b.y;
        (a.x, a.y - overlay, a.w, a.h)
    } else if v == Dir::RIGHT {
        let overlay = (a.x + a.w) - b.x;
        (a.x - overlay, a.y, a.w, a.h)
    } else if v == Dir::UP {
        (a.x, b.y + b.h, a.w, a.h)
    } else if v == Dir::LEFT {
        (b.x + b.w, a.y, a.w, a.h)
    } else {
        (a.lx, a.ly, a.lw, a.lh)
    }
}

#[allow(clippy::too_many_arguments)]
fn execute(
    def: &GameDef,
    st: &mut State,
    kind: &EffectKind,
    prob: f64,
    s1: u32,
    s2: u32,
    score: &mut i32,
    rng: &mut dyn RngCore,
) -> bool {
    use EffectKind::*;
    let needs_two = matches!(
        kind,
        KillBoth
            | BounceForward
            | ChangeResource { .. }
            | CollectResource { .. }
            | KillIfOtherHasMore { .. }
            | TeleportToExit
            | SpawnBehind { .. }
            | SpawnNextTo { .. }
            | AttractGaze { .. }
            | Align { .. }
            | KillIfFrontal
            | KillIfNotFrontal
            | KillIfFromAbove
            | TransformIfCount { .. }
    );
    let uses_none = matches!(kind, KillAll { .. } | TransformToAll { .. } | UndoAll { .. });
    // GVGAI logs a warning and does nothing when a sprite is missing (EOS/TIME), still applying the score.
    if (s1 == NONE && !uses_none) || (needs_two && s2 == NONE) {
        return true;
    }
    match kind {
        KillSprite => kill(def, st, s1, false),
        KillBoth => {
            kill(def, st, s1, false);
            kill(def, st, s2, false);
        }
        KillAll { itype } => {
            for k in 0..group_len(st, *itype) {
                let i = group_nth(def, st, *itype, k);
                kill(def, st, i, false);
            }
        }
        StepBack { pixel_perfect: pp } => {
            let a = sprite(def, st, s1);
            let r = if *pp && s2 != NONE { pixel_perfect(&a, &sprite(def, st, s2)) } else { (a.lx, a.ly, a.lw, a.lh) };
            let s = sprite_mut(st, s1);
            (s.x, s.y, s.w, s.h) = r;
        }
        TransformTo { itype, kill_second, force_orientation } => {
            let a = sprite(def, st, s1);
            if !a.has(Sprite::DISABLED) {
                let n = add_sprite(def, st, *itype, a.x as f64, a.y as f64, false);
                transform_into(def, st, n, s1, s2, *kill_second, *force_orientation);
            }
        }
        TransformToAll { itype, itype_to, kill_second, force_orientation } => {
            let mut group = std::mem::take(&mut st.scratch_group);
            group.clear();
            group_into(def, st, *itype, &mut group);
            for &i in &group {
                let a = sprite(def, st, i);
                let n = add_sprite(def, st, *itype_to, a.x as f64, a.y as f64, true);
                transform_into(def, st, n, i, s2, *kill_second, *force_orientation);
            }
            st.scratch_group = group;
        }
        TurnAround => {
            let s = sprite_mut(st, s1);
            (s.x, s.y, s.w, s.h) = (s.lx, s.ly, s.lw, s.lh);
            let p = props(def, s);
            s.lastmove = p.cooldown;
            active_movement(def, s, Dir::DOWN, p.speed);
            s.lastmove = p.cooldown;
            active_movement(def, s, Dir::DOWN, p.speed);
            s.ori = Dir { x: -s.ori.x, y: -s.ori.y };
        }
        ReverseDirection => {
            let s = sprite_mut(st, s1);
            s.ori = Dir { x: -s.ori.x, y: -s.ori.y };
        }
        FlipDirection => {
            sprite_mut(st, s1).ori = Dir::BASE[rng.java_next_int(4) as usize];
        }
        WrapAround { offset } => {
            let (sw, sh) = def.screen_size();
            let s = sprite_mut(st, s1);
            if s.ori.x > 0.0 {
                s.x = (offset * s.w as f64) as i32;
            } else if s.ori.x < 0.0 {
                s.x = (sw as f64 - s.w as f64 * (1.0 + offset)) as i32;
            } else if s.ori.y > 0.0 {
                s.y = (offset * s.h as f64) as i32;
            } else if s.ori.y < 0.0 {
                s.y = (sh as f64 - s.h as f64 * (1.0 + offset)) as i32;
            }
            s.lastmove = 0;
        }
        UndoAll { not_types } => {
            for &t in &def.sprite_order {
                if not_types.contains(&t) {
                    continue;
                }
                for k in 0..st.type_len(t) {
                    let i = st.type_nth(t, k);
                    let s = sprite_mut(st, i);
                    (s.x, s.y, s.w, s.h) = (s.lx, s.ly, s.lw, s.lh);
                }
            }
        }
        BounceForward => {
            let b = sprite(def, st, s2);
            let ld = b.last_direction();
            let mut d = ld.normalised();
            if ld.x * b.ori.x < 0.0 {
                d.x = -d.x;
            }
            if ld.y * b.ori.y < 0.0 {
                d.y = -d.y;
            }
            let speed = props(def, &b).speed;
            let s = sprite_mut(st, s1);
            active_movement(def, s, d, speed);
            s.ori = d;
        }
        ChangeResource { resource, value, kill_resource } => {
            let slot = def.resource_slot_of[*resource as usize];
            let n = sprite(def, st, s1).amount(slot);
            if n + value > def.resource_limit[*resource as usize] {
                return false;
            }
            modify_resource(def, sprite_mut(st, s1), *resource, *value);
            if *kill_resource {
                kill(def, st, s2, true);
            }
        }
        CollectResource { kill_resource } => {
            let a = sprite(def, st, s1);
            let p = props(def, &a);
            if !p.is_resource {
                return true;
            }
            let rt = a.ty;
            let slot = def.resource_slot_of[rt as usize];
            let n = sprite(def, st, s2).amount(slot);
            let lim = def.resource_limit[rt as usize];
            if n >= lim {
                return false;
            }
            let topup = p.value.min(lim - n);
            modify_resource(def, sprite_mut(st, s2), rt, topup);
            if *kill_resource {
                kill(def, st, s1, true);
            }
        }
        KillIfOtherHasMore { resource, limit, subtract } => {
            let slot = def.resource_slot_of[*resource as usize];
            if sprite(def, st, s2).amount(slot) < *limit {
                return false;
            }
            kill(def, st, s1, false);
            if *subtract {
                modify_resource(def, sprite_mut(st, s2), *resource, -*limit);
            }
        }
        KillIfHasMore { resource, limit } => {
            let slot = def.resource_slot_of[*resource as usize];
            if sprite(def, st, s1).amount(slot) < *limit {
                return false;
            }
            kill(def, st, s1, false);
        }
        KillIfHasLess { resource, limit } => {
            let slot = def.resource_slot_of[*resource as usize];
            if sprite(def, st, s1).amount(slot) > *limit {
                return false;
            }
            kill(def, st, s1, false);
        }
        SpawnIfHasMore { resource, limit, itype, spend } => {
            if rng.java_next_double() >= prob {
                return false;
            }
            let slot = def.resource_slot_of[*resource as usize];
            let a = sprite(def, st, s1);
            if a.amount(slot) < *limit {
                return false;
            }
            add_sprite(def, st, *itype, a.x as f64, a.y as f64, false);
            modify_resource(def, sprite_mut(st, s1), *resource, -*spend);
        }
        SpawnIfHasLess { resource, limit, itype } => {
            if rng.java_next_double() >= prob {
                return false;
            }
            let slot = def.resource_slot_of[*resource as usize];
            let a = sprite(def, st, s1);
            if a.amount(slot) > *limit {
                return false;
            }
            add_sprite(def, st, *itype, a.x as f64, a.y as f64, false);
        }
        KillIfFrontal | KillIfNotFrontal => {
            let (a, b) = (sprite(def, st, s1), sprite(def, st, s2));
            let fv = a.last_direction().normalised();
            let ov = b.last_direction().normalised();
            let head_on = Dir { x: fv.x + ov.x, y: fv.y + ov.y }.is_none();
            let wanted = if matches!(kind, KillIfFrontal) { head_on } else { !head_on };
            if !(fv.is_none() || wanted) {
                return false;
            }
            kill(def, st, s1, false);
        }
        SpawnBehind { itype } => {
            if rng.java_next_double() >= prob {
                return true;
            }
            let b = sprite(def, st, s2);
            if !b.intersects(&Sprite { x: b.lx, y: b.ly, w: b.lw, h: b.lh, ..b }) {
                add_sprite(def, st, *itype, b.lx as f64, b.ly as f64, false);
            }
        }
        SpawnNextTo { itype, dx, dy, step_back } => {
            if rng.java_next_double() >= prob {
                return true;
            }
            let b = sprite(def, st, s2);
            let at = if *step_back {
                (!b.intersects(&Sprite { x: b.lx, y: b.ly, w: b.lw, h: b.lh, ..b })).then_some((b.lx, b.ly))
            } else {
                Some((b.x, b.y))
            };
            if let Some((x, y)) = at {
                let bs = def.block_size;
                add_sprite(def, st, *itype, (x + dx * bs) as f64, (y + dy * bs) as f64, false);
            }
        }
        ShieldFrom { itype, effect } => {
            let t = sprite(def, st, s1).ty;
            st.shields.push((t, *itype, *effect));
        }
        TransformIfCount { itype, count_type, else_type, geq, leq, kill_second, force_orientation } => {
            let n = num_sprites(def, st, *count_type) as i32;
            let a = sprite(def, st, s1);
            let target = if n <= *leq && n >= *geq { Some(*itype) } else { *else_type };
            let Some(t) = target else { return false };
            let new = add_sprite(def, st, t, a.x as f64, a.y as f64, true);
            transform_into(def, st, new, s1, s2, *kill_second, *force_orientation);
            // GVGAI scores only the in-range transform.
            return n <= *leq && n >= *geq;
        }
        TransformToRandomChild { itype, kill_second, force_orientation } => {
            let subs = &def.types[*itype as usize].subtypes;
            if subs.len() > 1 {
                // GVGAI's list is every subtype entry but the type itself (its ancestors included).
                let others = subs.iter().filter(|&&t| t != *itype).count();
                let pick = rng.java_next_int(others as i32) as usize;
                let t = subs.iter().copied().filter(|&t| t != *itype).nth(pick).unwrap_or(*itype);
                let a = sprite(def, st, s1);
                let new = add_sprite(def, st, t, a.x as f64, a.y as f64, false);
                transform_into(def, st, new, s1, s2, *kill_second, *force_orientation);
            }
        }
        Align { orient } => {
            let b = sprite(def, st, s2);
            let s = sprite_mut(st, s1);
            if *orient {
                s.ori = b.ori;
            }
            s.x = b.x;
            s.y = b.y;
        }
        KillIfFromAbove => {
            let (a, b) = (sprite(def, st, s1), sprite(def, st, s2));
            let other_higher = a.ly as f64 > b.ly as f64 + (b.h / 2) as f64;
            let going_down = b.y > b.ly;
            if !(other_higher && going_down) {
                return false;
            }
            kill(def, st, s1, false);
        }
        AttractGaze { align } => {
            let (a, b) = (sprite(def, st, s1), sprite(def, st, s2));
            if props(def, &a).is_oriented && props(def, &b).is_oriented && rng.java_next_double() < prob {
                let s = sprite_mut(st, s1);
                s.ori = b.ori;
                if *align {
                    if s.ori == Dir::LEFT || s.ori == Dir::RIGHT {
                        s.y = b.y;
                    } else {
                        s.x = b.x;
                    }
                }
            }
        }
        AddHealthPoints { value, kill_second } => {
            let s = sprite_mut(st, s1);
            let lim = def.types[s.ty as usize].props.limit_hp;
            if s.hp + value >= lim {
                return false;
            }
            s.hp += value;
            if s.hp > s.max_hp {
                s.max_hp = s.hp;
            }
            if *kill_second && s2 != NONE {
                kill(def, st, s2, false);
            }
        }
        AddHealthPointsToMax { value, kill_second } => {
            let s = sprite_mut(st, s1);
            let lim = def.types[s.ty as usize].props.limit_hp;
            s.hp = if s.hp + value < lim { s.hp + value } else { lim };
            if s.hp > s.max_hp {
                s.max_hp = s.hp;
            }
            if *kill_second && s2 != NONE {
                kill(def, st, s2, false);
            }
        }
        SubtractHealthPoints { value, itype, limit, score_if_killed } => {
            let mut target = s1;
            if let Some(t) = itype {
                for &sub in &def.types[*t as usize].subtypes {
                    if group_len(st, sub) > 0 {
                        target = group_nth(def, st, sub, 0);
                    }
                }
            }
            if target == NONE {
                return true;
            }
            let s = sprite_mut(st, target);
            s.hp -= value;
            if s.hp <= *limit {
                kill(def, st, target, false);
                *score = *score_if_killed;
            }
        }
        TeleportToExit => {
            let b = sprite(def, st, s2);
            let pb = props(def, &b);
            let has_itype = matches!(
                class_of(def, &b),
                Some(
                    SpriteClass::Portal
                        | SpriteClass::SpawnPoint
                        | SpriteClass::Bomber
                        | SpriteClass::BomberRandomMissile
                        | SpriteClass::RandomBomber
                        | SpriteClass::Chaser
                        | SpriteClass::Fleeing
                        | SpriteClass::FlakAvatar
                )
            );
            let Some(dest) = pb.itype.filter(|_| has_itype) else { return true };
            let n = group_len(st, dest);
            if n > 0 {
                let j = group_nth(def, st, dest, rng.java_next_int(n as i32) as usize);
                let d = sprite(def, st, j);
                let d_oriented = props(def, &d).is_oriented;
                let s = sprite_mut(st, s1);
                (s.x, s.y, s.w, s.h) = (d.x, d.y, d.w, d.h);
                s.lastmove = 0;
                if d_oriented {
                    s.ori = d.ori;
                }
            } else {
                kill(def, st, s1, false);
            }
        }
        CloneSprite => {
            let a = sprite(def, st, s1);
            add_sprite(def, st, a.ty, a.x as f64, a.y as f64, false);
        }
        Spawn { itype } => {
            if rng.java_next_double() >= prob {
                return true;
            }
            let a = sprite(def, st, s1);
            add_sprite(def, st, *itype, a.x as f64, a.y as f64, false);
        }
    }
    true
}

fn clear_all(def: &GameDef, st: &mut State) {
    st.shields.clear();
    if !st.any_killed {
        return;
    }
    st.any_killed = false;
    for wi in 0..st.static_killed.len() {
        let killed = st.static_killed[wi] & st.static_alive[wi];
        if killed == 0 {
            continue;
        }
        let mut bits = killed;
        while bits != 0 {
            let k = wi * 64 + bits.trailing_zeros() as usize;
            bits &= bits - 1;
            st.static_live[def.statics[k].ty as usize] -= 1;
            st.num_sprites -= 1;
        }
        st.static_alive[wi] &= !killed;
        st.static_killed[wi] = 0;
    }
    let mut w = 0usize;
    let mut avatar = NONE;
    let mut removed = false;
    for r in 0..st.sprites.len() {
        let s = st.sprites[r];
        if s.has(Sprite::KILLED) {
            st.num_sprites -= 1;
            removed = true;
            continue;
        }
        if r as u32 == st.avatar {
            avatar = w as u32;
        }
        st.sprites[w] = s;
        w += 1;
    }
    if removed {
        st.sprites.truncate(w);
        st.avatar = avatar;
        st.rebuild_order(def.types.len());
    }
}

/// Live (not disabled) sprites of `t` and its subtypes, as GVGAI's SpriteCounter counts them.
pub(crate) fn live_count(def: &GameDef, st: &State, t: u16) -> i32 {
    let mut n = 0;
    for &sub in &def.types[t as usize].subtypes {
        n += st.static_live[sub as usize] as i32;
        for &i in st.of_type(sub) {
            if !st.sprites[i as usize].has(Sprite::DISABLED) {
                n += 1;
            }
        }
    }
    n
}

fn termination_handling(def: &GameDef, st: &mut State) {
    for term in &def.terminations {
        if st.ended {
            break;
        }
        let done = match &term.kind {
            TermKind::SpriteCounter { itype } => live_count(def, st, *itype) <= term.limit,
            TermKind::SpriteCounterMore { itype } => live_count(def, st, *itype) >= term.limit,
            TermKind::MultiSpriteCounter { itypes, min } => {
                let n: i32 = itypes.iter().map(|&t| live_count(def, st, t)).sum();
                n == term.limit || (*min && n > term.limit)
            }
            TermKind::Timeout => st.tick >= term.limit,
        };
        if done {
            st.ended = true;
            if st.avatar != NONE {
                st.winner = if term.win { Winner::Wins } else { Winner::Loses };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::cell_of;

    #[test]
    fn cell_of_is_floor_division() {
        for bs in [2, 3, 7, 10, 25, 28, 33, 50, 61, 72, 400, 800] {
            let m = (1u64 << 40) / bs as u64 + 1;
            for v in (0..200_000).step_by(7).chain([(1 << 20) - 1, 1 << 20, 5_000_000]) {
                assert_eq!(cell_of(v, bs, m), v / bs, "v={v} bs={bs}");
            }
            assert_eq!(cell_of(-1, bs, m), -1);
        }
    }
}
