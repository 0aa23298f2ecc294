//! Tabulated multiple scattering (`multiple = "table"`): per-order albedos of
//! white flakes, tabulated ahead of time from the exact random walk
//! ([`super::walk`]), given a reciprocal Kulla–Conty-style product lobe.
//!
//! ## The table
//!
//! One homogeneous "equivalent layer" of white flakes, lit from its top face
//! at `μo = |cos θo|` and averaged over the azimuth of `ωo` about the flake
//! axis, is walked [`TABLE_WALKS`] times per grid cell. Each walk that leaves
//! the slab after `n` scatterings adds to
//!
//! - `E₁` (single scattering, kept for the energy checks),
//! - `R_n`, `T_n` for `n = 2..=7` by the side it leaves through,
//! - `R_tail`, `T_tail` for `n ≥ 8`; walks stopped by the walk's bounce
//!   cap ([`walk::MAX_BOUNCES`], up to 2 % of them for `T = 16`) join the
//!   tails in their proportion, since white flakes absorb nothing.
//!
//! The grid: flake kind (fibre, surface); α ∈ [`ALPHA`]; tilt ∈ [`TILT`]
//! (`|t_z|` of a fibre axis, `sin θ` of a surface normal: 0 is a fibre in the
//! cloth plane, or flakes facing `+z`); optical thickness `T` ∈ [`THICKNESS`];
//! `μo` ∈ [`MU`]. That is 5040 cells of 15 `f32` (302 KB,
//! `spongecake_ms_table.bin` beside this file, little-endian after a 16-byte
//! header). `cargo run --release -p renderer --example spongecake_ms_table`
//! rebuilds it deterministically (one seed per cell) in about
//! [`BUILD_MINUTES`] minutes of one core; the test
//! `table_matches_its_builder` rebuilds cells and compares them bit for bit.
//!
//! ## The model (per BSDF)
//!
//! **How much** light scatters more than once is not read from the table:
//! for white flakes it is, per direction and exactly by energy
//! conservation, what neither the unscattered nor the singly scattered
//! light takes,
//!
//! `m(ω) = 1 − τ(ω) − E_ss(ω)` (clamped at 0),
//!
//! with `τ` the stack's exact transmittance and `E_ss` its single-scattering
//! albedo, composed from the layers' tabulated per-direction albedos
//! ([`super::albedo`], azimuth about each axis included):
//! `E_ss(ω) = Σ_k P_k(ω) (E₁R_k(ω) ρ_k,R + E₁T_k(ω) ρ_k,T)`, `P_k` the
//! transmittance of the layers between `k` and `ω`'s face and `ρ` the
//! diffuse transmittance `(1/π) ∫ τ_sub |μ| dω` of the layers the singly
//! scattered light leaves through (the one approximation; exact for one
//! layer).
//!
//! **How it splits** between reflection and transmission, and its colour,
//! come from the table: one homogeneous "equivalent layer" with `T = Σ T_k`,
//! α, tilt and the albedo `Ā = Σ T_k A_k / T` (per channel)
//! thickness-weighted (fibre and surface tables blended by the thickness
//! share of each kind; α and tilt linear, `T` linear in `ln T`, held beyond
//! the nodes). Its per-order values over their white sum give the shares,
//! colour entering exactly per order:
//!
//! `q_R(μ) = [Σ_{n=2}^{7} Āⁿ R_n(μ) + R_tail Ā⁸ (1 − r)/(1 − Ā r)] / Σ_n (R_n + T_n)`,
//! `r = R_tail / (R_7 + R_tail)` (a geometric tail), `q_T` likewise
//! (`q_R + q_T = 1` at `Ā = 1`), on the [`MU`] nodes (linear in `μ`).
//!
//! The lobes are reciprocal products:
//!
//! - transmission `f_T(ωo, ωi) = m(ωo) q_T(μo) m(ωi) q_T(μi) / N_T`,
//!   `N_T = max(M↑, M↓)`, `M = ∫_{hemisphere} m q_T |μ| dω` for each side,
//!   so that its albedo `k q_T m` (`k = M_other / N_T ≤ 1`) never exceeds
//!   `q_T m` from either side;
//! - reflection `f_R(ωo, ωi) = h(ωo) h(ωi) / N_R`, `h = m (q_R + (1 − k) q_T)`
//!   and `N_R = ∫ h |μ| dω` of `ωo`'s hemisphere, which returns exactly
//!   `h(ωo)`.
//!
//! So `∫ f_ms |μi| dωi = m(ωo)` for white flakes at every incidence, and
//! the white furnace `τ + E_ss + m = 1` holds up to the error of the
//! composed `E_ss`. The hemispherical integrals use 6 Gauss–Legendre
//! nodes in `μ` × [`QUAD_AZIMUTHS`] azimuths at construction (error
//! 0.2 %, `product_lobe_albedo_and_colour`). It is sampled by a cosine lobe
//! on the reflection side with probability `lum g_R / lum(g_R + g_T)`
//! (clamped to [0.05, 0.95]), else on the other.
//!
//! ## Limits
//!
//! The R/T split comes from a symmetric equivalent layer averaged over the
//! azimuth; the composed `E_ss` approximates the exit attenuation of
//! singly scattered light by a diffuse transmittance. The measured errors
//! are in the module docs of [SpongeCake](super) ("Accuracy").

