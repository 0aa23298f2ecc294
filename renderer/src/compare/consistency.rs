//! Do two renderers compute the same image? A noise-aware test from two
//! independent renders (two seeds) of each side.
//!
//! A Monte Carlo render is a noisy, unbiased (for a correct renderer)
//! estimate of the image. Two renderers "agree" when their expected images
//! are equal; any single pair of renders differs by noise. This test decides
//! between **consistent** and **differs** with a bounded false-alarm rate,
//! and says where the images differ. It is the criterion of `fabricgen
//! compare` and of the reference tests (`tests/reference_scenes.rs`), so the
//! command and the tests judge by one statistic.
//!
//! ## Inputs
//! Each side ([`Side`]) is either a [`Side::Pair`] of independent renders
//! `X₁, X₂` with sample counts `n₁, n₂` (other seeds, same scene), or one
//! [`Side::Exact`] image whose noise is ignored (a reference of far more
//! samples). At least one side must be a pair. A side's estimate is the
//! spp-weighted mean `X̄ = (n₁X₁ + n₂X₂)/(n₁ + n₂)`.
//!
//! ## The noise, from the two seeds
//! With `Σ` the per-sample covariance of the pixel estimates,
//! `Cov(X̄) = Σ/(n₁+n₂)` and `Cov(X₁ − X₂) = Σ(1/n₁ + 1/n₂)`, so
//! `Y = (X₁ − X₂)·√(n₁n₂)/(n₁+n₂)` has exactly the covariance of `X̄`'s
//! noise, neighbouring-pixel correlation included, and mean zero whatever
//! the image (the expectation cancels). For the difference
//! `D = X̄_A − X̄_B` of the two sides, `u = Y_A² + Y_B²` (per pixel and
//! channel) estimates `Var(D)`.
//!
//! ## Blocks at every scale
//! Pixel noise is heavy-tailed (a firefly is thousands of standard
//! deviations of a typical pixel), so single pixels are never tested. The
//! image is cut into square blocks of `min_block` (8) pixels, then 16, 32,
//! ... up to the whole image (the last level: the per-channel **bias**).
//! A remainder narrower than half a block joins its neighbour. For each
//! block `b` of `k` pixels and channel `c`:
//!
//! - difference `d = mean_b(D)`, reference `m = mean_b(X̄_B)`;
//! - variance `σ² = κ(w, h)·Σ_b u / k²`, where `κ` corrects the sum of
//!   per-pixel variances for the correlation a reconstruction filter puts
//!   between neighbours: `κ(w, h) = Σ_δ ρ(δ)(w − |δx|)(h − |δy|)/(wh)`,
//!   with `ρ(δ)` the autocorrelation of `Y` at lags `|δx|, |δy| ≤ 3`
//!   (pooled over sides, channels and the image; a filter of radius up to
//!   1.5 pixels is covered exactly, Mitsuba's default Gaussian to 1 %);
//! - a floor under that variance: never below the block's pixel share
//!   `k/K` of the variance of the block of the next level that holds it
//!   (`Σ_B u·k/K`, degrees of freedom scaled alike). Noise is local but not
//!   pixel-sharp; without the floor, a block whose few noisy pixels happen
//!   to repeat their value in both renders of each side (an emitter's edge
//!   pixel covered by the same number of samples twice) looks noise-free,
//!   and its difference infinitely significant;
//! - degrees of freedom by Satterthwaite's approximation with the terms'
//!   own fourth moments: `ν = 3(Σ Y²)² / (Σ Y⁴ · Σ_δ ρ(δ)²)` over the
//!   block's per-side terms (`E[Y⁴] = 3E[Y²]²` for Gaussian noise, so
//!   `ν = 2k` for two equally noisy sides). A firefly makes `Σ Y⁴` large
//!   and `ν` small: the test then asks for more, instead of trusting a
//!   variance estimate that one sample dominates;
//! - `z = max(0, |d| − τ|m| − ε(|m| + M))/σ` (τ = `tolerance`, 0 by
//!   default: any significant difference counts; ε = [`PRECISION`] = 10⁻⁴
//!   and `M` the image mean: float rounding, which noise-free regions
//!   would otherwise show as infinitely significant) and the two-sided
//!   Student-t tail probability `p = I_{ν/(ν+z²)}(ν/2, 1/2)` (regularized
//!   incomplete beta).
//!
//! ## Multiple testing
//! The false-alarm budget `α` is split evenly over the `L` levels and, by
//! Bonferroni, over the `3·n_l` tests of level `l`: a test is significant
//! when `p·L·3·n_l < α`. The union bound makes the probability of any false
//! alarm at most `α` (for the nominal t model; nested levels are strongly
//! dependent, so the real rate is lower). The family p-value
//! [`Consistency::p_family`] is the smallest adjusted `p·L·3·n_l`.
//!
//! ## Error ratio at equal spp
//! Noise is a property of the renderer too: at equal spp, ours should not be
//! noisier than Mitsuba's. Per side, the per-sample variance is
//! `s² = (X₁ − X₂)²/(1/n₁ + 1/n₂)` (an estimate of `Σ`'s diagonal, so
//! independent of the sides' spp) and the error ratio is
//! `√(Σ s²_A/(m² + 10⁻²) / Σ s²_B/(m² + 10⁻²))` over pixels and channels:
//! the ratio of relative RMSEs at equal spp. `m` is the per-pixel median of
//! all the renders, not a side's mean: a weight that followed one side's
//! noise would shrink that side's own fireflies.
//! It needs a pair on both sides. Fireflies make it noisy (a few samples
//! carry most of the squared error), so it is judged with its uncertainty:
//! with `ν_A, ν_B` the Satterthwaite degrees of freedom of the two sums
//! (per-pixel terms summed over channels, as above), `Var(ln V) ≈ 2/ν` and
//! `σ_ln = ½√(2/ν_A + 2/ν_B)`; the verdict is "differs" when
//! `ln(ratio/max_error_ratio) > z_{1−α}·σ_ln` (`max_error_ratio` 1.15).
//!
//! ## Measured false-alarm rate
//! - Real renders, `cargo run --release --example compare_false_alarms`:
//!   every scene of `reference/` at its test spp, our renderer against
//!   itself (four fresh seeds per trial, so the sides agree by
//!   construction), 5 trials per scene, 195 verdicts: **0 false alarms at
//!   the default α = 10⁻³**; 4 (2.1 %) at α = 10⁻², 13 (6.7 %) at
//!   α = 5·10⁻² (three of each come from `rfilter_box`, `_gaussian` and
//!   `_tent`, one scene under three filters with the same seeds); the error
//!   ratio was never significantly above 1.15.
//! - Synthetic renders (the unit tests below; log-normal samples with
//!   fireflies of 100× the mean carrying over half the variance, splatted
//!   with Mitsuba's Gaussian filter): 240 trials, 0 false alarms at
//!   α = 10⁻² and 1 at α = 5·10⁻²; the whole-image `bias/σ` has variance
//!   1.11 (1 if σ is right), `ln(ratio)/σ_ln` 1.55 (σ_ln is somewhat
//!   optimistic under such fireflies; the 1.15 bound leaves room for it).
//! - Ours against Mitsuba 3.9.1 over seeds (`fabricgen compare --mitsuba
//!   --seed S`): see the README, `## Comparing with Mitsuba`.
//!
//! Power, from the same tests: a 2 % brighter quadrant of a synthetic
//! image at 64 spp, and the left half of `tests/data/compare_quads.xml`'s
//! floor 2 % brighter or its light moved by 8 % of its width
//! (`tests/compare_cli.rs`, `tests/compare_mitsuba.rs`), are found, in the
//! right place.
//!
//! ```
//! use renderer::compare::{test_consistency, Criterion, Side};
//! use renderer::image::Image;
//! let (a1, a2, b1, b2) = (Image::new(16, 16), Image::new(16, 16), Image::new(16, 16), Image::new(16, 16));
//! let c = test_consistency(
//!     Side::pair(&a1, &a2, 32.0),
//!     Side::pair(&b1, &b2, 32.0),
//!     &Criterion::default(),
//! )
//! .unwrap();
//! assert!(c.consistent());
//! ```

