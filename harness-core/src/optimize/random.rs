//! The algorithm's only source of randomness: one ChaCha8 stream seeded from a `u64`.
//!
//! The 32-byte ChaCha key is the seed expanded by SplitMix64 (four outputs, little-endian),
//! fixed here so results do not depend on how `rand_core` expands seeds. Uniform numbers use
//! the top 53 bits of each `u64`; indices use rejection sampling, so they are unbiased.

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};

/// The algorithm's random number generator.
#[derive(Debug, Clone)]
pub(crate) struct GaRng {
    inner: ChaCha8Rng,
}

impl GaRng {
    /// The generator for `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        let mut state = seed;
        let mut key = [0u8; 32];
        for chunk in key.chunks_exact_mut(8) {
            chunk.copy_from_slice(&split_mix_64(&mut state).to_le_bytes());
        }
        Self {
            inner: ChaCha8Rng::from_seed(key),
        }
    }

    /// A uniform number in [0, 1).
    pub(crate) fn uniform(&mut self) -> f64 {
        (self.inner.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform index in `0..len` (`len` ≥ 1).
    pub(crate) fn index(&mut self, len: usize) -> usize {
        let len = len.max(1) as u128;
        let range = 1u128 << 64;
        let limit = range - range % len;
        loop {
            let value = u128::from(self.inner.next_u64());
            if value < limit {
                return (value % len) as usize;
            }
        }
    }
}

/// One step of SplitMix64 (Steele, Lea & Flood 2014).
fn split_mix_64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream_and_values_in_range() {
        let mut a = GaRng::new(42);
        let mut b = GaRng::new(42);
        let mut c = GaRng::new(43);
        let xs: Vec<f64> = (0..100).map(|_| a.uniform()).collect();
        let ys: Vec<f64> = (0..100).map(|_| b.uniform()).collect();
        let zs: Vec<f64> = (0..100).map(|_| c.uniform()).collect();
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
        assert!((0..1000).map(|_| a.index(7)).all(|i| i < 7));
    }

    #[test]
    fn split_mix_matches_reference() {
        // First outputs of SplitMix64 seeded with 0 (reference implementation).
        let mut state = 0;
        assert_eq!(split_mix_64(&mut state), 0xE220_A839_7B1D_CDAF);
        assert_eq!(split_mix_64(&mut state), 0x6E78_9E6A_A1B9_65F4);
    }
}