use super::albedo::LayerAlbedo;
use super::layer::{Flakes, Layer, GRAZING};
use super::stack::{Attenuation, Stack, MAX_LAYERS};
use super::walk;
use crate::math::{luminance, Pcg32, Rgb};
use glam::{Vec2, Vec3};
use std::f32::consts::{LN_10, LN_2, PI};

/// `μo` nodes of the table.
pub const MU: [f32; 9] = [0.005, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.85, 1.0];
/// Optical thickness nodes.
pub const THICKNESS: [f32; 8] = [0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0];
/// `ln` of the [`THICKNESS`] nodes (interpolation is linear in `ln T`).
const LN_THICKNESS: [f32; 8] = [
    -LN_10,
    -2.0 * LN_2,
    -LN_2,
    0.0,
    LN_2,
    2.0 * LN_2,
    3.0 * LN_2,
    4.0 * LN_2,
];
/// SGGX roughness nodes.
pub const ALPHA: [f32; 7] = [0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0];
/// Tilt nodes: `|t_z|` (fibre) or `sin θ` of the normal (surface).
pub const TILT: [f32; 5] = [0.0, 0.35, 0.6, 0.85, 1.0];
/// Explicit scattering orders per side: `2..=ORDERS+1`.
pub const ORDERS: usize = 6;
/// Values per cell: `E₁`, `R_2..R_7`, `R_tail`, `T_2..T_7`, `T_tail`.
pub const VALUES: usize = 1 + 2 * (ORDERS + 1);
/// Walks per `(cell, μo)`.
pub const TABLE_WALKS: usize = 65_536;
/// Build time of the committed table, one core (minutes, rounded up).
pub const BUILD_MINUTES: u32 = 5;
const KINDS: usize = 2;
const CELLS: usize = KINDS * ALPHA.len() * TILT.len() * THICKNESS.len() * MU.len();
/// Number of `f32` in the table.
pub const LEN: usize = CELLS * VALUES;
const HEADER: usize = 16;
/// Magic bytes of the table file.
pub const MAGIC: &[u8; 8] = b"SCMSTAB1";

static BYTES: &[u8] = include_bytes!("spongecake_ms_table.bin");
const _: () = assert!(BYTES.len() == HEADER + 4 * LEN, "table size");

#[inline]
fn value(i: usize) -> f32 {
    let o = HEADER + 4 * i;
    f32::from_le_bytes([BYTES[o], BYTES[o + 1], BYTES[o + 2], BYTES[o + 3]])
}

#[inline]
fn index(kind: usize, a: usize, c: usize, t: usize, m: usize) -> usize {
    ((((kind * ALPHA.len() + a) * TILT.len() + c) * THICKNESS.len() + t) * MU.len() + m) * VALUES
}

/// Segment and weight of `x` on increasing `nodes` (clamped to the ends).
#[inline]
pub(crate) fn locate(nodes: &[f32], x: f32) -> (usize, f32) {
    let n = nodes.len();
    if x <= nodes[0] {
        return (0, 0.0);
    }
    if x >= nodes[n - 1] {
        return (n - 2, 1.0);
    }
    let mut k = 0;
    while k + 2 < n && x >= nodes[k + 1] {
        k += 1;
    }
    (k, (x - nodes[k]) / (nodes[k + 1] - nodes[k]))
}