use super::metrics::{compare, Metrics};
use crate::image::Image;
use glam::{DVec3, Vec3};
use statrs::function::beta::beta_reg;
use statrs::function::erf::{erfc, erfc_inv};

/// Largest lag (pixels, per axis) of the noise autocorrelation.
pub const MAX_LAG: i32 = 3;

/// Relative size of a difference that float rounding alone can make (of
/// the block's value or the image mean): two renderers summing thousands
/// of `f32` samples in another order differ by ~10⁻⁶ relative, and a
/// noise-free region (a directly seen constant emitter) has no noise to
/// hide that behind.
pub const PRECISION: f64 = 1e-4;

/// One side of a comparison: the renders of one renderer.
#[derive(Clone, Copy, Debug)]
pub enum Side<'a> {
    /// One image taken as exact: its noise is not estimated (a reference of
    /// far more samples than the other side).
    Exact(&'a Image),
    /// Two independent renders (other seeds) and their samples per pixel.
    Pair {
        /// The first render.
        first: &'a Image,
        /// The second render.
        second: &'a Image,
        /// Samples per pixel of `first` and `second`.
        spp: [f64; 2],
    },
}

impl<'a> Side<'a> {
    /// Two renders at the same `spp`.
    pub fn pair(first: &'a Image, second: &'a Image, spp: f64) -> Self {
        Side::Pair {
            first,
            second,
            spp: [spp, spp],
        }
    }

