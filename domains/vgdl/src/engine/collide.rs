//! Event handling (GVGAI `eventHandling`): TIME effects due this tick, EOS effects, then the pair effects with
//! the collision search that finds, for each first sprite, the second sprites it overlaps.
//!
//! The search visits sprites in GVGAI's order (first list in group order; for each first sprite, the second
//! list as it was when the effect started) and only narrows the lists where that cannot change a result.

use rand::RngCore;

use super::Scratch;
use super::cells::{MaskCache, clamped_cells, static_mask_of, type_bit};
use super::touch::{Touch, sweep_key, sweep_x};
use crate::def::GameDef;
use crate::effects::{Exec, Rules};
use crate::state::{NONE, STATIC, Sprite, State};
use crate::world::{group_into, group_len, is_killed, rect, rects_intersect};

/// Second lists with at least this many moving sprites of one type are searched through an x-sorted sweep.
const SWEEP_MIN: usize = 12;

/// ... and at least this many first sprites search it (a few first sprites test the list pairwise).
const SWEEP_FIRST_MIN: usize = 8;

/// `narrow_first` tests every first sprite directly against second lists of at most this many sprites.
const NARROW_DIRECT_MAX: usize = 4;

/// Runs effect `e` on (s1, s2) and adds its score.
#[allow(clippy::too_many_arguments)]
#[inline]
fn run(
    def: &GameDef,
    rules: &Rules,
    st: &mut State,
    rng: &mut dyn RngCore,
    group: &mut Vec<u32>,
    e: usize,
    s1: u32,
    s2: u32,
) -> f64 {
    let mut x = Exec { def, st, rng, group, prob: 0.0, score: 0, effect: 0 };
    rules.effects[e].run(&mut x, s1, s2)
}

/// The whole of event handling for one tick.
pub(super) fn event_handling(def: &GameDef, rules: &Rules, st: &mut State, rng: &mut dyn RngCore, sc: &mut Scratch) {
    time_effects(def, rules, st, rng, &mut sc.group);
    eos_effects(def, rules, st, rng, &mut sc.group);
    pair_effects(def, rules, st, rng, sc);
}

fn time_effects(def: &GameDef, rules: &Rules, st: &mut State, rng: &mut dyn RngCore, group: &mut Vec<u32>) {
    while let Some(&(next, ti)) = st.time_queue.first() {
        if next > st.tick {
            break;
        }
        st.time_queue.remove(0);
        let te = &rules.time_effects[ti as usize];
        match te.itype {
            None => {
                run(def, rules, st, rng, group, te.effect, NONE, NONE);
                st.score += te.score as f64;
            }
            Some(t) => {
                for &sub in def.subtypes.of(t) {
                    let mut k = 0;
                    while k < st.type_len(sub) {
                        let i = st.type_nth(sub, k);
                        k += 1;
                        let s = &st.sprites[i as usize];
                        if !s.has(Sprite::KILLED) && !s.has(Sprite::DISABLED) {
                            run(def, rules, st, rng, group, te.effect, i, NONE);
                            st.score += te.score as f64;
                        }
                    }
                }
            }
        }
        // A repeating effect is rescheduled from this tick whether or not it found sprites.
        if te.schedule.repeating {
            st.queue_time(st.tick + te.schedule.timer, ti);
        }
    }
}

/// EOS effects (a type listed once per EOS line).
fn eos_effects(def: &GameDef, rules: &Rules, st: &mut State, rng: &mut dyn RngCore, group: &mut Vec<u32>) {
    // A sprite is at the edge when any part of it is outside the screen; most sprites tested are inside.
    let (sw, sh) = def.screen_size();
    for &t in &rules.eos_order {
        for &e in &rules.eos_effects[t as usize] {
            for &sub in def.subtypes.of(t) {
                let at_edge = |s: &Sprite| {
                    let inside = s.x >= 0 && s.y >= 0 && s.x + s.w <= sw && s.y + s.h <= sh;
                    !inside && s.flags & (Sprite::KILLED | Sprite::DISABLED) == 0
                };
                // Nothing runs before the first sprite at the edge, so the walk starts there.
                let Some(mut k) = st.of_type(sub).iter().position(|&i| at_edge(&st.sprites[i as usize])) else {
                    continue;
                };
                while k < st.type_len(sub) {
                    let i = st.type_nth(sub, k);
                    k += 1;
                    if at_edge(&st.sprites[i as usize]) {
                        let sc = run(def, rules, st, rng, group, e, i, NONE);
                        st.score += sc;
                    }
                }
            }
        }
    }
}

