//! # SpongeCake: a layered microflake BSDF (`<bsdf type="spongecake">`)
//!
//! A stack of up to three homogeneous slabs of SGGX microflakes without
//! interfaces, lying along the shading surface (`z` = the macro shading normal,
//! never the yarn normal). Each layer has flakes oriented by an SGGX matrix
//! (fibre-like around a fibre tangent, or surface-like around a normal), an
//! optical thickness `T` and an RGB single-scattering albedo `A`. Light is
//! reflected **and** transmitted:
//!
//! - **single scattering** of every layer, in closed form (exact; spec §3, §4.1);
//! - **multiple scattering**, by one of [`MultipleScattering`]:
//!   - `Lobe` (default, deterministic, fast): a reciprocal energy-compensation
//!     lobe `∝ (1 − τ(ωo))(1 − τ(ωi))` whose albedo follows a geometric series
//!     of escape probabilities fitted to the walk ([`lobe`]); see "Accuracy";
//!   - `Table` (deterministic, tabulated): white multiple scattering
//!     `1 − τ(ω) − E_ss(ω)` per direction, with `E_ss` composed from
//!     per-layer single-scattering albedo tables ([`albedo`]), split into
//!     reflection and transmission and coloured exactly as `Σ Āⁿ Eₙ` by
//!     per-order albedos tabulated from the walk over an equivalent layer,
//!     with reciprocal product lobes ([`tabulated`]); see "Accuracy";
//!   - `Asggx`: the ASGGX lobe of Tang et al. 2024 per layer,
//!     `A_m D_fiber(m*; α_m) G_{T_m}(x, y) / (2|μi μo|)`, attenuated by the other
//!     layers like single scattering (a fitted appearance lobe, not energy-derived);
//!   - `RandomWalk { walks }` (quality mode, unbiased): analytic single
//!     scattering plus the exact 1-D random walk for orders ≥ 2, averaged over
//!     `walks` walks whose random numbers come from the per-sample seed the
//!     integrator gives the BSDF at a hit ([`SpongeCake::with_seed`], drawn
//!     from the sampler) mixed with a hash of `(wo, wi)`: for one seed `eval`
//!     is a deterministic function, and over samples the walks are independent,
//!     so pixels converge with spp even where `(wo, wi)` repeat from sample to
//!     sample (an orthographic camera and a directional light on a flat sheet);
//!   - `None`: single scattering only;
//! - **unscattered transmission** `τ(ωo) = Π_k exp(−T_k σ_k(ωo)/|μo|)` as a
//!   delta-transmission lobe (`wi = −wo`), reached only by `sample`.
//!
//! ## Parameters (the user manual)
//!
//! Per layer ([`Layer::new`], [`Layer::fiber`], [`Layer::surface`], [`Layer::with_ms_lobe`]),
//! top layer first:
//!
//! | name | type | default | meaning |
//! |---|---|---|---|
//! | `flakes` | fibre `{axis, alpha}` or surface `{normal, alpha}` | – | flake orientation (unit vector in the local frame, normalised on input) and SGGX roughness α ∈ (0, 1], clamped to ≥ 1e-3; `α = r²` if a UI roughness `r` is wanted |
//! | `thickness` | f32 ≥ 0 | – | optical thickness `T` = density × geometric thickness (fabric fits use 0.01–5) |
//! | `albedo` | RGB ∈ [0, 1]³ | – | single-scattering albedo `A` of the flakes (`k_s` of the fabric papers) |
//! | `ms_alpha` | f32 ∈ (0, 1] | α | roughness `α_m` of the ASGGX lobe (`multiple = asggx` only) |
//! | `ms_thickness` | f32 ≥ 0 | T | thickness `T_m` of the ASGGX lobe (`asggx` only) |
//! | `ms_weight` | f32 ∈ [0.01, 2] | 1 | `w_m`, ASGGX albedo `A_m = A^(1/w_m)` (`asggx` only) |
//!
//! For the whole BSDF ([`SpongeCake::new`], [`Options`]):
//!
//! | name | type | default | meaning |
//! |---|---|---|---|
//! | `layers` | 1–3 [`Layer`]s | – | the stack, top (`+z`) to bottom; e.g. flyaway, front yarn, back yarn |
//! | `multiple` | [`MultipleScattering`] | `Lobe` | multiple-scattering model: `lobe`, `table`, `asggx`, `walk` (with `walks`, ≥ 1), `none` |
//! | `unscattered_transmission` | bool | true | include the delta lobe `τ(ωo)` |
//!
//! Invalid values are errors ([`SpongeCakeError`]), never silent defaults.
//!
//! ## Sampling
//!
//! A lobe is picked with probabilities proportional to (spec §4.3):
//! layer `k`: `lum(A_k)(1 − τ_k(ωo)) Π_{j above k on ωo's side} τ_j(ωo)`;
//! multiple scattering: `lum(E(Ā))(1 − τ(ωo))` (lobe mode, see [`lobe`]),
//! `lum(g_R(ωo) + g_T(ωo))` (table mode, see [`tabulated`]), or
//! half the layer weight with `A_m` (ASGGX) or `A` (walk mode);
//! delta: `τ(ωo)`. RGB albedo enters the probabilities through its luminance
//! only; the RGB ratio stays in the weight `f·|μi|/pdf`, which is computed for
//! the full continuous BSDF against the full mixture pdf (one-sample MIS). A
//! layer lobe samples `ωi` by SGGX visible normals around `ωo` (either side of
//! the sheet). For fibre layers in the sheet (`|t_z| ≤ 0.2`), whose phase is
//! mirror-symmetric in it, the sample is then folded onto `ωo`'s side with
//! probability `s_R` (else onto the other side; the rest of `u_lobe` within
//! the layer's interval picks), so its density is
//! `s_side (p(ωi) + p(ωi'))`, `ωi'` the mirror of `ωi` in the sheet.
//! `s_R = g_R / (g_R + g_T)`, clamped to `[0.1, 0.9]`, estimates the
//! layer's reflected share from proxies that leave the flakes' `D` out
//! (the specular mirror and `−ωo`): `g_R = E(2T_k y) Π_{same side} τ_j(ωo)`,
//! `g_T = τ_k(ωo) Π_{other side} τ_j(ωo)`, `y = σ_k(ωo)/|μo|`, i.e. the
//! depth integral and the exit attenuation through the layers the light
//! must cross. On thick fibre stacks it lowers the weights' second moment
//! by 1.02× to 1.31× (`tests::side_folding_lowers_the_second_moment`
//! prints the table); the multiple-scattering lobe by a cosine hemisphere on the
//! reflection side with probability `w_R` of [`lobe`] (or the tabulated
//! reflection share of [`tabulated`]), else the other side. `pdf` is this mixture's exact density, so MIS
//! works in every mode. The delta sample has weight `τ(ωo)/P(delta)`.
//!
//! ## Accuracy of the default lobe
//!
//! Measured against exact transport from two independent estimators, the
//! walk (`eval` integrated over the sphere) and an analog 3-D volumetric
//! path tracer, by `tests::ms_lobe_error_against_the_walk_and_a_volumetric_estimator`
//! (`cargo test --release -p renderer ms_lobe_error_against -- --nocapture`
//! prints the table), for the spec's layers L1 (fibre α 0.3, T 1), L2
//! (surface α 0.5, T 2), L1/L2 and flyaway/L1/L2, A ∈ {1, 0.8, 0.5}, at
//! `μo = 0.95` and `μo = 0.15`:
//!
//! - hemispherical reflection: −0.9 % to −15.2 % (the test asserts ≤ 16 %);
//! - transmission: −29 % to +8 % at `μo = 0.95`; at grazing `μo = 0.15` the
//!   thick stacks over-transmit by +47 % to +71 % of a small T (≤ 0.026
//!   absolute; the test asserts `|ΔT| ≤ 0.3 T + 0.03`);
//! - **energy**: white stacks exceed an albedo of 1 at grazing incidence,
//!   up to 1.17 for fibres in the plane and 1.62 for fibres tilted 30° to 60°
//!   out of it (α 0.1, T 5, `μo = 0.005`); below `μo ≈ 0.4` for fibres in
//!   the plane, and at some incidences down from the normal for sharp tilted
//!   fibres (α 0.1, 60°: 1.03 at `μo = 1`). Use `multiple = walk`
//!   where energy matters; the furnace test of the walk asserts 1 within 1 %.
//!
//! ## Accuracy of the tabulated model (`multiple = table`)
//!
//! Its multiply scattered energy is, per direction, what the exact
//! unscattered and the (tabulated, composed) singly scattered light leave
//! of white flakes, `1 − τ(ω) − E_ss(ω)`; the walk table gives only its
//! split between reflection and transmission and its colour per order
//! ([`tabulated`], [`albedo`]). Measured against the walk by the tests in
//! `spongecake/tests.rs` (each asserts the bound in brackets;
//! `-- --nocapture` prints the figures):
//!
//! - white furnace over the whole sphere of incidences (μ 1 to 0.001, both
//!   sides, eight azimuths) and the white stacks of fibres in the plane
//!   and tilted 30° and 60° (α 0.1 to 0.6, T 0.5 to 3, one to three
//!   layers, a surface layer over a fibre) (`furnace_over_the_sphere_table`,
//!   extremes beyond 3 σ of 8000 samples): **0.975 to 1.005 for fibres in
//!   the plane** (bounds 0.95, 1.02); **0.966 to 1.055 for tilted fibres**
//!   (bounds 0.93, 1.07), the excess in the three-layer stacks of sharp
//!   (α 0.1) fibres tilted 60° at grazing incidence, where the diffuse
//!   exit transmittance `ρ` of the composed single scattering is least
//!   exact. The old lobe: 0.60 to 1.55 on the same stacks;
//! - isotropic slabs (S = I, the 120 cases of issue 12: T 0.1 to 5, A 0.5
//!   and 1, μi 0.3 to 1, μo 0.5 and 0.9, both sides), per direction
//!   (`table_isotropic_slabs_per_direction`): reflection 1.1 % rms, 2.9 %
//!   worst (≤ 3 % rms); transmission median 1.0 % (≤ 5 %), worst 34 % where
//!   f is above 1 % of its slab's peak (≤ 40 %). The old lobe: 7.5 % rms;
//!   8.9 % median, 156 % worst;
//! - fibre stacks in the cloth plane (one layer, flyaway/face/back, α 0.1 to
//!   0.6, T 0.5 to 3, a surface layer over a fibre), A 1 and 0.8, μo 1 to
//!   0.05, hemispherical (`table_hemispherical_error_in_plane_stacks`): R
//!   within 9.4 % (≤ 10 % + 0.01 + 4σ), T within 71 % of a small T (≤ 15 %
//!   \+ 0.01 + 4σ); mean |error| 6.0 % against the old lobe's 32 %. The
//!   split between R and T, from a symmetric equivalent layer, is the
//!   larger error now; the issue's 2 % is not reached;
//! - cost (`cargo bench --bench spongecake`, table against lobe in the
//!   same run on an idle machine, one layer, two layers, flyaway and two
//!   layers): `eval` 2.1×, 2.0×, 2.1×; `sample` 1.5×, 1.5×, 1.7×;
//!   construction 7.7, 10.5 and 15.6 µs against the lobe's 0.11 µs (the
//!   48-direction normalisation quadrature evaluates every layer's albedo
//!   twice per direction, each an interpolation over eight table corners);
//!   the first table-mode BSDF of a process also waits for the albedo
//!   table. `size_of::<SpongeCake>()` is 760 bytes (asserted ≤ 900).
//!
//! It is not the default: tilted stacks still exceed an albedo of 1 by up
//! to 5.5 %, the hemispherical split misses 2 %, `eval` costs more than
//! 1.2 × the old lobe and construction far more.
//!
//! The ASGGX lobe with its default parameters (`α_m = α`, `T_m = T`, `w_m = 1`)
//! overshoots the multiple scattering by +28 % to +2300 % and exceeds an
//! albedo of 1 for white layers; it is kept for matching published fits.
//!
//! ## References
//!
//! - B. Wang, W. Jin, M. Hašan, L.-Q. Yan, "SpongeCake: A Layered Microflake
//!   Surface Appearance Model", ACM TOG 42(1), article 8, 2023.
//! - E. Heitz, J. Dupuy, C. Crassin, C. Dachsbacher, "The SGGX microflake
//!   distribution", ACM TOG 34(4), 2015.
//! - Y. Tang, Z. Li, M. Hašan, J. Yang, B. Wang, "Woven Fabric Capture with a
//!   Reflection-Transmission Photo Pair", SIGGRAPH 2024 (the ASGGX lobe).
//! - `docs/spongecake.md` of this project (derivations and reference values).
//!
//! ## XML
//!
//! Layers are written as indexed parameters `layerK_<name>`, `K = 1` (top)
//! to 3: `layerK_flakes` (`fiber` (default) or `surface`), `layerK_axis`
//! (fibre, vector, default x) or `layerK_normal` (surface, default z),
//! `layerK_alpha` (0.3), `layerK_thickness` (1), `layerK_albedo` (0.8) and
//! optionally `layerK_ms_alpha`, `layerK_ms_thickness`, `layerK_ms_weight`;
//! the whole BSDF takes `multiple` (`lobe`, `table`, `asggx`, `walk`, `none`), `walks`
//! (1) and `unscattered_transmission` (true). Directions are in the local
//! shading frame (x along ∂P/∂u, z the shading normal).
//!
//! ```xml
//! <bsdf type="spongecake">
//!     <string name="multiple" value="lobe"/>
//!     <string name="layer1_flakes" value="fiber"/>
//!     <vector name="layer1_axis" x="1" y="0" z="0"/>
//!     <float name="layer1_alpha" value="0.3"/>
//!     <float name="layer1_thickness" value="1"/>
//!     <rgb name="layer1_albedo" value="0.8, 0.6, 0.5"/>
//!     <string name="layer2_flakes" value="surface"/>
//!     <vector name="layer2_normal" x="0" y="0" z="1"/>
//!     <float name="layer2_alpha" value="0.5"/>
//!     <float name="layer2_thickness" value="2"/>
//!     <rgb name="layer2_albedo" value="0.7"/>
//! </bsdf>
//! ```

