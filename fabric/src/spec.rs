//! The compact text form of a weave: `twill 2/2 Z`, `satin 8/3`,
//! `herringbone 2/2 period 8`.
//!
//! Grammar: a weave name (case-insensitive; words may be joined by blanks or
//! `-`, apostrophes are ignored, so `Monk's-Belt` = `monks belt`) followed by
//! its parameters, separated by blanks. Omitted parameters take the defaults
//! below. [`Weave`]'s `Display` prints the canonical form, which parses back
//! to the same weave and so the same draft.
//!
//! | name (aliases) | parameters | default | example |
//! |---|---|---|---|
//! | `plain` (`tabby`) | none | | `plain` |
//! | `basket` | block size a | 2 | `basket 3` |
//! | `hopsack` | block size a | 2 | `hopsack 2` |
//! | `oxford` | none | | `oxford` |
//! | `warp rib`, `weft rib` | float k | 2 | `warp rib 3` |
//! | `twill` | runs `a/b[/c/d..]`, `Z` or `S` | `2/2 Z` | `twill 3/1 S` |
//! | `broken twill` | runs summing to 4 | `2/2` | `broken twill 3/1` |
//! | `herringbone` | runs, `period k` (ends per stripe) | `2/2`, period 2n | `herringbone 2/2 period 8` |
//! | `point twill` (`pointed twill`, `chevron`) | runs | `2/2` | `point twill 3/1` |
//! | `diamond` (`diamond twill`) | runs | `2/2` | `diamond 2/2` |
//! | `birdseye` (`birds eye`), `goose-eye` | none | | `goose-eye` |
//! | `satin`, `sateen` | `n/m` or `n` (smallest valid move) | `8/3`, `5/2` | `satin 8/3` |
//! | `damask` | `n/m` or `n`: the satin of figure and ground | `8/3` | `damask 5/2` |
//! | `waffle` (`honeycomb`) | shafts h | 4 | `waffle 5` |
//! | `huck` (`huckaback`) | none | | `huck` |
//! | `houndstooth` | colour block k (`puppytooth` = 2) | 4 | `houndstooth 4` |
//! | `monks belt` | block pairs k | 3 | `monks belt 3` |
//! | `overshot` | block lengths `a,b,c,d` or one length for all | 4 | `overshot 4,6,4,2` |
//!
//! Errors carry the byte span of the offending text ([`DraftError`]).

use crate::error::DraftError;
use crate::weaves::{satin, Direction, Weave};
use crate::Draft;
use std::ops::Range;

#[derive(Clone, Debug)]
struct Token<'a> {
    text: &'a str,
    span: Range<usize>,
}

fn tokenize(s: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in s.char_indices().chain(std::iter::once((s.len(), ' '))) {
        let sep = c.is_whitespace() || c == '-';
        match (start, sep) {
            (None, false) => start = Some(i),
            (Some(b), true) => {
                out.push(Token {
                    text: &s[b..i],
                    span: b..i,
                });
                start = None;
            }
            _ => {}
        }
    }
    out
}

fn norm(t: &str) -> String {
    t.chars()
        .filter(|c| *c != '\'' && *c != '\u{2019}')
        .flat_map(char::to_lowercase)
        .collect()
}

/// Name aliases as normalised words, and the weave kind they select.
const NAMES: &[(&[&str], &str)] = &[
    (&["plain"], "plain"),
    (&["tabby"], "plain"),
    (&["basket"], "basket"),
    (&["hopsack"], "hopsack"),
    (&["oxford"], "oxford"),
    (&["warp", "rib"], "warp rib"),
    (&["weft", "rib"], "weft rib"),
    (&["broken", "twill"], "broken twill"),
    (&["point", "twill"], "point twill"),
    (&["pointed", "twill"], "point twill"),
    (&["chevron"], "point twill"),
    (&["diamond", "twill"], "diamond"),
    (&["diamond"], "diamond"),
    (&["twill"], "twill"),
    (&["herringbone"], "herringbone"),
    (&["birdseye"], "birdseye"),
    (&["birds", "eye"], "birdseye"),
    (&["goose", "eye"], "goose-eye"),
    (&["gooseeye"], "goose-eye"),
    (&["satin"], "satin"),
    (&["sateen"], "sateen"),
    (&["damask"], "damask"),
    (&["waffle"], "waffle"),
    (&["honeycomb"], "waffle"),
    (&["huck"], "huck"),
    (&["huckaback"], "huck"),
    (&["houndstooth"], "houndstooth"),
    (&["puppytooth"], "puppytooth"),
    (&["monks", "belt"], "monks belt"),
    (&["overshot"], "overshot"),
];

