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
use crate::math::Rgb;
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
