//! The single-ply curved-cylinder yarn (Irawan & Marschner, "Specular
//! Reflection from Woven Cloth", ACM TOG 31(1) 2012; as used by Jin et al.,
//! "Woven Fabric Capture from a Single Photo", SIGGRAPH Asia 2022).
//! `docs/woven-model.md` section 3; FabricGen section 3 (background).
//!
//! In the yarn-local frame `(â, b̂, N)` with `u = u_max·a/(L/2)` and `v = π b/W`
//! (both linear, section 2.4):
//! - normal `n(u, v) = (sin u cos v, sin v, cos u cos v)`;
//! - spine tangent `T(u) = (cos u, 0, −sin u)`;
//! - fibre direction `t = T cos ψ + (n × T) sin ψ` ([`twist`](super::twist));
//! - height `h = (R + R_y cos v) cos u`, `R_y = W/2`, spine radius
//!   `R = L/(2 sin u_max) − R_y`, valid when `W sin u_max < L`.
//!
//! The **underside** ([`eval_under`]) is the same tube's lower surface at the
//! same across position: `cos v → −cos v`, so the outward normal is
//! `n⁻ = (−sin u cos v, sin v, −cos u cos v)`, the fibre `t = T cos ψ + (n⁻ × T) sin ψ`
//! (a helix keeps its handedness all round the tube, so seen from below its
//! fibres lean the other way in the plane), and `h = (R − R_y cos v) cos u`.
//!
//! The model reports heights above the fabric mid-plane \[I\]: the spine meets
//! the mid-plane at the float ends, so `h_mid = h − R cos u_max` for a face
//! yarn (section 4 glue, see [`WovenModel`](super::WovenModel)).
//! Irawan's spine curvature κ only changes R(u) for his BRDF, so it is
//! ignored here (spec section 3, \[I\]).

use super::fastmath::sin_cos_small;
use super::twist::{twist_orthogonal, Twist};
use glam::Vec3;

/// Normal, fibre direction and height of a yarn point, in the yarn-local frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YarnPoint {
    /// Unit surface normal.
    pub normal: Vec3,
    /// Unit fibre direction.
    pub tangent: Vec3,
    /// Height relative to the spine arc centre (before the mid-plane offset).
    pub height: f32,
    /// `cos u`, for the back layer's mirrored spine.
    pub cos_u: f32,
}

/// Spine radius `R = L/(2 sin u_max) − R_y`, or `None` where the arc is invalid
/// (`W sin u_max ≥ L`, or `u_max = 0`, a straight yarn).
pub fn spine_radius(len: f32, u_max: f32, width: f32) -> Option<f32> {
    let s = u_max.sin();
    if u_max <= 0.0 || width * s >= len {
        return None;
    }
    Some(len / (2.0 * s) - 0.5 * width)
}

/// Evaluates the cylinder at yarn-space angles `(u, v)` with spine radius `r_spine`
/// and yarn half-width `r_y`.
#[inline(always)]
pub fn eval(u: f32, v: f32, r_spine: f32, r_y: f32, tw: Twist) -> YarnPoint {
    let (su, cu) = sin_cos_small(u);
    let (sv, cv) = sin_cos_small(v);
    let cv = cv.max(0.0); // |v| ≤ π/2: keeps n_z ≥ 0 at the yarn edge
    let normal = Vec3::new(su * cv, sv, cu * cv);
    let spine = Vec3::new(cu, 0.0, -su);
    YarnPoint {
        normal,
        tangent: twist_orthogonal(spine, normal, tw),
        height: (r_spine + r_y * cv) * cu,
        cos_u: cu,
    }
}

/// The lower surface of the tube at `(u, v)` (module docs): the outward
/// normal `n⁻` (`n_z ≤ 0`), the fibre direction there and the height of
/// that surface above the arc centre.
#[inline(always)]
pub fn eval_under(u: f32, v: f32, r_spine: f32, r_y: f32, tw: Twist) -> YarnPoint {
    let (su, cu) = sin_cos_small(u);
    let (sv, cv) = sin_cos_small(v);
    let cv = cv.max(0.0);
    let normal = Vec3::new(-su * cv, sv, -cu * cv);
    let spine = Vec3::new(cu, 0.0, -su);
    YarnPoint {
        normal,
        tangent: twist_orthogonal(spine, normal, tw),
        height: (r_spine - r_y * cv) * cu,
        cos_u: cu,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_and_orthogonal() {
        for i in 0..41 {
            for j in 0..41 {
                let u = -0.7 + 1.4 * i as f32 / 40.0;
                let v = (-1.0 + 2.0 * j as f32 / 40.0) * std::f32::consts::FRAC_PI_2;
                let p = eval(u, v, 1.0, 0.5, Twist::new(-0.52));
                assert!((p.normal.length() - 1.0).abs() < 1e-6);
                assert!((p.tangent.length() - 1.0).abs() < 1e-6);
                assert!(p.normal.dot(p.tangent).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn zero_twist_is_the_spine_and_top_is_flat() {
        let p = eval(0.3, 0.2, 1.0, 0.5, Twist::new(0.0));
        assert!((p.tangent - Vec3::new(0.3f32.cos(), 0.0, -0.3f32.sin())).length() < 1e-6);
        let top = eval(0.0, 0.0, 2.0, 0.5, Twist::new(0.0));
        assert!((top.normal - Vec3::Z).length() < 1e-7 && (top.height - 2.5).abs() < 1e-6);
    }

    #[test]
    fn spine_radius_validity() {
        // L = 1, W = 1, u_max = 22°: R = 1/(2 sin 22°) − 0.5 ≈ 0.8348
        let r = spine_radius(1.0, 22f32.to_radians(), 1.0).unwrap();
        assert!((r - 0.8348).abs() < 1e-3, "{r}");
        assert!(spine_radius(1.0, 1.2, 1.2).is_none());
        assert!(spine_radius(1.0, 0.0, 1.0).is_none());
    }
}
