//! `<sensor>` with its `<film>`, `<rfilter>` and `<sampler>`.

use super::Builder;
use crate::camera::perspective::{x_fov, FovAxis};
use crate::camera::{Camera, Perspective};
use crate::error::SceneError;
use crate::film::{Film, Filter};
use crate::scene::SamplerSettings;
use crate::xml::{Node, Props};
use glam::{Mat4, Vec2, Vec3};

pub(crate) struct Sensor {
    pub camera: Camera,
    pub film: Film,
    pub sampler: SamplerSettings,
}

fn positive(p: &Props, name: &str, default: f32) -> Result<f32, SceneError> {
    let v = p.float(name, default)?;
    if !(v > 0.0) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a positive number",
        ));
    }
    Ok(v)
}

fn single<'a>(p: &Props<'a>, tag: &str) -> Result<Option<&'a Node>, SceneError> {
    let v = p.children_of(tag);
    if let Some(extra) = v.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            format!("more than one <{tag}>"),
        ));
    }
    Ok(v.first().copied())
}

fn check_rigid(m: Mat4, p: &Props) -> Result<(), SceneError> {
    for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
        let l = m.transform_vector3(axis).length();
        if (l - 1.0).abs() > 1e-3 {
            return Err(SceneError::invalid(
                p.loc_of("to_world"),
                "the sensor's to_world must not scale (expected a rotation and translation)",
            ));
        }
    }
    Ok(())
}

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Sensor, SceneError> {
    let p = Props::new(node);
    let film = match single(&p, "film")? {
        Some(n) => film(b, n)?,
        None => Film {
            width: 768,
            height: 576,
            crop_offset: (0, 0),
            crop_size: (768, 576),
            filter: Filter::default(),
        },
    };
    let sampler = match single(&p, "sampler")? {
        Some(n) => sampler(b, n)?,
        None => SamplerSettings { spp: 4, seed: 0 },
    };
    let camera = match node.plugin.as_str() {
        "perspective" => {
            let to_world = p.transform("to_world")?;
            check_rigid(to_world, &p)?;
            let (w, h) = (film.width as f32, film.height as f32);
            let axis_name = p.string("fov_axis", "x")?;
            let axis = FovAxis::parse(&axis_name).ok_or_else(|| {
                SceneError::bad_value(
                    p.loc_of("fov_axis"),
                    "fov_axis",
                    axis_name.clone(),
                    "one of x, y, diagonal, smaller, larger",
                )
            })?;
            let fov = match (p.float_opt("fov")?, p.string_opt("focal_length")?) {
                (Some(_), Some(_)) => {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        "give either fov or focal_length, not both",
                    ))
                }
                (Some(f), None) => {
                    if !(f > 0.0 && f < 180.0) {
                        return Err(SceneError::bad_value(
                            p.loc_of("fov"),
                            "fov",
                            f.to_string(),
                            "an angle in (0, 180) degrees",
                        ));
                    }
                    x_fov(f, axis, w, h)
                }
                (None, focal) => {
                    let text = focal.unwrap_or_else(|| "50mm".into());
                    let mm: f32 =
                        text.trim()
                            .trim_end_matches("mm")
                            .trim()
                            .parse()
                            .map_err(|_| {
                                SceneError::bad_value(
                                    p.loc_of("focal_length"),
                                    "focal_length",
                                    text.clone(),
                                    "a length such as \"50mm\"",
                                )
                            })?;
                    if !(mm > 0.0) {
                        return Err(SceneError::bad_value(
                            p.loc_of("focal_length"),
                            "focal_length",
                            text,
                            "a positive length",
                        ));
                    }
                    // 35 mm film equivalent: the diagonal of 36 × 24 mm.
                    let diag = (36.0f32 * 36.0 + 24.0 * 24.0).sqrt();
                    x_fov(
                        2.0 * (diag / (2.0 * mm)).atan().to_degrees(),
                        FovAxis::Diagonal,
                        w,
                        h,
                    )
                }
            };
            let near = positive(&p, "near_clip", 0.01)?;
            let far = positive(&p, "far_clip", 10000.0)?;
            if far <= near {
                return Err(SceneError::invalid(
                    p.loc_of("far_clip"),
                    "far_clip must be larger than near_clip",
                ));
            }
            for name in ["principal_point_offset_x", "principal_point_offset_y"] {
                if p.float(name, 0.0)? != 0.0 {
                    return Err(SceneError::invalid(
                        p.loc_of(name),
                        format!("{name} other than 0 is not supported"),
                    ));
                }
            }
            Camera::Perspective(Perspective::new(to_world, fov, Vec2::new(w, h), near, far))
        }
        other => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "sensor",
                other,
                &["perspective"],
            ))
        }
    };
    p.finish(
        &["focus_distance", "shutter_open", "shutter_close", "srf"],
        &mut b.warnings,
    )?;
    Ok(Sensor {
        camera,
        film,
        sampler,
    })
}

