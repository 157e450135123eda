//! Rhea's seeders (how each decision's population starts), each a registered plugin.
//!
//! * `random`: uniformly random genes (the paper's A-Vanilla).
//!
//! Seeders spend forward-model calls only through the search context, do no IO and never panic.
#![deny(missing_docs)]

pub mod random;

pub use random::RandomSeeder;
