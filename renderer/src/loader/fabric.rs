//! `<bsdf type="spongecake">` and `<bsdf type="fabric">`: parameters to
//! [`SpongeCake`] and [`FabricMaterial`]. The parameter tables live in
//! `bsdf/spongecake/mod.rs` and `material/fabric.rs`.

use super::{color_param, Builder};
use crate::bsdf::spongecake::{Flakes, Layer, MultipleScattering, Options, SpongeCakeError};
use crate::bsdf::SpongeCake;
use crate::error::SceneError;
use crate::material::fabric::{
    DiffuseOptics, FabricMaterial, FlyawayOptics, ReflectanceMap, SystemOptics,
};
use crate::material::Material;
use crate::math::Rgb;
use crate::texture::{bitmap::uv_transform, Texture};
use crate::xml::{Props, Value};
use fabric::woven::{presets, SystemParams, WovenError, WovenModel, YarnParams};
use fabric::Draft;
use glam::{Vec2, Vec3};

/// A SpongeCake parameter error, located at the parameter if it was written.
fn sc_err(p: &Props, name: &str, e: SpongeCakeError) -> SceneError {
    let value = match &e {
        SpongeCakeError::Invalid { value, .. } => value.to_string(),
        SpongeCakeError::LayerCount(n) => n.to_string(),
    };
    SceneError::bad_value(p.loc_of(name), name, value, e.to_string())
}

/// `multiple`, `walks`, `unscattered_transmission`.
fn options(p: &Props) -> Result<Options, SceneError> {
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
                "lobe, asggx, walk or none",
            ))
        }
    };
    Ok(Options {
        multiple,
        unscattered_transmission: p.bool("unscattered_transmission", true)?,
    })
}

/// `<bsdf type="spongecake">`: layers `layer1_*` (top) to `layer3_*`.
pub(crate) fn spongecake(p: &Props) -> Result<Material, SceneError> {
    let options = options(p)?;
    let mut layers = Vec::new();
    for k in 1..=4 {
        let n = |s: &str| format!("layer{k}_{s}");
        let present = [
            "flakes",
            "axis",
            "normal",
            "alpha",
            "thickness",
            "albedo",
            "ms_alpha",
            "ms_thickness",
            "ms_weight",
        ]
        .iter()
        .any(|s| p.has(&n(s)));
        if !present {
            break;
        }
        if k == 4 {
            return Err(SceneError::invalid(
                p.loc_of(&n("thickness")),
                "spongecake: at most 3 layers (layer1_ .. layer3_)",
            ));
        }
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
            Layer::new(flakes, thickness, albedo).map_err(|e| sc_err(p, &name_of(&e), e))?;
        if p.has(&n("ms_alpha")) || p.has(&n("ms_thickness")) || p.has(&n("ms_weight")) {
            let (a, t, w) = (
                p.float(&n("ms_alpha"), alpha)?,
                p.float(&n("ms_thickness"), thickness)?,
                p.float(&n("ms_weight"), 1.0)?,
            );
            layer = layer
                .with_ms_lobe(a, t, w)
                .map_err(|e| sc_err(p, &name_of(&e), e))?;
        }
        layers.push(layer);
    }
    if layers.is_empty() {
        return Err(SceneError::missing_property(p.node().loc.clone(), "bsdf \"spongecake\"", "layer1_thickness", "at least one layer (layer1_flakes, layer1_alpha, layer1_thickness, layer1_albedo, ...)"));
    }
    let bsdf = SpongeCake::new(&layers, options).map_err(|e| sc_err(p, "layer1_thickness", e))?;
    Ok(Material::SpongeCake(Box::new(bsdf)))
}

/// A per-system float: `warp_x`/`weft_x` override `x`, which overrides the preset.
fn sys_float(p: &Props, name: &str, preset: [f32; 2]) -> Result<[f32; 2], SceneError> {
    let both = p.float_opt(name)?;
    Ok([
        p.float_opt(&format!("warp_{name}"))?
            .or(both)
            .unwrap_or(preset[0]),
        p.float_opt(&format!("weft_{name}"))?
            .or(both)
            .unwrap_or(preset[1]),
    ])
}

/// Where the woven model's error `name` (`warp.u_max`, `flyaway.density`) was written.
fn woven_err(p: &Props, e: WovenError) -> SceneError {
    let loc = match &e {
        WovenError::InvalidParameter { name, .. } => {
            let xml = name.replace('.', "_").replace("fibre_width", "width");
            let base = name.split('.').next_back().unwrap_or(name);
            if p.has(&xml) {
                p.loc_of(&xml)
            } else {
                p.loc_of(base)
            }
        }
        _ => p.node().loc.clone(),
    };
    SceneError::invalid(loc, format!("fabric: {e}"))
}

