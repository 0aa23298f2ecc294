//! The ray-scene accelerator: one BVH over every primitive of every shape,
//! built as a binary tree by `obvhs` (PLOC with reinsertion and leaf
//! collapse, Meister and Bittner 2018) and walked as the four-wide tree of
//! [`bvh4`] (children's boxes tested four at a time, closest hit in near
//! to far order, any hit for shadow rays). This is the only module that
//! knows `obvhs`.
//!
//! Triangles are stored inline in BVH order as `(p0, e1, e2)` for
//! Möller–Trumbore; spheres, disks, cylinders and curve segments call their analytic intersectors.
//! The leaves of the `obvhs` tree name slots in its `primitive_indices`;
//! the records are reordered at build time so a slot indexes them directly.
//!
//! Degenerate triangles (zero area, or a non-finite edge product) can never
//! be hit by Möller–Trumbore (their determinant is zero), so they are not
//! put in the BVH: a mesh of coincident vertices costs nothing to build.
//! Coincident triangles (exactly the same three corners, in any order, in
//! any shape) are put in once, the first in scene order: a ray meets them
//! all at the same distance, and PLOC, whose merge costs then tie, would
//! merge one pair per pass (quadratic: 30 000 copies took 36 s).
//! Nested boxes (concentric spheres, a stack of large overlapping
//! primitives) tie PLOC the same way: every box's cheapest partner is any
//! box inside it, few pairs agree, and each pass merges a handful (20 000
//! concentric spheres took 34 s). Where the boxes' summed half-areas exceed
//! [`OVERLAP_BUILD`] times the count times the scene box's (the average box
//! is that large a part of the scene; ordinary scenes have tiny boxes and
//! stay far below), the binary tree is built top down instead, splitting
//! at the median centroid along the widest centroid axis (ties by box
//! size, then input order: deterministic), in `O(n log n)`, and collapsed
//! the same way; such boxes overlap whatever the tree, so little is lost.
//! The loader keeps world coordinates within ±[`MAX_COORDINATE`], so box
//! areas and the builder's summed costs stay finite in `f32` (about 1e19
//! overflows them and `obvhs` fails).

mod bvh4;
mod tri4;

use crate::geometry::{Ray, Shape};
use bvh4::{BinaryNode, Bvh4, SlabRay};
use glam::{Vec2, Vec3};
use obvhs::bvh2::{node::Bvh2Node, Bvh2};
use obvhs::{aabb::Aabb, Boundable, BvhBuildParams};
use std::collections::HashMap;
use std::time::{Duration, Instant};
use tri4::Tri4;

/// A triangle's corners as bit patterns, sorted (so any order of the same
/// corners gives the same key).
fn sorted_corners(a: Vec3, b: Vec3, c: Vec3) -> [[u32; 3]; 3] {
    let mut k = [a, b, c].map(|p| p.to_array().map(f32::to_bits));
    k.sort_unstable();
    k
}