pub mod albedo;
pub mod layer;
pub mod lobe;
pub(crate) mod props;
pub mod stack;
pub mod tabulated;
pub mod walk;

pub use layer::{Flakes, Layer, MsLobe};
pub use stack::{Stack, MAX_LAYERS};

use crate::bsdf::{Bsdf, BsdfFlags, BsdfSample};
use crate::math::{luminance, Pcg32, Rgb};
use glam::{Vec2, Vec3};
use layer::GRAZING;
use stack::Attenuation;

/// An invalid SpongeCake parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpongeCakeError {
    /// A parameter outside its range (see the parameter table).
    #[error("spongecake: parameter `{param}` = {value} is out of range")]
    Invalid {
        /// The parameter's name.
        param: &'static str,
        /// The offending value (a length for vectors).
        value: f32,
    },
    /// Not 1 to [`MAX_LAYERS`] layers.
    #[error("spongecake: {0} layers given, 1 to 3 are supported")]
    LayerCount(usize),
}

/// How multiple scattering inside the stack is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MultipleScattering {
    /// Single scattering only (loses energy at high albedo).
    None,
    /// The deterministic energy-compensation lobe of [`lobe`] (default).
    #[default]
    Lobe,
    /// Per-order albedos tabulated from the walk, with a reciprocal
    /// product lobe ([`tabulated`]).
    Table,
    /// The ASGGX lobe of Tang et al. 2024 per layer, with the per-layer
    /// `ms_alpha`, `ms_thickness`, `ms_weight` (a fitted appearance lobe; not
    /// energy-checked, see [`lobe`] for its error with default parameters).
    Asggx,
    /// Analytic single scattering + random walk for orders ≥ 2, averaged
    /// over `walks` (≥ 1) walks per `eval`.
    RandomWalk {
        /// Walks per evaluation.
        walks: u32,
    },
}

