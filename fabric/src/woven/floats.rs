//! Draft → visible yarn segment: the float containing each cell
//! (`docs/woven-model.md` section 2.1 face, 2.2 back).
//!
//! - **Face:** the visible system at cell `(p, e)` is the warp if `M[p][e] = 1`,
//!   else the weft. A warp float extends cyclically down and up the column while
//!   `M = 1` to `p0 ≤ p ≤ p1`; its length is `L = p1 − p0 + 1` and its centre
//!   `Y_c = floor(Y) − p + (p0 + p1 + 1)/2`. Weft floats: the same along the row
//!   over `M = 0`.
//! - **Back:** the same search on the complement `1 − M` in the same coordinates.
//! - Each cell stores `a0 = p − (p0 + p1 + 1)/2` (warp; `e − …` for a weft) so
//!   the along-yarn coordinate is `a = a0 + frac(Y)` (resp. `frac(X)`), `a ∈ [−L/2, L/2]`.
//! - A yarn that never interlaces (a constant row or column) is rejected: the
//!   search is capped at one repeat.
//!
//! The table is built once per draft; the lookup is O(1).

use super::{System, WovenError};
use crate::Draft;

/// Which side of the cloth a table describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The face: warp where `M = 1`.
    Face,
    /// The back: the complement.
    Back,
}

/// The float that covers one cell on one side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloatCell {
    /// Warp or weft.
    pub system: System,
    /// End index (warp) or pick index (weft) within the repeat.
    pub yarn: u32,
    /// Float length `L` in cells.
    pub len: u32,
    /// Cell position minus float centre along the yarn: `a = a0 + frac`.
    pub a0: f32,
    /// The yarn never interlaces here (only from [`FloatTable::build_lenient`]):
    /// `len` is the repeat length and the model treats the yarn as straight.
    pub endless: bool,
}

impl FloatCell {
    /// Float centre relative to the lower-left corner of the cell, `(X_c, Y_c) − (floor X, floor Y)`.
    pub fn centre_in_cell(&self) -> (f32, f32) {
        match self.system {
            System::Warp => (0.5, -self.a0),
            System::Weft => (-self.a0, 0.5),
        }
    }
}

/// The float of every cell of one side, `cells[p * width + e]`.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatTable {
    /// Number of ends E.
    pub width: usize,
    /// Number of picks P.
    pub height: usize,
    /// Row-major cells.
    pub cells: Vec<FloatCell>,
}

impl FloatTable {
    /// Runs the float search of section 2.1 on `draft` (or its complement for
    /// the back); a yarn that never interlaces is an error.
    pub fn build(draft: &Draft, side: Side) -> Result<Self, WovenError> {
        Self::search(draft, side, false)
    }

    /// The same, but a yarn that never interlaces becomes one straight float
    /// the length of the repeat (`endless = true`, spec section 2.1: "treat it
    /// as a straight yarn: u ≡ 0"). Needed for Irawan tiles whose rows are
    /// half-picks (cotton denim, silk charmeuse).
    pub fn build_lenient(draft: &Draft, side: Side) -> Result<Self, WovenError> {
        Self::search(draft, side, true)
    }

    fn search(draft: &Draft, side: Side, lenient: bool) -> Result<Self, WovenError> {
        let (w, h) = (draft.width, draft.height);
        if w == 0 || h == 0 {
            return Err(WovenError::EmptyDraft);
        }
        if draft.cells.len() != w * h {
            return Err(WovenError::MalformedDraft {
                width: w,
                height: h,
                cells: draft.cells.len(),
            });
        }
        let flip = side == Side::Back;
        let warp_at = |e: i64, p: i64| draft.warp_up(e, p) != flip;
        let side_name = if flip { "back" } else { "face" };
        let mut cells = Vec::with_capacity(w * h);
        for p in 0..h as i64 {
            for e in 0..w as i64 {
                let cell = if warp_at(e, p) {
                    let n = h as i64;
                    let (mut p0, mut p1) = (p, p);
                    while p1 - p0 + 1 < n && warp_at(e, p0 - 1) {
                        p0 -= 1;
                    }
                    while p1 - p0 + 1 < n && warp_at(e, p1 + 1) {
                        p1 += 1;
                    }
                    let endless = p1 - p0 + 1 >= n;
                    if endless && !lenient {
                        return Err(WovenError::EndlessFloat {
                            system: System::Warp,
                            index: e as usize,
                            side: side_name,
                        });
                    }
                    if endless {
                        (p0, p1) = (0, n - 1);
                    }
                    FloatCell {
                        system: System::Warp,
                        yarn: e as u32,
                        len: (p1 - p0 + 1) as u32,
                        a0: p as f32 - (p0 + p1 + 1) as f32 * 0.5,
                        endless,
                    }
                } else {
                    let n = w as i64;
                    let (mut e0, mut e1) = (e, e);
                    while e1 - e0 + 1 < n && !warp_at(e0 - 1, p) {
                        e0 -= 1;
                    }
                    while e1 - e0 + 1 < n && !warp_at(e1 + 1, p) {
                        e1 += 1;
                    }
                    let endless = e1 - e0 + 1 >= n;
                    if endless && !lenient {
                        return Err(WovenError::EndlessFloat {
                            system: System::Weft,
                            index: p as usize,
                            side: side_name,
                        });
                    }
                    if endless {
                        (e0, e1) = (0, n - 1);
                    }
                    FloatCell {
                        system: System::Weft,
                        yarn: p as u32,
                        len: (e1 - e0 + 1) as u32,
                        a0: e as f32 - (e0 + e1 + 1) as f32 * 0.5,
                        endless,
                    }
                };
                cells.push(cell);
            }
        }
        Ok(Self {
            width: w,
            height: h,
            cells,
        })
    }

