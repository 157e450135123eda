//! The pair lines as the collision search reads them every tick, laid out once per game, and the view of
//! which types have sprites ([`Live`], over the state's type bits).
//!
//! Most lines of a tick find no first or no second sprite (transformed-into types, spent spawners, bullets
//! not yet fired), and deciding so from the type definitions costs a few cache lines per line: each type's
//! definition and its subtype list live apart. Here each line carries its types' bits (their subtypes are
//! in `GameDef::subtypes`), so a line with no live type on either side is passed over in two tests.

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
    /// Whether every type has a bit of its own (at most 64 types), so that a set bit of the state's type
    /// bits means that type has sprites; with more types, bits are shared and only their absence is certain.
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

/// Which types have sprites, from the state's type bits ([`State::live_types`], [`State::static_types`],
/// kept as sprites are created and removed). With shared bits (more than 64 types) a set bit is confirmed
/// from the state's lists.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Live {
    /// [`LinePlan::exact`].
    exact: bool,
}

impl Live {
    /// The view for a game whose plan is `plan`.
    pub(crate) fn of(plan: &LinePlan) -> Live {
        Live { exact: plan.exact }
    }

    /// Whether a type of `subs` (whose bits are `bits`) has moving sprites in its list.
    #[inline]
    pub(crate) fn any_moving(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        st.live_types & bits != 0 && (self.exact || subs.iter().any(|&t| st.type_len(t) > 0))
    }

    /// Whether a type of `subs` (whose bits are `bits`) has live static sprites.
    #[inline]
    pub(crate) fn any_static(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        st.static_types & bits != 0 && (self.exact || subs.iter().any(|&t| st.static_live[t as usize] > 0))
    }

    /// The moving bits, when every type has a bit of its own (bit `t` is type `t`).
    #[inline]
    pub(crate) fn exact_moving(&self, st: &State) -> Option<u64> {
        self.exact.then_some(st.live_types)
    }

    /// Whether type `t` has moving sprites in its list.
    #[inline]
    pub(crate) fn has_moving(&self, st: &State, t: u16) -> bool {
        st.live_types & type_bit(t) != 0 && (self.exact || st.type_len(t) > 0)
    }
}
