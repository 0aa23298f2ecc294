//! Image textures (Mitsuba `bitmap`).
//!
//! Lookup convention (verified on Mitsuba 3.9.1, spec §8): **uv (0,0) is the
//! top-left texel of the file** (the first row stored), u goes right and v
//! goes down; the continuous texel coordinate is `uv·(W, H) − 0.5`, so texel
//! centres sit at `(i + 0.5)/W`. 8-bit files are sRGB-decoded per texel, then
//! filtered (unless `raw`). `to_uv` is applied first: `uv' = M·(u, v, 1)`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | — | PNG, JPEG, EXR or HDR file |
//! | `raw` | boolean | false | use values as stored (no sRGB decoding) |
//! | `filter_type` | string | `bilinear` | `bilinear` or `nearest` |
//! | `wrap_mode` | string | `repeat` | `repeat`, `mirror` or `clamp` |
//! | `to_uv` | transform | identity | affine UV transform (the z row and column are dropped) |
//!
//! ```xml
//! <texture type="bitmap" name="reflectance"><string name="filename" value="grid.png"/></texture>
//! ```

use crate::image::Image;
use crate::math::Rgb;
use glam::{Mat3, Mat4, Vec2, Vec3};

/// Texel filtering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilterType {
    /// The nearest texel.
    Nearest,
    /// Bilinear interpolation of the four nearest texels.
    Bilinear,
}

/// What happens outside `[0, 1]²`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WrapMode {
    /// Tile.
    Repeat,
    /// Tile with every other copy mirrored.
    Mirror,
    /// Extend the border texels.
    Clamp,
}

impl WrapMode {
    /// Maps a texel index into `0..n`.
    #[inline]
    fn apply(self, i: i64, n: i64) -> usize {
        (match self {
            WrapMode::Repeat => i.rem_euclid(n),
            WrapMode::Clamp => i.clamp(0, n - 1),
            WrapMode::Mirror => {
                let m = i.rem_euclid(2 * n);
                if m < n {
                    m
                } else {
                    2 * n - 1 - m
                }
            }
        }) as usize
    }
}

/// A bitmap texture: linear RGB texels plus lookup settings.
#[derive(Clone, Debug)]
pub struct BitmapTexture {
    /// Linear texels (already sRGB-decoded unless raw).
    pub image: Image,
    /// Filtering.
    pub filter: FilterType,
    /// Wrapping.
    pub wrap: WrapMode,
    /// Affine UV transform.
    pub to_uv: Mat3,
}

/// The 2-D affine part of a 4×4 `to_uv` transform (drops the z row and column).
pub fn uv_transform(m: Mat4) -> Mat3 {
    let c = m.to_cols_array_2d();
    Mat3::from_cols(
        Vec3::new(c[0][0], c[0][1], c[0][3]),
        Vec3::new(c[1][0], c[1][1], c[1][3]),
        Vec3::new(c[3][0], c[3][1], c[3][3]),
    )
}

impl BitmapTexture {
    /// The filtered value at `uv`.
    #[inline]
    pub fn eval(&self, uv: Vec2) -> Rgb {
        let uv = (self.to_uv * uv.extend(1.0)).truncate();
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        let x = uv.x * w as f32 - 0.5;
        let y = uv.y * h as f32 - 0.5;
        let texel = |i: i64, j: i64| {
            let (i, j) = (self.wrap.apply(i, w), self.wrap.apply(j, h));
            self.image.pixels[j * w as usize + i]
        };
        match self.filter {
            FilterType::Nearest => texel((x + 0.5).floor() as i64, (y + 0.5).floor() as i64),
            FilterType::Bilinear => {
                let (x0, y0) = (x.floor(), y.floor());
                let (fx, fy) = (x - x0, y - y0);
                let (i, j) = (x0 as i64, y0 as i64);
                let top = texel(i, j).lerp(texel(i + 1, j), fx);
                let bottom = texel(i, j + 1).lerp(texel(i + 1, j + 1), fx);
                top.lerp(bottom, fy)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tex(filter: FilterType, wrap: WrapMode) -> BitmapTexture {
        let mut image = Image::new(2, 2);
        image.pixels = vec![Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE];
        BitmapTexture {
            image,
            filter,
            wrap,
            to_uv: Mat3::IDENTITY,
        }
    }

    #[test]
    fn origin_is_top_left_texel() {
        let t = tex(FilterType::Nearest, WrapMode::Repeat);
        assert_eq!(t.eval(Vec2::new(0.25, 0.25)), Vec3::X);
        assert_eq!(t.eval(Vec2::new(0.75, 0.25)), Vec3::Y);
        assert_eq!(t.eval(Vec2::new(0.25, 0.75)), Vec3::Z);
        let b = tex(FilterType::Bilinear, WrapMode::Clamp);
        assert!((b.eval(Vec2::new(0.5, 0.25)) - Vec3::new(0.5, 0.5, 0.0)).length() < 1e-6);
        assert_eq!(b.eval(Vec2::new(0.0, 0.0)), Vec3::X);
        let r = tex(FilterType::Bilinear, WrapMode::Repeat);
        assert!((r.eval(Vec2::new(0.0, 0.25)) - Vec3::new(0.5, 0.5, 0.0)).length() < 1e-6);
        assert_eq!(WrapMode::Mirror.apply(-1, 4), 0);
        assert_eq!(WrapMode::Mirror.apply(4, 4), 3);
        let shifted = BitmapTexture {
            to_uv: uv_transform(Mat4::from_translation(Vec3::new(0.5, 0.0, 0.0))),
            ..tex(FilterType::Nearest, WrapMode::Repeat)
        };
        assert_eq!(shifted.eval(Vec2::new(0.25, 0.25)), Vec3::Y);
    }
}
