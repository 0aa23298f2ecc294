//! Every command in `README.md` runs as written, so the README cannot drift
//! from the program.
//!
//! Commands are the lines of the README's `sh` blocks (`&&` separates two)
//! and its inline code spans that start with a program (`fabricgen`,
//! `cargo`, `python3`, `.venv/bin/...`, optionally after `NAME=value`
//! assignments). Placeholders (`SCENE.xml`, `<name>`) live only in the
//! `text` synopsis block, which is not run.
//!
//! - `fabricgen ARGS` and `cargo run --release -- ARGS` run the built
//!   program with ARGS, in the README's order, in a scratch directory that
//!   holds a copy of the repository's `scenes/` and an empty `docs/` (so
//!   every relative path means what it means in a checkout, and nothing in
//!   the checkout is written). Only options that keep the work small are
//!   appended (the program takes an option's last value): `--spp 1 -D
//!   res=16` for `render`, `--albedo-size 32` (and `--spp 1 --res 16` with
//!   `--render`) for `generate`, `--size 16` for `maps`. Each must succeed.
//! - Other `cargo` commands (tests, benches, examples, `install --path`) are checked, not run
//!   (CI runs the test command itself): every package, test, bench and
//!   example target they name exists, a test-name filter matches a test
//!   function of that package, and files named in `NAME=value` exist.
//! - Python commands are checked the same way: the virtual environment
//!   commands are the README's set-up of Mitsuba, and a script run with
//!   `.venv/bin/python` exists.
//!
//! Any other command fails the test, so a new kind of command needs a rule
//! here.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The README's commands, each as shell words, in order.
fn readme_commands() -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let mut lines: Vec<String> = Vec::new();
    let mut prose = String::new();
    let mut fence: Option<String> = None;
    let flush = |prose: &mut String, lines: &mut Vec<String>| {
        // inline code spans, across line breaks
        let joined = prose.replace('\n', " ");
        for (i, span) in joined.split('`').enumerate() {
            if i % 2 == 1 {
                lines.push(span.to_string());
            }
        }
        prose.clear();
    };
    for line in text.lines() {
        let trimmed = line.trim_start();
        if let Some(info) = trimmed.strip_prefix("```") {
            match fence {
                None => {
                    flush(&mut prose, &mut lines);
                    fence = Some(info.trim().to_string());
                }
                Some(_) => fence = None,
            }
            continue;
        }
        match fence.as_deref() {
            Some("sh") => lines.push(line.to_string()),
            Some(_) => {}
            None => {
                prose.push_str(line);
                prose.push('\n');
            }
        }
    }
    flush(&mut prose, &mut lines);
    let mut commands = Vec::new();
    for line in lines {
        let Some(words) = shlex::split(&line) else {
            continue;
        };
        // drop a trailing comment, split at `&&`
        let words: Vec<String> = words
            .into_iter()
            .take_while(|w| !w.starts_with('#'))
            .collect();
        for cmd in words.split(|w| w == "&&") {
            let program = cmd.iter().find(|w| !is_assignment(w));
            // a program and at least one argument (a lone `fabricgen` names it)
            let is_command = cmd.len() >= 2
                && program.is_some_and(|p| {
                    ["fabricgen", "cargo", "python3"].contains(&p.as_str())
                        || p.starts_with(".venv/bin/")
                });
            if is_command {
                commands.push(cmd.to_vec());
            }
        }
    }
    commands
}

fn is_assignment(w: &str) -> bool {
    w.split_once('=').is_some_and(|(k, _)| {
        !k.is_empty()
            && k.chars()
                .all(|c| c.is_ascii_uppercase() || c == '_' || c.is_ascii_digit())
    })
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let t = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_dir(&p, &t);
        } else {
            std::fs::copy(&p, &t).unwrap();
        }
    }
}

/// The options appended to `fabricgen ARGS` to keep the work small.
fn small_options(args: &[String]) -> Vec<&'static str> {
    match args.first().map(String::as_str) {
        Some("render") => vec!["--spp", "1", "-D", "res=16"],
        Some("generate") if args.iter().any(|a| a == "--render") => {
            vec!["--albedo-size", "32", "--spp", "1", "--res", "16"]
        }
        Some("generate") => vec!["--albedo-size", "32"],
        Some("maps") => vec!["--size", "16"],
        _ => vec![],
    }
}

