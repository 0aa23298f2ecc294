//! `<bsdf>`: `diffuse`, `twosided`, `conductor`, `roughconductor`,
//! `dielectric`, `thindielectric`, `roughdielectric`, `plastic`,
//! `roughplastic`, `blendbsdf`, `mask`, `normalmap`, `bumpmap`, and ours,
//! `spongecake` and `fabric` (read in [`super::fabric`]). Parameters and
//! defaults are documented in each BSDF's module ([`crate::bsdf`]) and, for the
//! wrappers, in [`crate::material`].

use super::{color_param, float_param, Builder};
use crate::bsdf::microfacet::{Microfacet, MicrofacetType};
use crate::bsdf::rough_plastic::CoatingTables;
use crate::bsdf::{conductor::conductor_preset, dielectric::ior_preset};
use crate::error::SceneError;
use crate::material::{Material, Roughness};
use crate::texture::Texture;
use crate::xml::{Node, Props, Value};
use glam::Vec3;

const PLUGINS: &[&str] = &[
    "diffuse",
    "twosided",
    "conductor",
    "roughconductor",
    "dielectric",
    "thindielectric",
    "roughdielectric",
    "plastic",
    "roughplastic",
    "blendbsdf",
    "mask",
    "normalmap",
    "bumpmap",
    "spongecake",
    "fabric",
];

/// `distribution`, `alpha` or `alpha_u`/`alpha_v`, `sample_visible` (Mitsuba's `MicrofacetDistribution` rules).
fn roughness(b: &mut Builder, p: &Props, node: &Node) -> Result<Roughness, SceneError> {
    let kind = match p
        .string("distribution", "beckmann")?
        .to_lowercase()
        .as_str()
    {
        "beckmann" => MicrofacetType::Beckmann,
        "ggx" => MicrofacetType::Ggx,
        other => {
            return Err(SceneError::bad_value(
                p.loc_of("distribution"),
                "distribution",
                other,
                "beckmann or ggx",
            ))
        }
    };
    let (has_a, has_u, has_v) = (p.has("alpha"), p.has("alpha_u"), p.has("alpha_v"));
    let (alpha_u, alpha_v) = if has_u || has_v {
        if has_a {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "give either alpha or alpha_u/alpha_v, not both",
            ));
        }
        if !(has_u && has_v) {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "both alpha_u and alpha_v must be given",
            ));
        }
        (
            float_param(b, p, "alpha_u", 0.1)?,
            float_param(b, p, "alpha_v", 0.1)?,
        )
    } else {
        let a = float_param(b, p, "alpha", 0.1)?;
        (a.clone(), a)
    };
    for (name, t) in [("alpha", &alpha_u), ("alpha_v", &alpha_v)] {
        if let Texture::Constant(c) = t {
            if !(c.min_element() >= 0.0) {
                let name = if has_u && name == "alpha" {
                    "alpha_u"
                } else {
                    name
                };
                return Err(SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    c.x.to_string(),
                    "a non-negative roughness",
                ));
            }
        }
    }
    Ok(Roughness {
        kind,
        alpha_u,
        alpha_v,
        sample_visible: p.bool("sample_visible", true)?,
    })
}

/// Mitsuba's lobe weight of the plastics: `s̄/(d̄ + s̄)` from the textures' means.
fn sampling_weight(diffuse: &Texture, specular: &Texture) -> f32 {
    let (d, s) = (diffuse.mean(), specular.mean());
    if d + s > 0.0 {
        s / (d + s)
    } else {
        0.5
    }
}

/// `int_ior`/`ext_ior` as a relative IOR; `int_default` names Mitsuba's default.
fn relative_ior(
    p: &Props,
    node: &Node,
    int_default: f32,
    must_differ: bool,
) -> Result<f32, SceneError> {
    let int = ior(p, "int_ior", int_default)?;
    let ext = ior(p, "ext_ior", 1.000277)?;
    if must_differ && int == ext {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "the interior and exterior indices of refraction must differ",
        ));
    }
    Ok(int / ext)
}

