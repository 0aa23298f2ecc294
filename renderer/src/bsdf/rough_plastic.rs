//! Rough plastic (Mitsuba `roughplastic`): a diffuse base under a rough
//! dielectric coating (isotropic Beckmann or GGX).
//! `f·cos θi = s F(wo·h) D G / (4 cos θo) + ρ' t(cos θo) t(cos θi) cos θi / (π η²)`,
//! where `t(μ)` is the directional transmittance of the rough interface and
//! `ρ' = ρ/(1 − R_int)` (or `ρ/(1 − ρ R_int)` if `nonlinear`) accounts for
//! light reflected back down by the inside of the coating. As Mitsuba does,
//! `t` is tabulated at 64 evenly spaced `μ ∈ [0, 1]` (μ ≥ 1e-6) by
//! Gauss–Legendre quadrature over visible normals and interpolated linearly,
//! and `R_int = 2 · mean(μ · r(μ))` over the same nodes with `r` the rough
//! reflectance for relative IOR `1/η` ([`super::microfacet::eval_transmittance`],
//! [`super::microfacet::eval_reflectance`]). Lobes are sampled in proportion to
//! `(1 − t(cos θo)) s̄` and `t(cos θo) d̄`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `distribution` | string | `beckmann` | `beckmann` or `ggx` |
//! | `alpha` | float | 0.1 | roughness (isotropic only) |
//! | `sample_visible` | boolean | true | sample visible normals |
//! | `diffuse_reflectance` | rgb or texture | 0.5 | base albedo ρ |
//! | `specular_reflectance` | rgb or texture | 1 | coating multiplier `s` |
//! | `int_ior` | float or name | `polypropylene` (1.49) | coating IOR |
//! | `ext_ior` | float or name | `air` (1.000277) | exterior IOR |
//! | `nonlinear` | boolean | false | colour shift from internal scattering |
//!
//! References: C. Kelemen, L. Szirmay-Kalos, Eurographics 2001 (coupled
//! specular–matte split); B. Walter et al., EGSR 2007 (the rough interface);
//! Mitsuba 3 `roughplastic.cpp` and `microfacet.h` (tabulation).
//!
//! ```xml
//! <bsdf type="roughplastic">
//!     <string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>
//!     <rgb name="diffuse_reflectance" value="0.1, 0.3, 0.7"/><boolean name="nonlinear" value="true"/>
//! </bsdf>
//! ```

use super::dielectric::relative_ior;
use super::fresnel::fresnel_dielectric;
use super::microfacet::Roughness;
use super::microfacet::{eval_reflectance, eval_transmittance, Microfacet, MicrofacetType};
use super::plastic::sampling_weight;
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::{warp, Rgb};
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// Entries of the transmittance table (Mitsuba `MI_ROUGH_TRANSMITTANCE_RES`).
pub const TRANSMITTANCE_RES: usize = 64;

/// The precomputed coating terms, shared by every hit of one material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoatingTables {
    /// `t(μ_j)`, `μ_j = max(1e-6, j/63)`.
    pub transmittance: [f32; TRANSMITTANCE_RES],
    /// Internal diffuse reflectance `R_int`.
    pub internal_reflectance: f32,
}

impl CoatingTables {
    /// Computes the tables for a distribution (`alpha`, visible sampling) and relative IOR `eta`.
    pub fn new(kind: MicrofacetType, alpha: f32, eta: f32) -> Self {
        use rayon::prelude::*;
        let distr = Microfacet::new(kind, alpha, alpha, true);
        // One (t, μ·r) pair per node, in parallel (about 1M normal samples in all).
        let rows: Vec<(f32, f32)> = (0..TRANSMITTANCE_RES)
            .into_par_iter()
            .map(|j| {
                let mu = (j as f32 / (TRANSMITTANCE_RES - 1) as f32).max(1e-6);
                let w = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
                (
                    eval_transmittance(&distr, w, eta),
                    eval_reflectance(&distr, w, 1.0 / eta) * mu,
                )
            })
            .collect();
        let mut transmittance = [0.0; TRANSMITTANCE_RES];
        for (t, (tj, _)) in transmittance.iter_mut().zip(&rows) {
            *t = *tj;
        }
        let r_sum: f32 = rows.iter().map(|r| r.1).sum();
        Self {
            transmittance,
            internal_reflectance: 2.0 * r_sum / TRANSMITTANCE_RES as f32,
        }
    }

    /// Linear interpolation of `t` at `cos θ` (Mitsuba `lerp_gather`).
    #[inline]
    pub fn t(&self, cos_theta: f32) -> f32 {
        let x = cos_theta * (TRANSMITTANCE_RES - 1) as f32;
        let i = (x.max(0.0) as usize).min(TRANSMITTANCE_RES - 2);
        let (v0, v1) = (self.transmittance[i], self.transmittance[i + 1]);
        v0 + (v1 - v0) * (x - i as f32)
    }
}

