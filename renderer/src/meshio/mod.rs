//! Mesh file readers and the shape plugins that read them: `obj`
//! (Wavefront OBJ, `tobj`), `ply` (`ply-rs-bw`, ASCII and binary of both
//! endiannesses), `serialized` (Mitsuba's zlib-compressed meshes, several
//! per file, `flate2`) and `gltf` (ours, glTF 2.0, `gltf`). A reader returns an
//! untransformed [`TriangleMesh`]; its plugin's `from_props` applies
//! `to_world` and validates it.

pub mod gltf;
pub mod obj;
pub mod ply;
pub mod serialized;

use crate::error::SceneError;
use crate::geometry::{Shape, TriangleMesh};
use crate::xml::Props;
use glam::Mat4;
use std::path::Path;

/// The shape of a mesh read from `path` (named by `filename` of `p`):
/// transformed by `to_world`, checked, with `face_normals` and `flip_normals`.
pub(crate) fn mesh_shape(
    p: &Props,
    path: &Path,
    mesh: Result<TriangleMesh, MeshFileError>,
    to_world: Mat4,
    flip: bool,
) -> Result<Shape, SceneError> {
    let face_normals = p.bool("face_normals", false)?;
    let mesh = mesh.map_err(|e| SceneError::mesh(p.loc_of("filename"), path, e.0))?;
    mesh.finalize(to_world, face_normals, flip)
        .map(Shape::Mesh)
        .map_err(|e| SceneError::mesh(p.loc_of("filename"), path, e.to_string()))
}

/// Why a mesh file could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshFileError(pub String);

impl std::fmt::Display for MeshFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
