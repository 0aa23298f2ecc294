//! Round linear curves (Mitsuba `linearcurve`, Embree's round linear
//! curves): hollow tubes through control points whose radius varies
//! linearly along each segment, with a spherical joint at every control
//! point and a spherical cap at both ends.
//!
//! Each segment from `(p₀, r₀)` to `(p₁, r₁)` is the sweep of the sphere
//! of centre `c(s) = p₀ + s(p₁ − p₀)` and radius `r(s) = r₀ + s(r₁ − r₀)`,
//! `s ∈ [0, 1]`: the convex hull of its two end spheres, a cone band
//! tangent to both plus the outer caps of the spheres. A point `x` of the
//! band touches the sphere `s` where `(x − c(s))·(p₁ − p₀) = r(s)(r₀ − r₁)`.
//! Writing `q = x − p₀`, `b = p₁ − p₀`, `δ = r₀ − r₁` and `d₂ = |b|² − δ²`,
//! that gives `s = (q·b − r₀δ)/d₂`, and with `|x − c(s)| = r(s)` the band is
//! `d₂|q|² − (q·b − r₀δ)² = d₂ r₀²` with `0 ≤ q·b − r₀δ ≤ d₂`, a quadratic
//! in the ray distance (derived here; the same closed form as Quílez's
//! "rounded cone" intersector). Where one end sphere holds the other
//! (`d₂ ≤ 0`) the segment is the larger sphere. The hit is the first of
//! the band and cap crossings along the ray: it counts only where the ray
//! enters (backfaces are culled, as Mitsuba documents for Embree's curves:
//! a ray starting inside a segment does not hit it). The result is exact up
//! to rounding (double precision), no subdivision tolerance.
//!
//! At a hit, `s` is the swept sphere touching the point and the normal is
//! `n = normalize(x − c(s))` (Mitsuba's `v_local`). Parameterization (as
//! Mitsuba 3.9.1): with the unit axis `a` of the segment, `v_rot` = `+z`
//! made orthogonal to `a` (`+y` when `a = ±z`) and `v_rad = v_rot × a`,
//! `u = atan2(v_rot·n, v_rad·n)/2π ∈ [0, 1)`, `v = (s + segment)/segments`
//! (segments numbered over all curves of the file in order);
//! `dp_du = 2π a × (x − c)`, `dp_dv = segments·(b + (r₁ − r₀) n)`. The
//! shading frame's `s` runs around the curve.
//!
//! ## File format (Mitsuba's)
//! Text, one control point per line: `x y z radius` (four numbers,
//! whitespace separated; more text after them is ignored). Empty or
//! blank lines separate curves; each curve has at least two control
//! points. `to_world` moves the positions only: radii are not scaled.
//! Errors name the file and line: a line that is not four numbers, a
//! non-finite position or radius, a negative radius, a curve of one point,
//! a line longer than 1024 characters, no control point at all.
//!
//! Curves cannot be area emitters (Mitsuba has no position sampling for
//! them): such a scene is an error.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | required | the curve file |
//! | `to_world` | transform | identity | moves the control points (not the radii) |
//!
//! ```xml
//! <shape type="linearcurve">
//!     <string name="filename" value="hair.txt"/>
//!     <bsdf type="roughconductor"/>
//! </shape>
//! ```

use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample};
use crate::error::SceneError;
use crate::loader::required_file;
use crate::math::Frame;
use crate::xml::Props;
use glam::{DVec3, Mat4, Vec2, Vec3, Vec4};
use std::f32::consts::PI;
use std::path::{Path, PathBuf};

/// Reads the curve file named by `filename` (at least `min_points`
/// control points a curve): the path and its contents, errors naming the
/// file and line. `flip_normals` is refused (Mitsuba's curves have none).
pub(crate) fn read_curve_file(
    p: &Props,
    flip: bool,
    min_points: usize,
) -> Result<(PathBuf, CurveFile), SceneError> {
    if flip {
        return Err(SceneError::invalid(
            p.loc_of("flip_normals"),
            format!("{} has no flip_normals parameter", p.node().describe()),
        ));
    }
    let path = required_file(p, "filename")?;
    let bytes = crate::limits::read_regular(&path)
        .map_err(|e| SceneError::input(Some(p.loc_of("filename")), &path, e))?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        SceneError::mesh(
            p.loc_of("filename"),
            &path,
            format!("not a text curve file: {e}"),
        )
    })?;
    let file = CurveFile::parse(text, min_points)
        .map_err(|e| SceneError::mesh(p.loc_of("filename"), &path, e.to_string()))?;
    Ok((path, file))
}

