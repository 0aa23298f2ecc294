//! The lexical layer of WIF: an INI dialect (`docs/wif.md` section 1).
//!
//! - Decoding: a UTF-8 BOM is dropped; valid UTF-8 is kept; otherwise every
//!   byte is read as Latin-1 (never fails).
//! - Lines end in CRLF, LF or CR. Lines are numbered from 1.
//! - Everything before the first `[WIF]` header (case-insensitive) is skipped;
//!   without one the text is not WIF.
//! - Section names are normalised to upper case with single spaces, keys to
//!   lower case with single spaces (`Rising  SHED` -> `rising shed`).
//! - Lines whose first non-blank character is `;` are comments; `key = value`
//!   is split at the first `=` and both sides trimmed; a line without `=` is
//!   skipped with a warning.
//! - `[PRIVATE ...]` sections are kept as raw lines and not interpreted.
//! - A section header seen twice merges into the first (with a warning).
//!
//! Values are kept raw; typed getters live in `read.rs` (which cuts numeric
//! values at `;` but never text values).

use super::WifWarning;
use crate::error::WifError;
use std::borrow::Cow;

/// One `key=value` line.
#[derive(Clone, Debug)]
pub struct Entry<'a> {
    /// Normalised key (borrowed from the text when already normal).
    pub key: Cow<'a, str>,
    /// Raw value, blanks trimmed.
    pub value: &'a str,
    /// 1-based line number.
    pub line: usize,
}

/// One section with its entries in file order.
#[derive(Clone, Debug)]
pub struct Section<'a> {
    /// Normalised name (`COLOR TABLE`).
    pub name: String,
    /// Line of the header.
    pub line: usize,
    /// Key lines (for private sections: every line, key = whole line).
    pub entries: Vec<Entry<'a>>,
}

/// Decodes WIF bytes: UTF-8 (BOM dropped) or, failing that, Latin-1.
pub fn decode(bytes: &[u8]) -> Cow<'_, str> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    match std::str::from_utf8(bytes) {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(bytes.iter().map(|&b| b as char).collect()),
    }
}

/// Upper/lower-cases and collapses runs of blanks to one space; borrows when
/// `s` is already in that form.
fn normalise(s: &str, upper: bool) -> Cow<'_, str> {
    let plain = |c: char| {
        if upper {
            !c.is_lowercase()
        } else {
            !c.is_uppercase()
        }
    };
    let simple = !s.starts_with(' ') && !s.ends_with(' ') && !s.contains("  ");
    if simple
        && s.chars()
            .all(|c| plain(c) && (c == ' ' || !c.is_whitespace()))
    {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len());
    for w in s.split_whitespace() {
        if !out.is_empty() {
            out.push(' ');
        }
        if upper {
            out.extend(w.chars().flat_map(char::to_uppercase));
        } else {
            out.extend(w.chars().flat_map(char::to_lowercase));
        }
    }
    Cow::Owned(out)
}

/// Splits text into lines on CRLF, LF or CR.
fn lines(text: &str) -> impl Iterator<Item = &str> {
    let mut rest = text;
    std::iter::from_fn(move || {
        if rest.is_empty() {
            return None;
        }
        match rest.find(['\r', '\n']) {
            Some(i) => {
                let line = &rest[..i];
                let skip = if rest[i..].starts_with("\r\n") { 2 } else { 1 };
                rest = &rest[i + skip..];
                Some(line)
            }
            None => {
                let line = rest;
                rest = "";
                Some(line)
            }
        }
    })
}

/// Splits decoded text into sections; warnings go to `warnings`.
pub fn sections<'a>(
    text: &'a str,
    warnings: &mut Vec<WifWarning>,
) -> Result<Vec<Section<'a>>, WifError> {
    let mut out: Vec<Section<'a>> = Vec::new();
    let mut current: Option<usize> = None;
    let mut private = false;
    let mut seen_wif = false;
    for (i, raw) in lines(text).enumerate() {
        let line = i + 1;
        let t = raw.trim();
        if let Some(inner) = t.strip_prefix('[') {
            let name = normalise(inner.find(']').map_or(inner, |j| &inner[..j]), true).into_owned();
            if !seen_wif {
                if name != "WIF" {
                    continue;
                }
                seen_wif = true;
            }
            private = name.starts_with("PRIVATE");
            if let Some(k) = out.iter().position(|s| s.name == name) {
                warnings.push(WifWarning::new(
                    &name,
                    "",
                    line,
                    "section appears twice; merged into the first",
                ));
                current = Some(k);
            } else {
                out.push(Section {
                    name,
                    line,
                    entries: Vec::new(),
                });
                current = Some(out.len() - 1);
            }
            continue;
        }
        let Some(k) = current else { continue };
        if t.is_empty() || (!private && t.starts_with(';')) {
            continue;
        }
        let sec = &mut out[k];
        if private {
            sec.entries.push(Entry {
                key: Cow::Borrowed(""),
                value: raw,
                line,
            });
            continue;
        }
        match t.split_once('=') {
            Some((key, value)) => sec.entries.push(Entry {
                key: normalise(key.trim(), false),
                value: value.trim(),
                line,
            }),
            None => warnings.push(WifWarning::new(
                &sec.name,
                "",
                line,
                format!("line without `=` ignored: {t:?}"),
            )),
        }
    }
    if !seen_wif {
        return Err(WifError::NotWif);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dialect() {
        let text = "junk\r\n[wif]\r\nVersion = 1.1\r\n; comment\r\n[ Color  Table ]\rnoequals\r1=1,2,3\n\n[PRIVATE x Y]\n[not a header\n;kept\n[WIF]\nSource Program=a=b\n";
        let mut w = Vec::new();
        let s = sections(text, &mut w).unwrap();
        assert_eq!(s.len(), 4);
        assert_eq!((s[0].name.as_str(), s[0].line), ("WIF", 2));
        assert_eq!(s[0].entries[0].key, "version");
        assert_eq!(s[0].entries[0].value, "1.1");
        assert_eq!(s[0].entries[1].key, "source program");
        assert_eq!(s[0].entries[1].value, "a=b");
        assert_eq!(s[0].entries[1].line, 13);
        assert_eq!(s[1].name, "COLOR TABLE");
        assert_eq!(s[1].entries[0].line, 7);
        // private content never begins with `[`, so `[not a header` is one
        assert_eq!(s[2].name, "PRIVATE X Y");
        assert!(s[2].entries.is_empty());
        assert_eq!(s[3].name, "NOT A HEADER");
        assert_eq!(w.len(), 2, "{w:?}"); // no `=`, duplicate [WIF]
        assert!(matches!(
            sections("[CONTENTS]\n", &mut w),
            Err(WifError::NotWif)
        ));
    }

    #[test]
    fn decoding_never_fails() {
        assert_eq!(decode(b"\xEF\xBB\xBF[WIF]"), "[WIF]");
        assert_eq!(decode(b"caf\xe9"), "caf\u{e9}");
        assert_eq!(decode("caf\u{e9}".as_bytes()), "caf\u{e9}");
    }
}
