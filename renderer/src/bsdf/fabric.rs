//! # Woven fabric (`<bsdf type="fabric">`)
//!
//! The FabricGen material: at every shading point the procedural woven model
//! ([`fabric::woven::WovenModel`]) is queried at the hit's UV, and the yarns it
//! finds there are shaded with the layered SpongeCake microflake BSDF
//! ([`crate::bsdf::SpongeCake`]):
//!
//! - the **slab lies along the mesh shading normal** (local `z`); the yarn
//!   normal is never the slab normal (`docs/spongecake.md` §1, pitfall 1);
//! - each present yarn layer becomes a **fibre-like** SGGX layer whose flakes
//!   follow the yarn's **fibre tangent** (which carries the yarn curvature,
//!   the fibre twist ψ, the ply helix and the height-field scaling `s_h`, all
//!   computed by the model in the shading frame `x̂ = ∂P/∂U`, `z = N`);
//! - the stack is, top to bottom, `[flyaway] [front yarn] [back yarn]`
//!   (`docs/woven-model.md` §6 step 7); a **gap** in the face drops the front
//!   layer, so the back yarn shows through; a **hole** (no yarn at all) is a
//!   zero-thickness layer: pure delta transmission with weight 1;
//! - the flyaway layer (§7) is a fibre layer of thickness
//!   `flyaway_thickness·m` (`m` the model's coverage mask) along the flyaway
//!   orientation, on top.
//!
//! The optical parameters (α, T, albedo) are per yarn system; every yarn
//! parameter `x` below may be given as `x` (both systems) and overridden as
//! `warp_x` / `weft_x`. The height enters through the height-field scaling of
//! the model (which tilts tangent and normal consistently, spec §3.2); the
//! **yarn normal** enters only through the optional diffuse lobe of the fabric
//! papers, in its reciprocal form (spongecake.md §6,
//! [`crate::bsdf::fabric::YarnDiffuse`]), with the face yarn's normal seen from
//! above and the back yarn's from below; holes have no diffuse lobe.
//!
//! On a mesh the model's cells follow the surface ([`uv_frame`]): the
//! fibre, flyaway and normal vectors are mapped through the UV-to-surface
//! Jacobian, so cells that are not square on the surface (`repeat_u ≠
//! repeat_v` on a square patch, stretched or sheared UVs) keep their yarns
//! along the UV lines and their slopes true to the cell's size, and a
//! mirrored UV island (the glTF tangent's `w = −1`) shows the mirror image
//! of the weave, twist included, consistently with its mirrored pattern.
//!
//! Do not wrap `fabric` in `twosided`: the slab transmits, and its back side
//! is the back layer of the weave; both sides are handled by SpongeCake.
//!
//! ## Parameters
//!
//! | name | type | default | meaning |
//! |---|---|---|---|
//! | `draft` | string | `plain` | weave as text (`plain`, `twill 2/2 Z`, `satin 8/3`, `basket 2`, ...) or a `.wif` file, relative to the scene |
//! | `preset` | string | none | yarn preset: `cotton` (W 0.9, ψ −30°), `three-ply` (3 touching plies, helix −25°, ψ −30°), or an Irawan fabric (`cotton-denim`, `silk-charmeuse`, `cotton-twill`, `wool-gabardine`, `polyester-lining`, `silk-shantung`, which also give the draft when `draft` is absent; approximations, see below) |
//! | `repeat_u`, `repeat_v` | integer ≥ 1 | 1 | draft repeats across UV [0, 1] (seamless tiling) |
//! | `to_uv` | transform | identity | scale/translate applied to UV before the query (no rotation or shear) |
//! | `albedo` | rgb, texture or `"yarn"` | 0.8 | single-scattering albedo `k_s` of the flakes; `"yarn"` takes the draft's per-thread colours (WIF `[COLOR TABLE]`) |
//! | `albedo_exponent` | float ∈ (0, 1] | 1 | `k_s = albedo^p` (a user's tone curve; the FabricGen paper defers its map fusion to its supplementary material and states no exponent) |
//! | `albedo_mode` | string | `single` | `single`: `albedo` is `k_s`; `reflectance`: `albedo` is the colour the cloth should reflect, mapped to `k_s` by the material's measured reflectance curve, hue kept, the optical thickness raised (with a warning) where the colour is brighter than the weave reflects ([`reflectance`]; not with `albedo_exponent`) |
//! | `alpha` | float ∈ (0, 1] | 0.3 | SGGX fibre roughness α of the yarn flakes |
//! | `thickness` | float ≥ 0 | 2 | optical thickness T of one yarn layer |
//! | `width` | float | 0.9 | yarn width relative to `spacing` |
//! | `spacing` | float | 1 | yarn pitch |
//! | `u_max` | float (degrees) | 22 | maximum inclination of the yarn spine |
//! | `psi` | float (degrees) | preset or 0 | fibre twist ψ |
//! | `plies` | integer 1..=8 | preset or 1 | plies per yarn (1 = cylinder, more = curved helix) |
//! | `helix_angle` | float (degrees) | preset or 0 | ply helix angle θ_p (sign = twist direction) |
//! | `ply_radius` | float | touching plies | ply radius in cells |
//! | `ply_phase` | float (degrees) | 0 | initial phase of ply 0 |
//! | `height_scale` | float > 0 | 1 | height-field scaling `s_h` |
//! | `sliding` | float ∈ [0, 1) | 0 | yarn sliding strength `k_sliding` |
//! | `sliding_wavelength` | float > 0 | 8 | sliding noise wavelength, cells |
//! | `warp_u_max_list` | string: degrees in [0, 90) | none | `u_max` of each warp end of the draft repeat in order, repeating (its length must divide the ends); a listed end takes its entry instead of `u_max`: a stripe of ends with more take-up (crimp), as seersucker's slack stripe ([`fabric::woven::params`], "Per-yarn take-up") |
//! | `weft_u_max_list` | string: degrees in [0, 90) | none | the same for the weft picks |
//! | `flyaway_density` | float ∈ [0, 1] | 0 | kept fraction of flyaway level lines (0 = none) |
//! | `flyaway_length` | float > 0 | 4 | flyaway length scale, cells |
//! | `flyaway_width` | float > 0 | 0.03 | flyaway fibre width, cells |
//! | `flyaway_theta_max` | float (degrees) | 30 | maximum elevation of a flyaway fibre |
//! | `flyaway_alpha` | float ∈ (0, 1] | 0.2 | roughness of the flyaway flakes |
//! | `flyaway_thickness` | float ≥ 0 | 1 | optical thickness `T_f` at full coverage |
//! | `flyaway_albedo` | rgb | the yarn's | flyaway albedo (default: the albedo of the yarn beneath) |
//! | `diffuse_reflectance` | rgb ∈ [0, 1] | 0 | `k_dR` of the yarn diffuse lobe (0 with `diffuse_transmittance` 0: no lobe): the fraction of the energy the flakes absorb that it reflects, coloured by the yarn's albedo `k_s` |
//! | `diffuse_transmittance` | rgb ∈ [0, 1], `k_dR + k_dT ≤ 1` | 0 | `k_dT`, the fraction it transmits, times `k_s` |
//! | `normal_weight` | float ∈ [0, 1] | 0.5 | `w_n`: how much the yarn normal shapes the diffuse lobe |
//! | `multiple` | string | `lobe` | multiple scattering: `lobe`, `walk`, `none` (`asggx` is refused: its per-layer `ms_*` parameters cannot be set on yarn layers) |
//! | `walks` | integer ≥ 1 | 1 | random walks per eval (`multiple = walk`) |
//! | `unscattered_transmission` | boolean | true | delta lobe of light passing unscattered |
//! | `seed` | integer ≥ 0 | 0 | seed of the sliding and flyaway noise |
//! | `orthogonalize_ply` | boolean | false | project the helix tilt out of the ply normal |
//!
//! The Irawan presets are approximations of Irawan & Marschner's fabrics
//! ([`fabric::woven::presets`]), read into the draft model as follows:
//!
//! - **Yarn parameters.** Each system takes its first yarn's ψ, u_max and
//!   width (`min(w, 1)` cells); within each of the six presets all yarns of a
//!   system share these, so nothing else is lost. Irawan's spine curvature κ
//!   (silk-charmeuse's warp 2, polyester-lining −0.7, silk-shantung −0.5 and
//!   −0.3) is ignored.
//! - **Wide yarns.** The tile is read cell by cell, one warp end per column
//!   and one pick per row. Where Irawan's yarns are wider than one cell
//!   (`cotton-twill`: weft 2 cells; `wool-gabardine`: warp 2, weft 3;
//!   `silk-shantung`: warp 2, weft 4) each becomes that many one-cell yarns
//!   side by side, not one wide yarn: the face pattern is right, the yarn
//!   scale across is not. `cotton-denim`, `silk-charmeuse` and
//!   `polyester-lining` have one-cell yarns, and their face agrees with
//!   Irawan's own lookup (`irawan_lookup_matches_draft_floats`).
//! - **The back.** Irawan models the face only; the back layer here is the
//!   complement draft. The rows of the `cotton-denim` and `silk-charmeuse`
//!   tiles are half-picks, so every other row holds no weft: those picks
//!   never interlace and lie straight (`u ≡ 0`) across the back, where real
//!   denim or charmeuse shows curved weft floats. Seen from below these two
//!   presets are therefore not Irawan's cloth.
//!
//! Neighbouring yarns do not mask each other: the cover (gaps, holes) is the
//! same from every direction, so a hole passes light (the delta
//! transmission, shadow rays included) at every angle, where real cloth
//! closes. Measured by marching slanted rays through the height-field volume
//! of the model's own yarns (`fabric/src/woven/masking_tests.rs`), the open
//! fraction of a plain-weave gauze of width 0.5 is 0.25 at normal incidence
//! (the model's, at every angle), 0.24 at 30°, 0.20 at 45°, 0.035 at 60° and
//! 0 at 75°; at width 0.8 it is 0.04, 0.038, 0.016, 0 and 0. So the model
//! is right to about 45°, and beyond 60° it lets through light that the
//! cloth would stop: the transmission and shadows of open weaves seen or lit
//! at grazing angles are too bright, by up to the hole fraction.
//!
//! `warp_`/`weft_` prefixes apply to `albedo` (rgb or texture), `alpha`,
//! `thickness`, `width`, `spacing`, `u_max`, `psi`, `plies`, `helix_angle`,
//! `ply_radius`, `ply_phase`, `height_scale`, `sliding`, `sliding_wavelength`.
//!
//! The yarn parameters (`width` to `seed`, `flyaway_density` to
//! `flyaway_theta_max`, and also `ply_phase` and `orthogonalize_ply`) are
//! the woven model's parameter set, defined once in
//! [`fabric::woven::param_set`] (names, types, ranges, per-system
//! overrides) and shared with `fabricgen maps`.
//!
//! ## The BSDF built per hit: SpongeCake plus the yarn diffuse lobe
//!
//! [`FabricBsdf`] is what `<bsdf type="fabric">` builds at a shading point: the
//! SpongeCake stack of the yarns there ([`SpongeCake`]) plus, when the
//! material has a non-zero `diffuse_reflectance` or `diffuse_transmittance`,
//! the diffuse lobe of the fabric papers in its **reciprocal** form
//! (`docs/spongecake.md` §6):
//!
//! `f_d|μi| = (k_d/π)·(1 − A)·(1 − τ(ωo))(1 − τ(ωi))·[(1 − w_n) + w_n·h(ωo)·h(ωi)]·|μi|`,
//! `h(ω) = min(1, sqrt(Q(ω)))`, `Q(ω) = max(0, sgn(μ)·ω·n_vis(ω)) / |μ|`,
//!
//! with `k_d = k_dR·k_s` for reflection and `k_dT·k_s` for transmission
//! (`k_s` the flakes' albedo of the yarn seen from above, from the albedo map,
//! yarn colours and `albedo_mode` as the flakes take it: the albedo map
//! colours both lobes, as FabricGen's fusion rendering takes its colour from
//! the generated albedo map, paper §3; `k_s ≤ 1`, so the lobe never exceeds
//! `k_d`), `w_n` the
//! normal weight and `n_vis(ω)` the normal of the yarn seen from ω's side (the
//! face yarn from above, else the back yarn; the back yarn from below, else
//! the face yarn). This is where the **yarn normal** enters the shading; the
//! slab itself stays along the mesh normal. Where there is no yarn (a hole)
//! the lobe is absent.
//!
//! **Energy.** The lobe takes only the energy SpongeCake leaves: `τ(ω)` is the
//! stack's unscattered transmittance and `A` (per channel) the largest flake
//! albedo of its layers. Light that meets a flake at all (`1 − τ(ωo)`) keeps
//! at most `A` of its energy at that first scattering, so SpongeCake's
//! albedo is at most `τ(ωo) + A(1 − τ(ωo))` and at least `(1 − A)(1 − τ(ωo))`
//! is absorbed; the diffuse lobe returns a fraction `k_d` of that share. As
//! `(1 − τ)·h ≤ 1`, its albedo is at most `(k_dR + k_dT)(1 − A)(1 − τ(ωo))`
//! (the loader asks `k_dR + k_dT ≤ 1`), so SpongeCake plus the lobe never
//! exceeds 1 where SpongeCake alone does not, at every incidence down to
//! grazing (`h` is bounded where the original `Q` grows as `1/|μ|`). The
//! product form is reciprocal. With the yarn normal along `z`, `h = 1` and
//! the lobe is Lambertian.
//!
//! Sampling: the diffuse lobe is chosen with probability
//! `P_d = lum(k_dR + k_dT) / (lum(k_dR + k_dT) + 1)`, then the reflection side
//! with probability `lum(k_dR)/lum(k_dR + k_dT)` and a cosine direction on it;
//! otherwise, with probability `q(ωo) = ½·(1 − τ(ωo))`, a cosine direction
//! on `ωo`'s side, and else SpongeCake samples. `pdf` is the exact mixture
//! density, and the weight of a continuous sample is the whole
//! `(f_s + f_d)|μi| / pdf` (one-sample MIS of the three strategies).
//!
//! The cosine share is there because SpongeCake's layer lobes sample the
//! flakes' phase function, which sends fibre flakes' light to both sides
//! alike, while a yarn stack sends little to the far side: light scattered
//! toward it must still cross the layers below. On the 3-ply close-up's
//! yarns (optical thickness 3 per layer) SpongeCake's sampling puts 41 % of
//! the samples on the far side, which carry 13 % of the scattered energy;
//! with the cosine share 20 % go there, and the close-up's relMSE per
//! sample falls by a third (`benches/cloth_time_to_error.rs`). The share
//! goes to 0 with the stack's unscattered transmittance `τ(ωo)` (1 in a
//! hole, where nothing scatters).
//!
//! Reference: Jin et al., "Woven Fabric Capture from a Single Photo",
//! SIGGRAPH Asia 2022, and Tang et al. 2024 (their public code; the
//! non-reciprocal original depends on the light direction only).
//!
//! ## References
//! - Tang et al., "FabricGen: Microstructure-Aware Woven Fabric Generation",
//!   CVPR 2026, §4.1-4.3 (curved helix eqs. 1-5, sliding eqs. 6-7, flyaways,
//!   per-point SpongeCake layers).
//! - Wang, Jin, Hašan, Yan, "SpongeCake", ACM TOG 42(1), 2023.
//! - `docs/woven-model.md` §6-§7 and `docs/spongecake.md` §1, §7, §9.
//!
//! ## XML
//! ```xml
//! <bsdf type="fabric">
//!     <string name="draft" value="twill 2/2 Z"/>
//!     <string name="preset" value="cotton"/>
//!     <integer name="repeat_u" value="60"/>
//!     <integer name="repeat_v" value="60"/>
//!     <rgb name="warp_albedo" value="0.1, 0.15, 0.4"/>
//!     <rgb name="weft_albedo" value="0.8, 0.8, 0.75"/>
//!     <float name="alpha" value="0.3"/>
//!     <float name="thickness" value="2"/>
//!     <float name="flyaway_density" value="0.2"/>
//! </bsdf>
//! ```
//!
//! A seersucker stripe: ends 8 to 15 of a 16-end plain-weave repeat (the
//! draft `fabricgen generate "seersucker"` writes) woven with more take-up;
//! the list repeats over the draft's ends, so its length must divide 16:
//! ```xml
//! <bsdf type="fabric">
//!     <string name="draft" value="draft.wif"/>
//!     <string name="warp_u_max_list" value="22 22 22 22 22 22 22 22 40 40 40 40 40 40 40 40"/>
//! </bsdf>
//! ```

