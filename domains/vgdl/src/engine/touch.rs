//! What each moving sprite overlaps when pair effects start, so that the collision search skips first
//! sprites (and whole lines) that can have no hit.
//!
//! Most ticks run few pair effects or none, and most sprites overlap nothing an interaction line names; yet
//! the search visits every first sprite of every line. The touch masks are built once a tick: for each
//! moving sprite, one bit ([`type_bit`]) for every type of a moving sprite it overlaps, among the type pairs
//! some line names, and the static occupancy mask of its cells. While no effect has run, the state is the
//! one the masks describe, so a first sprite whose mask has no bit of the line's second types has no hit.
//! An effect changes at most its two sprites and creates others (unless it `moves_others`, which ends the
//! masks for the tick): a changed or new sprite gets its mask again, and the sprites it now overlaps its
//! bit, so the masks stay a superset of what overlaps what.

use super::cells::{Columns, MaskCache, type_bit};
use crate::def::GameDef;
use crate::effects::Rules;
use crate::state::{NONE, STATIC, State};

/// Beyond this many changed or created sprites in a tick, the masks are given up for the rest of it
/// (each refresh searches the sprite's partners, dearer than the old search when effects are many).
const REFRESH_MAX: usize = 16;

/// Ticks over which the masks' savings are weighed against their cost.
const WINDOW: u32 = 64;

/// The masks stay on while they save this many searches per search or refresh made. Along whole A-Vanilla
/// episodes, ratio 1 against 3 cut lemmings' instructions 13%, digdug's 4.4% and chase's 3.6%, and raised
/// infection's 1.5%; on first ticks the two choose alike (issue #16's sixth session, docs/performance.md).
const PAY_RATIO: u32 = 1;

/// Ticks the masks stay off once they did not pay.
const OFF_TICKS: u32 = 1024;

/// Type pairs with at most this many sprite pairs are tested pairwise, larger ones through the longer
/// list's columns ([`Columns`]).
const DIRECT_MAX: usize = 64;

/// ... and so are pairs with at most this many sprites on one side, unless the crowd on the other side is
/// already bucketed (one avatar against a crowd: bucketing the crowd costs more than testing it).
const DIRECT_SIDE_MAX: usize = 2;

/// What the masks need from the game's lines, computed once per game (`GameDef::touch`).
#[derive(Clone, Debug, Default)]
pub(crate) struct TouchPlan {
    /// Types that are a first subtype of some line whose second list has a type with static sprites.
    masked: Vec<u16>,
    /// Per type: whether it is in `masked`.
    is_masked: Vec<bool>,
    /// Per type: the types it forms a pair with (itself included when a line pairs it with itself).
    partners: Vec<Vec<u16>>,
    /// The [`type_bit`]s of the types with partners.
    paired: u64,
    /// Per type: the [`type_bit`]s of its partners.
    partner_bits: Vec<u64>,
}

/// Builds the plan from the pair lines; empty for continuous physics (whose search is elsewhere).
pub(crate) fn plan(def: &GameDef, rules: &Rules) -> TouchPlan {
    let mut plan = TouchPlan::default();
    if def.continuous {
        return plan;
    }
    let has_statics = |t: u16| def.static_slot.get(t as usize).is_some_and(|&s| s != u16::MAX);
    plan.partners = vec![Vec::new(); def.types.len()];
    plan.is_masked = vec![false; def.types.len()];
    for (a, b, _) in &rules.pairs {
        let (subs_a, subs_b) = (def.subtypes.of(*a), def.subtypes.of(*b));
        for &ta in subs_a {
            for &tb in subs_b {
                if !plan.partners[ta as usize].contains(&tb) {
                    plan.partners[ta as usize].push(tb);
                    if ta != tb {
                        plan.partners[tb as usize].push(ta);
                    }
                }
            }
            plan.paired |= type_bit(ta) | def.subtypes.bits(*b);
            if subs_b.iter().any(|&tb| has_statics(tb)) && !plan.is_masked[ta as usize] {
                plan.is_masked[ta as usize] = true;
                plan.masked.push(ta);
            }
        }
    }
    plan.partner_bits = plan.partners.iter().map(|p| p.iter().fold(0, |m, &t| m | type_bit(t))).collect();
    plan
}

