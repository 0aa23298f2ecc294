//! The fast multiple-scattering default: a deterministic, reciprocal
//! energy-compensation lobe (spec §5.5, "option D", with analytic fits in
//! place of tables).
//!
//! `f_ms(ωo, ωi)|μi| = E(A) · w_side · (1 − τ(ωo)) (1 − τ(ωi)) |μi| / (π β(T))`
//!
//! - `τ` is the stack's unscattered transmittance, `T = Σ T_k` its nominal
//!   thickness and `Ā = Σ T_k A_k / T` its thickness-weighted albedo (per channel);
//! - escape probabilities after the first and after later scatterings,
//!   `s₁ = 0.33 + 0.67 e^{−1.25 T_e}` and `s' = 1/(1 + 1.27 T)`, fitted to the
//!   random walk of the spec's test layers (`s₁` on the safe side, so that
//!   white stacks do not create energy); `T_e` counts surface-flake layers
//!   with thickness `α T` and fibre layers with `min(1, 0.7 + α) T` (smooth
//!   flakes send more light out after one scattering);
//! - `E(A) = A² (1 − s₁) s' / (1 − A (1 − s'))`: all orders ≥ 2 of a
//!   geometric series; at `A = 1` it is `1 − s₁`, the energy single
//!   scattering leaves;
//! - `w_R = 1 − ½ e^{−0.15 T}`, `w_T = 1 − w_R` split it between reflection and
//!   transmission (thick stacks reflect more);
//! - `β(T) = 1 − 2 E₃(T)` normalises the product lobe (4-point Gauss), the
//!   hemispherical mean of `1 − τ` for σ = 1. SGGX σ ≤ 1, so the true mean is
//!   smaller and the lobe's albedo stays below `E(A)(1 − τ(ωo))`. That bound
//!   alone does not conserve energy: single scattering returns more than the
//!   fitted `s₁` of the collided light at grazing incidence and from tilted
//!   fibres, and white stacks then exceed an albedo of 1 (module docs).
//!
//! It is sampled by a cosine lobe on the reflection side with probability
//! `w_R` (clamped to [0.05, 0.95]), else on the transmission side.
//!
//! The per-layer `ms_*` parameters drive the alternative ASGGX lobe
//! ([`MultipleScattering::Asggx`](super::MultipleScattering::Asggx), Tang et al.
//! 2024, spec §5.4, evaluated by [`Layer::ms_lobe_cos`](super::Layer::ms_lobe_cos)).
//!
//! Its measured error against exact transport and its white-furnace excess
//! are in the [module docs of SpongeCake](super) ("Accuracy of the default
//! lobe"), asserted by `ms_lobe_error_against_the_walk_and_a_volumetric_estimator`
//! in `spongecake/tests.rs`.

use super::layer::{Flakes, Layer, GRAZING};
use crate::math::Rgb;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// The energy-compensation lobe of a stack (computed once per BSDF).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MsModel {
    /// `E(Ā)` per channel.
    pub albedo: Rgb,
    /// `w_R`.
    pub reflect: f32,
    /// `1 / (π β)`.
    inv_norm: f32,
}

/// `1 − 2 E₃(t) = 1 − 2 ∫₀¹ μ e^{−t/μ} dμ`, 4-point Gauss-Legendre on μ.
fn beta(t: f32) -> f32 {
    const X: [f32; 4] = [0.069_431_84, 0.330_009_5, 0.669_990_5, 0.930_568_2];
    const W: [f32; 4] = [0.173_927_42, 0.326_072_58, 0.326_072_58, 0.173_927_42];
    let mut e3 = 0.0;
    for k in 0..4 {
        e3 += W[k] * X[k] * (-t / X[k]).exp();
    }
    (1.0 - 2.0 * e3).max(1e-6)
}

impl MsModel {
    /// No multiple scattering (and an even split for the cosine proxy).
    pub fn zero() -> Self {
        Self {
            albedo: Rgb::ZERO,
            reflect: 0.5,
            inv_norm: 0.0,
        }
    }

    /// The lobe for a stack of layers.
    pub fn new(layers: &[Layer]) -> Self {
        let t: f32 = layers.iter().map(|l| l.thickness).sum();
        if t.is_nan() || t <= 0.0 {
            return Self::zero();
        }
        let a = layers.iter().map(|l| l.albedo * l.thickness).sum::<Rgb>() / t;
        // Surface flakes send more light out after one scattering, the more so
        // the smoother they are: their layers count with thickness α·T
        let t_eff: f32 = layers
            .iter()
            .map(|l| match l.flakes {
                Flakes::Fiber { alpha, .. } => (0.7 + alpha).min(1.0) * l.thickness,
                Flakes::Surface { alpha, .. } => alpha * l.thickness,
            })
            .sum();
        let s1 = 0.33 + 0.67 * (-1.25 * t_eff).exp();
        let s2 = 1.0 / (1.0 + 1.27 * t);
        let e = |a: f32| a * a * (1.0 - s1) * s2 / (1.0 - a * (1.0 - s2));
        Self {
            albedo: Rgb::new(e(a.x), e(a.y), e(a.z)),
            reflect: 1.0 - 0.5 * (-0.15 * t).exp(),
            inv_norm: FRAC_1_PI / beta(t),
        }
    }

    /// `f_ms |μi|` given the stack transmittances along `wo` and `wi`.
    #[inline]
    pub fn eval_cos(&self, wo: Vec3, wi: Vec3, tau_o: f32, tau_i: f32) -> Rgb {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING {
            return Rgb::ZERO;
        }
        let side = if wo.z * wi.z > 0.0 {
            self.reflect
        } else {
            1.0 - self.reflect
        };
        self.albedo * (side * (1.0 - tau_o) * (1.0 - tau_i) * wi.z.abs() * self.inv_norm)
    }

    fn reflect_prob(&self) -> f32 {
        self.reflect.clamp(0.05, 0.95)
    }

    /// Density of [`MsModel::sample_cosine`].
    #[inline]
    pub fn cosine_pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        two_sided_cosine_pdf(self.reflect_prob(), wo, wi)
    }

    /// Cosine lobe on the reflection side with probability `w_R`, else transmission.
    #[inline]
    pub fn sample_cosine(&self, wo: Vec3, u: Vec2) -> Vec3 {
        sample_two_sided_cosine(self.reflect_prob(), wo, u)
    }
}

/// Density of [`sample_two_sided_cosine`]: `p |μi| / π` on the side of `wo`
/// (reflection), `(1 − p) |μi| / π` on the other (transmission).
#[inline]
pub fn two_sided_cosine_pdf(p: f32, wo: Vec3, wi: Vec3) -> f32 {
    let side = if wo.z * wi.z > 0.0 { p } else { 1.0 - p };
    side * wi.z.abs() * FRAC_1_PI
}

/// A cosine lobe on the reflection side (the side of `wo`) with probability
/// `p`, else on the transmission side; `u.x` picks the side and is reused.
#[inline]
pub fn sample_two_sided_cosine(p: f32, wo: Vec3, u: Vec2) -> Vec3 {
    let reflect = u.x < p;
    let ux = if reflect {
        u.x / p
    } else {
        (u.x - p) / (1.0 - p)
    };
    let mut wi =
        crate::math::warp::square_to_cosine_hemisphere(Vec2::new(ux.min(0.999_999_9), u.y));
    if (wo.z > 0.0) != reflect {
        wi.z = -wi.z;
    }
    wi
}
