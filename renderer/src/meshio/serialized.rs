//! Mitsuba's `serialized` meshes: one or more zlib-compressed triangle
//! meshes in one file, read as Mitsuba 3.9.1's `serialized` shape does
//! (`src/shapes/serialized.cpp`, whose manual describes the format).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | required | the `.serialized` file (relative to the scene) |
//! | `shape_index` | integer | 0 | which mesh of the file (0-based) |
//! | `face_normals` | boolean | false | ignore the file's normals: flat shading |
//! | `flip_normals` | boolean | false | negate geometric and shading normals |
//! | `to_world` | transform | identity | object to world |
//!
//! # Format (little endian)
//! Each mesh: `u16` 0x041C, `u16` version (3 or 4), then a zlib stream
//! holding `u32` flags (0x1 normals, 0x2 texture coordinates, 0x8 vertex
//! colours, 0x1000 single / 0x2000 double precision), in version 4 a
//! NUL-terminated name, `u64` vertex count, `u64` triangle count, positions
//! (xyz), normals (xyz, if flagged), texture coordinates (uv, if flagged),
//! colours (rgb, if flagged; skipped, as Mitsuba does), and `u32` vertex
//! index triples. Meshes are concatenated; the file ends with the byte
//! offset of each mesh (`u64` in version 4, `u32` in version 3) and the
//! `u32` number of meshes, which is how mesh `shape_index` > 0 is found.
//! Texture coordinates are used as stored (no `v` flip); a mesh without
//! normals gets smooth normals computed, as Mitsuba's. The face-normals flag
//! 0x10 in the file is ignored, as in Mitsuba 3.
//!
//! Limits: the file is a regular file within `file-bytes`; the vertex and
//! triangle counts a mesh declares are at most `mesh-elements` (2²⁸), and
//! arrays grow as data actually arrives, so a small file declaring a huge
//! mesh fails on its missing data, not by allocating (see
//! [`crate::limits`]). A `shape_index` beyond the file's meshes is an error
//! naming how many there are.
//!
//! ```xml
//! <shape type="serialized">
//!     <string name="filename" value="meshes/scene.serialized"/>
//!     <integer name="shape_index" value="2"/>
//! </shape>
//! ```

use super::{mesh_shape, MeshFileError};
use crate::error::SceneError;
use crate::geometry::{Shape, TriangleMesh};
use crate::loader::required_file;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};
use std::io::Read;
use std::path::Path;

const MAGIC: u16 = 0x041C;
const HAS_NORMALS: u32 = 0x0001;
const HAS_TEXCOORDS: u32 = 0x0002;
const HAS_COLORS: u32 = 0x0008;
const DOUBLE_PRECISION: u32 = 0x2000;
/// The longest mesh name read (a name is informative only).
const MAX_NAME: usize = 1 << 16;

/// `<shape type="serialized">` (parameters in the table above); `to_world`
/// and `flip_normals` are read by the shape family.
pub(crate) fn from_props(p: &Props, to_world: Mat4, flip: bool) -> Result<Shape, SceneError> {
    let path = required_file(p, "filename")?;
    let index = p.int("shape_index", 0)?;
    if index < 0 {
        return Err(SceneError::bad_value(
            p.loc_of("shape_index"),
            "shape_index",
            index.to_string(),
            "a non-negative mesh index",
        ));
    }
    mesh_shape(p, &path, read(&path, index as u64), to_world, flip)
}

/// Reads mesh `index` of a `.serialized` file.
pub fn read(path: &Path, index: u64) -> Result<TriangleMesh, MeshFileError> {
    let bytes = crate::limits::read_regular(path)
        .map_err(|e| MeshFileError(format!("cannot read the serialized file: {e}")))?;
    read_bytes(&bytes, index)
}

fn err(s: impl Into<String>) -> MeshFileError {
    MeshFileError(s.into())
}

fn u16_at(b: &[u8], at: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(at..at + 2)?.try_into().ok()?))
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

