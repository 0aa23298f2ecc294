//! Smooth dielectric interface (Mitsuba `dielectric`): specular reflection
//! and refraction chosen in proportion to the exact Fresnel reflectance.
//! Refracted radiance is scaled by `(η_i/η_t)²` (radiance transport).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `int_ior` | float or name | `bk7` (1.5046) | interior IOR |
//! | `ext_ior` | float or name | `air` (1.000277) | exterior IOR |
//! | `specular_reflectance` | rgb | 1 | reflection multiplier |
//! | `specular_transmittance` | rgb | 1 | transmission multiplier |
//!
//! ```xml
//! <bsdf type="dielectric"><string name="int_ior" value="water"/></bsdf>
//! ```

use super::{fresnel::fresnel_dielectric, Bsdf, BsdfFlags, BsdfSample};
use crate::math::Rgb;
use glam::{Vec2, Vec3};

/// Mitsuba's named IORs.
pub fn ior_preset(name: &str) -> Option<f32> {
    Some(match name {
        "vacuum" => 1.0,
        "helium" => 1.000036,
        "hydrogen" => 1.000132,
        "air" => 1.000277,
        "carbon dioxide" => 1.00045,
        "water" => 1.3330,
        "acetone" => 1.36,
        "ethanol" => 1.361,
        "carbon tetrachloride" => 1.461,
        "glycerol" => 1.4729,
        "benzene" => 1.501,
        "silicone oil" => 1.52045,
        "bromine" => 1.661,
        "water ice" => 1.31,
        "fused quartz" => 1.458,
        "pyrex" => 1.470,
        "acrylic glass" => 1.49,
        "polypropylene" => 1.49,
        "bk7" => 1.5046,
        "sodium chloride" => 1.544,
        "amber" => 1.55,
        "pet" => 1.5750,
        "diamond" => 2.419,
        _ => return None,
    })
}

/// A smooth dielectric boundary with relative IOR `eta = int/ext`.
#[derive(Clone, Copy, Debug)]
pub struct Dielectric {
    /// Relative IOR `η_int / η_ext`.
    pub eta: f32,
    /// Reflection multiplier.
    pub specular_reflectance: Rgb,
    /// Transmission multiplier.
    pub specular_transmittance: Rgb,
}

impl Bsdf for Dielectric {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::DELTA_TRANSMISSION)
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, _u: Vec2) -> Option<BsdfSample> {
        let (r, cos_t, eta_it, eta_ti) = fresnel_dielectric(wo.z, self.eta);
        if u_lobe <= r {
            Some(BsdfSample {
                wi: Vec3::new(-wo.x, -wo.y, wo.z),
                weight: self.specular_reflectance,
                pdf: r,
                lobe: BsdfFlags::DELTA_REFLECTION,
                eta: 1.0,
            })
        } else {
            let wi = Vec3::new(-eta_ti * wo.x, -eta_ti * wo.y, cos_t);
            Some(BsdfSample {
                wi: wi.normalize(),
                weight: self.specular_transmittance * (eta_ti * eta_ti),
                pdf: 1.0 - r,
                lobe: BsdfFlags::DELTA_TRANSMISSION,
                eta: eta_it,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refraction_obeys_snell() {
        let d = Dielectric {
            eta: 1.5,
            specular_reflectance: Rgb::ONE,
            specular_transmittance: Rgb::ONE,
        };
        let wo = Vec3::new(0.6, 0.0, 0.8);
        let s = d.sample(wo, 0.99, Vec2::ZERO).unwrap();
        assert_eq!(s.lobe, BsdfFlags::DELTA_TRANSMISSION);
        let sin_i = 0.6f32;
        let sin_t = (s.wi.x * s.wi.x + s.wi.y * s.wi.y).sqrt();
        assert!((sin_i - 1.5 * sin_t).abs() < 1e-5 && s.wi.z < 0.0);
        assert!((s.weight.x - 1.0 / 2.25).abs() < 1e-5);
        // Seen from inside along the refracted ray, refraction leads back to wo.
        let back = d.sample(s.wi, 0.99, Vec2::ZERO).unwrap();
        assert!((back.wi - wo).length() < 1e-4, "{:?}", back.wi);
        assert!((back.eta - 1.0 / 1.5).abs() < 1e-6);
        let r = d.sample(wo, 0.0, Vec2::ZERO).unwrap();
        assert_eq!(r.wi, Vec3::new(-0.6, 0.0, 0.8));
        assert_eq!(ior_preset("bk7"), Some(1.5046));
    }
}
