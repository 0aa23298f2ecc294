//! Hashes and periodic gradient noise (1-D and 2-D Perlin).
//!
//! - **Hash** \[I, `docs/woven-model.md` section 7\]: the PCG hash of Jarzynski
//!   and Olano, "Hash Functions for GPU Rendering", JCGT 2020:
//!   `s = v·747796405 + 2891336453`, `w = ((s >> ((s >> 28) + 4)) ^ s)·277803737`,
//!   `h = (w >> 22) ^ w` (wrapping u32), combined as `hash(x ^ hash(y ^ hash(z)))`.
//! - **perlin1** (spec section 5.3): lattice on the integers, gradients
//!   `g_i ∈ [−1, 1]`, `perlin1(x) = lerp(F(f), g_i f, g_{i+1}(f − 1))` with
//!   `F(f) = 6f⁵ − 15f⁴ + 10f³`; range `[−0.5, 0.5]`.
//! - **perlin2** (spec section 7): the same on the integer square lattice with
//!   8 unit gradients at `k·45°`; the raw range `±√2/2` is scaled by `√2` to `[−1, 1]`.
//!   The analytic gradient uses `F'(f) = 30 f² (f − 1)²`.
//!
//! **Periodicity** \[I, our choice\]: every lattice index is taken modulo a
//! period (in lattice cells) before hashing, so a noise with period `n` satisfies
//! `N(x + n) = N(x)` exactly. The woven model picks `n` so that one period
//! spans the whole UV tile, which makes the texture seamless under `uv → uv + k`.

use glam::Vec2;

/// The PCG hash (Jarzynski & Olano 2020), wrapping u32 arithmetic.
#[inline(always)]
pub fn pcg(v: u32) -> u32 {
    let s = v.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let w = ((s >> ((s >> 28) + 4)) ^ s).wrapping_mul(277_803_737);
    (w >> 22) ^ w
}

/// Three values hashed together: `pcg(a ^ pcg(b ^ pcg(c)))`.
#[inline(always)]
pub fn hash3(a: u32, b: u32, c: u32) -> u32 {
    pcg(a ^ pcg(b ^ pcg(c)))
}

