//! Numbers and hand words of the prompt that refine a weave
//! (`docs/fabric-knowledge.md` sections 2 and 8):
//!
//! | written | read as | field |
//! |---|---|---|
//! | `3/1`, `2/1/1/2`, `2x2` | twill runs (warp first), basket size | [`Numbers::runs`] |
//! | `8-harness`, `5-shaft`, `6-end`, `4-leaf`, `8 shafts` | shafts / satin ends / herringbone stripe | [`Numbers::harness`] |
//! | `move 3`, `m 3`, `m=3` | satin move | [`Numbers::moves`] |
//! | `z`, `/`, `right-hand`, `right hand`; `s`, `\`, `left-hand` | twill direction | [`Numbers::dir`] |
//! | `warp-faced`, `weft-faced` | the face | [`Numbers::warp_faced`] |
//! | `4,2,4,2`, `4, 4, 4, 4` (integers joined by commas) | overshot block lengths | [`Numbers::list`] |
//! | a lone `1`..`16` | rib float, basket size, overshot blocks | [`Numbers::bare`] |
//!
//! Numbers have at most 4 digits; every word read is marked used.

use crate::prompt::Prompt;
use fabric::weaves::Direction;

/// Numbers written in the prompt.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Numbers {
    /// `a/b[/c/d]` runs or `axb`.
    pub runs: Option<Vec<usize>>,
    /// `N-harness`, `N-shaft`, `N-end`, `N shafts`...
    pub harness: Option<usize>,
    /// `move m`.
    pub moves: Option<usize>,
    /// Twill direction.
    pub dir: Option<Direction>,
    /// `warp-faced` (true) or `weft-faced` (false).
    pub warp_faced: Option<bool>,
    /// Two or more integers joined by commas (`overshot 4,4,4,4`).
    pub list: Option<Vec<usize>>,
    /// A bare integer in 1..=16 (`warp rib 3`).
    pub bare: Option<usize>,
}

/// Suffixes of `N-harness` and its kin, written as one word.
const HARNESS_SUFFIXES: &[&str] = &[
    "-harness", "-shaft", "-end", "-ends", "-leaf", "harness", "shaft",
];

/// Words after a separate number `N` that make it a harness count.
const HARNESS_WORDS: &[&str] = &["harness", "shaft", "shafts", "end", "ends", "leaf"];

