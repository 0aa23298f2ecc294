//! Textures: anything a float or colour parameter can be bound to.
//!
//! | plugin | file | value |
//! |---|---|---|
//! | `bitmap` | [`bitmap`] | an image lookup (PNG, JPEG, EXR, HDR), filtered and wrapped |
//! | `checkerboard` | [`checkerboard`] | two textures alternating on a grid |
//! | `d65` (`<spectrum type>`) | [`d65`] | the constant `color · scale` (RGB variants); `blackbody` is an error there |
//!
//! A colour or float parameter of any plugin (`reflectance`, `alpha`,
//! `weight`, ...) is a [`Texture`]: a constant, or a nested
//! `<texture name="...">` (or `<ref name="..." id="..."/>`). Each plugin
//! reads its own parameters (`from_props` in its file); the loader's
//! family table maps the names to them. A float lookup is the luminance of
//! the colour (Mitsuba's `eval_1`). Decoded images are shared: two textures
//! (or a texture and an envmap) naming the same file hold one image.

pub mod bitmap;
pub mod checkerboard;
pub mod d65;

pub use bitmap::{BitmapTexture, FilterType, WrapMode};
pub use checkerboard::Checkerboard;

use crate::math::Rgb;
use glam::Vec2;
use std::sync::Arc;

/// A colour-valued texture, evaluated at surface UV.
#[derive(Clone, Debug)]
pub enum Texture {
    /// The same value everywhere.
    Constant(Rgb),
    /// An image lookup.
    Bitmap(Arc<BitmapTexture>),
    /// Two textures alternating on a grid.
    Checkerboard(Arc<Checkerboard>),
}

impl Texture {
    /// The value at `uv`.
    #[inline]
    pub fn eval(&self, uv: Vec2) -> Rgb {
        match self {
            Texture::Constant(c) => *c,
            Texture::Bitmap(b) => b.eval(uv),
            Texture::Checkerboard(c) => c.eval(uv),
        }
    }
}

impl Texture {
    /// A float-valued lookup (Mitsuba `eval_1`): the luminance of the colour
    /// (a grey value is returned unchanged).
    #[inline]
    pub fn eval_float(&self, uv: Vec2) -> f32 {
        crate::math::luminance(self.eval(uv))
    }

    /// The gradient `(∂/∂u, ∂/∂v)` of [`Texture::eval_float`] (Mitsuba
    /// `eval_1_grad`): 0 for constants and nearest filtering, the bilinear
    /// patch's derivative otherwise.
    #[inline]
    pub fn eval_float_grad(&self, uv: Vec2) -> Vec2 {
        match self {
            Texture::Constant(_) => Vec2::ZERO,
            Texture::Bitmap(b) => b.eval_float_grad(uv),
            // Piecewise constant between the cells' edges (the gradient of
            // nested textures inside the cells is not followed).
            Texture::Checkerboard(_) => Vec2::ZERO,
        }
    }

    /// The mean value (Mitsuba `mean()`): the channel average of a constant,
    /// the mean texel luminance of a bitmap. Used for lobe sampling weights.
    pub fn mean(&self) -> f32 {
        match self {
            Texture::Constant(c) => (c.x + c.y + c.z) / 3.0,
            Texture::Bitmap(b) => {
                let px = &b.image.pixels;
                px.iter()
                    .map(|&p| crate::math::luminance(p) as f64)
                    .sum::<f64>() as f32
                    / px.len().max(1) as f32
            }
            // Half of the cells show each colour (Mitsuba's `checkerboard::mean`).
            Texture::Checkerboard(c) => 0.5 * (c.color0.mean() + c.color1.mean()),
        }
    }
}