/// The layer of a table cell, of one flake kind, white: axis (fibre) or
/// normal (surface) in the `xz` plane, tilted toward `+x` (the equivalent
/// layer walked here, and the lone layer of [`super::albedo`]'s table).
pub(crate) fn canonical_layer(kind: usize, alpha: f32, tilt: f32, t: f32) -> Layer {
    let c = (1.0 - tilt * tilt).max(0.0).sqrt();
    let layer = if kind == 0 {
        Layer::fiber(Vec3::new(c, 0.0, tilt), alpha, t, Rgb::ONE)
    } else {
        Layer::surface(Vec3::new(tilt, 0.0, c), alpha, t, Rgb::ONE)
    };
    layer.expect("table nodes are valid layer parameters")
}

/// One cell of the table: `walks` walks from `μo` (azimuths stratified), the
/// mean escaped energy per order and side (see the module docs).
pub fn build_cell(
    kind: usize,
    alpha: f32,
    tilt: f32,
    t: f32,
    mu: f32,
    walks: usize,
    seed: u64,
) -> [f32; VALUES] {
    let layers = [canonical_layer(kind, alpha, tilt, t)];
    let mut rng = Pcg32::new(seed, 0x7ab1e);
    let mut acc = [0.0f64; VALUES];
    let s = (1.0 - mu * mu).max(0.0).sqrt();
    let mut lost = 0.0f64;
    for i in 0..walks {
        let phi = 2.0 * PI * (i as f32 + rng.next_f32()) / walks as f32;
        let wo = Vec3::new(s * phi.cos(), s * phi.sin(), mu);
        let Some(e) = walk::sample_walk(&layers, wo, &mut rng) else {
            lost += 1.0;
            continue;
        };
        let w = e.weight.x as f64;
        let n = e.bounces as usize;
        if n == 0 {
            continue;
        }
        if n == 1 {
            acc[0] += w;
            continue;
        }
        let side = if e.wi.z > 0.0 { 0 } else { ORDERS + 1 };
        acc[1 + side + (n - 2).min(ORDERS)] += w;
    }
    // White flakes absorb nothing: walks stopped by the bounce cap (or a
    // grazing direction) still leave the slab, after many scatterings; they
    // join the tails in the tails' proportion (half and half if both are 0)
    let (rt, tt) = (acc[1 + ORDERS], acc[2 + 2 * ORDERS]);
    let share = if rt + tt > 0.0 { rt / (rt + tt) } else { 0.5 };
    acc[1 + ORDERS] += lost * share;
    acc[2 + 2 * ORDERS] += lost * (1.0 - share);
    acc.map(|v| (v / walks as f64) as f32)
}

/// The `(kind, α, tilt, T)` node indices of group `g` of both tables,
/// which order their groups kind-major, then α, tilt and `T`.
pub(crate) fn group_nodes(g: usize) -> (usize, usize, usize, usize) {
    let t = g % THICKNESS.len();
    let c = (g / THICKNESS.len()) % TILT.len();
    let a = (g / (THICKNESS.len() * TILT.len())) % ALPHA.len();
    let kind = g / (THICKNESS.len() * TILT.len() * ALPHA.len());
    (kind, a, c, t)
}

/// The whole table in file order (kind, α, tilt, T, μo, value), each cell
/// seeded by its index: deterministic for `walks`. `progress` is called
/// with the number of finished `(kind, α, tilt, T)` groups.
pub fn build_table(walks: usize, progress: impl Fn(usize) + Sync) -> Vec<f32> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let groups = KINDS * ALPHA.len() * TILT.len() * THICKNESS.len();
    let done = AtomicUsize::new(0);
    let parts: Vec<Vec<f32>> = (0..groups)
        .into_par_iter()
        .map(|g| {
            let (kind, a, c, t) = group_nodes(g);
            let mut out = Vec::with_capacity(MU.len() * VALUES);
            for (m, &mu) in MU.iter().enumerate() {
                let seed = (index(kind, a, c, t, m) / VALUES) as u64;
                out.extend(build_cell(
                    kind,
                    ALPHA[a],
                    TILT[c],
                    THICKNESS[t],
                    mu,
                    walks,
                    seed,
                ));
            }
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            out
        })
        .collect();
    parts.concat()
}

