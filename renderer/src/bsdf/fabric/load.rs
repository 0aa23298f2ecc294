//! `<bsdf type="fabric">`: the parameters of the module docs read into a
//! [`FabricMaterial`], one step per group: preset and draft, the yarn
//! parameter set ([`param_set`]), the UV map, the optics.

use super::reflectance::{self, Fit};
use super::{DiffuseOptics, FabricMaterial, FlyawayOptics, ReflectanceMap, SystemOptics};
use crate::bsdf::spongecake::props::param_error;
use crate::bsdf::spongecake::{Layer, MultipleScattering, Options, SpongeCakeError};
use crate::error::SceneError;
use crate::error::Warning;
use crate::loader::{color_param, Builder};
use crate::math::Rgb;
use crate::texture::{bitmap::uv_transform, Texture};
use crate::xml::{Props, Value};
use fabric::woven::param_set::{self, Kind, Range, Target, YarnSettings};
use fabric::woven::{presets, SystemParams, WovenError, WovenModel, YarnParams};
use fabric::Draft;
use glam::{Vec2, Vec3};

/// The presets `preset` names, for the error message.
const PRESETS: &str = "cotton, three-ply, cotton-denim, silk-charmeuse, cotton-twill, wool-gabardine, polyester-lining or silk-shantung";

impl FabricMaterial {
    /// `<bsdf type="fabric">` (parameters in the module docs).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        let (base, preset_draft) = preset(p)?;
        let draft = draft(p, preset_draft)?;
        let yarn = yarn_settings(p)?.apply(&base);
        let model = WovenModel::new(&draft, &yarn).map_err(|e| woven_error(p, e))?;
        let (uv_scale, uv_offset) = uv_map(p)?;
        let (albedos, yarn_colors) = albedos(b, p, &draft)?;
        let optics = system_optics(p, albedos)?;
        let (albedo_exponent, reflectance) = albedo_mode(p)?;
        let mut material = FabricMaterial {
            model,
            uv_scale,
            uv_offset,
            optics,
            yarn_colors,
            albedo_exponent,
            flyaway: flyaway_optics(p)?,
            options: fabric_options(p)?,
            diffuse: diffuse_optics(p)?,
            reflectance: None,
        };
        if reflectance {
            let asked = match &material.yarn_colors {
                Some(c) => c
                    .iter()
                    .flatten()
                    .fold(0.0f32, |m, c| m.max(c.max_element())),
                None => material
                    .optics
                    .iter()
                    .fold(0.0f32, |m, o| m.max(reflectance::brightest(&o.albedo))),
            }
            .min(1.0);
            let fit = ReflectanceMap::fit(&mut material, asked);
            reflectance_warnings(b, p, &fit, &material);
            material.reflectance = Some(fit.map);
        }
        Ok(material)
    }
}

/// `preset`: the base yarn parameters, and the draft of an Irawan preset.
/// Without one: the default system with width 0.9 on both sides.
fn preset(p: &Props) -> Result<(YarnParams, Option<Draft>), SceneError> {
    Ok(match p.string_opt("preset")?.as_deref() {
        None => (
            YarnParams::symmetric(SystemParams {
                width: 0.9,
                ..SystemParams::default()
            }),
            None,
        ),
        Some("cotton") => (YarnParams::symmetric(presets::cotton_yarn()), None),
        Some("three-ply") => (YarnParams::symmetric(presets::three_ply_yarn()), None),
        Some(name) => match presets::by_name(name) {
            Some(ir) => (ir.yarn_params(), ir.draft()),
            None => {
                return Err(SceneError::bad_value(
                    p.loc_of("preset"),
                    "preset",
                    name,
                    PRESETS,
                ))
            }
        },
    })
}

/// `draft`: a `.wif` file (relative to the scene) or a weave spec; else the
/// preset's draft, else plain weave.
fn draft(p: &Props, preset_draft: Option<Draft>) -> Result<Draft, SceneError> {
    match p.string_opt("draft")? {
        Some(s) if s.to_ascii_lowercase().ends_with(".wif") => {
            let path = p.path("draft")?.unwrap_or_default();
            if !path.is_file() {
                return Err(SceneError::missing_file(p.loc_of("draft"), path));
            }
            fabric::load_draft(&path.to_string_lossy()).map_err(|error| SceneError::Draft {
                loc: p.loc_of("draft"),
                error,
            })
        }
        Some(s) => Draft::parse_spec(&s).map_err(|e| {
            SceneError::bad_value(
                p.loc_of("draft"),
                "draft",
                s.clone(),
                format!("a weave spec or a .wif file ({e})"),
            )
        }),
        None => match preset_draft {
            Some(d) => Ok(d),
            None => Draft::parse_spec("plain").map_err(|source| SceneError::Draft {
                loc: p.loc_of("draft"),
                error: fabric::FabricError::Spec {
                    spec: "plain".into(),
                    source,
                },
            }),
        },
    }
}