mod load;
#[cfg(test)]
mod material_tests;
pub mod reflectance;
pub mod uv_frame;

pub use reflectance::ReflectanceMap;
pub use uv_frame::UvFrame;

use super::spongecake::{Layer, Options, SpongeCake, SpongeCakeError, MAX_LAYERS};
use super::{AnyBsdf, Bsdf, BsdfFlags, BsdfPlugin, BsdfSample, Diffuse};
use crate::geometry::SurfaceInteraction;
use crate::math::{luminance, Rgb};
use crate::texture::Texture;
use fabric::woven::{LayerSample, System, WovenModel, YarnSample};
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// Optics of one yarn system.
#[derive(Clone, Debug)]
pub struct SystemOptics {
    /// Albedo `k_s` before the exponent (a constant or a texture over UV).
    pub albedo: Texture,
    /// SGGX fibre roughness α ∈ (0, 1].
    pub alpha: f32,
    /// Optical thickness T of the layer.
    pub thickness: f32,
}

/// Optics of the flyaway layer.
#[derive(Clone, Copy, Debug)]
pub struct FlyawayOptics {
    /// Roughness α_f.
    pub alpha: f32,
    /// Thickness `T_f` at full coverage.
    pub thickness: f32,
    /// Albedo; `None` = the albedo of the yarn beneath.
    pub albedo: Option<Rgb>,
}

