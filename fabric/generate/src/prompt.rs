//! Prompt tokenising: words with their byte spans, so that what the
//! generator did not understand can be reported exactly where it was written.
//!
//! A token is a maximal run of letters, digits and the in-word characters
//! `/ - ' .` (so `3/1`, `8-harness`, `monk's` and `2.5` stay whole); trailing
//! dots and dashes are dropped. Text is compared lower-case. Every consumer
//! marks the tokens it used ([`Prompt::mark`]); [`Prompt::unused`] lists the
//! rest (minus filler words such as "a", "with", "fabric").
//!
//! ## Negation
//! `not`, `no`, `without`, `never` and `nor` govern the next word that is
//! not an intensifier (`not very shiny` governs `shiny`); a `non-` prefix
//! governs the rest of its word (`non-shiny`, read as `shiny`, negated).
//! A governed word is invisible to [`Prompt::find`], [`Prompt::take`],
//! [`Prompt::phrase`] and [`Prompt::has`]; the rules that know what its
//! negation means read it with [`Prompt::take_negated`]. Marking a governed
//! word marks its negator. A negator is never reported on its own: with
//! the word it governs when that is not understood (`without a border`,
//! one run from the negator to the word), dropped with it when it is, and
//! dropped when it governs nothing (`cotton, no`).

use std::ops::Range;

/// One word of the prompt.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Token {
    /// Lower-case text.
    pub text: String,
    /// Byte span in the original prompt.
    pub span: Range<usize>,
}

/// A part of the prompt that no rule used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unparsed {
    /// The words as written.
    pub text: String,
    /// Byte span in the prompt.
    pub span: Range<usize>,
}

/// The tokenised prompt with a "used" mark per token.
#[derive(Clone, Debug)]
pub struct Prompt {
    /// The prompt as given.
    pub text: String,
    /// Its tokens in order.
    pub tokens: Vec<Token>,
    used: Vec<bool>,
    /// For a governed token, the index of its negator (`None` for `non-`
    /// words, whose negator is inside the token).
    negated: Vec<Option<Option<usize>>>,
}

/// Words that negate the word they govern.
pub(crate) const NEGATORS: &[&str] = &["not", "no", "without", "never", "nor"];

/// Words skipped between a negator and the word it governs.
pub(crate) const INTENSIFIERS: &[&str] = &[
    "very",
    "too",
    "overly",
    "so",
    "at",
    "all",
    "any",
    "much",
    "a",
    "an",
    "the",
    "particularly",
    "especially",
    "really",
    "remotely",
];

/// Words that carry no meaning for the generator and are never reported.
pub(crate) const FILLER: &[&str] = &[
    "a", "an", "the", "and", "with", "of", "in", "on", "for", "fabric", "cloth", "material",
    "textile", "woven", "weave", "made", "from", "some", "very", "slightly", "bit", "little",
    "quite", "kind", "style", "like", "look", "looking", "type", "its", "it", "is", "to", "or",
    "that", "this", "&",
];

fn in_word(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '/' | '-' | '\'' | '.' | '\\' | '+')
}

impl Prompt {
    /// Tokenises `text`.
    pub fn new(text: &str) -> Self {
        let mut tokens = Vec::new();
        let mut start = None;
        for (i, c) in text
            .char_indices()
            .chain(std::iter::once((text.len(), ' ')))
        {
            match (start, in_word(c)) {
                (None, true) => start = Some(i),
                (Some(s), false) => {
                    let word = text[s..i].trim_end_matches(['.', '-', '\'']);
                    let word = word.trim_start_matches(['-', '\'', '.']);
                    if !word.is_empty() {
                        let off = s + text[s..i].find(word).unwrap_or(0);
                        tokens.push(Token {
                            text: word.to_lowercase(),
                            span: off..off + word.len(),
                        });
                    }
                    start = None;
                }
                _ => {}
            }
        }
        let mut p = Self {
            text: text.to_string(),
            used: vec![false; tokens.len()],
            negated: Vec::new(),
            tokens,
        };
        p.find_negations();
        p
    }

    /// Which tokens each negation governs (module docs).
    fn find_negations(&mut self) {
        let tokens = &mut self.tokens;
        let mut negated = vec![None; tokens.len()];
        for (i, t) in tokens.iter_mut().enumerate() {
            let written = self.text[t.span.clone()].to_lowercase();
            if written.len() > 4 && written.starts_with("non-") {
                if let Some(rest) = t.text.strip_prefix("non-") {
                    t.text = rest.to_string();
                }
                negated[i] = Some(None);
            }
        }
        for i in 0..tokens.len() {
            if !NEGATORS.contains(&tokens[i].text.as_str()) || negated[i].is_some() {
                continue;
            }
            let governed =
                (i + 1..tokens.len()).find(|&j| !INTENSIFIERS.contains(&tokens[j].text.as_str()));
            if let Some(j) = governed.filter(|&j| negated[j].is_none()) {
                negated[j] = Some(Some(i));
            }
        }
        self.negated = negated;
    }

