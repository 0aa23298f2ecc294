//! Smooth conductor (Mitsuba `conductor`): a mirror with the exact
//! unpolarised conductor Fresnel term, per channel.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `material` | string | `none` | one of Mitsuba's 65 named conductors (`Au`, `Ag`, `Al`, `Cu`, `Cr`, `a-C`, `W`, …, and their `_palik` variants: [`PRESETS`]) or `none` (η = 0, k = 1: a 100 % mirror) |
//! | `eta`, `k` | rgb | — | complex IOR, instead of `material` |
//! | `specular_reflectance` | rgb or texture | 1 | multiplier |
//!
//! ```xml
//! <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
//! ```

use super::{fresnel::fresnel_conductor, Bsdf, BsdfFlags, BsdfSample};
use super::{AnyBsdf, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};

/// A perfectly smooth conductor.
#[derive(Clone, Copy, Debug)]
pub struct Conductor {
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Rgb,
}

/// Mitsuba 3.9.1's named conductors as its RGB variants see them: `(name,
/// η, k)`, read with `mi.traverse` from `conductor` plugins built with each
/// `material` in `scalar_rgb` (Mitsuba converts the measured spectra to RGB
/// and clamps out-of-gamut values at 0, so some entries have a 0 channel).
/// `none` (η = 0, k = 1) is handled apart.
const PRESETS: &[(&str, [f32; 3], [f32; 3])] = &[
    (
        "a-C",
        [2.944046, 2.227136, 1.968162],
        [0.887465, 0.799299, 0.81529],
    ),
    (
        "Ag",
        [0.155276, 0.116728, 0.138388],
        [4.828354, 3.122222, 2.146901],
    ),
    (
        "Al",
        [1.657501, 0.880405, 0.521244],
        [9.223811, 6.269502, 4.837004],
    ),
    (
        "AlAs",
        [3.605296, 3.232938, 2.216319],
        [0.000679, 0.0, 0.007513],
    ),
    (
        "AlAs_palik",
        [3.605296, 3.232938, 2.216319],
        [0.000679, 0.0, 0.007513],
    ),
    ("AlSb", [0.0, 4.139375, 4.669254], [0.0, 0.094009, 1.30057]),
    (
        "AlSb_palik",
        [0.0, 4.139375, 4.669254],
        [0.0, 0.094009, 1.30057],
    ),
    (
        "Au",
        [0.143036, 0.375307, 1.442045],
        [3.982997, 2.385556, 1.603359],
    ),
    (
        "Be",
        [4.185012, 3.185029, 2.784061],
        [3.835466, 3.010122, 2.868994],
    ),
    (
        "Be_palik",
        [4.185012, 3.185029, 2.784061],
        [3.835466, 3.010122, 2.868994],
    ),
    (
        "Cr",
        [4.369668, 2.916505, 1.654905],
        [5.206547, 4.231306, 3.754699],
    ),
    ("CsI", [2.1449, 1.702319, 1.662427], [0.0, 0.0, 0.0]),
    ("CsI_palik", [2.1449, 1.702319, 1.662427], [0.0, 0.0, 0.0]),
    (
        "Cu",
        [0.201005, 0.92375, 1.102215],
        [3.913262, 2.453045, 2.14209],
    ),
    (
        "Cu_palik",
        [0.213229, 0.919715, 1.102411],
        [3.921873, 2.457332, 2.136584],
    ),
    (
        "Cu2O",
        [3.551773, 2.94987, 2.751875],
        [0.114207, 0.193897, 0.606134],
    ),
    (
        "Cu2O_palik",
        [3.551773, 2.94987, 2.751875],
        [0.114207, 0.193897, 0.606134],
    ),
    (
        "CuO",
        [3.247541, 2.447805, 2.21022],
        [0.52109, 0.570031, 0.722179],
    ),
    (
        "CuO_palik",
        [3.247541, 2.447805, 2.21022],
        [0.52109, 0.570031, 0.722179],
    ),
    ("d-C", [2.70872, 2.318826, 2.228898], [0.0, 0.0, 0.0]),
    ("d-C_palik", [2.70872, 2.318826, 2.228898], [0.0, 0.0, 0.0]),
    (
        "Hg",
        [2.398939, 1.440028, 0.90957],
        [6.327587, 4.371925, 3.421764],
    ),
    (
        "Hg_palik",
        [2.398939, 1.440028, 0.90957],
        [6.327587, 4.371925, 3.421764],
    ),
    (
        "HgTe",
        [4.77904, 3.231196, 2.659901],
        [1.631613, 1.58081, 1.729287],
    ),
    (
        "HgTe_palik",
        [4.77904, 3.231196, 2.659901],
        [1.631613, 1.58081, 1.729287],
    ),
    (
        "Ir",
        [3.0863, 2.082191, 1.617915],
        [5.592153, 4.067088, 3.267312],
    ),
    (
        "Ir_palik",
        [3.0863, 2.082191, 1.617915],
        [5.592153, 4.067088, 3.267312],
    ),
    (
        "K",
        [0.064043, 0.04641, 0.038185],
        [2.1042, 1.34894, 0.913126],
    ),
    (
        "K_palik",
        [0.064043, 0.04641, 0.038185],
        [2.1042, 1.34894, 0.913126],
    ),
    (
        "Li",
        [0.265791, 0.195618, 0.220949],
        [3.540155, 2.311123, 1.668607],
    ),
    (
        "Li_palik",
        [0.265791, 0.195618, 0.220949],
        [3.540155, 2.311123, 1.668607],
    ),
    ("MgO", [2.089584, 1.650723, 1.594879], [0.0, 0.0, 0.0]),
    ("MgO_palik", [2.089584, 1.650723, 1.594879], [0.0, 0.0, 0.0]),
    (
        "Mo",
        [4.483974, 3.525131, 2.77631],
        [4.111437, 3.420827, 3.150607],
    ),
    (
        "Mo_palik",
        [4.483974, 3.525131, 2.77631],
        [4.111437, 3.420827, 3.150607],
    ),
    (
        "Na_palik",
        [0.060269, 0.056141, 0.061988],
        [3.179273, 2.11249, 1.579041],
    ),
    (
        "Nb",
        [3.420074, 2.790093, 2.395629],
        [3.441395, 2.737666, 2.579746],
    ),
    (
        "Nb_palik",
        [3.420074, 2.790093, 2.395629],
        [3.441395, 2.737666, 2.579746],
    ),
    (
        "Ni_palik",
        [2.367305, 1.663373, 1.467078],
        [4.498812, 3.050153, 2.345439],
    ),
    (
        "Rh",
        [2.585793, 1.860216, 1.554263],
        [6.78226, 4.702987, 3.976073],
    ),
    (
        "Rh_palik",
        [2.585793, 1.860216, 1.554263],
        [6.78226, 4.702987, 3.976073],
    ),
    (
        "Se",
        [4.058311, 2.842935, 2.820853],
        [0.75405, 0.638444, 0.521808],
    ),
    (
        "Se_palik",
        [4.058311, 2.842935, 2.820853],
        [0.75405, 0.638444, 0.521808],
    ),
    ("SiC", [3.172342, 2.525972, 2.479371], [1e-06, 0.0, 1e-05]),
    (
        "SiC_palik",
        [3.172342, 2.525972, 2.479371],
        [1e-06, 0.0, 1e-05],
    ),
    ("SnTe", [4.52425, 1.981645, 1.281591], [0.0, 0.0, 0.0]),
    ("SnTe_palik", [4.52425, 1.981645, 1.281591], [0.0, 0.0, 0.0]),
    (
        "Ta",
        [2.062721, 2.392939, 2.627929],
        [2.40836, 1.741486, 1.947028],
    ),
    (
        "Ta_palik",
        [2.062721, 2.392939, 2.627929],
        [2.40836, 1.741486, 1.947028],
    ),
    (
        "Te",
        [7.390234, 4.482105, 2.637106],
        [3.256022, 3.527059, 3.292054],
    ),
    (
        "Te_palik",
        [7.390234, 4.482105, 2.637106],
        [3.256022, 3.527059, 3.292054],
    ),
    ("ThF4", [1.830714, 1.442229, 1.387648], [0.0, 0.0, 0.0]),
    (
        "ThF4_palik",
        [1.830714, 1.442229, 1.387648],
        [0.0, 0.0, 0.0],
    ),
    (
        "TiC",
        [3.700528, 2.837422, 2.582287],
        [3.265635, 2.351589, 2.172791],
    ),
    (
        "TiC_palik",
        [3.700528, 2.837422, 2.582287],
        [3.265635, 2.351589, 2.172791],
    ),
    (
        "TiN",
        [1.64845, 1.150516, 1.379823],
        [3.368328, 1.943498, 1.102068],
    ),
    (
        "TiN_palik",
        [1.64845, 1.150516, 1.379823],
        [3.368328, 1.943498, 1.102068],
    ),
    (
        "TiO2",
        [3.45661, 2.801736, 2.905175],
        [0.000105, 0.0, 0.000653],
    ),
    (
        "TiO2_palik",
        [3.45661, 2.801736, 2.905175],
        [0.000105, 0.0, 0.000653],
    ),
    (
        "VC",
        [3.657566, 2.752736, 2.532672],
        [3.068301, 2.198687, 1.963193],
    ),
    (
        "VC_palik",
        [3.657566, 2.752736, 2.532672],
        [3.068301, 2.198687, 1.963193],
    ),
    (
        "V_palik",
        [4.277582, 3.512949, 2.761071],
        [3.491301, 2.889455, 3.111522],
    ),
    (
        "VN",
        [2.865602, 2.119189, 1.940091],
        [3.032243, 2.056116, 1.616306],
    ),
    (
        "VN_palik",
        [2.865602, 2.119189, 1.940091],
        [3.032243, 2.056116, 1.616306],
    ),
    (
        "W",
        [4.370817, 3.300246, 2.998407],
        [3.500641, 2.604874, 2.273233],
    ),
];

