//! Linear RGB images and their files: OpenEXR (linear float, the `exr`
//! crate) and PNG/JPEG/HDR (the `image` crate; 8-bit files are sRGB-encoded).
//! Files are written to a temporary sibling and renamed, so a failed write
//! never leaves a half-written output. Every EXR file is written by
//! [`write_exr`] (ZIP, scan lines in increasing order), so its bytes do not
//! depend on the thread count; [`crate::render_file`] adds a render's
//! header text and, for parts, its exact sums.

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

/// The sRGB transfer functions (IEC 61966-2-1), one definition for both crates.
pub use fabric::color::{linear_to_srgb, srgb_to_linear};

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
            "exr" => write_exr_file(&tmp, &ExrLayer::rgb(self)).map_err(|e| file_err(path, e)),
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

/// One layer of an OpenEXR file for [`write_exr`]: its channels, where its
/// data window lies in the display window, and its text attributes.
///
/// Every EXR this crate writes goes through [`write_exr`]: ZIP compression
/// in blocks of 16 scan lines, written in increasing order (the `exr`
/// crate's sorted writer stashes blocks compressed out of order until their
/// turn), with the channels sorted by name and the attributes in the order
/// given, so the same pixels and attributes give the same bytes for any
/// thread count.
#[derive(Clone, Debug)]
pub struct ExrLayer {
    /// Channels, each row-major over the data window (row 0 at the top).
    pub channels: Vec<exr::prelude::AnyChannel<exr::prelude::FlatSamples>>,
    /// The data window: top-left corner in the display window, and size.
    pub position: (u32, u32),
    /// Size of the data window in pixels.
    pub size: (u32, u32),
    /// Size of the display window, which starts at `(0, 0)`.
    pub display: (u32, u32),
    /// Text attributes of the layer header, `(name, value)`, Latin-1.
    pub text: Vec<(String, String)>,
}

impl ExrLayer {
    /// float32 channels `R`, `G`, `B` of `img`, data window = display window.
    pub fn rgb(img: &Image) -> Self {
        let ch = |c: usize| img.pixels.iter().map(|p| p[c]).collect::<Vec<f32>>();
        Self::f32_channels(
            (img.width, img.height),
            [("R", ch(0)), ("G", ch(1)), ("B", ch(2))],
        )
    }

    /// float32 channels named as given, data window = display window = `size`.
    pub fn f32_channels<'a>(
        size: (u32, u32),
        channels: impl IntoIterator<Item = (&'a str, Vec<f32>)>,
    ) -> Self {
        use exr::prelude::{AnyChannel, FlatSamples};
        Self {
            channels: channels
                .into_iter()
                .map(|(name, v)| AnyChannel::new(name, FlatSamples::F32(v)))
                .collect(),
            position: (0, 0),
            size,
            display: size,
            text: Vec::new(),
        }
    }
}

/// Writes `layer` to `path` through a temporary sibling and a rename (see
/// [`ExrLayer`] for the encoding).
pub fn write_exr(path: &Path, layer: &ExrLayer) -> Result<(), ImageError> {
    let tmp = temp_sibling(path);
    match write_exr_file(&tmp, layer) {
        Ok(()) => std::fs::rename(&tmp, path).map_err(|e| file_err(path, e)),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(file_err(path, e))
        }
    }
}

/// Writes `layer` to `path` directly (the caller renames it into place).
fn write_exr_file(path: &Path, layer: &ExrLayer) -> Result<(), String> {
    use exr::prelude as x;
    use exr::prelude::WritableImage;
    let (w, h) = layer.size;
    let n = w as usize * h as usize;
    for c in &layer.channels {
        if c.sample_data.len() != n {
            return Err(format!(
                "channel {} has {} samples for a {w}×{h} data window",
                c.name,
                c.sample_data.len()
            ));
        }
    }
    let (px, py) = layer.position;
    if px as u64 + w as u64 > layer.display.0 as u64
        || py as u64 + h as u64 > layer.display.1 as u64
    {
        return Err("the data window lies outside the display window".into());
    }
    let mut attributes = x::LayerAttributes {
        layer_position: x::Vec2(px as i32, py as i32),
        ..Default::default()
    };
    for (name, value) in &layer.text {
        let value = x::Text::new_or_none(value)
            .ok_or_else(|| format!("the header attribute {name} is not Latin-1"))?;
        attributes
            .other
            .insert(x::Text::from(name.as_str()), x::AttributeValue::Text(value));
    }
    let encoding = x::Encoding {
        compression: x::Compression::ZIP16,
        blocks: x::Blocks::ScanLines,
        line_order: x::LineOrder::Increasing,
    };
    let channels = x::AnyChannels::sort(x::SmallVec::from_vec(layer.channels.clone()));
    let mut image = x::Image::from_layer(x::Layer::new(
        (w as usize, h as usize),
        attributes,
        encoding,
        channels,
    ));
    image.attributes.display_window =
        x::IntegerBounds::new((0, 0), (layer.display.0 as usize, layer.display.1 as usize));
    image.write().to_file(path).map_err(|e| e.to_string())
}

/// Writes a float32 RGBA OpenEXR file (`rgba` row-major, row 0 at the top)
/// through a temporary sibling, like [`Image::write`].
pub fn write_exr_rgba(
    path: &Path,
    width: u32,
    height: u32,
    rgba: &[[f32; 4]],
) -> Result<(), ImageError> {
    if rgba.len() != (width * height) as usize {
        return Err(file_err(path, "pixel count does not match the size"));
    }
    let ch = |c: usize| rgba.iter().map(|p| p[c]).collect::<Vec<f32>>();
    let layer = ExrLayer::f32_channels(
        (width, height),
        [("R", ch(0)), ("G", ch(1)), ("B", ch(2)), ("A", ch(3))],
    );
    write_exr(path, &layer)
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
