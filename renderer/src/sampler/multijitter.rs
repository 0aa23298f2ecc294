//! Mitsuba's `multijitter` sampler: correlated multi-jittered sampling
//! (Kensler 2013). The `n = rx·ry` samples of a pixel hit every cell of an
//! `rx × ry` grid once **and** every one of the `n` 1-D strata of each axis
//! once (the N-rooks property inside the grid).
//!
//! For sample `i` of a pixel and dimension `d` with `q = s + d` (`s` the
//! pixel's sequence seed): `c = permute_kensler(i, n, q·0x51633e2d)`,
//! `x = c mod rx`, `y = ⌊c/rx⌋`, the sub-stratum offsets
//! `sx = permute_kensler(x, rx, q·0x68bc21eb)` and
//! `sy = permute_kensler(y, ry, q·0x02e5be93)`, and the point is
//! `((x + (sy + ξx)/ry)/rx, (y + (sx + ξy)/rx)/ry)`. A 1-D value is
//! `(permute_kensler(i, n, q·0x45fbe943) + ξ)/n`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sample_count` | integer | 4 | samples per pixel; `ry = ⌊√n⌋`, `rx = ⌈n/ry⌉`, the count becomes `rx·ry` (rounded up, a warning when changed) |
//! | `seed` | integer | 0 | seed of the permutations and jitter |
//! | `jitter` | boolean | true | uniform jitter inside the sub-stratum (`false`: its centre) |
//!
//! As for [`stratified`](super::stratified), the per-pixel seeding differs
//! from Mitsuba's (a hash of seed and pixel, PCG32 jitter per sample); the
//! distribution of each pixel's point set is Mitsuba's.
//!
//! References: A. Kensler, "Correlated Multi-Jittered Sampling", Pixar
//! technical memo 13-01, 2013 (listings 2 and 3); Mitsuba 3
//! `src/samplers/multijitter.cpp`.
//!
//! ```xml
//! <sampler type="multijitter">
//!     <integer name="sample_count" value="64"/>
//! </sampler>
//! ```

use super::permute::{permute_kensler, ONE_MINUS_EPSILON};
use super::{PixelSeed, Sampler};
use crate::math::Pcg32;
use glam::Vec2;

/// The grid `(rx, ry)` Mitsuba picks for `spp`: `ry = ⌊√spp⌋`, `rx = ⌈spp/ry⌉`.
pub fn resolution(spp: u32) -> (u32, u32) {
    let spp = spp.max(1);
    let ry = (spp as f32).sqrt() as u32;
    let ry = ry.max(1);
    (spp.div_ceil(ry), ry)
}

/// `sample_count` rounded as Mitsuba does: `rx·ry`.
pub fn sample_count(spp: u32) -> u32 {
    let (rx, ry) = resolution(spp);
    rx * ry
}

/// The correlated multi-jittered sampler.
#[derive(Clone, Debug)]
pub struct Multijitter {
    seeds: PixelSeed,
    count: u32,
    res: (u32, u32),
    jitter: bool,
    perm_seed: u32,
    index: u32,
    dimension: u32,
    rng: Pcg32,
}

impl Multijitter {
    /// A sampler for `spp` samples per pixel (rounded up to `rx·ry`).
    pub fn new(spp: u32, seed: u64, jitter: bool) -> Self {
        let res = resolution(spp);
        Self {
            seeds: PixelSeed::new(seed),
            count: res.0 * res.1,
            res,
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

impl Sampler for Multijitter {
    fn start(&mut self, pixel: u64, index: u32) {
        self.perm_seed = self.seeds.sequence(pixel);
        self.rng = self.seeds.rng(pixel, index);
        self.index = index;
        self.dimension = 0;
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        let q = self.perm_seed.wrapping_add(self.dimension);
        self.dimension += 1;
        let p = permute_kensler(self.index, self.count, q.wrapping_mul(0x45fb_e943));
        let j = self.jitter();
        ((p as f32 + j) / self.count as f32).min(ONE_MINUS_EPSILON)
    }

    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        let q = self.perm_seed.wrapping_add(self.dimension);
        self.dimension += 1;
        let (rx, ry) = self.res;
        let c = permute_kensler(self.index, self.count, q.wrapping_mul(0x5163_3e2d));
        let (y, x) = (c / rx, c % rx);
        let sx = permute_kensler(x, rx, q.wrapping_mul(0x68bc_21eb));
        let sy = permute_kensler(y, ry, q.wrapping_mul(0x02e5_be93));
        let (jx, jy) = (self.jitter(), self.jitter());
        let (irx, iry) = (1.0 / rx as f32, 1.0 / ry as f32);
        Vec2::new(
            ((x as f32 + (sy as f32 + jx) * iry) * irx).min(ONE_MINUS_EPSILON),
            ((y as f32 + (sx as f32 + jy) * irx) * iry).min(ONE_MINUS_EPSILON),
        )
    }
}
