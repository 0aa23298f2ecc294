//! Single-scattering albedo of one white SpongeCake layer per direction,
//! tabulated over the layer's parameters: the energy that single scattering
//! returns, which [`super::tabulated`] subtracts from the collided light so
//! that white flakes conserve energy per direction.
//!
//! ## The table
//!
//! For a lone layer of white flakes lit along `ωo`, the single-scattering
//! albedos of reflection and transmission,
//!
//! `E₁R(ωo) = ∫_{same side} f₁(ωo, ωi) |μi| dωi`, `E₁T(ωo)` on the other side,
//!
//! are computed by importance sampling the layer's SGGX phase function
//! with [`SAMPLES`]² stratified, fixed samples (a deterministic quadrature;
//! the weight `f₁|μi|/p` is bounded by `1 − τ(ωo)`, so 1024 samples give
//! a few 0.1 %). The grid: flake kind (fibre, surface); α, tilt and `T` on
//! the nodes of the multiple-scattering table ([`super::tabulated::ALPHA`],
//! [`super::tabulated::TILT`], [`super::tabulated::THICKNESS`]); `μo` on
//! [`MU`] (down to 0.001); and the azimuth of `ωo` about the flake axis,
//! as `cos φ` on [`COS_PHI`] (13 nodes uniform in `φ ∈ [0, π]`: the layer is
//! symmetric under the mirror through its axis and `z`, and lighting from
//! below at `φ` is lighting from above at `φ + π`, the point reflection of
//! the centrally symmetric SGGX flakes). That is 80 080 cells of two `f32`
//! (641 KB), built on first use in about 10 s of one core (in
//! parallel; the first table-mode BSDF of a process waits for it) and kept
//! for the process; deterministic. Each cell stores the
//! escape fractions `E₁ / (1 − τ)` of the collided light, smoother in
//! direction than `E₁` itself (the transmittance of sharp fibres changes
//! fast near their axis); the exact `1 − τ(ω)` multiplies them back.
//!
//! ## Per BSDF
//!
//! [`LayerAlbedo::new`] locates a layer among the (α, tilt, `ln T`) nodes
//! once per BSDF (escape fractions held beyond the thickness nodes: their
//! thin limit is finite) and keeps only those 24 bytes, so the BSDF, a
//! plain value built and copied per hit, stays small in every mode;
//! [`LayerAlbedo::eval`] interpolates the shared table linearly over the
//! eight corners and (`μ`, `cos φ`) for a direction and multiplies by the
//! layer's exact `1 − τ(ω)`.

use super::layer::{Flakes, Layer};
use super::tabulated::{canonical_layer, group_nodes, locate, ALPHA, THICKNESS, TILT};
use glam::{Vec2, Vec3};
use std::sync::OnceLock;

/// `μo` nodes (denser toward grazing than the walk table's: single
/// scattering changes fastest there); held below the first.
pub const MU: [f32; 11] = [
    0.001, 0.005, 0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.85, 1.0,
];
/// `cos φ` nodes of the azimuth of `ωo` about the flake axis (`φ = kπ/12`).
pub const COS_PHI: [f32; 13] = [
    -1.0,
    -0.965_925_8,
    -0.866_025_4,
    -std::f32::consts::FRAC_1_SQRT_2,
    -0.5,
    -0.258_819,
    0.0,
    0.258_819,
    0.5,
    std::f32::consts::FRAC_1_SQRT_2,
    0.866_025_4,
    0.965_925_8,
    1.0,
];
/// Stratified samples per axis of one cell's quadrature.
pub const SAMPLES: usize = 32;
const KINDS: usize = 2;
const CELL: usize = MU.len() * COS_PHI.len();
const GROUPS: usize = KINDS * ALPHA.len() * TILT.len() * THICKNESS.len();

/// `ln` of the [`THICKNESS`] nodes.
fn ln_thickness() -> [f32; THICKNESS.len()] {
    THICKNESS.map(f32::ln)
}

/// `(E₁R, E₁T)` of one white layer from `wo` (above), by the stratified
/// phase-function quadrature of the module docs.
pub fn single_albedo(layer: &Layer, wo: Vec3) -> (f32, f32) {
    let (mut r, mut t) = (0.0f64, 0.0f64);
    for i in 0..SAMPLES {
        for j in 0..SAMPLES {
            let u = Vec2::new(
                (i as f32 + 0.5) / SAMPLES as f32,
                (j as f32 + 0.5) / SAMPLES as f32,
            );
            let wi = layer.sggx.sample_phase(wo, u);
            let p = layer.sggx.phase(wo, wi);
            if !(p > 0.0) || !wi.is_finite() {
                continue;
            }
            let w = (layer.single_scatter_cos(wo, wi) / p) as f64;
            if wi.z * wo.z > 0.0 {
                r += w;
            } else {
                t += w;
            }
        }
    }
    let n = (SAMPLES * SAMPLES) as f64;
    ((r / n) as f32, (t / n) as f32)
}

