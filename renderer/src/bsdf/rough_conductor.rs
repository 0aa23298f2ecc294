//! Rough conductor (Mitsuba `roughconductor`): a Cook–Torrance microfacet
//! reflector with the exact conductor Fresnel term per channel,
//! `f·cos θi = F(wo·h) D(h) G1(wo, h) G1(wi, h) / (4 cos θo)`, black below the
//! surface. Sampled through the microfacet normal (visible normals by default).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `distribution` | string | `beckmann` | `beckmann` or `ggx` |
//! | `alpha` | float or texture | 0.1 | isotropic roughness |
//! | `alpha_u`, `alpha_v` | float or texture | — | anisotropic roughness along `s` and `t` (both, instead of `alpha`) |
//! | `sample_visible` | boolean | true | sample visible normals (Heitz and d'Eon 2014) |
//! | `material` | string | `none` | a named metal (`Au`, `Ag`, `Al`, `Cu`, `Cr`), `none` = 100 % reflector |
//! | `eta`, `k` | rgb | 0, 1 | complex IOR, instead of `material` |
//! | `specular_reflectance` | rgb or texture | 1 | multiplier |
//!
//! References: B. Walter, S. Marschner, H. Li, K. Torrance, "Microfacet
//! Models for Refraction through Rough Surfaces", EGSR 2007, eq. 20 (the
//! reflection term), 25–35 (D, G1); E. Heitz, E. d'Eon, "Importance Sampling
//! Microfacet-Based BSDFs using the Distribution of Visible Normals", EGSR 2014.
//! See [`super::microfacet`].
//!
//! ```xml
//! <bsdf type="roughconductor">
//!     <string name="material" value="Au"/>
//!     <string name="distribution" value="ggx"/>
//!     <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/>
//! </bsdf>
//! ```

use super::conductor::conductor_ior;
use super::fresnel::fresnel_conductor;
use super::microfacet::Roughness;
use super::microfacet::{reflect, Microfacet};
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The scene-lifetime `roughconductor`.
#[derive(Clone, Debug)]
pub struct RoughConductorMaterial {
    /// Distribution and roughness.
    pub roughness: Roughness,
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Texture,
}

impl RoughConductorMaterial {
    /// `<bsdf type="roughconductor">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let (eta, k) = conductor_ior(p)?;
        Ok(Self {
            roughness: Roughness::from_props(b, p)?,
            eta,
            k,
            specular_reflectance: color_param(b, p, "specular_reflectance", Vec3::ONE)?,
        })
    }
}

impl BsdfPlugin for RoughConductorMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::RoughConductor(RoughConductor {
            distr: self.roughness.at(si.uv),
            eta: self.eta,
            k: self.k,
            specular_reflectance: self.specular_reflectance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION
    }
}

/// A rough conductor at one shading point.
#[derive(Clone, Copy, Debug)]
pub struct RoughConductor {
    /// The normal distribution (roughness evaluated at the hit).
    pub distr: Microfacet,
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Rgb,
}

