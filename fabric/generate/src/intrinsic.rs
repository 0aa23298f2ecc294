//! Intrinsic-image decomposition of a fabric photo: the photo as albedo
//! times shading, and the albedo recovered without the light gradient, the
//! wrinkles and the low-contrast yarn relief.
//!
//! Model: `I_c(x) = A_c(x) S(x)` for each linear-RGB channel `c`: one grey
//! shading `S` (a single illuminant colour), smooth except at its own soft
//! folds; an albedo `A` that is piecewise smooth with sharp print edges.
//!
//! Method: colour Retinex (E. H. Land and J. J. McCann, "Lightness and
//! Retinex theory", JOSA 61(1), 1971; B. K. P. Horn, "Determining lightness
//! from an image", CGIP 3, 1974; the colour variant of R. Grosse, M. K.
//! Johnson, E. H. Adelson and W. T. Freeman, "Ground truth dataset and
//! baseline evaluations for intrinsic image algorithms", ICCV 2009,
//! section 4). In the log domain the photo is `log A + log S`. Each pair
//! of 4-neighbours is an *albedo edge* when the chromaticity `c / (r+g+b)`
//! changes by more than [`CHROMA_STEP`] (shading is grey, so it never
//! changes chromaticity) or the log luminance by more than [`LOG_Y_STEP`]
//! (a print edge, darker or lighter in the same hue); otherwise the pair's
//! log-luminance difference is shading. The shading's log `s` minimises
//!
//! `sum over pairs w_pq (s_q - s_p - g_pq)^2 + eps sum s_p^2`,
//!
//! with `g_pq` the log-luminance step of a shading pair (weight 1) and 0
//! across an albedo edge, there with the small weight
//! [`ALBEDO_EDGE_WEIGHT`] (the shading is continued smoothly under a print
//! edge, without pulling against the shading steps around it): a
//! Poisson equation with Neumann boundary, solved by conjugate gradients.
//! The shading is solved at most at [`WORK_SIZE`] pixels a side (it is
//! smooth) and upsampled bilinearly; the albedo is the full-resolution
//! photo divided by it, so print edges keep every pixel of their sharpness.
//! The scale, which no photo determines, is fixed by giving the shading a
//! mean of 1.
//!
//! What it cannot separate: shading that changes colour (coloured light, an
//! inter-reflection), a print edge fainter than both thresholds (taken for
//! shading and flattened), and yarn relief of high contrast (kept as
//! albedo; the woven model draws the yarns, so a photo should be taken from
//! far enough that the yarns are not resolved).

/// Chromaticity step (Euclidean, in `c / (r+g+b)`) from which a neighbour
/// pair is an albedo edge.
pub const CHROMA_STEP: f32 = 0.02;

/// Log-luminance step from which a neighbour pair is an albedo edge: a
/// 35 % jump between two pixels. Shading changes less per pixel: a wrinkle
/// of 25 % amplitude over a wavelength of 20 pixels reaches 0.08 at its
/// steepest, a yarn relief of 4 % another 0.08; print edges of another hue
/// are caught by [`CHROMA_STEP`] whatever their contrast.
pub const LOG_Y_STEP: f32 = 0.3;

/// Weight of the smoothness term across an albedo edge (1 for a shading
/// pair): weak, so the shading's true step there is not pulled to 0 by it,
/// but enough to carry the shading into a print region that albedo edges
/// enclose (a dot), which nothing else ties to its surroundings.
pub const ALBEDO_EDGE_WEIGHT: f64 = 0.05;

/// Largest side at which the shading is solved.
pub const WORK_SIZE: usize = 256;

/// Rec. 709 luminance of linear RGB.
pub fn luminance(c: [f32; 3]) -> f32 {
    0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
}

/// Smallest value logs are taken of (linear RGB).
const FLOOR: f32 = 1e-4;

