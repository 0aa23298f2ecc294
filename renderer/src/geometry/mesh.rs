//! Triangle meshes in world space (Mitsuba `Mesh`).
//!
//! Conventions (measured on Mitsuba 3.9.1, `docs/mitsuba-scene-format.md` §6):
//! the geometric normal is `normalize(cross(p1−p0, p2−p0))` and is not flipped
//! toward the shading normal; the shading normal is the normalised barycentric
//! interpolation of the vertex normals; `dp_du` comes from the UV derivatives
//! (a coordinate system of `n` if they are degenerate). Without UVs, the
//! parameterization is the barycentric `(b1, b2)`. Missing vertex normals are
//! recomputed, weighted by each corner's interior angle, as Mitsuba does.

use super::{interaction::SurfaceInteraction, ray::Ray, shape::PositionSample};
use crate::math::{warp, Frame};
use glam::{Mat4, Vec2, Vec3};

/// A triangle mesh already transformed to world space.
#[derive(Clone, Debug, Default)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals (absent: flat shading with the geometric normal).
    pub normals: Option<Vec<Vec3>>,
    /// Vertex texture coordinates.
    pub uvs: Option<Vec<Vec2>>,
    /// Unit vertex tangents `(x, y, z, w)` (glTF `TANGENT`, `w` = ±1
    /// handedness). When present, the interpolated tangent sets the shading
    /// frame's `s` axis instead of `dp_du` (the frame stays `t = n × s`), and
    /// the sign of `w` is the interaction's `tangent_sign` (the handedness of
    /// the UV map, which the woven material follows).
    pub tangents: Option<Vec<glam::Vec4>>,
    /// Triangles as vertex index triples.
    pub indices: Vec<[u32; 3]>,
    /// Negate geometric and shading normals (`flip_normals`).
    pub flip_normals: bool,
    /// Cumulative triangle areas, for area sampling (`area_cdf[i]` = area of triangles `0..=i`).
    pub area_cdf: Vec<f32>,
    /// The mesh is the parallelogram `p0 + s(p1 − p0) + t(p3 − p0)`, `s, t ∈
    /// [0, 1]`, as two triangles (Mitsuba's analytic `rectangle`): positions
    /// are then sampled by that bilinear map, which keeps a stratified 2-D
    /// sample stratified over the light, as Mitsuba's `Rectangle` does.
    /// Set by [`super::primitives::rectangle`]; cleared by `finalize` if the
    /// transformed vertices are not a parallelogram.
    pub parallelogram: bool,
    /// Total area.
    pub area_total: f32,
}

/// Why a mesh is not usable.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshProblem {
    /// No triangles at all.
    Empty,
    /// An index points past the vertex list.
    IndexOutOfRange {
        /// The triangle.
        triangle: usize,
        /// The offending index.
        index: u32,
        /// How many vertices there are.
        vertex_count: usize,
    },
    /// A position, normal or UV is NaN or infinite.
    NonFinite {
        /// The vertex.
        vertex: usize,
    },
    /// UV or normal arrays do not match the vertex count.
    AttributeCount {
        /// Which attribute.
        what: &'static str,
        /// How many values it has.
        count: usize,
        /// How many vertices there are.
        vertex_count: usize,
    },
}

impl std::fmt::Display for MeshProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshProblem::Empty => write!(f, "the mesh has no triangles"),
            MeshProblem::IndexOutOfRange { triangle, index, vertex_count } => write!(
                f,
                "triangle {triangle} refers to vertex {index}, but there are only {vertex_count} vertices"
            ),
            MeshProblem::NonFinite { vertex } => {
                write!(f, "vertex {vertex} has a NaN or infinite attribute")
            }
            MeshProblem::AttributeCount { what, count, vertex_count } => {
                write!(f, "{count} {what} for {vertex_count} vertices")
            }
        }
    }
}

