//! Evaluators: the heuristic that turns a simulated state into a fitness.

use dyn_clone::DynClone;

use crate::game::Outcome;
use crate::search::SearchContext;

/// Scores the context's current simulated state; higher is better.
///
/// # For implementors
/// Deterministic, no IO, no forward-model calls (the context is read through `&`), no panic.
/// Domain-specific evaluators downcast [`SearchContext::state_any`] and report a neutral value
/// when the state is of another domain.
pub trait Evaluator: DynClone + Send + Sync {
    /// The value of `ctx`'s simulated state.
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64;
}
dyn_clone::clone_trait_object!(Evaluator);

/// GVGAI's `WinScoreHeuristic`: +1000 for a win, -1000 for a loss, else the score.
#[derive(Clone, Debug)]
pub struct WinScore {
    /// The value of a won state (GVGAI: 1000).
    pub win: f64,
    /// The value of a lost state (GVGAI: -1000).
    pub loss: f64,
}

impl Default for WinScore {
    fn default() -> WinScore {
        WinScore { win: 1000.0, loss: -1000.0 }
    }
}

impl Evaluator for WinScore {
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64 {
        if ctx.is_over() {
            match ctx.outcome() {
                Outcome::Win => return self.win,
                Outcome::Loss => return self.loss,
                Outcome::None => {}
            }
        }
        ctx.score()
    }
}

/// GVGAI's sample MCTS value: the score, plus 1e7 on a win or minus 1e7 on a loss.
#[derive(Clone, Debug)]
pub struct MctsValue {
    /// Added on a win (GVGAI: 1e7).
    pub bonus: f64,
}

impl Default for MctsValue {
    fn default() -> MctsValue {
        MctsValue { bonus: 1e7 }
    }
}

impl Evaluator for MctsValue {
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64 {
        let s = ctx.score();
        match (ctx.is_over(), ctx.outcome()) {
            (true, Outcome::Win) => s + self.bonus,
            (true, Outcome::Loss) => s - self.bonus,
            _ => s,
        }
    }
}

/// The raw game score of the simulated state, whatever the outcome.
#[derive(Clone, Debug, Default)]
pub struct RawScore;

impl Evaluator for RawScore {
    fn evaluate(&self, ctx: &dyn SearchContext) -> f64 {
        ctx.score()
    }
}