/// The x-sorted list of one second type's moving sprites, rebuilt only after an effect ran.
struct Sweep<'a> {
    list: &'a mut Vec<u64>,
    dirty: bool,
    max_w: i32,
    /// First sprites searched linearly since the list went stale: it is rebuilt once a few have been, so
    /// that effects in quick succession (sprites bumping into each other) do not each pay a sort.
    stale_scans: u32,
}

/// Linear searches of a stale sweep list before it is sorted again (sorting n sprites costs about as much
/// as log2(n) linear scans of them; 4 and 16 measured within 2% of 8 on chase).
const STALE_SCANS_MAX: u32 = 8;

/// Pair effects, grouped by pair in order of first definition. The second list is a snapshot of the groups
/// when the effect starts: moving sprites by their count then, static ones through the cell grid.
fn pair_effects(def: &GameDef, rules: &Rules, st: &mut State, rng: &mut dyn RngCore, sc: &mut Scratch) {
    let Scratch { group, lens, sweep, cand, near, first, hits, masks, touch, .. } = sc;
    if def.continuous {
        crate::continuous::collide::pair_effects(def, rules, st, rng, group, first, cand, hits);
        return;
    }
    let plan = &def.lines;
    touch.begin(def, st, masks, sweep);
    for line in &plan.lines {
        // With a bit per type, a line with no live sprite on one side is passed over on its bits alone.
        let live = st.live_types | st.static_types;
        if plan.exact && (live & line.types_a == 0 || live & line.types_b == 0) {
            continue;
        }
        let (a, b, e) = (line.a, line.b, line.effect);
        if !st.shields.is_empty() && st.shields.contains(&(a, b, line.name_id)) {
            continue;
        }
        // Many lines name types that have no sprite now (transformed-into types, spent spawners): the
        // live bits say so in a test or two.
        let (subs_a, subs_b) = (def.subtypes.slice(line.subs_a), def.subtypes.slice(line.subs_b));
        let (first_moving, first_static) =
            (plan.any_moving(st, line.types_a, subs_a), plan.any_static(st, line.types_a, subs_a));
        if !first_moving && !first_static {
            continue;
        }
        let (second_moving, any_static) =
            (plan.any_moving(st, line.types_b, subs_b), plan.any_static(st, line.types_b, subs_b));
        if !second_moving && !any_static {
            continue;
        }
        let types_b = line.types_b;
        let first_dynamic_only = !first_static;
        // Moving first sprites while the touch masks hold: the line, or a first sprite, that overlaps
        // nothing of the second list is skipped without a search.
        if touch.valid && first_dynamic_only && touch.skips_line(subs_a, types_b) {
            continue;
        }
        lens.clear();
        lens.extend(subs_b.iter().map(|&t| st.type_len(t) as u32));
        let moves_others = line.moves_others;
        let long_rank = lens.iter().position(|&n| n as usize >= SWEEP_MIN).unwrap_or(usize::MAX);
        let mut sw = Sweep { list: sweep, dirty: true, max_w: 0, stale_scans: STALE_SCANS_MAX };
        // With only static sprites in the second list (the common `mover wall` line), a first sprite
        // whose cells hold none of their types has no hit; the level's masks say so in a few loads.
        let statics_only = !second_moving;
        // Moving first sprites searched through the touch masks: the line's first list is not narrowed
        // (the masks skip more), and a long second list is sorted once enough first sprites search it.
        let touch_line = touch.valid && first_dynamic_only;
        first.clear();
        if !first_moving && !any_static && !moves_others {
            statics_touched(def, st, subs_a, subs_b, lens, near, masks);
            first.extend(near.iter().map(|&(_, k)| STATIC | k));
        } else {
            for &sub in subs_a {
                group_into(def, st, sub, first);
            }
            let disjoint = !subs_a.iter().any(|&t| group_len(st, t) > 0 && subs_b.contains(&t));
            let narrow = !touch_line && first.len() >= SWEEP_MIN && first_dynamic_only;
            if narrow && !any_static && !moves_others && disjoint {
                narrow_first(def, st, subs_b, lens, first, sw.list, cand, near);
            }
        }
        let eager = !touch_line && first.len() >= SWEEP_FIRST_MIN;
        let mut searched = 0;
        for &s1 in first.iter() {
            if touch_line && touch.valid {
                if touch.skips_first(s1, types_b) {
                    continue;
                }
            } else if statics_only {
                let r1 = rect(def, st, s1);
                let m = if s1 & STATIC == 0 { masks.mask(def, s1 as usize, r1) } else { static_mask_of(def, r1) };
                if m & types_b == 0 {
                    continue;
                }
            }
            searched += 1;
            // Sorting a long second list pays only when enough first sprites search it.
            let sweep_rank = if eager || searched >= SWEEP_FIRST_MIN { long_rank } else { usize::MAX };
            hits.clear();
            collect_hits(def, st, s1, subs_b, lens, any_static, sweep_rank, &mut sw, cand, hits);
            for &s2 in hits.iter() {
                if !is_killed(st, s1) && rects_intersect(rect(def, st, s1), rect(def, st, s2)) {
                    let created = st.sprites.len();
                    let before = touch.valid.then(|| Touch::before(st, s1, s2));
                    st.score += run(def, rules, st, rng, group, e, s1, s2);
                    sw.dirty = true;
                    sw.stale_scans = 0;
                    if let Some(before) = before {
                        touch.changed(def, st, masks, before, moves_others, created);
                    }
                }
            }
        }
    }
}