/// The RGB `(η, k)` of a named conductor (`none` or one of [`PRESETS`]).
pub fn conductor_preset(name: &str) -> Option<(Rgb, Rgb)> {
    if name == "none" {
        return Some((Rgb::ZERO, Rgb::ONE));
    }
    PRESETS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, eta, k)| (Rgb::from_array(eta), Rgb::from_array(k)))
}

/// The accepted `material` names, for error messages.
fn preset_names() -> String {
    let mut names = vec!["none"];
    names.extend(PRESETS.iter().map(|(n, _, _)| *n));
    names.join(", ")
}

/// `material` or `eta`/`k` of a conductor (`conductor`, `roughconductor`).
pub(crate) fn conductor_ior(p: &Props) -> Result<(Rgb, Rgb), SceneError> {
    Ok(
        match (p.string_opt("material")?, p.has("eta") || p.has("k")) {
            (Some(m), true) if m != "none" => {
                return Err(SceneError::invalid(
                    p.node().loc.clone(),
                    "give either material or eta/k, not both",
                ))
            }
            (_, true) => (
                p.unbounded_rgb("eta", Vec3::ZERO)?,
                p.unbounded_rgb("k", Vec3::ONE)?,
            ),
            (name, false) => {
                let name = name.unwrap_or_else(|| "none".into());
                conductor_preset(&name).ok_or_else(|| {
                    SceneError::bad_value(
                        p.loc_of("material"),
                        "material",
                        name.clone(),
                        format!("one of Mitsuba's conductor presets: {}", preset_names()),
                    )
                })?
            }
        },
    )
}

