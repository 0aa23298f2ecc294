//! `<emitter>`: `area` (inside a shape), `point`, `constant`, `envmap`, `spot`, `directional`.

use super::{
    required_file,
    texture::{color_param, load_image},
    Builder,
};
use crate::emitter::{Directional, Emitter, Envmap, Spot};
use crate::error::SceneError;
use crate::xml::{Node, Props};
use glam::{Mat3, Mat4, Vec3};
use std::sync::Arc;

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
        ("envmap", None) => {
            let path = required_file(&p, "filename")?;
            let image = load_image(b, &p, &path, false)?;
            if image.height < 2 {
                return Err(SceneError::invalid(
                    p.loc_of("filename"),
                    format!("{}: an envmap needs at least 2 rows", path.display()),
                ));
            }
            let scale = p.float("scale", 1.0)?;
            if !(scale >= 0.0 && scale.is_finite()) {
                return Err(SceneError::bad_value(
                    p.loc_of("scale"),
                    "scale",
                    scale.to_string(),
                    "a finite number ≥ 0",
                ));
            }
            let to_world = rotation(&p)?;
            let mis = p.bool("mis_compensation", false)?;
            Emitter::Envmap(Arc::new(Envmap::new(
                (*image).clone(),
                scale,
                to_world,
                mis,
            )))
        }
        ("spot", None) => {
            let to_world = p.transform("to_world")?;
            let cutoff = p.float("cutoff_angle", 20.0)?;
            if !(cutoff > 0.0 && cutoff < 90.0) {
                return Err(SceneError::bad_value(
                    p.loc_of("cutoff_angle"),
                    "cutoff_angle",
                    cutoff.to_string(),
                    "an angle in (0, 90) degrees",
                ));
            }
            let beam = p.float("beam_width", cutoff * 0.75)?;
            if !(beam > 0.0 && beam < cutoff) {
                return Err(SceneError::bad_value(
                    p.loc_of("beam_width"),
                    "beam_width",
                    beam.to_string(),
                    format!("an angle in (0, cutoff_angle = {cutoff}) degrees"),
                ));
            }
            let texture = match p.named_child("texture") {
                Some(child) => match color_param(b, &p, "texture", Vec3::ONE)? {
                    crate::texture::Texture::Constant(_) => {
                        return Err(SceneError::invalid(
                            child.loc.clone(),
                            "the spot's texture must be spatially varying (e.g. a bitmap)",
                        ))
                    }
                    t => Some(t),
                },
                None if p.has("texture") => {
                    return Err(SceneError::invalid(
                        p.loc_of("texture"),
                        "the spot's texture must be spatially varying (e.g. a bitmap)",
                    ))
                }
                None => None,
            };
            Emitter::Spot(Box::new(Spot::new(
                to_world,
                p.rgb("intensity", Vec3::ONE)?,
                texture,
                cutoff,
                beam,
            )))
        }
        ("directional", None) => {
            let direction = match (p.has("direction"), p.transform_opt("to_world")?) {
                (true, Some(_)) => {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        "give either direction or to_world, not both",
                    ))
                }
                (true, None) => p.vector("direction", Vec3::Z)?,
                (false, Some(m)) => m.transform_vector3(Vec3::Z),
                (false, None) => Vec3::Z,
            };
            let Some(direction) = direction.try_normalize() else {
                return Err(SceneError::bad_value(
                    p.loc_of("direction"),
                    "direction",
                    format!("{direction}"),
                    "a non-zero vector",
                ));
            };
            Emitter::Directional(Directional {
                direction,
                irradiance: p.rgb("irradiance", Vec3::ONE)?,
            })
        }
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
                &[
                    "point",
                    "constant",
                    "envmap",
                    "spot",
                    "directional",
                    "area (inside a shape)",
                ],
            ))
        }
    };
    p.finish(&["sampling_weight"], &mut b.warnings)?;
    Ok(e)
}

/// The `to_world` of an environment emitter: a rotation (no scale, no shear).
fn rotation(p: &Props) -> Result<Mat3, SceneError> {
    let m: Mat4 = p.transform("to_world")?;
    let r = Mat3::from_mat4(m);
    let ortho = (r.transpose() * r - Mat3::IDENTITY)
        .to_cols_array()
        .iter()
        .all(|v| v.abs() < 1e-3);
    if !ortho || r.determinant() < 0.0 {
        return Err(SceneError::invalid(
            p.loc_of("to_world"),
            "an envmap's to_world must be a rotation (no scale, shear or mirror)",
        ));
    }
    Ok(r)
}