/// Options of the whole BSDF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Multiple-scattering model.
    pub multiple: MultipleScattering,
    /// Include the delta lobe of unscattered transmission.
    pub unscattered_transmission: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            multiple: MultipleScattering::Lobe,
            unscattered_transmission: true,
        }
    }
}

/// The SpongeCake BSDF: a plain value (no allocation), built per shading point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpongeCake {
    stack: Stack,
    options: Options,
    ms: lobe::MsModel,
    table: tabulated::TabulatedMs,
    /// Per-sample seed of the random walk (0 unless [`SpongeCake::with_seed`]).
    seed: u64,
}

/// Largest `|t_z|` of a fibre axis whose layer's phase samples are folded
/// onto a chosen side (about 11.5° out of the sheet): the SGGX phase of
/// fibres in the plane is mirror-symmetric in it, and that fold fits it.
const FOLD_MAX_TILT: f32 = 0.2;

/// Normalised lobe-selection probabilities for one `wo`.
#[derive(Clone, Copy, Debug)]
struct Lobes {
    ss: [f32; MAX_LAYERS],
    /// Per layer, the probability that a sample of its single-scattering
    /// lobe is folded onto `ωo`'s side (fibre layers; see "Sampling"), or
    /// `None` for the plain SGGX phase sampling (surface layers).
    fold: [Option<f32>; MAX_LAYERS],
    ms: f32,
    /// Reflection-side share of the multiple-scattering cosine proxy.
    ms_reflect: f32,
    delta: f32,
}

