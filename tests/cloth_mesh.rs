//! The draped cloth mesh of `scenes/meshes/` (made by `examples/drape.rs`):
//! it loads, its UVs are close to an isometry of a 2.4 × 2.4 square (the
//! fabric pattern is undistorted), its normals agree with the winding, and
//! each file stays under 1 MB.

use glam::Vec3;
use std::path::Path;

const SIDE: f32 = 2.4;

#[test]
fn draped_cloth_has_undistorted_uvs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/meshes");
    for f in ["cloth_draped.obj", "cloth_draped.gltf", "cloth_draped.bin"] {
        let len = std::fs::metadata(root.join(f)).unwrap().len();
        assert!(len < 1 << 20, "{f}: {len} bytes");
    }
    let m = renderer::meshio::obj::read(&root.join("cloth_draped.obj"), false).unwrap();
    let (uvs, normals) = (m.uvs.as_ref().unwrap(), m.normals.as_ref().unwrap());
    assert_eq!(m.positions.len(), 64 * 64);
    let (mut lo, mut hi, mut dev, mut area, mut agree) = (f32::MAX, 0f32, 0.0, 0.0, 0usize);
    for t in &m.indices {
        let [a, b, c] = t.map(|i| i as usize);
        let (e1, e2) = (
            m.positions[b] - m.positions[a],
            m.positions[c] - m.positions[a],
        );
        let (d1, d2) = ((uvs[b] - uvs[a]) * SIDE, (uvs[c] - uvs[a]) * SIDE);
        let det = d1.x * d2.y - d2.x * d1.y;
        let ju = (e1 * d2.y - e2 * d1.y) / det;
        let jv = (e2 * d1.x - e1 * d2.x) / det;
        let (p, q, r) = (ju.dot(ju), jv.dot(jv), ju.dot(jv));
        let disc = (0.25 * (p - q) * (p - q) + r * r).sqrt();
        let (s1, s2) = (
            (0.5 * (p + q) + disc).sqrt(),
            (0.5 * (p + q) - disc).max(0.0).sqrt(),
        );
        lo = lo.min(s2);
        hi = hi.max(s1);
        let w = 0.5 * det.abs();
        dev += w * 0.5 * ((s1 - 1.0).abs() + (s2 - 1.0).abs());
        area += w;
        let n: Vec3 = normals[a] + normals[b] + normals[c];
        if n.dot(e1.cross(e2)) > 0.0 {
            agree += 1;
        }
    }
    let mean = dev / area;
    assert!(lo > 0.85 && hi < 1.25, "singular values in [{lo}, {hi}]");
    assert!(mean < 0.03, "mean stretch {mean}");
    assert!(
        agree as f32 > 0.99 * m.indices.len() as f32,
        "{agree} of {}",
        m.indices.len()
    );
}
