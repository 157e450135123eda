//! Sobol' points in up to 64 dimensions, with Joe and Kuo's direction numbers, and Burley's
//! hash-based Owen scramble.

/// The dimensions [`Sobol`] supports.
pub const MAX_DIMENSIONS: usize = 64;

/// Joe and Kuo's primitive polynomials and initial direction numbers for dimensions 2 to 64, as
/// `(degree s, coefficients a, m_1..m_s)`: the first rows of `new-joe-kuo-6.21201` (S. Joe and F. Y. Kuo,
/// "Constructing Sobol sequences with better two-dimensional projections", SIAM J. Sci. Comput. 30,
/// 2635-2654, 2008; table at https://web.maths.unsw.edu.au/~fkuo/sobol/). Dimension 1 is van der
/// Corput's sequence in base 2 and needs no row.
const JOE_KUO: [(u32, u32, &[u32]); MAX_DIMENSIONS - 1] = [
    (1, 0, &[1]),                                  // dimension 2
    (2, 1, &[1, 3]),                               // dimension 3
    (3, 1, &[1, 3, 1]),                            // dimension 4
    (3, 2, &[1, 1, 1]),                            // dimension 5
    (4, 1, &[1, 1, 3, 3]),                         // dimension 6
    (4, 4, &[1, 3, 5, 13]),                        // dimension 7
    (5, 2, &[1, 1, 5, 5, 17]),                     // dimension 8
    (5, 4, &[1, 1, 5, 5, 5]),                      // dimension 9
    (5, 7, &[1, 1, 7, 11, 19]),                    // dimension 10
    (5, 11, &[1, 1, 5, 1, 1]),                     // dimension 11
    (5, 13, &[1, 1, 1, 3, 11]),                    // dimension 12
    (5, 14, &[1, 3, 5, 5, 31]),                    // dimension 13
    (6, 1, &[1, 3, 3, 9, 7, 49]),                  // dimension 14
    (6, 13, &[1, 1, 1, 15, 21, 21]),               // dimension 15
    (6, 16, &[1, 3, 1, 13, 27, 49]),               // dimension 16
    (6, 19, &[1, 1, 1, 15, 7, 5]),                 // dimension 17
    (6, 22, &[1, 3, 1, 15, 13, 25]),               // dimension 18
    (6, 25, &[1, 1, 5, 5, 19, 61]),                // dimension 19
    (7, 1, &[1, 3, 7, 11, 23, 15, 103]),           // dimension 20
    (7, 4, &[1, 3, 7, 13, 13, 15, 69]),            // dimension 21
    (7, 7, &[1, 1, 3, 13, 7, 35, 63]),             // dimension 22
    (7, 8, &[1, 3, 5, 9, 1, 25, 53]),              // dimension 23
    (7, 14, &[1, 3, 1, 13, 9, 35, 107]),           // dimension 24
    (7, 19, &[1, 3, 1, 5, 27, 61, 31]),            // dimension 25
    (7, 21, &[1, 1, 5, 11, 19, 41, 61]),           // dimension 26
    (7, 28, &[1, 3, 5, 3, 3, 13, 69]),             // dimension 27
    (7, 31, &[1, 1, 7, 13, 1, 19, 1]),             // dimension 28
    (7, 32, &[1, 3, 7, 5, 13, 19, 59]),            // dimension 29
    (7, 37, &[1, 1, 3, 9, 25, 29, 41]),            // dimension 30
    (7, 41, &[1, 3, 5, 13, 23, 1, 55]),            // dimension 31
    (7, 42, &[1, 3, 7, 3, 13, 59, 17]),            // dimension 32
    (7, 50, &[1, 3, 1, 3, 5, 53, 69]),             // dimension 33
    (7, 55, &[1, 1, 5, 5, 23, 33, 13]),            // dimension 34
    (7, 56, &[1, 1, 7, 7, 1, 61, 123]),            // dimension 35
    (7, 59, &[1, 1, 7, 9, 13, 61, 49]),            // dimension 36
    (7, 62, &[1, 3, 3, 5, 3, 55, 33]),             // dimension 37
    (8, 14, &[1, 3, 1, 15, 31, 13, 49, 245]),      // dimension 38
    (8, 21, &[1, 3, 5, 15, 31, 59, 63, 97]),       // dimension 39
    (8, 22, &[1, 3, 1, 11, 11, 11, 77, 249]),      // dimension 40
    (8, 38, &[1, 3, 1, 11, 27, 43, 71, 9]),        // dimension 41
    (8, 47, &[1, 1, 7, 15, 21, 11, 81, 45]),       // dimension 42
    (8, 49, &[1, 3, 7, 3, 25, 31, 65, 79]),        // dimension 43
    (8, 50, &[1, 3, 1, 1, 19, 11, 3, 205]),        // dimension 44
    (8, 52, &[1, 1, 5, 9, 19, 21, 29, 157]),       // dimension 45
    (8, 56, &[1, 3, 7, 11, 1, 33, 89, 185]),       // dimension 46
    (8, 67, &[1, 3, 3, 3, 15, 9, 79, 71]),         // dimension 47
    (8, 70, &[1, 3, 7, 11, 15, 39, 119, 27]),      // dimension 48
    (8, 84, &[1, 1, 3, 1, 11, 31, 97, 225]),       // dimension 49
    (8, 97, &[1, 1, 1, 3, 23, 43, 57, 177]),       // dimension 50
    (8, 103, &[1, 3, 7, 7, 17, 17, 37, 71]),       // dimension 51
    (8, 115, &[1, 3, 1, 5, 27, 63, 123, 213]),     // dimension 52
    (8, 122, &[1, 1, 3, 5, 11, 43, 53, 133]),      // dimension 53
    (9, 8, &[1, 3, 5, 5, 29, 17, 47, 173, 479]),   // dimension 54
    (9, 13, &[1, 3, 3, 11, 3, 1, 109, 9, 69]),     // dimension 55
    (9, 16, &[1, 1, 1, 5, 17, 39, 23, 5, 343]),    // dimension 56
    (9, 22, &[1, 3, 1, 5, 25, 15, 31, 103, 499]),  // dimension 57
    (9, 25, &[1, 1, 1, 11, 11, 17, 63, 105, 183]), // dimension 58
    (9, 44, &[1, 1, 5, 11, 9, 29, 97, 231, 363]),  // dimension 59
    (9, 47, &[1, 1, 5, 15, 19, 45, 41, 7, 383]),   // dimension 60
    (9, 52, &[1, 3, 7, 7, 31, 19, 83, 137, 221]),  // dimension 61
    (9, 55, &[1, 1, 1, 3, 23, 15, 111, 223, 83]),  // dimension 62
    (9, 59, &[1, 1, 5, 13, 31, 15, 55, 25, 161]),  // dimension 63
    (9, 62, &[1, 1, 3, 13, 25, 47, 39, 87, 257]),  // dimension 64
];

