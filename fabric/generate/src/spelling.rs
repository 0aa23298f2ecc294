//! Misspelt weaving terms: a word of the prompt that is no known word but
//! lies within a small edit distance of exactly one weaving term is read as
//! that term, and a word that is two known words run together is split;
//! each change is reported (`herrinbone` read as `herringbone`).
//!
//! | word length | edits allowed (optimal string alignment distance) |
//! |---|---|
//! | up to 3 | none |
//! | 4 | 1, and only an undoubled letter (`twil`, `taby`; `glen`, `silk` stay as written) |
//! | 5 to 6 | 1, and only a transposition, a doubled or undoubled letter, or a dropped letter (`sattin`, `hopsak`) |
//! | 7 to 8 | 1 (`chambrey`, `corduory`) |
//! | 9 and more | 2 (`herrinbone`, `houndstoth`) |
//!
//! The targets are the weaving terms of the generator's tables (structure
//! words, fabric names, fibres, patterns, finishes); colour names, filler
//! words and everyday words of garments and furnishings ([`EVERYDAY`]) are
//! never changed, so `sheet` does not become `sheer`. A word with a digit,
//! or one at the same distance from two terms, is left as written.
//! Splits: `terrycloth` is `terry` + `cloth`, both known.
//!
//! Distances are the optimal string alignment variant of Damerau's
//! (Damerau, "A technique for computer detection and correction of spelling
//! errors", CACM 7(3), 1964): insertions, deletions, substitutions and
//! transpositions of adjacent letters, each 1.

use crate::colors::{Modifier, Vocabulary};
use crate::fabrics::FABRICS;
use crate::named_pattern::NAMED_PATTERN_WORDS;
use crate::prompt::{Prompt, FILLER, INTENSIFIERS, NEGATORS};
use crate::weave_choice::STRUCTURE_WORDS;

/// Everyday words a prompt uses that lie near a weaving term and are never
/// corrected.
pub const EVERYDAY: &[&str] = &[
    "sheet",
    "sheets",
    "shirt",
    "shirts",
    "skirt",
    "jacket",
    "blazer",
    "dress",
    "scarf",
    "towel",
    "towels",
    "curtain",
    "curtains",
    "napkin",
    "pants",
    "trousers",
    "coat",
    "coats",
    "suits",
    "blouse",
    "upholstery",
    "bedding",
    "quilt",
    "pillow",
    "throw",
    "lightly",
    "tightly",
    "slightly",
    "tablecloth",
    "runner",
    "rug",
    "bag",
    "tie",
    "vest",
    "apron",
    "sofa",
    "chair",
    "shawl",
    "wrap",
    "lining",
    "light",
    "bright",
    "print",
    "printed",
    "plains",
    "check",
    "tone",
    "two-tone",
    "pattern",
    "patterned",
    "weaving",
    "woven",
    "weave",
    "fabric",
    "fabrics",
    "cloth",
    "cloths",
    "textile",
    "material",
    "summer",
    "winter",
    "autumn",
    "spring",
    "classic",
    "modern",
    "soft",
    "warm",
    "cool",
    "cosy",
    "cozy",
    "smooth",
    "rough",
    "colour",
    "color",
    "colours",
    "colors",
    "stripe",
    "wide",
    "narrow",
    "thin",
    "small",
    "large",
    "big",
    "tiny",
    "overcheck",
    "ground",
];

/// Weaving terms a misspelling may be read as.
fn terms() -> Vec<&'static str> {
    let mut t: Vec<&'static str> = Vec::new();
    for (words, _) in STRUCTURE_WORDS {
        t.extend(words.iter());
    }
    for f in FABRICS {
        t.extend(f.words.iter());
    }
    for list in [
        crate::priors::FIBRE_WORDS,
        crate::albedo::PATTERN_WORDS,
        crate::priors::SHINY_WORDS,
        crate::priors::MATTE_WORDS,
        crate::priors::BRUSHED_WORDS,
        crate::priors::SHEER_WORDS,
        crate::priors::DENSE_WORDS,
        crate::priors::FINE_WORDS,
        crate::priors::COARSE_WORDS,
        crate::pipeline::HEATHER_WORDS,
        crate::pipeline::REAL_WORDS,
        NAMED_PATTERN_WORDS,
        &[
            "mercerized",
            "mercerised",
            "threadbare",
            "distressed",
            "harness",
            "shafts",
        ],
    ] {
        t.extend(list.iter());
    }
    t.retain(|w| w.len() >= 5);
    t.sort_unstable();
    t.dedup();
    t
}

/// Whether `w` is a word the generator reads or never corrects.
fn known(w: &str, terms: &[&str], vocab: &Vocabulary) -> bool {
    terms.contains(&w)
        || EVERYDAY.contains(&w)
        || FILLER.contains(&w)
        || NEGATORS.contains(&w)
        || INTENSIFIERS.contains(&w)
        || Modifier::from_word(w).is_some()
        || vocab.lookup(w).is_some()
}

/// Optimal string alignment distance between `a` and `b` (by chars).
pub fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}

