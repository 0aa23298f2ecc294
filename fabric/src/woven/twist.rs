//! Fibre twist: rotation of a yarn or ply direction about the surface normal
//! by the twist angle ψ (`docs/woven-model.md` sections 3 and 4.1; FabricGen
//! eq. 3, `t = rotate(o_ply, n, ψ)`).
//!
//! Rodrigues' formula: `t = o cos ψ + (n × o) sin ψ + n (n·o)(1 − cos ψ)`.
//! When `o ⟂ n` (the curved cylinder) the last term vanishes and
//! `t = T cos ψ + (n × T) sin ψ` (Irawan & Marschner 2012), which is what
//! [`twist_orthogonal`] evaluates. ψ > 0 tilts the fibres like the middle
//! stroke of an S when the yarn is held vertically; ψ < 0 gives Z.

use glam::Vec3;

/// Precomputed `(cos ψ, sin ψ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist {
    /// cos ψ.
    pub cos: f32,
    /// sin ψ.
    pub sin: f32,
}

impl Twist {
    /// The twist by angle `psi` (radians).
    pub fn new(psi: f32) -> Self {
        Self {
            cos: psi.cos(),
            sin: psi.sin(),
        }
    }
}

/// Rodrigues rotation of `o` about the unit axis `n`. A rotation keeps the
/// length, so a unit `o` gives a unit `t` (to rounding; no normalisation).
#[inline(always)]
pub fn twist(o: Vec3, n: Vec3, tw: Twist) -> Vec3 {
    o * tw.cos + n.cross(o) * tw.sin + n * (n.dot(o) * (1.0 - tw.cos))
}

/// The same for `o ⟂ n` (no normalisation needed when both are unit).
#[inline(always)]
pub fn twist_orthogonal(o: Vec3, n: Vec3, tw: Twist) -> Vec3 {
    o * tw.cos + n.cross(o) * tw.sin
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_equals_rodrigues_on_the_cylinder() {
        for i in 0..50 {
            let u = -0.6 + 1.2 * i as f64 / 49.0;
            for j in 0..50 {
                let v = -1.5 + 3.0 * j as f64 / 49.0;
                for psi in [-0.5f64, 0.0, 0.3, 1.2] {
                    // f64 closed form of spec section 3 vs f64 Rodrigues
                    let n = [u.sin() * v.cos(), v.sin(), u.cos() * v.cos()];
                    let t = [u.cos(), 0.0, -u.sin()];
                    let nxt = [-u.sin() * v.sin(), v.cos(), -u.cos() * v.sin()];
                    let closed: Vec<f64> = (0..3)
                        .map(|k| t[k] * psi.cos() + nxt[k] * psi.sin())
                        .collect();
                    let cross = [
                        n[1] * t[2] - n[2] * t[1],
                        n[2] * t[0] - n[0] * t[2],
                        n[0] * t[1] - n[1] * t[0],
                    ];
                    let dot: f64 = (0..3).map(|k| n[k] * t[k]).sum();
                    for k in 0..3 {
                        let rod = t[k] * psi.cos()
                            + cross[k] * psi.sin()
                            + n[k] * dot * (1.0 - psi.cos());
                        assert!((rod - closed[k]).abs() < 1e-12);
                        assert!((cross[k] - nxt[k]).abs() < 1e-12, "n x T formula");
                    }
                }
            }
        }
    }

    #[test]
    fn f32_paths_agree_and_zero_twist_is_identity() {
        let (u, v) = (0.3f32, -0.7f32);
        let n = Vec3::new(u.sin() * v.cos(), v.sin(), u.cos() * v.cos());
        let t = Vec3::new(u.cos(), 0.0, -u.sin());
        assert!((twist(t, n, Twist::new(0.0)) - t).length() < 1e-6);
        let tw = Twist::new(-0.52);
        assert!((twist(t, n, tw) - twist_orthogonal(t, n, tw)).length() < 1e-6);
        assert!(twist_orthogonal(t, n, tw).dot(n).abs() < 1e-6);
    }

    #[test]
    fn sign_of_psi_mirrors_the_tilt() {
        // flat yarn top: n = z, T = x; the across component flips with ψ
        let (n, t) = (Vec3::Z, Vec3::X);
        let a = twist(t, n, Twist::new(0.4));
        let b = twist(t, n, Twist::new(-0.4));
        assert!((a.x - b.x).abs() < 1e-6 && (a.y + b.y).abs() < 1e-6 && a.y > 0.0);
    }
}