    /// The side's images.
    pub fn images(&self) -> Vec<&'a Image> {
        match *self {
            Side::Exact(i) => vec![i],
            Side::Pair { first, second, .. } => vec![first, second],
        }
    }

    /// Weights of the images in the side's mean (`n_i / Σn`).
    fn weights(&self) -> (f64, f64) {
        match *self {
            Side::Exact(_) => (1.0, 0.0),
            Side::Pair { spp: [n1, n2], .. } => (n1 / (n1 + n2), n2 / (n1 + n2)),
        }
    }

    fn mean_at(&self, i: usize) -> DVec3 {
        let (w1, w2) = self.weights();
        match *self {
            Side::Exact(img) => img.pixels[i].as_dvec3(),
            Side::Pair { first, second, .. } => {
                first.pixels[i].as_dvec3() * w1 + second.pixels[i].as_dvec3() * w2
            }
        }
    }

    /// The side's estimate: the spp-weighted mean of its renders.
    pub fn mean_image(&self) -> Image {
        let img = self.images()[0];
        Image {
            width: img.width,
            height: img.height,
            pixels: (0..img.pixels.len())
                .map(|i| self.mean_at(i).as_vec3())
                .collect(),
        }
    }

    /// `Y = (X₁ − X₂)·√(n₁n₂)/(n₁+n₂)`, with the covariance of the mean's noise.
    fn noise(&self) -> Option<Vec<DVec3>> {
        let Side::Pair {
            first,
            second,
            spp: [n1, n2],
        } = *self
        else {
            return None;
        };
        let s = (n1 * n2).sqrt() / (n1 + n2);
        Some(
            first
                .pixels
                .iter()
                .zip(&second.pixels)
                .map(|(a, b)| (a.as_dvec3() - b.as_dvec3()) * s)
                .collect(),
        )
    }

    /// Per-sample variance `(X₁ − X₂)²/(1/n₁ + 1/n₂)` at pixel `i`.
    fn sample_variance(&self, i: usize) -> Option<DVec3> {
        let Side::Pair {
            first,
            second,
            spp: [n1, n2],
        } = *self
        else {
            return None;
        };
        let d = first.pixels[i].as_dvec3() - second.pixels[i].as_dvec3();
        Some(d * d / (1.0 / n1 + 1.0 / n2))
    }
}

/// The parameters of the test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Criterion {
    /// Largest probability that renderers which agree are called
    /// "differs" by the mean test (family-wise over every block, scale and
    /// channel).
    pub alpha: f64,
    /// Relative difference of a block mean (against the reference side's
    /// mean) that is accepted even when significant; 0 = none.
    pub tolerance: f64,
    /// Largest error ratio at equal spp (test side's relative RMSE over the
    /// reference side's) still called consistent.
    pub max_error_ratio: f64,
    /// Edge of the smallest blocks, pixels.
    pub min_block: u32,
}

impl Default for Criterion {
    fn default() -> Self {
        Self {
            alpha: 1e-3,
            tolerance: 0.0,
            max_error_ratio: 1.15,
            min_block: 8,
        }
    }
}