/// One value of the parameter set as written, if it was, range-checked.
fn read(
    p: &Props,
    name: &str,
    kind: Kind,
    range: Option<Range>,
) -> Result<Option<f64>, SceneError> {
    let (v, text) = match kind {
        Kind::Float | Kind::Degrees => match p.float_opt(name)? {
            Some(v) => (f64::from(v), v.to_string()),
            None => return Ok(None),
        },
        Kind::Int => match p.int_opt(name)? {
            Some(v) => (v as f64, v.to_string()),
            None => return Ok(None),
        },
        Kind::Bool => match p.node().prop(name) {
            Some(_) => (f64::from(u8::from(p.bool(name, false)?)), String::new()),
            None => return Ok(None),
        },
    };
    if let Some(r) = range.filter(|r| !r.contains(v)) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            text,
            r.expected,
        ));
    }
    Ok(Some(v))
}

/// Every yarn parameter of [`param_set`] that was written: `x`, `warp_x` and
/// `weft_x` for the per-system ones.
fn yarn_settings(p: &Props) -> Result<YarnSettings, SceneError> {
    let mut s = YarnSettings::default();
    for spec in param_set::SYSTEM {
        for t in Target::ALL {
            if let Some(v) = read(
                p,
                &format!("{}{}", t.prefix(), spec.name),
                spec.kind,
                spec.range,
            )? {
                s.set(spec.key, t, v);
            }
        }
    }
    for spec in param_set::GLOBAL {
        if let Some(v) = read(p, spec.name, spec.kind, spec.range)? {
            s.set_global(spec.key, v);
        }
    }
    for list in param_set::YARN_LISTS {
        if let Some(text) = p.string_opt(list.name)? {
            let values = list.parse(&text).map_err(|e| {
                let expected = match e.entry {
                    Some(i) => format!(
                        "{} at entry {} of the list (`{}`); the list is numbers separated by spaces or commas",
                        e.expected,
                        i + 1,
                        e.text
                    ),
                    None => e.expected,
                };
                SceneError::bad_value(p.loc_of(list.name), list.name, text.clone(), expected)
            })?;
            s.set_list(list, values);
        }
    }
    Ok(s)
}

/// The model's error, located at the parameter it names if that was written.
fn woven_error(p: &Props, error: WovenError) -> SceneError {
    let loc = match &error {
        WovenError::InvalidParameter { name, .. } => param_set::xml_names(name)
            .into_iter()
            .find(|n| p.has(n))
            .map(|n| p.loc_of(&n)),
        WovenError::YarnListLength { system, .. } => {
            let i = usize::from(*system == fabric::woven::System::Weft);
            param_set::YARN_LISTS
                .iter()
                .find(|l| l.system == i && p.has(l.name))
                .map(|l| p.loc_of(l.name))
        }
        _ => None,
    };
    SceneError::Woven {
        loc: loc.unwrap_or_else(|| p.node().loc.clone()),
        error,
    }
}

/// `to_uv`: a positive scale and a translation (tangents are taken along dp/du).
fn uv_map(p: &Props) -> Result<(Vec2, Vec2), SceneError> {
    let m = uv_transform(p.transform("to_uv")?);
    if m.x_axis.y.abs() > 1e-6 || m.y_axis.x.abs() > 1e-6 || m.x_axis.x <= 0.0 || m.y_axis.y <= 0.0
    {
        return Err(SceneError::invalid(p.loc_of("to_uv"), "fabric: to_uv must be a positive scale and a translation (no rotation, shear or mirror); rotate the mesh UVs instead"));
    }
    Ok((
        Vec2::new(m.x_axis.x, m.y_axis.y),
        Vec2::new(m.z_axis.x, m.z_axis.y),
    ))
}

