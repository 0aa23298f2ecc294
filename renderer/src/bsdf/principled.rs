//! Principled BSDF (Mitsuba `principled`): Burley's Disney BSDF as Mitsuba
//! 3.9.1 defines it, a sum of lobes weighted by artist parameters in
//! `[0, 1]`. With `brdf = (1 − metallic)(1 − spec_trans)` and
//! `bsdf = (1 − metallic) spec_trans`, and on the front side (`wo.z > 0`):
//!
//! - **diffuse** (reflection): `brdf · base_color/π · lerp(f_d + f_r, f_ss, flatness) · cos θi`
//!   with Schlick weights `F_o = (1 − |cos θo|)⁵`, `F_i = (1 − |cos θi|)⁵`,
//!   `f_d = (1 − F_i/2)(1 − F_o/2)`, the retro-reflection
//!   `R_r = 2 roughness (wi·h)²`, `f_r = R_r (F_o + F_i + F_o F_i (R_r − 1))`
//!   (together Burley 2012's `(1 + (F_D90 − 1)F_i)(1 + (F_D90 − 1)F_o)`,
//!   `F_D90 = ½ + R_r`, eq. in §5.3), and the Hanrahan–Krueger-like fake
//!   subsurface `f_ss = 1.25 (F_ss (1/(|cos θo| + |cos θi|) − ½) + ½)`,
//!   `F_ss = lerp(1, R_r/2, F_o) lerp(1, R_r/2, F_i)`;
//! - **sheen**: `sheen (1 − metallic) (1 − |wi·h|)⁵ lerp(1, base_color/lum, sheen_tint) cos θi`;
//! - **main specular** (GGX, reflection, both sides): `F_p D G / (4 |cos θo|)`,
//!   `α_x = max(0.001, roughness²/a)`, `α_y = max(0.001, roughness² a)`,
//!   `a = √(1 − 0.9 anisotropic)`; on the front side
//!   `F_p = (1 − metallic)(1 − spec_tint) F_d(wo·h, η) + metallic S(base_color)
//!   + (1 − metallic) spec_tint S(base_color/lum · ((η − 1)/(η + 1))²)`, with `F_d` the
//!   exact dielectric Fresnel and `S(R0)` Schlick's `R0 + (1 − R0)(1 − cos)⁵`
//!   (at the transmitted cosine where the ray leaves the denser side); from
//!   behind `F_p = bsdf · F_d`;
//! - **main specular transmission** (GGX, both sides): `√base_color · bsdf`
//!   times Walter's refraction term with `(1 − F_d)` and the radiance
//!   scaling `1/η²` (as [`super::rough_dielectric`]);
//! - **clearcoat** (front side): `clearcoat/4 · F_s(0.04) D_GTR1(h) G_cc cos θi`
//!   with `D_GTR1` of `α = lerp(0.1, 0.001, clearcoat_gloss)` (Burley 2012,
//!   eq. 4, γ = 1), `G_cc` the separable GGX Smith term of roughness 0.25 and
//!   `F_s` Schlick with `R0 = 0.04`. As in Mitsuba this lobe has no
//!   `1/(4 cos θo cos θi)` factor.
//!
//! The model is not energy conserving for every parameter set, in Mitsuba
//! as here: the diffuse lobe is not reduced by the specular reflection
//! above it, so a white `base_color` with the defaults reflects 1.04 of the
//! light at normal incidence, and Burley's retro-reflection and the sheen add
//! energy at grazing view (1.07 in red for `base_color` (0.7, 0.2, 0.2),
//! `roughness` 0.8, `sheen` 1, `flatness` 0.6 at cos θo = 0.17; both
//! measured by the tests' sampled albedo). Metals, glass and base colours
//! up to 0.5 stay at or below 1.
//!
//! `lum` is the luminance of `base_color`. `eta` (η, interior over exterior
//! IOR) or `specular` (η = 2/(1 − √(0.08 specular)) − 1) sets the
//! dielectric lobes; with a transmission lobe, η = 1 becomes 1.001 and
//! `specular` 0 becomes 0.001, as Mitsuba does.
//!
//! Sampling picks a lobe with probabilities proportional to
//! `diffuse_reflectance_sampling_rate · brdf`, `clearcoat_sampling_rate ·
//! clearcoat/4`, and `main_specular_sampling_rate` split into reflection
//! `1 − bsdf(1 − F_d)` and transmission `bsdf(1 − F_d)` (from behind: `F_d`
//! and `1 − F_d`, no diffuse, no clearcoat), samples the diffuse lobe by
//! cosine, the main lobes by GGX visible normals, the clearcoat by `D_GTR1 cos`,
//! and weighs the direction by `eval/pdf` of the whole mixture. One
//! difference from Mitsuba: without `spec_trans` its `pdf` from behind is
//! that of the specular lobe although `sample` never samples there and
//! `eval` is zero; ours is zero (the value of every estimate is the same).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `base_color` | rgb or texture | 0.5 | colour |
//! | `roughness` | float or texture | 0.5 | roughness of the main specular lobes |
//! | `anisotropic` | float or texture | 0 | anisotropy of the main lobes (0: isotropic) |
//! | `metallic` | float or texture | 0 | metallic blend |
//! | `spec_trans` | float or texture | 0 | blend of the BRDF and the transmissive BSDF |
//! | `eta` | float | — | relative IOR (not with `specular`) |
//! | `specular` | float | 0.5 | Fresnel reflectance at normal incidence ×12.5 (η 1.5; not with `eta`) |
//! | `spec_tint` | float or texture | 0 | tint of the dielectric reflection toward `base_color` |
//! | `sheen` | float or texture | 0 | sheen lobe weight |
//! | `sheen_tint` | float or texture | 0 | tint of the sheen toward `base_color` |
//! | `flatness` | float or texture | 0 | blend of diffuse and fake subsurface |
//! | `clearcoat` | float or texture | 0 | clearcoat lobe weight |
//! | `clearcoat_gloss` | float or texture | 0 | clearcoat glossiness (roughness 0.1 → 0.001) |
//! | `diffuse_reflectance_sampling_rate` | float | 1 | sampling weight of the diffuse lobe |
//! | `main_specular_sampling_rate` | float | 1 | sampling weight of the main specular lobes |
//! | `clearcoat_sampling_rate` | float | 1 | sampling weight of the clearcoat lobe |
//!
//! A `spec_trans` given (other than a float 0) adds the transmission lobe,
//! so such a principled cannot sit in `twosided` (as Mitsuba). Subsurface
//! scattering and volumetric extinction are not modelled (nor are they in
//! Mitsuba).
//!
//! References: B. Burley, "Physically Based Shading at Disney", SIGGRAPH
//! 2012 course notes; B. Burley, "Extending the Disney BRDF to a BSDF with
//! Integrated Subsurface Scattering", SIGGRAPH 2015 course notes; Mitsuba 3
//! `src/bsdfs/principled.cpp` and `principledhelpers.h` (the definition
//! followed here); Walter et al. 2007 for the refraction term.
//!
//! ```xml
//! <bsdf type="principled">
//!     <rgb name="base_color" value="0.8, 0.3, 0.2"/>
//!     <float name="metallic" value="0.7"/>
//!     <float name="roughness" value="0.2"/>
//!     <float name="clearcoat" value="0.6"/>
//!     <float name="clearcoat_gloss" value="0.3"/>
//! </bsdf>
//! ```

