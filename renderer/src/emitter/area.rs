//! Area light (Mitsuba `area`): the shape it is nested in emits radiance
//! `L(uv)` from its front side (`cos θ > 0` against the shading normal;
//! `flip_normals` on the shape turns it around), nothing from the back.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `radiance` | rgb or texture | required | emitted radiance (W/(m² sr)); a texture is looked up at the surface UV |
//!
//! Only inside a `<shape>`; such a shape's default BSDF is black diffuse.
//!
//! ```xml
//! <shape type="rectangle">
//!     <emitter type="area"><rgb name="radiance" value="10"/></emitter>
//! </shape>
//! ```
//!
//! ## Direction sampling (Mitsuba `Shape::sample_direction`)
//!
//! Meshes, disks and cylinders sample a position uniformly by area and convert the
//! density to solid angle, `pdf_A · dist² / |n·d|`. Spheres seen from
//! outside sample the cone of directions they subtend uniformly,
//! `pdf = 1 / (2π(1 − cos θ_max))`, as Mitsuba's `sphere` does. The UV of
//! the sampled point (mesh texcoords or barycentrics, disk, sphere and
//! cylinder parameterisations) is returned so textured `radiance` is evaluated where
//! the hit interaction would evaluate it.

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::{Shape, SurfaceInteraction};
use crate::loader::{emission_param, Builder};
use crate::math::{warp, Frame, Rgb};
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// Uniform emission from the front side of one shape.
#[derive(Clone, Debug)]
pub struct AreaLight {
    /// Index of the emitting shape.
    pub shape: u32,
    /// Emitted radiance.
    pub radiance: Texture,
}

impl AreaLight {
    /// `<emitter type="area">` inside the shape with index `shape`.
    pub(crate) fn from_props(b: &mut Builder, p: &Props, shape: u32) -> Result<Self, SceneError> {
        let node = p.node();
        if !p.has("radiance") {
            return Err(SceneError::missing_property(
                node.loc.clone(),
                node.describe(),
                "radiance",
                "an rgb radiance",
            ));
        }
        Ok(Self {
            shape,
            radiance: emission_param(b, p, "radiance", Vec3::ONE)?,
        })
    }
}

impl Light for AreaLight {
    fn sample_direction(&self, shapes: &[Shape], ref_p: Vec3, u: Vec2) -> Option<Sample> {
        let (ds, uv) = sample_direction(&shapes[self.shape as usize], ref_p, u)?;
        if ds.d.dot(ds.n) >= 0.0 || !(ds.pdf > 0.0) {
            return None;
        }
        Some((ds, self.radiance.eval(uv) / ds.pdf))
    }

    fn pdf_direction(&self, shapes: &[Shape], ref_p: Vec3, ds: &DirectionSample) -> f32 {
        if ds.d.dot(ds.n) >= 0.0 {
            return 0.0;
        }
        pdf_direction(&shapes[self.shape as usize], ref_p, ds)
    }

    #[inline]
    fn eval_surface(&self, si: &SurfaceInteraction, wo: Vec3) -> Rgb {
        if si.sh_frame.n.dot(wo) > 0.0 {
            self.radiance.eval(si.uv)
        } else {
            Rgb::ZERO
        }
    }
}

fn from_position(ref_p: Vec3, p: Vec3, n: Vec3, pdf_area: f32) -> Option<DirectionSample> {
    let v = p - ref_p;
    let dist2 = v.length_squared();
    let dist = dist2.sqrt();
    if !(dist > 0.0) {
        return None;
    }
    let d = v / dist;
    let cos = n.dot(d).abs();
    let pdf = if cos > 0.0 {
        pdf_area * dist2 / cos
    } else {
        0.0
    };
    Some(DirectionSample {
        p,
        n,
        d,
        dist,
        pdf,
        delta: false,
    })
}

/// Samples a direction from `ref_p` toward `shape`; also returns the UV of
/// the sampled point (for textured radiance).
pub fn sample_direction(shape: &Shape, ref_p: Vec3, u: Vec2) -> Option<(DirectionSample, Vec2)> {
    if let Shape::Sphere(s) = shape {
        let dc = s.center - ref_p;
        let dc2 = dc.length_squared();
        if dc2 > s.radius * s.radius * (1.0 + 1e-4) {
            let inv_dc = dc2.sqrt().recip();
            let sin_max = s.radius * inv_dc;
            let cos_max = (1.0 - sin_max * sin_max).max(0.0).sqrt();
            let d =
                Frame::from_normal(dc * inv_dc).to_world(warp::square_to_uniform_cone(u, cos_max));
            // Nearest intersection of the ray ref_p + t·d with the sphere.
            let b = dc.dot(d);
            let disc = (s.radius * s.radius - (dc2 - b * b)).max(0.0);
            let t = b - disc.sqrt();
            let p = ref_p + d * t;
            let mut n = (p - s.center).normalize();
            if s.flip_normals {
                n = -n;
            }
            let pdf = 1.0 / (2.0 * PI * (1.0 - cos_max));
            if !pdf.is_finite() {
                return None;
            }
            let ds = DirectionSample {
                p,
                n,
                d,
                dist: t,
                pdf,
                delta: false,
            };
            return Some((ds, sphere_uv(s, p)));
        }
    }
    let (ps, uv) = match shape {
        Shape::Mesh(m) => m.sample_position_uv(u),
        Shape::Sphere(s) => {
            let ps = s.sample_position(u);
            (ps, sphere_uv(s, ps.p))
        }
        Shape::Disk(d) => {
            let ps = d.sample_position(u);
            (ps, disk_uv(d, ps.p))
        }
        Shape::Cylinder(c) => c.sample_position_uv(u),
        Shape::LinearCurve(c) => (c.sample_position(u), Vec2::ZERO),
        Shape::BSplineCurve(c) => (c.sample_position(u), Vec2::ZERO),
    };
    let ds = from_position(ref_p, ps.p, ps.n, ps.pdf)?;
    Some((ds, uv))
}

/// The disk's `(r, φ/2π)` parameterisation, as its hit interaction reports.
fn disk_uv(d: &crate::geometry::disk::Disk, p: Vec3) -> Vec2 {
    let l = d.to_object.transform_point3(p);
    let mut v = l.y.atan2(l.x) / (2.0 * PI);
    if v < 0.0 {
        v += 1.0;
    }
    Vec2::new(Vec2::new(l.x, l.y).length(), v)
}

fn sphere_uv(s: &crate::geometry::sphere::Sphere, p: Vec3) -> Vec2 {
    let l = s.to_object.transform_point3(p).normalize();
    let mut phi = l.y.atan2(l.x);
    if phi < 0.0 {
        phi += 2.0 * PI;
    }
    Vec2::new(phi / (2.0 * PI), l.z.clamp(-1.0, 1.0).acos() / PI)
}

/// The density [`sample_direction`] assigns to `ds` (a point on `shape`).
pub fn pdf_direction(shape: &Shape, ref_p: Vec3, ds: &DirectionSample) -> f32 {
    if let Shape::Sphere(s) = shape {
        let dc2 = (s.center - ref_p).length_squared();
        if dc2 > s.radius * s.radius * (1.0 + 1e-4) {
            let sin2 = s.radius * s.radius / dc2;
            let cos_max = (1.0 - sin2).max(0.0).sqrt();
            return 1.0 / (2.0 * PI * (1.0 - cos_max));
        }
    }
    let cos = ds.n.dot(ds.d).abs();
    if cos > 0.0 {
        ds.dist * ds.dist / (shape.surface_area() * cos)
    } else {
        0.0
    }
}