impl Bsdf for RoughConductor {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::GLOSSY_REFLECTION
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let h = (wo + wi).normalize();
        let d = self.distr.eval(h);
        if d == 0.0 {
            return Rgb::ZERO;
        }
        let g = self.distr.g(wo, wi, h);
        let f = fresnel_conductor(wo.dot(h), self.eta, self.k);
        f * self.specular_reflectance * (d * g / (4.0 * wo.z))
    }

    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let m = (wo + wi).normalize();
        if wo.dot(m) <= 0.0 || wi.dot(m) <= 0.0 {
            return 0.0;
        }
        let p = if self.distr.sample_visible {
            self.distr.eval(m) * self.distr.smith_g1(wo, m) / (4.0 * wo.z)
        } else {
            self.distr.pdf(wo, m) / (4.0 * wi.dot(m))
        };
        if p.is_finite() {
            p
        } else {
            0.0
        }
    }

    #[inline]
    fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let (m, pdf_m) = self.distr.sample(wo, u);
        let wi = reflect(wo, m);
        if !(pdf_m > 0.0) || wi.z <= 0.0 || wo.dot(m) <= 0.0 {
            return None;
        }
        let g = if self.distr.sample_visible {
            self.distr.smith_g1(wi, m)
        } else {
            self.distr.g(wo, wi, m) * wo.dot(m) / (wo.z * m.z)
        };
        let pdf = pdf_m / (4.0 * wi.dot(m));
        let weight = fresnel_conductor(wo.dot(m), self.eta, self.k) * self.specular_reflectance * g;
        (pdf.is_finite() && pdf > 0.0 && weight.is_finite()).then_some(BsdfSample {
            wi,
            weight,
            pdf,
            lobe: BsdfFlags::GLOSSY_REFLECTION,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::conductor::conductor_preset;
    use crate::bsdf::microfacet::MicrofacetType::{Beckmann, Ggx};
    use crate::bsdf::testing::checks;
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::bsdf::testing::fixtures::SampledAs;

    fn configs() -> Vec<(String, RoughConductor)> {
        let (eta, k) = conductor_preset("Au").unwrap();
        let mut v = Vec::new();
        for kind in [Beckmann, Ggx] {
            for (au, av) in [(0.05, 0.05), (0.3, 0.3), (0.8, 0.8), (0.1, 0.5)] {
                for vis in [true, false] {
                    let distr = Microfacet::new(kind, au, av, vis).with_exact_g1();
                    v.push((
                        format!("{kind:?} {au}/{av} vis {vis}"),
                        RoughConductor {
                            distr,
                            eta,
                            k,
                            specular_reflectance: Rgb::ONE,
                        },
                    ));
                }
            }
        }
        v
    }

    fn incident() -> [Vec3; 3] {
        [
            Vec3::new(0.1, 0.05, 1.0).normalize(),
            Vec3::new(0.6, -0.3, 0.6).normalize(),
            Vec3::new(-0.8, 0.4, 0.15).normalize(),
        ]
    }

    #[test]
    fn chi2() {
        let tests = configs().len() * 3;
        for (name, b) in configs() {
            for (i, wo) in incident().into_iter().enumerate() {
                let r = Chi2Test::new(200_000, 100 + i as u64).run(&b, wo);
                eprintln!("roughconductor {name} wo {wo}: p = {:.3e}", r.p_value);
                assert!(r.passes(0.01, tests), "{name}, wo {wo}: {r:?}");
                assert!(r.pdf_mismatches <= 20, "{name}: {r:?}");
            }
        }
    }

    /// Test of the test: GGX sampled while `pdf` claims Beckmann is rejected.
    #[test]
    fn chi2_rejects_wrong_pdf() {
        let mk = |kind| RoughConductor {
            distr: Microfacet::new(kind, 0.3, 0.3, true),
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Rgb::ONE,
        };
        let r = Chi2Test::new(200_000, 5).run(
            &SampledAs {
                sampled: mk(Ggx),
                claimed: mk(Beckmann),
            },
            incident()[1],
        );
        assert!(!r.passes(0.01, 1), "{r:?}");
    }

    #[test]
    fn consistency_reciprocity_energy_finite() {
        for (name, b) in configs() {
            for (i, wo) in incident().into_iter().enumerate() {
                checks::check_consistency(&b, wo, 7 + i as u64, 5000, 2e-3)
                    .map_err(|e| format!("{name}: {e}"))
                    .unwrap();
                checks::check_energy(&b, wo, 9 + i as u64, 20_000)
                    .map_err(|e| format!("{name}: {e}"))
                    .unwrap();
            }
            checks::check_reciprocity(&b, 3, 5000, 1e-3, 1e-5)
                .map_err(|e| format!("{name}: {e}"))
                .unwrap();
            checks::check_finite(&b)
                .map_err(|e| format!("{name}: {e}"))
                .unwrap();
        }
    }

    /// White furnace: a 100 % reflector (η = 0, k = 1) with alpha 0.05 keeps
    /// all energy at normal incidence (single scattering loses < 1 %), and
    /// `eval` integrated over the sphere agrees with the sampled albedo.
    #[test]
    fn furnace() {
        let wo = Vec3::new(0.1, 0.0, 1.0).normalize();
        for kind in [Beckmann, Ggx] {
            let b = RoughConductor {
                distr: Microfacet::new(kind, 0.05, 0.05, true),
                eta: Rgb::ZERO,
                k: Rgb::ONE,
                specular_reflectance: Rgb::ONE,
            };
            checks::check_furnace(&b, wo, 1, 100_000, 1.0, 1e-2).unwrap();
            let b = RoughConductor {
                distr: Microfacet::new(kind, 0.5, 0.5, true),
                ..b
            };
            let s = checks::albedo_by_sampling(&b, wo, 2, 200_000);
            let e = checks::albedo_by_eval(&b, wo, 3, 2_000_000);
            assert!(
                (s.mean.x - e.mean.x).abs() < 4.0 * (s.std_err.x + e.std_err.x) + 1e-3,
                "{kind:?}: {s:?} vs {e:?}"
            );
            assert!(s.mean.x < 1.0 && s.mean.x > 0.6, "{kind:?}: {s:?}");
        }
    }
}
