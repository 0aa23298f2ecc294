//! Direction sampling of shapes for area lights (Mitsuba `Shape::sample_direction`).
//!
//! Meshes and disks sample a position uniformly by area and convert the
//! density to solid angle, `pdf_A · dist² / |n·d|`. Spheres seen from
//! outside sample the cone of directions they subtend uniformly,
//! `pdf = 1 / (2π(1 − cos θ_max))`, as Mitsuba's `sphere` does.

use super::DirectionSample;
use crate::geometry::Shape;
use crate::math::{warp, Frame};
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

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
    let ps = shape.sample_position(u);
    let ds = from_position(ref_p, ps.p, ps.n, ps.pdf)?;
    let uv = match shape {
        Shape::Sphere(s) => sphere_uv(s, ps.p),
        _ => Vec2::ZERO,
    };
    Some((ds, uv))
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