/// A stable 64-bit hash of two directions (mixed with the per-sample seed,
/// it seeds the walks of `eval`).
fn hash_dirs(a: Vec3, b: Vec3) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in [a.x, a.y, a.z, b.x, b.y, b.z] {
        h ^= v.to_bits() as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        h ^= h >> 29;
    }
    h
}

impl SpongeCake {
    /// A SpongeCake BSDF from 1..=3 layers (top first; a `Vec`, array or slice).
    pub fn new(layers: impl AsRef<[Layer]>, options: Options) -> Result<Self, SpongeCakeError> {
        let layers = layers.as_ref();
        if layers.is_empty() || layers.len() > MAX_LAYERS {
            return Err(SpongeCakeError::LayerCount(layers.len()));
        }
        if let MultipleScattering::RandomWalk { walks } = options.multiple {
            if walks == 0 {
                return Err(SpongeCakeError::Invalid {
                    param: "walks",
                    value: 0.0,
                });
            }
        }
        Ok(Self {
            stack: Stack::new(layers),
            options,
            ms: if options.multiple == MultipleScattering::Lobe {
                lobe::MsModel::new(layers)
            } else {
                lobe::MsModel::zero()
            },
            table: if options.multiple == MultipleScattering::Table {
                tabulated::TabulatedMs::new(layers)
            } else {
                tabulated::TabulatedMs::zero()
            },
            seed: 0,
        })
    }

