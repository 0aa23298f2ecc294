//! Named yarn-dyed patterns: checks, stripes and flecks woven from coloured
//! threads, written as the colour order of the draft's warp and weft (the
//! scene colours each yarn by its thread, `ColorMode::Threads`), never as a
//! recoloured albedo.
//!
//! The weave repeat is tiled to the colour repeat, at most 16 threads
//! (`L`, the largest multiple of the weave repeat within 16). Orders for
//! L = 16, `D` the first colour named (the ground), `L` the second, `O` the
//! third (`docs/fabric-knowledge.md` sections 2 and 3):
//!
//! | pattern | weave | warp order | weft order |
//! |---|---|---|---|
//! | glen check | 2/2 twill | `DDDDLLLL DDLLDDLL` (4-and-4, then 2-and-2) | the same |
//! | Prince of Wales, or an overcheck named | 2/2 twill | the glen order with one overcheck end `O` in the 4-and-4 light block | the same |
//! | windowpane | as chosen | one line thread `L` in 16 | the same |
//! | buffalo check | as chosen | 8 `D`, 8 `L` | the same |
//! | pinstripe | as chosen | one stripe end `L` in 16 | all ground |
//! | chalk stripe | as chosen | two ends of chalk (`L`, else the ground lightened half way to white) in 16 | all ground |
//! | seersucker | plain | 8 `D`, 8 `L`; the `L` stripe woven slack, with more take-up ([`NamedPattern::warp_take_up`]) | all ground |
//! | flecks, nep, donegal | as chosen | ground | two fleck picks (`L`, else rust and moss) in 16 |
//!
//! The glen check's true colour repeat exceeds 16 threads (the section 2
//! table); the 16-thread order is its smallest faithful miniature, one
//! 4-and-4 block and one 2-and-2 block. Seersucker is woven from two warp
//! beams, the stripe ends of the second let off slack (about 30 % faster,
//! `docs/fabric-knowledge.md` section 3), so they take up more length: here
//! the slack stripe's ends get a steeper spine, `u_max` 40° against the
//! ground's 22° (yarn length per cell 1.093 against 1.026, the crimp formula
//! of `fabric::woven::params`), written as the scene's `warp_u_max_list`.
//! The rest of the extra length puckers the stripe out of the plane in a
//! real cloth; that is geometry of the cloth's mesh, which the flat
//! generated cloth does not have, and the note says so.
//! Madras (plain weave, irregular yarn-dyed checks) keeps the albedo's sett
//! and is only forced to plain weave ([`crate::weave_choice`]).
//!
//! ```
//! use fabric_generate::{generate, ColorMode, Options};
//! let g = generate("black and white glen check", &Options { albedo_size: 16, ..Options::default() });
//! assert_eq!(g.color_mode, ColorMode::Threads);
//! assert_eq!((g.draft.width, g.draft.height), (16, 16));
//! ```

use crate::prompt::Prompt;
use fabric::Draft;

/// Words that name a yarn-dyed pattern of this module (and madras).
pub const NAMED_PATTERN_WORDS: &[&str] = &[
    "glen",
    "prince",
    "windowpane",
    "buffalo",
    "madras",
    "pinstripe",
    "pinstripes",
    "pinstriped",
    "pin-stripe",
    "chalk",
    "chalkstripe",
    "chalk-stripe",
    "seersucker",
    "donegal",
    "fleck",
    "flecks",
    "nep",
    "neps",
    "nepped",
    "overcheck",
];

/// The spine inclination of seersucker's slack stripe, degrees: yarn length
/// per cell `gd⁻¹(u)/u` = 1.093, 6.6 % more than the ground's 1.026 at 22°
/// (module docs). \[I\]: real slack stripes take up more, most of it in
/// the pucker, which is the cloth's geometry.
pub const SLACK_U_MAX_DEG: f32 = 40.0;

