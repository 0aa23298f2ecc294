//! The cloth in a photo with a border or background that is not cloth (a
//! table, a wall, a frame): detect the background and keep the largest
//! square of cloth, so the albedo ([`crate::albedo::from_photo`]) is made
//! from cloth only.
//!
//! Method, on a copy of the photo box-averaged to at most
//! [`WORK_SIDE`] pixels on its longer side (the region is mapped back to
//! full resolution):
//! 1. each pixel's feature is its log luminance and chromaticity
//!    (`r, g, b / (r + g + b)`), box-averaged over a radius of 1/64 of the
//!    shorter side so the weave's texture does not split the cloth, and
//!    binned in cells of [`LOG_LUM_CELL`] by [`CHROMA_CELL`]; two colours
//!    match when their chromaticity cells are neighbours and their
//!    luminance cells at most [`LUM_SLACK`] apart (light gradients);
//! 2. the background colour is the most common cell of the photo's border
//!    pixels, when it matches at least half of the border and under 5 % of
//!    the central square (an eighth of the shorter side): the photo is taken
//!    of the cloth, so the cloth is at its centre;
//! 3. the background is what a 4-connected flood fill from the border
//!    reaches through pixels that match that colour;
//! 4. the kept region is the largest square without background
//!    (the dynamic programme of the largest all-ones square), less one work
//!    pixel on each side.
//!
//! No background (under 1 % of the photo) gives `None`: the photo is all
//! cloth and is used as it is. A cloth square smaller than a quarter of the
//! shorter side is not trusted either (`None`, and the caller notes it).
//! A background of the cloth's own colours (white cloth on a white table)
//! cannot be told from the cloth by colour and is kept.

use crate::albedo::Photo;
use std::collections::HashSet;

/// Longer side of the working copy, pixels.
pub const WORK_SIDE: usize = 384;
/// Histogram cell in log luminance.
pub const LOG_LUM_CELL: f32 = 0.25;
/// Histogram cell in each chromaticity coordinate.
pub const CHROMA_CELL: f32 = 0.025;
/// Log-luminance cells two matching colours may lie apart (shading).
pub const LUM_SLACK: i32 = 3;

/// The square of cloth kept, in full-resolution pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// Left column.
    pub x: usize,
    /// Top row.
    pub y: usize,
    /// Side.
    pub side: usize,
    /// Fraction of the photo found to be background.
    pub background: f32,
}

type Cell = (i32, i32, i32);

fn feature(c: [f32; 3]) -> [f32; 3] {
    let sum = (c[0] + c[1] + c[2]).max(1e-6);
    let lum = crate::intrinsic::luminance(c).max(1e-4);
    [lum.ln(), c[0] / sum, c[1] / sum]
}

fn cell(f: [f32; 3]) -> Cell {
    (
        (f[0] / LOG_LUM_CELL).floor() as i32,
        (f[1] / CHROMA_CELL).floor() as i32,
        (f[2] / CHROMA_CELL).floor() as i32,
    )
}

/// Whether `c` lies in or next to a cell of `set`, with `lum` extra cells of
/// slack in luminance.
fn near(set: &HashSet<Cell>, c: Cell, lum: i32) -> bool {
    (-lum..=lum).any(|dl| {
        (-1..=1).any(|da| (-1..=1).any(|db| set.contains(&(c.0 + dl, c.1 + da, c.2 + db))))
    })
}

/// Box average of the photo to at most `WORK_SIDE` on its longer side;
/// returns the image, its size and the scale (full pixels per work pixel).
fn shrink(p: &Photo) -> (Vec<[f32; 3]>, usize, usize, f64) {
    let long = p.width.max(p.height);
    let k = long.div_ceil(WORK_SIDE).max(1);
    let (w, h) = (p.width.div_ceil(k), p.height.div_ceil(k));
    let mut out = vec![[0.0f32; 3]; w * h];
    let mut n = vec![0.0f32; w * h];
    for y in 0..p.height {
        for x in 0..p.width {
            let i = (y / k) * w + x / k;
            let c = p.pixels[y * p.width + x];
            for ch in 0..3 {
                out[i][ch] += c[ch];
            }
            n[i] += 1.0;
        }
    }
    for (o, n) in out.iter_mut().zip(&n) {
        for ch in o.iter_mut() {
            *ch /= n.max(1.0);
        }
    }
    (out, w, h, k as f64)
}

