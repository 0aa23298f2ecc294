//! `<emitter>`: `area` (inside a shape), `point`, `constant`.

use super::{texture::color_param, Builder};
use crate::emitter::Emitter;
use crate::error::SceneError;
use crate::xml::{Node, Props};
use glam::Vec3;

pub(crate) fn build(
    b: &mut Builder,
    node: &Node,
    shape: Option<u32>,
) -> Result<Emitter, SceneError> {
    let p = Props::new(node);
    let e = match (node.plugin.as_str(), shape) {
        ("area", Some(shape)) => {
            if !p.has("radiance") {
                return Err(SceneError::missing_property(
                    node.loc.clone(),
                    node.describe(),
                    "radiance",
                    "an rgb radiance",
                ));
            }
            Emitter::Area {
                shape,
                radiance: color_param(b, &p, "radiance", Vec3::ONE)?,
            }
        }
        ("area", None) => {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "an area emitter must be nested inside a <shape>",
            ))
        }
        ("point", None) => {
            let position = match (p.point_opt("position")?, p.transform_opt("to_world")?) {
                (Some(_), Some(_)) => {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        "give either position or to_world, not both",
                    ))
                }
                (Some(pos), None) => pos,
                (None, Some(m)) => m.transform_point3(Vec3::ZERO),
                (None, None) => Vec3::ZERO,
            };
            Emitter::Point {
                position,
                intensity: p.rgb("intensity", Vec3::ONE)?,
            }
        }
        ("constant", None) => Emitter::Constant {
            radiance: p.rgb("radiance", Vec3::ONE)?,
        },
        (other, Some(_)) => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "emitter inside a shape",
                other,
                &["area"],
            ))
        }
        (other, None) => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "emitter",
                other,
                &["point", "constant", "area (inside a shape)"],
            ))
        }
    };
    p.finish(&["sampling_weight"], &mut b.warnings)?;
    Ok(e)
}
