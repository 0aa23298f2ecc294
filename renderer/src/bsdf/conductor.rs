//! Smooth conductor (Mitsuba `conductor`): a mirror with the exact
//! unpolarised conductor Fresnel term, per channel.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `material` | string | `none` | a named metal (`Au`, `Ag`, `Al`, `Cu`, `Cr`) or `none` (η = 0, k = 1: a 100 % mirror) |
//! | `eta`, `k` | rgb | — | complex IOR, instead of `material` |
//! | `specular_reflectance` | rgb or texture | 1 | multiplier |
//!
//! ```xml
//! <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
//! ```

use super::{fresnel::fresnel_conductor, Bsdf, BsdfFlags, BsdfSample};
use super::{AnyBsdf, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// A perfectly smooth conductor.
#[derive(Clone, Copy, Debug)]
pub struct Conductor {
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Rgb,
}

/// Mitsuba's RGB presets `(η, k)` for named conductors (spec §7).
pub fn conductor_preset(name: &str) -> Option<(Rgb, Rgb)> {
    Some(match name {
        "none" => (Rgb::ZERO, Rgb::ONE),
        "Au" => (
            Rgb::new(0.1430, 0.3753, 1.4420),
            Rgb::new(3.9830, 2.3856, 1.6034),
        ),
        "Ag" => (
            Rgb::new(0.1553, 0.1167, 0.1384),
            Rgb::new(4.8284, 3.1222, 2.1469),
        ),
        "Al" => (
            Rgb::new(1.6575, 0.8804, 0.5212),
            Rgb::new(9.2238, 6.2695, 4.8370),
        ),
        "Cu" => (
            Rgb::new(0.2010, 0.9237, 1.1022),
            Rgb::new(3.9133, 2.4530, 2.1421),
        ),
        "Cr" => (
            Rgb::new(4.3697, 2.9165, 1.6549),
            Rgb::new(5.2065, 4.2313, 3.7547),
        ),
        _ => return None,
    })
}

/// `material` or `eta`/`k` of a conductor (`conductor`, `roughconductor`).
pub(crate) fn conductor_ior(p: &Props) -> Result<(Rgb, Rgb), SceneError> {
    Ok(
        match (p.string_opt("material")?, p.has("eta") || p.has("k")) {
            (Some(m), true) if m != "none" => {
                return Err(SceneError::invalid(
                    p.node().loc.clone(),
                    "give either material or eta/k, not both",
                ))
            }
            (_, true) => (
                p.unbounded_rgb("eta", Vec3::ZERO)?,
                p.unbounded_rgb("k", Vec3::ONE)?,
            ),
            (name, false) => {
                let name = name.unwrap_or_else(|| "none".into());
                conductor_preset(&name).ok_or_else(|| {
                    SceneError::bad_value(
                        p.loc_of("material"),
                        "material",
                        name.clone(),
                        "none, Au, Ag, Al, Cu or Cr",
                    )
                })?
            }
        },
    )
}

/// The scene-lifetime `conductor`.
#[derive(Clone, Debug)]
pub struct ConductorMaterial {
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Texture,
}

impl ConductorMaterial {
    /// `<bsdf type="conductor">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let (eta, k) = conductor_ior(p)?;
        Ok(Self {
            eta,
            k,
            specular_reflectance: color_param(b, p, "specular_reflectance", Vec3::ONE)?,
        })
    }
}

impl BsdfPlugin for ConductorMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Conductor(Conductor {
            eta: self.eta,
            k: self.k,
            specular_reflectance: self.specular_reflectance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION
    }
}

impl Bsdf for Conductor {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, _u_lobe: f32, _u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let weight = fresnel_conductor(wo.z, self.eta, self.k) * self.specular_reflectance;
        Some(BsdfSample {
            wi: Vec3::new(-wo.x, -wo.y, wo.z),
            weight,
            pdf: 1.0,
            lobe: BsdfFlags::DELTA_REFLECTION,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::testing::checks;

    /// Delta BSDF checks (no chi-square: there is no density): the mirror
    /// direction, Mitsuba's "none" (η = 0, k = 1) is a white furnace at every
    /// angle, a preset never reflects more than 1, black from below, finite.
    #[test]
    fn delta_checks() {
        let none = Conductor {
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Rgb::ONE,
        };
        let (eta, k) = conductor_preset("Au").unwrap();
        let au = Conductor {
            eta,
            k,
            specular_reflectance: Rgb::ONE,
        };
        for wo in [
            Vec3::Z,
            Vec3::new(0.6, 0.0, 0.8),
            Vec3::new(0.3, -0.9, 0.1).normalize(),
        ] {
            checks::check_furnace(&none, wo, 1, 1000, 1.0, 1e-5).unwrap();
            let e = checks::check_energy(&au, wo, 2, 1000).unwrap();
            assert!(
                e.mean.x > 0.9 && e.mean.z < e.mean.y && e.mean.y < e.mean.x,
                "gold is yellow: {:?}",
                e.mean
            );
            let s = au.sample(wo, 0.5, Vec2::splat(0.5)).unwrap();
            assert_eq!(s.wi, Vec3::new(-wo.x, -wo.y, wo.z));
            assert_eq!(s.lobe, BsdfFlags::DELTA_REFLECTION);
        }
        assert!(au
            .sample(Vec3::new(0.0, 0.6, -0.8), 0.5, Vec2::ZERO)
            .is_none());
        assert_eq!(au.eval(Vec3::Z, Vec3::Z), Rgb::ZERO);
        checks::check_finite(&au).unwrap();
        // Normal incidence on gold: ((η−1)² + k²)/((η+1)² + k²) per channel.
        let f = au.sample(Vec3::Z, 0.5, Vec2::ZERO).unwrap().weight;
        let r = |e: f32, k: f32| ((e - 1.0).powi(2) + k * k) / ((e + 1.0).powi(2) + k * k);
        assert!(
            (f - Rgb::new(r(eta.x, k.x), r(eta.y, k.y), r(eta.z, k.z)))
                .abs()
                .max_element()
                < 1e-5,
            "{f}"
        );
    }
}