/// The table file's bytes: header (magic, `LEN` as u32, walks as u32) and
/// the values, little-endian.
pub fn table_bytes(values: &[f32], walks: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + 4 * values.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&(values.len() as u32).to_le_bytes());
    out.extend_from_slice(&(walks as u32).to_le_bytes());
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// The committed table's header: `(magic ok, LEN, walks)`.
pub fn committed_header() -> (bool, u32, u32) {
    let u = |o: usize| u32::from_le_bytes([BYTES[o], BYTES[o + 1], BYTES[o + 2], BYTES[o + 3]]);
    (&BYTES[..8] == MAGIC, u(8), u(12))
}

/// The committed value `v` of cell `(kind, α, tilt, T, μ)` by node indices.
pub fn committed(kind: usize, a: usize, c: usize, t: usize, m: usize, v: usize) -> f32 {
    value(index(kind, a, c, t, m) + v)
}

/// The tabulated multiple scattering of one stack (computed once per BSDF).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TabulatedMs {
    /// `q_R`: the reflected share of the white multiply scattered energy,
    /// coloured per order, per channel at the [`MU`] nodes.
    r: [Rgb; MU.len()],
    /// `q_T` likewise for transmission (`q_R + q_T = 1` for white flakes).
    t: [Rgb; MU.len()],
    /// Single-scattering albedos of each layer (white).
    ss: [LayerAlbedo; MAX_LAYERS],
    /// Number of layers.
    n: usize,
    /// Diffuse transmittance of the layers above and below each layer.
    rho_above: [f32; MAX_LAYERS],
    rho_below: [f32; MAX_LAYERS],
    /// `1 / N_R` for `ωo` above and below, and `1 / N_T`, per channel.
    inv_nr: [Rgb; 2],
    inv_nt: Rgb,
    /// `k = M_T(other side) / N_T ≤ 1` for `ωo` above and below: the share
    /// of `q_T` the transmission lobe returns; reflection takes the rest.
    k_t: [Rgb; 2],
}

/// Gauss–Legendre nodes on `μ ∈ (0, 1)` for the hemispherical integrals of
/// the normalisation (6 points).
const GL_MU: [f32; 6] = [
    0.033_765_24,
    0.169_395_31,
    0.380_690_4,
    0.619_309_6,
    0.830_604_7,
    0.966_234_74,
];
/// Weights of [`GL_MU`] (summing to 1).
const GL_W: [f32; 6] = [
    0.085_662_246,
    0.180_380_79,
    0.233_956_97,
    0.233_956_97,
    0.180_380_79,
    0.085_662_246,
];
/// Azimuths of the hemispherical integrals (trapezoid rule, periodic).
pub const QUAD_AZIMUTHS: usize = 8;
const QUAD: usize = GL_MU.len() * QUAD_AZIMUTHS;

fn inverse(n: Rgb) -> Rgb {
    Rgb::new(
        if n.x > 0.0 { 1.0 / n.x } else { 0.0 },
        if n.y > 0.0 { 1.0 / n.y } else { 0.0 },
        if n.z > 0.0 { 1.0 / n.z } else { 0.0 },
    )
}

/// Σ Āⁿ E_n over orders 2..=7 plus the geometric tail, per channel.
#[inline]
fn collapse(e: &[f32], a: Rgb) -> Rgb {
    let mut sum = Rgb::ZERO;
    let mut an = a * a;
    for &en in &e[..ORDERS] {
        sum += an * en;
        an *= a;
    }
    let tail = e[ORDERS];
    if tail > 0.0 {
        let r = (tail / (e[ORDERS - 1] + tail)).min(0.999);
        let f = |a: f32, an: f32| tail * an * (1.0 - r) / (1.0 - a * r);
        sum += Rgb::new(f(a.x, an.x), f(a.y, an.y), f(a.z, an.z));
    }
    sum
}

impl TabulatedMs {
    /// No multiple scattering.
    pub fn zero() -> Self {
        Self {
            r: [Rgb::ZERO; MU.len()],
            t: [Rgb::ZERO; MU.len()],
            ss: [LayerAlbedo::zero(); MAX_LAYERS],
            n: 0,
            rho_above: [0.0; MAX_LAYERS],
            rho_below: [0.0; MAX_LAYERS],
            inv_nr: [Rgb::ZERO; 2],
            inv_nt: Rgb::ZERO,
            k_t: [Rgb::ZERO; 2],
        }
    }

