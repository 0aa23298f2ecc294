//! Directional light (Mitsuba `directional`): parallel light along
//! `direction` (or local +z of `to_world`) with irradiance `irradiance`
//! (W/m², on a surface facing the light).
//!
//! It is a delta in direction: only emitter sampling finds it. Mitsuba
//! ends the shadow ray at twice the scene's bounding-sphere radius; every
//! shape lies inside that sphere, so our unbounded shadow ray is equivalent.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `irradiance` | rgb | 1 | irradiance perpendicular to the light |
//! | `direction` | vector | — | direction the light travels (or `to_world`) |
//! | `to_world` | transform | identity | light travels along local +z |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/emitters/directional.cpp`.
//!
//! ```xml
//! <emitter type="directional">
//!     <vector name="direction" value="0, -1, -1"/>
//!     <rgb name="irradiance" value="3"/>
//! </emitter>
//! ```

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::loader::{emission_rgb, Builder};
use crate::math::Rgb;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// A directional light.
#[derive(Clone, Copy, Debug)]
pub struct Directional {
    /// Unit direction the light travels (from the light into the scene).
    pub direction: Vec3,
    /// Irradiance on a surface facing the light.
    pub irradiance: Rgb,
}

impl Directional {
    /// `<emitter type="directional">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let direction = match (p.has("direction"), p.transform_opt("to_world")?) {
            (true, Some(_)) => {
                return Err(SceneError::invalid(
                    p.node().loc.clone(),
                    "give either direction or to_world, not both",
                ))
            }
            (true, None) => p.vector("direction", Vec3::Z)?,
            (false, Some(m)) => m.transform_vector3(Vec3::Z),
            (false, None) => Vec3::Z,
        };
        let Some(direction) = direction.try_normalize() else {
            return Err(SceneError::bad_value(
                p.loc_of("direction"),
                "direction",
                format!("{direction}"),
                "a non-zero vector",
            ));
        };
        Ok(Self {
            direction,
            irradiance: emission_rgb(b, p, "irradiance", Vec3::ONE)?,
        })
    }
}

impl Light for Directional {
    fn sample_direction(&self, _shapes: &[Shape], ref_p: Vec3, _u: Vec2) -> Option<Sample> {
        let d = -self.direction;
        let ds = DirectionSample {
            p: ref_p + d,
            n: self.direction,
            d,
            dist: f32::INFINITY,
            pdf: 1.0,
            delta: true,
        };
        Some((ds, self.irradiance))
    }

    fn pdf_direction(&self, _shapes: &[Shape], _ref_p: Vec3, _ds: &DirectionSample) -> f32 {
        0.0
    }
}
