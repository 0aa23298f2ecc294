//! Albedo given as the cloth's **reflectance** (`albedo_mode="reflectance"`):
//! the colour a user names ("navy") is what the woven cloth should reflect,
//! not the single-scattering albedo `k_s` of its flakes. A thick fibre slab
//! with `k_s = 0.05` reflects far less than 5 %, so taking a colour as `k_s`
//! renders dark colours nearly black. This map inverts the measured
//! reflectance curve of the material instead \[ours; FabricGen's generator
//! predicts `k_s` directly from photographs\].
//!
//! **The curve.** For a grey albedo `k` (both systems, and the flyaways unless
//! `flyaway_albedo` is given: that one stays a single-scattering albedo), the
//! bihemispherical reflectance of the cloth, averaged over one UV tile,
//!
//! `R(k) = (1/π) ∫_UV ∫_H+ ∫_H+ f_k(uv; ωo, ωi) cos θo cos θi dωi dωo duv`,
//!
//! is estimated at the 25 albedos `k_j = 1 − (1 − j/24)²` ([`curve_k`],
//! crowded towards 1, where a thick cloth's `R` rises steeply), with `ωo`, `ωi` cosine-
//! distributed and `uv` uniform (estimator `π f = π·eval/cos θi`), the same
//! random numbers for every `k` (so the curve is smooth), a fixed seed (so it
//! is deterministic) and [`SAMPLES`] samples per point. Measured on the test
//! twill over 16 seeds, the relative standard error of `R` is 3 % at
//! `k = 0.05`, 1 % at 0.25 and 0.8 % at 0.8 (measured with the earlier
//! 17-point grid; the estimator per point is unchanged). A fit costs
//! up to 9 single-point measurements and one curve, a fraction of a second
//! at load: the curve's points share each draw's woven query and run in
//! parallel chunks, each point summed in draw order (the same bits on any
//! number of threads). Only reflection counts: light transmitted through the cloth or its
//! holes is lost, so `R(1) < 1` where the weave has gaps. `R` is made
//! non-decreasing (running maximum) before it is inverted.
//!
//! **The map.** A looked-up colour `c` whose brightest channel exceeds
//! `R(1)` (the most the weave reflects) is first scaled down as a whole,
//! `c ← c·R(1)/max(c)`, so its hue and the ratios of its channels are kept
//! (never a per-channel clip). Each channel then becomes `k_s = R⁻¹(c)`
//! (piecewise linear in `t = 1 − √(1 − k)` between the curve's points,
//! tabulated at 257 values of `c`); `c ≤ R(0)` gives 0.
//! One curve serves both systems (their optics are measured together).
//!
//! **Reaching light colours** ([`ReflectanceMap::fit`]). Where the
//! brightest channel asked (the albedo's, the 99th percentile of its
//! image's texels, or the draft's yarn colours') is above `R(1)` at the given optical thickness,
//! the material raises the optical thickness of both yarn systems, by the
//! factors [`THICKEN`] in turn up to [`MAX_THICKNESS`], until `R(1)`
//! reaches it (a thicker slab of white flakes reflects more and transmits
//! less), and the loader warns that it did so; where even that is not
//! enough (light lost through the weave's holes), the loader warns that
//! colours are scaled down as above. The curve at the chosen thickness is
//! then measured as described. Only thickness is raised: the cover (yarn
//! width) is geometry the user chose.

use super::FabricMaterial;
use crate::bsdf::Bsdf;
use crate::math::warp::square_to_cosine_hemisphere;
use crate::math::{Pcg32, Rgb};
use crate::texture::Texture;
use glam::Vec2;
use rayon::prelude::*;

/// Points of the measured curve, at [`curve_k`]`(j)`.
pub const CURVE: usize = 25;

/// The albedo of curve point `j`: `k_j = 1 − (1 − t_j)²`, `t_j = j/(CURVE − 1)`.
/// `t = 1 − √(1 − k)` is the similarity variable of a thick non-absorbing
/// slab, in which its reflectance is close to linear: the points crowd
/// towards `k = 1`, where a thick cloth's `R(k)` rises steeply.
pub fn curve_k(j: usize) -> f32 {
    let t = j as f32 / (CURVE - 1) as f32;
    1.0 - (1.0 - t) * (1.0 - t)
}
/// Samples per curve point.
pub const SAMPLES: usize = 8192;
/// Entries of the inverse table over `c ∈ [0, 1]`.
const INVERSE: usize = 257;
/// Seed of the curve's random numbers.
const SEED: u64 = 0x5eed_ab1d;
/// Factors by which [`ReflectanceMap::fit`] raises the optical thickness, in turn.
pub const THICKEN: [f32; 8] = [1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0];
/// The most optical thickness [`ReflectanceMap::fit`] gives a yarn layer.
pub const MAX_THICKNESS: f32 = 64.0;
/// `R(1)` must exceed the brightest channel asked by this factor (the
/// curve's relative standard error is under 1 % there).
const MARGIN: f32 = 1.01;

