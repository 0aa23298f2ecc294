//! The woven model's frame on the surface: the UV-to-surface Jacobian.
//!
//! The yarn model ([`fabric::woven::WovenModel`]) works in fabric
//! coordinates `(X, Y)` (cells, `X = U·R_U·E`) with square cells and a
//! right-handed frame `(x̂, ŷ = N × x̂, N)`. On a mesh the cells need be
//! neither: `repeat_u ≠ repeat_v` on a square patch, stretched or sheared
//! UVs, and mirrored UV islands (the glTF tangent's `w = −1`) all map the
//! model's cell to a parallelogram on the surface. The microgeometry is the
//! model's pushed through that map, so its vectors are too:
//!
//! - the Jacobian in the shading frame `(s, t, n)`:
//!   `J = [∂P/∂X ∂P/∂Y]` with `∂P/∂X = (dp_du·s, dp_du·t)/c_u`,
//!   `∂P/∂Y = (dp_dv·s, dp_dv·t)/c_v`, `c_u`, `c_v` the cells per unit of
//!   `u`, `v` (repeats, draft size and `to_uv` scale);
//! - heights are in cells of side `ℓ = √|det J|` (the cell's mean size on
//!   the surface), so `A = J/ℓ` has `|det A| = 1`;
//! - the **handedness** `sgn det A` is the surface's UV handedness
//!   ([`crate::geometry::SurfaceInteraction::uv_handedness`]: the mesh's
//!   tangent sign where it has tangents, else the sign of
//!   `(dp_du × dp_dv)·n`); where the tangent sign disagrees with the UV
//!   derivatives, `∂P/∂Y` is reflected across `∂P/∂X` (the tangent sign
//!   decides on which side of `U` the `V` axis lies, `dp_dv` its length and
//!   angle). A mirrored island shows the mirror image of the weave: twill
//!   line, twist and the tilt of the normals together, as its UV positions
//!   already are;
//! - a tangent (fibre, flyaway) `(a, b, h)` becomes `normalize(A·(a, b), h)`;
//!   a normal `(a, b, h)` becomes `normalize(A⁻ᵀ·(a, b), h)` (the inverse
//!   transpose of `diag(A, 1)`), so it stays perpendicular to the tangents.
//!
//! Square, right-handed cells give `A = I` and cost nothing.
//! This is ours: FabricGen and Irawan & Marschner assume square cells.

use glam::{Mat2, Vec2, Vec3};

/// The map from the model's frame to the shading frame (a plain value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvFrame {
    /// `A = J/√|det J|`, columns the images of `x̂`, `ŷ`.
    a: Mat2,
    /// `A⁻ᵀ`.
    inv_t: Mat2,
    /// `A = I` (square right-handed cells): the vectors pass unchanged.
    identity: bool,
}

impl UvFrame {
    /// Square, right-handed cells.
    pub const IDENTITY: Self = Self {
        a: Mat2::IDENTITY,
        inv_t: Mat2::IDENTITY,
        identity: true,
    };

    /// The frame of a surface point: shading axes `s`, `t`, the UV
    /// derivatives, the cells per unit of `u` and `v`, and the handedness
    /// (`±1`). Degenerate derivatives give [`Self::IDENTITY`].
    pub fn new(s: Vec3, t: Vec3, dp_du: Vec3, dp_dv: Vec3, cells: Vec2, handedness: f32) -> Self {
        let x = Vec2::new(dp_du.dot(s), dp_du.dot(t)) / cells.x;
        let mut y = Vec2::new(dp_dv.dot(s), dp_dv.dot(t)) / cells.y;
        let det = x.perp_dot(y);
        if !(det.abs() > 0.0) || !det.is_finite() || x.length_squared() == 0.0 {
            return Self::IDENTITY;
        }
        if det * handedness < 0.0 {
            // reflect ∂P/∂Y across ∂P/∂X
            let xh = x.normalize();
            y = 2.0 * y.dot(xh) * xh - y;
        }
        let a = Mat2::from_cols(x, y) / det.abs().sqrt();
        if !a.is_finite() {
            return Self::IDENTITY;
        }
        let identity = (a - Mat2::IDENTITY)
            .to_cols_array()
            .iter()
            .all(|e| e.abs() < 1e-4);
        if identity {
            return Self::IDENTITY;
        }
        Self {
            a,
            inv_t: a.inverse().transpose(),
            identity: false,
        }
    }

    /// `A`: the images of the model's `x̂` and `ŷ` in the shading frame.
    pub fn matrix(&self) -> Mat2 {
        self.a
    }

    /// A direction (fibre, flyaway) of the model in the shading frame.
    #[inline]
    pub fn tangent(&self, v: Vec3) -> Vec3 {
        if self.identity {
            return v;
        }
        (self.a * v.truncate()).extend(v.z).normalize_or(v)
    }

    /// A normal of the model in the shading frame.
    #[inline]
    pub fn normal(&self, n: Vec3) -> Vec3 {
        if self.identity {
            return n;
        }
        (self.inv_t * n.truncate()).extend(n.z).normalize_or(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Square right-handed cells are the identity; a mirror negates `y`;
    /// a 2:1 stretch of `u` scales `x` by √2 and `y` by 1/√2; tangents stay
    /// perpendicular to normals.
    #[test]
    fn jacobian_cases() {
        let (s, t) = (Vec3::X, Vec3::Y);
        let cells = Vec2::splat(10.0);
        let id = UvFrame::new(s, t, Vec3::X, Vec3::Y, cells, 1.0);
        assert!(id.identity);
        let m = UvFrame::new(s, t, Vec3::X, -Vec3::Y, cells, -1.0);
        assert!(
            (m.matrix() - Mat2::from_diagonal(Vec2::new(1.0, -1.0))).abs_diff_eq(Mat2::ZERO, 1e-6)
        );
        // the tangent sign overrides the UV derivatives' handedness
        let w = UvFrame::new(s, t, Vec3::X, Vec3::Y, cells, -1.0);
        assert_eq!(w.matrix(), m.matrix());
        let st = UvFrame::new(s, t, 2.0 * Vec3::X, Vec3::Y, cells, 1.0);
        let r = 2f32.sqrt();
        assert!((st.matrix() - Mat2::from_diagonal(Vec2::new(r, 1.0 / r)))
            .abs_diff_eq(Mat2::ZERO, 1e-6));
        let sheared = UvFrame::new(
            s,
            t,
            Vec3::new(1.0, 0.3, 0.0),
            Vec3::new(0.4, 1.2, 0.0),
            cells,
            1.0,
        );
        for (tv, nv) in [
            (Vec3::new(1.0, 0.0, 0.3), Vec3::new(-0.3, 0.0, 1.0)),
            (
                Vec3::new(0.2, 0.7, -0.4),
                Vec3::new(0.5, 0.3, 0.7).normalize(),
            ),
        ] {
            let nv = (nv - tv * nv.dot(tv) / tv.length_squared()).normalize();
            assert!(tv.dot(nv).abs() < 1e-6);
            assert!(sheared.tangent(tv).dot(sheared.normal(nv)).abs() < 1e-5);
        }
        // degenerate derivatives
        assert!(UvFrame::new(s, t, Vec3::ZERO, Vec3::Y, cells, 1.0).identity);
    }
}