use super::fresnel::fresnel_dielectric;
use super::microfacet::{reflect, refract, Microfacet, MicrofacetType};
use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, float_param, Builder};
use crate::math::{luminance, warp, Rgb};
use crate::texture::Texture;
use crate::xml::{Props, Value};
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, PI};

/// The scene-lifetime `principled`.
#[derive(Clone, Debug)]
pub struct PrincipledMaterial {
    /// `base_color`.
    pub base_color: Texture,
    /// `roughness`.
    pub roughness: Texture,
    /// `anisotropic`.
    pub anisotropic: Texture,
    /// `metallic`.
    pub metallic: Texture,
    /// `spec_trans`.
    pub spec_trans: Texture,
    /// `spec_tint`.
    pub spec_tint: Texture,
    /// `sheen`.
    pub sheen: Texture,
    /// `sheen_tint`.
    pub sheen_tint: Texture,
    /// `flatness`.
    pub flatness: Texture,
    /// `clearcoat`.
    pub clearcoat: Texture,
    /// `clearcoat_gloss`.
    pub clearcoat_gloss: Texture,
    /// The constant parameters shared by every hit.
    pub fixed: PrincipledFixed,
}

/// The constant parameters of a `principled` (IOR, sampling rates, lobes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrincipledFixed {
    /// Relative IOR η (from `eta` or `specular`).
    pub eta: f32,
    /// `main_specular_sampling_rate`.
    pub spec_srate: f32,
    /// `clearcoat_sampling_rate`.
    pub clearcoat_srate: f32,
    /// `diffuse_reflectance_sampling_rate`.
    pub diffuse_srate: f32,
    /// Whether the transmission lobe exists (`spec_trans` given, not a float 0).
    pub has_spec_trans: bool,
}

/// Mitsuba's `get_flag`: the parameter is given and is not the float 0.
fn given(p: &Props, name: &str) -> bool {
    if !p.has(name) {
        return false;
    }
    match p.node().prop(name).map(|q| &q.value) {
        Some(Value::Float(v)) => *v != 0.0,
        Some(Value::Int(i)) => *i != 0,
        _ => true,
    }
}

impl PrincipledMaterial {
    /// `<bsdf type="principled">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let has_spec_trans = given(p, "spec_trans");
        let eta = match (p.has("eta"), p.has("specular")) {
            (true, true) => {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "principled: give either eta or specular, not both",
                ))
            }
            (true, false) => {
                let eta = p.float("eta", 1.5)?;
                if !(eta > 0.0) {
                    return Err(SceneError::bad_value(
                        p.loc_of("eta"),
                        "eta",
                        eta.to_string(),
                        "a positive relative IOR",
                    ));
                }
                if has_spec_trans && eta == 1.0 {
                    1.001
                } else {
                    eta
                }
            }
            (false, _) => {
                let mut s = p.float("specular", 0.5)?;
                if !(0.0..12.5).contains(&s) {
                    return Err(SceneError::bad_value(
                        p.loc_of("specular"),
                        "specular",
                        s.to_string(),
                        "a value in [0, 12.5) (1 is a Fresnel reflectance of 8 %)",
                    ));
                }
                if has_spec_trans && s == 0.0 {
                    s = 1e-3;
                }
                2.0 / (1.0 - (0.08 * s).sqrt()) - 1.0
            }
        };
        let rate = |name: &str| -> Result<f32, SceneError> {
            let v = p.float(name, 1.0)?;
            if !(v >= 0.0) {
                return Err(SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    v.to_string(),
                    "a non-negative sampling rate",
                ));
            }
            Ok(v)
        };
        let fixed = PrincipledFixed {
            eta,
            spec_srate: rate("main_specular_sampling_rate")?,
            clearcoat_srate: rate("clearcoat_sampling_rate")?,
            diffuse_srate: rate("diffuse_reflectance_sampling_rate")?,
            has_spec_trans,
        };
        Ok(Self {
            base_color: color_param(b, p, "base_color", Rgb::splat(0.5))?,
            roughness: float_param(b, p, "roughness", 0.5)?,
            anisotropic: float_param(b, p, "anisotropic", 0.0)?,
            metallic: float_param(b, p, "metallic", 0.0)?,
            spec_trans: float_param(b, p, "spec_trans", 0.0)?,
            spec_tint: float_param(b, p, "spec_tint", 0.0)?,
            sheen: float_param(b, p, "sheen", 0.0)?,
            sheen_tint: float_param(b, p, "sheen_tint", 0.0)?,
            flatness: float_param(b, p, "flatness", 0.0)?,
            clearcoat: float_param(b, p, "clearcoat", 0.0)?,
            clearcoat_gloss: float_param(b, p, "clearcoat_gloss", 0.0)?,
            fixed,
        })
    }
}

