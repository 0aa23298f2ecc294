//! Chi-square goodness-of-fit test of a BSDF's `sample` against its `pdf`
//! (Mitsuba 3's `ChiSquareTest` design) and the chi-square distribution.
//!
//! - The whole sphere of `wi` is cut into an area-preserving grid of
//!   `theta_res × phi_res` cells in `(cos θ, φ)`.
//! - Observed counts: `sample_count` calls of `sample(wo, u_lobe, u)` with
//!   seeded uniform numbers; delta lobes and failed samples go to one extra
//!   "missing mass" bin.
//! - Expected counts: `pdf(wo, ·)` integrated over each cell by composite
//!   Simpson quadrature, refined per cell (4 → 8 → … → 128 intervals a side)
//!   until two orders agree to 1e-4, then one Richardson step; the missing-mass bin expects `N·(1 − ∫pdf)`.
//! - Cells expecting fewer than 5 are pooled; a sample in a cell whose
//!   expected count is 0 fails the test outright.
//! - p-value from the regularised upper incomplete gamma function; reject at
//!   significance `α` with Šidák correction `1 − (1 − α)^(1/tests)`.

use crate::bsdf::Bsdf;
use crate::math::Pcg32;
use glam::{Vec2, Vec3};
use std::f64::consts::PI;

/// Configuration of one chi-square test.
#[derive(Clone, Debug)]
pub struct Chi2Test {
    /// Cells in `cos θ` over `[−1, 1]`.
    pub theta_res: usize,
    /// Cells in `φ` over `[0, 2π)`.
    pub phi_res: usize,
    /// Number of `sample` calls.
    pub sample_count: usize,
    /// Seed of the PCG32 stream that drives `sample`.
    pub seed: u64,
    /// Cells expecting fewer than this are pooled (5, the usual rule).
    pub min_expected: f64,
}

/// Outcome of a chi-square test.
#[derive(Clone, Debug)]
pub struct Chi2Result {
    /// The χ² statistic over the pooled cells.
    pub statistic: f64,
    /// Degrees of freedom (cells after pooling, minus one).
    pub dof: usize,
    /// Probability of a statistic at least this large if `sample` follows `pdf`.
    pub p_value: f64,
    /// Number of cells merged into the pooled cell.
    pub pooled_cells: usize,
    /// Samples that landed in cells whose integrated pdf is zero.
    pub zero_pdf_samples: usize,
    /// `∫ pdf` over the sphere (1 minus the delta lobes' probability).
    pub pdf_integral: f64,
    /// Samples that were `None`, delta, or not finite.
    pub missing_samples: usize,
    /// Samples whose reported `pdf` disagreed with `pdf(wo, wi)` by more than 1e-3 relative.
    pub pdf_mismatches: usize,
}

impl Chi2Result {
    /// Whether the test passes at `significance` (e.g. 0.01), Šidák-corrected
    /// for `test_count` tests.
    pub fn passes(&self, significance: f64, test_count: usize) -> bool {
        self.zero_pdf_samples == 0 && self.p_value >= sidak(significance, test_count)
    }
}

/// Šidák-corrected per-test significance: `1 − (1 − α)^(1/n)`.
pub fn sidak(significance: f64, test_count: usize) -> f64 {
    1.0 - (1.0 - significance).powf(1.0 / test_count.max(1) as f64)
}

/// Runs a chi-square test with the default grid (20 × 40 cells).
pub fn chi2_test(bsdf: &impl Bsdf, wo: Vec3, seed: u64, sample_count: usize) -> Chi2Result {
    Chi2Test::new(sample_count, seed).run(bsdf, wo)
}

fn direction(c: f64, phi: f64) -> Vec3 {
    let s = (1.0 - c * c).max(0.0).sqrt();
    Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, c as f32)
}

