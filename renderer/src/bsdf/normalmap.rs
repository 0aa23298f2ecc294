//! Normal map (Mitsuba `normalmap`): the nested BSDF in the frame of a
//! tangent-space normal `n' = normalize(2·rgb − 1)` given in the frame it
//! is nested in; [`PerturbedNode`] (shared with [`super::bumpmap`]) holds
//! the rules.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `normalmap` | texture | required | the normal map (use `raw = true` on a bitmap) |
//! | `flip_invalid_normals` | boolean | true | mirror normals that face away from `wo` |
//! | `use_shadowing_function` | boolean | true | Estevez et al.'s terminator term |
//! | (nested) | bsdf | required | the perturbed BSDF (any BSDF or wrapper) |
//!
//! As Mitsuba's `normalmap.cpp`/`bumpmap.cpp`: if `flip_invalid_normals`
//! and `wo` lies on different sides of `n'` and the unperturbed normal,
//! `(n'x, n'y)` are negated; the result is 0 when `wi` lies on different
//! sides of the two frames; with `use_shadowing_function` it is multiplied
//! by the terminator term `2/(1 + √(1 + α² tan²θi))`,
//! `α² = min(1, tan²θ(n')/8)` (Estevez, Kulla et al., "A microfacet-based
//! shadowing function to solve the bump terminator problem", Ray Tracing
//! Gems, 2019, ch. 12, eq. 4–5), `θi` in the unperturbed frame. The
//! perturbed tangent is the unperturbed one projected (Mitsuba 3.9.1 mixes a
//! local normal with a world `dp_du` there; for isotropic nested BSDFs, the
//! only ones that are affected by nothing but `n'`, both agree).
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/normalmap.cpp`.
//!
//! ```xml
//! <bsdf type="normalmap">
//!     <texture type="bitmap" name="normalmap">
//!         <string name="filename" value="bumps_normal.png"/><boolean name="raw" value="true"/>
//!     </texture>
//!     <bsdf type="diffuse"/>
//! </bsdf>
//! ```

use super::shading::{Hit, HitFrame, HitTree, NodeRef, Wrapper};
use super::{BsdfFlags, BsdfSample, Material, WrapperPlugin};
use crate::error::SceneError;
use crate::loader::{nested_bsdfs, Builder};
use crate::math::{Frame, Rgb};
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The scene-lifetime `normalmap`.
#[derive(Clone, Debug)]
pub struct NormalMap {
    /// The normal map (`2·rgb − 1`).
    pub normalmap: Texture,
    /// Invalid normals and the terminator term.
    pub options: FrameOptions,
    /// The perturbed BSDF.
    pub nested: Box<Material>,
}

impl NormalMap {
    /// `<bsdf type="normalmap">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let Some(tex) = p.named_child("normalmap") else {
            return Err(SceneError::missing_property(
                node.loc.clone(),
                "normalmap",
                "normalmap",
                "a texture",
            ));
        };
        if tex.tag != "texture" {
            return Err(SceneError::wrong_type(
                p.loc_of("normalmap"),
                "normalmap",
                "texture",
                tex.tag.clone(),
            ));
        }
        let normalmap = b.texture(tex)?;
        let kid = nested_bsdfs(p, 1)?[0];
        Ok(Self {
            normalmap,
            options: FrameOptions::from_props(p)?,
            nested: Box::new(b.material(kid)?),
        })
    }
}

impl WrapperPlugin for NormalMap {
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
        let base = hit.frame.frame;
        let n = self.normalmap.eval(hit.si.uv) * 2.0 - Vec3::ONE;
        PerturbedNode::new(&base, n, None, base.to_local(hit.wo), self.options).add_to(
            tree,
            hit,
            &self.nested,
        )
    }

    fn stochastic(&self) -> bool {
        self.nested.stochastic()
    }

    fn lobes(&self) -> BsdfFlags {
        self.nested.lobes()
    }
}

/// The options `normalmap` and `bumpmap` share.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameOptions {
    /// Mirror normals that face away from `wo`.
    pub flip_invalid_normals: bool,
    /// Estevez et al.'s terminator term.
    pub use_shadowing_function: bool,
}

impl FrameOptions {
    /// `flip_invalid_normals` and `use_shadowing_function` (both true).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            flip_invalid_normals: p.bool("flip_invalid_normals", true)?,
            use_shadowing_function: p.bool("use_shadowing_function", true)?,
        })
    }
}

/// Estevez et al.'s shadowing term for perturbed normal `n` and direction
/// `w`, both in the unperturbed frame.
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

