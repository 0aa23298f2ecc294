//! Microfacet distributions (Mitsuba `microfacet.h`): Beckmann and GGX
//! (Trowbridge–Reitz), isotropic or anisotropic, with Smith's separable
//! shadowing-masking, sampling of all normals or of the visible normals, and
//! the quadratures `eval_reflectance`/`eval_transmittance` that `roughplastic`
//! tabulates.
//!
//! - `D(m)`: Beckmann `exp(−(mx²/αu² + my²/αv²)/mz²) / (π αu αv mz⁴)`;
//!   GGX `1 / (π αu αv (mx²/αu² + my²/αv² + mz²)²)` (Walter et al. 2007, eq. 25 and 33).
//! - `G1(v, m)`: GGX `2 / (1 + √(1 + a²))` with `a² = (αu² vx² + αv² vy²)/vz²`
//!   (Walter et al. eq. 34); Beckmann with Mitsuba's rational fit in `b = 1/a`:
//!   `(3.535 b + 2.181 b²)/(1 + 2.276 b + 2.577 b²)` for `b < 1.6`, else 1
//!   (Walter et al. eq. 27). Zero when `(v·m)·vz ≤ 0`.
//! - Visible normals, density `D(m) G1(wo, m) |wo·m| / cos θo` (Heitz and
//!   d'Eon 2014, eq. 2): GGX by Heitz 2018 ("Sampling the GGX Distribution of
//!   Visible Normals", JCGT 7(4), the hemisphere-projection form Mitsuba
//!   uses); Beckmann by Jakob 2014 ("An Improved Visible Normal Sampling
//!   Routine for the Beckmann Distribution": Newton iterations in the erf
//!   domain), both after stretching `wo` by `(αu, αv)`.
//! - All normals, density `D(m) cos θm` (Walter et al. eq. 28, 35).
//!
//! Roughness is clamped to ≥ 1e-4, as Mitsuba does.

use super::fresnel::fresnel_dielectric;
use crate::error::SceneError;
use crate::loader::{float_param, Builder};
use crate::math::warp;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// Roughness parameters of a microfacet plugin, textures evaluated per hit:
/// `distribution`, `alpha` or `alpha_u`/`alpha_v`, `sample_visible`
/// (Mitsuba's `MicrofacetDistribution` rules).
#[derive(Clone, Debug)]
pub struct Roughness {
    /// Beckmann or GGX.
    pub kind: MicrofacetType,
    /// Roughness along the shading tangent.
    pub alpha_u: Texture,
    /// Roughness along the bitangent.
    pub alpha_v: Texture,
    /// Visible-normal sampling.
    pub sample_visible: bool,
}

impl Roughness {
    /// Reads `distribution` (default `beckmann`), `alpha` (0.1) or both
    /// `alpha_u` and `alpha_v`, `sample_visible` (true); a constant alpha
    /// must be ≥ 0.
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let kind = match p
            .string("distribution", "beckmann")?
            .to_lowercase()
            .as_str()
        {
            "beckmann" => MicrofacetType::Beckmann,
            "ggx" => MicrofacetType::Ggx,
            other => {
                return Err(SceneError::bad_value(
                    p.loc_of("distribution"),
                    "distribution",
                    other,
                    "beckmann or ggx",
                ))
            }
        };
        let (has_a, has_u, has_v) = (p.has("alpha"), p.has("alpha_u"), p.has("alpha_v"));
        let (alpha_u, alpha_v) = if has_u || has_v {
            if has_a {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "give either alpha or alpha_u/alpha_v, not both",
                ));
            }
            if !(has_u && has_v) {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "both alpha_u and alpha_v must be given",
                ));
            }
            (
                float_param(b, p, "alpha_u", 0.1)?,
                float_param(b, p, "alpha_v", 0.1)?,
            )
        } else {
            let a = float_param(b, p, "alpha", 0.1)?;
            (a.clone(), a)
        };
        for (name, t) in [("alpha", &alpha_u), ("alpha_v", &alpha_v)] {
            if let Texture::Constant(c) = t {
                if !(c.min_element() >= 0.0) {
                    let name = if has_u && name == "alpha" {
                        "alpha_u"
                    } else {
                        name
                    };
                    return Err(SceneError::bad_value(
                        p.loc_of(name),
                        name,
                        c.x.to_string(),
                        "a non-negative roughness",
                    ));
                }
            }
        }
        Ok(Self {
            kind,
            alpha_u,
            alpha_v,
            sample_visible: p.bool("sample_visible", true)?,
        })
    }

    /// The distribution at `uv`.
    #[inline]
    pub fn at(&self, uv: Vec2) -> Microfacet {
        Microfacet::new(
            self.kind,
            self.alpha_u.eval_float(uv),
            self.alpha_v.eval_float(uv),
            self.sample_visible,
        )
    }
}

