//! The underside against an explicit 3-D construction (issue 13).
//!
//! A plied, twisted yarn is built as curves in space, not from the model's
//! formulas: ply `k`'s centreline `C_k(x) = (x, −r sin φ_k(x), r cos φ_k(x))`
//! with `φ_k(x) = φ + 2πk/N + α_p x` (the ply layout the model documents), a
//! round ply of radius `r_ply` about it, and on it a fibre that winds about
//! the centreline, `F(x) = C_k(x) + r_ply (sin θ(x) ê_y + cos θ(x) ê_z)`, ê
//! the cross-section axes orthogonalised against `C_k'`, `θ(x) = θ₀ + κ x`
//! with `κ = tan ψ / r_ply` (ψ > 0 leans the fibre toward `n × C'`, the
//! documented sign of the twist). A vertical ray from below at across
//! position `b` meets the lowest lower surface of the plies that cover `b`
//! (`z = c_z − √(r_ply² − (b − c_y)²)`); the fibre there has the direction
//! `F'` (central differences) and the outward normal `sin θ ê_y + cos θ ê_z`.
//! The model's underside must show that ply, a fibre along the same line
//! (`1 − |cos| < 0.03`; the model's linear `v = (π/2)(b − c)/r_ply` against
//! the round ply's `arcsin` accounts for up to ~0.01) and a normal leaning
//! the same way across the yarn. The upper surface fails the same check,
//! which shows the check can fail.

use super::cylinder;
use super::helix::Helix;
use super::twist::Twist;
use super::{System, WovenModel, YarnParams};
use crate::Draft;
use glam::{DVec3, Vec3};
use std::f64::consts::TAU;

/// The explicit yarn at the float centre (spine along +x, straight there).
struct Explicit {
    plies: usize,
    r: f64,
    r_ply: f64,
    alpha: f64,
    psi: f64,
}

/// What a ray from below at `b` meets: ply, fibre direction, outward normal,
/// and the margin (height) to the next-lowest covering ply.
struct Seen {
    ply: usize,
    fibre: DVec3,
    normal: DVec3,
    margin: f64,
}

impl Explicit {
    fn centre(&self, k: usize, phase: f64, x: f64) -> DVec3 {
        let p = phase + TAU * k as f64 / self.plies as f64 + self.alpha * x;
        DVec3::new(x, -self.r * p.sin(), self.r * p.cos())
    }

    fn axes(&self, k: usize, phase: f64, x: f64) -> (DVec3, DVec3) {
        let h = 1e-5;
        let d = (self.centre(k, phase, x + h) - self.centre(k, phase, x - h)).normalize();
        let ey = (DVec3::Y - d * d.y).normalize();
        let ez = d.cross(ey);
        (ey, ez)
    }

    fn fibre_point(&self, k: usize, phase: f64, theta0: f64, x: f64) -> DVec3 {
        let kappa = self.psi.tan() / self.r_ply;
        let th = theta0 + kappa * x;
        let (ey, ez) = self.axes(k, phase, x);
        self.centre(k, phase, x) + (ey * th.sin() + ez * th.cos()) * self.r_ply
    }

    fn seen_from_below(&self, b: f64, phase: f64) -> Option<Seen> {
        let mut hits: Vec<(f64, usize, f64)> = (0..self.plies)
            .filter_map(|k| {
                let c = self.centre(k, phase, 0.0);
                let d = b - c.y;
                (d.abs() <= self.r_ply).then(|| {
                    let s = (d / self.r_ply).clamp(-1.0, 1.0);
                    (c.z - self.r_ply * (1.0 - s * s).sqrt(), k, s)
                })
            })
            .collect();
        hits.sort_by(|a, b| a.0.total_cmp(&b.0));
        let &(z, k, s) = hits.first()?;
        let margin = hits.get(1).map_or(f64::INFINITY, |h| h.0 - z);
        let theta0 = std::f64::consts::PI - s.asin(); // cos θ₀ < 0: the lower half
        let h = 1e-5;
        let fibre = (self.fibre_point(k, phase, theta0, h)
            - self.fibre_point(k, phase, theta0, -h))
        .normalize();
        let (ey, ez) = self.axes(k, phase, 0.0);
        Some(Seen {
            ply: k,
            fibre,
            normal: ey * theta0.sin() + ez * theta0.cos(),
            margin,
        })
    }
}

fn misalign(a: Vec3, b: DVec3) -> f64 {
    1.0 - a.as_dvec3().normalize().dot(b).abs()
}

