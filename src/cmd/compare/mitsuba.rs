//! Finding Mitsuba 3 and rendering a scene with it.
//!
//! Mitsuba is driven through its Python module (it is how `pip install
//! mitsuba` ships it, and the only interface that chooses the seed of a
//! render): [`mitsuba_render.py`](./mitsuba_render.py), embedded in the
//! binary, is fed a JSON request on standard input. The Python is the first
//! of these that imports `mitsuba`:
//!
//! 1. `--mitsuba-python PATH`;
//! 2. the `FABRICGEN_MITSUBA_PYTHON` environment variable;
//! 3. the interpreter of the `mitsuba` command on `PATH` (pip's `mitsuba`
//!    is a Python script whose first line names its venv's Python);
//! 4. `.venv/bin/python` in the current directory (this repository's
//!    convention), then `python3` and `python` on `PATH`.
//!
//! The variant is `--mitsuba-variant`, else the fastest RGB variant that
//! runs here: `cuda_ad_rgb`, `llvm_ad_rgb`, `scalar_rgb` (for `llvm_*`,
//! `DRJIT_LIBLLVM_PATH` is pointed at a system libLLVM when unset).

use anyhow::{bail, Context, Result};
use serde_json::{json, Value};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The driver script, run with `python -c`.
const SCRIPT: &str = include_str!("mitsuba_render.py");

/// Environment variable naming the Python interpreter that has Mitsuba.
pub const PYTHON_ENV: &str = "FABRICGEN_MITSUBA_PYTHON";

/// A Python interpreter with the `mitsuba` module.
#[derive(Clone, Debug)]
pub struct Mitsuba {
    /// The interpreter.
    pub python: PathBuf,
    /// `mitsuba.__version__`.
    pub version: String,
}

/// What one Mitsuba run reports.
#[derive(Clone, Debug)]
pub struct MitsubaRun {
    /// The variant used.
    pub variant: String,
    /// Scene load time, seconds.
    pub load_s: f64,
    /// Render time of each seed, seconds (the first includes JIT compilation).
    pub render_s: Vec<f64>,
    /// Render threads.
    pub threads: u64,
}

/// Runs the driver with `request`; returns its result object.
fn call(python: &Path, request: &Value) -> Result<Value> {
    let mut child = Command::new(python)
        .arg("-c")
        .arg(SCRIPT)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("starting {}", python.display()))?;
    child
        .stdin
        .take()
        .context("stdin of the Mitsuba driver")?
        .write_all(request.to_string().as_bytes())
        .context("writing to the Mitsuba driver")?;
    let out = child
        .wait_with_output()
        .context("waiting for the Mitsuba driver")?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        bail!(
            "Mitsuba ({}) failed: {}",
            python.display(),
            stderr.trim().lines().last().unwrap_or("no message")
        );
    }
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("FABRICGEN_RESULT "))
        .with_context(|| {
            format!(
                "the Mitsuba driver gave no result; its output: {}{}",
                stdout.trim(),
                stderr.trim()
            )
        })?;
    serde_json::from_str(line).context("the Mitsuba driver's result")
}

/// The interpreter named on the first line of a `mitsuba` script, if it is one.
fn shebang_python(script: &Path) -> Option<PathBuf> {
    let text = std::fs::read(script).ok()?;
    let first = text.split(|&b| b == b'\n').next()?;
    let line = std::str::from_utf8(first).ok()?.strip_prefix("#!")?.trim();
    let mut words = line.split_whitespace();
    let prog = words.next()?;
    // `#!/usr/bin/env python3` names the interpreter second.
    let prog = if prog.ends_with("/env") {
        words.next()?
    } else {
        prog
    };
    prog.contains("python").then(|| PathBuf::from(prog))
}