/// The scene-lifetime `roughplastic`.
#[derive(Clone, Debug)]
pub struct RoughPlasticMaterial {
    /// The coating's distribution (isotropic, constant roughness).
    pub distr: Microfacet,
    /// Relative IOR of the coating.
    pub eta: f32,
    /// Base albedo.
    pub diffuse_reflectance: Texture,
    /// Coating multiplier.
    pub specular_reflectance: Texture,
    /// Nonlinear internal scattering.
    pub nonlinear: bool,
    /// Probability weight of the specular lobe, `s̄/(d̄ + s̄)` of the
    /// textures' means (computed once at load time).
    pub specular_sampling_weight: f32,
    /// Tabulated transmittance and internal reflectance.
    pub tables: Box<CoatingTables>,
}

impl RoughPlasticMaterial {
    /// `<bsdf type="roughplastic">` (parameters in the table above); the
    /// roughness must be a constant and isotropic (the tables depend on it).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let eta = relative_ior(p, 1.49, true)?;
        let r = Roughness::from_props(b, p)?;
        let (Texture::Constant(au), Texture::Constant(av)) = (&r.alpha_u, &r.alpha_v) else {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "roughplastic takes a constant alpha (its tables depend on it), not a texture",
            ));
        };
        if au != av {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "roughplastic does not support anisotropic roughness",
            ));
        }
        let distr = Microfacet::new(r.kind, au.x, au.x, r.sample_visible);
        let diffuse_reflectance = color_param(b, p, "diffuse_reflectance", Vec3::splat(0.5))?;
        let specular_reflectance = color_param(b, p, "specular_reflectance", Vec3::ONE)?;
        Ok(Self {
            distr,
            eta,
            specular_sampling_weight: sampling_weight(&diffuse_reflectance, &specular_reflectance),
            diffuse_reflectance,
            specular_reflectance,
            nonlinear: p.bool("nonlinear", false)?,
            tables: Box::new(CoatingTables::new(r.kind, distr.alpha_u, eta)),
        })
    }
}

impl BsdfPlugin for RoughPlasticMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::RoughPlastic(RoughPlastic {
            distr: self.distr,
            eta: self.eta,
            diffuse_reflectance: self.diffuse_reflectance.eval(si.uv),
            specular_reflectance: self.specular_reflectance.eval(si.uv),
            specular_sampling_weight: self.specular_sampling_weight,
            nonlinear: self.nonlinear,
            tables: *self.tables,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION)
    }
}

/// A rough plastic at one shading point.
#[derive(Clone, Copy, Debug)]
pub struct RoughPlastic {
    /// The coating's distribution (isotropic).
    pub distr: Microfacet,
    /// Relative IOR of the coating.
    pub eta: f32,
    /// Base albedo ρ.
    pub diffuse_reflectance: Rgb,
    /// Coating multiplier.
    pub specular_reflectance: Rgb,
    /// `s̄/(d̄ + s̄)` from the textures' means.
    pub specular_sampling_weight: f32,
    /// `ρ/(1 − ρ R_int)` instead of `ρ/(1 − R_int)`.
    pub nonlinear: bool,
    /// Tabulated `t(μ)` and `R_int`.
    pub tables: CoatingTables,
}

impl RoughPlastic {
    #[inline]
    fn prob_specular(&self, t_o: f32) -> f32 {
        let ps = (1.0 - t_o) * self.specular_sampling_weight;
        let pd = t_o * (1.0 - self.specular_sampling_weight);
        ps / (ps + pd)
    }

    #[inline]
    fn diffuse(&self) -> Rgb {
        let d = self.diffuse_reflectance;
        let r = self.tables.internal_reflectance;
        let denom = if self.nonlinear {
            Rgb::ONE - d * r
        } else {
            Rgb::splat(1.0 - r)
        };
        d / denom
    }
}

