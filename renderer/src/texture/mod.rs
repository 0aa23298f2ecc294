//! Textures: anything a float or colour parameter can be bound to.

pub mod bitmap;

pub use bitmap::{BitmapTexture, FilterType, WrapMode};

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
}

impl Texture {
    /// The value at `uv`.
    #[inline]
    pub fn eval(&self, uv: Vec2) -> Rgb {
        match self {
            Texture::Constant(c) => *c,
            Texture::Bitmap(b) => b.eval(uv),
        }
    }
}
