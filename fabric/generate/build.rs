//! Embeds the real-draft collection: every `.wif` file of `fabric/data/wif/`
//! (except the deliberately broken `bad-*` test files) and of the folders of
//! `fabric/data/wif-collection/`, as `(file stem, bytes)` pairs sorted by
//! stem, in `$OUT_DIR/wif_collection.rs` (read by `src/retrieval.rs`).
//! The files are compiled into the crate, so generation gives the same
//! result from any working directory and after `cargo install`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn wif_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for e in entries {
        let p = e.expect("directory entry").path();
        if p.is_dir() {
            wif_files(&p, out);
        } else if p.extension().is_some_and(|x| x.eq_ignore_ascii_case("wif")) {
            out.push(p);
        }
    }
}

fn main() {
    let manifest =
        PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    // the data lives beside this crate, in the `fabric` folder it belongs to
    let data = manifest
        .parent()
        .expect("fabric/generate has a parent")
        .join("data");
    let mut files = Vec::new();
    for dir in ["wif", "wif-collection"] {
        let d = data.join(dir);
        println!("cargo:rerun-if-changed={}", d.display());
        wif_files(&d, &mut files);
    }
    let mut entries: Vec<(String, PathBuf)> = files
        .into_iter()
        .map(|p| {
            let stem = p
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or_else(|| panic!("{}: the file name is not UTF-8", p.display()))
                .to_string();
            (stem, p)
        })
        .filter(|(stem, _)| !stem.starts_with("bad-"))
        .collect();
    entries.sort();
    for w in entries.windows(2) {
        assert!(
            w[0].0 != w[1].0,
            "two collection files share the name {}: {} and {}",
            w[0].0,
            w[0].1.display(),
            w[1].1.display()
        );
    }
    let mut src = String::from("&[\n");
    for (stem, path) in &entries {
        writeln!(
            src,
            "    ({stem:?}, include_bytes!({:?})),",
            path.display().to_string()
        )
        .expect("write to a String");
    }
    src.push_str("]\n");
    let out =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR")).join("wif_collection.rs");
    std::fs::write(&out, src).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
}
