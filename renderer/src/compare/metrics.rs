//! Plain image comparison metrics of a test image against a reference (printed
//! by `fabricgen compare`). All are over every pixel and channel of equally
//! sized images. They say how far apart two images are, not whether the
//! difference is noise: that is [`super::consistency`].
//!
//! - RMSE: `sqrt(mean((a − b)²))`
//! - relative MSE: `mean((a − b)² / (b² + 1e-2))`
//! - MAE: `mean(|a − b|)`
//! - per-channel bias: `(mean(a_c) − mean(b_c)) / mean(b_c)`
//! - bias noise: the standard error of `mean(a_c − b_c)` estimated from 8×8
//!   pixel blocks (robust to the correlation a reconstruction filter adds).

use crate::image::Image;
use glam::Vec3;

/// Metrics of `test` against `reference`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// Root mean squared error.
    pub rmse: f64,
    /// Relative mean squared error.
    pub relmse: f64,
    /// Mean absolute error.
    pub mae: f64,
    /// Relative per-channel mean bias.
    pub bias: [f64; 3],
    /// Standard error of the per-channel mean difference, relative to the reference mean.
    pub bias_sigma: [f64; 3],
    /// Per-channel reference means.
    pub reference_mean: [f64; 3],
}

/// Compares `test` with `reference`; `None` if the sizes differ.
pub fn compare(test: &Image, reference: &Image) -> Option<Metrics> {
    if test.width != reference.width || test.height != reference.height || test.pixels.is_empty() {
        return None;
    }
    let n = test.pixels.len() as f64;
    let (mut se, mut rel, mut ae) = (0.0f64, 0.0f64, 0.0f64);
    let mut sum_t = [0.0f64; 3];
    let mut sum_r = [0.0f64; 3];
    for (a, b) in test.pixels.iter().zip(&reference.pixels) {
        for c in 0..3 {
            let (x, y) = (a[c] as f64, b[c] as f64);
            let d = x - y;
            se += d * d;
            rel += d * d / (y * y + 1e-2);
            ae += d.abs();
            sum_t[c] += x;
            sum_r[c] += y;
        }
    }
    // Block means of the difference, for the standard error of the bias.
    let bs = 8u32;
    let (bw, bh) = (test.width.div_ceil(bs), test.height.div_ceil(bs));
    let mut blocks = vec![(Vec3::ZERO.as_dvec3(), 0u32); (bw * bh) as usize];
    for y in 0..test.height {
        for x in 0..test.width {
            let b = &mut blocks[((y / bs) * bw + x / bs) as usize];
            b.0 += (test.get(x, y) - reference.get(x, y)).as_dvec3();
            b.1 += 1;
        }
    }
    let means: Vec<_> = blocks.iter().map(|(s, k)| *s / *k as f64).collect();
    let m = means.len() as f64;
    let mut bias = [0.0; 3];
    let mut bias_sigma = [0.0; 3];
    let mut reference_mean = [0.0; 3];
    for c in 0..3 {
        let mr = sum_r[c] / n;
        reference_mean[c] = mr;
        let denom = if mr.abs() > 1e-12 { mr } else { 1.0 };
        bias[c] = (sum_t[c] / n - mr) / denom;
        let mu = means.iter().map(|v| v[c]).sum::<f64>() / m;
        let var = means.iter().map(|v| (v[c] - mu).powi(2)).sum::<f64>() / (m - 1.0).max(1.0);
        bias_sigma[c] = (var / m).sqrt() / denom.abs();
    }
    Some(Metrics {
        rmse: (se / (3.0 * n)).sqrt(),
        relmse: rel / (3.0 * n),
        mae: ae / (3.0 * n),
        bias,
        bias_sigma,
        reference_mean,
    })
}

/// A false-colour map of the per-pixel error `|a − b|` (mean over channels),
/// scaled so that `scale` maps to the top of the ramp (black, blue, green, yellow, red, white).
pub fn error_image(test: &Image, reference: &Image, scale: f32) -> Image {
    let mut out = Image::new(test.width, test.height);
    let ramp = [
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(1.0, 1.0, 1.0),
    ];
    for (o, (a, b)) in out
        .pixels
        .iter_mut()
        .zip(test.pixels.iter().zip(&reference.pixels))
    {
        let e = ((*a - *b).abs().element_sum() / 3.0 / scale.max(1e-12)).clamp(0.0, 1.0)
            * (ramp.len() - 1) as f32;
        let i = (e.floor() as usize).min(ramp.len() - 2);
        *o = ramp[i].lerp(ramp[i + 1], e - i as f32);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_of_known_images() {
        let mut a = Image::new(16, 16);
        let mut b = Image::new(16, 16);
        a.pixels
            .iter_mut()
            .for_each(|p| *p = Vec3::new(1.1, 1.0, 1.0));
        b.pixels.iter_mut().for_each(|p| *p = Vec3::ONE);
        let m = compare(&a, &b).unwrap();
        assert!((m.bias[0] - 0.1).abs() < 1e-6 && m.bias[1].abs() < 1e-9);
        assert!((m.mae - 0.1 / 3.0).abs() < 1e-6);
        assert!((m.rmse - (0.01f64 / 3.0).sqrt()).abs() < 1e-6);
        assert!(m.bias_sigma[0] < 1e-6);
        assert!(compare(&a, &Image::new(8, 8)).is_none());
        let e = error_image(&a, &b, 0.1);
        assert!(e.pixels[0].length() > 0.0);
    }
}