    /// Replaces every token for which `fix` gives words: one word is a
    /// correction (the span stays), two split the token at the first
    /// word's length (`terrycloth` into `terry` `cloth`). Returns
    /// `(as written, read as)` per change. Called before any word is
    /// used; negations are found again afterwards.
    pub fn respell(&mut self, fix: impl Fn(&str) -> Option<Vec<String>>) -> Vec<(String, String)> {
        let mut changes = Vec::new();
        let mut out = Vec::with_capacity(self.tokens.len());
        for t in std::mem::take(&mut self.tokens) {
            let Some(words) = fix(&t.text).filter(|w| !w.is_empty() && w.len() <= 2) else {
                out.push(t);
                continue;
            };
            let written = self.text[t.span.clone()].to_string();
            changes.push((written.clone(), words.join(" ")));
            match words.as_slice() {
                [a, b] if a.len() < t.span.len() && written.is_char_boundary(a.len()) => {
                    let cut = t.span.start + a.len();
                    out.push(Token {
                        text: a.clone(),
                        span: t.span.start..cut,
                    });
                    out.push(Token {
                        text: b.clone(),
                        span: cut..t.span.end,
                    });
                }
                _ => out.push(Token {
                    text: words.join(" "),
                    span: t.span,
                }),
            }
        }
        self.tokens = out;
        self.used = vec![false; self.tokens.len()];
        self.find_negations();
        changes
    }

    /// Whether token `i` is governed by a negation.
    pub fn is_negated(&self, i: usize) -> bool {
        self.negated.get(i).is_some_and(|n| n.is_some())
    }

    /// The negation as written (`not shiny`, `non-shiny`) of a governed
    /// token `i`.
    pub fn negation_text(&self, i: usize) -> String {
        match self.negated.get(i) {
            Some(Some(Some(n))) => {
                format!("{} {}", self.word(*n), self.word(i))
            }
            _ => self.text[self.tokens[i].span.clone()].to_lowercase(),
        }
    }

    /// Whether a token not governed by a negation equals `word` (used or
    /// not).
    pub fn has(&self, word: &str) -> bool {
        (0..self.len()).any(|i| !self.is_negated(i) && self.word(i) == word)
    }

    /// Finds and marks the first unused governed token equal to one of
    /// `words`; returns the negation as written.
    pub fn take_negated(&mut self, words: &[&str]) -> Option<String> {
        let i = (0..self.len())
            .find(|&i| !self.used[i] && self.is_negated(i) && words.contains(&self.word(i)))?;
        self.mark(i..i + 1);
        Some(self.negation_text(i))
    }

    /// Number of tokens.
    pub fn len(&self) -> usize {
        self.tokens.len()
    }

    /// Whether the prompt has no words.
    pub fn is_empty(&self) -> bool {
        self.tokens.is_empty()
    }

    /// Lower-case text of token `i` (empty past the end).
    pub fn word(&self, i: usize) -> &str {
        self.tokens.get(i).map_or("", |t| t.text.as_str())
    }

    /// Whether token `i` was used already.
    pub fn is_used(&self, i: usize) -> bool {
        self.used.get(i).copied().unwrap_or(true)
    }

    /// Marks tokens `range` as understood, and the negators of the
    /// governed ones among them.
    pub fn mark(&mut self, range: Range<usize>) {
        for i in range {
            if let Some(u) = self.used.get_mut(i) {
                *u = true;
            }
            if let Some(Some(Some(n))) = self.negated.get(i) {
                self.used[*n] = true;
            }
        }
    }

    /// The unused tokens `i..i+n` joined by single spaces, if all exist and
    /// are unused.
    pub fn phrase(&self, i: usize, n: usize) -> Option<String> {
        if n == 0
            || i + n > self.tokens.len()
            || (i..i + n).any(|k| self.used[k] || self.is_negated(k))
        {
            return None;
        }
        Some(
            self.tokens[i..i + n]
                .iter()
                .map(|t| t.text.as_str())
                .collect::<Vec<_>>()
                .join(" "),
        )
    }

