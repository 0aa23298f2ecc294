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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_is_path_line_col() {
        let loc = Location::new(Arc::new(PathBuf::from("scenes/a.xml")), 12, 5);
        assert_eq!(loc.to_string(), "scenes/a.xml:12:5");
    }
}
