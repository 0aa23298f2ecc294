//! Command-line numbers out of range: `--spp`, `--llm-timeout`, `--limit`.

use super::common::*;

#[test]
fn out_of_range_numbers_are_refused() {
    let s = scene("<shape type=\"sphere\"/>");
    let dir = write_case("opt_spp", &[("s.xml", s.as_bytes())]);
    for spp in ["4294967295", "16777217", "0", "-1"] {
        let arg = format!("--spp={spp}");
        let run = run_capped(&dir, &["render", "s.xml", &arg, "-q"]);
        assert_eq!(run.code, Some(2), "--spp {spp}: clap's usage error: {}", run.stderr);
        assert!(run.stderr.contains("--spp"), "{}", run.stderr);
    }
    assert!(!dir.join("s.exr").exists());
    let run = run_capped(&dir, &["render", "s.xml", "--spp", "16777216", "-q", "-o", "/nonexistent-dir/x.exr"]);
    assert!(!run.stderr.contains("--spp"), "2^24 is allowed: {}", run.stderr);
    let out = dir.join("g");
    let run = run_capped(
        &dir,
        &["generate", "plain cotton", "-o", out.to_str().unwrap(), "--llm", "http://127.0.0.1:9",
          "--model", "m", "--llm-timeout", "18446744073709551615"],
    );
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("--llm-timeout"), "{}", run.stderr);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    let run = run_capped(&dir, &["--limit", "film-pixels", "render", "s.xml"]);
    assert_clean_failure("limit_syntax", &run, &["--limit expects NAME=N"]);
}
