//! Environment map (Mitsuba `envmap`): radiance from every direction,
//! looked up in a latitude-longitude image, importance sampled by luminance.
//!
//! Mapping (spec §9, verified on Mitsuba 3.9.1): with `d` in the emitter's
//! local frame (`d_local = to_world⁻¹·d`), `u = atan2(d.x, −d.z)/2π (mod 1)`
//! and `v = acos(d.y)/π`, so row 0 is +y (zenith) and the centre column is +z.
//! The lookup is bilinear, texel-centred and periodic in u (column coordinate
//! `u·W − 0.5`) but align-corners in v (row coordinate `v·(H − 1)`).
//!
//! Sampling follows Mitsuba's `envmap.cpp`: a piecewise-bilinear density over
//! a `(W + 1) × H` vertex grid on the unit square, vertex `(x, y)` holding the
//! luminance of texel `(x mod W, y)` times `sin(π·y/(H − 1))`; the sampled
//! `u` is shifted by half a texel so vertices sit on texel centres. Mitsuba
//! draws from that density with a hierarchical warp (`Hierarchical2D`); we
//! draw from the same density with a discrete cell choice followed by exact
//! bilinear inversion (pbrt-v4 `SampleBilinear`), so the pdf is identical
//! and only the sample-to-point mapping differs. The solid-angle density is
//! `p(u, v) / (2π² sin θ)`.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `filename` | string | — | lat-long image: EXR or HDR (linear), PNG/JPEG (sRGB-decoded) |
//! | `scale` | float | 1 | factor on the radiance |
//! | `to_world` | transform | identity | emitter to world (a rotation) |
//! | `mis_compensation` | boolean | false | sample by `max(L − mean L, 0)` (Karlík et al. 2019) |
//!
//! References: M. Pharr, W. Jakob, G. Humphreys, *Physically Based Rendering*,
//! 4th ed. (2023), §12.5 (image infinite lights) and §A.5 (`SampleBilinear`,
//! `SampleLinear`); O. Karlík, M. Šik, P. Vévoda, T. Skřivan, J. Křivánek,
//! "MIS compensation: optimizing sampling techniques in multiple importance
//! sampling", ACM TOG 38(6) (SIGGRAPH Asia 2019), §4; W. Jakob et al.,
//! Mitsuba 3 `src/emitters/envmap.cpp`.
//!
//! ```xml
//! <emitter type="envmap">
//!     <string name="filename" value="textures/envmap.exr"/>
//!     <float name="scale" value="2"/>
//!     <transform name="to_world"><rotate y="1" angle="90"/></transform>
//! </emitter>
//! ```

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::image::Image;
use crate::loader::{required_file, Builder};
use crate::math::{luminance, Rgb};
use crate::xml::Props;
use glam::{Mat3, Mat4, Vec2, Vec3};
use std::f32::consts::PI;
use std::sync::Arc;

/// Samples `x ∈ [0, 1)` with density proportional to `lerp(x, a, b)`.
#[inline]
fn sample_linear(u: f32, a: f32, b: f32) -> f32 {
    if u == 0.0 && a == 0.0 {
        return 0.0;
    }
    let x = u * (a + b) / (a + (a * a + u * (b * b - a * a)).max(0.0).sqrt());
    x.min(1.0 - f32::EPSILON)
}

/// A piecewise-bilinear density on `[0, 1]²` given by values on a vertex grid.
#[derive(Clone, Debug)]
pub struct Bilinear2D {
    /// Vertices per row (`cells_x + 1`).
    nx: usize,
    /// Vertex rows (`cells_y + 1`).
    ny: usize,
    /// Vertex values, row-major.
    values: Vec<f32>,
    /// Cumulative cell masses per row (`cells_y` rows of `cells_x`), unnormalised.
    row_cdf: Vec<f32>,
    /// Cumulative row masses (`cells_y`).
    marginal: Vec<f32>,
    /// `1 / ∫ f` over the unit square (0 if the integral is 0).
    inv_integral: f32,
}

