//! Rough dielectric interface (Mitsuba `roughdielectric`): Walter et al.'s
//! microfacet model of reflection and refraction through a rough boundary,
//! both lobes, from either side. Reflection
//! `f·cos θi = F D G / (4 |cos θo|)`; refraction
//! `f·cos θi = (1/η)² |(1−F) D G η² (wo·m)(wi·m) / (cos θo (wo·m + η wi·m)²)|`
//! with `η` the relative IOR seen from `wo`'s side and the `(1/η)²` radiance
//! scaling. Sampling picks the normal (visible normals by default, else
//! Walter's roughness-widened `D cos`), then reflection with probability `F`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `int_ior` | float or name | `bk7` (1.5046) | interior IOR |
//! | `ext_ior` | float or name | `air` (1.000277) | exterior IOR |
//! | `distribution` | string | `beckmann` | `beckmann` or `ggx` |
//! | `alpha` | float or texture | 0.1 | isotropic roughness |
//! | `alpha_u`, `alpha_v` | float or texture | — | anisotropic roughness (both, instead of `alpha`) |
//! | `sample_visible` | boolean | true | sample visible normals |
//! | `specular_reflectance` | rgb or texture | 1 | reflection multiplier |
//! | `specular_transmittance` | rgb or texture | 1 | transmission multiplier |
//!
//! References: B. Walter, S. Marschner, H. Li, K. Torrance, "Microfacet
//! Models for Refraction through Rough Surfaces", EGSR 2007, eq. 20–21 (BSDF),
//! 14–17 (Jacobians), 38–41 (sampling), and the `1.2 − 0.2√|cos θo|` roughness
//! scaling of §5.3; Heitz and d'Eon 2014 for visible normals.
//!
//! One deliberate difference: with `sample_visible = false` the sample weight
//! is `f/pdf` of the widened sampling density. Mitsuba 3.9.1 divides by the
//! unwidened `D cos θm` there, which biases its estimate; with the default
//! `sample_visible = true` both agree exactly.
//!
//! ```xml
//! <bsdf type="roughdielectric">
//!     <string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>
//!     <string name="int_ior" value="bk7"/>
//! </bsdf>
//! ```

use super::dielectric::relative_ior;
use super::fresnel::fresnel_dielectric;
use super::microfacet::Roughness;
use super::microfacet::{reflect, refract, Microfacet};
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The scene-lifetime `roughdielectric`.
#[derive(Clone, Debug)]
pub struct RoughDielectricMaterial {
    /// Distribution and roughness.
    pub roughness: Roughness,
    /// Relative IOR.
    pub eta: f32,
    /// Reflection multiplier.
    pub specular_reflectance: Texture,
    /// Transmission multiplier.
    pub specular_transmittance: Texture,
}

impl RoughDielectricMaterial {
    /// `<bsdf type="roughdielectric">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            eta: relative_ior(p, 1.5046, true)?,
            roughness: Roughness::from_props(b, p)?,
            specular_reflectance: color_param(b, p, "specular_reflectance", Vec3::ONE)?,
            specular_transmittance: color_param(b, p, "specular_transmittance", Vec3::ONE)?,
        })
    }
}

impl BsdfPlugin for RoughDielectricMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::RoughDielectric(RoughDielectric {
            distr: self.roughness.at(si.uv),
            eta: self.eta,
            specular_reflectance: self.specular_reflectance.eval(si.uv),
            specular_transmittance: self.specular_transmittance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::GLOSSY_TRANSMISSION)
    }
}

/// A rough dielectric at one shading point.
#[derive(Clone, Copy, Debug)]
pub struct RoughDielectric {
    /// The normal distribution.
    pub distr: Microfacet,
    /// Relative IOR `η_int/η_ext`.
    pub eta: f32,
    /// Reflection multiplier.
    pub specular_reflectance: Rgb,
    /// Transmission multiplier.
    pub specular_transmittance: Rgb,
}

