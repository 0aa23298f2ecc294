//! Writing output files: checked before the work starts, written to a
//! temporary sibling and renamed into place, so a reader never sees half a
//! file and a failed or killed run leaves the old file as it was.
//!
//! * [`check_output`] runs before a command does its work: the folder must
//!   exist and accept a new file (probed by creating and removing one), and
//!   an existing output must be a file that is not read-only. A read-only
//!   output is never replaced (rename would replace it without a word).
//! * [`write_atomic`] writes through `.NAME.PID.tmp.EXT` beside the output
//!   (same folder, so the rename is atomic; same extension, so encoders that
//!   choose the format by extension still do), syncs it, and renames it. A
//!   symbolic link as output is followed: its target is replaced (the link
//!   stays), and a note says so. Temporary files that a killed earlier run
//!   left for the same output (their process no longer exists) are removed.

use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// The folder a path is written in (`.` for a bare name).
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Fails, naming `what` and the path, when `path` cannot be written; call
/// it before the work (see the module docs).
pub fn check_output(what: &str, path: &Path) -> Result<()> {
    let dest = resolve_link(path);
    let dir = folder(&dest);
    if !dir.is_dir() {
        bail!(
            "{what} {}: the folder {} does not exist",
            path.display(),
            dir.display()
        );
    }
    if let Ok(m) = std::fs::metadata(&dest) {
        if m.is_dir() {
            bail!("{what} {}: is a folder", path.display());
        }
        if m.permissions().readonly() {
            bail!(
                "{what} {}: the file is read-only; not replacing it",
                path.display()
            );
        }
    }
    let probe = dir.join(format!(".fabricgen-probe.{}", std::process::id()));
    std::fs::File::create(&probe).with_context(|| {
        format!(
            "{what} {}: cannot create files in {}",
            path.display(),
            dir.display()
        )
    })?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// The path a write to `path` lands on: a symbolic link's target.
fn resolve_link(path: &Path) -> PathBuf {
    let is_link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if is_link {
        if let Ok(target) = std::fs::canonicalize(path) {
            return target;
        }
    }
    path.to_path_buf()
}

/// The temporary sibling a write to `dest` goes through.
pub fn temp_path(dest: &Path) -> PathBuf {
    renderer::image::temp_sibling(dest)
}

/// Removes `.NAME.PID.tmp.EXT` siblings of `dest` whose process is gone.
fn remove_stale_temps(dest: &Path) {
    let (Some(name), Ok(entries)) = (dest.file_name(), std::fs::read_dir(folder(dest))) else {
        return;
    };
    let prefix = format!(".{}.", name.to_string_lossy());
    for e in entries.flatten() {
        let file = e.file_name().to_string_lossy().into_owned();
        let Some(rest) = file.strip_prefix(&prefix) else {
            continue;
        };
        let Some((pid, tail)) = rest.split_once('.') else {
            continue;
        };
        if !tail.starts_with("tmp") {
            continue;
        }
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if pid != std::process::id()
            && !Path::new("/proc").join(pid.to_string()).exists()
            && Path::new("/proc/self").exists()
        {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// Writes `path` by calling `write` on a temporary sibling, then renaming
/// it (see the module docs). The temporary file is removed on failure.
pub fn write_atomic(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let dest = resolve_link(path);
    if dest != path {
        eprintln!(
            "note: {} is a symbolic link; writing its target {}",
            path.display(),
            dest.display()
        );
    }
    remove_stale_temps(&dest);
    let tmp = temp_path(&dest);
    let result = write(&tmp).and_then(|()| {
        std::fs::File::open(&tmp)
            .and_then(|f| f.sync_all())
            .with_context(|| format!("syncing {}", tmp.display()))?;
        std::fs::rename(&tmp, &dest)
            .with_context(|| format!("renaming {} to {}", tmp.display(), dest.display()))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// [`write_atomic`] of bytes.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic(path, |tmp| {
        std::fs::write(tmp, bytes).with_context(|| format!("writing {}", path.display()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("fabricgen-atomic-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn checks_before_the_work() {
        let d = dir("check");
        assert!(check_output("out", &d.join("a.png")).is_ok());
        let e = check_output("out", &d.join("missing/a.png")).unwrap_err();
        assert!(e.to_string().contains("does not exist"), "{e}");
        let e = check_output("out", &d).unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
        let ro = d.join("ro.png");
        std::fs::write(&ro, b"old").unwrap();
        let mut p = std::fs::metadata(&ro).unwrap().permissions();
        p.set_readonly(true);
        std::fs::set_permissions(&ro, p).unwrap();
        let e = check_output("out", &ro).unwrap_err();
        assert!(e.to_string().contains("read-only"), "{e}");
        assert!(!d.read_dir().unwrap().any(|e| e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains("probe")));
    }

    #[test]
    fn writes_through_a_rename_and_cleans_up() {
        let d = dir("write");
        let out = d.join("a.txt");
        std::fs::write(&out, b"old").unwrap();
        // A failed write leaves the old file and no temporary file.
        let e = write_atomic(&out, |tmp| {
            std::fs::write(tmp, b"half")?;
            bail!("encoder failed")
        });
        assert!(e.is_err());
        assert_eq!(std::fs::read(&out).unwrap(), b"old");
        assert_eq!(d.read_dir().unwrap().count(), 1);
        // A stale temporary file of a dead process is removed; the new file is whole.
        let stale = d.join(".a.txt.4000000000.tmp.txt");
        std::fs::write(&stale, b"killed mid-write").unwrap();
        write_bytes(&out, b"new").unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), b"new");
        assert!(!stale.exists());
        assert_eq!(d.read_dir().unwrap().count(), 1);
        // Through a symbolic link: the target is replaced, the link kept.
        let target = d.join("target.txt");
        std::fs::write(&target, b"t").unwrap();
        let link = d.join("link.txt");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write_bytes(&link, b"via link").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&target).unwrap(), b"via link");
    }
}
