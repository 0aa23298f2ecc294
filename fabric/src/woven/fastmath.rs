//! Fast elementary functions for the hot path of the yarn model: `sin`/`cos`
//! of bounded angles, `floor`/`round` without libm calls, `exp2`/`log2`.
//!
//! The yarn-space angles `u ∈ [−u_max, u_max]` and `v ∈ [−π/2, π/2]` never
//! leave `[−π/2, π/2]`, so a Taylor polynomial to degree 13 (sin) and 14 (cos)
//! is accurate to about 1e-7 there, three to five times cheaper than libm.
//! Arbitrary angles (ply phases) go through [`sin_cos_any`], which reduces to
//! `[−π, π]` and uses the half-angle identities.

use std::f32::consts::{PI, TAU};
use std::ops::{Add, Mul, Sub};

/// What the polynomials below need of their argument: `f32`, or
/// `glam::Vec4` for four lanes at once (the same operations in the same
/// order, so each lane has the bits of the scalar result).
pub trait Poly: Copy + Add<Output = Self> + Mul<Output = Self> + Mul<f32, Output = Self> {}
impl<T: Copy + Add<Output = T> + Mul<Output = T> + Mul<f32, Output = T>> Poly for T {}

/// `sin x` for `|x| ≤ π/2`: Taylor to x¹¹ (error ≤ 6e-8), Estrin evaluation
/// (short dependency chains matter more than the operation count here).
#[inline(always)]
pub fn sin_small<T: Poly>(x: T) -> T
where
    f32: Sub<T, Output = T>,
{
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p01 = 1.0 - x2 * (1.0 / 6.0);
    let p23 = 1.0 / 120.0 - x2 * (1.0 / 5040.0);
    let p45 = 1.0 / 362_880.0 - x2 * (1.0 / 39_916_800.0);
    x * (p01 + x4 * p23 + x8 * p45)
}

/// `cos x` for `|x| ≤ π/2`: Taylor to x¹² (error ≤ 7e-9), Estrin evaluation.
#[inline(always)]
pub fn cos_small<T: Poly>(x: T) -> T
where
    f32: Sub<T, Output = T>,
{
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p01 = 1.0 - x2 * 0.5;
    let p23 = 1.0 / 24.0 - x2 * (1.0 / 720.0);
    let p456 = 1.0 / 40_320.0 - x2 * (1.0 / 3_628_800.0) + x4 * (1.0 / 479_001_600.0);
    p01 + x4 * p23 + x8 * p456
}

/// `(sin x, cos x)` for `|x| ≤ π/2` (accurate to ~1e-7; usable a little beyond).
#[inline(always)]
pub fn sin_cos_small(x: f32) -> (f32, f32) {
    (sin_small(x), cos_small(x))
}

/// `1.5·2⁵²`: adding it to `|x| < 2⁵¹` leaves `x` rounded to an integer
/// (to nearest, ties to even) in the low mantissa bits.
const ROUND_F64: f64 = 6_755_399_441_055_744.0;
/// `2⁵¹`, the bound of [`ROUND_F64`]'s trick.
const NEAR_F64: f64 = 2_251_799_813_685_248.0;
/// `1.5·2²³`, the same for f32 and `|x| < 2²²`.
const ROUND_F32: f32 = 12_582_912.0;

/// `(floor(x), floor(x) as i64)` for `|x| < 2⁵¹` (unchecked): round to an
/// integer by adding and subtracting `1.5·2⁵²`, step down where that rounded
/// up, and read the integer from the mantissa of `floor(x) + 1.5·2⁵²` (which
/// holds `floor(x) + 2⁵¹`). No libm call (x86-64 before SSE4.1 has no rounding
/// instruction) and no saturating `as i64` (a compare and two selects).
#[inline(always)]
fn floor_near(x: f64) -> (f64, i64) {
    let r = (x + ROUND_F64) - ROUND_F64;
    let f = r - if r > x { 1.0 } else { 0.0 };
    let k = (f + ROUND_F64).to_bits().wrapping_sub(ROUND_F64.to_bits()) as i64;
    (f, k)
}

/// `floor(x)` by [`floor_near`]; exact for every `x`; NaN gives NaN.
#[inline(always)]
pub fn floor64(x: f64) -> f64 {
    floor_i64(x).0
}