impl RoughDielectric {
    /// The distribution used for sampling (Walter's widening without visible normals).
    #[inline]
    fn sample_distr(&self, cos_o: f32) -> Microfacet {
        if self.distr.sample_visible {
            self.distr
        } else {
            self.distr.scaled(1.2 - 0.2 * cos_o.abs().sqrt())
        }
    }

    /// The generalised half vector, oriented to +z, and the eta seen from `wo`.
    #[inline]
    fn half(&self, wo: Vec3, wi: Vec3) -> (Vec3, bool, f32) {
        let reflect = wo.z * wi.z > 0.0;
        let eta = if wo.z > 0.0 { self.eta } else { 1.0 / self.eta };
        let m = (wo + wi * if reflect { 1.0 } else { eta }).normalize();
        (if m.z < 0.0 { -m } else { m }, reflect, eta)
    }
}

impl Bsdf for RoughDielectric {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::GLOSSY_TRANSMISSION)
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z == 0.0 || wi.z == 0.0 {
            return Rgb::ZERO;
        }
        let (m, reflect, eta) = self.half(wo, wi);
        let (dwo, dwi) = (wo.dot(m), wi.dot(m));
        if dwo * wo.z <= 0.0 || dwi * wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let d = self.distr.eval(m);
        let f = fresnel_dielectric(dwo, self.eta).0;
        let g = self.distr.g(wo, wi, m);
        let v = if reflect {
            self.specular_reflectance * (f * d * g / (4.0 * wo.z.abs()))
        } else {
            let scale = 1.0 / (eta * eta);
            let denom = dwo + eta * dwi;
            self.specular_transmittance
                * ((scale * (1.0 - f) * d * g * eta * eta * dwo * dwi) / (wo.z * denom * denom))
                    .abs()
        };
        if v.is_finite() {
            v
        } else {
            Rgb::ZERO
        }
    }

    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z == 0.0 || wi.z == 0.0 {
            return 0.0;
        }
        let (m, reflect, eta) = self.half(wo, wi);
        let (dwo, dwi) = (wo.dot(m), wi.dot(m));
        if dwo * wo.z <= 0.0 || dwi * wi.z <= 0.0 {
            return 0.0;
        }
        let dwh_dwi = if reflect {
            1.0 / (4.0 * dwi)
        } else {
            eta * eta * dwi / (dwo + eta * dwi).powi(2)
        };
        let wo_up = if wo.z < 0.0 { -wo } else { wo };
        let mut p = self.sample_distr(wo.z).pdf(wo_up, m);
        let f = fresnel_dielectric(dwo, self.eta).0;
        p *= if reflect { f } else { 1.0 - f };
        let p = (p * dwh_dwi).abs();
        if p.is_finite() {
            p
        } else {
            0.0
        }
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z == 0.0 {
            return None;
        }
        let wo_up = if wo.z < 0.0 { -wo } else { wo };
        let (m, pdf_m) = self.sample_distr(wo.z).sample(wo_up, u);
        if !(pdf_m > 0.0) {
            return None;
        }
        // A normal facing away from wo (possible without visible sampling) has G1 = 0.
        if wo.dot(m) * wo.z <= 0.0 {
            return None;
        }
        let (f, cos_t, eta_it, eta_ti) = fresnel_dielectric(wo.dot(m), self.eta);
        let (wi, lobe, mut weight, pdf_lobe, eta, dwh_dwi) = if u_lobe <= f {
            let wi = reflect(wo, m);
            (
                wi,
                BsdfFlags::GLOSSY_REFLECTION,
                self.specular_reflectance,
                f,
                1.0,
                1.0 / (4.0 * wi.dot(m)),
            )
        } else {
            let wi = refract(wo, m, cos_t, eta_ti);
            let dwh = eta_it * eta_it * wi.dot(m) / (wo.dot(m) + eta_it * wi.dot(m)).powi(2);
            (
                wi,
                BsdfFlags::GLOSSY_TRANSMISSION,
                self.specular_transmittance * (eta_ti * eta_ti),
                1.0 - f,
                eta_it,
                dwh,
            )
        };
        // The sampled side must match the lobe (reflection stays, refraction crosses).
        let crosses = wi.z * wo.z < 0.0;
        if crosses != (lobe == BsdfFlags::GLOSSY_TRANSMISSION) || wi.z == 0.0 {
            return None;
        }
        let pdf = (pdf_m * pdf_lobe * dwh_dwi).abs();
        if self.distr.sample_visible {
            weight *= self.distr.smith_g1(wi, m);
        } else {
            // f/pdf of the widened sampling density (Mitsuba 3.9.1 uses the
            // unwidened D here, which is biased; see the module docs).
            weight = self.eval(wo, wi) / pdf;
        }
        (pdf.is_finite() && pdf > 0.0 && weight.is_finite() && weight.max_element() > 0.0)
            .then_some(BsdfSample {
                wi,
                weight,
                pdf,
                lobe,
                eta,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::microfacet::MicrofacetType::{Beckmann, Ggx};
    use crate::bsdf::testing::checks::{self, random_direction};
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::math::Pcg32;

    fn configs() -> Vec<(String, RoughDielectric)> {
        let mut v = Vec::new();
        for kind in [Beckmann, Ggx] {
            // alpha ≥ 0.1: a GGX lobe of alpha 0.05 at normal incidence is narrower
            // than the chi-square grid's quadrature resolves (∫pdf comes out 1.0095).
            for (au, av) in [(0.1, 0.1), (0.3, 0.3), (0.7, 0.7), (0.1, 0.4)] {
                for vis in [true, false] {
                    for eta in [1.5, 1.0 / 1.33] {
                        let distr = Microfacet::new(kind, au, av, vis).with_exact_g1();
                        v.push((
                            format!("{kind:?} {au}/{av} vis {vis} eta {eta}"),
                            RoughDielectric {
                                distr,
                                eta,
                                specular_reflectance: Rgb::ONE,
                                specular_transmittance: Rgb::ONE,
                            },
                        ));
                    }
                }
            }
        }
        v
    }

    fn incident() -> [Vec3; 4] {
        [
            // 22°, not near normal: a refracted lobe of alpha 0.1 centred on the
            // pole fits in one Simpson interval of the (cos θ, φ) grid.
            Vec3::new(0.35, 0.1, 0.93).normalize(),
            // 36° (not 48°: for η = 1/1.33 that is the critical angle, where the
            // grid's quadrature cannot resolve a lobe cut by total internal reflection).
            Vec3::new(0.5, -0.25, 0.75).normalize(),
            Vec3::new(-0.8, 0.4, 0.2).normalize(),
            Vec3::new(0.3, 0.2, -0.8).normalize(),
        ]
    }

    #[test]
    fn chi2() {
        let tests = configs().len() * incident().len();
        for (name, b) in configs() {
            for (i, wo) in incident().into_iter().enumerate() {
                let r = Chi2Test::new(200_000, 200 + i as u64).run(&b, wo);
                eprintln!("roughdielectric {name} wo {wo}: p = {:.3e}", r.p_value);
                assert!(r.passes(0.01, tests), "{name}, wo {wo}: {r:?}");
                assert!(r.pdf_mismatches <= 20, "{name}: {r:?}");
            }
        }
    }

    /// Test of the test: a pdf that forgets the Fresnel lobe selection is rejected.
    #[test]
    fn chi2_rejects_wrong_pdf() {
        struct NoFresnel(RoughDielectric);
        impl Bsdf for NoFresnel {
            fn flags(&self) -> BsdfFlags {
                self.0.flags()
            }
            fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
                self.0.eval(wo, wi)
            }
            fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
                // Claims equal lobe probabilities instead of F and 1 − F.
                let (m, _, _) = self.0.half(wo, wi);
                let f = fresnel_dielectric(wo.dot(m), self.0.eta).0;
                let p = self.0.pdf(wo, wi);
                if wo.z * wi.z > 0.0 {
                    p / f.max(1e-6) * 0.5
                } else {
                    p / (1.0 - f).max(1e-6) * 0.5
                }
            }
            fn sample(&self, wo: Vec3, ul: f32, u: Vec2) -> Option<BsdfSample> {
                self.0.sample(wo, ul, u).map(|s| BsdfSample {
                    pdf: self.pdf(wo, s.wi),
                    ..s
                })
            }
        }
        let b = RoughDielectric {
            distr: Microfacet::new(Ggx, 0.3, 0.3, true),
            eta: 1.5,
            specular_reflectance: Rgb::ONE,
            specular_transmittance: Rgb::ONE,
        };
        let r = Chi2Test::new(200_000, 5).run(&NoFresnel(b), incident()[1]);
        assert!(!r.passes(0.01, 1), "{r:?}");
    }

    /// Reflection is reciprocal; refraction obeys the radiance form of
    /// reciprocity `f(a, b)/η_a² = f(b, a)/η_b²` (`a` = `wo`; Veach 1997, eq. 5.14).
    #[test]
    fn reciprocity() {
        for (name, b) in configs() {
            let mut rng = Pcg32::new(3, 3);
            for _ in 0..5000 {
                let (x, y) = (random_direction(&mut rng), random_direction(&mut rng));
                if x.z.abs() < 1e-2 || y.z.abs() < 1e-2 {
                    continue;
                }
                let ior = |v: Vec3| if v.z > 0.0 { 1.0 } else { b.eta };
                let fxy = b.eval(x, y).x / y.z.abs() / ior(x).powi(2);
                let fyx = b.eval(y, x).x / x.z.abs() / ior(y).powi(2);
                assert!(
                    (fxy - fyx).abs() <= 2e-3 * fxy.max(fyx) + 1e-5,
                    "{name}: {x} {y}: {fxy} vs {fyx}"
                );
            }
        }
    }

    #[test]
    fn consistency_energy_finite() {
        for (name, b) in configs() {
            for (i, wo) in incident().into_iter().enumerate() {
                checks::check_consistency(&b, wo, 7 + i as u64, 5000, 2e-3)
                    .map_err(|e| format!("{name}: {e}"))
                    .unwrap();
            }
            checks::check_finite(&b)
                .map_err(|e| format!("{name}: {e}"))
                .unwrap();
        }
    }

    /// Energy: without the radiance scaling (η = 1 on the far side seen as
    /// importance), reflection + transmission of a smooth-ish interface is ≈ 1;
    /// with it, the sampled albedo equals R + (1−R)/η² within the single-scattering loss.
    #[test]
    fn furnace() {
        for kind in [Beckmann, Ggx] {
            for eta in [1.5f32, 1.0 / 1.5] {
                let b = RoughDielectric {
                    distr: Microfacet::new(kind, 0.02, 0.02, true),
                    eta,
                    specular_reflectance: Rgb::ONE,
                    specular_transmittance: Rgb::ONE,
                };
                let wo = Vec3::new(0.2, 0.0, 1.0).normalize();
                let (r, _, _, eta_ti) = fresnel_dielectric(wo.z, eta);
                let expected = r + (1.0 - r) * eta_ti * eta_ti;
                checks::check_furnace(&b, wo, 1, 100_000, expected, 1e-2)
                    .map_err(|e| format!("{kind:?} {eta}: {e}"))
                    .unwrap();
                // Sampled and evaluated albedo agree for a rough interface.
                let b = RoughDielectric {
                    distr: Microfacet::new(kind, 0.4, 0.4, true),
                    ..b
                };
                let s = checks::albedo_by_sampling(&b, wo, 2, 200_000);
                let e = checks::albedo_by_eval(&b, wo, 3, 2_000_000);
                assert!(
                    (s.mean.x - e.mean.x).abs() < 4.0 * (s.std_err.x + e.std_err.x) + 2e-3,
                    "{kind:?} {eta}: {s:?} vs {e:?}"
                );
            }
        }
    }
}
