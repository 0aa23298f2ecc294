//! Sample generators. A sampler is seeded per pixel, so results do not
//! depend on the thread count or the tile order.

pub mod independent;

pub use independent::Independent;

use glam::Vec2;

/// A source of uniform samples in `[0, 1)`.
pub trait Sampler {
    /// Prepares sample `index` of the pixel with linear index `pixel`.
    fn start(&mut self, pixel: u64, index: u32);
    /// The next 1-D sample.
    fn next_1d(&mut self) -> f32;
    /// The next 2-D sample.
    fn next_2d(&mut self) -> Vec2 {
        let x = self.next_1d();
        Vec2::new(x, self.next_1d())
    }
}
