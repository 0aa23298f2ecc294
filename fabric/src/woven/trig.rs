//! Fast `sin`/`cos` for the bounded angles of the yarn model.
//!
//! The yarn-space angles `u ∈ [−u_max, u_max]` and `v ∈ [−π/2, π/2]` never
//! leave `[−π/2, π/2]`, so a Taylor polynomial to degree 13 (sin) and 14 (cos)
//! is accurate to about 1e-7 there, three to five times cheaper than libm.
//! Arbitrary angles (ply phases) go through [`sin_cos_any`], which reduces to
//! `[−π, π]` and uses the half-angle identities.

use std::f32::consts::{PI, TAU};

/// `(sin x, cos x)` for `|x| ≤ π/2` (accurate to ~1e-7; usable a little beyond).
#[inline(always)]
pub fn sin_cos_small(x: f32) -> (f32, f32) {
    let x2 = x * x;
    // sin: x (1 - x²/3! + x⁴/5! - ... - x¹²/13!)... Horner in x².
    let s = x
        * (1.0
            + x2 * (-1.0 / 6.0
                + x2 * (1.0 / 120.0
                    + x2 * (-1.0 / 5040.0
                        + x2 * (1.0 / 362_880.0
                            + x2 * (-1.0 / 39_916_800.0 + x2 * (1.0 / 6_227_020_800.0)))))));
    let c = 1.0
        + x2 * (-0.5
            + x2 * (1.0 / 24.0
                + x2 * (-1.0 / 720.0
                    + x2 * (1.0 / 40_320.0
                        + x2 * (-1.0 / 3_628_800.0
                            + x2 * (1.0 / 479_001_600.0 + x2 * (-1.0 / 87_178_291_200.0)))))));
    (s, c)
}

/// `(sin x, cos x)` for any finite `x` (absolute error ~3e-7).
#[inline(always)]
pub fn sin_cos_any(x: f32) -> (f32, f32) {
    // reduce to [−π, π], then half angle h ∈ [−π/2, π/2]
    let r = x - TAU * (x * (1.0 / TAU)).round();
    let r = r.clamp(-PI, PI);
    let (s, c) = sin_cos_small(0.5 * r);
    (2.0 * s * c, 1.0 - 2.0 * s * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_matches_libm() {
        let mut worst = 0.0f32;
        for i in 0..=2000 {
            let x = -std::f32::consts::FRAC_PI_2 + PI * i as f32 / 2000.0;
            let (s, c) = sin_cos_small(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        assert!(worst < 5e-7, "worst error {worst}");
    }

    #[test]
    fn any_matches_libm() {
        let mut worst = 0.0f32;
        for i in 0..=4000 {
            let x = -40.0 + 80.0 * i as f32 / 4000.0;
            let (s, c) = sin_cos_any(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        assert!(worst < 2e-6, "worst error {worst}");
    }
}
