//! Round uniform cubic B-spline curves (Mitsuba `bsplinecurve`, Embree's
//! round B-spline curves): hollow tubes swept by a sphere whose centre
//! `c(v)` and radius `r(v)` are the uniform cubic B-spline of the control
//! points and of their radii. Every four consecutive control points
//! `P₀..P₃` of a curve make one span, `v ∈ [0, 1]`:
//! `c(v) = ((1−v)³P₀ + (3v³−6v²+4)P₁ + (−3v³+3v²+3v+1)P₂ + v³P₃)/6`
//! (the same basis for `r`). The tubes are open: no end caps (Mitsuba's
//! convention; a radius of 0 at the ends closes them).
//!
//! ## Method and tolerance (what differs from Mitsuba)
//! Mitsuba hands the spans to Embree's curve intersector. Here each span
//! is tessellated into `n` round linear pieces (the convex hull of the
//! spheres at `v = k/n` and `(k+1)/n`, intersected exactly as in
//! [`super::linearcurve`]). The hull of two spheres is the union of the
//! spheres whose centre and radius interpolate linearly, so the surface
//! lies within `max |(c, r)_spline − (c, r)_linear| ≤ h²/8 · max |(c, r)''|`
//! of the true sweep (`h = 1/n`, the chord error bound; `(c, r)''` is
//! linear in `v`, so its maximum norm is at `v = 0` or `1`:
//! `|P₀ − 2P₁ + P₂|` or `|P₁ − 2P₂ + P₃|`, positions and radii summed).
//! `n` is the smallest with that bound below `1e-4 · max(span chord, max
//! radius)`, at most 256 (a span needing more stays above the tolerance).
//! Joint spheres between pieces count only where they are outside the
//! neighbouring piece (so a ray inside a tube meets no inner disks), and
//! the open ends reject hits on the first and last piece's outer caps.
//! Backfaces are culled, as Mitsuba does for Embree's curves: a ray
//! starting inside a tube does not hit it.
//!
//! At a hit `x`, the spline parameter `v` is that of the closest point of
//! the centre line, `f(v) = (x − c)·c' = 0`, found by Newton steps from
//! the piece's own parameter (this, not the touching sphere's
//! `(x − c)·c' + r r' = 0`, is what matches Mitsuba's renders: measured on
//! the reference scene `bsplinecurve`, whose copper highlights move with
//! the choice), and the normal, uv and partials follow Mitsuba 3.9.1 at
//! that `v`:
//! `n = normalize((|c'|² − (x − c)·c'')(x − c) − r r' c')`; with the unit
//! tangent `T`, `v_rot` = `+z` made orthogonal to `T` (`+y` when `T = ±z`)
//! and `v_rad = v_rot × T`, `u = atan2(v_rot·ρ, v_rad·ρ)/2π ∈ [0, 1)` for
//! `ρ = normalize(x − c)`; `v = (v + span)/spans` (spans numbered over all
//! curves of the file in order); `dp_du = 2π r T × rad(u)`, `dp_dv` from
//! the Frenet frame (curvature κ, torsion τ) as Mitsuba's `partials`. The
//! shading frame's `s` runs around the curve.
//!
//! ## File format (Mitsuba's, as [`super::linearcurve`])
//! Text, one control point `x y z radius` per line, blank lines between
//! curves, each curve at least four control points (`m` points give
//! `m − 3` spans). `to_world` moves the positions only: radii are not
//! scaled. Errors name the file and line (bad numbers, a non-finite or
//! negative radius, a curve of fewer than four points, no point at all).
//! Curves cannot be area emitters: such a scene is an error.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | required | the curve file |
//! | `to_world` | transform | identity | moves the control points (not the radii) |
//!
//! ```xml
//! <shape type="bsplinecurve">
//!     <string name="filename" value="hair.txt"/>
//!     <bsdf type="roughconductor"/>
//! </shape>
//! ```

