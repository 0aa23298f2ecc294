//! Building a GLB file for the mesh tests (shared by `tests/hostile` and
//! `tests/fuzz.rs`).

/// A GLB: header (magic, version 2, `length`), a JSON chunk, a BIN chunk.
pub fn glb(json: &str, bin: &[u8], claimed_length: Option<u32>) -> Vec<u8> {
    let mut j = json.as_bytes().to_vec();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = bin.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let total = 12 + 8 + j.len() + 8 + b.len();
    let mut out = Vec::new();
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend(claimed_length.unwrap_or(total as u32).to_le_bytes());
    out.extend((j.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(j);
    out.extend((b.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(b);
    out
}
