//! The weaving draft: the binary interlacement matrix of one repeat.
//!
//! ## Conventions (used everywhere in this crate)
//! - `cell(e, p)` is `true` where the **warp** end `e` lies over the weft pick
//!   `p` on the face side (a rising-shed WIF drawdown, "warp up = 1",
//!   `docs/wif.md` section 4).
//! - Ends are columns `0..width`, left to right; end 0 is WIF end 1.
//! - Picks are rows `0..height` in weaving order; pick 0 is WIF pick 1, the
//!   first pick woven.
//! - Pictures ([`Draft::to_text`], [`Draft::to_rgb8`]) put pick 0 at the
//!   **bottom**, so a Z twill rises to the right (`docs/fabric-knowledge.md`
//!   section 1). All flips happen only there.
//! - Storage is row-major: `cells[p * width + e]`.
//! - The warp runs along the fabric's +Y, the weft along +X.
//!
//! Yarn colours, thickness and spacing per end and per pick ride along in
//! [`Draft::warp`] and [`Draft::weft`] where known (see [`crate::threads`]).

use crate::threads::Threads;

/// Light warp and dark weft used to draw a draft whose colours are unknown
/// (linear RGB), so the structure shows (`docs/wif.md` section 6).
pub const DEFAULT_WARP_COLOR: [f32; 3] = [0.80, 0.80, 0.80];
/// See [`DEFAULT_WARP_COLOR`].
pub const DEFAULT_WEFT_COLOR: [f32; 3] = [0.03, 0.03, 0.05];

/// One repeat of a weave: `width` warp ends by `height` weft picks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Draft {
    /// Number of warp ends (columns) in the repeat.
    pub width: usize,
    /// Number of weft picks (rows) in the repeat.
    pub height: usize,
    /// Row-major cells, `cells[p * width + e]`, `true` = warp on top.
    pub cells: Vec<bool>,
    /// Per-end yarn data (colours, thickness, spacing), where known.
    pub warp: Threads,
    /// Per-pick yarn data, where known.
    pub weft: Threads,
    /// The canonical compact text form when the draft came from a weave
    /// constructor (`twill 2/2 Z`), else `None`.
    pub spec: Option<String>,
}

impl Draft {
    /// A draft from rows of cells (`rows[p][e]`), all of equal length.
    /// Returns `None` when the rows are empty or ragged. Yarn data is unknown
    /// and there is no spec.
    pub fn from_rows(rows: &[Vec<bool>]) -> Option<Self> {
        let width = rows.first()?.len();
        if width == 0 || rows.iter().any(|r| r.len() != width) {
            return None;
        }
        Some(Self::from_cells(width, rows.len(), rows.concat()))
    }

    /// A draft from row-major cells. `cells.len()` must be `width * height`
    /// (checked in debug builds; callers inside the crate guarantee it).
    pub(crate) fn from_cells(width: usize, height: usize, cells: Vec<bool>) -> Self {
        debug_assert_eq!(cells.len(), width * height);
        Self {
            width,
            height,
            cells,
            warp: Threads::default(),
            weft: Threads::default(),
            spec: None,
        }
    }

    /// A `width` x `height` draft with `cell(e, p) = f(e, p)`; `None` if a
    /// dimension is zero.
    pub fn from_fn(width: usize, height: usize, f: impl Fn(usize, usize) -> bool) -> Option<Self> {
        if width == 0 || height == 0 {
            return None;
        }
        let mut cells = Vec::with_capacity(width * height);
        for p in 0..height {
            for e in 0..width {
                cells.push(f(e, p));
            }
        }
        Some(Self::from_cells(width, height, cells))
    }

    /// Whether warp end `e` is over weft pick `p`; indices wrap (the repeat tiles).
    #[inline]
    pub fn warp_up(&self, e: i64, p: i64) -> bool {
        let e = e.rem_euclid(self.width as i64) as usize;
        let p = p.rem_euclid(self.height as i64) as usize;
        self.cells[p * self.width + e]
    }