impl BsdfPlugin for PrincipledMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        let uv = si.uv;
        AnyBsdf::Principled(Principled {
            base_color: self.base_color.eval(uv),
            roughness: self.roughness.eval_float(uv),
            anisotropic: self.anisotropic.eval_float(uv),
            metallic: self.metallic.eval_float(uv),
            spec_trans: if self.fixed.has_spec_trans {
                self.spec_trans.eval_float(uv)
            } else {
                0.0
            },
            spec_tint: self.spec_tint.eval_float(uv),
            sheen: self.sheen.eval_float(uv),
            sheen_tint: self.sheen_tint.eval_float(uv),
            flatness: self.flatness.eval_float(uv),
            clearcoat: self.clearcoat.eval_float(uv),
            clearcoat_gloss: self.clearcoat_gloss.eval_float(uv),
            fixed: self.fixed,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        lobes(&self.fixed)
    }
}

fn lobes(f: &PrincipledFixed) -> BsdfFlags {
    let r = BsdfFlags::DIFFUSE_REFLECTION.union(BsdfFlags::GLOSSY_REFLECTION);
    if f.has_spec_trans {
        r.union(BsdfFlags::GLOSSY_TRANSMISSION)
    } else {
        r
    }
}

/// A principled BSDF at one shading point (the parameters evaluated there).
#[derive(Clone, Copy, Debug)]
pub struct Principled {
    /// `base_color`.
    pub base_color: Rgb,
    /// `roughness`.
    pub roughness: f32,
    /// `anisotropic`.
    pub anisotropic: f32,
    /// `metallic`.
    pub metallic: f32,
    /// `spec_trans` (0 without the transmission lobe).
    pub spec_trans: f32,
    /// `spec_tint`.
    pub spec_tint: f32,
    /// `sheen`.
    pub sheen: f32,
    /// `sheen_tint`.
    pub sheen_tint: f32,
    /// `flatness`.
    pub flatness: f32,
    /// `clearcoat`.
    pub clearcoat: f32,
    /// `clearcoat_gloss`.
    pub clearcoat_gloss: f32,
    /// IOR, sampling rates, lobes.
    pub fixed: PrincipledFixed,
}

/// Schlick's weight `(1 − cos)⁵`, `cos` clamped to `[0, 1]`.
#[inline]
pub(crate) fn schlick_weight(cos: f32) -> f32 {
    let m = (1.0 - cos).clamp(0.0, 1.0);
    let m2 = m * m;
    m2 * m2 * m
}

/// Schlick's Fresnel `R0 + (1 − R0) w` with `w` the Schlick weight of the
/// incident cosine where the ray enters the denser side, else of the
/// transmitted cosine (Mitsuba's `calc_schlick`).
#[inline]
pub(crate) fn schlick(r0: Rgb, cos_i: f32, eta: f32) -> Rgb {
    let (eta_it, eta_ti) = if cos_i >= 0.0 {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let w = if eta_it > 1.0 {
        schlick_weight(cos_i.abs())
    } else {
        let ct2 = 1.0 - (1.0 - cos_i * cos_i) * eta_ti * eta_ti;
        schlick_weight(ct2.max(0.0).sqrt())
    };
    r0 + (Rgb::ONE - r0) * w
}

/// The clearcoat's GTR1 (Berry) distribution, `D(m) = (α² − 1) / (π ln α² (1 + (α² − 1) cos² θm))`,
/// sampled by `D cos θm` (Burley 2012, appendix B.2, eq. 2 and 5).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gtr1 {
    pub(crate) alpha: f32,
}

impl Gtr1 {
    #[inline]
    pub(crate) fn eval(&self, m: Vec3) -> f32 {
        let a2 = self.alpha * self.alpha;
        let r = (a2 - 1.0) / (PI * a2.ln() * (1.0 + (a2 - 1.0) * m.z * m.z));
        if r * m.z > 1e-20 {
            r
        } else {
            0.0
        }
    }
    #[inline]
    pub(crate) fn pdf(&self, m: Vec3) -> f32 {
        if m.z < 0.0 {
            0.0
        } else {
            m.z * self.eval(m)
        }
    }
    #[inline]
    pub(crate) fn sample(&self, u: Vec2) -> Vec3 {
        let (sin_phi, cos_phi) = (2.0 * PI * u.x).sin_cos();
        let a2 = self.alpha * self.alpha;
        let cos2 = (1.0 - a2.powf(1.0 - u.y)) / (1.0 - a2);
        let sin_t = (1.0 - cos2).max(0.0).sqrt();
        let cos_t = cos2.max(0.0).sqrt();
        Vec3::new(cos_phi * sin_t, sin_phi * sin_t, cos_t)
    }
}

/// Smith's GGX `G1` of isotropic roughness `alpha` (the clearcoat's).
#[inline]
fn smith_ggx1(v: Vec3, m: Vec3, alpha: f32) -> f32 {
    if v.dot(m) * v.z <= 0.0 {
        return 0.0;
    }
    if v.z == 1.0 {
        return 1.0;
    }
    let c2 = v.z * v.z;
    let t2 = (1.0 - c2) / c2;
    2.0 / (1.0 + (1.0 + alpha * alpha * t2).sqrt())
}

/// Whether the macro surface (cosine `cos_o` of `wo`) and the microfacet `m`
/// agree: `wo` and `wi` on `m`'s side (reflection), or on opposite sides (refraction).
#[inline]
fn compatible(m: Vec3, wo: Vec3, wi: Vec3, cos_o: f32, reflection: bool) -> bool {
    let m = if cos_o < 0.0 { -m } else { m };
    wo.dot(m) > 0.0 && if reflection { wi.dot(m) > 0.0 } else { wi.dot(m) < 0.0 }
}