/// Which normal distribution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MicrofacetType {
    /// Beckmann (Gaussian random surface slopes).
    Beckmann,
    /// GGX / Trowbridge–Reitz (long tailed).
    Ggx,
}

/// A microfacet distribution with roughness `(alpha_u, alpha_v)` along the
/// local x and y axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Microfacet {
    /// The distribution.
    pub kind: MicrofacetType,
    /// Roughness along local x (the shading tangent `s`).
    pub alpha_u: f32,
    /// Roughness along local y.
    pub alpha_v: f32,
    /// Sample visible normals (true) or all normals by `D(m) cos θm`.
    pub sample_visible: bool,
    /// Use the exact Beckmann `G1` (erf form) instead of Mitsuba's rational
    /// fit. Off by default (renders match Mitsuba); the statistical tests turn
    /// it on to test the visible-normal sampling routine itself, whose density
    /// is exact, while the fit leaves the pdf up to 0.35 % off it.
    pub exact_g1: bool,
}

/// `erf(x)`, from the Chebyshev fit of `erfc` in Numerical Recipes (2nd ed.,
/// §6.2, fractional error < 1.2e-7), evaluated in f64.
pub fn erf(x: f32) -> f32 {
    let z = (x as f64).abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    let e = 1.0 - r;
    (if x >= 0.0 { e } else { -e }) as f32
}

/// Inverse error function (M. Giles, "Approximating the erfinv function",
/// GPU Computing Gems, 2010, single-precision version), then one Newton step.
#[allow(clippy::excessive_precision)] // coefficients as published
pub fn erfinv(x: f32) -> f32 {
    let w = -((1.0 - x) * (1.0 + x)).max(f32::MIN_POSITIVE).ln();
    let mut p;
    if w < 5.0 {
        let w = w - 2.5;
        p = 2.810_226_4e-8;
        p = 3.432_739_4e-7 + p * w;
        p = -3.523_387_7e-6 + p * w;
        p = -4.391_506_4e-6 + p * w;
        p = 0.000_218_580_87 + p * w;
        p = -0.001_253_725 + p * w;
        p = -0.004_177_681_6 + p * w;
        p = 0.246_640_73 + p * w;
        p = 1.501_409_4 + p * w;
    } else {
        let w = w.sqrt() - 3.0;
        p = -0.000_200_214_26;
        p = 0.000_100_950_56 + p * w;
        p = 0.001_349_343_2 + p * w;
        p = -0.003_673_428_4 + p * w;
        p = 0.005_739_507_7 + p * w;
        p = -0.007_622_461_3 + p * w;
        p = 0.009_438_870_5 + p * w;
        p = 1.001_674_1 + p * w;
        p = 2.832_976_8 + p * w;
    }
    let y = p * x;
    if !y.is_finite() || x.abs() >= 1.0 {
        return y;
    }
    // Newton refinement on erf(y) = x.
    let d = 2.0 / PI.sqrt() * (-y * y).exp();
    if d > 1e-30 {
        y - (erf(y) - x) / d
    } else {
        y
    }
}

impl Microfacet {
    /// A distribution; roughness below 1e-4 is raised to 1e-4 (Mitsuba).
    pub fn new(kind: MicrofacetType, alpha_u: f32, alpha_v: f32, sample_visible: bool) -> Self {
        Self {
            kind,
            alpha_u: alpha_u.max(1e-4),
            alpha_v: alpha_v.max(1e-4),
            sample_visible,
            exact_g1: false,
        }
    }

    /// The same distribution with the exact Beckmann `G1` (see [`Microfacet::exact_g1`]).
    pub fn with_exact_g1(mut self) -> Self {
        self.exact_g1 = true;
        self
    }