/// Warp and weft albedo textures: `albedo` (rgb, texture or `"yarn"`),
/// overridden by `warp_albedo`/`weft_albedo`; with `"yarn"` the draft's
/// per-thread colours.
#[allow(clippy::type_complexity)]
fn albedos(
    b: &mut Builder,
    p: &Props,
    draft: &Draft,
) -> Result<([Texture; 2], Option<[Vec<Rgb>; 2]>), SceneError> {
    let yarn_albedo = matches!(
        p.node().prop("albedo").map(|x| &x.value),
        Some(Value::String(_))
    );
    let (base, yarn_colors) = if yarn_albedo {
        let s = p.string("albedo", "")?;
        if s != "yarn" {
            return Err(SceneError::bad_value(
                p.loc_of("albedo"),
                "albedo",
                s,
                "an rgb value, a texture, or \"yarn\"",
            ));
        }
        let colors = |t: &fabric::Threads| {
            t.colors
                .as_ref()
                .filter(|c| !c.is_empty())
                .map(|c| c.iter().map(|&c| Rgb::from(c)).collect::<Vec<_>>())
        };
        match (colors(&draft.warp), colors(&draft.weft)) {
            (Some(w), Some(f)) => (Texture::Constant(Rgb::ONE), Some([w, f])),
            _ => return Err(SceneError::invalid(p.loc_of("albedo"), "fabric: albedo = \"yarn\" needs a draft with warp and weft colours (a WIF file with a colour table)")),
        }
    } else {
        (color_param(b, p, "albedo", Rgb::splat(0.8))?, None)
    };
    let mut system = |name: &str| -> Result<Texture, SceneError> {
        if !p.has(name) {
            return Ok(base.clone());
        }
        if yarn_colors.is_some() {
            return Err(SceneError::invalid(
                p.loc_of(name),
                "fabric: per-system albedo conflicts with albedo = \"yarn\"",
            ));
        }
        color_param(b, p, name, Rgb::splat(0.8))
    };
    Ok((
        [system("warp_albedo")?, system("weft_albedo")?],
        yarn_colors,
    ))
}

/// A per-system float: `warp_x`/`weft_x` override `x`, which overrides `default`.
fn sys_float(p: &Props, name: &str, default: f32) -> Result<[f32; 2], SceneError> {
    let both = p.float_opt(name)?.unwrap_or(default);
    Ok([
        p.float_opt(&format!("warp_{name}"))?.unwrap_or(both),
        p.float_opt(&format!("weft_{name}"))?.unwrap_or(both),
    ])
}

/// The name a per-system value was written under (`warp_x` if given, else `x`).
fn written(p: &Props, prefix: &str, name: &str) -> String {
    let own = format!("{prefix}{name}");
    if p.has(&own) {
        own
    } else {
        name.to_string()
    }
}

/// Per-system `alpha` (0.3) and `thickness` (2), checked as SpongeCake layers.
fn system_optics(p: &Props, albedos: [Texture; 2]) -> Result<[SystemOptics; 2], SceneError> {
    let alpha = sys_float(p, "alpha", 0.3)?;
    let thickness = sys_float(p, "thickness", 2.0)?;
    let [warp, weft] = albedos;
    let mut out = [warp, weft].map(|albedo| SystemOptics {
        albedo,
        alpha: 0.0,
        thickness: 0.0,
    });
    for (i, (o, prefix)) in out.iter_mut().zip(["warp_", "weft_"]).enumerate() {
        Layer::fiber(Vec3::X, alpha[i], thickness[i], Rgb::splat(0.5)).map_err(|e| {
            let n = match &e {
                SpongeCakeError::Invalid {
                    param: "thickness", ..
                } => written(p, prefix, "thickness"),
                _ => written(p, prefix, "alpha"),
            };
            param_error(p, &n, e)
        })?;
        o.alpha = alpha[i];
        o.thickness = thickness[i];
    }
    Ok(out)
}

/// `flyaway_alpha` (0.2), `flyaway_thickness` (1), `flyaway_albedo` (the yarn's).
fn flyaway_optics(p: &Props) -> Result<FlyawayOptics, SceneError> {
    let flyaway = FlyawayOptics {
        alpha: p.float("flyaway_alpha", 0.2)?,
        thickness: p.float("flyaway_thickness", 1.0)?,
        albedo: p.rgb_opt("flyaway_albedo")?,
    };
    Layer::fiber(
        Vec3::X,
        flyaway.alpha,
        flyaway.thickness,
        flyaway.albedo.unwrap_or(Rgb::splat(0.5)),
    )
    .map_err(|e| {
        let n = match &e {
            SpongeCakeError::Invalid {
                param: "thickness", ..
            } => "flyaway_thickness",
            SpongeCakeError::Invalid {
                param: "albedo", ..
            } => "flyaway_albedo",
            _ => "flyaway_alpha",
        };
        param_error(p, n, e)
    })?;
    Ok(flyaway)
}

/// `multiple`, `walks`, `unscattered_transmission` as for `spongecake`, except
/// `multiple = "asggx"`: its lobe needs the per-layer `ms_alpha`,
/// `ms_thickness` and `ms_weight` of a fitted stack, which the yarn layers the
/// material builds per hit do not have, so the mode is refused here.
fn fabric_options(p: &Props) -> Result<Options, SceneError> {
    let options = Options::from_props(p)?;
    if options.multiple == MultipleScattering::Asggx {
        return Err(SceneError::bad_value(
            p.loc_of("multiple"),
            "multiple",
            "asggx",
            "lobe, walk or none (asggx needs the per-layer ms_alpha, ms_thickness and ms_weight of a fitted stack, which fabric's yarn layers cannot set; use <bsdf type=\"spongecake\"> with layerK_ms_* for it)",
        ));
    }
    Ok(options)
}

