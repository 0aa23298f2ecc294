//! `<integrator>`: the family table. Each integrator reads its own
//! parameters (`from_props` in its file under [`crate::integrator`]).

use super::{lookup, Builder};
use crate::error::SceneError;
use crate::integrator::{Direct, Integrator, Path, VolPath};
use crate::xml::{Node, Props};

/// An integrator's constructor (wrappers build their nested integrators).
type Constructor = fn(&mut Builder, &Props) -> Result<Integrator, SceneError>;

/// Name → constructor.
const PLUGINS: &[(&str, Constructor)] = &[
    ("path", |_, p| Ok(Integrator::Path(Path::from_props(p)?))),
    ("direct", |_, p| {
        Ok(Integrator::Direct(Direct::from_props(p)?))
    }),
    ("direct_projective", |_, p| {
        Ok(Integrator::Direct(
            crate::integrator::direct_projective::from_props(p)?,
        ))
    }),
    ("moment", crate::integrator::moment::from_props),
    ("aov", crate::integrator::aov::from_props),
    ("volpath", |_, p| {
        Ok(Integrator::VolPath(VolPath::from_props(p)?))
    }),
    // volpathmis converges to the same image (both are unbiased): crate::integrator::volpath.
    ("volpathmis", |_, p| {
        Ok(Integrator::VolPath(VolPath::from_props(p)?))
    }),
];

/// Parameters of Mitsuba's integrators that are accepted and ignored (with a warning).
const IGNORED: &[&str] = &["samples_per_pass", "timeout", "block_size"];

/// Mitsuba's default when a scene names no integrator: `path` with defaults.
pub(crate) fn default_integrator() -> Integrator {
    Integrator::Path(Path {
        max_depth: u32::MAX,
        rr_depth: 5,
        hide_emitters: false,
        shadow_crossings: crate::integrator::DEFAULT_SHADOW_CROSSINGS,
        emitter_sampling: crate::integrator::path::EmitterSampling::One,
    })
}

/// Builds the `<integrator>` `node`.
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Integrator, SceneError> {
    let p = Props::new(node);
    let construct = lookup(PLUGINS, node, "integrator")?;
    let integrator = construct(b, &p)?;
    p.finish(IGNORED, &mut b.warnings)?;
    Ok(integrator)
}

#[cfg(test)]
mod tests {
    use crate::loader::load_test_scene;

    /// A plugin Mitsuba 3.9.1 has only in polarized or spectral variants is
    /// an error that names the variant; an unknown one lists the known ones.
    #[test]
    fn variant_only_plugins_name_their_variant() {
        for (xml, expect) in [
            (
                r#"<integrator type="stokes"><integrator type="path"/></integrator>"#,
                "polarized variant",
            ),
            (
                r#"<shape type="sphere"><bsdf type="measured_polarized"/></shape>"#,
                "spectral variant",
            ),
            (
                r#"<sensor type="perspective"><film type="specfilm"/></sensor>"#,
                "spectral variant",
            ),
        ] {
            let e = load_test_scene(xml).err().expect("an error").to_string();
            assert!(e.contains(expect) && e.contains("test.xml:"), "{xml}: {e}");
        }
        let e = load_test_scene(r#"<integrator type="pathh"/>"#)
            .err()
            .expect("an error")
            .to_string();
        assert!(e.contains("pathh") && e.contains("moment"), "{e}");
    }
}
