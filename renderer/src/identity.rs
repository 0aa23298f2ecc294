//! The identity of a render: one SHA-256 over everything that decides its
//! pixels, so parts of a split render (`fabricgen render --pass/--tile`)
//! and interrupted renders (`--resume`) can be checked to belong together.
//!
//! What is hashed, in this order, each item as a tag, its byte length and
//! its bytes (so no two different inputs concatenate alike):
//! 1. the scene file and every file it includes, in reading order
//!    ([`crate::xml::LoadedXml::files`]);
//! 2. every asset: the other files of
//!    [`LoadedXml::input_files`](crate::xml::LoadedXml::input_files) (each
//!    string property that names an existing file: meshes, textures,
//!    environment maps, weaving drafts), in document order, each file once;
//!    for a glTF file also the external buffers and images it names;
//! 3. the `-D` defines, as `name=value` in their order;
//! 4. the options, as `name=value` pairs given by the caller (the sampler,
//!    sample count and seed, the program version, ...).
//!
//! File *contents* are hashed, not their paths, so the same scene copied to
//! another machine or folder has the same identity; an edit anywhere
//! (a comment included) gives another. Reading a file that the loader would
//! not read (a string that happens to name a file) only makes the identity
//! stricter.

use crate::error::SceneError;
use crate::xml::{self, LoadOptions};
use sha2::{Digest, Sha256};
use std::collections::HashSet;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The files and options of a render, and their hash.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Identity {
    /// `sha256:` and 64 hex digits.
    pub hash: String,
    /// The XML files, then the assets, as read (for messages).
    pub files: Vec<PathBuf>,
}

/// The identity of the scene `path` loaded with `defines`, rendered with `options`.
pub fn identity(
    path: &Path,
    defines: &[(String, String)],
    options: &[(String, String)],
) -> Result<Identity, SceneError> {
    let loaded = xml::load_file(
        path,
        &LoadOptions {
            defines: defines.to_vec(),
        },
    )?;
    let mut hasher = Sha256::new();
    hasher.update(b"fabricgen-identity 1\n");
    let mut files = Vec::new();
    for f in &loaded.files {
        hash_file(&mut hasher, "xml", f)?;
        files.push(f.clone());
    }
    let mut seen: HashSet<PathBuf> = files.iter().map(|f| canonical(f)).collect();
    for f in loaded.input_files() {
        let mut found = vec![f];
        if found[0]
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("gltf"))
        {
            found.extend(gltf_uris(&found[0]));
        }
        for f in found {
            if seen.insert(canonical(&f)) {
                hash_file(&mut hasher, "asset", &f)?;
                files.push(f);
            }
        }
    }
    for (name, value) in defines {
        let line = format!("{name}={value}");
        hash_item(&mut hasher, "define", line.as_bytes());
    }
    for (name, value) in options {
        let line = format!("{name}={value}");
        hash_item(&mut hasher, "option", line.as_bytes());
    }
    let digest = hasher.finalize();
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    Ok(Identity {
        hash: format!("sha256:{hex}"),
        files,
    })
}

fn hash_item(h: &mut Sha256, tag: &str, bytes: &[u8]) {
    h.update(tag.as_bytes());
    h.update((bytes.len() as u64).to_le_bytes());
    h.update(bytes);
}

fn hash_file(h: &mut Sha256, tag: &str, path: &Path) -> Result<(), SceneError> {
    let io = |e| SceneError::io(None, path, e);
    let mut f = std::fs::File::open(path).map_err(io)?;
    let len = f.metadata().map_err(io)?.len();
    h.update(tag.as_bytes());
    h.update(len.to_le_bytes());
    let mut buf = vec![0u8; 1 << 20];
    let mut read = 0u64;
    loop {
        let n = f.read(&mut buf).map_err(io)?;
        if n == 0 {
            break;
        }
        read += n as u64;
        h.update(&buf[..n]);
    }
    if read != len {
        return Err(SceneError::io(
            None,
            path,
            std::io::Error::other("the file changed while it was read"),
        ));
    }
    Ok(())
}