    /// Index of the first unused token equal to one of `words`.
    pub fn find(&self, words: &[&str]) -> Option<usize> {
        (0..self.len())
            .find(|&i| !self.used[i] && !self.is_negated(i) && words.contains(&self.word(i)))
    }

    /// Finds, marks and reports whether any of `words` occurs.
    pub fn take(&mut self, words: &[&str]) -> bool {
        match self.find(words) {
            Some(i) => {
                self.mark(i..i + 1);
                true
            }
            None => false,
        }
    }

    /// Runs of adjacent unused, non-filler tokens, as written in the prompt.
    pub fn unused(&self) -> Vec<Unparsed> {
        let mut out: Vec<Unparsed> = Vec::new();
        let mut last: Option<usize> = None;
        // the intensifiers between a negator and the word it governs
        let mut between = vec![false; self.len()];
        for (j, n) in self.negated.iter().enumerate() {
            if let Some(Some(n)) = n {
                between[n + 1..j].iter_mut().for_each(|b| *b = true);
            }
        }
        for (i, t) in self.tokens.iter().enumerate() {
            let negator = NEGATORS.contains(&t.text.as_str()) && !self.is_negated(i);
            if self.used[i] || FILLER.contains(&t.text.as_str()) || negator || between[i] {
                continue;
            }
            // a governed word is reported from its negator on
            let first = match self.negated.get(i) {
                Some(Some(Some(n))) => *n,
                _ => i,
            };
            match (last, out.last_mut()) {
                (Some(l), Some(u)) if l + 1 == first => {
                    u.span.end = t.span.end;
                    u.text = self.text[u.span.clone()].to_string();
                }
                _ => {
                    let span = self.tokens[first].span.start..t.span.end;
                    out.push(Unparsed {
                        text: self.text[span.clone()].to_string(),
                        span,
                    })
                }
            }
            last = Some(i);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_point_into_the_prompt() {
        let p = Prompt::new("Navy wool 3/1 twill, 8-harness; monk's belt.");
        let words: Vec<_> = p.tokens.iter().map(|t| t.text.as_str()).collect();
        assert_eq!(
            words,
            [
                "navy",
                "wool",
                "3/1",
                "twill",
                "8-harness",
                "monk's",
                "belt"
            ]
        );
        for t in &p.tokens {
            assert_eq!(p.text[t.span.clone()].to_lowercase(), t.text);
        }
    }

    #[test]
    fn unused_runs_are_merged_and_filler_dropped() {
        let mut p = Prompt::new("a zorbly glimmer fabric in red");
        p.mark(5..6);
        let u = p.unused();
        assert_eq!(u.len(), 1);
        assert_eq!(u[0].text, "zorbly glimmer");
        assert_eq!(u[0].span, 2..16);
    }

    #[test]
    fn a_negation_governs_the_next_word_past_intensifiers() {
        let mut p = Prompt::new("wool, not very fuzzy, non-shiny, no stripes");
        assert!(!p.take(&["fuzzy"]) && !p.take(&["shiny"]) && !p.has("stripes"));
        assert_eq!(p.take_negated(&["fuzzy"]).as_deref(), Some("not fuzzy"));
        assert_eq!(p.take_negated(&["shiny"]).as_deref(), Some("non-shiny"));
        assert!(p.take(&["wool"]));
        // `no` stays not understood with the word it governs
        let u: Vec<_> = p.unused().into_iter().map(|u| u.text).collect();
        assert_eq!(u, ["no stripes"]);
        // `not` itself was marked with `fuzzy`
        assert!(p.is_used(1));
    }

    #[test]
    fn a_negator_is_never_reported_alone() {
        let unused = |s: &str| -> Vec<String> {
            Prompt::new(s)
                .unused()
                .into_iter()
                .map(|u| u.text)
                .collect()
        };
        // with the word it governs, across the words between
        assert_eq!(unused("zorb without a border"), ["zorb without a border"]);
        assert_eq!(unused("not at all scratchy"), ["not at all scratchy"]);
        // a negator that governs nothing is dropped
        assert_eq!(unused("zorb, no"), ["zorb"]);
        // dropped with the word it governs when that is understood
        let mut p = Prompt::new("wool without a border");
        let i = (0..p.len()).find(|&i| p.word(i) == "border").unwrap();
        p.mark(i..i + 1);
        p.take(&["wool"]);
        assert!(p.unused().is_empty(), "{:?}", p.unused());
    }

    #[test]
    fn unicode_is_kept_whole() {
        let p = Prompt::new("crêpe de Chine");
        assert_eq!(p.word(0), "crêpe");
        assert_eq!(&p.text[p.tokens[0].span.clone()], "crêpe");
    }
}
