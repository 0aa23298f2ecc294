//! A stack of up to [`MAX_LAYERS`] layers, top (`+z` side) to bottom, and its
//! exact single scattering (spec §4.1):
//!
//! `f_ss(ωo, ωi) = Σ_k f₁,k(ωo, ωi) · Π_{j∈P(ωi,k)} τ_j(ωi) · Π_{j∈P(ωo,k)} τ_j(ωo)`,
//!
//! `P(ω, k)` the layers between `k` and the face `ω` leaves through (above
//! `k` if `μ > 0`, below if `μ < 0`). No interfaces: directions never refract.

use super::layer::{Layer, GRAZING};
use crate::math::Rgb;
use glam::Vec3;

/// Most layers a stack holds (flyaway + two yarn layers).
pub const MAX_LAYERS: usize = 3;

/// Up to [`MAX_LAYERS`] layers in a fixed-size array (no allocation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stack {
    layers: [Layer; MAX_LAYERS],
    count: usize,
}

/// Per-direction quantities of every layer: transmittance `τ_k(ω)` and the
/// attenuation `Π_{j∈P(ω,k)} τ_j(ω)` toward `ω`'s face.
#[derive(Clone, Copy, Debug)]
pub struct Attenuation {
    /// `τ_k(ω)`.
    pub tau: [f32; MAX_LAYERS],
    /// Transmittance of the layers between `k` and the face `ω` points to.
    pub outside: [f32; MAX_LAYERS],
    /// Transmittance of the whole stack along `ω`.
    pub total: f32,
}

impl Stack {
    /// A stack from 1..=[`MAX_LAYERS`] layers (callers validate the count).
    pub(crate) fn new(layers: &[Layer]) -> Self {
        let mut a = [layers[0]; MAX_LAYERS];
        a[..layers.len()].copy_from_slice(layers);
        Self {
            layers: a,
            count: layers.len(),
        }
    }

    /// The layers, top to bottom.
    #[inline]
    pub fn layers(&self) -> &[Layer] {
        &self.layers[..self.count]
    }

    /// Transmittances of every layer along `w` and toward `w`'s face.
    #[inline]
    pub fn attenuation(&self, w: Vec3) -> Attenuation {
        let mut tau = [1.0; MAX_LAYERS];
        let mut outside = [1.0; MAX_LAYERS];
        let n = self.count;
        for (k, l) in self.layers().iter().enumerate() {
            tau[k] = l.transmittance(w);
        }
        if w.z > 0.0 {
            for k in 1..n {
                outside[k] = outside[k - 1] * tau[k - 1];
            }
        } else {
            for k in (0..n.saturating_sub(1)).rev() {
                outside[k] = outside[k + 1] * tau[k + 1];
            }
        }
        let total = tau[..n].iter().product();
        Attenuation {
            tau,
            outside,
            total,
        }
    }

    /// `f_ss(wo, wi) |μi|` (spec §4.1), given both attenuations.
    #[inline]
    pub fn single_scatter_cos(
        &self,
        wo: Vec3,
        wi: Vec3,
        ao: &Attenuation,
        ai: &Attenuation,
    ) -> Rgb {
        let mut f = Rgb::ZERO;
        for (k, l) in self.layers().iter().enumerate() {
            let w = ao.outside[k] * ai.outside[k];
            if w > 0.0 {
                f += l.albedo * (l.single_scatter_cos(wo, wi) * w);
            }
        }
        f
    }

    /// The stack's single-scattering BSDF `f_ss(wo, wi)`.
    pub fn single_scatter(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wi.z.abs() < GRAZING {
            return Rgb::ZERO;
        }
        let (ao, ai) = (self.attenuation(wo), self.attenuation(wi));
        self.single_scatter_cos(wo, wi, &ao, &ai) / wi.z.abs()
    }

    /// The ASGGX multiple-scattering lobes `f_ms |μi|`, attenuated like single scattering.
    #[inline]
    pub fn ms_lobe_cos(&self, wo: Vec3, wi: Vec3, ao: &Attenuation, ai: &Attenuation) -> Rgb {
        let mut f = Rgb::ZERO;
        for (k, l) in self.layers().iter().enumerate() {
            let w = ao.outside[k] * ai.outside[k];
            if w > 0.0 {
                f += l.ms.albedo * (l.ms_lobe_cos(wo, wi) * w);
            }
        }
        f
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::super::layer::Layer;
    use super::*;

    fn ref_dirs() -> (Vec3, Vec3, Vec3) {
        (
            Vec3::new(0.3, 0.0, 0.9).normalize(),
            Vec3::new(-0.4, 0.2, 0.7).normalize(),
            Vec3::new(-0.2, 0.1, -0.8).normalize(),
        )
    }

    pub(crate) fn l1_l2() -> Stack {
        Stack::new(&[
            Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::ONE).unwrap(),
            Layer::surface(Vec3::Z, 0.5, 2.0, Rgb::ONE).unwrap(),
        ])
    }

    /// Spec §10.7, last row: stack L1 over L2.
    #[test]
    fn reference_values_stack() {
        let (o, r, t) = ref_dirs();
        let s = l1_l2();
        let fr = s.single_scatter(o, r).x;
        let ft = s.single_scatter(o, t).x;
        assert!(((fr - 1.40520108e-1) / 1.40520108e-1).abs() < 1e-5, "{fr}");
        assert!(((ft - 3.10227481e-3) / 3.10227481e-3).abs() < 1e-5, "{ft}");
        let tau = s.attenuation(o).total;
        assert!((tau - 0.04819).abs() < 1e-5, "{tau}");
    }

    /// Spec §10.8: exact reciprocity of the single-scattering stack, from both sides.
    #[test]
    fn stack_reciprocity() {
        let s = Stack::new(&[
            Layer::fiber(Vec3::new(0.3, 0.5, 0.8), 0.6, 0.3, Rgb::new(0.9, 0.5, 0.2)).unwrap(),
            Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::ONE).unwrap(),
            Layer::surface(Vec3::new(0.1, 0.0, 1.0), 0.5, 2.0, Rgb::splat(0.7)).unwrap(),
        ]);
        let mut rng = crate::math::Pcg32::new(4, 4);
        for _ in 0..2000 {
            let a = crate::bsdf::testing::checks::random_direction(&mut rng);
            let b = crate::bsdf::testing::checks::random_direction(&mut rng);
            let (x, y) = (s.single_scatter(a, b), s.single_scatter(b, a));
            assert!(
                (x - y).abs().max_element() <= 1e-6 * x.max_element().max(1e-3),
                "{x} {y}"
            );
        }
    }
}
