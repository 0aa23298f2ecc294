//! # fabric: weaving drafts, WIF files and the procedural yarn model
//!
//! This crate knows nothing about rendering; the `renderer` crate depends on it.
//! Generation (a prompt to a draft, yarn parameters, albedo and scene) is the
//! `fabric-generate` crate beside it (`fabric/generate/`), which depends on
//! this one; nothing here depends on it or on a network client.
//!
//! ## Conventions
//! - **Draft matrix** `M[p][e]`: `p` = pick (weft row) `0..P` in weaving order,
//!   `e` = end (warp column) `0..E` left to right, `true` = warp over weft on the
//!   face side (a rising-shed WIF drawdown). Drawn with pick 0 at the **bottom**,
//!   so a Z twill rises to the right (`docs/fabric-knowledge.md` section 1).
//!   WIF end 1 is `e = 0`, WIF pick 1 is `p = 0`; flips happen only when drawing.
//! - **Fabric coordinates** in cell units: `X = U·R_U·E`, `Y = V·R_V·P`; ends
//!   (warp) run along +Y, picks (weft) along +X (`docs/woven-model.md` section 1).
//! - Lengths are in cell units unless stated; yarn thickness and spacing in
//!   millimetres; angles in radians in code.
//! - Colours are linear RGB (`f32`); WIF tables (gamma-encoded sRGB) are
//!   converted on reading and writing.
//!
//! ## Modules
//! - [`draft`]: the [`Draft`] type; [`threads`]: per-thread yarn data.
//! - [`weaves`]: the weave library; [`spec`]: its compact text form
//!   (`twill 2/2 Z`).
//! - [`rules`]: weaving rules (interlacing, floats, balance, loomability).
//! - [`wif`]: reading and writing WIF 1.1 files.
//! - [`load_draft`]: a spec or a `.wif` path to a draft.
//! - [`woven`]: the procedural yarn model, [`WovenModel`]: a UV point to the
//!   normal, fibre tangent, height and yarn id of the microstructure under it.

pub mod color;
pub mod draft;
pub mod error;
pub mod load;
pub mod rules;
pub mod spec;
pub mod threads;
pub mod weaves;
pub mod wif;
pub mod woven;

pub use draft::Draft;
pub use error::{DraftError, FabricError, WifError};
pub use load::load_draft;
pub use threads::Threads;
pub use weaves::{Direction, Weave};
pub use woven::{LayerSample, System, WovenModel, YarnParams, YarnSample};
