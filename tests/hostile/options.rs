//! Command-line numbers out of range: `--spp`, `--llm-timeout`, `--limit`.

use super::common::*;

#[test]
fn out_of_range_numbers_are_refused() {
    let s = scene("<shape type=\"sphere\"/>");
    let dir = write_case("opt_spp", &[("s.xml", s.as_bytes())]);
    for spp in ["4294967295", "16777217", "0", "-1"] {
        let arg = format!("--spp={spp}");
        let run = run_capped(&dir, &["render", "s.xml", &arg, "-q"]);
        assert_eq!(
            run.code,
            Some(2),
            "--spp {spp}: clap's usage error: {}",
            run.stderr
        );
        assert!(run.stderr.contains("--spp"), "{}", run.stderr);
    }
    assert!(!dir.join("s.exr").exists());
    let run = run_capped(
        &dir,
        &["render", "s.xml", "--spp", "16777216", "-q", "-o", "x.txt"],
    );
    assert!(
        !run.stderr.contains("--spp"),
        "2^24 is allowed: {}",
        run.stderr
    );
    let out = dir.join("g");
    let run = run_capped(
        &dir,
        &[
            "generate",
            "plain cotton",
            "-o",
            out.to_str().unwrap(),
            "--llm",
            "http://127.0.0.1:9",
            "--model",
            "m",
            "--llm-timeout",
            "18446744073709551615",
        ],
    );
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("--llm-timeout"), "{}", run.stderr);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    let run = run_capped(&dir, &["--limit", "film-pixels", "render", "s.xml"]);
    assert_clean_failure("limit_syntax", &run, &["--limit expects NAME=N"]);
}

/// The one `scene.xml` under `dir` (a `--prompts` run writes one folder per prompt).
fn scene_under(dir: &std::path::Path) -> std::path::PathBuf {
    let sub = std::fs::read_dir(dir)
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    sub.join("scene.xml")
}

#[test]
fn prompts_come_from_a_file_or_stdin() {
    let dir = write_case(
        "prompt_file",
        &[(
            "p.txt",
            "navy wool herringbone\u{0}\u{1b}[31m --\n".as_bytes(),
        )],
    );
    let run = run_capped(
        &dir,
        &[
            "generate",
            "--prompts",
            "p.txt",
            "-o",
            "g",
            "--albedo-size",
            "16",
        ],
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    // The scene it wrote loads, control characters and all.
    let scene = scene_under(&dir.join("g"));
    let scene = scene.to_str().unwrap();
    let run = run_capped(
        &dir,
        &[
            "render", scene, "-o", "x.png", "-D", "res=8", "-D", "spp=1", "-q",
        ],
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    mkfifo(&dir.join("fifo"));
    let run = run_capped(&dir, &["generate", "--prompts", "fifo", "-o", "h"]);
    assert_clean_failure("prompt_fifo", &run, &["fifo", "a FIFO"]);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args([
            "generate",
            "--prompts",
            "-",
            "-o",
            "s",
            "--albedo-size",
            "16",
        ])
        .current_dir(&dir)
        .stdin(std::fs::File::open(dir.join("p.txt")).unwrap())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(scene_under(&dir.join("s")).is_file());
}

#[test]
fn output_problems_are_reported_before_the_render() {
    // 2^24 samples per pixel would take minutes: the error must come first.
    let s = scene("<shape type=\"sphere\"/>");
    let dir = write_case("out_dir", &[("s.xml", s.as_bytes())]);
    let run = run_capped(
        &dir,
        &[
            "render",
            "s.xml",
            "--spp",
            "16777216",
            "-q",
            "-o",
            "missing/x.exr",
        ],
    );
    assert_clean_failure("out_missing_dir", &run, &["missing", "does not exist"]);
    std::fs::write(dir.join("ro.exr"), b"keep").unwrap();
    let mut p = std::fs::metadata(dir.join("ro.exr")).unwrap().permissions();
    p.set_readonly(true);
    std::fs::set_permissions(dir.join("ro.exr"), p).unwrap();
    let run = run_capped(
        &dir,
        &["render", "s.xml", "--spp", "16777216", "-q", "-o", "ro.exr"],
    );
    assert_clean_failure("out_read_only", &run, &["ro.exr", "read-only"]);
    assert_eq!(std::fs::read(dir.join("ro.exr")).unwrap(), b"keep");
    let run = run_capped(&dir, &["draft", "twill 2/2 Z", "--png", "missing/d.png"]);
    assert_clean_failure("draft_missing_dir", &run, &["--png", "does not exist"]);
}
