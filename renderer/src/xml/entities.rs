//! A bound on what a document's `<!ENTITY>` declarations expand to, found
//! before the XML parser expands them.
//!
//! roxmltree expands internal entities (nesting at most 10 deep, at most
//! 255 references per entity), which still lets a 160 KB file ask for
//! gigabytes ("billion laughs": each level references the one below ten
//! times). Here the expanded size of every declared entity is computed from
//! the declarations alone (memoised, so linear in the declarations' size):
//! `len(e) = len(value) + Σ over references r in value (len(r) − len("&r;"))`.
//! The document's total is the text's size plus, for every `&name;` in it,
//! that entity's growth; over the `xml-expansion` limit
//! ([`crate::limits`], 64 MiB by default) the load stops before parsing.
//!
//! The count is conservative: references inside comments or the DTD itself
//! are counted too. Character references (`&#10;`) and the five predefined
//! entities grow nothing. A cycle of references is left to the parser,
//! which reports it (`EntityReferenceLoop`).

use std::collections::HashMap;

/// `Some((offset of the first <!ENTITY, expanded size))` when the
/// document's entities expand past `limit` bytes; `None` otherwise.
pub(crate) fn expansion(text: &str, limit: u64) -> Option<(usize, u64)> {
    let first = text.find("<!ENTITY")?;
    let total = expanded_size(text, limit);
    (total > limit).then_some((first, total))
}

/// The document's size with every entity reference expanded, or the first
/// partial sum above `stop_above`.
fn expanded_size(text: &str, stop_above: u64) -> u64 {
    let decls = declarations(text);
    let mut memo: HashMap<&str, u64> = HashMap::new();
    let mut total = text.len() as u64;
    for r in references(text) {
        let e = expanded(r, &decls, &mut memo, 0);
        total = total.saturating_sub(r.len() as u64 + 2).saturating_add(e);
        if total > stop_above {
            break;
        }
    }
    total
}

/// `name → replacement text` of every `<!ENTITY name "value">` (and the
/// parameter form `<!ENTITY % name "value">`); external entities are skipped.
fn declarations(text: &str) -> HashMap<&str, &str> {
    let mut out = HashMap::new();
    let mut rest = text;
    while let Some(i) = rest.find("<!ENTITY") {
        rest = &rest[i + "<!ENTITY".len()..];
        let mut s = rest.trim_start();
        if let Some(p) = s.strip_prefix('%') {
            s = p.trim_start();
        }
        let name_end = s
            .find(|c: char| c.is_whitespace() || c == '"' || c == '\'')
            .unwrap_or(s.len());
        let (name, after) = s.split_at(name_end);
        let after = after.trim_start();
        let Some(q) = after.chars().next().filter(|&c| c == '"' || c == '\'') else {
            continue;
        };
        let body = &after[1..];
        if let Some(end) = body.find(q) {
            out.entry(name).or_insert(&body[..end]);
        }
    }
    out
}

/// The names of the `&name;` and `%name;` references in `text`.
fn references(text: &str) -> impl Iterator<Item = &str> {
    text.match_indices(['&', '%']).filter_map(move |(i, _)| {
        let rest = &text[i + 1..];
        let end = rest.find(';')?;
        let name = &rest[..end];
        let ok = !name.is_empty()
            && !name.starts_with('#')
            && name
                .chars()
                .all(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ':'));
        ok.then_some(name)
    })
}

/// The expanded size in bytes of a reference to `name` (its own length plus
/// two for `&;` when it is not declared).
fn expanded<'t>(
    name: &'t str,
    decls: &HashMap<&'t str, &'t str>,
    memo: &mut HashMap<&'t str, u64>,
    depth: usize,
) -> u64 {
    if let Some(&n) = memo.get(name) {
        return n;
    }
    let Some(value) = decls.get(name) else {
        return name.len() as u64 + 2;
    };
    // A cycle (or absurd depth) is the parser's error to report.
    if depth > 64 {
        return value.len() as u64;
    }
    memo.insert(name, value.len() as u64);
    let mut n = value.len() as u64;
    for r in references(value) {
        let e = expanded(r, decls, memo, depth + 1);
        n = n.saturating_sub(r.len() as u64 + 2).saturating_add(e);
    }
    memo.insert(name, n);
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `levels` entities, each referencing the one below `fan` times; the
    /// body references the top one once. Expanded size: `3 · fanˡᵉᵛᵉˡˢ⁻¹` for
    /// the innermost "lol" plus the rest of the document.
    fn laughs(levels: usize, fan: usize) -> String {
        let mut s =
            String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE scene [\n<!ENTITY l0 \"lol\">\n");
        for i in 1..levels {
            let refs: String = (0..fan).map(|_| format!("&l{};", i - 1)).collect();
            s.push_str(&format!("<!ENTITY l{i} \"{refs}\">\n"));
        }
        s.push_str(&format!(
            "]>\n<scene version=\"3.0.0\"><!-- &l{}; --></scene>",
            levels - 1
        ));
        s
    }

    #[test]
    fn billion_laughs_is_measured_before_parsing() {
        // 9 levels of 10: 3e8 bytes from a 1 KB file.
        let bomb = laughs(9, 10);
        assert!(bomb.len() < 2000);
        let (_, size) = expansion(&bomb, 64 << 20).expect("over the limit");
        assert!(size > 64 << 20);
        // The exact size of a small one, by construction: l1 is 10 · "lol"
        // (30 bytes), l2 is 10 · l1 (300 bytes). Every reference is counted,
        // the declarations' own too: ten "&l0;" (4 bytes) become 3 bytes
        // each, ten "&l1;" become 30 each, and the body's "&l2;" 300.
        let small = laughs(3, 10);
        let want = small.len() as i64 + 10 * (3 - 4) + 10 * (30 - 4) + (300 - 4);
        assert_eq!(expanded_size(&small, u64::MAX) as i64, want);
        assert!(expansion(&small, 1 << 20).is_none());
        assert!(expansion(&small, want as u64 - 1).is_some());
    }

    #[test]
    fn cycles_and_plain_text_terminate() {
        let cyc = "<!DOCTYPE a [<!ENTITY a \"&b;\"><!ENTITY b \"&a;\">]><a>&a;</a>";
        assert!(expansion(cyc, 1 << 20).is_none());
        assert!(expansion("<scene a=\"&amp; &#10;\"/>", 0).is_none());
    }
}
