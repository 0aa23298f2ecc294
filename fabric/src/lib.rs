//! # fabric: weaving drafts, WIF files, the procedural yarn model, generation
//!
//! This crate knows nothing about rendering; the `renderer` crate depends on it.
//!
//! ## Conventions
//! - **Draft matrix** `M[p][e]`: `p` = pick (weft row) `0..P` in weaving order,
//!   `e` = end (warp column) `0..E` left to right, `true` = warp over weft on the
//!   face side (a rising-shed WIF drawdown). Drawn with pick 0 at the **bottom**,
//!   so a Z twill rises to the right (`spec/fabric-knowledge.md` section 1).
//! - **Fabric coordinates** in cell units: `X = U·R_U·E`, `Y = V·R_V·P`; ends
//!   (warp) run along +Y, picks (weft) along +X (`spec/woven-model.md` section 1).
//! - Lengths are in cell units unless stated; angles in radians in code.

pub mod draft;

pub use draft::Draft;
pub mod woven;

pub use woven::{LayerSample, System, WovenModel, YarnParams, YarnSample};
