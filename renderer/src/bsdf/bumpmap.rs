//! Bump map (Mitsuba `bumpmap`): the nested BSDF in the frame of the
//! displaced surface `p + s·h(u, v)·n`. With `g = s·∇h`,
//! `dp_du' = dp_du + n·(g_u − n·dp_du)` (likewise for v) and
//! `n' = normalize(dp_du' × dp_dv')`, turned to the geometric normal's side;
//! the frame rules (invalid normals, side test, terminator term) are the
//! normal map's ([`super::normalmap`]), with the tangent along `dp_du`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | (nested) | texture | required | the height `h`, a float texture (gradient of its luminance) |
//! | `scale` | float | 1 | height multiplier `s` |
//! | `flip_invalid_normals` | boolean | true | mirror normals that face away from `wo` |
//! | `use_shadowing_function` | boolean | true | Estevez et al.'s terminator term |
//! | (nested) | bsdf | required | the perturbed BSDF (any BSDF or wrapper) |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/bumpmap.cpp`.
//!
//! ```xml
//! <bsdf type="bumpmap">
//!     <texture type="bitmap"><string name="filename" value="height.png"/><boolean name="raw" value="true"/></texture>
//!     <float name="scale" value="0.15"/>
//!     <bsdf type="roughplastic"/>
//! </bsdf>
//! ```

use super::normalmap::{FrameOptions, PerturbedNode};
use super::shading::{Hit, HitTree, NodeRef};
use super::{BsdfFlags, Material, WrapperPlugin};
use crate::error::SceneError;
use crate::loader::{nested_bsdfs, Builder};
use crate::texture::Texture;
use crate::xml::Props;
use glam::Vec3;

/// The scene-lifetime `bumpmap`.
#[derive(Clone, Debug)]
pub struct BumpMap {
    /// Height (a float texture).
    pub height: Texture,
    /// Height multiplier.
    pub scale: f32,
    /// Invalid normals and the terminator term.
    pub options: FrameOptions,
    /// The perturbed BSDF.
    pub nested: Box<Material>,
}

impl BumpMap {
    /// `<bsdf type="bumpmap">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let texs = p.children_of("texture");
        let [tex] = texs.as_slice() else {
            return Err(SceneError::invalid(
                node.loc.clone(),
                format!(
                    "bumpmap expects exactly one nested <texture>, found {}",
                    texs.len()
                ),
            ));
        };
        let height = b.texture(tex)?;
        let kid = nested_bsdfs(p, 1)?[0];
        Ok(Self {
            height,
            nested: Box::new(b.material(kid)?),
            scale: p.float("scale", 1.0)?,
            options: FrameOptions::from_props(p)?,
        })
    }
}

impl WrapperPlugin for BumpMap {
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
        let (si, base) = (hit.si, hit.frame.frame);
        let g = self.height.eval_float_grad(si.uv) * self.scale;
        let n = base.n;
        let dp_du = si.dp_du + n * (g.x - n.dot(si.dp_du));
        let dp_dv = si.dp_dv + n * (g.y - n.dot(si.dp_dv));
        let mut nw = dp_du.cross(dp_dv).normalize_or_zero();
        if nw == Vec3::ZERO {
            nw = n;
        }
        // the geometric normal, mirrored with the frame on a back side
        let geometric = if hit.frame.flipped { -si.n } else { si.n };
        if geometric.dot(nw) < 0.0 {
            nw = -nw;
        }
        PerturbedNode::new(
            &base,
            base.to_local(nw),
            Some(base.to_local(si.dp_du)),
            base.to_local(hit.wo),
            self.options,
        )
        .add_to(tree, hit, &self.nested)
    }

    fn stochastic(&self) -> bool {
        self.nested.stochastic()
    }

    fn lobes(&self) -> BsdfFlags {
        self.nested.lobes()
    }
}
