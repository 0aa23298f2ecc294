//! Spot light (Mitsuba `spot`): a point light at the origin of `to_world`
//! shining along local +z, with a falloff linear in angle.
//!
//! Falloff (spec §9, Mitsuba `spot.cpp`): 1 for θ ≤ `beam_width`,
//! `(cutoff_angle − θ)/(cutoff_angle − beam_width)` between, 0 for
//! θ ≥ `cutoff_angle`. The irradiance at distance `r` is
//! `intensity · falloff · texture(uv) / r²`, with the optional texture
//! projected as `uv = ½ + ½·(x, y)/(z·tan(cutoff_angle))` in the local frame.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `intensity` | rgb | 1 | radiant intensity on the axis (W/sr) |
//! | `cutoff_angle` | float | 20 | half-angle of the cone, degrees |
//! | `beam_width` | float | ¾·`cutoff_angle` | half-angle of full intensity, degrees |
//! | `texture` | texture | none | projected image (spatially varying only) |
//! | `to_world` | transform | identity | position and orientation (use `lookat`) |
//!
//! Reference: W. Jakob et al., Mitsuba 3 `src/emitters/spot.cpp`.
//!
//! ```xml
//! <emitter type="spot">
//!     <transform name="to_world"><lookat origin="0,4,0" target="0,0,0" up="0,0,1"/></transform>
//!     <rgb name="intensity" value="20"/>
//!     <float name="cutoff_angle" value="30"/>
//! </emitter>
//! ```

use super::{DirectionSample, Light, Sample};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::loader::{color_param, emission_rgb, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Mat4, Vec2, Vec3};

/// A spot light.
#[derive(Clone, Debug)]
pub struct Spot {
    /// Position in world space.
    pub position: Vec3,
    /// World to light (directions).
    pub to_local: Mat4,
    /// Intensity on the axis (W/sr).
    pub intensity: Rgb,
    /// Optional projected texture.
    pub texture: Option<Texture>,
    /// Cutoff half-angle (radians).
    pub cutoff: f32,
    /// `cos(cutoff)`.
    pub cos_cutoff: f32,
    /// `cos(beam_width)`.
    pub cos_beam: f32,
    /// `1 / (cutoff − beam_width)` (radians).
    pub inv_transition: f32,
    /// `tan(cutoff)`.
    pub uv_factor: f32,
}

impl Spot {
    /// A spot light; angles in degrees, `0 < beam_width ≤ cutoff < 90` checked by the loader.
    pub fn new(
        to_world: Mat4,
        intensity: Rgb,
        texture: Option<Texture>,
        cutoff_deg: f32,
        beam_deg: f32,
    ) -> Self {
        let (cutoff, beam) = (cutoff_deg.to_radians(), beam_deg.to_radians());
        Self {
            position: to_world.transform_point3(Vec3::ZERO),
            to_local: to_world.inverse(),
            intensity,
            texture,
            cutoff,
            cos_cutoff: cutoff.cos(),
            cos_beam: beam.cos(),
            inv_transition: 1.0 / (cutoff - beam),
            uv_factor: cutoff.tan(),
        }
    }

    /// Intensity (W/sr) emitted toward world direction `d` (unit, away from the light).
    pub fn intensity_toward(&self, d: Vec3) -> Rgb {
        let l = self.to_local.transform_vector3(d).normalize_or_zero();
        let cos = l.z;
        if !(cos > self.cos_cutoff) {
            return Rgb::ZERO;
        }
        let falloff = if cos >= self.cos_beam {
            1.0
        } else {
            ((self.cutoff - cos.min(1.0).acos()) * self.inv_transition).max(0.0)
        };
        let mut i = self.intensity * falloff;
        if let Some(t) = &self.texture {
            let uv = Vec2::new(
                0.5 + 0.5 * l.x / (l.z * self.uv_factor),
                0.5 + 0.5 * l.y / (l.z * self.uv_factor),
            );
            i *= t.eval(uv);
        }
        i
    }
}

impl Spot {
    /// `<emitter type="spot">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let to_world = p.transform("to_world")?;
        let cutoff = p.float("cutoff_angle", 20.0)?;
        if !(cutoff > 0.0 && cutoff < 90.0) {
            return Err(SceneError::bad_value(
                p.loc_of("cutoff_angle"),
                "cutoff_angle",
                cutoff.to_string(),
                "an angle in (0, 90) degrees",
            ));
        }
        let beam = p.float("beam_width", cutoff * 0.75)?;
        if !(beam > 0.0 && beam < cutoff) {
            return Err(SceneError::bad_value(
                p.loc_of("beam_width"),
                "beam_width",
                beam.to_string(),
                format!("an angle in (0, cutoff_angle = {cutoff}) degrees"),
            ));
        }
        let not_varying = "the spot's texture must be spatially varying (e.g. a bitmap)";
        let texture = match p.named_child("texture") {
            Some(child) => match color_param(b, p, "texture", Vec3::ONE)? {
                Texture::Constant(_) => {
                    return Err(SceneError::invalid(child.loc.clone(), not_varying))
                }
                t => Some(t),
            },
            None if p.has("texture") => {
                return Err(SceneError::invalid(p.loc_of("texture"), not_varying))
            }
            None => None,
        };
        Ok(Spot::new(
            to_world,
            emission_rgb(b, p, "intensity", Vec3::ONE)?,
            texture,
            cutoff,
            beam,
        ))
    }
}

impl Light for Spot {
    fn sample_direction(&self, _shapes: &[Shape], ref_p: Vec3, _u: Vec2) -> Option<Sample> {
        let (ds, dist2) = DirectionSample::toward_point(ref_p, self.position)?;
        let i = self.intensity_toward(-ds.d);
        if i == Rgb::ZERO {
            return None;
        }
        Some((ds, i / dist2))
    }

    fn pdf_direction(&self, _shapes: &[Shape], _ref_p: Vec3, _ds: &DirectionSample) -> f32 {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn falloff_is_linear_in_angle() {
        let s = Spot::new(Mat4::IDENTITY, Rgb::splat(2.0), None, 20.0, 10.0);
        let at = |deg: f32| {
            let t = deg.to_radians();
            s.intensity_toward(Vec3::new(t.sin(), 0.0, t.cos())).x
        };
        assert!((at(0.0) - 2.0).abs() < 1e-6);
        assert!((at(9.9) - 2.0).abs() < 1e-6);
        assert!((at(15.0) - 1.0).abs() < 1e-3);
        assert!((at(17.5) - 0.5).abs() < 1e-3);
        assert_eq!(at(20.5), 0.0);
        assert_eq!(s.intensity_toward(-Vec3::Z), Rgb::ZERO);
    }
}
