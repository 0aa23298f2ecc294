//! `fabricgen compare SCENE.xml --mitsuba` against Mitsuba 3 itself. These
//! need Mitsuba 3.9.1 in a Python (`FABRICGEN_MITSUBA_PYTHON`, else the
//! repository's `.venv/bin/python`) and are ignored by a plain `cargo test`;
//! `.ci/run` installs Mitsuba into `.venv` and runs them with `--ignored`.
//! Without Mitsuba they fail, saying what to install.
//!
//! Reference scenes are consistent; the test scene altered on Mitsuba's
//! side only (`--mitsuba-scene`: the left half of the floor 2 % brighter, or
//! the light moved by 8 % of its width) differs, with the region found on
//! the left half; `--sensor 1` renders the second camera in both renderers.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn python() -> PathBuf {
    if let Some(p) = std::env::var_os("FABRICGEN_MITSUBA_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = root().join(".venv/bin/python");
    assert!(
        venv.exists(),
        "these tests need Mitsuba 3.9.1: python3 -m venv .venv && .venv/bin/pip install \
         mitsuba==3.9.1 (or set FABRICGEN_MITSUBA_PYTHON)"
    );
    venv
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("compare_mitsuba")
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn compare(scene: &Path, extra: &[&str]) -> (Option<i32>, String) {
    let py = python();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_fabricgen"));
    cmd.arg("compare")
        .arg(scene)
        .arg("--mitsuba")
        .arg("--mitsuba-python")
        .arg(&py)
        .arg("-q")
        .args(extra);
    let o: Output = cmd.output().expect("run fabricgen");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    (o.status.code(), text)
}

fn quads() -> PathBuf {
    root().join("tests/data/compare_quads.xml")
}

/// The test scene with one `<default>` changed, for Mitsuba's side only.
fn altered(name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(quads()).unwrap();
    assert!(text.contains(from));
    let p = tmp("scenes").join(format!("{name}.xml"));
    std::fs::write(&p, text.replace(from, to)).unwrap();
    p
}

#[test]
#[ignore = "needs Mitsuba 3 (FABRICGEN_MITSUBA_PYTHON or .venv); .ci/run runs it"]
fn reference_scenes_are_consistent_with_mitsuba() {
    for (name, defines) in [
        ("cbox", &["-D", "res=64"][..]),
        ("shapes", &[][..]),
        ("texture", &[][..]),
        ("glass", &[][..]),
    ] {
        let scene = root().join("reference").join(name).join("scene.xml");
        let (code, out) = compare(&scene, defines);
        assert_eq!(code, Some(0), "{name}: {out}");
        assert!(out.contains("verdict  consistent"), "{name}: {out}");
        assert!(out.contains("time     mitsuba"), "{name}: {out}");
    }
}

#[test]
#[ignore = "needs Mitsuba 3 (FABRICGEN_MITSUBA_PYTHON or .venv); .ci/run runs it"]
fn a_scene_altered_on_mitsubas_side_differs_where_altered() {
    let (code, out) = compare(&quads(), &[]);
    assert_eq!(code, Some(0), "unaltered: {out}");
    let albedo = altered(
        "albedo",
        r#"<default name="left" value="0.5"/>"#,
        r#"<default name="left" value="0.51"/>"#,
    );
    let dir = tmp("albedo");
    let (code, out) = compare(
        &quads(),
        &[
            "--mitsuba-scene",
            &albedo.to_string_lossy(),
            "-o",
            &dir.to_string_lossy(),
        ],
    );
    assert_eq!(code, Some(2), "albedo: {out}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    let regions = json["regions"].as_array().unwrap();
    let local: Vec<_> = regions
        .iter()
        .filter(|r| r["w"].as_u64().unwrap() < 64)
        .collect();
    assert!(!local.is_empty(), "{out}");
    for r in local {
        let (x, w) = (r["x"].as_u64().unwrap(), r["w"].as_u64().unwrap());
        assert!(x + w <= 40, "region outside the left half: {r}");
        // Mitsuba (the reference side) is the brighter one.
        assert!(r["channels"][0]["diff"].as_f64().unwrap() < 0.0, "{r}");
    }
    let light = altered(
        "light",
        r#"<default name="light_x" value="0"/>"#,
        r#"<default name="light_x" value="0.08"/>"#,
    );
    let (code, out) = compare(&quads(), &["--mitsuba-scene", &light.to_string_lossy()]);
    assert_eq!(code, Some(2), "light: {out}");
    assert!(out.contains("region   ("), "{out}");
}

#[test]
#[ignore = "needs Mitsuba 3 (FABRICGEN_MITSUBA_PYTHON or .venv); .ci/run runs it"]
fn the_second_sensor_and_an_explicit_variant() {
    let dir = tmp("sensor1");
    let (code, out) = compare(
        &quads(),
        &[
            "--sensor",
            "1",
            "--mitsuba-variant",
            "scalar_rgb",
            "-o",
            &dir.to_string_lossy(),
        ],
    );
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("scalar_rgb"), "{out}");
    let img = renderer::image::Image::read(&dir.join("mitsuba.exr"), false).unwrap();
    assert_eq!((img.width, img.height), (48, 40));
    let (code, out) = compare(&quads(), &["--mitsuba-variant", "scalar_spectral"]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("RGB variant"), "{out}");
    let (code, out) = compare(&quads(), &["--sensor", "3"]);
    assert_eq!(code, Some(1), "{out}");
}