    /// The tabulated lobe of a stack (see the module docs for the mapping).
    pub fn new(layers: &[Layer]) -> Self {
        let total: f32 = layers.iter().map(|l| l.thickness).sum();
        if total.is_nan() || total <= 0.0 || layers.len() > MAX_LAYERS {
            return Self::zero();
        }
        let mut albedo = Rgb::ZERO;
        let mut share = [0.0f32; KINDS];
        let mut alpha = [0.0f32; KINDS];
        let mut tilt = [0.0f32; KINDS];
        for l in layers {
            let w = l.thickness / total;
            albedo += l.albedo * w;
            let (k, a, c) = match l.flakes {
                Flakes::Fiber { axis, alpha } => (0, alpha, axis.z.abs()),
                Flakes::Surface { normal, alpha } => {
                    (1, alpha, (1.0 - normal.z * normal.z).max(0.0).sqrt())
                }
            };
            share[k] += w;
            alpha[k] += w * a;
            tilt[k] += w * c;
        }
        // Per-order white albedos at the μ nodes, blended over the corners
        let mut e = [[0.0f32; VALUES]; MU.len()];
        let (it, wt) = if total < THICKNESS[0] {
            (0, 0.0)
        } else {
            locate(&LN_THICKNESS, total.ln())
        };
        for kind in 0..KINDS {
            if share[kind] <= 0.0 {
                continue;
            }
            let (ia, wa) = locate(&ALPHA, alpha[kind] / share[kind]);
            let (ic, wc) = locate(&TILT, tilt[kind] / share[kind]);
            for (da, fa) in [(0, 1.0 - wa), (1, wa)] {
                for (dc, fc) in [(0, 1.0 - wc), (1, wc)] {
                    for (dt, ft) in [(0, 1.0 - wt), (1, wt)] {
                        let w = share[kind] * fa * fc * ft;
                        if w <= 0.0 {
                            continue;
                        }
                        // the corner's μ × value block is contiguous in the file
                        let base = HEADER + 4 * index(kind, ia + da, ic + dc, it + dt, 0);
                        let block = &BYTES[base..base + 4 * MU.len() * VALUES];
                        for (x, b) in e.as_flattened_mut().iter_mut().zip(block.chunks_exact(4)) {
                            *x += w * f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
                        }
                    }
                }
            }
        }
        // Shares of the white multiply scattered energy, coloured per order
        let mut r = [Rgb::ZERO; MU.len()];
        let mut t = [Rgb::ZERO; MU.len()];
        for m in 0..MU.len() {
            let ms: f32 = e[m][1..].iter().sum();
            if ms <= 0.0 {
                // no table energy (thin limit): split evenly
                r[m] = Rgb::splat(0.5);
                t[m] = Rgb::splat(0.5);
                continue;
            }
            e[m][1..].iter_mut().for_each(|v| *v /= ms);
            r[m] = collapse(&e[m][1..2 + ORDERS], albedo);
            t[m] = collapse(&e[m][2 + ORDERS..], albedo);
        }
        let mut ss = [LayerAlbedo::zero(); MAX_LAYERS];
        for (s, l) in ss.iter_mut().zip(layers) {
            *s = LayerAlbedo::new(l);
        }
        let mut out = Self {
            r,
            t,
            ss,
            n: layers.len(),
            rho_above: [0.0; MAX_LAYERS],
            rho_below: [0.0; MAX_LAYERS],
            inv_nr: [Rgb::ZERO; 2],
            inv_nt: Rgb::ZERO,
            k_t: [Rgb::ZERO; 2],
        };
        // Quadrature directions over the upper hemisphere (Gauss–Legendre in
        // μ, trapezoid in φ) and their attenuations, which serve −ω too
        // (τ(−ω) = τ(ω); the layers toward the face swap)
        let stack = Stack::new(layers);
        let mut dirs = [(Vec3::ZERO, 0.0f32); QUAD];
        let none = Attenuation {
            tau: [1.0; MAX_LAYERS],
            outside: [1.0; MAX_LAYERS],
            total: 1.0,
        };
        let mut up = [none; QUAD];
        let mut down = [none; QUAD];
        for (i, (&mu, &w)) in GL_MU.iter().zip(&GL_W).enumerate() {
            let s = (1.0 - mu * mu).sqrt();
            for j in 0..QUAD_AZIMUTHS {
                let phi = 2.0 * PI * (j as f32 + 0.5) / QUAD_AZIMUTHS as f32;
                let d = Vec3::new(s * phi.cos(), s * phi.sin(), mu);
                let q = i * QUAD_AZIMUTHS + j;
                // ∫ F dω ≈ Σ (2π w / K) F: a weight per direction
                dirs[q] = (d, 2.0 * PI * w / QUAD_AZIMUTHS as f32);
                up[q] = stack.attenuation(d);
                down[q] = up[q];
                let n = layers.len();
                down[q].outside = [1.0; MAX_LAYERS];
                for k in (0..n.saturating_sub(1)).rev() {
                    down[q].outside[k] = down[q].outside[k + 1] * up[q].tau[k + 1];
                }
            }
        }
        // Diffuse transmittances (1/π) ∫ τ_sub |μ| dω of the layers above
        // and below each layer
        for q in 0..QUAD {
            let (d, w) = dirs[q];
            for k in 0..layers.len() {
                out.rho_above[k] += up[q].outside[k] * d.z * w / PI;
                out.rho_below[k] += down[q].outside[k] * d.z * w / PI;
            }
        }
        // Normalisations: M = ∫ m(ω) q(μ) |μ| dω over each hemisphere
        let (mut mr, mut mt) = ([Rgb::ZERO; 2], [Rgb::ZERO; 2]);
        for q in 0..QUAD {
            let (d, w) = dirs[q];
            let (qr, qt) = out.collided_shares(d.z);
            for (side, (dir, a)) in [(d, &up[q]), (-d, &down[q])].into_iter().enumerate() {
                let m = out.missing(dir, a) * d.z * w;
                mr[side] += qr * m;
                mt[side] += qt * m;
            }
        }
        // Transmission: f_T = m(ωo) q_T(μo) m(ωi) q_T(μi) / N_T is
        // reciprocal; N_T = max(M_T↑, M_T↓) keeps its albedo k q_T m ≤ q_T m
        // from both sides, and reflection takes the rest, m (q_R + (1 − k) q_T)
        let nt = mt[0].max(mt[1]);
        let inv_nt = inverse(nt);
        out.k_t = [mt[1] * inv_nt, mt[0] * inv_nt];
        out.inv_nr = [
            inverse(mr[0] + (Rgb::ONE - out.k_t[0]) * mt[0]),
            inverse(mr[1] + (Rgb::ONE - out.k_t[1]) * mt[1]),
        ];
        out.inv_nt = inv_nt;
        out
    }

