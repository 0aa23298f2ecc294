//! Textures: EXR and PNG headers declaring 100 000² or 10 000² pixels,
//! truncated files, negative texels, and the limit option.

use super::common::*;
use renderer::image::Image;

fn texture_scene(file: &str) -> String {
    scene(&format!(
        r#"<shape type="rectangle"><bsdf type="diffuse"><texture type="bitmap" name="reflectance">
  <string name="filename" value="{file}"/></texture></bsdf></shape>"#
    ))
}

/// A 2×2 image written by the renderer's own writer.
fn small(dir: &std::path::Path, name: &str, value: f32) -> Vec<u8> {
    let mut img = Image::new(2, 2);
    img.pixels
        .iter_mut()
        .for_each(|p| *p = glam::Vec3::splat(value));
    let path = dir.join(name);
    img.write(&path).unwrap();
    std::fs::read(path).unwrap()
}

/// CRC-32 (ISO 3309, as PNG uses), bit by bit.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

#[test]
fn a_png_header_of_10000_squared_is_refused_before_decoding() {
    let dir = case_dir("png_scratch");
    let mut png = small(&dir, "t.png", 0.5);
    // IHDR: the first chunk, data at bytes 16..29, CRC over 12..29.
    assert_eq!(&png[12..16], b"IHDR");
    png[16..20].copy_from_slice(&10_000u32.to_be_bytes());
    png[20..24].copy_from_slice(&10_000u32.to_be_bytes());
    let crc = crc32(&png[12..29]);
    png[29..33].copy_from_slice(&crc.to_be_bytes());
    let s = texture_scene("t.png");
    render_fails(
        "png_huge",
        &[("s.xml", s.as_bytes()), ("t.png", &png)],
        &[
            "s.xml:",
            "t.png",
            "10000 x 10000 pixels",
            "--limit texture-pixels",
        ],
    );
    let truncated = &png[..40];
    render_fails(
        "png_truncated",
        &[("s.xml", s.as_bytes()), ("t.png", truncated)],
        &["t.png"],
    );
}

#[test]
fn an_exr_header_of_100000_squared_is_refused_before_decoding() {
    let dir = case_dir("exr_scratch");
    let mut exr = small(&dir, "t.exr", 0.5);
    let key = b"dataWindow\0box2i\0";
    let at = exr
        .windows(key.len())
        .position(|w| w == key)
        .expect("a dataWindow attribute")
        + key.len()
        + 4;
    // box2i: x_min, y_min, x_max, y_max (i32, little-endian)
    exr[at + 8..at + 12].copy_from_slice(&99_999i32.to_le_bytes());
    exr[at + 12..at + 16].copy_from_slice(&99_999i32.to_le_bytes());
    let s = texture_scene("t.exr");
    render_fails(
        "exr_huge",
        &[("s.xml", s.as_bytes()), ("t.exr", &exr)],
        &["s.xml:", "t.exr", "100000 x 100000 pixels"],
    );
    // u32 overflow of width × height (2^16 · 2^16) in the old Image::new
    exr[at + 8..at + 12].copy_from_slice(&65_535i32.to_le_bytes());
    exr[at + 12..at + 16].copy_from_slice(&65_535i32.to_le_bytes());
    render_fails(
        "exr_2_32",
        &[("s.xml", s.as_bytes()), ("t.exr", &exr)],
        &["t.exr", "65536 x 65536"],
    );
    let truncated = &exr[..exr.len() - 10];
    let ok_header = small(&dir, "u.exr", 0.5);
    let _ = ok_header;
    render_fails(
        "exr_truncated",
        &[("s.xml", s.as_bytes()), ("t.exr", truncated)],
        &["t.exr"],
    );
}

#[test]
fn negative_texels_are_clamped_with_a_warning() {
    let dir = case_dir("exr_negative_scratch");
    let exr = small(&dir, "t.exr", -1.0);
    let s = texture_scene("t.exr");
    let stderr = render_succeeds("exr_negative", &[("s.xml", s.as_bytes()), ("t.exr", &exr)]);
    assert!(
        stderr.contains("4 texels with negative values, clamped to 0"),
        "{stderr}"
    );
}

#[test]
fn the_texture_limit_is_an_option() {
    let dir = case_dir("png_limit_scratch");
    let png = small(&dir, "t.png", 0.5);
    let s = texture_scene("t.png");
    let d = write_case("png_limit", &[("s.xml", s.as_bytes()), ("t.png", &png)]);
    let run = run_capped(
        &d,
        &[
            "--limit",
            "texture-pixels=3",
            "render",
            "s.xml",
            "-o",
            "o.exr",
            "-q",
        ],
    );
    assert_clean_failure(
        "png_limit",
        &run,
        &["2 x 2 pixels, more than the limit of 3"],
    );
    let run = run_capped(
        &d,
        &[
            "render",
            "s.xml",
            "-o",
            "o.exr",
            "-q",
            "--limit",
            "texture-pixels=4",
        ],
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let run = run_capped(&d, &["--limit", "texture-pixels=0", "render", "s.xml"]);
    assert_clean_failure("limit_zero", &run, &["texture-pixels", "positive integer"]);
    let run = run_capped(&d, &["--limit", "nonsense=3", "render", "s.xml"]);
    assert_clean_failure("limit_name", &run, &["unknown limit", "film-pixels"]);
}
