//! A small XML writer for the scene files: an element tree written with
//! four spaces of indentation per level, in which every attribute value and
//! every comment is escaped, so no prompt, colour name or path can break
//! the file.
//!
//! - Attribute values: `&`, `<`, `>`, `"`, `'` become `&amp;`, `&lt;`,
//!   `&gt;`, `&quot;`, `&apos;`; tab, line feed and carriage return become
//!   `&#9;`, `&#10;`, `&#13;` (a parser reads them back as written instead
//!   of normalising them to spaces). A character XML 1.0 cannot hold at all
//!   (the other C0 controls, U+FFFE, U+FFFF: the `Char` production of XML
//!   1.0, section 2.2) is written as U+FFFD; [`representable`] tells whether
//!   a string needs that.
//! - Comments: a `-` that would follow another `-` gets a space before it,
//!   so the comment holds no `--` (section 2.5); characters XML cannot hold
//!   become U+FFFD.
//! - Element and attribute names come from the program, never from input.
//!
//! Layout: an element without children is `<name a="v"/>`; one with
//! children opens on its line, has each child on its own line one level
//! deeper and closes on its own line, unless it is [`Element::inline`]: then
//! it and its children are one line (`<sampler type="independent"><integer
//! name="sample_count" value="$spp"/></sampler>`). [`Element::blank`]
//! writes an empty line between children.
//!
//! ```
//! use fabric_generate::xml::{Document, Element};
//! let doc = Document::new(
//!     Element::new("scene")
//!         .attr("version", "3.0.0")
//!         .child(Element::new("string").attr("name", "filename").attr("value", "a&b.obj")),
//! )
//! .comment("made -- by hand");
//! assert_eq!(
//!     doc.to_string(),
//!     "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!-- made - - by hand -->\n\
//!      <scene version=\"3.0.0\">\n    <string name=\"filename\" value=\"a&amp;b.obj\"/>\n</scene>\n"
//! );
//! ```

use std::fmt::{self, Display, Write as _};

/// Whether XML 1.0 can hold `c` (its `Char` production).
pub fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' | '\u{10000}'..)
}

/// Whether every character of `s` can be written as it is (none becomes
/// U+FFFD).
pub fn representable(s: &str) -> bool {
    s.chars().all(is_xml_char)
}

/// `s` as attribute-value text (rules in the module docs).
pub fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if is_xml_char(c) => out.push(c),
            _ => out.push(char::REPLACEMENT_CHARACTER),
        }
    }
    out
}

/// `s` as comment text: no `--`, only characters XML can hold.
pub fn escape_comment(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c == '-' && out.ends_with('-') {
            out.push(' ');
        }
        out.push(if is_xml_char(c) {
            c
        } else {
            char::REPLACEMENT_CHARACTER
        });
    }
    out
}

/// A child of an element.
#[derive(Clone, Debug, PartialEq)]
enum Node {
    Element(Element),
    /// An empty line.
    Blank,
}

/// An element: name, attributes in order, children.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    name: &'static str,
    attrs: Vec<(&'static str, String)>,
    children: Vec<Node>,
    inline: bool,
}

impl Element {
    /// An element without attributes or children.
    pub fn new(name: &'static str) -> Self {
        debug_assert!(is_name(name), "`{name}` is not an XML name");
        Self {
            name,
            attrs: Vec::new(),
            children: Vec::new(),
            inline: false,
        }
    }

    /// Adds the attribute `name="value"` (`value` escaped when written).
    pub fn attr(mut self, name: &'static str, value: impl Display) -> Self {
        debug_assert!(is_name(name), "`{name}` is not an XML name");
        self.attrs.push((name, value.to_string()));
        self
    }

    /// Adds a child.
    pub fn child(mut self, child: Element) -> Self {
        self.push(child);
        self
    }

    /// Adds a child in place.
    pub fn push(&mut self, child: Element) {
        self.children.push(Node::Element(child));
    }

    /// Adds an empty line before the next child.
    pub fn blank(mut self) -> Self {
        self.children.push(Node::Blank);
        self
    }

    /// Writes this element and its children on one line.
    pub fn inline(mut self) -> Self {
        self.inline = true;
        self
    }

    /// Writes the element at `depth` levels of indentation, ending the line
    /// unless `in_line` (inside an inline parent).
    fn write(&self, out: &mut String, depth: usize, in_line: bool) {
        if !in_line {
            out.push_str(&"    ".repeat(depth));
        }
        out.push('<');
        out.push_str(self.name);
        for (k, v) in &self.attrs {
            // writing to a String cannot fail
            let _ = write!(out, " {k}=\"{}\"", escape_attr(v));
        }
        if self.children.is_empty() {
            out.push_str("/>");
        } else {
            out.push('>');
            let inline = in_line || self.inline;
            if !inline {
                out.push('\n');
            }
            for c in &self.children {
                match c {
                    Node::Element(e) => e.write(out, depth + 1, inline),
                    Node::Blank if !inline => out.push('\n'),
                    Node::Blank => {}
                }
            }
            if !inline {
                out.push_str(&"    ".repeat(depth));
            }
            out.push_str("</");
            out.push_str(self.name);
            out.push('>');
        }
        if !in_line {
            out.push('\n');
        }
    }
}

