//! In-house statistics for reports: means with standard errors, the Mann-Whitney U test and the
//! Vargha-Delaney effect size.
//!
//! Written here rather than taken from a crate because statrs' exact Mann-Whitney path returns the
//! wrong tail (see the project's ALGORITHMS notes, section 6.2); every function is tested against
//! reference values computed with scipy.

mod mann_whitney;
mod normal;
mod summary;

pub use mann_whitney::{MannWhitney, Method, StatsError, mann_whitney};
pub use normal::{normal_cdf, normal_sf};
pub use summary::Summary;
