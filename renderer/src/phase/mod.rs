//! Phase functions: the angular distribution of light scattered inside a
//! participating medium ([`crate::medium`]).
//!
//! Convention: `wo` points back along the arriving ray (toward the viewer,
//! Mitsuba's `mi.wi`), `wi` is the scattered direction (toward the light);
//! both are unit vectors in world space. `cos θ = −wo·wi` is the cosine
//! of the deflection angle (1: straight on). A phase function is a
//! normalised density on the sphere, `∫ p(wo, wi) dwi = 1`, so its value is
//! its own sampling pdf and every sample has weight 1 (Mitsuba's `isotropic`
//! and `hg` sample exactly).
//!
//! | plugin | file | parameters |
//! |---|---|---|
//! | `isotropic` | [`isotropic`] | none |
//! | `hg` | [`hg`] | `g` (mean cosine, default 0.8) |
//!
//! ```xml
//! <medium type="homogeneous"><phase type="hg"><float name="g" value="0.7"/></phase></medium>
//! ```

pub mod hg;
pub mod isotropic;

pub use hg::HenyeyGreenstein;
pub use isotropic::Isotropic;

use glam::{Vec2, Vec3};

/// A sampled scattering direction.
#[derive(Clone, Copy, Debug)]
pub struct PhaseSample {
    /// The scattered direction (world space, unit).
    pub wi: Vec3,
    /// Its solid-angle density, equal to the phase function's value.
    pub pdf: f32,
}

/// A phase function's interface (world-space directions, see the module docs).
pub trait Phase {
    /// `p(wo, wi)`, which is also the density of [`Phase::sample`].
    fn eval(&self, wo: Vec3, wi: Vec3) -> f32;
    /// Samples `wi` with density `p(wo, ·)` from two uniform numbers.
    fn sample(&self, wo: Vec3, u: Vec2) -> PhaseSample;
}

/// The closed set of phase functions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AnyPhase {
    /// `isotropic`.
    Isotropic(Isotropic),
    /// `hg`.
    HenyeyGreenstein(HenyeyGreenstein),
}

impl Phase for AnyPhase {
    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> f32 {
        match self {
            AnyPhase::Isotropic(p) => p.eval(wo, wi),
            AnyPhase::HenyeyGreenstein(p) => p.eval(wo, wi),
        }
    }
    #[inline]
    fn sample(&self, wo: Vec3, u: Vec2) -> PhaseSample {
        match self {
            AnyPhase::Isotropic(p) => p.sample(wo, u),
            AnyPhase::HenyeyGreenstein(p) => p.sample(wo, u),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::bsdf::testing::chi2::{sidak, Chi2Test};
    use crate::bsdf::{Bsdf, BsdfFlags, BsdfSample};
    use crate::math::Rgb;

    /// A phase function seen through the BSDF interface, so that the BSDF
    /// chi-square test ([`crate::bsdf::testing::chi2`]) checks its sampling
    /// over the whole sphere: `pdf` is the phase function, `sample` its sampling.
    pub(crate) struct AsBsdf<P: Phase>(pub P);

    impl<P: Phase> Bsdf for AsBsdf<P> {
        fn flags(&self) -> BsdfFlags {
            BsdfFlags::DIFFUSE_REFLECTION
        }
        fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
            Rgb::splat(self.0.eval(wo, wi))
        }
        fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
            self.0.eval(wo, wi)
        }
        fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
            let s = self.0.sample(wo, u);
            Some(BsdfSample {
                wi: s.wi,
                weight: Rgb::ONE,
                pdf: s.pdf,
                lobe: BsdfFlags::DIFFUSE_REFLECTION,
                eta: 1.0,
            })
        }
    }

    /// Incident directions over the whole sphere, grazing the grid's poles and equator included.
    pub(crate) fn directions() -> Vec<Vec3> {
        vec![
            Vec3::Z,
            -Vec3::Z,
            Vec3::X,
            Vec3::new(0.3, -0.5, 0.81).normalize(),
            Vec3::new(-0.7, 0.1, -0.2).normalize(),
            Vec3::new(1e-4, 0.0, 1.0).normalize(),
        ]
    }

    /// The chi-square test of `phase` at every direction of [`directions`].
    pub(crate) fn chi2_all(phase: impl Phase + Copy, seed: u64) -> Result<(), String> {
        let dirs = directions();
        for (k, wo) in dirs.iter().enumerate() {
            let r = Chi2Test::new(200_000, seed + k as u64).run(&AsBsdf(phase), *wo);
            if !r.passes(0.01, dirs.len()) || r.pdf_mismatches > 0 {
                return Err(format!(
                    "wo {wo}: p = {:e} (threshold {:e}), pdf mismatches {}, ∫pdf {}",
                    r.p_value,
                    sidak(0.01, dirs.len()),
                    r.pdf_mismatches,
                    r.pdf_integral
                ));
            }
            if (r.pdf_integral - 1.0).abs() > 2e-3 {
                return Err(format!("wo {wo}: ∫pdf = {} ≠ 1", r.pdf_integral));
            }
        }
        Ok(())
    }

    #[test]
    fn unknown_phase_is_an_error_naming_the_known_ones() {
        let e = crate::loader::load_test_scene(
            r#"<shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior"><phase type="rayleigh"/></medium></shape>"#,
        )
        .err()
        .expect("rayleigh is not built");
        let s = e.to_string();
        assert!(
            s.contains("rayleigh")
                && s.contains("hg")
                && s.contains("isotropic")
                && s.contains("test.xml:3:"),
            "{s}"
        );
    }
}
