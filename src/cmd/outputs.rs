//! No command writes to a file it was given to read.
//!
//! Each command lists the files it reads (the scene and everything the
//! scene names, a WIF draft, a photo, a mesh) and the files it is about to
//! write, and calls [`refuse_overwrite`] before writing anything. Two paths
//! are the same file when they name one file on disk, however they are
//! spelt: `..` components, symbolic links and hard links all compare equal
//! (existing files are compared by identity with the `same-file` crate:
//! device and inode on Unix, volume and file index on Windows). A path that
//! does not exist yet is compared by its canonical folder and file name, so
//! two outputs spelt differently that would land on one file are caught too.
//!
//! One file is both read and written, by design, and only through
//! [`refuse_overwrite_resuming`]: the state that `render --resume FILE`
//! continues. FILE may be the render's own output (`--resume OUT.exr -o
//! OUT.exr`, what a requeued scheduler task runs): it is the render's own
//! state, read whole before anything is written, checked to be a state of
//! the same render (scene identity, options, share), and replaced through a
//! temporary file and a rename only by a later state of that render (more
//! samples, or the finished image), so it is never lost or damaged. FILE
//! itself may not be the scene or a file the scene reads, and every output
//! is still refused when it is one of those; `merge` refuses an output that
//! is one of its parts.

use anyhow::{bail, Result};
use std::path::{Path, PathBuf};

/// A file and what it is to the command, for the error message
/// (`"the scene"`, `"--wif"`).
pub type Named<'a> = (&'a str, &'a Path);

/// The path with its folder made canonical (symbolic links and `..`
/// resolved); the path itself when its folder does not exist.
fn normalized(p: &Path) -> PathBuf {
    if let Ok(c) = std::fs::canonicalize(p) {
        return c;
    }
    match (p.parent(), p.file_name()) {
        (Some(dir), Some(name)) => {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            std::fs::canonicalize(dir)
                .map(|d| d.join(name))
                .unwrap_or_else(|_| p.to_path_buf())
        }
        _ => p.to_path_buf(),
    }
}

/// Whether `a` and `b` name the same file (see the module docs).
pub fn same_file(a: &Path, b: &Path) -> bool {
    if let Ok(same) = same_file::is_same_file(a, b) {
        return same;
    }
    normalized(a) == normalized(b)
}

/// Fails, naming both, when an output is the same file as an input or as
/// another output. Call it before anything is written.
pub fn refuse_overwrite(inputs: &[Named], outputs: &[Named]) -> Result<()> {
    for (i, &(what, out)) in outputs.iter().enumerate() {
        if let Some(&(in_what, input)) = inputs.iter().find(|(_, p)| same_file(out, p)) {
            bail!(
                "refusing to write {what} {}: it would overwrite {} ({in_what}); \
                 choose another path",
                out.display(),
                input.display()
            );
        }
        if let Some(&(other, p)) = outputs[..i].iter().find(|(_, p)| same_file(out, p)) {
            bail!(
                "{what} {} and {other} {} are the same file; give them different paths",
                out.display(),
                p.display()
            );
        }
    }
    Ok(())
}

/// [`refuse_overwrite`] for a command that continues the state `resumed`
/// (`render --resume FILE`): the one input an output may be (see the module
/// docs). `resumed` is refused when it is one of `inputs`, so no output
/// that is the resumed state can be anything else the command reads.
pub fn refuse_overwrite_resuming(
    inputs: &[Named],
    resumed: Option<Named>,
    outputs: &[Named],
) -> Result<()> {
    if let Some((what, state)) = resumed {
        if let Some(&(in_what, input)) = inputs.iter().find(|(_, p)| same_file(state, p)) {
            bail!(
                "refusing to resume {what} {}: it is {} ({in_what}), not the state of a render",
                state.display(),
                input.display()
            );
        }
    }
    refuse_overwrite(inputs, outputs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("fabricgen-outputs-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("sub")).unwrap();
        d
    }

    #[test]
    fn same_file_through_dotdot_links_and_new_names() {
        let d = tmp("same");
        let f = d.join("a.obj");
        std::fs::write(&f, "v 0 0 0\n").unwrap();
        assert!(same_file(&f, &d.join("sub/../a.obj")));
        assert!(!same_file(&f, &d.join("sub/a.obj")));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(&f, d.join("link.obj")).unwrap();
            assert!(same_file(&f, &d.join("link.obj")));
            std::os::unix::fs::symlink(d.join("sub"), d.join("sublink")).unwrap();
            assert!(same_file(
                &d.join("sub/new.png"),
                &d.join("sublink/new.png")
            ));
        }
        std::fs::hard_link(&f, d.join("hard.obj")).unwrap();
        assert!(same_file(&f, &d.join("hard.obj")));
        // outputs that do not exist yet
        assert!(same_file(&d.join("new.png"), &d.join("sub/../new.png")));
        assert!(!same_file(&d.join("new.png"), &d.join("new.exr")));
    }

    #[test]
    fn refuses_an_output_that_is_an_input_or_another_output() {
        let d = tmp("refuse");
        let scene = d.join("scene.xml");
        std::fs::write(&scene, "<scene/>").unwrap();
        let alias = d.join("sub/../scene.xml");
        let e = refuse_overwrite(&[("the scene", &scene)], &[("-o", &alias)]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("refusing to write -o") && msg.contains("(the scene)"),
            "{msg}"
        );
        let (a, b) = (d.join("x.png"), d.join("sub/../x.png"));
        let e = refuse_overwrite(&[], &[("--png", &a), ("--wif", &b)]).unwrap_err();
        assert!(e.to_string().contains("are the same file"), "{e}");
        refuse_overwrite(&[("the scene", &scene)], &[("-o", &d.join("out.exr"))]).unwrap();
        assert_eq!(std::fs::read(&scene).unwrap(), b"<scene/>");
    }

    #[test]
    fn the_resumed_state_may_be_an_output_and_nothing_else_may() {
        let d = tmp("resume");
        let scene = d.join("scene.xml");
        std::fs::write(&scene, "<scene/>").unwrap();
        let state = d.join("out.exr");
        std::fs::write(&state, "state").unwrap();
        let inputs = [("the scene", scene.as_path())];
        let resumed = Some(("--resume", state.as_path()));
        // continued in place, also spelt another way
        let alias = d.join("sub/../out.exr");
        refuse_overwrite_resuming(&inputs, resumed, &[("-o", &alias)]).unwrap();
        // refuse_overwrite alone knows no exception
        let e = refuse_overwrite(&[("--resume", &state)], &[("-o", &alias)]).unwrap_err();
        assert!(e.to_string().contains("refusing to write -o"), "{e}");
        // the scene stays protected while a state is resumed
        let e = refuse_overwrite_resuming(&inputs, resumed, &[("-o", &scene)]).unwrap_err();
        assert!(e.to_string().contains("(the scene)"), "{e}");
        // and cannot be passed off as the state
        let e = refuse_overwrite_resuming(
            &inputs,
            Some(("--resume", &d.join("sub/../scene.xml"))),
            &[("-o", &d.join("sub/../scene.xml"))],
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("refusing to resume --resume")
                && e.to_string().contains("(the scene)"),
            "{e}"
        );
        assert_eq!(std::fs::read(&scene).unwrap(), b"<scene/>");
        assert_eq!(std::fs::read(&state).unwrap(), b"state");
    }
}
