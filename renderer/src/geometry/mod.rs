//! Rays, surface interactions and the shapes the scene is made of.
//!
//! All shapes are stored in world space. Meshes are triangle lists with
//! optional per-vertex normals and UVs; spheres, disks and cylinders are analytic, as in
//! Mitsuba 3 (`docs/mitsuba-scene-format.md` section 6).

pub mod bsplinecurve;
pub mod cylinder;
pub mod disk;
pub mod interaction;
pub mod linearcurve;
pub mod mesh;
pub mod primitives;
pub mod ray;
pub mod shape;
pub mod sphere;

pub use interaction::SurfaceInteraction;
pub use mesh::TriangleMesh;
pub use ray::Ray;
pub use shape::{PositionSample, Shape};
