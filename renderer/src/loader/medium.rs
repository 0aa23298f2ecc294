//! `<medium>` and `<phase>`: the family tables. Each plugin reads its own
//! parameters (`from_props` in [`crate::medium`] and [`crate::phase`]).
//! A medium node is built once and shared by every shape and sensor that
//! refers to it.

use super::{lookup, Builder};
use crate::error::SceneError;
use crate::medium::{Homogeneous, Medium};
use crate::phase::{AnyPhase, HenyeyGreenstein, Isotropic};
use crate::xml::{Node, Props};

/// A medium's constructor, given its phase function (if one is nested).
type MediumConstructor = fn(&mut Builder, &Props, Option<AnyPhase>) -> Result<Medium, SceneError>;

/// Name → constructor.
const MEDIA: &[(&str, MediumConstructor)] = &[("homogeneous", |b, p, phase| {
    Ok(Medium::Homogeneous(Homogeneous::from_props(
        p,
        phase,
        &mut b.warnings,
    )?))
})];

/// A phase function's constructor.
type PhaseConstructor = fn(&Props) -> Result<AnyPhase, SceneError>;

/// Name → constructor.
const PHASES: &[(&str, PhaseConstructor)] = &[
    ("isotropic", |_| Ok(AnyPhase::Isotropic(Isotropic))),
    ("hg", |p| {
        Ok(AnyPhase::HenyeyGreenstein(HenyeyGreenstein::from_props(p)?))
    }),
];

/// The index in the scene's media of the `<medium>` `node`, built once per node.
pub(crate) fn medium_index(b: &mut Builder, node: &Node) -> Result<u32, SceneError> {
    let key = node as *const Node;
    if let Some(&i) = b.medium_ids.get(&key) {
        return Ok(i);
    }
    let p = Props::new(node);
    let construct = lookup(MEDIA, node, "medium")?;
    let phases = p.children_of("phase");
    if let Some(extra) = phases.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            "a medium has at most one <phase> (as in Mitsuba)",
        ));
    }
    let phase = match phases.first() {
        Some(n) => Some(phase(b, n)?),
        None => None,
    };
    let m = construct(b, &p, phase)?;
    p.finish(&[], &mut b.warnings)?;
    let i = b.media.len() as u32;
    b.media.push(m);
    b.medium_ids.insert(key, i);
    Ok(i)
}

/// Builds the `<phase>` `node`.
pub(crate) fn phase(b: &mut Builder, node: &Node) -> Result<AnyPhase, SceneError> {
    let p = Props::new(node);
    let construct = lookup(PHASES, node, "phase")?;
    let phase = construct(&p)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(phase)
}

/// The medium bound to `name` in a shape (`interior`, `exterior`), if any.
pub(crate) fn named(b: &mut Builder, p: &Props, name: &str) -> Result<Option<u32>, SceneError> {
    match p.named_child(name) {
        Some(n) if n.tag == "medium" => Ok(Some(medium_index(b, n)?)),
        Some(n) => Err(SceneError::invalid(
            p.loc_of(name),
            format!(
                "\"{name}\" must be a <medium>, not a <{} type=\"{}\">",
                n.tag, n.plugin
            ),
        )),
        None => Ok(None),
    }
}