/// `(floor(x), floor(x) as i64)`: [`floor_near`] for `|x| < 2⁵¹`, else (never
/// on the hot path) `x.floor()` and its saturating conversion; NaN gives
/// `(NaN, 0)`.
#[inline(always)]
pub fn floor_i64(x: f64) -> (f64, i64) {
    if !(x.abs() < NEAR_F64) {
        let f = x.floor();
        return (f, f as i64);
    }
    floor_near(x)
}

/// `(floor(x) mod n, x − floor(x))`: the cell of a periodic lattice of `n`
/// cells (`n = 0` counts as 1) holding `x`, and the fraction in `[0, 1)`,
/// both from one floor and exact in f64. Non-finite `x` gives `(0, 0)`.
#[inline(always)]
pub fn floor_mod(x: f64, n: u32) -> (u32, f64) {
    if !(x.abs() < NEAR_F64) {
        return floor_mod_far(x, n);
    }
    let (f, i) = floor_near(x);
    let n = i64::from(n.max(1));
    // arguments usually lie in one period already: skip the 64-bit division
    let i = if (0..n).contains(&i) {
        i
    } else {
        i.rem_euclid(n)
    };
    (i as u32, x - f)
}

/// [`floor_mod`] for `|x| ≥ 2⁵¹` and non-finite `x`.
#[cold]
fn floor_mod_far(x: f64, n: u32) -> (u32, f64) {
    if !x.is_finite() {
        return (0, 0.0);
    }
    let f = x.floor();
    (f.rem_euclid(f64::from(n.max(1))) as u32, x - f)
}

/// `round(x)` (half away from zero) without a libm call, for `|x| < 2³¹`.
#[inline(always)]
pub fn round32(x: f32) -> f32 {
    (x + 0.5f32.copysign(x)) as i32 as f32
}

/// `x` rounded to the nearest integer (ties to even) and that integer, for
/// `|x| < 2²²`: `s = x + 1.5·2²³` holds the integer in its low mantissa bits.
/// Four instructions, no conversion.
#[inline(always)]
pub fn round_even32(x: f32) -> (f32, i32) {
    let s = x + ROUND_F32;
    (
        s - ROUND_F32,
        s.to_bits().wrapping_sub(ROUND_F32.to_bits()) as i32,
    )
}

/// `(sin x, cos x)` for `|x| < 2²¹` (absolute error ~3e-7 plus the rounding
/// of `x` itself).
#[inline(always)]
pub fn sin_cos_any(x: f32) -> (f32, f32) {
    // reduce to [−π, π], then half angle h ∈ [−π/2, π/2]
    let r = x - TAU * round_even32(x * (1.0 / TAU)).0;
    let r = r.clamp(-PI, PI);
    let (s, c) = sin_cos_small(0.5 * r);
    (2.0 * s * c, 1.0 - 2.0 * s * s)
}

/// `2^y` for `|y| < 126`: `2^round(y)` times the degree-6 Taylor polynomial
/// of `2^f = e^(f ln 2)`, `|f| ≤ 1/2` (relative error ≤ 2e-7). `round(y)` is
/// read as in [`round_even32`]; its bits shifted left by 23, plus 127, are
/// the exponent field of `2^round(y)`.
#[inline(always)]
pub fn exp2(y: f32) -> f32 {
    exp2_in_range(y.clamp(-125.0, 125.0))
}

/// [`exp2`] without the clamp, for callers that know `|y| ≤ 125` (two
/// compares off the dependency chain).
#[inline(always)]
pub fn exp2_in_range(y: f32) -> f32 {
    debug_assert!(y.abs() <= 125.0 || y.is_nan(), "exp2_in_range({y})");
    let s = y + ROUND_F32;
    let f = y - (s - ROUND_F32);
    // the mantissa of s holds round(y) + 2²²; 2²²·2²³ wraps out of the u32
    let scale = f32::from_bits(s.to_bits().wrapping_add(127) << 23);
    // 2^f = Σ (f ln 2)ᵏ/k!, coefficients ln2ᵏ/k! (no multiply by ln 2 first)
    let f2 = f * f;
    let p = (1.0 + f * std::f32::consts::LN_2)
        + f2 * (0.240_226_5 + f * 0.055_504_11)
        + f2 * f2 * (0.009_618_129 + f * 0.001_333_355_8 + f2 * 0.000_154_035_3);
    p * scale
}