/// The error for curves whose `to_world` makes a control point non-finite.
pub(crate) fn non_finite(p: &Props, path: &Path) -> SceneError {
    SceneError::mesh(
        p.loc_of("to_world"),
        path,
        "to_world moves a control point to a non-finite position",
    )
}

/// `<shape type="linearcurve">` (parameters in the table above);
/// `to_world` and `flip_normals` are read by the shape family.
pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<LinearCurve, SceneError> {
    let (path, file) = read_curve_file(p, flip, 2)?;
    LinearCurve::new(&file, to_world).ok_or_else(|| non_finite(p, &path))
}

/// Why a curve file could not be read: the 1-based line and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveFileError {
    /// 1-based line number (0: the file as a whole).
    pub line: usize,
    /// What is wrong and what was expected.
    pub message: String,
}

impl std::fmt::Display for CurveFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(f, "line {}: {}", self.line, self.message)
        } else {
            f.write_str(&self.message)
        }
    }
}

/// Control points `(x, y, z, r)` of a curve file and the index of each
/// curve's first point (in file order).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CurveFile {
    /// Control points, untransformed.
    pub points: Vec<Vec4>,
    /// First point of each curve.
    pub curve_starts: Vec<usize>,
}

impl CurveFile {
    /// Parses Mitsuba's curve text format (module docs); `min_points` is
    /// the fewest control points a curve may have.
    pub fn parse(text: &str, min_points: usize) -> Result<Self, CurveFileError> {
        let mut out = CurveFile::default();
        let mut current: Option<(usize, usize)> = None; // (first line, first point)
        let close = |cur: Option<(usize, usize)>, n: usize| -> Result<(), CurveFileError> {
            match cur {
                Some((line, first)) if n - first < min_points => Err(CurveFileError {
                    line,
                    message: format!(
                        "the curve starting here has {} control point(s); a curve needs at least {min_points}",
                        n - first
                    ),
                }),
                _ => Ok(()),
            }
        };
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            if raw.len() > 1024 {
                return Err(CurveFileError {
                    line,
                    message: format!("line of {} characters (at most 1024)", raw.len()),
                });
            }
            let mut words = raw.split_whitespace();
            let Some(first) = words.next() else {
                close(current, out.points.len())?;
                current = None;
                continue;
            };
            let mut v = [0.0f32; 4];
            for (k, w) in std::iter::once(first).chain(words).take(4).enumerate() {
                v[k] = w.parse::<f32>().map_err(|_| CurveFileError {
                    line,
                    message: format!("\"{w}\" is not a number (expected \"x y z radius\")"),
                })?;
            }
            if raw.split_whitespace().count() < 4 {
                return Err(CurveFileError {
                    line,
                    message: format!("\"{}\": expected four numbers \"x y z radius\"", raw.trim()),
                });
            }
            if !v[..3].iter().all(|x| x.is_finite()) {
                return Err(CurveFileError {
                    line,
                    message: "the control point's position is not finite".into(),
                });
            }
            if !(v[3] >= 0.0) || !v[3].is_finite() {
                return Err(CurveFileError {
                    line,
                    message: format!("radius {}: expected a finite radius of 0 or more", v[3]),
                });
            }
            if current.is_none() {
                current = Some((line, out.points.len()));
                out.curve_starts.push(out.points.len());
            }
            out.points.push(Vec4::from_array(v));
        }
        close(current, out.points.len())?;
        if out.points.is_empty() {
            return Err(CurveFileError {
                line: 0,
                message: "no control points (expected lines \"x y z radius\")".into(),
            });
        }
        Ok(out)
    }
}

/// Round linear curves in world space.
#[derive(Clone, Debug)]
pub struct LinearCurve {
    /// Control points: world position and radius.
    pub points: Vec<Vec4>,
    /// Index of the first control point of each segment.
    pub segments: Vec<u32>,
    area: f32,
}