fn parse_int(s: &str) -> Option<usize> {
    if s.is_empty() || s.len() > 4 || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

impl Numbers {
    /// Reads every unused word of `p` that is a number or a hand word,
    /// marking it used.
    pub fn read(p: &mut Prompt) -> Self {
        let mut n = Self::default();
        let mut i = 0;
        while i < p.len() {
            i = if p.is_used(i) { i + 1 } else { n.read_at(p, i) };
        }
        n
    }

    /// Reads the words starting at token `i` (unused); returns the next
    /// token to read.
    fn read_at(&mut self, p: &mut Prompt, i: usize) -> usize {
        let w = p.word(i).to_string();
        // a/b[/c/d] runs, or axb basket
        let parts: Vec<&str> = w.split(['/', 'x']).collect();
        if parts.len() >= 2 && parts.iter().all(|s| parse_int(s).is_some()) {
            self.runs = Some(parts.iter().filter_map(|s| parse_int(s)).collect());
            p.mark(i..i + 1);
            return i + 1;
        }
        if let Some(first) = parse_int(&w) {
            // integers joined by commas (the tokeniser splits at commas)
            let mut list = vec![first];
            let mut j = i;
            while let Some(k) = parse_int(p.word(j + 1)).filter(|_| !p.is_used(j + 1)) {
                let gap = &p.text[p.tokens[j].span.end..p.tokens[j + 1].span.start];
                if gap.trim() != "," {
                    break;
                }
                list.push(k);
                j += 1;
            }
            if list.len() >= 2 {
                self.list = Some(list);
                p.mark(i..j + 1);
                return j + 1;
            }
        }
        if let Some(num) = HARNESS_SUFFIXES
            .iter()
            .find_map(|s| w.strip_suffix(s).and_then(parse_int))
        {
            self.harness = Some(num);
            p.mark(i..i + 1);
            return i + 1;
        }
        if let Some(num) = parse_int(&w) {
            if HARNESS_WORDS.contains(&p.word(i + 1)) {
                self.harness = Some(num);
                p.mark(i..i + 2);
                return i + 2;
            }
        }
        if w == "move" || w == "m" {
            if let Some(num) = parse_int(p.word(i + 1)) {
                self.moves = Some(num);
                p.mark(i..i + 2);
                return i + 2;
            }
        }
        if let Some(num) = parse_int(&w).filter(|n| (1..=16).contains(n)) {
            self.bare = Some(num);
            p.mark(i..i + 1);
            return i + 1;
        }
        if let Some(num) = w.strip_prefix("m=").and_then(parse_int) {
            self.moves = Some(num);
            p.mark(i..i + 1);
        }
        self.read_hand(p, i, &w);
        i + 1
    }

    /// Twill direction and face words at token `i`.
    fn read_hand(&mut self, p: &mut Prompt, i: usize, w: &str) {
        match w {
            "z" | "right-hand" | "righthand" | "/" => {
                self.dir = Some(Direction::Z);
                p.mark(i..i + 1);
            }
            "s" | "left-hand" | "lefthand" | "\\" => {
                self.dir = Some(Direction::S);
                p.mark(i..i + 1);
            }
            "warp-faced" => {
                self.warp_faced = Some(true);
                p.mark(i..i + 1);
            }
            "weft-faced" => {
                self.warp_faced = Some(false);
                p.mark(i..i + 1);
            }
            "right" | "left" if p.word(i + 1) == "hand" => {
                self.dir = Some(if w == "right" {
                    Direction::Z
                } else {
                    Direction::S
                });
                p.mark(i..i + 2);
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(s: &str) -> (Numbers, Vec<String>) {
        let mut p = Prompt::new(s);
        let n = Numbers::read(&mut p);
        (n, p.unused().into_iter().map(|u| u.text).collect())
    }

    #[test]
    fn each_form_of_the_table() {
        let (n, rest) = read("2/1/1/2 twill, 8 shafts, move 3, left hand, weft-faced");
        assert_eq!(n.runs, Some(vec![2, 1, 1, 2]));
        assert_eq!(n.harness, Some(8));
        assert_eq!(n.moves, Some(3));
        assert_eq!(n.dir, Some(Direction::S));
        assert_eq!(n.warp_faced, Some(false));
        assert_eq!(rest, ["twill"]);
        let (n, _) = read("5-shaft m=2 Z warp rib 3");
        assert_eq!(
            (n.harness, n.moves, n.dir, n.bare),
            (Some(5), Some(2), Some(Direction::Z), Some(3))
        );
        let (n, rest) = read("4x4 basket 17 12345");
        assert_eq!((n.runs, n.bare), (Some(vec![4, 4]), None));
        assert_eq!(
            rest,
            ["basket 17 12345"],
            "17 is not a bare number, 12345 too long"
        );
        let (n, rest) = read("overshot 4,4,4,4 coverlet, 8 shafts, rib 3");
        assert_eq!(n.list, Some(vec![4, 4, 4, 4]));
        assert_eq!((n.bare, n.harness), (Some(3), Some(8)));
        assert_eq!(rest, ["overshot", "coverlet", "rib"]);
        let (n, _) = read("blocks 6, 2,2 ,6");
        assert_eq!(n.list, Some(vec![6, 2, 2, 6]));
        // a comma between words is not a list
        let (n, _) = read("3, twill, 4");
        assert_eq!((n.list, n.bare), (None, Some(4)));
    }
}
