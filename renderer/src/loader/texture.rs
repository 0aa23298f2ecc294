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