    /// The same BSDF whose random walks (walk mode) draw from `seed`, the
    /// per-sample seed an integrator draws from its sampler at a hit
    /// ([`crate::sampler::Sampler::next_seed`]). Other modes ignore it.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The same BSDF with `walks` walks per `eval` if it is in walk mode.
    pub fn with_walks(mut self, walks: u32) -> Self {
        if let MultipleScattering::RandomWalk { .. } = self.options.multiple {
            self.options.multiple = MultipleScattering::RandomWalk {
                walks: walks.max(1),
            };
        }
        self
    }

    /// The layers, top to bottom.
    pub fn layers(&self) -> &[Layer] {
        self.stack.layers()
    }

    /// The options.
    pub fn options(&self) -> Options {
        self.options
    }

    /// The stack (single scattering, attenuation).
    pub fn stack(&self) -> &Stack {
        &self.stack
    }

    /// Unscattered transmittance `τ(ωo)` of the whole stack.
    pub fn transmittance(&self, wo: Vec3) -> f32 {
        self.stack.attenuation(wo).total
    }

    fn lobes(&self, wo: Vec3, ao: &Attenuation) -> Option<Lobes> {
        let mut l = Lobes {
            ss: [0.0; MAX_LAYERS],
            fold: [None; MAX_LAYERS],
            ms: 0.0,
            ms_reflect: self.ms.reflect.clamp(0.05, 0.95),
            delta: 0.0,
        };
        let mut total = 0.0;
        for (k, layer) in self.stack.layers().iter().enumerate() {
            let base = (1.0 - ao.tau[k]) * ao.outside[k];
            l.ss[k] = luminance(layer.albedo) * base;
            if matches!(layer.flakes, layer::Flakes::Fiber { axis, .. } if axis.z.abs() <= FOLD_MAX_TILT)
            {
                l.fold[k] = Some(self.reflect_share(k, wo, ao));
            }
            l.ms += 0.5
                * base
                * match self.options.multiple {
                    MultipleScattering::None => 0.0,
                    MultipleScattering::Lobe | MultipleScattering::Table => 0.0,
                    MultipleScattering::Asggx if layer.ms.thickness > 0.0 => {
                        luminance(layer.ms.albedo)
                    }
                    MultipleScattering::Asggx => 0.0,
                    MultipleScattering::RandomWalk { .. } => luminance(layer.albedo),
                };
            total += l.ss[k];
        }
        if self.options.multiple == MultipleScattering::Lobe {
            l.ms = luminance(self.ms.albedo) * (1.0 - ao.total);
        }
        if self.options.multiple == MultipleScattering::Table {
            (l.ms, l.ms_reflect) = self.table.weight_and_reflect(wo, ao);
        }
        total += l.ms;
        if self.options.unscattered_transmission {
            l.delta = ao.total;
            total += l.delta;
        }
        if !(total > 0.0 && total.is_finite()) {
            return None;
        }
        let inv = 1.0 / total;
        l.ss.iter_mut().for_each(|c| *c *= inv);
        l.ms *= inv;
        l.delta *= inv;
        Some(l)
    }

