//! Sensors. Camera space (Mitsuba 3.9.1, verified): the camera looks along
//! **+z**, **+y is image-up** and **+x is image-left**; film position
//! `(px, py)` ∈ `[0,W]×[0,H]` has row 0 at the top.

pub mod orthographic;
pub mod perspective;
pub mod thinlens;

pub use orthographic::Orthographic;
pub use perspective::Perspective;
pub use thinlens::ThinLens;

use crate::geometry::Ray;
use glam::Vec2;

/// The closed set of sensors.
#[derive(Clone, Debug)]
pub enum Camera {
    /// Pinhole perspective camera.
    Perspective(Perspective),
    /// Perspective camera with a thin lens (depth of field).
    ThinLens(ThinLens),
    /// Parallel projection.
    Orthographic(Orthographic),
}

impl Camera {
    /// Whether [`generate_ray`](Self::generate_ray) uses its `lens` sample
    /// (Mitsuba's `needs_aperture_sample`): only then does the render loop
    /// draw one, so the integrator sees the same sampler dimensions as in
    /// Mitsuba.
    #[inline]
    pub fn needs_lens_sample(&self) -> bool {
        matches!(self, Camera::ThinLens(_))
    }

    /// The primary ray through full-film pixel position `film` (pixels);
    /// `lens` is a uniform 2-D sample for cameras with an aperture.
    #[inline]
    pub fn generate_ray(&self, film: Vec2, lens: Vec2) -> Ray {
        match self {
            Camera::Perspective(p) => p.generate_ray(film),
            Camera::ThinLens(t) => t.generate_ray(film, lens),
            Camera::Orthographic(o) => o.generate_ray(film),
        }
    }
}
