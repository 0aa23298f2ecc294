//! Error types of the `fabric` crate.
//!
//! Each variant carries its location, as `STYLE.md` asks: a byte span for the
//! compact weave text form, section, key and line for WIF files.

use std::ops::Range;
use std::path::PathBuf;

/// An error in the compact weave text form (`twill 2/2 Z`, `satin 8/3`, ...)
/// or in a weave's parameters.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message} (at bytes {}..{} of the weave spec)", span.start, span.end)]
pub struct DraftError {
    /// Byte range of the offending text in the spec (`0..len` when the whole
    /// spec is at fault).
    pub span: Range<usize>,
    /// What is wrong, and why when a rule is broken (e.g. an invalid satin move).
    pub message: String,
}

impl DraftError {
    /// An error at `span` with `message`.
    pub fn new(span: Range<usize>, message: impl Into<String>) -> Self {
        Self {
            span,
            message: message.into(),
        }
    }
}

/// An error reading a WIF file or computing its drawdown.
///
/// Lines are 1-based; `section` is the normalised (upper-case) section name and
/// `key` the normalised (lower-case) key, or empty where a whole section is
/// concerned.
#[derive(Debug, thiserror::Error)]
pub enum WifError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
    /// The text has no `[WIF]` section header, so it is not a WIF file.
    #[error("not a WIF file: no [WIF] section header")]
    NotWif,
    /// A value could not be read as the type its key requires.
    #[error("[{section}] {key}= at line {line}: {message}")]
    BadValue {
        /// Section holding the key.
        section: String,
        /// The key.
        key: String,
        /// 1-based line number.
        line: usize,
        /// What was expected and what was found.
        message: String,
    },
    /// A section the drawdown needs is missing.
    #[error("[{section}] (line {line}) needs a [{missing}] section, which the file lacks")]
    MissingSection {
        /// The section that needs the other one (e.g. `TREADLING`).
        section: String,
        /// The missing section (e.g. `TIEUP`).
        missing: String,
        /// Line of the needing section's header (0 when it is absent too).
        line: usize,
    },
    /// The file has neither a liftplan nor a treadling with tie-up, so no
    /// weaving order and no drawdown.
    #[error("no weaving order: the file has no [LIFTPLAN] and no [TREADLING] with [TIEUP] (threading at line {line})")]
    NoWeavingOrder {
        /// Line of the `[THREADING]` header (0 when absent).
        line: usize,
    },
    /// The draft has no ends or no picks.
    #[error("[{section}] {key}= at line {line}: the draft would be empty")]
    Empty {
        /// `WARP` or `WEFT`.
        section: String,
        /// `threads`.
        key: String,
        /// Line of the key, or of the section header, 0 when absent.
        line: usize,
    },
}

/// Any error of the crate's high-level entry points such as
/// [`crate::load_draft`].
#[derive(Debug, thiserror::Error)]
pub enum FabricError {
    /// The weave spec did not parse.
    #[error("weave spec {spec:?}")]
    Spec {
        /// The spec text.
        spec: String,
        /// The parse error, with its byte span.
        #[source]
        source: DraftError,
    },
    /// The WIF file did not load or has no drawdown.
    #[error("WIF file {}", path.display())]
    Wif {
        /// The file.
        path: PathBuf,
        /// The WIF error, with section, key and line.
        #[source]
        source: WifError,
    },
}
