//! Mesh file readers: Wavefront OBJ (`tobj`), glTF 2.0 (`gltf`) and PLY (`ply-rs-bw`, ASCII and
//! binary of both endiannesses). They return an untransformed
//! [`TriangleMesh`]; the loader applies `to_world` and validates it.

pub mod gltf;
pub mod obj;
pub mod ply;

/// Why a mesh file could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshFileError(pub String);

impl std::fmt::Display for MeshFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