/// Whether the pair `a`, `b` is an albedo edge.
fn albedo_edge(a: [f32; 3], b: [f32; 3]) -> bool {
    let chroma = |c: [f32; 3]| {
        let s = (c[0] + c[1] + c[2]).max(3.0 * FLOOR);
        [c[0] / s, c[1] / s, c[2] / s]
    };
    let (ca, cb) = (chroma(a), chroma(b));
    let dc = (0..3).map(|k| (ca[k] - cb[k]).powi(2)).sum::<f32>().sqrt();
    let dy = (luminance(b).max(FLOOR).ln() - luminance(a).max(FLOOR).ln()).abs();
    dc > CHROMA_STEP || dy > LOG_Y_STEP
}

/// The log shading of a `n` x `n` image (row-major), by the Retinex
/// classification and the Poisson solve of the module docs.
pub fn log_shading(img: &[[f32; 3]], n: usize) -> Vec<f32> {
    let ly: Vec<f32> = img.iter().map(|&c| luminance(c).max(FLOOR).ln()).collect();
    // edges (p, q, g, weight): right and down neighbours
    let mut edges: Vec<(usize, usize, f32, f64)> = Vec::with_capacity(2 * n * n);
    for y in 0..n {
        for x in 0..n {
            let p = y * n + x;
            for q in [(x + 1 < n).then_some(p + 1), (y + 1 < n).then_some(p + n)]
                .into_iter()
                .flatten()
            {
                edges.push(if albedo_edge(img[p], img[q]) {
                    (p, q, 0.0, ALBEDO_EDGE_WEIGHT)
                } else {
                    (p, q, ly[q] - ly[p], 1.0)
                });
            }
        }
    }
    let eps = 1e-6f64;
    let apply = |s: &[f64], out: &mut [f64]| {
        for (o, v) in out.iter_mut().zip(s) {
            *o = eps * v;
        }
        for &(p, q, _, w) in &edges {
            let d = w * (s[p] - s[q]);
            out[p] += d;
            out[q] -= d;
        }
    };
    let mut b = vec![0.0f64; n * n];
    for &(p, q, g, w) in &edges {
        b[q] += w * g as f64;
        b[p] -= w * g as f64;
    }
    conjugate_gradient(apply, &b, 1e-5, 4 * n + 200)
        .into_iter()
        .map(|v| v as f32)
        .collect()
}

