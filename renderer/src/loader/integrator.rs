//! `<integrator>`: `path` and `direct`.

use super::Builder;
use crate::error::SceneError;
use crate::integrator::{Direct, Integrator, Path};
use crate::xml::{Node, Props};

/// Mitsuba's default when a scene names no integrator: `path` with defaults.
pub(crate) fn default_integrator() -> Integrator {
    Integrator::Path(Path {
        max_depth: u32::MAX,
        rr_depth: 5,
        hide_emitters: false,
    })
}

fn count(p: &Props, name: &str, default: i64) -> Result<u32, SceneError> {
    let v = p.int(name, default)?;
    if v < 0 || v > u32::MAX as i64 {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a non-negative integer",
        ));
    }
    Ok(v as u32)
}

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Integrator, SceneError> {
    let p = Props::new(node);
    let integrator = match node.plugin.as_str() {
        "path" => {
            let max_depth = p.int("max_depth", -1)?;
            if max_depth < -1 {
                return Err(SceneError::bad_value(
                    p.loc_of("max_depth"),
                    "max_depth",
                    max_depth.to_string(),
                    "-1 (unbounded) or a depth ≥ 0",
                ));
            }
            let rr = p.int("rr_depth", 5)?;
            if rr <= 0 {
                return Err(SceneError::bad_value(
                    p.loc_of("rr_depth"),
                    "rr_depth",
                    rr.to_string(),
                    "a depth > 0",
                ));
            }
            Integrator::Path(Path {
                max_depth: if max_depth < 0 {
                    u32::MAX
                } else {
                    max_depth as u32
                },
                rr_depth: rr as u32,
                hide_emitters: p.bool("hide_emitters", false)?,
            })
        }
        "direct" => {
            if p.has("shading_samples") && (p.has("emitter_samples") || p.has("bsdf_samples")) {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "give either shading_samples or emitter_samples/bsdf_samples, not both",
                ));
            }
            let shading = count(&p, "shading_samples", 1)?;
            let e = count(&p, "emitter_samples", shading as i64)?;
            let s = count(&p, "bsdf_samples", shading as i64)?;
            if e + s == 0 {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "direct needs at least one emitter or BSDF sample",
                ));
            }
            Integrator::Direct(Direct {
                emitter_samples: e,
                bsdf_samples: s,
                hide_emitters: p.bool("hide_emitters", false)?,
            })
        }
        other => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "integrator",
                other,
                &["path", "direct"],
            ))
        }
    };
    p.finish(
        &["samples_per_pass", "timeout", "block_size"],
        &mut b.warnings,
    )?;
    Ok(integrator)
}
