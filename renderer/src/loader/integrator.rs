//! `<integrator>`: the family table. Each integrator reads its own
//! parameters (`from_props` in its file under [`crate::integrator`]).

use super::{lookup, Builder};
use crate::error::SceneError;
use crate::integrator::{Direct, Integrator, Path, VolPath};
use crate::xml::{Node, Props};

/// An integrator's constructor.
type Constructor = fn(&Props) -> Result<Integrator, SceneError>;

/// Name → constructor.
const PLUGINS: &[(&str, Constructor)] = &[
    ("path", |p| Ok(Integrator::Path(Path::from_props(p)?))),
    ("direct", |p| Ok(Integrator::Direct(Direct::from_props(p)?))),
    ("volpath", |p| {
        Ok(Integrator::VolPath(VolPath::from_props(p)?))
    }),
    // volpathmis converges to the same image (both are unbiased): crate::integrator::volpath.
    ("volpathmis", |p| {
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
    })
}

/// Builds the `<integrator>` `node`.
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Integrator, SceneError> {
    let p = Props::new(node);
    let construct = lookup(PLUGINS, node, "integrator")?;
    let integrator = construct(&p)?;
    p.finish(IGNORED, &mut b.warnings)?;
    Ok(integrator)
}
