//! Scene-lifetime materials. At a hit, a material evaluates its textures and
//! builds a plain-value BSDF in the local shading frame (pbrt's two phases).
//!
//! The wrappers of Mitsuba are resolved here, at the hit:
//!
//! | wrapper | parameters | what the hit BSDF gets |
//! |---|---|---|
//! | `twosided` | one or two nested BSDFs | the side is chosen by the sign of `wo` in the shading frame; a back-side BSDF sees `wo` and `wi` with z negated |
//! | `blendbsdf` | `weight` (float or texture, required, clipped to [0, 1]), two nested BSDFs | `(1 − w)·first + w·second`, sampled as Mitsuba: first with probability `1 − w`, the sample's pdf and weight are those of the mixture |
//! | `mask` | `opacity` (float or texture, 0.5, clipped), one nested BSDF | `opacity·nested`; with probability `1 − opacity` the ray passes through unchanged (a [`BsdfFlags::NULL`] lobe) |
//! | `normalmap` | `normalmap` (texture, required; use `raw=true`), `flip_invalid_normals` (true), `use_shadowing_function` (true), one nested BSDF | the nested BSDF in a frame around `n' = normalize(2·rgb − 1)` (in the shading frame) |
//! | `bumpmap` | one nested float texture (the height), `scale` (1), `flip_invalid_normals` (true), `use_shadowing_function` (true), one nested BSDF | the nested BSDF in the frame of the displaced surface `p + h·n` |
//!
//! Normal and bump maps follow Mitsuba's `normalmap.cpp`/`bumpmap.cpp`: if
//! `flip_invalid_normals` and `wo` lies on different sides of `n'` and the
//! shading normal, `(n'x, n'y)` are negated; the result is 0 when `wi` lies on
//! different sides of the two frames; with `use_shadowing_function` it is
//! multiplied by Estevez et al.'s terminator term `2/(1 + √(1 + α² tan²θi))`,
//! `α² = min(1, tan²θ(n')/8)` (Ray Tracing Gems, 2019, ch. 12, eq. 4–5),
//! `θi` in the unperturbed frame. Bump map: `dp_du' = dp_du + n·(s·∂h/∂u − n·dp_du)`
//! (likewise for v), `n' = normalize(dp_du' × dp_dv')` turned to the geometric
//! normal's side. The perturbed tangent is `dp_du` projected (Mitsuba 3.9.1 mixes
//! a local normal with a world `dp_du` there; for isotropic nested BSDFs, the
//! only ones that are affected by nothing but `n'`, both agree).
//!
//! Nesting: `twosided`, `mask`, `normalmap` and `bumpmap` wrap anything, at
//! most one normal or bump map per material; a `blendbsdf`'s two children must
//! be plain BSDFs (optionally `twosided`), and only one `blendbsdf` level is
//! supported. Other combinations are load errors.
//!
//! `spongecake` holds a constant SpongeCake BSDF (layers in the local frame);
//! `fabric` ([`fabric::FabricMaterial`]) builds one per hit from the woven model.
//!
//! ```xml
//! <bsdf type="mask">
//!     <texture type="bitmap" name="opacity"><string name="filename" value="leaf.png"/></texture>
//!     <bsdf type="blendbsdf">
//!         <float name="weight" value="0.3"/>
//!         <bsdf type="diffuse"/>
//!         <bsdf type="roughconductor"/>
//!     </bsdf>
//! </bsdf>
//! ```

pub mod fabric;

use crate::bsdf::microfacet::{Microfacet, MicrofacetType};
use crate::bsdf::rough_plastic::CoatingTables;
use crate::bsdf::{
    AnyBsdf, Bsdf, BsdfFlags, BsdfSample, Conductor, Dielectric, Diffuse, Plastic, RoughConductor,
    RoughDielectric, RoughPlastic, SpongeCake, ThinDielectric,
};
use crate::geometry::SurfaceInteraction;
use crate::math::{Frame, Rgb};
use crate::texture::Texture;
use glam::{Vec2, Vec3};

/// Roughness parameters of a microfacet material (textures evaluated per hit).
#[derive(Clone, Debug)]
pub struct Roughness {
    /// Beckmann or GGX.
    pub kind: MicrofacetType,
    /// Roughness along the shading tangent.
    pub alpha_u: Texture,
    /// Roughness along the bitangent.
    pub alpha_v: Texture,
    /// Visible-normal sampling.
    pub sample_visible: bool,
}

impl Roughness {
    #[inline]
    fn at(&self, uv: Vec2) -> Microfacet {
        Microfacet::new(
            self.kind,
            self.alpha_u.eval_float(uv),
            self.alpha_v.eval_float(uv),
            self.sample_visible,
        )
    }
}