    /// `(q_R(μ), q_T(μ))` per channel: the shares of the multiply scattered
    /// energy.
    #[inline]
    pub fn collided_shares(&self, mu: f32) -> (Rgb, Rgb) {
        let (k, w) = locate(&MU, mu.abs());
        (
            self.r[k].lerp(self.r[k + 1], w),
            self.t[k].lerp(self.t[k + 1], w),
        )
    }

    /// The white energy single scattering leaves along `w`: `1 − τ(ω) −
    /// E_ss(ω)` (0 if negative), with `E_ss` composed from the layers'
    /// tabulated albedos, each attenuated toward `w`'s face by `outside`
    /// and leaving through the layers past it with their diffuse
    /// transmittance.
    #[inline]
    pub fn missing(&self, w: Vec3, a: &Attenuation) -> f32 {
        let (tau, outside, tau_k) = (a.total, &a.outside, &a.tau);
        let mut ess = 0.0;
        for k in 0..self.n {
            let (r, t) = self.ss[k].eval(w, tau_k[k]);
            let (pr, pt) = if w.z > 0.0 {
                (self.rho_above[k], self.rho_below[k])
            } else {
                (self.rho_below[k], self.rho_above[k])
            };
            ess += outside[k] * (r * pr + t * pt);
        }
        (1.0 - tau - ess).max(0.0)
    }

    /// `(g_R(ω), g_T(ω))`, the lobe's albedos along `w` per channel, given
    /// the stack's attenuation along `w`.
    #[inline]
    pub fn albedos(&self, w: Vec3, a: &Attenuation) -> (Rgb, Rgb) {
        let (r, t) = self.collided_shares(w.z);
        let k = self.k_t[usize::from(w.z < 0.0)];
        let m = self.missing(w, a);
        ((r + (Rgb::ONE - k) * t) * m, k * t * m)
    }

