//! The test of the test: synthetic Monte Carlo renders with a known
//! expectation, heavy-tailed sample values and a reconstruction filter that
//! correlates neighbouring pixels. Renders that agree by construction must
//! be called consistent at about the nominal rate or less; a 2 % change of
//! one region, a biased image and a noisier renderer must be called differs.

use super::*;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// The expected image: a horizontal ramp with a bright square and a dark corner.
fn truth(w: u32, h: u32) -> Image {
    let mut img = Image::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let mut v = 0.1 + 0.8 * x as f32 / w as f32;
            if (10..20).contains(&x) && (8..18).contains(&y) {
                v = 3.0;
            }
            if x + y < 6 {
                v = 0.0;
            }
            img.pixels[(y * w + x) as usize] = Vec3::new(v, 0.6 * v, 0.3 * v + 0.05);
        }
    }
    img
}

/// Noise of the synthetic renderer: a sample is the expected value times
/// a multiplier of mean 1, log-normal (σ = `spread`) except for fireflies
/// of 100× the mean drawn with probability `fireflies` (at 10⁻³ and spread
/// 0.6 they carry over half the variance).
#[derive(Clone, Copy)]
struct Noise {
    spread: f64,
    fireflies: f64,
}

const HEAVY: Noise = Noise {
    spread: 0.6,
    fireflies: 1e-3,
};

