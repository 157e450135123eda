//! The pair lines as the collision search reads them every tick, laid out once per game, and which types
//! have sprites as pair effects start.
//!
//! Most lines of a tick find no first or no second sprite (transformed-into types, spent spawners, bullets
//! not yet fired), and deciding so from the type definitions costs a few cache lines per line: each type's
//! definition and its subtype list live apart. Here each line carries its types' bits (their subtypes are
//! in `GameDef::subtypes`), so a line with no live type on either side is passed over in a few loads.

use super::cells::type_bit;
use crate::def::GameDef;
use crate::effects::Rules;
use crate::state::State;

/// One effect of one pair line, in the order the search runs them (pairs in order of first definition, a
/// pair's effects in file order).
#[derive(Clone, Debug)]
pub(crate) struct PairLine {
    /// The line's first type.
    pub(crate) a: u16,
    /// The line's second type.
    pub(crate) b: u16,
    /// The effect's index in `Rules::effects`.
    pub(crate) effect: usize,
    /// The effect's name id, which `shieldFrom` matches.
    pub(crate) name_id: u16,
    /// Whether the effect can move sprites other than its two (`Reach::moves_others`).
    pub(crate) moves_others: bool,
    /// `a`'s subtypes: a [`SubtypeTable::range`](crate::def::SubtypeTable::range).
    pub(crate) subs_a: (u32, u32),
    /// `b`'s subtypes: a [`SubtypeTable::range`](crate::def::SubtypeTable::range).
    pub(crate) subs_b: (u32, u32),
    /// The [`type_bit`]s of `a`'s subtypes.
    pub(crate) types_a: u64,
    /// The [`type_bit`]s of `b`'s subtypes.
    pub(crate) types_b: u64,
}

/// Every grid pair line's effects, computed once per game (`GameDef::lines`).
#[derive(Clone, Debug, Default)]
pub(crate) struct LinePlan {
    /// The lines' effects in search order.
    pub(crate) lines: Vec<PairLine>,
    /// Whether every type has a bit of its own (at most 64 types), so that a type bit set in [`Live`]
    /// means that type has sprites; with more types, bits are shared and only their absence is certain.
    pub(crate) exact: bool,
}

/// Lays the pair lines out for the search.
pub(crate) fn plan(def: &GameDef, rules: &Rules) -> LinePlan {
    let mut plan = LinePlan { exact: def.types.len() <= 64, ..LinePlan::default() };
    let bits = |t: u16| def.subtypes.of(t).iter().fold(0, |m, &s| m | type_bit(s));
    for (a, b, efs) in &rules.pairs {
        let (types_a, types_b) = (bits(*a), bits(*b));
        for &e in efs {
            let ef = &rules.effects[e];
            plan.lines.push(PairLine {
                a: *a,
                b: *b,
                effect: e,
                name_id: ef.name_id,
                moves_others: ef.moves_others,
                subs_a: def.subtypes.range(*a),
                subs_b: def.subtypes.range(*b),
                types_a,
                types_b,
            });
        }
    }
    plan
}

/// The type bits of the types with sprites as pair effects start: a superset of the types with sprites at
/// any point of them, once [`Live::created`] has seen each effect's new sprites (nothing leaves a type's
/// list or the static counts before the end of the tick). With shared bits (more than 64 types) a set bit
/// is confirmed from the state.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Live {
    /// Types with moving sprites (killed ones included until the end of the tick).
    moving: u64,
    /// Types with live static sprites.
    statics: u64,
    /// [`LinePlan::exact`].
    exact: bool,
}

impl Live {
    /// The live types of `st` now.
    pub(crate) fn of(st: &State, exact: bool) -> Live {
        let (mut moving, mut statics) = (0, 0);
        for (t, w) in st.type_off.windows(2).enumerate() {
            let bit = type_bit(t as u16);
            // Without a branch per type: which types have sprites changes from tick to tick.
            moving |= bit & 0u64.wrapping_sub(u64::from(w[1] > w[0]));
            statics |= bit & 0u64.wrapping_sub(u64::from(st.static_live.get(t).is_some_and(|&n| n > 0)));
        }
        Live { moving, statics, exact }
    }

    /// Whether a type of `subs` (whose bits are `bits`) has moving sprites in its list.
    #[inline]
    pub(crate) fn any_moving(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        self.moving & bits != 0 && (self.exact || subs.iter().any(|&t| st.type_len(t) > 0))
    }

    /// Whether a type of `subs` (whose bits are `bits`) has live static sprites.
    #[inline]
    pub(crate) fn any_static(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        self.statics & bits != 0 && (self.exact || subs.iter().any(|&t| st.static_live[t as usize] > 0))
    }

    /// The moving bits, when every type has a bit of its own (bit `t` is type `t`).
    #[inline]
    pub(crate) fn exact_moving(&self) -> Option<u64> {
        self.exact.then_some(self.moving)
    }

    /// Whether type `t` has moving sprites in its list.
    #[inline]
    pub(crate) fn has_moving(&self, st: &State, t: u16) -> bool {
        self.moving & type_bit(t) != 0 && (self.exact || st.type_len(t) > 0)
    }

    /// Adds the types of the sprites from index `from` on (those an effect just created).
    #[inline]
    pub(crate) fn created(&mut self, st: &State, from: usize) {
        for s in st.sprites.get(from..).unwrap_or(&[]) {
            self.moving |= type_bit(s.ty);
        }
    }
}
