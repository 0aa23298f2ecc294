//! # renderer: a physically based CPU path tracer that reads Mitsuba 3 scenes

pub mod accel;
pub mod bsdf;
pub mod geometry;
pub mod math;
pub mod camera;
pub mod compare;
pub mod film;
pub mod image;
pub mod sampler;
pub mod emitter;
pub mod integrator;
pub mod material;
pub mod scene;
pub mod texture;
pub mod render;
pub mod meshio;
