//! Errors raised while building a [`WovenModel`](super::WovenModel).
//!
//! Building validates everything a user supplies (parameters, the draft), so
//! the per-point query never fails and never panics.

use super::System;

/// Why a woven model could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WovenError {
    /// A parameter is NaN, infinite or out of its range. `name` is the full
    /// parameter path, e.g. `warp.u_max`.
    #[error("parameter `{name}` = {value} is invalid: {reason}")]
    InvalidParameter {
        /// Parameter path, `warp.width`, `flyaway.density`, `repeats_u`, ...
        name: &'static str,
        /// The offending value (as f64 so integers fit too).
        value: f64,
        /// The allowed range or rule.
        reason: &'static str,
    },
    /// The draft has no cells.
    #[error("the draft is empty")]
    EmptyDraft,
    /// The draft's cell vector does not match `width * height`.
    #[error("the draft has {cells} cells, expected {width} x {height}")]
    MalformedDraft {
        /// Number of ends.
        width: usize,
        /// Number of picks.
        height: usize,
        /// Length of `cells`.
        cells: usize,
    },
    /// A yarn never interlaces: it floats over (or under) the whole repeat
    /// (`docs/woven-model.md` section 2.1, `fabric-knowledge.md` section 4 rules 2-3).
    #[error("{system} {index} never interlaces: it floats along the whole repeat on the {side}")]
    EndlessFloat {
        /// Warp or weft.
        system: System,
        /// End index (warp) or pick index (weft) within the repeat.
        index: usize,
        /// `"face"` or `"back"`.
        side: &'static str,
    },
    /// A per-yarn list ([`YarnParams::yarn_u_max`](super::YarnParams::yarn_u_max))
    /// does not repeat evenly across the draft repeat.
    #[error("the per-yarn u_max list of the {system}s has {len} entries, which does not divide the draft's {yarns} {system}s (the list repeats across the repeat)")]
    YarnListLength {
        /// Warp or weft.
        system: System,
        /// Entries given.
        len: usize,
        /// Ends (warp) or picks (weft) of the draft repeat.
        yarns: usize,
    },
}
