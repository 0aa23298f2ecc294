//! WIF (Weaving Information File) 1.1: reading, the drawdown, writing.
//!
//! Implemented from our restatement `docs/wif.md` of the "WIF 1.1
//! specification, April 20, 1997" (Ravi Nielsen, Maple Hill Software), which
//! is cited, not copied. Files: [`lexer`] (the INI dialect), [`read`] (typed
//! sections, defaults, colours, thickness), [`drawdown`] (the interlacement),
//! [`write`](mod@write) (a draft back to WIF).
//!
//! ## Reading policy (real files are messy)
//! Reading succeeds for every file in `fabric/data/wif`, with warnings
//! ([`WifWarning`]) for what is inconsistent but recoverable:
//! - CONTENTS listing absent sections, or missing present ones (only warned);
//! - `Rising Shed` absent (rising shed assumed, `docs/wif.md` section 5);
//! - shafts above `Shafts` (the shaft count is extended to the largest used:
//!   `docs/wif.md` section 4 says drop them, but `SOURCES.md` requires the
//!   `fw-two-color-liftplan-b` file, which threads shaft 18 on a 4-shaft
//!   loom, to give its twin's drawdown, which only keeping them does);
//! - treadles above `Treadles` (the tie-up is extended with empty treadles:
//!   `bad-too-many-treadles-in-treadling`);
//! - colour indices outside the palette or a missing colour table (the thread
//!   falls back to the `[WARP]`/`[WEFT]` default colour, then to light warp /
//!   dark weft: `warn-*`, `bad-warp-color-too-big`,
//!   `bad-missing-color-table-warp`);
//! - duplicate keys (last wins), 0-based sections (shifted), lines without `=`.
//!
//! A malformed value (a non-number where a number belongs, a bad boolean) is
//! an error naming section, key and line ([`WifError::BadValue`]).
//!
//! The drawdown ([`Wif::drawdown`]) fails when the file has no weaving order:
//! `bad-missing-liftplan` (threading only: no liftplan, no treadling; if
//! CONTENTS promised a LIFTPLAN the error says so), `bad-missing-tieup` (treadling without tie-up) and
//! `bad-missing-treadling` (tie-up without treadling or liftplan). These are
//! the "really broken" files: they load, but a draft cannot be made from them,
//! and the error names the section, the key and the line.
//!
//! ## Limits
//! A WIF file is small text that may declare a huge draft. Before anything
//! is allocated: shaft and treadle numbers at most [`read::MAX_SHAFTS`],
//! thread counts and keys at most [`read::MAX_THREADS`]; the drawdown at
//! most `draft-cells` cells (ends × picks, default 2²⁴ = 4096², raised with
//! `fabricgen --limit draft-cells=N`, see [`crate::limits`]); the file must
//! be a regular file within the `file-bytes` limit.
//!
//! ## Drawdown choices
//! - Ends = the largest of `[WARP] Threads` and every warp data key; extra
//!   unthreaded ends are **kept** (always down), so indices never shift. The
//!   same for picks.
//! - LIFTPLAN wins over TREADLING + TIEUP when both exist; they are
//!   cross-checked and a disagreement is warned.
//! - Sinking shed: the listed shafts go down, `up = thr ∩ ({1..S} \ lift)`.
//! - Layout: a file whose private section declares a picture layout that is
//!   the mirror of ours (`End Numbering=ltr` with pick 1 at the top, or `rtl`
//!   with the tie-up at the bottom) has its ends reversed, so Z stays Z
//!   ([`layout`]).

pub mod drawdown;
pub mod layout;
pub mod lexer;
pub mod read;
pub mod write;

pub use read::{read_bytes, read_file, read_str, Wif};
pub use write::{write, write_file};

use crate::error::WifError;
use crate::Draft;
use std::fmt;
use std::path::Path;

/// Reads a WIF file and computes its drawdown (warnings are dropped; use
/// [`read_file`] and [`Wif::drawdown`] to see them).
pub fn read_draft(path: &Path) -> Result<Draft, WifError> {
    read_file(path)?.drawdown()
}

/// A recoverable problem in a WIF file, with its location.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WifWarning {
    /// Normalised section name.
    pub section: String,
    /// Normalised key, or empty.
    pub key: String,
    /// 1-based line (0 when the thing warned about is absent).
    pub line: usize,
    /// What is wrong and what the reader did.
    pub message: String,
}

impl WifWarning {
    /// A warning at `section`/`key`/`line`.
    pub fn new(section: &str, key: &str, line: usize, message: impl Into<String>) -> Self {
        Self {
            section: section.to_string(),
            key: key.to_string(),
            line,
            message: message.into(),
        }
    }
}

impl fmt::Display for WifWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "[{}] line {}: {}", self.section, self.line, self.message)
        } else {
            write!(
                f,
                "[{}] {}= line {}: {}",
                self.section, self.key, self.line, self.message
            )
        }
    }
}

/// The WIF test corpus in the repository, `fabric/data/wif` (43 real files;
/// their sources, licences and the facts the tests check are in its
/// `SOURCES.md`).
#[cfg(test)]
pub(crate) fn test_data_dir() -> std::path::PathBuf {
    concat!(env!("CARGO_MANIFEST_DIR"), "/data/wif").into()
}
