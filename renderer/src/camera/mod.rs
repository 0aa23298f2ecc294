//! Sensors. Camera space (Mitsuba 3.9.1, verified): the camera looks along
//! **+z**, **+y is image-up** and **+x is image-left**; film position
//! `(px, py)` ∈ `[0,W]×[0,H]` has row 0 at the top.

pub mod orthographic;
pub mod perspective;
pub mod thinlens;

pub use orthographic::Orthographic;
pub use perspective::Perspective;
pub use thinlens::ThinLens;

use crate::error::SceneError;
use crate::geometry::Ray;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};

/// A float parameter that must be positive.
pub(crate) fn positive(p: &Props, name: &str, default: f32) -> Result<f32, SceneError> {
    let v = p.float(name, default)?;
    if !(v > 0.0) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a positive number",
        ));
    }
    Ok(v)
}

/// `near_clip` (0.01) and `far_clip` (10000): positive, `far > near`.
pub(crate) fn clip_planes(p: &Props) -> Result<(f32, f32), SceneError> {
    let near = positive(p, "near_clip", 0.01)?;
    let far = positive(p, "far_clip", 10000.0)?;
    if far <= near {
        return Err(SceneError::invalid(
            p.loc_of("far_clip"),
            "far_clip must be larger than near_clip",
        ));
    }
    Ok((near, far))
}

/// The sensor's `to_world` must be rigid (no scale).
pub(crate) fn check_rigid(m: Mat4, p: &Props) -> Result<(), SceneError> {
    for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
        let l = m.transform_vector3(axis).length();
        if (l - 1.0).abs() > 1e-3 {
            return Err(SceneError::invalid(
                p.loc_of("to_world"),
                "the sensor's to_world must not scale (expected a rotation and translation)",
            ));
        }
    }
    Ok(())
}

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