/// Parameters of the yarn diffuse lobe ([`YarnDiffuse`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffuseOptics {
    /// `k_dR`.
    pub reflectance: Rgb,
    /// `k_dT`.
    pub transmittance: Rgb,
    /// Normal weight `w_n`.
    pub normal_weight: f32,
}

/// The empty layer that fills unused slots and stands for a hole (zero
/// thickness: only the delta transmission remains). Built once, not per hit.
static HOLE: std::sync::LazyLock<Layer> = std::sync::LazyLock::new(|| {
    Layer::fiber(Vec3::X, 1.0, 0.0, Rgb::ZERO).expect("a zero-thickness layer is valid")
});

/// The scene-lifetime woven material (the procedural model plus optics).
#[derive(Clone, Debug)]
pub struct FabricMaterial {
    /// The procedural yarn model (tiling included).
    pub model: WovenModel,
    /// UV scale and offset applied before the query: `uv' = scale·uv + offset`.
    pub uv_scale: Vec2,
    /// UV offset.
    pub uv_offset: Vec2,
    /// Warp, weft.
    pub optics: [SystemOptics; 2],
    /// Per-thread colours (warp, weft) replacing the albedo, linear RGB.
    pub yarn_colors: Option<[Vec<Rgb>; 2]>,
    /// `k_s = albedo^p`.
    pub albedo_exponent: f32,
    /// Flyaway layer optics.
    pub flyaway: FlyawayOptics,
    /// SpongeCake options (multiple scattering, delta lobe).
    pub options: Options,
    /// The yarn diffuse lobe, if `diffuse_reflectance` or `diffuse_transmittance` is non-zero.
    pub diffuse: Option<DiffuseOptics>,
    /// `albedo_mode="reflectance"`: the albedo is the cloth's reflectance,
    /// mapped to `k_s` through the measured curve ([`reflectance`]).
    pub reflectance: Option<ReflectanceMap>,
}

