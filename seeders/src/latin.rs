//! The `latin-hypercube` seeder: the discrete Latin hypercube, per-gene balanced.

use rand::{Rng, RngCore};
use rhea_core::registry::{Build, Descriptor};
use rhea_core::{Evaluator, Population, SearchContext, Seeder};

/// At each gene position, the P individuals take consecutive blocks of independent random permutations
/// of the N actions (`ceil(P / N)` blocks, the last one cut short): every action appears `floor(P / N)`
/// or `ceil(P / N)` times at every position, so every first action is covered when `P >= N`.
/// Positions are drawn independently. Spends no forward-model call.
#[derive(Clone, Debug, Default)]
pub struct LatinHypercubeSeeder {
    perm: Vec<u32>,
}

impl LatinHypercubeSeeder {
    fn shuffle(&mut self, n: u32, rng: &mut dyn RngCore) {
        self.perm.clear();
        self.perm.extend(0..n);
        for i in (1..self.perm.len()).rev() {
            let j = rng.random_range(0..=i);
            self.perm.swap(i, j);
        }
    }
}

impl Seeder for LatinHypercubeSeeder {
    fn seed(&mut self, ctx: &mut dyn SearchContext, _evaluator: &dyn Evaluator, pop: &mut Population) {
        let n = ctx.num_actions() as u32;
        if n == 0 {
            return;
        }
        let rng = ctx.rng();
        for j in 0..pop.length() {
            for i in 0..pop.size() {
                if i % n as usize == 0 {
                    self.shuffle(n, rng);
                }
                pop.genes_mut(i)[j] = self.perm[i % n as usize];
            }
        }
    }
}

inventory::submit! {
    Descriptor {
        name: "latin-hypercube",
        summary: "per-gene balanced: each position takes blocks of random permutations of the actions",
        params: &[],
        build: Build::Seeder(|_| Ok(Box::new(LatinHypercubeSeeder::default()))),
    }
}
