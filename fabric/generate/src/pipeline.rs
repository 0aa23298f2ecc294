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
use crate::named_pattern::NamedPattern;
use crate::priors::{self, Fibre, YarnPriors};
use crate::prompt::Prompt;
use crate::retrieval::{self, Collection};
use crate::variety;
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
    /// Where the weave step's reasons lie in `reasons` (replaced when
    /// another draft replaces the weave step's).
    weave_reasons: std::ops::Range<usize>,
}

impl Tally {
    /// The tokenised prompt (step 1), nothing used yet.
    pub(crate) fn new(text: &str) -> Self {
        Self {
            prompt: Prompt::new(text),
            reasons: Vec::new(),
            notes: Vec::new(),
            weave_reasons: 0..0,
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
    /// A yarn-dyed pattern woven from coloured threads.
    named: Option<NamedPattern>,
    /// The token index of the first colour phrase.
    first_at: Option<usize>,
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
    let start = t.reasons.len();
    t.reasons.extend(choice.reasons);
    t.weave_reasons = start..t.reasons.len();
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
            "`{}` names the collection draft {}, which replaces the library draft: {} x {} repeat",
            p.word(i),
            r.name,
            r.draft.width,
            r.draft.height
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
                    "a real draft asked for: `{}` from the WIF collection, spectral similarity {s:.3}{}{}; it replaces the library draft: {} x {} repeat",
                    r.name,
                    if r.mirrored {
                        ", mirrored (its ends read from the other side)"
                    } else {
                        ""
                    },
                    if turn {
                        ", turned over (its back is the face the prompt asks for)"
                    } else {
                        ""
                    },
                    r.draft.width,
                    r.draft.height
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
    // these reasons describe the draft too: a draft that replaces it later
    // (the LLM's) drops them with the weave step's
    t.weave_reasons = t.weave_reasons.start..t.reasons.len();
    w
}

/// The nearest real draft of the draft written, after every step that may
/// replace it (the LLM's advice, the colour plan's threading): what
/// `params.json` reports describes that draft, never the knowledge-based
/// draft it replaced.
pub(crate) fn nearest_of_written(w: &mut Weaving, collection: &Collection) {
    w.nearest = collection
        .nearest(&w.draft)
        .map(|(r, s)| (r.name.clone(), s));
}

/// Step 5: the yarn priors from the prompt's fibre and character words and
/// the named fabric, and the yarn irregularity ([`crate::irregularity`],
/// added to the sliding of wear).
pub(crate) fn yarn(t: &mut Tally, w: &Weaving, seed: u64) -> YarnPriors {
    let mut y = priors::priors(
        &mut t.prompt,
        w.fabric.map(|f| f.fibre).or(weave_fibre(w.family)),
        w.fabric.map(|f| f.name()),
        w.family.satin_like(),
    );
    if w.fabric.is_none() {
        let weave = format!(
            "the typical fibre of {} (fabric-knowledge sections 2 and 3)",
            w.family.name()
        );
        y.fibre.reason = y.fibre.reason.replace(priors::FABRIC_FIBRE_REASON, &weave);
    }
    crate::cover::apply(&mut y, &w.draft);
    crate::float_straightness::apply(&mut y, w.family, &w.draft);
    let irr = crate::irregularity::irregularity(&mut t.prompt, y.fibre.value, seed);
    y.sliding.value += irr.value;
    y.sliding.reason = format!("{}; {}", y.sliding.reason, irr.reason);
    y
}

/// The traditional fibre of a weave named without a fabric
/// (fabric-knowledge sections 2 and 3: satin is filament, silk first;
/// sateen spun cotton).
fn weave_fibre(family: Family) -> Option<&'static str> {
    match family {
        Family::Satin => Some("silk"),
        Family::Sateen => Some("cotton"),
        _ => None,
    }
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
    let named = NamedPattern::read(p);
    let first_pattern = (0..p.len())
        .filter(|&i| !p.is_used(i) && !p.is_negated(i) && named.is_none())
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
    let first_at = words.first().map(|c| c.at);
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
        named,
        first_at,
    }
}