    /// `D(m)`.
    #[inline]
    pub fn eval(&self, m: Vec3) -> f32 {
        let c2 = m.z * m.z;
        let (au, av) = (self.alpha_u, self.alpha_v);
        let r = match self.kind {
            MicrofacetType::Beckmann => {
                (-((m.x / au).powi(2) + (m.y / av).powi(2)) / c2).exp() / (PI * au * av * c2 * c2)
            }
            MicrofacetType::Ggx => {
                let d = (m.x / au).powi(2) + (m.y / av).powi(2) + c2;
                1.0 / (PI * au * av * d * d)
            }
        };
        if r * m.z > 1e-20 && r.is_finite() {
            r
        } else {
            0.0
        }
    }

    /// Smith's `G1(v, m)`.
    #[inline]
    pub fn smith_g1(&self, v: Vec3, m: Vec3) -> f32 {
        if v.dot(m) * v.z <= 0.0 {
            return 0.0;
        }
        let xy = (self.alpha_u * v.x).powi(2) + (self.alpha_v * v.y).powi(2);
        if xy == 0.0 {
            return 1.0;
        }
        let t2 = xy / (v.z * v.z);
        match self.kind {
            MicrofacetType::Beckmann if self.exact_g1 => {
                // Smith's Λ for Beckmann (Walter et al. 2007, eq. 27, exact form).
                let a = 1.0 / t2.sqrt();
                let lambda = (erf(a) - 1.0) * 0.5 + (-a * a).exp() / (2.0 * a * PI.sqrt());
                1.0 / (1.0 + lambda)
            }
            MicrofacetType::Beckmann => {
                let a = 1.0 / t2.sqrt();
                if a >= 1.6 {
                    1.0
                } else {
                    (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a)
                }
            }
            MicrofacetType::Ggx => 2.0 / (1.0 + (1.0 + t2).sqrt()),
        }
    }

    /// Separable `G(wi, wo, m) = G1(wi, m) G1(wo, m)`.
    #[inline]
    pub fn g(&self, wi: Vec3, wo: Vec3, m: Vec3) -> f32 {
        self.smith_g1(wi, m) * self.smith_g1(wo, m)
    }

    /// Density of [`Microfacet::sample`] for normal `m` seen from `wo` (`wo.z > 0`).
    #[inline]
    pub fn pdf(&self, wo: Vec3, m: Vec3) -> f32 {
        let d = self.eval(m);
        if self.sample_visible {
            d * self.smith_g1(wo, m) * wo.dot(m).abs() / wo.z
        } else {
            d * m.z
        }
    }

    /// Scales both roughness values (Walter's sampling trick).
    pub fn scaled(mut self, s: f32) -> Self {
        self.alpha_u *= s;
        self.alpha_v *= s;
        self
    }

    /// Samples a normal for viewer direction `wo` (`wo.z > 0`); returns `(m, pdf)`.
    pub fn sample(&self, wo: Vec3, u: Vec2) -> (Vec3, f32) {
        let (au, av) = (self.alpha_u, self.alpha_v);
        if !self.sample_visible {
            // Azimuth (identical for both distributions), then elevation.
            let (sin_phi, cos_phi, alpha2) = if au == av {
                let (s, c) = (2.0 * PI * u.y).sin_cos();
                (s, c, au * au)
            } else {
                let tmp = av / au * (2.0 * PI * u.y).tan();
                let mut c = 1.0 / (tmp * tmp + 1.0).sqrt();
                c = c.copysign((u.y - 0.5).abs() - 0.25);
                let s = c * tmp;
                (s, c, 1.0 / ((c / au).powi(2) + (s / av).powi(2)))
            };
            let cos_theta = match self.kind {
                MicrofacetType::Beckmann => 1.0 / (1.0 - alpha2 * (1.0 - u.x).ln()).sqrt(),
                MicrofacetType::Ggx => 1.0 / (1.0 + alpha2 * u.x / (1.0 - u.x)).sqrt(),
            };
            let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
            let m = Vec3::new(cos_phi * sin_theta, sin_phi * sin_theta, cos_theta);
            return (m, self.pdf(wo, m));
        }
        // Stretch wo, sample the unit-roughness slopes, rotate and unstretch.
        let wp = Vec3::new(au * wo.x, av * wo.y, wo.z).normalize();
        let sin_theta = (1.0 - wp.z * wp.z).max(0.0).sqrt();
        let (sin_phi, cos_phi) = if sin_theta > 0.0 {
            (
                (wp.y / sin_theta).clamp(-1.0, 1.0),
                (wp.x / sin_theta).clamp(-1.0, 1.0),
            )
        } else {
            (0.0, 1.0)
        };
        let slope = self.sample_visible_11(wp.z, u);
        let slope = Vec2::new(
            (cos_phi * slope.x - sin_phi * slope.y) * au,
            (sin_phi * slope.x + cos_phi * slope.y) * av,
        );
        let m = Vec3::new(-slope.x, -slope.y, 1.0).normalize();
        (m, self.pdf(wo, m))
    }

