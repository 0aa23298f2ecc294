//! `<shape>`: the family table. Every shape reads its own parameters
//! (`from_props` in its file: [`crate::meshio`] for `obj`, `ply`, `serialized` and `gltf`
//! (ours; Mitsuba 3 has no glTF shape), [`crate::geometry`] for
//! `rectangle`, `cube`, `disk`, `sphere`, `cylinder`, `linearcurve` and `bsplinecurve`); the family reads what they
//! share: `to_world`, `flip_normals`, an optional nested `<bsdf>`
//! (default: diffuse 0.5, or black when the shape emits) and
//! `<emitter type="area">`, and the `interior` and `exterior`
//! `<medium>` ([`crate::medium`]). `shapegroup` and `instance` are dispatched to
//! their own files ([`super::shapegroup`], [`super::instance`]).

use super::{emitter, lookup, Builder};
use crate::bsdf::{DiffuseMaterial, Material};
use crate::error::SceneError;
use crate::geometry::{
    bsplinecurve, cylinder::Cylinder, disk::Disk, linearcurve, primitives, sphere::Sphere, Shape,
};
use crate::meshio;
use crate::scene::ShapeInfo;
use crate::texture::Texture;
use crate::xml::{Node, Props};
use glam::{Mat4, Vec3};

/// A shape plugin's constructor, given `to_world` and `flip_normals`.
type Constructor = fn(&Props, Mat4, bool) -> Result<Shape, SceneError>;

/// Name → constructor.
const PLUGINS: &[(&str, Constructor)] = &[
    ("obj", meshio::obj::from_props),
    ("ply", meshio::ply::from_props),
    ("serialized", meshio::serialized::from_props),
    ("gltf", meshio::gltf::from_props),
    ("rectangle", primitives::rectangle_from_props),
    ("cube", primitives::cube_from_props),
    ("disk", |p, m, f| {
        Ok(Shape::Disk(Disk::from_props(p, m, f)?))
    }),
    ("sphere", |p, m, f| {
        Ok(Shape::Sphere(Sphere::from_props(p, m, f)?))
    }),
    ("cylinder", |p, m, f| {
        Ok(Shape::Cylinder(Cylinder::from_props(p, m, f)?))
    }),
    ("linearcurve", |p, m, f| {
        Ok(Shape::LinearCurve(linearcurve::from_props(p, m, f)?))
    }),
    ("bsplinecurve", |p, m, f| {
        Ok(Shape::BSplineCurve(bsplinecurve::from_props(p, m, f)?))
    }),
];

/// Refuses a shape reaching farther than [`crate::accel::MAX_COORDINATE`]
/// from the origin in world space.
pub(crate) fn check_extent(shape: &Shape, node: &Node) -> Result<(), SceneError> {
    let max = crate::accel::MAX_COORDINATE;
    for prim in 0..shape.primitive_count() {
        let (lo, hi) = shape.primitive_bounds(prim);
        let far = lo.abs().max(hi.abs()).max_element();
        if !(far <= max) {
            return Err(SceneError::invalid(
                node.loc.clone(),
                format!(
                    "the shape reaches {far:e} from the origin in world space (primitive {prim}); \
                     coordinates must lie within ±{max:e}"
                ),
            ));
        }
    }
    Ok(())
}

/// Builds the `<shape>` `node` with its BSDF and area emitter and adds it
/// to the scene; a `shapegroup` is built (and checked) but adds nothing,
/// an `instance` adds its group's shapes.
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<(), SceneError> {
    match node.plugin.as_str() {
        "shapegroup" => super::shapegroup::build(b, node).map(|_| ()),
        "instance" => super::instance::build(b, node),
        _ => {
            let (shape, info) = build_one(b, node)?;
            b.shapes.push(shape);
            b.shape_info.push(info);
            Ok(())
        }
    }
}

/// Builds the ordinary (not `shapegroup` or `instance`) `<shape>` `node`
/// with its BSDF and area emitter, without adding it to the scene; an area
/// emitter is given the index the shape gets when it is pushed next.
pub(crate) fn build_one(b: &mut Builder, node: &Node) -> Result<(Shape, ShapeInfo), SceneError> {
    let p = Props::new(node);
    let to_world = p.transform("to_world")?;
    let flip = p.bool("flip_normals", false)?;
    let construct = lookup(PLUGINS, node, "shape").map_err(|e| match e {
        SceneError::UnknownPlugin { .. } => SceneError::unknown_plugin(
            node.loc.clone(),
            "shape",
            node.plugin.clone(),
            &PLUGINS
                .iter()
                .map(|(n, _)| *n)
                .chain(["shapegroup", "instance"])
                .collect::<Vec<_>>(),
        ),
        e => e,
    })?;
    let shape = construct(&p, to_world, flip)?;
    check_extent(&shape, node)?;
    let bsdfs = p.children_of("bsdf");
    if let Some(extra) = bsdfs.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            "a shape has at most one <bsdf>",
        ));
    }
    let emitters = p.children_of("emitter");
    if let Some(extra) = emitters.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            "a shape has at most one <emitter>",
        ));
    }
    if let (Shape::LinearCurve(_) | Shape::BSplineCurve(_), Some(e)) = (&shape, emitters.first()) {
        return Err(SceneError::invalid(
            e.loc.clone(),
            format!(
                "{} cannot carry an emitter (Mitsuba has no position sampling for curves)",
                node.describe()
            ),
        ));
    }
    let index = b.shapes.len() as u32;
    let emitter = match emitters.first() {
        Some(n) => {
            if n.plugin == "area" {
                if let Some(first) = b.area_owners.get(&(*n as *const Node)) {
                    return Err(SceneError::invalid(
                        node.loc.clone(),
                        format!(
                            "the area emitter{} is already attached to the shape at {first}; \
                             an area emitter lights one shape only (as in Mitsuba: give each \
                             shape its own <emitter>)",
                            n.id.as_ref()
                                .map(|i| format!(" \"{i}\""))
                                .unwrap_or_default()
                        ),
                    ));
                }
                b.area_owners.insert(*n as *const Node, node.loc.clone());
            }
            let e = emitter::build(b, n, Some(index))?;
            Some(b.add_emitter(e, n)?)
        }
        None => None,
    };
    let material = match bsdfs.first() {
        Some(n) => b.material_index(n)?,
        None => {
            let grey = if emitter.is_some() { 0.0 } else { 0.5 };
            b.add_material(Material::Diffuse(DiffuseMaterial {
                reflectance: Texture::Constant(Vec3::splat(grey)),
            }))
        }
    };
    let interior = super::medium::named(b, &p, "interior")?;
    let exterior = super::medium::named(b, &p, "exterior")?;
    p.finish(&[], &mut b.warnings)?;
    Ok((
        shape,
        ShapeInfo {
            material,
            emitter,
            interior,
            exterior,
        },
    ))
}
