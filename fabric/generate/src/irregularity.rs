//! Yarn irregularity: how unevenly the yarns of a cloth lie, as the yarn
//! model's sliding strength (`k_sliding`, FabricGen section 4.2 "yarn
//! sliding", `docs/woven-model.md` section 5), added to the sliding that
//! wear gives ([`crate::priors`]).
//!
//! Spun yarns are never perfectly even; how uneven depends on the fibre
//! (`docs/fabric-knowledge.md` sections 5 and 6: linen's natural slubs,
//! woollen-spun wool's bulk, combed worsted and continuous filament the most
//! even). Each fibre has an upper bound of natural irregularity:
//!
//! | fibre | bound of `k_sliding` added |
//! |---|---|
//! | silk, polyester, nylon, viscose, acetate (filament) | 0.02 |
//! | worsted wool | 0.03 |
//! | cotton, acrylic | 0.05 |
//! | woollen-spun wool | 0.08 |
//! | linen | 0.10 |
//!
//! The value, in the order the rules apply:
//! - an even word (`even`, `uniform`, `evenly`): 0;
//! - an uneven word (`slub`, `slubby`, `slubbed`, `irregular`, `uneven`,
//!   `nubby`, `nubbly`, `homespun`, `handspun`, `hand-spun`): the fibre's
//!   bound, at least 0.06; a negated one (`not slubby`) counts as an even
//!   word;
//! - otherwise the prompt leaves it free: 0 for seed 0 (the textbook, even
//!   yarn), else one of 0, 1/4, 1/2, 3/4 or all of the fibre's bound, drawn
//!   from the seed ([`crate::variety`], key `IRREGULARITY`).
//!
//! The model shifts whole yarns (their spacing and path); it has no
//! thickness variation along a yarn, so a slub is shown as an uneven yarn
//! path, not as a thick place.

use crate::priors::{Choice, Fibre};
use crate::prompt::Prompt;
use crate::variety;

/// Words that ask for even yarn.
pub const EVEN_WORDS: &[&str] = &["even", "uniform", "evenly"];

/// Words that ask for irregular (slubbed) yarn.
pub const UNEVEN_WORDS: &[&str] = &[
    "slub",
    "slubs",
    "slubby",
    "slubbed",
    "irregular",
    "uneven",
    "nubby",
    "nubbly",
    "homespun",
    "handspun",
    "hand-spun",
];

/// The least irregularity an uneven word gives.
pub const UNEVEN_MIN: f32 = 0.06;

/// The fibre's bound of natural irregularity (module table).
pub fn bound(f: Fibre) -> f32 {
    if f.filament() {
        return 0.02;
    }
    match f {
        Fibre::Worsted => 0.03,
        Fibre::Woolen => 0.08,
        Fibre::Linen => 0.10,
        _ => 0.05,
    }
}

/// The irregularity for the prompt's words, the fibre and the seed
/// (module rules), with its reason.
pub fn irregularity(p: &mut Prompt, f: Fibre, seed: u64) -> Choice<f32> {
    let choice = |value: f32, reason: String| Choice { value, reason };
    if let Some(n) = p.take_negated(UNEVEN_WORDS) {
        return choice(0.0, format!("`{n}`: even yarn, no irregularity"));
    }
    if let Some(i) = p.find(EVEN_WORDS) {
        let w = p.word(i).to_string();
        p.mark(i..i + 1);
        return choice(0.0, format!("`{w}`: even yarn, no irregularity"));
    }
    if let Some(i) = p.find(UNEVEN_WORDS) {
        let w = p.word(i).to_string();
        p.mark(i..i + 1);
        let v = bound(f).max(UNEVEN_MIN);
        return choice(
            v,
            format!(
                "`{w}`: irregular yarn, + {v:.2} sliding (the bound for {}, at least {UNEVEN_MIN})",
                f.name()
            ),
        );
    }
    let step = variety::draw(seed, variety::key::IRREGULARITY, 5);
    let v = bound(f) * step as f32 / 4.0;
    if seed == 0 {
        choice(0.0, "irregularity not named: even yarn (seed 0)".into())
    } else {
        choice(
            v,
            format!(
                "irregularity not named: + {v:.3} sliding, {step}/4 of the {} bound {:.2}, drawn from seed {seed}",
                f.name(),
                bound(f)
            ),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn irr(text: &str, f: Fibre, seed: u64) -> (f32, Prompt) {
        let mut p = Prompt::new(text);
        let c = irregularity(&mut p, f, seed);
        (c.value, p)
    }

    #[test]
    fn words_fix_it_and_the_seed_varies_only_what_is_free() {
        assert_eq!(irr("slubby linen", Fibre::Linen, 7).0, 0.10);
        assert_eq!(irr("slubby silk", Fibre::Silk, 7).0, UNEVEN_MIN);
        assert_eq!(irr("not slubby linen", Fibre::Linen, 7).0, 0.0);
        for seed in 0..50 {
            assert_eq!(irr("even linen", Fibre::Linen, seed).0, 0.0);
            assert_eq!(irr("slubbed linen", Fibre::Linen, seed).0, 0.10);
        }
        assert_eq!(irr("linen", Fibre::Linen, 0).0, 0.0);
        // the word is used, so it is not listed as not understood
        let (_, p) = irr("uneven linen", Fibre::Linen, 3);
        assert!(p.unused().iter().all(|u| !u.text.contains("uneven")));
    }

    #[test]
    fn free_draws_stay_within_the_fibre_bound_and_cover_it() {
        for f in [Fibre::Linen, Fibre::Silk, Fibre::Worsted, Fibre::Cotton] {
            let values: Vec<f32> = (1..200).map(|s| irr("cloth", f, s).0).collect();
            assert!(values.iter().all(|&v| (0.0..=bound(f)).contains(&v)));
            let distinct = {
                let mut v: Vec<u32> = values.iter().map(|x| x.to_bits()).collect();
                v.sort_unstable();
                v.dedup();
                v.len()
            };
            assert_eq!(distinct, 5, "{f:?}: {values:?}");
            assert!(values.contains(&bound(f)));
        }
        // same seed, same value
        assert_eq!(
            irr("linen", Fibre::Linen, 11).0,
            irr("linen", Fibre::Linen, 11).0
        );
        // linen is the least even, filament the most
        assert!(bound(Fibre::Linen) > bound(Fibre::Cotton));
        assert!(bound(Fibre::Cotton) > bound(Fibre::Worsted));
        assert!(bound(Fibre::Worsted) > bound(Fibre::Silk));
    }
}