    /// `f|μi|` of the continuous lobes, given the attenuations.
    fn eval_inner(&self, wo: Vec3, wi: Vec3, ao: &Attenuation) -> Rgb {
        let ai = self.stack.attenuation(wi);
        let mut f = self.stack.single_scatter_cos(wo, wi, ao, &ai);
        match self.options.multiple {
            MultipleScattering::None => {}
            MultipleScattering::Lobe => f += self.ms.eval_cos(wo, wi, ao.total, ai.total),
            MultipleScattering::Table => f += self.table.eval_cos(wo, wi, ao, &ai),
            MultipleScattering::Asggx => f += self.stack.ms_lobe_cos(wo, wi, ao, &ai),
            MultipleScattering::RandomWalk { walks } => {
                let mut rng = Pcg32::new(hash_dirs(wo, wi) ^ self.seed, 0x5b0c);
                let mut ms = Rgb::ZERO;
                for _ in 0..walks {
                    ms += walk::eval_walk(self.stack.layers(), wo, wi, true, &mut rng);
                }
                f += ms / walks as f32;
            }
        }
        f
    }

    /// The estimated reflection share `s_R` of layer `k`'s single
    /// scattering seen from `ωo` (see "Sampling"), from the attenuation `ao`
    /// along `ωo`: `g_R = E(2T_k y) Π_{same side} τ_j`, `g_T = τ_k Π_{other
    /// side} τ_j`, `s_R = g_R / (g_R + g_T)` clamped to `[0.1, 0.9]`.
    fn reflect_share(&self, k: usize, wo: Vec3, ao: &Attenuation) -> f32 {
        let layers = self.stack.layers();
        let t = layers[k].thickness;
        // y = σ_k(ωo)/|μo| from τ_k = exp(−T y) (T > 0); T = 0 has no scattering.
        if t <= 0.0 {
            return 0.5;
        }
        let ty = -ao.tau[k].max(1e-30).ln();
        let same = ao.outside[k];
        // The layers on the far side of k from ωo's face: below it if ωo
        // points up (the top is layer 0), above it otherwise.
        let other: f32 = if wo.z > 0.0 {
            ao.tau[k + 1..layers.len()].iter().product()
        } else {
            ao.tau[..k].iter().product()
        };
        let g_r = layer::expm1_ratio(2.0 * ty) * same;
        let g_t = ao.tau[k] * other;
        let s = g_r / (g_r + g_t);
        if s.is_finite() {
            s.clamp(0.1, 0.9)
        } else {
            0.5
        }
    }

