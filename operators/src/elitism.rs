//! Elitism: how many of the best individuals survive a generation unchanged.

use rand::RngCore;
use rhea_core::registry::{Build, Default, Descriptor, Param};
use rhea_core::{Breeding, Operator, Stage};

/// The best `count` individuals are copied into the next generation.
#[derive(Clone, Debug)]
pub struct Elitism {
    /// How many survive.
    pub count: usize,
}

impl Operator for Elitism {
    fn stage(&self) -> Stage {
        Stage::Generation
    }

    fn apply(&self, b: &mut Breeding<'_>, _rng: &mut dyn RngCore) {
        b.elites = self.count;
    }
}

inventory::submit! {
    Descriptor {
        name: "elitism",
        summary: "the best `count` individuals survive each generation unchanged",
        params: &[Param { name: "count", default: Default::Int(1), doc: "how many individuals survive" }],
        build: Build::Operator(|p| Ok(Box::new(Elitism { count: p.count("count", 0)? }))),
    }
}
