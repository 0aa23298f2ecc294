//! glTF 2.0 meshes (`.gltf` with external or embedded buffers, or binary
//! `.glb`), read with the `gltf` crate, for `<shape type="gltf">` (ours;
//! Mitsuba 3 has no glTF shape).
//!
//! What is read: every triangle primitive (modes `TRIANGLES`,
//! `TRIANGLE_STRIP`, `TRIANGLE_FAN`; points and lines are skipped) of the
//! selected mesh instances, with `POSITION`, and where every selected
//! primitive has them, `NORMAL`, `TEXCOORD_0` and `TANGENT`, merged into one
//! [`TriangleMesh`]. Each instance is transformed by its node's global
//! transform (the product of the node matrices or TRS from the root, glTF
//! §5.25): positions by `M`, normals by `M⁻ᵀ`, tangents by `M` (with the
//! handedness `w` multiplied by `sign det M`); a node whose global transform
//! mirrors (`det M < 0`) has its triangles' winding reversed, as glTF §3.7.4
//! requires, so the geometric normal stays on the front side. Materials,
//! cameras, lights, skins and morph targets are ignored.
//!
//! Selection: all mesh instances of the default scene (or of the first
//! scene, or of every root node if the file has no scene); or, by name,
//! every instance of one `mesh`, or one `node` with its descendants.
//!
//! UVs: glTF puts the uv origin at the **top-left** of the image with v
//! pointing down (glTF §3.7.2.1) — exactly the lookup convention of our (and
//! Mitsuba's) bitmap textures (`docs/mitsuba-scene-format.md` §8: uv (0, 0)
//! is the first texel row of the file). So glTF UVs are used **as stored**:
//! no `1 − v` flip (the OBJ reader flips because OBJ's v points up). A glTF
//! quad and the equivalent OBJ quad (vt = (u, 1 − v)) therefore render the
//! same texture the same way up (tested in `tests/gltf_shape.rs`).

use super::MeshFileError;
use crate::geometry::TriangleMesh;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use gltf::mesh::Mode;
use std::path::Path;

