//! The analytic sphere (Mitsuba `sphere`).
//!
//! Object space is the unit sphere; `to_world` (rotation, uniform scale,
//! translation, with `center` and `radius` folded in) maps it to the world.
//! Parameterization in object space: `u = φ/2π`, `φ = atan2(y, x) ∈ [0, 2π)`,
//! `v = θ/π` with θ measured from +z, `dp_du = 2π(−y, x, 0)`,
//! `dp_dv = π(z cos φ, z sin φ, −sin θ)` (spec §6, verified on Mitsuba 3.9.1).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `center` | point | (0, 0, 0) | centre |
//! | `radius` | float | 1 | radius (> 0) |
//! | `to_world` | transform | identity | a rotation, uniform scale and translation |
//! | `flip_normals` | boolean | false | normals point inward |
//!
//! ```xml
//! <shape type="sphere"><point name="center" x="0" y="1" z="0"/><float name="radius" value="0.5"/></shape>
//! ```

use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample};
use crate::error::SceneError;
use crate::math::{warp, Frame};
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};
use std::f32::consts::PI;

/// Whether `m` is a rotation, uniform scale and translation (what an
/// analytic sphere can represent).
pub(crate) fn is_similarity(m: Mat4) -> bool {
    let a = m.transform_vector3(Vec3::X);
    let b = m.transform_vector3(Vec3::Y);
    let c = m.transform_vector3(Vec3::Z);
    let s = a.length();
    let tol = 1e-3 * s;
    (b.length() - s).abs() < tol
        && (c.length() - s).abs() < tol
        && a.dot(b).abs() < tol * s
        && a.dot(c).abs() < tol * s
        && b.dot(c).abs() < tol * s
}

/// A sphere in world space.
#[derive(Clone, Debug)]
pub struct Sphere {
    /// World-space centre.
    pub center: Vec3,
    /// World-space radius.
    pub radius: f32,
    /// Object (unit sphere) to world.
    pub to_world: Mat4,
    /// World to object.
    pub to_object: Mat4,
    /// Normals point inward.
    pub flip_normals: bool,
}

impl Sphere {
    /// `<shape type="sphere">` (parameters in the table above); `to_world`
    /// and `flip_normals` are read by the shape family.
    pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Self, SceneError> {
        let center = p.point("center", Vec3::ZERO)?;
        let radius = p.float("radius", 1.0)?;
        if !(radius > 0.0) {
            return Err(SceneError::bad_value(
                p.loc_of("radius"),
                "radius",
                radius.to_string(),
                "a positive radius",
            ));
        }
        if !is_similarity(to_world) {
            return Err(SceneError::invalid(
                p.loc_of("to_world"),
                "a sphere's to_world must be a rotation, uniform scale and translation",
            ));
        }
        Sphere::new(center, radius, to_world, flip)
            .ok_or_else(|| SceneError::invalid(p.node().loc.clone(), "the sphere is degenerate"))
    }

    /// A sphere from Mitsuba's parameters; `to_world` must be a similarity
    /// (checked by the caller). Returns `None` for a degenerate radius.
    pub fn new(center: Vec3, radius: f32, to_world: Mat4, flip_normals: bool) -> Option<Self> {
        let m = to_world * Mat4::from_translation(center) * Mat4::from_scale(Vec3::splat(radius));
        let c = m.transform_point3(Vec3::ZERO);
        let r = m.transform_vector3(Vec3::X).length();
        if !(r > 0.0) || !r.is_finite() || !c.is_finite() {
            return None;
        }
        Some(Self {
            center: c,
            radius: r,
            to_world: m,
            to_object: m.inverse(),
            flip_normals,
        })
    }

    /// Bounds.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        (
            self.center - Vec3::splat(self.radius),
            self.center + Vec3::splat(self.radius),
        )
    }

    /// Area `4πr²`.
    pub fn surface_area(&self) -> f32 {
        4.0 * PI * self.radius * self.radius
    }

    /// Nearest hit distance in `(0, ray.tmax)`, solved in double precision
    /// around the centre for robustness.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<f32> {
        let o = (ray.o - self.center).as_dvec3();
        let d = ray.d.as_dvec3();
        let r = self.radius as f64;
        let a = d.length_squared();
        let b = 2.0 * o.dot(d);
        let c = o.length_squared() - r * r;
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            return None;
        }
        let sq = disc.sqrt();
        let q = if b < 0.0 {
            -0.5 * (b - sq)
        } else {
            -0.5 * (b + sq)
        };
        let (mut t0, mut t1) = (q / a, c / q);
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        let tmax = ray.tmax as f64;
        if t0 > 0.0 && t0 < tmax {
            Some(t0 as f32)
        } else if t1 > 0.0 && t1 < tmax {
            Some(t1 as f32)
        } else {
            None
        }
    }

    /// Surface interaction at distance `t`.
    pub fn interaction(&self, ray: &Ray, t: f32, shape: u32) -> SurfaceInteraction {
        let mut n = (ray.at(t) - self.center).normalize();
        let p = self.center + n * self.radius;
        let local = self.to_object.transform_point3(p).normalize();
        let mut phi = local.y.atan2(local.x);
        if phi < 0.0 {
            phi += 2.0 * PI;
        }
        let theta = local.z.clamp(-1.0, 1.0).acos();
        let uv = Vec2::new(phi / (2.0 * PI), theta / PI);
        let (sin_phi, cos_phi) = phi.sin_cos();
        let dp_du = self
            .to_world
            .transform_vector3(2.0 * PI * Vec3::new(-local.y, local.x, 0.0));
        let dp_dv = self
            .to_world
            .transform_vector3(PI * Vec3::new(local.z * cos_phi, local.z * sin_phi, -theta.sin()));
        if self.flip_normals {
            n = -n;
        }
        SurfaceInteraction {
            p,
            t,
            n,
            sh_frame: Frame::from_normal_tangent(n, dp_du),
            uv,
            dp_du,
            dp_dv,
            tangent_sign: 0.0,
            shape,
            prim: 0,
        }
    }

    /// A uniformly distributed point on the sphere.
    pub fn sample_position(&self, u: Vec2) -> PositionSample {
        let d = warp::square_to_uniform_sphere(u);
        PositionSample {
            p: self.center + d * self.radius,
            n: if self.flip_normals { -d } else { d },
            pdf: 1.0 / self.surface_area(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_and_parameterization() {
        let s = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 2.0, Mat4::IDENTITY, false).unwrap();
        let ray = Ray::new(Vec3::new(5.0, 0.0, 0.0), -Vec3::X);
        let t = s.intersect(&ray).unwrap();
        assert!((t - 3.0).abs() < 1e-5);
        let si = s.interaction(&ray, t, 0);
        assert!((si.n - Vec3::X).length() < 1e-5);
        assert!((si.uv - Vec2::new(0.0, 0.5)).length() < 1e-5);
        // s runs around the z axis: at +x it points to +y.
        assert!((si.sh_frame.s - Vec3::Y).length() < 1e-5);
        // From inside, the far side is hit.
        let inside = Ray::new(Vec3::ZERO, Vec3::Z);
        assert!((s.intersect(&inside).unwrap() - 2.0).abs() < 1e-5);
        let pole = s.interaction(&inside, 2.0, 0);
        assert!(pole.uv.y.abs() < 1e-3, "v = 0 at the +z pole");
    }
}
