//! Reconstruction filters (Mitsuba `rfilter`), separable `w(dx)·w(dy)`.
//!
//! | plugin | parameters (default) | 1-D weight |
//! |---|---|---|
//! | `box` | `radius` (0.5) | 1 inside the radius: each sample counts for its own pixel only |
//! | `tent` | `radius` (1) | `max(0, 1 − |x|/r)` |
//! | `gaussian` (the default) | `stddev` (0.5) | `max(0, exp(−x²/2σ²) − exp(−r²/2σ²))`, `r = 4σ` |
//! | `mitchell` | `B` (1/3), `C` (1/3) | Mitchell–Netravali cubic, radius 2 (below) |
//! | `lanczos` | `lobes` (integer, 3) | `sinc(x)·sinc(x/r)`, radius `r = lobes` |
//!
//! All weights take the offset `x` in pixels. Mitchell and Netravali's cubic
//! (Mitchell, Netravali, "Reconstruction filters in computer graphics",
//! SIGGRAPH 1988, eq. 8), exactly as Mitsuba 3.9.1's `mitchell` plugin (its
//! parameters are named `B` and `C`; its manual's "A" is a misprint), with
//! `|x|` in pixels and radius 2:
//!
//! ```text
//! 6 k(x) = (12 − 9B − 6C)|x|³ + (−18 + 12B + 6C)|x|² + (6 − 2B)            |x| < 1
//!        = (−B − 6C)|x|³ + (6B + 30C)|x|² + (−12B − 48C)|x| + (8B + 24C)   1 ≤ |x| < 2
//! ```
//!
//! Lanczos (Mitsuba's `lanczos`): `sin(πx) sin(πx/r) / (π²x²/r)` for
//! `0 < |x| ≤ r`, 1 at 0. Both have negative lobes; a pixel's value is the
//! weighted sum over the sum of weights (Mitsuba's normalisation), so a
//! sample near an edge can pull a neighbour's value below zero, as in Mitsuba.
//!
//! ```xml
//! <film type="hdrfilm"><rfilter type="mitchell"><float name="B" value="0.5"/><float name="C" value="0.25"/></rfilter></film>
//! <film type="hdrfilm"><rfilter type="lanczos"><integer name="lobes" value="2"/></rfilter></film>
//! ```
use crate::camera::positive;
use crate::error::SceneError;
use crate::xml::Props;

impl Filter {
    /// `<rfilter>`: `box`, `tent` or `gaussian` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        let f = match node.plugin.as_str() {
            "box" => Self::Box {
                radius: positive(p, "radius", 0.5)?,
            },
            "tent" => Self::Tent {
                radius: positive(p, "radius", 1.0)?,
            },
            "gaussian" => Self::Gaussian {
                stddev: positive(p, "stddev", 0.5)?,
            },
            "mitchell" => {
                let finite = |name: &str| -> Result<f32, SceneError> {
                    let v = p.float(name, 1.0 / 3.0)?;
                    if !v.is_finite() {
                        return Err(SceneError::bad_value(
                            p.loc_of(name),
                            name,
                            v.to_string(),
                            "a finite number",
                        ));
                    }
                    Ok(v)
                };
                Self::Mitchell {
                    b: finite("B")?,
                    c: finite("C")?,
                }
            }
            "lanczos" => {
                let lobes = p.int("lobes", 3)?;
                if !(1..=15).contains(&lobes) {
                    return Err(SceneError::bad_value(
                        p.loc_of("lobes"),
                        "lobes",
                        lobes.to_string(),
                        "an integer from 1 to 15 (the radius in pixels)",
                    ));
                }
                Self::Lanczos {
                    lobes: lobes as u32,
                }
            }
            other => {
                return Err(SceneError::unknown_plugin(
                    node.loc.clone(),
                    "rfilter",
                    other,
                    &["box", "tent", "gaussian", "mitchell", "lanczos"],
                ))
            }
        };
        if f.radius() > 15.0 {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "filter radius above 15 pixels is not supported",
            ));
        }
        Ok(f)
    }
}

/// A separable reconstruction filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// Box of the given radius.
    Box {
        /// Radius in pixels.
        radius: f32,
    },
    /// Tent (triangle) of the given radius.
    Tent {
        /// Radius in pixels.
        radius: f32,
    },
    /// Truncated, shifted Gaussian with radius `4σ`.
    Gaussian {
        /// Standard deviation in pixels.
        stddev: f32,
    },
    /// Mitchell–Netravali cubic of radius 2.
    Mitchell {
        /// The paper's B.
        b: f32,
        /// The paper's C.
        c: f32,
    },
    /// Lanczos-windowed sinc of radius `lobes`.
    Lanczos {
        /// Number of lobes = radius in pixels.
        lobes: u32,
    },
}

impl Default for Filter {
    fn default() -> Self {
        Filter::Gaussian { stddev: 0.5 }
    }
}

impl Filter {
    /// Support radius in pixels.
    pub fn radius(&self) -> f32 {
        match *self {
            Filter::Box { radius } | Filter::Tent { radius } => radius,
            Filter::Gaussian { stddev } => 4.0 * stddev,
            Filter::Mitchell { .. } => 2.0,
            Filter::Lanczos { lobes } => lobes as f32,
        }
    }

