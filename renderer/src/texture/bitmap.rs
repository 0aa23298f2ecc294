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

use crate::error::SceneError;
use crate::image::Image;
use crate::loader::{required_file, Builder};
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Mat3, Mat4, Vec2, Vec3};
use std::sync::Arc;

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
    /// Linear texels (already sRGB-decoded unless raw), shared with every
    /// other texture or emitter reading the same file.
    pub image: Arc<Image>,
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
    /// `<texture type="bitmap">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let path = required_file(p, "filename")?;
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
        let image = b.image(p, &path, raw)?;
        Ok(Self {
            image,
            filter,
            wrap,
            to_uv,
        })
    }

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

impl BitmapTexture {
    /// Gradient of the luminance in uv (Mitsuba `eval_1_grad`): the bilinear
    /// patch's partial derivatives in texel units, through the transpose of
    /// `to_uv`, times the resolution. Zero for nearest filtering.
    pub fn eval_float_grad(&self, uv: Vec2) -> Vec2 {
        if self.filter == FilterType::Nearest {
            return Vec2::ZERO;
        }
        let uvt = (self.to_uv * uv.extend(1.0)).truncate();
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        let (x, y) = (uvt.x * w as f32 - 0.5, uvt.y * h as f32 - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, y0 as i64);
        let l = |i: i64, j: i64| {
            let (i, j) = (self.wrap.apply(i, w), self.wrap.apply(j, h));
            crate::math::luminance(self.image.pixels[j * w as usize + i])
        };
        let (f00, f10, f01, f11) = (l(i, j), l(i + 1, j), l(i, j + 1), l(i + 1, j + 1));
        let dfx = (1.0 - fy) * (f10 - f00) + fy * (f11 - f01);
        let dfy = (1.0 - fx) * (f01 - f00) + fx * (f11 - f10);
        let m = self.to_uv;
        let du = m.x_axis.x * dfx + m.x_axis.y * dfy;
        let dv = m.y_axis.x * dfx + m.y_axis.y * dfy;
        Vec2::new(w as f32 * du, h as f32 * dv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tex(filter: FilterType, wrap: WrapMode) -> BitmapTexture {
        let mut image = Image::new(2, 2);
        image.pixels = vec![Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE];
        BitmapTexture {
            image: Arc::new(image),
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

    #[test]
    fn float_gradient_matches_finite_differences() {
        let mut image = Image::new(3, 2);
        image.pixels = (0..6).map(|i| Vec3::splat((i * i) as f32 * 0.1)).collect();
        let t = BitmapTexture {
            image: Arc::new(image),
            filter: FilterType::Bilinear,
            wrap: WrapMode::Repeat,
            to_uv: uv_transform(Mat4::from_scale(Vec3::new(2.0, 0.5, 1.0))),
        };
        let uv = Vec2::new(0.3, 0.6);
        let g = t.eval_float_grad(uv);
        let e = 1e-3;
        let f = |uv: Vec2| crate::math::luminance(t.eval(uv));
        let fd = Vec2::new(
            f(uv + Vec2::new(e, 0.0)) - f(uv - Vec2::new(e, 0.0)),
            f(uv + Vec2::new(0.0, e)) - f(uv - Vec2::new(0.0, e)),
        ) / (2.0 * e);
        assert!(
            (g - fd).length() < 1e-2 * fd.length().max(1.0),
            "{g} vs {fd}"
        );
    }
}
