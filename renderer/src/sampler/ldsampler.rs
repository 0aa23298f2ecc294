//! Mitsuba's `ldsampler`: every dimension of a pixel is the same scrambled
//! (0, 2)-sequence in base 2, with the sample order shuffled per dimension
//! (Kollig and Keller 2002; Mitsuba 1's default sampler).
//!
//! With `n = 4ᵏ` samples per pixel, sample `i`, dimension `d` and the pixel's
//! scramble seed `s`: `j = permute(i, n, s + d)` (Mitsuba's shuffle network);
//! a 2-D value is `(radical_inverse_2(j) ⊕ a, sobol_2(j) ⊕ b)` with
//! `(a, b) = TEA(s, 0x98bc51ab)`, a 1-D value `radical_inverse_2(j) ⊕ c` with
//! `c = TEA(s, 0x48bc48eb).0` (⊕ an XOR of the binary digits, a random
//! digital shift). The first `n` points of the (0, 2)-sequence form a
//! (0, 2k, 2)-net, and a digital shift keeps it one: every elementary interval
//! of area `1/n` holds exactly one of a pixel's samples, in every dimension.
//! The scramble is the same for all dimensions of a pixel, as in Mitsuba;
//! only the order differs. There is no jitter.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sample_count` | integer | 4 | samples per pixel, rounded up to a square power of two (4, 16, 64, 256, …; a warning when changed; at least 4) |
//! | `seed` | integer | 0 | seed of the scrambles and permutations |
//!
//! The per-pixel seed is a hash of (seed, pixel) rather than Mitsuba's TEA of
//! the wavefront lane; `sobol_2` keeps 24 bits instead of rounding the
//! 32-bit value (Mitsuba's can round to 1.0).
//!
//! References: T. Kollig, A. Keller, "Efficient Multidimensional Sampling",
//! Computer Graphics Forum 21(3) (Eurographics), 2002, section 3;
//! Mitsuba 3 `src/samplers/ldsampler.cpp`, `include/mitsuba/core/qmc.h`.
//!
//! ```xml
//! <sampler type="ldsampler">
//!     <integer name="sample_count" value="64"/>
//! </sampler>
//! ```

use super::permute::{permute_shuffle, radical_inverse_2, sobol_2, tea};
use super::{PixelSeed, Sampler};
use glam::Vec2;

/// `sample_count` rounded as Mitsuba does: `r²` with `r` a power of two ≥ 2.
pub fn sample_count(spp: u32) -> u32 {
    let mut r = 2u32;
    while r * r < spp {
        r = (r + 1).next_power_of_two();
    }
    r * r
}

/// The low-discrepancy (0, 2)-sequence sampler.
#[derive(Clone, Debug)]
pub struct LdSampler {
    seeds: PixelSeed,
    count: u32,
    scramble_seed: u32,
    scramble_1d: u32,
    scramble_2d: (u32, u32),
    index: u32,
    dimension: u32,
}

impl LdSampler {
    /// A sampler for `spp` samples per pixel (rounded up to 4ᵏ).
    pub fn new(spp: u32, seed: u64) -> Self {
        Self {
            seeds: PixelSeed::new(seed),
            count: sample_count(spp),
            scramble_seed: 0,
            scramble_1d: 0,
            scramble_2d: (0, 0),
            index: 0,
            dimension: 0,
        }
    }

    /// Samples per pixel after rounding.
    pub fn sample_count(&self) -> u32 {
        self.count
    }
}

impl Sampler for LdSampler {
    fn start(&mut self, pixel: u64, index: u32) {
        let s = self.seeds.sequence(pixel);
        self.scramble_1d = tea(s, 0x48bc_48eb, 4).0;
        self.scramble_2d = tea(s, 0x98bc_51ab, 4);
        self.scramble_seed = s;
        self.index = index;
        self.dimension = 0;
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        let j = permute_shuffle(
            self.index,
            self.count,
            self.scramble_seed.wrapping_add(self.dimension),
        );
        self.dimension += 1;
        radical_inverse_2(j, self.scramble_1d)
    }

    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        let j = permute_shuffle(
            self.index,
            self.count,
            self.scramble_seed.wrapping_add(self.dimension),
        );
        self.dimension += 1;
        Vec2::new(
            radical_inverse_2(j, self.scramble_2d.0),
            sobol_2(j, self.scramble_2d.1),
        )
    }
}
