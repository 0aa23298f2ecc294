//! The pinhole camera (Mitsuba `perspective`).
//!
//! `d_cam ∝ ((1 − 2px/W)·tan(x_fov/2), (1 − 2py/H)·tan(x_fov/2)·H/W, 1)`;
//! the ray starts where it crosses the plane `z = near_clip` and ends at
//! `z = far_clip` (spec §3, verified on Mitsuba 3.9.1).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `fov` | float | — (required here) | field of view in degrees, along `fov_axis` |
//! | `fov_axis` | string | `x` | `x`, `y`, `diagonal`, `smaller` or `larger` |
//! | `near_clip`, `far_clip` | float | 0.01, 10000 | clip distances along the view axis |
//! | `to_world` | transform | identity | camera to world (rotation and translation only) |

use super::{check_rigid, clip_planes};
use crate::error::SceneError;
use crate::film::Film;
use crate::geometry::Ray;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};

/// Field of view and clip planes shared by `perspective` and `thinlens`:
/// `(x_fov in degrees, near_clip, far_clip)`.
pub(crate) fn projective(p: &Props, film: &Film) -> Result<(f32, f32, f32), SceneError> {
    let (w, h) = (film.width as f32, film.height as f32);
    let axis_name = p.string("fov_axis", "x")?;
    let axis = FovAxis::parse(&axis_name).ok_or_else(|| {
        SceneError::bad_value(
            p.loc_of("fov_axis"),
            "fov_axis",
            axis_name.clone(),
            "one of x, y, diagonal, smaller, larger",
        )
    })?;
    let fov = match (p.float_opt("fov")?, p.string_opt("focal_length")?) {
        (Some(_), Some(_)) => {
            return Err(SceneError::invalid(
                p.node().loc.clone(),
                "give either fov or focal_length, not both",
            ))
        }
        (Some(f), None) => {
            if !(f > 0.0 && f < 180.0) {
                return Err(SceneError::bad_value(
                    p.loc_of("fov"),
                    "fov",
                    f.to_string(),
                    "an angle in (0, 180) degrees",
                ));
            }
            x_fov(f, axis, w, h)
        }
        (None, focal) => {
            let text = focal.unwrap_or_else(|| "50mm".into());
            let mm: f32 = text
                .trim()
                .trim_end_matches("mm")
                .trim()
                .parse()
                .map_err(|_| {
                    SceneError::bad_value(
                        p.loc_of("focal_length"),
                        "focal_length",
                        text.clone(),
                        "a length such as \"50mm\"",
                    )
                })?;
            if !(mm > 0.0) {
                return Err(SceneError::bad_value(
                    p.loc_of("focal_length"),
                    "focal_length",
                    text,
                    "a positive length",
                ));
            }
            // 35 mm film equivalent: the diagonal of 36 × 24 mm.
            let diag = (36.0f32 * 36.0 + 24.0 * 24.0).sqrt();
            x_fov(
                2.0 * (diag / (2.0 * mm)).atan().to_degrees(),
                FovAxis::Diagonal,
                w,
                h,
            )
        }
    };
    let (near, far) = clip_planes(p)?;
    for name in ["principal_point_offset_x", "principal_point_offset_y"] {
        if p.float(name, 0.0)? != 0.0 {
            return Err(SceneError::invalid(
                p.loc_of(name),
                format!("{name} other than 0 is not supported"),
            ));
        }
    }
    Ok((fov, near, far))
}

impl Perspective {
    /// `<sensor type="perspective">` (parameters in the table above) for `film`.
    pub(crate) fn from_props(p: &Props, film: &Film) -> Result<Self, SceneError> {
        let to_world = p.transform("to_world")?;
        check_rigid(to_world, p)?;
        let (fov, near, far) = projective(p, film)?;
        let size = Vec2::new(film.width as f32, film.height as f32);
        Ok(Perspective::new(to_world, fov, size, near, far))
    }
}

/// Which film axis `fov` refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FovAxis {
    /// Horizontal.
    X,
    /// Vertical.
    Y,
    /// Diagonal.
    Diagonal,
    /// The smaller of the two film dimensions.
    Smaller,
    /// The larger of the two film dimensions.
    Larger,
}