impl TriangleMesh {
    /// Validates the mesh, applies `to_world` (normals by the inverse
    /// transpose), drops per-vertex normals for `face_normals`, recomputes
    /// missing ones otherwise, and builds the area distribution.
    pub fn finalize(
        mut self,
        to_world: Mat4,
        face_normals: bool,
        flip_normals: bool,
    ) -> Result<Self, MeshProblem> {
        let nv = self.positions.len();
        if self.indices.is_empty() {
            return Err(MeshProblem::Empty);
        }
        for (i, tri) in self.indices.iter().enumerate() {
            if let Some(&bad) = tri.iter().find(|&&v| v as usize >= nv) {
                return Err(MeshProblem::IndexOutOfRange {
                    triangle: i,
                    index: bad,
                    vertex_count: nv,
                });
            }
        }
        if let Some(n) = &self.normals {
            if n.len() != nv {
                return Err(MeshProblem::AttributeCount {
                    what: "normals",
                    count: n.len(),
                    vertex_count: nv,
                });
            }
        }
        if let Some(uv) = &self.uvs {
            if uv.len() != nv {
                return Err(MeshProblem::AttributeCount {
                    what: "uvs",
                    count: uv.len(),
                    vertex_count: nv,
                });
            }
            if let Some(v) = uv.iter().position(|t| !t.is_finite()) {
                return Err(MeshProblem::NonFinite { vertex: v });
            }
        }
        if let Some(t) = &mut self.tangents {
            if t.len() != nv {
                return Err(MeshProblem::AttributeCount {
                    what: "tangents",
                    count: t.len(),
                    vertex_count: nv,
                });
            }
            if let Some(v) = t.iter().position(|t| !t.is_finite()) {
                return Err(MeshProblem::NonFinite { vertex: v });
            }
            transform_tangents(t, to_world);
        }
        let normal_matrix = to_world.inverse().transpose();
        for (i, p) in self.positions.iter_mut().enumerate() {
            *p = to_world.transform_point3(*p);
            if !p.is_finite() {
                return Err(MeshProblem::NonFinite { vertex: i });
            }
        }
        if face_normals {
            self.normals = None;
        } else if let Some(normals) = &mut self.normals {
            transform_normals(normals, normal_matrix);
        } else {
            self.normals = Some(self.angle_weighted_normals());
        }
        self.flip_normals = flip_normals;
        self.rebuild_area_distribution();
        if self.parallelogram {
            let p = &self.positions;
            let closes = p.len() == 4
                && self.indices == [[0, 1, 2], [2, 3, 0]]
                && (p[0] + p[2] - p[1] - p[3]).length()
                    <= 1e-5 * (p[1] - p[0]).length().max((p[3] - p[0]).length());
            self.parallelogram = closes;
        }
        Ok(self)
    }

    /// A copy of this (finalized, world-space) mesh moved by `m`: positions
    /// by `m`, vertex normals by its inverse transpose, tangents by `m`
    /// (their handedness follows the sign of `m`'s determinant), the area
    /// distribution rebuilt. What an `instance` makes of a shape group's
    /// mesh; `None` if a moved position is not finite.
    pub fn transformed(&self, m: Mat4) -> Option<Self> {
        let mut out = self.clone();
        for p in out.positions.iter_mut() {
            *p = m.transform_point3(*p);
            if !p.is_finite() {
                return None;
            }
        }
        if let Some(normals) = &mut out.normals {
            transform_normals(normals, m.inverse().transpose());
        }
        if let Some(t) = &mut out.tangents {
            transform_tangents(t, m);
        }
        out.rebuild_area_distribution();
        Some(out)
    }

