//! Mitsuba serialized meshes: a declared count far beyond the data, a
//! truncated zlib stream, a dictionary pointing past the end, a bad header.

use super::common::*;

/// One version-4 mesh whose zlib stream holds `payload` (written here from
/// the format description, with a stored (uncompressed) DEFLATE block so no
/// compressor is needed).
fn mesh(payload: &[u8]) -> Vec<u8> {
    let mut out = vec![0x1C, 0x04, 4, 0, 0x78, 0x01, 1];
    let n = payload.len() as u16;
    out.extend(n.to_le_bytes());
    out.extend((!n).to_le_bytes());
    out.extend(payload);
    let (mut a, mut b) = (1u32, 0u32);
    for &x in payload {
        a = (a + x as u32) % 65521;
        b = (b + a) % 65521;
    }
    out.extend(((b << 16) | a).to_be_bytes());
    out
}

fn header(vertices: u64, faces: u64) -> Vec<u8> {
    let mut p = 0x1000u32.to_le_bytes().to_vec();
    p.push(0);
    p.extend(vertices.to_le_bytes());
    p.extend(faces.to_le_bytes());
    p
}

#[test]
fn hostile_serialized_meshes_fail_cleanly() {
    let s = mesh_scene("serialized", "m.serialized");
    let huge = mesh(&header(1 << 40, 1));
    render_fails(
        "serialized_huge",
        &[("s.xml", s.as_bytes()), ("m.serialized", &huge)],
        &["m.serialized", "--limit mesh-elements"],
    );
    let short = mesh(&header(1 << 27, 1 << 27));
    render_fails(
        "serialized_short",
        &[("s.xml", s.as_bytes()), ("m.serialized", &short)],
        &["m.serialized", "ends early"],
    );
    let mut truncated = short.clone();
    truncated.truncate(12);
    render_fails(
        "serialized_truncated",
        &[("s.xml", s.as_bytes()), ("m.serialized", &truncated)],
        &["m.serialized"],
    );
    render_fails(
        "serialized_not",
        &[("s.xml", s.as_bytes()), ("m.serialized", b"ply\nformat")],
        &["m.serialized", "0x041C"],
    );
    let indexed = s.replace(
        "</shape>",
        "<integer name=\"shape_index\" value=\"7\"/></shape>",
    );
    let mut one = mesh(&header(0, 0));
    one.extend(0u64.to_le_bytes());
    one.extend(1u32.to_le_bytes());
    render_fails(
        "serialized_index",
        &[("s.xml", indexed.as_bytes()), ("m.serialized", &one)],
        &["m.serialized", "shape_index 7 is out of range"],
    );
}
