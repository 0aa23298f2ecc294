//! Yarn sliding (FabricGen section 4.2, "Yarn sliding", eqs. 6-7;
//! `docs/woven-model.md` section 5).
//!
//! With `y = b + 1/2 ∈ (0, 1)` the across position in the yarn's strip and
//! `P = P(x)` a 1-D noise along the yarn, the forward map is
//! `y_s = 0.5 + (y − 0.5)(1 − k|P|)`, `y_r = y_s^(e^{kP})` (eqs. 6-7), strictly
//! increasing and inside (0, 1) for `k|P| < 1`. The renderer knows `y_r`, so it
//! evaluates the exact inverse `y_s = y_r^(e^{−kP})`, `y = 0.5 + (y_s − 0.5)/(1 − k|P|)`;
//! `y ∉ [0, 1]` means the point is not on this yarn.
//!
//! **Noise** \[I, spec section 5.3\]: `P_j(g) = 2·perlin1(g/λ + ·)` in `[−1, 1]`,
//! `g` the global along-yarn coordinate (Y for a warp, X for a weft, in cells),
//! a separate gradient sequence per yarn. **Periodicity** (our resolution of
//! the spec's "intentionally aperiodic" against the seamless tiling):
//! the noise is periodic over the whole UV tile, `R_V·P` cells for a warp and
//! `R_U·E` for a weft, with the wavelength rounded to `λ' = len/round(len/λ)`
//! and the yarn index taken modulo the number of yarns in the tile. Within one
//! tile every yarn still gets its own noise, so no repeat of the draft is seen,
//! and `query(uv) = query(uv + k)` holds exactly.

use super::fastmath::{exp2_in_range, exp_unit, log2};
use super::noise::{pcg, perlin1_x2};

/// Forward map `y → y_r` (eqs. 6-7).
#[inline]
pub fn forward(y: f32, k: f32, p: f32) -> f32 {
    let ys = 0.5 + (y - 0.5) * (1.0 - k * p.abs());
    ys.max(0.0).powf((k * p).exp())
}

/// Inverse map `y_r → y` (spec section 5.2).
#[inline]
pub fn inverse(yr: f32, k: f32, p: f32) -> f32 {
    0.5 + inverse_centred(yr, k, p)
}

/// `inverse(y_r) − 1/2`, the across position from the strip's centre line,
/// without the two additions: `(y_s − 1/2)/(1 − k|P|)`.
#[inline(always)]
pub fn inverse_centred(yr: f32, k: f32, p: f32) -> f32 {
    // y^e as 2^(e·log2 y) with the fast exp2/log2: round trip < 1e-5. The
    // reciprocal and log2(y_r) do not wait for each other or for e. y_r is
    // held at or above 2⁻⁴⁰ (≈ 9e-13): then e·log2 y_r ≥ −40e > −125 needs no
    // clamp in exp2, and only points within 1e-12 of the strip's edge move.
    let inv = 1.0 / (1.0 - k * p.abs());
    let l = log2(yr.max(9.094_947e-13));
    let e = exp_unit(-k * p);
    let ys = if e == 1.0 { yr } else { exp2_in_range(e * l) };
    (ys - 0.5) * inv
}

/// The image `(y_r(0), y_r(1))` of the yarn inside its strip.
pub fn image(k: f32, p: f32) -> (f32, f32) {
    (forward(0.0, k, p), forward(1.0, k, p))
}

/// Periodic sliding noise of one yarn system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingNoise {
    /// Lattice cells per tile along the yarn.
    pub period: u32,
    /// Lattice cells per fabric cell (`1/λ'`).
    pub frequency: f64,
    /// Yarns of this system in the whole tile.
    pub yarns: u32,
    /// Seed of this system.
    pub seed: u32,
}

impl SlidingNoise {
    /// Noise for a tile `len` cells long along the yarn, holding `yarns` yarns.
    pub fn new(len: u32, yarns: u32, wavelength: f32, seed: u32) -> Self {
        let period = ((f64::from(len) / f64::from(wavelength)).round() as u32).max(1);
        Self {
            period,
            frequency: f64::from(period) / f64::from(len),
            yarns: yarns.max(1),
            seed,
        }
    }

    /// `P_j(g) ∈ [−1, 1]` for the global yarn index `j` at along-yarn coordinate `g`.
    #[inline]
    pub fn eval(&self, yarn: u32, g: f64) -> f32 {
        let j = if yarn < self.yarns {
            yarn
        } else {
            yarn % self.yarns
        };
        perlin1_x2(g * self.frequency, self.period, pcg(j ^ self.seed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_identity() {
        let mut worst = 0.0f32;
        for k in [0.0f32, 0.3, 0.6, 0.9] {
            for i in 0..=40 {
                let p = -1.0 + 2.0 * i as f32 / 40.0;
                for j in 1..200 {
                    let y = j as f32 / 200.0;
                    worst = worst.max((inverse(forward(y, k, p), k, p) - y).abs());
                }
            }
        }
        assert!(worst < 1e-5, "round trip error {worst}");
        let (y, k, p) = (0.3f32, 0.6f32, -0.4f32);
        let yr = forward(y, k, p);
        assert!((inverse_centred(yr, k, p) - (y - 0.5)).abs() < 1e-6);
    }

    #[test]
    fn zero_strength_is_identity_and_map_is_monotone() {
        for j in 0..=100 {
            let y = j as f32 / 100.0;
            assert!((forward(y, 0.0, 0.7) - y).abs() < 1e-7);
            assert!((inverse(y, 0.0, -0.7) - y).abs() < 1e-7);
        }
        let mut last = -1.0;
        for j in 0..=1000 {
            let yr = forward(j as f32 / 1000.0, 0.8, 0.9);
            assert!(yr > last && (0.0..=1.0).contains(&yr));
            last = yr;
        }
    }

    #[test]
    fn image_matches_the_spec_values() {
        for (p, lo, hi) in [
            (-0.9f32, 0.466f32, 0.832f32),
            (0.4, 0.068, 0.850),
            (0.95, 0.109, 0.553),
        ] {
            let (a, b) = image(0.6, p);
            assert!(
                (a - lo).abs() < 1e-3 && (b - hi).abs() < 1e-3,
                "P = {p}: ({a}, {b})"
            );
        }
        // points outside the image are not on the yarn
        assert!(inverse(0.3, 0.6, -0.9) < 0.0 && inverse(0.9, 0.6, -0.9) > 1.0);
    }

    #[test]
    fn noise_is_periodic_per_yarn_and_in_range() {
        let n = SlidingNoise::new(40, 10, 8.0, 7);
        let mut hi = 0.0f32;
        for i in 0..4000 {
            let g = i as f64 * 0.013;
            let p = n.eval(3, g);
            hi = hi.max(p.abs());
            assert_eq!(p, n.eval(13, g + 40.0));
        }
        assert!(hi <= 1.0 && hi > 0.5);
        assert_ne!(n.eval(3, 4.5), n.eval(4, 4.5));
    }
}
