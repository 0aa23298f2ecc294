//! The files a scene reads: the scene file, every file it includes, and
//! every existing file a string property names (`filename` of a mesh,
//! bitmap or envmap, a `fabric` draft `.wif`, ...), resolved as
//! [`Props::path`](super::Props::path) resolves them (the declaring file's
//! folder, the `<path>` folders, the top-level scene's folder).
//!
//! A command that writes an image uses it to refuse an output that would
//! overwrite one of its inputs. A string that names no existing file (a
//! weave spec such as `"twill 2/2 Z"`) is not an input.
//!
//! ```
//! use renderer::xml::{load_str, LoadOptions};
//! let dir = std::env::temp_dir().join(format!("fabricgen-inputs-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! std::fs::write(dir.join("quad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
//! let xml = r#"<scene version="3.0.0">
//!     <shape type="obj"><string name="filename" value="quad.obj"/></shape>
//!     <bsdf type="fabric"><string name="draft" value="twill 2/2 Z"/></bsdf>
//! </scene>"#;
//! let loaded = load_str(xml, &dir.join("scene.xml"), &LoadOptions::default()).unwrap();
//! let inputs = loaded.input_files();
//! assert!(inputs.contains(&dir.join("quad.obj")));
//! assert!(!inputs.iter().any(|p| p.ends_with("twill 2/2 Z")));
//! ```

use super::parser::resolve;
use super::{LoadedXml, Node, Value};
use std::collections::HashSet;
use std::path::{Path, PathBuf};

impl LoadedXml {
    /// The scene file, its includes and every existing file a string
    /// property names, in document order, without repeats.
    pub fn input_files(&self) -> Vec<PathBuf> {
        let mut out: Vec<PathBuf> = Vec::new();
        for f in &self.files {
            push_unique(&mut out, f.clone());
        }
        let mut seen = HashSet::new();
        collect(&self.root, &mut seen, &mut out);
        out
    }
}

fn push_unique(out: &mut Vec<PathBuf>, p: PathBuf) {
    if !out.contains(&p) {
        out.push(p);
    }
}

fn collect(node: &Node, seen: &mut HashSet<*const Node>, out: &mut Vec<PathBuf>) {
    if !seen.insert(node as *const Node) {
        return;
    }
    for p in &node.props {
        if let Value::String(s) = &p.value {
            if s.is_empty() {
                continue;
            }
            let first = p.loc.file.parent().unwrap_or(Path::new(""));
            if let Some(path) = resolve(Path::new(s), first, &node.search_paths) {
                if path.is_file() {
                    push_unique(out, path);
                }
            }
        }
    }
    for c in &node.children {
        collect(&c.node, seen, out);
    }
}
