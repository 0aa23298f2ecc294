//! Blended BSDF (Mitsuba `blendbsdf`): `(1 − w)·first + w·second`, with the
//! weight `w` a float or a texture clipped to [0, 1].
//!
//! Sampling as Mitsuba 3.9.1: the first BSDF with probability `1 − w` (the
//! lobe number rescaled to [0, 1)), the second otherwise; a continuous
//! sample's pdf and weight are those of the mixture,
//! `pdf = own·p_own + (1 − own)·p_other`, `weight = f_mix·|cos θi| / pdf`;
//! a delta sample keeps its weight and has its pdf scaled by `own` (the
//! other BSDF has no mass on a delta direction). Either child may be any
//! BSDF, a wrapper included, to any depth.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `weight` | float or texture | required | weight of the second BSDF (luminance of a texture) |
//! | (nested) | bsdf | required | exactly two BSDFs |
//!
//! **Where Mitsuba 3.9.1 differs.** Its `blendbsdf` gives a *delta* sample
//! the pdf `own·1 + (1 − own)·p_other` and the weight
//! `(1 − own)·f_other·|cos θi| / pdf`: the other child's value in the delta
//! direction is counted again, although that child's own samples already
//! count it. This creates energy: `blendbsdf(0.5; diffuse 0.8, conductor
//! with specular_reflectance 0)` in a white furnace (constant environment of
//! radiance 1, `path`) renders 0.4956 in Mitsuba 3.9.1, where the exact
//! value, and Mitsuba's own `diffuse 0.4`, give 0.400 (ours: 0.4003 at 1024
//! spp). Mitsuba is therefore no reference for a blend of a smooth (delta)
//! BSDF with a continuous one; the reference scene `nested_wrappers` blends
//! only continuous BSDFs, and `shading::tests::blend_with_a_delta_child_keeps_energy`
//! checks the delta case against the exact albedo. Blends of continuous
//! children agree with Mitsuba in expectation (both use the mixture pdf).
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/blendbsdf.cpp`.
//!
//! ```xml
//! <bsdf type="blendbsdf">
//!     <float name="weight" value="0.3"/>
//!     <bsdf type="diffuse"/>
//!     <bsdf type="roughconductor"/>
//! </bsdf>
//! ```

use super::shading::{Hit, HitTree, NodeRef, Wrapper};
use super::{BsdfFlags, BsdfSample, Material, WrapperPlugin};
use crate::error::SceneError;
use crate::loader::{float_param, nested_bsdfs, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// The scene-lifetime `blendbsdf`.
#[derive(Clone, Debug)]
pub struct BlendBsdf {
    /// Weight of `second` (clipped to [0, 1]).
    pub weight: Texture,
    /// Weighted by `1 − weight`.
    pub first: Box<Material>,
    /// Weighted by `weight`.
    pub second: Box<Material>,
}

impl BlendBsdf {
    /// `<bsdf type="blendbsdf">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        if !p.has("weight") && p.named_child("weight").is_none() {
            return Err(SceneError::missing_property(
                node.loc.clone(),
                "blendbsdf",
                "weight",
                "a float or texture",
            ));
        }
        let weight = float_param(b, p, "weight", 0.5)?;
        let kids = nested_bsdfs(p, 2)?;
        Ok(Self {
            weight,
            first: Box::new(b.material(kids[0])?),
            second: Box::new(b.material(kids[1])?),
        })
    }
}

impl WrapperPlugin for BlendBsdf {
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
        let weight = self.weight.eval_float(hit.si.uv).clamp(0.0, 1.0);
        let first = self.first.add_to(tree, hit);
        let second = self.second.add_to(tree, hit);
        tree.wrapper(Wrapper::Blend(BlendNode {
            weight,
            first,
            second,
        }))
    }

    fn stochastic(&self) -> bool {
        self.first.stochastic() || self.second.stochastic()
    }

    fn lobes(&self) -> BsdfFlags {
        self.first.lobes().union(self.second.lobes())
    }
}

/// A blend at a hit.
#[derive(Clone, Copy, Debug)]
pub struct BlendNode {
    /// Weight `w` of `second`, in [0, 1].
    pub weight: f32,
    /// Weighted by `1 − w`.
    pub first: NodeRef,
    /// Weighted by `w`.
    pub second: NodeRef,
}

impl BlendNode {
    /// The weighted sums of the children's values and densities.
    #[inline]
    pub fn eval_pdf(&self, tree: &HitTree, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let w = self.weight;
        let (f0, p0) = tree.eval_pdf(self.first, wo, wi);
        let (f1, p1) = tree.eval_pdf(self.second, wo, wi);
        (f0 * (1.0 - w) + f1 * w, p0 * (1.0 - w) + p1 * w)
    }

    /// `(1 − w)·T_first + w·T_second` ([`crate::bsdf::null_transmission`]).
    #[inline]
    pub fn null_transmission(&self, tree: &HitTree, wo: Vec3) -> Rgb {
        let w = self.weight;
        tree.null_transmission(self.first, wo) * (1.0 - w)
            + tree.null_transmission(self.second, wo) * w
    }

    /// One child sampled, the sample's pdf and weight those of the mixture.
    #[inline]
    pub fn sample(&self, tree: &HitTree, wo: Vec3, u1: f32, u: Vec2) -> Option<BsdfSample> {
        let w = self.weight;
        let (mut bs, other, own) = if u1 > w {
            let bs = tree.sample(self.first, wo, (u1 - w) / (1.0 - w), u)?;
            (bs, self.second, 1.0 - w)
        } else {
            let bs = tree.sample(self.second, wo, u1 / w, u)?;
            (bs, self.first, w)
        };
        if bs.lobe.has(BsdfFlags::DELTA) {
            // The other component has no mass on a delta direction.
            bs.pdf *= own;
            return Some(bs);
        }
        let (f_other, p_other) = tree.eval_pdf(other, wo, bs.wi);
        let pdf = own * bs.pdf + (1.0 - own) * p_other;
        if !(pdf > 0.0) {
            return None;
        }
        bs.weight = (f_other * (1.0 - own) + bs.weight * (own * bs.pdf)) / pdf;
        bs.pdf = pdf;
        Some(bs)
    }
}
