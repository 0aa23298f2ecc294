//! Mitsuba's `independent` sampler: independent uniform numbers from PCG32.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sample_count` | integer | 4 | samples per pixel |
//! | `seed` | integer | 0 | seed; each pixel gets its own PCG32 stream, each sample its own place in it |
//!
//! Sample `i` of pixel `p` starts the stream of `p` at the state
//! `mix64(key(p) ⊕ i)`, so it is a function of `(seed, p, i)` alone: samples
//! may be rendered in any order, split into passes on other machines, or
//! resumed (`render --pass`, `--resume`), and give the same numbers.
//! (Mitsuba's scalar `independent` draws a pixel's samples one after the
//! other from one stream; only the distribution matters, which is the same.)

use super::Sampler;
use crate::math::Pcg32;

/// Independent uniform samples, one PCG32 stream per pixel.
#[derive(Clone, Debug)]
pub struct Independent {
    seed: u64,
    rng: Pcg32,
    pixel: u64,
    key: u64,
}

/// SplitMix64 finaliser, to decorrelate seeds.
#[inline]
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Independent {
    /// A sampler for the given seed.
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            rng: Pcg32::new(mix64(seed), 0),
            pixel: u64::MAX,
            key: 0,
        }
    }
}

impl Sampler for Independent {
    fn start(&mut self, pixel: u64, index: u32) {
        if pixel != self.pixel {
            self.pixel = pixel;
            self.key = mix64(self.seed ^ mix64(pixel));
        }
        self.rng = Pcg32::new(mix64(self.key ^ index as u64), pixel);
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        self.rng.next_f32()
    }
}
