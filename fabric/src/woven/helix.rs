//! The multi-ply curved-helix yarn of FabricGen (Tang et al., "FabricGen:
//! Microstructure-Aware Woven Fabric Generation", CVPR 2026, section 4.1,
//! eqs. 1-5; `docs/woven-model.md` section 4).
//!
//! The spine is a circular arc of radius R; N plies of radius `r_ply` wind
//! about it at distance `r` with rotation speed `α_p` (rad per unit arc
//! length). In the yarn-local frame `(â, b̂, N)`:
//! - `n(u, v) = (sin u cos v, sin v, cos u cos v)` (eq. 1);
//! - `o_ply(u) = normalize(cos u, −r α_p cos φ, −sin u − r α_p sin φ)` (eq. 2);
//! - `t = rotate(o_ply, n, ψ)`, Rodrigues (eq. 3);
//! - `h = r cos φ + cos u (R + r_ply cos v)` (eq. 4), `φ(u) = φ(0) + u R α_p` (eq. 5).
//!
//! Glue \[I\] (spec section 4.2): ply k has phase `φ_k = φ + 2πk/N` and lateral
//! centre `c_k = −r sin φ_k`; it covers the point if `|b − c_k| ≤ r_ply`, with
//! `v_k = (π/2)(b − c_k)/r_ply`; the visible ply is the covering one of largest
//! `h_k`. No covering ply means the point lies between plies (not covered).
//! For N = 1, `r = 0` and `r α_p = 0`, so the model reduces to the curved
//! cylinder exactly.
//!
//! The **underside** ([`Helix::eval_under`], what is seen from below): ply k's
//! lower surface at `b` lies at `h⁻_k = r cos φ_k + cos u (R − r_ply cos v_k)`;
//! the visible ply is the covering one of *lowest* `h⁻_k`, its outward normal
//! `n⁻ = (−sin u cos v, sin v, −cos u cos v)` and its fibre `rotate(o_ply, n⁻, ψ)`. The printed normal ignores the helix tilt (`n·ô` up to 0.58
//! for a 30° helix); [`Helix::orthogonalize`] optionally projects it out
//! (`n' = normalize(n − (n·ô)ô)`), default off as in the paper.

use super::cylinder::YarnPoint;
use super::fastmath::{cos_small, sin_cos_any, sin_cos_small, sin_small};
use super::twist::{twist, Twist};
use glam::{BVec4A, Vec3, Vec4};

/// Ply layout of one yarn system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Helix {
    /// Ply count N.
    pub plies: u32,
    /// Distance r from ply centre to yarn axis.
    pub offset: f32,
    /// Ply radius r_ply.
    pub ply_radius: f32,
    /// `r·α_p` (the tangent of the ply helix angle); 0 for N = 1.
    pub r_alpha: f32,
    /// `cos(2πk/N)` for plies `k = 0..8` in two groups of four lanes.
    rot_cos: [Vec4; 2],
    /// `sin(2πk/N)`, likewise.
    rot_sin: [Vec4; 2],
    /// Lanes that hold a ply (`k < N`).
    live: [BVec4A; 2],
    /// Project the helix tilt out of the normal.
    pub orthogonalize: bool,
}

impl Helix {
    /// `plies` plies at distance `offset` from the axis, radius `ply_radius`,
    /// helix rotation speed `α_p` = `helix_speed` (rad per unit arc length).
    /// `plies` is taken into `1..=8`, the range
    /// [`SystemParams::validate`](super::SystemParams) accepts (two groups of
    /// four SIMD lanes).
    pub fn new(
        plies: u32,
        offset: f32,
        ply_radius: f32,
        helix_speed: f32,
        orthogonalize: bool,
    ) -> Self {
        let n = plies.clamp(1, 8);
        let a = std::f32::consts::TAU / n as f32;
        let lane = |g: usize, f: fn(f32) -> f32| {
            Vec4::from_array(std::array::from_fn(|l| f(a * (4 * g + l) as f32)))
        };
        let live = |g: usize| {
            let k = |l: usize| ((4 * g + l) as u32) < n;
            BVec4A::new(k(0), k(1), k(2), k(3))
        };
        Self {
            plies: n,
            offset,
            ply_radius,
            r_alpha: if n == 1 { 0.0 } else { offset * helix_speed },
            rot_cos: [lane(0, f32::cos), lane(1, f32::cos)],
            rot_sin: [lane(0, f32::sin), lane(1, f32::sin)],
            live: [live(0), live(1)],
            orthogonalize,
        }
    }

