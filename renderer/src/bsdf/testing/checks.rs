//! Deterministic and Monte Carlo checks every BSDF should pass:
//! `eval`/`pdf`/`sample` consistency, reciprocity, energy (albedo ≤ 1, white
//! furnace) and a NaN sweep over grazing directions. Each returns
//! `Result<_, String>` with a message naming the first offending directions.

use crate::bsdf::Bsdf;
use crate::math::{luminance, warp, Pcg32, Rgb};
use glam::{Vec2, Vec3};

fn rel_close(a: f32, b: f32, rel: f32) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + 1e-7
}

/// A uniformly distributed direction on the sphere.
pub fn random_direction(rng: &mut Pcg32) -> Vec3 {
    warp::square_to_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32()))
}

/// For `n` samples from `wo`: the weight equals `eval/pdf`, the reported pdf
/// equals `pdf(wo, wi)` (both to `rel`), `wi` is unit, everything finite and
/// non-negative. Delta samples (pdf 0 or a delta lobe) are only checked for finiteness.
pub fn check_consistency(
    bsdf: &impl Bsdf,
    wo: Vec3,
    seed: u64,
    n: usize,
    rel: f32,
) -> Result<(), String> {
    let mut rng = Pcg32::new(seed, 11);
    for k in 0..n {
        let ul = rng.next_f32();
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let Some(s) = bsdf.sample(wo, ul, u) else {
            continue;
        };
        if !(s.weight.is_finite() && s.weight.min_element() >= 0.0 && s.pdf >= 0.0) {
            return Err(format!("sample {k}: bad weight/pdf {s:?} for wo {wo}"));
        }
        if s.pdf == 0.0 || s.lobe.has(crate::bsdf::BsdfFlags::DELTA) {
            continue;
        }
        if (s.wi.length() - 1.0).abs() > 1e-4 {
            return Err(format!("sample {k}: wi not unit {s:?}"));
        }
        let pdf = bsdf.pdf(wo, s.wi);
        let f = bsdf.eval(wo, s.wi);
        if !rel_close(s.pdf, pdf, rel) {
            return Err(format!(
                "sample {k}: pdf {} vs pdf() {pdf}, wo {wo} wi {}",
                s.pdf, s.wi
            ));
        }
        let w = f / pdf;
        for c in 0..3 {
            if !rel_close(s.weight[c], w[c], rel) {
                return Err(format!(
                    "sample {k}: weight {} vs eval/pdf {w}, wo {wo} wi {}",
                    s.weight, s.wi
                ));
            }
        }
    }
    Ok(())
}

/// Reciprocity of `f = eval/|cos θi|`: `f(wo, wi) = f(wi, wo)` to `rel`
/// (plus `abs`) for `n` random pairs over the whole sphere.
pub fn check_reciprocity(
    bsdf: &impl Bsdf,
    seed: u64,
    n: usize,
    rel: f32,
    abs: f32,
) -> Result<(), String> {
    let mut rng = Pcg32::new(seed, 12);
    for _ in 0..n {
        let (a, b) = (random_direction(&mut rng), random_direction(&mut rng));
        if a.z.abs() < 1e-3 || b.z.abs() < 1e-3 {
            continue;
        }
        let fab = bsdf.eval(a, b) / b.z.abs();
        let fba = bsdf.eval(b, a) / a.z.abs();
        for c in 0..3 {
            let (x, y) = (fab[c], fba[c]);
            if (x - y).abs() > rel * x.abs().max(y.abs()) + abs {
                return Err(format!("f({a}, {b}) = {fab} but f({b}, {a}) = {fba}"));
            }
        }
    }
    Ok(())
}

/// A Monte Carlo estimate with its standard error, per channel.
#[derive(Clone, Copy, Debug)]
pub struct Estimate {
    /// The mean.
    pub mean: Rgb,
    /// The standard error of the mean.
    pub std_err: Rgb,
}

#[derive(Default)]
struct Acc {
    sum: [f64; 3],
    sum2: [f64; 3],
    n: usize,
}

impl Acc {
    fn add(&mut self, v: Rgb) {
        for c in 0..3 {
            self.sum[c] += v[c] as f64;
            self.sum2[c] += (v[c] as f64).powi(2);
        }
    }
    fn finish(&self) -> Estimate {
        let n = self.n.max(1) as f64;
        let mut mean = Rgb::ZERO;
        let mut se = Rgb::ZERO;
        for c in 0..3 {
            let m = self.sum[c] / n;
            mean[c] = m as f32;
            se[c] = ((self.sum2[c] / n - m * m).max(0.0) / n).sqrt() as f32;
        }
        Estimate { mean, std_err: se }
    }
}

/// Directional albedo `∫ f |cos θi| dωi` plus delta lobes, by sampling
/// (`n` samples of `sample`). Reflection and transmission together.
pub fn albedo_by_sampling(bsdf: &impl Bsdf, wo: Vec3, seed: u64, n: usize) -> Estimate {
    let mut rng = Pcg32::new(seed, 13);
    let mut acc = Acc {
        n,
        ..Default::default()
    };
    for _ in 0..n {
        let ul = rng.next_f32();
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        if let Some(s) = bsdf.sample(wo, ul, u) {
            acc.add(s.weight);
        }
    }
    acc.finish()
}

