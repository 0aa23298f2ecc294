//! No command writes to a file it was given to read: `render -o` naming the
//! scene or a file the scene reads (also given as the `--resume` state),
//! `draft --wif`/`--png` naming the input WIF, `maps -o` naming the input
//! WIF (or a folder where a map would land on it). Each is refused with an
//! error naming both paths, also when the path is spelt through `..`, and
//! the input keeps its bytes. (`generate --mesh` and `--image`:
//! `tests/generate_cli.rs`; `render --resume FILE -o FILE`, the one file a
//! command reads and writes: `tests/render_split.rs`.)

use std::path::{Path, PathBuf};

mod common;
use common::run;

fn dir(name: &str) -> PathBuf {
    let d = common::scratch("no_overwrite", name);
    std::fs::create_dir_all(d.join("sub")).unwrap();
    d
}

/// Runs `args`, expects a refusal mentioning `input`, and that `input`
/// still holds `bytes`.
fn refused(args: &[&str], input: &Path, bytes: &[u8]) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    assert!(err.contains("refusing"), "{args:?}: {err}");
    assert!(
        err.contains(input.file_name().unwrap().to_str().unwrap()),
        "{args:?}: {err}"
    );
    assert_eq!(std::fs::read(input).unwrap(), bytes, "{args:?}");
}

#[test]
fn render_refuses_to_write_over_the_scene_or_what_it_reads() {
    let d = dir("render");
    // a texture and an included file the scene reads
    let tex = d.join("tex.png");
    image::RgbImage::from_pixel(4, 4, image::Rgb([200, 30, 30]))
        .save(&tex)
        .unwrap();
    let tex_bytes = std::fs::read(&tex).unwrap();
    std::fs::write(
        d.join("sub/light.xml"),
        r#"<scene version="3.0.0"><emitter type="constant"/></scene>"#,
    )
    .unwrap();
    let scene = d.join("scene.exr"); // an XML scene with an image's name
    let xml = r#"<scene version="3.0.0">
    <include filename="sub/light.xml"/>
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="sphere"><bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="tex.png"/></texture></bsdf></shape>
</scene>"#;
    std::fs::write(&scene, xml).unwrap();
    let s = scene.to_str().unwrap();
    let via = |p: &str| d.join("sub/..").join(p).to_str().unwrap().to_string();
    refused(&["render", s, "-o", &via("tex.png")], &tex, &tex_bytes);
    refused(
        &["render", s, "-o", &via("scene.exr")],
        &scene,
        xml.as_bytes(),
    );
    // without -o the output is <scene>.exr: here the scene itself
    refused(&["render", s], &scene, xml.as_bytes());
    // `--resume FILE -o FILE` continues a render's own state in place (the
    // one exception, tests/render_split.rs); a file the scene reads is no
    // such state and stays refused
    refused(
        &[
            "render",
            s,
            "--resume",
            &via("tex.png"),
            "-o",
            &via("tex.png"),
        ],
        &tex,
        &tex_bytes,
    );
    // an output that is no input renders
    let out = d.join("out.exr");
    let o = run(&["render", s, "-q", "--spp", "1", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.is_file());
}

#[test]
fn draft_and_maps_refuse_to_write_over_the_input_wif() {
    let d = dir("draft");
    let wif = d.join("in.wif");
    let o = run(&["draft", "twill 2/2 Z", "--wif", wif.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&wif).unwrap();
    let w = wif.to_str().unwrap();
    let via = d.join("sub/../in.wif");
    let v = via.to_str().unwrap();
    refused(&["draft", w, "--wif", v], &wif, &bytes);
    refused(&["draft", w, "--png", v], &wif, &bytes);
    // maps: -o the WIF itself, or a folder where a map would be the WIF
    refused(&["maps", w, "--size", "8", "-o", v], &wif, &bytes);
    let png_named = d.join("normal.png");
    std::fs::copy(&wif, &png_named).unwrap();
    let o = run(&["draft", png_named.to_str().unwrap()]);
    assert!(o.status.success(), "a WIF named .png still reads");
    refused(
        &[
            "maps",
            png_named.to_str().unwrap(),
            "--size",
            "8",
            "-o",
            d.join("sub/..").to_str().unwrap(),
        ],
        &png_named,
        &bytes,
    );
    // two outputs on one file
    let o = run(&["draft", "plain", "--png", v, "--wif", w]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("are the same file"));
}
