//! PLY meshes: declared counts far beyond the file, truncated and
//! malformed payloads, bad indices.

use super::common::*;

fn header(format: &str, vertices: u64, faces: u64) -> String {
    format!(
        "ply\nformat {format} 1.0\nelement vertex {vertices}\nproperty float x\nproperty float y\nproperty float z\nelement face {faces}\nproperty list uchar int vertex_indices\nend_header\n"
    )
}

#[test]
fn declared_counts_beyond_the_limit_are_refused() {
    let s = mesh_scene("ply", "m.ply");
    for (name, v, f) in [
        ("ply_vertices", 1u64 << 40, 1),
        ("ply_faces", 3, u32::MAX as u64),
    ] {
        let ply = header("binary_little_endian", v, f);
        let run_expect: &[&str] = if v > 1 << 28 || f > 1 << 28 {
            &["m.ply", "--limit mesh-elements"]
        } else {
            &["m.ply"]
        };
        render_fails(
            name,
            &[("s.xml", s.as_bytes()), ("m.ply", ply.as_bytes())],
            run_expect,
        );
    }
}

#[test]
fn malformed_payloads_fail_cleanly() {
    let s = mesh_scene("ply", "m.ply");
    let mut truncated = header("binary_little_endian", 1000, 1000).into_bytes();
    truncated.extend([0u8; 50]);
    let mut huge_list = header("binary_little_endian", 3, 1).into_bytes();
    for x in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        huge_list.extend(x.to_le_bytes());
    }
    huge_list.push(255); // a 255-entry list with 3 entries present
    for i in [0i32, 1, 2] {
        huge_list.extend(i.to_le_bytes());
    }
    let ascii_bad_index = header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    let ascii_negative = header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n";
    let ascii_words = header("ascii", 3, 1) + "a b c\n";
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("ply_truncated", truncated),
        ("ply_huge_list", huge_list),
        ("ply_bad_index", ascii_bad_index.into_bytes()),
        ("ply_negative", ascii_negative.into_bytes()),
        ("ply_words", ascii_words.into_bytes()),
        ("ply_no_header", b"ply\nformat ascii 1.0\n".to_vec()),
        ("ply_garbage", vec![0xff; 300]),
    ];
    for (name, ply) in &cases {
        render_fails(name, &[("s.xml", s.as_bytes()), ("m.ply", ply)], &["m.ply"]);
    }
}
