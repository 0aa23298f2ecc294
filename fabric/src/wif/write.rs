//! Writing a [`Draft`] as WIF 1.1 (`docs/wif.md` section 4, "From a drawdown
//! back to a draft", and section 3 for the minimum sections).
//!
//! - Threading: each distinct column pattern gets its own shaft, numbered in
//!   order of first appearance; an all-down column is left unthreaded (`0`).
//! - Liftplan: per pick, the shafts whose column is up. Treadled version too:
//!   each distinct non-empty liftplan row gets a treadle with a direct tie-up,
//!   so treadle looms can weave it; a reader cross-checks both.
//! - Always written: `[WIF]` with Version 1.1, the spec's Date and Developers,
//!   `[CONTENTS]` listing every section, `Rising Shed=true`, `Treadles >= 1`,
//!   both `Threads`, `Range=0,255` and `Entries`.
//! - Colours: a palette of the distinct 8-bit sRGB colours (warp first, then
//!   weft); `[WARP] Color` is end 1's colour and `[WARP COLORS]` lists only
//!   the ends that differ from it. Colours are quantised to 8 bits here, so a
//!   draft read from WIF writes back exactly, while a constructor's colours
//!   come back rounded to the nearest 8-bit sRGB value. Thickness and spacing go out per thread in
//!   centimetres with shortest round-trip formatting, so reading the file back
//!   gives the same `f32` millimetres.
//! - Title: the draft's spec, if any.

use crate::color::linear_to_srgb8_3;
use crate::error::WifError;
use crate::Draft;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