    /// Four plies of one lane group at `b`: their heights `h_k` (`−∞` where
    /// ply k does not cover `b` or does not exist), `sin φ_k`, `cos φ_k`,
    /// `sin v_k` and `cos v_k` (clamped ≥ 0).
    /// With `UNDER`, `h` holds `−h⁻_k` (the lower surfaces, negated so that
    /// the lowest ply is the largest lane).
    #[inline(always)]
    fn group<const UNDER: bool>(
        &self,
        g: usize,
        b: f32,
        (sp, cp): (f32, f32),
        cu: f32,
        r_spine: f32,
    ) -> Lanes {
        // φ_k = φ + 2πk/N by the angle-addition formulas
        let (rc, rs) = (self.rot_cos[g], self.rot_sin[g]);
        let sk = rc * sp + rs * cp;
        let ck = rc * cp - rs * sp;
        let d = Vec4::splat(b) + sk * self.offset; // b − c_k, c_k = −r sin φ_k
        let v = d * (std::f32::consts::FRAC_PI_2 / self.ply_radius);
        let cv = cos_small(v).max(Vec4::ZERO);
        // h = r cos φ_k + cos u (R + r_ply cos v_k), the v-free part first
        let base = ck * self.offset + Vec4::splat(cu * r_spine);
        let h = if UNDER {
            -(base - cv * (cu * self.ply_radius))
        } else {
            base + cv * (cu * self.ply_radius)
        };
        let covers = d.abs().cmple(Vec4::splat(self.ply_radius)) & self.live[g];
        Lanes {
            h: Vec4::select(covers, h, Vec4::NEG_INFINITY),
            sin_phi: sk,
            cos_phi: ck,
            sin_v: sin_small(v),
            cos_v: cv,
        }
    }

    /// The visible ply at `(u, b)`: `u` the arc angle, `b` the across
    /// position (cells, 0 on the axis), `phase` = φ of ply 0. Returns the point
    /// and the ply index, or `None` between plies. Plies are evaluated four at
    /// a time in SIMD lanes; the highest covering ply wins, the lowest index
    /// on a tie.
    #[inline(always)]
    pub fn eval(
        &self,
        u: f32,
        b: f32,
        phase: f32,
        r_spine: f32,
        tw: Twist,
    ) -> Option<(YarnPoint, u32)> {
        self.eval_side::<false>(u, b, phase, r_spine, tw)
    }

    /// The underside seen from below at `(u, b)` (module docs): the covering
    /// ply of lowest lower surface, its outward normal (`n_z ≤ 0`), fibre
    /// direction and lower-surface height; `None` between plies.
    #[inline(always)]
    pub fn eval_under(
        &self,
        u: f32,
        b: f32,
        phase: f32,
        r_spine: f32,
        tw: Twist,
    ) -> Option<(YarnPoint, u32)> {
        self.eval_side::<true>(u, b, phase, r_spine, tw)
    }

    #[inline(always)]
    fn eval_side<const UNDER: bool>(
        &self,
        u: f32,
        b: f32,
        phase: f32,
        r_spine: f32,
        tw: Twist,
    ) -> Option<(YarnPoint, u32)> {
        let (su, cu) = sin_cos_small(u);
        let (sp, cp) = sin_cos_any(phase);
        let mut lanes = self.group::<UNDER>(0, b, (sp, cp), cu, r_spine);
        let (mut h, mut k) = lane_max(lanes.h);
        if self.plies > 4 {
            let hi = self.group::<UNDER>(1, b, (sp, cp), cu, r_spine);
            let (h1, k1) = lane_max(hi.h);
            if h1 > h {
                (h, k, lanes) = (h1, k1 + 4, hi);
            }
        }
        if h == f32::NEG_INFINITY {
            return None;
        }
        let lane = (k & 3) as usize;
        let pick = |x: Vec4| x.to_array()[lane];
        let (sphi, cphi) = (pick(lanes.sin_phi), pick(lanes.cos_phi));
        let (sv, cv) = (pick(lanes.sin_v), pick(lanes.cos_v));
        let mut normal = if UNDER {
            Vec3::new(-su * cv, sv, -cu * cv)
        } else {
            Vec3::new(su * cv, sv, cu * cv)
        };
        let o = Vec3::new(cu, -self.r_alpha * cphi, -su - self.r_alpha * sphi).normalize();
        if self.orthogonalize {
            normal = (normal - o * normal.dot(o)).normalize_or(normal);
        }
        Some((
            YarnPoint {
                normal,
                tangent: twist(o, normal, tw),
                height: if UNDER { -h } else { h },
                cos_u: cu,
            },
            k,
        ))
    }
}