impl Bsdf for RoughPlastic {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION)
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let h = (wo + wi).normalize();
        let d = self.distr.eval(h);
        let f = fresnel_dielectric(wo.dot(h), self.eta).0;
        let g = self.distr.g(wo, wi, h);
        let spec = self.specular_reflectance * (f * d * g / (4.0 * wo.z));
        let (t_o, t_i) = (self.tables.t(wo.z), self.tables.t(wi.z));
        let diff = self.diffuse() * (FRAC_1_PI / (self.eta * self.eta) * wi.z * t_o * t_i);
        let v = spec + diff;
        if v.is_finite() {
            v
        } else {
            Rgb::ZERO
        }
    }

    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let ps = self.prob_specular(self.tables.t(wo.z));
        let h = (wo + wi).normalize();
        let spec = if self.distr.sample_visible {
            self.distr.eval(h) * self.distr.smith_g1(wo, h) / (4.0 * wo.z)
        } else {
            self.distr.pdf(wo, h) / (4.0 * wi.dot(h))
        };
        let p = ps * spec + (1.0 - ps) * warp::cosine_hemisphere_pdf(wi);
        if p.is_finite() {
            p
        } else {
            0.0
        }
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let ps = self.prob_specular(self.tables.t(wo.z));
        let (wi, lobe) = if u_lobe < ps {
            let (m, _) = self.distr.sample(wo, u);
            (2.0 * wo.dot(m) * m - wo, BsdfFlags::GLOSSY_REFLECTION)
        } else {
            (
                warp::square_to_cosine_hemisphere(u),
                BsdfFlags::DIFFUSE_REFLECTION,
            )
        };
        let pdf = self.pdf(wo, wi);
        if !(pdf > 0.0) {
            return None;
        }
        let weight = self.eval(wo, wi) / pdf;
        weight.is_finite().then_some(BsdfSample {
            wi,
            weight,
            pdf,
            lobe,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::microfacet::MicrofacetType::{Beckmann, Ggx};
    use crate::bsdf::testing::checks;
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::bsdf::testing::fixtures::SampledAs;

    fn make(kind: MicrofacetType, alpha: f32, rho: Rgb, nonlinear: bool) -> RoughPlastic {
        let eta = 1.49 / 1.000277;
        RoughPlastic {
            distr: Microfacet::new(kind, alpha, alpha, true),
            eta,
            diffuse_reflectance: rho,
            specular_reflectance: Rgb::ONE,
            specular_sampling_weight: 1.0 / ((rho.x + rho.y + rho.z) / 3.0 + 1.0),
            nonlinear,
            tables: CoatingTables::new(kind, alpha, eta),
        }
    }

    #[test]
    fn chi2_and_checks() {
        let dirs = [
            Vec3::new(0.1, 0.0, 1.0).normalize(),
            Vec3::new(0.7, 0.2, 0.5).normalize(),
            Vec3::new(-0.9, 0.1, 0.15).normalize(),
        ];
        let mut cfgs = Vec::new();
        for kind in [Beckmann, Ggx] {
            for alpha in [0.05, 0.3, 0.7] {
                cfgs.push(make(kind, alpha, Rgb::new(0.8, 0.3, 0.1), alpha > 0.2));
            }
        }
        let tests = cfgs.len() * dirs.len();
        for b in &cfgs {
            for (i, wo) in dirs.into_iter().enumerate() {
                let r = Chi2Test::new(200_000, 400 + i as u64).run(b, wo);
                eprintln!(
                    "roughplastic {:?} alpha {} wo {wo}: p = {:.3e}",
                    b.distr.kind, b.distr.alpha_u, r.p_value
                );
                assert!(r.passes(0.01, tests), "{:?} {wo}: {r:?}", b.distr);
                checks::check_consistency(b, wo, 1, 5000, 1e-3).unwrap();
                checks::check_energy(b, wo, 2, 20_000).unwrap();
            }
            checks::check_reciprocity(b, 3, 5000, 1e-3, 1e-6).unwrap();
            checks::check_finite(b).unwrap();
        }
    }

    /// The tables: a nearly smooth coating's `t(μ)` approaches `1 − F(μ)`, and
    /// its `R_int` approaches the smooth `F_dr(1/η)` of `plastic`.
    #[test]
    fn tables_approach_smooth_limit() {
        let eta = 1.49f32;
        let tab = CoatingTables::new(Ggx, 0.001, eta);
        for j in [8usize, 32, 63] {
            let mu = j as f32 / 63.0;
            let smooth = 1.0 - fresnel_dielectric(mu, eta).0;
            assert!(
                (tab.transmittance[j] - smooth).abs() < 2e-3,
                "μ {mu}: {} vs {smooth}",
                tab.transmittance[j]
            );
        }
        let fdr = crate::bsdf::plastic::fresnel_diffuse_reflectance(1.0 / eta);
        assert!(
            (tab.internal_reflectance - fdr).abs() < 1.5e-2,
            "{} vs {fdr}",
            tab.internal_reflectance
        );
    }

    /// Test of the test: a pdf claiming the other distribution is rejected.
    #[test]
    fn chi2_rejects_wrong_pdf() {
        let a = make(Ggx, 0.2, Rgb::splat(0.1), false);
        let b = RoughPlastic {
            distr: Microfacet::new(Beckmann, 0.2, 0.2, true),
            ..a
        };
        let r = Chi2Test::new(200_000, 5).run(
            &SampledAs {
                sampled: a,
                claimed: b,
            },
            Vec3::new(0.7, 0.2, 0.5).normalize(),
        );
        assert!(!r.passes(0.01, 1), "{r:?}");
    }
}