/// Why two sides cannot be compared.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum CompareError {
    /// Image sizes differ.
    #[error("image sizes differ: {0}×{1} against {2}×{3}")]
    Size(u32, u32, u32, u32),
    /// An image has no pixels.
    #[error("an image has no pixels")]
    Empty,
    /// A pixel is NaN or infinite.
    #[error(
        "image {image} (0-based, test side first) holds a non-finite value at pixel ({x}, {y})"
    )]
    NonFinite {
        /// Which image: the test side's, then the reference side's.
        image: usize,
        /// Column.
        x: u32,
        /// Row.
        y: u32,
    },
    /// Neither side has two renders.
    #[error("no noise estimate: at least one side needs two renders with independent seeds")]
    NoNoise,
}

/// One channel of one block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelTest {
    /// Mean difference `mean(X̄_A − X̄_B)`.
    pub diff: f64,
    /// Mean of the reference side.
    pub reference: f64,
    /// Standard error of `diff`.
    pub sigma: f64,
    /// `max(0, |diff| − τ|reference|)/sigma`.
    pub z: f64,
    /// Degrees of freedom of `sigma`.
    pub dof: f64,
    /// Two-sided p-value of this one test (not adjusted).
    pub p: f64,
    /// `p` times the number of tests it is corrected for (capped at 1).
    pub p_adjusted: f64,
}

impl ChannelTest {
    /// `diff / reference` (0 where the reference is 0).
    pub fn relative(&self) -> f64 {
        if self.reference.abs() > 1e-12 {
            self.diff / self.reference
        } else {
            0.0
        }
    }

    /// `sigma / |reference|`.
    pub fn relative_sigma(&self) -> f64 {
        if self.reference.abs() > 1e-12 {
            self.sigma / self.reference.abs()
        } else {
            0.0
        }
    }
}

/// A block and its three channel tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockTest {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Width.
    pub w: u32,
    /// Height.
    pub h: u32,
    /// The nominal block edge of its level (the whole image: its larger side).
    pub scale: u32,
    /// R, G, B.
    pub channels: [ChannelTest; 3],
    /// Which channels are significant.
    pub significant: [bool; 3],
}

impl BlockTest {
    /// The channel with the smallest p-value.
    pub fn strongest(&self) -> usize {
        (0..3)
            .min_by(|&a, &b| self.channels[a].p.total_cmp(&self.channels[b].p))
            .unwrap_or(0)
    }
}

/// The error ratio at equal spp and its uncertainty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorRatio {
    /// Relative RMSE of the test side over the reference side's, at equal spp.
    pub ratio: f64,
    /// Standard error of `ln ratio` (Satterthwaite, as for the blocks).
    pub log_sigma: f64,
}

impl ErrorRatio {
    /// Whether the ratio is significantly above `bound` at one-sided level
    /// `alpha`: `ln(ratio/bound) > z_{1−α}·log_sigma`.
    pub fn exceeds(&self, bound: f64, alpha: f64) -> bool {
        let z = std::f64::consts::SQRT_2 * erfc_inv(2.0 * alpha);
        (self.ratio / bound).ln() > z * self.log_sigma
    }
}

/// One scale of blocks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Level {
    /// Nominal block edge.
    pub scale: u32,
    /// Number of blocks.
    pub blocks: usize,
    /// Significance level of each of its tests.
    pub alpha_per_test: f64,
}

/// The outcome of [`test_consistency`].
#[derive(Clone, Debug)]
pub struct Consistency {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// The criterion used.
    pub criterion: Criterion,
    /// The whole-image test: the per-channel bias.
    pub bias: BlockTest,
    /// The scales tested, finest first, the whole image last.
    pub levels: Vec<Level>,
    /// Number of tests (blocks × channels over all levels).
    pub tests: usize,
    /// The smallest Bonferroni-adjusted p-value: the mean test says
    /// "differs" when it is below `alpha`.
    pub p_family: f64,
    /// Blocks with at least one significant channel, most significant first.
    pub significant: Vec<BlockTest>,
    /// Relative RMSE of the test side over the reference side's at equal
    /// spp (both sides must be pairs).
    pub error_ratio: Option<ErrorRatio>,
    /// Noise variance inflation `κ` of a `min_block` block by the
    /// correlation between neighbouring pixels (1: uncorrelated).
    pub correlation_inflation: f64,
    /// Plain metrics of the test side's mean against the reference side's.
    pub metrics: Metrics,
}

