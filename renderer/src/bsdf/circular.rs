//! Circular polarizer (Mitsuba `circular`) in an RGB (unpolarized) variant:
//! as Mitsuba 3.9.1 defines it there, a non-polarizing pass-through
//! (`wi = −wo`, a [`BsdfFlags::NULL`] lobe) that absorbs half of the
//! light: weight `0.5 · transmittance`, also its null transmission for
//! shadow rays. `left_handed` only acts in polarized variants; it is read
//! and has no effect.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `transmittance` | rgb or texture | 1 | extra attenuation |
//! | `left_handed` | boolean | false | handedness (polarized variants only) |
//!
//! Reference: Mitsuba 3 `src/bsdfs/circular.cpp` (the `!is_polarized_v` branch).
//!
//! ```xml
//! <bsdf type="circular"><boolean name="left_handed" value="true"/></bsdf>
//! ```

use super::null::Attenuator;
use super::{AnyBsdf, BsdfFlags, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;

/// The scene-lifetime `circular`.
#[derive(Clone, Debug)]
pub struct CircularMaterial {
    /// `transmittance`.
    pub transmittance: Texture,
}

impl CircularMaterial {
    /// `<bsdf type="circular">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        p.bool("left_handed", false)?;
        Ok(Self {
            transmittance: color_param(b, p, "transmittance", Rgb::ONE)?,
        })
    }
}

impl BsdfPlugin for CircularMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Circular(Attenuator {
            factor: self.transmittance.eval(si.uv) * 0.5,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }
}
