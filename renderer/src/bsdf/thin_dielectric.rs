//! Thin dielectric sheet (Mitsuba `thindielectric`): a slab so thin that a
//! ray leaves it where it entered, without refraction. Internal
//! reflections are summed in closed form: with `R` the single-interface
//! Fresnel reflectance at `|cos θo|`, the sheet reflects `R' = 2R/(1+R)` and
//! transmits `1 − R'`. Reflection is a mirror; transmission continues the ray
//! unchanged (`wi = −wo`, Mitsuba's `Null` lobe). Both sides behave the same.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `int_ior` | float or name | `bk7` (1.5046) | IOR of the sheet |
//! | `ext_ior` | float or name | `air` (1.000277) | IOR around it |
//! | `specular_reflectance` | rgb or texture | 1 | reflection multiplier |
//! | `specular_transmittance` | rgb or texture | 1 | transmission multiplier |
//!
//! Reference: the geometric series of reflections inside a plane-parallel
//! slab, e.g. M. Pharr, W. Jakob, G. Humphreys, *Physically Based Rendering*,
//! 3rd ed., §14.1.5 (`ThinDielectricBxDF` in pbrt-v4, eq. 9.24 of the 4th ed.).
//!
//! ```xml
//! <bsdf type="thindielectric"><string name="int_ior" value="bk7"/></bsdf>
//! ```

use super::dielectric::DielectricMaterial;
use super::fresnel::fresnel_dielectric;
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::Builder;
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The scene-lifetime `thindielectric` (the parameters of `dielectric`).
#[derive(Clone, Debug)]
pub struct ThinDielectricMaterial(pub DielectricMaterial);

impl ThinDielectricMaterial {
    /// `<bsdf type="thindielectric">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        DielectricMaterial::from_props(b, p).map(Self)
    }
}

impl BsdfPlugin for ThinDielectricMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        let d = self.0.dielectric(si.uv);
        AnyBsdf::ThinDielectric(ThinDielectric {
            eta: d.eta,
            specular_reflectance: d.specular_reflectance,
            specular_transmittance: d.specular_transmittance,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::NULL)
    }
}

/// A thin dielectric sheet.
#[derive(Clone, Copy, Debug)]
pub struct ThinDielectric {
    /// Relative IOR `η_int/η_ext`.
    pub eta: f32,
    /// Reflection multiplier.
    pub specular_reflectance: Rgb,
    /// Transmission multiplier.
    pub specular_transmittance: Rgb,
}

impl ThinDielectric {
    /// The sheet's reflectance `2R/(1+R)` at `|cos θ|`.
    #[inline]
    pub fn reflectance(&self, cos_theta: f32) -> f32 {
        let r = fresnel_dielectric(cos_theta.abs(), self.eta).0;
        2.0 * r / (1.0 + r)
    }
}

impl Bsdf for ThinDielectric {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::NULL)
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, _u: Vec2) -> Option<BsdfSample> {
        let r = self.reflectance(wo.z);
        if u_lobe <= r {
            Some(BsdfSample {
                wi: Vec3::new(-wo.x, -wo.y, wo.z),
                weight: self.specular_reflectance,
                pdf: r,
                lobe: BsdfFlags::DELTA_REFLECTION,
                eta: 1.0,
            })
        } else {
            Some(BsdfSample {
                wi: -wo,
                weight: self.specular_transmittance,
                pdf: 1.0 - r,
                lobe: BsdfFlags::NULL,
                eta: 1.0,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::testing::checks;

    /// Delta BSDF: consistency of the lobe choice, energy conservation (a
    /// white sheet is a white furnace: R' + T' = 1) from both sides, finiteness.
    #[test]
    fn delta_checks() {
        let b = ThinDielectric {
            eta: 1.5046 / 1.000277,
            specular_reflectance: Rgb::ONE,
            specular_transmittance: Rgb::ONE,
        };
        for wo in [
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(0.6, 0.0, 0.8),
            Vec3::new(0.3, -0.9, 0.1).normalize(),
            Vec3::new(0.2, 0.3, -0.9).normalize(),
        ] {
            checks::check_furnace(&b, wo, 1, 20_000, 1.0, 1e-5).unwrap();
            // The fraction of reflected samples is R' = 2R/(1+R).
            let (mut nr, n) = (0usize, 20_000);
            let mut rng = crate::math::Pcg32::new(4, 4);
            for _ in 0..n {
                let s = b.sample(wo, rng.next_f32(), Vec2::ZERO).unwrap();
                if s.lobe == BsdfFlags::DELTA_REFLECTION {
                    assert_eq!(s.wi, Vec3::new(-wo.x, -wo.y, wo.z));
                    nr += 1;
                } else {
                    assert_eq!(s.wi, -wo);
                    assert_eq!(s.lobe, BsdfFlags::NULL);
                }
            }
            let r = b.reflectance(wo.z);
            let se = (r * (1.0 - r) / n as f32).sqrt();
            assert!(
                (nr as f32 / n as f32 - r).abs() < 4.0 * se + 1e-4,
                "{wo}: {nr} vs {r}"
            );
        }
        // Normal incidence on glass: R = 0.04, so R' = 0.0769.
        let g = ThinDielectric { eta: 1.5, ..b };
        assert!((g.reflectance(1.0) - 0.08 / 1.04).abs() < 1e-6);
        // A coloured sheet reflects and transmits its multipliers only.
        let c = ThinDielectric {
            specular_transmittance: Rgb::new(0.5, 0.2, 0.1),
            ..b
        };
        checks::check_energy(&c, Vec3::Z, 2, 10_000).unwrap();
        checks::check_finite(&b).unwrap();
    }
}
