//! Hashes and index permutations shared by the stratified samplers, as
//! Mitsuba 3 defines them (`include/mitsuba/core/random.h`, `qmc.h`).
//!
//! - [`tea`]: the Tiny Encryption Algorithm as a hash of two 32-bit words
//!   (Zafar, Olano, Curtis, "GPU Random Numbers via the Tiny Encryption
//!   Algorithm", HPG 2010), Mitsuba's `sample_tea_32`.
//! - [`permute_kensler`]: a pseudorandom permutation of `0..n` for any `n`
//!   by cycle walking a hash that is a bijection on the enclosing power of
//!   two (Kensler, "Correlated Multi-Jittered Sampling", Pixar technical memo
//!   13-01, 2013, listing `permute`).
//! - [`permute_shuffle`]: Mitsuba's `permute`, a shuffle network of TEA
//!   decisions for power-of-two `n` (one swap decision per bit level).
//! - [`radical_inverse_2`], [`sobol_2`]: the first two dimensions of the
//!   Sobol' sequence (van der Corput and the (1, 1) generator), with an XOR
//!   scramble (a random digital shift).

/// Largest `f32` below 1.
pub const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

/// `sample_tea_32(v0, v1, rounds)`: two hashed 32-bit words.
#[inline]
pub fn tea(mut v0: u32, mut v1: u32, rounds: u32) -> (u32, u32) {
    let mut sum = 0u32;
    for _ in 0..rounds {
        sum = sum.wrapping_add(0x9e37_79b9);
        v0 = v0.wrapping_add(
            ((v1 << 4).wrapping_add(0xa341_316c))
                ^ v1.wrapping_add(sum)
                ^ ((v1 >> 5).wrapping_add(0xc801_3ea4)),
        );
        v1 = v1.wrapping_add(
            ((v0 << 4).wrapping_add(0xad90_777d))
                ^ v0.wrapping_add(sum)
                ^ ((v0 >> 5).wrapping_add(0x7e95_761e)),
        );
    }
    (v0, v1)
}

/// Kensler's permutation: the position of `index` in a pseudorandom
/// permutation of `0..n` selected by `seed` (`n ≥ 1`, `index < n`).
#[inline]
pub fn permute_kensler(mut index: u32, n: u32, seed: u32) -> u32 {
    debug_assert!(n >= 1);
    if n <= 1 {
        return 0;
    }
    let mut w = n - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    // Cycle walking: the hash permutes 0..=w, so repeating it on values
    // outside 0..n ends inside after at most w + 1 - n steps.
    loop {
        let mut t = index;
        t ^= seed;
        t = t.wrapping_mul(0xe170_893d);
        t ^= seed >> 16;
        t ^= (t & w) >> 4;
        t ^= seed >> 8;
        t = t.wrapping_mul(0x0929_eb3f);
        t ^= seed >> 23;
        t ^= (t & w) >> 1;
        t = t.wrapping_mul(1 | seed >> 27);
        t = t.wrapping_mul(0x6935_fa69);
        t ^= (t & w) >> 11;
        t = t.wrapping_mul(0x74dc_b303);
        t ^= (t & w) >> 2;
        t = t.wrapping_mul(0x9e50_1cc3);
        t ^= (t & w) >> 2;
        t = t.wrapping_mul(0xc860_a3df);
        t &= w;
        t ^= t >> 5;
        index = t;
        if index < n {
            break;
        }
    }
    ((index as u64 + seed as u64) % n as u64) as u32
}

/// Mitsuba's `permute`: a shuffle network over the bits of `index` for a
/// power-of-two `n`; at each level, the pair `{i, i ^ bit}` is swapped or not
/// by one TEA decision that both members compute alike.
#[inline]
pub fn permute_shuffle(mut index: u32, n: u32, seed: u32) -> u32 {
    debug_assert!(n.is_power_of_two());
    for level in 0..n.trailing_zeros() {
        let bit = 1u32 << level;
        let rand = tea(index | bit, seed, 2).0;
        if rand & bit == bit {
            index ^= bit;
        }
    }
    index
}

/// The base-2 radical inverse of `index` with an XOR scramble, as Mitsuba's
/// single precision `radical_inverse_2` (23 mantissa bits, never 1).
#[inline]
pub fn radical_inverse_2(index: u32, scramble: u32) -> f32 {
    f32::from_bits(((index.reverse_bits() ^ scramble) >> 9) | 0x3f80_0000) - 1.0
}

