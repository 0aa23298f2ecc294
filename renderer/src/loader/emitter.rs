//! `<emitter>`: the family table. Each emitter reads its own parameters
//! (`from_props` in its file under [`crate::emitter`]); `area` only inside
//! a `<shape>`, every other one only at the top level.

use super::Builder;
use crate::emitter::{AreaLight, Constant, Directional, Emitter, Envmap, Point, Spot};
use crate::error::SceneError;
use crate::xml::{Node, Props};
use std::sync::Arc;

/// A top-level emitter's constructor.
type Constructor = fn(&mut Builder, &Props) -> Result<Emitter, SceneError>;

/// Name → constructor of the emitters outside shapes.
const PLUGINS: &[(&str, Constructor)] = &[
    ("point", |_, p| Ok(Emitter::Point(Point::from_props(p)?))),
    ("constant", |_, p| {
        Ok(Emitter::Constant(Constant::from_props(p)?))
    }),
    ("envmap", |b, p| {
        Ok(Emitter::Envmap(Arc::new(Envmap::from_props(b, p)?)))
    }),
    ("spot", |b, p| {
        Ok(Emitter::Spot(Box::new(Spot::from_props(b, p)?)))
    }),
    ("directional", |_, p| {
        Ok(Emitter::Directional(Directional::from_props(p)?))
    }),
];

/// Parameters of Mitsuba's emitters that are accepted and ignored (with a warning).
const IGNORED: &[&str] = &["sampling_weight"];

/// Builds the `<emitter>` `node`; `shape` is the index of the shape it is nested in.
pub(crate) fn build(
    b: &mut Builder,
    node: &Node,
    shape: Option<u32>,
) -> Result<Emitter, SceneError> {
    let p = Props::new(node);
    let e = match (node.plugin.as_str(), shape) {
        ("area", Some(shape)) => Emitter::Area(AreaLight::from_props(b, &p, shape)?),
        ("area", None) => {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "an area emitter must be nested inside a <shape>",
            ))
        }
        (other, Some(_)) => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "emitter inside a shape",
                other,
                &["area"],
            ))
        }
        (other, None) => match PLUGINS.iter().find(|(n, _)| *n == other) {
            Some((_, construct)) => construct(b, &p)?,
            None => {
                let mut names: Vec<&str> = PLUGINS.iter().map(|(n, _)| *n).collect();
                names.push("area (inside a shape)");
                return Err(SceneError::unknown_plugin(
                    node.loc.clone(),
                    "emitter",
                    other,
                    &names,
                ));
            }
        },
    };
    p.finish(IGNORED, &mut b.warnings)?;
    Ok(e)
}