/// Three touching plies (helix 25°, ψ = ∓30°): the model's underside is the
/// explicit yarn's lowest ply with its fibre; the upper surface is not.
#[test]
fn helix_underside_is_the_explicit_yarns_lowest_ply() {
    let (w, n) = (0.9f64, 3usize);
    let s = (std::f64::consts::PI / n as f64).sin();
    let r_ply = 0.5 * w * s / (1.0 + s);
    let r = 0.5 * w - r_ply;
    let alpha = 25f64.to_radians().tan() / r;
    for psi in [-30f64.to_radians(), 30f64.to_radians()] {
        let ex = Explicit {
            plies: n,
            r,
            r_ply,
            alpha,
            psi,
        };
        let hx = Helix::new(n as u32, r as f32, r_ply as f32, alpha as f32, false);
        let tw = Twist::new(psi as f32);
        let (mut checked, mut upper_fails) = (0, 0);
        for j in 0..24 {
            let phase = j as f64 * TAU / 24.0 + 0.1;
            for i in 0..41 {
                let b = (-0.5 + i as f64 / 40.0) * 0.96 * w;
                let Some(seen) = ex.seen_from_below(b, phase) else {
                    continue;
                };
                // clear of ply crossovers and of the ply edges, where the
                // model's linear v and the round ply disagree on the order
                let d = (b - ex.centre(seen.ply, phase, 0.0).y) / r_ply;
                if seen.margin < 0.1 * r_ply || d.abs() > 0.8 {
                    continue;
                }
                let (p, k) = hx
                    .eval_under(0.0, b as f32, phase as f32, 1.0, tw)
                    .expect("a covered point");
                assert_eq!(k as usize, seen.ply, "ψ {psi}, phase {phase}, b {b}");
                let m = misalign(p.tangent, seen.fibre);
                assert!(m < 0.03, "ψ {psi}, phase {phase}, b {b}: 1 − |cos| = {m}");
                assert!(p.normal.z < 0.0);
                if seen.normal.y.abs() > 0.2 {
                    assert_eq!(p.normal.y > 0.0, seen.normal.y > 0.0, "b {b}");
                }
                checked += 1;
                let top = hx.eval(0.0, b as f32, phase as f32, 1.0, tw);
                if top.is_none_or(|(t, kt)| kt != k || misalign(t.tangent, seen.fibre) > 0.03) {
                    upper_fails += 1;
                }
            }
        }
        assert!(checked > 300, "{checked}");
        assert!(
            upper_fails * 2 > checked,
            "the upper surface passed {upper_fails}/{checked}"
        );
    }
}

/// One ply (the cylinder) with twist: the same against the explicit tube.
#[test]
fn cylinder_underside_is_the_explicit_tubes_lower_surface() {
    let r_y = 0.45f64;
    let ex = Explicit {
        plies: 1,
        r: 0.0,
        r_ply: r_y,
        alpha: 0.0,
        psi: -30f64.to_radians(),
    };
    let tw = Twist::new(ex.psi as f32);
    let mut upper_fails = 0;
    for i in 0..31 {
        let b = (-0.5 + i as f64 / 30.0) * 1.6 * r_y;
        let seen = ex.seen_from_below(b, 0.0).unwrap();
        let v = std::f32::consts::FRAC_PI_2 * (b / r_y) as f32;
        let p = cylinder::eval_under(0.0, v, 1.0, r_y as f32, tw);
        let m = misalign(p.tangent, seen.fibre);
        assert!(m < 0.03, "b {b}: 1 − |cos| = {m}");
        if b.abs() > 0.1 {
            assert_eq!(p.normal.y > 0.0, seen.normal.y > 0.0);
        }
        let top = cylinder::eval(0.0, v, 1.0, r_y as f32, tw);
        upper_fails += (misalign(top.tangent, seen.fibre) > 0.03) as usize;
    }
    assert!(upper_fails > 20, "{upper_fails}");
}

/// In the model: the back layer of a plain weave at a back weft's float
/// centre is the explicit tube's underside (its normal reported toward +z,
/// the outward one negated), for both twist directions.
#[test]
fn model_back_layer_is_the_underside() {
    for psi in [-30f32, 30.0] {
        let mut yp = YarnParams::symmetric(super::SystemParams {
            width: 0.9,
            psi: psi.to_radians(),
            ..super::SystemParams::default()
        });
        yp.repeats_u = 1;
        yp.repeats_v = 1;
        let m = WovenModel::new(&Draft::parse_spec("plain").unwrap(), &yp).unwrap();
        let ex = Explicit {
            plies: 1,
            r: 0.0,
            r_ply: 0.45,
            alpha: 0.0,
            psi: f64::from(psi.to_radians()),
        };
        let mut checked = 0;
        for cell in 0..4 {
            let (ci, cj) = (cell % 2, cell / 2);
            for i in 0..21 {
                let fy = 0.5 + (-0.5 + i as f64 / 20.0) * 0.8;
                let s = m.query_xy(ci as f64 + 0.5, cj as f64 + fy);
                let Some(back) = s.back.filter(|l| l.yarn.system == System::Weft) else {
                    continue;
                };
                let seen = ex.seen_from_below(fy - 0.5, 0.0).unwrap();
                let mis = misalign(back.tangent, seen.fibre);
                assert!(
                    mis < 0.03,
                    "ψ {psi}, across {}: 1 − |cos| = {mis}",
                    fy - 0.5
                );
                if (fy - 0.5).abs() > 0.1 {
                    assert_eq!(-back.normal.y > 0.0, seen.normal.y > 0.0);
                }
                let above = m.query_above(glam::Vec2::new(
                    (ci as f32 + 0.5) / 2.0,
                    (cj as f32 + fy as f32) / 2.0,
                ));
                let top = above.back.unwrap();
                if (fy - 0.5).abs() > 0.15 {
                    assert!(
                        misalign(top.tangent, seen.fibre) > 0.03,
                        "the upper surface passes"
                    );
                }
                checked += 1;
            }
        }
        assert!(checked >= 40, "{checked}");
    }
}
