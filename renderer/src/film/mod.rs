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

use crate::image::Image;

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
