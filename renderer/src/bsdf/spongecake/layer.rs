//! One SpongeCake layer: a homogeneous slab of SGGX microflakes, and its
//! exact single-scattering reflection and transmission (spec §3).
//!
//! With signed extinctions per unit normal depth `x = σ(ωi)/μi`, `y = σ(ωo)/μo`:
//!
//! `f₁(ωo, ωi) = A · D(h) · G_T(x, y) / (4 |μi μo|)`,
//! `G_T = [e^{T(min(x,0)+min(y,0))} − e^{−T(max(x,0)+max(y,0))}] / (x + y)`,
//!
//! evaluated in the stable form `G = T·E(T(a+b))` (reflection) and
//! `G = T e^{−T min(a,b)} E(T|a−b|)` (transmission), `E(z) = −expm1(−z)/z`.

use super::SpongeCakeError;
use crate::bsdf::sggx::{fiber_d, surface_d, Sggx, MIN_ALPHA};
use crate::math::Rgb;
use glam::Vec3;

/// `|μ|` below which a direction counts as grazing (spec pitfall 4).
pub const GRAZING: f32 = 1e-7;

/// How the flakes of a layer are oriented.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Flakes {
    /// Fibre-like flakes around the unit fibre direction (local frame).
    Fiber {
        /// Fibre tangent `t`.
        axis: Vec3,
        /// SGGX roughness α ∈ (0, 1].
        alpha: f32,
    },
    /// Surface-like (GGX) flakes around the unit mean normal (local frame).
    Surface {
        /// Mean flake normal `n`.
        normal: Vec3,
        /// SGGX roughness α ∈ (0, 1].
        alpha: f32,
    },
}

/// Parameters of the deterministic multiple-scattering lobe of a layer
/// (Tang et al. 2024's ASGGX, spec §5.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MsLobe {
    /// Lobe roughness `α_m`.
    pub alpha: f32,
    /// Lobe optical thickness `T_m`.
    pub thickness: f32,
    /// Lobe albedo `A_m = A^(1/w_m)`.
    pub albedo: Rgb,
}

/// One layer of microflakes (a plain value, built per shading point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layer {
    /// The SGGX distribution in the local frame.
    pub(crate) sggx: Sggx,
    /// Orientation and roughness as given.
    pub(crate) flakes: Flakes,
    /// Optical thickness `T` (density × geometric thickness).
    pub(crate) thickness: f32,
    /// Single-scattering albedo `A` per channel.
    pub(crate) albedo: Rgb,
    /// Multiple-scattering lobe.
    pub(crate) ms: MsLobe,
}

fn unit(v: Vec3, name: &'static str) -> Result<Vec3, SpongeCakeError> {
    let l = v.length();
    if !(l.is_finite() && l > 1e-6) {
        return Err(SpongeCakeError::Invalid {
            param: name,
            value: l,
        });
    }
    Ok(v / l)
}

fn alpha_ok(a: f32, name: &'static str) -> Result<f32, SpongeCakeError> {
    if !(a > 0.0 && a <= 1.0) {
        return Err(SpongeCakeError::Invalid {
            param: name,
            value: a,
        });
    }
    Ok(a.max(MIN_ALPHA))
}

fn albedo_ok(a: Rgb, name: &'static str) -> Result<Rgb, SpongeCakeError> {
    for c in 0..3 {
        if !(0.0..=1.0).contains(&a[c]) {
            return Err(SpongeCakeError::Invalid {
                param: name,
                value: a[c],
            });
        }
    }
    Ok(a)
}

fn thickness_ok(t: f32, name: &'static str) -> Result<f32, SpongeCakeError> {
    if !(t >= 0.0 && t.is_finite()) {
        return Err(SpongeCakeError::Invalid {
            param: name,
            value: t,
        });
    }
    Ok(t)
}

/// `E(z) = (1 − e^{−z}) / z`, stable near 0.
#[inline]
pub fn expm1_ratio(z: f32) -> f32 {
    if z < 1e-4 {
        1.0 - z * (0.5 - z / 6.0)
    } else {
        -(-z).exp_m1() / z
    }
}

/// The depth integral `G_T(x, y)` of spec §3.2 for signed normal-depth
/// extinctions `x`, `y` and optical thickness `t`.
#[inline]
pub fn depth_integral(t: f32, x: f32, y: f32) -> f32 {
    let (a, b) = (x.abs(), y.abs());
    if (x > 0.0) == (y > 0.0) {
        t * expm1_ratio(t * (a + b))
    } else {
        t * (-t * a.min(b)).exp() * expm1_ratio(t * (a - b).abs())
    }
}