impl FabricMaterial {
    /// The albedo `k_s` of the yarn `y` at `uv` (the surface's own UV, for textures).
    #[inline]
    fn albedo(&self, y: &LayerSample, uv: Vec2) -> Rgb {
        let sys = match y.yarn.system {
            System::Warp => 0,
            System::Weft => 1,
        };
        let a = match &self.yarn_colors {
            Some(c) => {
                let list = &c[sys];
                list[y.yarn.index as usize % list.len()]
            }
            None => self.optics[sys].albedo.eval(uv),
        };
        let a = a.clamp(Rgb::ZERO, Rgb::ONE);
        let a = match &self.reflectance {
            Some(m) => m.apply(a),
            None => a,
        };
        if self.albedo_exponent == 1.0 {
            a
        } else {
            a.powf(self.albedo_exponent)
        }
    }

    /// The layers at `uv`, top first, in an array (no allocation), and their count.
    pub fn layers(&self, uv: Vec2) -> Result<([Layer; MAX_LAYERS], usize), SpongeCakeError> {
        self.stack(uv, &UvFrame::IDENTITY).map(|(l, n, _)| (l, n))
    }

    /// The model's frame at a surface point ([`uv_frame`]): the UV
    /// derivatives in the shading frame, the cells per unit UV and the
    /// surface's UV handedness.
    pub fn uv_frame(&self, si: &SurfaceInteraction) -> UvFrame {
        let (e, p) = self.model.repeat();
        let (ru, rv) = self.model.repeats();
        let cells = self.uv_scale * Vec2::new((ru * e) as f32, (rv * p) as f32);
        UvFrame::new(
            si.sh_frame.s,
            si.sh_frame.t,
            si.dp_du,
            si.dp_dv,
            cells,
            si.uv_handedness(),
        )
    }

    /// The layers, their count and the model's sample at `uv`.
    #[inline]
    fn stack(
        &self,
        uv: Vec2,
        frame: &UvFrame,
    ) -> Result<([Layer; MAX_LAYERS], usize, YarnSample), SpongeCakeError> {
        self.stack_with(uv, frame, |y| self.albedo(y, uv))
    }

    /// [`Self::stack`] with the flakes' albedo taken from `albedo` (the
    /// yarn's, or zero where only the extinction matters).
    #[inline(always)]
    fn stack_with(
        &self,
        uv: Vec2,
        frame: &UvFrame,
        albedo: impl Fn(&LayerSample) -> Rgb,
    ) -> Result<([Layer; MAX_LAYERS], usize, YarnSample), SpongeCakeError> {
        self.stack_of(self.query(uv), frame, albedo)
    }

    /// The woven model's sample at the surface's `uv` (after `to_uv`).
    #[inline]
    pub fn query(&self, uv: Vec2) -> YarnSample {
        self.model.query(uv * self.uv_scale + self.uv_offset)
    }

    /// The layers and their count for the model's sample `q`.
    #[inline(always)]
    fn stack_of(
        &self,
        q: YarnSample,
        frame: &UvFrame,
        albedo: impl Fn(&LayerSample) -> Rgb,
    ) -> Result<([Layer; MAX_LAYERS], usize, YarnSample), SpongeCakeError> {
        let mut out = [*HOLE; MAX_LAYERS];
        let mut n = 0;
        if let Some(f) = q.flyaway {
            let a = match (self.flyaway.albedo, q.visible()) {
                (Some(a), _) => a,
                (None, Some(y)) => albedo(y),
                (None, None) => Rgb::splat(0.8),
            };
            let t = self.flyaway.thickness * f.mask;
            if t > 0.0 {
                out[n] = Layer::fiber(frame.tangent(f.tangent), self.flyaway.alpha, t, a)?;
                n += 1;
            }
        }
        for y in [q.front, q.back].iter().flatten() {
            let o = match y.yarn.system {
                System::Warp => &self.optics[0],
                System::Weft => &self.optics[1],
            };
            out[n] = Layer::fiber(frame.tangent(y.tangent), o.alpha, o.thickness, albedo(y))?;
            n += 1;
        }
        // a hole: one empty layer, so the BSDF is the delta transmission alone
        Ok((out, n.max(1), q))
    }

