//! Four triangles tested against one ray at once: Möller–Trumbore (Möller
//! and Trumbore, "Fast, minimum storage ray/triangle intersection", Journal
//! of Graphics Tools 2(1), 1997) on four lanes of structure-of-arrays
//! corners, which the compiler maps to SSE on x86-64 and NEON on aarch64.
//!
//! Each lane performs the same operations in the same order as the scalar
//! test ([`intersect_triangle`](super::intersect_triangle): `glam`'s cross
//! and dot products, no fused multiply-add), so a lane's hit, distance and
//! barycentrics are bit for bit the scalar test's. Unused lanes hold zero
//! edges, whose determinant is zero: they never hit.

use glam::{Vec2, Vec3};

/// Up to four triangles as `p0`, `e1 = p1 - p0`, `e2 = p2 - p0`, per axis and lane.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(16))]
pub struct Tri4 {
    p0: [[f32; 4]; 3],
    e1: [[f32; 4]; 3],
    e2: [[f32; 4]; 3],
}

impl Tri4 {
    /// The triangles `(p0, e1, e2)` (at most four) in lanes `0..tris.len()`.
    pub fn new(tris: &[(Vec3, Vec3, Vec3)]) -> Self {
        debug_assert!(tris.len() <= 4);
        let mut t = Self {
            p0: [[0.0; 4]; 3],
            e1: [[0.0; 4]; 3],
            e2: [[0.0; 4]; 3],
        };
        for (i, (p0, e1, e2)) in tris.iter().enumerate().take(4) {
            for a in 0..3 {
                t.p0[a][i] = p0[a];
                t.e1[a][i] = e1[a];
                t.e2[a][i] = e2[a];
            }
        }
        t
    }

    /// The lane of the closest hit in `(0, tmax)` (the lowest lane among
    /// equal distances), its distance and barycentrics `(b1, b2)`.
    #[inline(always)]
    pub fn closest(&self, o: Vec3, d: Vec3, tmax: f32) -> Option<(usize, f32, Vec2)> {
        let (t, u, v, ok) = self.lanes(o, d, tmax);
        let mut best: Option<usize> = None;
        for i in 0..4 {
            if ok[i] && best.is_none_or(|b| t[i] < t[b]) {
                best = Some(i);
            }
        }
        best.map(|i| (i, t[i], Vec2::new(u[i], v[i])))
    }

    /// Whether any lane is hit in `(0, tmax)`.
    #[inline(always)]
    pub fn any(&self, o: Vec3, d: Vec3, tmax: f32) -> bool {
        let (_, _, _, ok) = self.lanes(o, d, tmax);
        ok.iter().any(|&h| h)
    }

    /// Per lane: distance, barycentrics and whether it is a hit in `(0, tmax)`.
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn lanes(&self, o: Vec3, d: Vec3, tmax: f32) -> ([f32; 4], [f32; 4], [f32; 4], [bool; 4]) {
        let (e1, e2, p0) = (&self.e1, &self.e2, &self.p0);
        let mut t = [0.0f32; 4];
        let mut u = [0.0f32; 4];
        let mut v = [0.0f32; 4];
        let mut ok = [false; 4];
        for i in 0..4 {
            // pvec = d × e2, det = e1 · pvec
            let px = d.y * e2[2][i] - e2[1][i] * d.z;
            let py = d.z * e2[0][i] - e2[2][i] * d.x;
            let pz = d.x * e2[1][i] - e2[0][i] * d.y;
            let det = (e1[0][i] * px) + (e1[1][i] * py) + (e1[2][i] * pz);
            let inv = 1.0 / det;
            // tvec = o - p0, u = (tvec · pvec) / det
            let tx = o.x - p0[0][i];
            let ty = o.y - p0[1][i];
            let tz = o.z - p0[2][i];
            let uu = ((tx * px) + (ty * py) + (tz * pz)) * inv;
            // qvec = tvec × e1, v = (d · qvec) / det, t = (e2 · qvec) / det
            let qx = ty * e1[2][i] - e1[1][i] * tz;
            let qy = tz * e1[0][i] - e1[2][i] * tx;
            let qz = tx * e1[1][i] - e1[0][i] * ty;
            let vv = ((d.x * qx) + (d.y * qy) + (d.z * qz)) * inv;
            let tt = ((e2[0][i] * qx) + (e2[1][i] * qy) + (e2[2][i] * qz)) * inv;
            let det_ok = det != 0.0 && det.abs() < f32::INFINITY;
            let u_ok = (0.0..=1.0).contains(&uu);
            let v_ok = !(vv < 0.0 || uu + vv > 1.0);
            let t_ok = tt > 0.0 && tt < tmax;
            t[i] = tt;
            u[i] = uu;
            v[i] = vv;
            ok[i] = det_ok & u_ok & v_ok & t_ok;
        }
        (t, u, v, ok)
    }
}

#[cfg(test)]
mod tests {
    use super::super::intersect_triangle;
    use super::*;
    use crate::math::Pcg32;

    /// Every lane gives the scalar test's answer, bit for bit, for random
    /// triangles (degenerate ones among them) and rays, hits and misses.
    #[test]
    fn lanes_equal_the_scalar_test() {
        let mut rng = Pcg32::new(21, 4);
        let mut u = || rng.next_f32() * 2.0 - 1.0;
        let mut hits = 0;
        for k in 0..4000 {
            let tris: Vec<(Vec3, Vec3, Vec3)> = (0..1 + k % 4)
                .map(|j| {
                    let p0 = Vec3::new(u(), u(), u());
                    let e1 = Vec3::new(u(), u(), u());
                    // every fifth triangle degenerate (e2 parallel to e1)
                    let e2 = if (k + j) % 5 == 0 {
                        e1 * 0.5
                    } else {
                        Vec3::new(u(), u(), u())
                    };
                    (p0, e1, e2)
                })
                .collect();
            let pack = Tri4::new(&tris);
            // aimed near a point of the last triangle's plane (inside or outside it)
            let o = Vec3::new(u(), u(), u()) * 3.0;
            let (p0, e1, e2) = tris[tris.len() - 1];
            let (a, b) = (0.3 + 0.5 * u(), 0.3 + 0.5 * u());
            let d = (p0 + a * e1 + b * e2 - o).normalize();
            let tmax = if k % 3 == 0 { 1.5 } else { f32::INFINITY };
            let scalar = tris
                .iter()
                .enumerate()
                .filter_map(|(i, &(p0, e1, e2))| {
                    intersect_triangle(o, d, tmax, p0, e1, e2).map(|h| (i, h))
                })
                .fold(None::<(usize, (f32, f32, f32))>, |b, h| match b {
                    Some(b) if b.1 .0 <= h.1 .0 => Some(b),
                    _ => Some(h),
                });
            let got = pack.closest(o, d, tmax);
            assert_eq!(
                got.map(|g| (g.0, g.1.to_bits(), g.2.x.to_bits(), g.2.y.to_bits())),
                scalar.map(|s| (s.0, s.1 .0.to_bits(), s.1 .1.to_bits(), s.1 .2.to_bits())),
                "case {k}"
            );
            assert_eq!(pack.any(o, d, tmax), scalar.is_some());
            hits += scalar.is_some() as u32;
        }
        assert!(hits > 400 && hits < 3600, "{hits}");
    }
}
