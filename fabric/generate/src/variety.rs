//! Seeded variety: what a prompt leaves free is drawn from the seed, so
//! `--seed` gives different cloth for one prompt (the paper samples diverse
//! results from one prompt) and one seed always the same bytes.
//!
//! | freedom | seed 0 | other seeds |
//! |---|---|---|
//! | twill direction (none written, none from the fabric) | Z | Z or S |
//! | twill runs (a bare `twill`) | 2/2 | 2/2, 2/1, 3/1 or 3/3 |
//! | straight or broken (a bare `twill`: no runs, no direction, no `straight`, no check) | straight | broken 2/2 for one seed in five |
//! | herringbone stripe (none written) | 8 ends | 4 to 8 ends |
//! | pattern repeats per tile | 8 | 6, 8, 10 or 12 |
//! | pattern placement | the flowers' jittered grid of seed 0 | that of the seed |
//! | accent colour order (fewer than three colours named) | as listed | the two accents swapped or not |
//! | yarn irregularity (no `even`/`slubby` word) | even yarn | 0 to the fibre's bound of added sliding ([`crate::irregularity`]) |
//! | the yarn model's noise | seeded by the scene's `seed` (the generation seed) | the same |
//!
//! Seed 0 is the textbook choice of `docs/fabric-knowledge.md`; the draws
//! are SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom
//! number generators", OOPSLA 2014) of the seed and a per-choice key.

/// Draw `key` of `seed`: a uniform integer in `0..n` (0 for seed 0).
pub fn draw(seed: u64, key: u64, n: u64) -> u64 {
    if seed == 0 || n == 0 {
        return 0;
    }
    let mut z = seed
        .wrapping_add(key.wrapping_mul(0x9e37_79b9_7f4a_7c15))
        .wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    z % n
}

/// Keys of the choices (one per row of the module table).
pub mod key {
    /// Twill direction.
    pub const DIRECTION: u64 = 1;
    /// Twill runs.
    pub const RUNS: u64 = 2;
    /// Herringbone stripe.
    pub const STRIPE: u64 = 3;
    /// Pattern repeats.
    pub const REPEATS: u64 = 4;
    /// Accent order.
    pub const ACCENTS: u64 = 7;
    /// Straight or broken twill.
    pub const BROKEN: u64 = 8;
    /// Yarn irregularity.
    pub const IRREGULARITY: u64 = 9;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_zero_is_the_default_and_draws_cover_their_range() {
        assert_eq!(draw(0, key::RUNS, 4), 0);
        let mut seen = [0usize; 4];
        for s in 1..=4000 {
            seen[draw(s, key::RUNS, 4) as usize] += 1;
        }
        // each of 4 values about 1000 times (binomial sd about 27)
        assert!(seen.iter().all(|&c| (850..1150).contains(&c)), "{seen:?}");
        assert_eq!(draw(9, 1, 10), draw(9, 1, 10));
    }
}
