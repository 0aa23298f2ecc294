//! Smooth plastic (Mitsuba `plastic`): a diffuse base under a smooth
//! dielectric coating. The coating reflects specularly with Fresnel
//! reflectance `F(cos θo)`; the base is seen through it,
//! `f = ρ' (1 − F(cos θo)) (1 − F(cos θi)) / (π η²)`, with internal
//! scattering accounted for by `ρ' = ρ/(1 − F_dr)` or, if `nonlinear`,
//! `ρ' = ρ/(1 − ρ F_dr)`; `F_dr` is the diffuse Fresnel reflectance of the
//! inside of the coating. Black below the surface. Lobes are sampled in
//! proportion to `F·s̄` and `(1 − F)·d̄` (mean reflectances).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `diffuse_reflectance` | rgb or texture | 0.5 | base albedo ρ |
//! | `specular_reflectance` | rgb or texture | 1 | coating multiplier |
//! | `int_ior` | float or name | `polypropylene` (1.49) | coating IOR |
//! | `ext_ior` | float or name | `air` (1.000277) | exterior IOR |
//! | `nonlinear` | boolean | false | account for colour shifts from internal scattering |
//!
//! References: C. Kelemen, L. Szirmay-Kalos, "A Microfacet Based Coupled
//! Specular-Matte BRDF Model with Importance Sampling", Eurographics 2001
//! (the layered split); W. Egan, T. Hilgeman, *Optical Properties of
//! Inhomogeneous Materials*, 1979 (the `F_dr` fit, [`fresnel_diffuse_reflectance`]);
//! W. Jakob, Mitsuba documentation, `plastic` (the `nonlinear` term).
//!
//! ```xml
//! <bsdf type="plastic">
//!     <rgb name="diffuse_reflectance" value="0.1, 0.27, 0.36"/>
//!     <float name="int_ior" value="1.9"/>
//! </bsdf>
//! ```

use super::dielectric::relative_ior;
use super::fresnel::fresnel_dielectric;
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::{warp, Rgb};
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// Hemispherically averaged Fresnel reflectance of an interface with
/// relative IOR `eta` (Mitsuba `fresnel_diffuse_reflectance`): the
/// Egan–Hilgeman fit for `eta < 1`, d'Eon and Irving's polynomial otherwise.
pub fn fresnel_diffuse_reflectance(eta: f32) -> f32 {
    if eta < 1.0 {
        -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta
    } else {
        let inv = 1.0 / eta;
        let (i2, i3, i4, i5) = (inv * inv, inv * inv * inv, inv.powi(4), inv.powi(5));
        0.919317 - 3.4793 * inv + 6.75335 * i2 - 7.80989 * i3 + 4.98554 * i4 - 1.36881 * i5
    }
}

/// Mitsuba's lobe weight of the plastics: `s̄/(d̄ + s̄)` from the textures' means (0.5 if both are 0).
pub(crate) fn sampling_weight(diffuse: &Texture, specular: &Texture) -> f32 {
    let (d, s) = (diffuse.mean(), specular.mean());
    if d + s > 0.0 {
        s / (d + s)
    } else {
        0.5
    }
}

/// The scene-lifetime `plastic`.
#[derive(Clone, Debug)]
pub struct PlasticMaterial {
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
}

impl PlasticMaterial {
    /// `<bsdf type="plastic">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let diffuse_reflectance = color_param(b, p, "diffuse_reflectance", Vec3::splat(0.5))?;
        let specular_reflectance = color_param(b, p, "specular_reflectance", Vec3::ONE)?;
        Ok(Self {
            eta: relative_ior(p, 1.49, false)?,
            specular_sampling_weight: sampling_weight(&diffuse_reflectance, &specular_reflectance),
            diffuse_reflectance,
            specular_reflectance,
            nonlinear: p.bool("nonlinear", false)?,
        })
    }
}

impl BsdfPlugin for PlasticMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Plastic(Plastic {
            eta: self.eta,
            diffuse_reflectance: self.diffuse_reflectance.eval(si.uv),
            specular_reflectance: self.specular_reflectance.eval(si.uv),
            fdr_int: fresnel_diffuse_reflectance(1.0 / self.eta),
            specular_sampling_weight: self.specular_sampling_weight,
            nonlinear: self.nonlinear,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION)
    }
}

/// A smooth plastic at one shading point.
#[derive(Clone, Copy, Debug)]
pub struct Plastic {
    /// Relative IOR of the coating.
    pub eta: f32,
    /// Base albedo ρ.
    pub diffuse_reflectance: Rgb,
    /// Coating multiplier.
    pub specular_reflectance: Rgb,
    /// `F_dr` of the coating's inside (`fresnel_diffuse_reflectance(1/η)`).
    pub fdr_int: f32,
    /// Probability weight of the specular lobe, `s̄/(d̄ + s̄)` from the textures' means.
    pub specular_sampling_weight: f32,
    /// `ρ/(1 − ρ F_dr)` instead of `ρ/(1 − F_dr)`.
    pub nonlinear: bool,
}

impl Plastic {
    #[inline]
    fn diffuse(&self) -> Rgb {
        let d = self.diffuse_reflectance;
        let denom = if self.nonlinear {
            Rgb::ONE - d * self.fdr_int
        } else {
            Rgb::splat(1.0 - self.fdr_int)
        };
        d / denom / (self.eta * self.eta)
    }

    #[inline]
    fn prob_specular(&self, f_o: f32) -> f32 {
        let ps = f_o * self.specular_sampling_weight;
        let pd = (1.0 - f_o) * (1.0 - self.specular_sampling_weight);
        ps / (ps + pd)
    }
}