/// `name` found on `PATH`.
fn on_path(name: &str) -> Option<PathBuf> {
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// Finds a Python with Mitsuba (module docs for the order).
pub fn find(explicit: Option<&Path>) -> Result<Mitsuba> {
    let mut candidates: Vec<(PathBuf, String)> = Vec::new();
    if let Some(p) = explicit {
        candidates.push((p.to_path_buf(), "--mitsuba-python".into()));
    } else if let Some(p) = std::env::var_os(PYTHON_ENV) {
        candidates.push((PathBuf::from(p), PYTHON_ENV.into()));
    } else {
        let native = on_path("mitsuba");
        if let Some(m) = &native {
            if let Some(py) = shebang_python(m) {
                candidates.push((py, format!("the interpreter of {}", m.display())));
            }
        }
        let venv = Path::new(".venv/bin/python");
        if venv.is_file() {
            candidates.push((venv.to_path_buf(), ".venv in the current directory".into()));
        }
        for py in ["python3", "python"] {
            if let Some(p) = on_path(py) {
                candidates.push((p, format!("{py} on PATH")));
            }
        }
        if candidates.is_empty() && native.is_some() {
            bail!(
                "found a native `mitsuba` command but no Python: compare needs Mitsuba's Python \
                 module to choose seeds; pass --mitsuba-python or set {PYTHON_ENV}"
            );
        }
    }
    let mut tried = Vec::new();
    for (python, why) in &candidates {
        match call(python, &json!({"probe": true})) {
            Ok(v) => {
                return Ok(Mitsuba {
                    python: python.clone(),
                    version: v["version"].as_str().unwrap_or("?").to_string(),
                })
            }
            Err(e) => tried.push(format!("  {} ({why}): {e:#}", python.display())),
        }
    }
    bail!(
        "Mitsuba 3 not found. Tried:\n{}\nInstall it into a venv and point compare at it:\n  \
         python3 -m venv ~/mitsuba-venv && ~/mitsuba-venv/bin/pip install mitsuba\n  \
         fabricgen compare SCENE.xml --mitsuba --mitsuba-python ~/mitsuba-venv/bin/python\n\
         (or set {PYTHON_ENV}; for the fast llvm_ad_rgb variant also install libLLVM, \
         e.g. apt-get install libllvm19)",
        if tried.is_empty() {
            "  no Python interpreter found".to_string()
        } else {
            tried.join("\n")
        }
    )
}

/// What to render.
pub struct Request<'a> {
    /// The scene file Mitsuba reads.
    pub scene: &'a Path,
    /// `-D` overrides.
    pub defines: &'a [(String, String)],
    /// Samples per pixel.
    pub spp: u32,
    /// One render per seed.
    pub seeds: &'a [u64],
    /// Sensor index.
    pub sensor: usize,
    /// Variant, or the fastest RGB one.
    pub variant: Option<&'a str>,
    /// Total render threads (None: Mitsuba's default, all cores).
    pub threads: Option<usize>,
    /// One EXR per seed.
    pub outputs: &'a [PathBuf],
}

impl Mitsuba {
    /// Renders `req.scene` once per seed into `req.outputs`.
    pub fn render(&self, req: &Request) -> Result<MitsubaRun> {
        let defines: serde_json::Map<String, Value> = req
            .defines
            .iter()
            .map(|(k, v)| (k.clone(), Value::String(v.clone())))
            .collect();
        let scene = std::path::absolute(req.scene).unwrap_or_else(|_| req.scene.to_path_buf());
        let v = call(
            &self.python,
            &json!({
                "scene": scene,
                "defines": defines,
                "spp": req.spp,
                "seeds": req.seeds,
                "sensor": req.sensor,
                "variant": req.variant,
                "threads": req.threads,
                "outputs": req.outputs,
            }),
        )?;
        Ok(MitsubaRun {
            variant: v["variant"].as_str().unwrap_or("?").to_string(),
            load_s: v["load_s"].as_f64().unwrap_or(f64::NAN),
            render_s: v["render_s"]
                .as_array()
                .map(|a| a.iter().filter_map(Value::as_f64).collect())
                .unwrap_or_default(),
            threads: v["threads"].as_u64().unwrap_or(0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shebangs_name_the_interpreter() {
        let dir = std::env::temp_dir().join(format!("fabricgen-shebang-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("mitsuba");
        std::fs::write(&f, "#!/opt/venv/bin/python3\nimport sys\n").unwrap();
        assert_eq!(
            shebang_python(&f),
            Some(PathBuf::from("/opt/venv/bin/python3"))
        );
        std::fs::write(&f, "#!/usr/bin/env python3\n").unwrap();
        assert_eq!(shebang_python(&f), Some(PathBuf::from("python3")));
        std::fs::write(&f, "\x7fELF\x02\x01").unwrap();
        assert_eq!(shebang_python(&f), None);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_python_without_mitsuba_is_a_clear_error() {
        // `false` is no Python: the probe fails and the error says what to install.
        let e = find(Some(Path::new("/bin/false"))).unwrap_err().to_string();
        assert!(
            e.contains("Mitsuba 3 not found") && e.contains("pip install mitsuba"),
            "{e}"
        );
    }
}