impl Consistency {
    /// The verdict: no significant difference and the error ratio not
    /// significantly above `max_error_ratio`.
    pub fn consistent(&self) -> bool {
        self.significant.is_empty() && !self.error_ratio_exceeds()
    }

    /// Whether the error ratio is significantly above `max_error_ratio`.
    pub fn error_ratio_exceeds(&self) -> bool {
        self.error_ratio
            .is_some_and(|r| r.exceeds(self.criterion.max_error_ratio, self.criterion.alpha))
    }

    /// What made the verdict "differs", one line each.
    pub fn reasons(&self) -> Vec<String> {
        let mut out = Vec::new();
        for c in 0..3 {
            if self.bias.significant[c] {
                let t = &self.bias.channels[c];
                out.push(format!(
                    "channel {} mean bias {:+.3}% ± {:.3}% (z {:.1}, adjusted p {:.1e})",
                    ["r", "g", "b"][c],
                    t.relative() * 100.0,
                    t.relative_sigma() * 100.0,
                    t.z,
                    t.p_adjusted
                ));
            }
        }
        let local = self
            .significant
            .iter()
            .filter(|b| b.scale != self.bias.scale)
            .count();
        if local > 0 {
            out.push(format!(
                "{local} region{} differ{} significantly (adjusted p {:.1e})",
                if local == 1 { "" } else { "s" },
                if local == 1 { "s" } else { "" },
                self.p_family
            ));
        }
        if let Some(r) = self.error_ratio.filter(|_| self.error_ratio_exceeds()) {
            out.push(format!(
                "error at equal spp is {:.3}× (±{:.1}%) the reference side's, above {:.3}",
                r.ratio,
                r.log_sigma * 100.0,
                self.criterion.max_error_ratio
            ));
        }
        out
    }
}

/// Noise autocorrelation `ρ(δ)` for `|δx|, |δy| ≤ MAX_LAG`.
struct Correlation {
    rho: Vec<(i32, i32, f64)>,
}

impl Correlation {
    fn estimate(noise: &[Vec<DVec3>], w: u32, h: u32) -> Self {
        let (w, h) = (w as i32, h as i32);
        let at = |y: &Vec<DVec3>, x: i32, r: i32| y[(r * w + x) as usize];
        let var0: f64 = noise
            .iter()
            .flat_map(|y| y.iter())
            .map(|v| v.length_squared())
            .sum::<f64>()
            / (noise.len() as f64 * (w * h) as f64);
        let mut rho = vec![(0, 0, 1.0)];
        if var0 <= 0.0 {
            return Self { rho };
        }
        // ρ(−δ) = ρ(δ): compute one half-plane and mirror it.
        for dy in 0..=MAX_LAG {
            for dx in -MAX_LAG..=MAX_LAG {
                if dy == 0 && dx <= 0 {
                    continue;
                }
                let (x0, x1) = ((-dx).max(0), (w - dx.max(0)).max(0));
                let (y1, mut sum, mut count) = (h - dy, 0.0, 0usize);
                for y in noise {
                    for r in 0..y1.max(0) {
                        for x in x0..x1 {
                            sum += at(y, x, r).dot(at(y, x + dx, r + dy));
                            count += 1;
                        }
                    }
                }
                if count == 0 {
                    continue;
                }
                let r = (sum / count as f64 / var0).clamp(-1.0, 1.0);
                rho.push((dx, dy, r));
                rho.push((-dx, -dy, r));
            }
        }
        Self { rho }
    }

    /// `κ(w, h)`: variance of a `w×h` block mean over (mean pixel variance / k).
    fn inflation(&self, bw: u32, bh: u32) -> f64 {
        let (bw, bh) = (bw as f64, bh as f64);
        let s: f64 = self
            .rho
            .iter()
            .map(|&(dx, dy, r)| {
                r * (bw - dx.abs() as f64).max(0.0) * (bh - dy.abs() as f64).max(0.0)
            })
            .sum();
        (s / (bw * bh)).max(0.25)
    }

    /// `Σ ρ²`: the factor by which correlation divides the degrees of freedom.
    fn dof_factor(&self) -> f64 {
        self.rho.iter().map(|r| r.2 * r.2).sum::<f64>().max(1.0)
    }
}

