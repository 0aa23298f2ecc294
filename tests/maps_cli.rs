//! End-to-end test of `fabricgen maps`: files are written, readable, and the
//! flags reach the model.

use std::path::PathBuf;
use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .output()
        .expect("run fabricgen")
}

#[test]
fn maps_writes_all_files() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("maps_cli_basket");
    let o = out.to_string_lossy().to_string();
    let r = run(&[
        "maps", "basket 2", "--plies", "3", "--size", "32", "--tiles", "2", "-o", &o,
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    for name in ["normal", "tangent", "height", "yarn_id"] {
        for ext in ["png", "exr"] {
            let p = out.join(format!("{name}.{ext}"));
            let img = image::open(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            assert_eq!((img.width(), img.height()), (32, 32));
        }
    }
    // three plies: the id map's blue channel (ply) reaches 2
    let id = image::open(out.join("yarn_id.exr"))
        .expect("id map")
        .to_rgb32f();
    assert!(id.pixels().any(|p| p[2] == 2.0));
}

#[test]
fn maps_accepts_presets_and_rejects_bad_input() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("maps_cli_denim");
    let _ = std::fs::remove_dir_all(&out); // a fresh folder: the flyaway map must not exist yet
    let o = out.to_string_lossy().to_string();
    let r = run(&["maps", "cotton-denim", "--size", "16", "-o", &o]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(!out.join("flyaway.png").exists());
    let r = run(&[
        "maps",
        "twill 2/2 Z",
        "--flyaway",
        "1",
        "--tiles",
        "4",
        "--size",
        "64",
        "-o",
        &o,
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let fly = image::open(out.join("flyaway.exr"))
        .expect("flyaway map")
        .to_rgba32f();
    assert!(fly.pixels().any(|p| p[3] > 0.0), "no flyaway pixel");
    let r = run(&["maps", "plain", "--sliding", "1.5", "-o", &o]);
    assert_eq!(r.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&r.stderr).contains("sliding"));
    let r = run(&["maps", "no such weave", "-o", &o]);
    assert_eq!(r.status.code(), Some(1));
}
