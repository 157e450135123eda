//! Run seeds: every random stream derives from (master seed, run key) with a portable generator.

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The seed of the run called `key` in an experiment with seed `master`.
///
/// FNV-1a over the key's bytes, mixed with the master seed through ChaCha8: the same on every
/// machine, thread count and shard split.
pub fn derive_seed(master: u64, key: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in key.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(master ^ h.rotate_left(17));
    rng.next_u64()
}

/// The named random stream `stream` of run seed `seed` (0: the real game, 1: the agent, ...).
pub fn stream(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

/// Stream number for the real game's randomness.
pub const ENV_STREAM: u64 = 0;
/// Stream number for the agent's randomness.
pub const AGENT_STREAM: u64 = 1;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derive_is_stable_and_key_sensitive() {
        assert_eq!(derive_seed(1, "a"), derive_seed(1, "a"));
        assert_ne!(derive_seed(1, "a"), derive_seed(1, "b"));
        assert_ne!(derive_seed(1, "a"), derive_seed(2, "a"));
        let mut a = stream(5, ENV_STREAM);
        let mut b = stream(5, AGENT_STREAM);
        assert_ne!(a.next_u64(), b.next_u64());
    }
}