/// A named yarn-dyed pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedPattern {
    /// Glen check; with an overcheck, Prince of Wales.
    Glen {
        /// An overcheck end in a third colour.
        overcheck: bool,
    },
    /// Single line threads both ways.
    Windowpane,
    /// Equal large blocks of two colours.
    Buffalo,
    /// Single contrasting ends.
    Pinstripe,
    /// Pairs of chalk ends.
    ChalkStripe,
    /// Warp stripes of two tensions.
    Seersucker,
    /// Fleck picks.
    Flecks,
}

impl NamedPattern {
    /// Reads the pattern words of `p` (marking them, with their `check`,
    /// `plaid`, `of wales`, `stripe` companions).
    pub fn read(p: &mut Prompt) -> Option<Self> {
        let companions = |p: &mut Prompt| {
            p.take(&["check", "checks", "plaid"]);
        };
        let overcheck = p.take(&["overcheck"]);
        if p.take(&["prince"]) {
            if p.take(&["of"]) {
                p.take(&["wales"]);
            }
            p.take(&["glen"]);
            companions(p);
            return Some(Self::Glen { overcheck: true });
        }
        if p.take(&["glen"]) {
            companions(p);
            return Some(Self::Glen { overcheck });
        }
        if p.take(&["windowpane"]) {
            companions(p);
            return Some(Self::Windowpane);
        }
        if p.take(&["buffalo"]) {
            companions(p);
            return Some(Self::Buffalo);
        }
        if p.take(&["pinstripe", "pinstripes", "pinstriped", "pin-stripe"]) {
            return Some(Self::Pinstripe);
        }
        if p.take(&["chalkstripe", "chalk-stripe"]) {
            return Some(Self::ChalkStripe);
        }
        if let Some(i) = p.find(&["chalk"]) {
            if matches!(p.word(i + 1), "stripe" | "stripes" | "striped") {
                p.mark(i..i + 2);
                return Some(Self::ChalkStripe);
            }
        }
        if p.take(&["seersucker"]) {
            return Some(Self::Seersucker);
        }
        let fleck = p.take(&["fleck", "flecks", "nep", "neps", "nepped"]);
        if p.take(&["donegal"]) || fleck {
            p.take(&["fleck", "flecks"]);
            return Some(Self::Flecks);
        }
        None
    }

