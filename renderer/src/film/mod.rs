//! The film (Mitsuba `hdrfilm`): pixel geometry, crop window, and the
//! splatting of samples through a reconstruction filter.
//!
//! Each sample is drawn uniformly inside its pixel of the crop window and
//! splatted, with weight `w(dx)·w(dy)` (dx measured from each pixel centre
//! `i + 0.5`), into every pixel of the crop window within the filter radius;
//! a pixel's value is `Σ w·L / Σ w`. Only samples inside the crop window are
//! generated, so border pixels see splats from the inside only
//! (`sample_border = false`). Spec §4.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `width`, `height` | integer | 768, 576 | full film size in pixels |
//! | `crop_offset_x/y` | integer | 0 | top-left corner of the rendered window |
//! | `crop_width/height` | integer | full size | size of the rendered window |
//! | `pixel_format`, `component_format`, `file_format` | string | rgb, float16, openexr | accepted; output is RGB float32 EXR or PNG by file extension |
//! | `rfilter` | nested | `gaussian` | reconstruction filter, see [`filter`] |

pub mod filter;
pub mod tile;

pub use filter::Filter;
pub use tile::Tile;

use crate::error::SceneError;
use crate::image::Image;
use crate::loader::Builder;
use crate::xml::Props;

/// A pixel count in 0..=65536.
fn dimension(p: &Props, name: &str, default: i64) -> Result<u32, SceneError> {
    let v = p.int(name, default)?;
    if !(0..=1 << 16).contains(&v) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a pixel count between 0 and 65536",
        ));
    }
    Ok(v as u32)
}

impl Film {
    /// `<film type="hdrfilm">` (parameters in the table above) with its `<rfilter>`.
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let width = dimension(p, "width", 768)?;
        let height = dimension(p, "height", 576)?;
        if width == 0 || height == 0 {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "the film must be at least 1×1 pixels",
            ));
        }
        let ox = dimension(p, "crop_offset_x", 0)?;
        let oy = dimension(p, "crop_offset_y", 0)?;
        let cw = dimension(p, "crop_width", width.saturating_sub(ox) as i64)?;
        let ch = dimension(p, "crop_height", height.saturating_sub(oy) as i64)?;
        if cw == 0 || ch == 0 || ox + cw > width || oy + ch > height {
            return Err(SceneError::invalid(
                node.loc.clone(),
                format!("the crop window {cw}×{ch} at ({ox}, {oy}) does not fit in the {width}×{height} film"),
            ));
        }
        for (name, allowed) in [
            (
                "pixel_format",
                &["rgb", "rgba", "luminance", "luminance_alpha", "xyz", "xyza"][..],
            ),
            ("component_format", &["float16", "float32", "uint32"][..]),
            ("file_format", &["openexr", "exr", "rgbe", "pfm"][..]),
        ] {
            if let Some(v) = p.string_opt(name)? {
                if !allowed.contains(&v.to_ascii_lowercase().as_str()) {
                    return Err(SceneError::bad_value(
                        p.loc_of(name),
                        name,
                        v,
                        format!("one of {}", allowed.join(", ")),
                    ));
                }
            }
        }
        if p.bool("sample_border", false)? {
            return Err(SceneError::invalid(
                p.loc_of("sample_border"),
                "sample_border = true is not supported",
            ));
        }
        let filters = p.children_of("rfilter");
        if let Some(extra) = filters.get(1) {
            return Err(SceneError::invalid(
                extra.loc.clone(),
                "more than one <rfilter>",
            ));
        }
        let filter = match filters.first() {
            Some(n) => b.rfilter(n)?,
            None => Filter::default(),
        };
        Ok(Film {
            width,
            height,
            crop_offset: (ox, oy),
            crop_size: (cw, ch),
            filter,
        })
    }
}

/// Film geometry and filter.
#[derive(Clone, Debug)]
pub struct Film {
    /// Full film width in pixels.
    pub width: u32,
    /// Full film height in pixels.
    pub height: u32,
    /// Crop window offset `(x, y)` in pixels (top-left).
    pub crop_offset: (u32, u32),
    /// Crop window size in pixels.
    pub crop_size: (u32, u32),
    /// Reconstruction filter.
    pub filter: Filter,
}

impl Film {
    /// Splits the crop window into square tiles of `size` pixels, in row-major order.
    pub fn tiles(&self, size: u32) -> Vec<(u32, u32, u32, u32)> {
        let (cw, ch) = self.crop_size;
        let mut out = Vec::new();
        for y in (0..ch).step_by(size as usize) {
            for x in (0..cw).step_by(size as usize) {
                out.push((x, y, size.min(cw - x), size.min(ch - y)));
            }
        }
        out
    }

    /// Merges developed tiles (in a fixed order, so the sum is deterministic)
    /// and divides by the filter weight.
    pub fn develop(&self, tiles: &[Tile]) -> Image {
        let (cw, ch) = self.crop_size;
        let mut acc = vec![[0.0f32; 4]; (cw * ch) as usize];
        for t in tiles {
            t.merge_into(&mut acc, cw, ch);
        }
        let mut img = Image::new(cw, ch);
        for (p, a) in img.pixels.iter_mut().zip(&acc) {
            if a[3] > 0.0 {
                *p = glam::Vec3::new(a[0], a[1], a[2]) / a[3];
            }
        }
        img
    }
}