use super::linearcurve::{
    curve_azimuth, curve_frame, non_finite, read_curve_file, round_cone_hit, CurveFile,
};
use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample};
use crate::error::SceneError;
use crate::math::Frame;
use crate::xml::Props;
use glam::{DVec3, Mat4, Vec2, Vec3, Vec4};
use std::f32::consts::PI;

/// Relative geometric tolerance of the tessellation (module docs).
pub const TOLERANCE: f32 = 1e-4;
/// Most pieces per span.
pub const MAX_PIECES: usize = 256;

/// `<shape type="bsplinecurve">` (parameters in the table above);
/// `to_world` and `flip_normals` are read by the shape family.
pub(crate) fn from_props(
    p: &Props,
    to_world: Mat4,
    flip: bool,
) -> Result<BSplineCurve, SceneError> {
    let (path, file) = read_curve_file(p, flip, 4)?;
    BSplineCurve::new(&file, to_world).ok_or_else(|| non_finite(p, &path))
}

/// B-spline basis at `v` and its first and second derivatives.
fn basis(v: f32) -> ([f32; 4], [f32; 4], [f32; 4]) {
    let (v2, v3) = (v * v, v * v * v);
    let b = [
        (1.0 - v).powi(3) / 6.0,
        (3.0 * v3 - 6.0 * v2 + 4.0) / 6.0,
        (-3.0 * v3 + 3.0 * v2 + 3.0 * v + 1.0) / 6.0,
        v3 / 6.0,
    ];
    let d = [
        -(1.0 - v).powi(2) / 2.0,
        (3.0 * v2 - 4.0 * v) / 2.0,
        (-3.0 * v2 + 2.0 * v + 1.0) / 2.0,
        v2 / 2.0,
    ];
    let dd = [1.0 - v, 3.0 * v - 2.0, 1.0 - 3.0 * v, v];
    (b, d, dd)
}

/// One round linear piece of a span: spline parameters `v0..v1` and the
/// end spheres `(centre, radius)`.
#[derive(Clone, Copy, Debug)]
struct Piece {
    span: u32,
    v0: f32,
    v1: f32,
    a: Vec4,
    b: Vec4,
    /// A piece of the same curve before (`true`) or an open end.
    has_prev: bool,
    has_next: bool,
}

/// Round B-spline curves in world space.
#[derive(Clone, Debug)]
pub struct BSplineCurve {
    /// Control points: world position and radius.
    pub points: Vec<Vec4>,
    /// Index of the first control point of each span.
    pub spans: Vec<u32>,
    /// For each span, whether it is its curve's first and last span.
    ends: Vec<(bool, bool)>,
    pieces: Vec<Piece>,
    area: f32,
}

impl BSplineCurve {
    /// The curves of `file` (at least four points each), positions moved
    /// by `to_world` (radii kept). `None` if a moved position is not finite.
    pub fn new(file: &CurveFile, to_world: Mat4) -> Option<Self> {
        let points: Vec<Vec4> = file
            .points
            .iter()
            .map(|p| to_world.transform_point3(p.truncate()).extend(p.w))
            .collect();
        let mut spans = Vec::new();
        let mut ends = Vec::new();
        for (i, &start) in file.curve_starts.iter().enumerate() {
            let end = file
                .curve_starts
                .get(i + 1)
                .copied()
                .unwrap_or(points.len());
            let n = end - start - 3;
            for k in 0..n {
                spans.push((start + k) as u32);
                ends.push((k == 0, k + 1 == n));
            }
        }
        Self::build(points, spans, ends)
    }

    fn build(points: Vec<Vec4>, spans: Vec<u32>, ends: Vec<(bool, bool)>) -> Option<Self> {
        if !points.iter().all(|p| p.is_finite()) {
            return None;
        }
        let mut out = Self {
            points,
            spans,
            ends,
            pieces: Vec::new(),
            area: 0.0,
        };
        for s in 0..out.spans.len() {
            let n = out.piece_count(s);
            let (first, last) = out.ends[s];
            for k in 0..n {
                let (v0, v1) = (k as f32 / n as f32, (k + 1) as f32 / n as f32);
                let (a, b) = (out.eval(s, v0).0, out.eval(s, v1).0);
                let slant =
                    ((b.truncate() - a.truncate()).length_squared() + (b.w - a.w).powi(2)).sqrt();
                out.area += PI * (a.w + b.w) * slant;
                out.pieces.push(Piece {
                    span: s as u32,
                    v0,
                    v1,
                    a,
                    b,
                    has_prev: !(first && k == 0),
                    has_next: !(last && k + 1 == n),
                });
            }
        }
        Some(out)
    }

