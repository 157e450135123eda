//! Integration tests of the seeders and agents, one module per area.

mod budget;
mod configs;
mod mcts;
mod one_step;
mod quasi;
mod registry;
mod shift;
mod stability;
mod util;