/// Which part of the file to load.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection<'a> {
    /// Every mesh instance of the default scene.
    All,
    /// Every instance of the mesh with this name.
    Mesh(&'a str),
    /// The node with this name and its descendants.
    Node(&'a str),
}

fn err(msg: impl Into<String>) -> MeshFileError {
    MeshFileError(msg.into())
}

/// Reads the selected meshes of a glTF file, in the file's space with node
/// transforms applied.
pub fn read(path: &Path, selection: Selection) -> Result<TriangleMesh, MeshFileError> {
    let gltf =
        gltf::Gltf::open(path).map_err(|e| err(format!("not a readable glTF 2.0 file: {e}")))?;
    let base = path.parent().unwrap_or(Path::new("."));
    let buffers = gltf::import_buffers(&gltf.document, Some(base), gltf.blob.clone())
        .map_err(|e| err(format!("cannot load the glTF buffers: {e}")))?;
    let doc = &gltf.document;

    // Global transforms of every node reachable from a root (a node without parent).
    let n = doc.nodes().len();
    let mut parent = vec![None; n];
    for node in doc.nodes() {
        for c in node.children() {
            parent[c.index()] = Some(node.index());
        }
    }
    let mut global = vec![Mat4::IDENTITY; n];
    let mut stack: Vec<(gltf::Node, Mat4)> = doc
        .nodes()
        .filter(|nd| parent[nd.index()].is_none())
        .map(|nd| (nd, Mat4::IDENTITY))
        .collect();
    let mut visited = vec![false; n];
    while let Some((node, m)) = stack.pop() {
        if std::mem::replace(&mut visited[node.index()], true) {
            return Err(err(
                "the glTF node hierarchy has a cycle or a node with two parents",
            ));
        }
        let g = m * Mat4::from_cols_array_2d(&node.transform().matrix());
        global[node.index()] = g;
        stack.extend(node.children().map(|c| (c, g)));
    }
    if visited.iter().any(|v| !v) {
        return Err(err("the glTF node hierarchy has a cycle"));
    }

    // The (mesh, transform) instances to load.
    let mut instances: Vec<(gltf::Mesh, Mat4)> = Vec::new();
    fn subtree<'d>(root: gltf::Node<'d>, global: &[Mat4], out: &mut Vec<(gltf::Mesh<'d>, Mat4)>) {
        let mut st = vec![root];
        while let Some(nd) = st.pop() {
            if let Some(m) = nd.mesh() {
                out.push((m, global[nd.index()]));
            }
            st.extend(nd.children());
        }
    }
    match selection {
        Selection::All => {
            let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
                Some(scene) => scene.nodes().collect(),
                None => doc
                    .nodes()
                    .filter(|nd| parent[nd.index()].is_none())
                    .collect(),
            };
            for r in roots {
                subtree(r, &global, &mut instances);
            }
        }
        Selection::Node(name) => {
            let found: Vec<gltf::Node> = doc.nodes().filter(|nd| nd.name() == Some(name)).collect();
            match found.len() {
                0 => {
                    return Err(err(format!(
                        "no node named {name:?} (nodes: {})",
                        names(doc.nodes().map(|x| x.name()))
                    )))
                }
                1 => subtree(found[0].clone(), &global, &mut instances),
                k => {
                    return Err(err(format!(
                        "{k} nodes are named {name:?}; the name must be unique"
                    )))
                }
            }
        }
        Selection::Mesh(name) => {
            let meshes: Vec<gltf::Mesh> = doc.meshes().filter(|m| m.name() == Some(name)).collect();
            if meshes.is_empty() {
                return Err(err(format!(
                    "no mesh named {name:?} (meshes: {})",
                    names(doc.meshes().map(|x| x.name()))
                )));
            }
            for nd in doc.nodes() {
                if let Some(m) = nd.mesh().filter(|m| m.name() == Some(name)) {
                    instances.push((m, global[nd.index()]));
                }
            }
            // A mesh no node places is loaded as stored.
            if instances.is_empty() {
                instances.extend(meshes.into_iter().map(|m| (m, Mat4::IDENTITY)));
            }
        }
    }

    let mut mesh = TriangleMesh::default();
    let (mut normals, mut uvs, mut tangents) =
        (Some(Vec::new()), Some(Vec::new()), Some(Vec::<Vec4>::new()));
    for (m, xf) in &instances {
        let normal_matrix = Mat3::from_mat4(*xf).inverse().transpose();
        let mirror = Mat3::from_mat4(*xf).determinant() < 0.0;
        for prim in m.primitives() {
            let mode = prim.mode();
            if !matches!(
                mode,
                Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
            ) {
                continue;
            }
            let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
            let mesh_name = m.name().unwrap_or("(unnamed)");
            let pos: Vec<Vec3> = reader
                .read_positions()
                .ok_or_else(|| err(format!("mesh {mesh_name:?}: a primitive has no POSITION")))?
                .map(|p| xf.transform_point3(Vec3::from(p)))
                .collect();
            let nv = pos.len();
            let base = mesh.positions.len() as u32;
            let idx: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..nv as u32).collect(),
            };
            if let Some(&bad) = idx.iter().find(|&&i| i as usize >= nv) {
                return Err(err(format!(
                    "mesh {mesh_name:?}: index {bad} past its {nv} vertices"
                )));
            }
            let tris: Vec<[u32; 3]> = match mode {
                Mode::Triangles => idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
                Mode::TriangleStrip => (0..idx.len().saturating_sub(2))
                    .map(|i| {
                        if i % 2 == 0 {
                            [idx[i], idx[i + 1], idx[i + 2]]
                        } else {
                            [idx[i + 1], idx[i], idx[i + 2]]
                        }
                    })
                    .collect(),
                _ => (1..idx.len().saturating_sub(1))
                    .map(|i| [idx[i], idx[i + 1], idx[0]])
                    .collect(),
            };
            mesh.indices.extend(tris.into_iter().map(|t| {
                let t = t.map(|i| base + i);
                if mirror {
                    [t[0], t[2], t[1]]
                } else {
                    t
                }
            }));
            mesh.positions.extend(pos);
            match (normals.as_mut(), reader.read_normals()) {
                (Some(out), Some(r)) => {
                    out.extend(r.map(|v| (normal_matrix * Vec3::from(v)).normalize_or_zero()))
                }
                _ => normals = None,
            }
            match (uvs.as_mut(), reader.read_tex_coords(0)) {
                (Some(out), Some(r)) => out.extend(r.into_f32().map(Vec2::from)),
                _ => uvs = None,
            }
            let sign = if mirror { -1.0 } else { 1.0 };
            match (tangents.as_mut(), reader.read_tangents()) {
                (Some(out), Some(r)) => out.extend(r.map(|t| {
                    let v = xf
                        .transform_vector3(Vec3::new(t[0], t[1], t[2]))
                        .normalize_or_zero();
                    v.extend(t[3] * sign)
                })),
                _ => tangents = None,
            }
            let nv_all = mesh.positions.len();
            for (what, len) in [
                ("NORMAL", normals.as_ref().map(Vec::len)),
                ("TEXCOORD_0", uvs.as_ref().map(Vec::len)),
                ("TANGENT", tangents.as_ref().map(Vec::len)),
            ] {
                if let Some(len) = len.filter(|&l| l != nv_all) {
                    return Err(err(format!(
                        "mesh {mesh_name:?}: {len} {what} values for {nv_all} vertices"
                    )));
                }
            }
        }
    }
    if mesh.indices.is_empty() {
        return Err(err(match selection {
            Selection::All => "the glTF file has no triangles in its scene".to_string(),
            Selection::Mesh(n) => format!("mesh {n:?} has no triangles"),
            Selection::Node(n) => format!("node {n:?} and its children have no triangles"),
        }));
    }
    mesh.normals = normals;
    mesh.uvs = uvs;
    mesh.tangents = tangents;
    Ok(mesh)
}

