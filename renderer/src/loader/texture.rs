//! `<texture>`: the family table, and the colour parameters that may be an
//! rgb value or a texture. Each texture reads its own parameters
//! (`from_props` in its file under [`crate::texture`]).

use super::{lookup, Builder};
use crate::error::SceneError;
use crate::math::Rgb;
use crate::texture::{BitmapTexture, Checkerboard, Texture};
use crate::xml::{Node, Props};
use std::sync::Arc;

/// A texture plugin's constructor.
type Constructor = fn(&mut Builder, &Props) -> Result<Texture, SceneError>;

/// Name → constructor.
const PLUGINS: &[(&str, Constructor)] = &[
    ("bitmap", |b, p| {
        Ok(Texture::Bitmap(Arc::new(BitmapTexture::from_props(b, p)?)))
    }),
    ("checkerboard", |b, p| {
        Ok(Texture::Checkerboard(Arc::new(Checkerboard::from_props(
            b, p,
        )?)))
    }),
    ("d65", |_, p| {
        Ok(Texture::Constant(crate::texture::d65::from_props(p)?))
    }),
    ("blackbody", |_, p| Err(crate::texture::d65::blackbody(p))),
];

/// Parameters of Mitsuba's textures that are accepted and ignored (with a warning).
const IGNORED: &[&str] = &["format"];

/// A colour parameter: a nested (or referenced) texture bound to `name`, or an rgb/float value.
pub(crate) fn color_param(
    b: &mut Builder,
    p: &Props,
    name: &str,
    default: Rgb,
) -> Result<Texture, SceneError> {
    if let Some(child) = p.named_child(name) {
        if child.tag != "texture" {
            return Err(SceneError::wrong_type(
                p.loc_of(name),
                name,
                "rgb, float or texture",
                child.tag.clone(),
            ));
        }
        return build(b, child);
    }
    Ok(Texture::Constant(p.rgb(name, default)?))
}

/// An emitted colour parameter (radiance, intensity, irradiance): as
/// [`color_param`], but an inline `<spectrum>` is converted as an emitter's
/// (see [`crate::math::spectrum`]).
pub(crate) fn emission_param(
    b: &mut Builder,
    p: &Props,
    name: &str,
    default: Rgb,
) -> Result<Texture, SceneError> {
    if p.named_child(name).is_some() {
        return color_param(b, p, name, default);
    }
    Ok(Texture::Constant(p.emission_rgb(name, default)?))
}

/// An emitted colour that must be constant (point, spot, directional and
/// constant emitters): an rgb/spectrum value, or a constant texture such as
/// `<spectrum type="d65">`.
pub(crate) fn emission_rgb(
    b: &mut Builder,
    p: &Props,
    name: &str,
    default: Rgb,
) -> Result<Rgb, SceneError> {
    let Some(child) = p.named_child(name) else {
        return p.emission_rgb(name, default);
    };
    match emission_param(b, p, name, default)? {
        Texture::Constant(c) => Ok(c),
        _ => Err(SceneError::invalid(
            child.loc.clone(),
            format!("\"{name}\" of this emitter must be constant (an rgb, a spectrum, or a d65 spectrum)"),
        )),
    }
}

/// A float parameter that may be bound to a texture (evaluated as luminance).
pub(crate) fn float_param(
    b: &mut Builder,
    p: &Props,
    name: &str,
    default: f32,
) -> Result<Texture, SceneError> {
    color_param(b, p, name, Rgb::splat(default))
}

/// Builds the `<texture>` `node`.
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Texture, SceneError> {
    let p = Props::new(node);
    let construct = lookup(PLUGINS, node, "texture")?;
    let tex = construct(b, &p)?;
    p.finish(IGNORED, &mut b.warnings)?;
    Ok(tex)
}

#[cfg(test)]
mod tests {
    use crate::bsdf::Material;
    use crate::emitter::Emitter;
    use crate::texture::Texture;
    use std::path::Path;
    use std::sync::Arc;

    /// Two bitmap textures and an envmap naming the same file share one
    /// decoded image (one allocation, not a copy each).
    #[test]
    fn images_are_shared() {
        let bitmap = r#"<bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="tex_small.exr"/></texture></bsdf>"#;
        let text = format!(
            r#"<scene version="3.0.0">
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
<shape type="sphere">{bitmap}</shape>
<shape type="rectangle">{bitmap}</shape>
<emitter type="envmap"><string name="filename" value="tex_small.exr"/></emitter>
</scene>"#
        );
        let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../reference/assets/scene.xml");
        let s = crate::loader::load_scene_str(&text, &assets, &[])
            .unwrap()
            .scene;
        let images: Vec<_> = s
            .materials
            .iter()
            .map(|m| match m {
                Material::Diffuse(d) => match &d.reflectance {
                    Texture::Bitmap(b) => b.image.clone(),
                    other => panic!("{other:?}"),
                },
                other => panic!("{other:?}"),
            })
            .collect();
        let Emitter::Envmap(e) = &s.emitters[0] else {
            panic!("an envmap")
        };
        assert_eq!(images.len(), 2);
        assert!(Arc::ptr_eq(&images[0], &images[1]));
        assert!(Arc::ptr_eq(&images[0], &e.image));
    }
}