    /// The cell at end `e`, pick `p` (no wrapping; panics out of range, like
    /// slice indexing).
    #[inline]
    pub fn cell(&self, e: usize, p: usize) -> bool {
        self.cells[p * self.width + e]
    }

    /// Row `p` (pick `p` across all ends).
    pub fn row(&self, p: usize) -> &[bool] {
        &self.cells[p * self.width..(p + 1) * self.width]
    }

    /// Column `e` (end `e` over all picks, in weaving order).
    pub fn column(&self, e: usize) -> Vec<bool> {
        (0..self.height).map(|p| self.cell(e, p)).collect()
    }

    /// The cells inverted (warp and weft swap on top); yarn data kept, spec
    /// dropped. With the columns mirrored this is the back of the cloth.
    pub fn complement(&self) -> Self {
        let mut d = self.clone();
        d.cells.iter_mut().for_each(|c| *c = !*c);
        d.spec = None;
        d
    }

    /// The `width` x `height` corner (ends `0..width`, picks `0..height`),
    /// yarn data cropped alike, spec dropped; `None` if empty or larger than
    /// the draft.
    pub fn crop(&self, width: usize, height: usize) -> Option<Self> {
        if width == 0 || height == 0 || width > self.width || height > self.height {
            return None;
        }
        let mut d = Self::from_fn(width, height, |e, p| self.cell(e, p))?;
        d.warp = self.warp.cropped(width);
        d.weft = self.weft.cropped(height);
        Some(d)
    }

    /// The smallest tile that repeats exactly to this draft
    /// ([`crate::rules::minimal_repeat`]), keeping the spec when nothing is
    /// cut. Thread data must repeat too, else the draft is returned whole.
    pub fn reduce_to_repeat(&self) -> Self {
        let (w, h) = crate::rules::minimal_repeat(self);
        if (w, h) == (self.width, self.height) {
            return self.clone();
        }
        let Some(tile) = self.crop(w, h) else {
            return self.clone();
        };
        let same = |t: &crate::Threads, full: &crate::Threads, n: usize| {
            (0..n).all(|i| t.color(i as i64) == full.color(i as i64))
                && t.thickness_mm
                    .as_ref()
                    .zip(full.thickness_mm.as_ref())
                    .is_none_or(|(a, b)| {
                        b.iter()
                            .enumerate()
                            .all(|(i, x)| x.to_bits() == a[i % a.len()].to_bits())
                    })
                && t.spacing_mm
                    .as_ref()
                    .zip(full.spacing_mm.as_ref())
                    .is_none_or(|(a, b)| {
                        b.iter()
                            .enumerate()
                            .all(|(i, x)| x.to_bits() == a[i % a.len()].to_bits())
                    })
        };
        if same(&tile.warp, &self.warp, self.width) && same(&tile.weft, &self.weft, self.height) {
            tile
        } else {
            self.clone()
        }
    }

    /// Fraction of cells with the warp on top (0.5 for an even-sided weave).
    pub fn warp_fraction(&self) -> f64 {
        let up = self.cells.iter().filter(|&&c| c).count();
        up as f64 / self.cells.len().max(1) as f64
    }

    /// The cells as text, one line per pick, **last pick first** (so pick 0 is
    /// at the bottom), `#` where the warp is up and `.` where the weft is.
    pub fn to_text(&self) -> String {
        let mut s = String::with_capacity((self.width + 1) * self.height);
        for p in (0..self.height).rev() {
            s.extend(self.row(p).iter().map(|&c| if c { '#' } else { '.' }));
            s.push('\n');
        }
        s
    }

