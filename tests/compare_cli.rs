//! End-to-end tests of `fabricgen compare` in image mode (no Mitsuba
//! needed): renders of `tests/data/compare_quads.xml` by `fabricgen render`
//! with independent seeds are consistent with each other, and renders of
//! the scene altered on one side only (the left half of the floor 2 %
//! brighter, the light moved by 8 % of its width) differ, with the region
//! found where the change is. Also: the old metrics output, NaN and size
//! errors, the report folder, and the clear error when Mitsuba is missing.
//! The same scene against Mitsuba itself: `tests/compare_mitsuba.rs`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scene() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/compare_quads.xml")
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("compare_cli")
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn fabricgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .output()
        .expect("run fabricgen")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Renders the scene with `defines` and `seed` into `dir/name.exr`.
fn render(dir: &Path, name: &str, seed: u64, defines: &[&str]) -> PathBuf {
    let out = dir.join(format!("{name}.exr"));
    let seed = seed.to_string();
    let s = scene().to_string_lossy().into_owned();
    let o_ = out.to_string_lossy().into_owned();
    let mut args = vec![
        "render",
        s.as_str(),
        "-o",
        o_.as_str(),
        "--seed",
        &seed,
        "-q",
    ];
    for d in defines {
        args.push("-D");
        args.push(d);
    }
    let o = fabricgen(&args);
    assert!(o.status.success(), "{}", text(&o));
    out
}

fn compare(a: &Path, b: &Path, a2: &Path, b2: &Path, extra: &[&str]) -> Output {
    let p = |p: &Path| p.to_string_lossy().into_owned();
    let (a, b, a2, b2) = (p(a), p(b), p(a2), p(b2));
    let mut args = vec!["compare", &a, &b, "--test2", &a2, "--ref2", &b2];
    args.extend_from_slice(extra);
    fabricgen(&args)
}

/// The regions printed by compare: (x, y, w, h).
fn regions(out: &str) -> Vec<(u32, u32, u32, u32)> {
    out.lines()
        .filter_map(|l| l.strip_prefix("region   ("))
        .map(|l| {
            let (xy, rest) = l.split_once(") ").unwrap();
            let (x, y) = xy.split_once(", ").unwrap();
            let wh = rest.split_whitespace().next().unwrap();
            let (w, h) = wh.split_once('×').unwrap();
            (
                x.parse().unwrap(),
                y.parse().unwrap(),
                w.parse().unwrap(),
                h.parse().unwrap(),
            )
        })
        .collect()
}

#[test]
fn independent_renders_are_consistent_and_altered_scenes_differ_where_altered() {
    let d = tmp("verdicts");
    let a1 = render(&d, "a1", 1, &[]);
    let a2 = render(&d, "a2", 2, &[]);
    let b1 = render(&d, "b1", 3, &[]);
    let b2 = render(&d, "b2", 4, &[]);
    let o = compare(&a1, &b1, &a2, &b2, &[]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(0), "{out}");
    assert!(out.contains("verdict  consistent"), "{out}");
    assert!(out.contains("regions  none differs significantly"), "{out}");

    // The left half of the floor (image x < 32 at 64×64) 2 % brighter.
    let l1 = render(&d, "left1", 5, &["left=0.51"]);
    let l2 = render(&d, "left2", 6, &["left=0.51"]);
    let o = compare(&l1, &b1, &l2, &b2, &[]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(2), "{out}");
    assert!(out.contains("verdict  DIFFERS"), "{out}");
    let r = regions(&out);
    let local: Vec<_> = r.iter().filter(|b| b.2 < 64).collect();
    assert!(!local.is_empty(), "no region found: {out}");
    for &&(x, y, w, h) in &local {
        // Every block found lies on the floor's left half (rows below the horizon).
        assert!(
            x < 32 && x + w <= 32 + 8 && y + h > 24,
            "({x}, {y}) {w}×{h}: {out}"
        );
    }
    let first = out.lines().find(|l| l.starts_with("region ")).unwrap();
    assert!(
        first.contains("% ")
            && first
                .split_whitespace()
                .any(|w| w.starts_with('+') && w.ends_with('%')),
        "the test side is brighter: {first}"
    );

    // The light moved by 8 % of its width along +x.
    let m1 = render(&d, "moved1", 7, &["light_x=0.08"]);
    let m2 = render(&d, "moved2", 8, &["light_x=0.08"]);
    let o = compare(&m1, &b1, &m2, &b2, &[]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(2), "{out}");
    assert!(!regions(&out).is_empty(), "{out}");
}

