//! The random seeder.

use rand::Rng;
use rhea_core::registry::{Build, Descriptor};
use rhea_core::{Evaluator, Population, SearchContext, Seeder};

/// Every gene of every individual uniformly random in `0..num_actions`; spends no forward-model call.
#[derive(Clone, Debug, Default)]
pub struct RandomSeeder;

impl Seeder for RandomSeeder {
    fn seed(&mut self, ctx: &mut dyn SearchContext, _evaluator: &dyn Evaluator, pop: &mut Population) {
        let n = ctx.num_actions().max(1) as u32;
        let rng = ctx.rng();
        for i in 0..pop.size() {
            for g in pop.genes_mut(i) {
                *g = rng.random_range(0..n);
            }
        }
    }
}

inventory::submit! {
    Descriptor {
        name: "random",
        summary: "uniformly random genes; no forward-model calls",
        params: &[],
        build: Build::Seeder(|_| Ok(Box::new(RandomSeeder))),
    }
}
