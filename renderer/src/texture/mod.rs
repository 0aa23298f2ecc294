//! Textures: anything a float or colour parameter can be bound to.

pub mod bitmap;
pub mod checkerboard;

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