fn names<'a>(it: impl Iterator<Item = Option<&'a str>>) -> String {
    let v: Vec<String> = it
        .map(|n| format!("{:?}", n.unwrap_or("(unnamed)")))
        .collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes `quad.gltf` + `quad.bin`: one mesh "Quad" (the unit square in
    /// xy, normal +z, uv = (x, 1 − y), tangent +x), placed by node "Root"
    /// (translation (1, 0, 0)) → child "Child" (scale 2), and by the root
    /// node "Mirror" (scale (−1, 1, 1)). Returns the path.
    fn write_quad(dir: &Path) -> std::path::PathBuf {
        std::fs::create_dir_all(dir).unwrap();
        let mut bin: Vec<u8> = Vec::new();
        let f = |bin: &mut Vec<u8>, v: &[f32]| v.iter().for_each(|x| bin.extend(x.to_le_bytes()));
        f(&mut bin, &[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.]); // 48 positions
        f(&mut bin, &[0., 0., 1., 0., 0., 1., 0., 0., 1., 0., 0., 1.]); // 48 normals
        f(&mut bin, &[0., 1., 1., 1., 1., 0., 0., 0.]); // 32 uvs
        f(
            &mut bin,
            &[
                1., 0., 0., 1., 1., 0., 0., 1., 1., 0., 0., 1., 1., 0., 0., 1.,
            ],
        ); // 64 tangents
        [0u16, 1, 2, 0, 2, 3]
            .iter()
            .for_each(|i| bin.extend(i.to_le_bytes())); // 12 indices
        std::fs::write(dir.join("quad.bin"), &bin).unwrap();
        let json = format!(
            r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0, 2]}}],
  "nodes": [{{"name": "Root", "translation": [1, 0, 0], "children": [1]}}, {{"name": "Child", "scale": [2, 2, 2], "mesh": 0}},
            {{"name": "Mirror", "scale": [-1, 1, 1], "mesh": 0}}],
  "meshes": [{{"name": "Quad", "primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3}}, "indices": 4}}]}}],
  "buffers": [{{"uri": "quad.bin", "byteLength": {}}}],
  "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 48}}, {{"buffer": 0, "byteOffset": 48, "byteLength": 48}},
                  {{"buffer": 0, "byteOffset": 96, "byteLength": 32}}, {{"buffer": 0, "byteOffset": 128, "byteLength": 64}},
                  {{"buffer": 0, "byteOffset": 192, "byteLength": 12}}],
  "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}},
                {{"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"}},
                {{"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"}},
                {{"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC4"}},
                {{"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"}}]}}"#,
            bin.len()
        );
        let path = dir.join("quad.gltf");
        std::fs::write(&path, json).unwrap();
        path
    }

    fn dir(test: &str) -> std::path::PathBuf {
        std::env::temp_dir().join(format!("fabricgen-gltf-{}-{test}", std::process::id()))
    }

    #[test]
    fn node_transforms_compose_from_the_root() {
        let path = write_quad(&dir("nodes"));
        let m = read(&path, Selection::Node("Root")).unwrap();
        assert_eq!(m.indices.len(), 2);
        // translate(1, 0, 0) · scale(2): the corner (1, 1, 0) goes to (3, 2, 0).
        assert_eq!(m.positions[2], Vec3::new(3.0, 2.0, 0.0));
        assert_eq!(m.normals.as_ref().unwrap()[0], Vec3::Z);
        // UVs as stored (no flip).
        assert_eq!(m.uvs.as_ref().unwrap()[0], Vec2::new(0.0, 1.0));
        assert_eq!(
            m.tangents.as_ref().unwrap()[1],
            Vec4::new(1.0, 0.0, 0.0, 1.0)
        );
        let child = read(&path, Selection::Node("Child")).unwrap();
        assert_eq!(
            child.positions, m.positions,
            "a child node keeps its parents' transforms"
        );
    }

    #[test]
    fn selections_and_mirrored_instances() {
        let d = dir("selections");
        let path = write_quad(&d);
        let all = read(&path, Selection::All).unwrap();
        assert_eq!((all.positions.len(), all.indices.len()), (8, 4));
        let by_mesh = read(&path, Selection::Mesh("Quad")).unwrap();
        assert_eq!(by_mesh.indices.len(), 4);
        let mirror = read(&path, Selection::Node("Mirror")).unwrap();
        // Winding reversed under a mirroring transform: the geometric normal
        // still agrees with the (inverse-transpose transformed) normal +z.
        let [a, b, c] = mirror.indices[0].map(|i| mirror.positions[i as usize]);
        assert!((b - a).cross(c - a).z > 0.0);
        assert_eq!(mirror.normals.as_ref().unwrap()[0], Vec3::Z);
        let t = mirror.tangents.as_ref().unwrap()[0];
        assert_eq!(t, Vec4::new(-1.0, 0.0, 0.0, -1.0));
        for bad in [Selection::Node("Nope"), Selection::Mesh("Nope")] {
            let e = read(&path, bad).unwrap_err().0;
            assert!(
                e.contains("Nope") && e.contains("Quad") || e.contains("Root"),
                "{e}"
            );
        }
        assert!(read(&d.join("missing.gltf"), Selection::All).is_err());
        std::fs::write(d.join("broken.gltf"), "{ not json").unwrap();
        assert!(read(&d.join("broken.gltf"), Selection::All).is_err());
    }
}
