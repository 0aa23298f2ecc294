//! Albedo maps: microstructure-free, seamlessly tileable colour at a chosen
//! resolution, from a pattern and a palette, or from a photo.
//!
//! Seamless by construction: every pattern is a function of the pixel's
//! position on a torus. Stripes, checks, gingham, tartan setts and dot grids
//! use periods that divide the tile; the noise is the woven model's periodic
//! gradient noise (`fabric::woven::noise::perlin2`, its lattice taken modulo
//! the period; one octave per power of two), so the left and right (top and
//! bottom) edges meet as any two interior neighbours do. Florals are noise-shaped five-petal flowers on a
//! jittered periodic grid, drawn with wrapped distances.
//!
//! Nothing at the weave scale is drawn: the woven model supplies yarn
//! structure, so the albedo only carries print, yarn-dyed pattern and colour
//! (paper section "Albedo generation", which used a diffusion model).
//!
//! With a photo ([`from_photo`]; the generator first cuts away a background
//! that is not cloth, [`crate::photo_region`]): resample its central square to the tile,
//! divide out the shading by an intrinsic-image decomposition (colour
//! Retinex with a Poisson solve, [`crate::intrinsic`]: the light gradient,
//! wrinkles and low-contrast relief go, print edges stay sharp), and make it
//! tileable by image quilting on a torus ([`crate::quilt`], Efros and
//! Freeman 2001: patches of the photo joined along minimal-error cuts, no
//! cross-fading, so no ghosted double images and every pixel a photo pixel).
//!
//! | pattern | parameters | look |
//! |---|---|---|
//! | `solid` | colour, optional heather | plain dyed cloth |
//! | `stripes` | period, duty, 2 colours | warp stripes (vertical) |
//! | `pinstripe` | thin line | fine stripe |
//! | `checks` | period, 2 colours | block check |
//! | `gingham` | period, colour on white | equal stripes both ways, half tones where they cross |
//! | `tartan` | symmetric sett, 3 colours | warp and weft stripes blended 50/50 |
//! | `polka` | dot grid, radius | dots |
//! | `floral` | seeded flowers | noise-shaped printed flowers |

use crate::colors::delta_e_rgb;
use fabric::woven::noise;

/// A linear-RGB square image, row-major, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Albedo {
    /// Width and height in pixels.
    pub size: usize,
    /// `size * size` linear RGB pixels.
    pub pixels: Vec<[f32; 3]>,
}

/// A print or yarn-dyed pattern; [`Pattern::name`] is its lower-case
/// name, `Pattern::VARIANTS` ([`strum::VariantArray`]) the list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, strum::VariantArray, strum::IntoStaticStr)]
#[strum(serialize_all = "lowercase")]
pub enum Pattern {
    /// One colour.
    Solid,
    /// Vertical stripes, duty = ground fraction.
    Stripes,
    /// Thin vertical lines.
    Pinstripe,
    /// Block checks.
    Checks,
    /// Gingham.
    Gingham,
    /// Tartan / plaid sett.
    Tartan,
    /// Polka dots.
    #[strum(serialize = "polka dots")]
    Polka,
    /// Noise-based florals.
    Floral,
}

/// Every word [`Pattern::from_word`] reads.
pub const PATTERN_WORDS: &[&str] = &[
    "stripe",
    "stripes",
    "striped",
    "stripy",
    "awning",
    "ticking",
    "pinstripe",
    "pinstripes",
    "pinstriped",
    "pin-stripe",
    "chalkstripe",
    "chalk-stripe",
    "check",
    "checks",
    "checked",
    "checkered",
    "chequered",
    "windowpane",
    "gingham",
    "vichy",
    "tartan",
    "plaid",
    "madras",
    "buffalo",
    "polka",
    "dots",
    "dotted",
    "spots",
    "spotted",
    "dot",
    "floral",
    "florals",
    "flowers",
    "flowered",
    "flower",
    "botanical",
    "paisley",
    "liberty",
    "chintz",
];