impl FovAxis {
    /// Parses Mitsuba's names.
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "x" => Self::X,
            "y" => Self::Y,
            "diagonal" => Self::Diagonal,
            "smaller" => Self::Smaller,
            "larger" => Self::Larger,
            _ => return None,
        })
    }
}

/// Horizontal field of view (degrees) for `fov` along `axis` on a `w × h` film.
pub fn x_fov(fov: f32, axis: FovAxis, w: f32, h: f32) -> f32 {
    let t = (fov.to_radians() * 0.5).tan();
    let along = |ratio: f32| 2.0 * (t * ratio).atan().to_degrees();
    match axis {
        FovAxis::X => fov,
        FovAxis::Y => along(w / h),
        FovAxis::Diagonal => along(w / (w * w + h * h).sqrt()),
        FovAxis::Smaller => {
            if w > h {
                along(w / h)
            } else {
                fov
            }
        }
        FovAxis::Larger => {
            if w > h {
                fov
            } else {
                along(w / h)
            }
        }
    }
}

/// A pinhole camera.
#[derive(Clone, Debug)]
pub struct Perspective {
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
}

impl Perspective {
    /// The camera for a horizontal field of view `x_fov_deg`.
    pub fn new(
        to_world: Mat4,
        x_fov_deg: f32,
        film_size: Vec2,
        near_clip: f32,
        far_clip: f32,
    ) -> Self {
        Self {
            to_world,
            tan_half_x: (x_fov_deg.to_radians() * 0.5).tan(),
            film_size,
            near_clip,
            far_clip,
        }
    }

    /// The ray through full-film position `film` (pixels).
    #[inline]
    pub fn generate_ray(&self, film: Vec2) -> Ray {
        let (w, h) = (self.film_size.x, self.film_size.y);
        let d = Vec3::new(
            (1.0 - 2.0 * film.x / w) * self.tan_half_x,
            (1.0 - 2.0 * film.y / h) * self.tan_half_x * h / w,
            1.0,
        );
        let inv_len = 1.0 / d.length();
        let dn = d * inv_len;
        let o_cam = dn * (self.near_clip / dn.z);
        Ray {
            o: self.to_world.transform_point3(o_cam),
            d: self.to_world.transform_vector3(dn).normalize(),
            tmax: (self.far_clip - self.near_clip) / dn.z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_follow_mitsuba() {
        let cam = Perspective::new(Mat4::IDENTITY, 90.0, Vec2::new(200.0, 100.0), 0.01, 100.0);
        let c = cam.generate_ray(Vec2::new(100.0, 50.0));
        assert!((c.d - Vec3::Z).length() < 1e-6);
        assert!((c.o.z - 0.01).abs() < 1e-7);
        // Left edge of the image is camera +x; the top is +y.
        let left = cam.generate_ray(Vec2::new(0.0, 50.0));
        assert!((left.d - Vec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-6);
        let top = cam.generate_ray(Vec2::new(100.0, 0.0));
        assert!((top.d - Vec3::new(0.0, 0.5, 1.0).normalize()).length() < 1e-6);
    }

    #[test]
    fn fov_axes() {
        assert_eq!(x_fov(40.0, FovAxis::X, 300.0, 200.0), 40.0);
        let y = x_fov(90.0, FovAxis::Y, 200.0, 100.0);
        assert!((y - 2.0 * 2.0f32.atan().to_degrees()).abs() < 1e-4);
        assert_eq!(x_fov(30.0, FovAxis::Smaller, 100.0, 200.0), 30.0);
        assert_eq!(x_fov(30.0, FovAxis::Larger, 200.0, 100.0), 30.0);
        assert!(
            (x_fov(30.0, FovAxis::Smaller, 200.0, 100.0) - x_fov(30.0, FovAxis::Y, 200.0, 100.0))
                .abs()
                < 1e-6
        );
        let d = x_fov(60.0, FovAxis::Diagonal, 300.0, 400.0);
        let t = (30.0f32.to_radians()).tan() * 300.0 / 500.0;
        assert!((d - 2.0 * t.atan().to_degrees()).abs() < 1e-4);
    }
}