/// `e^x` for `|x| ≤ 1`: the Taylor polynomial to x¹⁰ (relative error
/// ≤ 1.1e-7 on `[−1, 1]`, the last term omitted is `e/11!`), Estrin
/// evaluation, no range reduction.
#[inline(always)]
pub fn exp_unit(x: f32) -> f32 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p01 = 1.0 + x;
    let p23 = 0.5 + x * (1.0 / 6.0);
    let p45 = 1.0 / 24.0 + x * (1.0 / 120.0);
    let p67 = 1.0 / 720.0 + x * (1.0 / 5040.0);
    let p89 = 1.0 / 40_320.0 + x * (1.0 / 362_880.0);
    let p10 = 1.0 / 3_628_800.0;
    (p01 + x2 * p23) + x4 * (p45 + x2 * p67) + x8 * (p89 + x2 * p10)
}

/// `log2 x` for finite `x > 0` (absolute error ≤ 1e-7 plus rounding): exponent
/// bits plus `2/ln 2·atanh t`, `t = (m − 1)/(m + 1)`, `m ∈ [√½, √2)`.
#[inline(always)]
pub fn log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - 127;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    // m > √2: halve m, bump e (arithmetic, not a branch: it is a coin toss)
    let big = m > std::f32::consts::SQRT_2;
    let m = m * (1.0 - 0.5 * f32::from(u8::from(big)));
    let e = e + i32::from(big);
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    let s = t * (1.0 + t2 * (1.0 / 3.0 + t2 * (1.0 / 5.0 + t2 * (1.0 / 7.0 + t2 * (1.0 / 9.0)))));
    e as f32 + s * (2.0 * std::f32::consts::LOG2_E)
}

#[cfg(test)]
mod tests {
    #[test]
    fn exp2_and_log2_match_std() {
        for i in 0..4000 {
            let y = -20.0 + 40.0 * i as f32 / 4000.0;
            let (a, b) = (super::exp2(y), y.exp2());
            assert!((a - b).abs() <= 3e-7 * b, "exp2({y}): {a} vs {b}");
            let x = 1e-6 + i as f32 * 0.0137;
            assert!(
                (super::log2(x) - x.log2()).abs() < 3e-7 * (1.0 + x.log2().abs()),
                "log2({x})"
            );
        }
    }

    use super::*;

    #[test]
    fn exp_unit_matches_std() {
        let mut worst = 0.0f64;
        for i in 0..=20_000 {
            let x = -1.0 + 2.0 * i as f32 / 20_000.0;
            let e = f64::from(x).exp();
            worst = worst.max((f64::from(exp_unit(x)) - e).abs() / e);
        }
        assert!(worst < 2.5e-7, "relative error {worst}");
    }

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
    fn floor_and_round_match_std() {
        for i in -3000..3000 {
            let x = i as f64 * 0.37 + 1e-9 * i as f64;
            assert_eq!(floor64(x), x.floor(), "{x}");
            let y = i as f32 * 0.25;
            assert_eq!(round32(y), y.round(), "{y}");
        }
        assert_eq!(floor64(-0.0), 0.0);
        assert!(floor64(f64::NAN).is_nan());
        for x in [
            -0.5,
            0.5,
            -1e-300,
            1.0 - f64::EPSILON,
            -1.0 - f64::EPSILON,
            2.5,
            -2.5,
            4503599627370495.5,
            -4503599627370495.5,
            2_251_799_813_685_247.5,
            1e300,
            -1e300,
            f64::INFINITY,
        ] {
            assert_eq!(floor64(x), x.floor(), "{x}");
            assert_eq!(floor_i64(x), (x.floor(), x.floor() as i64), "{x}");
        }
        for i in -3000..3000 {
            let x = i as f64 * 0.37 + 1e-9 * i as f64;
            assert_eq!(floor_i64(x), (x.floor(), x.floor() as i64), "{x}");
        }
        for i in -3000..3000 {
            let x = i as f32 * 0.37;
            let (r, k) = round_even32(x);
            assert_eq!(r, x.round_ties_even(), "{x}");
            assert_eq!(k, r as i32);
        }
        for (x, n, want) in [
            (7.25, 5, (2, 0.25)),
            (-0.75, 5, (4, 0.25)),
            (-10.0, 5, (0, 0.0)),
            (3.5, 0, (0, 0.5)),
            (4503599627370495.5, 10, (5, 0.5)),
            (f64::NAN, 5, (0, 0.0)),
            (f64::NEG_INFINITY, 5, (0, 0.0)),
        ] {
            assert_eq!(floor_mod(x, n), want, "floor_mod({x}, {n})");
        }
        assert_eq!(round_even32(2.5), (2.0, 2));
        assert_eq!(round_even32(-2.5), (-2.0, -2));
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