/// The scene-lifetime `conductor`.
#[derive(Clone, Debug)]
pub struct ConductorMaterial {
    /// Real part of the IOR, per channel.
    pub eta: Rgb,
    /// Imaginary part of the IOR, per channel.
    pub k: Rgb,
    /// Multiplier on the reflectance.
    pub specular_reflectance: Texture,
}

impl ConductorMaterial {
    /// `<bsdf type="conductor">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let (eta, k) = conductor_ior(p)?;
        Ok(Self {
            eta,
            k,
            specular_reflectance: color_param(b, p, "specular_reflectance", Vec3::ONE)?,
        })
    }
}

impl BsdfPlugin for ConductorMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Conductor(Conductor {
            eta: self.eta,
            k: self.k,
            specular_reflectance: self.specular_reflectance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION
    }
}

impl Bsdf for Conductor {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DELTA_REFLECTION
    }

    fn eval(&self, _wo: Vec3, _wi: Vec3) -> Rgb {
        Rgb::ZERO
    }

    fn pdf(&self, _wo: Vec3, _wi: Vec3) -> f32 {
        0.0
    }

    #[inline]
    fn sample(&self, wo: Vec3, _u_lobe: f32, _u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let weight = fresnel_conductor(wo.z, self.eta, self.k) * self.specular_reflectance;
        Some(BsdfSample {
            wi: Vec3::new(-wo.x, -wo.y, wo.z),
            weight,
            pdf: 1.0,
            lobe: BsdfFlags::DELTA_REFLECTION,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::testing::checks;

    /// Delta BSDF checks (no chi-square: there is no density): the mirror
    /// direction, Mitsuba's "none" (η = 0, k = 1) is a white furnace at every
    /// angle, a preset never reflects more than 1, black from below, finite.
    /// The presets of the spec's §7 table (Mitsuba's RGB values to four
    /// decimals) are in the table; carbon, one of the presets Mitsuba's
    /// documentation scenes use, loads; an unknown name lists the names.
    #[test]
    fn presets_match_the_spec_and_mitsubas_names() {
        let spec = [
            ("Au", [0.1430, 0.3753, 1.4420], [3.9830, 2.3856, 1.6034]),
            ("Ag", [0.1553, 0.1167, 0.1384], [4.8284, 3.1222, 2.1469]),
            ("Al", [1.6575, 0.8804, 0.5212], [9.2238, 6.2695, 4.8370]),
            ("Cu", [0.2010, 0.9237, 1.1022], [3.9133, 2.4530, 2.1421]),
            ("Cr", [4.3697, 2.9165, 1.6549], [5.2065, 4.2313, 3.7547]),
        ];
        for (name, eta, k) in spec {
            let (e, kk) = conductor_preset(name).unwrap();
            assert!(
                (e - Rgb::from_array(eta)).abs().max_element() < 6e-5,
                "{name} eta {e}"
            );
            assert!(
                (kk - Rgb::from_array(k)).abs().max_element() < 6e-5,
                "{name} k {kk}"
            );
        }
        assert_eq!(PRESETS.len(), 65, "the names Mitsuba 3.9.1 accepts");
        let doc =
            r#"<bsdf type="roughconductor" id="c"><string name="material" value="a-C"/></bsdf>"#;
        crate::loader::load_test_scene(doc).unwrap();
        let bad =
            r#"<bsdf type="conductor" id="c"><string name="material" value="Unobtainium"/></bsdf>"#;
        let e = crate::loader::load_test_scene(bad)
            .err()
            .expect("an unknown conductor is refused")
            .to_string();
        assert!(
            e.contains("Unobtainium") && e.contains("a-C") && e.contains("V_palik"),
            "{e}"
        );
    }

    #[test]
    fn delta_checks() {
        let none = Conductor {
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Rgb::ONE,
        };
        let (eta, k) = conductor_preset("Au").unwrap();
        let au = Conductor {
            eta,
            k,
            specular_reflectance: Rgb::ONE,
        };
        for wo in [
            Vec3::Z,
            Vec3::new(0.6, 0.0, 0.8),
            Vec3::new(0.3, -0.9, 0.1).normalize(),
        ] {
            checks::check_furnace(&none, wo, 1, 1000, 1.0, 1e-5).unwrap();
            let e = checks::check_energy(&au, wo, 2, 1000).unwrap();
            assert!(
                e.mean.x > 0.9 && e.mean.z < e.mean.y && e.mean.y < e.mean.x,
                "gold is yellow: {:?}",
                e.mean
            );
            let s = au.sample(wo, 0.5, Vec2::splat(0.5)).unwrap();
            assert_eq!(s.wi, Vec3::new(-wo.x, -wo.y, wo.z));
            assert_eq!(s.lobe, BsdfFlags::DELTA_REFLECTION);
        }
        assert!(au
            .sample(Vec3::new(0.0, 0.6, -0.8), 0.5, Vec2::ZERO)
            .is_none());
        assert_eq!(au.eval(Vec3::Z, Vec3::Z), Rgb::ZERO);
        checks::check_finite(&au).unwrap();
        // Normal incidence on gold: ((η−1)² + k²)/((η+1)² + k²) per channel.
        let f = au.sample(Vec3::Z, 0.5, Vec2::ZERO).unwrap().weight;
        let r = |e: f32, k: f32| ((e - 1.0).powi(2) + k * k) / ((e + 1.0).powi(2) + k * k);
        assert!(
            (f - Rgb::new(r(eta.x, k.x), r(eta.y, k.y), r(eta.z, k.z)))
                .abs()
                .max_element()
                < 1e-5,
            "{f}"
        );
    }
}
