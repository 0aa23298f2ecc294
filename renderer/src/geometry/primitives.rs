//! Built-in meshes: Mitsuba's `rectangle` (the square [−1, 1]² at z = 0,
//! normal +z) and `cube` ([−1, 1]³, outward normals), with its normals and UVs.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `to_world` | transform | identity | object to world |
//! | `flip_normals` | boolean | false | negate geometric and shading normals |
//!
//! ```xml
//! <shape type="rectangle"><transform name="to_world"><scale value="2"/></transform></shape>
//! ```

use super::mesh::TriangleMesh;
use super::Shape;
use crate::error::SceneError;
use crate::xml::Props;
use glam::Mat4;
use glam::{Vec2, Vec3};

/// The shape of a built-in mesh.
fn shape(p: &Props, mesh: TriangleMesh, to_world: Mat4, flip: bool) -> Result<Shape, SceneError> {
    let node = p.node();
    mesh.finalize(to_world, false, flip)
        .map(Shape::Mesh)
        .map_err(|e| SceneError::invalid(node.loc.clone(), format!("{}: {e}", node.describe())))
}

/// `<shape type="rectangle">`; `to_world` and `flip_normals` are read by the shape family.
pub(crate) fn rectangle_from_props(
    p: &Props,
    to_world: Mat4,
    flip: bool,
) -> Result<Shape, SceneError> {
    shape(p, rectangle(), to_world, flip)
}

/// `<shape type="cube">`; `to_world` and `flip_normals` are read by the shape family.
pub(crate) fn cube_from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Shape, SceneError> {
    shape(p, cube(), to_world, flip)
}

/// `[-1,1]²` in the local xy plane, normal +z, `uv = ((x+1)/2, (y+1)/2)`.
pub fn rectangle() -> TriangleMesh {
    let positions = vec![
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
    ];
    let uvs = positions
        .iter()
        .map(|p| Vec2::new((p.x + 1.0) / 2.0, (p.y + 1.0) / 2.0))
        .collect();
    TriangleMesh {
        positions,
        normals: Some(vec![Vec3::Z; 4]),
        uvs: Some(uvs),
        indices: vec![[0, 1, 2], [2, 3, 0]],
        parallelogram: true,
        ..Default::default()
    }
}

/// `[-1,1]³`: 24 vertices, 12 triangles, flat outward normals; each face's
/// UVs cover `[0,1]²` as measured on Mitsuba 3.9.1 (spec §6).
pub fn cube() -> TriangleMesh {
    // (outward normal, uv of a point p on that face)
    type UvFn = fn(Vec3) -> Vec2;
    let faces: [(Vec3, UvFn); 6] = [
        (Vec3::X, |p| Vec2::new((p.y + 1.0) / 2.0, (1.0 - p.z) / 2.0)),
        (-Vec3::X, |p| {
            Vec2::new((p.y + 1.0) / 2.0, (p.z + 1.0) / 2.0)
        }),
        (Vec3::Y, |p| Vec2::new((1.0 - p.x) / 2.0, (1.0 - p.z) / 2.0)),
        (-Vec3::Y, |p| {
            Vec2::new((p.z + 1.0) / 2.0, (p.x + 1.0) / 2.0)
        }),
        (Vec3::Z, |p| Vec2::new((p.y + 1.0) / 2.0, (p.x + 1.0) / 2.0)),
        (-Vec3::Z, |p| {
            Vec2::new((1.0 - p.y) / 2.0, (p.x + 1.0) / 2.0)
        }),
    ];
    let mut m = TriangleMesh {
        normals: Some(Vec::new()),
        uvs: Some(Vec::new()),
        ..Default::default()
    };
    for (n, uv) in faces {
        // Two tangents spanning the face, with a × b = n.
        let a = if n.x != 0.0 {
            Vec3::Y
        } else if n.y != 0.0 {
            Vec3::Z
        } else {
            Vec3::X
        };
        let b = n.cross(a);
        let base = m.positions.len() as u32;
        for (sa, sb) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = n + a * sa + b * sb;
            m.positions.push(p);
            if let Some(v) = m.normals.as_mut() {
                v.push(n);
            }
            if let Some(v) = m.uvs.as_mut() {
                v.push(uv(p));
            }
        }
        m.indices.push([base, base + 1, base + 2]);
        m.indices.push([base + 2, base + 3, base]);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Mat4;

    #[test]
    fn cube_faces_point_outward() {
        let c = cube().finalize(Mat4::IDENTITY, false, false).unwrap();
        assert_eq!(c.positions.len(), 24);
        assert_eq!(c.indices.len(), 12);
        assert!((c.area_total - 24.0).abs() < 1e-4);
        for t in &c.indices {
            let [a, b, d] = t.map(|i| c.positions[i as usize]);
            let n = (b - a).cross(d - a).normalize();
            let centre = (a + b + d) / 3.0;
            assert!(n.dot(centre) > 0.0, "outward");
            assert!((n - c.normals.as_ref().unwrap()[t[0] as usize]).length() < 1e-6);
        }
        let r = rectangle().finalize(Mat4::IDENTITY, false, false).unwrap();
        let [a, b, d] = r.triangle(0);
        assert!((b - a).cross(d - a).z > 0.0);
    }
}