/// Static first sprites against moving second ones: only statics that some second sprite overlaps now can
/// collide, because nothing the effect does moves a second sprite or a static one. Finds them through the
/// grid, in group order as GVGAI visits them: `near` gets (rank of the type in `subs_a`, static index).
#[allow(clippy::too_many_arguments)]
fn statics_touched(
    def: &GameDef,
    st: &State,
    subs_a: &[u16],
    subs_b: &[u16],
    lens: &[u32],
    near: &mut Vec<(u32, u32)>,
    masks: &mut MaskCache,
) {
    near.clear();
    let types_a = subs_a.iter().fold(0, |m, &t| m | type_bit(t));
    for (rank, &sub) in subs_b.iter().enumerate() {
        for kk in 0..lens[rank] as usize {
            let s2 = st.type_nth(sub, kk);
            let r2 = rect(def, st, s2);
            // Most second sprites are over no first static; the level's masks say so in a few loads.
            if masks.mask(def, s2 as usize, r2) & types_a == 0 {
                continue;
            }
            // Cells clamped into the level may hold statics beside a sprite that is partly outside: extra
            // first sprites that no second sprite overlaps, on which no effect runs.
            let Some((cx0, cx1, cy0, cy1)) = clamped_cells(def, r2) else { continue };
            for cy in cy0..=cy1 {
                for cx in cx0..=cx1 {
                    let c = cy * def.grid.0 + cx;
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
}

/// Many moving first sprites, a moving second list of other types: an effect moves only its own first
/// sprite, so only first sprites that some second sprite overlaps now can collide. Finds them with an
/// x-sorted sweep and keeps them in group order.
#[allow(clippy::too_many_arguments)]
fn narrow_first(
    def: &GameDef,
    st: &State,
    subs_b: &[u16],
    lens: &[u32],
    first: &mut Vec<u32>,
    sweep: &mut Vec<u64>,
    cand: &mut Vec<u32>,
    near: &mut Vec<(u32, u32)>,
) {
    cand.clear();
    let seconds: usize = lens.iter().map(|&n| n as usize).sum();
    if seconds <= NARROW_DIRECT_MAX {
        // A few second sprites: testing every first sprite against them is cheaper than sorting.
        for (pos, &r) in first.iter().enumerate() {
            let r1 = rect(def, st, r);
            let hit = subs_b.iter().enumerate().any(|(rank, &sub)| {
                (0..lens[rank] as usize).any(|kk| rects_intersect(r1, rect(def, st, st.type_nth(sub, kk))))
            });
            if hit {
                cand.push(pos as u32);
            }
        }
    } else {
        sweep.clear();
        let mut w1 = 0;
        for (pos, &r) in first.iter().enumerate() {
            let (x, _, w, _) = rect(def, st, r);
            w1 = w1.max(w);
            sweep.push(sweep_key(x, pos as u32));
        }
        sweep.sort_unstable();
        for (rank, &sub) in subs_b.iter().enumerate() {
            for kk in 0..lens[rank] as usize {
                let r2 = rect(def, st, st.type_nth(sub, kk));
                let lo = sweep.partition_point(|&e| sweep_x(e) <= r2.0 - w1);
                for &e in &sweep[lo..] {
                    if sweep_x(e) >= r2.0 + r2.2 {
                        break;
                    }
                    let pos = e as u32;
                    if rects_intersect(rect(def, st, first[pos as usize]), r2) {
                        cand.push(pos);
                    }
                }
            }
        }
        cand.sort_unstable();
        cand.dedup();
    }
    near.clear();
    near.extend(cand.iter().map(|&pos| (0, first[pos as usize])));
    first.clear();
    first.extend(near.iter().map(|&(_, r)| r));
}

/// The second sprites that first sprite `s1` overlaps now, in the order GVGAI's second list holds them.
/// Static candidates come from the cells the rectangle covers (each end clamped into the level, so a
/// sprite outside it meets the border cells; the caller's intersection test drops what does not overlap),
/// skipping cells whose occupancy mask has none of the type's bit.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn collect_hits(
    def: &GameDef,
    st: &State,
    s1: u32,
    subs_b: &[u16],
    lens: &[u32],
    any_static: bool,
    sweep_rank: usize,
    sw: &mut Sweep<'_>,
    cand: &mut Vec<u32>,
    hits: &mut Vec<u32>,
) {
    let r1 = rect(def, st, s1);
    // Nothing overlaps an empty rectangle (`rects_intersect` and the static cells agree).
    if r1.2 <= 0 || r1.3 <= 0 {
        return;
    }
    // `any_static`: some type of the second list has a live static sprite now.
    let cells = if any_static { clamped_cells(def, r1) } else { None };
    for (rank, &sub) in subs_b.iter().enumerate() {
        if let Some((x0, x1, y0, y1)) = cells.filter(|_| st.static_live[sub as usize] > 0) {
            let bit = type_bit(sub);
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    let c = cy * def.grid.0 + cx;
                    if def.static_cell_types.get(c).is_some_and(|&m| m & bit == 0) {
                        continue;
                    }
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
        if n == 0 {
            continue;
        }
        // Stale since an effect ran: a few first sprites scan the list before it is sorted again.
        let use_sweep = rank == sweep_rank && (!sw.dirty || sw.stale_scans >= STALE_SCANS_MAX);
        if rank == sweep_rank && !use_sweep {
            sw.stale_scans += 1;
        }
        if use_sweep {
            // Many moving candidates: search a list sorted by x (rebuilt after any effect ran, since effects
            // move sprites), then restore the group order of the hits.
            if sw.dirty {
                sw.list.clear();
                sw.max_w = 0;
                for k in 0..n {
                    let (x, _, w, _) = rect(def, st, st.type_nth(sub, k));
                    sw.max_w = sw.max_w.max(w);
                    sw.list.push(sweep_key(x, k as u32));
                }
                sw.list.sort_unstable();
                sw.dirty = false;
            }
            let lo = sw.list.partition_point(|&e| sweep_x(e) <= r1.0 - sw.max_w);
            cand.clear();
            for &e in &sw.list[lo..] {
                if sweep_x(e) >= r1.0 + r1.2 {
                    break;
                }
                let k = e as u32;
                let s2 = st.type_nth(sub, k as usize);
                if s1 != s2 && rects_intersect(r1, rect(def, st, s2)) {
                    cand.push(k);
                }
            }
            cand.sort_unstable();
            for &k in cand.iter() {
                hits.push(st.type_nth(sub, k as usize));
            }
        } else {
            // The type's list only grows during event handling (kills wait for the end of the tick), so its
            // first `n` entries are the snapshot the effect started with.
            let ids = st.of_type(sub);
            for &s2 in &ids[..n.min(ids.len())] {
                let Some(s) = st.sprites.get(s2 as usize) else { continue };
                if s1 != s2 && rects_intersect(r1, (s.x, s.y, s.w, s.h)) {
                    hits.push(s2);
                }
            }
        }
    }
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