/// `material` or `eta`/`k` of a conductor.
fn conductor_ior(p: &Props, node: &Node) -> Result<(Vec3, Vec3), SceneError> {
    Ok(
        match (p.string_opt("material")?, p.has("eta") || p.has("k")) {
            (Some(m), true) if m != "none" => {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "give either material or eta/k, not both",
                ))
            }
            (_, true) => (p.rgb("eta", Vec3::ZERO)?, p.rgb("k", Vec3::ONE)?),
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
        },
    )
}

/// The nested `<bsdf>` children of a wrapper, exactly `n` of them.
fn nested<'a>(p: &Props<'a>, node: &Node, n: usize) -> Result<Vec<&'a Node>, SceneError> {
    let kids = p.children_of("bsdf");
    if kids.len() != n {
        return Err(SceneError::invalid(
            node.loc.clone(),
            format!(
                "{} expects {n} nested <bsdf>, found {}",
                node.plugin,
                kids.len()
            ),
        ));
    }
    Ok(kids)
}

/// Whether a material is plain (or a two-sided plain one): what a blend can hold.
fn blendable(m: &Material) -> bool {
    match m {
        Material::TwoSided { front, back } => blendable(front) && blendable(back),
        Material::Blend { .. }
        | Material::Mask { .. }
        | Material::NormalMap { .. }
        | Material::BumpMap { .. } => false,
        _ => true,
    }
}

/// Whether a material holds a normal or bump map anywhere.
fn perturbs(m: &Material) -> bool {
    match m {
        Material::NormalMap { .. } | Material::BumpMap { .. } => true,
        Material::TwoSided { front, back } => perturbs(front) || perturbs(back),
        Material::Blend { first, second, .. } => perturbs(first) || perturbs(second),
        Material::Mask { nested, .. } => perturbs(nested),
        _ => false,
    }
}