/// Whether `s` is a plain XML name (ASCII letters, digits, `_`, `-`, `.`,
/// not starting with a digit, `-` or `.`): the names this program writes.
fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// A whole file: the XML declaration, an optional comment, the root.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    comment: Option<String>,
    root: Element,
}

impl Document {
    /// A document of `root`.
    pub fn new(root: Element) -> Self {
        Self {
            comment: None,
            root,
        }
    }

    /// Sets the comment before the root (escaped when written).
    pub fn comment(mut self, text: impl Into<String>) -> Self {
        self.comment = Some(text.into());
        self
    }
}

impl Display for Document {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut out = String::from("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
        if let Some(c) = &self.comment {
            out.push_str("<!-- ");
            out.push_str(&escape_comment(c));
            out.push_str(" -->\n");
        }
        self.root.write(&mut out, 0, false);
        f.write_str(&out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Strings a prompt, a colour name or a path could hold.
    const HOSTILE: &[&str] = &[
        "plain",
        "<scene>",
        "a & b",
        "\"quoted\" and 'single'",
        "]]> <![CDATA[ x ]]>",
        "&amp; &#0; &lt;",
        "--> <!-- -",
        "tab\there\nnew line\r\nend",
        "\u{1}\u{8}\u{b}\u{c}\u{1f}\u{7f}",
        "\u{fffe}\u{ffff}\u{fffd}",
        "crêpe de Chine ✓ 𝄞",
        "",
    ];

    /// What a parser should read back: the string with the characters XML
    /// cannot hold replaced.
    fn readable(s: &str) -> String {
        s.chars()
            .map(|c| if is_xml_char(c) { c } else { '\u{fffd}' })
            .collect()
    }

    #[test]
    fn hostile_attribute_values_round_trip_through_a_parser() {
        let mut root = Element::new("scene");
        for s in HOSTILE {
            root.push(Element::new("string").attr("name", "x").attr("value", s));
        }
        let text = Document::new(root).comment("test").to_string();
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let values: Vec<&str> = doc
            .root_element()
            .children()
            .filter(|n| n.is_element())
            .map(|n| n.attribute("value").unwrap())
            .collect();
        let want: Vec<String> = HOSTILE.iter().map(|s| readable(s)).collect();
        assert_eq!(values, want);
        assert!(!representable("\u{1}") && representable("tab\t✓"));
    }

    #[test]
    fn hostile_comments_stay_one_comment() {
        for s in HOSTILE
            .iter()
            .chain(&["-", "--", "---", "a--b", "end-", "- -"])
        {
            let text = Document::new(Element::new("scene")).comment(*s).to_string();
            let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{s:?}: {e}"));
            let comments: Vec<&str> = doc
                .root()
                .children()
                .filter(|n| n.is_comment())
                .filter_map(|n| n.text())
                .collect();
            assert_eq!(comments.len(), 1, "{s:?}");
            let c = comments[0];
            assert!(!c.contains("--"), "{s:?}: {c:?}");
            // only spaces were added: the text without them is the input's
            // (line ends aside, which every parser normalises)
            let squeeze = |t: &str| {
                t.chars()
                    .filter(|c| !matches!(c, ' ' | '\r' | '\n'))
                    .collect::<String>()
            };
            assert_eq!(squeeze(c), squeeze(&readable(s)), "{s:?}");
            assert_eq!(doc.root_element().tag_name().name(), "scene");
        }
    }

    #[test]
    fn random_strings_never_break_the_file() {
        // a deterministic stream of characters from every range, markup
        // characters weighted up
        let mut state = 0x2545_f491_u32;
        let mut next = || {
            state = fabric::woven::noise::pcg(state);
            state
        };
        for _ in 0..300 {
            let len = next() % 24;
            let s: String = (0..len)
                .map(|_| match next() % 4 {
                    0 => ['<', '>', '&', '"', '\'', '-', '\n', '\u{0}'][next() as usize % 8],
                    1 => char::from_u32(next() % 0x80).unwrap_or('?'),
                    _ => char::from_u32(next() % 0x11_0000).unwrap_or('\u{fffd}'),
                })
                .collect();
            let root = Element::new("scene").child(Element::new("string").attr("value", &s));
            let text = Document::new(root).comment(&s).to_string();
            let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{s:?}: {e}"));
            let v = doc
                .root_element()
                .first_element_child()
                .unwrap()
                .attribute("value");
            assert_eq!(v, Some(readable(&s).as_str()), "{s:?}");
        }
    }

    #[test]
    fn layout_of_nested_inline_and_blank() {
        let doc = Document::new(
            Element::new("a")
                .child(Element::new("b").attr("k", "1"))
                .blank()
                .child(
                    Element::new("c")
                        .child(Element::new("d").inline().child(Element::new("e")))
                        .child(Element::new("f")),
                ),
        );
        let want = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n\
                    <a>\n    <b k=\"1\"/>\n\n    <c>\n        <d><e/></d>\n        <f/>\n    </c>\n</a>\n";
        assert_eq!(doc.to_string(), want);
    }
}
