//! WIF drafts: a 145 KB file declaring 8192 × 8192, huge shaft and thread
//! numbers, a FIFO, and `draft --png` sizes.

use super::common::*;

/// A plain-weave WIF of `ends` × `picks` threads (2 shafts, liftplan).
fn wif(ends: usize, picks: usize) -> String {
    let mut s = String::from(
        "[WIF]\nVersion=1.1\nDate=April 20, 1997\nDeveloper=x\nSource Program=x\n\
         [CONTENTS]\nWEAVING=yes\nWARP=yes\nWEFT=yes\nTHREADING=yes\nLIFTPLAN=yes\n\
         [WEAVING]\nShafts=2\nTreadles=2\nRising Shed=yes\n",
    );
    s.push_str(&format!(
        "[WARP]\nThreads={ends}\n[WEFT]\nThreads={picks}\n[THREADING]\n"
    ));
    for e in 1..=ends {
        s.push_str(&format!("{e}={}\n", 1 + e % 2));
    }
    s.push_str("[LIFTPLAN]\n");
    for p in 1..=picks {
        s.push_str(&format!("{p}={}\n", 1 + p % 2));
    }
    s
}

#[test]
fn an_8192_squared_draft_is_refused() {
    let big = wif(8192, 8192);
    assert!(big.len() < 200_000);
    let dir = write_case("wif_big", &[("d.wif", big.as_bytes())]);
    let run = run_capped(&dir, &["draft", "d.wif"]);
    assert_clean_failure(
        "wif_big",
        &run,
        &["d.wif", "8192 ends x 8192 picks", "--limit draft-cells"],
    );
    // The same draft as a fabric material's draft in a scene.
    let s = scene(
        r#"<shape type="rectangle"><bsdf type="fabric"><string name="draft" value="d.wif"/></bsdf></shape>"#,
    );
    render_fails(
        "wif_big_scene",
        &[("s.xml", s.as_bytes()), ("d.wif", big.as_bytes())],
        &["s.xml:", "8192 ends x 8192 picks"],
    );
    // Raised, the draft is read (printing its report).
    let small = wif(300, 300);
    let dir = write_case("wif_raised", &[("d.wif", small.as_bytes())]);
    let run = run_capped(&dir, &["--limit", "draft-cells=10000", "draft", "d.wif"]);
    assert_clean_failure("wif_lowered", &run, &["300 ends x 300 picks"]);
    let run = run_capped(&dir, &["--limit", "draft-cells=100000", "draft", "d.wif"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
}

#[test]
fn malformed_wif_values_fail_cleanly() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "wif_shafts",
            wif(4, 4).replace("Shafts=2", "Shafts=4000000000"),
            "shafts",
        ),
        (
            "wif_threads",
            wif(4, 4).replace("Threads=4\n[WEFT]", "Threads=99999999999\n[WEFT]"),
            "threads",
        ),
        (
            "wif_key",
            wif(4, 4).replace("[LIFTPLAN]\n", "[LIFTPLAN]\n18446744073709551615=1\n"),
            "LIFTPLAN",
        ),
        ("wif_not_wif", "\u{0}\u{1}binary".into(), "WIF"),
    ];
    for (name, text, expect) in &cases {
        let dir = write_case(name, &[("d.wif", text.as_bytes())]);
        let run = run_capped(&dir, &["draft", "d.wif"]);
        assert_clean_failure(name, &run, &[expect]);
    }
    let dir = case_dir("wif_fifo");
    mkfifo(&dir.join("d.wif"));
    let run = run_capped(&dir, &["draft", "d.wif"]);
    assert_clean_failure("wif_fifo", &run, &["d.wif", "a FIFO"]);
}

#[test]
fn draft_png_sizes_are_bounded() {
    let dir = write_case("draft_png", &[]);
    // --scale 100000 on a 4 × 4 twill: 1.6e11 pixels asked.
    let run = run_capped(
        &dir,
        &[
            "draft",
            "twill 2/2 Z",
            "--png",
            "o.png",
            "--scale",
            "100000",
        ],
    );
    assert_clean_failure("draft_png_scale", &run, &["--png", "--limit draft-pixels"]);
    assert!(!dir.join("o.png").exists());
    let run = run_capped(
        &dir,
        &[
            "draft",
            "twill 2/2 Z",
            "--png",
            "o.png",
            "--scale",
            "18446744073709551615",
        ],
    );
    assert_clean_failure("draft_png_overflow", &run, &["--png"]);
    let run = run_capped(
        &dir,
        &["draft", "twill 2/2 Z", "--png", "o.png", "--scale", "4"],
    );
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(dir.join("o.png").is_file());
}