    /// Visible-slope sampling for unit roughness at incidence `cos_theta_i`.
    fn sample_visible_11(&self, cos_theta_i: f32, u: Vec2) -> Vec2 {
        match self.kind {
            MicrofacetType::Beckmann => {
                let tan_theta_i = (1.0 - cos_theta_i * cos_theta_i).max(0.0).sqrt() / cos_theta_i;
                let cot_theta_i = 1.0 / tan_theta_i;
                let maxval = erf(cot_theta_i);
                let mut u = u.clamp(Vec2::splat(1e-6), Vec2::splat(1.0 - 1e-6));
                let mut x = maxval - (maxval + 1.0) * erf((-u.x.ln()).sqrt());
                let inv_sqrt_pi = 1.0 / PI.sqrt();
                u.x *=
                    1.0 + maxval + inv_sqrt_pi * tan_theta_i * (-cot_theta_i * cot_theta_i).exp();
                for _ in 0..3 {
                    let slope = erfinv(x);
                    let value = 1.0 + x + inv_sqrt_pi * tan_theta_i * (-slope * slope).exp() - u.x;
                    let derivative = 1.0 - slope * tan_theta_i;
                    x -= value / derivative;
                }
                Vec2::new(erfinv(x), erfinv(2.0 * u.y - 1.0))
            }
            MicrofacetType::Ggx => {
                let mut p = warp::square_to_uniform_disk_concentric(u);
                let s = 0.5 * (1.0 + cos_theta_i);
                let h = (1.0 - p.x * p.x).max(0.0).sqrt();
                p.y = h + (p.y - h) * s;
                let z = (1.0 - p.length_squared()).max(0.0).sqrt();
                let sin_theta_i = (1.0 - cos_theta_i * cos_theta_i).max(0.0).sqrt();
                let norm = 1.0 / (sin_theta_i * p.y + cos_theta_i * z);
                Vec2::new(cos_theta_i * p.y - sin_theta_i * z, p.x) * norm
            }
        }
    }
}

/// Gauss–Legendre nodes and weights on `[−1, 1]` (Newton on Legendre
/// polynomials in f64, as Mitsuba's `quad::gauss_legendre`).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n {
        let mut x = -(std::f64::consts::PI * (4 * i + 3) as f64 / (4 * n + 2) as f64).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            dp = n as f64 * (x * pn - p0) / (x * x - 1.0);
            let dx = pn / dp;
            x -= dx;
            if dx.abs() < 1e-15 {
                break;
            }
        }
        nodes[i] = x;
        weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    (nodes, weights)
}

/// Gauss–Legendre rules of 32 and 128 nodes, computed once.
fn cached_rule(n: usize) -> &'static (Vec<f64>, Vec<f64>) {
    static R32: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
    static R128: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
    match n {
        32 => R32.get_or_init(|| gauss_legendre(32)),
        _ => R128.get_or_init(|| gauss_legendre(128)),
    }
}

/// Mirror reflection of `v` about the unit normal `m`: `2(v·m)m − v`.
#[inline]
pub fn reflect(v: Vec3, m: Vec3) -> Vec3 {
    2.0 * v.dot(m) * m - v
}