struct Params<'a> {
    toks: Vec<Token<'a>>,
    pos: usize,
    end: usize,
}

impl<'a> Params<'a> {
    fn peek(&self) -> Option<&Token<'a>> {
        self.toks.get(self.pos)
    }

    fn next(&mut self) -> Option<Token<'a>> {
        let t = self.toks.get(self.pos).cloned();
        self.pos += 1;
        t
    }

    fn int_at(t: &Token<'_>, what: &str) -> Result<usize, DraftError> {
        t.text.parse::<usize>().map_err(|_| {
            DraftError::new(
                t.span.clone(),
                format!("expected {what} (a whole number), found `{}`", t.text),
            )
        })
    }

    fn opt_int(&mut self, what: &str, default: usize) -> Result<usize, DraftError> {
        match self.peek() {
            Some(t) if t.text.chars().all(|c| c.is_ascii_digit()) => {
                let t = self.next().expect("peeked");
                Self::int_at(&t, what)
            }
            _ => Ok(default),
        }
    }

    /// Optional `a/b/..` runs.
    fn opt_runs(&mut self, default: &[usize]) -> Result<(Vec<usize>, Range<usize>), DraftError> {
        match self.peek() {
            Some(t) if t.text.starts_with(|c: char| c.is_ascii_digit()) => {
                let t = self.next().expect("peeked");
                let mut runs = Vec::new();
                let mut off = t.span.start;
                for part in t.text.split('/') {
                    let span = off..off + part.len();
                    off += part.len() + 1;
                    runs.push(Self::int_at(&Token { text: part, span }, "a twill run")?);
                }
                Ok((runs, t.span))
            }
            _ => Ok((default.to_vec(), self.end..self.end)),
        }
    }

    fn finish(&self) -> Result<(), DraftError> {
        match self.toks.get(self.pos) {
            Some(t) => Err(DraftError::new(
                t.span.start..self.end,
                format!("unexpected `{}` after the weave's parameters", t.text),
            )),
            None => Ok(()),
        }
    }
}

/// Parses the compact text form into a [`Weave`] (parameters checked for
/// syntax; [`Weave::draft`] checks their meaning).
pub fn parse_weave(text: &str) -> Result<Weave, DraftError> {
    parse(text).map(|(w, _)| w)
}

