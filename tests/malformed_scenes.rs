//! Malformed scenes: each gives a clear error naming the file, the line and
//! what was expected, exits with code 1, never panics, and writes no image.

use std::path::{Path, PathBuf};
use std::process::Command;

fn case_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("malformed")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SENSOR: &str = r#"<sensor type="perspective"><float name="fov" value="40"/>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>"#;

fn scene(body: &str) -> String {
    format!("<scene version=\"3.0.0\">\n{SENSOR}\n{body}\n</scene>\n")
}

/// Renders `files[0]` and checks the failure; `expect` are substrings of stderr.
fn fails(name: &str, files: &[(&str, &[u8])], expect: &[&str]) {
    let dir = case_dir(name);
    for (f, content) in files {
        std::fs::write(dir.join(f), content).unwrap();
    }
    let out = dir.join("out.exr");
    let res = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .arg("render")
        .arg(dir.join(files[0].0))
        .arg("-o")
        .arg(&out)
        .arg("-q")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&res.stderr);
    assert_eq!(
        res.status.code(),
        Some(1),
        "{name}: expected exit code 1, stderr:\n{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{name} panicked:\n{stderr}");
    for e in expect {
        assert!(stderr.contains(e), "{name}: stderr lacks {e:?}:\n{stderr}");
    }
    assert!(!out.exists(), "{name}: an output file was written");
}

#[test]
fn bad_xml() {
    fails(
        "bad_xml",
        &[(
            "s.xml",
            b"<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n</scene>\n",
        )],
        &["s.xml:", "XML"],
    );
}

#[test]
fn unknown_plugin() {
    let s = scene(r#"<shape type="sphere"><bsdf type="difuse"/></shape>"#);
    fails(
        "unknown_plugin",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "difuse", "diffuse"],
    );
}

#[test]
fn missing_mesh_file() {
    let s = scene(r#"<shape type="obj"><string name="filename" value="nowhere.obj"/></shape>"#);
    fails(
        "missing_mesh",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "nowhere.obj"],
    );
}

#[test]
fn bad_number() {
    let s = scene(r#"<shape type="sphere"><float name="radius" value="1.O"/></shape>"#);
    fails(
        "bad_number",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "1.O", "float"],
    );
}

#[test]
fn wrong_property_type() {
    let s = scene(r#"<shape type="sphere"><string name="radius" value="big"/></shape>"#);
    fails(
        "wrong_type",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "radius", "float"],
    );
}

#[test]
fn cyclic_include() {
    let a = b"<scene version=\"3.0.0\">\n<include filename=\"b.xml\"/>\n</scene>\n";
    let b = b"<scene version=\"3.0.0\">\n<include filename=\"a.xml\"/>\n</scene>\n";
    fails(
        "cyclic_include",
        &[("a.xml", a), ("b.xml", b)],
        &["cyclic include", "a.xml", "b.xml"],
    );
}

#[test]
fn nan_in_transform() {
    let s = scene(
        r#"<shape type="sphere"><transform name="to_world"><translate x="nan"/></transform></shape>"#,
    );
    fails(
        "nan_transform",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "finite"],
    );
}

