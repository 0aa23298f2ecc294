//! Point light (Mitsuba `point`): an isotropic point source of radiant
//! intensity `I` (W/sr); the irradiance at distance `r` facing it is `I/r²`.
//! A delta in position: only emitter sampling finds it.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `intensity` | rgb | 1 | radiant intensity (W/sr) |
//! | `position` | point | (0, 0, 0) | where the light is (or `to_world`) |
//! | `to_world` | transform | identity | the light sits at the image of the origin |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/emitters/point.cpp`.
//!
//! ```xml
//! <emitter type="point">
//!     <point name="position" x="0" y="4" z="1"/>
//!     <rgb name="intensity" value="10"/>
//! </emitter>
//! ```

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::loader::{emission_rgb, Builder};
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// An isotropic point light.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    /// Position.
    pub position: Vec3,
    /// Radiant intensity (W/sr).
    pub intensity: Rgb,
}

impl Point {
    /// `<emitter type="point">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let position = match (p.point_opt("position")?, p.transform_opt("to_world")?) {
            (Some(_), Some(_)) => {
                return Err(SceneError::invalid(
                    p.node().loc.clone(),
                    "give either position or to_world, not both",
                ))
            }
            (Some(pos), None) => pos,
            (None, Some(m)) => m.transform_point3(Vec3::ZERO),
            (None, None) => Vec3::ZERO,
        };
        Ok(Self {
            position,
            intensity: emission_rgb(b, p, "intensity", Vec3::ONE)?,
        })
    }
}

impl Light for Point {
    fn sample_direction(&self, _shapes: &[Shape], ref_p: Vec3, _u: Vec2) -> Option<Sample> {
        let (ds, dist2) = DirectionSample::toward_point(ref_p, self.position)?;
        Some((ds, self.intensity / dist2))
    }

    fn pdf_direction(&self, _shapes: &[Shape], _ref_p: Vec3, _ds: &DirectionSample) -> f32 {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Inverse-square law, the direction toward the light, and a delta pdf.
    #[test]
    fn inverse_square() {
        let l = Point {
            position: Vec3::new(0.0, 3.0, 4.0),
            intensity: Rgb::splat(50.0),
        };
        let (ds, w) = l.sample_direction(&[], Vec3::ZERO, Vec2::ZERO).unwrap();
        assert!(ds.delta && ds.dist == 5.0);
        assert!((ds.d - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
        assert!((w - Rgb::splat(2.0)).length() < 1e-6);
        assert!(l.sample_direction(&[], l.position, Vec2::ZERO).is_none());
    }
}
