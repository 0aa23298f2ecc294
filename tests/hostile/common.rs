//! Helpers: a fresh folder per case, the program run under caps, scenes.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Virtual memory the program may map (KiB): far above what these small
/// inputs legitimately need, far below what their declared sizes would take.
pub const MEMORY_KIB: u64 = 4 << 20;
/// Seconds before a run counts as a hang.
pub const SECONDS: u32 = 60;

/// An empty folder for case `name`.
pub fn case_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("hostile")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `files` into the folder of case `name`; returns the folder.
pub fn write_case(name: &str, files: &[(&str, &[u8])]) -> PathBuf {
    let dir = case_dir(name);
    for (f, content) in files {
        std::fs::write(dir.join(f), content).unwrap();
    }
    dir
}

/// The result of a capped run.
pub struct Run {
    pub code: Option<i32>,
    pub stderr: String,
}

/// Runs `fabricgen ARGS` in `dir` under the memory and time caps.
pub fn run_capped(dir: &Path, args: &[&str]) -> Run {
    let mut cmd = Command::new("bash");
    cmd.arg("-c")
        .arg(format!(
            "ulimit -v {MEMORY_KIB} && exec timeout {SECONDS} \"$0\" \"$@\""
        ))
        .arg(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .current_dir(dir)
        .env("RAYON_NUM_THREADS", "2");
    let out = cmd.output().unwrap();
    Run {
        code: out.status.code(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Checks a run failed cleanly: exit 1, no panic, each of `expect` in stderr.
pub fn assert_clean_failure(name: &str, run: &Run, expect: &[&str]) {
    let stderr = &run.stderr;
    assert!(!stderr.contains("panicked"), "{name} panicked:\n{stderr}");
    assert_ne!(run.code, Some(124), "{name}: timed out (a hang)\n{stderr}");
    assert_eq!(
        run.code,
        Some(1),
        "{name}: expected exit code 1 (an abort or the memory cap gives another), stderr:\n{stderr}"
    );
    for e in expect {
        assert!(stderr.contains(e), "{name}: stderr lacks {e:?}:\n{stderr}");
    }
}

/// Renders `files[0]` of case `name` and checks it fails cleanly with
/// `expect` in the message; no image may be written.
pub fn render_fails(name: &str, files: &[(&str, &[u8])], expect: &[&str]) {
    let dir = write_case(name, files);
    let run = run_capped(&dir, &["render", files[0].0, "-o", "out.exr", "-q"]);
    assert_clean_failure(name, &run, expect);
    assert!(
        !dir.join("out.exr").exists(),
        "{name}: an image was written"
    );
}

/// Renders `files[0]` of case `name` and checks it succeeds.
pub fn render_succeeds(name: &str, files: &[(&str, &[u8])]) -> String {
    let dir = write_case(name, files);
    let run = run_capped(&dir, &["render", files[0].0, "-o", "out.exr", "-q"]);
    assert_eq!(run.code, Some(0), "{name}: {}", run.stderr);
    assert!(dir.join("out.exr").is_file());
    run.stderr
}

const SENSOR: &str = r#"<sensor type="perspective"><float name="fov" value="40"/>
  <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
  <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
  <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>"#;

/// A scene with a small camera and `body`.
pub fn scene(body: &str) -> String {
    format!("<scene version=\"3.0.0\">\n{SENSOR}\n{body}\n</scene>\n")
}

/// A scene with one mesh shape of plugin `kind` reading `file`.
pub fn mesh_scene(kind: &str, file: &str) -> String {
    scene(&format!(
        r#"<shape type="{kind}"><string name="filename" value="{file}"/></shape>"#
    ))
}

/// Makes a FIFO at `path` (coreutils' mkfifo).
pub fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo").arg(path).status().unwrap().success();
    assert!(ok, "mkfifo {}", path.display());
}
