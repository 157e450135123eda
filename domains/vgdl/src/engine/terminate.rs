//! Terminations, checked in file order at the end of a tick.
//!
//! A StopCounter sets whether the counter terminations may fire when it is checked, so the counters listed
//! after it see this tick's value and those before it the value of the last check (an earlier tick, or
//! true before any). GVGAI keeps that flag in a static field, shared by every game and forward-model copy
//! in the JVM: a counter listed before a StopCounter reads whatever game or simulation last checked one
//! (here: this state's last check), and a new game starts with the previous game's value (here: true, as in
//! a fresh JVM). Counters listed after their StopCounter are exact in any case.

use crate::def::{GameDef, TermKind};
use crate::state::{NONE, Sprite, State, Winner, type_bit, type_bits_exact};
use crate::world::{group_len, live_count};

/// The types one termination counts, laid out once per game (`GameDef::counted`, one per termination):
/// the subtypes of each counted type in one list, an avatar type's apart because its disabled sprites do
/// not count. A type listed twice (through two counted types) counts twice, as GVGAI's sum does.
#[derive(Clone, Debug, Default)]
pub(crate) struct Counted {
    /// Subtypes whose live count is their list's length plus their live statics.
    others: Vec<u16>,
    /// Avatar subtypes, whose disabled sprites are left out.
    avatars: Vec<u16>,
    /// The [`type_bit`]s of all of them.
    bits: u64,
    /// Whether `bits` tell if any is alive: at most 64 types (one bit each), and no avatar type (whose
    /// disabled sprites stay in its list).
    by_bits: bool,
}

/// The counted subtypes of each of the game's terminations (empty for those that count through
/// [`live_count`] or not at all).
pub(crate) fn plan(def: &GameDef) -> Vec<Counted> {
    def.terminations
        .iter()
        .map(|term| {
            let itypes: &[u16] = match &term.kind {
                TermKind::SpriteCounter { itype } | TermKind::SpriteCounterMore { itype } => {
                    std::slice::from_ref(itype)
                }
                TermKind::MultiSpriteCounter { itypes, .. } | TermKind::StopCounter { itypes, .. } => itypes,
                TermKind::MultiSpriteCounterSubTypes { .. } | TermKind::Timeout => &[],
            };
            let mut c = Counted::default();
            for &t in itypes {
                for &sub in def.subtypes.of(t) {
                    if def.subtypes.is_avatar(sub) { c.avatars.push(sub) } else { c.others.push(sub) }
                }
            }
            c.bits = c.others.iter().chain(&c.avatars).fold(0, |m, &t| m | type_bit(t));
            c.by_bits = type_bits_exact(def.types.len()) && c.avatars.is_empty();
            c
        })
        .collect()
}

/// Whether any of the types `c` lists has a live sprite (`count(st, c) > 0`). At the end of a tick the
/// state's type bits are exact (the kill list has been cleared and the lists rebuilt), so one test does.
#[inline]
fn any(st: &State, c: &Counted) -> bool {
    if c.by_bits { (st.live_types | st.static_types) & c.bits != 0 } else { count(st, c) > 0 }
}

/// The summed [`live_count`] of the types `c` lists.
#[inline]
fn count(st: &State, c: &Counted) -> i32 {
    let mut n = 0;
    for &t in &c.others {
        n += st.type_len(t) as i32 + st.static_live[t as usize] as i32;
    }
    for &t in &c.avatars {
        n += st.static_live[t as usize] as i32;
        for &i in st.of_type(t) {
            n += i32::from(!st.sprites[i as usize].has(Sprite::DISABLED));
        }
    }
    n
}

pub(super) fn termination_handling(def: &GameDef, st: &mut State) {
    for (term, counted) in def.terminations.iter().zip(&def.counted) {
        if st.ended {
            break;
        }
        let may_end = !st.cannot_end;
        let done = match &term.kind {
            // A limit of 0 (most games' counters) asks only whether any is alive.
            TermKind::SpriteCounter { .. } if term.limit == 0 => may_end && !any(st, counted),
            TermKind::SpriteCounter { .. } => may_end && count(st, counted) <= term.limit,
            TermKind::SpriteCounterMore { .. } => may_end && count(st, counted) >= term.limit,
            TermKind::MultiSpriteCounter { min: false, .. } if term.limit == 0 => may_end && !any(st, counted),
            TermKind::MultiSpriteCounter { min, .. } => {
                let n = count(st, counted);
                may_end && (n == term.limit || (*min && n > term.limit))
            }
            TermKind::MultiSpriteCounterSubTypes { itype, subtypes } => {
                let n = if *itype == u16::MAX { 0 } else { live_count(def, st, *itype) };
                may_end
                    && n == term.limit
                    && *itype != u16::MAX
                    && def.types[*itype as usize]
                        .subtypes
                        .iter()
                        .filter(|&&s| live_count(def, st, s) > 0 && group_len(st, s) > 0)
                        .count() as i32
                        == *subtypes
            }
            TermKind::Timeout => st.tick >= term.limit,
            TermKind::StopCounter { min, .. } => {
                let n = count(st, counted);
                st.cannot_end = if *min { n > term.limit } else { n == term.limit };
                false
            }
        };
        if done {
            st.ended = true;
            if st.avatar != NONE {
                st.winner = if term.win { Winner::Wins } else { Winner::Loses };
            }
        }
    }
}