/// The 32-bit fraction of the Sobol' (1, 1) generator (Pascal matrix mod 2)
/// applied to `index`, XOR-ed with `scramble`.
#[inline]
pub fn sobol_2_bits(mut index: u64, mut scramble: u32) -> u32 {
    let mut v = 1u32 << 31;
    while index != 0 {
        if index & 1 == 1 {
            scramble ^= v;
        }
        index >>= 1;
        v ^= v >> 1;
    }
    scramble
}

/// Mitsuba's `sobol_2` in single precision. Mitsuba divides the 32-bit
/// value by 2³², which rounds up to 1.0 for the top 128 values; here the top
/// 24 bits are kept instead (exact, always below 1).
#[inline]
pub fn sobol_2(index: u32, scramble: u32) -> f32 {
    bits_to_unit(sobol_2_bits(index as u64, scramble))
}

/// A 32-bit fraction to `[0, 1)` by truncation to 24 bits: exact, so the
/// point stays in its elementary interval, and never 1.
#[inline]
pub fn bits_to_unit(v: u32) -> f32 {
    (v >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kensler_is_a_permutation_for_any_length() {
        for n in [1u32, 2, 3, 5, 7, 16, 36, 100, 257] {
            for seed in [0u32, 1, 0xdead_beef, 12345] {
                let mut seen = vec![false; n as usize];
                for i in 0..n {
                    let p = permute_kensler(i, n, seed);
                    assert!(p < n);
                    assert!(!seen[p as usize], "n {n} seed {seed}: {p} twice");
                    seen[p as usize] = true;
                }
            }
        }
        // Another seed gives another order.
        let a: Vec<u32> = (0..64).map(|i| permute_kensler(i, 64, 1)).collect();
        let b: Vec<u32> = (0..64).map(|i| permute_kensler(i, 64, 2)).collect();
        assert_ne!(a, b);
    }

    #[test]
    fn shuffle_is_a_permutation() {
        for n in [1u32, 2, 4, 16, 256] {
            let mut seen = vec![false; n as usize];
            for i in 0..n {
                let p = permute_shuffle(i, n, 77);
                assert!(!seen[p as usize]);
                seen[p as usize] = true;
            }
        }
        let a: Vec<u32> = (0..16).map(|i| permute_shuffle(i, 16, 3)).collect();
        assert_ne!(a, (0..16).collect::<Vec<_>>());
    }

    #[test]
    fn match_mitsuba_values() {
        // Printed by Mitsuba 3.9.1 (scalar_rgb): mi.sample_tea_32, mi.permute_kensler,
        // mi.permute (rounds = 2, the C++ default ldsampler uses; the Python
        // binding defaults to 4), mi.radical_inverse_2 and mi.sobol_2.
        assert_eq!(tea(0, 0, 4), (1576399551, 1422788794));
        assert_eq!(tea(5, 7, 4), (2032901574, 3581688422));
        assert_eq!(tea(0xdead_beef, 12345, 2), (2202183946, 4120487280));
        let k: Vec<u32> = (0..10)
            .map(|i| permute_kensler(i, 10, 0x123_4567))
            .collect();
        assert_eq!(k, [0, 4, 9, 1, 3, 6, 5, 7, 2, 8]);
        let s: Vec<u32> = (0..16).map(|i| permute_shuffle(i, 16, 99)).collect();
        assert_eq!(s, [4, 13, 15, 14, 10, 3, 1, 8, 12, 9, 11, 2, 6, 7, 5, 0]);
        let r: Vec<f32> = (0..4).map(|i| radical_inverse_2(i, 0x9abc_def1)).collect();
        assert_eq!(r, [0.604_444_4, 0.104_444_385, 0.854_444_4, 0.354_444_38]);
        let y: Vec<f32> = (0..4).map(|i| sobol_2(i, 0x9abc_def1)).collect();
        for (a, b) in y
            .iter()
            .zip([0.604_444_44, 0.104_444_44, 0.354_444_44, 0.854_444_44])
        {
            assert!((a - b).abs() < 1e-7, "{a} vs {b}");
        }
    }

    #[test]
    fn first_sobol_points() {
        // van der Corput: 0, 1/2, 1/4, 3/4; Sobol (1,1): 0, 1/2, 3/4, 1/4.
        let x: Vec<f32> = (0..4).map(|i| radical_inverse_2(i, 0)).collect();
        let y: Vec<f32> = (0..4).map(|i| sobol_2(i, 0)).collect();
        assert_eq!(x, [0.0, 0.5, 0.25, 0.75]);
        assert_eq!(y, [0.0, 0.5, 0.75, 0.25]);
        assert!(sobol_2(u32::MAX, u32::MAX) < 1.0);
        assert!(radical_inverse_2(u32::MAX, 0) < 1.0);
    }
}