/// The weave and the byte span of its parameters (the whole text when there
/// are none).
fn parse(text: &str) -> Result<(Weave, Range<usize>), DraftError> {
    let toks = tokenize(text);
    let Some(first) = toks.first().cloned() else {
        return Err(DraftError::new(0..text.len(), "empty weave spec"));
    };
    let words: Vec<String> = toks.iter().map(|t| norm(t.text)).collect();
    let Some((len, kind)) = NAMES
        .iter()
        .filter(|(w, _)| words.len() >= w.len() && w.iter().zip(&words).all(|(a, b)| a == b))
        .map(|(w, k)| (w.len(), *k))
        .max_by_key(|(l, _)| *l)
    else {
        return Err(DraftError::new(
            first.span.clone(),
            format!(
                "unknown weave `{}`; known: plain, basket, hopsack, oxford, warp rib, weft rib, twill, broken twill, herringbone, point twill, diamond, birdseye, goose-eye, satin, sateen, waffle, huck, houndstooth, monks belt, overshot",
                first.text
            ),
        ));
    };
    let params = match toks.get(len) {
        Some(t) => t.span.start..text.trim_end().len(),
        None => 0..text.len(),
    };
    let mut p = Params {
        toks,
        pos: len,
        end: text.len(),
    };
    let weave = match kind {
        "plain" => Weave::Plain,
        "oxford" => Weave::Oxford,
        "birdseye" => Weave::Birdseye,
        "goose-eye" => Weave::GooseEye,
        "huck" => Weave::Huck,
        "basket" => Weave::Basket(p.opt_int("the block size", 2)?),
        "hopsack" => Weave::Hopsack(p.opt_int("the block size", 2)?),
        "warp rib" => Weave::WarpRib(p.opt_int("the float length", 2)?),
        "weft rib" => Weave::WeftRib(p.opt_int("the float length", 2)?),
        "waffle" => Weave::Waffle(p.opt_int("the number of shafts", 4)?),
        "houndstooth" => Weave::Houndstooth(p.opt_int("the colour block size", 4)?),
        "puppytooth" => Weave::Houndstooth(2),
        "monks belt" => Weave::MonksBelt(p.opt_int("the block size", 3)?),
        "twill" => {
            let (runs, _) = p.opt_runs(&[2, 2])?;
            let dir = match p.peek().map(|t| norm(t.text)) {
                Some(d) if d == "z" => Some(Direction::Z),
                Some(d) if d == "s" => Some(Direction::S),
                _ => None,
            };
            if dir.is_some() {
                p.next();
            }
            Weave::Twill {
                runs,
                dir: dir.unwrap_or(Direction::Z),
            }
        }
        "broken twill" => Weave::BrokenTwill {
            runs: p.opt_runs(&[2, 2])?.0,
        },
        "point twill" => Weave::PointTwill {
            runs: p.opt_runs(&[2, 2])?.0,
        },
        "diamond" => Weave::Diamond {
            runs: p.opt_runs(&[2, 2])?.0,
        },
        "herringbone" => {
            let (runs, _) = p.opt_runs(&[2, 2])?;
            let mut period = runs
                .iter()
                .fold(0usize, |a, &b| a.saturating_add(b))
                .saturating_mul(2);
            if p.peek().is_some_and(|t| norm(t.text) == "period") {
                let kw = p.next().expect("peeked");
                let t = p.next().ok_or_else(|| {
                    DraftError::new(kw.span.clone(), "`period` needs a number of ends")
                })?;
                period = Params::int_at(&t, "the period in ends")?;
            }
            Weave::Herringbone { runs, period }
        }
        "satin" | "sateen" | "damask" => {
            let warp_faced = kind != "sateen";
            let default: &[usize] = if warp_faced { &[8, 3] } else { &[5, 2] };
            let (nm, span) = p.opt_runs(default)?;
            let (n, m) = match nm.as_slice() {
                [n, m] => (*n, *m),
                [n] => {
                    let m = satin::default_move(*n).ok_or_else(|| {
                        DraftError::new(
                            span.clone(),
                            satin::invalid_move_reason(*n, 2)
                                .unwrap_or_else(|| format!("no valid move on {n} ends")),
                        )
                    })?;
                    (*n, m)
                }
                _ => {
                    return Err(DraftError::new(
                        span,
                        "a satin takes `n/m` (ends / move) or `n`",
                    ))
                }
            };
            if kind == "damask" {
                Weave::Damask { n, m }
            } else {
                Weave::Satin { n, m, warp_faced }
            }
        }
        "overshot" => match p.next() {
            None => Weave::Overshot([4; 4]),
            Some(t) => {
                let mut v = Vec::new();
                let mut off = t.span.start;
                for part in t.text.split(',') {
                    let span = off..off + part.len();
                    off += part.len() + 1;
                    v.push(Params::int_at(
                        &Token { text: part, span },
                        "a block length",
                    )?);
                }
                match v.as_slice() {
                    [l] => Weave::Overshot([*l; 4]),
                    [a, b, c, d] => Weave::Overshot([*a, *b, *c, *d]),
                    _ => {
                        return Err(DraftError::new(
                            t.span,
                            "overshot takes one block length or four, `a,b,c,d`",
                        ))
                    }
                }
            }
        },
        _ => {
            return Err(DraftError::new(
                first.span.clone(),
                "internal: unhandled weave name",
            ))
        }
    };
    p.finish()?;
    Ok((weave, params))
}

impl Draft {
    /// Parses the compact text form (see [`crate::spec`]) and builds the
    /// repeat. Errors name the byte span: the offending token for syntax, the
    /// parameters (or the whole spec) for invalid values such as a satin move.
    pub fn parse_spec(text: &str) -> Result<Draft, DraftError> {
        let (weave, params) = parse(text)?;
        weave.draft().map_err(|m| DraftError::new(params, m))
    }