/// The folder of workspace package `name`.
fn package_dir(name: &str) -> Option<PathBuf> {
    match name {
        "fabricgen" => Some(root().to_path_buf()),
        "renderer" | "fabric" => Some(root().join(name)),
        "fabric-generate" => Some(root().join("fabric/generate")),
        _ => None,
    }
}

/// Whether some `fn` whose name contains `filter` is in a `.rs` file under `dir`.
fn has_test_fn(dir: &Path, filter: &str) -> bool {
    std::fs::read_dir(dir).unwrap().any(|e| {
        let p = e.unwrap().path();
        if p.is_dir() {
            has_test_fn(&p, filter)
        } else if p.extension().is_some_and(|x| x == "rs") {
            std::fs::read_to_string(&p).unwrap().lines().any(|l| {
                l.trim_start()
                    .strip_prefix("fn ")
                    .is_some_and(|rest| rest.split('(').next().unwrap_or("").contains(filter))
            })
        } else {
            false
        }
    })
}

/// Checks a `cargo` command other than `cargo run --release -- ...`.
fn check_cargo(words: &[String]) -> Result<(), String> {
    let sub = words.get(1).map(String::as_str).unwrap_or("");
    if sub == "install" {
        return match &words[2..] {
            [flag, path] if flag == "--path" && root().join(path).join("Cargo.toml").is_file() => {
                Ok(())
            }
            other => Err(format!(
                "cargo install {other:?}: expected --path to this package"
            )),
        };
    }
    if !["test", "bench", "run"].contains(&sub) {
        return Err(format!("cargo {sub}: no rule for this cargo command"));
    }
    let mut package = "fabricgen".to_string();
    let mut targets: Vec<(&str, String)> = Vec::new();
    let mut filters: Vec<String> = Vec::new();
    let mut it = words[2..].iter();
    while let Some(w) = it.next() {
        match w.as_str() {
            "--" => break,
            "--release" | "--workspace" => {}
            "-p" | "--package" => package = it.next().cloned().unwrap_or_default(),
            "--test" | "--bench" | "--example" => {
                targets.push((w.as_str(), it.next().cloned().unwrap_or_default()))
            }
            other if other.starts_with('-') => return Err(format!("unknown option {other}")),
            other => filters.push(other.to_string()),
        }
    }
    let dir = package_dir(&package).ok_or(format!("no workspace package {package}"))?;
    for (kind, name) in &targets {
        let sub = match *kind {
            "--test" => "tests",
            "--bench" => "benches",
            _ => "examples",
        };
        let file = dir.join(sub).join(format!("{name}.rs"));
        if !file.is_file() {
            return Err(format!("{kind} {name}: no {}", file.display()));
        }
    }
    if sub == "run" && targets.is_empty() {
        return Err("cargo run without `-- ARGS` or --example".into());
    }
    for f in &filters {
        if sub != "test" || !has_test_fn(&dir, f) {
            return Err(format!("`{f}` matches no test function of {package}"));
        }
    }
    Ok(())
}

/// Checks a Python command: the README's Mitsuba set-up, or a script that exists.
fn check_python(words: &[String]) -> Result<(), String> {
    match words
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["python3", "-m", "venv", ".venv"] => Ok(()),
        [".venv/bin/pip", "install", pkg] if pkg.starts_with("mitsuba==") => Ok(()),
        [".venv/bin/python", script, ..] if root().join(script).is_file() => Ok(()),
        other => Err(format!("no rule for the Python command {other:?}")),
    }
}

