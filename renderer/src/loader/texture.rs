//! `<texture>`: `bitmap`, and colour parameters that may be an rgb value or a texture.

use super::{required_file, Builder};
use crate::error::SceneError;
use crate::image::Image;
use crate::math::Rgb;
use crate::texture::{bitmap::uv_transform, BitmapTexture, FilterType, Texture, WrapMode};
use crate::xml::{Node, Props};
use std::sync::Arc;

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

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Texture, SceneError> {
    let p = Props::new(node);
    let tex = match node.plugin.as_str() {
        "bitmap" => {
            let path = required_file(&p, "filename")?;
            let raw = p.bool("raw", false)?;
            let filter = match p.string("filter_type", "bilinear")?.as_str() {
                "bilinear" => FilterType::Bilinear,
                "nearest" => FilterType::Nearest,
                other => {
                    return Err(SceneError::bad_value(
                        p.loc_of("filter_type"),
                        "filter_type",
                        other,
                        "bilinear or nearest",
                    ))
                }
            };
            let wrap = match p.string("wrap_mode", "repeat")?.as_str() {
                "repeat" => WrapMode::Repeat,
                "mirror" => WrapMode::Mirror,
                "clamp" => WrapMode::Clamp,
                other => {
                    return Err(SceneError::bad_value(
                        p.loc_of("wrap_mode"),
                        "wrap_mode",
                        other,
                        "repeat, mirror or clamp",
                    ))
                }
            };
            let to_uv = uv_transform(p.transform("to_uv")?);
            let key = (path.clone(), raw);
            let image = match b.images.get(&key) {
                Some(i) => i.clone(),
                None => {
                    let img = Image::read(&path, raw)
                        .map_err(|e| SceneError::invalid(p.loc_of("filename"), e.to_string()))?;
                    if img.pixels.iter().any(|v| !v.is_finite()) {
                        return Err(SceneError::invalid(
                            p.loc_of("filename"),
                            format!("{}: texture holds NaN or infinite texels", path.display()),
                        ));
                    }
                    let img = Arc::new(img);
                    b.images.insert(key, img.clone());
                    img
                }
            };
            Texture::Bitmap(Arc::new(BitmapTexture {
                image: (*image).clone(),
                filter,
                wrap,
                to_uv,
            }))
        }
        other => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "texture",
                other,
                &["bitmap"],
            ))
        }
    };
    p.finish(&["format"], &mut b.warnings)?;
    Ok(tex)
}