impl Layer {
    /// A layer with validated parameters: unit-normalised axis (non-zero,
    /// finite), α ∈ (0, 1] (then clamped to ≥ 1e-3), `thickness` ≥ 0 finite,
    /// `albedo` ∈ [0, 1]³. The multiple-scattering lobe defaults to
    /// `α_m = α`, `T_m = T`, `w_m = 1` (`A_m = A`).
    pub fn new(flakes: Flakes, thickness: f32, albedo: Rgb) -> Result<Self, SpongeCakeError> {
        let (sggx, flakes, alpha) = match flakes {
            Flakes::Fiber { axis, alpha } => {
                let (axis, alpha) = (unit(axis, "fiber axis")?, alpha_ok(alpha, "alpha")?);
                (
                    Sggx::fiber(axis, alpha),
                    Flakes::Fiber { axis, alpha },
                    alpha,
                )
            }
            Flakes::Surface { normal, alpha } => {
                let (normal, alpha) = (unit(normal, "flake normal")?, alpha_ok(alpha, "alpha")?);
                (
                    Sggx::surface(normal, alpha),
                    Flakes::Surface { normal, alpha },
                    alpha,
                )
            }
        };
        let thickness = thickness_ok(thickness, "thickness")?;
        let albedo = albedo_ok(albedo, "albedo")?;
        Ok(Self {
            sggx,
            flakes,
            thickness,
            albedo,
            ms: MsLobe {
                alpha,
                thickness,
                albedo,
            },
        })
    }

    /// Fibre-like layer (shorthand for [`Layer::new`] with [`Flakes::Fiber`]).
    pub fn fiber(
        axis: Vec3,
        alpha: f32,
        thickness: f32,
        albedo: Rgb,
    ) -> Result<Self, SpongeCakeError> {
        Self::new(Flakes::Fiber { axis, alpha }, thickness, albedo)
    }

    /// Surface-like layer (shorthand for [`Layer::new`] with [`Flakes::Surface`]).
    pub fn surface(
        normal: Vec3,
        alpha: f32,
        thickness: f32,
        albedo: Rgb,
    ) -> Result<Self, SpongeCakeError> {
        Self::new(Flakes::Surface { normal, alpha }, thickness, albedo)
    }

    /// Sets the multiple-scattering lobe: roughness `α_m ∈ (0, 1]`, thickness
    /// `T_m ≥ 0`, weight `w_m ∈ [0.01, 2]` (`A_m = A^(1/w_m)`).
    pub fn with_ms_lobe(
        mut self,
        alpha_m: f32,
        thickness_m: f32,
        weight_m: f32,
    ) -> Result<Self, SpongeCakeError> {
        if !(0.01..=2.0).contains(&weight_m) {
            return Err(SpongeCakeError::Invalid {
                param: "ms_weight",
                value: weight_m,
            });
        }
        let e = 1.0 / weight_m;
        self.ms = MsLobe {
            alpha: alpha_ok(alpha_m, "ms_alpha")?,
            thickness: thickness_ok(thickness_m, "ms_thickness")?,
            albedo: Rgb::new(
                self.albedo.x.powf(e),
                self.albedo.y.powf(e),
                self.albedo.z.powf(e),
            ),
        };
        Ok(self)
    }

    /// The SGGX distribution of the flakes.
    pub fn sggx(&self) -> &Sggx {
        &self.sggx
    }

    /// Optical thickness `T`.
    pub fn thickness(&self) -> f32 {
        self.thickness
    }

    /// Single-scattering albedo `A`.
    pub fn albedo(&self) -> Rgb {
        self.albedo
    }

    /// Optical depth per unit normal depth along `w`: `T σ(w) / |μ|`.
    #[inline]
    pub fn extinction(&self, w: Vec3) -> f32 {
        self.thickness * self.sggx.sigma(w) / w.z.abs().max(GRAZING)
    }

    /// Unscattered transmittance through the whole layer along `w`.
    #[inline]
    pub fn transmittance(&self, w: Vec3) -> f32 {
        (-self.extinction(w)).exp()
    }

    /// Scalar single-scattering term `D(h) G_T(x, y) / (4 |μo|)`, i.e.
    /// `f₁ |μi| / A` (0 at grazing angles and for `wi = −wo`).
    #[inline]
    pub fn single_scatter_cos(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING {
            return 0.0;
        }
        let h = wo + wi;
        let l2 = h.length_squared();
        if l2 < 1e-12 {
            return 0.0;
        }
        let x = self.sggx.sigma(wi) / wi.z;
        let y = self.sggx.sigma(wo) / wo.z;
        self.sggx.d(h / l2.sqrt()) * depth_integral(self.thickness, x, y) / (4.0 * wo.z.abs())
    }