/// A hash mapped to `[0, 1)` (top 24 bits).
#[inline(always)]
pub fn unit(h: u32) -> f32 {
    (h >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// The quintic fade `F(f) = 6f⁵ − 15f⁴ + 10f³`.
#[inline(always)]
fn fade(f: f32) -> f32 {
    f * f * f * (f * (f * 6.0 - 15.0) + 10.0)
}

/// Its derivative `F'(f) = 30 f² (f − 1)²`.
#[inline(always)]
fn fade_d(f: f32) -> f32 {
    30.0 * f * f * (f - 1.0) * (f - 1.0)
}

/// Splits `x` into a lattice index modulo `period` and the fraction in `[0, 1)`.
#[inline(always)]
fn split(x: f64, period: u32) -> (u32, f32) {
    let (i, f) = super::fastmath::floor_mod(x, period);
    (i, (f as f32).clamp(0.0, 1.0))
}

/// Periodic 1-D Perlin noise with range `[−0.5, 0.5]`: `perlin1(x + period) = perlin1(x)`.
/// `seed` should itself be a hash (gradients are `pcg(seed ^ i·φ32)`).
#[inline]
pub fn perlin1(x: f64, period: u32, seed: u32) -> f32 {
    0.5 * perlin1_x2(x, period, seed)
}

/// `2·perlin1(x, period, seed)` bit for bit (range `[−1, 1]`), one multiply
/// shorter: the factor 2 sits in the gradients, where scaling by a power of
/// two is exact.
#[inline(always)]
pub fn perlin1_x2(x: f64, period: u32, seed: u32) -> f32 {
    let (i0, f) = split(x, period);
    let i1 = if i0 + 1 >= period.max(1) { 0 } else { i0 + 1 };
    // one hash per gradient: `seed` is already a hash of (yarn, seed)
    let g0 = unit(pcg(seed ^ i0.wrapping_mul(0x9e37_79b9))) * 4.0 - 2.0;
    let g1 = unit(pcg(seed ^ i1.wrapping_mul(0x9e37_79b9))) * 4.0 - 2.0;
    let a = g0 * f;
    let b = g1 * (f - 1.0);
    a + fade(f) * (b - a)
}

/// One of 8 unit gradients at `k·45°`.
#[inline(always)]
fn grad2(h: u32) -> Vec2 {
    const D: f32 = std::f32::consts::FRAC_1_SQRT_2;
    const G: [Vec2; 8] = [
        Vec2::new(1.0, 0.0),
        Vec2::new(D, D),
        Vec2::new(0.0, 1.0),
        Vec2::new(-D, D),
        Vec2::new(-1.0, 0.0),
        Vec2::new(-D, -D),
        Vec2::new(0.0, -1.0),
        Vec2::new(D, -D),
    ];
    G[(h >> 29) as usize]
}

/// Periodic 2-D gradient noise, range `[−1, 1]`, and its analytic gradient
/// `(∂N/∂x, ∂N/∂y)`. Periods are in lattice cells along x and y.
#[inline]
pub fn perlin2(x: f64, y: f64, period: (u32, u32), seed: u32) -> (f32, Vec2) {
    perlin2_hashed(x, y, period, pcg(seed))
}

/// [`perlin2`] given `pcg(seed)` (bit for bit the same), so a caller with a
/// fixed seed hashes it once instead of at every evaluation: the corner
/// gradients are `grad(pcg(i ^ pcg(j ^ seed_hash)))`, i.e. `hash3(i, j, seed)`.
#[inline(always)]
pub fn perlin2_hashed(x: f64, y: f64, period: (u32, u32), seed_hash: u32) -> (f32, Vec2) {
    let (ix0, fx) = split(x, period.0);
    let (iy0, fy) = split(y, period.1);
    let ix1 = if ix0 + 1 >= period.0.max(1) {
        0
    } else {
        ix0 + 1
    };
    let iy1 = if iy0 + 1 >= period.1.max(1) {
        0
    } else {
        iy0 + 1
    };
    let (r0, r1) = (pcg(iy0 ^ seed_hash), pcg(iy1 ^ seed_hash));
    let h = |i: u32, r: u32| grad2(pcg(i ^ r));
    let (g00, g10, g01, g11) = (h(ix0, r0), h(ix1, r0), h(ix0, r1), h(ix1, r1));
    let d00 = g00.dot(Vec2::new(fx, fy));
    let d10 = g10.dot(Vec2::new(fx - 1.0, fy));
    let d01 = g01.dot(Vec2::new(fx, fy - 1.0));
    let d11 = g11.dot(Vec2::new(fx - 1.0, fy - 1.0));
    let (u, v) = (fade(fx), fade(fy));
    let (du, dv) = (fade_d(fx), fade_d(fy));
    // n = k0 + k1 u + k2 v + k3 u v
    let k1 = d10 - d00;
    let k2 = d01 - d00;
    let k3 = d00 - d10 - d01 + d11;
    let n = d00 + k1 * u + k2 * v + k3 * u * v;
    // gradient: interpolated lattice gradients plus the fade terms
    let gi = g00 + (g10 - g00) * u + (g01 - g00) * v + (g00 - g10 - g01 + g11) * (u * v);
    let grad = gi + Vec2::new(du * (k1 + k3 * v), dv * (k2 + k3 * u));
    let s = std::f32::consts::SQRT_2;
    (n * s, grad * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perlin1_range_and_period() {
        let mut lo = f32::MAX;
        let mut hi = f32::MIN;
        for i in 0..20_000 {
            let x = i as f64 * 0.0037;
            let n = perlin1(x, 17, pcg(5));
            lo = lo.min(n);
            hi = hi.max(n);
            assert_eq!(n, perlin1(x + 17.0, 17, pcg(5)));
            assert!(
                perlin1(i as f64, 17, pcg(5)).abs() < 1e-7,
                "zero at lattice points"
            );
        }
        assert!(lo >= -0.5 && hi <= 0.5, "range [{lo}, {hi}]");
        assert!(hi - lo > 0.4, "noise too flat: [{lo}, {hi}]");
        // the doubled form is exactly twice the noise (the old definition)
        for i in 0..5000 {
            let x = i as f64 * 0.0131;
            let (i0, f) = split(x, 17);
            let i1 = if i0 + 1 >= 17 { 0 } else { i0 + 1 };
            let g0 = unit(pcg(pcg(5) ^ i0.wrapping_mul(0x9e37_79b9))) * 2.0 - 1.0;
            let g1 = unit(pcg(pcg(5) ^ i1.wrapping_mul(0x9e37_79b9))) * 2.0 - 1.0;
            let (a, b) = (g0 * f, g1 * (f - 1.0));
            let n = a + fade(f) * (b - a);
            assert_eq!(perlin1_x2(x, 17, pcg(5)).to_bits(), (2.0 * n).to_bits());
            assert_eq!(perlin1(x, 17, pcg(5)).to_bits(), n.to_bits());
        }
    }

    #[test]
    fn perlin1_is_continuous() {
        let mut worst = 0.0f32;
        for i in 0..10_000 {
            let x = i as f64 * 0.001;
            worst = worst.max((perlin1(x + 1e-5, 9, 1) - perlin1(x, 9, 1)).abs());
        }
        assert!(worst < 1e-4, "jump {worst}");
    }

    #[test]
    fn perlin2_range_period_and_gradient() {
        let mut hi = 0.0f32;
        for i in 0..3000 {
            let x = (i as f64 * 0.731).rem_euclid(23.0);
            let y = (i as f64 * 0.377).rem_euclid(11.0);
            let (n, g) = perlin2(x, y, (7, 5), 3);
            hi = hi.max(n.abs());
            let (n2, _) = perlin2(x + 7.0, y - 10.0, (7, 5), 3);
            assert!((n - n2).abs() < 1e-6);
            let e = 1e-3;
            let gx = (perlin2(x + e, y, (7, 5), 3).0 - perlin2(x - e, y, (7, 5), 3).0)
                / (2.0 * e as f32);
            let gy = (perlin2(x, y + e, (7, 5), 3).0 - perlin2(x, y - e, (7, 5), 3).0)
                / (2.0 * e as f32);
            assert!(
                (g - Vec2::new(gx, gy)).length() < 2e-2,
                "grad {g} vs fd ({gx}, {gy})"
            );
        }
        assert!(hi <= 1.0 + 1e-5 && hi > 0.5, "max |n| = {hi}");
    }

    #[test]
    fn perlin2_hashed_is_perlin2() {
        for i in 0..2000 {
            let (x, y) = (i as f64 * 0.173, i as f64 * 0.091);
            let a = perlin2(x, y, (9, 4), 21);
            let b = perlin2_hashed(x, y, (9, 4), pcg(21));
            assert_eq!(a, b);
            // the corner hash is hash3(i, j, seed)
            let (ix, iy) = ((x as u32) % 9, (y as u32) % 4);
            assert_eq!(pcg(ix ^ pcg(iy ^ pcg(21))), hash3(ix, iy, 21));
        }
    }

    #[test]
    fn hashes_differ() {
        assert_ne!(hash3(1, 2, 3), hash3(2, 1, 3));
        let mean: f32 = (0..10_000).map(|i| unit(pcg(i))).sum::<f32>() / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02, "mean {mean}");
    }
}