/// Lobe selection probabilities (unnormalised) for viewer side `front` and
/// dielectric Fresnel `f`: (diffuse, clearcoat, transmission, reflection).
#[inline]
fn lobe_probs(b: &Principled, front: bool, f: f32) -> [f32; 4] {
    let fx = &b.fixed;
    let (brdf, bsdf) = b.weights();
    if front {
        [
            brdf * fx.diffuse_srate,
            0.25 * b.clearcoat * fx.clearcoat_srate,
            fx.spec_srate * bsdf * (1.0 - f),
            fx.spec_srate * (1.0 - bsdf * (1.0 - f)),
        ]
    } else {
        let t = if fx.has_spec_trans { 1.0 - f } else { 0.0 };
        [0.0, 0.0, t, f]
    }
}

impl Principled {
    /// `(brdf, bsdf)` weights of the reflective and the transmissive main lobes.
    #[inline]
    fn weights(&self) -> (f32, f32) {
        let d = 1.0 - self.metallic;
        (d * (1.0 - self.spec_trans), d * self.spec_trans)
    }

    /// The main lobes' GGX distribution (Mitsuba's `calc_dist_params`).
    #[inline]
    fn distr(&self) -> Microfacet {
        let r2 = self.roughness * self.roughness;
        let aspect = (1.0 - 0.9 * self.anisotropic).sqrt();
        Microfacet::new(
            MicrofacetType::Ggx,
            (r2 / aspect).max(1e-3),
            (r2 * aspect).max(1e-3),
            true,
        )
    }

    /// The clearcoat distribution.
    #[inline]
    fn gtr1(&self) -> Gtr1 {
        Gtr1 {
            alpha: 0.1 + (0.001 - 0.1) * self.clearcoat_gloss,
        }
    }

    /// The generalised half vector (oriented to +z), reflection flag and η seen from `wo`.
    #[inline]
    fn half(&self, wo: Vec3, wi: Vec3) -> (Vec3, bool, f32) {
        let reflect = wo.z * wi.z > 0.0;
        let eta_path = if wo.z > 0.0 {
            self.fixed.eta
        } else {
            1.0 / self.fixed.eta
        };
        let h = (wo + wi * if reflect { 1.0 } else { eta_path }).normalize();
        (if h.z < 0.0 { -h } else { h }, reflect, eta_path)
    }

    /// Principled Fresnel of the main reflection (Mitsuba's `principled_fresnel`).
    #[inline]
    fn fresnel(&self, f_d: f32, cos_i: f32, front: bool) -> Rgb {
        let (_, bsdf) = self.weights();
        if !front {
            return Rgb::splat(bsdf * f_d);
        }
        let eta = self.fixed.eta;
        let m = self.metallic;
        let mut fs = m * schlick(self.base_color, cos_i, eta);
        if self.spec_tint != 0.0 {
            let lum = luminance(self.base_color);
            let tint = if lum > 0.0 {
                self.base_color / lum
            } else {
                Rgb::ONE
            };
            let eta_it = if cos_i >= 0.0 { eta } else { 1.0 / eta };
            let r0 = ((eta_it - 1.0) / (eta_it + 1.0)).powi(2);
            fs += (1.0 - m) * self.spec_tint * schlick(tint * r0, cos_i, eta);
        }
        Rgb::splat((1.0 - m) * (1.0 - self.spec_tint) * f_d) + fs
    }
}

impl Bsdf for Principled {
    fn flags(&self) -> BsdfFlags {
        lobes(&self.fixed)
    }

    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        let (cos_o, cos_i) = (wo.z, wi.z);
        if cos_o == 0.0 || cos_i == 0.0 {
            return Rgb::ZERO;
        }
        let (brdf, bsdf) = self.weights();
        let front = cos_o > 0.0;
        let (h, reflect, eta_path) = self.half(wo, wi);
        let (f_d, ..) = fresnel_dielectric(wo.dot(h), self.fixed.eta);
        let distr = self.distr();
        let mut value = Rgb::ZERO;