/// What [`ReflectanceMap::fit`] did.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The map at the chosen thickness.
    pub map: ReflectanceMap,
    /// Optical thickness of (warp, weft) before.
    pub thickness_before: [f32; 2],
    /// The brightest channel asked.
    pub brightest: f32,
}

impl Fit {
    /// `R(1)` at the chosen thickness: the most the cloth reflects.
    pub fn top(&self) -> f32 {
        self.map.curve[CURVE - 1]
    }

    /// Whether the brightest colour asked is reached (else colours are scaled).
    pub fn reached(&self) -> bool {
        self.top() >= self.brightest
    }
}

/// `R⁻¹` as a table over the reflectance `c`.
#[derive(Clone, Debug, PartialEq)]
pub struct ReflectanceMap {
    /// The measured curve `R(k_j)`, non-decreasing.
    pub curve: [f32; CURVE],
    /// `R⁻¹(i/(INVERSE − 1))`.
    inverse: Vec<f32>,
}

impl ReflectanceMap {
    /// Measures the reflectance curve of `m` (its geometry, optics and lobes,
    /// with the yarn albedo replaced by grey `k`) and builds the inverse.
    pub fn measure(m: &FabricMaterial) -> Self {
        // the same seed for every k: common random numbers, so one woven
        // query per draw serves every point of a chunk; the chunks run in
        // parallel, each point's sum in draw order whatever the threads.
        let greys: Vec<FabricMaterial> = (0..CURVE).map(|j| grey_at(m, curve_k(j))).collect();
        let per_chunk = CURVE.div_ceil(rayon::current_num_threads().clamp(1, CURVE));
        let r: Vec<f32> = greys
            .par_chunks(per_chunk)
            .flat_map_iter(|c| reflectances(c, SEED, SAMPLES).into_iter().map(|r| r.x))
            .collect();
        Self::from_curve(std::array::from_fn(|j| r[j]))
    }

    /// Raises the optical thickness of `m`'s yarns until the cloth can
    /// reflect `brightest` (module docs), sets it in `m`, and measures the
    /// map there.
    pub fn fit(m: &mut FabricMaterial, brightest: f32) -> Fit {
        let before = [m.optics[0].thickness, m.optics[1].thickness];
        let mut g = grey(m);
        let mut best = (grey_reflectance(&mut g, 1.0), 1.0);
        if best.0 < brightest * MARGIN {
            for f in THICKEN {
                for (o, t) in g.optics.iter_mut().zip(before) {
                    o.thickness = (t * f).min(MAX_THICKNESS.max(t));
                }
                let r = grey_reflectance(&mut g, 1.0);
                if r > best.0 {
                    best = (r, f);
                }
                if r >= brightest * MARGIN {
                    break;
                }
            }
        }
        for (o, t) in m.optics.iter_mut().zip(before) {
            o.thickness = (t * best.1).min(MAX_THICKNESS.max(t));
        }
        Fit {
            map: Self::measure(m),
            thickness_before: before,
            brightest,
        }
    }

    /// The map of a given curve `R(k_j)`, `k_j` = [`curve_k`]`(j)` (made
    /// non-decreasing); `R⁻¹` is linear in `t` between the points.
    pub fn from_curve(mut curve: [f32; CURVE]) -> Self {
        for j in 1..CURVE {
            curve[j] = curve[j].max(curve[j - 1]);
        }
        let step = 1.0 / (CURVE - 1) as f32;
        let inverse = (0..INVERSE)
            .map(|i| {
                let c = i as f32 / (INVERSE - 1) as f32;
                if c <= curve[0] {
                    return 0.0;
                }
                match (1..CURVE).find(|&j| curve[j] >= c) {
                    None => 1.0,
                    Some(j) => {
                        let (lo, hi) = (curve[j - 1], curve[j]);
                        let f = if hi > lo { (c - lo) / (hi - lo) } else { 1.0 };
                        let t = (j as f32 - 1.0 + f) * step;
                        1.0 - (1.0 - t) * (1.0 - t)
                    }
                }
            })
            .collect();
        Self { curve, inverse }
    }