/// `<bsdf type="fabric">`.
pub(crate) fn fabric(b: &mut Builder, p: &Props) -> Result<Material, SceneError> {
    // preset and draft
    let preset = p.string_opt("preset")?;
    let (mut yp, preset_draft) = match preset.as_deref() {
        None => (YarnParams::symmetric(SystemParams { width: 0.9, ..SystemParams::default() }), None),
        Some("cotton") => (YarnParams::symmetric(presets::cotton_yarn()), None),
        Some("three-ply") => (YarnParams::symmetric(presets::three_ply_yarn()), None),
        Some(name) => match presets::by_name(name) {
            Some(ir) => (ir.yarn_params(), ir.draft()),
            None => {
                return Err(SceneError::bad_value(
                    p.loc_of("preset"),
                    "preset",
                    name,
                    "cotton, three-ply, cotton-denim, silk-charmeuse, cotton-twill, wool-gabardine, polyester-lining or silk-shantung",
                ))
            }
        },
    };
    let draft = match p.string_opt("draft")? {
        Some(s) if s.to_ascii_lowercase().ends_with(".wif") => {
            let path = p.path("draft")?.unwrap_or_default();
            if !path.is_file() {
                return Err(SceneError::missing_file(p.loc_of("draft"), path));
            }
            fabric::load_draft(&path.to_string_lossy()).map_err(|e| {
                SceneError::invalid(p.loc_of("draft"), format!("{e}: {}", error_chain(&e)))
            })?
        }
        Some(s) => Draft::parse_spec(&s).map_err(|e| {
            SceneError::bad_value(
                p.loc_of("draft"),
                "draft",
                s.clone(),
                format!("a weave spec or a .wif file ({e})"),
            )
        })?,
        None => match preset_draft {
            Some(d) => d,
            None => Draft::parse_spec("plain")
                .map_err(|e| SceneError::invalid(p.loc_of("draft"), e.to_string()))?,
        },
    };

    // yarn geometry, per system
    let deg = |v: [f32; 2]| [v[0].to_radians(), v[1].to_radians()];
    let pre = |f: fn(&SystemParams) -> f32| [f(&yp.warp), f(&yp.weft)];
    let width = sys_float(p, "width", pre(|s| s.width))?;
    let spacing = sys_float(p, "spacing", pre(|s| s.spacing))?;
    let u_max = deg(sys_float(p, "u_max", pre(|s| s.u_max.to_degrees()))?);
    let psi = deg(sys_float(p, "psi", pre(|s| s.psi.to_degrees()))?);
    let height_scale = sys_float(p, "height_scale", pre(|s| s.height_scale))?;
    let sliding = sys_float(p, "sliding", pre(|s| s.sliding))?;
    let sliding_wl = sys_float(p, "sliding_wavelength", pre(|s| s.sliding_wavelength))?;
    for (i, sys) in [&mut yp.warp, &mut yp.weft].into_iter().enumerate() {
        let prefix = ["warp_", "weft_"][i];
        let plies = match p
            .int_opt(&format!("{prefix}plies"))?
            .or(p.int_opt("plies")?)
        {
            Some(n) if (1..=8).contains(&n) => n as u32,
            Some(n) => {
                let name = if p.has(&format!("{prefix}plies")) {
                    format!("{prefix}plies")
                } else {
                    "plies".into()
                };
                return Err(SceneError::bad_value(
                    p.loc_of(&name),
                    name,
                    n.to_string(),
                    "an integer in 1..=8",
                ));
            }
            None => sys.plies,
        };
        // the preset's helix angle, recovered from its speed (0 for one ply)
        let preset_angle = (sys.helix_speed * sys.ply_offset()).atan().to_degrees();
        let ply_radius = p
            .float_opt(&format!("{prefix}ply_radius"))?
            .or(p.float_opt("ply_radius")?)
            .or(sys.ply_radius);
        *sys = SystemParams {
            width: width[i],
            spacing: spacing[i],
            u_max: u_max[i],
            psi: psi[i],
            plies,
            ply_radius,
            height_scale: height_scale[i],
            sliding: sliding[i],
            sliding_wavelength: sliding_wl[i],
            ..*sys
        };
        let angle = p
            .float_opt(&format!("{prefix}helix_angle"))?
            .or(p.float_opt("helix_angle")?)
            .unwrap_or(preset_angle);
        if !(angle.abs() < 90.0) {
            let name = if p.has(&format!("{prefix}helix_angle")) {
                format!("{prefix}helix_angle")
            } else {
                "helix_angle".into()
            };
            return Err(SceneError::bad_value(
                p.loc_of(&name),
                name,
                angle.to_string(),
                "degrees in (-90, 90)",
            ));
        }
        *sys = sys.with_helix_angle(angle.to_radians());
    }

    // tiling, flyaways, seed
    let repeat = |name: &str| -> Result<u32, SceneError> {
        let r = p.int(name, 1)?;
        if !(1..=65536).contains(&r) {
            return Err(SceneError::bad_value(
                p.loc_of(name),
                name,
                r.to_string(),
                "an integer in 1..=65536",
            ));
        }
        Ok(r as u32)
    };
    yp.repeats_u = repeat("repeat_u")?;
    yp.repeats_v = repeat("repeat_v")?;
    let seed = p.int("seed", 0)?;
    if !(0..=i64::from(u32::MAX)).contains(&seed) {
        return Err(SceneError::bad_value(
            p.loc_of("seed"),
            "seed",
            seed.to_string(),
            "an integer in 0..=4294967295",
        ));
    }
    yp.seed = seed as u32;
    let f = &mut yp.flyaway;
    f.density = p.float("flyaway_density", f.density)?;
    f.length = p.float("flyaway_length", f.length)?;
    f.fibre_width = p.float("flyaway_width", f.fibre_width)?;
    f.theta_max = p
        .float("flyaway_theta_max", f.theta_max.to_degrees())?
        .to_radians();
    let model = WovenModel::new(&draft, &yp).map_err(|e| woven_err(p, e))?;

    // UV transform: scale and translation only (tangents are taken along dp/du)
    let m = uv_transform(p.transform("to_uv")?);
    if m.x_axis.y.abs() > 1e-6 || m.y_axis.x.abs() > 1e-6 || m.x_axis.x <= 0.0 || m.y_axis.y <= 0.0
    {
        return Err(SceneError::invalid(p.loc_of("to_uv"), "fabric: to_uv must be a positive scale and a translation (no rotation, shear or mirror); rotate the mesh UVs instead"));
    }
    let (uv_scale, uv_offset) = (
        Vec2::new(m.x_axis.x, m.y_axis.y),
        Vec2::new(m.z_axis.x, m.z_axis.y),
    );

    // optics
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
    let mut sys_albedo = |name: &str| -> Result<Texture, SceneError> {
        if p.has(name) {
            if yarn_colors.is_some() {
                return Err(SceneError::invalid(
                    p.loc_of(name),
                    "fabric: per-system albedo conflicts with albedo = \"yarn\"",
                ));
            }
            color_param(b, p, name, Rgb::splat(0.8))
        } else {
            Ok(base.clone())
        }
    };
    let albedos = [sys_albedo("warp_albedo")?, sys_albedo("weft_albedo")?];
    let alpha = sys_float(p, "alpha", [0.3; 2])?;
    let thickness = sys_float(p, "thickness", [2.0; 2])?;
    let mut optics = Vec::with_capacity(2);
    for (i, albedo) in albedos.into_iter().enumerate() {
        let prefix = ["warp_", "weft_"][i];
        let name = |s: &str| {
            if p.has(&format!("{prefix}{s}")) {
                format!("{prefix}{s}")
            } else {
                s.to_string()
            }
        };
        Layer::fiber(Vec3::X, alpha[i], thickness[i], Rgb::splat(0.5)).map_err(|e| {
            let n = match &e {
                SpongeCakeError::Invalid {
                    param: "thickness", ..
                } => name("thickness"),
                _ => name("alpha"),
            };
            sc_err(p, &n, e)
        })?;
        optics.push(SystemOptics {
            albedo,
            alpha: alpha[i],
            thickness: thickness[i],
        });
    }
    let weft = optics.pop().unwrap_or_else(|| unreachable!());
    let warp = optics.pop().unwrap_or_else(|| unreachable!());
    let albedo_exponent = p.float("albedo_exponent", 1.0)?;
    if !(albedo_exponent > 0.0 && albedo_exponent <= 1.0) {
        return Err(SceneError::bad_value(
            p.loc_of("albedo_exponent"),
            "albedo_exponent",
            albedo_exponent.to_string(),
            "a number in (0, 1]",
        ));
    }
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
        sc_err(p, n, e)
    })?;
    let options = options(p)?;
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
    if !(0.0..=1.0).contains(&normal_weight) {
        return Err(SceneError::bad_value(
            p.loc_of("normal_weight"),
            "normal_weight",
            normal_weight.to_string(),
            "a number in [0, 1]",
        ));
    }
    let diffuse = (kd_r.max_element() > 0.0 || kd_t.max_element() > 0.0).then_some(DiffuseOptics {
        reflectance: kd_r,
        transmittance: kd_t,
        normal_weight,
    });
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
    let mut material = FabricMaterial {
        model,
        uv_scale,
        uv_offset,
        optics: [warp, weft],
        yarn_colors,
        albedo_exponent,
        flyaway,
        options,
        diffuse,
        reflectance: None,
    };
    if reflectance {
        material.reflectance = Some(ReflectanceMap::measure(&material));
    }
    Ok(Material::Fabric(Box::new(material)))
}

/// The causes of an error, joined.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut out = Vec::new();
    let mut s = e.source();
    while let Some(c) = s {
        out.push(c.to_string());
        s = c.source();
    }
    out.join(": ")
}
