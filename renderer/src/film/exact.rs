//! Exact, order-independent pixel sums in `i128` fixed point.
//!
//! A pixel's value is `Σ w·L / Σ w` over the samples splatted into it
//! ([`super`]). Floating-point addition is not associative, so a sum taken
//! in another order (other threads, other tiles, the samples split into
//! passes rendered on other machines, a render resumed from a file) would
//! differ in its last bits. Here every term is an integer:
//! - each channel of a sample's radiance is rounded once to a multiple of
//!   2⁻⁴⁴: `L̂ = ⌊|L|·2⁴⁴⌋·sign(L)` ([`radiance`]);
//! - each filter weight `w = w(dx)·w(dy)` (the `f32` product, in [−1, 1]:
//!   `mitchell` and `lanczos` have negative lobes) is rounded to a multiple
//!   of 2⁻²⁴: `ŵ = ⌊w·2²⁴ + ½⌋` ([`weight`]);
//! - the pixel sums `Σ ŵ·L̂` (units of 2⁻⁶⁸) and `Σ ŵ` (units of 2⁻²⁴) are
//!   integer products and integer additions.
//!
//! Integer addition is associative and commutative, so **any split of the
//! samples, summed in any order, gives the same bits**: the contract behind
//! `render --pass`, `--tile`, `merge` and `--resume` ([`crate::render`]).
//! Rounding the radiance once per sample, not once per splat, keeps the
//! cost of a splat to one `i128 × u32` product per channel.
//!
//! Range and precision:
//! - radiance is exact to 2⁻⁴⁴ ≈ 5.7·10⁻¹⁴ per sample (as fine as `f32`
//!   itself down to 10⁻⁶), and a sample's channel is clamped at
//!   `2⁴⁰` ≈ 1.1·10¹² (counted, see [`RadianceRounding`]);
//! - weights are exact to 2⁻²⁴ (`f32` resolution at 1); Mitsuba 3 itself
//!   reads its filters from a table of 32 values per radius;
//! - a pixel's sum holds `2¹²⁷⁻⁶⁸ = 2⁵⁹` ≈ 5.8·10¹⁷ of weighted radiance
//!   (2¹⁹ samples at the clamp) before it would wrap; [`is_saturated`]
//!   reports sums within a factor four of that.
//!
//! The developed value divides the two sums in `f64` ([`ratio`]). The same
//! idea (a long fixed-point accumulator, Kulisch 1971) underlies
//! reproducible summation such as ReproBLAS (Demmel and Nguyen, "Parallel
//! reproducible summation", IEEE TC 64(7), 2015).

/// Fraction bits of a rounded radiance `L̂`.
pub const RADIANCE_BITS: u32 = 44;

/// Fraction bits of a rounded weight `ŵ`.
pub const WEIGHT_BITS: u32 = 24;

/// Largest magnitude of a radiance channel, `2⁴⁰`, in units of 2⁻⁴⁴.
const MAX_RADIANCE: i128 = 1 << (40 + RADIANCE_BITS);

/// The running sums of one pixel: `Σ ŵ·R̂, Σ ŵ·Ĝ, Σ ŵ·B̂` (units of
/// 2⁻⁶⁸) and `Σ ŵ` (units of 2⁻²⁴).
pub type Sums = [i128; 4];

/// Counts radiance clamped by [`radiance`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RadianceRounding {
    /// Channels whose magnitude exceeded 2⁴⁰ (or was infinite).
    pub clamped: u64,
}

/// `x` rounded to a multiple of 2⁻⁴⁴ (toward zero), in those units,
/// clamped to `±2⁴⁰` (counted in `r`); 0 for NaN.
///
/// Read from the bits: `x = m·2^(e−150)` with the 24-bit mantissa `m`
/// (implicit bit set) and biased exponent `e`, so `x·2⁴⁴ = m·2^(e−106)`.
/// Zero and subnormals (`e = 0`) lie far below the unit and give 0.
#[inline]
pub fn radiance(x: f32, r: &mut RadianceRounding) -> i128 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32;
    let m = ((bits & 0x007f_ffff) | 0x0080_0000) as i128;
    let shift = e - 106;
    let mag = if shift >= 0 {
        // m·2^shift < 2^(24+shift); at shift ≥ 61 it is ≥ 2⁸⁴ = MAX_RADIANCE
        if shift >= 61 {
            if e == 0xff && bits & 0x007f_ffff != 0 {
                return 0;
            }
            r.clamped += 1;
            MAX_RADIANCE
        } else {
            m << shift
        }
    } else if shift > -24 {
        m >> -shift
    } else {
        0
    };
    // radiance is non-negative in practice: a predictable branch
    if (bits as i32) < 0 {
        -mag
    } else {
        mag
    }
}