#[test]
fn every_readme_command_runs_as_written() {
    let commands = readme_commands();
    let scratch = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("readme_commands");
    let _ = std::fs::remove_dir_all(&scratch);
    copy_dir(&root().join("scenes"), &scratch.join("scenes"));
    std::fs::create_dir_all(scratch.join("docs/generated")).unwrap();

    let (mut ran, mut checked) = (0, 0);
    let mut failures = Vec::new();
    for words in &commands {
        let line = words.join(" ");
        let assignments: Vec<&String> = words.iter().take_while(|w| is_assignment(w)).collect();
        let words = &words[assignments.len()..];
        for a in &assignments {
            let value = a.split_once('=').unwrap().1;
            if value.contains('/') && !root().join(value).exists() {
                failures.push(format!("{line}: {value} does not exist"));
            }
        }
        let fabricgen_args: Option<Vec<String>> = match words[0].as_str() {
            "fabricgen" => Some(words[1..].to_vec()),
            "cargo"
                if words.starts_with(&[
                    "cargo".into(),
                    "run".into(),
                    "--release".into(),
                    "--".into(),
                ]) =>
            {
                Some(words[4..].to_vec())
            }
            _ => None,
        };
        let result = match fabricgen_args {
            Some(args) => {
                let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
                    .current_dir(&scratch)
                    .args(&args)
                    .args(small_options(&args))
                    .output()
                    .expect("run fabricgen");
                ran += 1;
                if o.status.success() {
                    Ok(())
                } else {
                    Err(String::from_utf8_lossy(&o.stderr).into_owned())
                }
            }
            None => {
                checked += 1;
                if words[0] == "cargo" {
                    check_cargo(words)
                } else {
                    check_python(words)
                }
            }
        };
        eprintln!("{}: {line}", if result.is_ok() { "ok" } else { "FAILED" });
        if let Err(e) = result {
            failures.push(format!("{line}\n  {e}"));
        }
    }
    assert!(
        failures.is_empty(),
        "README commands that fail:\n{}",
        failures.join("\n")
    );
    // the set-up commands, the usage examples, the stills, the gallery
    assert!(
        ran >= 15 && checked >= 8,
        "ran {ran}, checked {checked}: {commands:?}"
    );
    assert!(scratch.join("out/denim/closeup.png").is_file());
}

/// The gallery table's `(name, prompt)` pairs: `![](docs/generated/NAME.png) "PROMPT"`.
fn gallery() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let mut out = Vec::new();
    for cell in text.split("![](docs/generated/").skip(1) {
        let (name, rest) = cell
            .split_once(".png) \"")
            .expect("a prompt after the image");
        let prompt = rest.split('"').next().unwrap();
        out.push((name.to_string(), prompt.to_string()));
    }
    out
}

#[test]
fn gallery_scenes_are_what_generate_writes() {
    let g = gallery();
    assert_eq!(g.len(), 9, "{g:?}");
    let scratch = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("readme_gallery");
    let _ = std::fs::remove_dir_all(&scratch);
    let generated = scratch.join("scenes/generated");
    std::fs::create_dir_all(&generated).unwrap();
    let committed = root().join("scenes/generated");
    std::fs::copy(
        committed.join("cloth_draped.obj"),
        generated.join("cloth_draped.obj"),
    )
    .unwrap();
    for (name, prompt) in &g {
        // the README's gallery command, with this row's prompt and name
        let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
            .current_dir(&scratch)
            .args([
                "generate",
                prompt,
                "-o",
                &format!("scenes/generated/{name}"),
            ])
            .args([
                "--albedo-size",
                "256",
                "--mesh",
                "scenes/generated/cloth_draped.obj",
            ])
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        for f in ["draft.wif", "params.json", "albedo.png", "scene.xml"] {
            let (a, b) = (generated.join(name).join(f), committed.join(name).join(f));
            assert!(
                std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap(),
                "{} is not what `generate \"{prompt}\"` writes now",
                b.display()
            );
        }
    }
}

#[test]
fn the_checker_rejects_what_does_not_exist() {
    let w = |s: &str| shlex::split(s).unwrap();
    assert!(check_cargo(&w(
        "cargo test --release -p fabric-generate --test prompt_suite"
    ))
    .is_ok());
    assert!(check_cargo(&w("cargo test --release -p fabric --test prompt_suite")).is_err());
    assert!(check_cargo(&w("cargo test --release -p fabric --test no_such_test")).is_err());
    assert!(check_cargo(&w("cargo bench -p nopkg --bench fabric")).is_err());
    assert!(check_cargo(&w("cargo test --release -p renderer no_such_test_name_xyz")).is_err());
    assert!(check_cargo(&w("cargo run --release --example drape")).is_ok());
    assert!(check_cargo(&w("cargo build --release")).is_err());
    assert!(check_cargo(&w("cargo install --path .")).is_ok());
    assert!(check_cargo(&w("cargo install --path nowhere")).is_err());
    assert!(check_python(&w(".venv/bin/python reference/no_such.py")).is_err());
    assert!(is_assignment("BENCH_SCENE=x") && !is_assignment("res=16"));
    // a README command that fails is reported: a misspelt preset
    let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(["maps", "cotton_denim", "--size", "16", "-o"])
        .arg(PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("readme_commands_bad"))
        .output()
        .unwrap();
    assert!(!o.status.success());
}