impl Pattern {
    /// The pattern a word names.
    pub fn from_word(w: &str) -> Option<Self> {
        Some(match w {
            "stripe" | "stripes" | "striped" | "stripy" | "awning" | "ticking" => Self::Stripes,
            "pinstripe" | "pinstripes" | "pinstriped" | "pin-stripe" | "chalkstripe"
            | "chalk-stripe" => Self::Pinstripe,
            "check" | "checks" | "checked" | "checkered" | "chequered" | "windowpane" => {
                Self::Checks
            }
            "gingham" | "vichy" => Self::Gingham,
            "tartan" | "plaid" | "madras" | "buffalo" => Self::Tartan,
            "polka" | "dots" | "dotted" | "spots" | "spotted" | "dot" => Self::Polka,
            "floral" | "florals" | "flowers" | "flowered" | "flower" | "botanical" | "paisley"
            | "liberty" | "chintz" => Self::Floral,
            _ => return None,
        })
    }

    /// Lower-case name (`polka dots`).
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// Periodic noise in `[0, 1]` at `(u, v)` in tile units, `period` lattice
/// cells per tile: the woven model's gradient noise
/// ([`fabric::woven::noise::perlin2`], range `[−1, 1]`) mapped by
/// `(1 + N)/2`, so the albedo and the yarn model share one noise and one hash.
pub fn periodic_noise(u: f32, v: f32, period: u32, seed: u32) -> f32 {
    let p = period.max(1);
    let (n, _) = noise::perlin2(u as f64 * p as f64, v as f64 * p as f64, (p, p), seed);
    0.5 + 0.5 * n
}

/// A hash of `(i, j, k)` and the seed in `[0, 1)` (the woven model's hash).
fn unit_hash(seed: u32, i: u32, j: u32, k: u32) -> f32 {
    noise::unit(noise::hash3(seed ^ k.wrapping_mul(0x9e37_79b9), i, j))
}

/// Periodic fBm: `octaves` octaves from `base` cells per tile, doubling.
pub fn periodic_fbm(u: f32, v: f32, base: u32, octaves: u32, seed: u32) -> f32 {
    let (mut sum, mut amp, mut norm) = (0.0, 1.0, 0.0);
    for o in 0..octaves {
        sum += amp * periodic_noise(u, v, base << o, seed.wrapping_add(o * 7919));
        norm += amp;
        amp *= 0.5;
    }
    sum / norm
}

fn lerp3(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

fn scale3(a: [f32; 3], s: f32) -> [f32; 3] {
    [
        (a[0] * s).clamp(0.0, 1.0),
        (a[1] * s).clamp(0.0, 1.0),
        (a[2] * s).clamp(0.0, 1.0),
    ]
}

/// Wrapped distance on the unit torus.
fn wrap_d(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(1.0);
    d.min(1.0 - d)
}

/// A symmetric tartan sett in thread counts: ground, accent, ground, line.
const SETT: [(usize, u32); 4] = [(0, 24), (1, 8), (0, 4), (2, 2)];

fn sett_colour(t: f32, palette: &[[f32; 3]]) -> [f32; 3] {
    // mirrored sett: the sequence then its reverse, per period
    let half: u32 = SETT.iter().map(|s| s.1).sum();
    let n = 2 * half;
    let k = ((t.rem_euclid(1.0) * n as f32) as u32).min(n - 1);
    let k = if k < half { k } else { n - 1 - k };
    let mut acc = 0;
    for (c, count) in SETT {
        acc += count;
        if k < acc {
            return palette[c.min(palette.len() - 1)];
        }
    }
    palette[0]
}

/// What to draw.
#[derive(Clone, Debug)]
pub struct AlbedoSpec {
    /// The pattern.
    pub pattern: Pattern,
    /// Ground first, then accents (linear RGB); at least one.
    pub palette: Vec<[f32; 3]>,
    /// Pattern repeats per tile (stripes, checks, dots, flowers).
    pub repeats: u32,
    /// Heather/fleck amplitude (0 = none).
    pub heather: f32,
    /// Slub/mottle amplitude of the dyed ground (0 = none).
    pub mottle: f32,
    /// Seed of the noise and the flowers.
    pub seed: u32,
}

/// Draws `spec` at `size` x `size`.
pub fn generate(spec: &AlbedoSpec, size: usize) -> Albedo {
    let size = size.max(8);
    let pal = if spec.palette.is_empty() {
        vec![[0.5; 3]]
    } else {
        spec.palette.clone()
    };
    let g = pal[0];
    let a1 = *pal.get(1).unwrap_or(&[0.9, 0.9, 0.88]);
    let r = spec.repeats.max(1) as f32;
    let mut flowers = Vec::new();
    if spec.pattern == Pattern::Floral {
        let n = spec.repeats.max(1);
        for j in 0..n {
            for i in 0..n {
                let h = |k: u32| unit_hash(spec.seed, i, j, k);
                // flowers stay inside their cell, so cell edges (and the tile
                // edge) are ground
                let (cx, cy) = (
                    (i as f32 + 0.35 + 0.3 * h(1)) / n as f32,
                    (j as f32 + 0.35 + 0.3 * h(2)) / n as f32,
                );
                let rad = (0.2 + 0.06 * h(3)) / n as f32;
                let rot = h(4) * std::f32::consts::TAU;
                let colour = if pal.len() > 2 && h(5) > 0.5 {
                    pal[2]
                } else {
                    a1
                };
                flowers.push((cx, cy, rad, rot, colour));
            }
        }
    }
    let mut pixels = Vec::with_capacity(size * size);
    for y in 0..size {
        for x in 0..size {
            let (u, v) = (
                (x as f32 + 0.5) / size as f32,
                (y as f32 + 0.5) / size as f32,
            );
            let frac = |t: f32| (t * r).rem_euclid(1.0);
            let mut c = match spec.pattern {
                Pattern::Solid => g,
                // phases put the tile edge in the middle of the ground
                Pattern::Stripes => {
                    if frac(u + 0.3 / r) < 0.6 {
                        g
                    } else {
                        a1
                    }
                }
                Pattern::Pinstripe => {
                    if frac(u + 0.46 / r) < 0.92 {
                        g
                    } else {
                        a1
                    }
                }
                Pattern::Checks => {
                    if (frac(u + 0.25 / r) < 0.5) == (frac(v + 0.25 / r) < 0.5) {
                        g
                    } else {
                        a1
                    }
                }
                Pattern::Gingham => {
                    let (cu, cv) = (frac(u + 0.25 / r) < 0.5, frac(v + 0.25 / r) < 0.5);
                    // colour where both stripes are coloured, half tone where one is
                    match (cu, cv) {
                        (true, true) => g,
                        (false, false) => a1,
                        _ => lerp3(g, a1, 0.5),
                    }
                }
                Pattern::Tartan => {
                    let rr = (spec.repeats / 2).max(1) as f32;
                    lerp3(sett_colour(u * rr, &pal), sett_colour(v * rr, &pal), 0.5)
                }
                Pattern::Polka => {
                    let (du, dv) = (frac(u) - 0.5, frac(v) - 0.5);
                    let d = (du * du + dv * dv).sqrt();
                    let edge = 0.5 * r / size as f32;
                    lerp3(g, a1, ((0.22 - d) / edge + 0.5).clamp(0.0, 1.0))
                }
                Pattern::Floral => {
                    let mut col = g;
                    for &(cx, cy, rad, rot, fc) in &flowers {
                        let (dx, dy) = (wrap_d(u, cx), wrap_d(v, cy));
                        if dx > rad * 1.2 || dy > rad * 1.2 {
                            continue;
                        }
                        let sx = if (u - cx).rem_euclid(1.0) < 0.5 {
                            1.0
                        } else {
                            -1.0
                        };
                        let sy = if (v - cy).rem_euclid(1.0) < 0.5 {
                            1.0
                        } else {
                            -1.0
                        };
                        let (px, py) = (sx * dx, sy * dy);
                        let d = (px * px + py * py).sqrt();
                        let th = py.atan2(px) + rot;
                        let wobble = 0.85
                            + 0.3
                                * periodic_noise(u, v, 8 * spec.repeats.max(1), spec.seed ^ 0xF10);
                        let petal = rad * (0.45 + 0.55 * (2.5 * th).cos().abs()) * wobble;
                        if d < rad * 0.22 {
                            col = pal.get(3).copied().unwrap_or(scale3(fc, 0.45));
                        } else if d < petal {
                            col = fc;
                        }
                    }
                    col
                }
            };
            if spec.mottle > 0.0 {
                let n = periodic_fbm(u, v, 4, 4, spec.seed ^ 0x5105);
                c = scale3(c, 1.0 + spec.mottle * (2.0 * n - 1.0));
            }
            if spec.heather > 0.0 {
                let n = periodic_fbm(u, v, 64, 2, spec.seed ^ 0x4EA7);
                let grey = (c[0] + c[1] + c[2]) / 3.0;
                let t = (2.0 * n - 1.0) * spec.heather;
                c = lerp3(
                    lerp3(c, [grey; 3], 0.25),
                    if t > 0.0 { [1.0; 3] } else { [0.0; 3] },
                    t.abs(),
                );
            }
            pixels.push(c);
        }
    }
    Albedo { size, pixels }
}

/// A photo in linear RGB.
#[derive(Clone, Debug)]
pub struct Photo {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Row-major linear RGB.
    pub pixels: Vec<[f32; 3]>,
}

/// Box-filtered resample of the photo's central square to `size`.
fn resample(p: &Photo, size: usize) -> Vec<[f32; 3]> {
    let side = p.width.min(p.height).max(1);
    let (ox, oy) = ((p.width - side) / 2, (p.height - side) / 2);
    let mut out = vec![[0.0; 3]; size * size];
    for y in 0..size {
        let (y0, y1) = (
            y * side / size,
            ((y + 1) * side / size).max(y * side / size + 1),
        );
        for x in 0..size {
            let (x0, x1) = (
                x * side / size,
                ((x + 1) * side / size).max(x * side / size + 1),
            );
            let mut acc = [0.0f32; 3];
            let mut n = 0.0f32;
            for yy in y0..y1.min(side) {
                for xx in x0..x1.min(side) {
                    let c = p.pixels[(oy + yy) * p.width + ox + xx];
                    for k in 0..3 {
                        acc[k] += c[k];
                    }
                    n += 1.0;
                }
            }
            out[y * size + x] = scale3(acc, 1.0 / n.max(1.0));
        }
    }
    out
}

/// Periodic separable Gaussian blur of a `size` x `size` image (the test's
/// baseline shading estimate).
#[cfg(test)]
fn blur(img: &[[f32; 3]], size: usize, sigma: f32) -> Vec<[f32; 3]> {
    if sigma < 0.3 {
        return img.to_vec();
    }
    let r = (3.0 * sigma).ceil() as i64;
    let w: Vec<f32> = (-r..=r)
        .map(|i| (-(i * i) as f32 / (2.0 * sigma * sigma)).exp())
        .collect();
    let norm: f32 = w.iter().sum();
    let n = size as i64;
    let pass = |src: &[[f32; 3]], horizontal: bool| {
        let mut dst = vec![[0.0f32; 3]; src.len()];
        for y in 0..n {
            for x in 0..n {
                let mut acc = [0.0f32; 3];
                for (k, wk) in w.iter().enumerate() {
                    let o = k as i64 - r;
                    let (sx, sy) = if horizontal {
                        ((x + o).rem_euclid(n), y)
                    } else {
                        (x, (y + o).rem_euclid(n))
                    };
                    let c = src[(sy * n + sx) as usize];
                    for ch in 0..3 {
                        acc[ch] += wk * c[ch];
                    }
                }
                dst[(y * n + x) as usize] = [acc[0] / norm, acc[1] / norm, acc[2] / norm];
            }
        }
        dst
    };
    pass(&pass(img, true), false)
}

/// The photo made into a tileable, shading-free albedo: its central square
/// resampled to `size`, the shading divided out by the intrinsic-image
/// decomposition of [`crate::intrinsic`] (light gradient, wrinkles and
/// low-contrast relief), then quilted into a tile by [`crate::quilt`]
/// (patches joined along minimal-error cuts, no blending), its origin on
/// its quietest column and row boundary.
pub fn from_photo(photo: &Photo, size: usize) -> Albedo {
    let size = size.max(8);
    let base = resample(photo, size);
    let m = size.min(crate::intrinsic::WORK_SIZE);
    let work = if m == size {
        base.clone()
    } else {
        resample(photo, m)
    };
    let (albedo, _shading) = crate::intrinsic::decompose(&base, size, &work, m);
    let tile = crate::quilt::quilt(&albedo, size);
    // the tile repeats; its origin goes to the quietest column and row
    // boundary, so that (as in the drawn patterns) no print edge lies on
    // the tile edge
    let d2 = |p: [f32; 3], q: [f32; 3]| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f32>();
    let quietest = |col: bool| {
        (0..size)
            .min_by(|&a, &b| {
                let e = |i: usize| -> f32 {
                    (0..size)
                        .map(|j| {
                            let (p, q) = if col {
                                (j * size + i, j * size + (i + 1) % size)
                            } else {
                                (i * size + j, ((i + 1) % size) * size + j)
                            };
                            d2(tile[p], tile[q])
                        })
                        .sum()
                };
                e(a).total_cmp(&e(b)).then(a.cmp(&b))
            })
            .map_or(0, |i| (i + 1) % size)
    };
    let (ox, oy) = (quietest(true), quietest(false));
    let pixels = (0..size * size)
        .map(|i| tile[((i / size + oy) % size) * size + (i % size + ox) % size])
        .collect();
    Albedo { size, pixels }
}

/// Seam energy of a tile, per axis: the mean squared difference across the
/// wrap-around edge (column `n-1` to column 0; row `n-1` to row 0), and the
/// largest and the median of the same measure over the interior neighbour
/// columns (rows). The procedural patterns place the tile edge inside the
/// ground (never on a stripe, check or flower edge), so a seamless tile's
/// seam is a typical interior boundary: at most 4 x the median. A tile that
/// does not wrap has a jump there, far above the median.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeamEnergy {
    /// Seam energy across the left/right edge and the top/bottom edge.
    pub seam: [f64; 2],
    /// Largest interior column / row boundary energy.
    pub interior_max: [f64; 2],
    /// Median interior boundary energy.
    pub interior_median: [f64; 2],
}

impl SeamEnergy {
    /// Whether both seams are at most 4 x the median interior boundary plus
    /// 1e-5 (an RMS step of 0.003 in linear RGB, below one 8-bit sRGB step
    /// at mid-tones: what the PNG cannot show; flat tiles have median 0).
    pub fn seamless(&self) -> bool {
        (0..2).all(|k| self.seam[k] <= 4.0 * self.interior_median[k] + 1e-5)
    }
}

/// Measures [`SeamEnergy`].
pub fn seam_energy(a: &Albedo) -> SeamEnergy {
    let n = a.size;
    let px = |x: usize, y: usize| a.pixels[y * n + x];
    let d2 = |p: [f32; 3], q: [f32; 3]| (0..3).map(|k| ((p[k] - q[k]) as f64).powi(2)).sum::<f64>();
    let mut out = SeamEnergy {
        seam: [0.0; 2],
        interior_max: [0.0; 2],
        interior_median: [0.0; 2],
    };
    for axis in 0..2 {
        let at = |i: usize, j: usize| if axis == 0 { px(i, j) } else { px(j, i) };
        let boundary = |i: usize| {
            (0..n)
                .map(|j| d2(at(i, j), at((i + 1) % n, j)))
                .sum::<f64>()
                / n as f64
        };
        let mut inner: Vec<f64> = (0..n - 1).map(boundary).collect();
        out.seam[axis] = boundary(n - 1);
        inner.sort_by(f64::total_cmp);
        out.interior_max[axis] = *inner.last().unwrap_or(&0.0);
        out.interior_median[axis] = inner.get(inner.len() / 2).copied().unwrap_or(0.0);
    }
    out
}

/// The dominant colour: pixels binned in CIELAB (cubes of 6 units), the most
/// populated bin's mean.
pub fn dominant_color(a: &Albedo) -> [f32; 3] {
    use std::collections::HashMap;
    let mut bins: HashMap<(i32, i32, i32), (usize, [f64; 3])> = HashMap::new();
    for &c in &a.pixels {
        let l = crate::colors::linear_to_lab(c);
        let key = (
            (l[0] / 6.0).floor() as i32,
            (l[1] / 6.0).floor() as i32,
            (l[2] / 6.0).floor() as i32,
        );
        let e = bins.entry(key).or_insert((0, [0.0; 3]));
        e.0 += 1;
        for (acc, &ch) in e.1.iter_mut().zip(&c) {
            *acc += ch as f64;
        }
    }
    let best = bins
        .into_iter()
        .max_by_key(|(k, v)| (v.0, std::cmp::Reverse(*k)))
        .map(|(_, v)| v);
    match best {
        Some((n, s)) => [
            (s[0] / n as f64) as f32,
            (s[1] / n as f64) as f32,
            (s[2] / n as f64) as f32,
        ],
        None => [0.0; 3],
    }
}

/// Whether two colours are within `bound` CIEDE2000.
pub fn close(a: [f32; 3], b: [f32; 3], bound: f32) -> bool {
    delta_e_rgb(a, b) <= bound
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(pattern: Pattern) -> AlbedoSpec {
        AlbedoSpec {
            pattern,
            palette: vec![[0.6, 0.05, 0.05], [0.9, 0.9, 0.85], [0.05, 0.2, 0.05]],
            repeats: 8,
            heather: 0.1,
            mottle: 0.1,
            seed: 3,
        }
    }

    #[test]
    fn every_pattern_is_seamless() {
        use strum::VariantArray;
        assert_eq!(Pattern::VARIANTS.len(), 8);
        for &p in Pattern::VARIANTS {
            let a = generate(&spec(p), 128);
            let e = seam_energy(&a);
            assert!(e.seamless(), "{p:?}: {e:?}");
        }
    }

    #[test]
    fn seam_test_rejects_a_non_periodic_image() {
        // a horizontal ramp has one big jump at the wrap
        let n = 64;
        let a = Albedo {
            size: n,
            pixels: (0..n * n).map(|i| [(i % n) as f32 / n as f32; 3]).collect(),
        };
        let e = seam_energy(&a);
        assert!(!e.seamless());
        assert!(e.seam[0] > 100.0 * e.interior_max[0], "{e:?}");
    }

    #[test]
    fn photo_becomes_tileable_and_flat() {
        // a ramp photo with a strong shading gradient and a fine weave grid
        let (w, h) = (200, 160);
        let mut px = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let shade = 0.3 + 0.7 * x as f32 / w as f32;
                let weave = if (x / 2 + y / 2) % 2 == 0 { 1.1 } else { 0.9 };
                let print = if (x / 25) % 2 == 0 {
                    [0.6, 0.1, 0.1]
                } else {
                    [0.1, 0.1, 0.6]
                };
                px.push(scale3(print, shade * weave));
            }
        }
        let photo = Photo {
            width: w,
            height: h,
            pixels: px,
        };
        let raw = Albedo {
            size: 128,
            pixels: resample(&photo, 128),
        };
        assert!(!seam_energy(&raw).seamless(), "the raw photo has a seam");
        let a = from_photo(&photo, 128);
        let e = seam_energy(&a);
        assert!(e.seamless(), "{e:?}");
        // shading removed: left and right halves have similar mean luminance
        let lum = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        let half = |left: bool| -> f32 {
            let v: Vec<f32> = (0..128 * 128)
                .filter(|i| ((i % 128) < 64) == left)
                .map(|i| lum(a.pixels[i]))
                .collect();
            v.iter().sum::<f32>() / v.len() as f32
        };
        let (l, r) = (half(true), half(false));
        assert!((l - r).abs() / (l + r) < 0.1, "{l} {r}");
    }

    /// A synthetic photo with known albedo and shading: an ecru ground with
    /// navy stripes and red dots (sharp edges), under a light gradient
    /// (0.55 to 1.45 across), diagonal wrinkles (25 % amplitude, 5 per
    /// tile) and a faint yarn relief (4 %, a 2-pixel checker); the shading
    /// has mean 1, the convention of [`crate::intrinsic::decompose`].
    fn synthetic_photo(n: usize) -> (Vec<[f32; 3]>, Vec<f32>) {
        let (ecru, navy, red) = ([0.70, 0.60, 0.45], [0.05, 0.07, 0.20], [0.60, 0.08, 0.06]);
        let mut albedo = Vec::with_capacity(n * n);
        let mut shading = Vec::with_capacity(n * n);
        for y in 0..n {
            for x in 0..n {
                let (u, v) = (x as f32 / n as f32, y as f32 / n as f32);
                let (cx, cy) = ((u * 6.0).fract() - 0.5, (v * 6.0).fract() - 0.5);
                let a = if (u * 8.0).fract() < 0.25 {
                    navy
                } else if cx * cx + cy * cy < 0.2 * 0.2 {
                    red
                } else {
                    ecru
                };
                albedo.push(a);
                let wrinkle = 1.0 + 0.25 * (std::f32::consts::TAU * 5.0 * (u + 0.6 * v)).sin();
                let relief = if (x / 2 + y / 2) % 2 == 0 { 1.04 } else { 0.96 };
                shading.push((0.55 + 0.9 * u) * wrinkle * relief);
            }
        }
        let mean = shading.iter().sum::<f32>() / shading.len() as f32;
        shading.iter_mut().for_each(|s| *s /= mean);
        (albedo, shading)
    }

    /// Relative RMS error of an albedo estimate (all channels).
    fn rel_rms(est: &[[f32; 3]], truth: &[[f32; 3]]) -> f32 {
        let (mut e, mut t) = (0.0f64, 0.0f64);
        for (a, b) in est.iter().zip(truth) {
            for k in 0..3 {
                e += ((a[k] - b[k]) as f64).powi(2);
                t += (b[k] as f64).powi(2);
            }
        }
        (e / t).sqrt() as f32
    }

    #[test]
    fn photo_albedo_is_free_of_shading_and_wrinkles() {
        let n = 128;
        let (truth, shading) = synthetic_photo(n);
        let photo: Vec<[f32; 3]> = truth
            .iter()
            .zip(&shading)
            .map(|(a, &s)| [a[0] * s, a[1] * s, a[2] * s])
            .collect();
        let (est, s_est) = crate::intrinsic::decompose(&photo, n, &photo, n);
        let err = rel_rms(&est, &truth);
        // baseline: the photo as is, and the photo divided by its luminance
        // blurred at a quarter of the tile (a large-scale estimate only)
        let raw = rel_rms(&photo, &truth);
        let lum = crate::intrinsic::luminance;
        let big = blur(&photo, n, n as f32 / 4.0);
        let mean = big.iter().map(|&c| lum(c)).sum::<f32>() / (n * n) as f32;
        let large_only: Vec<[f32; 3]> = photo
            .iter()
            .zip(&big)
            .map(|(&c, &b)| scale3(c, mean / lum(b).max(1e-4)))
            .collect();
        let base = rel_rms(&large_only, &truth);
        eprintln!("albedo relative RMS error: photo {raw:.4}, large-scale division {base:.4}, intrinsic {err:.4}");
        assert!(
            err < 0.05,
            "albedo error {err} (baseline {base}, photo {raw})"
        );
        assert!(err < base / 3.0, "albedo error {err} vs baseline {base}");
        // the wrinkles are gone: the albedo's log-luminance residual against
        // the truth correlates little with the true log shading
        let res: Vec<f32> = est
            .iter()
            .zip(&truth)
            .map(|(a, b)| (lum(*a).max(1e-4) / lum(*b)).ln())
            .collect();
        let ls: Vec<f32> = shading.iter().map(|s| s.ln()).collect();
        let std = |v: &[f32]| {
            let m = v.iter().sum::<f32>() / v.len() as f32;
            (v.iter().map(|x| (x - m).powi(2)).sum::<f32>() / v.len() as f32).sqrt()
        };
        let (r, s) = (std(&res), std(&ls));
        eprintln!("log shading std {s:.4}; left in the albedo {r:.4}");
        assert!(r < 0.15 * s, "residual shading {r} of {s}");
        // and the estimated shading is the true one
        let se: Vec<f32> = s_est
            .iter()
            .zip(&shading)
            .map(|(a, b)| (a / b).ln())
            .collect();
        assert!(std(&se) < 0.15 * s, "shading error {}", std(&se));
    }

    #[test]
    fn photo_tile_is_quilted_not_blended() {
        let n = 128;
        let (truth, shading) = synthetic_photo(n);
        let px: Vec<[f32; 3]> = truth
            .iter()
            .zip(&shading)
            .map(|(a, &s)| [a[0] * s, a[1] * s, a[2] * s])
            .collect();
        let photo = Photo {
            width: n,
            height: n,
            pixels: px,
        };
        let a = from_photo(&photo, n);
        let e = seam_energy(&a);
        assert!(e.seamless(), "{e:?}");
        // no ghosting or blur: every pixel is a pixel of the decomposed
        // photo, so a print edge is as sharp as in the photo
        let base = resample(&photo, n);
        let (flat, _) = crate::intrinsic::decompose(&base, n, &base, n);
        assert!(a.pixels.iter().all(|c| flat.contains(c)));
        // the print's colours survive: each of the three is dominant somewhere
        for c in [[0.70, 0.60, 0.45], [0.05, 0.07, 0.20], [0.60, 0.08, 0.06]] {
            let near = a.pixels.iter().filter(|&&p| close(p, c, 6.0)).count();
            assert!(near > n * n / 50, "{c:?}: {near} pixels");
        }
    }

    #[test]
    fn photo_on_a_table_gives_the_cloth_albedo() {
        // a printed cloth off-centre on a table (photo_region's synthetic
        // photo): cut to the cloth square, the albedo is the cloth's
        let (photo, truth) = crate::photo_region::tests::cloth_on_table(320, 240, (130, 30, 170));
        let r = crate::photo_region::cloth_square(&photo).expect("a background");
        let n = 96;
        let cut = crate::photo_region::crop(&photo, &r);
        let truth_photo = Photo {
            width: photo.width,
            height: photo.height,
            pixels: truth.iter().map(|t| t.unwrap_or([0.0; 3])).collect(),
        };
        let truth_cut = resample(&crate::photo_region::crop(&truth_photo, &r), n);
        let base = resample(&cut, n);
        let (est, _) = crate::intrinsic::decompose(&base, n, &base, n);
        // the photo fixes the albedo up to the exposure: best scale first
        let scaled = |img: &[[f32; 3]]| -> Vec<[f32; 3]> {
            let (mut num, mut den) = (0.0f64, 0.0f64);
            for (a, b) in img.iter().zip(&truth_cut) {
                for k in 0..3 {
                    num += (a[k] * b[k]) as f64;
                    den += (a[k] * a[k]) as f64;
                }
            }
            img.iter().map(|&c| scale3(c, (num / den) as f32)).collect()
        };
        let err = rel_rms(&scaled(&est), &truth_cut);
        // without the cut, the central square holds table
        let central = resample(&truth_photo, n);
        let table = central.iter().filter(|c| c[0] == 0.0).count() as f32 / (n * n) as f32;
        eprintln!("cloth square {r:?}: albedo relative RMS error {err:.4}; the uncut central square is {:.0} % table", 100.0 * table);
        assert!(truth_cut.iter().all(|c| c[0] > 0.0), "no table in the cut");
        assert!(table > 0.3, "{table}");
        assert!(err < 0.06, "albedo error {err}");
    }

    #[test]
    fn noise_is_periodic() {
        for k in 0..10 {
            let v = k as f32 / 10.0;
            assert!((periodic_fbm(0.0, v, 4, 3, 9) - periodic_fbm(1.0, v, 4, 3, 9)).abs() < 1e-5);
        }
    }
}