    /// The null transmission `T(ωo)` of the BSDF at `si`
    /// ([`crate::bsdf::null_transmission`]) for a world `wo`, without
    /// building the BSDF: the product of the layers' unscattered
    /// transmittances `exp(−T_k σ_k(ωo)/|μo|)` where the delta lobe is on
    /// (always in a hole), 0 at grazing incidence. Equal, bit for bit, to
    /// `at(si).null_transmission(wo_local)` (the albedo does not enter).
    pub fn null_transmission(&self, si: &SurfaceInteraction, wo: Vec3) -> Rgb {
        let wo = si.sh_frame.to_local(wo);
        let Ok((layers, n, _)) = self.stack_with(si.uv, &self.uv_frame(si), |_| Rgb::ZERO) else {
            return Rgb::ZERO;
        };
        let hole = layers[0].thickness() == 0.0 && n == 1;
        if !(self.options.unscattered_transmission || hole)
            || wo.z.abs() < super::spongecake::layer::GRAZING
        {
            return Rgb::ZERO;
        }
        Rgb::splat(layers[..n].iter().map(|l| l.transmittance(wo)).product())
    }

    /// The BSDF at `uv` on square right-handed cells, in the local shading
    /// frame (`x̂ = ∂P/∂U`, `z` = the mesh shading normal): SpongeCake, plus
    /// the yarn diffuse lobe where a yarn is present and the material has one.
    pub fn bsdf(&self, uv: Vec2) -> Result<FabricBsdf, SpongeCakeError> {
        self.bsdf_in(uv, &UvFrame::IDENTITY)
    }

    /// The BSDF at `uv` with the model's vectors mapped by `frame`
    /// ([`uv_frame`]: stretched, sheared or mirrored cells).
    pub fn bsdf_in(&self, uv: Vec2, frame: &UvFrame) -> Result<FabricBsdf, SpongeCakeError> {
        self.bsdf_of(self.query(uv), uv, frame)
    }

    /// The BSDF for the model's sample `q` ([`Self::query`] at `uv`): what
    /// [`Self::bsdf_in`] builds, for callers that reuse one query with
    /// several optics on the same model.
    pub fn bsdf_of(
        &self,
        q: YarnSample,
        uv: Vec2,
        frame: &UvFrame,
    ) -> Result<FabricBsdf, SpongeCakeError> {
        let (layers, n, q) = self.stack_of(q, frame, |y| self.albedo(y, uv))?;
        let mut options = self.options;
        if layers[0].thickness() == 0.0 && n == 1 {
            // a hole passes light whatever the option says
            options.unscattered_transmission = true;
        }
        let cake = SpongeCake::new(&layers[..n], options)?;
        let diffuse = match self.diffuse {
            Some(d) => match (q.front, q.back) {
                (None, None) => None,
                (f, b) => {
                    let top = f.or(b).map_or(Vec3::Z, |y| frame.normal(y.normal));
                    let bottom = b.or(f).map_or(Vec3::Z, |y| frame.normal(y.normal));
                    // coloured by the albedo of the yarn seen from above
                    let colour = f.or(b).map_or(Rgb::ONE, |y| self.albedo(&y, uv));
                    Some(YarnDiffuse {
                        reflectance: d.reflectance * colour,
                        transmittance: d.transmittance * colour,
                        normal_weight: d.normal_weight,
                        n_top: top,
                        n_bottom: bottom,
                    })
                }
            },
            None => None,
        };
        Ok(FabricBsdf { cake, diffuse })
    }
}

impl BsdfPlugin for FabricMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        self.at_seeded(si, 0)
    }

    fn stochastic(&self) -> bool {
        matches!(
            self.options.multiple,
            crate::bsdf::spongecake::MultipleScattering::RandomWalk { .. }
        )
    }

    #[inline]
    fn at_seeded(&self, si: &SurfaceInteraction, seed: u64) -> AnyBsdf {
        match self.bsdf_in(si.uv, &self.uv_frame(si)) {
            Ok(mut b) => {
                b.cake = b.cake.with_seed(seed);
                AnyBsdf::Fabric(b)
            }
            // Parameters are validated at load time; unreachable in practice.
            Err(_) => AnyBsdf::Diffuse(Diffuse {
                reflectance: Rgb::ZERO,
            }),
        }
    }

    fn lobes(&self) -> BsdfFlags {
        let mut f = BsdfFlags::GLOSSY_REFLECTION
            .union(BsdfFlags::GLOSSY_TRANSMISSION)
            .union(BsdfFlags::DELTA_TRANSMISSION);
        if self.diffuse.is_some() {
            f = f
                .union(BsdfFlags::DIFFUSE_REFLECTION)
                .union(BsdfFlags::DIFFUSE_TRANSMISSION);
        }
        f
    }
}

/// The reciprocal yarn diffuse lobe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YarnDiffuse {
    /// `k_dR`, reflection.
    pub reflectance: Rgb,
    /// `k_dT`, transmission.
    pub transmittance: Rgb,
    /// Normal weight `w_n ∈ [0, 1]`.
    pub normal_weight: f32,
    /// Yarn normal seen from above (`z > 0`).
    pub n_top: Vec3,
    /// Yarn normal seen from below.
    pub n_bottom: Vec3,
}

impl YarnDiffuse {
    /// `h(ω) = min(1, sqrt(Q(ω)))`: 0 where the visible yarn faces away,
    /// 1 where it faces `ω` at least as much as the mesh normal does.
    #[inline]
    fn h(&self, w: Vec3) -> f32 {
        let (n, s) = if w.z > 0.0 {
            (self.n_top, 1.0)
        } else {
            (self.n_bottom, -1.0)
        };
        let c = (s * w.dot(n)).max(0.0);
        let mu = w.z.abs();
        if c >= mu {
            1.0
        } else {
            (c / mu).sqrt()
        }
    }