impl Bilinear2D {
    /// Builds the density from `nx × ny` vertex values (`nx, ny ≥ 2`, values ≥ 0).
    pub fn new(values: Vec<f32>, nx: usize, ny: usize) -> Self {
        assert!(nx >= 2 && ny >= 2 && values.len() == nx * ny);
        let (cx, cy) = (nx - 1, ny - 1);
        let mut row_cdf = Vec::with_capacity(cx * cy);
        let mut marginal = Vec::with_capacity(cy);
        let mut total = 0.0f64;
        for j in 0..cy {
            let mut acc = 0.0f64;
            for i in 0..cx {
                let c = values[j * nx + i]
                    + values[j * nx + i + 1]
                    + values[(j + 1) * nx + i]
                    + values[(j + 1) * nx + i + 1];
                acc += c as f64;
                row_cdf.push(acc as f32);
            }
            total += acc;
            marginal.push(total as f32);
        }
        // Each cell's integral is the mean of its corners times its area.
        let integral = total / (4.0 * cx as f64 * cy as f64);
        let inv_integral = if integral > 0.0 {
            (1.0 / integral) as f32
        } else {
            0.0
        };
        Self {
            nx,
            ny,
            values,
            row_cdf,
            marginal,
            inv_integral,
        }
    }

    /// Picks an index from a cumulative table and returns it with the rescaled sample.
    #[inline]
    fn pick(cdf: &[f32], u: f32) -> (usize, f32) {
        let total = *cdf.last().unwrap_or(&0.0);
        let target = u * total;
        let i = cdf.partition_point(|&c| c <= target).min(cdf.len() - 1);
        let lo = if i == 0 { 0.0 } else { cdf[i - 1] };
        let w = cdf[i] - lo;
        let r = if w > 0.0 {
            ((target - lo) / w).clamp(0.0, 1.0 - f32::EPSILON)
        } else {
            0.5
        };
        (i, r)
    }

    /// Draws a point of the unit square; returns it with its density, or
    /// `None` when the density is zero everywhere.
    pub fn sample(&self, u: Vec2) -> Option<(Vec2, f32)> {
        if self.inv_integral == 0.0 {
            return None;
        }
        let (cx, cy) = (self.nx - 1, self.ny - 1);
        let (j, uy) = Self::pick(&self.marginal, u.y);
        let (i, ux) = Self::pick(&self.row_cdf[j * cx..(j + 1) * cx], u.x);
        let w00 = self.values[j * self.nx + i];
        let w10 = self.values[j * self.nx + i + 1];
        let w01 = self.values[(j + 1) * self.nx + i];
        let w11 = self.values[(j + 1) * self.nx + i + 1];
        // Exact inversion inside the cell: marginal in y, then conditional in x.
        let fy = sample_linear(uy, w00 + w10, w01 + w11);
        let fx = sample_linear(ux, w00 + (w01 - w00) * fy, w10 + (w11 - w10) * fy);
        let p = Vec2::new((i as f32 + fx) / cx as f32, (j as f32 + fy) / cy as f32);
        let pdf = self.eval(p);
        (pdf > 0.0).then_some((p, pdf))
    }

    /// The density at `p ∈ [0, 1]²` (0 outside).
    pub fn eval(&self, p: Vec2) -> f32 {
        if !(p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0) {
            return 0.0;
        }
        let (cx, cy) = (self.nx - 1, self.ny - 1);
        let x = p.x * cx as f32;
        let y = p.y * cy as f32;
        let i = (x as usize).min(cx - 1);
        let j = (y as usize).min(cy - 1);
        let (fx, fy) = (x - i as f32, y - j as f32);
        let v = |a: usize, b: usize| self.values[b * self.nx + a];
        let top = v(i, j) + (v(i + 1, j) - v(i, j)) * fx;
        let bottom = v(i, j + 1) + (v(i + 1, j + 1) - v(i, j + 1)) * fx;
        (top + (bottom - top) * fy) * self.inv_integral
    }
}

/// A lat-long environment emitter.
#[derive(Clone, Debug)]
pub struct Envmap {
    /// Linear RGB texels, row 0 at the zenith.
    pub image: Arc<Image>,
    /// Radiance factor.
    pub scale: f32,
    /// Emitter to world (rotation).
    pub to_world: Mat3,
    /// World to emitter.
    pub to_local: Mat3,
    /// Sampling density over `(u − half texel, v)`.
    pub distribution: Bilinear2D,
}

impl Envmap {
    /// Builds the emitter and its sampling density (`image` at least 1×2).
    /// With `mis_compensation` the mean luminance is subtracted from the
    /// sampling weights first (Karlík et al. 2019), unless the map is
    /// nearly uniform (mean − min ≤ 1 % of the mean), as Mitsuba does.
    pub fn new(image: Arc<Image>, scale: f32, to_world: Mat3, mis_compensation: bool) -> Self {
        let (w, h) = (image.width as usize, image.height as usize);
        assert!(w >= 1 && h >= 2);
        let lum: Vec<f32> = image.pixels.iter().map(|&c| luminance(c)).collect();
        let mut offset = 0.0f32;
        if mis_compensation {
            let min = lum.iter().copied().fold(f32::INFINITY, f32::min);
            let mean = (lum.iter().map(|&l| l as f64).sum::<f64>() / lum.len() as f64) as f32;
            if mean - min > 0.01 * mean {
                offset = mean;
            }
        }
        let mut values = Vec::with_capacity((w + 1) * h);
        for y in 0..h {
            let sin_theta = (y as f32 * PI / (h - 1) as f32).sin().max(0.0);
            for x in 0..=w {
                values.push((lum[y * w + x % w] - offset).max(0.0) * sin_theta);
            }
        }
        let distribution = Bilinear2D::new(values, w + 1, h);
        Self {
            image,
            scale,
            to_local: to_world.inverse(),
            to_world,
            distribution,
        }
    }