/// Composite Simpson over `[c0, c1] × [p0, p1]` with `n` intervals a side.
fn simpson2(f: &impl Fn(f64, f64) -> f64, c0: f64, c1: f64, p0: f64, p1: f64, n: usize) -> f64 {
    let (hc, hp) = ((c1 - c0) / n as f64, (p1 - p0) / n as f64);
    let w = |i: usize| {
        if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        }
    };
    let mut sum = 0.0;
    for i in 0..=n {
        let c = c0 + i as f64 * hc;
        let mut row = 0.0;
        for j in 0..=n {
            row += w(j) * f(c, p0 + j as f64 * hp);
        }
        sum += w(i) * row;
    }
    sum * hc * hp / 9.0
}

impl Chi2Test {
    /// A test with `sample_count` samples from stream `seed`, 20 × 40 cells.
    pub fn new(sample_count: usize, seed: u64) -> Self {
        Self {
            theta_res: 20,
            phi_res: 40,
            sample_count,
            seed,
            min_expected: 5.0,
        }
    }

    /// Sets the grid resolution.
    pub fn with_resolution(mut self, theta_res: usize, phi_res: usize) -> Self {
        self.theta_res = theta_res;
        self.phi_res = phi_res;
        self
    }

    fn cell(&self, w: Vec3) -> usize {
        let c = (w.z as f64).clamp(-1.0, 1.0);
        let i = (((c + 1.0) * 0.5 * self.theta_res as f64) as usize).min(self.theta_res - 1);
        let mut phi = (w.y as f64).atan2(w.x as f64);
        if phi < 0.0 {
            phi += 2.0 * PI;
        }
        let j = ((phi / (2.0 * PI) * self.phi_res as f64) as usize).min(self.phi_res - 1);
        i * self.phi_res + j
    }

    /// Histogram of `sample`: per cell counts and the missing-mass count.
    pub fn observed(&self, bsdf: &impl Bsdf, wo: Vec3) -> (Vec<f64>, usize, usize) {
        let mut obs = vec![0.0; self.theta_res * self.phi_res];
        let mut rng = Pcg32::new(self.seed, 0x5eed);
        let (mut missing, mut mismatches) = (0, 0);
        for _ in 0..self.sample_count {
            let ul = rng.next_f32();
            let u = Vec2::new(rng.next_f32(), rng.next_f32());
            match bsdf.sample(wo, ul, u) {
                Some(s)
                    if !s.lobe.has(crate::bsdf::BsdfFlags::DELTA)
                        && s.pdf > 0.0
                        && s.wi.is_finite()
                        && s.weight.is_finite() =>
                {
                    let p = bsdf.pdf(wo, s.wi);
                    if (p - s.pdf).abs() > 1e-3 * p.max(s.pdf) {
                        mismatches += 1;
                    }
                    obs[self.cell(s.wi)] += 1.0;
                }
                _ => missing += 1,
            }
        }
        (obs, missing, mismatches)
    }

    /// Expected counts: `N · ∫_cell pdf` by refined Simpson quadrature.
    pub fn expected(&self, bsdf: &impl Bsdf, wo: Vec3) -> Vec<f64> {
        let n = self.sample_count as f64;
        let f = |c: f64, phi: f64| bsdf.pdf(wo, direction(c, phi)) as f64;
        let mut exp = Vec::with_capacity(self.theta_res * self.phi_res);
        for i in 0..self.theta_res {
            let c0 = -1.0 + 2.0 * i as f64 / self.theta_res as f64;
            let c1 = -1.0 + 2.0 * (i + 1) as f64 / self.theta_res as f64;
            for j in 0..self.phi_res {
                let p0 = 2.0 * PI * j as f64 / self.phi_res as f64;
                let p1 = 2.0 * PI * (j + 1) as f64 / self.phi_res as f64;
                let mut k = 4;
                let mut prev = simpson2(&f, c0, c1, p0, p1, k);
                let value = loop {
                    k *= 2;
                    let cur = simpson2(&f, c0, c1, p0, p1, k);
                    // Richardson step for Simpson's h⁴ error
                    let extrapolated = cur + (cur - prev) / 15.0;
                    let err = (cur - prev).abs() * n;
                    if err <= 1e-4 * (cur * n).max(1.0) || k >= 128 {
                        break extrapolated;
                    }
                    prev = cur;
                };
                exp.push(value.max(0.0) * n);
            }
        }
        exp
    }

