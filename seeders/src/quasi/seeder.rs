//! The `quasi-random` seeder: individual `i` is point `i` of a randomised low-discrepancy set.

use rand::{Rng, RngCore};
use rhea_core::registry::{Build, Default, Descriptor, Param, Params};
use rhea_core::{Evaluator, Population, SearchContext, Seeder};

use super::halton::{DigitScramble, primes, radical_inverse};
use super::sobol::{Sobol, owen_scramble, to_unit};

/// The low-discrepancy sequence behind the genes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sequence {
    /// Sobol' (base 2), at most 64 sequence dimensions.
    Sobol,
    /// Halton (dimension `j` in the `j`-th prime base), any number of dimensions.
    Halton,
}

/// How the points are randomised every decision.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scramble {
    /// Sobol': Burley's hash-based Owen scramble, one seed per dimension. Halton: a random permutation of
    /// the digits at each position per dimension (Owen's for the leading digit).
    Owen,
    /// Sobol': a random digital shift (XOR). Halton: a random Cranley-Patterson shift (mod 1), which keeps
    /// the large-prime weakness (ALGORITHMS.md, pitfall 2); offered for comparison.
    Shift,
}

/// Individual `i` takes point `i` of a low-discrepancy set in `[0, 1)^L`, gene `j` being
/// `min(N - 1, floor(u_j * N))`.
///
/// * The set is randomised afresh every decision (scramble seeds or shifts from `ctx.rng()`), so no two
///   ticks get the same deterministic population and the all-zeros origin of the raw sequences never
///   appears by construction.
/// * With `stratify_first` (the default), gene 0 takes the randomly rotated lattice coordinate
///   `frac(i / P + U)` and the other genes the sequence's dimensions (a randomised Hammersley set): gene 0
///   is the action played, and this gives every action to at least `floor(P / N)` individuals, so every
///   first action is covered when `P >= N`; the raw sequence guarantees that only when P is a power of 2.
/// * Sobol' has 64 dimensions; genes past them are filled by a per-gene Latin stratification
///   (`(perm(i) + U) / P`), the late genes mattering least in an action sequence.
///
/// Spends no forward-model call.
#[derive(Clone, Debug)]
pub struct QuasiRandomSeeder {
    /// The sequence.
    pub sequence: Sequence,
    /// The randomisation.
    pub scramble: Scramble,
    /// Whether gene 0 is the stratified lattice coordinate.
    pub stratify_first: bool,
    sobol: Sobol,
    primes: Vec<u32>,
    digits: DigitScramble,
    perm: Vec<usize>,
}

impl QuasiRandomSeeder {
    /// A seeder with these settings.
    pub fn new(sequence: Sequence, scramble: Scramble, stratify_first: bool) -> QuasiRandomSeeder {
        QuasiRandomSeeder {
            sequence,
            scramble,
            stratify_first,
            sobol: Sobol::new(),
            primes: Vec::new(),
            digits: DigitScramble::default(),
            perm: Vec::new(),
        }
    }

    fn from_params(p: &Params) -> Result<QuasiRandomSeeder, String> {
        let sequence = match p.str("sequence")? {
            "sobol" => Sequence::Sobol,
            "halton" => Sequence::Halton,
            other => return Err(format!("sequence `{other}` is not one of: sobol, halton")),
        };
        let scramble = match p.str("scramble")? {
            "owen" => Scramble::Owen,
            "shift" => Scramble::Shift,
            other => return Err(format!("scramble `{other}` is not one of: owen, shift")),
        };
        Ok(QuasiRandomSeeder::new(sequence, scramble, p.bool("stratify_first")?))
    }

    /// Writes coordinate `dim` of the sequence, randomised, as gene `gene` of every individual.
    fn fill_dimension(&mut self, dim: usize, gene: usize, pop: &mut Population, n: u32, rng: &mut dyn RngCore) {
        let p = pop.size();
        let to_gene = |u: f64| ((u * n as f64) as u32).min(n - 1);
        match self.sequence {
            Sequence::Sobol if dim < self.sobol.dimensions() => {
                let key = rng.next_u32();
                for i in 0..p {
                    let x = self.sobol.point(i as u32, dim);
                    let x = match self.scramble {
                        Scramble::Owen => owen_scramble(x, key),
                        Scramble::Shift => x ^ key,
                    };
                    pop.genes_mut(i)[gene] = to_gene(to_unit(x));
                }
            }
            Sequence::Sobol => {
                self.perm.clear();
                self.perm.extend(0..p);
                for i in (1..p).rev() {
                    let j = rng.random_range(0..=i);
                    self.perm.swap(i, j);
                }
                for i in 0..p {
                    let u = (self.perm[i] as f64 + rng.random::<f64>()) / p as f64;
                    pop.genes_mut(i)[gene] = to_gene(u);
                }
            }
            Sequence::Halton => {
                if self.primes.len() <= dim {
                    self.primes = primes(dim + 1);
                }
                let base = self.primes[dim];
                match self.scramble {
                    Scramble::Owen => {
                        self.digits.draw(base, p as u32, rng);
                        for i in 0..p {
                            pop.genes_mut(i)[gene] = to_gene(self.digits.apply(i as u32));
                        }
                    }
                    Scramble::Shift => {
                        let shift: f64 = rng.random();
                        for i in 0..p {
                            let u = (radical_inverse(i as u32, base) + shift).fract();
                            pop.genes_mut(i)[gene] = to_gene(u);
                        }
                    }
                }
            }
        }
    }
}

impl Seeder for QuasiRandomSeeder {
    fn seed(&mut self, ctx: &mut dyn SearchContext, _evaluator: &dyn Evaluator, pop: &mut Population) {
        let n = ctx.num_actions() as u32;
        let (p, l) = (pop.size(), pop.length());
        if p == 0 || l == 0 || n == 0 {
            return;
        }
        let rng = ctx.rng();
        let mut first_dim_gene = 0;
        if self.stratify_first {
            let rotation: f64 = rng.random();
            for i in 0..p {
                let u = (i as f64 / p as f64 + rotation).fract();
                pop.genes_mut(i)[0] = ((u * n as f64) as u32).min(n - 1);
            }
            first_dim_gene = 1;
        }
        for gene in first_dim_gene..l {
            self.fill_dimension(gene - first_dim_gene, gene, pop, n, rng);
        }
    }
}

inventory::submit! {
    Descriptor {
        name: "quasi-random",
        summary: "individuals are points of a scrambled Sobol' or Halton set, randomised every decision",
        params: &[
            Param { name: "sequence", default: Default::Str("sobol"), doc: "sobol | halton" },
            Param { name: "scramble", default: Default::Str("owen"), doc: "owen (nested) | shift (digital or Cranley-Patterson)" },
            Param { name: "stratify_first", default: Default::Bool(true), doc: "gene 0 from a rotated lattice i/P (covers every action when P >= N)" },
        ],
        build: Build::Seeder(|p| Ok(Box::new(QuasiRandomSeeder::from_params(p)?))),
    }
}
