//! Shared set-up for Rhea's criterion benchmarks (the benches themselves are in `benches/`).
#![deny(missing_docs)]