/// Sums over one block: `Σ D`, `Σ X̄_B`, `Σ Y²` and `Σ Y⁴` (all sides).
#[derive(Clone, Copy, Debug, Default)]
struct BlockSums {
    x: u32,
    y: u32,
    w: u32,
    h: u32,
    d: DVec3,
    m: DVec3,
    u: DVec3,
    u2: DVec3,
}

/// One level: its nominal block edge and its column and row runs.
type Partition = (u32, Vec<(u32, u32)>, Vec<(u32, u32)>);

/// Splits `[0, len)` into runs of `s`; a remainder shorter than `s/2` joins
/// the last run.
fn splits(len: u32, s: u32) -> Vec<(u32, u32)> {
    if len <= s {
        return vec![(0, len)];
    }
    let mut out: Vec<(u32, u32)> = (0..len / s).map(|i| (i * s, (i + 1) * s)).collect();
    let rest = len % s;
    if rest > 0 {
        if rest * 2 < s {
            out.last_mut().expect("len > s").1 = len;
        } else {
            out.push((len - rest, len));
        }
    }
    out
}

/// Per-channel median of the images' pixel `i` (the mean of the middle two
/// for an even count): the weight `1/(m² + 10⁻²)` of the error ratio must not
/// follow one render's noise, or a firefly would weigh itself down.
fn median_of(images: &[&Image], i: usize) -> DVec3 {
    let mut out = DVec3::ZERO;
    for c in 0..3 {
        let mut v: Vec<f64> = images.iter().map(|img| img.pixels[i][c] as f64).collect();
        v.sort_by(f64::total_cmp);
        let k = v.len();
        out[c] = if k % 2 == 1 {
            v[k / 2]
        } else {
            0.5 * (v[k / 2 - 1] + v[k / 2])
        };
    }
    out
}

/// Two-sided tail probability of Student's t with `dof` degrees of freedom.
fn t_two_sided(z: f64, dof: f64) -> f64 {
    if z <= 0.0 {
        return 1.0;
    }
    if !z.is_finite() {
        return 0.0;
    }
    if dof > 1e4 {
        return erfc(z / std::f64::consts::SQRT_2);
    }
    let nu = dof.max(1.0);
    beta_reg(nu / 2.0, 0.5, nu / (nu + z * z)).clamp(0.0, 1.0)
}

