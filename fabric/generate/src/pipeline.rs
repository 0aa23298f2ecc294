//! The steps of [`crate::generate`], one function each, in pipeline order
//! (the table of the crate docs). A step takes the typed results of the
//! steps before it and returns its own; all of them mark the words they use
//! in the [`Tally`] and add their reasons and notes there, so the order of
//! both in `params.json` is the order of the steps.

use crate::albedo::{self, Albedo, AlbedoSpec, Pattern};
use crate::colors::{self, Modifier, Vocabulary};
use crate::fabrics::NamedFabric;
use crate::family::Family;
use crate::llm::LlmConfig;
use crate::priors::{self, Fibre, YarnPriors};
use crate::prompt::Prompt;
use crate::retrieval::{self, Collection};
use crate::weave_choice;
use crate::{ColorMode, DraftSource, Generated, Options};
use fabric::rules::check_with;
use fabric::Draft;

/// What every step reads and adds to: the prompt with its used marks, and
/// the reasons and notes in the order the steps give them.
pub(crate) struct Tally {
    prompt: Prompt,
    reasons: Vec<String>,
    notes: Vec<String>,
}

impl Tally {
    /// The tokenised prompt (step 1), nothing used yet.
    pub(crate) fn new(text: &str) -> Self {
        Self {
            prompt: Prompt::new(text),
            reasons: Vec::new(),
            notes: Vec::new(),
        }
    }
}

/// A colour phrase of the prompt: its label (with the modifiers before it),
/// its colour and the index of its first word.
struct ColourWord {
    label: String,
    rgb: [f32; 3],
    at: usize,
}

/// Step 2: the multi-word textile colours, and whether a heather modifier
/// stood before one.
pub(crate) struct TextileColours {
    words: Vec<ColourWord>,
    heather: bool,
}

/// Steps 3 and 4: the weave.
pub(crate) struct Weaving {
    family: Family,
    draft: Draft,
    source: DraftSource,
    fabric: Option<&'static NamedFabric>,
    nearest: Option<(String, f64)>,
}

/// Step 6: the colours named, in prompt order (the ground first), and the
/// pattern.
pub(crate) struct Colours {
    words: Vec<(String, [f32; 3])>,
    pattern: Pattern,
    heather: bool,
}

/// Step 8: how the scene colours the yarns, and what the albedo is drawn
/// from.
pub(crate) struct ColourPlan {
    mode: ColorMode,
    /// The albedo's pattern.
    pattern: Pattern,
    palette: Vec<[f32; 3]>,
    /// Heather amplitude of the albedo.
    heather: f32,
    /// Slub/mottle amplitude of the albedo.
    mottle: f32,
}

/// Words that ask for a real draft (step 4).
pub(crate) const REAL_WORDS: &[&str] = &[
    "traditional",
    "handwoven",
    "hand-woven",
    "historical",
    "heritage",
    "real",
    "authentic",
];

/// Words that ask for heathered yarn (step 6).
pub(crate) const HEATHER_WORDS: &[&str] = &["heathered", "heather", "melange", "marled", "flecked"];

/// Spectral similarity from which a real draft replaces the library one.
const REAL_DRAFT_SIMILARITY: f64 = 0.8;

/// Colour phrases of the prompt: phrases of 1-3 unused words (longest
/// first), each with the modifiers just before it. With `multi_only`, only
/// 2-3 word phrases of the textile table (step 2).
fn colour_words(
    p: &mut Prompt,
    vocab: &Vocabulary,
    multi_only: bool,
    heather: &mut bool,
) -> Vec<ColourWord> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < p.len() {
        match phrase_at(p, vocab, i, multi_only) {
            Some((n, name, rgb)) => {
                out.push(with_modifiers(p, i, n, name, rgb, heather));
                i += n;
            }
            None => i += 1,
        }
    }
    out
}

/// The longest colour phrase starting at token `i`: its length, name and
/// colour.
fn phrase_at(
    p: &Prompt,
    vocab: &Vocabulary,
    i: usize,
    multi_only: bool,
) -> Option<(usize, String, [f32; 3])> {
    let max_n = 3.min(p.len() - i);
    let min_n = if multi_only { 2 } else { 1 };
    for n in (min_n..=max_n).rev() {
        let Some(ph) = p.phrase(i, n) else { continue };
        let Some(c) = vocab.lookup(&ph) else { continue };
        if (multi_only && c.source != "textile") || ph.chars().all(|c| c.is_ascii_digit()) {
            continue;
        }
        return Some((n, c.name.clone(), c.rgb));
    }
    None
}