/// Whether a mask, normal or bump map sits below a two-sided material (they
/// are resolved outside it, so only the other order is supported).
fn wraps_below_twosided(m: &Material) -> bool {
    fn has_outer(m: &Material) -> bool {
        match m {
            Material::Mask { .. } | Material::NormalMap { .. } | Material::BumpMap { .. } => true,
            Material::Blend { first, second, .. } => has_outer(first) || has_outer(second),
            _ => false,
        }
    }
    match m {
        Material::TwoSided { front, back } => has_outer(front) || has_outer(back),
        _ => false,
    }
}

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
            let m = match kids.as_slice() {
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
            };
            if wraps_below_twosided(&m) {
                return Err(SceneError::invalid(node.loc.clone(), "mask, normalmap and bumpmap go outside twosided (e.g. mask(twosided(diffuse))), not inside it"));
            }
            m
        }
        "conductor" => {
            let (eta, k) = conductor_ior(&p, node)?;
            Material::Conductor {
                eta,
                k,
                specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            }
        }
        "roughconductor" => {
            let (eta, k) = conductor_ior(&p, node)?;
            Material::RoughConductor {
                roughness: roughness(b, &p, node)?,
                eta,
                k,
                specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            }
        }
        "dielectric" => Material::Dielectric {
            eta: relative_ior(&p, node, 1.5046, false)?,
            specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            specular_transmittance: color_param(b, &p, "specular_transmittance", Vec3::ONE)?,
        },
        "thindielectric" => Material::ThinDielectric {
            eta: relative_ior(&p, node, 1.5046, false)?,
            specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            specular_transmittance: color_param(b, &p, "specular_transmittance", Vec3::ONE)?,
        },
        "roughdielectric" => Material::RoughDielectric {
            eta: relative_ior(&p, node, 1.5046, true)?,
            roughness: roughness(b, &p, node)?,
            specular_reflectance: color_param(b, &p, "specular_reflectance", Vec3::ONE)?,
            specular_transmittance: color_param(b, &p, "specular_transmittance", Vec3::ONE)?,
        },
        "plastic" => {
            let diffuse_reflectance = color_param(b, &p, "diffuse_reflectance", Vec3::splat(0.5))?;
            let specular_reflectance = color_param(b, &p, "specular_reflectance", Vec3::ONE)?;
            Material::Plastic {
                eta: relative_ior(&p, node, 1.49, false)?,
                specular_sampling_weight: sampling_weight(
                    &diffuse_reflectance,
                    &specular_reflectance,
                ),
                diffuse_reflectance,
                specular_reflectance,
                nonlinear: p.bool("nonlinear", false)?,
            }
        }
        "roughplastic" => {
            let eta = relative_ior(&p, node, 1.49, true)?;
            let r = roughness(b, &p, node)?;
            let (Texture::Constant(au), Texture::Constant(av)) = (&r.alpha_u, &r.alpha_v) else {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "roughplastic takes a constant alpha (its tables depend on it), not a texture",
                ));
            };
            if au != av {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "roughplastic does not support anisotropic roughness",
                ));
            }
            let distr = Microfacet::new(r.kind, au.x, au.x, r.sample_visible);
            let diffuse_reflectance = color_param(b, &p, "diffuse_reflectance", Vec3::splat(0.5))?;
            let specular_reflectance = color_param(b, &p, "specular_reflectance", Vec3::ONE)?;
            Material::RoughPlastic {
                distr,
                eta,
                specular_sampling_weight: sampling_weight(
                    &diffuse_reflectance,
                    &specular_reflectance,
                ),
                diffuse_reflectance,
                specular_reflectance,
                nonlinear: p.bool("nonlinear", false)?,
                tables: Box::new(CoatingTables::new(r.kind, distr.alpha_u, eta)),
            }
        }
        "blendbsdf" => {
            if !p.has("weight") && p.named_child("weight").is_none() {
                return Err(SceneError::missing_property(
                    node.loc.clone(),
                    "blendbsdf",
                    "weight",
                    "a float or texture",
                ));
            }
            let weight = float_param(b, &p, "weight", 0.5)?;
            let kids = nested(&p, node, 2)?;
            let (first, second) = (build(b, kids[0])?, build(b, kids[1])?);
            for (m, n) in [(&first, kids[0]), (&second, kids[1])] {
                if !blendable(m) {
                    return Err(SceneError::invalid(n.loc.clone(), "a blendbsdf child must be a plain BSDF (or a twosided one): nested blendbsdf, mask, normalmap and bumpmap are not supported there"));
                }
            }
            Material::Blend {
                weight,
                first: Box::new(first),
                second: Box::new(second),
            }
        }
        "mask" => {
            let opacity = float_param(b, &p, "opacity", 0.5)?;
            let kid = nested(&p, node, 1)?[0];
            Material::Mask {
                opacity,
                nested: Box::new(build(b, kid)?),
            }
        }
        "normalmap" => {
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
            let normalmap = super::texture::build(b, tex)?;
            let kid = nested(&p, node, 1)?[0];
            let inner = build(b, kid)?;
            if perturbs(&inner) {
                return Err(SceneError::invalid(
                    kid.loc.clone(),
                    "only one normalmap or bumpmap per material is supported",
                ));
            }
            Material::NormalMap {
                normalmap,
                flip_invalid_normals: p.bool("flip_invalid_normals", true)?,
                use_shadowing_function: p.bool("use_shadowing_function", true)?,
                nested: Box::new(inner),
            }
        }
        "spongecake" => super::fabric::spongecake(&p)?,
        "fabric" => super::fabric::fabric(b, &p)?,
        "bumpmap" => {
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
            let height = super::texture::build(b, tex)?;
            let kid = nested(&p, node, 1)?[0];
            let inner = build(b, kid)?;
            if perturbs(&inner) {
                return Err(SceneError::invalid(
                    kid.loc.clone(),
                    "only one normalmap or bumpmap per material is supported",
                ));
            }
            Material::BumpMap {
                height,
                scale: p.float("scale", 1.0)?,
                flip_invalid_normals: p.bool("flip_invalid_normals", true)?,
                use_shadowing_function: p.bool("use_shadowing_function", true)?,
                nested: Box::new(inner),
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

#[cfg(test)]
mod tests {
    use crate::loader::load_scene_str;
    use std::path::Path;

    fn load(bsdf: &str) -> Result<crate::loader::LoadedScene, String> {
        let text = format!(
            r#"<scene version="3.0.0">
<sensor type="perspective"><float name="fov" value="40"/>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
<shape type="sphere">
{bsdf}
</shape>
</scene>"#
        );
        load_scene_str(&text, Path::new("/nonexistent/scene.xml"), &[]).map_err(|e| e.to_string())
    }

    /// Every new plugin loads with its defaults and with its parameters.
    #[test]
    fn plugins_load() {
        for b in [
            r#"<bsdf type="roughconductor"/>"#,
            r#"<bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="GGX"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.3"/><boolean name="sample_visible" value="false"/></bsdf>"#,
            r#"<bsdf type="roughconductor"><rgb name="eta" value="0.2"/><rgb name="k" value="3"/><rgb name="specular_reflectance" value="0.5"/></bsdf>"#,
            r#"<bsdf type="thindielectric"><string name="int_ior" value="diamond"/><float name="ext_ior" value="1.2"/></bsdf>"#,
            r#"<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>"#,
            r#"<bsdf type="plastic"><boolean name="nonlinear" value="true"/></bsdf>"#,
            r#"<bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>"#,
            r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="diffuse"/><bsdf type="twosided"><bsdf type="conductor"/></bsdf></bsdf>"#,
            r#"<bsdf type="mask"><float name="opacity" value="0.3"/><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></bsdf>"#,
        ] {
            load(b).unwrap_or_else(|e| panic!("{b}: {e}"));
        }
    }

    /// Bad parameters are errors that name the problem and the file:line:column, never defaults.
    #[test]
    fn bad_parameters_are_errors() {
        for (b, expect) in [
            (
                r#"<bsdf type="roughconductor"><string name="distribution" value="phong"/></bsdf>"#,
                "beckmann or ggx",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha" value="0.1"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.1"/></bsdf>"#,
                "not both",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha_u" value="0.1"/></bsdf>"#,
                "both alpha_u and alpha_v",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpah" value="0.1"/></bsdf>"#,
                "alpah",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha" value="-0.1"/></bsdf>"#,
                "non-negative",
            ),
            (
                r#"<bsdf type="roughconductor"><string name="material" value="Xx"/></bsdf>"#,
                "Au",
            ),
            (
                r#"<bsdf type="roughdielectric"><float name="int_ior" value="1.3"/><float name="ext_ior" value="1.3"/></bsdf>"#,
                "differ",
            ),
            (
                r#"<bsdf type="thindielectric"><string name="int_ior" value="glass"/></bsdf>"#,
                "known material name",
            ),
            (
                r#"<bsdf type="roughplastic"><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.2"/></bsdf>"#,
                "anisotropic",
            ),
            (
                r#"<bsdf type="blendbsdf"><bsdf type="diffuse"/><bsdf type="diffuse"/></bsdf>"#,
                "weight",
            ),
            (
                r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="diffuse"/></bsdf>"#,
                "expects 2 nested",
            ),
            (
                r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="diffuse"/><bsdf type="mask"><bsdf type="diffuse"/></bsdf></bsdf>"#,
                "not supported",
            ),
            (
                r#"<bsdf type="twosided"><bsdf type="mask"><bsdf type="diffuse"/></bsdf></bsdf>"#,
                "outside twosided",
            ),
            (
                r#"<bsdf type="normalmap"><bsdf type="diffuse"/></bsdf>"#,
                "normalmap",
            ),
            (
                r#"<bsdf type="bumpmap"><bsdf type="diffuse"/></bsdf>"#,
                "exactly one nested <texture>",
            ),
            (
                r#"<bsdf type="plastic"><boolean name="nonlinear" value="yes please"/></bsdf>"#,
                "nonlinear",
            ),
        ] {
            match load(b) {
                Ok(_) => panic!("{b} loaded"),
                Err(e) => assert!(e.contains(expect) && e.contains("scene.xml:"), "{b}: {e}"),
            }
        }
    }
}
