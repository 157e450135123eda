//! Access to the sprites of a running game: references to moving and static sprites, their groups, and
//! GVGAI's `addSprite` and `killSprite`. Everything above (physics, effects, the tick) goes through here.

use crate::classes::SpriteClass;
use crate::def::{GameDef, Props};
use crate::state::{NO_RES, NONE, STATIC, Sprite, State};

#[inline]
pub(crate) fn props<'a>(def: &'a GameDef, s: &Sprite) -> &'a Props {
    &def.types[s.ty as usize].props
}

#[inline]
pub(crate) fn class_of(def: &GameDef, s: &Sprite) -> Option<SpriteClass> {
    def.types[s.ty as usize].class
}

#[inline]
pub(crate) fn is_avatar_sprite(def: &GameDef, s: &Sprite) -> bool {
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
pub(crate) fn sprite_mut(st: &mut State, r: u32) -> &mut Sprite {
    if r & STATIC != 0 || r as usize >= st.sprites.len() {
        st.dummy = Sprite::default();
        &mut st.dummy
    } else {
        &mut st.sprites[r as usize]
    }
}

/// The rectangle of sprite `r`.
#[inline]
pub(crate) fn rect(def: &GameDef, st: &State, r: u32) -> (i32, i32, i32, i32) {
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
pub(crate) fn rects_intersect(a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)) -> bool {
    a.2 > 0 && a.3 > 0 && b.2 > 0 && b.3 > 0 && a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
}

#[inline]
pub(crate) fn is_killed(st: &State, r: u32) -> bool {
    if r & STATIC != 0 {
        let k = (r & !STATIC) as usize;
        k < st.static_killed.len() * 64 && st.static_is_killed(k)
    } else {
        st.sprites.get(r as usize).is_some_and(|s| s.has(Sprite::KILLED))
    }
}

/// Appends type `t`'s own sprite group (static sprites first, then moving ones, each in creation order).
pub(crate) fn group_into(def: &GameDef, st: &State, t: u16, out: &mut Vec<u32>) {
    for_each_in_group(def, st, t, |i, _, _| out.push(i));
}

/// Calls `f` on each sprite of type `t`'s own group with its top-left corner: its live static sprites,
/// then its moving ones, each in creation order. The corner comes with the id because the callers that
/// read it would otherwise tell static from moving sprites again for each one (`rect`).
#[inline(always)]
pub(crate) fn for_each_in_group(def: &GameDef, st: &State, t: u16, mut f: impl FnMut(u32, i32, i32)) {
    if st.static_live[t as usize] > 0 {
        let (a, b) = (def.static_off[t as usize] as usize, def.static_off[t as usize + 1] as usize);
        for (k, ss) in def.statics.iter().enumerate().take(b).skip(a) {
            if st.static_is_alive(k) {
                f(STATIC | k as u32, ss.x, ss.y);
            }
        }
    }
    for &i in st.of_type(t) {
        if let Some(s) = st.sprites.get(i as usize) {
            f(i, s.x, s.y);
        }
    }
}

/// The size of type `t`'s own group.
#[inline]
pub(crate) fn group_len(st: &State, t: u16) -> usize {
    st.static_live[t as usize] as usize + st.type_len(t)
}

/// The `n`th sprite of type `t`'s own group.
pub(crate) fn group_nth(def: &GameDef, st: &State, t: u16, n: usize) -> u32 {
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
pub(crate) fn num_sprites(def: &GameDef, st: &State, t: u16) -> usize {
    def.subtypes.of(t).iter().map(|&s| group_len(st, s)).sum()
}

/// GVGAI `addSprite`: refuses beyond the sprite limit or when a singleton (or singleton parent) exists.
pub(crate) fn add_sprite(def: &GameDef, st: &mut State, ty: u16, x: f64, y: f64, force: bool) -> Option<u32> {
    if st.num_sprites > def.max_sprites {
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
    let bit = td.props.cont.template_bit;
    if bit < 64 {
        // GVGAI's first sprite of a type keeps the one-cell last rectangle its constructor took; the later
        // ones are copies of it with the last rectangle reset to the full size.
        if st.templated & (1 << bit) == 0 {
            st.templated |= 1 << bit;
        } else {
            (s.lw, s.lh) = (s.w, s.h);
        }
    }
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
pub(crate) fn kill(def: &GameDef, st: &mut State, i: u32, transformed: bool) {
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

/// Adds `delta` to sprite `i`'s amount of resource type `res` (at least 0); static sprites hold none.
pub(crate) fn modify_resource(def: &GameDef, st: &mut State, i: u32, res: u16, delta: i32) {
    let slot = def.resource_slot_of[res as usize];
    if slot == NO_RES {
        return;
    }
    // Saturating: one tick may apply a change to the same sprite once per overlapping sprite.
    let next = st.amount(i, slot).saturating_add(delta).max(0);
    if let Some(v) = st.res_mut(i, slot as usize) {
        *v = next;
    }
}

/// Live (not disabled) sprites of `t` and its subtypes, as GVGAI's SpriteCounter counts them. Only an
/// avatar is ever disabled ([`kill`]), so the other types' sprites are counted by their list's length.
pub(crate) fn live_count(def: &GameDef, st: &State, t: u16) -> i32 {
    let mut n = 0;
    for &sub in def.subtypes.of(t) {
        n += st.static_live[sub as usize] as i32;
        if def.subtypes.is_avatar(sub) {
            n += st.of_type(sub).iter().filter(|&&i| !st.sprites[i as usize].has(Sprite::DISABLED)).count() as i32;
        } else {
            n += st.type_len(sub) as i32;
        }
    }
    n
}
/// The end of GVGAI's tick: sprites on the kill list leave the game (and the per-type lists are rebuilt).
pub(crate) fn clear_all(def: &GameDef, st: &mut State) {
    st.shields.clear();
    st.pulled.clear();
    if !st.any_killed {
        return;
    }
    st.any_killed = false;
    let mut statics_killed = false;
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
        statics_killed = true;
    }
    if statics_killed {
        st.set_static_types();
    }
    // Sprites before the first killed one keep their slots: compaction starts there.
    let Some(first) = st.sprites.iter().position(|s| s.has(Sprite::KILLED)) else { return };
    let mut w = first;
    let mut avatar = if st.avatar != NONE && (st.avatar as usize) < first { st.avatar } else { NONE };
    let mut removed = false;
    for r in first..st.sprites.len() {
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
        if st.nres > 0 && w != r {
            st.res.copy_within(r * st.nres..(r + 1) * st.nres, w * st.nres);
        }
        w += 1;
    }
    if removed {
        st.sprites.truncate(w);
        st.res.truncate(w * st.nres);
        st.avatar = avatar;
        st.rebuild_order(def.types.len());
    }
}