    /// `f_d·|μi|` given `left(ω) = sqrt(1 − A)·(1 − τ(ω))` for `ωo` and `ωi`
    /// ([`FabricBsdf::left`]; the module docs derive the energy bound).
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3, left_o: Rgb, left_i: Rgb) -> Rgb {
        let k = if wo.z * wi.z > 0.0 {
            self.reflectance
        } else {
            self.transmittance
        };
        let w = self.normal_weight;
        let shape = (1.0 - w) + w * self.h(wo) * self.h(wi);
        k * left_o * left_i * (FRAC_1_PI * shape * wi.z.abs())
    }

    /// Probability of sampling the reflection side.
    #[inline]
    fn reflect_prob(&self) -> f32 {
        let (r, t) = (luminance(self.reflectance), luminance(self.transmittance));
        if r + t > 0.0 {
            r / (r + t)
        } else {
            0.5
        }
    }

    /// Density of [`Self::sample_dir`].
    #[inline]
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        let pr = self.reflect_prob();
        let side = if wo.z * wi.z > 0.0 { pr } else { 1.0 - pr };
        side * wi.z.abs() * FRAC_1_PI
    }

    /// A cosine direction on the side chosen by `u_side`.
    #[inline]
    pub fn sample_dir(&self, wo: Vec3, u_side: f32, u: Vec2) -> Vec3 {
        let r = u.x.sqrt();
        let phi = std::f32::consts::TAU * u.y;
        let z = (1.0 - u.x).max(0.0).sqrt();
        let up = wo.z > 0.0;
        let reflect = u_side < self.reflect_prob();
        let z = if up == reflect { z } else { -z };
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    /// Total albedo weight used for lobe selection.
    #[inline]
    fn weight(&self) -> f32 {
        luminance(self.reflectance + self.transmittance)
    }
}

/// SpongeCake plus an optional yarn diffuse lobe (a plain value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FabricBsdf {
    /// The microflake stack.
    pub cake: SpongeCake,
    /// The diffuse lobe, if the material has one and there is a yarn.
    pub diffuse: Option<YarnDiffuse>,
}

impl FabricBsdf {
    /// `sqrt(1 − A)·(1 − τ(ω))` (`A` the largest flake albedo per channel, `τ`
    /// the unscattered transmittance): the diffuse lobe is the product of
    /// this factor for `ωo` and `ωi`, so its albedo is at most `k_d(1 − A)(1 −
    /// τ(ωo))`, within what SpongeCake absorbs (module docs).
    #[inline]
    pub fn left(&self, w: Vec3) -> Rgb {
        let a = self
            .cake
            .layers()
            .iter()
            .fold(Rgb::ZERO, |m, l| m.max(l.albedo));
        let keep = Rgb::ONE - a.min(Rgb::ONE);
        Rgb::new(keep.x.sqrt(), keep.y.sqrt(), keep.z.sqrt()) * (1.0 - self.cake.transmittance(w))
    }

    #[inline]
    fn diffuse_prob(&self) -> f32 {
        self.diffuse.map_or(0.0, |d| {
            let w = d.weight();
            w / (w + 1.0)
        })
    }

    /// `q(ωo) = ½·(1 − τ(ωo))`: the probability, once the diffuse lobe is
    /// not chosen, of a cosine direction on `ωo`'s side (module docs).
    #[inline]
    fn cosine_prob(&self, wo: Vec3) -> f32 {
        COSINE_SHARE * (1.0 - self.cake.transmittance(wo))
    }
}

/// The largest share of SpongeCake's samples given to a cosine lobe on the
/// viewer's side ([`FabricBsdf::cosine_prob`]).
const COSINE_SHARE: f32 = 0.5;

/// Density of a cosine direction on `wo`'s side of the sheet.
#[inline]
fn cosine_same_side_pdf(wo: Vec3, wi: Vec3) -> f32 {
    if wo.z * wi.z > 0.0 {
        wi.z.abs() * FRAC_1_PI
    } else {
        0.0
    }
}

/// A cosine direction on `wo`'s side of the sheet.
#[inline]
fn cosine_same_side(wo: Vec3, u: Vec2) -> Vec3 {
    let r = u.x.sqrt();
    let phi = std::f32::consts::TAU * u.y;
    let z = (1.0 - u.x).max(0.0).sqrt();
    Vec3::new(
        r * phi.cos(),
        r * phi.sin(),
        if wo.z > 0.0 { z } else { -z },
    )
}

