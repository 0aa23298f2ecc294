//! A rectangular block of the crop window with a border as wide as the
//! filter, accumulating `(Σ w·L, Σ w)` per pixel (Mitsuba `ImageBlock`) in
//! exact fixed point ([`super::exact`]).

use super::exact::{self, RadianceRounding, Sums};
use super::{Filter, Rect};
use crate::math::Rgb;

/// Accumulated samples of one tile.
#[derive(Clone, Debug)]
pub struct Tile {
    /// Crop-relative x of the tile's first pixel, border included (may be negative).
    x0: i32,
    /// Crop-relative y of the tile's first pixel, border included.
    y0: i32,
    w: u32,
    h: u32,
    acc: Vec<Sums>,
    filter: Filter,
    border: i32,
    /// Radiance channels clamped so far.
    pub rounding: RadianceRounding,
}

impl Tile {
    /// An empty tile covering crop-relative pixels `rect`, plus the filter border.
    pub fn new(rect: Rect, filter: Filter) -> Self {
        let border = if filter.is_pixel_box() {
            0
        } else {
            (filter.radius() - 0.5).ceil().max(0.0) as i32
        };
        let (bw, bh) = (rect.w + 2 * border as u32, rect.h + 2 * border as u32);
        Self {
            x0: rect.x as i32 - border,
            y0: rect.y as i32 - border,
            w: bw,
            h: bh,
            acc: vec![[0; 4]; (bw * bh) as usize],
            filter,
            border,
            rounding: RadianceRounding::default(),
        }
    }

    /// Adds radiance `l` of a sample at crop-relative continuous position `(px, py)`.
    #[inline]
    pub fn put(&mut self, px: f32, py: f32, l: Rgb) {
        if !l.is_finite() {
            return;
        }
        let r = &mut self.rounding;
        let lq = [
            exact::radiance(l.x, r),
            exact::radiance(l.y, r),
            exact::radiance(l.z, r),
        ];
        if self.border == 0 && self.filter.is_pixel_box() {
            let ix = px.floor() as i32 - self.x0;
            let iy = py.floor() as i32 - self.y0;
            if ix >= 0 && iy >= 0 && (ix as u32) < self.w && (iy as u32) < self.h {
                let a = &mut self.acc[(iy as u32 * self.w + ix as u32) as usize];
                exact::splat(a, &lq, exact::weight(1.0));
            }
            return;
        }
        let r = self.filter.radius();
        let lo_x = ((px - r - 0.5).ceil() as i32).max(self.x0);
        let hi_x = ((px + r - 0.5).floor() as i32).min(self.x0 + self.w as i32 - 1);
        let lo_y = ((py - r - 0.5).ceil() as i32).max(self.y0);
        let hi_y = ((py + r - 0.5).floor() as i32).min(self.y0 + self.h as i32 - 1);
        let mut wx = [0.0f32; 32];
        for (k, x) in (lo_x..=hi_x).enumerate().take(32) {
            wx[k] = self.filter.eval(x as f32 + 0.5 - px);
        }
        for y in lo_y..=hi_y {
            let wy = self.filter.eval(y as f32 + 0.5 - py);
            if wy == 0.0 {
                continue;
            }
            let row = ((y - self.y0) as u32 * self.w) as usize;
            for (k, x) in (lo_x..=hi_x).enumerate().take(32) {
                let w = exact::weight(wx[k] * wy);
                if w != 0 {
                    exact::splat(&mut self.acc[row + (x - self.x0) as usize], &lq, w);
                }
            }
        }
    }

    /// Adds this tile into the sums `acc` of `window` (row-major, crop-relative),
    /// dropping what falls outside the window.
    pub fn merge_into(&self, acc: &mut [Sums], window: &Rect) {
        for ty in 0..self.h {
            let y = self.y0 + ty as i32;
            if y < 0 || !(window.y..window.y + window.h).contains(&(y as u32)) {
                continue;
            }
            for tx in 0..self.w {
                let x = self.x0 + tx as i32;
                if x < 0 || !(window.x..window.x + window.w).contains(&(x as u32)) {
                    continue;
                }
                let s = &self.acc[(ty * self.w + tx) as usize];
                exact::add(&mut acc[window.index(x as u32, y as u32)], s);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::Film;
    use glam::Vec3;

    #[test]
    fn constant_radiance_develops_to_itself() {
        for filter in [
            Filter::Box { radius: 0.5 },
            Filter::Tent { radius: 1.0 },
            Filter::default(),
        ] {
            let film = Film {
                width: 8,
                height: 6,
                crop_offset: (0, 0),
                crop_size: (8, 6),
                filter,
            };
            let mut rng = crate::math::Pcg32::new(3, 0);
            let tiles: Vec<Tile> = film
                .tiles(4)
                .into_iter()
                .map(|r| {
                    let mut t = Tile::new(r, filter);
                    for py in r.y..r.y + r.h {
                        for px in r.x..r.x + r.w {
                            for _ in 0..4 {
                                t.put(
                                    px as f32 + rng.next_f32(),
                                    py as f32 + rng.next_f32(),
                                    Vec3::splat(0.25),
                                );
                            }
                        }
                    }
                    t
                })
                .collect();
            let img = film.develop(&tiles);
            assert!(
                img.pixels
                    .iter()
                    .all(|p| (*p - Vec3::splat(0.25)).abs().max_element() < 1e-5),
                "{filter:?}"
            );
        }
    }
}