    /// Parses the picture form of [`Draft::to_text`]: lines of `#` (warp up)
    /// and `.` (weft up), last pick first; blank lines and surrounding blanks
    /// are ignored. `None` for other characters or ragged lines.
    pub fn from_text(text: &str) -> Option<Self> {
        let mut rows = Vec::new();
        for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
            let row: Option<Vec<bool>> = line
                .chars()
                .map(|c| match c {
                    '#' | '1' => Some(true),
                    '.' | '0' => Some(false),
                    _ => None,
                })
                .collect();
            rows.push(row?);
        }
        rows.reverse();
        Self::from_rows(&rows)
    }

    /// Colour shown at a cell: the warp end's colour where the warp is up,
    /// else the pick's; [`DEFAULT_WARP_COLOR`] / [`DEFAULT_WEFT_COLOR`] where
    /// colours are unknown. Linear RGB.
    pub fn cell_color(&self, e: usize, p: usize) -> [f32; 3] {
        if self.cell(e, p) {
            self.warp.color(e as i64).unwrap_or(DEFAULT_WARP_COLOR)
        } else {
            self.weft.color(p as i64).unwrap_or(DEFAULT_WEFT_COLOR)
        }
    }

    /// An sRGB 8-bit RGB image of the draft, `scale` pixels per cell
    /// (at least 1), pick 0 at the bottom. Returns `(width_px, height_px,
    /// pixels)` with pixels row-major from the top row.
    pub fn to_rgb8(&self, scale: usize) -> (usize, usize, Vec<u8>) {
        let s = scale.max(1);
        let (w, h) = (self.width * s, self.height * s);
        let mut px = Vec::with_capacity(w * h * 3);
        for y in 0..h {
            let p = self.height - 1 - y / s;
            for x in 0..w {
                let e = x / s;
                let c = crate::color::linear_to_srgb8_3(self.cell_color(e, p));
                // a thin darker border per cell makes floats countable
                let edge = s >= 4 && (x % s == 0 || y % s == 0);
                px.extend(c.map(|v| if edge { v / 2 + v / 4 } else { v }));
            }
        }
        (w, h, px)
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

    #[test]
    fn text_puts_pick_zero_at_the_bottom_and_parses_back() {
        // pick 0 = "#.." , pick 1 = ".#."
        let d = Draft::from_rows(&[vec![true, false, false], vec![false, true, false]]).unwrap();
        assert_eq!(d.to_text(), ".#.\n#..\n");
        assert_eq!(Draft::from_text(&d.to_text()), Some(d.clone()));
        assert_eq!(d.column(1), vec![false, true]);
        assert!(Draft::from_text("#x\n").is_none());
        assert!(Draft::from_text("#.\n#\n").is_none());
    }

    #[test]
    fn image_uses_default_colours_and_orientation() {
        let d = Draft::from_rows(&[vec![true, false]]).unwrap();
        let (w, h, px) = d.to_rgb8(1);
        assert_eq!((w, h), (2, 1));
        let light = crate::color::linear_to_srgb8(DEFAULT_WARP_COLOR[0]);
        assert_eq!(px[0], light);
        assert!(px[3] < 64);
        let c = d.complement();
        assert!(!c.cell(0, 0) && c.cell(1, 0));
        // a 2 x 2 plain weave tiled 3 x 2 reduces back to the 2 x 2
        let plain = Draft::from_rows(&[vec![true, false], vec![false, true]]).unwrap();
        let big = Draft::from_fn(6, 4, |e, p| plain.warp_up(e as i64, p as i64)).unwrap();
        assert_eq!(big.reduce_to_repeat(), plain);
        assert_eq!(big.crop(3, 1).unwrap().cells, vec![true, false, true]);
        assert!(big.crop(7, 1).is_none());
        // colours that do not repeat keep the whole draft
        let mut striped = big.clone();
        striped.warp.colors = Some((0..6).map(|i| [i as f32 / 6.0; 3]).collect());
        assert_eq!(striped.reduce_to_repeat().width, 6);
        assert_eq!(d.warp_fraction(), 0.5);
    }
}