impl Bsdf for FabricBsdf {
    /// SpongeCake's lobes and the diffuse lobe's; where every layer has zero
    /// thickness (a hole) nothing scatters and only the delta transmission
    /// is left, so integrators skip the emitter sample there (its `eval`
    /// would be zero).
    fn flags(&self) -> BsdfFlags {
        let f = self.cake.flags();
        if self.diffuse.is_none() && self.cake.layers().iter().all(|l| l.thickness() == 0.0) {
            return BsdfFlags(f.0 & BsdfFlags::DELTA.0);
        }
        if self.diffuse.is_some() {
            f.union(BsdfFlags::DIFFUSE_REFLECTION)
                .union(BsdfFlags::DIFFUSE_TRANSMISSION)
        } else {
            f
        }
    }

    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        let f = self.cake.eval(wo, wi);
        match &self.diffuse {
            Some(d) if wo.z.abs() >= 1e-7 && wi.z.abs() >= 1e-7 => {
                f + d.eval(wo, wi, self.left(wo), self.left(wi))
            }
            _ => f,
        }
    }

    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z.abs() < 1e-7 || wi.z.abs() < 1e-7 {
            return 0.0;
        }
        let pd = self.diffuse_prob();
        let q = self.cosine_prob(wo);
        let p = (1.0 - pd) * ((1.0 - q) * self.cake.pdf(wo, wi) + q * cosine_same_side_pdf(wo, wi));
        match &self.diffuse {
            Some(d) if wo.z.abs() >= 1e-7 && wi.z.abs() >= 1e-7 => p + pd * d.pdf(wo, wi),
            _ => p,
        }
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z.abs() < 1e-7 {
            return None;
        }
        let pd = self.diffuse_prob();
        let q = self.cosine_prob(wo);
        // the direction, whether the diffuse lobe gave it, and SpongeCake's
        // f|μi| and pdf there when its own sample did (else evaluated below)
        let (wi, diffuse_lobe, cake) = if u_lobe < pd {
            let d = self.diffuse?;
            (d.sample_dir(wo, u_lobe / pd, u), true, None)
        } else {
            let v = ((u_lobe - pd) / (1.0 - pd)).min(1.0 - f32::EPSILON);
            if v < q {
                (cosine_same_side(wo, u), false, None)
            } else {
                let s = self
                    .cake
                    .sample(wo, ((v - q) / (1.0 - q)).min(1.0 - f32::EPSILON), u)?;
                if s.lobe.has(BsdfFlags::DELTA) {
                    return Some(BsdfSample {
                        weight: s.weight / ((1.0 - pd) * (1.0 - q)),
                        ..s
                    });
                }
                (s.wi, false, Some((s.weight * s.pdf, s.pdf)))
            }
        };
        if wi.z.abs() < 1e-7 || !wi.is_finite() {
            return None;
        }
        let (f_cake, p_cake) =
            cake.unwrap_or_else(|| (self.cake.eval(wo, wi), self.cake.pdf(wo, wi)));
        let mut f = f_cake;
        let mut pdf = (1.0 - pd) * ((1.0 - q) * p_cake + q * cosine_same_side_pdf(wo, wi));
        if let Some(d) = &self.diffuse {
            f += d.eval(wo, wi, self.left(wo), self.left(wi));
            pdf += pd * d.pdf(wo, wi);
        }
        if !(pdf > 0.0) {
            return None;
        }
        let reflect = wi.z * wo.z > 0.0;
        Some(BsdfSample {
            wi,
            weight: f / pdf,
            pdf,
            lobe: match (diffuse_lobe, reflect) {
                (true, true) => BsdfFlags::DIFFUSE_REFLECTION,
                (true, false) => BsdfFlags::DIFFUSE_TRANSMISSION,
                (false, true) => BsdfFlags::GLOSSY_REFLECTION,
                (false, false) => BsdfFlags::GLOSSY_TRANSMISSION,
            },
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::spongecake::{Layer, Options};
    use crate::bsdf::testing::checks;
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::bsdf::testing::fixtures::SampledAs;

    fn bsdf() -> FabricBsdf {
        let cake = SpongeCake::new(
            [
                Layer::fiber(Vec3::new(0.9, 0.2, 0.3), 0.3, 1.5, Rgb::new(0.8, 0.5, 0.3)).unwrap(),
                Layer::fiber(Vec3::new(-0.1, 1.0, -0.2), 0.4, 1.0, Rgb::splat(0.6)).unwrap(),
            ],
            Options::default(),
        )
        .unwrap();
        FabricBsdf {
            cake,
            diffuse: Some(YarnDiffuse {
                reflectance: Rgb::new(0.2, 0.15, 0.1),
                transmittance: Rgb::new(0.08, 0.05, 0.04),
                normal_weight: 0.6,
                n_top: Vec3::new(0.4, 0.1, 0.9).normalize(),
                n_bottom: Vec3::new(-0.2, 0.3, 0.9).normalize(),
            }),
        }
    }

    /// Chi-square of sample vs pdf, consistency, reciprocity, NaN sweep, energy.
    #[test]
    fn fabric_bsdf_passes_the_bsdf_suite() {
        let b = bsdf();
        let wos = [
            Vec3::new(0.3, 0.0, 0.9).normalize(),
            Vec3::new(0.9, 0.3, 0.15).normalize(),
            Vec3::new(-0.2, 0.5, -0.7).normalize(),
        ];
        for (i, &wo) in wos.iter().enumerate() {
            let r = Chi2Test::new(300_000, 500 + i as u64).run(&b, wo);
            assert!(r.passes(0.01, wos.len()), "wo {wo}: {r:?}");
            assert_eq!(r.pdf_mismatches, 0);
            checks::check_consistency(&b, wo, 40 + i as u64, 3000, 2e-4).unwrap();
            checks::check_energy(&b, wo, 60 + i as u64, 50_000).unwrap();
        }
        checks::check_reciprocity(&b, 7, 20_000, 1e-4, 1e-6).unwrap();
        checks::check_finite(&b).unwrap();
    }

    /// Without a diffuse lobe it is SpongeCake exactly, sampled by
    /// SpongeCake mixed with the cosine lobe on `ωo`'s side (probability
    /// `½(1 − τ(ωo))`); with one, eval adds `f_d`.
    #[test]
    fn diffuse_adds_to_spongecake() {
        let b = bsdf();
        let plain = FabricBsdf { diffuse: None, ..b };
        let (wo, wi, wt) = (
            Vec3::new(0.3, 0.1, 0.9).normalize(),
            Vec3::new(-0.4, 0.2, 0.8).normalize(),
            Vec3::new(-0.4, 0.2, -0.8).normalize(),
        );
        assert_eq!(plain.eval(wo, wi), b.cake.eval(wo, wi));
        let q = 0.5 * (1.0 - b.cake.transmittance(wo));
        assert!(q > 0.1, "{q}");
        let want = (1.0 - q) * b.cake.pdf(wo, wi) + q * wi.z / std::f32::consts::PI;
        assert!(
            (plain.pdf(wo, wi) - want).abs() <= 1e-6 * want,
            "{} {want}",
            plain.pdf(wo, wi)
        );
        // no cosine share on the far side
        let want = (1.0 - q) * b.cake.pdf(wo, wt);
        assert!(
            (plain.pdf(wo, wt) - want).abs() <= 1e-6 * want,
            "{} {want}",
            plain.pdf(wo, wt)
        );
        let d = b.diffuse.unwrap();
        assert!(
            (b.eval(wo, wi) - b.cake.eval(wo, wi) - d.eval(wo, wi, b.left(wo), b.left(wi)))
                .abs()
                .max_element()
                < 1e-6
        );
        // the yarn normal matters: turning it changes the lobe
        let turned = YarnDiffuse {
            n_top: Vec3::Z,
            ..d
        };
        let (lo, li) = (b.left(wo), b.left(wi));
        assert!(
            (turned.eval(wo, wi, lo, li) - d.eval(wo, wi, lo, li))
                .abs()
                .max_element()
                > 1e-3
        );
    }

    /// The chi-square test above can fail: the same sampler judged against a
    /// pdf whose diffuse side split is swapped is rejected.
    #[test]
    fn chi2_rejects_a_wrong_diffuse_pdf() {
        let b = bsdf();
        let mut d = b.diffuse.unwrap();
        std::mem::swap(&mut d.reflectance, &mut d.transmittance);
        let wrong = SampledAs {
            sampled: b,
            claimed: FabricBsdf {
                diffuse: Some(d),
                ..b
            },
        };
        let wo = Vec3::new(0.3, 0.0, 0.9).normalize();
        let r = Chi2Test::new(300_000, 77).run(&wrong, wo);
        assert!(!r.passes(0.01, 1), "{r:?}");
    }

    /// `∫ f|μi| dωi` of `f` over the sphere by the midpoint rule on a grid
    /// uniform in `cos θ` and `φ` (cells of equal solid angle).
    fn grid_albedo(f: impl Fn(Vec3) -> Rgb) -> Rgb {
        let (nc, np) = (400, 64);
        let mut sum = Rgb::ZERO;
        for i in 0..nc {
            let c = -1.0 + 2.0 * (i as f32 + 0.5) / nc as f32;
            let s = (1.0 - c * c).sqrt();
            for j in 0..np {
                let phi = std::f32::consts::TAU * (j as f32 + 0.5) / np as f32;
                sum += f(Vec3::new(s * phi.cos(), s * phi.sin(), c));
            }
        }
        sum * (4.0 * std::f32::consts::PI / (nc * np) as f32)
    }

    /// The diffuse lobe stays bounded down to `μo = 0.001` (the reciprocal
    /// `sqrt(Q(ωo)Q(ωi))` form grew as `1/sqrt(μo)`) and takes only the
    /// energy SpongeCake leaves: its albedo is at most
    /// `(k_dR + k_dT)(1 − A)(1 − τ(ωo))`, with yarn normals tilted toward and
    /// away from `ωo`.
    #[test]
    fn diffuse_lobe_is_bounded_at_grazing_and_takes_what_spongecake_leaves() {
        let base = bsdf();
        let a_max = Rgb::new(0.8, 0.6, 0.6);
        for (n_top, n_bottom) in [
            (Vec3::Z, -Vec3::Z),
            (
                Vec3::new(0.8, 0.1, 0.6).normalize(),
                Vec3::new(-0.3, 0.5, 0.8).normalize(),
            ),
            (
                Vec3::new(-0.95, 0.0, 0.3).normalize(),
                Vec3::new(0.9, 0.2, 0.2).normalize(),
            ),
        ] {
            let b = FabricBsdf {
                diffuse: Some(YarnDiffuse {
                    reflectance: Rgb::new(0.7, 0.5, 0.9),
                    transmittance: Rgb::new(0.3, 0.5, 0.1),
                    normal_weight: 1.0,
                    n_top,
                    n_bottom,
                }),
                ..base
            };
            let d = b.diffuse.unwrap();
            for mu in [1.0f32, 0.5, 0.1, 0.01, 0.001] {
                for (phi, side) in [(0.0f32, 1.0f32), (3.1, 1.0), (1.2, -1.0), (4.0, -1.0)] {
                    let s = (1.0 - mu * mu).sqrt();
                    let wo = Vec3::new(s * phi.cos(), s * phi.sin(), side * mu);
                    let lo = b.left(wo);
                    let a = grid_albedo(|wi| d.eval(wo, wi, lo, b.left(wi)));
                    let bound = (Rgb::ONE - a_max) * (1.0 - b.cake.transmittance(wo));
                    assert!(
                        (a - bound).max_element() <= 1e-3,
                        "normal {n_top}, wo {wo}: albedo {a} > bound {bound}"
                    );
                }
            }
        }
        // With the yarn normal along z it is Lambertian: f_d|μi| = k_d·left_o·left_i·|μi|/π
        let flat = YarnDiffuse {
            n_top: Vec3::Z,
            n_bottom: -Vec3::Z,
            normal_weight: 1.0,
            ..base.diffuse.unwrap()
        };
        let (wo, wi) = (
            Vec3::new(0.999, 0.0, 0.001).normalize(),
            Vec3::new(0.3, 0.4, 0.2).normalize(),
        );
        let got = flat.eval(wo, wi, Rgb::ONE, Rgb::ONE);
        let want = flat.reflectance * (wi.z / std::f32::consts::PI);
        assert!((got - want).abs().max_element() < 1e-6, "{got} vs {want}");
    }

    /// SpongeCake (walk, exact) plus the diffuse lobe with `k_dR + k_dT = 1`:
    /// a furnace over the sphere of incidences never exceeds 1, down to grazing.
    #[test]
    fn fabric_bsdf_with_the_diffuse_lobe_never_exceeds_an_albedo_of_one() {
        let cake = SpongeCake::new(
            [
                Layer::fiber(Vec3::new(0.9, 0.2, 0.3), 0.3, 1.5, Rgb::new(0.95, 0.6, 0.3)).unwrap(),
                Layer::fiber(Vec3::new(-0.1, 1.0, -0.2), 0.4, 1.0, Rgb::splat(0.9)).unwrap(),
            ],
            Options {
                multiple: crate::bsdf::spongecake::MultipleScattering::RandomWalk { walks: 1 },
                unscattered_transmission: true,
            },
        )
        .unwrap();
        let b = FabricBsdf {
            cake,
            diffuse: Some(YarnDiffuse {
                reflectance: Rgb::splat(0.7),
                transmittance: Rgb::splat(0.3),
                normal_weight: 0.8,
                n_top: Vec3::new(0.6, 0.1, 0.8).normalize(),
                n_bottom: Vec3::new(-0.2, 0.3, 0.9).normalize(),
            }),
        };
        for (i, mu) in [1.0f32, 0.6, 0.2, 0.05, 0.01, 0.001, -0.3, -0.01]
            .into_iter()
            .enumerate()
        {
            let s = (1.0 - mu * mu).sqrt();
            let phi = i as f32 * 1.3;
            let wo = Vec3::new(s * phi.cos(), s * phi.sin(), mu);
            checks::check_energy(&b, wo, 90 + i as u64, 100_000).unwrap();
        }
    }
}
