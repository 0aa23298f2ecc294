//! Isotropic phase function (Mitsuba `isotropic`): every direction equally
//! likely, `p(wo, wi) = 1/(4π)`. Sampled uniformly on the sphere. The
//! default phase function of a medium that names none.
//!
//! No parameters.
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/phase/isotropic.cpp`.
//!
//! ```xml
//! <phase type="isotropic"/>
//! ```

use super::{Phase, PhaseSample};
use crate::math::warp::square_to_uniform_sphere;
use glam::{Vec2, Vec3};

/// The isotropic phase function.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Isotropic;

impl Phase for Isotropic {
    #[inline]
    fn eval(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        std::f32::consts::FRAC_1_PI * 0.25
    }
    #[inline]
    fn sample(&self, _wo: Vec3, u: Vec2) -> PhaseSample {
        PhaseSample {
            wi: square_to_uniform_sphere(u),
            pdf: std::f32::consts::FRAC_1_PI * 0.25,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampling_matches_the_density_over_the_sphere() {
        super::super::tests::chi2_all(Isotropic, 11).unwrap();
    }
}