/// FNV-1a over the key's words.
fn hash_corners(k: &[[u32; 3]; 3]) -> u64 {
    k.iter().flatten().fold(0xcbf2_9ce4_8422_2325, |h, &w| {
        (h ^ w as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Whether `rec` is a triangle with exactly the corners `key` (read from
/// its mesh: `p0 + e1` need not round back to the corner).
fn same_corners(shapes: &[Shape], rec: &Record, key: &[[u32; 3]; 3]) -> bool {
    match &shapes[rec.shape as usize] {
        Shape::Mesh(m) => {
            let [a, b, c] = m.triangle(rec.prim as usize);
            sorted_corners(a, b, c) == *key
        }
        _ => false,
    }
}

/// The average share of the scene box's half-area above which the boxes
/// are built top down at the median (module docs).
pub const OVERLAP_BUILD: f32 = 0.05;

/// Fewer primitives than this are always built with PLOC.
const MEDIAN_BUILD_MIN: usize = 256;

/// Whether the boxes overlap so much that PLOC would crawl (module docs).
fn heavily_overlapping(bounds: &[Bounds]) -> bool {
    if bounds.len() < MEDIAN_BUILD_MIN {
        return false;
    }
    let root = bounds.iter().fold(Aabb::empty(), |a, b| a.union(&b.0));
    let sum: f64 = bounds.iter().map(|b| b.0.half_area() as f64).sum();
    sum > OVERLAP_BUILD as f64 * bounds.len() as f64 * root.half_area() as f64
}

/// A binary BVH built top down at the median centroid of the widest
/// centroid axis, one primitive per leaf.
fn median_bvh2(bounds: &[Bounds]) -> Bvh2 {
    let n = bounds.len();
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut nodes = vec![Bvh2Node::default(); 2 * n - 1];
    // (node slot, range of `order`)
    let mut todo = vec![(0usize, 0usize, n)];
    let mut next = 1usize;
    while let Some((slot, lo, hi)) = todo.pop() {
        let ids = &mut order[lo..hi];
        let aabb = ids
            .iter()
            .fold(Aabb::empty(), |a, &i| a.union(&bounds[i as usize].0));
        if hi - lo == 1 {
            nodes[slot] = Bvh2Node::new(aabb, 1, lo as u32);
            continue;
        }
        let cb = ids.iter().fold(Aabb::empty(), |mut a, &i| {
            a.extend(bounds[i as usize].0.center());
            a
        });
        let d = cb.diagonal();
        let axis = if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        };
        let key = |i: &u32| {
            let b = &bounds[*i as usize].0;
            (b.center_axis(axis), b.half_area(), *i)
        };
        let mid = ids.len() / 2;
        ids.select_nth_unstable_by(mid, |a, b| {
            let (ka, kb) = (key(a), key(b));
            ka.0.total_cmp(&kb.0)
                .then(ka.1.total_cmp(&kb.1))
                .then(ka.2.cmp(&kb.2))
        });
        nodes[slot] = Bvh2Node::new(aabb, 0, next as u32);
        todo.push((next, lo, lo + mid));
        todo.push((next + 1, lo + mid, hi));
        next += 2;
    }
    Bvh2 {
        nodes,
        primitive_indices: order,
        ..Bvh2::default()
    }
}

/// The largest world-space coordinate magnitude a shape may reach: a box
/// of this extent has a surface area of 6e24, and a sum of 1e8 such areas
/// stays far below `f32::MAX` (3.4e38).
pub const MAX_COORDINATE: f32 = 1e12;

#[derive(Clone, Copy, Debug)]
enum Geom {
    Triangle { p0: Vec3, e1: Vec3, e2: Vec3 },
    Analytic,
}

#[derive(Clone, Copy, Debug)]
struct Record {
    geom: Geom,
    shape: u32,
    prim: u32,
}

struct Bounds(Aabb);

impl Boundable for Bounds {
    fn aabb(&self) -> Aabb {
        self.0
    }
}

/// A closest hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray.
    pub t: f32,
    /// Shape index.
    pub shape: u32,
    /// Primitive (triangle) index within the shape.
    pub prim: u32,
    /// Barycentrics `(b1, b2)` for triangles; zero otherwise.
    pub bary: Vec2,
}

/// The accelerator over a fixed list of shapes.
pub struct Accel {
    bvh: Bvh4,
    records: Vec<Record>,
    /// The leaves of triangles only, four lanes each ([`tri4`]).
    packs: Vec<Tri4>,
    /// Per slot that starts a leaf of triangles only: its pack in `packs`;
    /// [`NO_PACK`] otherwise.
    leaf_pack: Vec<u32>,
    /// Time spent building the BVH.
    pub build_time: Duration,
}

/// Möller–Trumbore: `(t, b1, b2)` of a hit in `(0, tmax)`.
#[inline(always)]
fn intersect_triangle(
    o: Vec3,
    d: Vec3,
    tmax: f32,
    p0: Vec3,
    e1: Vec3,
    e2: Vec3,
) -> Option<(f32, f32, f32)> {
    let pvec = d.cross(e2);
    let det = e1.dot(pvec);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let tvec = o - p0;
    let u = tvec.dot(pvec) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let qvec = tvec.cross(e1);
    let v = d.dot(qvec) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(qvec) * inv;
    (t > 0.0 && t < tmax).then_some((t, u, v))
}

/// Most primitives in a leaf of the binary tree (before collapse to four
/// wide): a leaf of triangles fills one [`Tri4`].
const MAX_LEAF: u32 = 4;

/// [`Accel::leaf_pack`] of a slot without a pack.
const NO_PACK: u32 = u32::MAX;

/// The binary tree's nodes as [`bvh4`] reads them.
fn binary_nodes(bvh: &Bvh2) -> Vec<BinaryNode> {
    bvh.nodes
        .iter()
        .map(|n| BinaryNode {
            lo: n.aabb().min.into(),
            hi: n.aabb().max.into(),
            first: n.first_index,
            count: n.prim_count,
        })
        .collect()
}

impl Accel {
    /// Builds the BVH over all primitives of `shapes`.
    pub fn build(shapes: &[Shape]) -> Self {
        let start = Instant::now();
        let mut records = Vec::new();
        let mut bounds = Vec::new();
        // First record of each set of triangle corners (see the module docs).
        let mut corners_seen: HashMap<u64, usize> = HashMap::new();
        for (si, shape) in shapes.iter().enumerate() {
            for prim in 0..shape.primitive_count() {
                let geom = match shape {
                    Shape::Mesh(m) => {
                        let [a, b, c] = m.triangle(prim);
                        let (e1, e2) = (b - a, c - a);
                        let n = e1.cross(e2);
                        if !(n.length_squared() > 0.0) || !n.is_finite() {
                            continue;
                        }
                        let key = sorted_corners(a, b, c);
                        let h = hash_corners(&key);
                        match corners_seen.get(&h) {
                            Some(&first) if same_corners(shapes, &records[first], &key) => continue,
                            Some(_) => {}
                            None => {
                                corners_seen.insert(h, records.len());
                            }
                        }
                        Geom::Triangle { p0: a, e1, e2 }
                    }
                    _ => Geom::Analytic,
                };
                let (lo, hi) = shape.primitive_bounds(prim);
                bounds.push(Bounds(Aabb::new(lo.into(), hi.into())));
                records.push(Record {
                    geom,
                    shape: si as u32,
                    prim: prim as u32,
                });
            }
        }
        let bvh2 = if bounds.is_empty() {
            Bvh2::default()
        } else if heavily_overlapping(&bounds) {
            median_bvh2(&bounds)
        } else {
            let mut core = Duration::default();
            let params = BvhBuildParams {
                max_prims_per_leaf: MAX_LEAF,
                ..BvhBuildParams::medium_build()
            };
            obvhs::bvh2::builder::build_bvh2(&bounds, params, &mut core)
        };
        let records: Vec<Record> = bvh2
            .primitive_indices
            .iter()
            .map(|&i| records[i as usize])
            .collect();
        let bvh = Bvh4::from_binary(&binary_nodes(&bvh2));
        let mut packs = Vec::new();
        let mut leaf_pack = vec![NO_PACK; records.len()];
        for (first, count) in bvh.leaves() {
            let tris: Vec<(Vec3, Vec3, Vec3)> = records[first..first + count]
                .iter()
                .filter_map(|r| match r.geom {
                    Geom::Triangle { p0, e1, e2 } => Some((p0, e1, e2)),
                    Geom::Analytic => None,
                })
                .collect();
            if tris.len() == count && count <= 4 {
                leaf_pack[first] = packs.len() as u32;
                packs.push(Tri4::new(&tris));
            }
        }
        Self {
            bvh,
            records,
            packs,
            leaf_pack,
            build_time: start.elapsed(),
        }
    }

    #[inline(always)]
    fn test(&self, shapes: &[Shape], rec: &Record, ray: &Ray) -> f32 {
        match rec.geom {
            Geom::Triangle { p0, e1, e2 } => intersect_triangle(ray.o, ray.d, ray.tmax, p0, e1, e2)
                .map_or(f32::INFINITY, |h| h.0),
            Geom::Analytic => match &shapes[rec.shape as usize] {
                Shape::Sphere(s) => s.intersect(ray).unwrap_or(f32::INFINITY),
                Shape::Disk(d) => d.intersect(ray).unwrap_or(f32::INFINITY),
                Shape::Cylinder(c) => c.intersect(ray).unwrap_or(f32::INFINITY),
                Shape::LinearCurve(c) => {
                    c.intersect(rec.prim as usize, ray).unwrap_or(f32::INFINITY)
                }
                Shape::BSplineCurve(c) => {
                    c.intersect(rec.prim as usize, ray).unwrap_or(f32::INFINITY)
                }
                Shape::Mesh(_) => f32::INFINITY,
            },
        }
    }

    /// The closest hit along `ray` within `ray.tmax`.
    pub fn intersect(&self, shapes: &[Shape], ray: &Ray) -> Option<Hit> {
        // Barycentrics of the closest triangle so far are kept, so the
        // winner needs no second intersection test.
        let mut bary = Vec2::ZERO;
        let leaf = |first: usize, count: usize, tmax: f32| {
            let pack = self.leaf_pack[first];
            if pack != NO_PACK {
                let (lane, t, b) = self.packs[pack as usize].closest(ray.o, ray.d, tmax)?;
                bary = b;
                return Some((first + lane, t));
            }
            let mut best = None;
            let mut tmax = tmax;
            for slot in first..first + count {
                let rec = &self.records[slot];
                let t = match rec.geom {
                    Geom::Triangle { p0, e1, e2 } => {
                        match intersect_triangle(ray.o, ray.d, tmax, p0, e1, e2) {
                            Some((t, u, v)) => {
                                bary = Vec2::new(u, v);
                                t
                            }
                            None => f32::INFINITY,
                        }
                    }
                    Geom::Analytic => self.test(shapes, rec, &Ray { tmax, ..*ray }),
                };
                if t < tmax {
                    tmax = t;
                    best = Some((slot, t));
                }
            }
            best
        };
        let (slot, t) = self
            .bvh
            .closest(&SlabRay::new(ray.o, ray.d), ray.tmax, leaf)?;
        let rec = self.records[slot];
        let bary = if matches!(rec.geom, Geom::Triangle { .. }) {
            bary
        } else {
            Vec2::ZERO
        };
        Some(Hit {
            t,
            shape: rec.shape,
            prim: rec.prim,
            bary,
        })
    }

    /// Whether anything blocks `ray` before `ray.tmax`.
    pub fn occluded(&self, shapes: &[Shape], ray: &Ray) -> bool {
        let leaf = |first: usize, count: usize| {
            let pack = self.leaf_pack[first];
            if pack != NO_PACK {
                return self.packs[pack as usize].any(ray.o, ray.d, ray.tmax);
            }
            (first..first + count)
                .any(|slot| self.test(shapes, &self.records[slot], ray) < ray.tmax)
        };
        self.bvh.any(&SlabRay::new(ray.o, ray.d), ray.tmax, leaf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{primitives, sphere::Sphere};
    use glam::Mat4;

    #[test]
    fn closest_hit_across_shapes() {
        let quad = primitives::rectangle()
            .finalize(
                Mat4::from_translation(Vec3::new(0.0, 0.0, -1.0)),
                false,
                false,
            )
            .unwrap();
        let shapes = vec![
            Shape::Mesh(quad),
            Shape::Sphere(
                Sphere::new(Vec3::new(0.0, 0.0, 2.0), 0.5, Mat4::IDENTITY, false).unwrap(),
            ),
        ];
        let accel = Accel::build(&shapes);
        let down = Ray::new(Vec3::new(0.2, 0.3, 5.0), -Vec3::Z);
        let h = accel.intersect(&shapes, &down).unwrap();
        assert_eq!(h.shape, 1);
        let aside = Ray::new(Vec3::new(0.9, -0.9, 5.0), -Vec3::Z);
        let h = accel.intersect(&shapes, &aside).unwrap();
        assert_eq!(h.shape, 0);
        assert!((h.t - 6.0).abs() < 1e-5);
        // Barycentrics reproduce the hit point (the obvhs pitfall: not scaled by area).
        let si = shapes[0].interaction(&aside, h.t, h.prim, h.bary, 0);
        assert!((si.p - Vec3::new(0.9, -0.9, -1.0)).length() < 1e-5);
        assert!((si.uv - Vec2::new(0.95, 0.05)).length() < 1e-5);
        assert!(accel.occluded(&shapes, &down));
        let short = Ray { tmax: 2.0, ..down };
        assert!(!accel.occluded(&shapes, &short));
        assert!(accel
            .intersect(&shapes, &Ray::new(Vec3::new(3.0, 0.0, 5.0), -Vec3::Z))
            .is_none());
        // Axis-aligned rays with negative zeros (-Vec3::Z is (-0, -0, -1)) still hit.
        let up = Ray::new(Vec3::new(0.1, 0.2, -5.0), Vec3::new(-0.0, -0.0, 1.0));
        assert_eq!(accel.intersect(&shapes, &up).unwrap().shape, 0);
    }

    /// Concentric spheres take the median build; every closest hit and
    /// occlusion agrees with testing each sphere in turn.
    #[test]
    fn nested_boxes_build_at_the_median_and_still_hit_right() {
        use crate::math::Pcg32;
        let shapes: Vec<Shape> = (0..600)
            .map(|i| {
                // radii 1..=600 in a shuffled order, centres a little apart
                let r = 1.0 + ((i * 7919) % 600) as f32;
                let c = Vec3::new(0.01 * (i % 5) as f32, 0.0, -0.02 * (i % 3) as f32);
                Shape::Sphere(Sphere::new(c, r, Mat4::IDENTITY, false).unwrap())
            })
            .collect();
        let bounds: Vec<Bounds> = shapes
            .iter()
            .map(|s| {
                let (lo, hi) = s.primitive_bounds(0);
                Bounds(Aabb::new(lo.into(), hi.into()))
            })
            .collect();
        assert!(heavily_overlapping(&bounds));
        let accel = Accel::build(&shapes);
        let mut rng = Pcg32::new(5, 1);
        let mut u = || 2.0 * rng.next_f32() - 1.0;
        for _ in 0..300 {
            let o = Vec3::new(u(), u(), u()) * 800.0;
            let d = Vec3::new(u(), u(), u()).normalize();
            let ray = Ray::new(o, d);
            let brute = shapes
                .iter()
                .enumerate()
                .filter_map(|(i, s)| match s {
                    Shape::Sphere(sp) => sp.intersect(&ray).map(|t| (t, i as u32)),
                    _ => None,
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let hit = accel.intersect(&shapes, &ray).map(|h| (h.t, h.shape));
            assert_eq!(hit, brute, "ray {o} {d}");
            assert_eq!(accel.occluded(&shapes, &ray), brute.is_some());
        }
    }

    /// A heightfield grid (triangles sharing edges and vertices) and
    /// spheres: every closest hit and occlusion equals testing every
    /// primitive in turn, for random rays, and for axis-aligned rays with
    /// signed zeros aimed exactly at grid vertices and edge midpoints.
    #[test]
    fn hits_equal_testing_every_primitive() {
        use crate::geometry::TriangleMesh;
        use crate::math::Pcg32;
        let n = 24u32;
        let height = |x: f32, y: f32| 0.3 * (0.7 * x).sin() * (0.5 * y).cos();
        let mesh = TriangleMesh {
            positions: (0..n * n)
                .map(|i| {
                    let (x, y) = ((i % n) as f32, (i / n) as f32);
                    Vec3::new(x, y, height(x, y))
                })
                .collect(),
            indices: (0..(n - 1) * (n - 1))
                .flat_map(|c| {
                    let v = (c / (n - 1)) * n + c % (n - 1);
                    [[v, v + 1, v + n], [v + 1, v + n + 1, v + n]]
                })
                .collect(),
            ..Default::default()
        }
        .finalize(Mat4::IDENTITY, false, false)
        .unwrap();
        let mut shapes = vec![Shape::Mesh(mesh)];
        for i in 0..6 {
            let c = Vec3::new(3.0 + 3.0 * i as f32, 4.0 + 2.0 * i as f32, 0.5);
            shapes.push(Shape::Sphere(
                Sphere::new(c, 0.4 + 0.2 * i as f32, Mat4::IDENTITY, false).unwrap(),
            ));
        }
        let accel = Accel::build(&shapes);
        let brute = |ray: &Ray| {
            let mut best: Option<(f32, u32, u32)> = None;
            for (si, s) in shapes.iter().enumerate() {
                for prim in 0..s.primitive_count() {
                    let t = match s {
                        Shape::Mesh(m) => {
                            let [a, b, c] = m.triangle(prim);
                            intersect_triangle(ray.o, ray.d, ray.tmax, a, b - a, c - a).map(|h| h.0)
                        }
                        Shape::Sphere(sp) => sp.intersect(ray),
                        _ => None,
                    };
                    if let Some(t) = t {
                        if best.is_none_or(|b| t < b.0) {
                            best = Some((t, si as u32, prim as u32));
                        }
                    }
                }
            }
            best
        };
        let mut rng = Pcg32::new(7, 2);
        let mut u = || rng.next_f32();
        let mut rays = Vec::new();
        for _ in 0..3000 {
            let o = Vec3::new(u() * 30.0 - 3.0, u() * 30.0 - 3.0, u() * 6.0 - 3.0);
            let d = (Vec3::new(u(), u(), u()) * 2.0 - 1.0).normalize();
            rays.push(Ray::new(o, d));
        }
        for k in 0..400u32 {
            // a vertex, or the midpoint of a grid edge, straight from above or below
            let (x, y) = ((k * 7 % n) as f32, (k * 11 % n) as f32);
            let (x, y) = if k % 3 == 1 { (x + 0.5, y) } else { (x, y) };
            let z: f32 = if k % 2 == 0 { 5.0 } else { -5.0 };
            let d = Vec3::new(-0.0, if k % 4 < 2 { 0.0 } else { -0.0 }, -z.signum());
            rays.push(Ray::new(Vec3::new(x, y, z), d));
        }
        let mut hits = 0;
        for ray in rays {
            for tmax in [f32::INFINITY, 4.0] {
                let ray = Ray { tmax, ..ray };
                let b = brute(&ray);
                let h = accel.intersect(&shapes, &ray);
                assert_eq!(
                    h.map(|h| h.t),
                    b.map(|b| b.0),
                    "ray {} {} tmax {tmax}",
                    ray.o,
                    ray.d
                );
                if let (Some(h), Some(b)) = (h, b) {
                    // on a shared edge another triangle may win at the same t
                    if (h.shape, h.prim) != (b.1, b.2) {
                        let [p, q, r] = match &shapes[h.shape as usize] {
                            Shape::Mesh(m) => m.triangle(h.prim as usize),
                            _ => panic!("a sphere tied at {}", h.t),
                        };
                        let t = intersect_triangle(ray.o, ray.d, tmax, p, q - p, r - p);
                        assert_eq!(t.map(|t| t.0), Some(h.t));
                    }
                }
                assert_eq!(accel.occluded(&shapes, &ray), b.is_some());
                hits += b.is_some() as u32;
            }
        }
        assert!(hits > 1500 && hits < 5500, "{hits}");
    }

    /// Small boxes spread over the scene (a fine grid of triangles) keep PLOC.
    #[test]
    fn ordinary_meshes_keep_ploc() {
        let mesh = crate::geometry::TriangleMesh {
            positions: (0..64 * 64)
                .map(|i| Vec3::new((i % 64) as f32, (i / 64) as f32, 0.0))
                .collect(),
            indices: (0..63 * 63)
                .flat_map(|c| {
                    let v = (c / 63) * 64 + c % 63;
                    [[v, v + 1, v + 64], [v + 1, v + 65, v + 64]]
                })
                .collect(),
            ..Default::default()
        };
        let bounds: Vec<Bounds> = (0..mesh.indices.len())
            .map(|t| {
                let [a, b, c] = mesh.triangle(t);
                Bounds(Aabb::new(a.min(b).min(c).into(), a.max(b).max(c).into()))
            })
            .collect();
        assert!(!heavily_overlapping(&bounds));
    }

    #[test]
    fn degenerate_and_coincident_triangles_are_left_out() {
        use crate::geometry::TriangleMesh;
        // Two copies of a triangle (the second with its corners rotated),
        // one degenerate triangle, then a distinct one.
        let mesh = TriangleMesh {
            // 0.5 + (0.1 - 0.5) is not 0.1 in f32: the kept copy's p0 + e1
            // does not give back its corner.
            positions: vec![
                Vec3::new(0.5, 0.5, 0.3),
                Vec3::new(0.1, 0.5, 0.3),
                Vec3::new(0.5, 0.1, 0.3),
                Vec3::new(0.1, 0.1, 0.3),
            ],
            indices: vec![[0, 1, 2], [1, 2, 0], [3, 3, 3], [1, 3, 2]],
            ..Default::default()
        }
        .finalize(Mat4::IDENTITY, false, false)
        .unwrap();
        let shapes = vec![Shape::Mesh(mesh)];
        let accel = Accel::build(&shapes);
        assert_eq!(accel.records.len(), 2);
        // The first copy is the one kept, and both surfaces are still hit.
        let h = accel
            .intersect(&shapes, &Ray::new(Vec3::new(0.4, 0.4, 1.0), -Vec3::Z))
            .unwrap();
        assert_eq!(h.prim, 0);
        let h = accel
            .intersect(&shapes, &Ray::new(Vec3::new(0.2, 0.2, 1.0), -Vec3::Z))
            .unwrap();
        assert_eq!(h.prim, 3);
    }
}
