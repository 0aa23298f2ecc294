//! Flyaway fibres: an extra SpongeCake fibre layer whose orientation field
//! comes from two 2-D Perlin noises (FabricGen section 4.2, "Flyaway fibers";
//! `docs/woven-model.md` section 7). The paper gives only the idea; the whole
//! construction below is ours \[I\].
//!
//! 1. `q = K·N1(s1 X, s1 Y)`; fibres lie along the level lines `q = ℓ`, ℓ integer.
//! 2. Position (N1): `ℓ = round(q)`, distance to the axis `d = |q − ℓ| / |∇q|`;
//!    a level is kept if `hash01(ℓ, seed) < ρ_f`; mask `m = max(0, 1 − (2d/w_f)²)`.
//! 3. Horizontal orientation (N1): `t_h = normalize(−∂q/∂Y, ∂q/∂X)`, tangent to
//!    the level line (its sign is irrelevant: fibre SGGX is even in t).
//! 4. Vertical orientation (N2): `θ = θ_max·N2(s2 X, s2 Y)`,
//!    `o = (cos θ·t_h, sin θ)` in the shading frame.
//!
//! `s1 = 1/length`: the flyaway length parameter is the noise wavelength, which
//! sets how far a fibre runs before it curves away. Both noises are periodic
//! over the UV tile; their frequencies are rounded so a whole number of
//! lattice cells fits (`s' = round(s·len)/len`), keeping tiling seamless.

use super::fastmath::{round_even32, sin_cos_small};
use super::noise::{pcg, perlin2_hashed, unit};
use super::params::FlyawayParams;
use glam::{Vec2, Vec3};

/// One flyaway fibre at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlyawaySample {
    /// Unit fibre orientation in the shading frame.
    pub tangent: Vec3,
    /// Coverage `m ∈ (0, 1]`; the layer's density is `T_f·m`.
    pub mask: f32,
}

/// The precomputed flyaway field of one UV tile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flyaway {
    density: f32,
    levels: f32,
    half_width: f32,
    theta_max: f32,
    f1: (f64, f64),
    p1: (u32, u32),
    f2: (f64, f64),
    p2: (u32, u32),
    seed: u32,
    /// `pcg` of the two noises' seeds, hashed once ([`perlin2_hashed`]).
    noise_hash: (u32, u32),
    /// `pcg(seed ^ pcg(C))`: the level hash is `pcg(ℓ ^ level_hash)` = `hash3(ℓ, seed, C)`.
    level_hash: u32,
}

/// Salt of the level-keeping hash.
const LEVEL_SALT: u32 = 0x1e7e_15ed;
/// Salts of the two noises' seeds.
const N1_SALT: u32 = 0x00f1_7a4a;
const N2_SALT: u32 = 0x7117_0002;

fn lattice(freq: f32, len: u32) -> (f64, u32) {
    let n = ((f64::from(freq) * f64::from(len)).round() as u32).max(1);
    (f64::from(n) / f64::from(len), n)
}

impl Flyaway {
    /// The field over a tile of `tile = (R_U·E, R_V·P)` cells, or `None` when
    /// the density is 0.
    pub fn new(p: &FlyawayParams, tile: (u32, u32), seed: u32) -> Option<Self> {
        if p.density <= 0.0 {
            return None;
        }
        let s1 = 1.0 / p.length;
        let (fx1, px1) = lattice(s1, tile.0);
        let (fy1, py1) = lattice(s1, tile.1);
        let (fx2, px2) = lattice(p.tilt_frequency, tile.0);
        let (fy2, py2) = lattice(p.tilt_frequency, tile.1);
        Some(Self {
            density: p.density,
            levels: p.levels,
            half_width: 0.5 * p.fibre_width,
            theta_max: p.theta_max,
            f1: (fx1, fy1),
            p1: (px1, py1),
            f2: (fx2, fy2),
            p2: (px2, py2),
            seed,
            noise_hash: (pcg(seed ^ N1_SALT), pcg(seed ^ N2_SALT)),
            level_hash: pcg(seed ^ pcg(LEVEL_SALT)),
        })
    }

