//! The pair lines as the collision search reads them every tick, laid out once per game, and which of
//! their types have sprites (from the state's type bits).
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
    let mut plan = LinePlan { exact: crate::state::type_bits_exact(def.types.len()), ..LinePlan::default() };
    for (a, b, efs) in &rules.pairs {
        let (types_a, types_b) = (def.subtypes.bits(*a), def.subtypes.bits(*b));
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

impl LinePlan {
    /// Whether a type of `subs` (whose bits are `bits`) has moving sprites in its list, from the state's
    /// [`State::live_types`] (confirmed from the lists when bits are shared).
    #[inline]
    pub(crate) fn any_moving(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        st.live_types & bits != 0 && (self.exact || subs.iter().any(|&t| st.type_len(t) > 0))
    }

    /// Whether a type of `subs` (whose bits are `bits`) has live static sprites ([`State::static_types`]).
    #[inline]
    pub(crate) fn any_static(&self, st: &State, bits: u64, subs: &[u16]) -> bool {
        st.static_types & bits != 0 && (self.exact || subs.iter().any(|&t| st.static_live[t as usize] > 0))
    }

    /// The state's moving bits, when every type has a bit of its own (bit `t` is type `t`).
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

#[cfg(test)]
mod tests {
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};
    use rhea_core::Game;

    use crate::state::{State, type_bit};
    use crate::{PAPER_GAMES, VgdlGame};

    fn load(name: &str, level: usize) -> VgdlGame {
        let dir = std::path::Path::new(crate::BUNDLED_GAMES_DIR);
        let text = std::fs::read_to_string(dir.join(format!("{name}.txt"))).unwrap();
        let lt = std::fs::read_to_string(dir.join(format!("{name}_lvl{level}.txt"))).unwrap();
        VgdlGame::from_sources(&text, name, &lt, name).unwrap()
    }

    /// The bits the lines skip on, recomputed from the lists and counts.
    fn expected_bits(st: &State) -> (u64, u64) {
        let moving = st.type_off.windows(2).enumerate().filter(|(_, w)| w[1] > w[0]);
        let statics = st.static_live.iter().enumerate().filter(|(_, n)| **n > 0);
        (moving.fold(0, |m, (t, _)| m | type_bit(t as u16)), statics.fold(0, |m, (t, _)| m | type_bit(t as u16)))
    }

    /// The state's type bits are exactly the types with sprites in their lists and with live static
    /// sprites, after every tick of random play on every level of the 20 games and in every copy.
    #[test]
    fn the_type_bits_follow_the_sprites() {
        let mut ticks = 0;
        let mut changes = 0;
        for name in PAPER_GAMES {
            for level in 0..5 {
                let game = load(name, level);
                let mut rng = SmallRng::seed_from_u64(level as u64);
                let mut s = game.initial_state(&mut rng);
                let mut last = (s.live_types, s.static_types);
                for _ in 0..300 {
                    if game.is_over(&s) {
                        break;
                    }
                    let legal = game.legal_actions(&s);
                    let a = legal[rng.random_range(0..legal.len())];
                    game.advance(&mut s, a, &mut rng);
                    let copy = s.clone();
                    assert_eq!((s.live_types, s.static_types), expected_bits(&s), "{name} level {level}");
                    assert_eq!((copy.live_types, copy.static_types), (s.live_types, s.static_types));
                    changes += usize::from((s.live_types, s.static_types) != last);
                    last = (s.live_types, s.static_types);
                    ticks += 1;
                }
            }
        }
        // The bits must change as sprites come and go, or the test says nothing.
        assert!(ticks > 20_000 && changes > 500, "{ticks} ticks, {changes} changes of the bits");
    }

    /// Scenery that never moves leaves the state: an immovable type whose only effect is an EOS one
    /// (seaquest's surface, GVGAI's sky) and resources that are not oriented and that no effect moves
    /// (roguelike's coins and potions, hungrybirds' worms) are static sprites of the definition.
    #[test]
    fn scenery_that_never_moves_is_static() {
        let games = [("seaquest", &["surface"][..]), ("roguelike", &["coin", "potion"]), ("hungrybirds", &["worm"])];
        for (name, types) in games {
            let game = load(name, 0);
            let def = game.def();
            let initial = game.initial_state(&mut SmallRng::seed_from_u64(0));
            for ty in types {
                let t = def.types.iter().position(|td| td.name == *ty).unwrap();
                assert!(def.types[t].inert, "{name}: {ty} is not static");
                assert!(def.statics.iter().any(|s| s.ty as usize == t), "{name}: no static {ty} in level 0");
                assert!(initial.sprites.iter().all(|s| s.ty as usize != t), "{name}: {ty} is still in the state");
            }
        }
    }
}