/// The masks of one tick's pair effects, and what changed since they were built.
#[derive(Default)]
pub(super) struct Touch {
    /// Per moving sprite: the type bits of what it overlaps (a superset once effects ran).
    bits: Vec<u64>,
    /// Per type: the union of its sprites' masks.
    type_bits: Vec<u64>,
    /// Whether the masks still cover the state (no effect that moves others has run).
    pub(super) valid: bool,
    /// Sprites refreshed this tick.
    refreshed: usize,
    /// The definition the counters below are for (`GameDef::mask_uid`).
    uid: u64,
    /// Ticks counted in the current window.
    ticks: u32,
    /// First-sprite searches the masks skipped in the window (a skipped line counts as four).
    skips: u32,
    /// Searches made anyway through the masks, and refreshes (which cost about as much), in the window.
    searches: u32,
    /// Ticks left with the masks switched off.
    off: u32,
    /// A crowd's sprites by column, for the pair tests.
    columns: Columns,
}

impl Touch {
    /// Starts a tick's pair effects: builds the masks, unless they have not been paying on this thread
    /// for this game. Whether they pay depends on the game (how many first sprites overlap nothing, how
    /// many effects run), so each thread measures it: over a window of ticks, the masks stay on while
    /// they save at least [`PAY_RATIO`] searches per search or refresh they cost, else they are off for
    /// [`OFF_TICKS`] ticks and measured again. The choice changes only the work, never a result.
    pub(super) fn begin(&mut self, def: &GameDef, st: &State, masks: &mut MaskCache, keys: &mut Vec<u64>) {
        if self.uid != def.mask_uid {
            (self.uid, self.ticks, self.skips, self.searches, self.off) = (def.mask_uid, 0, 0, 0, 0);
        }
        #[cfg(test)]
        match tests::MODE.with(|m| m.get()) {
            tests::Mode::On => self.off = 0,
            tests::Mode::Off => self.off = 1,
            tests::Mode::Adaptive => {}
        }
        if self.off > 0 {
            self.off -= 1;
            self.valid = false;
            return;
        }
        self.build(def, st, masks, keys);
        self.ticks += 1;
        if self.ticks == WINDOW {
            if self.skips < PAY_RATIO * self.searches {
                self.off = OFF_TICKS;
            }
            (self.ticks, self.skips, self.searches) = (0, 0, 0);
        }
    }