/// Directional reflectance of a rough dielectric interface (relative IOR
/// `eta`) for viewer direction `wo`, by Gauss–Legendre quadrature over
/// visible normals (Mitsuba `eval_reflectance`; 32² nodes if `eta > 1`, else 128²).
pub fn eval_reflectance(distr: &Microfacet, wo: Vec3, eta: f32) -> f32 {
    let res = if eta > 1.0 { 32 } else { 128 };
    let (nodes, weights) = cached_rule(res);
    let mut sum = 0.0f32;
    if wo.z <= 0.0 {
        return 0.0;
    }
    for (&ny, &wy) in nodes.iter().zip(weights) {
        for (&nx, &wx) in nodes.iter().zip(weights) {
            let u = Vec2::new((nx * 0.5 + 0.5) as f32, (ny * 0.5 + 0.5) as f32);
            let (m, _) = distr.sample(wo, u);
            let wi = reflect(wo, m);
            if wi.z <= 0.0 {
                continue;
            }
            let f = fresnel_dielectric(wo.dot(m), eta).0;
            sum += distr.smith_g1(wi, m) * f * (wx * wy) as f32 * 0.25;
        }
    }
    sum
}

/// Directional transmittance `1 − R` of the rough interface into the
/// material, by the same quadrature (Mitsuba `eval_transmittance`).
pub fn eval_transmittance(distr: &Microfacet, wo: Vec3, eta: f32) -> f32 {
    let res = if eta > 1.0 { 32 } else { 128 };
    let (nodes, weights) = cached_rule(res);
    let mut sum = 0.0f32;
    for (&ny, &wy) in nodes.iter().zip(weights) {
        for (&nx, &wx) in nodes.iter().zip(weights) {
            let u = Vec2::new((nx * 0.5 + 0.5) as f32, (ny * 0.5 + 0.5) as f32);
            let (m, _) = distr.sample(wo, u);
            let (f, cos_t, _, eta_ti) = fresnel_dielectric(wo.dot(m), eta);
            let wi = refract(wo, m, cos_t, eta_ti);
            if wi.z * wo.z >= 0.0 {
                continue;
            }
            sum += distr.smith_g1(wi, m) * (1.0 - f) * (wx * wy) as f32 * 0.25;
        }
    }
    sum
}

