//! The picture layout a WIF writer drew its draft in: which side end 1 is on
//! and whether pick 1 is at the top or the bottom, and the mirror it implies
//! for our internal convention.
//!
//! WIF 1.1 stores numbers only; end 1 and pick 1 have no fixed place in the
//! picture (`docs/wif.md` section 4, "Orientation"). Some writers record the
//! layout in a private section. The keys read, in any `[PRIVATE ...]`
//! section, case-insensitively:
//!
//! | key | values | meaning |
//! |---|---|---|
//! | `End Numbering` | `rtl` / `ltr` (also `right-to-left`, `left-to-right`, `right`, `left`) | end 1 is drawn at the right / at the left |
//! | `Tieup Corner` | `tr`, `tl`, `br`, `bl` | where the tie-up is drawn; the treadling starts beside it, so `t*` puts pick 1 at the top and `b*` at the bottom |
//!
//! Loomination writes `End Numbering=rtl` and `Tieup Corner=tr` in
//! `[PRIVATE LOOMINATION META]`: the North American layout (threading on
//! top, end 1 at the right, tie-up top right, pick 1 at the top).
//!
//! ## Defaults and the mirror
//! A missing key takes the North American value (end 1 at the right, pick 1
//! at the top), the layout most drafts are published in.
//!
//! Our internal picture ([`crate::Draft`]) has end 0 at the **left** and
//! pick 0 at the **bottom**. The North American layout is that picture turned
//! by 180°, which keeps the handedness of the cloth (a Z twill stays Z), so
//! it needs no change: end 0 is end 1, pick 0 is pick 1. The two layouts that
//! flip only one axis (`ltr` with pick 1 at the top, `rtl` with pick 1 at the
//! bottom) show the cloth mirrored; the reader then reverses the order of
//! the ends (threading and per-end yarn data), so the draft shows the face
//! the writer drew. Picks always keep weaving order. The rule in one line:
//! `mirrored = ends_from_right != picks_from_top`.
//!
//! ```text
//! [PRIVATE LOOMINATION META]
//! End Numbering=rtl
//! Tieup Corner=tr
//! ```

use super::lexer::Section;
use super::WifWarning;

/// The layout declared (or assumed) for a WIF file's picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// End 1 is drawn at the right (`End Numbering=rtl`).
    pub ends_from_right: bool,
    /// Pick 1 is drawn at the top (`Tieup Corner=t*`).
    pub picks_from_top: bool,
}

impl Default for Layout {
    /// The North American layout: end 1 at the right, pick 1 at the top.
    fn default() -> Self {
        Self {
            ends_from_right: true,
            picks_from_top: true,
        }
    }
}

impl Layout {
    /// Whether the declared picture is the mirror image of ours, so the
    /// reader reverses the ends (module docs).
    pub fn mirrored(&self) -> bool {
        self.ends_from_right != self.picks_from_top
    }