    #[inline]
    fn half_texel(&self) -> f32 {
        0.5 / self.image.width as f32
    }

    /// Radiance at lat-long coordinates `uv` (u periodic, v clamped).
    pub fn eval_uv(&self, uv: Vec2) -> Rgb {
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        let u = uv.x - uv.x.floor();
        let v = uv.y.clamp(0.0, 1.0);
        let x = u * w as f32 - 0.5;
        let y = v * (h - 1) as f32;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, (y0 as i64).min(h - 1));
        let texel =
            |a: i64, b: i64| self.image.pixels[(b.clamp(0, h - 1) * w + a.rem_euclid(w)) as usize];
        let top = texel(i, j).lerp(texel(i + 1, j), fx);
        let bottom = texel(i, j + 1).lerp(texel(i + 1, j + 1), fx);
        top.lerp(bottom, fy) * self.scale
    }

    /// Lat-long coordinates of a local direction.
    #[inline]
    fn direction_to_uv(d: Vec3) -> Vec2 {
        let u = d.x.atan2(-d.z) * (0.5 / PI);
        Vec2::new(u - u.floor(), d.y.clamp(-1.0, 1.0).acos() / PI)
    }

    /// Radiance arriving from world direction `d` (pointing away from the scene).
    #[inline]
    pub fn eval(&self, d: Vec3) -> Rgb {
        self.eval_uv(Self::direction_to_uv(self.to_local * d))
    }

    /// Samples a world direction: `(d, pdf, L / pdf)`.
    pub fn sample(&self, u: Vec2) -> Option<(Vec3, f32, Rgb)> {
        let (mut uv, pdf_uv) = self.distribution.sample(u)?;
        uv.x += self.half_texel();
        let (sin_t, cos_t) = (uv.y * PI).sin_cos();
        let (sin_p, cos_p) = (uv.x * 2.0 * PI).sin_cos();
        let local = Vec3::new(sin_p * sin_t, cos_t, -cos_p * sin_t);
        let pdf = pdf_uv / (sin_t.max(f32::EPSILON) * 2.0 * PI * PI);
        if !(pdf > 0.0 && pdf.is_finite()) {
            return None;
        }
        let d = (self.to_world * local).normalize();
        Some((d, pdf, self.eval_uv(uv) / pdf))
    }

    /// Solid-angle density of [`Envmap::sample`] for world direction `d`.
    pub fn pdf(&self, d: Vec3) -> f32 {
        let l = self.to_local * d;
        let mut uv = Self::direction_to_uv(l);
        uv.x -= self.half_texel();
        uv.x -= uv.x.floor();
        let sin_t = (l.x * l.x + l.z * l.z).sqrt().max(f32::EPSILON);
        self.distribution.eval(uv) / (sin_t * 2.0 * PI * PI)
    }
}

impl Envmap {
    /// `<emitter type="envmap">` (parameters in the table above); the image
    /// is shared with any texture reading the same file.
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let path = required_file(p, "filename")?;
        let image = b.image(p, &path, false)?;
        if image.height < 2 {
            return Err(SceneError::invalid(
                p.loc_of("filename"),
                format!("{}: an envmap needs at least 2 rows", path.display()),
            ));
        }
        let scale = p.float("scale", 1.0)?;
        if !(scale >= 0.0 && scale.is_finite()) {
            return Err(SceneError::bad_value(
                p.loc_of("scale"),
                "scale",
                scale.to_string(),
                "a finite number ≥ 0",
            ));
        }
        let to_world = rotation(p)?;
        let mis = p.bool("mis_compensation", false)?;
        Ok(Envmap::new(image, scale, to_world, mis))
    }
}

