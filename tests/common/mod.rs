//! Helpers shared by the command-line test files: running the program and a
//! fresh scratch path under the test target's temporary folder.

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs `fabricgen ARGS` in the current directory and returns its output.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .output()
        .expect("run fabricgen")
}

/// `CARGO_TARGET_TMPDIR/SUITE/NAME`, removed if it exists (not created).
pub fn scratch(suite: &str, name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(suite)
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}
