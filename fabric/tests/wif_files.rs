//! End-to-end tests on every real WIF file in `fabric/data/wif`
//! (`fabric/data/wif/SOURCES.md` lists them, their licences and the facts
//! checked here).

use fabric::wif::{self, Wif};
use fabric::{Draft, WifError};
use std::path::PathBuf;

fn data_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/data/wif"))
}

fn all_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(data_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "wif"))
        .collect();
    v.sort();
    assert!(
        v.len() >= 43,
        "expected the 43 files of fabric/data/wif, found {}",
        v.len()
    );
    v
}

fn read(name: &str) -> Wif {
    wif::read_file(&data_dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn draft(name: &str) -> Draft {
    read(name)
        .drawdown()
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The files with no weaving order: they load, the drawdown fails, naming
/// the section at fault.
const NO_DRAWDOWN: [(&str, &str, &str); 3] = [
    // SOURCES.md says CONTENTS promises a LIFTPLAN; the file actually says
    // LIFTPLAN=false, so it is a threading-only file: no weaving order
    ("bad-missing-liftplan_rowen.wif", "THREADING", ""),
    ("bad-missing-tieup_rowen.wif", "TREADLING", "TIEUP"),
    ("bad-missing-treadling_rowen.wif", "TIEUP", "TREADLING"),
];

#[test]
fn every_file_loads_and_only_the_broken_ones_lack_a_drawdown() {
    for path in all_files() {
        let name = path.file_name().unwrap().to_str().unwrap();
        let w = wif::read_file(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        match NO_DRAWDOWN.iter().find(|(n, ..)| *n == name) {
            Some((_, section, missing)) => match w.drawdown() {
                Err(WifError::NoWeavingOrder { line }) => {
                    assert_eq!((*section, *missing), ("THREADING", ""), "{name}");
                    assert_eq!(line, 29, "{name}: the error names the threading's line");
                }
                Err(WifError::MissingSection {
                    section: s,
                    missing: m,
                    line,
                }) => {
                    assert_eq!((s.as_str(), m.as_str()), (*section, *missing), "{name}");
                    assert!(line > 0, "{name}: the error names a line");
                }
                other => panic!("{name}: expected a missing-section error, got {other:?}"),
            },
            None => {
                let d = w.drawdown().unwrap_or_else(|e| panic!("{name}: {e}"));
                assert_eq!((d.width, d.height), (w.ends, w.picks), "{name}");
            }
        }
        let broken = NO_DRAWDOWN.iter().any(|(n, ..)| *n == name);
        if (name.starts_with("bad-") || name.starts_with("warn-")) && !broken {
            assert!(!w.warnings.is_empty(), "{name}: a bad file warns");
        }
    }
}

#[test]
fn read_write_read_is_the_identity() {
    for path in all_files() {
        let name = path.file_name().unwrap().to_str().unwrap();
        let Ok(d1) = wif::read_file(&path).unwrap().drawdown() else {
            continue;
        };
        let text = wif::write(&d1);
        let w2 = wif::read_str(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        assert!(
            w2.warnings.is_empty(),
            "{name}: our own file warns: {:?}",
            w2.warnings
        );
        let d2 = w2.drawdown().unwrap();
        assert_eq!(d1, d2, "{name}");
        // and once more: the written text is stable
        assert_eq!(wif::write(&d2), text, "{name}");
    }
}

fn rows(d: &Draft) -> Vec<String> {
    (0..d.height)
        .map(|p| {
            d.row(p)
                .iter()
                .map(|&c| if c { '1' } else { '0' })
                .collect()
        })
        .collect()
}

#[test]
fn the_documented_six_by_four_drawdown() {
    let want = ["1011", "0101", "1011", "0111", "1110", "1101"];
    for name in [
        "fw-two-color-liftplan_rowen.wif",
        "fw-two-color-multi-treadle_rowen.wif",
        "fw-two-color-liftplan-b_rowen.wif",
        "tempoweave-two-color-multi-treadle-private_rowen.wif",
    ] {
        assert_eq!(rows(&draft(name)), want, "{name}");
    }
    let d = draft("fw-two-color-liftplan_rowen.wif");
    let white = fabric::color::srgb8_to_linear3([255, 255, 255]);
    let red = fabric::color::srgb8_to_linear3([255, 0, 0]);
    assert_eq!(d.warp.colors.as_deref(), Some(&[white; 4][..]));
    assert_eq!(d.weft.colors.as_deref(), Some(&[red; 6][..]));
    // Spacing=0.212 cm
    assert!((d.warp.spacing_mm.as_ref().unwrap()[0] - 2.12).abs() < 1e-6);
}

#[test]
fn sinking_shed_files_are_complements() {
    for (rising, sinking) in [
        (
            "fw-two-color-liftplan_rowen.wif",
            "fw-two-color-liftplan-sinking-shed_rowen.wif",
        ),
        (
            "fw-two-color-single-treadle_rowen.wif",
            "fw-two-color-single-treadle-sinking-shed_rowen.wif",
        ),
    ] {
        assert!(!read(sinking).rising_shed);
        let (a, b) = (draft(rising), draft(sinking));
        assert_eq!(b.cells, a.complement().cells, "{sinking}");
    }
}

#[test]
fn weaveit_641_forms() {
    let lift = draft("weaveit-17-shaft-liftplan-641_rowen.wif");
    let single = draft("weaveit-17-shaft-single-treadle-641_rowen.wif");
    let multi = draft("weaveit-17-shaft-multi-treadle-641_rowen.wif");
    assert_eq!((lift.width, lift.height), (641, 641));
    assert_eq!(lift.cells, single.cells);
    assert_ne!(lift.cells, multi.cells);
}

/// An independent, naive drawdown from the raw sections: sets as vectors,
/// `contains` for membership, no bit masks, no row cache.
fn naive(w: &Wif, use_liftplan: bool) -> Vec<bool> {
    let mut cells = Vec::new();
    for p in 0..w.picks {
        let lifted: Vec<u32> = if use_liftplan {
            w.liftplan.as_ref().unwrap()[p].clone()
        } else {
            let tie = w.tieup.as_ref().unwrap();
            w.treadling.as_ref().unwrap()[p]
                .iter()
                .flat_map(|&t| tie[t as usize - 1].clone())
                .collect()
        };
        for e in 0..w.ends {
            let up = w.threading[e].iter().any(|s| {
                let listed = lifted.contains(s);
                if w.rising_shed {
                    listed
                } else {
                    !listed
                }
            });
            cells.push(up);
        }
    }
    cells
}

#[test]
fn drawdowns_match_an_independent_computation() {
    let mut checked = 0;
    for path in all_files() {
        let name = path.file_name().unwrap().to_str().unwrap();
        let w = wif::read_file(&path).unwrap();
        let Ok(d) = w.drawdown() else { continue };
        if w.liftplan.is_some() {
            assert_eq!(d.cells, naive(&w, true), "{name} (liftplan)");
            checked += 1;
        }
        if w.treadling.is_some() && w.tieup.is_some() {
            if w.liftplan.is_none() {
                assert_eq!(d.cells, naive(&w, false), "{name} (treadling)");
            }
            checked += 1;
        }
    }
    assert!(checked >= 35, "checked {checked}");
    // both sources in one file: our own export writes liftplan and treadling
    let d = draft("hwn-8452_thunderloom.wif");
    let w = wif::read_str(&wif::write(&d)).unwrap();
    assert_eq!(naive(&w, true), naive(&w, false));
    assert_eq!(naive(&w, true), d.cells);
}

#[test]
fn colour_edge_cases() {
    // Range=20,1200 rescales to the same 8-bit colours as the 0..255 twin
    let a = draft("fw-many-color-multi-treadle-zeros-range20-1200_rowen.wif");
    let b = draft("fw-many-color-multi-treadle-zeros_rowen.wif");
    assert_eq!(a.cells, b.cells);
    let to8 = |d: &Draft| {
        d.warp
            .colors
            .as_ref()
            .unwrap()
            .iter()
            .map(|&c| fabric::color::linear_to_srgb8_3(c))
            .collect::<Vec<_>>()
    };
    let (ca, cb) = (to8(&a), to8(&b));
    for (x, y) in ca.iter().zip(&cb) {
        for k in 0..3 {
            assert!(x[k].abs_diff(y[k]) <= 1, "{x:?} vs {y:?}");
        }
    }
    for name in [
        "warn-default-warp-color-too-big_rowen.wif",
        "warn-default-weft-color-too-small_rowen.wif",
        "bad-warp-color-too-big_rowen.wif",
        "bad-missing-color-table-warp_rowen.wif",
    ] {
        let w = read(name);
        assert!(
            w.warnings.iter().any(|x| x.message.contains("colour")),
            "{name}: {:?}",
            w.warnings
        );
    }
    let w = read("bad-too-many-treadles-in-treadling_rowen.wif");
    assert!(
        w.warnings.iter().any(|x| x.section == "TREADLING"),
        "{:?}",
        w.warnings
    );
    assert!(w.drawdown().is_ok());
}