impl LinearCurve {
    /// The curves of `file`, positions moved by `to_world` (radii kept).
    /// `None` if a moved position is not finite.
    pub fn new(file: &CurveFile, to_world: Mat4) -> Option<Self> {
        let points: Vec<Vec4> = file
            .points
            .iter()
            .map(|p| to_world.transform_point3(p.truncate()).extend(p.w))
            .collect();
        if !points.iter().all(|p| p.is_finite()) {
            return None;
        }
        let mut segments = Vec::new();
        for (i, &start) in file.curve_starts.iter().enumerate() {
            let end = file
                .curve_starts
                .get(i + 1)
                .copied()
                .unwrap_or(points.len());
            segments.extend((start..end - 1).map(|k| k as u32));
        }
        let area = segments
            .iter()
            .map(|&k| {
                let (a, b) = (points[k as usize], points[k as usize + 1]);
                let slant =
                    ((b.truncate() - a.truncate()).length_squared() + (b.w - a.w).powi(2)).sqrt();
                PI * (a.w + b.w) * slant
            })
            .sum();
        Some(Self {
            points,
            segments,
            area,
        })
    }

    /// The curves moved by the similarity `m` (an instance's transform),
    /// radii scaled by its scale factor; `None` if not finite.
    pub fn transformed(&self, m: Mat4) -> Option<Self> {
        let scale = m.transform_vector3(Vec3::X).length();
        let points: Vec<Vec4> = self
            .points
            .iter()
            .map(|p| m.transform_point3(p.truncate()).extend(p.w * scale))
            .collect();
        points.iter().all(|p| p.is_finite()).then(|| Self {
            points,
            segments: self.segments.clone(),
            area: self.area * scale * scale,
        })
    }

    /// Number of segments (BVH primitives).
    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }

    fn segment(&self, prim: usize) -> (Vec4, Vec4) {
        let k = self.segments[prim] as usize;
        (self.points[k], self.points[k + 1])
    }

    /// Bounds of segment `prim`: the boxes of its two end spheres.
    pub fn bounds(&self, prim: usize) -> (Vec3, Vec3) {
        let (a, b) = self.segment(prim);
        let (pa, pb) = (a.truncate(), b.truncate());
        ((pa - a.w).min(pb - b.w), (pa + a.w).max(pb + b.w))
    }

    /// Lateral area of the cone bands `π(r₀ + r₁)·slant` summed (the
    /// joints' overlaps and the end caps are not counted; used only to
    /// report the shape, curves do not emit).
    pub fn surface_area(&self) -> f32 {
        self.area
    }

    /// Hit distance in `(0, ray.tmax)` with segment `prim` (module docs).
    #[inline]
    pub fn intersect(&self, prim: usize, ray: &Ray) -> Option<f32> {
        let (a, b) = self.segment(prim);
        let t = round_cone_hit(
            ray.o.as_dvec3(),
            ray.d.as_dvec3(),
            a.truncate().as_dvec3(),
            a.w as f64,
            b.truncate().as_dvec3(),
            b.w as f64,
        )?;
        let tf = t as f32;
        (t < ray.tmax as f64 && tf > 0.0 && tf < ray.tmax).then_some(tf)
    }

    /// The swept sphere's parameter `s` touching the point `x` of segment `prim`.
    fn touching(&self, prim: usize, x: Vec3) -> f32 {
        let (a, b) = self.segment(prim);
        let (pa, pb) = (a.truncate().as_dvec3(), b.truncate().as_dvec3());
        let (ra, rb) = (a.w as f64, b.w as f64);
        let ba = pb - pa;
        let delta = ra - rb;
        let d2 = ba.length_squared() - delta * delta;
        if d2 <= 0.0 {
            return if ra >= rb { 0.0 } else { 1.0 };
        }
        let q = x.as_dvec3() - pa;
        ((q.dot(ba) - ra * delta) / d2).clamp(0.0, 1.0) as f32
    }

    /// Surface interaction at distance `t` on segment `prim`.
    pub fn interaction(&self, ray: &Ray, t: f32, prim: u32, shape: u32) -> SurfaceInteraction {
        let p = ray.at(t);
        let (a, b) = self.segment(prim as usize);
        let s = self.touching(prim as usize, p);
        let (pa, pb) = (a.truncate(), b.truncate());
        let c = pa.lerp(pb, s);
        let ba = pb - pa;
        let axis = ba.normalize_or(Vec3::Z);
        let n = (p - c)
            .try_normalize()
            .unwrap_or_else(|| Frame::from_normal(axis).s);
        let (v_rot, v_rad) = curve_frame(axis);
        let u = curve_azimuth(v_rot, v_rad, n);
        let count = self.segments.len() as f32;
        let uv = Vec2::new(u / (2.0 * PI), (s + prim as f32) / count);
        let dp_du = 2.0 * PI * axis.cross(p - c);
        let dp_dv = count * (ba + (b.w - a.w) * n);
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

    /// Curves are not sampled by area (they cannot emit; the loader
    /// refuses an area emitter on them): the first control point with an
    /// arbitrary normal and zero density.
    pub fn sample_position(&self, _u: Vec2) -> PositionSample {
        PositionSample {
            p: self.points[0].truncate(),
            n: Vec3::Z,
            pdf: 0.0,
        }
    }
}

