//! End-to-end test of `fabricgen draft`: text output, rules report, PNG and
//! WIF outputs, and the error exit code.

use std::path::PathBuf;
use std::process::Command;

fn fabricgen() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
}

#[test]
fn draft_prints_writes_and_reads_back() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_draft");
    std::fs::create_dir_all(&dir).unwrap();
    let (png, wif) = (dir.join("twill.png"), dir.join("twill.wif"));
    let out = fabricgen()
        .args(["draft", "twill 2/2 Z", "--png"])
        .arg(&png)
        .arg("--wif")
        .arg(&wif)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    // last pick first: the Z diagonal rises to the right
    assert!(text.contains("#..#\n..##\n.##.\n##..\n"), "{text}");
    assert!(text.contains("rules: ok"), "{text}");
    assert!(text.contains("longest warp float: 2"), "{text}");
    let img = image::open(&png).unwrap();
    assert_eq!((img.width(), img.height()), (32, 32));

    // the written WIF reads back to the same cells
    let out = fabricgen().arg("draft").arg(&wif).output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8(out.stdout)
        .unwrap()
        .contains("#..#\n..##\n.##.\n##..\n"));
}

#[test]
fn bad_spec_fails_with_exit_code_1() {
    let out = fabricgen().args(["draft", "satin 8/2"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("error: weave spec \"satin 8/2\": move 2 shares the factor 2"),
        "{err}"
    );
}
