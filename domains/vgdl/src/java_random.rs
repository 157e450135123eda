//! `java.util.Random`, bit for bit, and Java's draws on top of any [`RngCore`].
//!
//! GVGAI's real game draws every random choice from one `new Random(seed)`; replaying its recordings exactly
//! needs the same generator and the same draw algorithms. [`JavaDraws`] puts those algorithms on every
//! [`RngCore`], so the engine can run the same code on [`JavaRandom`] (exact replay) or on a fast RNG (search).

use rand::RngCore;

const MULTIPLIER: i64 = 0x5DEE_CE66D;
const ADDEND: i64 = 0xB;
const MASK: i64 = (1 << 48) - 1;

/// java.util.Random bit for bit (48-bit LCG, seed scrambled with 0x5DEECE66D).
///
/// ```
/// use rhea_vgdl::{JavaDraws, JavaRandom};
/// let mut r = JavaRandom::new(0);
/// assert_eq!(r.java_next_int(10), 0); // new Random(0).nextInt(10) in Java
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JavaRandom {
    seed: i64,
}

impl JavaRandom {
    /// `new Random(seed)`.
    pub fn new(seed: i64) -> Self {
        JavaRandom { seed: (seed ^ MULTIPLIER) & MASK }
    }

    /// `setSeed(seed)`: restarts the stream as if just built with `seed`.
    pub fn set_seed(&mut self, seed: i64) {
        *self = JavaRandom::new(seed);
    }

    /// Java's protected `next(bits)` for `1 <= bits <= 32`: advances the LCG once and returns its top `bits` bits
    /// (as Java does, `next(32)` may be negative). `bits` outside that range is clamped into it.
    pub fn next_bits(&mut self, bits: u32) -> i32 {
        let bits = bits.clamp(1, 32);
        self.seed = (self.seed.wrapping_mul(MULTIPLIER).wrapping_add(ADDEND)) & MASK;
        (self.seed >> (48 - bits)) as i32
    }
}

impl RngCore for JavaRandom {
    /// Java `next(32)` as `u32` (that is `nextInt()`'s bits).
    fn next_u32(&mut self) -> u32 {
        self.next_bits(32) as u32
    }

    /// Java `nextLong()`: `((long) next(32) << 32) + next(32)`, the second half sign-extended.
    fn next_u64(&mut self) -> u64 {
        self.java_next_long() as u64
    }

    /// Java `nextBytes`: each `nextInt()` fills up to 4 bytes, low byte first.
    fn fill_bytes(&mut self, dst: &mut [u8]) {
        for chunk in dst.chunks_mut(4) {
            let mut rnd = self.next_u32();
            for byte in chunk {
                *byte = rnd as u8;
                rnd >>= 8;
            }
        }
    }
}

/// Java's draws on top of ANY RngCore, so the engine works with JavaRandom (exact GVGAI replay) or a fast RNG:
/// every Java draw is a function of Java next(32): next(k) == (next(32) as u32) >> (32-k).
///
/// On [`JavaRandom`] each method returns exactly what the same-named `java.util.Random` method returns and
/// consumes the same number of `next` calls.
pub trait JavaDraws: RngCore {
    /// Java `nextInt(bound)` incl. the power-of-two path and the rejection loop; uniform in `0..bound`.
    ///
    /// # Panics
    /// If `bound <= 0` (Java throws `IllegalArgumentException`); callers must check that a choice is non-empty.
    fn java_next_int(&mut self, bound: i32) -> i32 {
        assert!(bound > 0, "java_next_int: bound must be positive, got {bound}");
        let mut r = java_next(self, 31);
        let m = bound - 1;
        if bound & m == 0 {
            return ((bound as i64 * r as i64) >> 31) as i32;
        }
        let mut u = r;
        loop {
            r = u % bound;
            // Java's int arithmetic wraps: a negative sum means u fell in the last, incomplete bucket.
            if u.wrapping_sub(r).wrapping_add(m) >= 0 {
                return r;
            }
            u = java_next(self, 31);
        }
    }

    /// Java `nextFloat()`: `next(24) / 2^24`, in `[0, 1)`.
    fn java_next_float(&mut self) -> f32 {
        java_next(self, 24) as f32 / (1u32 << 24) as f32
    }