        let compat = compatible(h, wo, wi, cos_o, reflect);
        if compat {
            let d = distr.eval(h);
            let g = distr.g(wo, wi, h);
            if reflect && f_d > 0.0 {
                let fp = self.fresnel(f_d, wo.dot(h), front);
                value += fp * (d * g / (4.0 * cos_o.abs()));
            }
            if !reflect && self.fixed.has_spec_trans && bsdf > 0.0 && f_d < 1.0 {
                let scale = 1.0 / (eta_path * eta_path);
                let (dwo, dwi) = (wo.dot(h), wi.dot(h));
                let denom = dwo + eta_path * dwi;
                let t = (scale * (1.0 - f_d) * d * g * eta_path * eta_path * dwo * dwi
                    / (cos_o * denom * denom))
                    .abs();
                value += self.base_color.max(Rgb::ZERO).powf(0.5) * (bsdf * t);
            }
            if reflect && front && self.clearcoat > 0.0 {
                let fcc = schlick(Rgb::splat(0.04), wo.dot(h), self.fixed.eta).x;
                let dcc = self.gtr1().eval(h);
                let gcc = smith_ggx1(wo, h, 0.25) * smith_ggx1(wi, h, 0.25);
                value += Rgb::splat(self.clearcoat * 0.25 * fcc * dcc * gcc * cos_i.abs());
            }
        }
        if reflect && front && brdf > 0.0 {
            let (ao, ai) = (cos_o.abs(), cos_i.abs());
            // Schlick weights of the light (`fo`, Mitsuba's outgoing) and the viewer side.
            let (fo, fi) = (schlick_weight(ai), schlick_weight(ao));
            let f_diff = (1.0 - 0.5 * fi) * (1.0 - 0.5 * fo);
            let cos_d = h.dot(wi);
            let rr = 2.0 * self.roughness * cos_d * cos_d;
            let f_retro = rr * (fo + fi + fo * fi * (rr - 1.0));
            let mut shape = f_diff + f_retro;
            if self.flatness != 0.0 {
                let fss90 = rr / 2.0;
                let fss = (1.0 + (fss90 - 1.0) * fo) * (1.0 + (fss90 - 1.0) * fi);
                let f_ss = 1.25 * (fss * (1.0 / (ao + ai) - 0.5) + 0.5);
                shape += (f_ss - shape) * self.flatness;
            }
            value += self.base_color * (brdf * ai * FRAC_1_PI * shape);
        }
        // Sheen does not depend on `brdf` (Mitsuba's lane masks as its
        // vectorised variants evaluate them; its scalar variant drops sheen
        // where `brdf` is 0).
        if reflect && front && self.sheen > 0.0 && 1.0 - self.metallic > 0.0 {
            let fd = schlick_weight(h.dot(wi).abs());
            let c = if self.sheen_tint != 0.0 {
                let lum = luminance(self.base_color);
                let tint = if lum > 0.0 {
                    self.base_color / lum
                } else {
                    Rgb::ONE
                };
                Rgb::ONE + (tint - Rgb::ONE) * self.sheen_tint
            } else {
                Rgb::ONE
            };
            value += c * (self.sheen * (1.0 - self.metallic) * fd * cos_i.abs());
        }
        if value.is_finite() {
            value
        } else {
            Rgb::ZERO
        }
    }

    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        let (cos_o, cos_i) = (wo.z, wi.z);
        if cos_o == 0.0 || cos_i == 0.0 {
            return 0.0;
        }
        let front = cos_o > 0.0;
        let (_, bsdf) = self.weights();
        if !front && !(bsdf > 0.0) {
            return 0.0;
        }
        let (h, reflect, eta_path) = self.half(wo, wi);
        let (f_d, ..) = fresnel_dielectric(wo.dot(h), self.fixed.eta);
        let probs = lobe_probs(self, front, f_d);
        let total: f32 = probs.iter().sum();
        if !(total > 0.0) {
            return 0.0;
        }
        let [p_diff, p_cc, p_trans, p_refl] = probs.map(|p| p / total);
        let (dwo, dwi) = (wo.dot(h), wi.dot(h));
        let dwh_dwi = if reflect {
            1.0 / (4.0 * dwi)
        } else {
            eta_path * eta_path * dwi / (dwo + eta_path * dwi).powi(2)
        }
        .abs();
        let wo_up = if front { wo } else { -wo };
        let mut pdf = 0.0;
        if reflect {
            if compatible(h, wo, wi, cos_o, true) {
                pdf += p_refl * self.distr().pdf(wo_up, h) * dwh_dwi;
                if p_cc > 0.0 {
                    pdf += p_cc * self.gtr1().pdf(h) * dwh_dwi;
                }
            }
            pdf += p_diff * warp::cosine_hemisphere_pdf(wi);
        } else if p_trans > 0.0 && compatible(h, wo, wi, cos_o, false) {
            pdf += p_trans * self.distr().pdf(wo_up, h) * dwh_dwi;
        }
        if pdf.is_finite() {
            pdf
        } else {
            0.0
        }
    }

    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let cos_o = wo.z;
        if cos_o == 0.0 {
            return None;
        }
        let front = cos_o > 0.0;
        let (_, bsdf) = self.weights();
        if !front && !(bsdf > 0.0) {
            return None;
        }
        let wo_up = if front { wo } else { -wo };
        // The main lobes' normal, sampled before the lobe is chosen: the
        // choice between its reflection and transmission depends on F(wo·m).
        let (m, _) = self.distr().sample(wo_up, u);
        let (f_d, cos_t, eta_it, eta_ti) = fresnel_dielectric(wo.dot(m), self.fixed.eta);
        let probs = lobe_probs(self, front, f_d);
        let total: f32 = probs.iter().sum();
        if !(total > 0.0) {
            return None;
        }
        let [p_diff, p_cc, p_trans, _] = probs.map(|p| p / total);
        let (wi, lobe, eta) = if u_lobe < p_diff {
            let wi = warp::square_to_cosine_hemisphere(u);
            (wi, BsdfFlags::DIFFUSE_REFLECTION, 1.0)
        } else if u_lobe < p_diff + p_cc {
            let mcc = self.gtr1().sample(u);
            let wi = reflect(wo, mcc);
            if !compatible(mcc, wo, wi, cos_o, true) {
                return None;
            }
            (wi, BsdfFlags::GLOSSY_REFLECTION, 1.0)
        } else if u_lobe < p_diff + p_cc + p_trans {
            let wi = refract(wo, m, cos_t, eta_ti);
            if !compatible(m, wo, wi, cos_o, false) {
                return None;
            }
            (wi, BsdfFlags::GLOSSY_TRANSMISSION, eta_it)
        } else {
            let wi = reflect(wo, m);
            if !compatible(m, wo, wi, cos_o, true) {
                return None;
            }
            (wi, BsdfFlags::GLOSSY_REFLECTION, 1.0)
        };
        let same_side = wi.z * cos_o > 0.0;
        if same_side == (lobe == BsdfFlags::GLOSSY_TRANSMISSION) || wi.z == 0.0 {
            return None;
        }
        let pdf = self.pdf(wo, wi);
        if !(pdf > 0.0) {
            return None;
        }
        let weight = self.eval(wo, wi) / pdf;
        weight.is_finite().then_some(BsdfSample {
            wi,
            weight,
            pdf,
            lobe,
            eta,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::microfacet::MicrofacetType::Ggx;
    use crate::bsdf::rough_conductor::RoughConductor;
    use crate::bsdf::rough_dielectric::RoughDielectric;
    use crate::bsdf::testing::checks::{self, random_direction};
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::math::Pcg32;

    fn base() -> Principled {
        Principled {
            base_color: Rgb::splat(0.5),
            roughness: 0.5,
            anisotropic: 0.0,
            metallic: 0.0,
            spec_trans: 0.0,
            spec_tint: 0.0,
            sheen: 0.0,
            sheen_tint: 0.0,
            flatness: 0.0,
            clearcoat: 0.0,
            clearcoat_gloss: 0.0,
            fixed: PrincipledFixed {
                eta: 1.5,
                spec_srate: 1.0,
                clearcoat_srate: 1.0,
                diffuse_srate: 1.0,
                has_spec_trans: false,
            },
        }
    }

    fn with_trans(mut b: Principled, spec_trans: f32, eta: f32) -> Principled {
        b.spec_trans = spec_trans;
        b.fixed.has_spec_trans = true;
        b.fixed.eta = eta;
        b
    }

    /// Parameter sets: every lobe alone and mixed.
    fn configs() -> Vec<(&'static str, Principled)> {
        let b = base();
        vec![
            ("defaults", b),
            (
                "white defaults",
                Principled {
                    base_color: Rgb::ONE,
                    ..b
                },
            ),
            (
                "metal",
                Principled {
                    base_color: Rgb::new(0.9, 0.6, 0.3),
                    metallic: 1.0,
                    roughness: 0.3,
                    ..b
                },
            ),
            (
                "aniso half-metal tinted",
                Principled {
                    base_color: Rgb::new(0.2, 0.5, 0.8),
                    metallic: 0.5,
                    roughness: 0.4,
                    anisotropic: 0.7,
                    spec_tint: 0.6,
                    ..b
                },
            ),
            (
                "clearcoat sheen flat",
                Principled {
                    base_color: Rgb::new(0.7, 0.2, 0.2),
                    roughness: 0.8,
                    clearcoat: 1.0,
                    clearcoat_gloss: 0.7,
                    sheen: 1.0,
                    sheen_tint: 0.5,
                    flatness: 0.6,
                    ..b
                },
            ),
            (
                "glass",
                with_trans(
                    Principled {
                        base_color: Rgb::splat(1.0),
                        roughness: 0.3,
                        ..b
                    },
                    1.0,
                    1.5,
                ),
            ),
            (
                "mixed transmissive",
                with_trans(
                    Principled {
                        base_color: Rgb::new(0.8, 0.7, 0.3),
                        roughness: 0.45,
                        anisotropic: 0.4,
                        metallic: 0.2,
                        spec_tint: 0.3,
                        clearcoat: 0.5,
                        clearcoat_gloss: 0.2,
                        sheen: 0.5,
                        ..b
                    },
                    0.6,
                    1.33,
                ),
            ),
            (
                "eta below 1",
                with_trans(
                    Principled {
                        roughness: 0.35,
                        ..b
                    },
                    0.7,
                    0.75,
                ),
            ),
        ]
    }

    fn incident(b: &Principled) -> Vec<Vec3> {
        let mut v = vec![
            Vec3::new(0.1, 0.05, 1.0).normalize(),
            Vec3::new(0.6, -0.3, 0.6).normalize(),
            Vec3::new(-0.8, 0.4, 0.15).normalize(),
        ];
        if b.fixed.has_spec_trans {
            v.push(Vec3::new(0.3, 0.2, -0.8).normalize());
            v.push(Vec3::new(-0.7, 0.1, -0.3).normalize());
        }
        v
    }

    #[test]
    fn chi2() {
        let tests: usize = configs().iter().map(|(_, b)| incident(b).len()).sum();
        for (name, b) in configs() {
            for (i, wo) in incident(&b).into_iter().enumerate() {
                // 40 × 80 cells: the default 20 × 40 grid's quadrature misses
                // the narrow glass lobes (roughdielectric fails there too).
                let r = Chi2Test::new(200_000, 300 + i as u64)
                    .with_resolution(40, 80)
                    .run(&b, wo);
                eprintln!("principled {name} wo {wo}: p = {:.3e}", r.p_value);
                assert!(r.passes(0.01, tests), "{name}, wo {wo}: {r:?}");
                assert!(r.pdf_mismatches <= 20, "{name}: {r:?}");
            }
        }
    }

    /// Test of the test: a pdf that forgets the clearcoat's share is rejected.
    #[test]
    fn chi2_rejects_wrong_pdf() {
        struct NoClearcoatPdf(Principled);
        impl Bsdf for NoClearcoatPdf {
            fn flags(&self) -> BsdfFlags {
                self.0.flags()
            }
            fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
                self.0.eval(wo, wi)
            }
            fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
                let mut b = self.0;
                b.clearcoat = 0.0;
                b.pdf(wo, wi)
            }
            fn sample(&self, wo: Vec3, ul: f32, u: Vec2) -> Option<BsdfSample> {
                self.0.sample(wo, ul, u).map(|s| BsdfSample {
                    pdf: self.pdf(wo, s.wi),
                    ..s
                })
            }
        }
        let b = Principled {
            clearcoat: 1.0,
            clearcoat_gloss: 0.8,
            ..base()
        };
        let r = Chi2Test::new(200_000, 5).run(&NoClearcoatPdf(b), Vec3::new(0.3, 0.0, 0.9).normalize());
        assert!(!r.passes(0.01, 1), "{r:?}");
    }

    #[test]
    fn consistency_reciprocity_energy_finite() {
        for (name, b) in configs() {
            for (i, wo) in incident(&b).into_iter().enumerate() {
                checks::check_consistency(&b, wo, 7 + i as u64, 5000, 2e-3)
                    .map_err(|e| format!("{name}: {e}"))
                    .unwrap();
                // Energy ≤ 1 where no radiance is concentrated by refraction
                // into a denser medium's far side (eta > 1 seen from wo).
                let eta_seen = if wo.z > 0.0 { b.fixed.eta } else { 1.0 / b.fixed.eta };
                // The model is not energy conserving for a white base colour
                // nor for a rough sheen at grazing view (see the module docs).
                let gains = name == "clearcoat sheen flat" || name == "white defaults";
                if (!b.fixed.has_spec_trans || eta_seen > 1.0) && !gains {
                    checks::check_energy(&b, wo, 9 + i as u64, 50_000)
                        .map_err(|e| format!("{name}: {e}"))
                        .unwrap();
                }
                // Sampling and integrating eval over the sphere give the same albedo.
                let s = checks::albedo_by_sampling(&b, wo, 2 + i as u64, 100_000);
                let e = checks::albedo_by_eval(&b, wo, 3 + i as u64, 1_000_000);
                for c in 0..3 {
                    assert!(
                        (s.mean[c] - e.mean[c]).abs()
                            < 4.0 * (s.std_err[c] + e.std_err[c]) + 2e-3,
                        "{name} wo {wo}: {s:?} vs {e:?}"
                    );
                }
            }
            if !b.fixed.has_spec_trans {
                checks::check_reciprocity(&b, 3, 5000, 1e-3, 1e-5)
                    .map_err(|e| format!("{name}: {e}"))
                    .unwrap();
            }
            checks::check_finite(&b)
                .map_err(|e| format!("{name}: {e}"))
                .unwrap();
        }
    }

    fn pairs(seed: u64, n: usize) -> Vec<(Vec3, Vec3)> {
        let mut rng = Pcg32::new(seed, 5);
        (0..n)
            .map(|_| (random_direction(&mut rng), random_direction(&mut rng)))
            .filter(|(a, b)| a.z.abs() > 1e-2 && b.z.abs() > 1e-2)
            .collect()
    }

    fn close(a: Rgb, b: Rgb, rel: f32) -> bool {
        (a - b).abs().max_element() <= rel * a.abs().max(b.abs()).max_element() + 1e-6
    }

    /// `metallic` 1 with a white base colour is a 100 % reflecting GGX metal
    /// of `α = roughness²` (Schlick with R0 = 1 is 1): the same `eval` and
    /// `pdf` as `roughconductor` with η = 0, k = 1, over the whole sphere.
    #[test]
    fn white_metal_is_a_perfect_rough_conductor() {
        for (r, aniso) in [(0.3f32, 0.0f32), (0.6, 0.5)] {
            let p = Principled {
                base_color: Rgb::ONE,
                metallic: 1.0,
                roughness: r,
                anisotropic: aniso,
                ..base()
            };
            let a = (1.0 - 0.9 * aniso).sqrt();
            let c = RoughConductor {
                distr: Microfacet::new(Ggx, r * r / a, r * r * a, true),
                eta: Rgb::ZERO,
                k: Rgb::ONE,
                specular_reflectance: Rgb::ONE,
            };
            for (wo, wi) in pairs(1, 4000) {
                let (fp, fc) = (p.eval(wo, wi), c.eval(wo, wi));
                assert!(close(fp, fc, 1e-4), "{wo} {wi}: {fp} vs {fc}");
                let (pp, pc) = (p.pdf(wo, wi), c.pdf(wo, wi));
                assert!((pp - pc).abs() <= 1e-4 * pp.max(pc) + 1e-6, "{wo} {wi}: {pp} vs {pc}");
            }
        }
    }

    /// `spec_trans` 1 with a white base colour and no tint is a GGX rough
    /// dielectric of `α = roughness²`: the same `eval` and `pdf` as
    /// `roughdielectric` from both sides, for η above and below 1.
    #[test]
    fn white_glass_is_a_rough_dielectric() {
        for eta in [1.5f32, 0.7] {
            let p = with_trans(
                Principled {
                    base_color: Rgb::ONE,
                    roughness: 0.4,
                    ..base()
                },
                1.0,
                eta,
            );
            let d = RoughDielectric {
                distr: Microfacet::new(Ggx, 0.16, 0.16, true),
                eta,
                specular_reflectance: Rgb::ONE,
                specular_transmittance: Rgb::ONE,
            };
            for (wo, wi) in pairs(2, 4000) {
                let (fp, fd) = (p.eval(wo, wi), d.eval(wo, wi));
                assert!(close(fp, fd, 1e-4), "η {eta} {wo} {wi}: {fp} vs {fd}");
                let (pp, pd) = (p.pdf(wo, wi), d.pdf(wo, wi));
                assert!((pp - pd).abs() <= 1e-4 * pp.max(pd) + 1e-6, "η {eta} {wo} {wi}: {pp} vs {pd}");
            }
        }
    }

    /// The diffuse and sheen lobes against Burley 2012 (§5.3 and appendix
    /// B), written from the paper: with `specular` 0 (η = 1, no dielectric
    /// reflection) `eval = base/π (1 + (F_D90 − 1)(1 − cos θi)⁵)(1 + (F_D90 − 1)(1 − cos θo)⁵) cos θi`,
    /// `F_D90 = ½ + 2 roughness cos² θd`, plus `sheen (1 − cos θd)⁵ cos θi` for a white sheen.
    #[test]
    fn diffuse_and_sheen_follow_burley() {
        let p = Principled {
            base_color: Rgb::new(0.8, 0.5, 0.2),
            roughness: 0.7,
            fixed: PrincipledFixed {
                eta: 1.0,
                ..base().fixed
            },
            ..base()
        };
        let sheen = Principled { sheen: 0.8, ..p };
        for (wo, wi) in pairs(3, 3000) {
            let expect = if wo.z > 0.0 && wi.z > 0.0 {
                let h = (wo + wi).normalize();
                let cd = h.dot(wi);
                let fd90 = 0.5 + 2.0 * 0.7 * cd * cd;
                let s = |c: f32| 1.0 + (fd90 - 1.0) * (1.0 - c).powi(5);
                (p.base_color * FRAC_1_PI * s(wi.z) * s(wo.z) * wi.z, (1.0 - cd).powi(5) * wi.z * 0.8)
            } else {
                (Rgb::ZERO, 0.0)
            };
            let f = p.eval(wo, wi);
            assert!(close(f, expect.0, 1e-4), "{wo} {wi}: {f} vs {}", expect.0);
            let fs = sheen.eval(wo, wi) - f;
            assert!(close(fs, Rgb::splat(expect.1), 1e-3), "{wo} {wi}: {fs} vs {}", expect.1);
        }
    }

    /// GTR1 is a normal distribution (`∫ D cos θm dω = 1`, by quadrature
    /// over uniform directions) for the clearcoat's roughness range.
    #[test]
    fn gtr1_is_normalised() {
        for alpha in [0.1f32, 0.03, 0.01] {
            let g = Gtr1 { alpha };
            // Integrate in cos θ with a fine midpoint rule (the lobe is narrow).
            let n = 400_000;
            let mut sum = 0.0f64;
            for k in 0..n {
                let c = (k as f64 + 0.5) / n as f64;
                let m = Vec3::new((1.0 - c * c).sqrt() as f32, 0.0, c as f32);
                sum += (g.pdf(m) as f64) * 2.0 * std::f64::consts::PI / n as f64;
            }
            assert!((sum - 1.0).abs() < 2e-3, "α {alpha}: {sum}");
        }
    }

    fn load(bsdf: &str) -> Result<PrincipledFixed, String> {
        let scene = crate::loader::load_test_scene(&format!("<shape type=\"sphere\">{bsdf}</shape>"))
            .map_err(|e| e.to_string())?
            .scene;
        fn find(m: &crate::bsdf::Material) -> Option<PrincipledFixed> {
            use crate::bsdf::Material as M;
            match m {
                M::Principled(p) => Some(p.fixed),
                M::BlendBsdf(b) => find(&b.first).or_else(|| find(&b.second)),
                M::TwoSided(t) => find(&t.front),
                _ => None,
            }
        }
        scene.materials.iter().find_map(find).ok_or_else(|| "no principled".into())
    }

    /// `specular` maps to η as Mitsuba (`specular` s gives a normal-incidence
    /// reflectance `((η − 1)/(η + 1))² = 0.08 s`; 0.5 is η 1.5), `eta` is
    /// taken as given, and the transmission lobe's η = 1 and `specular` 0 are moved off 1.
    #[test]
    fn ior_parameters() {
        for s in [0.1f32, 0.5, 1.0] {
            let f = load(&format!(r#"<bsdf type="principled"><float name="specular" value="{s}"/></bsdf>"#)).unwrap();
            let r0 = ((f.eta - 1.0) / (f.eta + 1.0)).powi(2);
            assert!((r0 - 0.08 * s).abs() < 1e-6, "{s}: η {}", f.eta);
            assert!(!f.has_spec_trans);
        }
        assert_eq!(load(r#"<bsdf type="principled"/>"#).unwrap().eta, 1.5);
        let f = load(r#"<bsdf type="principled"><float name="eta" value="1.33"/><float name="spec_trans" value="0.5"/></bsdf>"#).unwrap();
        assert!(f.eta == 1.33 && f.has_spec_trans);
        let f = load(r#"<bsdf type="principled"><float name="eta" value="1"/><float name="spec_trans" value="0.5"/></bsdf>"#).unwrap();
        assert_eq!(f.eta, 1.001);
        let f = load(r#"<bsdf type="principled"><float name="eta" value="1"/><float name="spec_trans" value="0"/></bsdf>"#).unwrap();
        assert!(f.eta == 1.0 && !f.has_spec_trans);
        let f = load(r#"<bsdf type="principled"><float name="specular" value="0"/><float name="spec_trans" value="1"/></bsdf>"#).unwrap();
        assert!((f.eta - (2.0 / (1.0 - (0.08f32 * 1e-3).sqrt()) - 1.0)).abs() < 1e-6);
    }

    /// It nests in `blendbsdf` and in `twosided` (without transmission);
    /// bad parameters are errors naming the file and the problem.
    #[test]
    fn loads_nested_and_rejects_bad_input() {
        for ok in [
            r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="principled"><float name="spec_trans" value="0.5"/></bsdf><bsdf type="diffuse"/></bsdf>"#,
            r#"<bsdf type="twosided"><bsdf type="principled"><float name="metallic" value="1"/><float name="clearcoat" value="0.5"/></bsdf></bsdf>"#,
            r#"<bsdf type="twosided"><bsdf type="principled"><float name="spec_trans" value="0"/></bsdf></bsdf>"#,
            r#"<bsdf type="principled"><texture type="checkerboard" name="roughness"/><texture type="checkerboard" name="base_color"/></bsdf>"#,
        ] {
            load(ok).unwrap_or_else(|e| panic!("{ok}: {e}"));
        }
        for (bad, expect) in [
            (r#"<bsdf type="principled"><float name="eta" value="1.5"/><float name="specular" value="0.5"/></bsdf>"#, "not both"),
            (r#"<bsdf type="principled"><float name="roughnes" value="0.5"/></bsdf>"#, "roughnes"),
            (r#"<bsdf type="principled"><float name="eta" value="-1"/></bsdf>"#, "positive"),
            (r#"<bsdf type="principled"><float name="specular" value="20"/></bsdf>"#, "12.5"),
            (r#"<bsdf type="principled"><float name="clearcoat_sampling_rate" value="-1"/></bsdf>"#, "non-negative"),
            (r#"<bsdf type="principled"><string name="metallic" value="gold"/></bsdf>"#, "metallic"),
            (r#"<bsdf type="twosided"><bsdf type="principled"><float name="spec_trans" value="0.2"/></bsdf></bsdf>"#, "transmission"),
        ] {
            match load(bad) {
                Ok(_) => panic!("{bad} loaded"),
                Err(e) => assert!(e.contains(expect) && e.contains("test.xml:"), "{bad}: {e}"),
            }
        }
    }
}
