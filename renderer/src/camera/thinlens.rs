//! The thin-lens camera (Mitsuba `thinlens`): a perspective camera with a
//! circular aperture, focused on the camera-space plane `z = focus_distance`.
//!
//! With `p_near` the pinhole ray's point on the near plane (as
//! [`Perspective`](super::Perspective)), the lens point is
//! `a = aperture_radius · concentric_disk(ξ)` at `z = 0`, the focus point
//! `f = p_near · focus_distance / near_clip`, and the ray is `a + t·normalize(f − a)`,
//! starting on the near plane and ending on the far plane (spec §3, Mitsuba
//! `thinlens.cpp`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `aperture_radius` | float | — (required) | lens radius in world units (0 becomes ε, with a warning in Mitsuba) |
//! | `focus_distance` | float | `far_clip` | camera-space depth of the plane in focus |
//! | `fov`, `fov_axis`, `focal_length` | | | as `perspective` |
//! | `near_clip`, `far_clip` | float | 0.01, 10000 | clip distances along the view axis |
//! | `to_world` | transform | identity | camera to world (rotation and translation only) |
//!
//! References: R. Kolb, D. Mitchell, P. Hanrahan, "A realistic camera model
//! for computer graphics", SIGGRAPH 1995; M. Pharr et al., *PBR* 4th ed.,
//! §5.2.3 (thin lens model); P. Shirley, K. Chiu, "A low distortion map
//! between disk and square", JGT 1997 (concentric mapping).
//!
//! ```xml
//! <sensor type="thinlens">
//!     <float name="fov" value="40"/>
//!     <float name="aperture_radius" value="0.1"/>
//!     <float name="focus_distance" value="5"/>
//!     <transform name="to_world"><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
//! </sensor>
//! ```

use super::perspective::projective;
use super::{check_rigid, positive};
use crate::error::{SceneError, Warning};
use crate::film::Film;
use crate::geometry::Ray;
use crate::math::warp;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};

impl ThinLens {
    /// `<sensor type="thinlens">` (parameters in the table above) for `film`;
    /// an aperture of 0 becomes ε with a warning, as in Mitsuba.
    pub(crate) fn from_props(
        p: &Props,
        film: &Film,
        warnings: &mut Vec<Warning>,
    ) -> Result<Self, SceneError> {
        let node = p.node();
        let to_world = p.transform("to_world")?;
        check_rigid(to_world, p)?;
        let (fov, near, far) = projective(p, film)?;
        let Some(mut aperture_radius) = p.float_opt("aperture_radius")? else {
            return Err(SceneError::missing_property(
                node.loc.clone(),
                node.describe(),
                "aperture_radius",
                "a lens radius",
            ));
        };
        if !(aperture_radius >= 0.0 && aperture_radius.is_finite()) {
            return Err(SceneError::bad_value(
                p.loc_of("aperture_radius"),
                "aperture_radius",
                aperture_radius.to_string(),
                "a finite number ≥ 0",
            ));
        }
        if aperture_radius == 0.0 {
            warnings.push(Warning {
                loc: p.loc_of("aperture_radius"),
                message: "aperture_radius 0 replaced by ε (as Mitsuba)".into(),
            });
            aperture_radius = f32::EPSILON;
        }
        let focus_distance = positive(p, "focus_distance", far)?;
        let size = Vec2::new(film.width as f32, film.height as f32);
        Ok(ThinLens {
            to_world,
            tan_half_x: (fov.to_radians() * 0.5).tan(),
            film_size: size,
            near_clip: near,
            far_clip: far,
            aperture_radius,
            focus_distance,
        })
    }
}

/// A thin-lens camera.
#[derive(Clone, Debug)]
pub struct ThinLens {
    /// Camera to world.
    pub to_world: Mat4,
    /// `tan(x_fov / 2)`.
    pub tan_half_x: f32,
    /// Full film size in pixels.
    pub film_size: Vec2,
    /// Near clip distance.
    pub near_clip: f32,
    /// Far clip distance.
    pub far_clip: f32,
    /// Lens radius.
    pub aperture_radius: f32,
    /// Depth of the focal plane.
    pub focus_distance: f32,
}

impl ThinLens {
    /// The ray through full-film position `film` (pixels) and lens sample `lens`.
    #[inline]
    pub fn generate_ray(&self, film: Vec2, lens: Vec2) -> Ray {
        let (w, h) = (self.film_size.x, self.film_size.y);
        // Pinhole direction with z = 1: the focus point is it times the focal depth.
        let dir = Vec3::new(
            (1.0 - 2.0 * film.x / w) * self.tan_half_x,
            (1.0 - 2.0 * film.y / h) * self.tan_half_x * h / w,
            1.0,
        );
        let a = (self.aperture_radius * warp::square_to_uniform_disk_concentric(lens)).extend(0.0);
        let f = dir * self.focus_distance;
        let d = (f - a).normalize();
        let (near_t, far_t) = (self.near_clip / d.z, self.far_clip / d.z);
        let dw = self.to_world.transform_vector3(d).normalize();
        Ray {
            o: self.to_world.transform_point3(a) + dw * near_t,
            d: dw,
            tmax: far_t - near_t,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_meet_on_the_focal_plane() {
        let cam = ThinLens {
            to_world: Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)),
            tan_half_x: 0.5,
            film_size: Vec2::new(64.0, 32.0),
            near_clip: 0.1,
            far_clip: 100.0,
            aperture_radius: 0.3,
            focus_distance: 4.0,
        };
        let film = Vec2::new(10.0, 20.0);
        let hit = |lens: Vec2| {
            let r = cam.generate_ray(film, lens);
            let t = (3.0 + 4.0 - r.o.z) / r.d.z;
            r.o + r.d * t
        };
        let p0 = hit(Vec2::new(0.5, 0.5));
        for lens in [
            Vec2::new(0.1, 0.9),
            Vec2::new(0.8, 0.3),
            Vec2::new(0.99, 0.01),
        ] {
            assert!((hit(lens) - p0).length() < 1e-4);
        }
        // The centre of the lens gives the pinhole ray, starting on the near plane.
        let r = cam.generate_ray(film, Vec2::splat(0.5));
        assert!((r.o.z - 3.1).abs() < 1e-5);
        let pin = super::super::Perspective::new(
            cam.to_world,
            2.0 * 0.5f32.atan().to_degrees(),
            cam.film_size,
            0.1,
            100.0,
        )
        .generate_ray(film);
        assert!((pin.d - r.d).length() < 1e-5 && (pin.o - r.o).length() < 1e-5);
        // Off-centre lens points start off the axis.
        let r2 = cam.generate_ray(film, Vec2::new(0.99, 0.5));
        assert!((r2.o - r.o).length() > 0.2);
    }
}