    /// The flyaway fibre at fabric coordinates `(x, y)` (cells), if any.
    #[inline]
    pub fn eval(&self, x: f64, y: f64) -> Option<FlyawaySample> {
        let (n1, g1) = perlin2_hashed(x * self.f1.0, y * self.f1.1, self.p1, self.noise_hash.0);
        let q = self.levels * n1;
        let grad = Vec2::new(g1.x * self.f1.0 as f32, g1.y * self.f1.1 as f32) * self.levels;
        // |q| ≤ K: the nearest level (a tie at q = ℓ + 1/2, where both are as near, goes to the even one)
        let (level, level_i) = round_even32(q);
        // hash3(ℓ, seed, LEVEL_SALT) with the constant part hashed once
        if unit(pcg(level_i as u32 ^ self.level_hash)) >= self.density {
            return None;
        }
        let g = grad.length().max(1e-6);
        let d = (q - level).abs() / g;
        let m = 1.0 - (d / self.half_width).powi(2);
        if m <= 0.0 {
            return None;
        }
        let th = Vec2::new(-grad.y, grad.x) / g;
        let (n2, _) = perlin2_hashed(x * self.f2.0, y * self.f2.1, self.p2, self.noise_hash.1);
        // |θ_max N2| < π/2 (θ_max < π/2 is validated, |N2| ≤ 1)
        let (s, c) = sin_cos_small(self.theta_max * n2);
        Some(FlyawaySample {
            tangent: Vec3::new(c * th.x, c * th.y, s),
            mask: m,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::noise::{hash3, perlin2};
    use super::*;

    #[test]
    fn hoisted_hashes_equal_the_definitions() {
        let f = field(0.4);
        for l in -60i32..60 {
            assert_eq!(
                pcg(l as u32 ^ f.level_hash),
                hash3(l as u32, f.seed, LEVEL_SALT)
            );
        }
        assert_eq!(f.noise_hash, (pcg(f.seed ^ N1_SALT), pcg(f.seed ^ N2_SALT)));
    }

    fn field(density: f32) -> Flyaway {
        let p = FlyawayParams {
            density,
            ..FlyawayParams::default()
        };
        Flyaway::new(&p, (64, 64), 11).unwrap()
    }

    #[test]
    fn zero_density_has_no_layer() {
        assert!(Flyaway::new(&FlyawayParams::default(), (8, 8), 0).is_none());
    }

    /// Spec check 11.10: with every level kept, the area with `m > 0` is the
    /// fibre width times the level-line length per area, which by the co-area
    /// formula is the mean `|∇q|` (one level per unit of q). With ρ_f < 1 the
    /// fraction is that of the points of the kept level lines.
    #[test]
    fn masked_fraction_matches_the_level_line_density() {
        let n = 500;
        let measure = |f: &Flyaway| {
            let (mut hit, mut grad) = (0usize, 0.0f64);
            for i in 0..n {
                for j in 0..n {
                    let (x, y) = (
                        (i as f64 + 0.5) * 64.0 / n as f64,
                        (j as f64 + 0.5) * 64.0 / n as f64,
                    );
                    hit += f.eval(x, y).is_some() as usize;
                    let (_, g) = perlin2(x * f.f1.0, y * f.f1.1, f.p1, f.seed ^ N1_SALT);
                    grad += f64::from(
                        (Vec2::new(g.x * f.f1.0 as f32, g.y * f.f1.1 as f32) * f.levels).length(),
                    );
                }
            }
            let cells = (n * n) as f64;
            (hit as f64 / cells, grad / cells)
        };
        let (all, mean_grad) = measure(&field(1.0));
        let expected = 2.0 * f64::from(field(1.0).half_width) * mean_grad;
        assert!(
            (all - expected).abs() < 0.15 * expected,
            "fraction {all} vs w_f·E|∇q| = {expected}"
        );
        // ρ_f < 1 keeps the level lines whose hash is below ρ_f (step 2): the
        // fraction is that of the kept levels' points at ρ_f = 1, the levels
        // found from the reference noise and hash, not from `eval`
        let full = field(1.0);
        let mut per_level = std::collections::HashMap::<i64, usize>::new();
        for i in 0..n {
            for j in 0..n {
                let (x, y) = (
                    (i as f64 + 0.5) * 64.0 / n as f64,
                    (j as f64 + 0.5) * 64.0 / n as f64,
                );
                if full.eval(x, y).is_some() {
                    let (v, _) =
                        perlin2(x * full.f1.0, y * full.f1.1, full.p1, full.seed ^ N1_SALT);
                    *per_level
                        .entry((full.levels * v).round() as i64)
                        .or_default() += 1;
                }
            }
        }
        for rho in [0.3f32, 0.6] {
            let kept: usize = per_level
                .iter()
                .filter(|(&l, _)| unit(hash3(l as u32, full.seed, LEVEL_SALT)) < rho)
                .map(|(_, &c)| c)
                .sum();
            let expected = kept as f64 / (n * n) as f64;
            let (part, _) = measure(&field(rho));
            assert!(part < all, "fraction {part} at rho {rho} vs {all}");
            assert!(
                (part - expected).abs() * ((n * n) as f64) <= 2.0,
                "fraction at rho {rho}: {part}, kept levels give {expected}"
            );
        }
    }

    #[test]
    fn orientation_is_unit_and_continuous_along_a_fibre() {
        let f = field(1.0);
        let mut found = 0;
        for i in 0..20_000 {
            let (x, y) = (i as f64 * 0.0031, (i as f64 * 0.0017).rem_euclid(64.0));
            let Some(s) = f.eval(x, y) else { continue };
            found += 1;
            assert!((s.tangent.length() - 1.0).abs() < 1e-5);
            // step along the fibre: the orientation changes little, no sign flips
            let step = 1e-3;
            let (xn, yn) = (x + step * s.tangent.x as f64, y + step * s.tangent.y as f64);
            if let Some(t) = f.eval(xn, yn) {
                assert!(
                    s.tangent.dot(t.tangent) > 0.99,
                    "jump {:?} -> {:?}",
                    s.tangent,
                    t.tangent
                );
            }
        }
        assert!(found > 50);
    }

    #[test]
    fn periodic_over_the_tile() {
        let f = field(1.0);
        for i in 0..2000 {
            let (x, y) = (i as f64 * 0.031, (i as f64 * 0.017).rem_euclid(64.0));
            let (a, b) = (f.eval(x, y), f.eval(x + 64.0, y - 64.0));
            assert_eq!(a.is_some(), b.is_some());
            if let (Some(a), Some(b)) = (a, b) {
                assert!((a.tangent - b.tangent).length() < 1e-4);
            }
        }
    }
}
