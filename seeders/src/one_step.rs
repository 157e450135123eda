//! B-1SLA-S: the first individual is one-step look-ahead chained L times.

use rand::Rng;
use rhea_core::registry::{Build, Descriptor};
use rhea_core::{Evaluator, Population, SearchContext, Seeder};

use crate::common::{EPSILON, fill_random, fill_with_mutants, noise};

/// Save slots the seeder uses for the chain's current state and the best next state. Nothing else runs
/// while a seeder seeds, and the slots are scratch afterwards, so the lowest two keep the context's slot
/// table small.
pub const SLOTS: [usize; 2] = [0, 1];

/// The B-1SLA-S seeder (seed paper, section IV-C).
///
/// From the decision's root, for each gene in turn: try every action from the current simulated state
/// (N forward-model calls), keep the best by the pipeline's evaluator (exact ties broken by GVGAI's
/// noise), advance to it, repeat. The chain stops when the game ends or the budget runs out (a step cut
/// short keeps the best of the actions it tried); the remaining genes are random. Save slots hold the
/// chain's state, so no prefix is replayed: the chain costs at most `L * N` calls.
///
/// When the chain reached the end of its genes or of the game, the value of the state it reached is the
/// individual's fitness (what [`rhea_core::evaluate_sequence`] would compute, without spending its calls
/// again). Individuals `1..P` are one-gene mutations of it, left for RHEA to evaluate.
#[derive(Clone, Debug, Default)]
pub struct OneStepLookAheadSeeder;

impl Seeder for OneStepLookAheadSeeder {
    fn seed(&mut self, ctx: &mut dyn SearchContext, evaluator: &dyn Evaluator, pop: &mut Population) {
        let n = ctx.num_actions();
        let l = pop.length();
        if pop.is_empty() || n == 0 {
            return;
        }
        let [mut base, mut best_slot] = SLOTS;
        ctx.reset();
        ctx.save(base);
        let mut filled = 0;
        let mut exhausted = false;
        while filled < l && !exhausted {
            let mut best = None;
            let mut best_v = f64::NEG_INFINITY;
            for a in 0..n {
                ctx.load(base);
                if !ctx.advance(a) {
                    exhausted = true;
                    break;
                }
                let v = noise(evaluator.evaluate(ctx), EPSILON, ctx.rng().random());
                if v > best_v {
                    best_v = v;
                    best = Some(a);
                    ctx.save(best_slot);
                }
            }
            let Some(a) = best else { break };
            pop.genes_mut(0)[filled] = a as u32;
            filled += 1;
            std::mem::swap(&mut base, &mut best_slot);
            ctx.load(base);
            if ctx.is_over() {
                break;
            }
        }
        ctx.load(base);
        let complete = filled == l || ctx.is_over();
        if complete {
            let f = evaluator.evaluate(ctx);
            pop.set_fitness(0, f);
        }
        ctx.reset();
        fill_random(&mut pop.genes_mut(0)[filled..], n as u32, ctx.rng());
        fill_with_mutants(pop, n as u32, ctx.rng());
    }
}

inventory::submit! {
    Descriptor {
        name: "one-step-look-ahead",
        summary: "B-1SLA-S: greedy one-step look-ahead chained L times (<= L*N calls); mutations of it",
        params: &[],
        build: Build::Seeder(|_| Ok(Box::new(OneStepLookAheadSeeder))),
    }
}