#[test]
fn plain_metrics_still_work_and_bad_images_fail() {
    let d = tmp("errors");
    let a = render(&d, "a", 1, &[]);
    let b = render(&d, "b", 2, &[]);
    let (sa, sb) = (a.to_string_lossy(), b.to_string_lossy());
    let diff = d.join("diff.png");
    let o = fabricgen(&["compare", &sa, &sb, "--diff", &diff.to_string_lossy()]);
    assert!(o.status.success(), "{}", text(&o));
    let out = text(&o);
    for key in ["rmse", "relmse", "mae", "bias"] {
        assert!(out.contains(key), "{out}");
    }
    assert!(
        !out.contains("verdict"),
        "no verdict without --test2: {out}"
    );
    assert!(diff.is_file());

    // A NaN pixel: exit code 1, the file and pixel named.
    let mut img = renderer::image::Image::read(&a, false).unwrap();
    img.pixels[64 * 10 + 3].x = f32::NAN;
    let nan = d.join("nan.exr");
    img.write(&nan).unwrap();
    let o = fabricgen(&["compare", &nan.to_string_lossy(), &sb]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("nan.exr: pixel (3, 10)"), "{}", text(&o));
    let o = fabricgen(&["compare", &sa, &sb, "--test2", &nan.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));

    // Sizes that differ: exit code 1.
    let small = render(&d, "small", 1, &["res=32"]);
    let o = fabricgen(&["compare", &small.to_string_lossy(), &sb]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("image sizes differ"), "{}", text(&o));
    let o = fabricgen(&["compare", &sa, &sb, "--test2", &small.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
}

#[test]
fn the_report_folder_holds_the_images_and_the_page() {
    let d = tmp("report");
    let a1 = render(&d, "a1", 1, &["left=0.51"]);
    let a2 = render(&d, "a2", 2, &["left=0.51"]);
    let b1 = render(&d, "b1", 3, &[]);
    let b2 = render(&d, "b2", 4, &[]);
    let dir = d.join("out");
    let o = compare(&a1, &b1, &a2, &b2, &["-o", &dir.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    for f in [
        "test.exr",
        "test.png",
        "reference.exr",
        "reference.png",
        "significance.png",
        "difference.png",
        "report.json",
        "index.html",
    ] {
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for src in [
        "test.png",
        "reference.png",
        "significance.png",
        "difference.png",
    ] {
        assert!(html.contains(&format!("src=\"{src}\"")), "{src} not shown");
    }
    assert!(html.contains("differs"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    assert_eq!(json["verdict"], "differs");
    assert!(!json["regions"].as_array().unwrap().is_empty());
    // The mean of the test pair, bit for bit what the test judged.
    let mean = renderer::image::Image::read(&dir.join("test.exr"), false).unwrap();
    let (x1, x2) = (
        renderer::image::Image::read(&a1, false).unwrap(),
        renderer::image::Image::read(&a2, false).unwrap(),
    );
    let i = 64 * 40 + 20;
    assert!(
        (mean.pixels[i] - (x1.pixels[i] + x2.pixels[i]) * 0.5)
            .abs()
            .max_element()
            < 1e-6
    );
    // The significance map marks the left half, not the right.
    let map = renderer::image::Image::read(&dir.join("significance.png"), false).unwrap();
    let tinted = |x: u32, y: u32| {
        let p = map.get(x, y);
        (p.x - p.y).abs() > 0.05 || (p.z - p.y).abs() > 0.05
    };
    assert!((40..60).any(|y| (2..28).any(|x| tinted(x, y))));
    assert!(!(40..60).any(|y| (40..60).any(|x| tinted(x, y))));

    // The report never replaces an input.
    let o = compare(
        &dir.join("test.exr"),
        &b1,
        &a2,
        &b2,
        &["-o", &dir.to_string_lossy()],
    );
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("refusing"), "{}", text(&o));
}

#[test]
fn a_missing_mitsuba_is_a_clear_error() {
    let s = scene().to_string_lossy().into_owned();
    let o = fabricgen(&[
        "compare",
        &s,
        "--mitsuba",
        "--mitsuba-python",
        "/nonexistent/python3",
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let out = text(&o);
    assert!(out.contains("Mitsuba 3 not found"), "{out}");
    assert!(out.contains("pip install mitsuba"), "{out}");
    // A scene without --mitsuba says what to add.
    let o = fabricgen(&["compare", &s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("add --mitsuba"), "{}", text(&o));
}

#[test]
fn the_sensor_is_chosen_by_index() {
    let s = scene();
    let one = renderer::loader::load_scene_sensor(&s, &[], 1).unwrap();
    assert_eq!(one.scene.film.crop_size, (48, 40));
    let zero = renderer::loader::load_scene_sensor(&s, &[], 0).unwrap();
    assert_eq!(zero.scene.film.crop_size, (64, 64));
    let e = renderer::loader::load_scene_sensor(&s, &[], 2)
        .err()
        .expect("no third sensor")
        .to_string();
    assert!(e.contains("sensor 2") && e.contains("has 2"), "{e}");
}
