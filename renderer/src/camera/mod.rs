//! Sensors. Camera space (Mitsuba 3.9.1, verified): the camera looks along
//! **+z**, **+y is image-up** and **+x is image-left**; film position
//! `(px, py)` ∈ `[0,W]×[0,H]` has row 0 at the top.

pub mod perspective;

pub use perspective::Perspective;

use crate::geometry::Ray;
use glam::Vec2;

/// The closed set of sensors.
#[derive(Clone, Debug)]
pub enum Camera {
    /// Pinhole perspective camera.
    Perspective(Perspective),
}

impl Camera {
    /// The primary ray through full-film pixel position `film` (pixels);
    /// `lens` is a uniform 2-D sample for cameras with an aperture.
    #[inline]
    pub fn generate_ray(&self, film: Vec2, _lens: Vec2) -> Ray {
        match self {
            Camera::Perspective(p) => p.generate_ray(film),
        }
    }
}
