//! The analytic disk (Mitsuba `disk`): the unit disk in the local xy plane,
//! normal +z, mapped by an affine `to_world`. `uv = (r, φ/2π)`,
//! `dp_du = M·(cos φ, sin φ, 0)`, `dp_dv = M·(−sin φ, cos φ, 0)·2πr`;
//! `flip_normals` mirrors local z, as Mitsuba does.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `to_world` | transform | identity | object to world (any invertible affine map) |
//! | `flip_normals` | boolean | false | normal along local −z |
//!
//! ```xml
//! <shape type="disk"><transform name="to_world"><scale value="0.5"/></transform></shape>
//! ```

use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample};
use crate::error::SceneError;
use crate::math::{warp, Frame};
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};
use std::f32::consts::PI;

/// A disk in world space.
#[derive(Clone, Debug)]
pub struct Disk {
    /// Object to world.
    pub to_world: Mat4,
    /// World to object.
    pub to_object: Mat4,
    /// World-space unit normal.
    pub n: Vec3,
    area: f32,
}

impl Disk {
    /// `<shape type="disk">`; `to_world` and `flip_normals` are read by the shape family.
    pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Self, SceneError> {
        Disk::new(to_world, flip).ok_or_else(|| {
            SceneError::invalid(p.loc_of("to_world"), "the disk's to_world is degenerate")
        })
    }

    /// A disk from its `to_world` transform; `None` if it is degenerate.
    pub fn new(to_world: Mat4, flip_normals: bool) -> Option<Self> {
        let m = if flip_normals {
            to_world * Mat4::from_scale(Vec3::new(1.0, 1.0, -1.0))
        } else {
            to_world
        };
        let du = m.transform_vector3(Vec3::X).length();
        let dv = m.transform_vector3(Vec3::Y).length();
        let n = m
            .inverse()
            .transpose()
            .transform_vector3(Vec3::Z)
            .try_normalize()?;
        let area = PI * du * dv;
        (area > 0.0 && area.is_finite()).then(|| Self {
            to_world: m,
            to_object: m.inverse(),
            n,
            area,
        })
    }

    /// Bounds (of the transformed unit square around the disk).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = -lo;
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = self.to_world.transform_point3(Vec3::new(x, y, 0.0));
            lo = lo.min(p);
            hi = hi.max(p);
        }
        (lo, hi)
    }

    /// Area `π·|M x̂|·|M ŷ|`.
    pub fn surface_area(&self) -> f32 {
        self.area
    }

    /// Hit distance in `(0, ray.tmax)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<f32> {
        let o = self.to_object.transform_point3(ray.o);
        let d = self.to_object.transform_vector3(ray.d);
        let t = -o.z / d.z;
        let l = o + d * t;
        (t > 0.0 && t < ray.tmax && l.x * l.x + l.y * l.y <= 1.0).then_some(t)
    }

    /// Surface interaction at distance `t`.
    pub fn interaction(&self, ray: &Ray, t: f32, shape: u32) -> SurfaceInteraction {
        let local = self.to_object.transform_point3(ray.at(t));
        let local = Vec2::new(local.x, local.y);
        let p = self.to_world.transform_point3(local.extend(0.0));
        let r = local.length();
        let mut v = local.y.atan2(local.x) / (2.0 * PI);
        if v < 0.0 {
            v += 1.0;
        }
        let (cos_phi, sin_phi) = if r > 0.0 {
            (local.x / r, local.y / r)
        } else {
            (1.0, 0.0)
        };
        let dp_du = self
            .to_world
            .transform_vector3(Vec3::new(cos_phi, sin_phi, 0.0));
        let dp_dv = self
            .to_world
            .transform_vector3(Vec3::new(-sin_phi, cos_phi, 0.0))
            * (2.0 * PI * r);
        SurfaceInteraction {
            p,
            t,
            n: self.n,
            sh_frame: Frame::from_normal_tangent(self.n, dp_du),
            uv: Vec2::new(r, v),
            dp_du,
            dp_dv,
            tangent_sign: 0.0,
            shape,
            prim: 0,
        }
    }

    /// A uniformly distributed point on the disk.
    pub fn sample_position(&self, u: Vec2) -> PositionSample {
        let d = warp::square_to_uniform_disk_concentric(u);
        PositionSample {
            p: self.to_world.transform_point3(d.extend(0.0)),
            n: self.n,
            pdf: 1.0 / self.area,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disk_hit_uv_and_flip() {
        let d = Disk::new(Mat4::from_scale(Vec3::splat(2.0)), false).unwrap();
        assert!((d.surface_area() - 4.0 * PI).abs() < 1e-4);
        let ray = Ray::new(Vec3::new(0.0, 1.0, 3.0), -Vec3::Z);
        let t = d.intersect(&ray).unwrap();
        let si = d.interaction(&ray, t, 0);
        assert!((si.uv - Vec2::new(0.5, 0.25)).length() < 1e-5);
        assert!((si.n - Vec3::Z).length() < 1e-6);
        assert!(d
            .intersect(&Ray::new(Vec3::new(2.5, 0.0, 3.0), -Vec3::Z))
            .is_none());
        let f = Disk::new(Mat4::IDENTITY, true).unwrap();
        assert!((f.n + Vec3::Z).length() < 1e-6);
    }
}
