//! The closed set of shapes, with intersection, surface interaction and
//! uniform-by-area position sampling (what area emitters need).

use super::{
    bsplinecurve::BSplineCurve, cylinder::Cylinder, disk::Disk, interaction::SurfaceInteraction,
    linearcurve::LinearCurve, mesh::TriangleMesh, ray::Ray, sphere::Sphere,
};
use glam::{Vec2, Vec3};

/// A shape in world space.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A triangle mesh (`obj`, `ply`, `rectangle`, `cube`, glTF).
    Mesh(TriangleMesh),
    /// An analytic sphere.
    Sphere(Sphere),
    /// An analytic disk.
    Disk(Disk),
    /// An analytic open cylinder.
    Cylinder(Cylinder),
    /// Round linear curves (one BVH primitive per segment).
    LinearCurve(LinearCurve),
    /// Round B-spline curves (one BVH primitive per tessellated piece).
    BSplineCurve(BSplineCurve),
}

/// A point sampled on a shape's surface.
#[derive(Clone, Copy, Debug)]
pub struct PositionSample {
    /// The position.
    pub p: Vec3,
    /// The surface normal there (unit; the emitting side for area lights).
    pub n: Vec3,
    /// Density per unit area.
    pub pdf: f32,
}

impl Shape {
    /// Number of BVH primitives (triangles for a mesh, segments for
    /// curves, 1 otherwise).
    pub fn primitive_count(&self) -> usize {
        match self {
            Shape::Mesh(m) => m.indices.len(),
            Shape::LinearCurve(c) => c.segment_count(),
            Shape::BSplineCurve(c) => c.piece_count_total(),
            _ => 1,
        }
    }

    /// World-space bounds of primitive `prim`.
    pub fn primitive_bounds(&self, prim: usize) -> (Vec3, Vec3) {
        match self {
            Shape::Mesh(m) => m.triangle_bounds(prim),
            Shape::Sphere(s) => s.bounds(),
            Shape::Disk(d) => d.bounds(),
            Shape::Cylinder(c) => c.bounds(),
            Shape::LinearCurve(c) => c.bounds(prim),
            Shape::BSplineCurve(c) => c.bounds(prim),
        }
    }

    /// Total surface area.
    pub fn surface_area(&self) -> f32 {
        match self {
            Shape::Mesh(m) => m.area_total,
            Shape::Sphere(s) => s.surface_area(),
            Shape::Disk(d) => d.surface_area(),
            Shape::Cylinder(c) => c.surface_area(),
            Shape::LinearCurve(c) => c.surface_area(),
            Shape::BSplineCurve(c) => c.surface_area(),
        }
    }

    /// The surface interaction of a hit found by the accelerator.
    pub fn interaction(
        &self,
        ray: &Ray,
        t: f32,
        prim: u32,
        bary: Vec2,
        shape: u32,
    ) -> SurfaceInteraction {
        match self {
            Shape::Mesh(m) => m.interaction(ray, t, prim, bary, shape),
            Shape::Sphere(s) => s.interaction(ray, t, shape),
            Shape::Disk(d) => d.interaction(ray, t, shape),
            Shape::Cylinder(c) => c.interaction(ray, t, shape),
            Shape::LinearCurve(c) => c.interaction(ray, t, prim, shape),
            Shape::BSplineCurve(c) => c.interaction(ray, t, prim, shape),
        }
    }

    /// A position uniformly distributed over the surface area.
    pub fn sample_position(&self, u: Vec2) -> PositionSample {
        match self {
            Shape::Mesh(m) => m.sample_position(u),
            Shape::Sphere(s) => s.sample_position(u),
            Shape::Disk(d) => d.sample_position(u),
            Shape::Cylinder(c) => c.sample_position(u),
            Shape::LinearCurve(c) => c.sample_position(u),
            Shape::BSplineCurve(c) => c.sample_position(u),
        }
    }
}