/// The yarn diffuse lobe: `diffuse_reflectance`, `diffuse_transmittance`
/// (rgb in [0, 1] with a sum ≤ 1, 0: no lobe) and `normal_weight` (0.5, in [0, 1]).
fn diffuse_optics(p: &Props) -> Result<Option<DiffuseOptics>, SceneError> {
    let kd_r = p.rgb("diffuse_reflectance", Rgb::ZERO)?;
    let kd_t = p.rgb("diffuse_transmittance", Rgb::ZERO)?;
    let normal_weight = p.float("normal_weight", 0.5)?;
    for (name, k) in [
        ("diffuse_reflectance", kd_r),
        ("diffuse_transmittance", kd_t),
    ] {
        if !(k.min_element() >= 0.0 && k.max_element() <= 1.0) {
            return Err(SceneError::bad_value(
                p.loc_of(name),
                name,
                format!("{k}"),
                "an rgb value in [0, 1]",
            ));
        }
    }
    if (kd_r + kd_t).max_element() > 1.0 {
        return Err(SceneError::bad_value(
            p.loc_of("diffuse_transmittance"),
            "diffuse_transmittance",
            format!("{kd_t}"),
            format!("diffuse_reflectance + diffuse_transmittance ≤ 1 per channel (the lobe returns these fractions of the energy the flakes absorb; diffuse_reflectance is {kd_r})"),
        ));
    }
    if !(0.0..=1.0).contains(&normal_weight) {
        return Err(SceneError::bad_value(
            p.loc_of("normal_weight"),
            "normal_weight",
            normal_weight.to_string(),
            "a number in [0, 1]",
        ));
    }
    Ok(
        (kd_r.max_element() > 0.0 || kd_t.max_element() > 0.0).then_some(DiffuseOptics {
            reflectance: kd_r,
            transmittance: kd_t,
            normal_weight,
        }),
    )
}

/// `albedo_exponent` (1, in (0, 1]) and `albedo_mode` (`single` or
/// `reflectance`, which excludes an exponent): `(exponent, reflectance mode)`.
fn albedo_mode(p: &Props) -> Result<(f32, bool), SceneError> {
    let albedo_exponent = p.float("albedo_exponent", 1.0)?;
    if !(albedo_exponent > 0.0 && albedo_exponent <= 1.0) {
        return Err(SceneError::bad_value(
            p.loc_of("albedo_exponent"),
            "albedo_exponent",
            albedo_exponent.to_string(),
            "a number in (0, 1]",
        ));
    }
    let mode = p.string("albedo_mode", "single")?;
    let reflectance = match mode.as_str() {
        "single" => false,
        "reflectance" if albedo_exponent != 1.0 => {
            return Err(SceneError::invalid(
                p.loc_of("albedo_exponent"),
                "fabric: albedo_exponent conflicts with albedo_mode = \"reflectance\" (the measured curve already maps the albedo)",
            ))
        }
        "reflectance" => true,
        _ => {
            return Err(SceneError::bad_value(
                p.loc_of("albedo_mode"),
                "albedo_mode",
                mode,
                "\"single\" or \"reflectance\"",
            ))
        }
    };
    Ok((albedo_exponent, reflectance))
}

/// The warnings of `albedo_mode="reflectance"`: the thickness was raised to
/// reach the brightest colour asked, or even that does not reach it.
fn reflectance_warnings(b: &mut Builder, p: &Props, fit: &Fit, m: &FabricMaterial) {
    let loc = p.loc_of("albedo_mode");
    let after = [m.optics[0].thickness, m.optics[1].thickness];
    if after != fit.thickness_before {
        b.warnings.push(Warning {
            loc: loc.clone(),
            message: format!(
                "fabric: optical thickness raised from {:?} to {:?} (warp, weft) so that the cloth can reflect {:.3} (albedo_mode = \"reflectance\")",
                fit.thickness_before, after, fit.brightest
            ),
        });
    }
    if !fit.reached() {
        b.warnings.push(Warning {
            loc,
            message: format!(
                "fabric: this weave reflects at most {:.3} (light passes through its gaps), below the {:.3} asked; brighter colours are scaled down to it, keeping their hue (wider yarns close the gaps)",
                fit.top(),
                fit.brightest
            ),
        });
    }
}
