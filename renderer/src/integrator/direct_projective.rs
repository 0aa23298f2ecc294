//! Direct illumination with projective sampling (Mitsuba `direct_projective`)
//! in a forward render: Mitsuba 3.9.1's `DirectProjectiveIntegrator.sample`
//! in primal mode is one emitter sample and one BSDF sample per camera hit,
//! combined with the power heuristic, plus the emission seen directly (unless
//! `hide_emitters`): the estimator of [`super::Direct`] with
//! `emitter_samples = bsdf_samples = 1`, which is what it loads as. The
//! projective-sampling parameters only shape gradients (Zhang et al. 2023,
//! "Projective Sampling for Differentiable Rendering of Geometry"); they are
//! read (a misspelt or mistyped one is still an error) and do nothing here.
//! Like Mitsuba's, the integrator exists only in its AD variants
//! (`llvm_ad_rgb`, `cuda_ad_rgb`); `scalar_rgb` does not know it.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `hide_emitters` | boolean | false | camera rays pass through area lights |
//! | `sppc`, `sppp`, `sppi` | integer | — | gradient sample counts (no effect here) |
//! | `guiding` | string | `octree` | `none`, `grid` or `octree` (no effect here) |
//! | `guiding_proj` | boolean | true | (no effect here) |
//! | `guiding_rounds` | integer | 1 | (no effect here) |
//! | `project_seed` | string | `both` | `both`, `bsdf` or `emitter` (no effect here) |
//! | `max_depth`, `rr_depth` | integer | — | overridden by the integrator itself (2 and 2) |
//!
//! Reference: Mitsuba 3 `src/python/python/ad/integrators/direct_projective.py`.
//!
//! ```xml
//! <integrator type="direct_projective"/>
//! ```

use super::{shadow_crossings, Direct};
use crate::error::SceneError;
use crate::xml::Props;

/// `<integrator type="direct_projective">`: the [`Direct`] it renders as.
pub(crate) fn from_props(p: &Props) -> Result<Direct, SceneError> {
    for name in [
        "sppc",
        "sppp",
        "sppi",
        "guiding_rounds",
        "max_depth",
        "rr_depth",
    ] {
        p.int_opt(name)?;
    }
    p.bool("guiding_proj", true)?;
    for (name, default, allowed) in [
        ("guiding", "octree", &["none", "grid", "octree"][..]),
        ("project_seed", "both", &["both", "bsdf", "emitter"][..]),
    ] {
        let v = p.string(name, default)?;
        if !allowed.contains(&v.as_str()) {
            return Err(SceneError::bad_value(
                p.loc_of(name),
                name,
                v,
                &format!("one of {}", allowed.join(", ")),
            ));
        }
    }
    Ok(Direct {
        emitter_samples: 1,
        bsdf_samples: 1,
        hide_emitters: p.bool("hide_emitters", false)?,
        shadow_crossings: shadow_crossings(p)?,
    })
}

#[cfg(test)]
mod tests {
    use crate::integrator::Integrator;
    use crate::loader::load_test_scene;

    /// It loads as `direct` with one emitter and one BSDF sample; its
    /// gradient-only parameters are read and checked.
    #[test]
    fn loads_as_direct() {
        let s = load_test_scene(r#"<integrator type="direct_projective"><integer name="sppc" value="4"/><string name="guiding" value="grid"/><boolean name="hide_emitters" value="true"/></integrator>"#).unwrap();
        match s.scene.integrator {
            Integrator::Direct(d) => {
                assert!(d.emitter_samples == 1 && d.bsdf_samples == 1 && d.hide_emitters)
            }
            other => panic!("{other:?}"),
        }
        for (bad, expect) in [
            (
                r#"<integrator type="direct_projective"><string name="guiding" value="kd"/></integrator>"#,
                "octree",
            ),
            (
                r#"<integrator type="direct_projective"><float name="sppc" value="1.5"/></integrator>"#,
                "sppc",
            ),
            (
                r#"<integrator type="direct_projective"><integer name="emitter_samples" value="2"/></integrator>"#,
                "emitter_samples",
            ),
        ] {
            let e = load_test_scene(bad).err().expect("an error").to_string();
            assert!(e.contains(expect) && e.contains("test.xml:"), "{bad}: {e}");
        }
    }
}
