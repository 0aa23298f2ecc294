//! `<shape type="shapegroup">`: shapes defined once, rendered only through
//! [`instance`](super::instance)s (Mitsuba 3.9.1 `shapegroup`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | (nested) | `shape` | — | one or more shapes to instance, each with its own `to_world` and BSDF |
//!
//! A shape group is a definition: its shapes are not part of the scene on
//! their own. Each `instance` that references the group (by `id`) adds
//! copies of them, moved by the instance's `to_world`. Rules (as Mitsuba
//! 3.9.1's `ShapeGroup` constructor enforces them, errors here too):
//! a group holds only shapes (no `<bsdf>` or other object of its own); no
//! shapegroup inside a shapegroup; no `instance` inside a shapegroup (no
//! instances of instances); no shape with an `<emitter>` (Mitsuba:
//! "Instancing of emitters is not supported"). A group nobody instances
//! is still built, so its errors are reported, and renders nothing.
//!
//! The group is built once (meshes read once, BSDFs shared by every copy);
//! the instances are flattened into the scene's one BVH, see
//! [`instance`](super::instance) for the memory this takes and its bound.
//!
//! ```xml
//! <shape type="shapegroup" id="tree">
//!     <shape type="obj"><string name="filename" value="trunk.obj"/><bsdf type="diffuse"/></shape>
//!     <shape type="sphere"><point name="center" x="0" y="2" z="0"/><float name="radius" value="0.8"/></shape>
//! </shape>
//! <shape type="instance"><ref id="tree"/><transform name="to_world"><translate x="3"/></transform></shape>
//! ```

use super::{shape, Builder};
use crate::error::SceneError;
use crate::geometry::Shape;
use crate::scene::ShapeInfo;
use crate::xml::{Node, Props};
use std::sync::Arc;

/// A built shape group: its shapes in the group's own space.
#[derive(Debug)]
pub(crate) struct ShapeGroup {
    /// The shapes with their materials (no emitters).
    pub shapes: Vec<(Shape, ShapeInfo)>,
    /// Vertices over all meshes of the group.
    pub vertices: u64,
    /// BVH primitives over all shapes (triangles; 1 per sphere or disk).
    pub primitives: u64,
    /// Whether any shape is a triangle mesh.
    pub has_mesh: bool,
}

/// The shape group `node`, built once per node (every reference shares it).
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Arc<ShapeGroup>, SceneError> {
    let key = node as *const Node;
    if let Some(g) = b.groups.get(&key) {
        return Ok(g.clone());
    }
    let p = Props::new(node);
    for c in &node.children {
        if c.node.tag != "shape" {
            return Err(SceneError::invalid(
                c.loc.clone(),
                format!(
                    "a shapegroup holds only shapes, found a <{} type=\"{}\"> \
                     (give the BSDF to the shapes inside the group)",
                    c.node.tag, c.node.plugin
                ),
            ));
        }
    }
    let mut group = ShapeGroup {
        shapes: Vec::new(),
        vertices: 0,
        primitives: 0,
        has_mesh: false,
    };
    for child in p.children_of("shape") {
        match child.plugin.as_str() {
            "shapegroup" => {
                return Err(SceneError::invalid(
                    child.loc.clone(),
                    "a shapegroup cannot hold another shapegroup (Mitsuba: nested ShapeGroup \
                     is not permitted)",
                ))
            }
            "instance" => {
                return Err(SceneError::invalid(
                    child.loc.clone(),
                    "a shapegroup cannot hold an instance: instances of instances are not \
                     permitted (as in Mitsuba); instance the shapes' own group instead",
                ))
            }
            _ => {}
        }
        if let Some(e) = Props::new(child).children_of("emitter").first() {
            return Err(SceneError::invalid(
                e.loc.clone(),
                "a shape in a shapegroup cannot have an <emitter> (Mitsuba: instancing of \
                 emitters is not supported); declare emitting shapes outside the group",
            ));
        }
        let (s, info) = shape::build_one(b, child)?;
        if let Shape::Mesh(m) = &s {
            group.vertices += m.positions.len() as u64;
            group.has_mesh = true;
        }
        group.primitives += s.primitive_count() as u64;
        group.shapes.push((s, info));
    }
    p.finish(&[], &mut b.warnings)?;
    let g = Arc::new(group);
    b.groups.insert(key, g.clone());
    Ok(g)
}
