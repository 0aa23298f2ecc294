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
use super::{AnyBsdf, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use crate::xml::Value;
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

/// An IOR given as a number or one of Mitsuba's names ([`ior_preset`]), positive.
pub(crate) fn ior(p: &Props, name: &str, default: f32) -> Result<f32, SceneError> {
    let v = match p.node().prop(name).map(|x| &x.value) {
        Some(Value::String(_)) => {
            let s = p.string(name, "")?;
            ior_preset(&s).ok_or_else(|| {
                SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    s.clone(),
                    "a number or a known material name such as bk7, water, diamond",
                )
            })?
        }
        _ => p.float(name, default)?,
    };
    if !(v > 0.0) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a positive index of refraction",
        ));
    }
    Ok(v)
}

/// `int_ior`/`ext_ior` as a relative IOR `int/ext`; `int_default` is
/// Mitsuba's default of the plugin; `must_differ` rejects equal indices.
pub(crate) fn relative_ior(
    p: &Props,
    int_default: f32,
    must_differ: bool,
) -> Result<f32, SceneError> {
    let int = ior(p, "int_ior", int_default)?;
    let ext = ior(p, "ext_ior", 1.000277)?;
    if must_differ && int == ext {
        return Err(SceneError::invalid(
            p.node().loc.clone(),
            "the interior and exterior indices of refraction must differ",
        ));
    }
    Ok(int / ext)
}

/// The scene-lifetime `dielectric` (and `thindielectric`, which reads the
/// same parameters).
#[derive(Clone, Debug)]
pub struct DielectricMaterial {
    /// Relative IOR.
    pub eta: f32,
    /// Reflection multiplier.
    pub specular_reflectance: Texture,
    /// Transmission multiplier.
    pub specular_transmittance: Texture,
}

impl DielectricMaterial {
    /// `<bsdf type="dielectric">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            eta: relative_ior(p, 1.5046, false)?,
            specular_reflectance: color_param(b, p, "specular_reflectance", Vec3::ONE)?,
            specular_transmittance: color_param(b, p, "specular_transmittance", Vec3::ONE)?,
        })
    }
}

impl DielectricMaterial {
    /// The smooth boundary at `uv` (also the values of a thin sheet).
    #[inline]
    pub fn dielectric(&self, uv: Vec2) -> Dielectric {
        Dielectric {
            eta: self.eta,
            specular_reflectance: self.specular_reflectance.eval(uv),
            specular_transmittance: self.specular_transmittance.eval(uv),
        }
    }
}

impl BsdfPlugin for DielectricMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Dielectric(self.dielectric(si.uv))
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION.union(BsdfFlags::DELTA_TRANSMISSION)
    }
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

    /// Delta BSDF checks: reflection is chosen with probability F (measured
    /// against the exact Fresnel term from both sides), the white furnace
    /// gives `R + (1 − R)/η²` with the radiance scaling, and everything is finite.
    #[test]
    fn delta_checks() {
        use crate::bsdf::testing::checks;
        let d = Dielectric {
            eta: 1.5046 / 1.000277,
            specular_reflectance: Rgb::ONE,
            specular_transmittance: Rgb::ONE,
        };
        for wo in [
            Vec3::Z,
            Vec3::new(0.6, 0.0, 0.8),
            Vec3::new(0.3, -0.9, 0.1).normalize(),
            Vec3::new(0.2, 0.3, -0.9).normalize(),
            Vec3::new(0.8, 0.0, -0.6),
        ] {
            let (r, _, _, eta_ti) = fresnel_dielectric(wo.z, d.eta);
            let mut rng = crate::math::Pcg32::new(5, 5);
            let n = 40_000;
            let mut nr = 0usize;
            for _ in 0..n {
                let s = d.sample(wo, rng.next_f32(), Vec2::ZERO).unwrap();
                if s.lobe == BsdfFlags::DELTA_REFLECTION {
                    nr += 1;
                }
            }
            let se = (r * (1.0 - r) / n as f32).sqrt();
            assert!(
                (nr as f32 / n as f32 - r).abs() <= 4.0 * se + 1e-4,
                "{wo}: {nr} vs {r}"
            );
            checks::check_furnace(&d, wo, 6, 40_000, r + (1.0 - r) * eta_ti * eta_ti, 1e-3)
                .unwrap();
        }
        // Total internal reflection beyond the critical angle from inside.
        let s = d
            .sample(Vec3::new(0.8, 0.0, -0.6), 0.999, Vec2::ZERO)
            .unwrap();
        assert_eq!(s.lobe, BsdfFlags::DELTA_REFLECTION);
        checks::check_finite(&d).unwrap();
    }
}
