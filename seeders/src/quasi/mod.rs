//! Quasi-random seeding: low-discrepancy point sets, randomised every decision, mapped to genes.
//!
//! * [`sobol`]: Sobol' points (Joe-Kuo direction numbers, 64 dimensions) and an Owen scramble.
//! * [`halton`]: Halton points with a random shift or random digit permutations.
//! * [`QuasiRandomSeeder`] (`quasi-random`): the seeder.

pub mod halton;
mod seeder;
pub mod sobol;

pub use seeder::{QuasiRandomSeeder, Scramble, Sequence};