    /// Java `nextDouble()`: `((next(26) << 27) + next(27)) * 2^-53`, in `[0, 1)`.
    fn java_next_double(&mut self) -> f64 {
        let hi = java_next(self, 26) as i64;
        let lo = java_next(self, 27) as i64;
        ((hi << 27) + lo) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Java `nextBoolean()`: `next(1) != 0`.
    fn java_next_boolean(&mut self) -> bool {
        java_next(self, 1) != 0
    }

    /// Java `nextInt()`: `next(32)`, any `i32`.
    fn java_next_int_any(&mut self) -> i32 {
        self.next_u32() as i32
    }

    /// Java `nextLong()`: `((long) next(32) << 32) + next(32)`.
    fn java_next_long(&mut self) -> i64 {
        let hi = self.next_u32() as i32 as i64;
        let lo = self.next_u32() as i32 as i64;
        (hi << 32).wrapping_add(lo)
    }
}

impl<R: RngCore + ?Sized> JavaDraws for R {}

/// Java `next(bits)` for `1 <= bits <= 31`, derived from one `next(32)`.
fn java_next<R: RngCore + ?Sized>(rng: &mut R, bits: u32) -> i32 {
    (rng.next_u32() >> (32 - bits)) as i32
}

#[cfg(test)]
mod tests {
    //! Vectors printed by OpenJDK 17's java.util.Random (a throwaway program, not kept in the repo).
    use super::*;

    /// Bounds drawn 3 times each, in this order, after 4 `nextInt()` calls.
    const BOUNDS: [i32; 14] = [1, 2, 3, 4, 5, 7, 10, 16, 100, 1024, (1 << 30) + 1, 1 << 30, i32::MAX, 1_500_000_000];

    struct Vector {
        seed: i64,
        next32: [i32; 4],
        next_int: [i32; 42],
        float_bits: [u32; 3],
        double_bits: [u64; 3],
        booleans: [bool; 6],
        longs: [i64; 3],
        bytes: [u8; 7],
        after: i32,
    }

    const VECTORS: [Vector; 4] = [
        Vector {
            seed: 0,
            next32: [-1155484576, -723955400, 1033096058, -1690734402],
            next_int: [
                0, 0, 0, 0, 1, 1, 2, 2, 2, 2, 3, 3, 4, 0, 1, 0, 1, 3, 4, 7, 2, 11, 0, 0, 92, 23, 45, 576, 106, 258,
                613975862, 882178125, 32055653, 833558969, 1048721317, 1063780480, 1477972375, 1046324555, 1863325730,
                1224139336, 27502062, 885230877,
            ],
            float_bits: [1057412550, 1060752481, 1063664337],
            double_bits: [4607044375750528780, 4603094298079665310, 4595869004095060768],
            booleans: [false, true, true, true, false, false],
            longs: [6625431310305617772, 5058965686473586628, -6145544798027794782],
            bytes: [110, 85, 131, 176, 76, 17, 50],
            after: -790542135,
        },
        Vector {
            seed: 1001,
            next32: [-1245131070, -2078988849, -1097876307, 1122629980],
            next_int: [
                0, 0, 0, 0, 1, 0, 2, 1, 0, 3, 2, 0, 0, 3, 4, 3, 5, 0, 8, 4, 5, 6, 9, 1, 80, 7, 92, 324, 525, 191,
                1048113749, 301276576, 988389864, 294604701, 80739523, 247475795, 1245653477, 1780675639, 92043851,
                447641339, 636038585, 1006589112,
            ],
            float_bits: [1055201716, 1028021600, 1044253404],
            double_bits: [4597654576535537020, 4600702946525692932, 4602217313584152812],
            booleans: [false, false, false, true, true, false],
            longs: [5459566773615265428, 1486130839719155114, -2363795252979062908],
            bytes: [149, 198, 210, 80, 174, 223, 170],
            after: 1507091577,
        },
        Vector {
            seed: -5,
            next32: [1156638822, 1560933443, 1434915906, 1475992656],
            next_int: [
                0, 0, 0, 0, 0, 0, 1, 2, 0, 3, 1, 1, 1, 1, 0, 3, 3, 0, 7, 6, 2, 10, 4, 8, 16, 2, 39, 627, 17, 970,
                1054610629, 863320519, 82190066, 867149373, 1045528810, 765048432, 2033637279, 579756740, 135845159,
                905468242, 1164927032, 1406854538,
            ],
            float_bits: [1060887773, 1052295128, 1064805870],
            double_bits: [4596932600677311764, 4603778285376234034, 4606224663401516531],
            booleans: [true, true, true, false, false, false],
            longs: [6344574426397783700, -4718628381782057799, 5832905801314064484],
            bytes: [6, 88, 243, 62, 92, 173, 81],
            after: 1881529997,
        },
        Vector {
            seed: 123456789,
            next32: [-1442945365, -1016548095, 1962592967, 1094656688],
            next_int: [
                0, 0, 0, 0, 1, 0, 2, 2, 0, 0, 1, 1, 0, 4, 0, 0, 6, 2, 8, 4, 1, 15, 7, 9, 99, 88, 65, 495, 608, 512,
                497109061, 1040554964, 264261274, 550305140, 934277356, 948684929, 179611663, 1538484866, 1503413838,
                1268203934, 957340946, 1470816705,
            ],
            float_bits: [1060570746, 1057982679, 1058266931],
            double_bits: [4584674510198589632, 4600928509259038604, 4601784086318649690],
            booleans: [true, false, true, true, true, false],
            longs: [-2086688783478696811, 8925251529733210787, -5659230679977528312],
            bytes: [63, 174, 177, 93, 130, 2, 23],
            after: 98794150,
        },
    ];

