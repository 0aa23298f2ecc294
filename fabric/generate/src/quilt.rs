//! Image quilting on a torus: a tileable texture made of patches of a
//! (non-tileable) source image, joined along minimal-error cuts, with no
//! blending, so every output pixel is a source pixel and prints stay sharp.
//!
//! Method: A. A. Efros and W. T. Freeman, "Image quilting for texture
//! synthesis and transfer", SIGGRAPH 2001, section 2, on a toroidal output.
//! The `n` x `n` output is cut into `k` x `k` cells (`k` from
//! [`cells_per_side`]); the patch of cell `(i, j)` covers the cell and an
//! overlap of `o` pixels (a quarter of a cell) into the next cell right and
//! below, modulo `n`; a patch of the first column also reaches `o` pixels
//! left across the wrap, so that it cuts against the last column of the
//! band above where the two meet. Patches are placed in raster order. For each, every
//! source position on a grid (at most 49 x 49 positions) is scored by the
//! sum of squared differences with what is already in its overlaps (the
//! cells left and above, across the wrap for the first column; for the
//! last column and row also the first column and row), and one is taken among those within 10 % of
//! the best (a hash of the cell chooses, so the result is deterministic).
//! In each overlap a minimal-error path (dynamic programming over the
//! squared-difference map, one pixel step sideways per row) divides the old
//! pixels from the new: left of the left cut and above the top cut stay,
//! and for the wrap patches right of the right cut and below the bottom cut
//! stay. The last patches cut against the first ones, so the tile edges are
//! cuts like the others and the tile repeats without a visible seam.
//!
//! | parameter | value |
//! |---|---|
//! | cells per side `k` | `n / 48`, clamped to 2..8 |
//! | overlap `o` | a quarter of a cell, at least 1 pixel |
//! | candidates | source positions on a grid of at most 49 x 49 |
//! | tolerance | 10 % above the best overlap error |
//! | search | each candidate scored on at most 2048 overlap pixels, evenly spread |

/// Most overlap pixels a candidate patch is scored on (the cut uses all).
const SEARCH_PIXELS: usize = 2048;

/// Cells per side for an `n`-pixel tile.
pub fn cells_per_side(n: usize) -> usize {
    (n / 48).clamp(2, 8)
}

/// A hash in `[0, 1)` of a cell (SplitMix64 finaliser).
fn cell_hash(i: usize, j: usize) -> f64 {
    let mut z = (i as u64) << 32 ^ j as u64 ^ 0x9e37_79b9_7f4a_7c15;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

fn d2(a: [f32; 3], b: [f32; 3]) -> f32 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum()
}

/// The minimal-error path through a `w` (across) x `h` (along) cost map
/// (`cost[t * w + a]`): for each of the `h` steps along, the index across.
fn min_cut(cost: &[f32], w: usize, h: usize) -> Vec<usize> {
    let mut acc = cost[..w].to_vec();
    let mut from = vec![0usize; w * h];
    for t in 1..h {
        let mut next = vec![0.0f32; w];
        for a in 0..w {
            let (mut best, mut arg) = (acc[a], a);
            if a > 0 && acc[a - 1] < best {
                (best, arg) = (acc[a - 1], a - 1);
            }
            if a + 1 < w && acc[a + 1] < best {
                (best, arg) = (acc[a + 1], a + 1);
            }
            next[a] = best + cost[t * w + a];
            from[t * w + a] = arg;
        }
        acc = next;
    }
    let mut a = (0..w)
        .min_by(|&x, &y| acc[x].total_cmp(&acc[y]).then(x.cmp(&y)))
        .unwrap_or(0);
    let mut path = vec![0; h];
    for t in (0..h).rev() {
        path[t] = a;
        a = from[t * w + a];
    }
    path
}

