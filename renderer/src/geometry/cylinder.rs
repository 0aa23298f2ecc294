//! The analytic cylinder (Mitsuba `cylinder`): an open tube without end
//! caps around the segment from `p0` to `p1`.
//!
//! Object space is the unit cylinder `x² + y² = 1`, `0 ≤ z ≤ 1`. As in
//! Mitsuba 3.9.1, the parameters are folded into one object-to-world map
//! `M = to_world · translate(p0) · frame(d̂) · scale(r, r, |d|)`, with
//! `d = p1 − p0` and `frame(d̂)` the matrix of columns `(s, t, d̂)` of
//! [`Frame::from_normal`] (Mitsuba's `coordinate_system`, Duff et al. 2017),
//! which fixes where `u = 0` lies around the axis.
//!
//! Parameterization in object space: `u = φ/2π`, `φ = atan2(y, x) ∈ [0, 2π)`,
//! `v = z` (0 at `p0`, 1 at `p1`); `dp_du = M·2π(−y, x, 0)`,
//! `dp_dv = M·(0, 0, 1)`; the geometric normal is
//! `normalize(dp_du × dp_dv)`, which points outward, and `flip_normals`
//! turns it inward. The shading frame's `s` runs around the axis. There are
//! no caps: from inside the tube the inner wall is the back side (black
//! for one-sided BSDFs; wrap the BSDF in `twosided` to see it).
//!
//! Intersection: the ray is mapped to object space (in double precision)
//! and `(ox + t dx)² + (oy + t dy)² = 1` is solved; the nearer root in
//! `(0, tmax)` with `0 ≤ z ≤ 1` is the hit, else the farther one (the
//! inner wall). A ray along the axis never hits.
//!
//! As an area emitter (any shape may carry `<emitter type="area">` in
//! Mitsuba) it emits from the side its normal points to; positions are
//! sampled uniformly by area, `p = M·(cos 2πξ₂, sin 2πξ₂, ξ₁)`, with
//! density `1 / (2π r |d|)` (world-space radius and length).
//!
//! `to_world` must be a rotation, uniform scale and translation without
//! mirroring (Mitsuba warns about shear and non-uniform scales and then
//! renders an elliptic tube with the circular tube's area; here it is an
//! error).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `p0` | point | (0, 0, 0) | start of the centre line |
//! | `p1` | point | (0, 0, 1) | end of the centre line |
//! | `radius` | float | 1 | radius (> 0) |
//! | `to_world` | transform | identity | a rotation, uniform scale and translation |
//! | `flip_normals` | boolean | false | normals point inward |
//!
//! ```xml
//! <shape type="cylinder">
//!     <point name="p0" x="0" y="0" z="0"/>
//!     <point name="p1" x="0" y="2" z="0"/>
//!     <float name="radius" value="0.3"/>
//!     <bsdf type="twosided"><bsdf type="diffuse"/></bsdf>
//! </shape>
//! ```

use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample, sphere};
use crate::error::SceneError;
use crate::math::Frame;
use crate::xml::Props;
use glam::{DMat4, Mat3, Mat4, Vec2, Vec3};
use std::f32::consts::PI;

/// A cylinder in world space.
#[derive(Clone, Debug)]
pub struct Cylinder {
    /// Object (unit cylinder) to world.
    pub to_world: Mat4,
    /// World to object, in double precision (for the intersection).
    to_object: DMat4,
    /// World-space radius.
    pub radius: f32,
    /// World-space length of the axis.
    pub length: f32,
    /// Normals point inward.
    pub flip_normals: bool,
}

impl Cylinder {
    /// `<shape type="cylinder">` (parameters in the table above);
    /// `to_world` and `flip_normals` are read by the shape family.
    pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Self, SceneError> {
        let p0 = p.point("p0", Vec3::ZERO)?;
        let p1 = p.point("p1", Vec3::Z)?;
        let radius = p.float("radius", 1.0)?;
        if !(radius > 0.0) || !radius.is_finite() {
            return Err(SceneError::bad_value(
                p.loc_of("radius"),
                "radius",
                radius.to_string(),
                "a positive finite radius",
            ));
        }
        if !((p1 - p0).length() > 0.0) {
            return Err(SceneError::invalid(
                p.loc_of("p1"),
                "a cylinder's p0 and p1 must differ (its axis has zero length)",
            ));
        }
        if !sphere::is_similarity(to_world) || Mat3::from_mat4(to_world).determinant() <= 0.0 {
            return Err(SceneError::invalid(
                p.loc_of("to_world"),
                "a cylinder's to_world must be a rotation, uniform scale and translation \
                 (no shear, non-uniform scale or mirroring)",
            ));
        }
        Cylinder::new(p0, p1, radius, to_world, flip)
            .ok_or_else(|| SceneError::invalid(p.node().loc.clone(), "the cylinder is degenerate"))
    }