/// The colour phrase at `i..i + n` with the unused modifiers just before
/// it applied (marking them and the phrase).
fn with_modifiers(
    p: &mut Prompt,
    i: usize,
    n: usize,
    name: String,
    mut rgb: [f32; 3],
    heather: &mut bool,
) -> ColourWord {
    let mut mods = Vec::new();
    let mut j = i;
    while j > 0 && !p.is_used(j - 1) && !p.is_negated(j - 1) {
        let Some(m) = Modifier::from_word(p.word(j - 1)) else {
            break;
        };
        mods.push((m, p.word(j - 1).to_string()));
        j -= 1;
    }
    let mut label = name;
    for (m, w) in mods.iter().rev() {
        *heather |= *m == Modifier::Heathered;
        rgb = m.apply(rgb);
        label = format!("{w} {label}");
    }
    p.mark(j..i + n);
    ColourWord { label, rgb, at: i }
}

/// A named colour from the vocabulary (the tables are embedded, so the
/// fallback grey is never used for the names written in this file).
fn named(vocab: &Vocabulary, name: &str) -> [f32; 3] {
    vocab.lookup(name).map_or([0.5; 3], |c| c.rgb)
}

fn lightness(c: [f32; 3]) -> f32 {
    colors::linear_to_lab(c)[0]
}

/// `t a + (1 - t) b`.
fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [
        a[0] * t + b[0] * (1.0 - t),
        a[1] * t + b[1] * (1.0 - t),
        a[2] * t + b[2] * (1.0 - t),
    ]
}

/// Step 1, second half: misspelt weaving terms read as the term, each
/// noted.
pub(crate) fn respell(t: &mut Tally) {
    let notes = crate::spelling::correct(&mut t.prompt);
    t.notes.extend(notes);
}

/// Step 2: multi-word textile colours, before the fabric words are read.
pub(crate) fn textile_colours(t: &mut Tally, vocab: &Vocabulary) -> TextileColours {
    let mut heather = false;
    let words = colour_words(&mut t.prompt, vocab, true, &mut heather);
    TextileColours { words, heather }
}

/// Step 3: the weave from the fabric name, structure words and numbers; a
/// stand-in fabric's note goes to the notes.
pub(crate) fn weave(t: &mut Tally, seed: u64) -> Weaving {
    let choice = weave_choice::choose(&mut t.prompt, seed);
    t.reasons.extend(choice.reasons);
    t.notes.extend(choice.repairs);
    if let Some(f) = choice.fabric.filter(|f| f.stand_in) {
        t.notes.push(f.note.to_string());
    }
    Weaving {
        family: choice.family,
        draft: choice.draft,
        source: choice.source,
        fabric: choice.fabric,
        nearest: None,
    }
}

/// Step 4: a collection draft named in the prompt replaces the draft; with
/// a real-draft word, so does the nearest real draft when it is similar
/// enough and obeys the family's rules. The nearest is kept in any case.
pub(crate) fn real_draft(t: &mut Tally, mut w: Weaving, collection: &Collection) -> Weaving {
    let p = &mut t.prompt;
    let wants_real = p.take(REAL_WORDS);
    let by_name = (0..p.len())
        .filter(|&i| !p.is_used(i) && !p.is_negated(i) && p.word(i).len() >= 4)
        .find_map(|i| collection.by_name(p.word(i)).map(|r| (i, r)));
    if let Some((i, r)) = by_name {
        p.mark(i..i + 1);
        t.reasons.push(format!(
            "`{}` names the collection draft {}",
            p.word(i),
            r.name
        ));
        w.draft = r.draft.clone();
        w.family = r.family.unwrap_or(w.family);
        w.source = DraftSource::Collection(r.name.clone());
    }
    let nearest = collection.nearest(&w.draft);
    if wants_real && !matches!(w.source, DraftSource::Collection(_)) {
        match nearest {
            Some((r, s))
                if s >= REAL_DRAFT_SIMILARITY && check_with(&r.draft, &w.family.limits()).is_ok() =>
            {
                // the spectrum does not see the face: a real sateen for a
                // satin is taken turned over, so the face asked for stays
                let warp_faced = |d: &Draft| d.warp_fraction() > 0.5;
                let turn = warp_faced(&r.draft) != warp_faced(&w.draft)
                    && (r.draft.warp_fraction() - 0.5).abs() > 1e-9
                    && (w.draft.warp_fraction() - 0.5).abs() > 1e-9;
                t.reasons.push(format!(
                    "a real draft asked for: `{}` from the WIF collection, spectral similarity {s:.3}{}",
                    r.name,
                    if turn {
                        ", turned over (its back is the face the prompt asks for)"
                    } else {
                        ""
                    }
                ));
                w.draft = if turn {
                    r.draft.complement()
                } else {
                    r.draft.clone()
                };
                w.source = DraftSource::Collection(r.name.clone());
            }
            Some((r, s)) => t.notes.push(format!(
                "a real draft asked for, but the nearest (`{}`, similarity {s:.3}) is below {REAL_DRAFT_SIMILARITY}: library draft kept",
                r.name
            )),
            None => t.notes.push(
                "a real draft asked for, but the WIF collection is empty: library draft kept".into(),
            ),
        }
    }
    w.nearest = nearest.map(|(r, s)| (r.name.clone(), s));
    w
}

