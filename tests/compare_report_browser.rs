//! The report page of `fabricgen compare -o DIR` opened in a real headless
//! browser (Debian's `chromium`): every image loads from the folder, with no
//! server. Ignored by a plain `cargo test` (it needs Chromium); `.ci/run`
//! installs Chromium and runs it with `--ignored`. The page's own script
//! writes `data-loaded` and `data-total` into `#load-status` after the load
//! event; a removed image must show up there (the check can fail).

use std::path::{Path, PathBuf};
use std::process::Command;

fn fabricgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .output()
        .expect("run fabricgen")
}

/// `chromium --dump-dom` of `page`, with a fresh profile.
fn dump_dom(page: &Path, profile: &Path) -> String {
    let url = format!("file://{}", std::fs::canonicalize(page).unwrap().display());
    let o = Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--virtual-time-budget=10000",
            "--dump-dom",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(&url)
        .output()
        .expect("chromium is needed: apt-get install chromium");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn load_status(dom: &str) -> (u32, u32) {
    let line = dom
        .lines()
        .find(|l| l.contains("id=\"load-status\""))
        .unwrap_or_else(|| panic!("no #load-status in {dom}"));
    let attr = |name: &str| -> u32 {
        let key = format!("{name}=\"");
        let start = line
            .find(&key)
            .unwrap_or_else(|| panic!("{name} not set: {line}"))
            + key.len();
        line[start..].split('"').next().unwrap().parse().unwrap()
    };
    (attr("data-loaded"), attr("data-total"))
}

#[test]
#[ignore = "needs chromium (apt-get install chromium); .ci/run runs it"]
fn the_report_page_shows_every_image_in_a_browser() {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("compare_browser");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/compare_quads.xml");
    let mut renders = Vec::new();
    for seed in 1..=4 {
        let out = d.join(format!("r{seed}.exr"));
        let o = fabricgen(&[
            "render",
            &scene.to_string_lossy(),
            "-o",
            &out.to_string_lossy(),
            "--seed",
            &seed.to_string(),
            "-D",
            "spp=16",
            "-q",
        ]);
        assert!(o.status.success());
        renders.push(out.to_string_lossy().into_owned());
    }
    let report = d.join("report");
    let o = fabricgen(&[
        "compare",
        &renders[0],
        &renders[1],
        "--test2",
        &renders[2],
        "--ref2",
        &renders[3],
        "-o",
        &report.to_string_lossy(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    let page = report.join("index.html");
    let dom = dump_dom(&page, &d.join("profile1"));
    assert_eq!(load_status(&dom), (4, 4), "not every image loaded");
    assert!(dom.contains("consistent"));
    // Negative control: a missing image is seen as not loaded.
    std::fs::remove_file(report.join("difference.png")).unwrap();
    let dom = dump_dom(&page, &d.join("profile2"));
    assert_eq!(load_status(&dom), (3, 4));
}
