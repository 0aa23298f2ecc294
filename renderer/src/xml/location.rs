//! Where something was written in a scene file: file, line and column.

use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

/// A position in a scene file. Lines and columns start at 1 (columns count
/// characters, as roxmltree does); `Display` writes `path:line:col`, the form
/// editors and terminals turn into a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Location {
    /// The file, shared by every location in it.
    pub file: Arc<PathBuf>,
    /// 1-based line.
    pub line: u32,
    /// 1-based column.
    pub col: u32,
}

impl Location {
    /// A location in `file`.
    pub fn new(file: Arc<PathBuf>, line: u32, col: u32) -> Self {
        Self { file, line, col }
    }

    /// The start of `file` (1:1), for messages about a file as a whole.
    pub fn start_of(file: impl Into<PathBuf>) -> Self {
        Self {
            file: Arc::new(file.into()),
            line: 1,
            col: 1,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.col)
    }
}

/// Line and column of byte offsets in one text, found by walking forward
/// from the offset asked last. The parser asks in document order, so a
/// whole file costs one pass over its text (asking each offset from the
/// start, as `roxmltree::Document::text_pos_at` does, costs the file's size
/// per element: quadratic). Same convention as roxmltree: the line counts
/// `\n` bytes, the column counts characters after the last `\n`.
#[derive(Clone, Debug)]
pub(crate) struct Cursor {
    pos: usize,
    line: u32,
    col: u32,
}

impl Default for Cursor {
    fn default() -> Self {
        Self {
            pos: 0,
            line: 1,
            col: 1,
        }
    }
}

impl Cursor {
    /// The 1-based line and column of byte offset `pos` of `text` (clamped
    /// to the text; an offset inside a character counts from its start).
    pub(crate) fn at(&mut self, text: &str, pos: usize) -> (u32, u32) {
        let mut pos = pos.min(text.len());
        while !text.is_char_boundary(pos) {
            pos -= 1;
        }
        if pos < self.pos {
            *self = Self::default();
        }
        for c in text[self.pos..pos].chars() {
            if c == '\n' {
                self.line = self.line.saturating_add(1);
                self.col = 1;
            } else {
                self.col = self.col.saturating_add(1);
            }
        }
        self.pos = pos;
        (self.line, self.col)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cursor_agrees_with_roxmltree_in_any_order() {
        let text = "<a>\n  <bé x='1'/>\n\n<c/>é\n</a>";
        let doc = roxmltree::Document::parse(text).unwrap();
        let mut cur = Cursor::default();
        let mut offsets: Vec<usize> = (0..=text.len()).collect();
        // forward, then backward (a reset), then forward again
        offsets.extend((0..=text.len()).rev());
        offsets.extend(0..=text.len());
        for pos in offsets {
            if !text.is_char_boundary(pos) {
                continue;
            }
            let tp = doc.text_pos_at(pos);
            assert_eq!(cur.at(text, pos), (tp.row, tp.col), "offset {pos}");
        }
    }

    #[test]
    fn display_is_path_line_col() {
        let loc = Location::new(Arc::new(PathBuf::from("scenes/a.xml")), 12, 5);
        assert_eq!(loc.to_string(), "scenes/a.xml:12:5");
    }
}