/// Whether `a` and `b` differ by one transposition or by one doubled letter.
fn typo_of_short(a: &str, b: &str) -> bool {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a.len() == b.len() {
        let diff: Vec<usize> = (0..a.len()).filter(|&i| a[i] != b[i]).collect();
        return diff.len() == 2
            && diff[1] == diff[0] + 1
            && a[diff[0]] == b[diff[1]]
            && a[diff[1]] == b[diff[0]];
    }
    let (long, short) = if a.len() > b.len() {
        (&a, &b)
    } else {
        (&b, &a)
    };
    if long.len() != short.len() + 1 {
        return false;
    }
    // the extra letter doubles its neighbour
    (0..long.len()).any(|i| {
        let mut rest = long.clone();
        let c = rest.remove(i);
        rest == *short && ((i > 0 && long[i - 1] == c) || long.get(i + 1) == Some(&c))
    })
}

/// The weaving term `w` is a misspelling of, if exactly one is nearest
/// within the allowed distance (module table).
fn nearest_term(w: &str, terms: &[&'static str]) -> Option<&'static str> {
    let n = w.chars().count();
    let max = match n {
        0..=3 => return None,
        4..=6 => 1,
        7..=8 => 1,
        _ => 2,
    };
    let mut best: Option<(usize, &'static str)> = None;
    let mut tie = false;
    for &t in terms {
        let d = distance(w, t);
        let dropped = t.chars().count() == n + 1;
        let allowed = match n {
            // an undoubled letter: the term is one letter longer
            4 => dropped && typo_of_short(w, t),
            5..=6 => dropped || typo_of_short(w, t),
            _ => true,
        };
        if d == 0 || d > max || !allowed {
            continue;
        }
        match best {
            Some((bd, _)) if d > bd => {}
            Some((bd, _)) if d == bd => tie = true,
            _ => {
                best = Some((d, t));
                tie = false;
            }
        }
    }
    best.filter(|_| !tie).map(|(_, t)| t)
}

/// The correction of one word: a term, or two known words it runs together.
fn fix(w: &str, terms: &[&'static str], vocab: &Vocabulary) -> Option<Vec<String>> {
    if known(w, terms, vocab) || w.chars().any(|c| c.is_ascii_digit()) || !w.is_ascii() {
        return None;
    }
    for k in 3..w.len().saturating_sub(2) {
        let (a, b) = w.split_at(k);
        if terms.contains(&a) && (terms.contains(&b) || FILLER.contains(&b)) {
            return Some(vec![a.to_string(), b.to_string()]);
        }
    }
    nearest_term(w, terms).map(|t| vec![t.to_string()])
}

/// Corrects the misspelt weaving terms of `p` (before any word is used);
/// returns the notes, one per change.
pub fn correct(p: &mut Prompt) -> Vec<String> {
    let terms = terms();
    let vocab = Vocabulary::embedded();
    p.respell(|w| fix(w, &terms, &vocab))
        .into_iter()
        .map(|(was, now)| format!("spelling: `{was}` read as `{now}`"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(s: &str) -> (Vec<String>, Vec<String>) {
        let mut p = Prompt::new(s);
        let notes = correct(&mut p);
        (p.tokens.iter().map(|t| t.text.clone()).collect(), notes)
    }

    #[test]
    fn distances_by_hand() {
        assert_eq!(distance("herrinbone", "herringbone"), 1);
        assert_eq!(distance("corduory", "corduroy"), 1);
        assert_eq!(distance("ca", "abc"), 3);
        assert_eq!(distance("", "abc"), 3);
        assert!(typo_of_short("sattin", "satin") && typo_of_short("slik", "silk"));
        assert!(!typo_of_short("sheet", "sheer"));
    }

    #[test]
    fn misspellings_are_read_and_reported() {
        let (w, n) = read("Herrinbone tweed, houndstoth, sattin");
        assert_eq!(w, ["herringbone", "tweed", "houndstooth", "satin"]);
        assert_eq!(n[0], "spelling: `Herrinbone` read as `herringbone`");
        // a dropped letter, an undoubled letter (the forms of section
        // 2 of the knowledge file: hopsack, twill)
        let (w, n) = read("hopsak, twil 2/2");
        assert_eq!(w, ["hopsack", "twill", "2/2"]);
        assert_eq!(
            n,
            [
                "spelling: `hopsak` read as `hopsack`",
                "spelling: `twil` read as `twill`"
            ]
        );
        let (w, n) = read("white terrycloth");
        assert_eq!(w, ["white", "terry", "cloth"]);
        assert_eq!(n, ["spelling: `terrycloth` read as `terry cloth`"]);
    }

    #[test]
    fn known_and_everyday_words_stay() {
        for s in [
            "cotton sheet",
            "lightly brushed",
            "teal linen",
            "glen plaid",
            "wool silk",
            "plain weave",
            "crêpe",
        ] {
            let (_, n) = read(s);
            assert!(n.is_empty(), "{s}: {n:?}");
        }
    }
}