/// Tests whether `test` and `reference` estimate the same image (module docs).
pub fn test_consistency(
    test: Side,
    reference: Side,
    criterion: &Criterion,
) -> Result<Consistency, CompareError> {
    let first = test.images()[0];
    let (w, h) = (first.width, first.height);
    let images: Vec<&Image> = test
        .images()
        .into_iter()
        .chain(reference.images())
        .collect();
    for img in &images {
        if img.width != w || img.height != h {
            return Err(CompareError::Size(w, h, img.width, img.height));
        }
    }
    if first.pixels.is_empty() {
        return Err(CompareError::Empty);
    }
    for (k, img) in images.iter().enumerate() {
        if let Some(i) = img.pixels.iter().position(|p| !p.is_finite()) {
            return Err(CompareError::NonFinite {
                image: k,
                x: i as u32 % w,
                y: i as u32 / w,
            });
        }
    }
    let noise: Vec<Vec<DVec3>> = [test.noise(), reference.noise()]
        .into_iter()
        .flatten()
        .collect();
    if noise.is_empty() {
        return Err(CompareError::NoNoise);
    }
    let n = (w * h) as usize;
    let mean_t: Vec<DVec3> = (0..n).map(|i| test.mean_at(i)).collect();
    let mean_r: Vec<DVec3> = (0..n).map(|i| reference.mean_at(i)).collect();
    let corr = Correlation::estimate(&noise, w, h);
    let image_mean = mean_r.iter().fold(DVec3::ZERO, |a, m| a + m.abs()) / n as f64;
    let dof_factor = corr.dof_factor();

    // Levels: min_block, 2·min_block, ... below the larger side, then the whole image.
    let mut scales = Vec::new();
    let mut s = criterion.min_block.max(1);
    while s < w.max(h) {
        scales.push(s);
        s *= 2;
    }
    let mut partitions: Vec<Partition> = scales
        .iter()
        .map(|&s| (s, splits(w, s), splits(h, s)))
        .filter(|(_, xs, ys)| xs.len() * ys.len() > 1)
        .collect();
    partitions.push((w.max(h), vec![(0, w)], vec![(0, h)]));
    let n_levels = partitions.len() as f64;

    // Sums over every block of every level: difference, reference, Σ Y², Σ Y⁴.
    let stats: Vec<Vec<BlockSums>> = partitions
        .iter()
        .map(|(_, xs, ys)| {
            let mut out = Vec::with_capacity(xs.len() * ys.len());
            for &(y0, y1) in ys {
                for &(x0, x1) in xs {
                    let mut b = BlockSums {
                        x: x0,
                        y: y0,
                        w: x1 - x0,
                        h: y1 - y0,
                        ..BlockSums::default()
                    };
                    for y in y0..y1 {
                        for x in x0..x1 {
                            let i = (y * w + x) as usize;
                            b.d += mean_t[i] - mean_r[i];
                            b.m += mean_r[i];
                            for nz in &noise {
                                let q = nz[i] * nz[i];
                                b.u += q;
                                b.u2 += q * q;
                            }
                        }
                    }
                    out.push(b);
                }
            }
            out
        })
        .collect();

    let mut levels = Vec::new();
    let mut all_blocks = Vec::new();
    let mut p_family: f64 = 1.0;
    let mut tests = 0;
    for (l, (scale, _, _)) in partitions.iter().enumerate() {
        let count = stats[l].len();
        let bonferroni = n_levels * 3.0 * count as f64;
        let alpha_per_test = criterion.alpha / bonferroni;
        levels.push(Level {
            scale: *scale,
            blocks: count,
            alpha_per_test,
        });
        tests += 3 * count;
        for blk in &stats[l] {
            let k = (blk.w * blk.h) as f64;
            // The enclosing block of the next level, for the variance floor.
            let parent = partitions.get(l + 1).map(|(_, pxs, pys)| {
                let (cx, cy) = (blk.x + blk.w / 2, blk.y + blk.h / 2);
                let ix = pxs.iter().position(|r| cx < r.1).unwrap_or(pxs.len() - 1);
                let iy = pys.iter().position(|r| cy < r.1).unwrap_or(pys.len() - 1);
                &stats[l + 1][iy * pxs.len() + ix]
            });
            let kappa = corr.inflation(blk.w, blk.h);
            let mut channels = [ChannelTest::default(); 3];
            let mut significant = [false; 3];
            for c in 0..3 {
                let (mut su, mut su2) = (blk.u[c], blk.u2[c]);
                if let Some(p) = parent {
                    let share = k / (p.w * p.h) as f64;
                    if p.u[c] * share > su {
                        (su, su2) = (p.u[c] * share, p.u2[c] * share);
                    }
                }
                let diff = blk.d[c] / k;
                let refm = blk.m[c] / k;
                let sigma = (kappa * su).sqrt() / k;
                let dof = if su2 > 0.0 {
                    3.0 * su * su / (su2 * dof_factor)
                } else {
                    0.0
                };
                let excess = (diff.abs()
                    - criterion.tolerance * refm.abs()
                    - PRECISION * (refm.abs() + image_mean[c]))
                    .max(0.0);
                let (z, p) = if sigma > 0.0 {
                    let z = excess / sigma;
                    (z, t_two_sided(z, dof))
                } else if excess > 0.0 {
                    // Noise-free on both sides (and around): a deterministic difference.
                    (f64::INFINITY, 0.0)
                } else {
                    (0.0, 1.0)
                };
                let p_adjusted = (p * bonferroni).min(1.0);
                p_family = p_family.min(p_adjusted);
                significant[c] = p_adjusted < criterion.alpha;
                channels[c] = ChannelTest {
                    diff,
                    reference: refm,
                    sigma,
                    z,
                    dof,
                    p,
                    p_adjusted,
                };
            }
            all_blocks.push(BlockTest {
                x: blk.x,
                y: blk.y,
                w: blk.w,
                h: blk.h,
                scale: *scale,
                channels,
                significant,
            });
        }
    }
    let bias = *all_blocks.last().expect("the whole-image level");
    let mut significant: Vec<BlockTest> = all_blocks
        .into_iter()
        .filter(|b| b.significant.iter().any(|&s| s))
        .collect();
    significant.sort_by(|a, b| {
        let pa = a.channels[a.strongest()].p_adjusted;
        let pb = b.channels[b.strongest()].p_adjusted;
        pa.total_cmp(&pb).then(
            b.channels[b.strongest()]
                .z
                .total_cmp(&a.channels[a.strongest()].z),
        )
    });

    let error_ratio = match (test, reference) {
        (Side::Pair { .. }, Side::Pair { .. }) => {
            // Per side: V = Σ_p t_p, t_p = Σ_c s²_c/(m_c² + 10⁻²); ν = 3V²/(Σ t_p² · Σρ²).
            let (mut vt, mut vr, mut qt, mut qr) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..n {
                let m = median_of(&images, i);
                let wgt = DVec3::ONE / (m * m + DVec3::splat(1e-2));
                let t = (test.sample_variance(i).expect("pair") * wgt).element_sum();
                let r = (reference.sample_variance(i).expect("pair") * wgt).element_sum();
                (vt, vr, qt, qr) = (vt + t, vr + r, qt + t * t, qr + r * r);
            }
            let inv_dof = |v: f64, q: f64| {
                if v > 0.0 {
                    q * dof_factor / (3.0 * v * v)
                } else {
                    0.0
                }
            };
            // Var(ln V) ≈ 2/ν, and the ratio is √(V_t/V_r).
            let log_sigma = 0.5 * (2.0 * inv_dof(vt, qt) + 2.0 * inv_dof(vr, qr)).sqrt();
            let ratio = if vr > 0.0 {
                (vt / vr).sqrt()
            } else if vt > 0.0 {
                f64::INFINITY
            } else {
                1.0
            };
            Some(ErrorRatio { ratio, log_sigma })
        }
        _ => None,
    };
    let to_image = |v: &[DVec3]| Image {
        width: w,
        height: h,
        pixels: v.iter().map(|p| p.as_vec3()).collect(),
    };
    let metrics = compare(&to_image(&mean_t), &to_image(&mean_r)).expect("sizes checked");
    let mb = criterion.min_block.max(1);
    Ok(Consistency {
        width: w,
        height: h,
        criterion: *criterion,
        bias,
        levels,
        tests,
        p_family,
        significant,
        error_ratio,
        correlation_inflation: corr.inflation(mb.min(w), mb.min(h)),
        metrics,
    })
}