/// Step 5: the yarn priors from the prompt's fibre and character words and
/// the named fabric.
pub(crate) fn yarn(t: &mut Tally, w: &Weaving) -> YarnPriors {
    priors::priors(
        &mut t.prompt,
        w.fabric.map(|f| f.fibre),
        w.fabric.map(|f| f.name()),
        w.family.satin_like(),
    )
}

/// Step 6: the pattern word, heather words and the remaining colour words;
/// `X on Y` makes Y the ground; a modifier left alone applies to the first
/// colour.
pub(crate) fn colours(t: &mut Tally, vocab: &Vocabulary, textile: TextileColours) -> Colours {
    let p = &mut t.prompt;
    let mut heather = textile.heather;
    let mut pattern = Pattern::Solid;
    // `no stripes`, `without checks`: the pattern is left out
    for i in 0..p.len() {
        if !p.is_used(i) && p.is_negated(i) && Pattern::from_word(p.word(i)).is_some() {
            p.mark(i..i + 1);
            t.reasons.push(format!(
                "`{}`: that pattern is left out",
                p.negation_text(i)
            ));
        }
    }
    let first_pattern = (0..p.len())
        .filter(|&i| !p.is_used(i) && !p.is_negated(i))
        .find_map(|i| Pattern::from_word(p.word(i)).map(|pt| (i, pt)));
    if let Some((i, pt)) = first_pattern {
        pattern = pt;
        p.mark(i..i + 1);
        if pt == Pattern::Polka {
            p.take(&["dots", "dot"]);
        }
    }
    for w in HEATHER_WORDS {
        if p.take(&[w]) {
            heather = true;
        }
    }
    if let Some(n) = p.take_negated(HEATHER_WORDS) {
        heather = false;
        t.reasons
            .push(format!("`{n}`: solid-dyed yarn, no heather"));
    }
    let mut words = textile.words;
    words.extend(colour_words(p, vocab, false, &mut heather));
    words.sort_by_key(|c| c.at);
    // "X on Y": Y is the ground
    if words.len() >= 2 && (words[0].at..words[1].at).any(|i| p.word(i) == "on") {
        words.swap(0, 1);
        if let Some(i) = (0..p.len()).find(|&i| p.word(i) == "on") {
            p.mark(i..i + 1);
        }
        t.reasons.push(format!(
            "`{} on {}`: {} is the ground",
            words[1].label, words[0].label, words[0].label
        ));
    }
    let mut words: Vec<(String, [f32; 3])> = words.into_iter().map(|c| (c.label, c.rgb)).collect();
    // modifiers left alone apply to the first colour
    for i in 0..p.len() {
        if p.is_used(i) || p.is_negated(i) {
            continue;
        }
        if let (Some(m), Some(first)) = (Modifier::from_word(p.word(i)), words.first_mut()) {
            first.1 = m.apply(first.1);
            first.0 = format!("{} {}", p.word(i), first.0);
            p.mark(i..i + 1);
        }
    }
    Colours {
        words,
        pattern,
        heather,
    }
}

