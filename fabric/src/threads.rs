//! Per-thread yarn data of a draft: colour, thickness and spacing of each
//! warp end or weft pick, where known.
//!
//! Conventions: colours are **linear** RGB in `0..=1` (WIF tables hold
//! gamma-encoded sRGB; the reader converts). Thickness is the yarn diameter and
//! spacing the centre-to-centre pitch (1/sett), both in **millimetres**
//! (`docs/wif.md` section 3, "Spacing versus Thickness"). Each vector, when
//! present, has one entry per end (for the warp) or per pick (for the weft).
//!
//! Values read from WIF are the file's, converted to mm but not clamped:
//! some writers put placeholders there (handweaving.net exports 0.0185 cm
//! spacing, `docs/wif.md` section 3), so consumers should treat them as hints
//! and clamp to a plausible range.

/// Yarn data for the ends (warp) or the picks (weft) of a draft.
///
/// Equality compares floats bit for bit, so that it is reflexive and `Draft`
/// can stay `Eq`.
#[derive(Clone, Debug, Default)]
pub struct Threads {
    /// Linear RGB colour of each thread, if known.
    pub colors: Option<Vec<[f32; 3]>>,
    /// Yarn diameter of each thread in mm, if known.
    pub thickness_mm: Option<Vec<f32>>,
    /// Centre-to-centre spacing of each thread in mm, if known.
    pub spacing_mm: Option<Vec<f32>>,
}

impl Threads {
    /// Reverses the order of the threads (every known per-thread vector).
    pub fn reverse(&mut self) {
        if let Some(v) = self.colors.as_mut() {
            v.reverse();
        }
        if let Some(v) = self.thickness_mm.as_mut() {
            v.reverse();
        }
        if let Some(v) = self.spacing_mm.as_mut() {
            v.reverse();
        }
    }

    /// Whether nothing is known about these threads.
    pub fn is_empty(&self) -> bool {
        self.colors.is_none() && self.thickness_mm.is_none() && self.spacing_mm.is_none()
    }

    /// Colour of thread `i` (wrapping), if colours are known.
    pub fn color(&self, i: i64) -> Option<[f32; 3]> {
        let c = self.colors.as_ref()?;
        if c.is_empty() {
            return None;
        }
        Some(c[i.rem_euclid(c.len() as i64) as usize])
    }

    /// The first `n` entries of every vector.
    pub fn cropped(&self, n: usize) -> Self {
        let cut = |v: &Option<Vec<f32>>| v.as_ref().map(|v| v[..n.min(v.len())].to_vec());
        Self {
            colors: self.colors.as_ref().map(|v| v[..n.min(v.len())].to_vec()),
            thickness_mm: cut(&self.thickness_mm),
            spacing_mm: cut(&self.spacing_mm),
        }
    }

    /// Keeps every vector only if it has exactly `n` entries (drops the rest).
    pub(crate) fn checked_len(mut self, n: usize) -> Self {
        if self.colors.as_ref().is_some_and(|v| v.len() != n) {
            self.colors = None;
        }
        if self.thickness_mm.as_ref().is_some_and(|v| v.len() != n) {
            self.thickness_mm = None;
        }
        if self.spacing_mm.as_ref().is_some_and(|v| v.len() != n) {
            self.spacing_mm = None;
        }
        self
    }
}

fn bits3(v: &Option<Vec<[f32; 3]>>) -> Option<Vec<[u32; 3]>> {
    v.as_ref()
        .map(|v| v.iter().map(|c| c.map(f32::to_bits)).collect())
}

fn bits(v: &Option<Vec<f32>>) -> Option<Vec<u32>> {
    v.as_ref().map(|v| v.iter().map(|x| x.to_bits()).collect())
}

impl PartialEq for Threads {
    fn eq(&self, other: &Self) -> bool {
        bits3(&self.colors) == bits3(&other.colors)
            && bits(&self.thickness_mm) == bits(&other.thickness_mm)
            && bits(&self.spacing_mm) == bits(&other.spacing_mm)
    }
}

impl Eq for Threads {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn color_wraps_and_eq_is_bitwise() {
        let t = Threads {
            colors: Some(vec![[0.0; 3], [1.0; 3]]),
            ..Default::default()
        };
        assert_eq!(t.color(3), Some([1.0; 3]));
        assert_eq!(t.color(-2), Some([0.0; 3]));
        assert_eq!(t.clone(), t);
        let mut u = t.clone();
        u.colors.as_mut().unwrap()[0][1] = 1e-7;
        assert_ne!(t, u);
        assert!(Threads::default().is_empty());
        assert_eq!(Threads::default().color(0), None);
    }
}
