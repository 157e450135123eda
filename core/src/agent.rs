//! Agents: a policy that picks an action at each decision under a forward-model budget.

use dyn_clone::DynClone;

use crate::search::SearchContext;

/// How an agent wants its search context set up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AgentSettings {
    /// Forward-model calls per decision.
    pub budget: u64,
    /// Whether the no-op is offered as an action (GVGAI's sample RHEA: yes; sample MCTS: no).
    pub include_nil: bool,
}

/// A decision maker: state in (the context's root), action index out, within the context's budget.
///
/// # For implementors
/// Reach the forward model only through `ctx`; draw randomness only from `ctx.rng()`.
/// Return an index in `0..ctx.num_actions()`; `act` is never called on a game that is over
/// or with no action. No IO, no panic.
pub trait Agent: DynClone + Send {
    /// The budget and action set this agent wants.
    fn settings(&self) -> AgentSettings;
    /// Chooses the action index to play at `ctx`'s root.
    fn act(&mut self, ctx: &mut dyn SearchContext) -> usize;
    /// Forgets what was learnt in the last episode. Default: nothing.
    fn reset(&mut self) {}
    /// Changes the per-decision budget (the command line's `--budget`).
    fn set_budget(&mut self, budget: u64);
}
dyn_clone::clone_trait_object!(Agent);
