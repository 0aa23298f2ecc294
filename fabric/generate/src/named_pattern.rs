//! Named yarn-dyed patterns (glen check, windowpane, buffalo check, madras,
//! pinstripe, chalk stripe, seersucker, flecks): the words that name them.
//!
//! Each is woven from coloured threads, so it is written as a colour order
//! of the draft's warp and weft (`docs/fabric-knowledge.md` sections 2 and
//! 3).

/// Words that name a yarn-dyed pattern of this module.
pub const NAMED_PATTERN_WORDS: &[&str] = &[
    "glen",
    "prince",
    "windowpane",
    "buffalo",
    "madras",
    "pinstripe",
    "chalk",
    "seersucker",
    "donegal",
    "fleck",
    "flecks",
    "nep",
    "neps",
    "nepped",
    "overcheck",
];