/// The version of the mesh header at `at` (3 or 4).
fn header(b: &[u8], at: usize) -> Result<u16, MeshFileError> {
    match (u16_at(b, at), u16_at(b, at + 2)) {
        (Some(MAGIC), Some(v @ (3 | 4))) => Ok(v),
        (Some(MAGIC), Some(v)) => Err(err(format!(
            "unsupported serialized format version {v} (expected 3 or 4)"
        ))),
        _ => Err(err(format!(
            "not a Mitsuba serialized mesh: no 0x041C header at byte {at}"
        ))),
    }
}

/// The byte offset of mesh `index` (from the end-of-file dictionary).
fn mesh_offset(b: &[u8], version: u16, index: u64) -> Result<usize, MeshFileError> {
    if index == 0 {
        return Ok(0);
    }
    let n = b.len();
    let count =
        n.checked_sub(4)
            .and_then(|at| u32_at(b, at))
            .ok_or_else(|| err("the file is too short for its mesh dictionary"))? as u64;
    if index >= count {
        return Err(err(format!(
            "shape_index {index} is out of range: the file holds {count} mesh{} (0..{})",
            if count == 1 { "" } else { "es" },
            count.saturating_sub(1)
        )));
    }
    let width = if version == 4 { 8 } else { 4 };
    let at = (count - index)
        .checked_mul(width)
        .and_then(|d| (n as u64).checked_sub(d + 4))
        .ok_or_else(|| err("the mesh dictionary at the end of the file is truncated"))?
        as usize;
    let offset = if version == 4 {
        u64_at(b, at)
    } else {
        u32_at(b, at).map(u64::from)
    }
    .ok_or_else(|| err("the mesh dictionary at the end of the file is truncated"))?;
    if offset >= n as u64 {
        return Err(err(format!(
            "mesh {index} starts at byte {offset}, beyond the end of the file ({n} bytes)"
        )));
    }
    Ok(offset as usize)
}

/// A zlib stream read field by field.
struct Fields<R: Read> {
    r: R,
}

impl<R: Read> Fields<R> {
    fn bytes<const N: usize>(&mut self, what: &str) -> Result<[u8; N], MeshFileError> {
        let mut buf = [0u8; N];
        self.r.read_exact(&mut buf).map_err(|e| {
            err(format!(
                "the compressed mesh data ends early (reading {what}): {e}"
            ))
        })?;
        Ok(buf)
    }

    fn u32(&mut self, what: &str) -> Result<u32, MeshFileError> {
        Ok(u32::from_le_bytes(self.bytes::<4>(what)?))
    }

    fn u64(&mut self, what: &str) -> Result<u64, MeshFileError> {
        Ok(u64::from_le_bytes(self.bytes::<8>(what)?))
    }

    fn real(&mut self, double: bool, what: &str) -> Result<f32, MeshFileError> {
        Ok(if double {
            f64::from_le_bytes(self.bytes::<8>(what)?) as f32
        } else {
            f32::from_le_bytes(self.bytes::<4>(what)?)
        })
    }

    fn vec3s(&mut self, n: u64, double: bool, what: &str) -> Result<Vec<Vec3>, MeshFileError> {
        let mut v = Vec::with_capacity(n.min(1 << 16) as usize);
        for _ in 0..n {
            let x = self.real(double, what)?;
            let y = self.real(double, what)?;
            let z = self.real(double, what)?;
            v.push(Vec3::new(x, y, z));
        }
        Ok(v)
    }
}