    /// A cylinder from Mitsuba's parameters; `to_world` must be a
    /// similarity without mirroring (checked by the caller). `None` if it
    /// is degenerate or not finite.
    pub fn new(
        p0: Vec3,
        p1: Vec3,
        radius: f32,
        to_world: Mat4,
        flip_normals: bool,
    ) -> Option<Self> {
        let d = p1 - p0;
        let length = d.length();
        let f = Frame::from_normal(d / length);
        let frame = Mat4::from_cols(
            f.s.extend(0.0),
            f.t.extend(0.0),
            f.n.extend(0.0),
            glam::Vec4::W,
        );
        let m = to_world
            * Mat4::from_translation(p0)
            * frame
            * Mat4::from_scale(Vec3::new(radius, radius, length));
        Self::from_matrix(m, flip_normals)
    }

    /// A cylinder whose object-to-world map is `m` (unit cylinder to world).
    pub fn from_matrix(m: Mat4, flip_normals: bool) -> Option<Self> {
        let radius = m.transform_vector3(Vec3::X).length();
        let length = m.transform_vector3(Vec3::Z).length();
        let to_object = m.as_dmat4().inverse();
        let ok = radius > 0.0
            && length > 0.0
            && m.is_finite()
            && to_object.is_finite()
            && (2.0 * PI * radius * length).is_finite();
        ok.then_some(Self {
            to_world: m,
            to_object,
            radius,
            length,
            flip_normals,
        })
    }

