//! `zsobol` (ours; Mitsuba has none): Owen-scrambled Sobol' points in
//! Morton (Z) order over the image, as pbrt-v4's `ZSobolSampler`
//! (Ahmed and Wonka 2020).
//!
//! The samples of all pixels are consecutive runs of one global sequence:
//! sample `i` of pixel `(x, y)` has the index `m = morton(x, y)·n + i`
//! (`n = 2ᵏ` samples per pixel), so the pixels' point sets are disjoint
//! blocks of the sequence and neighbouring pixels get neighbouring blocks
//! (blue-noise-like error between pixels). Before use, every base-4 digit of
//! `m` is permuted by one of the 24 permutations of {0, 1, 2, 3}, chosen by
//! a hash of the digits above it and of the dimension (and an odd `k`'s last
//! base-2 digit flipped by such a hash), which decorrelates dimensions while
//! keeping each pixel's indices one aligned block of `n`.
//!
//! Only the first two Sobol' dimensions are used, as in pbrt's ZSobol: a
//! 2-D value is `(vdc(m'), sobol₁(m'))`, van der Corput and the (1, 1)
//! generator (the Pascal matrix mod 2), together a (0, 2)-sequence; a 1-D
//! value is `vdc(m')`. Each further dimension (pair) is *padded*: the same
//! sequence with its own index permutation and its own Owen scrambling. The
//! Owen scramble flips binary digit `b` of a coordinate by a hash of the
//! digits above `b` and of a per-dimension seed (pbrt's default
//! `FastOwenScrambler`, a hash in the bit-reversed domain: about 4× cheaper
//! per render than pbrt's exact 31-hash `OwenScrambler` measured on cbox). Owen scrambling maps a (0, m, 2)-net to a
//! (0, m, 2)-net, so for `n = 2ᵏ` every pixel's `n` points of every 2-D
//! dimension have exactly one point in each elementary interval of area
//! `1/n`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sample_count` | integer | 4 | samples per pixel, rounded up to a power of two (a warning when changed) |
//! | `seed` | integer | 0 | seed of the Owen scrambles and index permutations |
//!
//! Deviations from pbrt-v4: a SplitMix64 hash replaces MurmurHash64A for
//! the per-dimension seeds, the seed also enters the digit permutations
//! (pbrt's depend on the dimension only), a non-power-of-two count is
//! rounded up (pbrt warns and aliases samples), coordinates are truncated to
//! 24 bits (exact; pbrt rounds to nearest, which can cross an interval
//! boundary). As in pbrt only the low 32 bits of the permuted index reach
//! the Sobol' matrices, so `morton·n` should stay below 2³²: images up to
//! 4096² at 256 spp.
//!
//! References: A. G. M. Ahmed, P. Wonka, "Screen-Space Blue-Noise Diffusion
//! of Monte Carlo Sampling Error via Hierarchical Ordering of Pixels", ACM
//! Trans. Graph. 39(6) (SIGGRAPH Asia), 2020, section 4; M. Pharr, W. Jakob,
//! G. Humphreys, "Physically Based Rendering", 4th ed., 2023, section 8.7.7
//! (`ZSobolSampler`) and 8.7.4 (`FastOwenScrambler`); S. Laine, T. Karras,
//! "Stratified Sampling for Stochastic Transparency", EGSR 2011; B. Burley,
//! "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020; A. B. Owen, "Randomly
//! Permuted (t,m,s)-Nets and (t,s)-Sequences", 1995; I. M. Sobol',
//! "On the distribution of points in a cube...", 1967.
//!
//! ```xml
//! <sampler type="zsobol">
//!     <integer name="sample_count" value="64"/>
//! </sampler>
//! ```
//! or, for any scene: `fabricgen render scene.xml --sampler zsobol`.

use super::independent::mix64;
use super::permute::{bits_to_unit, sobol_2_bits};
use super::Sampler;
use glam::Vec2;

/// `sample_count` rounded up to a power of two.
pub fn sample_count(spp: u32) -> u32 {
    spp.max(1).next_power_of_two()
}

/// The 24 permutations of four base-4 digits.
const PERMUTATIONS: [[u8; 4]; 24] = [
    [0, 1, 2, 3],
    [0, 1, 3, 2],
    [0, 2, 1, 3],
    [0, 2, 3, 1],
    [0, 3, 2, 1],
    [0, 3, 1, 2],
    [1, 0, 2, 3],
    [1, 0, 3, 2],
    [1, 2, 0, 3],
    [1, 2, 3, 0],
    [1, 3, 2, 0],
    [1, 3, 0, 2],
    [2, 1, 0, 3],
    [2, 1, 3, 0],
    [2, 0, 1, 3],
    [2, 0, 3, 1],
    [2, 3, 0, 1],
    [2, 3, 1, 0],
    [3, 1, 2, 0],
    [3, 1, 0, 2],
    [3, 2, 1, 0],
    [3, 2, 0, 1],
    [3, 0, 2, 1],
    [3, 0, 1, 2],
];