    #[test]
    fn matches_openjdk_17_draw_for_draw() {
        for v in &VECTORS {
            let mut r = JavaRandom::new(v.seed);
            let next32: Vec<i32> = (0..4).map(|_| r.java_next_int_any()).collect();
            assert_eq!(next32, v.next32, "seed {}", v.seed);
            let next_int: Vec<i32> = BOUNDS.iter().flat_map(|&b| [b; 3]).map(|b| r.java_next_int(b)).collect();
            assert_eq!(next_int, v.next_int, "seed {}", v.seed);
            let floats: Vec<u32> = (0..3).map(|_| r.java_next_float().to_bits()).collect();
            assert_eq!(floats, v.float_bits, "seed {}", v.seed);
            let doubles: Vec<u64> = (0..3).map(|_| r.java_next_double().to_bits()).collect();
            assert_eq!(doubles, v.double_bits, "seed {}", v.seed);
            let booleans: Vec<bool> = (0..6).map(|_| r.java_next_boolean()).collect();
            assert_eq!(booleans, v.booleans, "seed {}", v.seed);
            let longs: Vec<i64> = (0..3).map(|_| r.java_next_long()).collect();
            assert_eq!(longs, v.longs, "seed {}", v.seed);
            let mut bytes = [0u8; 7];
            r.fill_bytes(&mut bytes);
            assert_eq!(bytes, v.bytes, "seed {}", v.seed);
            // Same state afterwards means every draw consumed as many `next` calls as Java's.
            assert_eq!(r.java_next_int_any(), v.after, "seed {}", v.seed);
        }
    }

    #[test]
    fn rejection_loop_bound_matches_openjdk_17() {
        // new Random(42).nextInt((1 << 30) + 1), 20 times; about half of the raw draws are rejected.
        let expected = [
            117392763, 102948884, 662969970, 595021505, 196118093, 969067502, 791955276, 819572292, 592164476,
            995688456, 326327863, 937357226, 944462913, 830146030, 380917387, 323298246, 726510756, 450472430,
            538291085, 784177727,
        ];
        let mut r = JavaRandom::new(42);
        let got: Vec<i32> = (0..20).map(|_| r.java_next_int((1 << 30) + 1)).collect();
        assert_eq!(got, expected);
    }

    #[test]
    fn rng_core_views_agree_with_java_methods() {
        let mut a = JavaRandom::new(77);
        let mut b = a.clone();
        assert_eq!(a.next_u32() as i32, b.java_next_int_any());
        assert_eq!(a.next_u64() as i64, b.java_next_long());
        assert_eq!(a.next_bits(7), (b.next_u32() >> 25) as i32);
        a.set_seed(77);
        assert_eq!(a, JavaRandom::new(77));
    }

    #[test]
    fn draws_work_on_other_rngs_and_stay_in_range() {
        use rand::SeedableRng;
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let dyn_rng: &mut dyn RngCore = &mut rng;
        for bound in [1, 2, 3, 7, 64, 1000, (1 << 30) + 1, i32::MAX] {
            for _ in 0..50 {
                let x = dyn_rng.java_next_int(bound);
                assert!((0..bound).contains(&x));
            }
        }
        for _ in 0..100 {
            let f = dyn_rng.java_next_float();
            let d = dyn_rng.java_next_double();
            assert!((0.0..1.0).contains(&f) && (0.0..1.0).contains(&d));
        }
    }
}
