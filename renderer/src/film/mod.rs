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
//! The sums are exact fixed-point integers ([`exact`]), so they do not
//! depend on the order in which samples are splatted. A render of a
//! [`Rect`] `region` of the crop window (`render --tile`/`--crop`) splats
//! into its [`Film::window`]: the region grown by the filter's border
//! ([`Film::border`]) and clipped to the crop window. Neighbouring regions'
//! windows overlap by that border, and adding their sums where they overlap
//! gives every pixel exactly the splats a render of the whole window gives
//! it, across the seam too.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `width`, `height` | integer | 768, 576 | full film size in pixels |
//! | `crop_offset_x/y` | integer | 0 | top-left corner of the rendered window |
//! | `crop_width/height` | integer | full size | size of the rendered window |
//! | `pixel_format`, `component_format`, `file_format` | string | rgb, float16, openexr | accepted; output is RGB float32 EXR or PNG by file extension |
//! | `rfilter` | nested | `gaussian` | reconstruction filter, see [`filter`] |

pub mod exact;
pub mod filter;
pub mod tile;

pub use filter::Filter;
pub use tile::Tile;

use crate::error::SceneError;
use crate::image::Image;
use crate::loader::Builder;
use crate::xml::Props;
use exact::Sums;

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

/// A rectangle of pixels `[x, x+w) × [y, y+h)`, crop-relative unless said otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rect {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Width in pixels.
    pub w: u32,
    /// Height in pixels.
    pub h: u32,
}

impl Rect {
    /// The rectangle `[x, x+w) × [y, y+h)`.
    pub const fn new(x: u32, y: u32, w: u32, h: u32) -> Self {
        Self { x, y, w, h }
    }

    /// Number of pixels.
    pub fn area(&self) -> u64 {
        self.w as u64 * self.h as u64
    }

    /// Whether the rectangle has no pixel.
    pub fn is_empty(&self) -> bool {
        self.w == 0 || self.h == 0
    }

    /// Whether `other` lies inside this rectangle.
    pub fn contains(&self, other: &Rect) -> bool {
        other.x >= self.x
            && other.y >= self.y
            && other.x as u64 + other.w as u64 <= self.x as u64 + self.w as u64
            && other.y as u64 + other.h as u64 <= self.y as u64 + self.h as u64
    }

    /// Whether pixel `(x, y)` lies inside.
    #[inline]
    pub fn contains_pixel(&self, x: u32, y: u32) -> bool {
        x >= self.x && y >= self.y && x - self.x < self.w && y - self.y < self.h
    }

    /// The index of pixel `(x, y)` (inside) in a row-major buffer of this rectangle.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> usize {
        ((y - self.y) as usize) * self.w as usize + (x - self.x) as usize
    }

    /// Splits the rectangle into tiles of `size` pixels, in row-major order.
    pub fn tiles(&self, size: u32) -> Vec<Rect> {
        let mut out = Vec::new();
        for y in (0..self.h).step_by(size as usize) {
            for x in (0..self.w).step_by(size as usize) {
                out.push(Rect::new(
                    self.x + x,
                    self.y + y,
                    size.min(self.w - x),
                    size.min(self.h - y),
                ));
            }
        }
        out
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
    /// The crop window, crop-relative: `(0, 0, crop width, crop height)`.
    pub fn crop_rect(&self) -> Rect {
        Rect::new(0, 0, self.crop_size.0, self.crop_size.1)
    }

    /// How many pixels beyond its own a sample can reach: `⌈r − ½⌉` for a
    /// filter of radius `r` (0 for the pixel box).
    pub fn border(&self) -> u32 {
        if self.filter.is_pixel_box() {
            0
        } else {
            (self.filter.radius() - 0.5).ceil().max(0.0) as u32
        }
    }

    /// The pixels the samples of `region` splat into: `region` grown by
    /// [`border`](Self::border) on every side, clipped to the crop window.
    pub fn window(&self, region: &Rect) -> Rect {
        let b = self.border();
        let (cw, ch) = self.crop_size;
        let x0 = region.x.saturating_sub(b);
        let y0 = region.y.saturating_sub(b);
        let x1 = (region.x + region.w + b).min(cw);
        let y1 = (region.y + region.h + b).min(ch);
        Rect::new(x0, y0, x1 - x0, y1 - y0)
    }

    /// Splits the crop window into square tiles of `size` pixels, in row-major order.
    pub fn tiles(&self, size: u32) -> Vec<Rect> {
        self.crop_rect().tiles(size)
    }

    /// Adds the tiles' sums (their order does not matter, see [`exact`]) and
    /// develops the crop window.
    pub fn develop(&self, tiles: &[Tile]) -> Image {
        let window = self.crop_rect();
        let mut acc = vec![[0i128; 4]; window.area() as usize];
        for t in tiles {
            t.merge_into(&mut acc, &window);
        }
        develop(&acc, &window)
    }
}

/// The image of the sums `acc` of `window` (row-major): `Σ w·L / Σ w` per
/// pixel, black where no sample reached.
pub fn develop(acc: &[Sums], window: &Rect) -> Image {
    let mut img = Image::new(window.w, window.h);
    for (p, a) in img.pixels.iter_mut().zip(acc) {
        *p = glam::Vec3::from_array(exact::ratio(a));
    }
    img
}