    /// Pieces of span `s` for the tolerance (module docs).
    fn piece_count(&self, s: usize) -> usize {
        let k = self.spans[s] as usize;
        let p = &self.points[k..k + 4];
        let second = |a: Vec4, b: Vec4, c: Vec4| {
            let d = a - 2.0 * b + c;
            d.truncate().length() + d.w.abs()
        };
        let m = second(p[0], p[1], p[2]).max(second(p[1], p[2], p[3]));
        let chord = (self.eval(s, 1.0).0.truncate() - self.eval(s, 0.0).0.truncate()).length();
        let rmax = p.iter().map(|q| q.w).fold(0.0f32, f32::max);
        let tol = TOLERANCE * chord.max(rmax);
        if !(tol > 0.0) {
            return 1;
        }
        // h²/8 · m ≤ tol  ⇔  n ≥ sqrt(m / (8 tol))
        ((m / (8.0 * tol)).sqrt().ceil() as usize).clamp(1, MAX_PIECES)
    }

    /// Centre and radius at `v` of span `s`, with first and second
    /// derivatives (each `xyz` position, `w` radius).
    pub fn eval(&self, s: usize, v: f32) -> (Vec4, Vec4, Vec4) {
        let k = self.spans[s] as usize;
        let p = &self.points[k..k + 4];
        let (b, d, dd) = basis(v);
        let sum = |w: [f32; 4]| (0..4).map(|i| p[i] * w[i]).sum::<Vec4>();
        (sum(b), sum(d), sum(dd))
    }

    /// The curves moved by the similarity `m` (an instance's transform),
    /// radii scaled by its scale factor; `None` if not finite.
    pub fn transformed(&self, m: Mat4) -> Option<Self> {
        let scale = m.transform_vector3(Vec3::X).length();
        let points = self
            .points
            .iter()
            .map(|p| m.transform_point3(p.truncate()).extend(p.w * scale))
            .collect();
        Self::build(points, self.spans.clone(), self.ends.clone())
    }

    /// Number of round linear pieces (BVH primitives).
    pub fn piece_count_total(&self) -> usize {
        self.pieces.len()
    }

    /// Number of spline spans.
    pub fn span_count(&self) -> usize {
        self.spans.len()
    }

    /// Bounds of piece `prim`: the boxes of its two end spheres.
    pub fn bounds(&self, prim: usize) -> (Vec3, Vec3) {
        let Piece { a, b, .. } = self.pieces[prim];
        let (pa, pb) = (a.truncate(), b.truncate());
        ((pa - a.w).min(pb - b.w), (pa + a.w).max(pb + b.w))
    }

    /// Lateral area of the pieces' cone bands (an approximation of the
    /// tube's area; curves do not emit).
    pub fn surface_area(&self) -> f32 {
        self.area
    }

    /// Hit distance in `(0, ray.tmax)` with piece `prim` (module docs).
    #[inline]
    pub fn intersect(&self, prim: usize, ray: &Ray) -> Option<f32> {
        let pc = &self.pieces[prim];
        let (o, d) = (ray.o.as_dvec3(), ray.d.as_dvec3());
        let (pa, ra) = (pc.a.truncate().as_dvec3(), pc.a.w as f64);
        let (pb, rb) = (pc.b.truncate().as_dvec3(), pc.b.w as f64);
        let t = round_cone_hit(o, d, pa, ra, pb, rb)?;
        let tf = t as f32;
        if !(t < ray.tmax as f64 && tf > 0.0 && tf < ray.tmax) {
            return None;
        }
        let ba = pb - pa;
        let delta = ra - rb;
        if ba.length_squared() - delta * delta > 0.0 {
            let x = o + d * t;
            if (x - pa).dot(ba) < ra * delta {
                // on the start sphere's outer cap
                if !pc.has_prev || self.inside(prim - 1, x) {
                    return None;
                }
            } else if (x - pb).dot(ba) > rb * delta && (!pc.has_next || self.inside(prim + 1, x)) {
                return None;
            }
        }
        Some(tf)
    }

