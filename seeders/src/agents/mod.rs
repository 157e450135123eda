//! The simple agents of GVGAI's samples: one-step look-ahead and random.
//! (The MCTS agent lives with its tree in [`crate::mcts`].)

mod one_step;
mod random;

pub use one_step::OneStepLookAheadAgent;
pub use random::RandomAgent;