/// Solves `A x = b` for a symmetric positive definite `A` given as
/// `apply(x, out)`, from `x = 0`, until `|r| <= tol |b|` or `max_iter`.
fn conjugate_gradient(
    apply: impl Fn(&[f64], &mut [f64]),
    b: &[f64],
    tol: f64,
    max_iter: usize,
) -> Vec<f64> {
    let dot = |a: &[f64], c: &[f64]| a.iter().zip(c).map(|(x, y)| x * y).sum::<f64>();
    let mut x = vec![0.0; b.len()];
    let mut r = b.to_vec();
    let mut p = r.clone();
    let mut ap = vec![0.0; b.len()];
    let mut rr = dot(&r, &r);
    let stop = tol * tol * rr.max(1e-300);
    for _ in 0..max_iter {
        if rr <= stop {
            break;
        }
        apply(&p, &mut ap);
        let pap = dot(&p, &ap);
        if pap <= 0.0 {
            break;
        }
        let alpha = rr / pap;
        for i in 0..x.len() {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        let rr_new = dot(&r, &r);
        let beta = rr_new / rr;
        rr = rr_new;
        for i in 0..p.len() {
            p[i] = r[i] + beta * p[i];
        }
    }
    x
}

/// Bilinear upsampling (pixel centres aligned, edges clamped) of a `m` x
/// `m` field to `n` x `n`.
fn upsample(f: &[f32], m: usize, n: usize) -> Vec<f32> {
    if m == n {
        return f.to_vec();
    }
    let at = |t: usize| {
        let u = ((t as f32 + 0.5) * m as f32 / n as f32 - 0.5).clamp(0.0, (m - 1) as f32);
        let i = (u.floor() as usize).min(m.saturating_sub(2));
        (i, u - i as f32)
    };
    let mut out = vec![0.0; n * n];
    for y in 0..n {
        let (j, ty) = at(y);
        let j1 = (j + 1).min(m - 1);
        for x in 0..n {
            let (i, tx) = at(x);
            let i1 = (i + 1).min(m - 1);
            let top = f[j * m + i] * (1.0 - tx) + f[j * m + i1] * tx;
            let bottom = f[j1 * m + i] * (1.0 - tx) + f[j1 * m + i1] * tx;
            out[y * n + x] = top * (1.0 - ty) + bottom * ty;
        }
    }
    out
}

/// The albedo and the shading (mean 1) of an `n` x `n` image; `work` is
/// the same photo at the side the shading is solved at (`m` x `m`,
/// `m <= n`; the image itself when `m == n`).
pub fn decompose(
    img: &[[f32; 3]],
    n: usize,
    work: &[[f32; 3]],
    m: usize,
) -> (Vec<[f32; 3]>, Vec<f32>) {
    let s = upsample(&log_shading(work, m), m, n);
    let shade: Vec<f32> = s.iter().map(|v| v.exp()).collect();
    let mean = shade.iter().sum::<f32>() / shade.len().max(1) as f32;
    let shade: Vec<f32> = shade.iter().map(|v| v / mean.max(1e-12)).collect();
    let albedo = img
        .iter()
        .zip(&shade)
        .map(|(&c, &s)| {
            let k = 1.0 / s.max(1e-4);
            [
                (c[0] * k).clamp(0.0, 1.0),
                (c[1] * k).clamp(0.0, 1.0),
                (c[2] * k).clamp(0.0, 1.0),
            ]
        })
        .collect();
    (albedo, shade)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cg_solves_a_small_poisson_problem() {
        // a chain of 5 with steps 1: s = 0..4 up to a constant; with eps the
        // mean is ~0, so s = -2..2
        let n = 5;
        let apply = |s: &[f64], out: &mut [f64]| {
            for (o, v) in out.iter_mut().zip(s) {
                *o = 1e-6 * v;
            }
            for p in 0..n - 1 {
                let d = s[p] - s[p + 1];
                out[p] += d;
                out[p + 1] -= d;
            }
        };
        let mut b = vec![0.0; n];
        for p in 0..n - 1 {
            b[p + 1] += 1.0;
            b[p] -= 1.0;
        }
        let x = conjugate_gradient(apply, &b, 1e-12, 100);
        for (p, v) in x.iter().enumerate() {
            assert!((v - (p as f64 - 2.0)).abs() < 1e-4, "{x:?}");
        }
    }

    #[test]
    fn a_pure_shading_is_removed_and_a_pure_print_is_kept() {
        let n = 64;
        // smooth shading on a flat albedo: the albedo comes back flat
        let shading: Vec<[f32; 3]> = (0..n * n)
            .map(|i| {
                let (x, y) = ((i % n) as f32 / n as f32, (i / n) as f32 / n as f32);
                let s = 0.5 * (1.0 + 0.4 * x) * (1.0 + 0.2 * (6.0 * y).sin());
                [s, 0.8 * s, 0.6 * s]
            })
            .collect();
        let (a, _) = decompose(&shading, n, &shading, n);
        let y: Vec<f32> = a.iter().map(|&c| luminance(c)).collect();
        let mean = y.iter().sum::<f32>() / y.len() as f32;
        let spread = y.iter().map(|v| (v / mean - 1.0).abs()).fold(0.0, f32::max);
        assert!(spread < 0.02, "flat albedo varies by {spread}");
        // a print under uniform light: every pixel kept
        let print: Vec<[f32; 3]> = (0..n * n)
            .map(|i| {
                if (i % n) / 8 % 2 == 0 {
                    [0.7, 0.6, 0.45]
                } else {
                    [0.05, 0.07, 0.2]
                }
            })
            .collect();
        let (a, s) = decompose(&print, n, &print, n);
        assert!(s.iter().all(|v| (v - 1.0).abs() < 1e-3));
        for (p, q) in a.iter().zip(&print) {
            assert!((0..3).all(|k| (p[k] - q[k]).abs() < 1e-3));
        }
    }
}