    /// Whether `x` lies strictly inside piece `prim` (relative margin 1e-4).
    fn inside(&self, prim: usize, x: DVec3) -> bool {
        let pc = &self.pieces[prim];
        let (pa, ra) = (pc.a.truncate().as_dvec3(), pc.a.w as f64);
        let (pb, rb) = (pc.b.truncate().as_dvec3(), pc.b.w as f64);
        let ba = pb - pa;
        let delta = ra - rb;
        let d2 = ba.length_squared() - delta * delta;
        let s = if d2 > 0.0 {
            (((x - pa).dot(ba) - ra * delta) / d2).clamp(0.0, 1.0)
        } else if ra >= rb {
            0.0
        } else {
            1.0
        };
        let r = ra + s * (rb - ra);
        (x - pa.lerp(pb, s)).length() < r * (1.0 - 1e-4)
    }

    /// The spline parameter of the centre line's point closest to `x` on
    /// piece `prim`: the piece's own, refined by Newton steps (module docs).
    fn touching(&self, prim: usize, x: Vec3) -> f32 {
        let pc = &self.pieces[prim];
        let (pa, ra) = (pc.a.truncate(), pc.a.w);
        let (pb, rb) = (pc.b.truncate(), pc.b.w);
        let ba = pb - pa;
        let delta = ra - rb;
        let d2 = ba.length_squared() - delta * delta;
        let s = if d2 > 0.0 {
            (((x - pa).dot(ba) - ra * delta) / d2).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let span = pc.span as usize;
        let mut v = pc.v0 + s * (pc.v1 - pc.v0);
        for _ in 0..4 {
            let (c, dc, ddc) = self.eval(span, v);
            let q = x - c.truncate();
            let f = q.dot(dc.truncate());
            let df = -dc.truncate().length_squared() + q.dot(ddc.truncate());
            if !(df.abs() > 1e-12) {
                break;
            }
            v = (v - f / df).clamp(0.0, 1.0);
        }
        v
    }

    /// Surface interaction at distance `t` on piece `prim`.
    pub fn interaction(&self, ray: &Ray, t: f32, prim: u32, shape: u32) -> SurfaceInteraction {
        let p = ray.at(t);
        let span = self.pieces[prim as usize].span as usize;
        let v = self.touching(prim as usize, p);
        let (c4, dc4, ddc4) = self.eval(span, v);
        let (c, dc, ddc) = (c4.truncate(), dc4.truncate(), ddc4.truncate());
        let (r, dr) = (c4.w, dc4.w);
        let rad_vec = p - c;
        let tangent = dc.normalize_or(Vec3::Z);
        let n = ((dc.length_squared() - rad_vec.dot(ddc)) * rad_vec - (dr * r) * dc)
            .try_normalize()
            .or_else(|| rad_vec.try_normalize())
            .unwrap_or_else(|| Frame::from_normal(tangent).s);
        let (v_rot, v_rad) = curve_frame(tangent);
        let u = curve_azimuth(v_rot, v_rad, rad_vec.normalize_or(n));
        let count = self.spans.len() as f32;
        let uv = Vec2::new(u / (2.0 * PI), (v + span as f32) / count);
        let rad = u.cos() * v_rad + u.sin() * v_rot;
        let dp_du = 2.0 * PI * r * tangent.cross(rad);
        // Frenet frame (Mitsuba's partials)
        let norm_dc = dc.length();
        let cr = dc.cross(ddc);
        let mut kappa = cr.length() / (norm_dc * norm_dc * norm_dc);
        let k3 = self.third(span);
        let mut tau = if cr.length() < 1e-6 || k3.length() < 1e-6 {
            0.0
        } else {
            k3.dot(cr) / cr.length_squared()
        };
        let (fn_, fb) = if kappa.is_finite() && kappa >= f32::EPSILON {
            let fnn = cr.cross(dc).normalize();
            (fnn, tangent.cross(fnn).normalize())
        } else {
            kappa = 0.0;
            tau = 0.0;
            let f = Frame::from_normal(tangent);
            (f.s, f.t)
        };
        let (cos_t, sin_t) = (fn_.dot(rad), fb.dot(rad));
        let radv = norm_dc * cos_t * (-kappa * tangent + tau * fb) - norm_dc * sin_t * tau * fn_;
        let dp_dv = count * (dc + dr * rad + r * radv);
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
            prim,
        }
    }

