//! Mitsuba's `stratified` sampler: `n = r²` strata per pixel; each dimension
//! draws its stratum from its own pseudorandom permutation of the sample
//! index, plus a uniform jitter inside the stratum.
//!
//! For sample `i` of a pixel and dimension `d` (every `next_1d` or
//! `next_2d` call is one dimension), `p = permute_kensler(i, n, s + d)` with
//! `s` the pixel's sequence seed; a 1-D value is `(p + ξ)/n`, a 2-D value is
//! `((p mod r + ξx)/r, (⌊p/r⌋ + ξy)/r)`. Over the `n` samples of a pixel each
//! dimension therefore hits every 1-D stratum `1/n` (`next_1d`) or every 2-D
//! cell `1/r × 1/r` (`next_2d`) exactly once, and dimensions are decorrelated
//! by their independent permutations (Mitsuba's "padding").
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sample_count` | integer | 4 | samples per pixel, rounded **up** to the next square `r²` (`r = ⌈√n⌉`, a warning when changed) |
//! | `seed` | integer | 0 | seed of the permutations and jitter |
//! | `jitter` | boolean | true | uniform jitter inside the stratum; `false` puts every sample at its stratum's centre |
//!
//! Differences from Mitsuba that change only the noise, not the expectation:
//! the per-pixel seed is a SplitMix64 hash of (seed, pixel) instead of TEA of
//! (seed, wavefront lane), and the jitter comes from a PCG32 stream per
//! (pixel, sample). A value that rounds to 1 in `f32` is clamped below 1.
//!
//! References: Mitsuba 3 `src/samplers/stratified.cpp`; A. Kensler,
//! "Correlated Multi-Jittered Sampling", Pixar technical memo 13-01, 2013
//! (the permutation, listing 3).
//!
//! ```xml
//! <sampler type="stratified">
//!     <integer name="sample_count" value="16"/>
//!     <boolean name="jitter" value="true"/>
//! </sampler>
//! ```

use super::permute::{permute_kensler, ONE_MINUS_EPSILON};
use super::{PixelSeed, Sampler};
use crate::math::Pcg32;
use glam::Vec2;

/// `sample_count` rounded as Mitsuba does: the next square.
pub fn sample_count(spp: u32) -> u32 {
    let mut r = 1u32;
    while r * r < spp {
        r += 1;
    }
    r * r
}

/// The stratified sampler.
#[derive(Clone, Debug)]
pub struct Stratified {
    seeds: PixelSeed,
    count: u32,
    resolution: u32,
    jitter: bool,
    perm_seed: u32,
    index: u32,
    dimension: u32,
    rng: Pcg32,
}

impl Stratified {
    /// A sampler for `spp` samples per pixel (rounded up to a square).
    pub fn new(spp: u32, seed: u64, jitter: bool) -> Self {
        let count = sample_count(spp.max(1));
        let resolution = (count as f64).sqrt().round() as u32;
        Self {
            seeds: PixelSeed::new(seed),
            count,
            resolution,
            jitter,
            perm_seed: 0,
            index: 0,
            dimension: 0,
            rng: Pcg32::new(0, 0),
        }
    }

    /// Samples per pixel after rounding.
    pub fn sample_count(&self) -> u32 {
        self.count
    }

    #[inline]
    fn jitter(&mut self) -> f32 {
        if self.jitter {
            self.rng.next_f32()
        } else {
            0.5
        }
    }
}

impl Sampler for Stratified {
    fn start(&mut self, pixel: u64, index: u32) {
        self.perm_seed = self.seeds.sequence(pixel);
        self.rng = self.seeds.rng(pixel, index);
        self.index = index;
        self.dimension = 0;
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        let p = permute_kensler(
            self.index,
            self.count,
            self.perm_seed.wrapping_add(self.dimension),
        );
        self.dimension += 1;
        let j = self.jitter();
        ((p as f32 + j) / self.count as f32).min(ONE_MINUS_EPSILON)
    }

    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        let p = permute_kensler(
            self.index,
            self.count,
            self.perm_seed.wrapping_add(self.dimension),
        );
        self.dimension += 1;
        let (y, x) = (p / self.resolution, p % self.resolution);
        let (jx, jy) = (self.jitter(), self.jitter());
        let inv = 1.0 / self.resolution as f32;
        Vec2::new(
            ((x as f32 + jx) * inv).min(ONE_MINUS_EPSILON),
            ((y as f32 + jy) * inv).min(ONE_MINUS_EPSILON),
        )
    }
}