/// The `to_world` of an environment emitter: a rotation (no scale, no shear).
fn rotation(p: &Props) -> Result<Mat3, SceneError> {
    let m: Mat4 = p.transform("to_world")?;
    let r = Mat3::from_mat4(m);
    let ortho = (r.transpose() * r - Mat3::IDENTITY)
        .to_cols_array()
        .iter()
        .all(|v| v.abs() < 1e-3);
    if !ortho || r.determinant() < 0.0 {
        return Err(SceneError::invalid(
            p.loc_of("to_world"),
            "an envmap's to_world must be a rotation (no scale, shear or mirror)",
        ));
    }
    Ok(r)
}

impl Light for Envmap {
    fn sample_direction(&self, _shapes: &[Shape], ref_p: Vec3, u: Vec2) -> Option<Sample> {
        let (d, pdf, weight) = self.sample(u)?;
        let ds = DirectionSample {
            p: ref_p + d,
            n: -d,
            d,
            dist: f32::INFINITY,
            pdf,
            delta: false,
        };
        Some((ds, weight))
    }

    fn pdf_direction(&self, _shapes: &[Shape], _ref_p: Vec3, ds: &DirectionSample) -> f32 {
        self.pdf(ds.d)
    }

    #[inline]
    fn eval_environment(&self, d: Vec3) -> Rgb {
        self.eval(d)
    }