/// The unscrambled Sobol' sequence: 32-bit direction numbers for every supported dimension.
#[derive(Clone, Debug)]
pub struct Sobol {
    directions: Vec<[u32; 32]>,
}

impl Default for Sobol {
    fn default() -> Sobol {
        Sobol::new()
    }
}

impl Sobol {
    /// Computes the direction numbers (Bratley and Fox's recurrence, as Joe and Kuo state it).
    pub fn new() -> Sobol {
        let mut directions = Vec::with_capacity(MAX_DIMENSIONS);
        let mut first = [0u32; 32];
        for (j, v) in first.iter_mut().enumerate() {
            *v = 1 << (31 - j);
        }
        directions.push(first);
        for &(s, a, m) in JOE_KUO.iter() {
            let s = s as usize;
            let mut v = [0u32; 32];
            for j in 0..32 {
                if j < s {
                    v[j] = m[j] << (31 - j);
                    continue;
                }
                let mut x = v[j - s] ^ (v[j - s] >> s);
                for k in 1..s {
                    if (a >> (s - 1 - k)) & 1 == 1 {
                        x ^= v[j - k];
                    }
                }
                v[j] = x;
            }
            directions.push(v);
        }
        Sobol { directions }
    }

    /// The number of dimensions available.
    pub fn dimensions(&self) -> usize {
        self.directions.len()
    }