/// A false-colour map of the significant differences over a dimmed grey copy
/// of `background` (the reference): each significant block is tinted red
/// where the test side is brighter and blue where it is darker (by its most
/// significant channel), with a bright outline; finer blocks are drawn over
/// coarser ones, and a significant whole-image bias tints the frame.
pub fn significance_map(result: &Consistency, background: &Image) -> Image {
    let (w, h) = (result.width, result.height);
    let lum = |p: Vec3| p.dot(Vec3::new(0.2126, 0.7152, 0.0722));
    let mut sorted: Vec<f32> = background.pixels.iter().map(|&p| lum(p)).collect();
    sorted.sort_by(f32::total_cmp);
    let top = sorted
        .get(sorted.len().saturating_sub(1) * 99 / 100)
        .copied()
        .unwrap_or(1.0)
        .max(1e-6);
    let mut out = Image {
        width: w,
        height: h,
        pixels: background
            .pixels
            .iter()
            .map(|&p| Vec3::splat(0.02 + 0.25 * (lum(p) / top).clamp(0.0, 1.0)))
            .collect(),
    };
    let mut blocks = result.significant.clone();
    blocks.sort_by_key(|b| std::cmp::Reverse(b.scale));
    for b in &blocks {
        let c = b.strongest();
        let colour = if b.channels[c].diff > 0.0 {
            Vec3::new(1.0, 0.08, 0.02)
        } else {
            Vec3::new(0.02, 0.25, 1.0)
        };
        let whole = b.w == w && b.h == h;
        for y in b.y..b.y + b.h {
            for x in b.x..b.x + b.w {
                let edge = x == b.x || y == b.y || x + 1 == b.x + b.w || y + 1 == b.y + b.h;
                let p = &mut out.pixels[(y * w + x) as usize];
                if edge {
                    *p = colour;
                } else if !whole {
                    *p = p.lerp(colour, 0.55);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;
