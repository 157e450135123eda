//! One GVGAI game cycle on the flat state, in GVGAI's order (`ENGINE-NOTES.md` §4.3-4.5, §4.9): the avatar,
//! the other sprites (reverse draw order), event handling (TIME, EOS, pair effects), the kill list,
//! terminations and the time limit.
//!
//! Every random draw happens at the point and in the order GVGAI makes it, through [`JavaDraws`], so a game
//! driven by `JavaRandom::new(seed)` replays the Java engine exactly.
//!
//! [`JavaDraws`]: crate::java_random::JavaDraws

mod avatar;
mod build;
mod cells;
mod chase;
mod collide;
mod lines;
mod npc;
mod terminate;
mod touch;

use std::cell::RefCell;

use rand::RngCore;

pub(crate) use build::{initial_state, split_statics};
pub(crate) use lines::{LinePlan, plan as plan_lines};
pub(crate) use terminate::{Counted, plan as plan_counts};
pub(crate) use touch::{TouchPlan, plan as plan_touch};

use crate::actions;
use crate::def::{GameDef, MAX_TIMESTEPS, SpriteLoop};
use crate::effects::Rules;
use crate::physics::pre_movement;
use crate::state::{NONE, Sprite, State, Winner};
use crate::values::Dir;
use crate::world::{class_of, clear_all};

/// Lists reused from tick to tick. They carry nothing from one tick to the next, so they live apart from the
/// state (one set per thread) and copying a state never copies them.
#[derive(Default)]
pub(crate) struct Scratch {
    group: Vec<u32>,
    lens: Vec<u32>,
    sweep: Vec<u64>,
    cand: Vec<u32>,
    near: Vec<(u32, u32)>,
    first: Vec<u32>,
    hits: Vec<u32>,
    dirs: Vec<Dir>,
    targets: Vec<u32>,
    corners: Vec<(i32, i32)>,
    masks: cells::MaskCache,
    touch: touch::Touch,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// One game cycle with the avatar's `action` (GVGAI `gameCycle`/`ForwardModel.advance`).
pub(crate) fn step(def: &GameDef, rules: &Rules, st: &mut State, action: u32, rng: &mut dyn RngCore) {
    if st.ended {
        return;
    }
    // Borrowed in place: a tick never starts another tick on the same thread, and moving the lists out and
    // back would copy the whole struct twice per call.
    SCRATCH.with(|c| {
        let sc = &mut *c.borrow_mut();
        sc.masks.bind(def);
        cycle(def, rules, st, action, rng, sc)
    });
}

fn cycle(def: &GameDef, rules: &Rules, st: &mut State, action: u32, rng: &mut dyn RngCore, sc: &mut Scratch) {
    st.tick += 1;
    // Avatar first.
    st.last_action = -1;
    let av = st.avatar;
    if av != NONE && !st.sprites[av as usize].has(Sprite::DISABLED) {
        let legal = class_of(def, &st.sprites[av as usize]).map(|c| c.avatar_actions()).unwrap_or(&[]);
        let applied = if legal.contains(&action) { action } else { actions::NIL };
        st.last_action = applied as i8;
        pre_movement(&mut st.sprites[av as usize]);
        avatar::update_avatar(def, st, av, applied);
    }
    // Other sprites, reverse draw order, creation order within a type.
    for &(t, sprite_loop) in &def.update_order {
        if st.type_len(t) == 0 {
            continue;
        }
        match sprite_loop {
            SpriteLoop::Passive => {
                npc::base_updates(def, st, t);
                continue;
            }
            SpriteLoop::Random => {
                npc::random_updates(def, st, t, rng);
                continue;
            }
            SpriteLoop::Chase => {
                npc::chaser_updates(def, st, t, rng, sc);
                continue;
            }
            SpriteLoop::General => {}
        }
        // A type's sprites all share its class.
        let Some(class) = def.types[t as usize].class else { continue };
        let mut k = 0;
        while k < st.type_len(t) {
            let i = st.type_nth(t, k);
            k += 1;
            let s = &mut st.sprites[i as usize];
            if s.has(Sprite::DISABLED) {
                continue;
            }
            pre_movement(s);
            npc::update_sprite(def, st, i, class, rng, sc);
        }
    }
    collide::event_handling(def, rules, st, rng, sc);
    clear_all(def, st);
    terminate::termination_handling(def, st);
    if st.tick >= MAX_TIMESTEPS {
        st.ended = true;
        if st.winner != Winner::Wins {
            st.winner = Winner::Loses;
        }
    }
}