    /// Builds the masks for the state as pair effects start. `keys` is scratch space for the sweeps.
    #[inline(never)]
    fn build(&mut self, def: &GameDef, st: &State, masks: &mut MaskCache, keys: &mut Vec<u64>) {
        let lines = &def.lines;
        let n = st.sprites.len();
        self.bits.clear();
        self.bits.resize(n, 0);
        self.type_bits.clear();
        self.type_bits.resize(def.types.len(), 0);
        // Continuous games never get here (their pair effects have a search of their own).
        self.valid = true;
        self.refreshed = 0;
        let plan = &def.touch;
        for &t in &plan.masked {
            for &i in st.of_type(t) {
                let m = masks.mask(def, i as usize, moving_rect(st, i));
                self.bits[i as usize] = m;
                self.type_bits[t as usize] |= m;
            }
        }
        // Only types with moving sprites now, each pair once (from its lower type).
        let (bits, type_bits, columns) = (&mut self.bits, &mut self.type_bits, &mut self.columns);
        // The pairs of one type run one after the other, so a crowd (a stream of missiles) is bucketed
        // once for all its partners.
        columns.of = None;
        let mut pair = |ta: u16, tb: u16| {
            let (la, lb) = (st.of_type(ta), st.of_type(tb));
            let (ba, bb) = (type_bit(ta), type_bit(tb));
            let mut hit = |i: u32, j: u32| {
                bits[i as usize] |= bb;
                bits[j as usize] |= ba;
                type_bits[ta as usize] |= bb;
                type_bits[tb as usize] |= ba;
            };
            if ta == tb {
                self_pairs(st, la, keys, &mut hit);
                return;
            }
            // The shorter list searches the longer one: through its columns when it is a crowd (bucketed
            // once for all its pairs), else directly.
            let (long, lt, short) = if la.len() >= lb.len() { (la, ta, lb) } else { (lb, tb, la) };
            let mut found = |j: u32, i: u32| if lt == ta { hit(j, i) } else { hit(i, j) };
            let bucketed = columns.of == Some(lt);
            let direct = la.len() * lb.len() <= DIRECT_MAX || (short.len() <= DIRECT_SIDE_MAX && !bucketed);
            if !direct && (bucketed || columns.fill(def, st, long, lt)) {
                for &i in short {
                    let r = moving_rect(st, i);
                    for &p in columns.near(def, r.0, r.2) {
                        let j = long[p as usize];
                        if overlap(r, moving_rect(st, j)) {
                            found(j, i);
                        }
                    }
                }
            } else {
                for &i in short {
                    let r = moving_rect(st, i);
                    for &j in long {
                        if overlap(r, moving_rect(st, j)) {
                            found(j, i);
                        }
                    }
                }
            }
        };
        match lines.exact_moving(st) {
            // Bit `t` is type `t`: the paired types with sprites, and their partners with sprites from
            // themselves up, without a test per type (the order of the pairs does not matter: they only OR).
            Some(moving) => {
                let mut todo = moving & plan.paired;
                while todo != 0 {
                    let ta = todo.trailing_zeros() as u16;
                    todo &= todo - 1;
                    let mut tbs = plan.partner_bits[ta as usize] & moving & (u64::MAX << ta);
                    while tbs != 0 {
                        let tb = tbs.trailing_zeros() as u16;
                        tbs &= tbs - 1;
                        pair(ta, tb);
                    }
                }
            }
            None => {
                for ta in 0..def.types.len() as u16 {
                    if !lines.has_moving(st, ta) {
                        continue;
                    }
                    for &tb in &plan.partners[ta as usize] {
                        if tb >= ta && lines.has_moving(st, tb) {
                            pair(ta, tb);
                        }
                    }
                }
            }
        }
    }

    /// Whether a line can be skipped: no sprite of its (moving) first types `subs_a` overlaps one of the
    /// types in `types_b`. Counted as four skipped searches.
    #[inline]
    pub(super) fn skips_line(&mut self, subs_a: &[u16], types_b: u64) -> bool {
        let skip = !subs_a.iter().any(|&t| self.type_bits[t as usize] & types_b != 0);
        if skip {
            self.skipped(4);
        }
        skip
    }

    /// Whether first sprite `s1` (moving) can be skipped: it overlaps none of the types in `types_b`.
    /// Counted as a skip, or as a search made.
    #[inline]
    pub(super) fn skips_first(&mut self, s1: u32, types_b: u64) -> bool {
        let skip = self.bits.get(s1 as usize).is_some_and(|&m| m & types_b == 0);
        if skip {
            self.skipped(1);
        } else {
            self.searches += 1;
        }
        skip
    }

    #[inline]
    fn skipped(&mut self, n: u32) {
        self.skips += n;
        #[cfg(test)]
        tests::SKIPPED.with(|c| c.set(c.get() + u64::from(n)));
    }

    /// What an effect's sprites look like before it runs, for [`Touch::changed`].
    #[inline]
    pub(super) fn before(st: &State, s1: u32, s2: u32) -> [Shape; 2] {
        [shape(st, s1), shape(st, s2)]
    }