    /// Runs the test for one incident direction.
    pub fn run(&self, bsdf: &impl Bsdf, wo: Vec3) -> Chi2Result {
        let (mut obs, missing, pdf_mismatches) = self.observed(bsdf, wo);
        let mut exp = self.expected(bsdf, wo);
        let total: f64 = exp.iter().sum();
        let n = self.sample_count as f64;
        let pdf_integral = total / n;
        obs.push(missing as f64);
        exp.push((n - total).max(0.0));
        let (statistic, dof, pooled_cells, zero_pdf_samples) =
            chi2_statistic(&obs, &exp, self.min_expected);
        Chi2Result {
            statistic,
            dof,
            p_value: chi2_sf(statistic, dof as f64),
            pooled_cells,
            zero_pdf_samples,
            pdf_integral,
            missing_samples: missing,
            pdf_mismatches,
        }
    }
}

/// χ² statistic with low-expected cells pooled (Mitsuba's rule). Returns
/// `(statistic, dof, pooled_cells, samples_in_zero_cells)`.
pub fn chi2_statistic(obs: &[f64], exp: &[f64], min_expected: f64) -> (f64, usize, usize, usize) {
    let mut idx: Vec<usize> = (0..obs.len()).collect();
    idx.sort_by(|&a, &b| exp[a].total_cmp(&exp[b]));
    let (mut pooled_obs, mut pooled_exp, mut pooled_cells) = (0.0, 0.0, 0);
    let (mut stat, mut cells, mut zero) = (0.0, 0usize, 0usize);
    for &i in &idx {
        if exp[i] <= 0.0 {
            if obs[i] > 0.0 {
                zero += obs[i] as usize;
            }
            continue;
        }
        if exp[i] < min_expected || (pooled_exp > 0.0 && pooled_exp < min_expected) {
            pooled_obs += obs[i];
            pooled_exp += exp[i];
            pooled_cells += 1;
        } else {
            stat += (obs[i] - exp[i]).powi(2) / exp[i];
            cells += 1;
        }
    }
    if pooled_exp > 0.0 {
        stat += (pooled_obs - pooled_exp).powi(2) / pooled_exp;
        cells += 1;
    }
    (stat, cells.saturating_sub(1).max(1), pooled_cells, zero)
}

/// `ln Γ(x)` for `x > 0` (Lanczos, g = 7, 9 terms; ~1e-15 relative).
pub fn ln_gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection formula
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = G[0];
    let t = x + 7.5;
    for (i, g) in G.iter().enumerate().skip(1) {
        a += g / (x + i as f64);
    }
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// Regularised lower incomplete gamma `P(a, x)`.
pub fn gamma_p(a: f64, x: f64) -> f64 {
    1.0 - gamma_q(a, x)
}

/// Regularised upper incomplete gamma `Q(a, x) = Γ(a, x)/Γ(a)`: the series
/// for `x < a + 1`, Lentz's continued fraction otherwise (Numerical Recipes §6.2).
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let ln_pre = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        // Series for P
        let (mut ap, mut del) = (a, 1.0 / a);
        let mut sum = del;
        for _ in 0..100_000 {
            ap += 1.0;
            del *= x / ap;
            sum += del;
            if del.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        1.0 - sum * ln_pre.exp()
    } else {
        // Continued fraction for Q
        const FPMIN: f64 = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / FPMIN;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < FPMIN {
                d = FPMIN;
            }
            c = b + an / c;
            if c.abs() < FPMIN {
                c = FPMIN;
            }
            d = 1.0 / d;
            let del = d * c;
            h *= del;
            if (del - 1.0).abs() < 1e-16 {
                break;
            }
        }
        ln_pre.exp() * h
    }
}