    fn pdf_inner(&self, wo: Vec3, wi: Vec3, lobes: &Lobes) -> f32 {
        let mut p = 0.0;
        for (k, layer) in self.stack.layers().iter().enumerate() {
            if lobes.ss[k] > 0.0 {
                p += lobes.ss[k]
                    * match lobes.fold[k] {
                        None => layer.sggx.phase(wo, wi),
                        Some(s_r) => {
                            let side = if wi.z * wo.z > 0.0 { s_r } else { 1.0 - s_r };
                            let mirror = Vec3::new(wi.x, wi.y, -wi.z);
                            side * (layer.sggx.phase(wo, wi) + layer.sggx.phase(wo, mirror))
                        }
                    };
            }
        }
        if lobes.ms > 0.0 {
            p += lobes.ms * tabulated::TabulatedMs::cosine_pdf(lobes.ms_reflect, wo, wi);
        }
        p
    }
}

impl Bsdf for SpongeCake {
    fn flags(&self) -> BsdfFlags {
        let f = BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::GLOSSY_TRANSMISSION);
        if self.options.unscattered_transmission {
            f.union(BsdfFlags::DELTA_TRANSMISSION)
        } else {
            f
        }
    }

    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING {
            return Rgb::ZERO;
        }
        let ao = self.stack.attenuation(wo);
        self.eval_inner(wo, wi, &ao)
    }

    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING {
            return 0.0;
        }
        let ao = self.stack.attenuation(wo);
        self.lobes(wo, &ao)
            .map_or(0.0, |l| self.pdf_inner(wo, wi, &l))
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z.abs() < GRAZING {
            return None;
        }
        let ao = self.stack.attenuation(wo);
        let lobes = self.lobes(wo, &ao)?;
        self.sample_lobes(wo, u_lobe, u, &ao, &lobes)
    }
}

impl SpongeCake {
    /// [`Bsdf::sample`] given the attenuation along `wo` and the lobes.
    fn sample_lobes(
        &self,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        ao: &Attenuation,
        lobes: &Lobes,
    ) -> Option<BsdfSample> {
        // Pick a lobe
        let mut acc = 0.0;
        let mut chosen = None;
        for (k, layer) in self.stack.layers().iter().enumerate() {
            let start = acc;
            acc += lobes.ss[k];
            if u_lobe < acc {
                let wi = layer.sggx.sample_phase(wo, u);
                chosen = Some(match lobes.fold[k] {
                    None => wi,
                    Some(s_r) => {
                        // The rest of u_lobe within this layer's interval picks the side.
                        let v = (u_lobe - start) / lobes.ss[k];
                        let up = (v < s_r) == (wo.z > 0.0);
                        Vec3::new(wi.x, wi.y, if up { wi.z.abs() } else { -wi.z.abs() })
                    }
                });
                break;
            }
        }
        let wi = match chosen {
            Some(wi) => wi,
            None if u_lobe < acc + lobes.ms || lobes.delta <= 0.0 => {
                if lobes.ms <= 0.0 {
                    return None;
                }
                tabulated::TabulatedMs::sample_cosine(lobes.ms_reflect, wo, u)
            }
            None => {
                return Some(BsdfSample {
                    wi: -wo,
                    weight: Rgb::splat(ao.total / lobes.delta),
                    pdf: 0.0,
                    lobe: BsdfFlags::DELTA_TRANSMISSION,
                    eta: 1.0,
                });
            }
        };
        if wi.z.abs() < GRAZING || !wi.is_finite() {
            return None;
        }
        let pdf = self.pdf_inner(wo, wi, lobes);
        if pdf.is_nan() || pdf <= 0.0 {
            return None;
        }
        let f = self.eval_inner(wo, wi, ao);
        Some(BsdfSample {
            wi,
            weight: f / pdf,
            pdf,
            lobe: if wi.z * wo.z > 0.0 {
                BsdfFlags::GLOSSY_REFLECTION
            } else {
                BsdfFlags::GLOSSY_TRANSMISSION
            },
            eta: 1.0,
        })
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests;
