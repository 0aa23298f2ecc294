//! `<integrator>`: the family table. Each integrator reads its own
//! parameters (`from_props` in its file under [`crate::integrator`]).

use super::{lookup, Builder};
use crate::error::SceneError;
use crate::integrator::{Direct, Integrator, Path};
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