/// A material as loaded from the scene.
#[derive(Clone, Debug)]
pub enum Material {
    /// A layered microflake BSDF with constant layers (`spongecake`).
    SpongeCake(Box<SpongeCake>),
    /// Woven fabric: the yarn model queried per hit, shaded with SpongeCake (`fabric`).
    Fabric(Box<fabric::FabricMaterial>),
    /// Lambertian reflection.
    Diffuse {
        /// Albedo.
        reflectance: Texture,
    },
    /// Smooth conductor.
    Conductor {
        /// Real IOR.
        eta: Rgb,
        /// Imaginary IOR.
        k: Rgb,
        /// Multiplier.
        specular_reflectance: Texture,
    },
    /// Smooth dielectric.
    Dielectric {
        /// Relative IOR.
        eta: f32,
        /// Reflection multiplier.
        specular_reflectance: Texture,
        /// Transmission multiplier.
        specular_transmittance: Texture,
    },
    /// Thin dielectric sheet.
    ThinDielectric {
        /// Relative IOR.
        eta: f32,
        /// Reflection multiplier.
        specular_reflectance: Texture,
        /// Transmission multiplier.
        specular_transmittance: Texture,
    },
    /// Rough conductor.
    RoughConductor {
        /// Distribution and roughness.
        roughness: Roughness,
        /// Real IOR.
        eta: Rgb,
        /// Imaginary IOR.
        k: Rgb,
        /// Multiplier.
        specular_reflectance: Texture,
    },
    /// Rough dielectric.
    RoughDielectric {
        /// Distribution and roughness.
        roughness: Roughness,
        /// Relative IOR.
        eta: f32,
        /// Reflection multiplier.
        specular_reflectance: Texture,
        /// Transmission multiplier.
        specular_transmittance: Texture,
    },
    /// Smooth plastic.
    Plastic {
        /// Relative IOR of the coating.
        eta: f32,
        /// Base albedo.
        diffuse_reflectance: Texture,
        /// Coating multiplier.
        specular_reflectance: Texture,
        /// Nonlinear internal scattering.
        nonlinear: bool,
        /// Probability weight of the specular lobe, `s̄/(d̄ + s̄)` of the
        /// textures' means (computed once at load time).
        specular_sampling_weight: f32,
    },
    /// Rough plastic.
    RoughPlastic {
        /// The coating's distribution (isotropic, constant roughness).
        distr: Microfacet,
        /// Relative IOR of the coating.
        eta: f32,
        /// Base albedo.
        diffuse_reflectance: Texture,
        /// Coating multiplier.
        specular_reflectance: Texture,
        /// Nonlinear internal scattering.
        nonlinear: bool,
        /// Probability weight of the specular lobe, `s̄/(d̄ + s̄)` of the
        /// textures' means (computed once at load time).
        specular_sampling_weight: f32,
        /// Tabulated transmittance and internal reflectance.
        tables: Box<CoatingTables>,
    },
    /// Different (or the same) materials on the two sides.
    TwoSided {
        /// Front side (shading normal side).
        front: Box<Material>,
        /// Back side.
        back: Box<Material>,
    },
    /// Linear blend of two materials.
    Blend {
        /// Weight of `second` (clipped to [0, 1]).
        weight: Texture,
        /// Weighted by `1 − weight`.
        first: Box<Material>,
        /// Weighted by `weight`.
        second: Box<Material>,
    },
    /// Opacity mask.
    Mask {
        /// Opacity (clipped to [0, 1]).
        opacity: Texture,
        /// The opaque part.
        nested: Box<Material>,
    },
    /// Tangent-space normal map.
    NormalMap {
        /// The normal map (`2·rgb − 1`).
        normalmap: Texture,
        /// Mirror normals that face away from `wo`.
        flip_invalid_normals: bool,
        /// Estevez et al.'s terminator term.
        use_shadowing_function: bool,
        /// The perturbed BSDF.
        nested: Box<Material>,
    },
    /// Bump map from a height texture.
    BumpMap {
        /// Height (a float texture).
        height: Texture,
        /// Height multiplier.
        scale: f32,
        /// Mirror normals that face away from `wo`.
        flip_invalid_normals: bool,
        /// Estevez et al.'s terminator term.
        use_shadowing_function: bool,
        /// The perturbed BSDF.
        nested: Box<Material>,
    },
}

/// The normal- or bump-mapped frame of a hit.
#[derive(Clone, Copy, Debug)]
pub struct Perturbation {
    /// The unperturbed shading frame.
    pub base: Frame,
    /// The perturbed normal in `base`'s local coordinates.
    pub n_local: Vec3,
    /// Apply the terminator term.
    pub shadowing: bool,
}