/// Words for undyed cloth, whose colour is the fibre's own.
const UNDYED_WORDS: &[&str] = &["natural", "undyed", "unbleached", "greige", "raw"];

/// Step 6, end: `natural`, `undyed` (alone, not a textile colour such as
/// `natural linen`) are the undyed colour of the fibre chosen
/// (fabric-knowledge section 7: flax for linen, oatmeal for wool, ivory
/// for silk).
pub(crate) fn undyed_colours(
    t: &mut Tally,
    vocab: &Vocabulary,
    yarn: &YarnPriors,
    colours: &mut Colours,
) {
    let fibre = yarn.fibre.value;
    for (label, rgb) in &mut colours.words {
        let Some(w) = label
            .split(' ')
            .next_back()
            .filter(|w| UNDYED_WORDS.contains(w))
        else {
            continue;
        };
        let own = undyed(fibre);
        if own == "ecru" {
            continue;
        }
        let mut c = named(vocab, own);
        for m in label.split(' ').filter_map(Modifier::from_word) {
            c = m.apply(c);
        }
        *rgb = c;
        t.reasons.push(format!(
            "`{w}` {}: {own}, the undyed colour of {} (fabric-knowledge section 7)",
            fibre.name(),
            fibre.name()
        ));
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
    let satin_before = w.family.satin_like();
    if let Some(d) = adv.draft {
        w.family = adv.family.or(retrieval::classify(&d)).unwrap_or(w.family);
        // the knowledge-based draft's reasons no longer describe the draft
        let gone = t.weave_reasons.clone();
        t.reasons.drain(gone.clone());
        t.reasons.insert(
            gone.start,
            format!(
                "draft from the LLM `{}`: {} x {} repeat, family {} ({})",
                cfg.model,
                d.width,
                d.height,
                w.family.name(),
                if adv.family.is_some() {
                    "as the LLM named it"
                } else {
                    "classified from the draft"
                }
            ),
        );
        t.weave_reasons = gone.start..gone.start + 1;
        w.draft = d;
        w.source = DraftSource::Llm {
            model: cfg.model.clone(),
            url: cfg.url.clone(),
        };
    }
    // the priors follow the draft written: satin floats lower the roughness
    let satin_like = w.family.satin_like();
    if let Some(f) = adv.fibre {
        // wear and irregularity came from the prompt's words, not the fibre
        let sliding = yarn.sliding.clone();
        *yarn = priors::priors(
            &mut Prompt::new(f.name()),
            None,
            w.fabric.map(|f| f.name()),
            satin_like,
        );
        yarn.sliding = sliding;
        yarn.fibre.reason = "the LLM's fibre".into();
        crate::cover::apply(yarn, &w.draft);
        crate::float_straightness::apply(yarn, w.family, &w.draft);
    } else if satin_like != satin_before {
        let a = &mut yarn.alpha;
        if satin_before {
            a.value = (a.value / priors::SATIN_ROUGHNESS).clamp(0.05, 1.0);
            a.reason = a.reason.replace(priors::SATIN_REASON, "");
            a.reason += "; the LLM's draft has no satin floats";
        } else {
            a.value = (a.value * priors::SATIN_ROUGHNESS).clamp(0.05, 1.0);
            a.reason += priors::SATIN_REASON;
        }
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

/// Words of flecks (nep yarn).
const FLECK_WORDS: &[&str] = &["fleck", "flecks", "nep", "neps", "nepped"];

/// Words for a cloth whose warp and weft differ in colour.
const SHOT_WORDS: &[&str] = &["shot", "changeant", "iridescent"];

/// The colour opposite `c` in CIELAB (same lightness, `a*` and `b*`
/// negated).
fn complement(c: [f32; 3]) -> [f32; 3] {
    let [l, a, b] = colors::linear_to_lab(c);
    colors::lab_to_linear([l, -a, -b])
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
    seed: u64,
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
    let shot = t.prompt.take(SHOT_WORDS);
    let (mode, palette) = if w.family == Family::Houndstooth {
        houndstooth_threads(t, vocab, &mut w.draft, words)
    } else if let Some(np) = colours.named.filter(|_| !has_photo) {
        let unnamed_ground = fabric
            .map(|f| named(vocab, f.warp))
            .unwrap_or_else(|| named(vocab, fibre_default));
        // `tweed with flecks of orange`: colours after the fleck word are
        // the flecks', the ground is the cloth's own
        let fleck_at = t
            .prompt
            .tokens
            .iter()
            .position(|k| FLECK_WORDS.contains(&k.text.as_str()));
        let first_at = colours.first_at;
        if np == NamedPattern::Flecks && fleck_at.zip(first_at).is_some_and(|(f, c)| c > f) {
            let mut flecks = vec![(String::new(), unnamed_ground)];
            flecks.extend(words.iter().cloned());
            named_threads(t, vocab, &mut w.draft, np, unnamed_ground, &flecks)
        } else {
            named_threads(t, vocab, &mut w.draft, np, ground, words)
        }
    } else if colours.pattern == Pattern::Solid
        && !has_photo
        && (fabric.is_some_and(|f| f.weft.is_some()) || second.is_some() || shot)
    {
        let warp = ground;
        let weft = second
            .or(fabric.and_then(|f| f.weft).map(|c| named(vocab, c)))
            .unwrap_or_else(|| if shot { complement(ground) } else { ground });
        t.reasons.push(if shot {
            format!(
                "shot: warp and weft in different colours, so the face changes colour with the view (fabric-knowledge section 3, taffeta){}",
                if second.is_none() {
                    "; one colour named: the weft is its complement (opposite a*, b*)"
                } else {
                    ""
                }
            )
        } else {
            "two yarn colours: warp and weft dyed separately (yarn-dyed)".into()
        });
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
        // both accents unnamed: their order is free
        if words.len() < 2 && variety::draw(seed, variety::key::ACCENTS, 2) == 1 {
            pal.swap(1, 2);
            t.reasons.push(format!(
                "seed {seed}: the unnamed accent colours in the other order"
            ));
        }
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

/// A named yarn-dyed pattern's colour order in warp and weft
/// ([`NamedPattern::weave_into`]): ground, second and third colour as named,
/// else the pattern's traditional ones; the palette is the face mix.
fn named_threads(
    t: &mut Tally,
    vocab: &Vocabulary,
    draft: &mut Draft,
    np: NamedPattern,
    ground: [f32; 3],
    words: &[(String, [f32; 3])],
) -> (ColorMode, Vec<[f32; 3]>) {
    let nth = |i: usize| words.get(i).map(|c| c.1);
    let contrast = if lightness(ground) < 60.0 {
        named(vocab, "white")
    } else {
        named(vocab, "black")
    };
    let (d, l, o) = match np {
        NamedPattern::Buffalo if words.is_empty() => {
            (named(vocab, "red"), named(vocab, "black"), contrast)
        }
        NamedPattern::Glen { .. } if words.is_empty() => (
            named(vocab, "black"),
            named(vocab, "white"),
            named(vocab, "blue"),
        ),
        NamedPattern::Glen { .. } => (
            ground,
            nth(1).unwrap_or(contrast),
            nth(2).unwrap_or(named(vocab, "blue")),
        ),
        NamedPattern::ChalkStripe => (
            ground,
            nth(1).unwrap_or(mix(ground, named(vocab, "white"), 0.5)),
            contrast,
        ),
        NamedPattern::Flecks => {
            let l = nth(1).unwrap_or(named(vocab, "rust"));
            let o = nth(2).unwrap_or(if nth(1).is_some() {
                l
            } else {
                named(vocab, "moss")
            });
            (ground, l, o)
        }
        _ => (
            ground,
            nth(1).unwrap_or(contrast),
            nth(2).unwrap_or(contrast),
        ),
    };
    let weave = (draft.width, draft.height);
    t.reasons.push(np.weave_into(draft, [d, l, o]));
    // the weave step's repeat is now tiled to the colour repeat
    if weave != (draft.width, draft.height) {
        let was = format!(", {} x {} repeat", weave.0, weave.1);
        let now = format!(
            ", {} x {} weave repeat, tiled to {} x {} for the colour order",
            weave.0, weave.1, draft.width, draft.height
        );
        for r in &mut t.reasons[t.weave_reasons.clone()] {
            if r.starts_with("draft `") && r.ends_with(&was) {
                *r = r.replace(&was, &now);
            }
        }
    }
    // the face mix: the colour of the yarn on top, averaged over the cells
    let n = (draft.width * draft.height).max(1) as f32;
    let mut avg = [0.0f32; 3];
    for p in 0..draft.height {
        for e in 0..draft.width {
            let c = draft.cell_color(e, p);
            for k in 0..3 {
                avg[k] += c[k] / n;
            }
        }
    }
    (ColorMode::Threads, vec![avg])
}

/// Step 8b: ends of different take-up ([`NamedPattern::warp_take_up`]):
/// seersucker's slack stripe, once the draft has its colour repeat.
pub(crate) fn take_up(
    t: &mut Tally,
    w: &Weaving,
    colours: &Colours,
    has_photo: bool,
    yarn: &mut YarnPriors,
) {
    // the colour orders were written only for these (see colour_plan)
    let Some(np) = colours
        .named
        .filter(|_| !has_photo && w.family != Family::Houndstooth)
    else {
        return;
    };
    let Some(list) = np.warp_take_up(w.draft.width) else {
        return;
    };
    let slack = list
        .iter()
        .filter(|&&u| u == crate::named_pattern::SLACK_U_MAX_DEG)
        .count();
    let per_cell = |deg: f32| {
        let u = f64::from(deg).to_radians();
        (1.0 / u.cos() + u.tan()).ln() / u
    };
    let (g, s) = (list[0], crate::named_pattern::SLACK_U_MAX_DEG);
    let reason = format!(
        "seersucker: the {slack} ends of the second stripe are the slack warp, woven with more take-up: spine inclination u_max {s}° against the ground's {g}° (yarn length per cell {:.3} against {:.3})",
        per_cell(s),
        per_cell(g)
    );
    t.reasons.push(reason.clone());
    t.notes.push("seersucker: the slack stripe's extra length is written as take-up (warp_u_max_list); in real cloth most of it buckles the stripe out of the plane, the pucker, which is geometry (the cloth's mesh) that the flat generated cloth does not model".into());
    yarn.warp_u_max = Some(priors::Choice {
        value: list,
        reason,
    });
}

/// Step 9: the albedo: the photo made tileable, or the pattern drawn from
/// the palette (8 repeats per tile for seed 0, else drawn: [`variety`]).
pub(crate) fn albedo(t: &mut Tally, plan: &ColourPlan, opts: &Options) -> Albedo {
    match &opts.image {
        Some(photo) => {
            t.reasons.push("albedo from the photo: shading (light gradient, wrinkles) divided out by an intrinsic-image decomposition, made tileable by image quilting along minimal-error cuts".into());
            match crate::photo_region::cloth_square(photo) {
                Some(r) => {
                    t.notes.push(format!(
                        "photo: a background of another colour around the cloth ({:.0} % of the photo) is left out; the albedo is made from the cloth square of {} px at ({}, {})",
                        100.0 * r.background,
                        r.side,
                        r.x,
                        r.y
                    ));
                    albedo::from_photo(&crate::photo_region::crop(photo, &r), opts.albedo_size)
                }
                None => albedo::from_photo(photo, opts.albedo_size),
            }
        }
        None => {
            // scale and placement where the prompt leaves them free
            let seed = opts.seed;
            let repeats = [8, 6, 10, 12][variety::draw(seed, variety::key::REPEATS, 4) as usize];
            let a = albedo::generate(
                &AlbedoSpec {
                    pattern: plan.pattern,
                    palette: plan.palette.clone(),
                    repeats,
                    heather: plan.heather,
                    mottle: plan.mottle,
                    seed: seed as u32,
                },
                opts.albedo_size,
            );
            if plan.pattern != Pattern::Solid && plan.mode == ColorMode::Texture && seed != 0 {
                t.reasons.push(format!(
                    "seed {seed}: the {} pattern {repeats} times per tile",
                    plan.pattern.name()
                ));
            }
            a
        }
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