/// A filter weight `w ∈ [−1, 1]` rounded to the nearest multiple of 2⁻²⁴,
/// in those units (the cast saturates outside, which no filter reaches).
#[inline]
pub fn weight(w: f32) -> i32 {
    debug_assert!((-1.0..=1.0).contains(&w), "filter weight {w}");
    // w·2²⁴ is exact in f32; adding ½ and flooring rounds to nearest (ties up)
    (w * (1u32 << WEIGHT_BITS) as f32 + 0.5).floor() as i32
}

/// Adds one splat, the rounded radiance `l` with the rounded weight `w`.
#[inline]
pub fn splat(acc: &mut Sums, l: &[i128; 3], w: i32) {
    let wi = w as i128;
    acc[0] = acc[0].wrapping_add(l[0].wrapping_mul(wi));
    acc[1] = acc[1].wrapping_add(l[1].wrapping_mul(wi));
    acc[2] = acc[2].wrapping_add(l[2].wrapping_mul(wi));
    acc[3] = acc[3].wrapping_add(wi);
}

/// Adds `a` into `acc`. Integer addition modulo 2¹²⁸ is associative and
/// commutative, so the result never depends on the order.
#[inline]
pub fn add(acc: &mut Sums, a: &Sums) {
    for c in 0..4 {
        acc[c] = acc[c].wrapping_add(a[c]);
    }
}

/// Whether any of the sums came within a factor four of wrapping
/// (`|s| ≥ 2¹²⁵`): the pixel summed implausibly much radiance.
pub fn is_saturated(s: &Sums) -> bool {
    s.iter().any(|&v| v.unsigned_abs() >= 1u128 << 125)
}

/// `v · 2^-bits` as `f64` (rounded to nearest).
#[inline]
fn to_f64(v: i128, bits: u32) -> f64 {
    v as f64 * (-(bits as f64)).exp2()
}

/// The developed pixel `(Σ ŵ·L̂) / Σ ŵ`, per channel; black where `Σ ŵ = 0`
/// (no sample reached the pixel). A negative `Σ ŵ` (possible with negative
/// filter lobes) divides too, as Mitsuba's `hdrfilm` does.
#[inline]
pub fn ratio(s: &Sums) -> [f32; 3] {
    if s[3] == 0 {
        return [0.0; 3];
    }
    let w = to_f64(s[3], WEIGHT_BITS);
    [0, 1, 2].map(|c| (to_f64(s[c], RADIANCE_BITS + WEIGHT_BITS) / w) as f32)
}

/// The four 32-bit words of `v`, least significant first (the layout of
/// the sum channels of part files).
#[inline]
pub fn to_words(v: i128) -> [u32; 4] {
    let u = v as u128;
    [0, 1, 2, 3].map(|k| (u >> (32 * k)) as u32)
}

