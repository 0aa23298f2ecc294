//! The record of a ray hitting a surface.

use super::ray::{offset_origin, Ray, SHADOW_EPSILON};
use crate::math::Frame;
use glam::{Vec2, Vec3};

/// A surface hit, in world space.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceInteraction {
    /// Hit point.
    pub p: Vec3,
    /// Distance along the ray.
    pub t: f32,
    /// Geometric normal (unit, not flipped toward the ray; flipped by `flip_normals`).
    pub n: Vec3,
    /// Shading frame: `n` is the interpolated normal, `s` follows `dp_du`.
    pub sh_frame: Frame,
    /// Surface parameterization (texture coordinates).
    pub uv: Vec2,
    /// Position derivative along `u`.
    pub dp_du: Vec3,
    /// Position derivative along `v`.
    pub dp_dv: Vec3,
    /// The mesh's tangent handedness: the sign of the interpolated glTF
    /// tangent `w` (bitangent `= w·(n × tangent)`, so `−1` marks a mirrored
    /// UV island), negated with `flip_normals`; `0` where the shape has no
    /// tangents ([`Self::uv_handedness`] then reads it from `dp_du`, `dp_dv`).
    pub tangent_sign: f32,
    /// Index of the shape in the scene.
    pub shape: u32,
    /// Triangle index within a mesh (0 for analytic shapes).
    pub prim: u32,
}

impl SurfaceInteraction {
    /// `+1` where `(∂P/∂u, ∂P/∂v, n)` is right-handed on the surface, `−1`
    /// on a mirrored UV island: the mesh's tangent sign where it has one,
    /// else the sign of `(dp_du × dp_dv)·n` (shading normal).
    #[inline]
    pub fn uv_handedness(&self) -> f32 {
        if self.tangent_sign != 0.0 {
            self.tangent_sign.signum()
        } else if self.dp_du.cross(self.dp_dv).dot(self.sh_frame.n) < 0.0 {
            -1.0
        } else {
            1.0
        }
    }

    /// A ray leaving the surface in direction `d`, offset against self-intersection.
    #[inline]
    pub fn spawn_ray(&self, d: Vec3) -> Ray {
        Ray::new(offset_origin(self.p, self.n, d), d)
    }

    /// A shadow ray toward `target`, stopping just short of it.
    #[inline]
    pub fn spawn_ray_to(&self, target: Vec3) -> Ray {
        let o = offset_origin(self.p, self.n, target - self.p);
        let d = target - o;
        let dist = d.length();
        Ray {
            o,
            d: d / dist,
            tmax: dist * (1.0 - SHADOW_EPSILON),
        }
    }
}