/// A normal- or bump-mapped frame at a hit, over its nested subtree.
#[derive(Clone, Copy, Debug)]
pub struct PerturbedNode {
    /// The unperturbed (parent's) world frame.
    pub base: Frame,
    /// The perturbed world frame the nested subtree lives in.
    pub frame: Frame,
    /// The perturbed normal in `base`'s local coordinates.
    pub n_local: Vec3,
    /// Apply the terminator term.
    pub shadowing: bool,
    /// The perturbed subtree.
    pub nested: NodeRef,
}

impl PerturbedNode {
    /// The frame around local normal `n` (unnormalised) of `base`,
    /// Mitsuba's `normalmap`/`bumpmap` `frame()`: flip of invalid normals
    /// against the local `wo`, tangent from local x (normal map) or
    /// `tangent` (bump map). `nested` is to be set by the caller.
    pub fn new(
        base: &Frame,
        n: Vec3,
        tangent: Option<Vec3>,
        wo_local: Vec3,
        options: FrameOptions,
    ) -> Self {
        let mut n = n;
        if options.flip_invalid_normals && wo_local.z * wo_local.dot(n) <= 0.0 {
            n = Vec3::new(-n.x, -n.y, n.z);
        }
        let n = n.normalize_or_zero();
        let n = if n == Vec3::ZERO { Vec3::Z } else { n };
        let t = tangent.unwrap_or(Vec3::X);
        let local = Frame::from_normal_tangent(n, t);
        Self {
            base: *base,
            frame: Frame {
                s: base.to_world(local.s),
                t: base.to_world(local.t),
                n: base.to_world(local.n),
            },
            n_local: n,
            shadowing: options.use_shadowing_function,
            nested: NodeRef::Leaf(0),
        }
    }

    /// Adds this node over `nested`, built in the perturbed frame, to `tree`.
    pub fn add_to(self, tree: &mut HitTree, hit: Hit, nested: &Material) -> NodeRef {
        let inner = HitFrame {
            frame: self.frame,
            ..hit.frame
        };
        let nested = nested.add_to(tree, hit.with_frame(inner));
        tree.wrapper(Wrapper::Perturbed(PerturbedNode { nested, ..self }))
    }

    /// The side test and terminator factor for world `wi`.
    #[inline]
    fn factor(&self, wi: Vec3) -> f32 {
        let base = self.base.to_local(wi);
        if base.z * self.frame.to_local(wi).z <= 0.0 {
            0.0
        } else if self.shadowing {
            shadow_terminator(self.n_local, base)
        } else {
            1.0
        }
    }

    /// The nested values times the factor (0 with a zero pdf across the frames).
    #[inline]
    pub fn eval_pdf(&self, tree: &HitTree, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let s = self.factor(wi);
        if s == 0.0 {
            return (Rgb::ZERO, 0.0);
        }
        let (f, p) = tree.eval_pdf(self.nested, wo, wi);
        (f * s, p)
    }

    /// `T_nested` times the factor for `−wo` ([`crate::bsdf::null_transmission`]).
    #[inline]
    pub fn null_transmission(&self, tree: &HitTree, wo: Vec3) -> Rgb {
        let s = self.factor(-wo);
        if s == 0.0 {
            return Rgb::ZERO;
        }
        tree.null_transmission(self.nested, wo) * s
    }

    /// The nested sample, its weight times the factor.
    #[inline]
    pub fn sample(&self, tree: &HitTree, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let mut bs = tree.sample(self.nested, wo, u_lobe, u)?;
        let s = self.factor(bs.wi);
        bs.weight *= s;
        if s == 0.0 {
            bs.pdf = 0.0;
        }
        Some(bs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::shading::tests::{diffuse, si};

    /// Normal map: a flat map (0.5, 0.5, 1) leaves the BSDF unchanged; a
    /// tilted one tilts the diffuse lobe and applies the terminator term.
    #[test]
    fn normalmap_frame() {
        let flat = Material::NormalMap(NormalMap {
            normalmap: Texture::Constant(Rgb::new(0.5, 0.5, 1.0)),
            options: FrameOptions {
                flip_invalid_normals: true,
                use_shadowing_function: true,
            },
            nested: diffuse(0.5),
        });
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        let wi = Vec3::new(-0.5, 0.1, 0.6).normalize();
        let (f, _) = flat.bsdf(&si(), wo).eval_pdf(wo, wi);
        assert!((f.x - 0.5 / std::f32::consts::PI * wi.z).abs() < 1e-6);
        let n = Vec3::new(0.4, 0.0, 1.0).normalize();
        let tilted = Material::NormalMap(NormalMap {
            normalmap: Texture::Constant((n + Vec3::ONE) * 0.5),
            options: FrameOptions {
                flip_invalid_normals: true,
                use_shadowing_function: false,
            },
            nested: diffuse(0.5),
        });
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
}
