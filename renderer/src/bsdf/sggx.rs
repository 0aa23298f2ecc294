//! The SGGX microflake distribution: projected area `σ`, the flake normal
//! distribution `D`, the specular microflake phase function and exact
//! visible-normal sampling.
//!
//! A microflake medium is described by a 3×3 symmetric positive-definite
//! matrix `S` (six numbers, stored in the local shading frame):
//!
//! - projected area seen from `ω`: `σ(ω) = sqrt(ωᵀ S ω)` (even in `ω`);
//! - normals: `D(m) = 1 / (π sqrt(det S) (mᵀ S⁻¹ m)²)`, normalised by the
//!   projected-area identity `∫ D(m) max(0, ω·m) dm = σ(ω)`; **not** to 1
//!   (`∫D = 4⟨σ⟩ ∈ (2, 4]`);
//! - specular phase function `f_p(ωa → ωb) = D(h) / (4 σ(ωa))`, `h` the half
//!   vector, with `σ(a) f_p(a→b) = σ(b) f_p(b→a)`;
//! - visible normals `D_ω(m) = max(0, ω·m) D(m) / σ(ω)` are sampled exactly,
//!   so reflecting `ω` about them samples `f_p` with weight 1.
//!
//! Two shapes (largest eigenvalue 1, so the optical thickness `T` of a layer
//! is "seen broadside"):
//!
//! | constructor | matrix | meaning of α |
//! |---|---|---|
//! | [`Sggx::fiber`]`(t, α)` | `α² t tᵀ + (I − t tᵀ)` | flake normals ⟂ fibre `t`; α → 0 is a smooth cylinder, α = 1 isotropic |
//! | [`Sggx::surface`]`(n, α)` | `n nᵀ + α² (I − n nᵀ)` | flake normals around `n`; exactly GGX with roughness α |
//!
//! α is clamped to `[1e-3, 1]` (below that the VNDF basis degenerates).
//!
//! References: E. Heitz, J. Dupuy, C. Crassin, C. Dachsbacher, "The SGGX
//! microflake distribution", ACM TOG 34(4) (SIGGRAPH 2015), eqs. for σ, D and
//! the visible-normal sampling of its supplemental; `docs/spongecake.md` §2.

use crate::math::Frame;
use glam::Vec3;
use std::f32::consts::{FRAC_1_PI, PI};

/// Smallest SGGX roughness accepted (spec §2.2, pitfall 7).
pub const MIN_ALPHA: f32 = 1e-3;

/// A symmetric 3×3 matrix stored as `[xx, yy, zz, xy, xz, yz]`.
type Sym = [f32; 6];

#[inline]
fn quad(s: &Sym, a: Vec3, b: Vec3) -> f32 {
    s[0] * a.x * b.x
        + s[1] * a.y * b.y
        + s[2] * a.z * b.z
        + s[3] * (a.x * b.y + a.y * b.x)
        + s[4] * (a.x * b.z + a.z * b.x)
        + s[5] * (a.y * b.z + a.z * b.y)
}

/// `c0 I + c1 v vᵀ`.
#[inline]
fn rank_one(c0: f32, c1: f32, v: Vec3) -> Sym {
    [
        c0 + c1 * v.x * v.x,
        c0 + c1 * v.y * v.y,
        c0 + c1 * v.z * v.z,
        c1 * v.x * v.y,
        c1 * v.x * v.z,
        c1 * v.y * v.z,
    ]
}

/// An SGGX microflake distribution in the local frame (a plain value: 13 floats).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sggx {
    /// `S`.
    s: Sym,
    /// `S⁻¹`.
    inv: Sym,
    /// `1 / (π sqrt(det S))`.
    d_scale: f32,
}