    /// Reads the layout keys from the private sections; an unknown value is
    /// warned (naming section, key and line) and the default kept.
    pub(crate) fn read(sections: &[Section<'_>], warnings: &mut Vec<WifWarning>) -> Self {
        let mut layout = Self::default();
        for sec in sections.iter().filter(|s| s.name.starts_with("PRIVATE")) {
            for e in &sec.entries {
                let Some((key, value)) = e.value.split_once('=') else {
                    continue;
                };
                let key = key.split_whitespace().collect::<Vec<_>>().join(" ");
                let value = value.trim().to_ascii_lowercase();
                match key.to_ascii_lowercase().as_str() {
                    "end numbering" => match value.as_str() {
                        "rtl" | "right-to-left" | "right to left" | "right" => {
                            layout.ends_from_right = true
                        }
                        "ltr" | "left-to-right" | "left to right" | "left" => {
                            layout.ends_from_right = false
                        }
                        _ => warnings.push(WifWarning::new(
                            &sec.name,
                            "end numbering",
                            e.line,
                            format!("expected rtl or ltr, found {value:?}; assuming rtl"),
                        )),
                    },
                    "tieup corner" => match value.as_str() {
                        "tr" | "tl" => layout.picks_from_top = true,
                        "br" | "bl" => layout.picks_from_top = false,
                        _ => warnings.push(WifWarning::new(
                            &sec.name,
                            "tieup corner",
                            e.line,
                            format!("expected tr, tl, br or bl, found {value:?}; assuming tr"),
                        )),
                    },
                    _ => {}
                }
            }
        }
        layout
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::weaves::{twill::twill, Direction};
    use crate::wif::read_str;

    /// A 1/3 straight draw on 4 shafts: end k on shaft k, treadle t lifts
    /// shaft t, pick p on treadle p, so end k is up on pick k only. Drawn
    /// North American (end 1 at the right, pick 1 at the top) the up cells run
    /// from top right to bottom left: a line rising to the right, a Z twill.
    /// Drawn with end 1 at the left and pick 1 at the top, the same numbers
    /// fall to the right: an S twill. End colours 1..4 are distinct.
    fn wif(threading: [u32; 4], meta: &str) -> String {
        let mut s = String::from(
            "[WIF]\nVersion=1.1\n[WEAVING]\nShafts=4\nTreadles=4\nRising Shed=true\n\
             [WARP]\nThreads=4\n[WEFT]\nThreads=4\n[COLOR PALETTE]\nEntries=4\nRange=0,255\n\
             [COLOR TABLE]\n1=255,0,0\n2=0,255,0\n3=0,0,255\n4=255,255,255\n\
             [WARP COLORS]\n1=1\n2=2\n3=3\n4=4\n[THREADING]\n",
        );
        for (k, t) in threading.iter().enumerate() {
            s += &format!("{}={t}\n", k + 1);
        }
        s += "[TIEUP]\n1=1\n2=2\n3=3\n4=4\n[TREADLING]\n1=1\n2=2\n3=3\n4=4\n";
        if !meta.is_empty() {
            s += &format!("[PRIVATE TEST META]\n{meta}\n");
        }
        s
    }

    fn draft(text: &str) -> crate::Draft {
        read_str(text).unwrap().drawdown().unwrap()
    }

    /// Whether `a` is `b` moved by some number of ends (the same cloth; the
    /// mirror of end order `1..n` is `n..1`, which starts on another end).
    fn same_twill(a: &crate::Draft, b: &crate::Draft) -> bool {
        (0..b.width).any(|k| {
            (0..a.height)
                .all(|p| (0..a.width).all(|e| a.cell(e, p) == b.cell((e + k) % b.width, p)))
        })
    }

    #[test]
    fn rtl_and_ltr_forms_are_mirror_images() {
        let straight = [1, 2, 3, 4];
        let american = draft(&wif(straight, "End Numbering=rtl\nTieup Corner=tr"));
        let ltr = draft(&wif(straight, "End Numbering=ltr\nTieup Corner=tr"));
        let z = twill(&[1, 3], Direction::Z).unwrap();
        let s = twill(&[1, 3], Direction::S).unwrap();
        assert_eq!(american.cells, z.cells, "{}", american.to_text());
        assert!(same_twill(&ltr, &s), "{}", ltr.to_text());
        assert!(!same_twill(&ltr, &z));
        // mirror identity, cell by cell and colour by colour
        for p in 0..4 {
            for e in 0..4 {
                assert_eq!(american.cell(e, p), ltr.cell(3 - e, p));
            }
        }
        let (a, l) = (
            american.warp.colors.as_ref().unwrap(),
            ltr.warp.colors.as_ref().unwrap(),
        );
        assert_eq!(a[0], [1.0, 0.0, 0.0]);
        assert_eq!(
            l[3],
            [1.0, 0.0, 0.0],
            "end 1 (red) in the last column: the file's picture turned by 180°"
        );
        // the ltr file that threads the ends in the other order draws the
        // same picture as the American one
        let reversed = draft(&wif([4, 3, 2, 1], "End Numbering=ltr\nTieup Corner=tr"));
        assert_eq!(reversed.cells, american.cells);
    }

    #[test]
    fn tieup_at_the_bottom_flips_the_pick_direction() {
        let straight = [1, 2, 3, 4];
        let s = twill(&[1, 3], Direction::S).unwrap();
        let z = twill(&[1, 3], Direction::Z).unwrap();
        // end 1 right, pick 1 bottom: mirrored -> S; end 1 left, pick 1
        // bottom: our own picture -> Z
        let d = draft(&wif(straight, "End Numbering=rtl\nTieup Corner=br"));
        assert!(same_twill(&d, &s), "{}", d.to_text());
        let d = draft(&wif(straight, "End Numbering=ltr\nTieup Corner=bl"));
        assert_eq!(d.cells, z.cells, "{}", d.to_text());
        // no keys: the North American default, not mirrored
        let w = read_str(&wif(straight, "")).unwrap();
        assert_eq!(w.layout, Layout::default());
        assert!(!w.layout.mirrored());
        assert_eq!(w.drawdown().unwrap().cells, z.cells);
    }

    #[test]
    fn unknown_values_warn_with_their_line() {
        let w = read_str(&wif([1, 2, 3, 4], "End Numbering=sideways")).unwrap();
        let warn = w
            .warnings
            .iter()
            .find(|x| x.key == "end numbering")
            .expect("a warning");
        assert_eq!(warn.section, "PRIVATE TEST META");
        assert!(warn.line > 0 && warn.message.contains("sideways"), "{warn}");
        assert!(!w.layout.mirrored());
    }

    #[test]
    fn loomination_files_are_north_american() {
        let dir = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/data/wif-collection/loomination"
        );
        let mut n = 0;
        for f in std::fs::read_dir(dir).unwrap() {
            let path = f.unwrap().path();
            if path.extension().is_some_and(|x| x == "wif") {
                let w = crate::wif::read_file(&path).unwrap();
                assert_eq!(w.layout, Layout::default(), "{}", path.display());
                n += 1;
            }
        }
        assert!(n >= 80, "{n} files");
    }
}