    /// Coordinate `dim` of point `index` in Gray-code order (Antonov and Saleev), as a 32-bit binary
    /// fraction (divide by 2^32 for `[0, 1)`). Point 0 is the origin. `dim` must be below
    /// [`dimensions`](Self::dimensions); a larger one reads the last dimension.
    pub fn point(&self, index: u32, dim: usize) -> u32 {
        let v = &self.directions[dim.min(self.directions.len() - 1)];
        let mut gray = index ^ (index >> 1);
        let mut x = 0;
        let mut j = 0;
        while gray != 0 {
            if gray & 1 == 1 {
                x ^= v[j];
            }
            gray >>= 1;
            j += 1;
        }
        x
    }
}

/// Burley's nested uniform scramble ("Practical Hash-based Owen Scrambling", JCGT 9(4), 2020): the
/// Laine-Karras style hash is applied to the bit-reversed value, where each output bit depends only on
/// the bits below it, so in the original order each bit is flipped by a function of the bits above it:
/// an Owen scramble in base 2 drawn from `seed`.
pub fn owen_scramble(x: u32, seed: u32) -> u32 {
    let mut v = x.reverse_bits();
    v ^= v.wrapping_mul(0x3d20_adea);
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= v.wrapping_mul(0x0552_6c56);
    v ^= v.wrapping_mul(0x53a2_2864);
    v.reverse_bits()
}

/// A 32-bit binary fraction as a real in `[0, 1)`.
pub fn to_unit(x: u32) -> f64 {
    x as f64 / 4_294_967_296.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(s: &Sobol, i: u32, d: usize) -> f64 {
        to_unit(s.point(i, d))
    }

    #[test]
    fn first_points_match_the_published_sequence() {
        // scipy.stats.qmc.Sobol(d=3, scramble=False).random(8), the same Joe-Kuo numbers.
        let want = [
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.5],
            [0.75, 0.25, 0.25],
            [0.25, 0.75, 0.75],
            [0.375, 0.375, 0.625],
            [0.875, 0.875, 0.125],
            [0.625, 0.125, 0.875],
            [0.125, 0.625, 0.375],
        ];
        let s = Sobol::new();
        for (i, row) in want.iter().enumerate() {
            for (d, &w) in row.iter().enumerate() {
                assert_eq!(unit(&s, i as u32, d), w, "point {i} dimension {d}");
            }
        }
    }

    #[test]
    fn every_dimension_is_balanced_over_power_of_two_prefixes() {
        // Each one-dimensional projection of the first 2^m points has one point per interval of 2^-m.
        let s = Sobol::new();
        for d in 0..s.dimensions() {
            let mut seen = [false; 32];
            for i in 0..32u32 {
                let cell = (s.point(i, d) >> 27) as usize;
                assert!(!seen[cell], "dimension {d} puts two of 32 points in cell {cell}");
                seen[cell] = true;
            }
        }
    }

    #[test]
    fn owen_scramble_is_nested_and_a_bijection_on_leading_bits() {
        // A nested scramble maps each dyadic interval onto a dyadic interval of the same size: the top
        // k bits of the output depend only on the top k bits of the input, bijectively.
        for seed in [1u32, 0xdead_beef, 12345] {
            let mut images = std::collections::HashSet::new();
            for top in 0..256u32 {
                let a = owen_scramble(top << 24, seed) >> 24;
                let b = owen_scramble((top << 24) | 0x00ab_cdef, seed) >> 24;
                assert_eq!(a, b);
                images.insert(a);
            }
            assert_eq!(images.len(), 256);
        }
    }
}
