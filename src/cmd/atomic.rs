//! Writing output files: checked before the work starts, written to a
//! temporary sibling and renamed into place, so a reader never sees half a
//! file and a failed or killed run leaves the old file as it was.
//!
//! * [`check_output`] runs before a command does its work: the folder must
//!   exist and accept a new file (probed by creating and removing one), and
//!   an existing output must be a file that is not read-only. A read-only
//!   output is never replaced (rename would replace it without a word).
//! * [`write_atomic`] writes through [`renderer::image::write_with`] (the one
//!   writer of every output file, renders included): `.NAME.PID.tmp.EXT` beside the output
//!   (same folder, so the rename is atomic; same extension, so encoders that
//!   choose the format by extension still do), syncs it, and renames it. A
//!   symbolic link as output is followed: its target is replaced (the link
//!   stays), and a note says so. Temporary files that a killed earlier run
//!   left for the same output (their process no longer exists) are removed.

use anyhow::{bail, Context, Result};
use renderer::image::resolve_link;
use std::path::Path;

/// Fails, naming `what` and the path, when `path` cannot be written; call
/// it before the work (see the module docs).
pub fn check_output(what: &str, path: &Path) -> Result<()> {
    let dest = resolve_link(path);
    let dir = renderer::image::folder_of(&dest);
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

/// Writes `path` by calling `write` on a temporary sibling, then renaming
/// it ([`renderer::image::write_with`], the one writer of every output); a
/// note says when the output is a symbolic link whose target is replaced.
pub fn write_atomic(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let dest = resolve_link(path);
    if dest != path {
        eprintln!(
            "note: {} is a symbolic link; writing its target {}",
            path.display(),
            dest.display()
        );
    }
    let mut error = None;
    let result = renderer::image::write_with(&dest, |tmp| {
        write(tmp).map_err(|e| {
            let text = format!("{e:#}");
            error = Some(e);
            text
        })
    });
    match (result, error) {
        (Ok(()), _) => Ok(()),
        (Err(_), Some(e)) => Err(e),
        (Err(e), None) => bail!("writing {}: {e}", path.display()),
    }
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
    use std::path::PathBuf;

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
