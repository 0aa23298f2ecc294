//! Prompt tokenising: words with their byte spans, so that what the
//! generator did not understand can be reported exactly where it was written.
//!
//! A token is a maximal run of letters, digits and the in-word characters
//! `/ - ' .` (so `3/1`, `8-harness`, `monk's` and `2.5` stay whole); trailing
//! dots and dashes are dropped. Text is compared lower-case. Every consumer
//! marks the tokens it used ([`Prompt::mark`]); [`Prompt::unused`] lists the
//! rest (minus filler words such as "a", "with", "fabric").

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
}

/// Words that carry no meaning for the generator and are never reported.
const FILLER: &[&str] = &[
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
        let used = vec![false; tokens.len()];
        Self {
            text: text.to_string(),
            tokens,
            used,
        }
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

    /// Marks tokens `range` as understood.
    pub fn mark(&mut self, range: Range<usize>) {
        for i in range {
            if let Some(u) = self.used.get_mut(i) {
                *u = true;
            }
        }
    }

    /// The unused tokens `i..i+n` joined by single spaces, if all exist and
    /// are unused.
    pub fn phrase(&self, i: usize, n: usize) -> Option<String> {
        if n == 0 || i + n > self.tokens.len() || (i..i + n).any(|k| self.used[k]) {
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
        (0..self.len()).find(|&i| !self.used[i] && words.contains(&self.word(i)))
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
        for (i, t) in self.tokens.iter().enumerate() {
            if self.used[i] || FILLER.contains(&t.text.as_str()) {
                continue;
            }
            match (last, out.last_mut()) {
                (Some(l), Some(u)) if l + 1 == i => {
                    u.span.end = t.span.end;
                    u.text = self.text[u.span.clone()].to_string();
                }
                _ => out.push(Unparsed {
                    text: self.text[t.span.clone()].to_string(),
                    span: t.span.clone(),
                }),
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
    fn unicode_is_kept_whole() {
        let p = Prompt::new("crêpe de Chine");
        assert_eq!(p.word(0), "crêpe");
        assert_eq!(&p.text[p.tokens[0].span.clone()], "crêpe");
    }
}