    /// Bounds: the box around the two end circles (as Mitsuba's `bbox`).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let x1 = self.to_world.transform_vector3(Vec3::X);
        let x2 = self.to_world.transform_vector3(Vec3::Y);
        let x = (x1 * x1 + x2 * x2).powf(0.5);
        let a = self.to_world.transform_point3(Vec3::ZERO);
        let b = self.to_world.transform_point3(Vec3::Z);
        ((a - x).min(b - x), (a + x).max(b + x))
    }

    /// Area `2π r |p1 − p0|` (world space).
    pub fn surface_area(&self) -> f32 {
        2.0 * PI * self.radius * self.length
    }

    /// Nearest hit distance in `(0, ray.tmax)` (see the module docs).
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<f32> {
        let o = self.to_object.transform_point3(ray.o.as_dvec3());
        let d = self.to_object.transform_vector3(ray.d.as_dvec3());
        let a = d.x * d.x + d.y * d.y;
        let b = 2.0 * (d.x * o.x + d.y * o.y);
        let c = o.x * o.x + o.y * o.y - 1.0;
        if a == 0.0 {
            return None;
        }
        let disc = b * b - 4.0 * a * c;
        if !(disc >= 0.0) {
            return None;
        }
        let sq = disc.sqrt();
        let q = if b < 0.0 {
            -0.5 * (b - sq)
        } else {
            -0.5 * (b + sq)
        };
        let (mut t0, mut t1) = (q / a, c / q);
        if !(t0 <= t1) {
            std::mem::swap(&mut t0, &mut t1);
        }
        let tmax = ray.tmax as f64;
        for t in [t0, t1] {
            let z = o.z + d.z * t;
            if t > 0.0 && t < tmax && (0.0..=1.0).contains(&z) {
                let tf = t as f32;
                // a root just below tmax may round up to it in f32
                return (tf > 0.0 && tf < ray.tmax).then_some(tf);
            }
        }
        None
    }

    /// The object-space point, projected onto the unit tube.
    fn local(&self, p: Vec3) -> Vec3 {
        let l = self.to_object.transform_point3(p.as_dvec3()).as_vec3();
        let r = Vec2::new(l.x, l.y).length();
        if r > 0.0 {
            Vec3::new(l.x / r, l.y / r, l.z)
        } else {
            Vec3::new(1.0, 0.0, l.z)
        }
    }

    /// Normal, `uv`, `dp_du`, `dp_dv` at the object-space point `local`.
    fn frame_at(&self, local: Vec3) -> (Vec3, Vec2, Vec3, Vec3) {
        let dp_du = self
            .to_world
            .transform_vector3(2.0 * PI * Vec3::new(-local.y, local.x, 0.0));
        let dp_dv = self.to_world.transform_vector3(Vec3::Z);
        let mut n = dp_du.cross(dp_dv).normalize();
        if self.flip_normals {
            n = -n;
        }
        let mut phi = local.y.atan2(local.x);
        if phi < 0.0 {
            phi += 2.0 * PI;
        }
        (n, Vec2::new(phi / (2.0 * PI), local.z), dp_du, dp_dv)
    }

    /// Surface interaction at distance `t`.
    pub fn interaction(&self, ray: &Ray, t: f32, shape: u32) -> SurfaceInteraction {
        let local = self.local(ray.at(t));
        let p = self.to_world.transform_point3(local);
        let (n, uv, dp_du, dp_dv) = self.frame_at(local);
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

    /// A point uniformly distributed by area, with its `uv` (Mitsuba's
    /// `sample_position`: `uv = (ξ₂, ξ₁)`).
    pub fn sample_position_uv(&self, u: Vec2) -> (PositionSample, Vec2) {
        let (sin, cos) = (2.0 * PI * u.y).sin_cos();
        let local = Vec3::new(cos, sin, u.x);
        let (n, _, _, _) = self.frame_at(local);
        (
            PositionSample {
                p: self.to_world.transform_point3(local),
                n,
                pdf: 1.0 / self.surface_area(),
            },
            Vec2::new(u.y, u.x),
        )
    }

    /// A point uniformly distributed by area.
    pub fn sample_position(&self, u: Vec2) -> PositionSample {
        self.sample_position_uv(u).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Pcg32;

    /// Hit distances against the closed form for a tube along world y:
    /// a ray at height h in the xz plane toward the axis, offset sideways
    /// by b, meets `x² + z² = r²` at `t = D − √(r² − b²)`.
    #[test]
    fn analytic_hit_distance_uv_and_normal() {
        let r = 0.5;
        let c = Cylinder::new(
            Vec3::ZERO,
            Vec3::new(0.0, 2.0, 0.0),
            r,
            Mat4::IDENTITY,
            false,
        )
        .unwrap();
        assert!((c.surface_area() - 2.0 * PI * 0.5 * 2.0).abs() < 1e-5);
        for (b, h) in [(0.0, 1.0), (0.3, 0.2), (-0.45, 1.9)] {
            let ray = Ray::new(Vec3::new(b, h, 4.0), -Vec3::Z);
            let t = c.intersect(&ray).unwrap();
            let expect = 4.0 - (r * r - b * b).sqrt();
            assert!((t - expect).abs() < 1e-5, "b {b}: {t} vs {expect}");
            let si = c.interaction(&ray, t, 0);
            let n_expect = Vec3::new(b, 0.0, (r * r - b * b).sqrt()) / r;
            assert!((si.n - n_expect).length() < 1e-4, "outward normal");
            assert!((si.uv.y - h / 2.0).abs() < 1e-5, "v runs from p0 to p1");
            assert!(si.dp_dv.dot(Vec3::Y) > 1.99);
        }
        // Beyond the ends and beside the tube: no hit.
        assert!(c
            .intersect(&Ray::new(Vec3::new(0.0, 2.1, 4.0), -Vec3::Z))
            .is_none());
        assert!(c
            .intersect(&Ray::new(Vec3::new(0.0, -0.1, 4.0), -Vec3::Z))
            .is_none());
        assert!(c
            .intersect(&Ray::new(Vec3::new(0.51, 1.0, 4.0), -Vec3::Z))
            .is_none());
        // Along the axis, inside: no caps, no hit.
        assert!(c
            .intersect(&Ray::new(Vec3::new(0.1, -1.0, 0.0), Vec3::Y))
            .is_none());
        // From inside, the wall at distance r; the normal still points out.
        let inside = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::X);
        let t = c.intersect(&inside).unwrap();
        assert!((t - r).abs() < 1e-6);
        assert!((c.interaction(&inside, t, 0).n - Vec3::X).length() < 1e-5);
        // tmax short of the wall.
        assert!(c
            .intersect(&Ray {
                tmax: 0.49,
                ..inside
            })
            .is_none());
        // Ray passing the near wall above the top end hits the far wall inside.
        let slant = Ray::new(
            Vec3::new(0.0, 2.6, 1.5),
            Vec3::new(0.0, -1.0, -2.0).normalize(),
        );
        let t = c.intersect(&slant).unwrap();
        let p = slant.at(t);
        assert!(
            (p.z + 0.5).abs() < 1e-4 && p.y > 0.0 && p.y < 2.0,
            "far wall at {p}"
        );
        let f = Cylinder::new(Vec3::ZERO, Vec3::Y, r, Mat4::IDENTITY, true).unwrap();
        let si = f.interaction(&inside, r, 0);
        assert!(
            (si.n + Vec3::X).length() < 1e-5,
            "flip_normals points inward"
        );
    }

    /// u = 0 lies along the frame's s of Mitsuba's coordinate system
    /// around the default axis +z: s = (1, 0, 0), so φ is the usual angle.
    #[test]
    fn default_axis_parameterization() {
        let c = Cylinder::new(Vec3::ZERO, Vec3::Z, 1.0, Mat4::IDENTITY, false).unwrap();
        let ray = Ray::new(Vec3::new(0.0, 3.0, 0.25), -Vec3::Y);
        let si = c.interaction(&ray, c.intersect(&ray).unwrap(), 0);
        assert!((si.uv - Vec2::new(0.25, 0.25)).length() < 1e-5);
        assert!(
            (si.sh_frame.s + Vec3::X).length() < 1e-5,
            "s runs around +z"
        );
        assert!((si.dp_du.length() - 2.0 * PI).abs() < 1e-4);
    }

    /// Random rays through a rotated, scaled, moved tube: every hit lies on
    /// the tube (distance r from the world axis, between the ends), and
    /// brute-force marching along the ray finds no earlier crossing.
    #[test]
    fn transformed_hits_lie_on_the_tube() {
        let to_world = Mat4::from_translation(Vec3::new(0.3, -0.2, 1.0))
            * Mat4::from_rotation_x(0.7)
            * Mat4::from_scale(Vec3::splat(1.5));
        let (p0, p1, r) = (Vec3::new(0.1, 0.2, -0.5), Vec3::new(-0.4, 0.6, 0.9), 0.3);
        let c = Cylinder::new(p0, p1, r, to_world, false).unwrap();
        let (a, b) = (to_world.transform_point3(p0), to_world.transform_point3(p1));
        let (rw, axis) = (r * 1.5, (b - a).normalize());
        let dist = |p: Vec3| {
            let q = p - a;
            (
                (q - axis * q.dot(axis)).length(),
                q.dot(axis) / (b - a).length(),
            )
        };
        let (lo, hi) = c.bounds();
        let mut rng = Pcg32::new(3, 7);
        let mut hits = 0;
        for _ in 0..400 {
            let mut u = || rng.next_f32();
            let o = Vec3::new(u() * 6.0 - 3.0, u() * 6.0 - 3.0, u() * 6.0 - 2.0);
            let target = a + (b - a) * u() + Vec3::new(u() - 0.5, u() - 0.5, u() - 0.5) * 0.8;
            let ray = Ray::new(o, (target - o).normalize());
            // brute force: first sign change of the radial distance inside the ends
            let mut first = None;
            let steps = 20000;
            let (mut prev_t, mut prev) = (0.0f32, dist(o));
            for k in 1..=steps {
                let t = k as f32 * 10.0 / steps as f32;
                let cur = dist(ray.at(t));
                let inside_ends = |v: f32| (0.0..=1.0).contains(&v);
                if (prev.0 - rw) * (cur.0 - rw) <= 0.0
                    && (inside_ends(prev.1) || inside_ends(cur.1))
                {
                    first = Some((prev_t + t) / 2.0);
                    break;
                }
                (prev_t, prev) = (t, cur);
            }
            let got = c.intersect(&ray);
            match (got, first) {
                (Some(t), Some(f)) => {
                    hits += 1;
                    assert!((t - f).abs() < 2e-3, "{t} vs {f}");
                    let (d, v) = dist(ray.at(t));
                    assert!((d - rw).abs() < 1e-4 && (-1e-4..=1.0001).contains(&v));
                    let p = ray.at(t);
                    assert!(p.cmpge(lo - 1e-4).all() && p.cmple(hi + 1e-4).all());
                    let si = c.interaction(&ray, t, 0);
                    let q = si.p - a;
                    let radial = (q - axis * q.dot(axis)).normalize();
                    assert!((si.n - radial).length() < 1e-3, "outward normal");
                }
                (None, None) => {}
                // grazing rays may differ between marching and the quadratic
                (g, f) => {
                    let t = g.or(f).unwrap();
                    assert!(
                        (dist(ray.at(t)).0 - rw).abs() < 2e-3,
                        "grazing only: {g:?} {f:?}"
                    );
                }
            }
        }
        assert!(hits > 100, "{hits} hits");
    }

    /// The loader reads p0, p1, radius, to_world and flip_normals, and
    /// refuses bad values with their location.
    #[test]
    fn loader_reads_parameters_and_refuses_bad_ones() {
        use crate::geometry::Shape;
        use crate::loader::load_test_scene as load;
        let l = load(
            r#"<shape type="cylinder"><point name="p0" x="1" y="0" z="0"/><point name="p1" x="1" y="3" z="0"/>
<float name="radius" value="0.25"/><boolean name="flip_normals" value="true"/>
<transform name="to_world"><scale value="2"/></transform></shape>"#,
        )
        .unwrap();
        let Shape::Cylinder(c) = &l.scene.shapes[0] else {
            panic!("a cylinder")
        };
        assert!((c.radius - 0.5).abs() < 1e-6 && (c.length - 6.0).abs() < 1e-5);
        assert!(c.flip_normals);
        let (lo, hi) = c.bounds();
        assert!((lo - Vec3::new(1.5, 0.0, -0.5)).length() < 1e-5, "{lo}");
        assert!((hi - Vec3::new(2.5, 6.0, 0.5)).length() < 1e-5, "{hi}");
        let err = |body: &str| load(body).err().expect("an error").to_string();
        let e = err(r#"<shape type="cylinder"><float name="radius" value="-1"/></shape>"#);
        assert!(e.contains("test.xml:3") && e.contains("radius"), "{e}");
        let e = err(r#"<shape type="cylinder"><point name="p0" x="0" y="0" z="1"/></shape>"#);
        assert!(e.contains("must differ"), "{e}");
        let e = err(
            r#"<shape type="cylinder"><transform name="to_world"><scale x="1" y="2" z="1"/></transform></shape>"#,
        );
        assert!(e.contains("rotation, uniform scale"), "{e}");
        let e = err(
            r#"<shape type="cylinder"><transform name="to_world"><scale x="-1" y="1" z="1"/></transform></shape>"#,
        );
        assert!(e.contains("mirroring"), "{e}");
    }

    /// Sampled positions lie on the tube with outward normals, their uv
    /// gives back the point, and their mean is the axis midpoint.
    #[test]
    fn sample_position_on_the_surface() {
        let c = Cylinder::new(
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 3.0),
            0.5,
            Mat4::IDENTITY,
            false,
        )
        .unwrap();
        let mut rng = Pcg32::new(1, 1);
        let mut mean = Vec3::ZERO;
        let n = 20000;
        for _ in 0..n {
            let u = Vec2::new(rng.next_f32(), rng.next_f32());
            let (ps, uv) = c.sample_position_uv(u);
            let radial = Vec3::new(ps.p.x - 1.0, ps.p.y, 0.0);
            assert!((radial.length() - 0.5).abs() < 1e-5);
            assert!((ps.n - radial / 0.5).length() < 1e-4);
            assert!((uv.y - ps.p.z / 3.0).abs() < 1e-5);
            assert!((ps.pdf * 2.0 * PI * 0.5 * 3.0 - 1.0).abs() < 1e-5);
            mean += ps.p / n as f32;
        }
        assert!((mean - Vec3::new(1.0, 0.0, 1.5)).length() < 0.02, "{mean}");
    }
}
