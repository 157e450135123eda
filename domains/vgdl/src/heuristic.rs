//! GVGAI's `SimpleStateHeuristic` (used by the one-step look-ahead sample agent), registered as `simple-state`.

use rhea_core::registry::{Build, Descriptor};
use rhea_core::{Evaluator, Outcome, SearchContext};

use crate::game::{Category, VgdlGame};
use crate::state::{State, Winner};

/// GVGAI's `SimpleStateHeuristic.evaluateState`, exactly (`ENGINE-NOTES.md` §5):
/// a loss is -999999999; otherwise the score plus a win bonus, minus NPC or portal distances.
///
/// The distance terms use the closest sprite of the *last* non-empty NPC (or portal) type, as GVGAI's loop
/// overwrites its minimum. On a state that is not a VGDL state it falls back to the win-score value.
#[derive(Clone, Debug, Default)]
pub struct SimpleState;

impl SimpleState {
    /// The heuristic value of a VGDL state.
    pub fn value(game: &VgdlGame, state: &State) -> f64 {
        let won = match state.winner() {
            Winner::Wins => 1_000_000_000.0,
            Winner::Loses => return -999_999_999.0,
            Winner::None => 0.0,
        };
        let score = state.score();
        let npcs = game.positions_by_type(state, Category::Npc);
        let mut min_distance = f64::INFINITY;
        let mut npc_counter = 0usize;
        if let Some(lists) = &npcs {
            for l in lists {
                if let Some(first) = l.first() {
                    min_distance = first.sq_dist;
                    npc_counter += l.len();
                }
            }
        }
        let Some(portals) = game.positions_by_type(state, Category::Portal) else {
            return if npc_counter == 0 {
                score + won * 100_000_000.0
            } else {
                -min_distance / 100.0 + (-(npc_counter as f64)) * 100.0 + score + won * 100_000_000.0
            };
        };
        let mut min_portal: Option<f64> = None;
        for l in &portals {
            if let Some(first) = l.first() {
                min_portal = Some(first.sq_dist);
            }
        }
        match min_portal {
            None => score + won * 100_000_000.0,
            Some(d) => score + won * 1_000_000.0 - d * 10.0,
        }
    }
}

impl Evaluator for SimpleState {
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64 {
        if let (Some(game), Some(state)) =
            (ctx.game_any().downcast_ref::<VgdlGame>(), ctx.state_any().downcast_ref::<State>())
        {
            return SimpleState::value(game, state);
        }
        if ctx.is_over() {
            match ctx.outcome() {
                Outcome::Win => return 1000.0,
                Outcome::Loss => return -1000.0,
                Outcome::None => {}
            }
        }
        ctx.score()
    }
}

inventory::submit! {
    Descriptor {
        name: "simple-state",
        summary: "GVGAI's SimpleStateHeuristic: score, win bonus, NPC and portal distances (VGDL only)",
        params: &[],
        build: Build::Evaluator(|_| Ok(Box::new(SimpleState))),
    }
}
