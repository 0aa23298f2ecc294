//! Null BSDF (Mitsuba `null`): no interaction. A ray reaching the surface
//! continues unchanged (`wi = −wo`, weight 1); `eval` and `pdf` are 0
//! everywhere, so the surface is invisible to emitter sampling, and it is a
//! [`BsdfFlags::NULL`] lobe, which the integrators treat as a delta bounce.
//! Shadow rays pass through it (null transmission 1,
//! [`crate::bsdf::null_transmission`]) up to the integrator's
//! `shadow_crossings`; Mitsuba 3.9.1's `path` stops them there instead (same
//! image in expectation under area and environment light, none through it
//! from point, spot and directional lights; `crate::integrator::path`).
//! Use it for shapes that only bound a medium or carry an emitter.
//!
//! No parameters.
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/null.cpp`.
//!
//! ```xml
//! <shape type="cube"><bsdf type="null"/></shape>
//! ```

use super::{AnyBsdf, Bsdf, BsdfFlags, BsdfPlugin, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::Builder;
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The pass-through BSDF; it is its own scene-lifetime plugin.
#[derive(Clone, Copy, Debug, Default)]
pub struct Null;

impl Null {
    /// `<bsdf type="null">` (no parameters).
    pub(crate) fn from_props(_b: &mut Builder, _p: &Props) -> Result<Self, SceneError> {
        Ok(Self)
    }
}

impl BsdfPlugin for Null {
    #[inline]
    fn at(&self, _si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Null(Null)
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }
}

impl Bsdf for Null {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }

    #[inline]
    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    #[inline]
    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        Attenuator { factor: Rgb::ONE }.sample(wo, u_lobe, u)
    }
}

/// A pass-through that scales the light by `factor` (a [`BsdfFlags::NULL`]
/// lobe): [`Null`] with `factor = 1`, and the unpolarized `polarizer`,
/// `retarder` and `circular`.
#[derive(Clone, Copy, Debug)]
pub struct Attenuator {
    /// The weight of the straight-through sample (and the null transmission).
    pub factor: Rgb,
}

impl Bsdf for Attenuator {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }

    #[inline]
    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    #[inline]
    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, _u_lobe: f32, _u: Vec2) -> Option<BsdfSample> {
        Some(BsdfSample {
            wi: -wo,
            weight: self.factor,
            pdf: 1.0,
            lobe: BsdfFlags::NULL,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mitsuba 3.9.1 (`scalar_rgb`, `BSDF.sample`/`eval`/`pdf` of `null`):
    /// `wo = −si.wi`, pdf 1, weight 1, sampled type Null; eval and pdf 0.
    #[test]
    fn passes_through() {
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        for u in [0.0, 0.5, 0.999] {
            let s = Null.sample(wo, u, Vec2::new(u, 1.0 - u)).unwrap();
            assert_eq!((s.wi, s.weight, s.pdf, s.lobe), (-wo, Rgb::ONE, 1.0, BsdfFlags::NULL));
        }
        assert_eq!(Null.eval(wo, -wo), Rgb::ZERO);
        assert_eq!(Null.pdf(wo, -wo), 0.0);
        assert!(Bsdf::flags(&Null).has(BsdfFlags::DELTA));
    }
}