    /// `f_ms |μi|`, given the stack's attenuations along `wo` and `wi`.
    #[inline]
    pub fn eval_cos(&self, wo: Vec3, wi: Vec3, ao: &Attenuation, ai: &Attenuation) -> Rgb {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING || self.n == 0 {
            return Rgb::ZERO;
        }
        let (ro, to) = self.collided_shares(wo.z);
        let (ri, ti) = self.collided_shares(wi.z);
        let f = if wo.z * wi.z > 0.0 {
            let side = usize::from(wo.z < 0.0);
            let k = Rgb::ONE - self.k_t[side];
            (ro + k * to) * (ri + k * ti) * self.inv_nr[side]
        } else {
            to * ti * self.inv_nt
        };
        let m = self.missing(wo, ao) * self.missing(wi, ai);
        f * (m * wi.z.abs())
    }

    /// Luminance of the lobe's albedo at `wo` and its reflection-side share
    /// (clamped to [0.05, 0.95]) for lobe selection and sampling.
    #[inline]
    pub fn weight_and_reflect(&self, wo: Vec3, a: &Attenuation) -> (f32, f32) {
        if self.n == 0 {
            return (0.0, 0.5);
        }
        let (r, t) = self.albedos(wo, a);
        let (lr, lt) = (luminance(r), luminance(t));
        let total = lr + lt;
        let p = if total > 0.0 { lr / total } else { 0.5 };
        (total, p.clamp(0.05, 0.95))
    }

    /// Density of [`TabulatedMs::sample_cosine`] with reflection share `p`.
    #[inline]
    pub fn cosine_pdf(p: f32, wo: Vec3, wi: Vec3) -> f32 {
        super::lobe::two_sided_cosine_pdf(p, wo, wi)
    }

