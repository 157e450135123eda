//! Small helpers the seeders and agents share: GVGAI's tie-break noise, random padding and
//! "the others are mutations of the first".

use rand::{Rng, RngCore};
use rhea_core::{Gene, Population};
use rhea_operators::mutate_one_gene;

/// GVGAI's tie-break epsilon (`SingleTreeNode.epsilon`, `Utils.noise` callers).
pub const EPSILON: f64 = 1e-6;

/// GVGAI's `Utils.noise(x, epsilon, r) = (x + epsilon) * (1 + epsilon * (r - 0.5))`: a perturbation
/// far below any real difference that breaks exact ties at random.
pub fn noise(x: f64, epsilon: f64, r: f64) -> f64 {
    (x + epsilon) * (1.0 + epsilon * (r - 0.5))
}

/// Fills `genes` with uniformly random values in `0..n` (nothing when `n == 0`).
pub fn fill_random(genes: &mut [Gene], n: u32, rng: &mut dyn RngCore) {
    if n == 0 {
        return;
    }
    for g in genes {
        *g = rng.random_range(0..n);
    }
}

/// Makes individuals `1..P` copies of individual 0, each with one gene changed to a different value
/// (the seed paper's "the others are mutations of it").
pub fn fill_with_mutants(pop: &mut Population, n: u32, rng: &mut dyn RngCore) {
    for i in 1..pop.size() {
        pop.copy_within(0, i);
        pop.invalidate(i);
        mutate_one_gene(pop.genes_mut(i), n, rng);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_keeps_order_of_distinct_values_and_breaks_ties() {
        assert!(noise(1.0, EPSILON, 0.0) < noise(2.0, EPSILON, 1.0));
        assert!(noise(3.0, EPSILON, 0.2) < noise(3.0, EPSILON, 0.8));
        assert!((noise(0.0, EPSILON, 0.5) - EPSILON).abs() < 1e-15);
    }
}