/// A BSDF placed in the world: up to two plain BSDFs (a blend) with their
/// side flips, an opacity, the (possibly perturbed) frame.
#[derive(Clone, Copy, Debug)]
pub struct ShadingBsdf {
    /// The BSDF in its local frame (the first of a blend).
    pub bsdf: AnyBsdf,
    /// The frame the BSDFs live in.
    pub frame: Frame,
    /// Mirror local z for `bsdf` (back side of a two-sided material).
    pub flip: bool,
    /// The second BSDF of a blend, its flip, and its weight.
    pub second: Option<(AnyBsdf, bool, f32)>,
    /// Opacity of a mask (1 without).
    pub opacity: f32,
    /// Normal or bump map.
    pub perturbation: Option<Perturbation>,
}

#[inline]
fn flip_z(v: Vec3, flip: bool) -> Vec3 {
    if flip {
        Vec3::new(v.x, v.y, -v.z)
    } else {
        v
    }
}

/// Estevez et al.'s shadowing term for perturbed normal `n` and direction `w`, both in the base frame.
#[inline]
pub fn shadow_terminator(n: Vec3, w: Vec3) -> f32 {
    let tan2 = |v: Vec3| ((1.0 - v.z * v.z).max(0.0) / (v.z * v.z)).max(0.0);
    let alpha2 = (0.125 * tan2(n)).min(1.0);
    let v = 2.0 / (1.0 + (1.0 + alpha2 * tan2(w)).sqrt());
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

impl ShadingBsdf {
    /// A single BSDF in a frame.
    pub fn single(bsdf: AnyBsdf, frame: Frame, flip: bool) -> Self {
        Self {
            bsdf,
            frame,
            flip,
            second: None,
            opacity: 1.0,
            perturbation: None,
        }
    }

    /// World to BSDF-local coordinates (of the first BSDF).
    #[inline]
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        flip_z(self.frame.to_local(v), self.flip)
    }

    /// BSDF-local (of the first BSDF) to world coordinates.
    #[inline]
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.frame.to_world(flip_z(v, self.flip))
    }

    /// Lobes.
    #[inline]
    pub fn flags(&self) -> BsdfFlags {
        let mut f = self.bsdf.flags();
        if let Some((b, _, _)) = &self.second {
            f = f.union(b.flags());
        }
        if self.opacity < 1.0 {
            f = f.union(BsdfFlags::NULL);
        }
        f
    }

    /// The side test and terminator factor of a perturbed frame for world `wi`.
    #[inline]
    fn perturbed_factor(&self, wi: Vec3) -> f32 {
        match &self.perturbation {
            None => 1.0,
            Some(p) => {
                let base = p.base.to_local(wi);
                if base.z * self.frame.to_local(wi).z <= 0.0 {
                    0.0
                } else if p.shadowing {
                    shadow_terminator(p.n_local, base)
                } else {
                    1.0
                }
            }
        }
    }

    /// `(f·|cos θi|, pdf)` of the mixture, before mask and perturbation.
    #[inline]
    fn eval_pdf_core(&self, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let (lo, li) = (self.frame.to_local(wo), self.frame.to_local(wi));
        let (a, b) = (flip_z(lo, self.flip), flip_z(li, self.flip));
        let (f0, p0) = (self.bsdf.eval(a, b), self.bsdf.pdf(a, b));
        match &self.second {
            None => (f0, p0),
            Some((s, flip, w)) => {
                let (a, b) = (flip_z(lo, *flip), flip_z(li, *flip));
                let (f1, p1) = (s.eval(a, b), s.pdf(a, b));
                (f0 * (1.0 - w) + f1 * *w, p0 * (1.0 - w) + p1 * w)
            }
        }
    }

    /// `(f·|cos θi|, pdf)` for world directions.
    #[inline]
    pub fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let s = self.perturbed_factor(wi);
        if s == 0.0 {
            return (Rgb::ZERO, 0.0);
        }
        let (f, p) = self.eval_pdf_core(wo, wi);
        (f * (self.opacity * s), p * self.opacity)
    }

    /// Samples one component in world space.
    #[inline]
    fn sample_one(
        &self,
        b: &AnyBsdf,
        flip: bool,
        wo: Vec3,
        u1: f32,
        u2: Vec2,
    ) -> Option<BsdfSample> {
        let s = b.sample(flip_z(self.frame.to_local(wo), flip), u1, u2)?;
        Some(BsdfSample {
            wi: self.frame.to_world(flip_z(s.wi, flip)),
            ..s
        })
    }

    /// Samples a world direction; the sample's `wi` is in world space.
    #[inline]
    pub fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let mut u1 = u_lobe;
        // Mask: pass through with probability 1 − opacity (Mitsuba `mask`).
        if self.opacity < 1.0 {
            if !(u1 < self.opacity) {
                return Some(BsdfSample {
                    wi: -wo,
                    weight: Rgb::ONE,
                    pdf: 1.0 - self.opacity,
                    lobe: BsdfFlags::NULL,
                    eta: 1.0,
                });
            }
            u1 /= self.opacity;
        }
        let bs = match &self.second {
            None => self.sample_one(&self.bsdf, self.flip, wo, u1, u)?,
            Some((second, flip2, w)) => {
                let w = *w;
                // Mitsuba `blendbsdf`: the sampled lobe's mixture pdf and weight.
                let (mut bs, f_other, p_other, own) = if u1 > w {
                    let bs = self.sample_one(&self.bsdf, self.flip, wo, (u1 - w) / (1.0 - w), u)?;
                    let (a, b) = (
                        flip_z(self.frame.to_local(wo), *flip2),
                        flip_z(self.frame.to_local(bs.wi), *flip2),
                    );
                    (bs, second.eval(a, b), second.pdf(a, b), 1.0 - w)
                } else {
                    let bs = self.sample_one(second, *flip2, wo, u1 / w, u)?;
                    let (a, b) = (
                        flip_z(self.frame.to_local(wo), self.flip),
                        flip_z(self.frame.to_local(bs.wi), self.flip),
                    );
                    (bs, self.bsdf.eval(a, b), self.bsdf.pdf(a, b), w)
                };
                if bs.lobe.has(BsdfFlags::DELTA) {
                    // The other component has no mass on a delta direction.
                    bs.pdf *= own;
                    return Some(self.finish_sample(bs));
                }
                let pdf = own * bs.pdf + (1.0 - own) * p_other;
                if !(pdf > 0.0) {
                    return None;
                }
                bs.weight = (f_other * (1.0 - own) + bs.weight * (own * bs.pdf)) / pdf;
                bs.pdf = pdf;
                bs
            }
        };
        let bs = self.finish_sample(bs);
        (bs.weight.max_element() > 0.0 || bs.lobe.has(BsdfFlags::DELTA)).then_some(bs)
    }

    /// Mask probability and perturbed-frame factor of a sample.
    #[inline]
    fn finish_sample(&self, mut bs: BsdfSample) -> BsdfSample {
        if self.opacity < 1.0 {
            bs.pdf *= self.opacity;
        }
        if self.perturbation.is_some() {
            let s = self.perturbed_factor(bs.wi);
            bs.weight *= s;
            if s == 0.0 {
                bs.pdf = 0.0;
            }
        }
        bs
    }
}

