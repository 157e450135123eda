//! Open-loop Monte Carlo tree search (GVGAI's sample MCTS), shared by the C-MCTS-S seeder and the
//! D-MCTS agent.
//!
//! * [`OpenLoopTree`]: the tree and its search, over a flat arena reused across decisions.
//! * [`MctsSeeder`] (`mcts` seeder): spends a share of the budget on the tree, seeds the most-visited
//!   line and fills the rest of the population with its mutations.
//! * [`MctsAgent`] (`mcts` agent): spends the whole budget on the tree and plays the most-visited action.

mod agent;
mod seeder;
mod tree;

pub use agent::MctsAgent;
pub use seeder::{MctsSeeder, TreeValue};
pub use tree::{Bounds, ChildStats, MctsConfig, OpenLoopTree};
