//! Seeders: how the population of each decision starts.

use dyn_clone::DynClone;

use crate::evaluator::Evaluator;
use crate::genome::Population;
use crate::search::SearchContext;

/// Fills the initial population of a decision.
///
/// The population arrives sized `P x L` with every fitness `NaN`. A seeder writes every gene
/// (each in `0..ctx.num_actions()`) and may evaluate individuals itself (set their fitness);
/// the RHEA loop evaluates the rest. Forward-model calls go through `ctx` and come out of the
/// decision's budget.
///
/// # For implementors
/// Deterministic for a given `ctx.rng()` stream, no IO, no panic. State kept across decisions
/// (a shift buffer) lives in `self` and is cleared by `reset`.
pub trait Seeder: DynClone + Send {
    /// Writes the initial population for the decision at `ctx`'s root.
    fn seed(&mut self, ctx: &mut dyn SearchContext, evaluator: &dyn Evaluator, population: &mut Population);

    /// Sees the final population of the decision and the action index played. Default: nothing.
    fn observe(&mut self, _final_population: &Population, _played: usize) {}

    /// Forgets everything learnt in an episode. Default: nothing.
    fn reset(&mut self) {}
}
dyn_clone::clone_trait_object!(Seeder);