    /// The canonical compact text form, where the draft came from a weave
    /// constructor or [`Draft::parse_spec`]; `None` for drafts read from files.
    pub fn to_spec(&self) -> Option<&str> {
        self.spec.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_issue_examples() {
        let d = Draft::parse_spec("twill 2/2 Z").unwrap();
        assert_eq!(d.to_spec(), Some("twill 2/2 Z"));
        assert_eq!((d.width, d.height), (4, 4));
        assert_eq!(
            Draft::parse_spec("satin 8/3").unwrap().to_spec(),
            Some("satin 8/3")
        );
        let h = Draft::parse_spec("herringbone 2/2 period 8").unwrap();
        assert_eq!((h.width, h.height), (16, 4));
    }

    #[test]
    fn aliases_and_case() {
        let a = parse_weave("Monk's-Belt 2").unwrap();
        assert_eq!(a, Weave::MonksBelt(2));
        assert_eq!(parse_weave("  GOOSE eye ").unwrap(), Weave::GooseEye);
        assert_eq!(
            parse_weave("twill 3/1 s").unwrap(),
            Weave::Twill {
                runs: vec![3, 1],
                dir: Direction::S
            }
        );
        assert_eq!(parse_weave("twill").unwrap().to_string(), "twill 2/2 Z");
        assert_eq!(parse_weave("satin 5").unwrap().to_string(), "satin 5/2");
        assert_eq!(parse_weave("puppytooth").unwrap(), Weave::Houndstooth(2));
        assert_eq!(parse_weave("overshot 4").unwrap(), Weave::Overshot([4; 4]));
    }

    /// Every weave in the library: parse, print, parse again gives the same
    /// weave and the same draft.
    #[test]
    fn parse_print_round_trips() {
        let specs = [
            "plain",
            "basket 3",
            "hopsack",
            "oxford",
            "warp rib 3",
            "weft rib 2",
            "twill 2/2 Z",
            "twill 3/1 S",
            "twill 2/1/1/2 Z",
            "twill 1/3 s",
            "broken twill 2/2",
            "broken twill 3/1",
            "herringbone 2/2 period 8",
            "herringbone 3/1 period 6",
            "point twill 2/2",
            "pointed twill 3/2",
            "diamond 2/2",
            "diamond twill 2/1/1/2",
            "birdseye",
            "goose-eye",
            "satin 8/3",
            "satin 5/3",
            "sateen 5/2",
            "sateen 7",
            "satin",
            "damask 8/3",
            "damask 5",
            "waffle 4",
            "honeycomb 5",
            "huck",
            "houndstooth 4",
            "puppytooth",
            "monks belt 3",
            "overshot 4,6,4,2",
            "tabby",
        ];
        for s in specs {
            let w = parse_weave(s).unwrap_or_else(|e| panic!("{s}: {e}"));
            let d = Draft::parse_spec(s).unwrap_or_else(|e| panic!("{s}: {e}"));
            let canon = d.to_spec().unwrap().to_string();
            assert_eq!(parse_weave(&canon).unwrap(), w, "{s} -> {canon}");
            assert_eq!(Draft::parse_spec(&canon).unwrap(), d, "{s} -> {canon}");
            assert_eq!(canon, w.to_string());
        }
    }

    #[test]
    fn errors_carry_spans() {
        let e = Draft::parse_spec("twil 2/2").unwrap_err();
        assert_eq!(e.span, 0..4);
        let e = Draft::parse_spec("twill 2/x Z").unwrap_err();
        assert_eq!(e.span, 8..9);
        let e = Draft::parse_spec("twill 2/2 Q").unwrap_err();
        assert_eq!(e.span, 10..11);
        let e = Draft::parse_spec("satin 8/2").unwrap_err();
        assert_eq!(e.span, 6..9);
        assert!(e.message.contains("factor 2"), "{}", e.message);
        let e = Draft::parse_spec("satin 6").unwrap_err();
        assert_eq!(e.span, 6..7);
        let e = Draft::parse_spec("herringbone 2/2 period").unwrap_err();
        assert_eq!(e.span, 16..22);
        let e = Draft::parse_spec("").unwrap_err();
        assert_eq!(e.span, 0..0);
        assert_eq!(Draft::parse_spec("warp rib 0").unwrap_err().span, 9..10);
        assert_eq!(Draft::parse_spec("broken twill").map(|d| d.width), Ok(4));
        assert!(Draft::parse_spec("basket 0").is_err());
        assert!(Draft::parse_spec("basket 100000").is_err());
        assert!(Draft::parse_spec("twill 18446744073709551615/1").is_err());
        assert!(
            Draft::parse_spec("herringbone 18446744073709551615/18446744073709551615").is_err()
        );
        assert!(
            Draft::parse_spec("overshot 18446744073709551614,18446744073709551614,2,2").is_err()
        );
        assert!(Draft::parse_spec("houndstooth 18446744073709551615").is_err());
        assert!(Draft::parse_spec("twill 99999999999999999999999/1").is_err());
        assert!(Draft::parse_spec("twill 2 Z")
            .unwrap_err()
            .message
            .contains("pairs"));
        assert!(Draft::parse_spec("broken twill 3/2").is_err());
        assert!(Draft::parse_spec("waffle 2").is_err());
        assert!(Draft::parse_spec("overshot 4,4").is_err());
    }
}
