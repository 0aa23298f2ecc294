//! A reusable statistical test harness for every BSDF of the renderer
//! (compiled for tests only: `#[cfg(test)] pub mod testing` in `bsdf/mod.rs`).
//!
//! - [`chi2`]: chi-square test of `sample` against `pdf` over the whole sphere
//!   ([`chi2::chi2_test`], [`chi2::Chi2Test`] for the grid), the χ² p-value and
//!   Šidák correction.
//! - [`checks`]: `eval`/`pdf`/`sample` consistency, reciprocity, albedo and
//!   white furnace, NaN sweep over grazing directions.
//!
//! Usage from any BSDF's test module:
//!
//! ```ignore
//! use crate::bsdf::testing::{chi2::chi2_test, checks};
//! let r = chi2_test(&bsdf, wo, seed, 500_000);
//! assert!(r.passes(0.01, number_of_chi2_tests_in_this_suite), "{r:?}");
//! checks::check_consistency(&bsdf, wo, seed, 10_000, 1e-4).unwrap();
//! ```

pub mod checks;
pub mod chi2;

/// Simple BSDFs used to test the harness itself.
pub mod fixtures {
    use crate::bsdf::{Bsdf, BsdfFlags, BsdfSample};
    use crate::math::{warp, Rgb};
    use glam::{Vec2, Vec3};

    /// Lambertian reflection with albedo 1/2 on `wo`'s side.
    pub struct Lambert;

    impl Bsdf for Lambert {
        fn flags(&self) -> BsdfFlags {
            BsdfFlags::DIFFUSE_REFLECTION
        }
        fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
            if wo.z * wi.z > 0.0 {
                Rgb::splat(0.5 * wi.z.abs() / std::f32::consts::PI)
            } else {
                Rgb::ZERO
            }
        }
        fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
            if wo.z * wi.z > 0.0 {
                wi.z.abs() / std::f32::consts::PI
            } else {
                0.0
            }
        }
        fn sample(&self, wo: Vec3, _: f32, u: Vec2) -> Option<BsdfSample> {
            let mut wi = warp::square_to_cosine_hemisphere(u);
            if wo.z < 0.0 {
                wi.z = -wi.z;
            }
            let pdf = self.pdf(wo, wi);
            (pdf > 0.0).then(|| BsdfSample {
                wi,
                weight: Rgb::splat(0.5),
                pdf,
                lobe: BsdfFlags::DIFFUSE_REFLECTION,
                eta: 1.0,
            })
        }
    }

    /// A test of the test: samples directions as `sampled` does, but claims
    /// the density of `claimed` (in `pdf` and in each sample), so a
    /// goodness-of-fit test must reject it whenever the two densities differ.
    pub struct SampledAs<A, B> {
        /// The BSDF that generates the directions (and the values).
        pub sampled: A,
        /// The BSDF whose density is claimed.
        pub claimed: B,
    }

    impl<A: Bsdf, B: Bsdf> Bsdf for SampledAs<A, B> {
        fn flags(&self) -> BsdfFlags {
            self.sampled.flags()
        }
        fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
            self.sampled.eval(wo, wi)
        }
        fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
            self.claimed.pdf(wo, wi)
        }
        fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
            let s = self.sampled.sample(wo, u_lobe, u)?;
            Some(BsdfSample {
                pdf: self.claimed.pdf(wo, s.wi),
                ..s
            })
        }
    }
}