/// The (at most two, one blend level) weighted components a material
/// resolves to at a hit, collected on the way down without allocating.
struct Resolved {
    components: [Option<(AnyBsdf, bool, f32)>; 2],
}

impl Resolved {
    /// Adds a component; nesting deeper than one blend is rejected at load time.
    fn push(&mut self, c: (AnyBsdf, bool, f32)) {
        if let Some(slot) = self.components.iter_mut().find(|s| s.is_none()) {
            *slot = Some(c);
        }
    }
}

impl Material {
    /// The plain BSDF of a leaf material at `uv`, or `None` for wrappers.
    fn leaf(&self, uv: Vec2) -> Option<AnyBsdf> {
        Some(match self {
            Material::SpongeCake(b) => AnyBsdf::SpongeCake(**b),
            Material::Fabric(f) => match f.bsdf(uv) {
                Ok(b) => AnyBsdf::Fabric(b),
                // Parameters are validated at load time; unreachable in practice.
                Err(_) => AnyBsdf::Diffuse(Diffuse {
                    reflectance: Rgb::ZERO,
                }),
            },
            Material::Diffuse { reflectance } => AnyBsdf::Diffuse(Diffuse {
                reflectance: reflectance.eval(uv),
            }),
            Material::Conductor {
                eta,
                k,
                specular_reflectance,
            } => AnyBsdf::Conductor(Conductor {
                eta: *eta,
                k: *k,
                specular_reflectance: specular_reflectance.eval(uv),
            }),
            Material::Dielectric {
                eta,
                specular_reflectance,
                specular_transmittance,
            } => AnyBsdf::Dielectric(Dielectric {
                eta: *eta,
                specular_reflectance: specular_reflectance.eval(uv),
                specular_transmittance: specular_transmittance.eval(uv),
            }),
            Material::ThinDielectric {
                eta,
                specular_reflectance,
                specular_transmittance,
            } => AnyBsdf::ThinDielectric(ThinDielectric {
                eta: *eta,
                specular_reflectance: specular_reflectance.eval(uv),
                specular_transmittance: specular_transmittance.eval(uv),
            }),
            Material::RoughConductor {
                roughness,
                eta,
                k,
                specular_reflectance,
            } => AnyBsdf::RoughConductor(RoughConductor {
                distr: roughness.at(uv),
                eta: *eta,
                k: *k,
                specular_reflectance: specular_reflectance.eval(uv),
            }),
            Material::RoughDielectric {
                roughness,
                eta,
                specular_reflectance,
                specular_transmittance,
            } => AnyBsdf::RoughDielectric(RoughDielectric {
                distr: roughness.at(uv),
                eta: *eta,
                specular_reflectance: specular_reflectance.eval(uv),
                specular_transmittance: specular_transmittance.eval(uv),
            }),
            Material::Plastic {
                eta,
                diffuse_reflectance,
                specular_reflectance,
                nonlinear,
                specular_sampling_weight,
            } => AnyBsdf::Plastic(Plastic {
                eta: *eta,
                diffuse_reflectance: diffuse_reflectance.eval(uv),
                specular_reflectance: specular_reflectance.eval(uv),
                fdr_int: crate::bsdf::plastic::fresnel_diffuse_reflectance(1.0 / *eta),
                specular_sampling_weight: *specular_sampling_weight,
                nonlinear: *nonlinear,
            }),
            Material::RoughPlastic {
                distr,
                eta,
                diffuse_reflectance,
                specular_reflectance,
                nonlinear,
                specular_sampling_weight,
                tables,
            } => AnyBsdf::RoughPlastic(RoughPlastic {
                distr: *distr,
                eta: *eta,
                diffuse_reflectance: diffuse_reflectance.eval(uv),
                specular_reflectance: specular_reflectance.eval(uv),
                specular_sampling_weight: *specular_sampling_weight,
                nonlinear: *nonlinear,
                tables: **tables,
            }),
            _ => return None,
        })
    }

