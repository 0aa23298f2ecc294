//! # The fabric BSDF built per hit: SpongeCake plus the yarn diffuse lobe
//!
//! [`FabricBsdf`] is what `<bsdf type="fabric">` builds at a shading point: the
//! SpongeCake stack of the yarns there ([`SpongeCake`]) plus, when the
//! material has a non-zero `diffuse_reflectance` or `diffuse_transmittance`,
//! the diffuse lobe of the fabric papers in its **reciprocal** form
//! (`docs/spongecake.md` §6):
//!
//! `f_d = (k_d/π)·[(1 − w_n) + w_n·sqrt(Q(ωi)·Q(ωo))]`,
//! `Q(ω) = max(0, sgn(μ)·ω·n_vis(ω)) / max(1e-4, |μ|)`,
//!
//! with `k_d = k_dR` for reflection and `k_dT` for transmission, `w_n` the
//! normal weight and `n_vis(ω)` the normal of the yarn seen from ω's side (the
//! face yarn from above, else the back yarn; the back yarn from below, else
//! the face yarn). This is where the **yarn normal** enters the shading; the
//! slab itself stays along the mesh normal. Where there is no yarn (a hole)
//! the lobe is absent.
//!
//! Sampling: the diffuse lobe is chosen with probability
//! `P_d = lum(k_dR + k_dT) / (lum(k_dR + k_dT) + 1)`, then the reflection side
//! with probability `lum(k_dR)/lum(k_dR + k_dT)` and a cosine direction on it;
//! otherwise SpongeCake samples. `pdf` is the exact mixture density, and the
//! weight of a continuous sample is the whole `(f_s + f_d)|μi| / pdf`.
//!
//! Reference: Jin et al., "Woven Fabric Capture from a Single Photo",
//! SIGGRAPH Asia 2022, and Tang et al. 2024 (their public code; the
//! non-reciprocal original depends on the light direction only).

use super::spongecake::SpongeCake;
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::math::{luminance, Rgb};
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// The reciprocal yarn diffuse lobe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YarnDiffuse {
    /// `k_dR`, reflection.
    pub reflectance: Rgb,
    /// `k_dT`, transmission.
    pub transmittance: Rgb,
    /// Normal weight `w_n ∈ [0, 1]`.
    pub normal_weight: f32,
    /// Yarn normal seen from above (`z > 0`).
    pub n_top: Vec3,
    /// Yarn normal seen from below.
    pub n_bottom: Vec3,
}

impl YarnDiffuse {
    #[inline]
    fn q(&self, w: Vec3) -> f32 {
        let (n, s) = if w.z > 0.0 {
            (self.n_top, 1.0)
        } else {
            (self.n_bottom, -1.0)
        };
        (s * w.dot(n)).max(0.0) / w.z.abs().max(1e-4)
    }

    /// `f_d·|μi|`.
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        let k = if wo.z * wi.z > 0.0 {
            self.reflectance
        } else {
            self.transmittance
        };
        let w = self.normal_weight;
        let shape = (1.0 - w) + w * (self.q(wo) * self.q(wi)).sqrt();
        k * (FRAC_1_PI * shape * wi.z.abs())
    }

    /// Probability of sampling the reflection side.
    #[inline]
    fn reflect_prob(&self) -> f32 {
        let (r, t) = (luminance(self.reflectance), luminance(self.transmittance));
        if r + t > 0.0 {
            r / (r + t)
        } else {
            0.5
        }
    }

    /// Density of [`Self::sample_dir`].
    #[inline]
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        let pr = self.reflect_prob();
        let side = if wo.z * wi.z > 0.0 { pr } else { 1.0 - pr };
        side * wi.z.abs() * FRAC_1_PI
    }

    /// A cosine direction on the side chosen by `u_side`.
    #[inline]
    pub fn sample_dir(&self, wo: Vec3, u_side: f32, u: Vec2) -> Vec3 {
        let r = u.x.sqrt();
        let phi = std::f32::consts::TAU * u.y;
        let z = (1.0 - u.x).max(0.0).sqrt();
        let up = wo.z > 0.0;
        let reflect = u_side < self.reflect_prob();
        let z = if up == reflect { z } else { -z };
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    /// Total albedo weight used for lobe selection.
    #[inline]
    fn weight(&self) -> f32 {
        luminance(self.reflectance + self.transmittance)
    }
}

/// SpongeCake plus an optional yarn diffuse lobe (a plain value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FabricBsdf {
    /// The microflake stack.
    pub cake: SpongeCake,
    /// The diffuse lobe, if the material has one and there is a yarn.
    pub diffuse: Option<YarnDiffuse>,
}

impl FabricBsdf {
    #[inline]
    fn diffuse_prob(&self) -> f32 {
        self.diffuse.map_or(0.0, |d| {
            let w = d.weight();
            w / (w + 1.0)
        })
    }
}