impl Bsdf for Plastic {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::DIFFUSE_REFLECTION)
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        let f_o = fresnel_dielectric(wo.z, self.eta).0;
        let f_i = fresnel_dielectric(wi.z, self.eta).0;
        self.diffuse() * (warp::cosine_hemisphere_pdf(wi) * (1.0 - f_o) * (1.0 - f_i))
    }

    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let f_o = fresnel_dielectric(wo.z, self.eta).0;
        warp::cosine_hemisphere_pdf(wi) * (1.0 - self.prob_specular(f_o))
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let f_o = fresnel_dielectric(wo.z, self.eta).0;
        let ps = self.prob_specular(f_o);
        if u_lobe < ps {
            return Some(BsdfSample {
                wi: Vec3::new(-wo.x, -wo.y, wo.z),
                weight: self.specular_reflectance * (f_o / ps),
                pdf: ps,
                lobe: BsdfFlags::DELTA_REFLECTION,
                eta: 1.0,
            });
        }
        let wi = warp::square_to_cosine_hemisphere(u);
        if wi.z <= 0.0 {
            return None;
        }
        let pd = 1.0 - ps;
        let f_i = fresnel_dielectric(wi.z, self.eta).0;
        Some(BsdfSample {
            wi,
            weight: self.diffuse() * ((1.0 - f_o) * (1.0 - f_i) / pd),
            pdf: warp::cosine_hemisphere_pdf(wi) * pd,
            lobe: BsdfFlags::DIFFUSE_REFLECTION,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::testing::checks;
    use crate::bsdf::testing::chi2::Chi2Test;

    fn make(rho: Rgb, nonlinear: bool) -> Plastic {
        let eta = 1.49 / 1.000277;
        let sw = 1.0 / (crate::math::luminance(rho).max(0.0) + 1.0);
        Plastic {
            eta,
            diffuse_reflectance: rho,
            specular_reflectance: Rgb::ONE,
            fdr_int: fresnel_diffuse_reflectance(1.0 / eta),
            specular_sampling_weight: sw,
            nonlinear,
        }
    }

    #[test]
    fn fdr_matches_spec() {
        // spec §7: 0.591 for η = 1.49 (e = 1/η).
        assert!((fresnel_diffuse_reflectance(1.0 / 1.49) - 0.591).abs() < 1e-3);
    }

    #[test]
    fn chi2_and_checks() {
        let dirs = [
            Vec3::new(0.1, 0.0, 1.0).normalize(),
            Vec3::new(0.7, 0.2, 0.5).normalize(),
            Vec3::new(-0.9, 0.1, 0.1).normalize(),
        ];
        let cfgs = [
            make(Rgb::new(0.8, 0.3, 0.1), false),
            make(Rgb::new(0.8, 0.3, 0.1), true),
            make(Rgb::splat(0.05), false),
        ];
        for b in cfgs {
            for (i, wo) in dirs.into_iter().enumerate() {
                let r = Chi2Test::new(200_000, 300 + i as u64).run(&b, wo);
                eprintln!(
                    "plastic nonlinear {} wo {wo}: p = {:.3e}",
                    b.nonlinear, r.p_value
                );
                assert!(r.passes(0.01, 9), "{b:?} {wo}: {r:?}");
                checks::check_consistency(&b, wo, 1, 5000, 1e-4).unwrap();
                checks::check_energy(&b, wo, 2, 20_000).unwrap();
            }
            checks::check_reciprocity(&b, 3, 5000, 1e-4, 0.0).unwrap();
            checks::check_finite(&b).unwrap();
        }
    }

    /// A white base under the coating: the albedo (specular + diffuse) stays
    /// below 1 for the linear model; the nonlinear model with ρ = 1 equals the
    /// linear one (ρ/(1 − ρF) = ρ/(1 − F) at ρ = 1).
    #[test]
    fn furnace() {
        let wo = Vec3::new(0.3, 0.0, 0.9).normalize();
        let lin = checks::albedo_by_sampling(&make(Rgb::ONE, false), wo, 1, 200_000);
        let nl = checks::albedo_by_sampling(&make(Rgb::ONE, true), wo, 1, 200_000);
        assert!((lin.mean.x - nl.mean.x).abs() < 1e-5);
        // Single scattering with the exact F_dr sums to ≈ 1 for ρ = 1:
        // F(θo) + (1 − F(θo)) ∫(1−F(θi))cos/π /(η²(1 − F_dr)) with ∫ = 1 − F_dr_ext.
        let f_o = fresnel_dielectric(wo.z, 1.49 / 1.000277).0;
        assert!(lin.mean.x > f_o && lin.mean.x < 1.02, "{lin:?}");
        // Test of the test: a pdf that ignores the specular lobe's share is caught.
        struct Wrong(Plastic);
        impl Bsdf for Wrong {
            fn flags(&self) -> BsdfFlags {
                self.0.flags()
            }
            fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
                self.0.eval(wo, wi)
            }
            fn pdf(&self, _wo: Vec3, wi: Vec3) -> f32 {
                warp::cosine_hemisphere_pdf(wi)
            }
            fn sample(&self, wo: Vec3, ul: f32, u: Vec2) -> Option<BsdfSample> {
                self.0.sample(wo, ul, u)
            }
        }
        let r = Chi2Test::new(200_000, 5).run(
            &Wrong(make(Rgb::splat(0.1), false)),
            Vec3::new(-0.9, 0.1, 0.1).normalize(),
        );
        assert!(!r.passes(0.01, 1), "{r:?}");
    }
}
