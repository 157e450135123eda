//! Halton points: dimension `j` is the radical inverse in the `j`-th prime base, randomised either
//! by a Cranley-Patterson shift or by random digit permutations.

use rand::{Rng, RngCore};

/// The first `count` primes.
pub fn primes(count: usize) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::with_capacity(count);
    let mut c = 2u32;
    while out.len() < count {
        if out.iter().take_while(|&&p| p * p <= c).all(|&p| !c.is_multiple_of(p)) {
            out.push(c);
        }
        c += 1;
    }
    out
}

/// The radical inverse of `index` in base `base`: its digits mirrored after the radix point.
pub fn radical_inverse(mut index: u32, base: u32) -> f64 {
    let b = base as f64;
    let mut inv = 1.0 / b;
    let mut u = 0.0;
    while index > 0 {
        u += (index % base) as f64 * inv;
        index /= base;
        inv /= b;
    }
    u
}

/// A random digit scrambling of one Halton dimension for points `0..points`: an independent random
/// permutation of the base's digits at each position that varies among those points (Matousek's random
/// digit scrambling; for the leading digit it is the same as Owen's nested scramble), and a random tail
/// below them, which is what permuting the infinitely many trailing zero digits would give.
#[derive(Clone, Debug, Default)]
pub struct DigitScramble {
    base: u32,
    positions: usize,
    perms: Vec<u32>,
    tail: f64,
}

impl DigitScramble {
    /// Draws a scramble of base `base` for indices below `points`.
    pub fn draw(&mut self, base: u32, points: u32, rng: &mut dyn RngCore) {
        self.base = base.max(2);
        self.positions = 1;
        let mut reach = self.base as u64;
        while reach < points as u64 {
            reach *= self.base as u64;
            self.positions += 1;
        }
        let b = self.base as usize;
        self.perms.clear();
        for _ in 0..self.positions {
            let start = self.perms.len();
            self.perms.extend(0..self.base);
            for i in (1..b).rev() {
                let j = rng.random_range(0..=i);
                self.perms.swap(start + i, start + j);
            }
        }
        self.tail = rng.random::<f64>();
    }

    /// The scrambled radical inverse of `index` (which must be below the `points` it was drawn for;
    /// higher digits are ignored).
    pub fn apply(&self, mut index: u32) -> f64 {
        let b = self.base as f64;
        let mut inv = 1.0 / b;
        let mut u = 0.0;
        for k in 0..self.positions {
            let d = (index % self.base) as usize;
            index /= self.base;
            u += self.perms[k * self.base as usize + d] as f64 * inv;
            inv /= b;
        }
        (u + self.tail * inv * b).min(1.0 - f64::EPSILON)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn primes_and_radical_inverse() {
        assert_eq!(primes(8), vec![2, 3, 5, 7, 11, 13, 17, 19]);
        assert_eq!(radical_inverse(1, 2), 0.5);
        assert_eq!(radical_inverse(3, 2), 0.75);
        assert!((radical_inverse(5, 3) - (2.0 / 3.0 + 1.0 / 9.0)).abs() < 1e-12);
    }

    #[test]
    fn digit_scramble_keeps_one_point_per_leading_digit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut s = DigitScramble::default();
        for base in [2u32, 3, 7, 71] {
            s.draw(base, base, &mut rng);
            let mut cells: Vec<u32> = (0..base).map(|i| (s.apply(i) * base as f64) as u32).collect();
            cells.sort_unstable();
            assert_eq!(cells, (0..base).collect::<Vec<_>>(), "base {base}");
        }
    }
}