fn canonical(p: &Path) -> PathBuf {
    p.canonicalize().unwrap_or_else(|_| p.to_path_buf())
}

/// The external files (buffers, images) a `.gltf` names; `data:` URIs are
/// inside the file already. A file that does not parse names none (the
/// loader reports it).
fn gltf_uris(path: &Path) -> Vec<PathBuf> {
    let Ok(g) = gltf::Gltf::open(path) else {
        return Vec::new();
    };
    let base = path.parent().unwrap_or(Path::new("."));
    let buffers = g.document.buffers().filter_map(|b| match b.source() {
        gltf::buffer::Source::Uri(u) => Some(u.to_string()),
        gltf::buffer::Source::Bin => None,
    });
    let images = g.document.images().filter_map(|i| match i.source() {
        gltf::image::Source::Uri { uri, .. } => Some(uri.to_string()),
        gltf::image::Source::View { .. } => None,
    });
    buffers
        .chain(images)
        .filter(|u| !u.starts_with("data:"))
        .map(|u| base.join(percent_decode(&u)))
        .filter(|p| p.is_file())
        .collect()
}

/// glTF URIs are percent-encoded (RFC 3986).
fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            let hex = std::str::from_utf8(&b[i + 1..i + 3]).unwrap_or("");
            if let Ok(v) = u8::from_str_radix(hex, 16) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("fabricgen-identity-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const SCENE: &str = r#"<scene version="3.0.0">
    <default name="r" value="0.5"/>
    <include filename="lights.xml"/>
    <shape type="obj"><string name="filename" value="quad.obj"/>
        <bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="tex.png"/></texture></bsdf>
    </shape>
    <shape type="sphere"><float name="radius" value="$r"/></shape>
</scene>"#;

    fn write_scene(d: &Path) -> PathBuf {
        std::fs::write(d.join("scene.xml"), SCENE).unwrap();
        std::fs::write(
            d.join("lights.xml"),
            r#"<scene version="3.0.0"><emitter type="constant"/></scene>"#,
        )
        .unwrap();
        std::fs::write(d.join("quad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        std::fs::write(d.join("tex.png"), b"not really a png").unwrap();
        d.join("scene.xml")
    }

    #[test]
    fn every_input_changes_the_identity_and_nothing_else_does() {
        let a = dir("a");
        let scene = write_scene(&a);
        let opts = vec![("spp".to_string(), "16".to_string())];
        let base = identity(&scene, &[], &opts).unwrap();
        assert!(base.hash.starts_with("sha256:") && base.hash.len() == 71);
        let names: Vec<_> = base
            .files
            .iter()
            .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["scene.xml", "lights.xml", "quad.obj", "tex.png"]);

        // the same files in another folder: the same identity
        let b = dir("b");
        let moved = write_scene(&b);
        assert_eq!(identity(&moved, &[], &opts).unwrap().hash, base.hash);

        // an edit of each input gives another identity
        let changed = |file: &str, text: &[u8]| {
            let c = dir(&format!("c-{file}"));
            let s = write_scene(&c);
            std::fs::write(c.join(file), text).unwrap();
            identity(&s, &[], &opts).unwrap().hash
        };
        for file in ["scene.xml", "lights.xml", "quad.obj", "tex.png"] {
            let text = format!(
                "{}\n",
                std::fs::read_to_string(a.join(file)).unwrap_or_default()
            );
            assert_ne!(changed(file, text.as_bytes()), base.hash, "{file}");
        }
        let define = vec![("r".to_string(), "0.7".to_string())];
        assert_ne!(identity(&scene, &define, &opts).unwrap().hash, base.hash);
        let other = vec![("spp".to_string(), "32".to_string())];
        assert_ne!(identity(&scene, &[], &other).unwrap().hash, base.hash);
        // a missing include is the loader's error, with the file named
        std::fs::remove_file(a.join("lights.xml")).unwrap();
        let e = identity(&scene, &[], &opts).unwrap_err().to_string();
        assert!(e.contains("lights.xml"), "{e}");
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("a%20b.bin"), "a b.bin");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%zz"), "%zz");
    }
}