/// The inverse of [`to_words`].
#[inline]
pub fn from_words(w: [u32; 4]) -> i128 {
    (0..4).fold(0u128, |acc, k| acc | ((w[k] as u128) << (32 * k))) as i128
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Pcg32;

    /// `x·2⁴⁴` truncated, by way of `f64` (which holds every `f32`
    /// exactly) and Rust's float-to-integer cast: an independent path.
    fn reference(x: f32) -> i128 {
        (x as f64 * 2f64.powi(44)).trunc() as i128
    }

    #[test]
    fn radiance_is_truncated_exactly() {
        let mut r = RadianceRounding::default();
        for x in [
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            0.5,
            3.25,
            1e-12,
            2f32.powi(-44),
            2f32.powi(-45),
            1.5 * 2f32.powi(-44),
            1e6,
            -7.0e9,
            2f32.powi(39) * 1.999,
        ] {
            assert_eq!(radiance(x, &mut r), reference(x), "{x:e}");
        }
        assert_eq!(r.clamped, 0);
        let mut rng = Pcg32::new(9, 1);
        for _ in 0..100_000 {
            // random bit patterns over the finite range below the clamp
            let x = f32::from_bits(rng.next_u32());
            if !x.is_finite() || x.abs() >= 2f32.powi(40) {
                continue;
            }
            assert_eq!(radiance(x, &mut r), reference(x), "{x:e}");
        }
        assert_eq!(r.clamped, 0);
        assert_eq!(radiance(f32::INFINITY, &mut r), MAX_RADIANCE);
        assert_eq!(radiance(-3e30, &mut r), -MAX_RADIANCE);
        assert_eq!(radiance(2f32.powi(40), &mut r), MAX_RADIANCE);
        assert_eq!(r.clamped, 3, "2⁴⁰ itself counts: it is the limit");
        assert_eq!(radiance(f32::NAN, &mut r), 0);
    }

    #[test]
    fn weights_round_to_nearest() {
        assert_eq!(weight(1.0), 1 << 24);
        assert_eq!(weight(0.0), 0);
        assert_eq!(weight(0.25), 1 << 22);
        assert_eq!(weight(1.4 * 2f32.powi(-24)), 1);
        assert_eq!(weight(0.6 * 2f32.powi(-24)), 1);
        assert_eq!(weight(0.4 * 2f32.powi(-24)), 0);
        assert_eq!(weight(-0.25), -(1 << 22));
        assert_eq!(weight(-0.4 * 2f32.powi(-24)), 0);
        assert_eq!(weight(-0.6 * 2f32.powi(-24)), -1);
        assert_eq!(weight(-1.0), -(1 << 24));
        let mut rng = Pcg32::new(5, 5);
        for _ in 0..10_000 {
            let w = rng.next_f32();
            let err = (weight(w) as f64 * 2f64.powi(-24) - w as f64).abs();
            assert!(err <= 2f64.powi(-25), "{w}");
        }
    }

    #[test]
    fn any_order_gives_the_same_sum() {
        // Splats spanning 20 orders of magnitude, whose f32 sum depends on
        // the order, give one integer sum in every order.
        let mut rng = Pcg32::new(4, 2);
        let mut r = RadianceRounding::default();
        let splats: Vec<(f32, f32)> = (0..5000)
            .map(|_| ((rng.next_f32() * 66.0 - 30.0).exp2(), rng.next_f32()))
            .collect();
        let sum = |list: &[(f32, f32)], r: &mut RadianceRounding| {
            let mut acc = [0i128; 4];
            for &(l, w) in list {
                let q = radiance(l, r);
                splat(&mut acc, &[q, q, q], weight(w));
            }
            acc
        };
        let forward = sum(&splats, &mut r);
        let mut reversed = splats.clone();
        reversed.reverse();
        let backward = sum(&reversed, &mut r);
        let mut halves = sum(&splats[..1234], &mut r);
        add(&mut halves, &sum(&splats[1234..], &mut r));
        assert_eq!(forward, backward);
        assert_eq!(forward, halves);
        assert_eq!(r.clamped, 0);
        let f32_fwd: f32 = splats.iter().map(|&(l, w)| l * w).sum();
        let f32_bwd: f32 = splats.iter().rev().map(|&(l, w)| l * w).sum();
        assert_ne!(
            f32_fwd.to_bits(),
            f32_bwd.to_bits(),
            "the test needs values whose float sum depends on the order"
        );
        // ... and it is the weighted sum up to the rounding of each term:
        // compared with an f64 sum, whose own error is at most n·2⁻⁵³·Σ
        // (Higham, Accuracy and Stability, eq. 4.4)
        let n = splats.len() as f64;
        let approx: f64 = splats.iter().map(|&(l, w)| l as f64 * w as f64).sum();
        let max_l = splats.iter().map(|s| s.0 as f64).fold(0.0, f64::max);
        let err = (to_f64(forward[0], 68) - approx).abs();
        let bound =
            n * (2f64.powi(-44) + max_l * 2f64.powi(-25)) + (n + 1.0) * 2f64.powi(-53) * approx;
        assert!(err <= bound, "{err:e} > {bound:e}");
    }

    #[test]
    fn words_round_trip_and_range() {
        for v in [
            0i128,
            1,
            -1,
            i128::MAX,
            i128::MIN,
            0x1234_5678_9abc_def0_1122,
        ] {
            assert_eq!(from_words(to_words(v)), v);
        }
        let mut r = RadianceRounding::default();
        let big = radiance(2f32.powi(40), &mut r);
        let mut s: Sums = [0; 4];
        for _ in 0..(1 << 16) {
            splat(&mut s, &[big, 0, 0], weight(1.0));
        }
        assert!(!is_saturated(&s), "2¹⁶ samples at the clamp fit");
        for _ in 0..(1 << 17) {
            splat(&mut s, &[big, 0, 0], weight(1.0));
        }
        assert!(is_saturated(&s), "2¹⁷ more come near the range");
        let q = |x: f32| radiance(x, &mut RadianceRounding::default());
        let mut a: Sums = [0; 4];
        splat(&mut a, &[q(3.0), q(1.5), 0], weight(0.5));
        splat(&mut a, &[q(1.0), q(0.5), 0], weight(0.5));
        assert_eq!(ratio(&a), [2.0, 1.0, 0.0]);
        assert_eq!(ratio(&[5, 5, 5, 0]), [0.0; 3]);
    }
}
