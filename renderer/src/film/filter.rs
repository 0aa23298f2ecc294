//! Reconstruction filters (Mitsuba `rfilter`), separable `w(dx)·w(dy)`.
//!
//! | plugin | parameters (default) | 1-D weight |
//! |---|---|---|
//! | `box` | `radius` (0.5) | 1 inside the radius: each sample counts for its own pixel only |
//! | `tent` | `radius` (1) | `max(0, 1 − |x|/r)` |
//! | `gaussian` (the default) | `stddev` (0.5) | `max(0, exp(−x²/2σ²) − exp(−r²/2σ²))`, `r = 4σ` |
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
            other => {
                return Err(SceneError::unknown_plugin(
                    node.loc.clone(),
                    "rfilter",
                    other,
                    &["box", "tent", "gaussian"],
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
}