fn dimension(p: &Props, name: &str, default: i64) -> Result<u32, SceneError> {
    let v = p.int(name, default)?;
    if !(0..=1 << 16).contains(&v) {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a pixel count between 0 and 65536",
        ));
    }
    Ok(v as u32)
}

fn film(b: &mut Builder, node: &Node) -> Result<Film, SceneError> {
    let p = Props::new(node);
    if node.plugin != "hdrfilm" {
        return Err(SceneError::unknown_plugin(
            node.loc.clone(),
            "film",
            node.plugin.clone(),
            &["hdrfilm"],
        ));
    }
    let width = dimension(&p, "width", 768)?;
    let height = dimension(&p, "height", 576)?;
    if width == 0 || height == 0 {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "the film must be at least 1×1 pixels",
        ));
    }
    let ox = dimension(&p, "crop_offset_x", 0)?;
    let oy = dimension(&p, "crop_offset_y", 0)?;
    let cw = dimension(&p, "crop_width", width.saturating_sub(ox) as i64)?;
    let ch = dimension(&p, "crop_height", height.saturating_sub(oy) as i64)?;
    if cw == 0 || ch == 0 || ox + cw > width || oy + ch > height {
        return Err(SceneError::invalid(
            node.loc.clone(),
            format!("the crop window {cw}×{ch} at ({ox}, {oy}) does not fit in the {width}×{height} film"),
        ));
    }
    for (name, allowed) in [
        (
            "pixel_format",
            &["rgb", "rgba", "luminance", "luminance_alpha", "xyz", "xyza"][..],
        ),
        ("component_format", &["float16", "float32", "uint32"][..]),
        ("file_format", &["openexr", "exr", "rgbe", "pfm"][..]),
    ] {
        if let Some(v) = p.string_opt(name)? {
            if !allowed.contains(&v.to_ascii_lowercase().as_str()) {
                return Err(SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    v,
                    format!("one of {}", allowed.join(", ")),
                ));
            }
        }
    }
    if p.bool("sample_border", false)? {
        return Err(SceneError::invalid(
            p.loc_of("sample_border"),
            "sample_border = true is not supported",
        ));
    }
    let filters = p.children_of("rfilter");
    if let Some(extra) = filters.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            "more than one <rfilter>",
        ));
    }
    let filter = match filters.first() {
        Some(n) => rfilter(b, n)?,
        None => Filter::default(),
    };
    p.finish(&["banner", "high_quality_edges"], &mut b.warnings)?;
    Ok(Film {
        width,
        height,
        crop_offset: (ox, oy),
        crop_size: (cw, ch),
        filter,
    })
}

fn rfilter(b: &mut Builder, node: &Node) -> Result<Filter, SceneError> {
    let p = Props::new(node);
    let f = match node.plugin.as_str() {
        "box" => Filter::Box {
            radius: positive(&p, "radius", 0.5)?,
        },
        "tent" => Filter::Tent {
            radius: positive(&p, "radius", 1.0)?,
        },
        "gaussian" => Filter::Gaussian {
            stddev: positive(&p, "stddev", 0.5)?,
        },
        other => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "rfilter",
                other,
                &["box", "tent", "gaussian"],
            ))
        }
    };
    if f.radius() > 15.0 {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "filter radius above 15 pixels is not supported",
        ));
    }
    p.finish(&[], &mut b.warnings)?;
    Ok(f)
}

fn sampler(b: &mut Builder, node: &Node) -> Result<SamplerSettings, SceneError> {
    let p = Props::new(node);
    if node.plugin != "independent" {
        return Err(SceneError::unknown_plugin(
            node.loc.clone(),
            "sampler",
            node.plugin.clone(),
            &["independent"],
        ));
    }
    let spp = p.int("sample_count", 4)?;
    if !(1..=1 << 24).contains(&spp) {
        return Err(SceneError::bad_value(
            p.loc_of("sample_count"),
            "sample_count",
            spp.to_string(),
            "a count between 1 and 16777216",
        ));
    }
    let seed = p.int("seed", 0)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(SamplerSettings {
        spp: spp as u32,
        seed: seed as u64,
    })
}
