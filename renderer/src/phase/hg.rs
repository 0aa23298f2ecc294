//! Henyey–Greenstein phase function (Mitsuba `hg`):
//! `p(cos θ) = (1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2})`, with `cos θ = −wo·wi`
//! the cosine of the deflection (`wo` points back along the arriving ray,
//! see [`super`]). `g` is the mean cosine `∫ p cos θ dω`: `g > 0` scatters
//! forward, `g < 0` backward, `g = 0` is isotropic. Sampled exactly by
//! inverting its cumulative distribution in `cos θ`, as Mitsuba does.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `g` | float | 0.8 | mean cosine, in the open interval (−1, 1) |
//!
//! Reference: L. G. Henyey, J. L. Greenstein, "Diffuse radiation in the
//! galaxy", Astrophysical Journal 93, 1941, eq. 3; sampling as in M. Pharr,
//! W. Jakob, G. Humphreys, *Physically Based Rendering*, 4th ed., §11.3.1;
//! Mitsuba 3 `src/phase/hg.cpp`.
//!
//! ```xml
//! <phase type="hg"><float name="g" value="0.7"/></phase>
//! ```

use super::{Phase, PhaseSample};
use crate::error::SceneError;
use crate::math::Frame;
use crate::xml::Props;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, TAU};

/// The Henyey–Greenstein phase function with mean cosine `g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HenyeyGreenstein {
    /// Mean cosine of the deflection, in (−1, 1).
    pub g: f32,
}

impl HenyeyGreenstein {
    /// `<phase type="hg">` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let g = p.float("g", 0.8)?;
        if !(g > -1.0 && g < 1.0) {
            return Err(SceneError::bad_value(
                p.loc_of("g"),
                "g",
                g.to_string(),
                "a mean cosine in the open interval (-1, 1), as Mitsuba requires",
            ));
        }
        Ok(Self { g })
    }

    /// `p` as a function of the deflection cosine `cos θ`.
    #[inline]
    pub fn eval_cos(&self, cos_theta: f32) -> f32 {
        let g = self.g;
        let denom = 1.0 + g * g - 2.0 * g * cos_theta;
        0.25 * FRAC_1_PI * (1.0 - g * g) / (denom * denom.max(0.0).sqrt())
    }
}

impl Phase for HenyeyGreenstein {
    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> f32 {
        self.eval_cos(-wo.dot(wi))
    }

    fn sample(&self, wo: Vec3, u: Vec2) -> PhaseSample {
        let g = self.g;
        // Inverse of the cumulative distribution in cos θ (isotropic near g = 0).
        let cos_theta = if g.abs() < 1e-3 {
            1.0 - 2.0 * u.x
        } else {
            let s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u.x);
            ((1.0 + g * g - s * s) / (2.0 * g)).clamp(-1.0, 1.0)
        };
        let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
        let (sin_phi, cos_phi) = (TAU * u.y).sin_cos();
        // θ is measured from the direction of travel, −wo.
        let frame = Frame::from_normal(-wo);
        let wi = frame
            .to_world(Vec3::new(
                sin_theta * cos_phi,
                sin_theta * sin_phi,
                cos_theta,
            ))
            .normalize();
        PhaseSample {
            wi,
            pdf: self.eval(wo, wi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phase::tests::chi2_all;

    #[test]
    fn sampling_matches_the_density_over_the_sphere() {
        for (k, g) in [0.7, -0.5, 0.95, 0.0005, -0.9].into_iter().enumerate() {
            chi2_all(HenyeyGreenstein { g }, 100 * k as u64)
                .unwrap_or_else(|e| panic!("g = {g}: {e}"));
        }
    }

    /// The chi-square test rejects a sampler that draws from `g = 0.7`
    /// while the density claims `g = 0.6`.
    #[test]
    fn chi2_rejects_a_wrong_density() {
        #[derive(Clone, Copy)]
        struct Wrong;
        impl Phase for Wrong {
            fn eval(&self, wo: Vec3, wi: Vec3) -> f32 {
                HenyeyGreenstein { g: 0.6 }.eval(wo, wi)
            }
            fn sample(&self, wo: Vec3, u: Vec2) -> PhaseSample {
                let s = HenyeyGreenstein { g: 0.7 }.sample(wo, u);
                PhaseSample {
                    wi: s.wi,
                    pdf: self.eval(wo, s.wi),
                }
            }
        }
        assert!(chi2_all(Wrong, 5).is_err());
    }

    /// Normalisation and mean cosine by quadrature in cos θ (independent of
    /// the sampling): ∫ p dω = 1 and ∫ p cos θ dω = g.
    #[test]
    fn normalised_with_mean_cosine_g() {
        for g in [-0.9f32, -0.3, 0.0, 0.5, 0.8, 0.95] {
            let hg = HenyeyGreenstein { g };
            let n = 200_000;
            let (mut total, mut mean) = (0.0f64, 0.0f64);
            for i in 0..n {
                let c = -1.0 + 2.0 * (i as f64 + 0.5) / n as f64;
                let p = hg.eval_cos(c as f32) as f64 * std::f64::consts::TAU * 2.0 / n as f64;
                total += p;
                mean += p * c;
            }
            assert!((total - 1.0).abs() < 1e-3, "g {g}: ∫p = {total}");
            assert!((mean - g as f64).abs() < 2e-3, "g {g}: mean cosine {mean}");
        }
    }

    /// Forward scattering for g > 0: the straight-on direction wi = −wo is the most likely.
    #[test]
    fn positive_g_scatters_forward() {
        let hg = HenyeyGreenstein { g: 0.7 };
        let wo = Vec3::new(0.0, 0.6, 0.8);
        assert!(hg.eval(wo, -wo) > 10.0 * hg.eval(wo, wo));
    }

    #[test]
    fn g_outside_the_open_interval_is_an_error_with_its_line() {
        for g in ["1", "-1", "1.5"] {
            let e = crate::loader::load_test_scene(&format!(
                "<shape type=\"sphere\"><bsdf type=\"null\"/><medium type=\"homogeneous\" name=\"interior\">\n<phase type=\"hg\"><float name=\"g\" value=\"{g}\"/></phase></medium></shape>"
            ))
            .err()
            .expect("g rejected");
            let s = e.to_string();
            assert!(s.contains("(-1, 1)") && s.contains("test.xml:4:"), "{s}");
        }
    }
}