/// One group of four plies, lane k = ply `4g + k`.
#[derive(Clone, Copy)]
struct Lanes {
    h: Vec4,
    sin_phi: Vec4,
    cos_phi: Vec4,
    sin_v: Vec4,
    cos_v: Vec4,
}

/// The largest lane and its index (the lowest on a tie).
#[inline(always)]
fn lane_max(h: Vec4) -> (f32, u32) {
    let m = h.max_element();
    (m, h.cmpeq(Vec4::splat(m)).bitmask().trailing_zeros())
}

#[cfg(test)]
mod tests {
    use super::super::cylinder;
    use super::*;

    #[test]
    fn one_ply_without_twist_is_the_cylinder() {
        let hx = Helix::new(1, 0.0, 0.5, 3.0, false);
        for psi in [0.0f32, -0.52] {
            let tw = Twist::new(psi);
            for i in 0..30 {
                for j in 0..30 {
                    let u = -0.4 + 0.8 * i as f32 / 29.0;
                    let b = -0.499 + 0.998 * j as f32 / 29.0;
                    let v = std::f32::consts::PI * b / 1.0;
                    let c = cylinder::eval(u, v, 0.83, 0.5, tw);
                    let (h, k) = hx
                        .eval(u, b, 1.3, 0.83, tw)
                        .expect("one ply covers |b| < W/2");
                    assert_eq!(k, 0);
                    assert!((c.normal - h.normal).length() < 1e-6);
                    assert!((c.tangent - h.tangent).length() < 1e-6);
                    assert!((c.height - h.height).abs() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn plies_stay_within_the_yarn_and_vectors_are_unit() {
        let (w, n) = (0.9f32, 3u32);
        let s = (std::f32::consts::PI / n as f32).sin();
        let rp = 0.5 * w * s / (1.0 + s);
        let hx = Helix::new(n, 0.5 * w - rp, rp, 0.45f32.tan() / (0.5 * w - rp), true);
        let mut covered = 0;
        for i in 0..200 {
            let b = -0.6 + 1.2 * i as f32 / 199.0;
            for j in 0..50 {
                let phase = j as f32 * 0.37;
                if let Some((p, k)) = hx.eval(0.1, b, phase, 1.0, Twist::new(0.3)) {
                    covered += 1;
                    assert!(b.abs() < 0.5 * w + 1e-6, "ply {k} outside W at b = {b}");
                    assert!((p.normal.length() - 1.0).abs() < 1e-5);
                    assert!((p.tangent.length() - 1.0).abs() < 1e-5);
                    // orthogonalised: n ⟂ ply direction, and twist keeps t ⟂ n
                    assert!(p.normal.dot(p.tangent).abs() < 1e-5);
                }
            }
        }
        assert!(covered > 5000, "covered {covered}");
    }

    #[test]
    fn printed_normal_is_not_orthogonal_to_the_ply() {
        // spec section 4.1: n·ô reaches ~0.58 for a 30° helix when not orthogonalised
        let r = 0.2;
        let hx = Helix::new(2, r, 0.25, 30f32.to_radians().tan() / r, false);
        let mut worst = 0.0f32;
        for i in 0..400 {
            let b = -0.45 + 0.9 * i as f32 / 399.0;
            for j in 0..40 {
                if let Some((p, _)) = hx.eval(0.0, b, j as f32 * 0.157, 1.0, Twist::new(0.0)) {
                    worst = worst.max(p.normal.dot(p.tangent).abs());
                }
            }
        }
        assert!(worst > 0.4 && worst < 0.6, "max |n·t| = {worst}");
    }
}
