//! # fabric-generate: a text prompt (and a photo) to a woven fabric
//!
//! A prompt becomes a weaving draft, yarn parameters with their reasons, a
//! tileable albedo and a Mitsuba 3 scene (`fabricgen generate`). The paper
//! (FabricGen, section 3) used a fine-tuned LLM for drafts and a diffusion
//! model for albedo; we cannot ship those weights, so the embedded generator
//! is knowledge-based (`docs/fabric-knowledge.md`), deterministic for a
//! seed, and an OpenAI-compatible LLM server is an option ([`llm`]).
//!
//! ## Pipeline
//! [`generate`] runs these steps in order; each takes the typed results of
//! the ones before and the prompt's used-word marks, and adds its reasons
//! and notes (`pipeline.rs`):
//!
//! | step | module | result |
//! |---|---|---|
//! | 1. words with byte spans, negations, misspelt weaving terms corrected (each noted) | [`prompt`], [`spelling`] | the tokenised prompt |
//! | 2. multi-word textile colours (`oxford grey`, `bottle green`), first, so fabric words inside them are not misread | [`colors`] | colour words |
//! | 3. fabric name, structure words and numbers to the family and the draft (16 x 16, weaving rules checked) | [`weave_choice`] | the weaving |
//! | 4. with `traditional`/`handwoven`/`historical`/`real`, or a collection file's name in the prompt, the nearest real draft of the WIF collection replaces the library draft when it is similar enough (cosine of Fourier spectra >= 0.8); the nearest is reported always | [`retrieval`] | the weaving, with its nearest real draft |
//! | 5. fibre, then roughness, thickness, cover, twist, plies, sliding and flyaways from the fibre, sheen, density and wear words | [`priors`] | the yarn |
//! | 6. the pattern word and the colour words with their modifiers | [`colors`], [`albedo::Pattern`] | the colours |
//! | 7. when configured, the LLM's validated advice overrides draft, fibre, colours, pattern and roughness; a failure keeps 1-6 and says why | [`llm`] | the same three, advised |
//! | 8. how the yarns are coloured (albedo texture, warp and weft colours, or per-thread colours) and the palette | | the colour plan |
//! | 9. the tileable albedo, or the photo with its shading divided out and quilted into a tile | [`albedo`], [`intrinsic`], [`quilt`] | the albedo |
//! | 10. the rules report, and the words no step used, with their spans ([`Generated::not_understood`]) | | [`Generated`] |
//!
//! [`params_json`] and [`scene_xml`] write the outputs. A prompt with
//! nothing understood gives a valid plain cotton in natural ecru, and says
//! so.
//!
//! ## Features
//! - `llm` (default): the HTTP client of the LLM backend (`ureq`). Without
//!   it the crate holds no network code: a configured [`Options::llm`] is
//!   reported as a failed backend and the knowledge-based result is used.
//!
//! ## Example
//! ```
//! use fabric_generate::{generate, Options};
//! let g = generate("navy wool herringbone", &Options { albedo_size: 16, ..Options::default() });
//! assert_eq!(g.family.name(), "herringbone");
//! assert!(g.rules.is_ok());
//! ```

pub mod albedo;
pub mod colors;
pub mod cover;
pub mod fabrics;
pub mod family;
pub mod float_straightness;
pub mod intrinsic;
pub mod irregularity;
pub mod llm;
pub mod named_pattern;
pub mod numbers;
pub mod params_json;
pub mod photo_region;
mod pipeline;
pub mod priors;
pub mod prompt;
pub mod quilt;
pub mod retrieval;
pub mod scene_xml;
pub mod spelling;
pub mod variety;
pub mod weave_choice;
pub mod xml;

pub use family::Family;

use albedo::{Albedo, Pattern, Photo};
use fabric::rules::RulesReport;
use fabric::{Draft, Weave};
use priors::YarnPriors;
use prompt::Unparsed;
use std::fmt;

/// Options of [`generate`].
#[derive(Clone, Debug)]
pub struct Options {
    /// Seed of every random choice (noise, flowers, crepe search).
    pub seed: u64,
    /// Albedo resolution in pixels (square).
    pub albedo_size: usize,
    /// A photo to make tileable (replaces the procedural albedo).
    pub image: Option<Photo>,
    /// LLM backend.
    pub llm: Option<llm::LlmConfig>,
    /// WIF collection (default: [`retrieval::Collection::embedded`], the
    /// real drafts compiled into the crate).
    pub collection: Option<retrieval::Collection>,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            seed: 0,
            albedo_size: 512,
            image: None,
            llm: None,
            collection: None,
        }
    }
}

