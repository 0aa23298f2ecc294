//! `<bsdf>`: `diffuse`, `twosided`, `conductor`, `dielectric`.

use super::{texture::color_param, Builder};
use crate::bsdf::{conductor::conductor_preset, dielectric::ior_preset};
use crate::error::SceneError;
use crate::material::Material;
use crate::xml::{Node, Props, Value};
use glam::Vec3;

const PLUGINS: &[&str] = &["diffuse", "twosided", "conductor", "dielectric"];

/// An IOR given as a number or one of Mitsuba's names.
fn ior(p: &Props, name: &str, default: f32) -> Result<f32, SceneError> {
    let v = match p.node().prop(name).map(|x| &x.value) {
        Some(Value::String(_)) => {
            let s = p.string(name, "")?;
            ior_preset(&s).ok_or_else(|| {
                SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    s.clone(),
                    "a number or a known material name such as bk7, water, diamond",
                )
            })?
        }
        _ => p.float(name, default)?,
    };
    if !(v > 0.0) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a positive index of refraction",
        ));
    }
    Ok(v)
}

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Material, SceneError> {
    let p = Props::new(node);
    let m = match node.plugin.as_str() {
        "diffuse" => Material::Diffuse {
            reflectance: color_param(b, &p, "reflectance", Vec3::splat(0.5))?,
        },
        "twosided" => {
            let kids = p.children_of("bsdf");
            let side = |b: &mut Builder, n: &Node| -> Result<Material, SceneError> {
                if n.plugin == "twosided" {
                    return Err(SceneError::invalid(
                        n.loc.clone(),
                        "a twosided BSDF cannot nest another twosided",
                    ));
                }
                build(b, n)
            };
            match kids.as_slice() {
                [one] => {
                    let m = side(b, one)?;
                    Material::TwoSided {
                        front: Box::new(m.clone()),
                        back: Box::new(m),
                    }
                }
                [front, back] => Material::TwoSided {
                    front: Box::new(side(b, front)?),
                    back: Box::new(side(b, back)?),
                },
                _ => {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        format!(
                            "twosided expects one or two nested <bsdf>, found {}",
                            kids.len()
                        ),
                    ))
                }
            }
        }
        "conductor" => {
            let (eta, k) = match (p.string_opt("material")?, p.has("eta") || p.has("k")) {
                (Some(_), true) => {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        "give either material or eta/k, not both",
                    ))
                }
                (None, true) => (p.rgb("eta", Vec3::ZERO)?, p.rgb("k", Vec3::ONE)?),
                (name, false) => {
                    let name = name.unwrap_or_else(|| "none".into());
                    conductor_preset(&name).ok_or_else(|| {
                        SceneError::bad_value(
                            p.loc_of("material"),
                            "material",
                            name.clone(),
                            "none, Au, Ag, Al, Cu or Cr",
                        )
                    })?
                }
            };
            Material::Conductor {
                eta,
                k,
                specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            }
        }
        "dielectric" => {
            let int = ior(&p, "int_ior", 1.5046)?;
            let ext = ior(&p, "ext_ior", 1.000277)?;
            Material::Dielectric {
                eta: int / ext,
                specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
                specular_transmittance: color_param(b, &p, "specular_transmittance", Vec3::ONE)?,
            }
        }
        other => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "bsdf",
                other,
                PLUGINS,
            ))
        }
    };
    p.finish(&[], &mut b.warnings)?;
    Ok(m)
}