    /// Third derivative of span `s`'s centre (constant).
    fn third(&self, s: usize) -> Vec3 {
        let k = self.spans[s] as usize;
        let p = &self.points[k..k + 4];
        (-p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]).truncate()
    }

    /// Curves are not sampled by area (they cannot emit): the first
    /// control point with an arbitrary normal and zero density.
    pub fn sample_position(&self, _u: Vec2) -> PositionSample {
        PositionSample {
            p: self.points[0].truncate(),
            n: Vec3::Z,
            pdf: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::cylinder::Cylinder;
    use crate::math::Pcg32;

    fn curve(text: &str) -> BSplineCurve {
        BSplineCurve::new(&CurveFile::parse(text, 4).unwrap(), Mat4::IDENTITY).unwrap()
    }

    fn closest(c: &BSplineCurve, ray: &Ray) -> Option<(f32, u32)> {
        (0..c.piece_count_total())
            .filter_map(|k| c.intersect(k, ray).map(|t| (t, k as u32)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// The basis by hand: at v = 0 the weights are (1, 4, 1, 0)/6, at
    /// v = 1/2 (1, 23, 23, 1)/48; derivatives at 0: (−1, 0, 1, 0)/2;
    /// second derivative at 0: (1, −2, 1, 0).
    #[test]
    fn basis_by_hand() {
        let close = |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
        let (b, d, dd) = basis(0.0);
        assert!(close(b, [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0]));
        assert!(close(d, [-0.5, 0.0, 0.5, 0.0]));
        assert!(close(dd, [1.0, -2.0, 1.0, 0.0]));
        let (b, _, _) = basis(0.5);
        assert!(close(b, [1.0 / 48.0, 23.0 / 48.0, 23.0 / 48.0, 1.0 / 48.0]));
        let (b, d, _) = basis(1.0);
        assert!(close(b, [0.0, 1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0]));
        assert!(close(d, [0.0, -0.5, 0.0, 0.5]));
        // A point of a span from those weights: P = (0,0,0), (1,2,0), (3,2,1), (4,0,1)
        let c = curve("0 0 0 0.1\n1 2 0 0.2\n3 2 1 0.3\n4 0 1 0.1\n");
        let (p, _, _) = c.eval(0, 0.5);
        let expect = (Vec4::new(0.0, 0.0, 0.0, 0.1)
            + 23.0 * Vec4::new(1.0, 2.0, 0.0, 0.2)
            + 23.0 * Vec4::new(3.0, 2.0, 1.0, 0.3)
            + Vec4::new(4.0, 0.0, 1.0, 0.1))
            / 48.0;
        assert!((p - expect).length() < 1e-6, "{p} vs {expect}");
    }

    /// Collinear evenly spaced control points of constant radius: the
    /// spline's centre runs uniformly from (P₀+4P₁+P₂)/6 = P₁ to P_{m−2}, a
    /// straight open tube: hits agree with the analytic [`Cylinder`] from
    /// P₁ to P_{m−2}, normals are radial, v is the axis fraction.
    #[test]
    fn collinear_points_are_a_cylinder() {
        let dir = Vec3::new(1.0, 0.3, -0.2);
        let pts: Vec<Vec3> = (0..6)
            .map(|k| Vec3::new(-0.4, 0.1, 0.2) + dir * k as f32 * 0.3)
            .collect();
        let r = 0.15;
        let text: String = pts
            .iter()
            .map(|p| format!("{} {} {} {r}\n", p.x, p.y, p.z))
            .collect();
        let c = curve(&text);
        assert_eq!(c.span_count(), 3);
        let (p1, p4) = (pts[1], pts[4]);
        let cyl = Cylinder::new(p1, p4, r, Mat4::IDENTITY, false).unwrap();
        let mut rng = Pcg32::new(5, 7);
        let mut hits = 0;
        for _ in 0..2000 {
            let mut u = || rng.next_f32() * 2.0 - 1.0;
            let o = p1.lerp(p4, 0.5) + Vec3::new(u(), u(), u()).normalize() * 3.0;
            let target = p1.lerp(p4, 0.5 + 0.7 * u()) + Vec3::new(u(), u(), u()) * 0.2;
            let ray = Ray::new(o, (target - o).normalize());
            let expect = cyl.intersect(&ray);
            let got = closest(&c, &ray);
            match (got, expect) {
                (Some((g, prim)), Some(e)) => {
                    // the cylinder's backface (seen through an open end) is culled here
                    assert!((g - e).abs() < 1e-4, "{g} vs {e}");
                    hits += 1;
                    let si = c.interaction(&ray, g, prim, 0);
                    let ax = p4 - p1;
                    let s = (si.p - p1).dot(ax) / ax.length_squared();
                    let n = (si.p - p1.lerp(p4, s)).normalize();
                    assert!((si.n - n).length() < 1e-3, "{} vs {n}", si.n);
                    assert!((si.uv.y - s).abs() < 1e-3, "v {} vs {s}", si.uv.y);
                }
                (None, None) => {}
                (None, Some(e)) => {
                    // only a hit on the inner wall, through an open end
                    let x = ray.at(e);
                    let ax = (p4 - p1).normalize();
                    let n = (x - p1) - ax * (x - p1).dot(ax);
                    assert!(n.dot(ray.d) > 0.0, "missed a front hit at {e}");
                }
                (g, e) => panic!("{g:?} vs {e:?} for {ray:?}"),
            }
        }
        assert!(hits > 500, "{hits}");
        let inside = Ray::new(p1.lerp(p4, 0.5), Vec3::Z);
        assert!(closest(&c, &inside).is_none(), "culled from inside");
        // along the axis through an open end: nothing (no caps, inner joints hidden)
        let along = Ray::new(p1 - dir * 2.0, dir.normalize());
        assert!(closest(&c, &along).is_none());
    }

    /// A bent span with varying radius: every hit lies on the sweep of the
    /// spline's spheres within the tolerance, measured independently by
    /// the signed distance `min_v |x − c(v)| − r(v)` over a fine grid of v
    /// (from the basis evaluated here by hand); v is the grid's closest
    /// centre-line point and the normal Mitsuba's formula at it.
    #[test]
    fn bent_span_lies_on_the_sphere_sweep() {
        let ctrl = [
            Vec4::new(0.0, 0.0, 0.0, 0.05),
            Vec4::new(0.6, 1.2, 0.0, 0.3),
            Vec4::new(1.4, -0.4, 0.3, 0.1),
            Vec4::new(2.0, 0.8, 0.0, 0.2),
        ];
        let text: String = ctrl
            .iter()
            .map(|p| format!("{} {} {} {}\n", p.x, p.y, p.z, p.w))
            .collect();
        let c = curve(&text);
        let hand = |v: f32| {
            let w = [
                (1.0 - v).powi(3),
                3.0 * v * v * v - 6.0 * v * v + 4.0,
                -3.0 * v * v * v + 3.0 * v * v + 3.0 * v + 1.0,
                v * v * v,
            ];
            (0..4).map(|i| ctrl[i] * w[i]).sum::<Vec4>() / 6.0
        };
        let grid: Vec<Vec4> = (0..=4000).map(|k| hand(k as f32 / 4000.0)).collect();
        let sdf = |x: Vec3| {
            grid.iter()
                .map(|s| (x - s.truncate()).length() - s.w)
                .fold(f32::INFINITY, f32::min)
        };
        let mut rng = Pcg32::new(3, 1);
        let mut hits = 0;
        for _ in 0..300 {
            let mut u = || rng.next_f32() * 2.0 - 1.0;
            let o = Vec3::new(1.0 + 2.0 * u(), 3.0 * u(), 3.0);
            let target = hand(0.5 + 0.45 * u()).truncate() + Vec3::new(u(), u(), u()) * 0.3;
            let ray = Ray::new(o, (target - o).normalize());
            if let Some((t, prim)) = closest(&c, &ray) {
                let x = ray.at(t);
                let si = c.interaction(&ray, t, prim, 0);
                // the open ends: skip hits near the end discs
                if si.uv.y < 0.02 || si.uv.y > 0.98 {
                    continue;
                }
                hits += 1;
                assert!(sdf(x).abs() < 1e-3, "on the sweep: {}", sdf(x));
                // the closest centre-line point's v from the grid
                let (kbest, _) = grid
                    .iter()
                    .enumerate()
                    .map(|(k, s)| (k, (x - s.truncate()).length()))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                let vb = kbest as f32 / 4000.0;
                assert!((si.uv.y - vb).abs() < 5e-3, "v {} vs {vb}", si.uv.y);
                // Mitsuba's normal (|c'|² − (x − c)·c'')(x − c) − r r' c' at
                // the grid's v, derivatives by central differences of the
                // hand basis (exact for a cubic up to rounding)
                let h = 1e-2;
                let v = vb.clamp(h, 1.0 - h);
                let (c, cm, cp) = (hand(v), hand(v - h), hand(v + h));
                let d1 = (cp - cm) / (2.0 * h);
                let d2 = (cp - 2.0 * c + cm) / (h * h);
                let q = x - c.truncate();
                let n = ((d1.truncate().length_squared() - q.dot(d2.truncate())) * q
                    - c.w * d1.w * d1.truncate())
                .normalize();
                assert!((si.n - n).length() < 3e-2, "{} vs {n}", si.n);
                assert!(si.n.dot(ray.d) < 0.0);
            }
        }
        assert!(hits > 60, "{hits}");
    }

    /// The u convention at a known point (tangent +x: v_rot = +z, v_rad = +y);
    /// v over spans of all curves; to_world moves positions, not radii.
    #[test]
    fn parameterization_and_layout() {
        let text = "0 0 0 0.1\n1 0 0 0.1\n2 0 0 0.1\n3 0 0 0.1\n4 0 0 0.1\n\n0 5 0 0.2\n0 5 1 0.2\n0 5 2 0.2\n0 5 3 0.2\n";
        let f = CurveFile::parse(text, 4).unwrap();
        let c = BSplineCurve::new(&f, Mat4::from_scale(Vec3::splat(2.0))).unwrap();
        assert_eq!(c.spans, vec![0, 1, 5]);
        assert_eq!(c.points[1], Vec4::new(2.0, 0.0, 0.0, 0.1));
        // first curve's centre runs x = 2..6 over its two spans; hit x = 3 from +z
        let ray = Ray::new(Vec3::new(3.0, 0.0, 5.0), -Vec3::Z);
        let (t, prim) = closest(&c, &ray).unwrap();
        assert!((t - 4.9).abs() < 1e-4, "{t}");
        let si = c.interaction(&ray, t, prim, 0);
        assert!((si.n - Vec3::Z).length() < 1e-4);
        assert!(
            (si.uv - Vec2::new(0.25, 0.5 / 3.0)).length() < 1e-4,
            "{}",
            si.uv
        );
        // dp_du = 2π r T × rad = 2π·0.1·(x × z)
        assert!(
            (si.dp_du - 0.2 * PI * -Vec3::Y).length() < 1e-3,
            "{}",
            si.dp_du
        );
        // second curve (tangent +z: v_rot = +y, v_rad = +x), hit from +x at z = 3
        let ray = Ray::new(Vec3::new(5.0, 10.0, 3.0), -Vec3::X);
        let (t, prim) = closest(&c, &ray).unwrap();
        assert!((t - 4.8).abs() < 1e-4, "{t}");
        let si = c.interaction(&ray, t, prim, 0);
        // z = 3 is v = 0.5 of the curve's only span: global v = (0.5 + 2)/3
        assert!(
            (si.uv - Vec2::new(0.0, 2.5 / 3.0)).length() < 1e-4,
            "{}",
            si.uv
        );
    }

    /// An instance's similarity scales the radii with the geometry: the
    /// straight tube x = 1..3, r = 0.1 scaled by 2 and moved by +y is
    /// x = 2..6, y = 1, r = 0.2 (hit from +z at x = 4: t = 5 − 0.2).
    #[test]
    fn instance_transform_scales_radii() {
        let c = curve("0 0 0 0.1\n1 0 0 0.1\n2 0 0 0.1\n3 0 0 0.1\n4 0 0 0.1\n");
        let m = Mat4::from_translation(Vec3::Y) * Mat4::from_scale(Vec3::splat(2.0));
        let moved = c.transformed(m).unwrap();
        let ray = Ray::new(Vec3::new(4.0, 1.0, 5.0), -Vec3::Z);
        let (t, prim) = closest(&moved, &ray).unwrap();
        assert!((t - 4.8).abs() < 1e-4, "{t}");
        let si = moved.interaction(&ray, t, prim, 0);
        assert!((si.uv.y - 0.5).abs() < 1e-4, "{}", si.uv);
        assert!(closest(&moved, &Ray::new(Vec3::new(7.0, 1.0, 5.0), -Vec3::Z)).is_none());
    }

    #[test]
    fn loader_and_hostile_files() {
        use crate::geometry::Shape;
        use crate::loader::load_test_scene as load;
        let dir =
            std::env::temp_dir().join(format!("fabricgen-bsplinecurve-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let shape = |name: &str, body: &str, extra: &str| {
            let f = dir.join(name);
            std::fs::write(&f, body).unwrap();
            format!(
                "<shape type=\"bsplinecurve\"><string name=\"filename\" value=\"{}\"/>{extra}</shape>",
                f.display()
            )
        };
        let l = load(&shape(
            "good.txt",
            "0 0 0 .1\n1 1 0 .1\n2 0 0 .1\n3 1 0 .1\n4 0 0 .1\n",
            "",
        ))
        .unwrap();
        let Shape::BSplineCurve(c) = &l.scene.shapes[0] else {
            panic!("a B-spline curve")
        };
        assert_eq!(c.span_count(), 2);
        let e = load(&shape(
            "three.txt",
            "0 0 0 .1\n1 1 0 .1\n2 0 0 .1\n\n0 0 0 .1\n1 1 0 .1\n2 0 0 .1\n3 0 0 .1\n",
            "",
        ))
        .err()
        .unwrap()
        .to_string();
        assert!(
            e.contains("three.txt") && e.contains("line 1") && e.contains("at least 4"),
            "{e}"
        );
        let e = load(&shape(
            "nan.txt",
            "0 0 0 .1\n1 1 0 .1\n2 0 0 nan\n3 0 0 .1\n",
            "",
        ))
        .err()
        .unwrap()
        .to_string();
        assert!(
            e.contains("test.xml:3") && e.contains("nan.txt") && e.contains("line 3"),
            "{e}"
        );
        let e = load(&shape(
            "em.txt",
            "0 0 0 .1\n1 1 0 .1\n2 0 0 .1\n3 0 0 .1\n",
            "<emitter type=\"area\"><rgb name=\"radiance\" value=\"1\"/></emitter>",
        ))
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("cannot carry an emitter"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