/// Box blur with radius `r` (clamped at the edges), by an integral image.
fn box_blur(img: &[[f32; 3]], w: usize, h: usize, r: usize) -> Vec<[f32; 3]> {
    let mut sum = vec![[0.0f64; 3]; (w + 1) * (h + 1)];
    for y in 0..h {
        for x in 0..w {
            for ch in 0..3 {
                sum[(y + 1) * (w + 1) + x + 1][ch] = img[y * w + x][ch] as f64
                    + sum[y * (w + 1) + x + 1][ch]
                    + sum[(y + 1) * (w + 1) + x][ch]
                    - sum[y * (w + 1) + x][ch];
            }
        }
    }
    let mut out = vec![[0.0f32; 3]; w * h];
    for y in 0..h {
        let (y0, y1) = (y.saturating_sub(r), (y + r + 1).min(h));
        for x in 0..w {
            let (x0, x1) = (x.saturating_sub(r), (x + r + 1).min(w));
            let area = ((y1 - y0) * (x1 - x0)) as f64;
            for ch in 0..3 {
                let s = sum[y1 * (w + 1) + x1][ch]
                    - sum[y0 * (w + 1) + x1][ch]
                    - sum[y1 * (w + 1) + x0][ch]
                    + sum[y0 * (w + 1) + x0][ch];
                out[y * w + x][ch] = (s / area) as f32;
            }
        }
    }
    out
}

/// The background mask of an image (`true` = background), by the module's
/// steps 1 to 3.
fn background_mask(img: &[[f32; 3]], w: usize, h: usize) -> Vec<bool> {
    let r = (w.min(h) / 64).max(1);
    let feats: Vec<Cell> = box_blur(img, w, h, r)
        .into_iter()
        .map(|c| cell(feature(c)))
        .collect();
    let count_near = |idx: &mut dyn Iterator<Item = usize>, c: Cell| {
        let one: HashSet<Cell> = [c].into();
        let (mut n, mut all) = (0usize, 0usize);
        for i in idx {
            all += 1;
            n += usize::from(near(&one, feats[i], LUM_SLACK));
        }
        n as f32 / all.max(1) as f32
    };
    let border: Vec<usize> = (0..w)
        .flat_map(|x| [x, (h - 1) * w + x])
        .chain((0..h).flat_map(|y| [y * w, y * w + w - 1]))
        .collect();
    // the border's most common colour cell
    let mut counts = std::collections::HashMap::<Cell, usize>::new();
    for &i in &border {
        *counts.entry(feats[i]).or_default() += 1;
    }
    let Some(mode) = counts
        .into_iter()
        .max_by_key(|&(c, n)| (n, std::cmp::Reverse(c)))
        .map(|(c, _)| c)
    else {
        return vec![false; w * h];
    };
    // background: it holds at least half the border and (near it) under
    // 5 % of the centre, whose cloth the photo is taken of
    let side = (w.min(h) / 8).max(1);
    let (cx, cy) = ((w - side) / 2, (h - side) / 2);
    let mut centre = (cy..cy + side).flat_map(|y| (cx..cx + side).map(move |x| y * w + x));
    let on_border = count_near(&mut border.iter().copied(), mode);
    let in_centre = count_near(&mut centre, mode);
    let mut bg = vec![false; w * h];
    if on_border < 0.5 || in_centre >= 0.05 {
        return bg;
    }
    let colour: HashSet<Cell> = [mode].into();
    let mut stack: Vec<usize> = border;
    while let Some(i) = stack.pop() {
        if bg[i] || !near(&colour, feats[i], LUM_SLACK) {
            continue;
        }
        bg[i] = true;
        let (x, y) = (i % w, i / w);
        if x > 0 {
            stack.push(i - 1);
        }
        if x + 1 < w {
            stack.push(i + 1);
        }
        if y > 0 {
            stack.push(i - w);
        }
        if y + 1 < h {
            stack.push(i + w);
        }
    }
    bg
}

/// The largest square without background: `(x, y, side)`.
fn largest_square(bg: &[bool], w: usize, h: usize) -> (usize, usize, usize) {
    let mut dp = vec![0usize; w * h];
    let mut best = (0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            if bg[i] {
                continue;
            }
            dp[i] = if x == 0 || y == 0 {
                1
            } else {
                1 + dp[i - 1].min(dp[i - w]).min(dp[i - w - 1])
            };
            if dp[i] > best.2 {
                best = (x + 1 - dp[i], y + 1 - dp[i], dp[i]);
            }
        }
    }
    best
}

