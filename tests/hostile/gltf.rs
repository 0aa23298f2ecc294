//! glTF and GLB meshes: strides smaller than an element, float indices,
//! accessors past their views, GLB headers claiming gigabytes, buffers that
//! are devices, FIFOs or malformed URIs.

use super::common::*;
use crate::glb::glb;

/// The bytes of a unit quad: 4 float VEC3 positions (48 bytes), then 6
/// u16 indices (12 bytes).
fn quad_bin() -> Vec<u8> {
    let mut bin = Vec::new();
    for x in [-1f32, -1., 0., 1., -1., 0., 1., 1., 0., -1., 1., 0.] {
        bin.extend(x.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0, 2, 3] {
        bin.extend(i.to_le_bytes());
    }
    bin
}

/// A glTF document for [`quad_bin`] with the given knobs.
fn doc(uri: &str, stride: Option<u32>, index_type: u32, count: u32, byte_length: usize) -> String {
    let stride = stride.map_or(String::new(), |s| format!(", \"byteStride\": {s}"));
    format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"mesh": 0}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
  "buffers": [{{{uri} "byteLength": {byte_length}}}],
  "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 48{stride}}},
                  {{"buffer": 0, "byteOffset": 48, "byteLength": 12}}],
  "accessors": [{{"bufferView": 0, "componentType": 5126, "count": {count}, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}},
                {{"bufferView": 1, "componentType": {index_type}, "count": 6, "type": "SCALAR"}}]}}"#
    )
}

fn uri(u: &str) -> String {
    format!("\"uri\": \"{u}\",")
}

#[test]
fn a_good_quad_renders() {
    let s = mesh_scene("gltf", "m.gltf");
    let d = doc(&uri("m.bin"), None, 5123, 4, 60);
    render_succeeds(
        "gltf_good",
        &[
            ("s.xml", s.as_bytes()),
            ("m.gltf", d.as_bytes()),
            ("m.bin", &quad_bin()),
        ],
    );
}

#[test]
fn bad_accessors_fail_cleanly() {
    let s = mesh_scene("gltf", "m.gltf");
    let bin = quad_bin();
    let cases: Vec<(&str, String, &[&str])> = vec![
        // byteStride 4 for a 12-byte element (the gltf crate panicked).
        (
            "gltf_stride",
            doc(&uri("m.bin"), Some(4), 5123, 4, 60),
            &["m.gltf", "byteStride 4"],
        ),
        // float indices (the gltf crate panicked).
        (
            "gltf_float_index",
            doc(&uri("m.bin"), None, 5126, 4, 60),
            &["m.gltf", "index accessor"],
        ),
        // 1000 positions in a 48-byte view (was reported as "no POSITION").
        (
            "gltf_past_view",
            doc(&uri("m.bin"), None, 5123, 1000, 60),
            &["m.gltf", "runs past"],
        ),
        // a buffer shorter than its byteLength
        (
            "gltf_short_buffer",
            doc(&uri("m.bin"), None, 5123, 4, 6000),
            &["m.gltf", "byteLength"],
        ),
        (
            "gltf_dev_zero",
            doc(&uri("/dev/zero"), None, 5123, 4, 60),
            &["m.gltf", "a device"],
        ),
        (
            "gltf_bad_escape",
            doc(&uri("m%FF.bin"), None, 5123, 4, 60),
            &["m.gltf", "malformed URI"],
        ),
        (
            "gltf_scheme",
            doc(&uri("http://example.com/m.bin"), None, 5123, 4, 60),
            &["m.gltf", "unsupported URI"],
        ),
        ("gltf_not_json", "{ not json".into(), &["m.gltf"]),
    ];
    for (name, d, expect) in &cases {
        render_fails(
            name,
            &[
                ("s.xml", s.as_bytes()),
                ("m.gltf", d.as_bytes()),
                ("m.bin", &bin),
            ],
            expect,
        );
    }
    let dir = case_dir("gltf_fifo");
    mkfifo(&dir.join("pipe.bin"));
    std::fs::write(dir.join("s.xml"), &s).unwrap();
    std::fs::write(dir.join("m.gltf"), doc(&uri("pipe.bin"), None, 5123, 4, 60)).unwrap();
    let run = run_capped(&dir, &["render", "s.xml", "-o", "out.exr", "-q"]);
    assert_clean_failure("gltf_fifo", &run, &["m.gltf", "a FIFO"]);
}

#[test]
fn glb_headers_are_checked_against_the_file() {
    let s = mesh_scene("gltf", "m.glb");
    let json = doc("", None, 5123, 4, 60);
    let good = glb(&json, &quad_bin(), None);
    render_succeeds("glb_good", &[("s.xml", s.as_bytes()), ("m.glb", &good)]);
    let bomb = glb(&json, &quad_bin(), Some(u32::MAX));
    render_fails(
        "glb_4gb",
        &[("s.xml", s.as_bytes()), ("m.glb", &bomb)],
        &["m.glb", "claims 4294967295 bytes"],
    );
    let mut chunk = good.clone();
    chunk[12..16].copy_from_slice(&u32::MAX.to_le_bytes()); // the JSON chunk's length
    render_fails(
        "glb_chunk",
        &[("s.xml", s.as_bytes()), ("m.glb", &chunk)],
        &["m.glb"],
    );
    render_fails(
        "glb_short",
        &[("s.xml", s.as_bytes()), ("m.glb", b"glTF\x02\0\0")],
        &["m.glb"],
    );
}