/// Mitsuba's frame around a curve's unit tangent `t` (linear and B-spline
/// curves alike): `v_rot` = `+z` made orthogonal to `t` (`+y` when `t = ±z`),
/// `v_rad = v_rot × t`.
pub(crate) fn curve_frame(t: Vec3) -> (Vec3, Vec3) {
    let guide = Vec3::Z;
    let v_rot = if t.dot(guide).abs() == 1.0 {
        Vec3::Y
    } else {
        (guide - t * t.dot(guide)).normalize()
    };
    (v_rot, v_rot.cross(t))
}

/// The azimuth `u = atan2(v_rot·ρ, v_rad·ρ) ∈ [0, 2π)` of the radial
/// direction `ρ` in the frame of [`curve_frame`].
pub(crate) fn curve_azimuth(v_rot: Vec3, v_rad: Vec3, rho: Vec3) -> f32 {
    let u = v_rot.dot(rho).atan2(v_rad.dot(rho));
    if u < 0.0 {
        u + 2.0 * PI
    } else {
        u
    }
}

/// The nearer sphere crossing `t` of `|o + t d − c| = r`, both roots.
fn sphere_roots(o: DVec3, d: DVec3, c: DVec3, r: f64) -> Option<(f64, f64)> {
    let oc = o - c;
    let b = oc.dot(d);
    let h = b * b - (oc.length_squared() - r * r);
    (h >= 0.0).then(|| {
        let s = h.sqrt();
        (-b - s, -b + s)
    })
}

