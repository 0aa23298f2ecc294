//! # renderer: a physically based CPU path tracer that reads Mitsuba 3 scenes
//!
//! A scene file is parsed by [`xml`] into a tree, instantiated by [`loader`]
//! into a [`scene::Scene`] (shapes in world space, one BVH in [`accel`],
//! materials, emitters, sensor, integrator) and rendered by [`render`] into a
//! linear RGB [`image::Image`].
//!
//! ## Conventions
//! - World space is right-handed; units are the scene's. Angles in scene
//!   files are degrees, radians in code.
//! - Cameras look along their local +z, +y is image-up, +x is image-**left**
//!   (Mitsuba 3; `docs/mitsuba-scene-format.md` §3). Image row 0 is the top.
//! - Shading frames have `z` = shading normal, `x` = normalised `dp_du`
//!   projected onto the tangent plane, `y = z × x` ([`math::Frame`]).
//! - BSDFs work in that local frame: `wo` points to the viewer (Mitsuba's
//!   `si.wi`), `wi` to the light, both away from the surface; `eval` returns
//!   `f·|cos θi|` ([`bsdf`]).
//! - Colours are linear Rec. 709 RGB, `f32` ([`math::Rgb`]); 8-bit textures
//!   are sRGB-decoded on load, PNG output is sRGB-encoded.
//! - Radiance in W/(m² sr), intensity in W/sr.
//! - Results are deterministic for a seed: each pixel owns a sampler stream.

pub mod accel;
pub mod bsdf;
pub mod camera;
pub mod compare;
pub mod emitter;
pub mod error;
pub mod film;
pub mod geometry;
pub mod identity;
pub mod image;
pub mod integrator;
pub use fabric::limits;
pub mod loader;
pub mod math;
pub mod medium;
pub mod merge;
pub mod meshio;
pub mod phase;
pub mod render;
pub mod render_file;
pub mod sampler;
pub mod scene;
pub mod texture;
pub mod xml;