impl Sggx {
    /// Fibre-like flakes around unit fibre direction `t` with roughness `alpha`.
    pub fn fiber(t: Vec3, alpha: f32) -> Self {
        let a = alpha.clamp(MIN_ALPHA, 1.0);
        let a2 = a * a;
        Self {
            s: rank_one(1.0, a2 - 1.0, t),
            inv: rank_one(1.0, 1.0 / a2 - 1.0, t),
            d_scale: FRAC_1_PI / a,
        }
    }

    /// Surface-like flakes with mean normal `n` (unit) and roughness `alpha`.
    pub fn surface(n: Vec3, alpha: f32) -> Self {
        let a = alpha.clamp(MIN_ALPHA, 1.0);
        let a2 = a * a;
        Self {
            s: rank_one(a2, 1.0 - a2, n),
            inv: rank_one(1.0 / a2, 1.0 - 1.0 / a2, n),
            d_scale: FRAC_1_PI / a2,
        }
    }

    /// General SGGX from an orthonormal basis and positive eigenvalues
    /// (`S = Σ s_i b_i b_iᵀ`). Eigenvalues are clamped to `≥ 1e-6`.
    pub fn from_basis(b: [Vec3; 3], eig: [f32; 3]) -> Self {
        let mut s = [0.0; 6];
        let mut inv = [0.0; 6];
        let mut det = 1.0;
        for (v, &e) in b.iter().zip(&eig) {
            let e = e.max(1e-6);
            det *= e;
            let r = rank_one(0.0, e, *v);
            let ri = rank_one(0.0, 1.0 / e, *v);
            for k in 0..6 {
                s[k] += r[k];
                inv[k] += ri[k];
            }
        }
        Self {
            s,
            inv,
            d_scale: FRAC_1_PI / det.sqrt(),
        }
    }

    /// Projected area `σ(ω) = sqrt(ωᵀ S ω)`.
    #[inline]
    pub fn sigma(&self, w: Vec3) -> f32 {
        quad(&self.s, w, w).max(0.0).sqrt()
    }

    /// Flake normal distribution `D(m)` (unit `m`; not normalised to 1).
    #[inline]
    pub fn d(&self, m: Vec3) -> f32 {
        let q = quad(&self.inv, m, m);
        self.d_scale / (q * q)
    }

    /// Specular phase function `f_p(wa → wb) = D(h) / (4 σ(wa))`; both point
    /// away from the scattering point, `wa` toward where the light came from.
    /// Zero for `wb = −wa` (measure zero).
    #[inline]
    pub fn phase(&self, wa: Vec3, wb: Vec3) -> f32 {
        let h = wa + wb;
        let l2 = h.length_squared();
        if l2 < 1e-12 {
            return 0.0;
        }
        let s = self.sigma(wa);
        if s <= 0.0 {
            return 0.0;
        }
        self.d(h / l2.sqrt()) / (4.0 * s)
    }

    /// Samples a visible normal `m ~ max(0, ω·m) D(m) / σ(ω)` (Heitz et al. 2015).
    pub fn sample_vndf(&self, w: Vec3, u: glam::Vec2) -> Vec3 {
        const TINY: f32 = 1e-20;
        // Basis (k, j, i) with i = ω and S projected into it
        let f = Frame::from_normal(w);
        let (wk, wj, wi) = (f.s, f.t, f.n);
        let s = &self.s;
        let skk = quad(s, wk, wk);
        let sjj = quad(s, wj, wj);
        let sii = quad(s, wi, wi);
        let skj = quad(s, wk, wj);
        let ski = quad(s, wk, wi);
        let sji = quad(s, wj, wi);
        let det3 = (skk * sjj * sii - skj * skj * sii - ski * ski * sjj - sji * sji * skk
            + 2.0 * skj * ski * sji)
            .abs();
        let q = (sjj * sii - sji * sji).max(TINY).sqrt();
        let r = 1.0 / sii.max(TINY).sqrt();
        let mk = Vec3::new(det3.sqrt() / q, 0.0, 0.0);
        let mj = Vec3::new(-r * (ski * sji - skj * sii) / q, r * q, 0.0);
        let mi = Vec3::new(r * ski, r * sji, r * sii);
        // Cosine-distributed point around +i
        let rho = u.x.sqrt();
        let phi = 2.0 * PI * u.y;
        let (sp, cp) = phi.sin_cos();
        let (a, b) = (rho * cp, rho * sp);
        let c = (1.0 - a * a - b * b).max(0.0).sqrt();
        let m = (a * mk + b * mj + c * mi).normalize_or_zero();
        (m.x * wk + m.y * wj + m.z * wi).normalize_or(wi)
    }

