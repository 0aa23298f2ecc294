//! Instancing: every `instance` is a full copy of its shape group in the
//! scene's one BVH, so a small file with many instances of a big group
//! must be refused by the `mesh-elements` limit before any copy is made.

use super::common::*;

/// A binary PLY of 3 vertices and `faces` triangles (all the same one).
fn ply(faces: u32) -> Vec<u8> {
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face {faces}\nproperty list uchar int vertex_indices\nend_header\n"
    )
    .into_bytes();
    for x in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        out.extend(x.to_le_bytes());
    }
    let mut face = vec![3u8];
    for i in 0..3i32 {
        face.extend(i.to_le_bytes());
    }
    for _ in 0..faces {
        out.extend_from_slice(&face);
    }
    out
}

/// A group holding `group` and `n` instances of it.
fn instances(group: &str, n: usize) -> String {
    let mut body = format!("<shape type=\"shapegroup\" id=\"g\">{group}</shape>\n");
    for i in 0..n {
        body.push_str(&format!(
            "<shape type=\"instance\"><ref id=\"g\"/><transform name=\"to_world\"><translate x=\"{}\"/></transform></shape>\n",
            i as f32 * 1e-3
        ));
    }
    scene(&body)
}

/// 2²⁰ triangles instanced 257 times ask for 2²⁸ + 2²⁰ triangles, beyond
/// the default limit of 2²⁸ (some 20 GiB of copies and BVH): refused at
/// the 257th instance with its line, the limit's name and the group's size.
#[test]
fn many_instances_of_a_big_group_are_refused() {
    let s = instances(
        r#"<shape type="ply"><string name="filename" value="big.ply"/></shape>"#,
        257,
    );
    let big = ply(1 << 20);
    let line = 2 + 4 + 257; // scene, 4 sensor lines, the group, the instances
    render_fails(
        "instances_beyond_limit",
        &[("s.xml", s.as_bytes()), ("big.ply", &big)],
        &[
            &format!("s.xml:{line}:"),
            "mesh-elements",
            "269484032 triangles",
            "1048576 triangles",
        ],
    );
}

/// The limit counts the copies of all instances together, and a raised
/// or lowered `--limit mesh-elements` moves the bound: 50 copies of a
/// rectangle (4 vertices, 2 triangles) make 200 vertices and fit a limit
/// of 200; 51 make 204 and do not.
#[test]
fn the_instance_bound_follows_the_mesh_elements_limit() {
    let rect = r#"<shape type="rectangle"/>"#;
    let fits = instances(rect, 50);
    let dir = write_case("instances_fit", &[("s.xml", fits.as_bytes())]);
    let args = [
        "--limit",
        "mesh-elements=200",
        "render",
        "s.xml",
        "-o",
        "out.exr",
        "-q",
    ];
    let run = run_capped(&dir, &args);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let over = instances(rect, 51);
    let dir = write_case("instances_over", &[("s.xml", over.as_bytes())]);
    let run = run_capped(&dir, &args);
    assert_clean_failure(
        "instances_over",
        &run,
        &["s.xml", "204 vertices", "mesh-elements limit of 200"],
    );
    assert!(!dir.join("out.exr").exists());
}
