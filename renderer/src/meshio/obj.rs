//! Wavefront OBJ meshes as Mitsuba's `obj` plugin reads them: every object
//! and group merged into one mesh, polygons fan-triangulated, and
//! `flip_tex_coords` (default true) mapping `v ← 1 − vt`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | required | the OBJ file (relative to the scene) |
//! | `flip_tex_coords` | boolean | true | `v ← 1 − vt` |
//! | `face_normals` | boolean | false | ignore the file's normals: flat shading |
//! | `flip_normals` | boolean | false | negate geometric and shading normals |
//! | `to_world` | transform | identity | object to world |
//!
//! ```xml
//! <shape type="obj"><string name="filename" value="meshes/bunny.obj"/></shape>
//! ```

use super::mesh_shape;
use super::MeshFileError;
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::geometry::TriangleMesh;
use crate::loader::required_file;
use crate::xml::Props;
use glam::Mat4;
use glam::{Vec2, Vec3};
use std::path::Path;

/// `<shape type="obj">` (parameters in the table above); `to_world` and
/// `flip_normals` are read by the shape family.
pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Shape, SceneError> {
    let path = required_file(p, "filename")?;
    let flip_tex = p.bool("flip_tex_coords", true)?;
    mesh_shape(p, &path, read(&path, flip_tex), to_world, flip)
}

/// Reads an OBJ file.
pub fn read(path: &Path, flip_tex_coords: bool) -> Result<TriangleMesh, MeshFileError> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj(path, &opts)
        .map_err(|e| MeshFileError(format!("not a readable OBJ file: {e}")))?;
    let mut mesh = TriangleMesh::default();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut all_normals = true;
    let mut all_uvs = true;
    for m in &models {
        let mm = &m.mesh;
        let base = mesh.positions.len() as u32;
        let nv = mm.positions.len() / 3;
        mesh.positions.extend(
            mm.positions
                .chunks_exact(3)
                .map(|p| Vec3::new(p[0], p[1], p[2])),
        );
        if mm.normals.len() == mm.positions.len() {
            normals.extend(
                mm.normals
                    .chunks_exact(3)
                    .map(|p| Vec3::new(p[0], p[1], p[2])),
            );
        } else {
            all_normals = false;
        }
        if mm.texcoords.len() == 2 * nv {
            let flip = |v: f32| if flip_tex_coords { 1.0 - v } else { v };
            uvs.extend(
                mm.texcoords
                    .chunks_exact(2)
                    .map(|t| Vec2::new(t[0], flip(t[1]))),
            );
        } else {
            all_uvs = false;
        }
        for t in mm.indices.chunks_exact(3) {
            mesh.indices.push([base + t[0], base + t[1], base + t[2]]);
        }
    }
    mesh.normals = (all_normals && !normals.is_empty()).then_some(normals);
    mesh.uvs = (all_uvs && !uvs.is_empty()).then_some(uvs);
    // tobj tolerates leftover data; a file without a single face is not a mesh.
    if mesh.indices.is_empty() {
        return Err(MeshFileError(
            "the OBJ file contains no faces (expected `f` lines)".into(),
        ));
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_quads_and_flips_v() {
        let dir = std::env::temp_dir().join(format!("fabricgen-obj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("quad.obj");
        std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n").unwrap();
        let m = read(&p, true).unwrap();
        assert_eq!(m.indices.len(), 2);
        assert!(m.normals.is_none());
        let uvs = m.uvs.unwrap();
        assert_eq!(uvs[0], Vec2::new(0.0, 1.0));
        let empty = dir.join("empty.obj");
        std::fs::write(&empty, "# nothing\nv 0 0 0\n").unwrap();
        assert!(read(&empty, true).is_err());
    }
}
