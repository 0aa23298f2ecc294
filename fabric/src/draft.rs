//! The weaving draft: the binary interlacement matrix of one repeat.
//!
//! Convention (used everywhere in this crate): `cell(e, p)` is `true` where the
//! **warp** end `e` lies over the weft pick `p` on the face side. Ends are
//! columns `0..width` left to right; picks are rows `0..height` in weaving
//! order, drawn with pick 0 at the bottom.

/// One repeat of a weave: `width` warp ends by `height` weft picks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Draft {
    /// Number of warp ends (columns) in the repeat.
    pub width: usize,
    /// Number of weft picks (rows) in the repeat.
    pub height: usize,
    /// Row-major cells, `cells[p * width + e]`, `true` = warp on top.
    pub cells: Vec<bool>,
}

impl Draft {
    /// A draft from rows of cells (`rows[p][e]`), all of equal length.
    /// Returns `None` when the rows are empty or ragged.
    pub fn from_rows(rows: &[Vec<bool>]) -> Option<Self> {
        let width = rows.first()?.len();
        if width == 0 || rows.iter().any(|r| r.len() != width) {
            return None;
        }
        Some(Self {
            width,
            height: rows.len(),
            cells: rows.concat(),
        })
    }

    /// Whether warp end `e` is over weft pick `p`; indices wrap (the repeat tiles).
    #[inline]
    pub fn warp_up(&self, e: i64, p: i64) -> bool {
        let e = e.rem_euclid(self.width as i64) as usize;
        let p = p.rem_euclid(self.height as i64) as usize;
        self.cells[p * self.width + e]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_indices() {
        let d = Draft::from_rows(&[vec![true, false], vec![false, true]]).unwrap();
        assert!(d.warp_up(0, 0));
        assert!(!d.warp_up(1, 0));
        assert!(d.warp_up(-1, -1));
        assert!(!d.warp_up(2, 1));
        assert!(Draft::from_rows(&[vec![true], vec![]]).is_none());
    }
}
