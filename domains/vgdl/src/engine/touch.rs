//! What each moving sprite overlaps when pair effects start, so that the collision search skips first
//! sprites (and whole lines) that can have no hit.
//!
//! Most ticks run few pair effects or none, and most sprites overlap nothing an interaction line names; yet
//! the search visits every first sprite of every line. The touch masks are built once a tick: for each
//! moving sprite, one bit ([`type_bit`]) for every type of a moving sprite it overlaps, among the type pairs
//! some line names, and the static occupancy mask of its cells. While no effect has run, the state is the
//! one the masks describe, so a first sprite whose mask has no bit of the line's second types has no hit.
//! An effect changes at most its two sprites and the sprites it creates (unless it `moves_others`): those
//! are kept in a short dirty list, which a first sprite is tested against directly; an effect that moves
//! others, or too many dirty sprites, ends the shortcut for the rest of the tick.

use super::cells::{MaskCache, type_bit};
use crate::def::GameDef;
use crate::effects::Rules;
use crate::state::{NONE, STATIC, State};
use crate::world::{rect, rects_intersect};

/// Beyond this many changed or created sprites the masks are given up for the tick (each first sprite
/// would be tested against all of them).
const DIRTY_MAX: usize = 16;

/// Type pairs with at most this many sprite pairs are tested pairwise, larger ones through a sweep.
const DIRECT_MAX: usize = 64;

/// What the masks need from the game's lines, computed once per game (`GameDef::touch`).
#[derive(Clone, Debug, Default)]
pub(crate) struct TouchPlan {
    /// Unordered type pairs (low id first) that some line names as (first subtype, second subtype).
    pairs: Vec<(u16, u16)>,
    /// Types that are a first subtype of some line whose second list has a type with static sprites.
    masked: Vec<u16>,
    /// Per type: the bits of the types it forms a pair with (what a changed sprite may overlap, for all
    /// the masks know).
    partners: Vec<u64>,
}

/// Builds the plan from the pair lines; empty for continuous physics (whose search is elsewhere).
pub(crate) fn plan(def: &GameDef, rules: &Rules) -> TouchPlan {
    let mut plan = TouchPlan::default();
    if def.continuous {
        return plan;
    }
    let has_statics = |t: u16| def.static_slot.get(t as usize).is_some_and(|&s| s != u16::MAX);
    plan.partners = vec![0; def.types.len()];
    for (a, b, _) in &rules.pairs {
        let (subs_a, subs_b) = (&def.types[*a as usize].subtypes, &def.types[*b as usize].subtypes);
        for &ta in subs_a {
            for &tb in subs_b {
                let p = (ta.min(tb), ta.max(tb));
                if !plan.pairs.contains(&p) {
                    plan.pairs.push(p);
                }
                plan.partners[ta as usize] |= type_bit(tb);
                plan.partners[tb as usize] |= type_bit(ta);
            }
            if subs_b.iter().any(|&tb| has_statics(tb)) && !plan.masked.contains(&ta) {
                plan.masked.push(ta);
            }
        }
    }
    plan
}

/// The masks of one tick's pair effects, and what changed since they were built.
#[derive(Default)]
pub(super) struct Touch {
    /// Per moving sprite present when built: the type bits of what it overlaps (every bit once dirty).
    bits: Vec<u64>,
    /// Per type: the union of its sprites' masks.
    type_bits: Vec<u64>,
    /// Moving sprites changed or created by an effect since the masks were built.
    dirty: Vec<u32>,
    /// The bits of the dirty sprites' types.
    dirty_types: u64,
    /// Whether the masks (with the dirty list) still describe the state.
    pub(super) valid: bool,
}

impl Touch {
    /// Builds the masks for the state as pair effects start. `keys` is scratch space for the sweeps.
    pub(super) fn build(&mut self, def: &GameDef, st: &State, masks: &mut MaskCache, keys: &mut Vec<u64>) {
        let n = st.sprites.len();
        self.bits.clear();
        self.bits.resize(n, 0);
        self.dirty.clear();
        self.dirty_types = 0;
        self.valid = !def.continuous;
        if !self.valid {
            return;
        }
        let plan = &def.touch;
        for &t in &plan.masked {
            for &i in st.of_type(t) {
                self.bits[i as usize] = masks.mask(def, i as usize, rect(def, st, i));
            }
        }
        for &(ta, tb) in &plan.pairs {
            let (la, lb) = (st.of_type(ta), st.of_type(tb));
            if la.is_empty() || lb.is_empty() {
                continue;
            }
            let (ba, bb) = (type_bit(ta), type_bit(tb));
            let bits = &mut self.bits;
            let mut hit = |i: u32, j: u32| {
                bits[i as usize] |= bb;
                bits[j as usize] |= ba;
            };
            if ta == tb {
                self_pairs(def, st, la, keys, &mut hit);
            } else if la.len() * lb.len() <= DIRECT_MAX {
                for &i in la {
                    let r = rect(def, st, i);
                    for &j in lb {
                        if rects_intersect(r, rect(def, st, j)) {
                            hit(i, j);
                        }
                    }
                }
            } else {
                cross_pairs(def, st, la, lb, keys, &mut hit);
            }
        }
        self.type_bits.clear();
        self.type_bits.resize(def.types.len(), 0);
        for (s, &m) in st.sprites.iter().zip(&self.bits) {
            self.type_bits[s.ty as usize] |= m;
        }
    }

