//! Rhea's laboratory: experiment grids, the parallel runner, the results store, statistics and reports.
#![deny(missing_docs)]

pub mod domains;
pub mod play;
pub mod stats;
