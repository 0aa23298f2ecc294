//! `<bsdf type="spongecake">`: its parameters (the table in the module
//! docs) read into a [`SpongeCake`], and the [`Options`] shared with `fabric`.

use super::{Flakes, Layer, MultipleScattering, Options, SpongeCake, SpongeCakeError};
use crate::bsdf::{AnyBsdf, Bsdf, BsdfFlags, BsdfPlugin};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::Builder;
use crate::math::Rgb;
use crate::xml::Props;
use glam::Vec3;

/// A SpongeCake parameter error, located at the parameter `name` if it was written.
pub(crate) fn param_error(p: &Props, name: &str, e: SpongeCakeError) -> SceneError {
    let value = match &e {
        SpongeCakeError::Invalid { value, .. } => value.to_string(),
        SpongeCakeError::LayerCount(n) => n.to_string(),
    };
    SceneError::bad_value(p.loc_of(name), name, value, e.to_string())
}

impl Options {
    /// `multiple` (`lobe`), `walks` (1, in 1..=65536), `unscattered_transmission` (true).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let walks = p.int("walks", 1)?;
        if !(1..=1 << 16).contains(&walks) {
            return Err(SceneError::bad_value(
                p.loc_of("walks"),
                "walks",
                walks.to_string(),
                "an integer in 1..=65536",
            ));
        }
        let multiple = match p.string("multiple", "lobe")?.as_str() {
            "lobe" => MultipleScattering::Lobe,
            "table" => MultipleScattering::Table,
            "asggx" => MultipleScattering::Asggx,
            "walk" => MultipleScattering::RandomWalk {
                walks: walks as u32,
            },
            "none" => MultipleScattering::None,
            other => {
                return Err(SceneError::bad_value(
                    p.loc_of("multiple"),
                    "multiple",
                    other,
                    "lobe, table, asggx, walk or none",
                ))
            }
        };
        Ok(Options {
            multiple,
            unscattered_transmission: p.bool("unscattered_transmission", true)?,
        })
    }
}

/// The per-layer parameter suffixes (`layer1_flakes`, ...).
const LAYER_PARAMS: [&str; 9] = [
    "flakes",
    "axis",
    "normal",
    "alpha",
    "thickness",
    "albedo",
    "ms_alpha",
    "ms_thickness",
    "ms_weight",
];

/// Layer `k` (1-based) from its `layer{k}_*` parameters.
fn layer(p: &Props, k: usize) -> Result<Layer, SceneError> {
    let n = |s: &str| format!("layer{k}_{s}");
    let alpha = p.float(&n("alpha"), 0.3)?;
    let flakes = match p.string(&n("flakes"), "fiber")?.as_str() {
        "fiber" | "fibre" => Flakes::Fiber {
            axis: p.vector(&n("axis"), Vec3::X)?,
            alpha,
        },
        "surface" => Flakes::Surface {
            normal: p.vector(&n("normal"), Vec3::Z)?,
            alpha,
        },
        other => {
            return Err(SceneError::bad_value(
                p.loc_of(&n("flakes")),
                n("flakes"),
                other,
                "fiber or surface",
            ))
        }
    };
    if matches!(flakes, Flakes::Fiber { .. }) && p.has(&n("normal")) {
        return Err(SceneError::invalid(
            p.loc_of(&n("normal")),
            "a fiber layer takes an axis, not a normal",
        ));
    }
    if matches!(flakes, Flakes::Surface { .. }) && p.has(&n("axis")) {
        return Err(SceneError::invalid(
            p.loc_of(&n("axis")),
            "a surface layer takes a normal, not an axis",
        ));
    }
    let thickness = p.float(&n("thickness"), 1.0)?;
    let albedo = p.rgb(&n("albedo"), Rgb::splat(0.8))?;
    let name_of = |e: &SpongeCakeError| match e {
        SpongeCakeError::Invalid { param, .. } if param.contains("axis") => n("axis"),
        SpongeCakeError::Invalid { param, .. } if param.contains("normal") => n("normal"),
        SpongeCakeError::Invalid { param, .. } => n(param),
        SpongeCakeError::LayerCount(_) => n("thickness"),
    };
    let mut layer =
        Layer::new(flakes, thickness, albedo).map_err(|e| param_error(p, &name_of(&e), e))?;
    if p.has(&n("ms_alpha")) || p.has(&n("ms_thickness")) || p.has(&n("ms_weight")) {
        let (a, t, w) = (
            p.float(&n("ms_alpha"), alpha)?,
            p.float(&n("ms_thickness"), thickness)?,
            p.float(&n("ms_weight"), 1.0)?,
        );
        layer = layer
            .with_ms_lobe(a, t, w)
            .map_err(|e| param_error(p, &name_of(&e), e))?;
    }
    Ok(layer)
}

impl SpongeCake {
    /// `<bsdf type="spongecake">`: layers `layer1_*` (top) to `layer3_*`.
    pub(crate) fn from_props(_b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let options = Options::from_props(p)?;
        let mut layers = Vec::new();
        for k in 1..=4 {
            let present = LAYER_PARAMS.iter().any(|s| p.has(&format!("layer{k}_{s}")));
            if !present {
                break;
            }
            if k == 4 {
                return Err(SceneError::invalid(
                    p.loc_of("layer4_thickness"),
                    "spongecake: at most 3 layers (layer1_ .. layer3_)",
                ));
            }
            layers.push(layer(p, k)?);
        }
        if layers.is_empty() {
            return Err(SceneError::missing_property(
                p.node().loc.clone(),
                "bsdf \"spongecake\"",
                "layer1_thickness",
                "at least one layer (layer1_flakes, layer1_alpha, layer1_thickness, layer1_albedo, ...)",
            ));
        }
        SpongeCake::new(&layers, options).map_err(|e| param_error(p, "layer1_thickness", e))
    }
}

impl BsdfPlugin for SpongeCake {
    #[inline]
    fn at(&self, _si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::SpongeCake(*self)
    }

    #[inline]
    fn at_seeded(&self, _si: &SurfaceInteraction, seed: u64) -> AnyBsdf {
        AnyBsdf::SpongeCake(self.with_seed(seed))
    }

    fn stochastic(&self) -> bool {
        matches!(
            self.options().multiple,
            MultipleScattering::RandomWalk { .. }
        )
    }

    fn lobes(&self) -> BsdfFlags {
        Bsdf::flags(self)
    }
}
