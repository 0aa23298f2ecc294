//! Generation: a text prompt (and optionally a photo) to a weaving draft,
//! yarn parameters with their reasons, a tileable albedo and a scene.
//!
//! The paper (FabricGen, section 3) used a fine-tuned LLM for drafts and a
//! diffusion model for albedo; we cannot ship those weights, so the embedded
//! generator is knowledge-based (`docs/fabric-knowledge.md`), deterministic
//! for a seed, and an OpenAI-compatible LLM server is an option ([`llm`]).
//!
//! Pipeline of [`generate`]:
//! 1. [`prompt`]: tokens with byte spans;
//! 2. multi-word textile colours (`oxford grey`, `bottle green`) are taken
//!    first, so fabric words inside them are not misread;
//! 3. [`weave_choice`]: the fabric name, structure words and numbers give the
//!    family and the draft (16 x 16, weaving rules checked);
//! 4. [`retrieval`]: with `traditional`/`handwoven`/`historical`/`real`, or a
//!    collection file's name in the prompt, the nearest real draft of the WIF
//!    collection replaces the library draft when it is similar enough
//!    (cosine of Fourier spectra >= 0.8); the nearest is reported always;
//! 5. [`priors`]: fibre, then roughness, thickness, cover, twist, plies,
//!    sliding and flyaways from the fibre, sheen, density and wear words;
//! 6. [`colors`] and [`albedo`]: colour words with modifiers, the pattern,
//!    and the tileable albedo (or the photo made tileable);
//! 7. [`llm`], when configured: its validated advice overrides draft, fibre,
//!    colours, pattern and roughness; a failure keeps 1-6 and says why;
//! 8. [`params_json`] and [`scene_xml`] write the outputs; words no rule used
//!    are reported with their spans ([`Generated::not_understood`]).
//!
//! A prompt with nothing understood gives a valid plain cotton in natural
//! ecru, and says so.

pub mod albedo;
pub mod colors;
pub mod llm;
pub mod params_json;
pub mod priors;
pub mod prompt;
pub mod retrieval;
pub mod scene_xml;
pub mod weave_choice;

use albedo::{Albedo, AlbedoSpec, Pattern, Photo};
use colors::{Modifier, Vocabulary};
use priors::{Fibre, YarnPriors};
use prompt::{Prompt, Unparsed};
use weave_choice::Family;

use crate::rules::{check_with, RulesReport};
use crate::Draft;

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
    /// Where the draft came from (`library twill 2/2 Z`, `WIF hwn-2202`, `LLM`).
    pub draft_source: String,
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

/// Colour words of the prompt: phrases of 1-3 unused words (longest first),
/// each with the modifiers just before it. With `multi_only`, only 2-3 word
/// phrases of the textile table are taken (step 2 of the pipeline).
fn colors_in(
    p: &mut Prompt,
    vocab: &Vocabulary,
    multi_only: bool,
    heather: &mut bool,
) -> Vec<(String, [f32; 3], usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < p.len() {
        let mut found = None;
        let max_n = 3.min(p.len() - i);
        let min_n = if multi_only { 2 } else { 1 };
        for n in (min_n..=max_n).rev() {
            if let Some(ph) = p.phrase(i, n) {
                if let Some(c) = vocab.lookup(&ph) {
                    if multi_only && c.source != "textile" {
                        continue;
                    }
                    if ph.chars().all(|c| c.is_ascii_digit()) {
                        continue;
                    }
                    found = Some((n, c.name.clone(), c.rgb));
                    break;
                }
            }
        }
        if let Some((n, name, mut rgb)) = found {
            // modifiers just before (unused)
            let mut mods = Vec::new();
            let mut j = i;
            while j > 0 && !p.is_used(j - 1) {
                match Modifier::from_word(p.word(j - 1)) {
                    Some(m) => {
                        mods.push((m, p.word(j - 1).to_string()));
                        j -= 1;
                    }
                    None => break,
                }
            }
            let mut label = name;
            for (m, w) in mods.iter().rev() {
                *heather |= *m == Modifier::Heathered;
                rgb = m.apply(rgb);
                label = format!("{w} {label}");
            }
            p.mark(j..i + n);
            out.push((label, rgb, i));
            i += n;
        } else {
            i += 1;
        }
    }
    out
}

