//! End-to-end test of `fabricgen similarity`: every family the collection
//! must serve (plain, twill, satin, sateen, basket, herringbone, point
//! twill, overshot, monk's belt) prints a similarity rather than `-`, the
//! families list counts them, and retrieval takes a real draft where the
//! rule (similarity at least 0.8) says it should.

use std::process::Command;

/// The row of the per-prompt table that starts with `prompt`.
fn row<'a>(text: &'a str, prompt: &str) -> Vec<&'a str> {
    let line = text
        .lines()
        .find(|l| l.starts_with(prompt))
        .unwrap_or_else(|| panic!("no row for {prompt}:\n{text}"));
    line[prompt.len()..].split_whitespace().collect()
}

#[test]
fn every_required_family_has_real_drafts_and_a_similarity() {
    let out = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .arg("similarity")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    // the families list: at least 2 real drafts each (satin and sateen
    // share the sateen-class files, counted once)
    for family in [
        "plain",
        "basket",
        "twill",
        "herringbone",
        "point twill",
        "sateen",
        "overshot",
        "monks belt",
    ] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(family) && l.split_whitespace().count() <= 3)
            .unwrap_or_else(|| panic!("{family} not in the families list:\n{text}"));
        let n: usize = line.split_whitespace().last().unwrap().parse().unwrap();
        assert!(n >= 2, "{family}: {n} real drafts");
    }
    // per prompt: refs, best (a number), and what retrieval took
    for (prompt, retrieved) in [
        ("white cotton poplin", Some("hw-12871")),
        ("grey wool hopsack", Some("hw-13160")),
        ("navy wool 2/2 twill", Some("hw-33166")),
        ("charcoal wool herringbone", Some("hw-33582")),
        ("cotton point twill", Some("hw-9348")),
        ("ivory silk satin", Some("hw-33268")),
        ("white cotton sateen", Some("hw-22019")),
        ("red and white monks belt", Some("hw-80489")),
        // the default overshot 4,2,4,2 is below 0.8 against every real one
        ("wool overshot coverlet", None),
    ] {
        // generated weave, family, refs, best, (name), mean, other-fam,
        // retrieved: refs is the first count followed by a similarity
        let cells = row(&text, prompt);
        let i = (0..cells.len() - 1)
            .find(|&i| cells[i].parse::<usize>().is_ok() && cells[i + 1].parse::<f64>().is_ok())
            .unwrap_or_else(|| panic!("{prompt}: no similarity in {cells:?}"));
        let refs: usize = cells[i].parse().unwrap();
        let best: f64 = cells[i + 1].parse().unwrap();
        assert!(
            refs >= 2 && best > 0.5 && best <= 1.0,
            "{prompt}: {cells:?}"
        );
        let mean: f64 = cells[i + 3].parse().unwrap();
        let other: f64 = cells[i + 4].parse().unwrap();
        assert!(mean <= best && other < mean, "{prompt}: {cells:?}");
        let took = cells.get(i + 5).copied();
        match retrieved {
            Some(name) => assert_eq!(took, Some(name), "{prompt}: {cells:?}"),
            None => assert_eq!(took, Some("-"), "{prompt}: {cells:?}"),
        }
    }
}
