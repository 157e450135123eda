//! Terminations, checked in file order at the end of a tick.
//!
//! A StopCounter sets whether the counter terminations may fire when it is checked, so the counters listed
//! after it see this tick's value and those before it the value of the last check (an earlier tick, or
//! true before any). GVGAI keeps that flag in a static field, shared by every game and forward-model copy
//! in the JVM: a counter listed before a StopCounter reads whatever game or simulation last checked one
//! (here: this state's last check), and a new game starts with the previous game's value (here: true, as in
//! a fresh JVM). Counters listed after their StopCounter are exact in any case.

use crate::def::{GameDef, TermKind};
use crate::state::{NONE, State, Winner};
use crate::world::{group_len, live_count};

pub(super) fn termination_handling(def: &GameDef, st: &mut State) {
    for term in &def.terminations {
        if st.ended {
            break;
        }
        let may_end = !st.cannot_end;
        let done = match &term.kind {
            TermKind::SpriteCounter { itype } => may_end && live_count(def, st, *itype) <= term.limit,
            TermKind::SpriteCounterMore { itype } => may_end && live_count(def, st, *itype) >= term.limit,
            TermKind::MultiSpriteCounter { itypes, min } => {
                let n: i32 = itypes.iter().map(|&t| live_count(def, st, t)).sum();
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
            TermKind::StopCounter { itypes, min } => {
                let n: i32 = itypes.iter().map(|&t| live_count(def, st, t)).sum();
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
