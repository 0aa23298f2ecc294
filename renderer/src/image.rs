//! Linear RGB images and their files: OpenEXR (linear float, the `exr`
//! crate) and PNG/JPEG/HDR (the `image` crate; 8-bit files are sRGB-encoded).
//! Files are written to a temporary sibling and renamed, so a failed write
//! never leaves a half-written output. EXR files are written by
//! [`crate::render_file`] (ZIP, scan lines in increasing order), so their
//! bytes do not depend on the thread count.

use crate::math::Rgb;
use glam::Vec3;
use std::path::{Path, PathBuf};

/// A linear RGB image, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major pixels.
    pub pixels: Vec<Rgb>,
}

/// Why an image could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum ImageError {
    /// The file could not be read, decoded or written.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

fn file_err(path: &Path, message: impl std::fmt::Display) -> ImageError {
    ImageError::File {
        path: path.to_path_buf(),
        message: message.to_string(),
    }
}

/// sRGB transfer function, decoding (IEC 61966-2-1).
#[inline]
pub fn srgb_to_linear(v: f32) -> f32 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// sRGB transfer function, encoding.
#[inline]
pub fn linear_to_srgb(v: f32) -> f32 {
    if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            pixels: vec![Vec3::ZERO; (width * height) as usize],
        }
    }

    /// Pixel `(x, y)`.
    #[inline]
    pub fn get(&self, x: u32, y: u32) -> Rgb {
        self.pixels[(y * self.width + x) as usize]
    }

    /// Reads an EXR (first RGB(A) layer, linear) or any format the `image`
    /// crate decodes; 8- and 16-bit files are sRGB-decoded unless `raw`.
    pub fn read(path: &Path, raw: bool) -> Result<Self, ImageError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        if ext == "exr" {
            return Self::read_exr(path);
        }
        let mut bytes = std::fs::read(path).map_err(|e| file_err(path, e))?;
        // Radiance files may start with `#?RGBE` (as Mitsuba writes them) instead
        // of `#?RADIANCE`; the `image` crate only accepts the latter.
        if bytes.starts_with(b"#?RGBE\n") {
            bytes.splice(0..6, b"#?RADIANCE".iter().copied());
        }
        let img = image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| file_err(path, e))?
            .decode()
            .map_err(|e| file_err(path, e))?;
        let is_float = matches!(
            img,
            image::DynamicImage::ImageRgb32F(_) | image::DynamicImage::ImageRgba32F(_)
        );
        let rgb = img.to_rgb32f();
        let (w, h) = rgb.dimensions();
        let decode = |v: f32| {
            if raw || is_float {
                v
            } else {
                srgb_to_linear(v)
            }
        };
        let pixels = rgb
            .pixels()
            .map(|p| Vec3::new(decode(p[0]), decode(p[1]), decode(p[2])))
            .collect();
        Ok(Self {
            width: w,
            height: h,
            pixels,
        })
    }

    fn read_exr(path: &Path) -> Result<Self, ImageError> {
        let img = exr::prelude::read_first_rgba_layer_from_file(
            path,
            |res, _| Image::new(res.width() as u32, res.height() as u32),
            |img: &mut Image, pos, (r, g, b, _a): (f32, f32, f32, f32)| {
                let i = pos.y() * img.width as usize + pos.x();
                img.pixels[i] = Vec3::new(r, g, b);
            },
        )
        .map_err(|e| file_err(path, e))?;
        Ok(img.layer_data.channel_data.pixels)
    }

    /// Writes by extension: `.exr` linear float32 RGB, `.png` sRGB 8-bit.
    pub fn write(&self, path: &Path) -> Result<(), ImageError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        let tmp = temp_sibling(path);
        let result = match ext.as_str() {
            "exr" => {
                return crate::render_file::write_rgb(path, self)
                    .map_err(|e| file_err(path, e.message))
            }
            "png" => self
                .to_srgb8()
                .save_with_format(&tmp, image::ImageFormat::Png)
                .map_err(|e| file_err(path, e)),
            _ => {
                return Err(file_err(
                    path,
                    "unknown image extension: expected .exr or .png",
                ))
            }
        };
        match result {
            Ok(()) => std::fs::rename(&tmp, path).map_err(|e| file_err(path, e)),
            Err(e) => {
                let _ = std::fs::remove_file(&tmp);
                Err(e)
            }
        }
    }

    /// sRGB-encoded 8-bit copy (values clamped to `[0, 1]`).
    pub fn to_srgb8(&self) -> image::RgbImage {
        let q = |v: f32| (linear_to_srgb(v.clamp(0.0, 1.0)) * 255.0 + 0.5) as u8;
        image::RgbImage::from_fn(self.width, self.height, |x, y| {
            let p = self.get(x, y);
            image::Rgb([q(p.x), q(p.y), q(p.z)])
        })
    }
}

/// Writes `bytes` to `path` through a temporary sibling and a rename, so a
/// reader never sees a half-written file and a failed write leaves none.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = temp_sibling(path);
    let result = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// A temporary file name next to `path` (same directory, so rename is atomic).
pub fn temp_sibling(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp.{ext}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_and_png_round_trip() {
        let dir = std::env::temp_dir().join(format!("fabricgen-image-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut img = Image::new(3, 2);
        img.pixels[1] = Vec3::new(0.25, 2.0, 0.0);
        img.pixels[5] = Vec3::new(0.5, 0.5, 0.5);
        let exr = dir.join("a.exr");
        img.write(&exr).unwrap();
        assert_eq!(Image::read(&exr, false).unwrap(), img);
        let png = dir.join("a.png");
        img.write(&png).unwrap();
        let back = Image::read(&png, false).unwrap();
        assert!((back.get(2, 1) - Vec3::splat(0.5)).abs().max_element() < 0.005);
        assert!(Image::read(&dir.join("missing.exr"), false).is_err());
        assert!(img.write(&dir.join("a.bmpx")).is_err());
        for x in [0.0f32, 0.002, 0.2, 0.9] {
            assert!((srgb_to_linear(linear_to_srgb(x)) - x).abs() < 1e-6);
        }
    }
}