    /// The single-layer BSDF `f₁(wo, wi)` (spec §3.2), per channel.
    pub fn single_scatter(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wi.z.abs() < GRAZING {
            return Rgb::ZERO;
        }
        self.albedo * (self.single_scatter_cos(wo, wi) / wi.z.abs())
    }

    /// Scalar ASGGX multiple-scattering term `f_ms |μi| / A_m` (spec §5.4):
    /// `D(m*; α_m) G_{T_m}(x, y) / (2 |μo|)`, `m*` from the mean elevation
    /// about the fibre (fibre flakes) or the half vector (surface flakes).
    #[inline]
    pub fn ms_lobe_cos(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING || self.ms.thickness <= 0.0 {
            return 0.0;
        }
        let d = match self.flakes {
            Flakes::Fiber { axis, .. } => {
                let ti = wi.dot(axis).clamp(-1.0, 1.0).asin();
                let to = wo.dot(axis).clamp(-1.0, 1.0).asin();
                fiber_d((0.5 * (ti + to)).sin(), self.ms.alpha)
            }
            Flakes::Surface { normal, .. } => {
                let h = wo + wi;
                let l2 = h.length_squared();
                if l2 < 1e-12 {
                    return 0.0;
                }
                surface_d(h.dot(normal) / l2.sqrt(), self.ms.alpha)
            }
        };
        let x = self.sggx.sigma(wi) / wi.z;
        let y = self.sggx.sigma(wo) / wo.z;
        d * depth_integral(self.ms.thickness, x, y) / (2.0 * wo.z.abs())
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::*;

    pub(crate) fn l1() -> Layer {
        Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::ONE).unwrap()
    }

    pub(crate) fn l2() -> Layer {
        Layer::surface(Vec3::Z, 0.5, 2.0, Rgb::ONE).unwrap()
    }

    pub(crate) fn l3() -> Layer {
        Layer::fiber(Vec3::new(0.0, 1.0, 0.2), 0.5, 0.5, Rgb::ONE).unwrap()
    }

    pub(crate) fn wo() -> Vec3 {
        Vec3::new(0.3, 0.0, 0.9).normalize()
    }
    pub(crate) fn wr() -> Vec3 {
        Vec3::new(-0.4, 0.2, 0.7).normalize()
    }
    pub(crate) fn wt() -> Vec3 {
        Vec3::new(-0.2, 0.1, -0.8).normalize()
    }

    fn rel(a: f32, b: f32) -> f32 {
        ((a - b) / b).abs()
    }

    /// Spec §10.7: σ(ωo), f(ωo,ωR), f(ωo,ωT), τ(ωo) for L1, L2, L3.
    #[test]
    fn reference_values_single_layers() {
        let table = [
            (l1(), 0.95341491, 1.19667207e-1, 7.25161828e-3, 0.36604919),
            (l2(), 0.96176920, 1.63453759e-1, 5.84556983e-3, 0.13165275),
            (l3(), 0.98693387, 3.52914168e-2, 5.94294604e-3, 0.59442554),
        ];
        for (k, (l, s, fr, ft, tau)) in table.into_iter().enumerate() {
            assert!(rel(l.sggx.sigma(wo()), s) < 1e-5, "L{}", k + 1);
            let f = l.single_scatter(wo(), wr()).x;
            assert!(rel(f, fr) < 1e-5, "L{} fR {f} vs {fr}", k + 1);
            let f = l.single_scatter(wo(), wt()).x;
            assert!(rel(f, ft) < 1e-5, "L{} fT {f} vs {ft}", k + 1);
            assert!(rel(l.transmittance(wo()), tau) < 1e-5, "L{}", k + 1);
        }
    }

    /// Spec §10.6: the closed form equals midpoint quadrature over depth.
    #[test]
    fn closed_form_matches_depth_quadrature() {
        let mut rng = crate::math::Pcg32::new(21, 1);
        for l in [l1(), l2(), l3()] {
            for _ in 0..50 {
                let a = crate::bsdf::testing::checks::random_direction(&mut rng);
                let b = crate::bsdf::testing::checks::random_direction(&mut rng);
                if a.z.abs() < 0.05 || b.z.abs() < 0.05 {
                    continue;
                }
                let t = l.thickness as f64;
                let (si, so) = (l.sggx.sigma(b) as f64, l.sggx.sigma(a) as f64);
                let (mi, mo) = (b.z.abs() as f64, a.z.abs() as f64);
                let d = l.sggx.d((a + b).normalize()) as f64;
                let n = 20_000;
                let mut sum = 0.0;
                for k in 0..n {
                    let z = (k as f64 + 0.5) / n as f64 * t;
                    let zo = if a.z * b.z > 0.0 { z } else { t - z };
                    sum += (-z * si / mi).exp() * (-zo * so / mo).exp();
                }
                let q = 0.25 * d * sum * t / n as f64 / (mi * mo);
                let f = l.single_scatter(a, b).x as f64;
                assert!((f - q).abs() <= 1e-5 * q, "{f} vs {q}");
            }
        }
    }