/// Survival function of the χ² distribution with `dof` degrees of freedom.
pub fn chi2_sf(x: f64, dof: f64) -> f64 {
    gamma_q(0.5 * dof, 0.5 * x)
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::*;
    use crate::bsdf::testing::fixtures::Lambert;
    use crate::bsdf::{BsdfFlags, BsdfSample};
    use crate::math::Rgb;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

    #[test]
    fn gamma_functions_match_known_values() {
        assert!(close(ln_gamma(0.5), 0.5 * PI.ln(), 1e-13));
        assert!(close(ln_gamma(10.0), 362_880f64.ln(), 1e-13));
        assert!(close(ln_gamma(1.0).exp(), 1.0, 1e-13));
        assert!(close(ln_gamma(100.5), 361.435_540_467_777_6, 1e-13));
        assert!(close(ln_gamma(0.1), 2.252_712_651_734_206, 1e-12));
        // Q(1, x) = e^-x; Q(1/2, x) = erfc(√x)
        for x in [0.01, 0.5, 1.0, 3.0, 20.0, 100.0] {
            assert!(close(gamma_q(1.0, x), (-x).exp(), 1e-12), "{x}");
        }
        assert!(close(gamma_q(0.5, 1.0), 0.157_299_207_050_285_13, 1e-12));
        assert!(close(gamma_q(0.5, 4.0), 4.677_734_981_047_266e-3, 1e-11));
        // Q(3, x) = e^-x (1 + x + x²/2)
        let x = 2.5f64;
        assert!(close(
            gamma_q(3.0, x),
            (-x).exp() * (1.0 + x + x * x / 2.0),
            1e-12
        ));
        assert!(close(gamma_p(3.0, x) + gamma_q(3.0, x), 1.0, 1e-15));
        // χ² critical values (tables)
        assert!(close(chi2_sf(3.841_458_820_694_124, 1.0), 0.05, 1e-9));
        assert!(close(chi2_sf(23.209_251_158_954_36, 10.0), 0.01, 1e-9));
        assert!(close(chi2_sf(135.806_723_171_026_78, 100.0), 0.01, 1e-8));
        assert!(close(chi2_sf(1_000.0, 1_000.0), 0.494_052_853_829_24, 1e-9));
        assert!(chi2_sf(5000.0, 1000.0) < 1e-100);
        assert!(close(sidak(0.01, 1), 0.01, 1e-12));
        assert!(sidak(0.01, 10) < 0.01 / 9.9 && sidak(0.01, 10) > 0.01 / 10.0);
    }

    /// Samples a cosine hemisphere but claims a uniform hemisphere pdf.
    struct WrongPdf;

    impl Bsdf for WrongPdf {
        fn flags(&self) -> BsdfFlags {
            BsdfFlags::DIFFUSE_REFLECTION
        }
        fn eval(&self, _: Vec3, wi: Vec3) -> Rgb {
            Rgb::splat(if wi.z > 0.0 {
                wi.z / std::f32::consts::PI
            } else {
                0.0
            })
        }
        fn pdf(&self, _: Vec3, wi: Vec3) -> f32 {
            if wi.z > 0.0 {
                0.5 / std::f32::consts::PI
            } else {
                0.0
            }
        }
        fn sample(&self, wo: Vec3, ul: f32, u: Vec2) -> Option<BsdfSample> {
            Lambert.sample(wo, ul, u).map(|s| BsdfSample {
                pdf: 0.5 / std::f32::consts::PI,
                ..s
            })
        }
    }

    #[test]
    fn harness_accepts_lambert_and_rejects_wrong_pdf() {
        for (k, wo) in [Vec3::Z, Vec3::new(0.6, 0.0, -0.8)].into_iter().enumerate() {
            let r = chi2_test(&Lambert, wo, 1 + k as u64, 200_000);
            assert!(r.passes(0.01, 2), "{r:?}");
            assert!((r.pdf_integral - 1.0).abs() < 1e-3, "{r:?}");
            assert_eq!(r.pdf_mismatches, 0);
        }
        let r = chi2_test(&WrongPdf, Vec3::Z, 3, 200_000);
        assert!(!r.passes(0.01, 1), "wrong pdf accepted: {r:?}");
        // A sample where pdf integrates to zero is a hard failure
        let (_, _, _, zero) = chi2_statistic(&[3.0, 10.0], &[0.0, 13.0], 5.0);
        assert_eq!(zero, 3);
    }
}