/// Albedo of the non-delta lobes by integrating `eval` over the sphere with
/// uniformly distributed directions (tests `eval`, independent of `sample`).
pub fn albedo_by_eval(bsdf: &impl Bsdf, wo: Vec3, seed: u64, n: usize) -> Estimate {
    let mut rng = Pcg32::new(seed, 14);
    let mut acc = Acc {
        n,
        ..Default::default()
    };
    for _ in 0..n {
        let wi = random_direction(&mut rng);
        acc.add(bsdf.eval(wo, wi) / warp::UNIFORM_SPHERE_PDF);
    }
    acc.finish()
}

/// Energy bound: the sampled albedo is at most 1 (within 4 standard errors).
pub fn check_energy(bsdf: &impl Bsdf, wo: Vec3, seed: u64, n: usize) -> Result<Estimate, String> {
    let e = albedo_by_sampling(bsdf, wo, seed, n);
    for c in 0..3 {
        if e.mean[c].is_nan() || e.mean[c] > 1.0 + 4.0 * e.std_err[c] + 1e-4 {
            return Err(format!("albedo {:?} > 1 for wo {wo}", e));
        }
    }
    Ok(e)
}

/// White furnace: the sampled albedo equals `expected` within 4 standard
/// errors plus `tol`.
pub fn check_furnace(
    bsdf: &impl Bsdf,
    wo: Vec3,
    seed: u64,
    n: usize,
    expected: f32,
    tol: f32,
) -> Result<Estimate, String> {
    let e = albedo_by_sampling(bsdf, wo, seed, n);
    let m = luminance(e.mean);
    let se = luminance(e.std_err);
    if (m - expected).abs() > 4.0 * se + tol {
        return Err(format!("furnace {m} ± {se}, expected {expected}, wo {wo}"));
    }
    Ok(e)
}

/// Directions for the NaN sweep: `cos θ ∈ {±1, ±0.5, ±1e-3, ±1e-6, 0}` at a few azimuths.
pub fn grazing_directions() -> Vec<Vec3> {
    let mut v = Vec::new();
    for c in [1.0f32, 0.5, 1e-3, 1e-6, 0.0, -1e-6, -1e-3, -0.5, -1.0] {
        for phi in [0.0f32, 0.7, 2.0, 4.4] {
            let s = (1.0 - c * c).max(0.0).sqrt();
            v.push(Vec3::new(s * phi.cos(), s * phi.sin(), c));
        }
    }
    v
}

/// NaN sweep: `eval`, `pdf` and `sample` stay finite and non-negative for every
/// pair of [`grazing_directions`] (including `wi = ±wo`) and a grid of `u`.
pub fn check_finite(bsdf: &impl Bsdf) -> Result<(), String> {
    let dirs = grazing_directions();
    for &wo in &dirs {
        let mut wis = dirs.clone();
        wis.push(-wo);
        wis.push(wo);
        for &wi in &wis {
            let f = bsdf.eval(wo, wi);
            let p = bsdf.pdf(wo, wi);
            if !(f.is_finite() && f.min_element() >= 0.0 && p.is_finite() && p >= 0.0) {
                return Err(format!("eval {f} pdf {p} at wo {wo} wi {wi}"));
            }
        }
        for i in 0..5 {
            for j in 0..5 {
                for ul in [0.0, 0.3, 0.999_999] {
                    let u = Vec2::new(i as f32 / 4.0 * 0.999_999, j as f32 / 4.0 * 0.999_999);
                    if let Some(s) = bsdf.sample(wo, ul, u) {
                        let ok = s.wi.is_finite()
                            && s.weight.is_finite()
                            && s.weight.min_element() >= 0.0
                            && s.pdf.is_finite()
                            && s.pdf >= 0.0;
                        if !ok {
                            return Err(format!("sample {s:?} at wo {wo} u {u} ul {ul}"));
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::*;
    use crate::bsdf::testing::fixtures::Lambert;

    #[test]
    fn checks_pass_on_lambert_and_catch_errors() {
        let wo = Vec3::new(0.3, 0.1, 0.9).normalize();
        check_consistency(&Lambert, wo, 1, 10_000, 1e-4).unwrap();
        check_reciprocity(&Lambert, 2, 10_000, 1e-5, 0.0).unwrap();
        check_finite(&Lambert).unwrap();
        let e = check_energy(&Lambert, wo, 3, 10_000).unwrap();
        assert!((e.mean.x - 0.5).abs() < 1e-5);
        let e = albedo_by_eval(&Lambert, wo, 4, 200_000);
        assert!((e.mean.x - 0.5).abs() < 4.0 * e.std_err.x);
        assert!(check_furnace(&Lambert, wo, 5, 10_000, 1.0, 1e-3).is_err());
        check_furnace(&Lambert, wo, 5, 10_000, 0.5, 1e-4).unwrap();
    }
}