    /// Resolves blend and two-sided levels into at most two components.
    fn components(
        &self,
        si: &SurfaceInteraction,
        frame: &Frame,
        wo: Vec3,
        flip: bool,
        weight: f32,
        out: &mut Resolved,
    ) {
        match self {
            Material::TwoSided { front, back } => {
                let back_side = frame.n.dot(wo) < 0.0;
                let m = if back_side { back } else { front };
                m.components(si, frame, wo, flip ^ back_side, weight, out);
            }
            Material::Blend {
                weight: w,
                first,
                second,
            } => {
                let w = w.eval_float(si.uv).clamp(0.0, 1.0);
                first.components(si, frame, wo, flip, weight * (1.0 - w), out);
                second.components(si, frame, wo, flip, weight * w, out);
            }
            // Mask and perturbations inside a blend are rejected at load time.
            Material::Mask { nested, .. }
            | Material::NormalMap { nested, .. }
            | Material::BumpMap { nested, .. } => {
                nested.components(si, frame, wo, flip, weight, out)
            }
            leaf => {
                let b = leaf.leaf(si.uv).unwrap_or(AnyBsdf::Diffuse(Diffuse {
                    reflectance: Rgb::ZERO,
                }));
                out.push((b, flip, weight));
            }
        }
    }

    /// Builds the BSDF at a hit; `wo` is the world direction toward the viewer.
    pub fn bsdf(&self, si: &SurfaceInteraction, wo: Vec3) -> ShadingBsdf {
        // Outer wrappers: masks and one normal or bump map.
        let mut m = self;
        let mut opacity = 1.0f32;
        let mut frame = si.sh_frame;
        let mut perturbation = None;
        loop {
            match m {
                Material::Mask { opacity: o, nested } => {
                    opacity *= o.eval_float(si.uv).clamp(0.0, 1.0);
                    m = nested;
                }
                Material::NormalMap {
                    normalmap,
                    flip_invalid_normals,
                    use_shadowing_function,
                    nested,
                } => {
                    let n = normalmap.eval(si.uv) * 2.0 - Vec3::ONE;
                    let (f, p) = perturbed_frame(
                        &si.sh_frame,
                        n,
                        None,
                        si.sh_frame.to_local(wo),
                        *flip_invalid_normals,
                        *use_shadowing_function,
                    );
                    frame = f;
                    perturbation = Some(p);
                    m = nested;
                }
                Material::BumpMap {
                    height,
                    scale,
                    flip_invalid_normals,
                    use_shadowing_function,
                    nested,
                } => {
                    let g = height.eval_float_grad(si.uv) * *scale;
                    let n = si.sh_frame.n;
                    let dp_du = si.dp_du + n * (g.x - n.dot(si.dp_du));
                    let dp_dv = si.dp_dv + n * (g.y - n.dot(si.dp_dv));
                    let mut nw = dp_du.cross(dp_dv).normalize_or_zero();
                    if nw == Vec3::ZERO {
                        nw = n;
                    }
                    if si.n.dot(nw) < 0.0 {
                        nw = -nw;
                    }
                    let nl = si.sh_frame.to_local(nw);
                    let tangent = si.sh_frame.to_local(si.dp_du);
                    let (f, p) = perturbed_frame(
                        &si.sh_frame,
                        nl,
                        Some(tangent),
                        si.sh_frame.to_local(wo),
                        *flip_invalid_normals,
                        *use_shadowing_function,
                    );
                    frame = f;
                    perturbation = Some(p);
                    m = nested;
                }
                _ => break,
            }
        }
        let mut r = Resolved {
            components: [None, None],
        };
        m.components(si, &frame, wo, false, 1.0, &mut r);
        let mut sb = match r.components {
            [Some((b, flip, _)), None] => ShadingBsdf::single(b, frame, flip),
            [Some((b0, f0, _)), Some((b1, f1, w1))] => ShadingBsdf {
                second: Some((b1, f1, w1)),
                ..ShadingBsdf::single(b0, frame, f0)
            },
            _ => ShadingBsdf::single(
                AnyBsdf::Diffuse(Diffuse {
                    reflectance: Rgb::ZERO,
                }),
                frame,
                false,
            ),
        };
        sb.opacity = opacity;
        sb.perturbation = perturbation;
        sb
    }
}