    /// Cosine lobe on the reflection side with probability `p`, else transmission.
    #[inline]
    pub fn sample_cosine(p: f32, wo: Vec3, u: Vec2) -> Vec3 {
        super::lobe::sample_two_sided_cosine(p, wo, u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed file is the builder's output: header, and a few cells
    /// rebuilt bit for bit from their seeds.
    #[test]
    fn table_matches_its_builder() {
        let (magic, len, walks) = committed_header();
        assert!(magic, "table magic");
        assert_eq!(len as usize, LEN);
        assert_eq!(walks as usize, TABLE_WALKS);
        for (kind, a, c, t, m) in [(0, 2, 1, 2, 3), (1, 4, 0, 1, 8), (0, 6, 4, 0, 0)] {
            let seed = (index(kind, a, c, t, m) / VALUES) as u64;
            let cell = build_cell(
                kind,
                ALPHA[a],
                TILT[c],
                THICKNESS[t],
                MU[m],
                TABLE_WALKS,
                seed,
            );
            for (v, x) in cell.iter().enumerate() {
                assert_eq!(x.to_bits(), committed(kind, a, c, t, m, v).to_bits());
            }
        }
    }

    #[test]
    fn log_thickness_nodes() {
        for (l, t) in LN_THICKNESS.iter().zip(THICKNESS) {
            assert!((l - t.ln()).abs() < 1e-6);
        }
    }

    /// White cells conserve energy: `τ + E₁ + Σ R + Σ T = 1` up to the walks
    /// lost to the bounce cap, with `τ` of the equivalent layer averaged over
    /// the azimuth, computed here independently of the walk.
    #[test]
    fn white_cells_sum_to_one() {
        let mut worst = 0.0f32;
        for kind in 0..KINDS {
            for (a, &alpha) in ALPHA.iter().enumerate() {
                for (c, &tilt) in TILT.iter().enumerate() {
                    for (t, &th) in THICKNESS.iter().enumerate() {
                        let l = canonical_layer(kind, alpha, tilt, th);
                        for (m, &mu) in MU.iter().enumerate() {
                            let s = (1.0 - mu * mu).sqrt();
                            let tau = (0..256)
                                .map(|j| {
                                    let phi = 2.0 * PI * (j as f32 + 0.5) / 256.0;
                                    l.transmittance(Vec3::new(s * phi.cos(), s * phi.sin(), mu))
                                })
                                .sum::<f32>()
                                / 256.0;
                            let sum: f32 =
                                (0..VALUES).map(|v| committed(kind, a, c, t, m, v)).sum();
                            let dev = tau + sum - 1.0;
                            worst = worst.max(dev.abs());
                            // binomial noise of τ over the walks: σ ≤ 0.004
                            assert!(
                                dev.abs() < 0.02,
                                "kind {kind} α {alpha} tilt {tilt} T {th} μ {mu}: {}",
                                tau + sum
                            );
                        }
                    }
                }
            }
        }
        println!("worst |τ + E − 1| over the table: {worst:.4}");
    }

    /// The product lobes return their albedos `g_R(ωo)`, `g_T(ωo)` from
    /// above and below (by a fine quadrature over `ωi`, azimuth included:
    /// this measures the error of the normalisations' quadrature), are
    /// reciprocal, and
    /// colours exactly per order. Stacks: crossed fibres in the plane, sharp
    /// fibres tilted 60°, a thin flyaway over a surface layer.
    #[test]
    fn product_lobe_albedo_and_colour() {
        let (c, s) = (0.5f32, 0.75f32.sqrt());
        let stacks = [
            vec![
                Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::ONE).unwrap(),
                Layer::fiber(Vec3::Y, 0.3, 2.0, Rgb::ONE).unwrap(),
            ],
            vec![Layer::fiber(Vec3::new(0.8 * c, 0.6 * c, s), 0.1, 2.0, Rgb::ONE).unwrap()],
            vec![
                Layer::fiber(Vec3::new(0.3, -0.9, 0.3), 0.05, 0.3, Rgb::ONE).unwrap(),
                Layer::surface(Vec3::Z, 0.2, 0.5, Rgb::ONE).unwrap(),
            ],
        ];
        let mut worst = 0.0f32;
        for layers in &stacks {
            let ms = TabulatedMs::new(layers);
            for &mo in &[0.005f32, 0.13, 0.5, 0.97, -0.3, -0.9] {
                for phi in [0.0f32, 2.0] {
                    let so = (1.0 - mo * mo).sqrt();
                    let wo = Vec3::new(so * phi.cos(), so * phi.sin(), mo);
                    let stack = Stack::new(layers);
                    let ao = stack.attenuation(wo);
                    let (gr, gt) = ms.albedos(wo, &ao);
                    // midpoint rule over μi ∈ (0, 1) and φi on each side
                    let (nm, np) = (1000, 360);
                    let (mut r, mut t) = (Rgb::ZERO, Rgb::ZERO);
                    for k in 0..nm {
                        let mi = (k as f32 + 0.5) / nm as f32;
                        let si = (1.0 - mi * mi).sqrt();
                        for j in 0..np {
                            let p = 2.0 * PI * (j as f32 + 0.5) / np as f32;
                            for (side, acc) in [(mo.signum(), &mut r), (-mo.signum(), &mut t)] {
                                let wi = Vec3::new(si * p.cos(), si * p.sin(), side * mi);
                                *acc += ms.eval_cos(wo, wi, &ao, &stack.attenuation(wi));
                            }
                        }
                    }
                    let dw = 2.0 * PI / (nm * np) as f32;
                    let (r, t) = (r * dw, t * dw);
                    let (er, et) = ((r.x - gr.x) / gr.x, (t.x - gt.x) / gt.x.max(1e-3));
                    worst = worst.max(er.abs()).max(et.abs());
                    assert!(
                        er.abs() < 0.01 && et.abs() < 0.01,
                        "μo {mo}: R {r} vs {gr}, T {t} vs {gt}"
                    );
                    let wi = Vec3::new(0.6, 0.0, -0.8);
                    let ai = stack.attenuation(wi);
                    let (x, y) = (
                        ms.eval_cos(wo, wi, &ao, &ai) / 0.8,
                        ms.eval_cos(wi, wo, &ai, &ao) / mo.abs(),
                    );
                    assert!((x - y).abs().max_element() <= 1e-5 * x.max_element());
                }
            }
        }
        println!("worst relative error of the lobe's albedo: {worst:.4}");
        // Colour: a coloured stack's shares are Σ Aⁿ E_n of the white per-order values
        let layers = &stacks[0];
        let grey: Vec<Layer> = layers
            .iter()
            .map(|l| Layer {
                albedo: Rgb::new(1.0, 0.8, 0.5),
                ..*l
            })
            .collect();
        let g = TabulatedMs::new(&grey);
        let w = TabulatedMs::new(layers);
        let (gr, _) = g.collided_shares(0.7);
        let (wr, _) = w.collided_shares(0.7);
        assert!((gr.x - wr.x).abs() <= 1e-6);
        assert!(gr.y < wr.x * 0.8 * 0.8 && gr.z < wr.x * 0.25, "{gr} {wr}");
    }
}