/// pbrt's `MixBits` (a 64-bit finaliser).
#[inline]
fn mix_bits(mut v: u64) -> u64 {
    v ^= v >> 31;
    v = v.wrapping_mul(0x7fb5_d329_728e_a185);
    v ^= v >> 27;
    v = v.wrapping_mul(0x81da_def4_bc2d_d44d);
    v ^= v >> 33;
    v
}

/// Interleaves the bits of `x` and `y` (x in the even bits).
#[inline]
pub fn morton2(x: u32, y: u32) -> u64 {
    fn spread(v: u32) -> u64 {
        let mut v = v as u64;
        v = (v | (v << 16)) & 0x0000_ffff_0000_ffff;
        v = (v | (v << 8)) & 0x00ff_00ff_00ff_00ff;
        v = (v | (v << 4)) & 0x0f0f_0f0f_0f0f_0f0f;
        v = (v | (v << 2)) & 0x3333_3333_3333_3333;
        v = (v | (v << 1)) & 0x5555_5555_5555_5555;
        v
    }
    spread(x) | (spread(y) << 1)
}

/// Owen scrambling of a 32-bit fraction by a hash in the bit-reversed
/// domain (Laine and Karras 2011; pbrt-v4's `FastOwenScrambler`, after
/// Burley 2020): with the bits reversed, each operation (multiply by a
/// constant, add, `v ^= v·even`) changes a bit only as a function of the
/// bits below it, i.e. digit `b` of the fraction is flipped by a function of
/// the digits above `b` and `seed` — a (restricted) nested uniform scramble,
/// which keeps (t, m, s)-nets nets.
#[inline]
pub fn owen_scramble(v: u32, seed: u32) -> u32 {
    let mut v = v.reverse_bits();
    v ^= v.wrapping_mul(0x3d20_adea);
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= v.wrapping_mul(0x0552_6c56);
    v ^= v.wrapping_mul(0x53a2_2864);
    v.reverse_bits()
}

/// The Z-ordered Owen-scrambled Sobol' sampler.
#[derive(Clone, Debug)]
pub struct ZSobol {
    seed: u64,
    log2_spp: u32,
    base4_digits: u32,
    width: u32,
    morton: u64,
    dimension: u32,
}

impl ZSobol {
    /// A sampler for `spp` samples per pixel (rounded up to a power of two)
    /// on a film of `width × height` pixels (the pixel index of
    /// [`Sampler::start`] is `y·width + x`).
    pub fn new(spp: u32, seed: u64, width: u32, height: u32) -> Self {
        let log2_spp = sample_count(spp).trailing_zeros();
        let res = width.max(height).max(1).next_power_of_two();
        let base4_digits = res.trailing_zeros() + log2_spp.div_ceil(2);
        Self {
            seed: mix64(seed ^ 0x5a50_b01c),
            log2_spp,
            base4_digits,
            width: width.max(1),
            morton: 0,
            dimension: 0,
        }
    }

    /// Samples per pixel after rounding.
    pub fn sample_count(&self) -> u32 {
        1 << self.log2_spp
    }

    /// The permuted global index of the current sample for the current
    /// dimension.
    fn sample_index(&self) -> u64 {
        let odd = self.log2_spp & 1 == 1;
        let salt = (0x5555_5555u64).wrapping_mul(self.dimension as u64) ^ self.seed;
        let mut index = 0u64;
        let last = if odd { 1 } else { 0 };
        for i in (last..self.base4_digits).rev() {
            let shift = 2 * i - last;
            let digit = (self.morton >> shift) & 3;
            let higher = self.morton >> (shift + 2);
            let p = ((mix_bits(higher ^ salt) >> 24) % 24) as usize;
            index |= (PERMUTATIONS[p][digit as usize] as u64) << shift;
        }
        if odd {
            let digit = self.morton & 1;
            index |= digit ^ (mix_bits((self.morton >> 1) ^ salt) & 1);
        }
        index
    }

    #[inline]
    fn dimension_seed(&self) -> u64 {
        mix64(self.seed ^ (self.dimension as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15))
    }
}

impl Sampler for ZSobol {
    fn start(&mut self, pixel: u64, index: u32) {
        let (x, y) = (
            (pixel % self.width as u64) as u32,
            (pixel / self.width as u64) as u32,
        );
        self.morton = (morton2(x, y) << self.log2_spp) | index as u64;
        self.dimension = 0;
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        let index = self.sample_index();
        self.dimension += 1;
        let hash = self.dimension_seed() as u32;
        bits_to_unit(owen_scramble((index as u32).reverse_bits(), hash))
    }

    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        let index = self.sample_index();
        self.dimension += 2;
        let hash = self.dimension_seed();
        let x = owen_scramble((index as u32).reverse_bits(), hash as u32);
        let y = owen_scramble(sobol_2_bits(index & 0xffff_ffff, 0), (hash >> 32) as u32);
        Vec2::new(bits_to_unit(x), bits_to_unit(y))
    }
}