/// Step 7: the LLM's validated advice replaces draft, fibre (and the priors
/// that follow from it), colours, pattern and roughness; a failure of the
/// server or of validation keeps steps 1-6 and says why.
pub(crate) fn llm_advice(
    t: &mut Tally,
    cfg: &LlmConfig,
    seed: u64,
    vocab: &Vocabulary,
    (w, yarn, colours): (&mut Weaving, &mut YarnPriors, &mut Colours),
) {
    let advice =
        crate::llm::ask(cfg, &t.prompt.text, seed).and_then(|c| crate::llm::parse_reply(&c, vocab));
    let adv = match advice {
        Ok(adv) => adv,
        Err(e) => {
            t.notes.push(format!(
                "LLM backend failed ({e}); the knowledge-based result is used"
            ));
            return;
        }
    };
    // the priors follow the family the prompt gave, before the LLM's draft
    let satin_like = w.family.satin_like();
    if let Some(d) = adv.draft {
        w.family = adv.family.or(retrieval::classify(&d)).unwrap_or(w.family);
        w.draft = d;
        w.source = DraftSource::Llm {
            model: cfg.model.clone(),
            url: cfg.url.clone(),
        };
    }
    if let Some(f) = adv.fibre {
        *yarn = priors::priors(
            &mut Prompt::new(f.name()),
            None,
            w.fabric.map(|f| f.name()),
            satin_like,
        );
        yarn.fibre.reason = "the LLM's fibre".into();
    }
    if !adv.colors.is_empty() {
        colours.words = adv
            .colors
            .iter()
            .enumerate()
            .map(|(i, &c)| (format!("LLM colour {}", i + 1), c))
            .collect();
    }
    if let Some(pt) = adv.pattern {
        colours.pattern = pt;
    }
    if let Some(r) = adv.roughness {
        yarn.alpha = priors::Choice {
            value: r,
            reason: "the LLM's roughness".into(),
        };
    }
    t.notes.extend(adv.notes);
    t.notes.push(format!(
        "LLM `{}` answered; its validated advice was used",
        cfg.model
    ));
}

/// The undyed colour of a fibre (fabric-knowledge section 7).
fn undyed(fibre: Fibre) -> &'static str {
    match fibre {
        Fibre::Silk => "ivory",
        Fibre::Woolen | Fibre::Worsted => "oatmeal",
        Fibre::Linen => "flax",
        _ => "ecru",
    }
}

/// Step 8: houndstooth takes per-thread colours (written into the draft); a
/// solid two-colour fabric (named, or a fabric dyed so) colours warp and
/// weft apart (unless a photo is the albedo); everything else is an albedo
/// texture of ground, accents and contrast.
pub(crate) fn colour_plan(
    t: &mut Tally,
    vocab: &Vocabulary,
    w: &mut Weaving,
    yarn: &YarnPriors,
    colours: &Colours,
    has_photo: bool,
) -> ColourPlan {
    let words = &colours.words;
    let fabric = w.fabric;
    let fibre_default = undyed(yarn.fibre.value);
    let ground = words
        .first()
        .map(|c| c.1)
        .or(fabric.map(|f| named(vocab, f.warp)))
        .unwrap_or_else(|| named(vocab, fibre_default));
    let second = words.get(1).map(|c| c.1);
    let (mode, palette) = if w.family == Family::Houndstooth {
        houndstooth_threads(t, vocab, &mut w.draft, words)
    } else if colours.pattern == Pattern::Solid
        && !has_photo
        && (fabric.is_some_and(|f| f.weft.is_some()) || second.is_some())
    {
        let warp = ground;
        let weft = second
            .or(fabric.and_then(|f| f.weft).map(|c| named(vocab, c)))
            .unwrap_or(ground);
        t.reasons
            .push("two yarn colours: warp and weft dyed separately (yarn-dyed)".into());
        let wf = w.draft.warp_fraction() as f32;
        (ColorMode::Systems { warp, weft }, vec![mix(warp, weft, wf)])
    } else {
        let contrast = if lightness(ground) < 60.0 {
            named(vocab, "white")
        } else {
            named(vocab, "navy")
        };
        let mut pal = vec![ground, second.unwrap_or(contrast)];
        pal.push(
            words
                .get(2)
                .map(|c| c.1)
                .unwrap_or(named(vocab, "bottle green")),
        );
        if let Some(c) = words.get(3) {
            pal.push(c.1);
        }
        (ColorMode::Texture, pal)
    };
    if words.is_empty() {
        t.reasons.push(match fabric {
            Some(f) => format!("no colour named: the {} default", f.name()),
            None => format!(
                "no colour named: {fibre_default}, the undyed {} (fabric-knowledge section 7)",
                yarn.fibre.value.name()
            ),
        });
    }
    let fabric_name = fabric.map(|f| f.name());
    let heather = if colours.heather || matches!(fabric_name, Some("tweed" | "flannel")) {
        0.12
    } else {
        0.0
    };
    let mottle = match (yarn.fibre.value, fabric_name) {
        (_, Some("shantung")) | (Fibre::Linen, _) => 0.08,
        _ => 0.03,
    };
    ColourPlan {
        mode,
        pattern: colours.pattern,
        palette,
        heather,
        mottle,
    }
}