    /// The triangle-area CDF and total area of the current positions (area
    /// sampling of emitters and `Shape::area`).
    fn rebuild_area_distribution(&mut self) {
        let mut acc = 0.0f32;
        self.area_cdf = self
            .indices
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize]);
                acc += 0.5 * (b - a).cross(c - a).length();
                acc
            })
            .collect();
        self.area_total = acc;
    }

    /// Vertex normals as the sum of adjacent face normals weighted by the
    /// interior angle at that corner (Thürmer and Wüthrich 1998; Mitsuba
    /// `Mesh::recompute_vertex_normals`).
    fn angle_weighted_normals(&self) -> Vec<Vec3> {
        let mut acc = vec![Vec3::ZERO; self.positions.len()];
        for tri in &self.indices {
            let p = tri.map(|i| self.positions[i as usize]);
            let n = (p[1] - p[0]).cross(p[2] - p[0]);
            let Some(n) = n.try_normalize() else { continue };
            for k in 0..3 {
                let e1 = (p[(k + 1) % 3] - p[k]).normalize_or_zero();
                let e2 = (p[(k + 2) % 3] - p[k]).normalize_or_zero();
                let angle = e1.dot(e2).clamp(-1.0, 1.0).acos();
                acc[tri[k] as usize] += n * angle;
            }
        }
        acc.into_iter().map(|n| n.normalize_or_zero()).collect()
    }

    /// Axis-aligned bounds of triangle `i`.
    pub fn triangle_bounds(&self, i: usize) -> (Vec3, Vec3) {
        let [a, b, c] = self.indices[i].map(|v| self.positions[v as usize]);
        (a.min(b).min(c), a.max(b).max(c))
    }

    /// The three corners of triangle `i`.
    #[inline]
    pub fn triangle(&self, i: usize) -> [Vec3; 3] {
        self.indices[i].map(|v| self.positions[v as usize])
    }

    /// Surface interaction at barycentrics `(b1, b2)` of triangle `prim`.
    pub fn interaction(
        &self,
        ray: &Ray,
        t: f32,
        prim: u32,
        bary: Vec2,
        shape: u32,
    ) -> SurfaceInteraction {
        let idx = self.indices[prim as usize];
        let [p0, p1, p2] = idx.map(|v| self.positions[v as usize]);
        let (b1, b2) = (bary.x, bary.y);
        let b0 = 1.0 - b1 - b2;
        let p = p0 * b0 + p1 * b1 + p2 * b2;
        let dp0 = p1 - p0;
        let dp1 = p2 - p0;
        let mut n = dp0.cross(dp1).normalize_or_zero();
        if n == Vec3::ZERO {
            n = -ray.d;
        }
        let (uv, mut dp_du, mut dp_dv) = match &self.uvs {
            Some(uvs) => {
                let [t0, t1, t2] = idx.map(|v| uvs[v as usize]);
                let uv = t0 * b0 + t1 * b1 + t2 * b2;
                let duv0 = t1 - t0;
                let duv1 = t2 - t0;
                let det = duv0.x * duv1.y - duv0.y * duv1.x;
                if det == 0.0 || !det.is_finite() {
                    let f = Frame::from_normal(n);
                    (uv, f.s, f.t)
                } else {
                    let inv = 1.0 / det;
                    (
                        uv,
                        (dp0 * duv1.y - dp1 * duv0.y) * inv,
                        (dp1 * duv0.x - dp0 * duv1.x) * inv,
                    )
                }
            }
            None => (Vec2::new(b1, b2), dp0, dp1),
        };
        let mut ns = match &self.normals {
            Some(normals) => {
                let [n0, n1, n2] = idx.map(|v| normals[v as usize]);
                (n0 * b0 + n1 * b1 + n2 * b2).try_normalize().unwrap_or(n)
            }
            None => n,
        };
        if self.flip_normals {
            n = -n;
            ns = -ns;
        }
        if !dp_du.is_finite() {
            let f = Frame::from_normal(n);
            dp_du = f.s;
            dp_dv = f.t;
        }
        // The shading tangent and its handedness: the mesh's own tangents
        // if it has them.
        let (s_axis, tangent_sign) = match &self.tangents {
            Some(tangents) => {
                let [t0, t1, t2] = idx.map(|v| tangents[v as usize]);
                let t = t0 * b0 + t1 * b1 + t2 * b2;
                let s = t.truncate();
                let w = match (t.w < 0.0, self.flip_normals) {
                    (false, false) | (true, true) => 1.0,
                    _ => -1.0,
                };
                if s.length_squared() > 1e-12 {
                    (s, w)
                } else {
                    (dp_du, w)
                }
            }
            None => (dp_du, 0.0),
        };
        SurfaceInteraction {
            p,
            t,
            n,
            sh_frame: Frame::from_normal_tangent(ns, s_axis),
            uv,
            dp_du,
            dp_dv,
            tangent_sign,
            shape,
            prim,
        }
    }

    /// A point uniformly distributed over the mesh area: a triangle chosen by
    /// area with `u.x` (then reused), a uniform point inside it; for a
    /// [`parallelogram`](Self::parallelogram), the point `p0 + u.x(p1 − p0) +
    /// u.y(p3 − p0)`.
    pub fn sample_position(&self, u: Vec2) -> PositionSample {
        self.sample_position_uv(u).0
    }

    /// As [`TriangleMesh::sample_position`], also returning the UV of the
    /// point (interpolated texcoords, or the barycentrics `(b1, b2)` without
    /// them, as [`TriangleMesh::interaction`] reports).
    pub fn sample_position_uv(&self, u: Vec2) -> (PositionSample, Vec2) {
        if self.parallelogram {
            return self.sample_parallelogram(u);
        }
        let target = u.x * self.area_total;
        let i = self
            .area_cdf
            .partition_point(|&c| c <= target)
            .min(self.area_cdf.len() - 1);
        let lo = if i == 0 { 0.0 } else { self.area_cdf[i - 1] };
        let width = self.area_cdf[i] - lo;
        let ux = if width > 0.0 {
            ((target - lo) / width).clamp(0.0, 1.0 - f32::EPSILON)
        } else {
            0.5
        };
        let b = warp::square_to_uniform_triangle(Vec2::new(ux, u.y));
        let idx = self.indices[i];
        let [p0, p1, p2] = idx.map(|v| self.positions[v as usize]);
        let b0 = 1.0 - b.x - b.y;
        let p = p0 * b0 + p1 * b.x + p2 * b.y;
        let mut n = match &self.normals {
            Some(normals) => {
                let [n0, n1, n2] = idx.map(|v| normals[v as usize]);
                (n0 * b0 + n1 * b.x + n2 * b.y).normalize_or_zero()
            }
            None => (p1 - p0).cross(p2 - p0).normalize_or_zero(),
        };
        if self.flip_normals {
            n = -n;
        }
        let uv = match &self.uvs {
            Some(uvs) => {
                let [t0, t1, t2] = idx.map(|v| uvs[v as usize]);
                t0 * b0 + t1 * b.x + t2 * b.y
            }
            None => b,
        };
        (
            PositionSample {
                p,
                n,
                pdf: 1.0 / self.area_total,
            },
            uv,
        )
    }

    /// [`sample_position_uv`](Self::sample_position_uv) of a parallelogram:
    /// the bilinear map of `u` (Mitsuba `Rectangle::sample_position`, where
    /// `p = to_world(2u − 1, 0)` and the UV is `u` itself).
    fn sample_parallelogram(&self, u: Vec2) -> (PositionSample, Vec2) {
        let p = &self.positions;
        let (e1, e2) = (p[1] - p[0], p[3] - p[0]);
        let point = p[0] + e1 * u.x + e2 * u.y;
        let mut n = match &self.normals {
            Some(normals) => normals[0],
            None => e1.cross(e2).normalize_or_zero(),
        };
        if self.flip_normals {
            n = -n;
        }
        let uv = match &self.uvs {
            Some(t) => t[0] + (t[1] - t[0]) * u.x + (t[3] - t[0]) * u.y,
            None => u,
        };
        (
            PositionSample {
                p: point,
                n,
                pdf: 1.0 / self.area_total,
            },
            uv,
        )
    }
}