/// An `n` x `n` tileable quilt of the `n` x `n` source `src` (row-major).
pub fn quilt(src: &[[f32; 3]], n: usize) -> Vec<[f32; 3]> {
    let k = cells_per_side(n);
    let edge = |i: usize| i * n / k;
    let mut out = vec![[0.0f32; 3]; n * n];
    let mut filled = vec![false; n * n];
    for j in 0..k {
        for i in 0..k {
            let (x0, y0) = (edge(i), edge(j));
            let (cw, ch) = (edge(i + 1) - x0, edge(j + 1) - y0);
            let o = (cw.min(ch) / 4).max(1);
            // the first column reaches o pixels left, across the wrap, to
            // cut against the last column of the band above
            let ext = if i == 0 { o } else { 0 };
            let (bw, bh) = (ext + cw + o, ch + o);
            if bw > n || bh > n {
                return src.to_vec();
            }
            let xs = (x0 + n - ext) % n;
            let at = |px: usize, py: usize| ((y0 + py) % n) * n + (xs + px) % n;
            // overlap pixels already filled; the search scores at most
            // SEARCH_PIXELS of them, evenly spread
            let filled_overlap: Vec<(usize, usize)> = (0..bh)
                .flat_map(|py| (0..bw).map(move |px| (px, py)))
                .filter(|&(px, py)| filled[at(px, py)])
                .collect();
            let overlap: Vec<(usize, usize)> = filled_overlap
                .iter()
                .copied()
                .step_by(filled_overlap.len().div_ceil(SEARCH_PIXELS).max(1))
                .collect();
            let (rx, ry) = (n - bw, n - bh);
            let (sx_step, sy_step) = ((rx / 48).max(1), (ry / 48).max(1));
            let mut scored: Vec<(f32, usize, usize)> = Vec::new();
            for sy in (0..=ry).step_by(sy_step) {
                for sx in (0..=rx).step_by(sx_step) {
                    let e: f32 = overlap
                        .iter()
                        .map(|&(px, py)| d2(src[(sy + py) * n + sx + px], out[at(px, py)]))
                        .sum();
                    scored.push((e, sx, sy));
                }
            }
            let best = scored.iter().map(|s| s.0).fold(f32::INFINITY, f32::min);
            let near: Vec<&(f32, usize, usize)> =
                scored.iter().filter(|s| s.0 <= 1.1 * best + 1e-9).collect();
            let pick = near[((cell_hash(i, j) * near.len() as f64) as usize).min(near.len() - 1)];
            let (sx, sy) = (pick.1, pick.2);
            let new = |px: usize, py: usize| src[(sy + py) * n + sx + px];
            let err = |px: usize, py: usize| {
                let q = at(px, py);
                if filled[q] {
                    d2(new(px, py), out[q])
                } else {
                    0.0
                }
            };
            // keep[p] = the old pixel stays
            let mut keep = vec![false; bw * bh];
            let vertical_cut = |cols: std::ops::Range<usize>| {
                let w = cols.len();
                let cost: Vec<f32> = (0..bh)
                    .flat_map(|py| cols.clone().map(move |px| (px, py)))
                    .map(|(px, py)| err(px, py))
                    .collect();
                min_cut(&cost, w, bh)
            };
            let horizontal_cut = |rows: std::ops::Range<usize>| {
                let h = rows.len();
                let cost: Vec<f32> = (0..bw)
                    .flat_map(|px| rows.clone().map(move |py| (px, py)))
                    .map(|(px, py)| err(px, py))
                    .collect();
                min_cut(&cost, h, bw)
            };
            if i > 0 || ext > 0 {
                let cut = vertical_cut(0..o);
                for py in 0..bh {
                    for px in 0..cut[py] {
                        keep[py * bw + px] = true;
                    }
                }
            }
            if i == k - 1 {
                let start = ext + cw;
                let cut = vertical_cut(start..bw);
                for py in 0..bh {
                    for px in start + cut[py] + 1..bw {
                        keep[py * bw + px] = true;
                    }
                }
            }
            if j > 0 {
                let cut = horizontal_cut(0..o);
                for px in 0..bw {
                    for py in 0..cut[px] {
                        keep[py * bw + px] = true;
                    }
                }
            }
            if j == k - 1 {
                let cut = horizontal_cut(ch..bh);
                for px in 0..bw {
                    for py in ch + cut[px] + 1..bh {
                        keep[py * bw + px] = true;
                    }
                }
            }
            for py in 0..bh {
                for px in 0..bw {
                    let q = at(px, py);
                    if !(filled[q] && keep[py * bw + px]) {
                        out[q] = new(px, py);
                        filled[q] = true;
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_cut_follows_the_cheap_valley() {
        // 5 across, 4 along; zero cost on the path 1, 2, 3, 3
        let path = [1usize, 2, 3, 3];
        let cost: Vec<f32> = (0..4)
            .flat_map(|t| (0..5).map(move |a| if a == path[t] { 0.0 } else { 1.0 }))
            .collect();
        assert_eq!(min_cut(&cost, 5, 4), path);
    }

    /// A smooth, non-periodic colour field: a gradient and sines whose
    /// periods do not divide the tile, so its opposite edges differ.
    fn smooth_field(n: usize) -> Vec<[f32; 3]> {
        (0..n * n)
            .map(|i| {
                let (x, y) = ((i % n) as f32 / n as f32, (i / n) as f32 / n as f32);
                let w = |a: f32, b: f32, c: f32| 0.5 + 0.2 * (a * x + b * y + c).sin();
                [
                    0.3 * x + w(23.0, 7.0, 0.3),
                    0.2 * y + w(-11.0, 19.0, 1.1),
                    w(5.0, 29.0, 2.0) * 0.8,
                ]
            })
            .collect()
    }

    #[test]
    fn a_smooth_field_becomes_seamless() {
        use crate::albedo::{seam_energy, Albedo};
        let n = 128;
        let src = smooth_field(n);
        let raw = seam_energy(&Albedo {
            size: n,
            pixels: src.clone(),
        });
        assert!(!raw.seamless(), "the source has a seam: {raw:?}");
        let q = seam_energy(&Albedo {
            size: n,
            pixels: quilt(&src, n),
        });
        assert!(q.seamless(), "{q:?}");
        eprintln!(
            "seam / median boundary energy: source {:?}, quilt {:?}",
            [
                raw.seam[0] / raw.interior_median[0],
                raw.seam[1] / raw.interior_median[1]
            ],
            [
                q.seam[0] / q.interior_median[0],
                q.seam[1] / q.interior_median[1]
            ]
        );
    }

    #[test]
    fn every_output_pixel_is_a_source_pixel() {
        let n = 96;
        let src: Vec<[f32; 3]> = (0..n * n)
            .map(|i| {
                let (x, y) = (i % n, i / n);
                [
                    x as f32 / n as f32,
                    y as f32 / n as f32,
                    ((x * 7 + y * 3) % 11) as f32 / 11.0,
                ]
            })
            .collect();
        let q = quilt(&src, n);
        assert_eq!(q.len(), n * n);
        for c in &q {
            assert!(src.contains(c), "{c:?} is a blend");
        }
        // deterministic
        assert_eq!(q, quilt(&src, n));
    }
}