    /// 1-D weight at offset `x` (pixels).
    #[inline]
    pub fn eval(&self, x: f32) -> f32 {
        match *self {
            Filter::Box { radius } => (x.abs() <= radius) as u8 as f32,
            Filter::Tent { radius } => (1.0 - x.abs() / radius).max(0.0),
            Filter::Gaussian { stddev } => {
                let r = 4.0 * stddev;
                let a = -0.5 / (stddev * stddev);
                ((a * x * x).exp() - (a * r * r).exp()).max(0.0)
            }
            Filter::Mitchell { b, c } => {
                let x = x.abs();
                let (x2, x3) = (x * x, x * x * x);
                let k = if x < 1.0 {
                    (12.0 - 9.0 * b - 6.0 * c) * x3
                        + (-18.0 + 12.0 * b + 6.0 * c) * x2
                        + (6.0 - 2.0 * b)
                } else if x < 2.0 {
                    (-b - 6.0 * c) * x3
                        + (6.0 * b + 30.0 * c) * x2
                        + (-12.0 * b - 48.0 * c) * x
                        + (8.0 * b + 24.0 * c)
                } else {
                    0.0
                };
                k / 6.0
            }
            Filter::Lanczos { lobes } => {
                let (x, r) = (x.abs(), lobes as f32);
                if x < f32::EPSILON {
                    1.0
                } else if x > r {
                    0.0
                } else {
                    let a = std::f32::consts::PI * x;
                    (a.sin() * (a / r).sin()) / (a * (a / r))
                }
            }
        }
    }

    /// Whether every sample contributes to its own pixel only (box of radius ≤ 0.5).
    pub fn is_pixel_box(&self) -> bool {
        matches!(*self, Filter::Box { radius } if radius <= 0.5)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_and_supports() {
        let g = Filter::default();
        assert_eq!(g.radius(), 2.0);
        assert!(g.eval(0.0) > g.eval(0.5) && g.eval(2.0) == 0.0 && g.eval(2.5) == 0.0);
        let t = Filter::Tent { radius: 1.0 };
        assert_eq!(t.eval(0.25), 0.75);
        assert_eq!(t.eval(1.5), 0.0);
        assert!(Filter::Box { radius: 0.5 }.is_pixel_box());
    }

    /// Mitchell–Netravali with B = C = 1/3, values worked out by hand from the
    /// paper's piecewise cubic: k(0) = (6 − 2/3)/6 = 8/9; k(1) = (8B + 24C −
    /// 12B − 48C − B − 6C + 6B + 30C)/6 = B/6 = 1/18 from the outer piece
    /// (and (12 − 9B − 6C − 18 + 12B + 6C + 6 − 2B)/6 = B/6 from the inner one:
    /// continuous); k(2) = 0; the value at 1.5 is worked out in the test.
    #[test]
    fn mitchell_by_hand() {
        let f = Filter::Mitchell {
            b: 1.0 / 3.0,
            c: 1.0 / 3.0,
        };
        assert_eq!(f.radius(), 2.0);
        assert!((f.eval(0.0) - 8.0 / 9.0).abs() < 1e-6);
        assert!((f.eval(1.0) - 1.0 / 18.0).abs() < 1e-6);
        assert!((f.eval(-0.999_99) - 1.0 / 18.0).abs() < 1e-4);
        assert!(f.eval(2.0).abs() < 1e-6 && f.eval(2.5) == 0.0);
        // x = 1.5, outer piece with B = C = 1/3: a3 = −7/3, a2 = 12, a1 = −20, a0 = 32/3:
        // (−7/3·3.375 + 12·2.25 − 20·1.5 + 32/3)/6 = (−7.875 + 27 − 30 + 10.6667)/6 = −0.034722.
        assert!((f.eval(1.5) + 0.034_722).abs() < 1e-5, "{}", f.eval(1.5));
        // The paper builds the family so that a flat field is reproduced for
        // any B and C: the integer translates sum to 1.
        for &(b, c) in &[(1.0 / 3.0, 1.0 / 3.0), (0.5, 0.25), (0.0, 0.5)] {
            let f = Filter::Mitchell { b, c };
            for i in 0..10 {
                let x = i as f32 / 10.0;
                let s: f32 = (-2..=2).map(|k| f.eval(x + k as f32)).sum();
                assert!((s - 1.0).abs() < 1e-5, "B {b} C {c} x {x}: {s}");
            }
        }
    }

    /// Lanczos with 3 lobes: 1 at 0, zero at every non-zero integer, and
    /// sinc(0.5)·sinc(1/6) = (2/π)·(sin(π/6)/(π/6)) = (2/π)(3/π) = 6/π² at 0.5.
    #[test]
    fn lanczos_by_hand() {
        let f = Filter::Lanczos { lobes: 3 };
        assert_eq!(f.radius(), 3.0);
        assert_eq!(f.eval(0.0), 1.0);
        for k in 1..=3 {
            assert!(f.eval(k as f32).abs() < 1e-6, "{k}");
        }
        let pi2 = std::f32::consts::PI * std::f32::consts::PI;
        assert!((f.eval(0.5) - 6.0 / pi2).abs() < 1e-6);
        assert!((f.eval(-0.5) - 6.0 / pi2).abs() < 1e-6);
        assert!(f.eval(1.5) < 0.0 && f.eval(3.01) == 0.0);
    }
}