/// A named colour from the vocabulary (the tables are embedded, so the
/// fallback grey is never used for the names written in this file).
fn named(vocab: &Vocabulary, name: &str) -> [f32; 3] {
    vocab.lookup(name).map_or([0.5; 3], |c| c.rgb)
}

fn lightness(c: [f32; 3]) -> f32 {
    colors::linear_to_lab(c)[0]
}

/// Generates a fabric for `text`.
pub fn generate(text: &str, opts: &Options) -> Generated {
    let vocab = Vocabulary::embedded();
    let mut p = Prompt::new(text);
    let mut notes = Vec::new();
    let mut heather = false;

    // 2. multi-word textile colours first
    let mut colour_words = colors_in(&mut p, &vocab, true, &mut heather);
    // 3. weave
    let choice = weave_choice::choose(&mut p, opts.seed);
    let mut reasons = choice.reasons.clone();
    let fabric = choice.fabric;
    if let Some(f) = fabric {
        if f.note.contains("stand-in")
            || f.note.contains("not binary")
            || f.note.contains("more than 16")
        {
            notes.push(f.note.to_string());
        }
    }
    let mut family = choice.family;
    let mut draft = choice.draft.clone();
    let mut draft_source = match &choice.weave {
        Some(w) => format!("library `{w}`"),
        None => format!("crepe weave, constrained random search, seed {}", opts.seed),
    };

    // 4. retrieval
    let collection = opts
        .collection
        .clone()
        .unwrap_or_else(retrieval::Collection::embedded);
    let wants_real = p.take(&[
        "traditional",
        "handwoven",
        "hand-woven",
        "historical",
        "heritage",
        "real",
        "authentic",
    ]);
    let by_name = (0..p.len())
        .filter(|&i| !p.is_used(i) && p.word(i).len() >= 4)
        .find_map(|i| collection.by_name(p.word(i)).map(|r| (i, r.clone())));
    if let Some((i, r)) = by_name {
        p.mark(i..i + 1);
        reasons.push(format!(
            "`{}` names the collection draft {}",
            p.word(i),
            r.name
        ));
        draft = r.draft.clone();
        family = r.family.unwrap_or(family);
        draft_source = format!("WIF collection `{}`", r.name);
    }
    let nearest = collection
        .nearest(&draft)
        .map(|(r, s)| (r.name.clone(), s, r.clone()));
    if wants_real && !draft_source.starts_with("WIF") {
        match &nearest {
            Some((name, s, r)) if *s >= 0.8 && check_with(&r.draft, &weave_choice::limits_for(family)).is_ok() => {
                reasons.push(format!("a real draft asked for: `{name}` from the WIF collection, spectral similarity {s:.3}"));
                draft = r.draft.clone();
                draft_source = format!("WIF collection `{name}`");
            }
            Some((name, s, _)) => notes.push(format!("a real draft asked for, but the nearest (`{name}`, similarity {s:.3}) is below 0.8: library draft kept")),
            None => notes.push("a real draft asked for, but the WIF collection is empty: library draft kept".into()),
        }
    }

    // 5. priors
    let satin_like = matches!(family, Family::Satin | Family::Sateen);
    let mut yarn = priors::priors(
        &mut p,
        fabric.map(|f| f.fibre),
        fabric.map(|f| f.words[0]),
        satin_like,
    );

    // 6. colours and pattern
    let mut pattern = Pattern::Solid;
    for i in 0..p.len() {
        if p.is_used(i) {
            continue;
        }
        if let Some(pt) = Pattern::from_word(p.word(i)) {
            pattern = pt;
            p.mark(i..i + 1);
            if pt == Pattern::Polka {
                p.take(&["dots", "dot"]);
            }
            break;
        }
    }
    for w in ["heathered", "heather", "melange", "marled", "flecked"] {
        if p.take(&[w]) {
            heather = true;
        }
    }
    colour_words.extend(colors_in(&mut p, &vocab, false, &mut heather));
    colour_words.sort_by_key(|c| c.2);
    // "X on Y": Y is the ground
    if colour_words.len() >= 2 && (colour_words[0].2..colour_words[1].2).any(|i| p.word(i) == "on")
    {
        colour_words.swap(0, 1);
        if let Some(i) = (0..p.len()).find(|&i| p.word(i) == "on") {
            p.mark(i..i + 1);
        }
        reasons.push(format!(
            "`{} on {}`: {} is the ground",
            colour_words[1].0, colour_words[0].0, colour_words[0].0
        ));
    }
    let mut colour_words: Vec<(String, [f32; 3])> =
        colour_words.into_iter().map(|(n, c, _)| (n, c)).collect();
    // modifiers left alone apply to the first colour
    for i in 0..p.len() {
        if p.is_used(i) {
            continue;
        }
        if let Some(m) = Modifier::from_word(p.word(i)) {
            if let Some(first) = colour_words.first_mut() {
                first.1 = m.apply(first.1);
                first.0 = format!("{} {}", p.word(i), first.0);
                p.mark(i..i + 1);
            }
        }
    }

    // 7. LLM advice
    if let Some(cfg) = &opts.llm {
        match llm::ask(cfg, text, opts.seed).and_then(|c| llm::parse_reply(&c, &vocab)) {
            Ok(adv) => {
                if let Some(d) = adv.draft {
                    family = adv.family.or(retrieval::classify(&d)).unwrap_or(family);
                    draft = d;
                    draft_source = format!("LLM `{}` at {}", cfg.model, cfg.url);
                }
                if let Some(f) = adv.fibre {
                    yarn = priors::priors(
                        &mut Prompt::new(f.name()),
                        None,
                        fabric.map(|f| f.words[0]),
                        satin_like,
                    );
                    yarn.fibre.reason = "the LLM's fibre".into();
                }
                if !adv.colors.is_empty() {
                    colour_words = adv
                        .colors
                        .iter()
                        .enumerate()
                        .map(|(i, &c)| (format!("LLM colour {}", i + 1), c))
                        .collect();
                }
                if let Some(pt) = adv.pattern {
                    pattern = pt;
                }
                if let Some(r) = adv.roughness {
                    yarn.alpha = priors::Choice {
                        value: r,
                        reason: "the LLM's roughness".into(),
                    };
                }
                notes.extend(adv.notes);
                notes.push(format!(
                    "LLM `{}` answered; its validated advice was used",
                    cfg.model
                ));
            }
            Err(e) => notes.push(format!(
                "LLM backend failed ({e}); the knowledge-based result is used"
            )),
        }
    }

    // colour plan
    let fibre_default = match yarn.fibre.value {
        Fibre::Silk => "ivory",
        Fibre::Woolen | Fibre::Worsted => "oatmeal",
        Fibre::Linen => "flax",
        _ => "ecru",
    };
    let ground = colour_words
        .first()
        .map(|c| c.1)
        .or(fabric.map(|f| named(&vocab, f.warp)))
        .unwrap_or_else(|| named(&vocab, fibre_default));
    let contrast = if lightness(ground) < 60.0 {
        named(&vocab, "white")
    } else {
        named(&vocab, "navy")
    };
    let second = colour_words.get(1).map(|c| c.1);
    let wf = draft.warp_fraction() as f32;
    let mix = |a: [f32; 3], b: [f32; 3], t: f32| {
        [
            a[0] * t + b[0] * (1.0 - t),
            a[1] * t + b[1] * (1.0 - t),
            a[2] * t + b[2] * (1.0 - t),
        ]
    };
    let (color_mode, palette) = if family == Family::Houndstooth {
        let dark = colour_words
            .first()
            .map(|c| c.1)
            .unwrap_or(named(&vocab, "black"));
        let light = second.unwrap_or(if lightness(dark) < 60.0 {
            named(&vocab, "white")
        } else {
            named(&vocab, "black")
        });
        let k = if draft.width == 4 { 2 } else { 4 };
        let order: Vec<[f32; 3]> = (0..draft.width)
            .map(|i| if (i / k) % 2 == 0 { dark } else { light })
            .collect();
        draft.warp.colors = Some(order.clone());
        draft.weft.colors = Some(order);
        reasons.push(
            "houndstooth: dark/light colour order in warp and weft, registered with the 2/2 twill"
                .into(),
        );
        (ColorMode::Threads, vec![mix(dark, light, 0.5)])
    } else if pattern == Pattern::Solid
        && opts.image.is_none()
        && (fabric.is_some_and(|f| f.weft.is_some()) || second.is_some())
    {
        let warp = ground;
        let weft = second
            .or(fabric.and_then(|f| f.weft).map(|w| named(&vocab, w)))
            .unwrap_or(ground);
        reasons.push("two yarn colours: warp and weft dyed separately (yarn-dyed)".into());
        (ColorMode::Systems { warp, weft }, vec![mix(warp, weft, wf)])
    } else {
        let mut pal = vec![ground, second.unwrap_or(contrast)];
        pal.push(
            colour_words
                .get(2)
                .map(|c| c.1)
                .unwrap_or(named(&vocab, "bottle green")),
        );
        if let Some(c) = colour_words.get(3) {
            pal.push(c.1);
        }
        (ColorMode::Texture, pal)
    };
    if colour_words.is_empty() {
        reasons.push(match fabric {
            Some(f) => format!("no colour named: the {} default", f.words[0]),
            None => format!(
                "no colour named: {fibre_default}, the undyed {} (fabric-knowledge section 7)",
                yarn.fibre.value.name()
            ),
        });
    }
    let heather_amp =
        if heather || fabric.is_some_and(|f| matches!(f.words[0], "tweed" | "flannel")) {
            0.12
        } else {
            0.0
        };
    let mottle = match (yarn.fibre.value, fabric.map(|f| f.words[0])) {
        (_, Some("shantung")) | (Fibre::Linen, _) => 0.08,
        _ => 0.03,
    };
    let albedo = match &opts.image {
        Some(photo) => {
            reasons.push("albedo from the photo: made tileable, shading divided out, weave-scale detail blurred".into());
            albedo::from_photo(photo, opts.albedo_size)
        }
        None => albedo::generate(
            &AlbedoSpec {
                pattern,
                palette,
                repeats: 8,
                heather: heather_amp,
                mottle,
                seed: opts.seed as u32,
            },
            opts.albedo_size,
        ),
    };

    let rules = check_with(&draft, &weave_choice::limits_for(family));
    let not_understood = p.unused();
    if !p.is_empty() && (0..p.len()).all(|i| !p.is_used(i)) {
        notes.push("nothing in the prompt was understood: a plain cotton in natural ecru".into());
    }
    for u in &not_understood {
        notes.push(format!(
            "not understood: `{}` at bytes {}..{}",
            u.text, u.span.start, u.span.end
        ));
    }
    Generated {
        prompt: text.to_string(),
        seed: opts.seed,
        family,
        rules,
        draft_source,
        nearest_real: nearest.map(|(n, s, _)| (n, s)),
        fabric: fabric.map(|f| f.words[0]),
        yarn,
        colors: colour_words,
        pattern,
        color_mode,
        albedo,
        heather: heather_amp,
        draft,
        reasons,
        not_understood,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert!(
            g.draft_source.contains("hwn-2202_thunderloom"),
            "{}",
            g.draft_source
        );
        assert!(g.rules.is_ok());
        assert!(g.not_understood.is_empty(), "{:?}", g.not_understood);
        // the plain drafts of the collection all score 1; ties go to the
        // first name (hw-12871, Glossary of Weaves 1905, figure 1)
        let g = generate("traditional plain cotton", &quick());
        assert_eq!(g.draft_source, "WIF collection `hw-12871`");
        assert_eq!(g.family, Family::Plain);
        assert_eq!((g.draft.width, g.draft.height), (2, 2));
        let g = generate("hw-33578 in navy", &quick());
        assert!(g.draft_source.contains("hw-33578"), "{}", g.draft_source);
        assert_eq!(g.family, Family::Twill);
        // an ordinary word is not a file name
        let g = generate("two colour cotton", &quick());
        assert!(g.draft_source.starts_with("library"));
    }

    #[test]
    fn deterministic_for_a_seed() {
        let a = generate("red floral crepe", &Options { seed: 5, ..quick() });
        let b = generate("red floral crepe", &Options { seed: 5, ..quick() });
        assert_eq!(a.draft, b.draft);
        assert_eq!(a.albedo, b.albedo);
    }
}