    /// Whether some first sprite of `subs_a` may overlap a sprite of the types in `types_b`.
    #[inline]
    pub(super) fn line_may_hit(&self, subs_a: &[u16], types_b: u64) -> bool {
        self.dirty_types & types_b != 0 || subs_a.iter().any(|&t| self.type_bits[t as usize] & types_b != 0)
    }

    /// Whether first sprite `s1` (moving) may overlap a sprite of the types in `types_b`.
    #[inline]
    pub(super) fn may_hit(&self, def: &GameDef, st: &State, s1: u32, types_b: u64) -> bool {
        let Some(&m) = self.bits.get(s1 as usize) else { return true };
        if m & types_b != 0 {
            return true;
        }
        if self.dirty_types & types_b == 0 {
            return false;
        }
        let r1 = rect(def, st, s1);
        self.dirty.iter().any(|&d| {
            d != s1
                && st.sprites.get(d as usize).is_some_and(|s| type_bit(s.ty) & types_b != 0)
                && rects_intersect(r1, rect(def, st, d))
        })
    }

    /// Records that an effect ran on (`s1`, `s2`) and that the sprites from index `created` on are new.
    /// Each gets the static mask of where it is now and every partner bit (its moving overlaps are not
    /// searched again), so a line of static second types still skips it when it left their cells.
    pub(super) fn changed(
        &mut self,
        def: &GameDef,
        st: &State,
        masks: &mut MaskCache,
        (s1, s2): (u32, u32),
        moves_others: bool,
        created: usize,
    ) {
        if !self.valid {
            return;
        }
        if moves_others {
            self.valid = false;
            return;
        }
        for s in [s1, s2] {
            if s != NONE && s & STATIC == 0 {
                self.mark(def, st, masks, s);
            }
        }
        for i in created..st.sprites.len() {
            self.mark(def, st, masks, i as u32);
        }
        if self.dirty.len() > DIRTY_MAX {
            self.valid = false;
        }
    }

    fn mark(&mut self, def: &GameDef, st: &State, masks: &mut MaskCache, i: u32) {
        let Some(s) = st.sprites.get(i as usize) else { return };
        let m = masks.mask(def, i as usize, (s.x, s.y, s.w, s.h)) | def.touch.partners[s.ty as usize];
        if self.bits.len() <= i as usize {
            self.bits.resize(i as usize + 1, u64::MAX);
        }
        self.bits[i as usize] = m;
        self.type_bits[s.ty as usize] |= m;
        self.dirty_types |= type_bit(s.ty);
        if !self.dirty.contains(&i) {
            self.dirty.push(i);
        }
    }
}

/// A sweep key: x (offset so that the unsigned order is the signed one) above the list position.
#[inline]
fn key(x: i32, pos: usize) -> u64 {
    (((x as u32) ^ 0x8000_0000) as u64) << 32 | pos as u64
}

#[inline]
fn key_x(k: u64) -> i32 {
    ((k >> 32) as u32 ^ 0x8000_0000) as i32
}

/// Every overlapping pair of distinct sprites in one list.
fn self_pairs(def: &GameDef, st: &State, l: &[u32], keys: &mut Vec<u64>, hit: &mut impl FnMut(u32, u32)) {
    if l.len() <= 12 {
        for (p, &i) in l.iter().enumerate() {
            let r = rect(def, st, i);
            for &j in &l[p + 1..] {
                if rects_intersect(r, rect(def, st, j)) {
                    hit(i, j);
                }
            }
        }
        return;
    }
    keys.clear();
    keys.extend(l.iter().enumerate().map(|(p, &i)| key(rect(def, st, i).0, p)));
    keys.sort_unstable();
    for (q, &k) in keys.iter().enumerate() {
        let i = l[k as u32 as usize];
        let r = rect(def, st, i);
        // Sorted by x: a later sprite overlaps only while its left edge is left of this one's right edge.
        for &k2 in &keys[q + 1..] {
            if key_x(k2) >= r.0 + r.2 {
                break;
            }
            let j = l[k2 as u32 as usize];
            if rects_intersect(r, rect(def, st, j)) {
                hit(i, j);
            }
        }
    }
}

/// Every overlapping pair of a sprite of `la` and one of `lb` (distinct lists of distinct types).
fn cross_pairs(
    def: &GameDef,
    st: &State,
    la: &[u32],
    lb: &[u32],
    keys: &mut Vec<u64>,
    hit: &mut impl FnMut(u32, u32),
) {
    keys.clear();
    let mut max_w = 0;
    for (p, &j) in lb.iter().enumerate() {
        let r = rect(def, st, j);
        max_w = max_w.max(r.2);
        keys.push(key(r.0, p));
    }
    keys.sort_unstable();
    for &i in la {
        let r = rect(def, st, i);
        let lo = keys.partition_point(|&k| key_x(k) <= r.0 - max_w);
        for &k in &keys[lo..] {
            if key_x(k) >= r.0 + r.2 {
                break;
            }
            let j = lb[k as u32 as usize];
            if rects_intersect(r, rect(def, st, j)) {
                hit(i, j);
            }
        }
    }
}
