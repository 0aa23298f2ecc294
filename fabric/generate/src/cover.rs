//! Yarn cover by weave: a weave with fewer intersections is sett closer, so
//! its yarns leave smaller gaps between them.
//!
//! Ashenhurst's rule (`docs/fabric-knowledge.md` section 5, "Sett from yarn
//! thickness"): with the same yarn, the firm sett of a weave is
//! proportional to `F = R / (R + I)`, R threads per repeat and I
//! intersections per thread per repeat: 1/2 for plain weave, 2/3 for a 2/2
//! twill or basket, 0.8 for an 8-end satin. Here `F` is measured on the
//! draft itself, averaged over all its ends and picks (I = the changes
//! between up and down along the thread, cyclic), so a herringbone's cuts
//! and a broken twill's breaks count as the intersections they are.
//!
//! The model's cover `W` (yarn width over spacing) of a cloth of typical
//! sett is [`PLAIN_COVER`] for plain weave; the space the crossings take,
//! `1 - F`, sets the gap of other weaves in proportion:
//!
//! `W = 1 - (1 - PLAIN_COVER) (1 - F) / (1 - 1/2)`
//!
//! so a 2/2 twill gets 0.90, a 5-end satin 0.91, an 8-end satin 0.94. Only
//! the typical cover is changed: a cover set by the prompt's words (open,
//! sheer, dense) or by the named fabric stays as chosen.

use crate::priors::YarnPriors;
use fabric::Draft;

/// The typical cover of plain weave (`docs/fabric-knowledge.md` section 5).
pub const PLAIN_COVER: f32 = 0.85;

/// The reason [`crate::priors`] gives the typical cover; [`apply`] only
/// replaces a cover with this reason.
pub const TYPICAL_REASON: &str = "typical cover 0.85 (section 5)";

/// `F = R / (R + I)` of the draft, averaged over its ends and picks.
pub fn ashenhurst_factor(d: &Draft) -> f32 {
    let factor = |n: usize, cell: &dyn Fn(usize) -> bool| -> f32 {
        let i = (0..n).filter(|&k| cell(k) != cell((k + 1) % n)).count();
        n as f32 / (n + i) as f32
    };
    let ends: f32 = (0..d.width)
        .map(|e| factor(d.height, &|p| d.cell(e, p)))
        .sum();
    let picks: f32 = (0..d.height)
        .map(|p| factor(d.width, &|e| d.cell(e, p)))
        .sum();
    (ends + picks) / (d.width + d.height) as f32
}

/// The cover of a cloth of typical sett in the weave of `d` (module rule).
pub fn typical_cover(d: &Draft) -> f32 {
    let f = ashenhurst_factor(d);
    (1.0 - (1.0 - PLAIN_COVER) * (1.0 - f) / 0.5).clamp(PLAIN_COVER, 0.98)
}

/// Sets the typical cover of `y` for the draft (and the spacing that
/// follows from it); a cover with another reason is left alone.
pub fn apply(y: &mut YarnPriors, d: &Draft) {
    if !y.width.reason.starts_with(TYPICAL_REASON) {
        return;
    }
    let f = ashenhurst_factor(d);
    let w = typical_cover(d);
    y.width.value = w;
    y.width.reason = format!(
        "{TYPICAL_REASON} for plain weave; this weave's Ashenhurst factor R/(R+I) = {f:.3} (plain 0.5): cover {w:.3}, the crossings' gap in proportion"
    );
    y.spacing_mm.value = y.diameter_mm.value / w;
}

#[cfg(test)]
mod tests {
    use super::*;
    use fabric::Weave;

    fn spec(s: &str) -> Draft {
        fabric::spec::parse_weave(s).unwrap().draft().unwrap()
    }

    #[test]
    fn factors_are_ashenhursts_table() {
        // docs/fabric-knowledge.md section 5: R / (R + I), I = 2
        for (s, f) in [
            ("plain", 0.5),
            ("twill 2/1 Z", 3.0 / 5.0),
            ("twill 2/2 Z", 2.0 / 3.0),
            ("basket 2", 2.0 / 3.0),
            ("twill 3/1 S", 2.0 / 3.0),
            ("sateen 5/2", 5.0 / 7.0),
            ("satin 8/3", 0.8),
        ] {
            assert!((ashenhurst_factor(&spec(s)) - f).abs() < 1e-6, "{s}");
        }
        // the herringbone's cuts are intersections: below its straight twill
        let h = Weave::Herringbone {
            runs: vec![2, 2],
            period: 8,
        }
        .draft()
        .unwrap();
        let fh = ashenhurst_factor(&h);
        assert!(fh < 2.0 / 3.0 && fh > 0.6, "{fh}");
    }

    #[test]
    fn fewer_intersections_close_the_gaps() {
        assert!((typical_cover(&spec("plain")) - PLAIN_COVER).abs() < 1e-6);
        let twill = typical_cover(&spec("twill 2/2 Z"));
        assert!((twill - 0.9).abs() < 1e-6, "{twill}");
        assert!(typical_cover(&spec("satin 8/3")) > twill);
    }
}
