//! The multi-ply curved-helix yarn of FabricGen (Tang et al., "FabricGen:
//! Microstructure-Aware Woven Fabric Generation", CVPR 2026, section 4.1,
//! eqs. 1-5; `spec/woven-model.md` section 4).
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
//! cylinder exactly. The printed normal ignores the helix tilt (`n·ô` up to 0.58
//! for a 30° helix); [`Helix::orthogonalize`] optionally projects it out
//! (`n' = normalize(n − (n·ô)ô)`), default off as in the paper.

use super::cylinder::YarnPoint;
use super::fastmath::{cos_small, sin_cos_any, sin_cos_small};
use super::twist::{twist, Twist};
use glam::Vec3;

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
    /// `(cos, sin)` of the ply spacing `2π/N`.
    step: (f32, f32),
    /// Project the helix tilt out of the normal.
    pub orthogonalize: bool,
}

impl Helix {
    /// A layout of `plies` plies, offset `r`, radius `r_ply`, speed `α_p`.
    pub fn new(
        plies: u32,
        offset: f32,
        ply_radius: f32,
        helix_speed: f32,
        orthogonalize: bool,
    ) -> Self {
        let a = std::f32::consts::TAU / plies.max(1) as f32;
        Self {
            plies: plies.max(1),
            offset,
            ply_radius,
            r_alpha: if plies <= 1 {
                0.0
            } else {
                offset * helix_speed
            },
            step: (a.cos(), a.sin()),
            orthogonalize,
        }
    }

    /// Evaluates the visible ply at `(u, b)` for ply-0 phase `phase`; returns
    /// the point (height as eq. 4) and the ply index, or `None` between plies.
    #[inline(always)]
    pub fn eval(
        &self,
        u: f32,
        b: f32,
        phase: f32,
        r_spine: f32,
        tw: Twist,
    ) -> Option<(YarnPoint, u32)> {
        let (su, cu) = sin_cos_small(u);
        let (mut sp, mut cp) = sin_cos_any(phase);
        let v_scale = std::f32::consts::FRAC_PI_2 / self.ply_radius;
        let (cs, ss) = self.step;
        // visible ply: the covering one of largest h (branch-free selection)
        let (mut best_h, mut k_best, mut v_best, mut s_best, mut c_best) =
            (f32::NEG_INFINITY, 0u32, 0.0f32, 0.0f32, 0.0f32);
        for k in 0..self.plies {
            let d = b + self.offset * sp; // b − c_k, c_k = −r sin φ_k
            let v = v_scale * d;
            let h = self.offset * cp + cu * (r_spine + self.ply_radius * cos_small(v).max(0.0));
            // masks instead of branches: which ply wins is random from point to point
            let take = d.abs() <= self.ply_radius && h > best_h;
            let m = 0u32.wrapping_sub(u32::from(take));
            let pick =
                |new: f32, old: f32| f32::from_bits((new.to_bits() & m) | (old.to_bits() & !m));
            (best_h, v_best, s_best, c_best) = (
                pick(h, best_h),
                pick(v, v_best),
                pick(sp, s_best),
                pick(cp, c_best),
            );
            k_best = (k & m) | (k_best & !m);
            // next ply: φ + 2π/N
            (sp, cp) = (sp * cs + cp * ss, cp * cs - sp * ss);
        }
        if best_h == f32::NEG_INFINITY {
            return None;
        }
        let (h, k, sphi, cphi) = (best_h, k_best, s_best, c_best);
        let (sv, cv) = sin_cos_small(v_best);
        let cv = cv.max(0.0);
        let mut normal = Vec3::new(su * cv, sv, cu * cv);
        let o = Vec3::new(cu, -self.r_alpha * cphi, -su - self.r_alpha * sphi).normalize();
        if self.orthogonalize {
            normal = (normal - o * normal.dot(o)).normalize_or(normal);
        }
        Some((
            YarnPoint {
                normal,
                tangent: twist(o, normal, tw),
                height: h,
                cos_u: cu,
            },
            k,
        ))
    }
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
