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

use crate::math::Rgb;
use glam::Vec3;

/// A directional light.
#[derive(Clone, Copy, Debug)]
pub struct Directional {
    /// Unit direction the light travels (from the light into the scene).
    pub direction: Vec3,
    /// Irradiance on a surface facing the light.
    pub irradiance: Rgb,
}
