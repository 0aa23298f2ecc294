//! The ray-scene accelerator: one compressed wide BVH (CWBVH, Ylitie et al.
//! 2017, built with PLOC and reinsertion by `obvhs`) over every primitive of
//! every shape. This is the only module that knows `obvhs`.
//!
//! Triangles are stored inline in BVH order as `(p0, e1, e2)` for
//! Möller–Trumbore; spheres, disks, cylinders and curve segments call their analytic intersectors.
//! The ids `obvhs` hands back are slots in its `primitive_indices`; the
//! records are reordered at build time so a slot indexes them directly.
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
//! size, then input order: deterministic), in `O(n log n)`, and converted to the
//! same CWBVH; such boxes overlap whatever the tree, so little is lost.
//! The loader keeps world coordinates within ±[`MAX_COORDINATE`], so box
//! areas and the builder's summed costs stay finite in `f32` (about 1e19
//! overflows them and `obvhs` fails).

use crate::geometry::{Ray, Shape};
use glam::{Vec2, Vec3};
use obvhs::bvh2::{node::Bvh2Node, Bvh2};
use obvhs::cwbvh::bvh2_to_cwbvh::bvh2_to_cwbvh;
use obvhs::{aabb::Aabb, cwbvh::CwBvh, ray::Ray as BvhRay, Boundable, BvhBuildParams};
use std::collections::HashMap;
use std::time::{Duration, Instant};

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
/// centroid axis, one primitive per leaf (the CWBVH conversion packs them).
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
    bvh: CwBvh,
    records: Vec<Record>,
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

/// The `obvhs` ray. Negative zeros in the direction are made positive:
/// `obvhs` takes the slab order from `d < 0` but the inverse from
/// `signum(d)`, which disagree for `-0.0` and make axis-aligned rays miss.
#[inline(always)]
fn bvh_ray(ray: &Ray) -> BvhRay {
    BvhRay::new(ray.o.into(), (ray.d + Vec3::ZERO).into(), 0.0, ray.tmax)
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
        let bvh = if bounds.is_empty() {
            CwBvh::default()
        } else if heavily_overlapping(&bounds) {
            // as `build_cwbvh` converts its tree (at most 3 primitives a leaf)
            bvh2_to_cwbvh(&median_bvh2(&bounds), 3, true, false)
        } else {
            let mut core = Duration::default();
            obvhs::cwbvh::builder::build_cwbvh(&bounds, BvhBuildParams::medium_build(), &mut core)
        };
        let records = bvh
            .primitive_indices
            .iter()
            .map(|&i| records[i as usize])
            .collect();
        Self {
            bvh,
            records,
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
        if self.records.is_empty() {
            return None;
        }
        let mut hit = obvhs::ray::RayHit::none();
        let mut bary = Vec2::ZERO;
        let found = self.bvh.ray_traverse(bvh_ray(ray), &mut hit, |br, id| {
            let rec = &self.records[id];
            match rec.geom {
                // Barycentrics of the closest triangle so far are kept, so
                // the winner needs no second intersection test.
                Geom::Triangle { p0, e1, e2 } => {
                    match intersect_triangle(ray.o, ray.d, br.tmax, p0, e1, e2) {
                        Some((t, u, v)) => {
                            bary = Vec2::new(u, v);
                            t
                        }
                        None => f32::INFINITY,
                    }
                }
                Geom::Analytic => {
                    let r = Ray {
                        tmax: br.tmax,
                        ..*ray
                    };
                    self.test(shapes, rec, &r)
                }
            }
        });
        if !found {
            return None;
        }
        let rec = self.records[hit.primitive_id as usize];
        let bary = if matches!(rec.geom, Geom::Triangle { .. }) {
            bary
        } else {
            Vec2::ZERO
        };
        Some(Hit {
            t: hit.t,
            shape: rec.shape,
            prim: rec.prim,
            bary,
        })
    }

    /// Whether anything blocks `ray` before `ray.tmax`.
    pub fn occluded(&self, shapes: &[Shape], ray: &Ray) -> bool {
        if self.records.is_empty() {
            return false;
        }
        let bray = bvh_ray(ray);
        !self
            .bvh
            .ray_traverse_miss(bray, |_, id| self.test(shapes, &self.records[id], ray))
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