/// Refraction of `v` about normal `m` (Mitsuba `refract(wi, m, cos_theta_t, eta_ti)`).
#[inline]
pub fn refract(v: Vec3, m: Vec3, cos_theta_t: f32, eta_ti: f32) -> Vec3 {
    m * (v.dot(m) * eta_ti + cos_theta_t) - v * eta_ti
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distributions() -> Vec<Microfacet> {
        let mut v = Vec::new();
        for kind in [MicrofacetType::Beckmann, MicrofacetType::Ggx] {
            for (au, av) in [(0.1, 0.1), (0.5, 0.5), (0.2, 0.6)] {
                for vis in [true, false] {
                    v.push(Microfacet::new(kind, au, av, vis).with_exact_g1());
                }
            }
        }
        v
    }

    /// Mitsuba's rational Beckmann `G1` is within 0.35 % of the exact one.
    #[test]
    fn beckmann_fit_error() {
        let fit = Microfacet::new(MicrofacetType::Beckmann, 0.5, 0.5, true);
        let exact = fit.with_exact_g1();
        let mut worst = 0.0f32;
        for i in 1..1000 {
            let c = i as f32 / 1000.0;
            let v = Vec3::new((1.0 - c * c).sqrt(), 0.0, c);
            let (a, b) = (fit.smith_g1(v, Vec3::Z), exact.smith_g1(v, Vec3::Z));
            worst = worst.max((a / b - 1.0).abs());
        }
        assert!(worst < 3.6e-3 && worst > 1e-4, "{worst}");
    }

    #[test]
    fn erf_and_erfinv_agree() {
        for &x in &[-0.999f32, -0.9, -0.5, -0.1, 0.0, 0.2, 0.7, 0.95, 0.9999] {
            let y = erfinv(x);
            assert!((erf(y) - x).abs() < 2e-6, "x {x} y {y} erf {}", erf(y));
        }
        assert!((erf(1.0) - 0.842_700_8).abs() < 1e-6);
    }

    #[test]
    fn gauss_legendre_integrates_polynomials() {
        let (x, w) = gauss_legendre(8);
        let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(14)).sum();
        assert!((s - 2.0 / 15.0).abs() < 1e-12);
        assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-12);
    }

    /// ∫ D(m) cos θm dm = 1, and the visible-normal density integrates to 1:
    /// ∫ G1(wo,m) max(0, wo·m) D(m) dm = cos θo (Heitz 2014, eq. 1).
    #[test]
    fn normalisation_and_visible_area() {
        let wo = Vec3::new(0.6, 0.3, 0.5).normalize();
        for d in distributions() {
            let (n_theta, n_phi) = (800, 400);
            let (mut proj, mut vis) = (0.0f64, 0.0f64);
            for i in 0..n_theta {
                // Integrate in cos θ with a substitution dense near θ = 0.
                let t = (i as f64 + 0.5) / n_theta as f64;
                let c = 1.0 - t * t;
                let dc = 2.0 * t / n_theta as f64;
                for j in 0..n_phi {
                    let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / n_phi as f64;
                    let s = (1.0 - c * c).sqrt();
                    let m = Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, c as f32);
                    let dm = dc * 2.0 * std::f64::consts::PI / n_phi as f64;
                    proj += (d.eval(m) * m.z) as f64 * dm;
                    vis += (d.eval(m) * d.smith_g1(wo, m) * wo.dot(m).max(0.0)) as f64 * dm;
                }
            }
            assert!((proj - 1.0).abs() < 5e-3, "{d:?}: ∫D cos = {proj}");
            // Beckmann's rational G1 is within 0.35 % of the exact one.
            assert!(
                (vis / wo.z as f64 - 1.0).abs() < 1e-2,
                "{d:?}: visible {vis} vs {}",
                wo.z
            );
        }
    }

    /// A normal sampler seen as a "BSDF" whose `wi` is the sampled normal, so
    /// that the chi-square harness tests `sample` against `pdf` for normals.
    struct NormalSampler(Microfacet, Microfacet);

    impl crate::bsdf::Bsdf for NormalSampler {
        fn flags(&self) -> crate::bsdf::BsdfFlags {
            crate::bsdf::BsdfFlags::GLOSSY_REFLECTION
        }
        fn eval(&self, _: Vec3, _: Vec3) -> crate::math::Rgb {
            crate::math::Rgb::ZERO
        }
        fn pdf(&self, wo: Vec3, m: Vec3) -> f32 {
            if m.z > 0.0 {
                self.1.pdf(wo, m)
            } else {
                0.0
            }
        }
        fn sample(&self, wo: Vec3, _: f32, u: Vec2) -> Option<crate::bsdf::BsdfSample> {
            let (m, _) = self.0.sample(wo, u);
            let pdf = self.pdf(wo, m);
            (pdf > 0.0).then_some(crate::bsdf::BsdfSample {
                wi: m,
                weight: crate::math::Rgb::ONE,
                pdf,
                lobe: crate::bsdf::BsdfFlags::GLOSSY_REFLECTION,
                eta: 1.0,
            })
        }
    }

    /// Sampled normals follow `pdf` (all and visible normals, both
    /// distributions, isotropic and anisotropic, three directions).
    #[test]
    fn chi2_normal_sampling() {
        use crate::bsdf::testing::chi2::Chi2Test;
        let dirs = [
            Vec3::new(0.1, 0.0, 1.0).normalize(),
            Vec3::new(0.6, 0.3, 0.5).normalize(),
            Vec3::new(-0.9, 0.2, 0.12).normalize(),
        ];
        let tests = distributions().len() * dirs.len();
        for d in distributions() {
            for (k, wo) in dirs.into_iter().enumerate() {
                let r = Chi2Test::new(300_000, 40 + k as u64).run(&NormalSampler(d, d), wo);
                eprintln!("normals {d:?} wo {wo}: p = {:.3e}", r.p_value);
                assert!(r.passes(0.01, tests), "{d:?} wo {wo}: {r:?}");
            }
        }
    }

    /// Test of the test: GGX samples judged against a Beckmann pdf (same
    /// alpha) must be rejected.
    #[test]
    fn chi2_rejects_wrong_distribution() {
        use crate::bsdf::testing::chi2::Chi2Test;
        let ggx = Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true);
        let beck = Microfacet::new(MicrofacetType::Beckmann, 0.3, 0.3, true);
        let wo = Vec3::new(0.6, 0.3, 0.5).normalize();
        let r = Chi2Test::new(300_000, 3).run(&NormalSampler(ggx, beck), wo);
        assert!(!r.passes(0.01, 1), "{r:?}");
        let r = Chi2Test::new(300_000, 3).run(&NormalSampler(ggx, ggx), wo);
        assert!(r.passes(0.01, 1), "{r:?}");
    }
}