/// The perturbed world frame around local normal `n` (unnormalised) of `base`,
/// Mitsuba's `normalmap`/`bumpmap` `frame()`: flip of invalid normals against
/// the local `wo`, tangent from local x (normal map) or `tangent` (bump map).
fn perturbed_frame(
    base: &Frame,
    n: Vec3,
    tangent: Option<Vec3>,
    wo_local: Vec3,
    flip_invalid: bool,
    shadowing: bool,
) -> (Frame, Perturbation) {
    let mut n = n;
    if flip_invalid && wo_local.z * wo_local.dot(n) <= 0.0 {
        n = Vec3::new(-n.x, -n.y, n.z);
    }
    let n = n.normalize_or_zero();
    let n = if n == Vec3::ZERO { Vec3::Z } else { n };
    let t = tangent.unwrap_or(Vec3::X);
    let local = Frame::from_normal_tangent(n, t);
    let frame = Frame {
        s: base.to_world(local.s),
        t: base.to_world(local.t),
        n: base.to_world(local.n),
    };
    (
        frame,
        Perturbation {
            base: *base,
            n_local: n,
            shadowing,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si() -> SurfaceInteraction {
        SurfaceInteraction {
            p: Vec3::ZERO,
            t: 1.0,
            n: Vec3::Z,
            sh_frame: Frame {
                s: Vec3::X,
                t: Vec3::Y,
                n: Vec3::Z,
            },
            uv: Vec2::new(0.3, 0.4),
            dp_du: Vec3::X,
            dp_dv: Vec3::Y,
            shape: 0,
            prim: 0,
        }
    }

    fn diffuse(r: f32) -> Box<Material> {
        Box::new(Material::Diffuse {
            reflectance: Texture::Constant(Rgb::splat(r)),
        })
    }

    /// Blend: eval is the weighted sum; sampled weights equal eval/pdf; the
    /// sampled albedo equals the blend of albedos (white furnace of the mixture).
    #[test]
    fn blend_and_mask_consistency() {
        let rc = Box::new(Material::RoughConductor {
            roughness: Roughness {
                kind: MicrofacetType::Ggx,
                alpha_u: Texture::Constant(Rgb::splat(0.3)),
                alpha_v: Texture::Constant(Rgb::splat(0.3)),
                sample_visible: true,
            },
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Texture::Constant(Rgb::ONE),
        });
        let blend = Material::Blend {
            weight: Texture::Constant(Rgb::splat(0.3)),
            first: diffuse(0.8),
            second: rc,
        };
        let masked = Material::Mask {
            opacity: Texture::Constant(Rgb::splat(0.6)),
            nested: Box::new(blend.clone()),
        };
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        for (m, opacity) in [(&blend, 1.0f32), (&masked, 0.6)] {
            let b = m.bsdf(&si(), wo);
            let mut rng = crate::math::Pcg32::new(1, 2);
            let (mut sum, mut nulls, n) = (0.0f64, 0usize, 200_000);
            for _ in 0..n {
                let s = b.sample(
                    wo,
                    rng.next_f32(),
                    Vec2::new(rng.next_f32(), rng.next_f32()),
                );
                let Some(s) = s else { continue };
                if s.lobe == BsdfFlags::NULL {
                    assert_eq!(s.wi, -wo);
                    nulls += 1;
                    continue;
                }
                let (f, p) = b.eval_pdf(wo, s.wi);
                assert!((p - s.pdf).abs() <= 1e-3 * p, "{p} vs {}", s.pdf);
                assert!(
                    (f / p - s.weight).abs().max_element() <= 1e-3 * s.weight.max_element() + 1e-6,
                    "{} vs {}",
                    f / p,
                    s.weight
                );
                sum += s.weight.x as f64;
            }
            let frac_null = nulls as f64 / n as f64;
            assert!(
                (frac_null - (1.0 - opacity as f64)).abs() < 5e-3,
                "{frac_null}"
            );
            // Albedo of the opaque part: 0.7·0.8 + 0.3·A(rough mirror).
            let mirror = RoughConductor {
                distr: Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true),
                eta: Rgb::ZERO,
                k: Rgb::ONE,
                specular_reflectance: Rgb::ONE,
            };
            let a = crate::bsdf::testing::checks::albedo_by_sampling(&mirror, wo, 9, 400_000);
            let albedo = sum / n as f64 / opacity as f64;
            let expected = 0.7 * 0.8 + 0.3 * a.mean.x as f64;
            assert!((albedo - expected).abs() < 5e-3, "{albedo} vs {expected}");
        }
    }

    /// Normal map: a flat map (0.5, 0.5, 1) leaves the BSDF unchanged; a
    /// tilted one tilts the diffuse lobe and applies the terminator term.
    #[test]
    fn normalmap_frame() {
        let flat = Material::NormalMap {
            normalmap: Texture::Constant(Rgb::new(0.5, 0.5, 1.0)),
            flip_invalid_normals: true,
            use_shadowing_function: true,
            nested: diffuse(0.5),
        };
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        let wi = Vec3::new(-0.5, 0.1, 0.6).normalize();
        let (f, _) = flat.bsdf(&si(), wo).eval_pdf(wo, wi);
        assert!((f.x - 0.5 / std::f32::consts::PI * wi.z).abs() < 1e-6);
        let n = Vec3::new(0.4, 0.0, 1.0).normalize();
        let tilted = Material::NormalMap {
            normalmap: Texture::Constant((n + Vec3::ONE) * 0.5),
            flip_invalid_normals: true,
            use_shadowing_function: false,
            nested: diffuse(0.5),
        };
        let b = tilted.bsdf(&si(), wo);
        let (f, _) = b.eval_pdf(wo, wi);
        assert!(
            (f.x - 0.5 / std::f32::consts::PI * wi.dot(n)).abs() < 1e-5,
            "{f}"
        );
        // Below the tilted frame but above the base: 0.
        let wi2 = Vec3::new(-0.95, 0.0, 0.1).normalize();
        assert_eq!(b.eval_pdf(wo, wi2).0, Rgb::ZERO);
        let t = shadow_terminator(n, wi);
        assert!(t < 1.0 && t > 0.9);
        assert_eq!(shadow_terminator(Vec3::Z, wi), 1.0);
    }
    /// `eval` and `pdf` of materials built as the loader builds them agree with
    /// Mitsuba 3.9.1 (`scalar_rgb`, `BSDF.eval_pdf`) at fixed direction pairs to
    /// 1e-3 relative: the microfacet terms, the rough-plastic tables (`t(μ)`,
    /// `R_int`), the nonlinear term and the lobe-selection weights.
    #[test]
    #[allow(clippy::excessive_precision)] // Mitsuba's printed values, kept as printed
    fn matches_mitsuba_values() {
        type Row = ([f32; 3], f32);
        #[rustfmt::skip]
        let expected: [(&str, [Row; 4]); 6] = [
        ("rp_beck", [([3.669164330e-02, 9.099860489e-02, 2.267659903e-01], 0.27472326159477234), ([1.709433459e-02, 5.128300190e-02, 1.367546767e-01], 0.13633114099502563), ([6.300610304e-02, 1.240808144e-01, 2.767675817e-01], 0.3601192235946655), ([1.602976397e-02, 4.808929190e-02, 1.282381117e-01], 0.14910505712032318)]),
        ("rp_ggx_nl", [([3.160367161e-02, 5.843885243e-02, 1.540502012e-01], 0.30394601821899414), ([2.567885257e-02, 4.264406487e-02, 1.030896083e-01], 0.22258096933364868), ([3.612839803e-02, 6.653570384e-02, 1.748742163e-01], 0.3415655493736267), ([8.978334256e-03, 2.433446608e-02, 7.904699445e-02], 0.15068471431732178)]),
        ("rc_ggx_aniso", [([5.109941959e-01, 5.053445697e-01, 5.059610009e-01], 0.5518653392791748), ([5.269403104e-03, 5.209805444e-03, 5.224843044e-03], 0.005866378545761108), ([4.267773032e-02, 4.220663384e-02, 4.225747660e-02], 0.045987896621227264), ([3.841950384e-04, 3.798868274e-04, 3.804462613e-04], 0.0004419762990437448)]),
        ("rc_beck", [([6.410006881e-01, 4.173019230e-01, 3.439138532e-01], 0.6733880043029785), ([2.573915422e-01, 1.692633778e-01, 1.427508444e-01], 0.2717496454715729), ([6.857079864e-01, 4.464140236e-01, 3.677364886e-01], 0.7202695608139038), ([1.400020206e-03, 9.121429757e-04, 7.557262434e-04], 0.0014726488152518868)]),
        ("rd_ggx", [([1.740555465e-02, 1.740555465e-02, 1.740555465e-02], 0.03920948877930641), ([2.074370719e-02, 2.074370719e-02, 2.074370719e-02], 0.047009121626615524), ([5.934100226e-02, 5.934100226e-02, 5.934100226e-02], 0.13347460329532623), ([0.000000000e+00, 0.000000000e+00, 0.000000000e+00], 0.0)]),
        ("pl_nl", [([1.751769334e-01, 2.620077506e-02, 1.227829512e-02], 0.2502218782901764), ([1.104258746e-01, 1.651612110e-02, 7.739840075e-03], 0.13240982592105865), ([1.969510168e-01, 2.945747226e-02, 1.380445901e-02], 0.2810452878475189), ([1.037015170e-01, 1.551037654e-02, 7.268524729e-03], 0.1476450115442276)]),
        ];
        let pairs = [
            (Vec3::new(0.3, 0.1, 0.9), Vec3::new(-0.4, 0.2, 0.8)),
            (Vec3::new(0.8, -0.2, 0.3), Vec3::new(-0.5, 0.5, 0.6)),
            (Vec3::new(0.1, 0.0, 1.0), Vec3::new(0.2, 0.0, 0.98)),
            (Vec3::new(0.6, 0.3, 0.5), Vec3::new(0.1, -0.6, 0.4)),
        ];
        let c = |v: f32| Texture::Constant(Rgb::splat(v));
        let rough = |kind, au: f32, av: f32| Roughness {
            kind,
            alpha_u: c(au),
            alpha_v: c(av),
            sample_visible: true,
        };
        let air = 1.000277f32;
        let blue = Texture::Constant(Rgb::new(0.1, 0.3, 0.8));
        let red = Texture::Constant(Rgb::new(0.8, 0.2, 0.1));
        let rp = |kind, alpha: f32, nonlinear| Material::RoughPlastic {
            distr: Microfacet::new(kind, alpha, alpha, true),
            eta: 1.49 / air,
            diffuse_reflectance: blue.clone(),
            specular_reflectance: c(1.0),
            nonlinear,
            specular_sampling_weight: 1.0 / (0.4 + 1.0),
            tables: Box::new(CoatingTables::new(kind, alpha, 1.49 / air)),
        };
        let (al, cu) = (
            crate::bsdf::conductor::conductor_preset("Al").unwrap(),
            crate::bsdf::conductor::conductor_preset("Cu").unwrap(),
        );
        let materials = [
            rp(MicrofacetType::Beckmann, 0.1, false),
            rp(MicrofacetType::Ggx, 0.3, true),
            Material::RoughConductor {
                roughness: rough(MicrofacetType::Ggx, 0.05, 0.35),
                eta: al.0,
                k: al.1,
                specular_reflectance: c(1.0),
            },
            Material::RoughConductor {
                roughness: rough(MicrofacetType::Beckmann, 0.3, 0.3),
                eta: cu.0,
                k: cu.1,
                specular_reflectance: c(1.0),
            },
            Material::RoughDielectric {
                roughness: rough(MicrofacetType::Ggx, 0.15, 0.15),
                eta: 1.5 / air,
                specular_reflectance: c(1.0),
                specular_transmittance: c(1.0),
            },
            Material::Plastic {
                eta: 1.49 / air,
                diffuse_reflectance: red.clone(),
                specular_reflectance: c(1.0),
                nonlinear: true,
                specular_sampling_weight: 1.0 / (1.1 / 3.0 + 1.0),
            },
        ];
        for ((name, rows), m) in expected.iter().zip(&materials) {
            for ((wo, wi), (f_mi, p_mi)) in pairs.iter().zip(rows) {
                let (wo, mut wi) = (wo.normalize(), wi.normalize());
                if name.starts_with("rd") {
                    wi.z = -wi.z;
                }
                let (f, p) = m.bsdf(&si(), wo).eval_pdf(wo, wi);
                let close = |a: f32, b: f32| (a - b).abs() <= 1e-3 * b.abs() + 1e-7;
                assert!(
                    close(p, *p_mi),
                    "{name} wo {wo} wi {wi}: pdf {p} vs Mitsuba {p_mi}"
                );
                for k in 0..3 {
                    assert!(
                        close(f[k], f_mi[k]),
                        "{name} wo {wo} wi {wi}: eval {f} vs Mitsuba {f_mi:?}"
                    );
                }
            }
        }
    }
}