/// Houndstooth's dark/light colour order in warp and weft (blocks of 2 on a
/// 4-end repeat, else of 4), registered with the 2/2 twill; the palette is
/// their mix.
fn houndstooth_threads(
    t: &mut Tally,
    vocab: &Vocabulary,
    draft: &mut Draft,
    words: &[(String, [f32; 3])],
) -> (ColorMode, Vec<[f32; 3]>) {
    let dark = words.first().map(|c| c.1).unwrap_or(named(vocab, "black"));
    let light = words
        .get(1)
        .map(|c| c.1)
        .unwrap_or(if lightness(dark) < 60.0 {
            named(vocab, "white")
        } else {
            named(vocab, "black")
        });
    let k = if draft.width == 4 { 2 } else { 4 };
    let order: Vec<[f32; 3]> = (0..draft.width)
        .map(|i| if (i / k) % 2 == 0 { dark } else { light })
        .collect();
    draft.warp.colors = Some(order.clone());
    draft.weft.colors = Some(order);
    t.reasons.push(
        "houndstooth: dark/light colour order in warp and weft, registered with the 2/2 twill"
            .into(),
    );
    (ColorMode::Threads, vec![mix(dark, light, 0.5)])
}

/// Step 9: the albedo: the photo made tileable, or the pattern drawn from
/// the palette (8 repeats per tile).
pub(crate) fn albedo(t: &mut Tally, plan: &ColourPlan, opts: &Options) -> Albedo {
    match &opts.image {
        Some(photo) => {
            t.reasons.push("albedo from the photo: shading (light gradient, wrinkles) divided out by an intrinsic-image decomposition, made tileable by image quilting along minimal-error cuts".into());
            albedo::from_photo(photo, opts.albedo_size)
        }
        None => albedo::generate(
            &AlbedoSpec {
                pattern: plan.pattern,
                palette: plan.palette.clone(),
                repeats: 8,
                heather: plan.heather,
                mottle: plan.mottle,
                seed: opts.seed as u32,
            },
            opts.albedo_size,
        ),
    }
}

/// Step 10: the rules report of the final draft and what no step used.
pub(crate) fn finish(
    mut t: Tally,
    seed: u64,
    w: Weaving,
    yarn: YarnPriors,
    colours: Colours,
    plan: ColourPlan,
    albedo: Albedo,
) -> Generated {
    // `not red`, `without white`: a colour left out
    let vocab = Vocabulary::embedded();
    let p = &mut t.prompt;
    for i in 0..p.len() {
        if !p.is_used(i) && p.is_negated(i) && vocab.lookup(p.word(i)).is_some() {
            p.mark(i..i + 1);
            t.reasons
                .push(format!("`{}`: that colour is left out", p.negation_text(i)));
        }
    }
    let p = &t.prompt;
    let rules = check_with(&w.draft, &w.family.limits());
    let not_understood = p.unused();
    if !p.is_empty() && (0..p.len()).all(|i| !p.is_used(i)) {
        t.notes
            .push("nothing in the prompt was understood: a plain cotton in natural ecru".into());
    }
    for u in &not_understood {
        t.notes.push(format!(
            "not understood: `{}` at bytes {}..{}",
            u.text, u.span.start, u.span.end
        ));
    }
    Generated {
        prompt: t.prompt.text,
        seed,
        family: w.family,
        rules,
        draft_source: w.source,
        nearest_real: w.nearest,
        fabric: w.fabric.map(|f| f.name()),
        yarn,
        colors: colours.words,
        pattern: colours.pattern,
        color_mode: plan.mode,
        albedo,
        heather: plan.heather,
        draft: w.draft,
        reasons: t.reasons,
        not_understood,
        notes: t.notes,
    }
}
