//! Linear polarizer (Mitsuba `polarizer`) in an RGB (unpolarized) variant:
//! as Mitsuba 3.9.1 defines it there, a non-polarizing pass-through that
//! absorbs half of the light. A ray continues unchanged (`wi = −wo`) with
//! weight `0.5 · transmittance`, a [`BsdfFlags::NULL`] lobe (so shadow rays
//! pass through it with the same factor, its null transmission); `eval`
//! and `pdf` are 0. `theta` and `polarizing` only act in Mitsuba's
//! polarized variants; they are read (so a misspelt name is still an error)
//! and have no effect here.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `theta` | float or texture | 0 | transmission axis angle in degrees (polarized variants only) |
//! | `transmittance` | rgb or texture | 1 | extra attenuation |
//! | `polarizing` | boolean | true | polarized variants only |
//!
//! [`Attenuator`] is the plain BSDF of `polarizer`, [`super::retarder`] and
//! [`super::circular`] alike: their RGB behaviour differs only in the factor.
//!
//! Reference: Mitsuba 3 `src/bsdfs/polarizer.cpp` (`sample` and
//! `eval_null_transmission`, the `!is_polarized_v` branch).
//!
//! ```xml
//! <shape type="rectangle">
//!     <bsdf type="polarizer"><float name="theta" value="45"/></bsdf>
//! </shape>
//! ```

use super::null::Attenuator;
use super::{AnyBsdf, BsdfFlags, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, float_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;

/// The scene-lifetime `polarizer`.
#[derive(Clone, Debug)]
pub struct PolarizerMaterial {
    /// `transmittance`.
    pub transmittance: Texture,
}

impl PolarizerMaterial {
    /// `<bsdf type="polarizer">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        float_param(b, p, "theta", 0.0)?;
        p.bool("polarizing", true)?;
        Ok(Self {
            transmittance: color_param(b, p, "transmittance", Rgb::ONE)?,
        })
    }
}

impl BsdfPlugin for PolarizerMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Polarizer(Attenuator {
            factor: self.transmittance.eval(si.uv) * 0.5,
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::NULL
    }
}

#[cfg(test)]
mod tests {
    use crate::bsdf::{AnyBsdf, Bsdf, BsdfFlags, Material};
    use glam::{Vec2, Vec3};

    fn plain(bsdf: &str) -> Result<AnyBsdf, String> {
        let s = crate::loader::load_test_scene(&format!("<shape type=\"rectangle\">{bsdf}</shape>"))
            .map_err(|e| e.to_string())?
            .scene;
        let si = crate::bsdf::shading::tests::si();
        match &s.materials[s.shape_info[0].material as usize] {
            Material::Polarizer(m) => Ok(crate::bsdf::BsdfPlugin::at(m, &si)),
            Material::Retarder(m) => Ok(crate::bsdf::BsdfPlugin::at(m, &si)),
            Material::Circular(m) => Ok(crate::bsdf::BsdfPlugin::at(m, &si)),
            other => Err(format!("{other:?}")),
        }
    }

    /// The RGB behaviour Mitsuba 3.9.1 defines (its `scalar_rgb` `sample`
    /// gives `wo = −wi`, type Null, weight 0.5·T for `polarizer` and
    /// `circular`, T for `retarder`), and the same factor for shadow rays.
    #[test]
    fn unpolarized_pass_through() {
        let wo = Vec3::new(0.3, -0.2, 0.9).normalize();
        for (xml, factor) in [
            (r#"<bsdf type="polarizer"/>"#, 0.5),
            (r#"<bsdf type="polarizer"><float name="theta" value="45"/><boolean name="polarizing" value="false"/><rgb name="transmittance" value="0.8"/></bsdf>"#, 0.4),
            (r#"<bsdf type="retarder"><float name="theta" value="30"/><float name="delta" value="45"/><rgb name="transmittance" value="0.8"/></bsdf>"#, 0.8),
            (r#"<bsdf type="circular"><boolean name="left_handed" value="true"/></bsdf>"#, 0.5),
        ] {
            let b = plain(xml).unwrap();
            let s = b.sample(wo, 0.3, Vec2::new(0.2, 0.7)).unwrap();
            assert_eq!((s.wi, s.lobe, s.eta), (-wo, BsdfFlags::NULL, 1.0), "{xml}");
            assert!((s.weight - Vec3::splat(factor)).abs().max_element() < 1e-6, "{xml}: {}", s.weight);
            assert_eq!(b.null_transmission(wo), s.weight, "{xml}");
            assert_eq!((b.eval(wo, -wo), b.pdf(wo, -wo)), (Vec3::ZERO, 0.0));
        }
        for (xml, expect) in [
            (r#"<bsdf type="polarizer"><float name="thetta" value="45"/></bsdf>"#, "thetta"),
            (r#"<bsdf type="retarder"><string name="delta" value="quarter"/></bsdf>"#, "delta"),
        ] {
            let e = plain(xml).unwrap_err();
            assert!(e.contains(expect) && e.contains("test.xml:"), "{xml}: {e}");
        }
    }
}