    /// The float at cell `(e, p)`, indices wrapping.
    #[inline(always)]
    pub fn get(&self, e: i64, p: i64) -> &FloatCell {
        let e = e.rem_euclid(self.width as i64) as usize;
        let p = p.rem_euclid(self.height as i64) as usize;
        &self.cells[p * self.width + e]
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Rows given top pick first, as drafts are drawn (pick 0 at the bottom).
    pub(crate) fn draft_top_first(rows: &[&str]) -> Draft {
        let rows: Vec<Vec<bool>> = rows
            .iter()
            .rev()
            .map(|r| {
                r.chars()
                    .filter(|c| !c.is_whitespace())
                    .map(|c| c == '1')
                    .collect()
            })
            .collect();
        Draft::from_rows(&rows).expect("test draft")
    }

    #[test]
    fn plain_weave_floats_are_one_cell() {
        let d = draft_top_first(&["10", "01"]);
        for side in [Side::Face, Side::Back] {
            let t = FloatTable::build(&d, side).unwrap();
            assert!(t.cells.iter().all(|c| c.len == 1 && c.a0 == -0.5));
        }
    }

    #[test]
    fn twill_floats_are_two_cells() {
        let d = draft_top_first(&["1001", "0011", "0110", "1100"]);
        let t = FloatTable::build(&d, Side::Face).unwrap();
        assert!(t.cells.iter().all(|c| c.len == 2), "{:?}", t.cells);
        let b = FloatTable::build(&d, Side::Back).unwrap();
        assert!(b.cells.iter().all(|c| c.len == 2));
    }

    #[test]
    fn sateen_weft_floats_are_n_minus_one() {
        // 5-end sateen, counter 2, warp-faced singles: one warp up per pick
        let n = 5;
        let rows: Vec<Vec<bool>> = (0..n)
            .map(|p| (0..n).map(|e| e == (2 * p) % n).collect())
            .collect();
        let d = Draft::from_rows(&rows).unwrap();
        let t = FloatTable::build(&d, Side::Face).unwrap();
        for c in &t.cells {
            match c.system {
                System::Weft => assert_eq!(c.len, n as u32 - 1),
                System::Warp => assert_eq!(c.len, 1),
            }
        }
    }

    #[test]
    fn floats_wrap_cyclically() {
        // column 0 is up at picks 0 and 2 of 3: the float {2, 0} wraps
        let d =
            Draft::from_rows(&[vec![true, false], vec![false, true], vec![true, false]]).unwrap();
        let t = FloatTable::build(&d, Side::Face).unwrap();
        let top = t.get(0, 2);
        let bottom = t.get(0, 0);
        assert_eq!((top.len, bottom.len), (2, 2));
        // the same float seen from both cells: centres one tile apart
        assert_eq!(top.a0, -1.0);
        assert_eq!(bottom.a0, 0.0);
    }

    #[test]
    fn endless_floats_are_rejected() {
        let d = draft_top_first(&["11", "01"]);
        assert!(matches!(
            FloatTable::build(&d, Side::Face),
            Err(WovenError::EndlessFloat {
                system: System::Warp,
                index: 1,
                side: "face"
            })
        ));
        // a row of ones is an endless weft float on the back
        assert!(FloatTable::build(&d, Side::Back).is_err());
        let d = draft_top_first(&["10", "10"]);
        assert!(FloatTable::build(&d, Side::Face).is_err());
        // lenient: one straight float along the whole column
        let t = FloatTable::build_lenient(&d, Side::Face).unwrap();
        let c = t.get(0, 1);
        assert!(c.endless && c.len == 2 && c.a0 == 0.0);
    }

    /// Spec section 2.1 check: the Irawan cotton denim table.
    #[test]
    fn denim_reproduces_irawan_centres() {
        let d = draft_top_first(&["110", "111", "101", "111", "011", "111"]);
        let t = FloatTable::build(&d, Side::Face).unwrap();
        let mut centres = Vec::new();
        for p in 0..6 {
            for e in 0..3 {
                let c = t.get(e, p);
                let (cx, cy) = c.centre_in_cell();
                let (x, y) = ((e as f32 + cx) / 3.0, (p as f32 + cy) / 6.0);
                if c.system == System::Warp {
                    assert_eq!(c.len, 5);
                    centres.push(((x * 1e4).round() as i32, (y * 1e4).round() as i32));
                }
            }
        }
        centres.sort();
        centres.dedup();
        let want = [
            (1667, -2500),
            (1667, 7500),
            (5000, 833),
            (5000, 10833),
            (8333, 4167),
        ];
        assert_eq!(centres, want);
    }
}