/// How the scene colours the yarns.
#[derive(Clone, Debug, PartialEq)]
pub enum ColorMode {
    /// Both systems take the albedo texture (prints, solids, yarn-dyed
    /// stripes and checks at macro scale).
    Texture,
    /// Warp and weft in different solid colours (denim, chambray, shot
    /// taffeta); the albedo holds their face mix for reference.
    Systems {
        /// Warp colour (linear RGB).
        warp: [f32; 3],
        /// Weft colour.
        weft: [f32; 3],
    },
    /// Per-thread colours in the draft (houndstooth colour order).
    Threads,
}

/// Where the draft came from; `Display` is the text `params.json` and the
/// command line show.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DraftSource {
    /// A weave of the library (`library `twill 2/2 Z``).
    Library(Weave),
    /// The crepe search with this seed.
    Crepe {
        /// The seed of the search.
        seed: u64,
    },
    /// A real draft of the WIF collection, by file stem.
    Collection(String),
    /// The LLM backend.
    Llm {
        /// The model.
        model: String,
        /// The server.
        url: String,
    },
}

impl fmt::Display for DraftSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DraftSource::Library(w) => write!(f, "library `{w}`"),
            DraftSource::Crepe { seed } => {
                write!(f, "crepe weave, constrained random search, seed {seed}")
            }
            DraftSource::Collection(name) => write!(f, "WIF collection `{name}`"),
            DraftSource::Llm { model, url } => write!(f, "LLM `{model}` at {url}"),
        }
    }
}

/// Everything generated for a prompt.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The prompt.
    pub prompt: String,
    /// Seed used.
    pub seed: u64,
    /// Weave family.
    pub family: Family,
    /// The draft.
    pub draft: Draft,
    /// Its rules report (family limits, 16 x 16).
    pub rules: RulesReport,
    /// Where the draft came from.
    pub draft_source: DraftSource,
    /// The nearest real draft and its similarity.
    pub nearest_real: Option<(String, f64)>,
    /// Named fabric, if any.
    pub fabric: Option<&'static str>,
    /// Yarn priors.
    pub yarn: YarnPriors,
    /// Colour words understood, with the colour (linear RGB).
    pub colors: Vec<(String, [f32; 3])>,
    /// The pattern.
    pub pattern: Pattern,
    /// How the scene colours yarns.
    pub color_mode: ColorMode,
    /// The albedo.
    pub albedo: Albedo,
    /// Heather amplitude used in the albedo.
    pub heather: f32,
    /// Reasons for the structural decisions.
    pub reasons: Vec<String>,
    /// What was not understood.
    pub not_understood: Vec<Unparsed>,
    /// Notes (LLM outcome, repairs, stand-ins).
    pub notes: Vec<String>,
}

/// Generates a fabric for `text`: the steps of the pipeline (module docs),
/// in order.
pub fn generate(text: &str, opts: &Options) -> Generated {
    use pipeline::*;
    let vocab = colors::Vocabulary::embedded();
    let collection = opts
        .collection
        .clone()
        .unwrap_or_else(retrieval::Collection::embedded);
    let mut tally = Tally::new(text);
    respell(&mut tally);
    let textile = textile_colours(&mut tally, &vocab);
    let weaving = weave(&mut tally, opts.seed);
    let mut weaving = real_draft(&mut tally, weaving, &collection);
    let mut yarn = yarn(&mut tally, &weaving, opts.seed);
    let mut colours = colours(&mut tally, &vocab, textile);
    undyed_colours(&mut tally, &vocab, &yarn, &mut colours);
    if let Some(cfg) = &opts.llm {
        llm_advice(
            &mut tally,
            cfg,
            opts.seed,
            &vocab,
            (&mut weaving, &mut yarn, &mut colours),
        );
    }
    let plan = colour_plan(
        &mut tally,
        &vocab,
        &mut weaving,
        &yarn,
        &colours,
        opts.image.is_some(),
        opts.seed,
    );
    take_up(
        &mut tally,
        &weaving,
        &colours,
        opts.image.is_some(),
        &mut yarn,
    );
    nearest_of_written(&mut weaving, &collection);
    let albedo = albedo(&mut tally, &plan, opts);
    finish(tally, opts.seed, weaving, yarn, colours, plan, albedo)
}

#[cfg(test)]
mod tests {
    use super::*;
    use priors::Fibre;

    fn quick() -> Options {
        Options {
            albedo_size: 64,
            ..Options::default()
        }
    }

