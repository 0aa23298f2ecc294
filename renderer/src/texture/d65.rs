//! `<spectrum type="d65">` (and `blackbody`) in an RGB renderer, as
//! Mitsuba 3.9.1's RGB variants read them (`src/spectra/d65.cpp`,
//! `src/spectra/blackbody.cpp`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `color` | rgb | none | the colour the illuminant is multiplied by |
//! | `scale` | float | 1 | a factor |
//!
//! In RGB variants D65 is the white point itself, so `d65` becomes the
//! constant `color · scale` (or grey `scale` without a `color`): Mitsuba
//! expands the plugin into `srgb` or `uniform` that way. A nested texture
//! child (allowed in spectral variants) is not supported here.
//!
//! `blackbody` (`temperature` in kelvin) exists in every Mitsuba variant,
//! but its RGB variants cannot evaluate it ("Not implemented for
//! non-spectral modes", at render time); it is an error here at load time,
//! saying it needs a spectral variant. It has no `scale` parameter.
//!
//! ```xml
//! <emitter type="constant"><spectrum type="d65" name="radiance"><float name="scale" value="2"/></spectrum></emitter>
//! ```

use crate::error::SceneError;
use crate::math::Rgb;
use crate::xml::Props;
use glam::Vec3;

/// The constant colour of `<spectrum type="d65">`.
pub(crate) fn from_props(p: &Props) -> Result<Rgb, SceneError> {
    let scale = p.float("scale", 1.0)?;
    let color = p.rgb("color", Vec3::ONE)?;
    Ok(color * scale)
}

/// The error for `<spectrum type="blackbody">`.
pub(crate) fn blackbody(p: &Props) -> SceneError {
    SceneError::invalid(
        p.node().loc.clone(),
        "the blackbody spectrum needs one of Mitsuba's spectral variants (scalar_spectral, \
         llvm_ad_spectral, ...): its RGB variants, which this renderer follows, cannot evaluate \
         it (\"Not implemented for non-spectral modes\"); give the colour as <rgb> or a \
         wavelength:value <spectrum> instead",
    )
}

#[cfg(test)]
mod tests {

    fn constant_radiance(body: &str) -> Result<glam::Vec3, String> {
        let l =
            crate::loader::load_test_scene(&format!("<emitter type=\"constant\">{body}</emitter>"))
                .map_err(|e| e.to_string())?;
        match &l.scene.emitters[0] {
            crate::emitter::Emitter::Constant(c) => Ok(c.radiance),
            _ => Err("not a constant emitter".into()),
        }
    }

    /// Mitsuba 3.9.1 (scalar_rgb) reads these back through mi.traverse as
    /// uniform 2 and srgb (0.5, 1, 1.5) (measured once, see the module docs:
    /// d65 expands to `uniform`/`srgb`).
    #[test]
    fn d65_is_its_colour_times_scale() {
        let c = constant_radiance(
            r#"<spectrum type="d65" name="radiance"><float name="scale" value="2"/></spectrum>"#,
        )
        .unwrap();
        assert_eq!(c, glam::Vec3::splat(2.0));
        let c = constant_radiance(r#"<spectrum type="d65" name="radiance"><rgb name="color" value="0.25, 0.5, 0.75"/><float name="scale" value="2"/></spectrum>"#).unwrap();
        assert_eq!(c, glam::Vec3::new(0.5, 1.0, 1.5));
    }

    #[test]
    fn blackbody_names_the_variant_it_needs() {
        let e = constant_radiance(r#"<spectrum type="blackbody" name="radiance"><float name="temperature" value="5000"/></spectrum>"#).unwrap_err();
        assert!(
            e.starts_with("test.xml:3:") && e.contains("spectral variants"),
            "{e}"
        );
    }
}