    /// Spec §3.2: transmission limit at a = b is `T e^{−Ta}` (not 0); symmetry.
    #[test]
    fn depth_integral_limits_and_symmetry() {
        let (t, a) = (1.5f32, 0.8f32);
        let g = depth_integral(t, a, -a);
        assert!(rel(g, t * (-t * a).exp()) < 1e-6);
        let g2 = depth_integral(t, a, -a * (1.0 + 1e-5));
        assert!(rel(g2, g) < 1e-4);
        for (x, y) in [(0.3, 2.0), (-0.3, 2.0), (1.0, -4.0), (-1.0, -0.5)] {
            assert_eq!(depth_integral(t, x, y), depth_integral(t, y, x));
            let exact = ((t * (x.min(0.0) + y.min(0.0))).exp()
                - (-t * (x.max(0.0) + y.max(0.0))).exp())
                / (x + y);
            assert!(rel(depth_integral(t, x, y), exact) < 1e-5);
        }
    }

    /// Spec §10.13: linear in T for T → 0, semi-infinite form for T → ∞,
    /// flat-flake limit `A D_GGX(h) / (8 μi μo)`.
    #[test]
    fn thin_thick_and_flat_limits() {
        let (o, r, t) = (wo(), wr(), wt());
        let base = l1();
        let thin = |tt: f32| Layer {
            thickness: tt,
            ..base
        };
        for wi in [r, t] {
            let f1 = thin(1e-4).single_scatter(o, wi).x;
            let f2 = thin(2e-4).single_scatter(o, wi).x;
            assert!(rel(f2, 2.0 * f1) < 1e-3);
            let d = base.sggx.d((o + wi).normalize());
            assert!(rel(f1, d * 1e-4 / (4.0 * o.z * wi.z.abs())) < 1e-3);
        }
        let thick = thin(200.0);
        assert!(thick.single_scatter(o, t).x < 1e-20);
        let (si, so) = (base.sggx.sigma(r), base.sggx.sigma(o));
        let semi = base.sggx.d((o + r).normalize()) / (4.0 * (si * o.z + so * r.z));
        assert!(rel(thick.single_scatter(o, r).x, semi) < 1e-5);
        // Flat flakes: σ → |μ|
        let flat = Layer::surface(Vec3::Z, 0.001, 1e4, Rgb::ONE).unwrap();
        let w2 = Vec3::new(-0.3, 0.01, 0.9).normalize();
        let h = (o + w2).normalize();
        let a2 = 1e-6f32;
        let ggx = a2 / (std::f32::consts::PI * (h.z * h.z * (a2 - 1.0) + 1.0).powi(2));
        let f = flat.single_scatter(o, w2).x;
        assert!(
            rel(f, ggx / (8.0 * o.z * w2.z)) < 1e-2,
            "{f} vs {}",
            ggx / (8.0 * o.z * w2.z)
        );
    }

    #[test]
    fn constructor_rejects_bad_parameters() {
        assert!(Layer::fiber(Vec3::ZERO, 0.3, 1.0, Rgb::ONE).is_err());
        assert!(Layer::fiber(Vec3::X, 0.0, 1.0, Rgb::ONE).is_err());
        assert!(Layer::fiber(Vec3::X, 1.5, 1.0, Rgb::ONE).is_err());
        assert!(Layer::fiber(Vec3::X, 0.3, -1.0, Rgb::ONE).is_err());
        assert!(Layer::fiber(Vec3::X, 0.3, f32::NAN, Rgb::ONE).is_err());
        assert!(Layer::surface(Vec3::Z, 0.3, 1.0, Rgb::splat(1.1)).is_err());
        assert!(l1().with_ms_lobe(0.3, 1.0, 5.0).is_err());
        let l = l1().with_ms_lobe(0.4, 0.8, 0.5).unwrap();
        assert_eq!(l.ms.albedo, Rgb::ONE);
        assert!(
            Layer::fiber(Vec3::X * 3.0, 1e-5, 1.0, Rgb::ONE)
                .unwrap()
                .sggx
                .sigma(Vec3::X)
                > 0.0
        );
    }
}