/// First crossing of the ray `o + t d` (`|d| = 1`) with the convex hull of
/// the spheres `(pa, ra)` and `(pb, rb)` at `t > 0`, if the ray enters
/// there (module docs for the band's quadratic).
pub(crate) fn round_cone_hit(
    o: DVec3,
    d: DVec3,
    pa: DVec3,
    ra: f64,
    pb: DVec3,
    rb: f64,
) -> Option<f64> {
    let ba = pb - pa;
    let delta = ra - rb;
    let d2 = ba.length_squared() - delta * delta;
    // (t, outward normal) candidates on the hull's boundary
    let mut best: Option<(f64, DVec3)> = None;
    let mut consider = |t: f64, n: DVec3| {
        if t > 0.0 && best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, n));
        }
    };
    if d2 <= 0.0 {
        // one sphere holds the other
        let (c, r) = if ra >= rb { (pa, ra) } else { (pb, rb) };
        if let Some((t0, t1)) = sphere_roots(o, d, c, r) {
            consider(t0, o + d * t0 - c);
            consider(t1, o + d * t1 - c);
        }
    } else {
        let oa = o - pa;
        // y(t) = q·b − r₀δ = m1 + t·m2 with q = oa + t d
        let m1 = oa.dot(ba) - ra * delta;
        let m2 = d.dot(ba);
        let m3 = oa.dot(d);
        let m5 = oa.length_squared();
        // d₂(m5 + 2t m3 + t²) − (m1 + t m2)² − d₂ r₀² = 0
        let k2 = d2 - m2 * m2;
        let k1 = d2 * m3 - m1 * m2;
        let k0 = d2 * (m5 - ra * ra) - m1 * m1;
        let band = |t: f64| {
            let y = m1 + t * m2;
            (0.0..=d2).contains(&y).then(|| {
                let s = y / d2;
                (oa + d * t) - ba * s
            })
        };
        if k2.abs() > 1e-12 * d2 {
            let h = k1 * k1 - k0 * k2;
            if h >= 0.0 {
                let sq = h.sqrt();
                for t in [(-k1 - sq) / k2, (-k1 + sq) / k2] {
                    if let Some(n) = band(t) {
                        consider(t, n);
                    }
                }
            }
        } else if k1 != 0.0 {
            let t = -k0 / (2.0 * k1);
            if let Some(n) = band(t) {
                consider(t, n);
            }
        }
        // caps: the parts of the end spheres outside the tangent circles
        if let Some((t0, t1)) = sphere_roots(o, d, pa, ra) {
            for t in [t0, t1] {
                let x = oa + d * t;
                if x.dot(ba) <= ra * delta {
                    consider(t, x);
                }
            }
        }
        if let Some((t0, t1)) = sphere_roots(o, d, pb, rb) {
            for t in [t0, t1] {
                let x = o + d * t - pb;
                if x.dot(ba) >= rb * delta {
                    consider(t, x);
                }
            }
        }
    }
    // culled when the first crossing leaves the hull (origin inside)
    best.filter(|(_, n)| n.dot(d) < 0.0).map(|(t, _)| t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::cylinder::Cylinder;
    use crate::geometry::sphere::Sphere;
    use crate::math::Pcg32;

    fn curve(text: &str, to_world: Mat4) -> LinearCurve {
        LinearCurve::new(&CurveFile::parse(text, 2).unwrap(), to_world).unwrap()
    }

    fn closest(c: &LinearCurve, ray: &Ray) -> Option<(f32, u32)> {
        (0..c.segment_count())
            .filter_map(|k| c.intersect(k, ray).map(|t| (t, k as u32)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// A segment of constant radius is a cylinder (open tube) plus two
    /// spheres: every hit agrees with the nearest of the independent
    /// analytic cylinder and spheres ([`Cylinder`], [`Sphere`]) for rays
    /// from outside.
    #[test]
    fn constant_radius_is_cylinder_plus_spheres() {
        let (pa, pb, r) = (Vec3::new(-0.5, 0.2, 0.1), Vec3::new(0.7, -0.3, 0.4), 0.25);
        let c = curve(
            &format!(
                "{} {} {} {r}\n{} {} {} {r}\n",
                pa.x, pa.y, pa.z, pb.x, pb.y, pb.z
            ),
            Mat4::IDENTITY,
        );
        let cyl = Cylinder::new(pa, pb, r, Mat4::IDENTITY, false).unwrap();
        let sa = Sphere::new(pa, r, Mat4::IDENTITY, false).unwrap();
        let sb = Sphere::new(pb, r, Mat4::IDENTITY, false).unwrap();
        let mut rng = Pcg32::new(11, 3);
        let mut hits = 0;
        for _ in 0..2000 {
            let mut u = || rng.next_f32() * 2.0 - 1.0;
            let o = Vec3::new(u(), u(), u()).normalize() * 3.0;
            let target = pa.lerp(pb, 0.5 + 0.7 * u()) + Vec3::new(u(), u(), u()) * 0.4;
            let ray = Ray::new(o, (target - o).normalize());
            let expect = [cyl.intersect(&ray), sa.intersect(&ray), sb.intersect(&ray)]
                .into_iter()
                .flatten()
                .min_by(f32::total_cmp);
            let got = c.intersect(0, &ray);
            match (got, expect) {
                (Some(g), Some(e)) => {
                    hits += 1;
                    assert!((g - e).abs() < 1e-4, "{g} vs {e}");
                    let si = c.interaction(&ray, g, 0, 0);
                    // the normal from the nearest axis point (clamped to the segment)
                    let ax = pb - pa;
                    let s = ((si.p - pa).dot(ax) / ax.length_squared()).clamp(0.0, 1.0);
                    let n = (si.p - pa.lerp(pb, s)).normalize();
                    assert!((si.n - n).length() < 1e-3);
                    assert!((si.uv.y - s).abs() < 1e-3, "v is the axis parameter");
                }
                (None, None) => {}
                (g, e) => panic!("{g:?} vs {e:?} for {ray:?}"),
            }
        }
        assert!(hits > 500, "{hits}");
        // From inside: culled.
        let inside = Ray::new(pa.lerp(pb, 0.5), Vec3::new(0.0, 0.0, 1.0));
        assert!(c.intersect(0, &inside).is_none());
    }

    /// A cone band: the hit lies at distance r(s) from c(s) with the normal
    /// perpendicular to the sweep, for s found independently by minimising
    /// `|x − c(s)| − r(s)` over a fine grid of s (the signed distance to
    /// the sphere family, whose minimum is 0 on the surface).
    #[test]
    fn tapered_segment_touches_the_swept_sphere() {
        let c = curve("0 0 0 0.4\n2 0.5 0 0.1\n", Mat4::IDENTITY);
        let (pa, pb) = (Vec3::ZERO, Vec3::new(2.0, 0.5, 0.0));
        let sdf = |x: Vec3| {
            (0..=20000)
                .map(|k| {
                    let s = k as f32 / 20000.0;
                    (x - pa.lerp(pb, s)).length() - (0.4 + s * (0.1 - 0.4))
                })
                .fold(f32::INFINITY, f32::min)
        };
        let mut rng = Pcg32::new(2, 9);
        let mut hits = 0;
        for _ in 0..300 {
            let mut u = || rng.next_f32() * 2.0 - 1.0;
            let o = Vec3::new(1.0 + 2.0 * u(), 3.0 * u(), 3.0);
            let target = Vec3::new(1.0 + 1.4 * u(), 0.3 * u(), 0.3 * u());
            let ray = Ray::new(o, (target - o).normalize());
            if let Some(t) = c.intersect(0, &ray) {
                hits += 1;
                let x = ray.at(t);
                assert!(sdf(x).abs() < 2e-4, "on the surface: {}", sdf(x));
                // just before the hit the ray is outside
                assert!(sdf(ray.at(t - 1e-2)) > 0.0);
                let si = c.interaction(&ray, t, 0, 0);
                assert!(si.n.dot(ray.d) < 0.0);
                let eps = 1e-3;
                let grad = Vec3::new(
                    sdf(x + Vec3::X * eps) - sdf(x - Vec3::X * eps),
                    sdf(x + Vec3::Y * eps) - sdf(x - Vec3::Y * eps),
                    sdf(x + Vec3::Z * eps) - sdf(x - Vec3::Z * eps),
                )
                .normalize();
                assert!((si.n - grad).length() < 2e-2, "{} vs {grad}", si.n);
            } else {
                // a miss: the ray stays outside (sampled along it)
                for k in 0..200 {
                    assert!(sdf(ray.at(k as f32 * 0.04)) > -1e-4);
                }
            }
        }
        assert!(hits > 80, "{hits}");
    }

    /// Curves and segments over a file; `to_world` moves positions, not radii;
    /// v runs over all segments; the u convention at a known point.
    #[test]
    fn file_layout_and_parameterization() {
        let text = "0 0 0 0.1\n1 0 0 0.1\n\n  \n0 2 0 0.2\n0 2 1 0.2\n0 2 2 0.2 extra words\n";
        let f = CurveFile::parse(text, 2).unwrap();
        assert_eq!(f.curve_starts, vec![0, 2]);
        let c = LinearCurve::new(&f, Mat4::from_scale(Vec3::splat(2.0))).unwrap();
        assert_eq!(c.segments, vec![0, 2, 3]);
        assert_eq!(
            c.points[1],
            Vec4::new(2.0, 0.0, 0.0, 0.1),
            "radius not scaled"
        );
        // Hit the first segment (along +x, frame: v_rot = +z, v_rad = z × x = +y)
        // from +z at x = 1: n = +z, u = atan2(1, 0) = 1/4, v = (0.5 + 0)/3.
        let ray = Ray::new(Vec3::new(1.0, 0.0, 5.0), -Vec3::Z);
        let (t, prim) = closest(&c, &ray).unwrap();
        assert_eq!(prim, 0);
        assert!((t - 4.9).abs() < 1e-5);
        let si = c.interaction(&ray, t, prim, 0);
        assert!(
            (si.uv - Vec2::new(0.25, 0.5 / 3.0)).length() < 1e-5,
            "{}",
            si.uv
        );
        assert!((si.dp_dv - 3.0 * Vec3::new(2.0, 0.0, 0.0)).length() < 1e-4);
        // The third segment (along +z: v_rot = +y), hit from +x at z = 3.
        let ray = Ray::new(Vec3::new(5.0, 4.0, 3.0), -Vec3::X);
        let (t, prim) = closest(&c, &ray).unwrap();
        assert_eq!(prim, 2);
        assert!((t - 4.8).abs() < 1e-5);
        let si = c.interaction(&ray, t, prim, 0);
        // v_rad = y × z = x: u = atan2(0, 1) = 0; v = (0.5 + 2)/3
        assert!(
            (si.uv - Vec2::new(0.0, 2.5 / 3.0)).length() < 1e-5,
            "{}",
            si.uv
        );
    }

    /// Through the loader: the shape is built, and a bad file, an emitter
    /// or flip_normals are errors naming the scene line, the file and its line.
    #[test]
    fn loader_errors_name_scene_file_and_line() {
        use crate::geometry::Shape;
        use crate::loader::load_test_scene as load;
        let dir =
            std::env::temp_dir().join(format!("fabricgen-linearcurve-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.txt");
        std::fs::write(&good, "0 0 0 0.1\n1 0 0 0.2\n2 1 0 0.1\n").unwrap();
        let bad = dir.join("bad.txt");
        std::fs::write(&bad, "0 0 0 0.1\n1 0 0 nan\n").unwrap();
        let shape = |f: &std::path::Path, extra: &str| {
            format!(
                "<shape type=\"linearcurve\"><string name=\"filename\" value=\"{}\"/>{extra}</shape>",
                f.display()
            )
        };
        let l = load(&shape(&good, "")).unwrap();
        let Shape::LinearCurve(c) = &l.scene.shapes[0] else {
            panic!("a linear curve")
        };
        assert_eq!(c.segment_count(), 2);
        let e = load(&shape(&bad, "")).err().unwrap().to_string();
        assert!(
            e.contains("test.xml:3") && e.contains("bad.txt") && e.contains("line 2"),
            "{e}"
        );
        let e = load(&shape(
            &good,
            "<emitter type=\"area\"><rgb name=\"radiance\" value=\"1\"/></emitter>",
        ))
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("cannot carry an emitter"), "{e}");
        let e = load(&shape(
            &good,
            "<boolean name=\"flip_normals\" value=\"true\"/>",
        ))
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("flip_normals"), "{e}");
        let e = load(&shape(&dir.join("missing.txt"), ""))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("missing.txt"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn hostile_files_name_the_line() {
        let err = |t: &str| CurveFile::parse(t, 2).unwrap_err();
        assert_eq!(err("0 0 0 1\n0 0 x 1\n").line, 2);
        assert!(err("0 0 0 1\n0 0 x 1\n").message.contains("\"x\""));
        let e = err("0 0 0 1\n1 1 1\n");
        assert_eq!(e.line, 2);
        assert!(e.message.contains("four numbers"));
        assert_eq!(err("0 0 0 1\n1 1 1 NaN\n").line, 2);
        assert_eq!(err("0 0 0 1\n1 1 1 inf\n").line, 2);
        assert_eq!(err("0 0 0 1\n1 1 1 -0.5\n").line, 2);
        assert_eq!(err("0 0 0 1\n1 nan 1 1\n").line, 2);
        let e = err("0 0 0 1\n1 0 0 1\n\n2 2 2 1\n");
        assert_eq!(e.line, 4);
        assert!(e.message.contains("at least 2"), "{e}");
        assert_eq!(err("").line, 0);
        assert_eq!(err("\n \n").line, 0);
        assert_eq!(err(&format!("0 0 0 1\n{}\n", "1 ".repeat(600))).line, 2);
        assert_eq!(CurveFile::parse("0 0 0 1\n", 1).unwrap().points.len(), 1);
    }
}