impl Bsdf for FabricBsdf {
    fn flags(&self) -> BsdfFlags {
        let f = self.cake.flags();
        if self.diffuse.is_some() {
            f.union(BsdfFlags::DIFFUSE_REFLECTION)
                .union(BsdfFlags::DIFFUSE_TRANSMISSION)
        } else {
            f
        }
    }

    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        let f = self.cake.eval(wo, wi);
        match &self.diffuse {
            Some(d) if wo.z.abs() >= 1e-7 && wi.z.abs() >= 1e-7 => f + d.eval(wo, wi),
            _ => f,
        }
    }

    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        let pd = self.diffuse_prob();
        let p = (1.0 - pd) * self.cake.pdf(wo, wi);
        match &self.diffuse {
            Some(d) if wo.z.abs() >= 1e-7 && wi.z.abs() >= 1e-7 => p + pd * d.pdf(wo, wi),
            _ => p,
        }
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let Some(d) = self.diffuse else {
            return self.cake.sample(wo, u_lobe, u);
        };
        if wo.z.abs() < 1e-7 {
            return None;
        }
        let pd = self.diffuse_prob();
        let wi = if u_lobe < pd {
            d.sample_dir(wo, u_lobe / pd, u)
        } else {
            let s =
                self.cake
                    .sample(wo, ((u_lobe - pd) / (1.0 - pd)).min(1.0 - f32::EPSILON), u)?;
            if s.lobe.has(BsdfFlags::DELTA) {
                return Some(BsdfSample {
                    weight: s.weight / (1.0 - pd),
                    ..s
                });
            }
            s.wi
        };
        if wi.z.abs() < 1e-7 || !wi.is_finite() {
            return None;
        }
        let pdf = self.pdf(wo, wi);
        if !(pdf > 0.0) {
            return None;
        }
        let f = self.eval(wo, wi);
        let reflect = wi.z * wo.z > 0.0;
        Some(BsdfSample {
            wi,
            weight: f / pdf,
            pdf,
            lobe: match (u_lobe < pd, reflect) {
                (true, true) => BsdfFlags::DIFFUSE_REFLECTION,
                (true, false) => BsdfFlags::DIFFUSE_TRANSMISSION,
                (false, true) => BsdfFlags::GLOSSY_REFLECTION,
                (false, false) => BsdfFlags::GLOSSY_TRANSMISSION,
            },
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::spongecake::{Layer, Options};
    use crate::bsdf::testing::checks;
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::bsdf::testing::fixtures::SampledAs;

    fn bsdf() -> FabricBsdf {
        let cake = SpongeCake::new(
            [
                Layer::fiber(Vec3::new(0.9, 0.2, 0.3), 0.3, 1.5, Rgb::new(0.8, 0.5, 0.3)).unwrap(),
                Layer::fiber(Vec3::new(-0.1, 1.0, -0.2), 0.4, 1.0, Rgb::splat(0.6)).unwrap(),
            ],
            Options::default(),
        )
        .unwrap();
        FabricBsdf {
            cake,
            diffuse: Some(YarnDiffuse {
                reflectance: Rgb::new(0.2, 0.15, 0.1),
                transmittance: Rgb::new(0.08, 0.05, 0.04),
                normal_weight: 0.6,
                n_top: Vec3::new(0.4, 0.1, 0.9).normalize(),
                n_bottom: Vec3::new(-0.2, 0.3, 0.9).normalize(),
            }),
        }
    }

    /// Chi-square of sample vs pdf, consistency, reciprocity, NaN sweep, energy.
    #[test]
    fn fabric_bsdf_passes_the_bsdf_suite() {
        let b = bsdf();
        let wos = [
            Vec3::new(0.3, 0.0, 0.9).normalize(),
            Vec3::new(0.9, 0.3, 0.15).normalize(),
            Vec3::new(-0.2, 0.5, -0.7).normalize(),
        ];
        for (i, &wo) in wos.iter().enumerate() {
            let r = Chi2Test::new(300_000, 500 + i as u64).run(&b, wo);
            assert!(r.passes(0.01, wos.len()), "wo {wo}: {r:?}");
            assert_eq!(r.pdf_mismatches, 0);
            checks::check_consistency(&b, wo, 40 + i as u64, 3000, 2e-4).unwrap();
            checks::check_energy(&b, wo, 60 + i as u64, 50_000).unwrap();
        }
        checks::check_reciprocity(&b, 7, 20_000, 1e-4, 1e-6).unwrap();
        checks::check_finite(&b).unwrap();
    }

    /// Without a diffuse lobe it is SpongeCake exactly; with one, eval adds `f_d`.
    #[test]
    fn diffuse_adds_to_spongecake() {
        let b = bsdf();
        let plain = FabricBsdf { diffuse: None, ..b };
        let (wo, wi) = (
            Vec3::new(0.3, 0.1, 0.9).normalize(),
            Vec3::new(-0.4, 0.2, 0.8).normalize(),
        );
        assert_eq!(plain.eval(wo, wi), b.cake.eval(wo, wi));
        assert_eq!(plain.pdf(wo, wi), b.cake.pdf(wo, wi));
        let d = b.diffuse.unwrap();
        assert!(
            (b.eval(wo, wi) - b.cake.eval(wo, wi) - d.eval(wo, wi))
                .abs()
                .max_element()
                < 1e-6
        );
        // the yarn normal matters: turning it changes the lobe
        let turned = YarnDiffuse {
            n_top: Vec3::Z,
            ..d
        };
        assert!((turned.eval(wo, wi) - d.eval(wo, wi)).abs().max_element() > 1e-3);
    }

    /// The chi-square test above can fail: the same sampler judged against a
    /// pdf whose diffuse side split is swapped is rejected.
    #[test]
    fn chi2_rejects_a_wrong_diffuse_pdf() {
        let b = bsdf();
        let mut d = b.diffuse.unwrap();
        std::mem::swap(&mut d.reflectance, &mut d.transmittance);
        let wrong = SampledAs {
            sampled: b,
            claimed: FabricBsdf {
                diffuse: Some(d),
                ..b
            },
        };
        let wo = Vec3::new(0.3, 0.0, 0.9).normalize();
        let r = Chi2Test::new(300_000, 77).run(&wrong, wo);
        assert!(!r.passes(0.01, 1), "{r:?}");
    }
}
