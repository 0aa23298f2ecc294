//! Linear retarder (Mitsuba `retarder`) in an RGB (unpolarized) variant:
//! as Mitsuba 3.9.1 defines it there, a non-polarizing pass-through
//! (`wi = −wo`, a [`BsdfFlags::NULL`] lobe) of weight `transmittance`,
//! which is also its null transmission for shadow rays. `theta` and
//! `delta` only act in polarized variants; they are read and have no effect.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `theta` | float or texture | 0 | fast axis angle in degrees (polarized variants only) |
//! | `delta` | float or texture | 90 | retardance in degrees (polarized variants only) |
//! | `transmittance` | rgb or texture | 1 | attenuation |
//!
//! Reference: Mitsuba 3 `src/bsdfs/retarder.cpp` (the `!is_polarized_v` branch).
//!
//! ```xml
//! <bsdf type="retarder"><float name="delta" value="90"/></bsdf>
//! ```

use super::null::Attenuator;
use super::{AnyBsdf, BsdfFlags, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, float_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;

/// The scene-lifetime `retarder`.
#[derive(Clone, Debug)]
pub struct RetarderMaterial {
    /// `transmittance`.
    pub transmittance: Texture,
}

impl RetarderMaterial {
    /// `<bsdf type="retarder">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        float_param(b, p, "theta", 0.0)?;
        float_param(b, p, "delta", 90.0)?;
        Ok(Self {
            transmittance: color_param(b, p, "transmittance", Rgb::ONE)?,
        })
    }
}

impl BsdfPlugin for RetarderMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Retarder(Attenuator {
            factor: self.transmittance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }
}
