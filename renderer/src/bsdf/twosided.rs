//! Two-sided BSDF (Mitsuba `twosided`): a one-sided BSDF on both sides, or a
//! different one per side. The side is chosen by the sign of `wo` in the
//! shading frame; on the back side the nested BSDF sees `wo` and `wi` with
//! local `z` negated (its frame's normal is mirrored).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | (nested) | bsdf | required | one BSDF for both sides, or two: the front (shading-normal side) then the back |
//!
//! As Mitsuba 3.9.1, a nested BSDF with a transmission lobe (dielectrics,
//! `mask`, `null`, `spongecake`, `fabric`, ...) is an error: it would be
//! ambiguous which side light leaves from. Anything else nests, `twosided`,
//! `blendbsdf`, `normalmap` and `bumpmap` included.
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/bsdfs/twosided.cpp`.
//!
//! ```xml
//! <bsdf type="twosided">
//!     <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
//!     <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.1, 0.8"/></bsdf>
//! </bsdf>
//! ```

use super::shading::{Hit, HitFrame, HitTree, NodeRef};
use super::{BsdfFlags, Material, WrapperPlugin};
use crate::error::SceneError;
use crate::loader::Builder;
use crate::math::Frame;
use crate::xml::Props;

/// The scene-lifetime `twosided`.
#[derive(Clone, Debug)]
pub struct TwoSided {
    /// The front side's material.
    pub front: Box<Material>,
    /// The back side's material; `None`: the front's.
    pub back: Option<Box<Material>>,
}

impl TwoSided {
    /// `<bsdf type="twosided">` with one or two nested BSDFs.
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let kids = p.children_of("bsdf");
        if !(1..=2).contains(&kids.len()) {
            return Err(SceneError::invalid(
                node.loc.clone(),
                format!(
                    "twosided expects one or two nested <bsdf>, found {}",
                    kids.len()
                ),
            ));
        }
        let mut sides = Vec::with_capacity(2);
        for kid in kids {
            let m = b.material(kid)?;
            if m.lobes().has(BsdfFlags::TRANSMISSION) {
                return Err(SceneError::invalid(
                    kid.loc.clone(),
                    format!(
                        "twosided: only BSDFs without a transmission component can be nested (as Mitsuba), and {} transmits",
                        kid.describe()
                    ),
                ));
            }
            sides.push(Box::new(m));
        }
        let back = (sides.len() == 2).then(|| sides.pop()).flatten();
        Ok(Self {
            front: sides
                .pop()
                .unwrap_or_else(|| unreachable!("one side at least")),
            back,
        })
    }
}

impl WrapperPlugin for TwoSided {
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
        let f = hit.frame.frame;
        if f.n.dot(hit.wo) < 0.0 {
            let mirrored = HitFrame {
                frame: Frame {
                    s: f.s,
                    t: f.t,
                    n: -f.n,
                },
                flipped: !hit.frame.flipped,
            };
            let back = self.back.as_deref().unwrap_or(&self.front);
            back.add_to(tree, hit.with_frame(mirrored))
        } else {
            self.front.add_to(tree, hit)
        }
    }

    fn stochastic(&self) -> bool {
        self.front.stochastic() || self.back.as_ref().is_some_and(|b| b.stochastic())
    }

    fn lobes(&self) -> BsdfFlags {
        let f = self.front.lobes();
        self.back.as_ref().map_or(f, |b| f.union(b.lobes()))
    }
}