    /// `R⁻¹` per channel of a reflectance in `[0, 1]`, after scaling a
    /// colour brighter than `R(1)` down as a whole (hue kept).
    #[inline]
    pub fn apply(&self, c: Rgb) -> Rgb {
        let top = self.curve[CURVE - 1];
        let m = c.max_element();
        let c = if m > top { c * (top / m) } else { c };
        let n = (INVERSE - 1) as f32;
        let one = |c: f32| {
            let x = c.clamp(0.0, 1.0) * n;
            let i = (x as usize).min(INVERSE - 2);
            let t = x - i as f32;
            self.inverse[i] + t * (self.inverse[i + 1] - self.inverse[i])
        };
        Rgb::new(one(c.x), one(c.y), one(c.z))
    }
}

/// `m` with its albedo replaced by grey (no yarn colours, exponent or map).
fn grey(m: &FabricMaterial) -> FabricMaterial {
    let mut grey = m.clone();
    grey.yarn_colors = None;
    grey.albedo_exponent = 1.0;
    grey.reflectance = None;
    grey
}

/// The grey material `g` with its albedo set to `k`.
fn grey_at(g: &FabricMaterial, k: f32) -> FabricMaterial {
    let mut g = g.clone();
    for o in &mut g.optics {
        o.albedo = Texture::Constant(Rgb::splat(k));
    }
    g
}

/// `R(k)` of the grey material `g` (its albedo set to `k`), on the curve's seed.
fn grey_reflectance(g: &mut FabricMaterial, k: f32) -> f32 {
    for o in &mut g.optics {
        o.albedo = Texture::Constant(Rgb::splat(k));
    }
    reflectance(g, SEED, SAMPLES).x
}

/// The brightest channel a texture asks for: a constant's or a
/// checkerboard's, and for an image the 99th percentile of its texels'
/// brightest channels (so a few outlying texels do not thicken the whole
/// cloth; they are scaled down, hue kept).
pub fn brightest(t: &Texture) -> f32 {
    match t {
        Texture::Constant(c) => c.max_element(),
        Texture::Bitmap(b) => {
            let mut v: Vec<f32> = b.image.pixels.iter().map(|p| p.max_element()).collect();
            if v.is_empty() {
                return 0.0;
            }
            let i = ((v.len() - 1) as f32 * 0.99) as usize;
            *v.select_nth_unstable_by(i, f32::total_cmp).1
        }
        Texture::Checkerboard(c) => brightest(&c.color0).max(brightest(&c.color1)),
    }
}

/// The bihemispherical reflectance `R` of `m` over its UV tile (formula in
/// the module docs), per channel, from `samples` draws of `(uv, ωo, ωi)`
/// seeded by `seed`: the estimator of [`ReflectanceMap::measure`].
pub fn reflectance(m: &FabricMaterial, seed: u64, samples: usize) -> Rgb {
    reflectances(std::slice::from_ref(m), seed, samples)[0]
}

/// [`reflectance`] of each of `ms`, materials that differ only in their
/// optics (the same woven model and UV mapping: one query per draw serves
/// them all), each exactly as [`reflectance`] alone computes it.
fn reflectances(ms: &[FabricMaterial], seed: u64, samples: usize) -> Vec<Rgb> {
    let mut rng = Pcg32::new(seed, 0x0f1e);
    let mut next2 = || Vec2::new(rng.next_f32(), rng.next_f32());
    let mut sums = vec![glam::DVec3::ZERO; ms.len()];
    for _ in 0..samples {
        let uv = next2();
        let wo = square_to_cosine_hemisphere(next2());
        let wi = square_to_cosine_hemisphere(next2());
        if wo.z <= 0.0 || wi.z <= 0.0 {
            continue;
        }
        let q = ms[0].query(uv);
        for (m, sum) in ms.iter().zip(&mut sums) {
            if let Ok(b) = m.bsdf_of(q, uv, &super::UvFrame::IDENTITY) {
                let f = b.eval(wo, wi) / wi.z;
                if f.is_finite() {
                    *sum += (f * std::f32::consts::PI).as_dvec3();
                }
            }
        }
    }
    sums.iter()
        .map(|s| (*s / samples as f64).as_vec3())
        .collect()
}