    #[test]
    fn the_papers_example() {
        let g = generate("navy wool herringbone, slightly worn", &quick());
        assert_eq!(g.family, Family::Herringbone);
        assert_eq!(g.yarn.fibre.value, Fibre::Woolen);
        assert!(g.yarn.sliding.value > 0.0);
        assert!(g.not_understood.is_empty(), "{:?}", g.not_understood);
        assert!(g.rules.is_ok());
        assert_eq!(g.colors[0].0, "navy");
    }

    #[test]
    fn nonsense_still_gives_a_plain_fabric_and_says_so() {
        let g = generate("zxqv blorp", &quick());
        assert_eq!(g.family, Family::Plain);
        assert!(g.rules.is_ok());
        assert_eq!(g.not_understood.len(), 1);
        assert_eq!(g.not_understood[0].span, 0..10);
        assert!(g
            .notes
            .iter()
            .any(|n| n.contains("nothing in the prompt was understood")));
        let empty = generate("", &quick());
        assert_eq!(empty.family, Family::Plain);
    }

    #[test]
    fn real_drafts_by_name_and_by_structure() {
        let g = generate("hwn-2202 in madder red", &quick());
        assert_eq!(
            g.draft_source,
            DraftSource::Collection("hwn-2202_thunderloom".into())
        );
        assert!(g.rules.is_ok());
        assert!(g.not_understood.is_empty(), "{:?}", g.not_understood);
        // the plain drafts of the collection all score 1; ties go to the
        // first name (hw-12871, Glossary of Weaves 1905, figure 1)
        let g = generate("traditional plain cotton", &quick());
        assert_eq!(g.draft_source.to_string(), "WIF collection `hw-12871`");
        assert_eq!(g.family, Family::Plain);
        assert_eq!((g.draft.width, g.draft.height), (2, 2));
        let g = generate("hw-33578 in navy", &quick());
        assert_eq!(g.draft_source, DraftSource::Collection("hw-33578".into()));
        assert_eq!(g.family, Family::Twill);
        // an ordinary word is not a file name
        let g = generate("two colour cotton", &quick());
        assert!(matches!(g.draft_source, DraftSource::Library(_)));
    }

    #[test]
    fn negations_are_reported_with_the_word_they_govern() {
        let g = generate("linen without a border", &quick());
        let nu: Vec<&str> = g.not_understood.iter().map(|u| u.text.as_str()).collect();
        assert_eq!(nu, ["without a border"]);
        // scratchy is a coarseness word; its negation the typical count
        let g = generate("wool, not scratchy", &quick());
        assert!(g.not_understood.is_empty(), "{:?}", g.not_understood);
        assert!(
            format!("{:?}", g.yarn).contains("`not scratchy`: typical count"),
            "{:?}",
            g.yarn
        );
        let g = generate("grey cotton, no", &quick());
        assert!(g.not_understood.is_empty(), "{:?}", g.not_understood);
    }

    #[test]
    fn trade_names_of_cloth_are_read_as_woven() {
        // fabric-knowledge section 3: shirting is fine plain cotton, coating
        // a heavy woollen twill, blanket a lofty napped woollen, a coverlet
        // an overshot
        for (prompt, family, fibre) in [
            ("white shirting", Family::Plain, Fibre::Cotton),
            ("grey wool coating", Family::Twill, Fibre::Woolen),
            ("a blanket", Family::Twill, Fibre::Woolen),
            ("coverlet", Family::Overshot, Fibre::Cotton),
            (
                "overshot coverlet in madder red",
                Family::Overshot,
                Fibre::Cotton,
            ),
        ] {
            let g = generate(prompt, &quick());
            assert_eq!((g.family, g.yarn.fibre.value), (family, fibre), "{prompt}");
            assert!(
                g.not_understood.is_empty(),
                "{prompt}: {:?}",
                g.not_understood
            );
        }
        let g = generate("a blanket", &quick());
        assert!(
            format!("{:?}", g.yarn).contains("brushed")
                || format!("{:?}", g.yarn).contains("napped"),
            "{:?}",
            g.yarn
        );
    }

    #[test]
    fn stand_ins_are_noted() {
        let g = generate("burgundy velvet", &quick());
        assert!(
            g.notes.iter().any(|n| n.contains("pile fabric")),
            "{:?}",
            g.notes
        );
        let g = generate("denim", &quick());
        assert!(
            !g.notes.iter().any(|n| n.contains("denim")),
            "{:?}",
            g.notes
        );
    }

    #[test]
    fn deterministic_for_a_seed() {
        let a = generate("red floral crepe", &Options { seed: 5, ..quick() });
        let b = generate("red floral crepe", &Options { seed: 5, ..quick() });
        assert_eq!(a.draft, b.draft);
        assert_eq!(a.albedo, b.albedo);
    }
}