    /// The lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Glen { overcheck: false } => "glen check",
            Self::Glen { overcheck: true } => "Prince of Wales check",
            Self::Windowpane => "windowpane",
            Self::Buffalo => "buffalo check",
            Self::Pinstripe => "pinstripe",
            Self::ChalkStripe => "chalk stripe",
            Self::Seersucker => "seersucker",
            Self::Flecks => "flecked (donegal)",
        }
    }

    /// The `u_max` (degrees) of each warp end of a draft of `ends` ends
    /// (the colour repeat [`Self::weave_into`] tiled), for a pattern woven
    /// with ends of two take-ups: seersucker's slack `L` stripe (the second
    /// half of the 16-thread order) at [`SLACK_U_MAX_DEG`], its ground at
    /// the model's default `u_max`. `None` for the other patterns.
    pub fn warp_take_up(self, ends: usize) -> Option<Vec<f32>> {
        if self != Self::Seersucker || ends == 0 {
            return None;
        }
        let ground = fabric::woven::SystemParams::default().u_max.to_degrees();
        let ground = (ground * 1e4).round() / 1e4;
        Some(
            (0..ends)
                .map(|i| {
                    if i * 16 / ends < 8 {
                        ground
                    } else {
                        SLACK_U_MAX_DEG
                    }
                })
                .collect(),
        )
    }

    /// Writes the colour orders into `draft`, tiled to the colour repeat;
    /// `colours` are ground, second and third (chosen by the caller).
    /// Returns the reason.
    pub fn weave_into(self, draft: &mut Draft, colours: [[f32; 3]; 3]) -> String {
        let [d, l, o] = colours;
        let lw = 16 / draft.width * draft.width;
        let lh = 16 / draft.height * draft.height;
        let at = |i: usize, n: usize| i * 16 / n;
        let glen = |i: usize, overcheck: bool| -> [f32; 3] {
            let k = i % 16;
            if overcheck && k == 5 {
                return o;
            }
            let dark = if k < 8 {
                k < 4
            } else {
                ((k - 8) / 2).is_multiple_of(2)
            };
            if dark {
                d
            } else {
                l
            }
        };
        let (warp, weft): (Vec<[f32; 3]>, Vec<[f32; 3]>) = match self {
            Self::Glen { overcheck } => (
                (0..lw).map(|i| glen(i, overcheck)).collect(),
                (0..lh).map(|i| glen(i, overcheck)).collect(),
            ),
            Self::Windowpane => (
                (0..lw).map(|i| if i == 0 { l } else { d }).collect(),
                (0..lh).map(|i| if i == 0 { l } else { d }).collect(),
            ),
            Self::Buffalo | Self::Seersucker => {
                let block = |i: usize, n: usize| if at(i, n) < 8 { d } else { l };
                let weft = if self == Self::Buffalo {
                    (0..lh).map(|i| block(i, lh)).collect()
                } else {
                    vec![d; lh]
                };
                ((0..lw).map(|i| block(i, lw)).collect(), weft)
            }
            Self::Pinstripe => (
                (0..lw).map(|i| if i == 0 { l } else { d }).collect(),
                vec![d; lh],
            ),
            Self::ChalkStripe => (
                (0..lw).map(|i| if i < 2 { l } else { d }).collect(),
                vec![d; lh],
            ),
            Self::Flecks => (
                vec![d; lw],
                (0..lh)
                    .map(|i| match at(i, lh) {
                        3 => l,
                        11 => o,
                        _ => d,
                    })
                    .collect(),
            ),
        };
        let tiled = Draft::from_fn(lw, lh, |e, p| draft.cell(e % draft.width, p % draft.height));
        if let Some(mut t) = tiled {
            t.spec = draft.spec.clone();
            *draft = t;
        }
        draft.warp.colors = Some(warp);
        draft.weft.colors = Some(weft);
        let what = match self {
            Self::Glen { .. } => "4-and-4 then 2-and-2 colour order in warp and weft, registered with the 2/2 twill (its smallest faithful repeat, 16 threads)",
            Self::Windowpane => "one line thread in 16, warp and weft",
            Self::Buffalo => "blocks of 8 and 8 threads of two colours, warp and weft",
            Self::Pinstripe => "one contrasting end in 16, ground weft",
            Self::ChalkStripe => "two chalk ends in 16, ground weft",
            Self::Seersucker => "warp stripes of 8 and 8 ends, ground weft",
            Self::Flecks => "fleck picks of other colours in a ground weft (two in 16)",
        };
        format!(
            "{}: {what}, as per-thread colours of the draft ({} x {})",
            self.name(),
            draft.width,
            draft.height
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glen_order_is_four_and_four_then_two_and_two() {
        let mut d = fabric::spec::parse_weave("twill 2/2 Z")
            .unwrap()
            .draft()
            .unwrap();
        let (k, w) = ([0.0; 3], [1.0; 3]);
        NamedPattern::Glen { overcheck: false }.weave_into(&mut d, [k, w, [0.0, 0.0, 1.0]]);
        let order: String = d
            .warp
            .colors
            .clone()
            .unwrap()
            .iter()
            .map(|c| if c[0] == 0.0 { 'D' } else { 'L' })
            .collect();
        assert_eq!(order, "DDDDLLLLDDLLDDLL");
        assert_eq!((d.width, d.height), (16, 16));
        // the 4 x 4 twill, tiled
        assert_eq!(fabric::rules::minimal_repeat(&d), (4, 4));
    }

    #[test]
    fn words_are_read_with_their_companions() {
        let mut p = Prompt::new("prince of wales check");
        assert_eq!(
            NamedPattern::read(&mut p),
            Some(NamedPattern::Glen { overcheck: true })
        );
        assert!(p.unused().is_empty(), "{:?}", p.unused());
        let mut p = Prompt::new("navy chalk stripe");
        assert_eq!(NamedPattern::read(&mut p), Some(NamedPattern::ChalkStripe));
        let mut p = Prompt::new("chalk white");
        assert_eq!(NamedPattern::read(&mut p), None);
    }
}