    fn is_environment(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{warp, Pcg32};

    fn test_map() -> Envmap {
        let (w, h) = (8u32, 5u32);
        let mut image = Image::new(w, h);
        let mut rng = Pcg32::new(7, 3);
        for p in image.pixels.iter_mut() {
            *p =
                Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 4.0 + Vec3::splat(0.05);
        }
        image.pixels[2 * 8 + 3] = Vec3::splat(60.0);
        Envmap::new(
            Arc::new(image),
            1.5,
            Mat3::from_rotation_y(0.7) * Mat3::from_rotation_x(0.3),
            false,
        )
    }

    #[test]
    fn mapping_matches_spec() {
        let m = Envmap::new(Arc::new(Image::new(4, 3)), 1.0, Mat3::IDENTITY, false);
        let uv = |d: Vec3| Envmap::direction_to_uv(d);
        assert!((uv(Vec3::Z) - Vec2::new(0.5, 0.5)).length() < 1e-6);
        assert!((uv(Vec3::X) - Vec2::new(0.25, 0.5)).length() < 1e-6);
        assert!((uv(-Vec3::X) - Vec2::new(0.75, 0.5)).length() < 1e-6);
        assert!(uv(Vec3::Y).y.abs() < 1e-6);
        // Align-corners rows: v = 0 is row 0 exactly, v = 1 the last row.
        let mut img = Image::new(4, 3);
        img.pixels[1] = Vec3::ONE;
        img.pixels[9] = Vec3::splat(2.0);
        let e = Envmap {
            image: Arc::new(img.clone()),
            ..m
        };
        assert!((e.eval_uv(Vec2::new(1.5 / 4.0, 0.0)) - Vec3::ONE).length() < 1e-6);
        assert!((e.eval_uv(Vec2::new(1.5 / 4.0, 1.0)) - Vec3::splat(2.0)).length() < 1e-6);
        // Periodic in u: u = 0 is halfway between the last and the first column.
        let mut img = Image::new(4, 3);
        img.pixels[3] = Vec3::ONE;
        let e = Envmap::new(Arc::new(img), 1.0, Mat3::IDENTITY, false);
        assert!((e.eval_uv(Vec2::new(0.0, 0.0)) - Vec3::splat(0.5)).length() < 1e-6);
    }

    /// The density integrates to one over the sphere, and sampling agrees with `pdf`.
    #[test]
    fn pdf_normalised_and_consistent() {
        let m = test_map();
        let mut rng = Pcg32::new(1, 2);
        let n = 400_000;
        let mut sum = 0.0f64;
        for _ in 0..n {
            let d = warp::square_to_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32()));
            sum += (m.pdf(d) / warp::UNIFORM_SPHERE_PDF) as f64;
        }
        let mean = sum / n as f64;
        assert!((mean - 1.0).abs() < 0.01, "∫pdf = {mean}");
        for _ in 0..10_000 {
            let Some((d, pdf, w)) = m.sample(Vec2::new(rng.next_f32(), rng.next_f32())) else {
                continue;
            };
            let p2 = m.pdf(d);
            assert!(
                (pdf - p2).abs() <= 2e-3 * pdf.max(1e-3),
                "sample pdf {pdf} vs pdf {p2} at {d}"
            );
            let l = m.eval(d);
            assert!(
                (w * pdf - l).length() <= 2e-3 * l.length().max(1e-3),
                "{w} {pdf} {l}"
            );
        }
    }

    /// Chi-square of sampled directions against `pdf` on a (φ, cos θ) grid;
    /// and the same test rejects a wrong density (uniform sphere).
    #[test]
    fn chi2_sampling() {
        let m = test_map();
        let (nphi, ncos) = (24usize, 12usize);
        let n = 300_000usize;
        let mut rng = Pcg32::new(5, 9);
        let mut hist = vec![0f64; nphi * ncos];
        for _ in 0..n {
            if let Some((d, _, _)) = m.sample(Vec2::new(rng.next_f32(), rng.next_f32())) {
                let phi = d.y.atan2(d.x).rem_euclid(2.0 * PI);
                let i = ((phi / (2.0 * PI) * nphi as f32) as usize).min(nphi - 1);
                let j = (((d.z + 1.0) * 0.5 * ncos as f32) as usize).min(ncos - 1);
                hist[j * nphi + i] += 1.0;
            }
        }
        // Expected counts: integrate the pdf over each cell (sub-sampled midpoint rule).
        let expected = |pdf: &dyn Fn(Vec3) -> f32| {
            let k = 8;
            let mut e = vec![0f64; nphi * ncos];
            for j in 0..ncos {
                for i in 0..nphi {
                    let mut s = 0.0f64;
                    for a in 0..k {
                        for b in 0..k {
                            let phi =
                                (i as f32 + (a as f32 + 0.5) / k as f32) / nphi as f32 * 2.0 * PI;
                            let z =
                                (j as f32 + (b as f32 + 0.5) / k as f32) / ncos as f32 * 2.0 - 1.0;
                            let r = (1.0 - z * z).max(0.0).sqrt();
                            s += pdf(Vec3::new(r * phi.cos(), r * phi.sin(), z)) as f64;
                        }
                    }
                    let area = 4.0 * PI as f64 / (nphi * ncos) as f64;
                    e[j * nphi + i] = s / (k * k) as f64 * area * n as f64;
                }
            }
            e
        };
        let chi2 = |exp: &[f64]| {
            let (mut c, mut dof) = (0.0, 0usize);
            for (o, e) in hist.iter().zip(exp) {
                if *e > 5.0 {
                    c += (o - e) * (o - e) / e;
                    dof += 1;
                }
            }
            (c, dof)
        };
        let (c, dof) = chi2(&expected(&|d| m.pdf(d)));
        // Wilson–Hilferty 99.9 % quantile of chi-square with `dof` degrees.
        let q = |dof: usize| {
            let k = dof as f64;
            k * (1.0 - 2.0 / (9.0 * k) + 3.09 * (2.0 / (9.0 * k)).sqrt()).powi(3)
        };
        assert!(c < q(dof), "chi2 {c} over {dof} dof (limit {})", q(dof));
        let (cw, dofw) = chi2(&expected(&|_| warp::UNIFORM_SPHERE_PDF));
        assert!(
            cw > q(dofw),
            "a uniform pdf should be rejected: chi2 {cw} over {dofw}"
        );
    }

    /// With MIS compensation the dim texels get no samples and the density stays normalised.
    #[test]
    fn mis_compensation_zeroes_dim_texels() {
        let mut image = Image::new(4, 3);
        image.pixels.fill(Vec3::splat(0.1));
        image.pixels[5] = Vec3::splat(10.0);
        let m = Envmap::new(Arc::new(image.clone()), 1.0, Mat3::IDENTITY, true);
        let plain = Envmap::new(Arc::new(image), 1.0, Mat3::IDENTITY, false);
        let mut rng = Pcg32::new(3, 4);
        let (mut sum, mut zero, n) = (0.0f64, 0usize, 200_000);
        for _ in 0..n {
            let d = warp::square_to_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32()));
            let p = m.pdf(d);
            sum += (p / warp::UNIFORM_SPHERE_PDF) as f64;
            zero += usize::from(p == 0.0 && plain.pdf(d) > 0.0);
        }
        assert!((sum / n as f64 - 1.0).abs() < 0.02, "{}", sum / n as f64);
        assert!(zero > n / 4, "{zero}");
    }

    #[test]
    fn bilinear_density_integrates_to_one() {
        let d = Bilinear2D::new(vec![0.0, 1.0, 2.0, 3.0, 0.5, 0.0], 3, 2);
        let k = 300;
        let mut s = 0.0;
        for a in 0..k {
            for b in 0..k {
                s += d.eval(Vec2::new(
                    (a as f32 + 0.5) / k as f32,
                    (b as f32 + 0.5) / k as f32,
                )) as f64;
            }
        }
        assert!((s / (k * k) as f64 - 1.0).abs() < 1e-3);
    }
}