fn xi(rng: &mut SmallRng, n: Noise) -> f32 {
    let u: f64 = rng.random();
    if u < n.fireflies {
        return 100.0;
    }
    // Box-Muller normal.
    let (a, b): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
    let g = (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos();
    let body = (1.0 - 100.0 * n.fireflies) / (1.0 - n.fireflies);
    (body * (n.spread * g - 0.5 * n.spread * n.spread).exp()) as f32
}

/// Mitsuba's default reconstruction filter: a Gaussian of σ = 0.5 px
/// truncated (and shifted to 0) at radius 2.
fn gaussian(d: f32) -> f32 {
    ((-2.0 * d * d).exp() - (-8.0f32).exp()).max(0.0)
}

/// A render of `expect` at `spp`: every sample jittered in its pixel and
/// splatted with [`gaussian`] onto the pixels within 2 px (as a film does).
fn render(expect: &Image, spp: u32, noise: Noise, rng: &mut SmallRng) -> Image {
    let (w, h) = (expect.width as i32, expect.height as i32);
    let mut acc = vec![Vec3::ZERO; (w * h) as usize];
    let mut wsum = vec![0.0f32; (w * h) as usize];
    for py in 0..h {
        for px in 0..w {
            let e = expect.pixels[(py * w + px) as usize];
            for _ in 0..spp {
                let sx = px as f32 + rng.random::<f32>();
                let sy = py as f32 + rng.random::<f32>();
                let v = e * xi(rng, noise);
                for qy in (py - 2).max(0)..=(py + 2).min(h - 1) {
                    let wy = gaussian(qy as f32 + 0.5 - sy);
                    for qx in (px - 2).max(0)..=(px + 2).min(w - 1) {
                        let wt = wy * gaussian(qx as f32 + 0.5 - sx);
                        if wt > 0.0 {
                            let j = (qy * w + qx) as usize;
                            acc[j] += v * wt;
                            wsum[j] += wt;
                        }
                    }
                }
            }
        }
    }
    Image {
        width: w as u32,
        height: h as u32,
        pixels: acc
            .iter()
            .zip(&wsum)
            .map(|(a, s)| *a / s.max(1e-12))
            .collect(),
    }
}

/// Noise of a smooth diffuse scene: no fireflies.
const MILD: Noise = Noise {
    spread: 0.4,
    fireflies: 0.0,
};

const W: u32 = 48;
const H: u32 = 40;

fn criterion(alpha: f64) -> Criterion {
    Criterion {
        alpha,
        ..Criterion::default()
    }
}

#[test]
fn agreeing_renders_rarely_differ_and_the_bias_z_is_standard() {
    let t = truth(W, H);
    let mut rng = SmallRng::seed_from_u64(1);
    let trials = 240;
    let (mut fa_001, mut fa_01, mut fa_05, mut ratio_alarms, mut zs) = (0, 0, 0, 0, Vec::new());
    let mut ratios = Vec::new();
    for _ in 0..trials {
        let r: Vec<Image> = (0..4).map(|_| render(&t, 16, HEAVY, &mut rng)).collect();
        let c = test_consistency(
            Side::pair(&r[0], &r[1], 16.0),
            Side::pair(&r[2], &r[3], 16.0),
            &criterion(0.05),
        )
        .unwrap();
        if c.p_family < 0.001 {
            fa_001 += 1;
        }
        if c.p_family < 0.01 {
            fa_01 += 1;
        }
        if c.p_family < 0.05 {
            fa_05 += 1;
        }
        for ch in &c.bias.channels {
            zs.push(ch.diff / ch.sigma);
        }
        ratios.push(c.error_ratio.unwrap());
        if c.error_ratio_exceeds() {
            ratio_alarms += 1;
        }
    }
    eprintln!(
        "{trials} trials: false alarms {fa_001} at α = 0.001, {fa_01} at 0.01, {fa_05} at 0.05; \
         error ratio above 1.15 (α = 0.05) {ratio_alarms}"
    );
    // Binomial(240, 0.05): P(X ≥ 25) < 2e-4; Binomial(240, 0.01): P(X ≥ 9) < 2e-4.
    assert!(fa_05 < 25, "{fa_05} of {trials} false alarms at α = 0.05");
    assert!(fa_01 < 9, "{fa_01} of {trials} false alarms at α = 0.01");
    // Equal noise: the error ratio is 1, significantly above 1.15 at α = 0.05 rarely.
    assert!(ratio_alarms < 25, "{ratio_alarms} error-ratio alarms");
    // ln(ratio)/σ_ln is about standard too (σ_ln is not underestimated).
    let lz: Vec<f64> = ratios.iter().map(|r| r.ratio.ln() / r.log_sigma).collect();
    let lvar = lz.iter().map(|z| z * z).sum::<f64>() / lz.len() as f64;
    eprintln!("Var(ln ratio/σ_ln) = {lvar:.3}");
    assert!(lvar < 2.0, "Var(ln ratio/σ) = {lvar}");
    // The global bias over its estimated standard error is ~N(0, 1): its
    // variance over the trials checks σ (filter correlation included).
    let var = zs.iter().map(|z| z * z).sum::<f64>() / zs.len() as f64;
    eprintln!("Var(bias/σ) = {var:.3}");
    assert!((0.7..1.4).contains(&var), "Var(bias/σ) = {var}");
}

#[test]
fn ignoring_the_filter_correlation_would_underestimate_the_noise() {
    // The same check with κ forced to 1 fails: the correction is needed.
    let t = truth(W, H);
    let mut rng = SmallRng::seed_from_u64(2);
    let r: Vec<Image> = (0..2).map(|_| render(&t, 16, HEAVY, &mut rng)).collect();
    let noise = Side::pair(&r[0], &r[1], 16.0).noise().unwrap();
    let corr = Correlation::estimate(&[noise], W, H);
    let k = corr.inflation(8, 8);
    // The filter spreads each sample over about 2×2 pixels: the variance of a
    // block mean is well above the sum of pixel variances / k.
    assert!((1.3..4.0).contains(&k), "κ(8×8) = {k}");
    let white: Vec<DVec3> = (0..W * H)
        .map(|_| DVec3::splat(rng.random::<f64>() - 0.5))
        .collect();
    let uncorrelated = Correlation::estimate(&[white], W, H);
    let k0 = uncorrelated.inflation(8, 8);
    assert!((0.8..1.2).contains(&k0), "white noise κ = {k0}");
}

#[test]
fn a_two_percent_change_of_one_region_is_found_where_it_is() {
    let t = truth(64, 64);
    let mut changed = t.clone();
    for y in 32..64 {
        for x in 0..32 {
            changed.pixels[(y * 64 + x) as usize] *= 1.02;
        }
    }
    let mut rng = SmallRng::seed_from_u64(3);
    let (mut found, trials) = (0, 4);
    for _ in 0..trials {
        let a1 = render(&changed, 64, MILD, &mut rng);
        let a2 = render(&changed, 64, MILD, &mut rng);
        let b1 = render(&t, 64, MILD, &mut rng);
        let b2 = render(&t, 64, MILD, &mut rng);
        let c = test_consistency(
            Side::pair(&a1, &a2, 64.0),
            Side::pair(&b1, &b2, 64.0),
            &Criterion::default(),
        )
        .unwrap();
        if !c.consistent() {
            found += 1;
            // Every significant block that is not the whole image overlaps the
            // changed quadrant and is brighter on the test side.
            for b in c.significant.iter().filter(|b| b.scale < 64) {
                assert!(b.x < 32 && b.y + b.h > 32, "block {b:?} outside the change");
                assert!(b.channels[b.strongest()].diff > 0.0);
            }
            let map = significance_map(&c, &b1);
            let red = |x: u32, y: u32| {
                let p = map.get(x, y);
                p.x > 0.3 && p.x > 2.0 * p.z
            };
            assert!((32..64).any(|y| (0..32).any(|x| red(x, y))));
            assert!(!(0..32).any(|y| (32..64).any(|x| red(x, y))));
        }
    }
    assert_eq!(found, trials, "the 2 % change went unnoticed");
}

#[test]
fn a_biased_image_against_an_exact_reference_differs() {
    let t = truth(W, H);
    let mut rng = SmallRng::seed_from_u64(4);
    // The film's filter blurs edges: the exact reference is the expected
    // render, here one of 1024 spp (1/16 of the test's noise variance).
    let exact = render(&t, 1024, MILD, &mut rng);
    let biased: Image = Image {
        pixels: t.pixels.iter().map(|p| *p * 1.03).collect(),
        ..t.clone()
    };
    let a1 = render(&biased, 64, MILD, &mut rng);
    let a2 = render(&biased, 64, MILD, &mut rng);
    let c = test_consistency(
        Side::pair(&a1, &a2, 64.0),
        Side::Exact(&exact),
        &Criterion::default(),
    )
    .unwrap();
    assert!(!c.consistent());
    assert!(c.bias.significant.iter().all(|&s| s));
    assert!((c.bias.channels[0].relative() - 0.03).abs() < 0.01);
    assert!(c.error_ratio.is_none());
    // An unbiased pair against the same exact reference is consistent.
    let u1 = render(&t, 64, MILD, &mut rng);
    let u2 = render(&t, 64, MILD, &mut rng);
    let c = test_consistency(
        Side::pair(&u1, &u2, 64.0),
        Side::Exact(&exact),
        &Criterion::default(),
    )
    .unwrap();
    assert!(c.consistent(), "{:?}", c.reasons());
    // A tolerance of 5 % accepts the 3 % bias.
    let tol = Criterion {
        tolerance: 0.05,
        ..Criterion::default()
    };
    let c = test_consistency(Side::pair(&a1, &a2, 64.0), Side::Exact(&exact), &tol).unwrap();
    assert!(
        c.bias.significant.iter().all(|&s| !s),
        "3 % is within a 5 % tolerance"
    );
}

#[test]
fn a_noisier_renderer_fails_the_error_ratio() {
    let t = truth(W, H);
    let mut rng = SmallRng::seed_from_u64(5);
    // Log-normal spread 0.6 against 0.4: √((e^0.36 − 1)/(e^0.16 − 1)) = 1.57×
    // the relative RMSE.
    let noisy = Noise {
        spread: 0.6,
        fireflies: 0.0,
    };
    let a: Vec<Image> = (0..2).map(|_| render(&t, 16, noisy, &mut rng)).collect();
    let b: Vec<Image> = (0..2).map(|_| render(&t, 16, MILD, &mut rng)).collect();
    let c = test_consistency(
        Side::pair(&a[0], &a[1], 16.0),
        Side::pair(&b[0], &b[1], 16.0),
        &Criterion::default(),
    )
    .unwrap();
    let r = c.error_ratio.unwrap().ratio;
    assert!((1.4..1.75).contains(&r), "ratio {r}");
    assert!(!c.consistent());
    assert!(c.reasons().iter().any(|s| s.contains("error at equal spp")));
}

#[test]
fn unequal_spp_pairs_weigh_by_samples() {
    // A pair of 16 and 256 spp: the mean leans on the 256-spp render, and the
    // per-sample variance (hence the error ratio at equal spp) is that of
    // the renderer, whatever the spp.
    let t = truth(W, H);
    let mut rng = SmallRng::seed_from_u64(6);
    let a: Vec<Image> = (0..2).map(|_| render(&t, 16, MILD, &mut rng)).collect();
    let lo = render(&t, 16, MILD, &mut rng);
    let hi = render(&t, 256, MILD, &mut rng);
    let b = Side::Pair {
        first: &hi,
        second: &lo,
        spp: [256.0, 16.0],
    };
    let m = b.mean_image();
    let i = 100;
    let expect = (hi.pixels[i] * 256.0 + lo.pixels[i] * 16.0) / 272.0;
    assert!((m.pixels[i] - expect).abs().max_element() < 1e-5);
    let c = test_consistency(Side::pair(&a[0], &a[1], 16.0), b, &Criterion::default()).unwrap();
    let r = c.error_ratio.unwrap().ratio;
    assert!((0.85..1.15).contains(&r), "ratio {r}");
    assert!(c.consistent(), "{:?}", c.reasons());
}

#[test]
fn bad_inputs_are_errors() {
    let a = Image::new(8, 8);
    let b = Image::new(8, 6);
    assert_eq!(
        test_consistency(
            Side::pair(&a, &a, 1.0),
            Side::Exact(&b),
            &Criterion::default()
        )
        .unwrap_err(),
        CompareError::Size(8, 8, 8, 6)
    );
    let mut nan = Image::new(8, 8);
    nan.pixels[8 * 3 + 5].y = f32::NAN;
    assert_eq!(
        test_consistency(
            Side::pair(&a, &nan, 1.0),
            Side::Exact(&a),
            &Criterion::default()
        )
        .unwrap_err(),
        CompareError::NonFinite {
            image: 1,
            x: 5,
            y: 3
        }
    );
    assert_eq!(
        test_consistency(Side::Exact(&a), Side::Exact(&a), &Criterion::default()).unwrap_err(),
        CompareError::NoNoise
    );
}

#[test]
fn student_t_tails_match_closed_forms() {
    // ν = 1 (Cauchy): p = 1 − 2/π·atan z; ν = 2: p = 1 − z/√(z² + 2);
    // large ν: the normal, p(1.959964) = 0.05.
    for z in [0.3, 1.0, 2.5, 10.0, 300.0] {
        let cauchy = 1.0 - 2.0 / std::f64::consts::PI * f64::atan(z);
        assert!(
            (t_two_sided(z, 1.0) / cauchy - 1.0).abs() < 1e-6,
            "ν=1 z={z}"
        );
        let t2 = 1.0 - z / (z * z + 2.0).sqrt();
        assert!((t_two_sided(z, 2.0) / t2 - 1.0).abs() < 1e-6, "ν=2 z={z}");
    }
    assert!((t_two_sided(1.959_964, 1e6) - 0.05).abs() < 1e-6);
    assert!((t_two_sided(1.959_964, 5e3) - 0.05).abs() < 1e-3);
    assert_eq!(t_two_sided(0.0, 3.0), 1.0);
}

#[test]
fn splits_merge_short_remainders() {
    assert_eq!(splits(19, 8), vec![(0, 8), (8, 19)]);
    assert_eq!(splits(20, 8), vec![(0, 8), (8, 16), (16, 20)]);
    assert_eq!(splits(21, 8), vec![(0, 8), (8, 16), (16, 21)]);
    assert_eq!(splits(5, 8), vec![(0, 5)]);
    assert_eq!(splits(16, 8), vec![(0, 8), (8, 16)]);
}
