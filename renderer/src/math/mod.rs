//! Small math helpers shared by the whole renderer: RGB, frames, warps, RNG.

pub mod frame;
pub mod pcg;
pub mod spectrum;
pub mod warp;

pub use frame::Frame;
pub use pcg::Pcg32;

/// Linear RGB (Rec. 709 primaries, linear, not sRGB-encoded).
pub type Rgb = glam::Vec3;

/// Relative luminance of linear Rec. 709 RGB (Mitsuba's `luminance`).
#[inline]
pub fn luminance(c: Rgb) -> f32 {
    0.212671 * c.x + 0.715160 * c.y + 0.072169 * c.z
}