fn join(v: &[usize]) -> String {
    if v.is_empty() {
        return "0".into();
    }
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// The draft as WIF 1.1 text (LF line ends).
pub fn write(d: &Draft) -> String {
    // threading from distinct columns
    let mut shaft_of: HashMap<Vec<bool>, usize> = HashMap::new();
    let mut reps: Vec<usize> = Vec::new(); // representative end per shaft
    let mut threading = Vec::with_capacity(d.width);
    for e in 0..d.width {
        let col = d.column(e);
        if col.iter().all(|&c| !c) {
            threading.push(0);
            continue;
        }
        let n = shaft_of.len() + 1;
        let s = *shaft_of.entry(col).or_insert_with(|| {
            reps.push(e);
            n
        });
        threading.push(s);
    }
    let shafts = reps.len().max(1);
    let lift: Vec<Vec<usize>> = (0..d.height)
        .map(|p| {
            (0..reps.len())
                .filter(|&s| d.cell(reps[s], p))
                .map(|s| s + 1)
                .collect()
        })
        .collect();
    let mut treadle_of: HashMap<&[usize], usize> = HashMap::new();
    let mut tieup: Vec<&[usize]> = Vec::new();
    let treadling: Vec<usize> = lift
        .iter()
        .map(|l| {
            if l.is_empty() {
                return 0;
            }
            *treadle_of.entry(l.as_slice()).or_insert_with(|| {
                tieup.push(l);
                tieup.len()
            })
        })
        .collect();
    let treadles = tieup.len().max(1);

    // palette
    let mut palette: Vec<[u8; 3]> = Vec::new();
    let index = |c: [f32; 3], palette: &mut Vec<[u8; 3]>| {
        let c = linear_to_srgb8_3(c);
        match palette.iter().position(|&q| q == c) {
            Some(i) => i + 1,
            None => {
                palette.push(c);
                palette.len()
            }
        }
    };
    let warp_idx: Option<Vec<usize>> = d
        .warp
        .colors
        .as_ref()
        .map(|v| v.iter().map(|&c| index(c, &mut palette)).collect());
    let weft_idx: Option<Vec<usize>> = d
        .weft
        .colors
        .as_ref()
        .map(|v| v.iter().map(|&c| index(c, &mut palette)).collect());
    let has_colors = !palette.is_empty();

    let mut s = String::with_capacity(64 * (d.width + d.height) + 1024);
    let section = |s: &mut String, name: &str| {
        let _ = write!(s, "\n[{name}]\n");
    };
    s.push_str("[WIF]\nVersion=1.1\nDate=April 20, 1997\nDevelopers=wif@mhsoft.com\nSource Program=FabricGen-rs\n");
    let _ = writeln!(s, "Source Version={}", env!("CARGO_PKG_VERSION"));

    let mut contents = vec![
        "TEXT",
        "WEAVING",
        "WARP",
        "WEFT",
        "THREADING",
        "LIFTPLAN",
        "TIEUP",
        "TREADLING",
    ];
    if has_colors {
        contents.extend(["COLOR PALETTE", "COLOR TABLE"]);
    }
    let extra = [
        ("WARP COLORS", warp_idx.is_some()),
        ("WEFT COLORS", weft_idx.is_some()),
        ("WARP THICKNESS", d.warp.thickness_mm.is_some()),
        ("WEFT THICKNESS", d.weft.thickness_mm.is_some()),
        ("WARP SPACING", d.warp.spacing_mm.is_some()),
        ("WEFT SPACING", d.weft.spacing_mm.is_some()),
    ];
    contents.extend(extra.iter().filter(|(_, b)| *b).map(|(n, _)| *n));
    section(&mut s, "CONTENTS");
    for c in &contents {
        let _ = writeln!(s, "{c}=true");
    }

    section(&mut s, "TEXT");
    let _ = writeln!(
        s,
        "Title={}",
        d.spec.as_deref().unwrap_or("FabricGen-rs draft")
    );

    section(&mut s, "WEAVING");
    let _ = writeln!(s, "Shafts={shafts}\nTreadles={treadles}\nRising Shed=true");

    for (name, n, idx, t) in [
        ("WARP", d.width, &warp_idx, &d.warp),
        ("WEFT", d.height, &weft_idx, &d.weft),
    ] {
        section(&mut s, name);
        let _ = writeln!(s, "Threads={n}");
        if let Some(i) = idx.as_ref().and_then(|v| v.first()) {
            let _ = writeln!(s, "Color={i}");
        }
        if t.thickness_mm.is_some() || t.spacing_mm.is_some() {
            s.push_str("Units=Centimeters\n");
        }
    }

    if has_colors {
        section(&mut s, "COLOR PALETTE");
        let _ = writeln!(s, "Entries={}\nRange=0,255", palette.len());
        section(&mut s, "COLOR TABLE");
        for (i, c) in palette.iter().enumerate() {
            let _ = writeln!(s, "{}={},{},{}", i + 1, c[0], c[1], c[2]);
        }
    }

    section(&mut s, "THREADING");
    for (e, &t) in threading.iter().enumerate() {
        let _ = writeln!(s, "{}={t}", e + 1);
    }
    section(&mut s, "LIFTPLAN");
    for (p, l) in lift.iter().enumerate() {
        let _ = writeln!(s, "{}={}", p + 1, join(l));
    }
    section(&mut s, "TIEUP");
    for (t, l) in tieup.iter().enumerate() {
        let _ = writeln!(s, "{}={}", t + 1, join(l));
    }
    section(&mut s, "TREADLING");
    for (p, &t) in treadling.iter().enumerate() {
        let _ = writeln!(s, "{}={t}", p + 1);
    }

    for (name, idx) in [("WARP COLORS", &warp_idx), ("WEFT COLORS", &weft_idx)] {
        if let Some(v) = idx {
            section(&mut s, name);
            for (i, c) in v.iter().enumerate().filter(|(_, c)| Some(*c) != v.first()) {
                let _ = writeln!(s, "{}={c}", i + 1);
            }
        }
    }
    for (name, v) in [
        ("WARP THICKNESS", &d.warp.thickness_mm),
        ("WEFT THICKNESS", &d.weft.thickness_mm),
        ("WARP SPACING", &d.warp.spacing_mm),
        ("WEFT SPACING", &d.weft.spacing_mm),
    ] {
        if let Some(v) = v {
            section(&mut s, name);
            for (i, &mm) in v.iter().enumerate() {
                let _ = writeln!(s, "{}={}", i + 1, mm as f64 / 10.0);
            }
        }
    }
    s
}

/// Writes the draft as a WIF file.
pub fn write_file(path: &Path, d: &Draft) -> Result<(), WifError> {
    std::fs::write(path, write(d)).map_err(|source| WifError::Io {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wif::read_str;

    /// Every library weave written and read back gives the same cells and
    /// colours to 8 bits (the spec is stored only as the title).
    #[test]
    fn library_weaves_round_trip() {
        for s in [
            "plain",
            "twill 3/1 S",
            "satin 8/3",
            "herringbone 2/2 period 8",
            "waffle 5",
            "huck",
            "houndstooth 4",
            "overshot 4,6,4,2",
            "goose-eye",
        ] {
            let d = Draft::parse_spec(s).unwrap();
            let text = write(&d);
            let w = read_str(&text).unwrap();
            assert!(w.warnings.is_empty(), "{s}: {:?}", w.warnings);
            assert_eq!(w.title.as_deref(), Some(s));
            let back = w.drawdown().unwrap();
            assert_eq!(back.cells, d.cells, "{s}");
            // WIF holds 8-bit sRGB: colours agree once quantised
            let q = |c: &Option<Vec<[f32; 3]>>| {
                c.as_ref()
                    .map(|v| v.iter().map(|&c| linear_to_srgb8_3(c)).collect::<Vec<_>>())
            };
            assert_eq!(q(&back.warp.colors), q(&d.warp.colors), "{s}");
            assert_eq!(q(&back.weft.colors), q(&d.weft.colors), "{s}");
            assert_eq!(back.spec, None);
        }
    }

    #[test]
    fn thickness_spacing_unthreaded_ends_and_empty_picks() {
        // end 2 never up (unthreaded), pick 1 all down (weft over all)
        let mut d = Draft::from_text("#..#\n....\n.#.#").unwrap();
        d.warp.thickness_mm = Some(vec![0.3, 0.25, 0.2, 1.0 / 3.0]);
        d.weft.spacing_mm = Some(vec![0.5, 0.45, 0.4]);
        let text = write(&d);
        assert!(text.contains("\n3=0\n"), "end 3 unthreaded:\n{text}");
        let w = read_str(&text).unwrap();
        assert_eq!(w.threading[2], Vec::<u32>::new());
        assert_eq!(w.liftplan.as_ref().unwrap()[1], Vec::<u32>::new());
        let back = w.drawdown().unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn minimum_sections_are_written() {
        let text = write(&Draft::parse_spec("plain").unwrap());
        for line in [
            "[WIF]",
            "Version=1.1",
            "Date=April 20, 1997",
            "Developers=wif@mhsoft.com",
            "Source Program=FabricGen-rs",
            "[CONTENTS]",
            "Rising Shed=true",
            "Treadles=2",
            "Shafts=2",
            "THREADING=true",
            "LIFTPLAN=true",
        ] {
            assert!(text.lines().any(|l| l == line), "missing {line:?}:\n{text}");
        }
    }
}