/// The square of cloth to keep, or `None` when the photo has no background
/// (or the cloth found is too small to trust); module docs.
pub fn cloth_square(p: &Photo) -> Option<Region> {
    if p.width < 8 || p.height < 8 || p.pixels.len() != p.width * p.height {
        return None;
    }
    let (img, w, h, k) = shrink(p);
    let bg = background_mask(&img, w, h);
    let background = bg.iter().filter(|&&b| b).count() as f32 / bg.len() as f32;
    if background < 0.01 {
        return None;
    }
    let (x, y, side) = largest_square(&bg, w, h);
    if side * 4 < w.min(h) {
        return None;
    }
    // to full resolution, inside the photo and inside the cloth (the shrunk
    // pixels at the square's edge may hold some background)
    let x0 = ((x as f64 + 1.0) * k).round() as usize;
    let y0 = ((y as f64 + 1.0) * k).round() as usize;
    let s = ((side as f64 - 2.0).max(1.0) * k).floor() as usize;
    let s = s
        .min(p.width.saturating_sub(x0))
        .min(p.height.saturating_sub(y0));
    (s >= 8).then_some(Region {
        x: x0,
        y: y0,
        side: s,
        background,
    })
}

/// The photo cut to `r`.
pub fn crop(p: &Photo, r: &Region) -> Photo {
    let mut pixels = Vec::with_capacity(r.side * r.side);
    for y in r.y..r.y + r.side {
        pixels.extend_from_slice(&p.pixels[y * p.width + r.x..y * p.width + r.x + r.side]);
    }
    Photo {
        width: r.side,
        height: r.side,
        pixels,
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A printed cloth (ecru ground, navy stripes, red dots; a light
    /// gradient and a 2-pixel weave relief) of `side` pixels, placed at
    /// `(ox, oy)` on a `w` x `h` grey-green table with its own gradient and
    /// grain. Returns the photo and the cloth's true albedo at each pixel
    /// (`None` on the table).
    pub(crate) fn cloth_on_table(
        w: usize,
        h: usize,
        (ox, oy, side): (usize, usize, usize),
    ) -> (Photo, Vec<Option<[f32; 3]>>) {
        let (ecru, navy, red) = ([0.70, 0.60, 0.45], [0.05, 0.07, 0.20], [0.60, 0.08, 0.06]);
        let table = [0.16, 0.22, 0.18];
        let mut pixels = Vec::with_capacity(w * h);
        let mut truth = Vec::with_capacity(w * h);
        for y in 0..h {
            for x in 0..w {
                let light = 0.7 + 0.5 * x as f32 / w as f32;
                let inside = (ox..ox + side).contains(&x) && (oy..oy + side).contains(&y);
                if inside {
                    let (u, v) = ((x - ox) as f32 / side as f32, (y - oy) as f32 / side as f32);
                    let (cx, cy) = ((u * 5.0).fract() - 0.5, (v * 5.0).fract() - 0.5);
                    let a = if (u * 7.0).fract() < 0.25 {
                        navy
                    } else if cx * cx + cy * cy < 0.04 {
                        red
                    } else {
                        ecru
                    };
                    let relief = if (x / 2 + y / 2) % 2 == 0 { 1.04 } else { 0.96 };
                    pixels.push(a.map(|c| c * light * relief));
                    truth.push(Some(a));
                } else {
                    let grain = 1.0 + 0.05 * ((x * 7 + y * 13) % 11) as f32 / 11.0;
                    pixels.push(table.map(|c| c * light * grain));
                    truth.push(None);
                }
            }
        }
        (
            Photo {
                width: w,
                height: h,
                pixels,
            },
            truth,
        )
    }

    #[test]
    fn finds_the_cloth_off_centre_on_a_table() {
        let (w, h) = (320, 240);
        let cloth = (130, 30, 170);
        let (photo, truth) = cloth_on_table(w, h, cloth);
        let r = cloth_square(&photo).expect("a background");
        // all kept pixels are cloth, and most of the cloth is kept
        for y in r.y..r.y + r.side {
            for x in r.x..r.x + r.side {
                assert!(
                    truth[y * w + x].is_some(),
                    "table pixel {x},{y} kept: {r:?}"
                );
            }
        }
        assert!(r.side * 10 >= cloth.2 * 9, "{r:?}");
        let true_bg = 1.0 - (cloth.2 * cloth.2) as f32 / (w * h) as f32;
        assert!((r.background - true_bg).abs() < 0.05, "{r:?} vs {true_bg}");
        let c = crop(&photo, &r);
        assert_eq!((c.width, c.height), (r.side, r.side));
        assert_eq!(c.pixels[0], photo.pixels[r.y * w + r.x]);
    }

    #[test]
    fn a_photo_of_cloth_only_is_kept_whole() {
        // the cloth filling the frame: stripes and dots touch every border
        let (photo, _) = cloth_on_table(200, 200, (0, 0, 200));
        assert_eq!(cloth_square(&photo), None);
    }
}