#[inline]
fn group_index(kind: usize, a: usize, c: usize, t: usize) -> usize {
    ((kind * ALPHA.len() + a) * TILT.len() + c) * THICKNESS.len() + t
}

/// The table: per group `(kind, α, tilt, T)`, `CELL` pairs of escape
/// fractions `(E₁R, E₁T) / (1 − τ)` in `(μ, cos φ)` order.
fn table() -> &'static [[f32; 2]] {
    static TABLE: OnceLock<Vec<[f32; 2]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        use rayon::prelude::*;
        let parts: Vec<Vec<[f32; 2]>> = (0..GROUPS)
            .into_par_iter()
            .map(|g| {
                let (kind, a, c, t) = group_nodes(g);
                let layer = canonical_layer(kind, ALPHA[a], TILT[c], THICKNESS[t]);
                let mut out = Vec::with_capacity(CELL);
                for &mu in &MU {
                    let s = (1.0 - mu * mu).max(0.0).sqrt();
                    for &cp in &COS_PHI {
                        let sp = (1.0 - cp * cp).max(0.0).sqrt();
                        let wo = Vec3::new(s * cp, s * sp, mu);
                        let (r, t) = single_albedo(&layer, wo);
                        // escape fractions of the collided light
                        let c = (1.0 - layer.transmittance(wo)).max(1e-6);
                        out.push([r / c, t / c]);
                    }
                }
                out
            })
            .collect();
        parts.concat()
    })
}

/// One layer's single-scattering albedos: where the layer sits in the
/// table (its eight (α, tilt, `ln T`) corners and their weights), looked up
/// per direction. A plain value of 24 bytes, so the BSDF built per hit stays
/// small (the table itself is shared by the process).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerAlbedo {
    /// Flake kind (0 fibre, 1 surface; [`EMPTY`] for a layer of no
    /// thickness) and the lower corner's α, tilt and thickness nodes.
    node: [u8; 4],
    /// Interpolation weights toward the upper α, tilt and thickness nodes.
    weight: [f32; 3],
    /// Unit horizontal direction of the axis (tilted toward `+z`).
    axis_xy: Vec2,
}

/// [`LayerAlbedo`]'s kind of a layer without single scattering.
const EMPTY: u8 = u8::MAX;

impl LayerAlbedo {
    /// No single scattering.
    pub fn zero() -> Self {
        Self {
            node: [EMPTY, 0, 0, 0],
            weight: [0.0; 3],
            axis_xy: Vec2::X,
        }
    }

    /// The table position of a layer of white flakes with this layer's
    /// orientation, roughness and thickness.
    pub fn new(layer: &Layer) -> Self {
        let (kind, axis, alpha) = match layer.flakes {
            Flakes::Fiber { axis, alpha } => (0u8, axis, alpha),
            Flakes::Surface { normal, alpha } => (1u8, normal, alpha),
        };
        // the axis and its opposite are the same flakes: tilt it toward +z
        let axis = if axis.z < 0.0 { -axis } else { axis };
        let tilt = if kind == 0 {
            axis.z
        } else {
            (1.0 - axis.z * axis.z).max(0.0).sqrt()
        };
        let h = Vec2::new(axis.x, axis.y);
        let axis_xy = if h.length_squared() > 1e-12 {
            h.normalize()
        } else {
            Vec2::X
        };
        let t = layer.thickness;
        if !(t > 0.0) {
            return Self::zero();
        }
        // escape fractions are held below the first thickness node (their
        // thin limit is finite) and above the last
        let (it, wt) = if t < THICKNESS[0] {
            (0, 0.0)
        } else {
            locate(&ln_thickness(), t.ln())
        };
        let (ia, wa) = locate(&ALPHA, alpha);
        let (ic, wc) = locate(&TILT, tilt);
        // force the table now, not at the first eval
        let _ = table();
        Self {
            node: [kind, ia as u8, ic as u8, it as u8],
            weight: [wa, wc, wt],
            axis_xy,
        }
    }