/// Reads mesh `index` from the contents of a `.serialized` file.
pub fn read_bytes(b: &[u8], index: u64) -> Result<TriangleMesh, MeshFileError> {
    let version = header(b, 0)?;
    let offset = mesh_offset(b, version, index)?;
    let this_version = header(b, offset)?;
    let mut f = Fields {
        r: flate2::read::ZlibDecoder::new(&b[offset + 4..]),
    };
    let flags = f.u32("the flags")?;
    if this_version == 4 {
        let mut len = 0;
        while f.bytes::<1>("the mesh name")?[0] != 0 {
            len += 1;
            if len > MAX_NAME {
                return Err(err(format!(
                    "the mesh name is longer than {MAX_NAME} bytes"
                )));
            }
        }
    }
    let vertices = f.u64("the vertex count")?;
    let triangles = f.u64("the triangle count")?;
    let max = crate::limits::get().mesh_elements;
    for (what, n) in [("vertices", vertices), ("triangles", triangles)] {
        if n > max {
            return Err(err(format!(
                "mesh {index} declares {n} {what}, more than the limit of {max} \
                 (raise it with --limit mesh-elements=N)"
            )));
        }
    }
    let double = flags & DOUBLE_PRECISION != 0;
    let mut mesh = TriangleMesh {
        positions: f.vec3s(vertices, double, "positions")?,
        ..TriangleMesh::default()
    };
    if flags & HAS_NORMALS != 0 {
        mesh.normals = Some(f.vec3s(vertices, double, "normals")?);
    }
    if flags & HAS_TEXCOORDS != 0 {
        let mut uvs = Vec::with_capacity(vertices.min(1 << 16) as usize);
        for _ in 0..vertices {
            let u = f.real(double, "texture coordinates")?;
            let v = f.real(double, "texture coordinates")?;
            uvs.push(Vec2::new(u, v));
        }
        mesh.uvs = Some(uvs);
    }
    if flags & HAS_COLORS != 0 {
        f.vec3s(vertices, double, "vertex colours")?;
    }
    let mut indices = Vec::with_capacity(triangles.min(1 << 16) as usize);
    for _ in 0..triangles {
        let t = [
            f.u32("vertex indices")?,
            f.u32("vertex indices")?,
            f.u32("vertex indices")?,
        ];
        indices.push(t);
    }
    mesh.indices = indices;
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use flate2::write::ZlibEncoder;
    use std::io::Write;

    /// One mesh written by hand from the format description (not by our reader).
    fn mesh_bytes(
        version: u16,
        flags: u32,
        name: &str,
        pos: &[[f64; 3]],
        uv: &[[f64; 2]],
        tris: &[[u32; 3]],
    ) -> Vec<u8> {
        let double = flags & DOUBLE_PRECISION != 0;
        let mut raw = Vec::new();
        raw.extend(flags.to_le_bytes());
        if version == 4 {
            raw.extend(name.as_bytes());
            raw.push(0);
        }
        raw.extend((pos.len() as u64).to_le_bytes());
        raw.extend((tris.len() as u64).to_le_bytes());
        let real = |raw: &mut Vec<u8>, x: f64| {
            if double {
                raw.extend(x.to_le_bytes())
            } else {
                raw.extend((x as f32).to_le_bytes())
            }
        };
        for p in pos {
            for &x in p {
                real(&mut raw, x);
            }
        }
        if flags & HAS_NORMALS != 0 {
            for _ in pos {
                for x in [0.0, 0.0, 1.0] {
                    real(&mut raw, x);
                }
            }
        }
        if flags & HAS_TEXCOORDS != 0 {
            for t in uv {
                for &x in t {
                    real(&mut raw, x);
                }
            }
        }
        for t in tris {
            for &i in t {
                raw.extend(i.to_le_bytes());
            }
        }
        let mut z = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&raw).unwrap();
        let mut out = Vec::new();
        out.extend(MAGIC.to_le_bytes());
        out.extend(version.to_le_bytes());
        out.extend(z.finish().unwrap());
        out
    }

    /// Concatenated meshes with the end-of-file dictionary.
    fn file(version: u16, meshes: &[Vec<u8>]) -> Vec<u8> {
        let mut out = Vec::new();
        let mut offsets = Vec::new();
        for m in meshes {
            offsets.push(out.len() as u64);
            out.extend(m);
        }
        for o in offsets {
            if version == 4 {
                out.extend(o.to_le_bytes());
            } else {
                out.extend((o as u32).to_le_bytes());
            }
        }
        out.extend((meshes.len() as u32).to_le_bytes());
        out
    }

    const QUAD: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    const UV: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];

    #[test]
    fn several_meshes_both_versions_and_precisions() {
        for version in [3u16, 4] {
            let a = mesh_bytes(
                version,
                0x1000 | HAS_NORMALS | HAS_TEXCOORDS,
                "quad",
                &QUAD,
                &UV,
                &[[0, 1, 2], [0, 2, 3]],
            );
            let b = mesh_bytes(
                version,
                DOUBLE_PRECISION,
                "tri",
                &QUAD[..3],
                &[],
                &[[0, 1, 2]],
            );
            let f = file(version, &[a, b]);
            let m0 = read_bytes(&f, 0).unwrap();
            assert_eq!(m0.positions.len(), 4);
            assert_eq!(m0.indices, [[0, 1, 2], [0, 2, 3]]);
            assert_eq!(m0.uvs.as_ref().unwrap()[2], Vec2::new(1.0, 1.0));
            assert_eq!(m0.normals.as_ref().unwrap()[3], Vec3::Z);
            let m1 = read_bytes(&f, 1).unwrap();
            assert_eq!(
                m1.positions,
                [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0)]
            );
            assert!(m1.normals.is_none() && m1.uvs.is_none());
            let e = read_bytes(&f, 2).unwrap_err().0;
            assert!(e.contains("out of range") && e.contains("2 meshes"), "{e}");
        }
    }

    #[test]
    fn hostile_files_fail_cleanly() {
        let good = file(4, &[mesh_bytes(4, 0x1000, "q", &QUAD, &[], &[[0, 1, 2]])]);
        // Every truncation is an error or (cut only in the zlib trailer or the
        // dictionary, which mesh 0 does not need) the whole mesh; never a panic
        // nor a partial mesh.
        let whole = read_bytes(&good, 0).unwrap();
        let mut errors = 0;
        for n in 0..good.len() {
            match read_bytes(&good[..n], 0) {
                Ok(m) => {
                    assert_eq!(m.positions, whole.positions, "{n}");
                    assert_eq!(m.indices, whole.indices, "{n}");
                }
                Err(_) => errors += 1,
            }
        }
        assert!(errors > good.len() / 2, "{errors} of {}", good.len());
        assert!(read_bytes(b"PK\x03\x04", 0)
            .unwrap_err()
            .0
            .contains("0x041C"));
        let mut v5 = good.clone();
        v5[2] = 5;
        assert!(read_bytes(&v5, 0).unwrap_err().0.contains("version 5"));
        // A huge declared count is refused before anything is allocated.
        let mut raw = Vec::new();
        raw.extend(0x1000u32.to_le_bytes());
        raw.push(0);
        raw.extend((1u64 << 40).to_le_bytes());
        raw.extend(1u64.to_le_bytes());
        let mut z = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&raw).unwrap();
        let mut huge = vec![0x1C, 0x04, 4, 0];
        huge.extend(z.finish().unwrap());
        let e = read_bytes(&huge, 0).unwrap_err().0;
        assert!(e.contains("--limit mesh-elements"), "{e}");
        // A count within the limit but beyond the data fails on the data.
        let mut raw = Vec::new();
        raw.extend(0x1000u32.to_le_bytes());
        raw.push(0);
        raw.extend((1u64 << 27).to_le_bytes());
        raw.extend(1u64.to_le_bytes());
        let mut z = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&raw).unwrap();
        let mut short = vec![0x1C, 0x04, 4, 0];
        short.extend(z.finish().unwrap());
        assert!(read_bytes(&short, 0).unwrap_err().0.contains("ends early"));
        // A dictionary pointing past the end.
        let mut bad = good.clone();
        let n = bad.len();
        bad[n - 4..].copy_from_slice(&3u32.to_le_bytes());
        assert!(read_bytes(&bad, 1).is_err());
    }
}