    /// Brings the masks up to date after an effect ran: the sprites of `before` whose rectangle or type
    /// changed, and the sprites from index `created` on (new ones), get exact masks, and the sprites
    /// they now overlap get their bits; stale bits stay (a superset). An effect that moves other
    /// sprites ends the masks for the tick.
    pub(super) fn changed(
        &mut self,
        def: &GameDef,
        st: &State,
        masks: &mut MaskCache,
        before: [Shape; 2],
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
        let moved = before.map(|(i, old)| (i != NONE && shape(st, i).1 != old).then_some(i));
        self.refreshed += moved.iter().flatten().count() + st.sprites.len() - created;
        if self.refreshed > REFRESH_MAX {
            self.valid = false;
            return;
        }
        for i in moved.into_iter().flatten() {
            self.refresh(def, st, masks, i);
        }
        if created < st.sprites.len() {
            self.bits.resize(st.sprites.len(), 0);
            for i in created..st.sprites.len() {
                self.refresh(def, st, masks, i as u32);
            }
        }
    }

    /// Recomputes moving sprite `d`'s mask where it is now, and adds its type's bit to the sprites it overlaps.
    fn refresh(&mut self, def: &GameDef, st: &State, masks: &mut MaskCache, d: u32) {
        let Some(s) = st.sprites.get(d as usize) else { return };
        self.searches += 1;
        let (r, td) = ((s.x, s.y, s.w, s.h), s.ty);
        let plan = &def.touch;
        let mut m = if plan.is_masked[td as usize] { masks.mask(def, d as usize, r) } else { 0 };
        let bd = type_bit(td);
        for &p in &plan.partners[td as usize] {
            for &j in st.of_type(p) {
                if j != d && overlap(r, moving_rect(st, j)) {
                    m |= type_bit(p);
                    if let Some(bj) = self.bits.get_mut(j as usize) {
                        *bj |= bd;
                    }
                    self.type_bits[p as usize] |= bd;
                }
            }
        }
        if let Some(b) = self.bits.get_mut(d as usize) {
            *b = m;
        }
        self.type_bits[td as usize] |= m;
    }
}

/// A moving sprite's type and rectangle, to tell whether an effect changed it (`NONE` for none or static).
pub(super) type Shape = (u32, (u16, i32, i32, i32, i32));

#[inline]
fn shape(st: &State, i: u32) -> Shape {
    match st.sprites.get(i as usize) {
        Some(s) if i & STATIC == 0 => (i, (s.ty, s.x, s.y, s.w, s.h)),
        _ => (NONE, (0, 0, 0, 0, 0)),
    }
}

/// A sweep entry: x in the high half (offset so that the unsigned order is the signed one), the index in the
/// low half. Sorting plain integers is several times cheaper than sorting pairs.
#[inline]
pub(super) fn sweep_key(x: i32, index: u32) -> u64 {
    (((x as u32) ^ 0x8000_0000) as u64) << 32 | index as u64
}

/// The x of a [`sweep_key`].
#[inline]
pub(super) fn sweep_x(key: u64) -> i32 {
    ((key >> 32) as u32 ^ 0x8000_0000) as i32
}

/// The rectangle of moving sprite `i` (an index into the state's sprites, from its per-type lists).
#[inline(always)]
fn moving_rect(st: &State, i: u32) -> (i32, i32, i32, i32) {
    let s = &st.sprites[i as usize];
    (s.x, s.y, s.w, s.h)
}

/// `world::rects_intersect` without a branch per comparison: the sprites' positions make those branches
/// unpredictable, and the masks test many pairs that do not overlap.
#[inline(always)]
fn overlap(a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)) -> bool {
    (a.2 > 0)
        & (a.3 > 0)
        & (b.2 > 0)
        & (b.3 > 0)
        & (a.0 < b.0 + b.2)
        & (b.0 < a.0 + a.2)
        & (a.1 < b.1 + b.3)
        & (b.1 < a.1 + a.3)
}

