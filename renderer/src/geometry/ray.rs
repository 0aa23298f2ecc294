//! Rays and the self-intersection offsets Mitsuba uses when spawning them.

use glam::Vec3;

/// Relative offset applied when spawning rays off a surface (Mitsuba's
/// `RayEpsilon` = 1500·2⁻²⁴).
pub const RAY_EPSILON: f32 = 1500.0 / 16_777_216.0;
/// Shadow rays stop this fraction short of their target (Mitsuba's `ShadowEpsilon`).
pub const SHADOW_EPSILON: f32 = RAY_EPSILON * 10.0;

/// A ray `o + t·d` for `t` in `[0, tmax)`; `d` is unit length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin.
    pub o: Vec3,
    /// Unit direction.
    pub d: Vec3,
    /// Largest accepted hit distance.
    pub tmax: f32,
}

impl Ray {
    /// A ray with unbounded extent.
    pub fn new(o: Vec3, d: Vec3) -> Self {
        Self {
            o,
            d,
            tmax: f32::INFINITY,
        }
    }

    /// The point at distance `t`.
    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        self.o + self.d * t
    }
}

/// Offsets `p` along the geometric normal `n`, to the side `d` points to
/// (Mitsuba `Interaction::offset_p`): magnitude `(1 + max|p|)·RAY_EPSILON`.
#[inline]
pub fn offset_origin(p: Vec3, n: Vec3, d: Vec3) -> Vec3 {
    let mag = (1.0 + p.abs().max_element()) * RAY_EPSILON;
    let mag = if n.dot(d) < 0.0 { -mag } else { mag };
    p + n * mag
}