#[test]
fn empty_mesh() {
    let s = scene(r#"<shape type="obj"><string name="filename" value="empty.obj"/></shape>"#);
    fails(
        "empty_mesh",
        &[
            ("s.xml", s.as_bytes()),
            ("empty.obj", b"# no faces\nv 0 0 0\n"),
        ],
        &["s.xml:4:", "empty.obj", "no faces"],
    );
}

#[test]
fn broken_ply() {
    let s = scene(r#"<shape type="ply"><string name="filename" value="bad.ply"/></shape>"#);
    fails(
        "broken_ply",
        &[
            ("s.xml", s.as_bytes()),
            (
                "bad.ply",
                b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n",
            ),
        ],
        &["s.xml:4:", "bad.ply"],
    );
}

#[test]
fn misspelt_parameter() {
    let s = scene(r#"<shape type="sphere"><float name="raduis" value="1"/></shape>"#);
    fails(
        "misspelt",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "raduis"],
    );
}

#[test]
fn undefined_variable() {
    let s = scene(r#"<shape type="sphere"><float name="radius" value="$r"/></shape>"#);
    fails(
        "undefined_variable",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "$r"],
    );
}

#[test]
fn unknown_reference_and_duplicate_id() {
    let s = scene(r#"<shape type="sphere"><ref id="nothing"/></shape>"#);
    fails(
        "unknown_ref",
        &[("s.xml", s.as_bytes())],
        &["s.xml:4:", "nothing"],
    );
    let s = scene("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"a\"/>");
    fails(
        "duplicate_id",
        &[("s.xml", s.as_bytes())],
        &["s.xml:5:", "duplicate id"],
    );
}

#[test]
fn bad_texture_and_scaled_camera() {
    let s = scene(
        r#"<shape type="sphere"><bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="t.png"/></texture></bsdf></shape>"#,
    );
    fails(
        "bad_texture",
        &[("s.xml", s.as_bytes()), ("t.png", b"not a png")],
        &["s.xml:4:", "t.png"],
    );
    let s = "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/>\n<transform name=\"to_world\"><scale value=\"2\"/></transform></sensor>\n</scene>\n";
    fails(
        "scaled_camera",
        &[("s.xml", s.as_bytes())],
        &["s.xml:", "must not scale"],
    );
}

#[test]
fn missing_scene_file_and_bad_output() {
    let dir = case_dir("missing_scene");
    let res = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .arg("render")
        .arg(dir.join("none.xml"))
        .output()
        .unwrap();
    assert_eq!(res.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&res.stderr).contains("none.xml"));
    std::fs::write(dir.join("s.xml"), scene("")).unwrap();
    let res = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .arg("render")
        .arg(dir.join("s.xml"))
        .arg("-o")
        .arg(dir.join("x.bmp"))
        .output()
        .unwrap();
    assert_eq!(res.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&res.stderr).contains(".exr or .png"));
}

#[test]
fn a_valid_scene_renders() {
    let dir = case_dir("valid");
    let s = scene(
        r#"<shape type="sphere"><transform name="to_world"><translate z="5"/></transform></shape><emitter type="constant"/>"#,
    );
    std::fs::write(dir.join("s.xml"), s).unwrap();
    let out = dir.join("out.png");
    let res = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .arg("render")
        .arg(dir.join("s.xml"))
        .arg("-o")
        .arg(&out)
        .arg("--spp")
        .arg("4")
        .output()
        .unwrap();
    assert!(
        res.status.success(),
        "{}",
        String::from_utf8_lossy(&res.stderr)
    );
    assert!(out.is_file());
}

#[test]
fn bad_emitter_sensor_and_texture_parameters() {
    let env = |extra: &str| {
        scene(&format!(
            r#"<emitter type="envmap"><string name="filename" value="e.hdr"/>{extra}</emitter>"#
        ))
    };
    // A tiny valid 2x2 Radiance file (flat RGBE scanlines).
    let mut hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 2\n".to_vec();
    hdr.extend_from_slice(&[128, 128, 128, 129].repeat(4));
    let scaled = env(r#"<transform name="to_world"><scale value="2"/></transform>"#);
    fails(
        "envmap_scaled",
        &[("s.xml", scaled.as_bytes()), ("e.hdr", &hdr)],
        &["s.xml:4:", "rotation"],
    );
    let neg = env(r#"<float name="scale" value="-1"/>"#);
    fails(
        "envmap_scale",
        &[("s.xml", neg.as_bytes()), ("e.hdr", &hdr)],
        &["s.xml:4:", "scale"],
    );
    let missing =
        scene(r#"<emitter type="envmap"><string name="filename" value="none.exr"/></emitter>"#);
    fails(
        "envmap_missing",
        &[("s.xml", missing.as_bytes())],
        &["s.xml:4:", "none.exr"],
    );
    let beam = scene(
        r#"<emitter type="spot"><float name="cutoff_angle" value="20"/><float name="beam_width" value="30"/></emitter>"#,
    );
    fails(
        "spot_beam",
        &[("s.xml", beam.as_bytes())],
        &["s.xml:4:", "beam_width"],
    );
    let tex = scene(r#"<emitter type="spot"><rgb name="texture" value="0.5"/></emitter>"#);
    fails(
        "spot_texture",
        &[("s.xml", tex.as_bytes())],
        &["s.xml:4:", "spatially varying"],
    );
    let both = scene(
        r#"<emitter type="directional"><vector name="direction" value="0,0,-1"/><transform name="to_world"><rotate x="1" angle="10"/></transform></emitter>"#,
    );
    fails(
        "directional_both",
        &[("s.xml", both.as_bytes())],
        &["s.xml:4:", "direction"],
    );
    let zero =
        scene(r#"<emitter type="directional"><vector name="direction" value="0,0,0"/></emitter>"#);
    fails(
        "directional_zero",
        &[("s.xml", zero.as_bytes())],
        &["s.xml:4:", "non-zero"],
    );
    let cb = scene(
        r#"<shape type="sphere"><bsdf type="diffuse"><texture type="checkerboard" name="reflectance"><rgb name="colour0" value="1"/></texture></bsdf></shape>"#,
    );
    fails(
        "checkerboard_misspelt",
        &[("s.xml", cb.as_bytes())],
        &["s.xml:4:", "colour0"],
    );
    let thin = "<scene version=\"3.0.0\">\n<sensor type=\"thinlens\"><float name=\"fov\" value=\"40\"/></sensor>\n</scene>\n";
    fails(
        "thinlens_aperture",
        &[("s.xml", thin.as_bytes())],
        &["s.xml:2:", "aperture_radius"],
    );
    let thin = "<scene version=\"3.0.0\">\n<sensor type=\"thinlens\"><float name=\"fov\" value=\"40\"/><float name=\"aperture_radius\" value=\"0.1\"/><float name=\"focus_distance\" value=\"-1\"/></sensor>\n</scene>\n";
    fails(
        "thinlens_focus",
        &[("s.xml", thin.as_bytes())],
        &["s.xml:2:", "focus_distance"],
    );
    let ortho = "<scene version=\"3.0.0\">\n<sensor type=\"orthographic\"><transform name=\"to_world\"><scale x=\"0\"/></transform></sensor>\n</scene>\n";
    fails(
        "ortho_singular",
        &[("s.xml", ortho.as_bytes())],
        &["s.xml:2:", "singular"],
    );
}

#[test]
fn bad_media() {
    for (name, body, expect) in [
        (
            "negative_sigma_t",
            r#"<shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior"><float name="sigma_t" value="-1"/></medium></shape>"#,
            &["s.xml:4:", "sigma_t", "≥ 0"][..],
        ),
        (
            "hg_g_out_of_range",
            r#"<shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior"><phase type="hg"><float name="g" value="1"/></phase></medium></shape>"#,
            &["s.xml:4:", "\"g\"", "(-1, 1)"][..],
        ),
        (
            "unknown_medium",
            r#"<medium type="heterogeneous" id="m"/>"#,
            &["s.xml:4:", "heterogeneous", "homogeneous"][..],
        ),
        (
            "unknown_phase",
            r#"<medium type="homogeneous" id="m"><phase type="rayleigh"/></medium>"#,
            &["s.xml:4:", "rayleigh", "hg"][..],
        ),
        (
            "medium_not_interior_or_exterior",
            r#"<shape type="sphere"><medium type="homogeneous" name="inside"/></shape>"#,
            &["s.xml:4:", "inside"][..],
        ),
        (
            "volume_albedo",
            r#"<medium type="homogeneous" id="m"><volume type="gridvolume" name="albedo"><string name="filename" value="a.vol"/></volume></medium>"#,
            &["s.xml:4:", "albedo", "gridvolume"][..],
        ),
    ] {
        let s = scene(body);
        fails(name, &[("s.xml", s.as_bytes())], expect);
    }
}
