//! The orthographic camera (Mitsuba `orthographic`): parallel rays along
//! local +z from the camera-space rectangle `[−1, 1] × [−H/W, H/W]` on the
//! near plane; the scale in `to_world` sets the extent (a `<scale x="2" y="2"/>`
//! gives a 4-unit-wide view).
//!
//! Film position `(px, py)` maps to the camera-space origin
//! `(1 − 2px/W, (1 − 2py/H)·H/W, near_clip)` (+x is image-left, as every
//! Mitsuba sensor); the ray is `to_world·o + t·normalize(to_world·ẑ)` with
//! `t ≤ far_clip − near_clip` (Mitsuba `orthographic.cpp` and
//! `orthographic_projection` in `sensor.h`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `near_clip`, `far_clip` | float | 0.01, 10000 | clip distances along the view axis |
//! | `to_world` | transform | identity | camera to world; its scale sets the extent |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/sensors/orthographic.cpp`.
//!
//! ```xml
//! <sensor type="orthographic">
//!     <transform name="to_world">
//!         <scale x="2" y="2"/>
//!         <lookat origin="0,0,5" target="0,0,0" up="0,1,0"/>
//!     </transform>
//! </sensor>
//! ```

use super::clip_planes;
use crate::error::SceneError;
use crate::film::Film;
use crate::geometry::Ray;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};

impl Orthographic {
    /// `<sensor type="orthographic">` (parameters in the table above) for `film`.
    pub(crate) fn from_props(p: &Props, film: &Film) -> Result<Self, SceneError> {
        let to_world = p.transform("to_world")?;
        let (near, far) = clip_planes(p)?;
        if to_world.determinant().abs() < 1e-12 || !to_world.is_finite() {
            return Err(SceneError::invalid(
                p.loc_of("to_world"),
                "the sensor's to_world is singular",
            ));
        }
        Ok(Orthographic {
            to_world,
            film_size: Vec2::new(film.width as f32, film.height as f32),
            near_clip: near,
            far_clip: far,
        })
    }
}

/// An orthographic camera.
#[derive(Clone, Debug)]
pub struct Orthographic {
    /// Camera to world (may scale).
    pub to_world: Mat4,
    /// Full film size in pixels.
    pub film_size: Vec2,
    /// Near clip distance.
    pub near_clip: f32,
    /// Far clip distance.
    pub far_clip: f32,
}

impl Orthographic {
    /// The ray through full-film position `film` (pixels).
    #[inline]
    pub fn generate_ray(&self, film: Vec2) -> Ray {
        let (w, h) = (self.film_size.x, self.film_size.y);
        let o = Vec3::new(
            1.0 - 2.0 * film.x / w,
            (1.0 - 2.0 * film.y / h) * h / w,
            self.near_clip,
        );
        Ray {
            o: self.to_world.transform_point3(o),
            d: self.to_world.transform_vector3(Vec3::Z).normalize(),
            tmax: self.far_clip - self.near_clip,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extent_follows_scale() {
        let cam = Orthographic {
            to_world: Mat4::from_scale(Vec3::new(2.0, 2.0, 1.0)),
            film_size: Vec2::new(100.0, 50.0),
            near_clip: 0.01,
            far_clip: 100.0,
        };
        let left_top = cam.generate_ray(Vec2::ZERO);
        assert!((left_top.o - Vec3::new(2.0, 1.0, 0.01)).length() < 1e-6);
        assert!((left_top.d - Vec3::Z).length() < 1e-6);
        let centre = cam.generate_ray(Vec2::new(50.0, 25.0));
        assert!((centre.o - Vec3::new(0.0, 0.0, 0.01)).length() < 1e-6);
    }
}
