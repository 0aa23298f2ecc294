//! Checkerboard (Mitsuba `checkerboard`): two textures alternating on the
//! unit squares of `to_uv·uv`, four tiles per unit square.
//!
//! With `(s, t) = to_uv·(u, v)` and `a = frac(s) > ½`, `b = frac(t) > ½`
//! the value is `color0` where `a == b` and `color1` otherwise (as Mitsuba's
//! `checkerboard.cpp`), so the 2×2 default pattern has `color0` at the
//! origin's corner.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `color0` | rgb or texture | 0.4 | value where both fractions are on the same side of ½ |
//! | `color1` | rgb or texture | 0.2 | value elsewhere |
//! | `to_uv` | transform | identity | affine UV transform (z row and column dropped) |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/textures/checkerboard.cpp`.
//!
//! ```xml
//! <texture type="checkerboard" name="reflectance">
//!     <rgb name="color0" value="0.8"/>
//!     <rgb name="color1" value="0.1, 0.2, 0.6"/>
//!     <transform name="to_uv"><scale x="4" y="4"/></transform>
//! </texture>
//! ```

use super::bitmap::uv_transform;
use super::Texture;
use crate::error::SceneError;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Mat3, Vec2};

/// A checkerboard of two textures.
#[derive(Clone, Debug)]
pub struct Checkerboard {
    /// Value on the `a == b` tiles.
    pub color0: Texture,
    /// Value on the other tiles.
    pub color1: Texture,
    /// Affine UV transform.
    pub to_uv: Mat3,
}

impl Checkerboard {
    /// `<texture type="checkerboard">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            color0: color_param(b, p, "color0", Rgb::splat(0.4))?,
            color1: color_param(b, p, "color1", Rgb::splat(0.2))?,
            to_uv: uv_transform(p.transform("to_uv")?),
        })
    }

    /// The value at `uv` (the inner textures see the untransformed `uv`, as in Mitsuba).
    #[inline]
    pub fn eval(&self, uv: Vec2) -> Rgb {
        let t = (self.to_uv * uv.extend(1.0)).truncate();
        let a = t.x - t.x.floor() > 0.5;
        let b = t.y - t.y.floor() > 0.5;
        if a == b {
            self.color0.eval(uv)
        } else {
            self.color1.eval(uv)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::bitmap::uv_transform;
    use glam::{Mat4, Vec3};

    #[test]
    fn tiles_as_mitsuba() {
        let c = Checkerboard {
            color0: Texture::Constant(Vec3::ONE),
            color1: Texture::Constant(Vec3::ZERO),
            to_uv: Mat3::IDENTITY,
        };
        assert_eq!(c.eval(Vec2::new(0.25, 0.25)), Vec3::ONE);
        assert_eq!(c.eval(Vec2::new(0.75, 0.75)), Vec3::ONE);
        assert_eq!(c.eval(Vec2::new(0.75, 0.25)), Vec3::ZERO);
        assert_eq!(c.eval(Vec2::new(0.25, 0.75)), Vec3::ZERO);
        assert_eq!(c.eval(Vec2::new(-0.25, 0.25)), Vec3::ZERO);
        let s = Checkerboard {
            to_uv: uv_transform(Mat4::from_scale(Vec3::new(2.0, 2.0, 1.0))),
            ..c
        };
        assert_eq!(s.eval(Vec2::new(0.375, 0.125)), Vec3::ZERO);
    }
}
