//! PLY meshes (Mitsuba `ply`): `vertex` with `x y z`, optional `nx ny nz`
//! and texture coordinates (`u v`, `s t`, `texture_u texture_v` or
//! `texture_s texture_t`); `face` with `vertex_indices` (or `vertex_index`),
//! polygons fan-triangulated. `flip_tex_coords` defaults to false for PLY.

use super::MeshFileError;
use crate::geometry::TriangleMesh;
use glam::{Vec2, Vec3};
use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{DefaultElement, Property};
use std::path::Path;

fn scalar(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

fn list(p: &Property) -> Option<Vec<i64>> {
    Some(match p {
        Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
        Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
        _ => return None,
    })
}

fn get3(e: &DefaultElement, a: &str, b: &str, c: &str) -> Option<Vec3> {
    Some(Vec3::new(
        scalar(e.get(a)?)? as f32,
        scalar(e.get(b)?)? as f32,
        scalar(e.get(c)?)? as f32,
    ))
}

/// Reads a PLY file.
pub fn read(path: &Path, flip_tex_coords: bool) -> Result<TriangleMesh, MeshFileError> {
    let file = std::fs::File::open(path).map_err(|e| MeshFileError(format!("cannot open: {e}")))?;
    let mut reader = std::io::BufReader::new(file);
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut reader)
        .map_err(|e| MeshFileError(format!("not a readable PLY file: {e}")))?;
    let vertices = ply
        .payload
        .get("vertex")
        .ok_or_else(|| MeshFileError("no `vertex` element".into()))?;
    let faces = ply
        .payload
        .get("face")
        .ok_or_else(|| MeshFileError("no `face` element".into()))?;
    let mut mesh = TriangleMesh::default();
    let first = vertices.first();
    let has_n =
        first.is_some_and(|v| v.contains_key("nx") && v.contains_key("ny") && v.contains_key("nz"));
    let uv_names = [
        ("u", "v"),
        ("s", "t"),
        ("texture_u", "texture_v"),
        ("texture_s", "texture_t"),
    ]
    .into_iter()
    .find(|(a, b)| first.is_some_and(|v| v.contains_key(*a) && v.contains_key(*b)));
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    for (i, v) in vertices.iter().enumerate() {
        let p = get3(v, "x", "y", "z")
            .ok_or_else(|| MeshFileError(format!("vertex {i} lacks numeric x, y, z")))?;
        mesh.positions.push(p);
        if has_n {
            normals.push(
                get3(v, "nx", "ny", "nz")
                    .ok_or_else(|| MeshFileError(format!("vertex {i}: bad normal")))?,
            );
        }
        if let Some((a, b)) = uv_names {
            let (u, t) = (v.get(a).and_then(scalar), v.get(b).and_then(scalar));
            let (Some(u), Some(t)) = (u, t) else {
                return Err(MeshFileError(format!("vertex {i}: bad texture coordinate")));
            };
            uvs.push(Vec2::new(
                u as f32,
                if flip_tex_coords {
                    1.0 - t as f32
                } else {
                    t as f32
                },
            ));
        }
    }
    for (i, f) in faces.iter().enumerate() {
        let idx = f
            .get("vertex_indices")
            .or_else(|| f.get("vertex_index"))
            .and_then(list)
            .ok_or_else(|| MeshFileError(format!("face {i} lacks a `vertex_indices` list")))?;
        if idx.iter().any(|&k| k < 0 || k > u32::MAX as i64) {
            return Err(MeshFileError(format!(
                "face {i} has a negative or huge vertex index"
            )));
        }
        for k in 1..idx.len().saturating_sub(1) {
            mesh.indices
                .push([idx[0] as u32, idx[k] as u32, idx[k + 1] as u32]);
        }
    }
    mesh.normals = has_n.then_some(normals);
    mesh.uvs = uv_names.map(|_| uvs);
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_ascii_and_shared_binary() {
        let dir = std::env::temp_dir().join(format!("fabricgen-ply-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("quad.ply");
        std::fs::write(
            &p,
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n",
        )
        .unwrap();
        let m = read(&p, false).unwrap();
        assert_eq!(m.indices, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(m.uvs.as_ref().unwrap()[2], Vec2::new(1.0, 1.0));
        // the Stanford bunny of the Mitsuba tutorials, binary little-endian
        // (its header: 35947 vertices, 69451 triangles)
        let bunny = Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../reference/bunny_ply/bunny.ply"
        ));
        let b = read(bunny, false).unwrap();
        assert_eq!((b.positions.len(), b.indices.len()), (35947, 69451));
        std::fs::write(
            &p,
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
        )
        .unwrap();
        assert!(read(&p, false).is_err());
    }
}
