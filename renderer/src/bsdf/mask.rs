//! Opacity mask (Mitsuba `mask`): `opacity·nested`; with probability
//! `1 − opacity` the ray passes through unchanged (a [`BsdfFlags::NULL`]
//! lobe of weight 1, pdf `1 − opacity`), otherwise the nested BSDF is
//! sampled (lobe number rescaled) and its pdf scaled by the opacity. The
//! nested BSDF may be any BSDF or wrapper.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `opacity` | float or texture | 0.5 | opacity, clipped to [0, 1] (luminance of a texture) |
//! | (nested) | bsdf | required | the opaque part |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/mask.cpp`.
//!
//! ```xml
//! <bsdf type="mask">
//!     <texture type="bitmap" name="opacity"><string name="filename" value="leaf.png"/></texture>
//!     <bsdf type="twosided"><bsdf type="diffuse"/></bsdf>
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

/// The scene-lifetime `mask`.
#[derive(Clone, Debug)]
pub struct Mask {
    /// Opacity (clipped to [0, 1]).
    pub opacity: Texture,
    /// The opaque part.
    pub nested: Box<Material>,
}

impl Mask {
    /// `<bsdf type="mask">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let opacity = float_param(b, p, "opacity", 0.5)?;
        let kid = nested_bsdfs(p, 1)?[0];
        Ok(Self {
            opacity,
            nested: Box::new(b.material(kid)?),
        })
    }
}

impl WrapperPlugin for Mask {
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
        let opacity = self.opacity.eval_float(hit.si.uv).clamp(0.0, 1.0);
        let nested = self.nested.add_to(tree, hit);
        tree.wrapper(Wrapper::Mask(MaskNode { opacity, nested }))
    }

    fn stochastic(&self) -> bool {
        self.nested.stochastic()
    }

    fn lobes(&self) -> BsdfFlags {
        self.nested.lobes().union(BsdfFlags::NULL)
    }
}

/// A mask at a hit.
#[derive(Clone, Copy, Debug)]
pub struct MaskNode {
    /// Opacity in [0, 1].
    pub opacity: f32,
    /// The opaque part.
    pub nested: NodeRef,
}

impl MaskNode {
    /// The nested values and density times the opacity.
    #[inline]
    pub fn eval_pdf(&self, tree: &HitTree, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let (f, p) = tree.eval_pdf(self.nested, wo, wi);
        (f * self.opacity, p * self.opacity)
    }

    /// `(1 − opacity) + opacity·T_nested` ([`crate::bsdf::null_transmission`]).
    #[inline]
    pub fn null_transmission(&self, tree: &HitTree, wo: Vec3) -> Rgb {
        Rgb::splat(1.0 - self.opacity) + tree.null_transmission(self.nested, wo) * self.opacity
    }

    /// Pass through with probability `1 − opacity`, else the nested BSDF.
    #[inline]
    pub fn sample(&self, tree: &HitTree, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let mut u1 = u_lobe;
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
        let mut bs = tree.sample(self.nested, wo, u1, u)?;
        if self.opacity < 1.0 {
            bs.pdf *= self.opacity;
        }
        Some(bs)
    }
}