/// Vertex normals moved by `normal_matrix` (the inverse transpose of the
/// point transform), renormalised.
/// Tangents `(t, w)` under `m`: `t` transformed and normalised, the
/// handedness `w` flipped where `m` mirrors (negative determinant).
fn transform_tangents(tangents: &mut [glam::Vec4], m: Mat4) {
    let sign = if glam::Mat3::from_mat4(m).determinant() < 0.0 {
        -1.0
    } else {
        1.0
    };
    for t in tangents.iter_mut() {
        *t = m
            .transform_vector3(t.truncate())
            .normalize_or_zero()
            .extend(t.w * sign);
    }
}

fn transform_normals(normals: &mut [Vec3], normal_matrix: Mat4) {
    for n in normals.iter_mut() {
        *n = normal_matrix.transform_vector3(*n).normalize_or_zero();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> TriangleMesh {
        TriangleMesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(2.0, 0.0, 0.0),
                Vec3::new(2.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            uvs: Some(vec![
                Vec2::new(0.0, 0.0),
                Vec2::new(1.0, 0.0),
                Vec2::new(1.0, 1.0),
                Vec2::new(0.0, 1.0),
            ]),
            indices: vec![[0, 1, 2], [0, 2, 3]],
            ..Default::default()
        }
    }

    #[test]
    fn interaction_frame_follows_uv() {
        let m = quad().finalize(Mat4::IDENTITY, false, false).unwrap();
        assert!((m.area_total - 2.0).abs() < 1e-6);
        let ray = Ray::new(Vec3::new(1.5, 0.25, 1.0), -Vec3::Z);
        let si = m.interaction(&ray, 1.0, 0, Vec2::new(0.5, 0.125), 0);
        assert!((si.n - Vec3::Z).length() < 1e-6);
        assert!((si.dp_du - Vec3::new(2.0, 0.0, 0.0)).length() < 1e-5);
        assert!((si.dp_dv - Vec3::new(0.0, 1.0, 0.0)).length() < 1e-5);
        assert!((si.sh_frame.s - Vec3::X).length() < 1e-6);
        let flipped = quad().finalize(Mat4::IDENTITY, false, true).unwrap();
        let si = flipped.interaction(&ray, 1.0, 0, Vec2::new(0.5, 0.125), 0);
        assert!((si.n + Vec3::Z).length() < 1e-6 && (si.sh_frame.n + Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn vertex_tangents_set_the_shading_frame() {
        // Tangents along the diagonal override dp_du (= +x here); to_world
        // rotates them with the mesh.
        let mut m = quad();
        m.tangents = Some(vec![glam::Vec4::new(1.0, 1.0, 0.0, 1.0); 4]);
        let rot = Mat4::from_rotation_z(std::f32::consts::FRAC_PI_2);
        let m = m.finalize(rot, false, false).unwrap();
        let ray = Ray::new(Vec3::new(-0.25, 1.5, 1.0), -Vec3::Z);
        let si = m.interaction(&ray, 1.0, 0, Vec2::new(0.5, 0.125), 0);
        let want = rot.transform_vector3(Vec3::new(1.0, 1.0, 0.0).normalize());
        assert!(
            (si.sh_frame.s - want).length() < 1e-5,
            "{:?}",
            si.sh_frame.s
        );
        assert!((si.dp_du - rot.transform_vector3(Vec3::new(2.0, 0.0, 0.0))).length() < 1e-5);
        // the tangent's w is the UV handedness, negated with flip_normals
        assert_eq!((si.tangent_sign, si.uv_handedness()), (1.0, 1.0));
        for (w, flip, want) in [(-1.0, false, -1.0), (1.0, true, -1.0), (-1.0, true, 1.0)] {
            let mut q = quad();
            q.tangents = Some(vec![glam::Vec4::new(1.0, 0.0, 0.0, w); 4]);
            let q = q.finalize(Mat4::IDENTITY, false, flip).unwrap();
            let r = Ray::new(
                Vec3::new(0.5, 0.25, if flip { -1.0 } else { 1.0 }),
                Vec3::Z * if flip { 1.0 } else { -1.0 },
            );
            let si = q.interaction(&r, 1.0, 0, Vec2::new(0.5, 0.125), 0);
            assert_eq!(si.uv_handedness(), want, "w {w}, flip {flip}");
        }
        // without tangents: the sign of (dp_du × dp_dv)·n
        let plain = quad().finalize(Mat4::IDENTITY, false, false).unwrap();
        let si = plain.interaction(&ray, 1.0, 0, Vec2::new(0.5, 0.125), 0);
        assert_eq!((si.tangent_sign, si.uv_handedness()), (0.0, 1.0));
        let mut bad = quad();
        bad.tangents = Some(vec![glam::Vec4::X; 3]);
        assert!(matches!(
            bad.finalize(Mat4::IDENTITY, false, false),
            Err(MeshProblem::AttributeCount {
                what: "tangents",
                ..
            })
        ));
    }

    /// A rectangle is sampled by Mitsuba's bilinear map (`p = to_world(2u −
    /// 1, 0)`, UV = u), so a stratified sample stays stratified over the
    /// light; the density is still uniform; a quad that is no parallelogram
    /// falls back to the triangles.
    #[test]
    fn rectangles_are_sampled_by_the_bilinear_map() {
        let to_world = Mat4::from_scale_rotation_translation(
            Vec3::new(2.0, 0.5, 1.0),
            glam::Quat::from_rotation_x(0.7),
            Vec3::new(1.0, -2.0, 3.0),
        );
        let m = super::super::primitives::rectangle()
            .finalize(to_world, false, false)
            .unwrap();
        assert!(m.parallelogram);
        for i in 0..=10 {
            for j in 0..=10 {
                let u = Vec2::new(i as f32 / 10.0, j as f32 / 10.0);
                let (ps, uv) = m.sample_position_uv(u);
                let want = to_world.transform_point3((2.0 * u - Vec2::ONE).extend(0.0));
                assert!((ps.p - want).length() < 1e-5, "{u}: {} vs {want}", ps.p);
                assert!((uv - u).length() < 1e-6);
                let n = to_world
                    .inverse()
                    .transpose()
                    .transform_vector3(Vec3::Z)
                    .normalize();
                assert!((ps.n - n).length() < 1e-5);
                assert!((ps.pdf * m.area_total - 1.0).abs() < 1e-6);
            }
        }
        let flipped = super::super::primitives::rectangle()
            .finalize(to_world, false, true)
            .unwrap();
        assert!(
            (flipped.sample_position(Vec2::splat(0.3)).n + m.sample_position(Vec2::splat(0.3)).n)
                .length()
                < 1e-6
        );
        // the quadrants of the unit square land in the quadrants of the light
        let (c, _) = m.sample_position_uv(Vec2::splat(0.5));
        let (q, _) = m.sample_position_uv(Vec2::new(0.25, 0.25));
        assert!(
            (q.p - (c.p + to_world.transform_vector3(Vec3::new(-0.5, -0.5, 0.0)))).length() < 1e-5
        );
        // a quad that is not a parallelogram falls back to the triangles
        let mut kite = super::super::primitives::rectangle();
        kite.positions[2] = Vec3::new(2.0, 1.5, 0.0);
        assert!(
            !kite
                .finalize(Mat4::IDENTITY, false, false)
                .unwrap()
                .parallelogram
        );
        // an OBJ-style quad keeps Mitsuba's triangle sampling
        assert!(
            !quad()
                .finalize(Mat4::IDENTITY, false, false)
                .unwrap()
                .parallelogram
        );
    }

    #[test]
    fn rejects_bad_meshes() {
        let mut m = quad();
        m.indices.push([0, 1, 9]);
        assert!(matches!(
            m.finalize(Mat4::IDENTITY, false, false),
            Err(MeshProblem::IndexOutOfRange { .. })
        ));
        let empty = TriangleMesh::default();
        assert_eq!(
            empty.finalize(Mat4::IDENTITY, false, false).unwrap_err(),
            MeshProblem::Empty
        );
        let mut nan = quad();
        nan.positions[1].x = f32::NAN;
        assert!(matches!(
            nan.finalize(Mat4::IDENTITY, false, false),
            Err(MeshProblem::NonFinite { .. })
        ));
    }

    #[test]
    fn area_sampling_is_uniform() {
        let m = quad().finalize(Mat4::IDENTITY, false, false).unwrap();
        let mut rng = crate::math::Pcg32::new(1, 1);
        let (mut left, n) = (0, 20000);
        for _ in 0..n {
            let s = m.sample_position(Vec2::new(rng.next_f32(), rng.next_f32()));
            assert!((s.pdf - 0.5).abs() < 1e-6);
            assert!(s.p.x >= -1e-6 && s.p.x <= 2.0 + 1e-6 && s.p.y >= -1e-6 && s.p.y <= 1.0 + 1e-6);
            left += (s.p.x < 1.0) as usize;
        }
        assert!((left as f32 / n as f32 - 0.5).abs() < 0.02);
    }
}