    /// Samples `wb ~ f_p(w → ·)` by reflecting `w` about a visible normal
    /// (the weight of this sample is exactly 1).
    #[inline]
    pub fn sample_phase(&self, w: Vec3, u: glam::Vec2) -> Vec3 {
        let m = self.sample_vndf(w, u);
        (2.0 * w.dot(m) * m - w).normalize_or(m)
    }
}

/// Fibre-like `D` as a function of `c = m·t` and α: `1 / (π α (1 + (α⁻² − 1) c²)²)`.
#[inline]
pub fn fiber_d(c: f32, alpha: f32) -> f32 {
    let a = alpha.clamp(MIN_ALPHA, 1.0);
    let k = 1.0 + (1.0 / (a * a) - 1.0) * c * c;
    FRAC_1_PI / (a * k * k)
}

/// Surface-like `D` (the GGX NDF) as a function of `c = m·n` and α.
#[inline]
pub fn surface_d(c: f32, alpha: f32) -> f32 {
    let a = alpha.clamp(MIN_ALPHA, 1.0);
    let a2 = a * a;
    let k = c * c + (1.0 - c * c) / a2;
    FRAC_1_PI / (a2 * k * k)
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::*;
    use crate::bsdf::testing::chi2::Chi2Test;
    use crate::bsdf::{Bsdf, BsdfFlags, BsdfSample};
    use crate::math::{Pcg32, Rgb};
    use glam::Vec2;

    fn dir(c: f64, phi: f64) -> Vec3 {
        let s = (1.0 - c * c).max(0.0).sqrt();
        Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, c as f32)
    }

    /// Midpoint quadrature over the sphere in (cos θ, φ), f64 accumulation.
    fn sphere_integral(nc: usize, np: usize, f: impl Fn(Vec3) -> f64) -> f64 {
        let mut sum = 0.0;
        for i in 0..nc {
            let c = -1.0 + 2.0 * (i as f64 + 0.5) / nc as f64;
            for j in 0..np {
                let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / np as f64;
                sum += f(dir(c, phi));
            }
        }
        sum * 4.0 * std::f64::consts::PI / (nc * np) as f64
    }

    fn random_dir(rng: &mut Pcg32) -> Vec3 {
        crate::math::warp::square_to_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32()))
    }

    fn shapes() -> Vec<Sggx> {
        let mut rng = Pcg32::new(7, 1);
        let mut v = Vec::new();
        for alpha in [0.05, 0.3, 0.6] {
            v.push(Sggx::fiber(random_dir(&mut rng), alpha));
            v.push(Sggx::surface(random_dir(&mut rng), alpha));
        }
        v
    }

    /// Spec §10.1: `∫ D(m) max(0, ω·m) dm = σ(ω)`.
    #[test]
    fn projected_area_identity() {
        let mut rng = Pcg32::new(3, 2);
        for (i, g) in shapes().into_iter().enumerate() {
            let w = random_dir(&mut rng);
            // α = 0.05 is sharp: a finer grid
            let n = if i < 2 { 3000 } else { 1000 };
            let q = sphere_integral(n, 2 * n, |m| g.d(m) as f64 * (w.dot(m) as f64).max(0.0));
            let s = g.sigma(w) as f64;
            assert!((q - s).abs() < 1e-4 * s, "shape {i}: {q} vs {s}");
        }
    }

    /// Spec §10.2: surface-like D is GGX; §10.7 D values of L1; ∫D = 4⟨σ⟩ examples.
    #[test]
    fn ggx_identity_and_d_values() {
        let n = Vec3::new(0.2, -0.3, 0.9).normalize();
        let mut rng = Pcg32::new(5, 5);
        for alpha in [0.05f32, 0.3, 0.7] {
            let g = Sggx::surface(n, alpha);
            for _ in 0..100 {
                let m = random_dir(&mut rng);
                let c = m.dot(n);
                let a2 = alpha * alpha;
                let ggx = a2 / (PI * (c * c * (a2 - 1.0) + 1.0).powi(2));
                assert!((g.d(m) - ggx).abs() <= 1e-5 * ggx, "{} vs {}", g.d(m), ggx);
                assert!((surface_d(c, alpha) - ggx).abs() <= 1e-5 * ggx);
            }
        }
        let l1 = Sggx::fiber(Vec3::X, 0.3);
        assert!((l1.d(Vec3::Y) - 1.06103295).abs() < 1e-5 * 1.06103295);
        assert!((l1.d(Vec3::X) - 0.00859437).abs() < 1e-5 * 0.00859437);
        assert!((fiber_d(0.0, 0.3) - 1.06103295).abs() < 1e-5);
        let total = sphere_integral(1000, 2000, |m| l1.d(m) as f64);
        assert!((total - 3.2545).abs() < 1e-3, "∫D fibre 0.3 = {total}");
        let s = Sggx::surface(Vec3::Z, 0.3);
        let total = sphere_integral(1000, 2000, |m| s.d(m) as f64);
        assert!((total - 2.3536).abs() < 1e-3, "∫D surface 0.3 = {total}");
        let d: f64 = sphere_integral(600, 1200, |m| Sggx::fiber(Vec3::Z, 1.0).d(m) as f64);
        assert!((d - 4.0).abs() < 1e-4);
    }

    /// Spec §10.3 (∫ f_p = 1) and §10.5 (σ f_p reciprocity).
    #[test]
    fn phase_normalised_and_reciprocal() {
        let mut rng = Pcg32::new(11, 3);
        for (i, g) in shapes().into_iter().enumerate().skip(2) {
            let wa = random_dir(&mut rng);
            let q = sphere_integral(600, 1200, |wb| g.phase(wa, wb) as f64);
            assert!((q - 1.0).abs() < 2e-3, "shape {i}: ∫f_p = {q}");
        }
        for g in shapes() {
            for _ in 0..200 {
                let (a, b) = (random_dir(&mut rng), random_dir(&mut rng));
                let l = g.sigma(a) * g.phase(a, b);
                let r = g.sigma(b) * g.phase(b, a);
                assert!((l - r).abs() <= 1e-5 * l.max(r), "{l} vs {r}");
            }
        }
    }

    /// Spec §10.3 fine check at 600×1200 on a moderately rough flake.
    #[test]
    fn phase_normalisation_fine() {
        let g = Sggx::fiber(Vec3::new(1.0, 0.0, 0.2).normalize(), 0.5);
        let wa = Vec3::new(0.3, 0.0, 0.9).normalize();
        let q = sphere_integral(600, 1200, |wb| g.phase(wa, wb) as f64);
        assert!((q - 1.0).abs() < 1e-4, "{q}");
    }

    /// Spec §10.4: moments of sampled visible normals against quadrature of `D_ω`.
    #[test]
    fn vndf_moments() {
        let mut rng = Pcg32::new(13, 4);
        for g in shapes().into_iter().skip(2) {
            let w = random_dir(&mut rng);
            let s = g.sigma(w) as f64;
            let dw = |m: Vec3| (w.dot(m) as f64).max(0.0) * g.d(m) as f64 / s;
            let n = 400_000;
            let mut mc = [0.0f64; 6];
            let mut mc2 = [0.0f64; 6];
            for _ in 0..n {
                let m = g.sample_vndf(w, Vec2::new(rng.next_f32(), rng.next_f32()));
                assert!((m.length() - 1.0).abs() < 1e-4 && m.dot(w) >= -1e-5);
                let v = [m.x, m.y, m.z, m.x * m.x, m.y * m.z, m.x * m.z];
                for k in 0..6 {
                    mc[k] += v[k] as f64;
                    mc2[k] += (v[k] as f64).powi(2);
                }
            }
            let quads = [
                sphere_integral(800, 1600, |m| m.x as f64 * dw(m)),
                sphere_integral(800, 1600, |m| m.y as f64 * dw(m)),
                sphere_integral(800, 1600, |m| m.z as f64 * dw(m)),
                sphere_integral(800, 1600, |m| (m.x * m.x) as f64 * dw(m)),
                sphere_integral(800, 1600, |m| (m.y * m.z) as f64 * dw(m)),
                sphere_integral(800, 1600, |m| (m.x * m.z) as f64 * dw(m)),
            ];
            for k in 0..6 {
                let mean = mc[k] / n as f64;
                let se = ((mc2[k] / n as f64 - mean * mean) / n as f64).sqrt();
                assert!(
                    (mean - quads[k]).abs() < 4.0 * se + 2e-4,
                    "moment {k}: {mean} ± {se} vs {}",
                    quads[k]
                );
            }
        }
    }

    /// The phase function as a BSDF: samples with `sampler`, claims the pdf of `claimed`.
    struct PhaseAsBsdf {
        sampler: Sggx,
        claimed: Sggx,
    }

    impl Bsdf for PhaseAsBsdf {
        fn flags(&self) -> BsdfFlags {
            BsdfFlags::GLOSSY_REFLECTION.union(BsdfFlags::GLOSSY_TRANSMISSION)
        }
        fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
            Rgb::splat(self.claimed.phase(wo, wi))
        }
        fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
            self.claimed.phase(wo, wi)
        }
        fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
            let wi = self.sampler.sample_phase(wo, u);
            Some(BsdfSample {
                wi,
                weight: Rgb::ONE,
                pdf: self.claimed.phase(wo, wi),
                lobe: BsdfFlags::GLOSSY_REFLECTION,
                eta: 1.0,
            })
        }
    }

    /// Spec §10.4: chi-square of phase sampling over the whole sphere, and its
    /// test of the test (α perturbed by 10 % in the pdf must be rejected).
    #[test]
    fn vndf_chi2_and_rejects_perturbed_alpha() {
        let wo = Vec3::new(0.3, 0.0, 0.9).normalize();
        let cases = [
            Sggx::fiber(Vec3::new(1.0, 0.0, 0.2).normalize(), 0.3),
            Sggx::surface(Vec3::new(0.1, 0.2, 1.0).normalize(), 0.3),
            Sggx::fiber(Vec3::new(0.0, 1.0, 0.2).normalize(), 0.6),
        ];
        let tests = cases.len();
        for (i, g) in cases.iter().enumerate() {
            let b = PhaseAsBsdf {
                sampler: *g,
                claimed: *g,
            };
            let r = Chi2Test::new(300_000, 100 + i as u64).run(&b, wo);
            assert!(r.passes(0.01, tests), "case {i}: {r:?}");
        }
        let wrong = PhaseAsBsdf {
            sampler: Sggx::fiber(Vec3::new(1.0, 0.0, 0.2).normalize(), 0.3),
            claimed: Sggx::fiber(Vec3::new(1.0, 0.0, 0.2).normalize(), 0.33),
        };
        let r = Chi2Test::new(300_000, 9).run(&wrong, wo);
        assert!(!r.passes(0.01, 1), "perturbed α accepted: {r:?}");
    }
}