/// Every overlapping pair of distinct sprites in one list.
fn self_pairs(st: &State, l: &[u32], keys: &mut Vec<u64>, hit: &mut impl FnMut(u32, u32)) {
    if l.len() <= 12 {
        for (p, &i) in l.iter().enumerate() {
            let r = moving_rect(st, i);
            for &j in &l[p + 1..] {
                if overlap(r, moving_rect(st, j)) {
                    hit(i, j);
                }
            }
        }
        return;
    }
    keys.clear();
    keys.extend(l.iter().enumerate().map(|(p, &i)| sweep_key(moving_rect(st, i).0, p as u32)));
    keys.sort_unstable();
    for (q, &k) in keys.iter().enumerate() {
        let i = l[k as u32 as usize];
        let r = moving_rect(st, i);
        // Sorted by x: a later sprite overlaps only while its left edge is left of this one's right edge.
        for &k2 in &keys[q + 1..] {
            if sweep_x(k2) >= r.0 + r.2 {
                break;
            }
            let j = l[k2 as u32 as usize];
            if overlap(r, moving_rect(st, j)) {
                hit(i, j);
            }
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use std::cell::Cell;

    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};
    use rhea_core::Game;

    use crate::{PAPER_GAMES, VgdlGame};

    /// Forces the masks on or off on this thread (tests only).
    #[derive(Clone, Copy, PartialEq, Eq)]
    pub(crate) enum Mode {
        Adaptive,
        On,
        Off,
    }

    thread_local! {
        pub(crate) static MODE: Cell<Mode> = const { Cell::new(Mode::Adaptive) };
        /// First-sprite searches the masks skipped on this thread (a skipped line counts as four).
        pub(crate) static SKIPPED: Cell<u64> = const { Cell::new(0) };
    }

    /// Plays one episode of random actions from `seed` in `mode`, recording every tick's sprites and score.
    fn play(game: &VgdlGame, seed: u64, ticks: usize, mode: Mode) -> Vec<(Vec<crate::Sprite>, f64, bool)> {
        MODE.with(|m| m.set(mode));
        let mut rng = SmallRng::seed_from_u64(seed);
        let mut s = game.initial_state(&mut rng);
        let mut out = Vec::new();
        for _ in 0..ticks {
            if game.is_over(&s) {
                break;
            }
            let legal = game.legal_actions(&s);
            let a = legal[rng.random_range(0..legal.len())];
            game.advance(&mut s, a, &mut rng);
            out.push((s.sprites().to_vec(), s.score(), s.is_ended()));
        }
        MODE.with(|m| m.set(Mode::Adaptive));
        out
    }

    /// The masks change only the work: with them always on, every tick of every level of the 20 games
    /// under random play ends in the same state as with them off (which is the search they shortcut).
    #[test]
    fn the_touch_masks_never_change_a_tick() {
        let dir = std::path::Path::new(crate::BUNDLED_GAMES_DIR);
        let mut ticks = 0;
        let mut effects_games = 0;
        let mut skipped_on = 0;
        for name in PAPER_GAMES {
            let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
            for level in 0..5 {
                let lt = std::fs::read_to_string(dir.join(format!("{name}_lvl{level}.txt"))).unwrap();
                let game = VgdlGame::from_sources(&text, name, &lt, name).unwrap();
                if game.def().touch.partners.iter().any(|p| !p.is_empty()) {
                    effects_games += 1;
                }
                for seed in 0..3 {
                    let before = SKIPPED.with(|c| c.get());
                    let on = play(&game, seed, 400, Mode::On);
                    let after_on = SKIPPED.with(|c| c.get());
                    skipped_on += after_on - before;
                    let off = play(&game, seed, 400, Mode::Off);
                    assert_eq!(
                        SKIPPED.with(|c| c.get()),
                        after_on,
                        "{name} level {level}: the masks skipped work while off"
                    );
                    assert_eq!(on.len(), off.len(), "{name} level {level} seed {seed}: episode lengths differ");
                    for (t, (a, b)) in on.iter().zip(&off).enumerate() {
                        assert!(a == b, "{name} level {level} seed {seed}: tick {t} differs with the masks on");
                    }
                    ticks += on.len();
                }
            }
        }
        assert!(effects_games >= 90 && ticks > 50_000, "{effects_games} levels with pairs, {ticks} ticks");
        // The equality above holds trivially if the masks never skip anything: they must do their work.
        assert!(skipped_on as usize > 10 * ticks, "the masks skipped only {skipped_on} searches in {ticks} ticks");
    }
}
