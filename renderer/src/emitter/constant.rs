//! Constant environment (Mitsuba `constant`): the same radiance `L` from
//! every direction, seen as the background. Sampled uniformly over the
//! sphere (`pdf = 1/4π`), as Mitsuba does.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `radiance` | rgb | 1 | emitted radiance (W/(m² sr)) |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/emitters/constant.cpp`.
//!
//! ```xml
//! <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
//! ```

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::loader::{emission_rgb, Builder};
use crate::math::{warp, Rgb};
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// Uniform radiance from every direction.
#[derive(Clone, Copy, Debug)]
pub struct Constant {
    /// Emitted radiance.
    pub radiance: Rgb,
}

impl Constant {
    /// `<emitter type="constant">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            radiance: emission_rgb(b, p, "radiance", Vec3::ONE)?,
        })
    }
}

impl Light for Constant {
    fn sample_direction(&self, _shapes: &[Shape], ref_p: Vec3, u: Vec2) -> Option<Sample> {
        let d = warp::square_to_uniform_sphere(u);
        let ds = DirectionSample {
            p: ref_p + d,
            n: -d,
            d,
            dist: f32::INFINITY,
            pdf: warp::UNIFORM_SPHERE_PDF,
            delta: false,
        };
        Some((ds, self.radiance / warp::UNIFORM_SPHERE_PDF))
    }

    fn pdf_direction(&self, _shapes: &[Shape], _ref_p: Vec3, _ds: &DirectionSample) -> f32 {
        warp::UNIFORM_SPHERE_PDF
    }

    fn eval_environment(&self, _d: Vec3) -> Rgb {
        self.radiance
    }

    fn is_environment(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The estimator `L/pdf` of the sampled direction, averaged, is the
    /// irradiance-free integral `4π·L`, and pdf agrees with sampling.
    #[test]
    fn uniform_sphere() {
        let c = Constant {
            radiance: Rgb::splat(0.5),
        };
        let mut rng = crate::math::Pcg32::new(3, 1);
        let n = 10_000;
        let mut sum = 0.0f64;
        for _ in 0..n {
            let u = Vec2::new(rng.next_f32(), rng.next_f32());
            let (ds, w) = c.sample_direction(&[], Vec3::ZERO, u).unwrap();
            assert!((ds.d.length() - 1.0).abs() < 1e-5);
            assert_eq!(c.pdf_direction(&[], Vec3::ZERO, &ds), ds.pdf);
            sum += w.x as f64;
        }
        let expect = 0.5 * 4.0 * std::f64::consts::PI;
        assert!((sum / n as f64 - expect).abs() < 1e-4 * expect);
        assert_eq!(c.eval_environment(Vec3::X), Rgb::splat(0.5));
    }
}