    /// `(E₁R, E₁T)` of the white layer lit along `w` (either side; `R` is
    /// the side of `w`), given the layer's exact transmittance `tau` along
    /// `w`: the escape fractions, interpolated linearly in α, tilt, `ln T`,
    /// `μ` and `cos φ`, times the collided light `1 − τ`.
    #[inline]
    pub fn eval(&self, w: Vec3, tau: f32) -> (f32, f32) {
        let [kind, ia, ic, it] = self.node;
        if kind == EMPTY {
            return (0.0, 0.0);
        }
        // from below at φ is from above at φ + π
        let up = if w.z < 0.0 { -w } else { w };
        let h = Vec2::new(up.x, up.y);
        let l2 = h.length_squared();
        let cp = if l2 > 1e-12 {
            (h.dot(self.axis_xy) / l2.sqrt()).clamp(-1.0, 1.0)
        } else {
            1.0
        };
        let (im, wm) = locate(&MU, up.z);
        let (ip, wp) = locate(&COS_PHI, cp);
        let [wa, wc, wt] = self.weight;
        let table = table();
        let mut v = [0.0f32; 2];
        for corner in 0..8usize {
            let (da, dc, dt) = (corner & 1, (corner >> 1) & 1, corner >> 2);
            let pick = |d: usize, w: f32| if d == 1 { w } else { 1.0 - w };
            let f = pick(da, wa) * pick(dc, wc) * pick(dt, wt);
            if f <= 0.0 {
                continue;
            }
            let base = group_index(
                kind as usize,
                ia as usize + da,
                ic as usize + dc,
                it as usize + dt,
            ) * CELL;
            let at = |m: usize, p: usize| table[base + m * COS_PHI.len() + p];
            for (k, vk) in v.iter_mut().enumerate() {
                let lo = at(im, ip)[k] + (at(im, ip + 1)[k] - at(im, ip)[k]) * wp;
                let hi = at(im + 1, ip)[k] + (at(im + 1, ip + 1)[k] - at(im + 1, ip)[k]) * wp;
                *vk += f * (lo + (hi - lo) * wm);
            }
        }
        let c = 1.0 - tau;
        (v[0].clamp(0.0, 1.0) * c, v[1].clamp(0.0, 1.0) * c)
    }
}

/// A fine, independent quadrature of `(E₁R, E₁T)` (a midpoint rule over
/// the sphere of `ωi` in `(μ, φ)`), for the tests.
#[cfg(test)]
pub(crate) fn single_albedo_by_grid(layer: &Layer, wo: Vec3, n: usize) -> (f64, f64) {
    use std::f32::consts::PI;
    let (mut r, mut t) = (0.0f64, 0.0f64);
    for k in 0..n {
        let z = -1.0 + 2.0 * (k as f32 + 0.5) / n as f32;
        let s = (1.0 - z * z).max(0.0).sqrt();
        for j in 0..2 * n {
            let phi = PI * (j as f32 + 0.5) / n as f32;
            let wi = Vec3::new(s * phi.cos(), s * phi.sin(), z);
            let v = layer.single_scatter_cos(wo, wi) as f64;
            if wi.z * wo.z > 0.0 {
                r += v;
            } else {
                t += v;
            }
        }
    }
    let dw = 4.0 * std::f64::consts::PI / (2 * n * n) as f64;
    (r * dw, t * dw)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rgb;

    /// The table's phase-sampled quadrature against an independent midpoint
    /// rule over the sphere, for rough layers (the midpoint rule cannot
    /// resolve sharp flakes), between nodes (interpolation included: within
    /// 0.015 absolute), from above and
    /// below, at several azimuths about tilted axes.
    #[test]
    fn albedo_matches_an_independent_quadrature() {
        let mut worst = 0.0f64;
        for layer in [
            Layer::fiber(Vec3::new(0.8, 0.6, 0.0), 0.5, 1.0, Rgb::ONE).unwrap(),
            Layer::fiber(Vec3::new(0.3, -0.5, 0.7), 0.6, 2.5, Rgb::ONE).unwrap(),
            Layer::surface(Vec3::new(0.2, 0.3, 0.9), 0.75, 0.7, Rgb::ONE).unwrap(),
        ] {
            let la = LayerAlbedo::new(&layer);
            for (mu, phi) in [
                (0.9f32, 0.3f32),
                (0.5, 2.0),
                (0.25, 4.0),
                (-0.6, 1.0),
                (-0.15, 5.5),
            ] {
                let s = (1.0 - mu * mu).sqrt();
                let wo = Vec3::new(s * phi.cos(), s * phi.sin(), mu);
                let (gr, gt) = single_albedo_by_grid(&layer, wo, 600);
                let (r, t) = la.eval(wo, layer.transmittance(wo));
                let d = ((r as f64 - gr).abs()).max((t as f64 - gt).abs());
                worst = worst.max(d);
                assert!(
                    d < 0.015,
                    "{layer:?} wo {wo}: table ({r}, {t}), grid ({gr}, {gt})"
                );
            }
        }
        println!("worst |ΔE₁| against the grid quadrature: {worst:.4}");
    }
}
