//! `<shape>`: `obj`, `ply`, `rectangle`, `cube`, `disk`, `sphere`, each
//! with `to_world`, `flip_normals`, an optional nested `<bsdf>` (default:
//! diffuse 0.5, or black when the shape emits) and `<emitter type="area">`.

use super::{emitter, required_file, Builder};
use crate::error::SceneError;
use crate::geometry::{disk::Disk, primitives, sphere::Sphere, Shape, TriangleMesh};
use crate::material::Material;
use crate::meshio;
use crate::scene::ShapeInfo;
use crate::texture::Texture;
use crate::xml::{Node, Props};
use glam::{Mat4, Vec3};

const PLUGINS: &[&str] = &["obj", "ply", "rectangle", "cube", "disk", "sphere"];

fn finalize(
    mesh: TriangleMesh,
    node: &Node,
    to_world: Mat4,
    face_normals: bool,
    flip: bool,
) -> Result<Shape, SceneError> {
    mesh.finalize(to_world, face_normals, flip)
        .map(Shape::Mesh)
        .map_err(|e| SceneError::invalid(node.loc.clone(), format!("{}: {e}", node.describe())))
}

fn mesh_file(
    p: &Props,
    node: &Node,
    flip_tex_default: bool,
    to_world: Mat4,
    flip: bool,
) -> Result<Shape, SceneError> {
    let path = required_file(p, "filename")?;
    let face_normals = p.bool("face_normals", false)?;
    let flip_tex = p.bool("flip_tex_coords", flip_tex_default)?;
    let mesh = match node.plugin.as_str() {
        "obj" => meshio::obj::read(&path, flip_tex),
        _ => meshio::ply::read(&path, flip_tex),
    }
    .map_err(|e| SceneError::mesh(p.loc_of("filename"), &path, e.0))?;
    mesh.finalize(to_world, face_normals, flip)
        .map(Shape::Mesh)
        .map_err(|e| SceneError::mesh(p.loc_of("filename"), &path, e.to_string()))
}

/// Checks that `m` is a rotation, uniform scale and translation (what an
/// analytic sphere can represent).
fn is_similarity(m: Mat4) -> bool {
    let a = m.transform_vector3(Vec3::X);
    let b = m.transform_vector3(Vec3::Y);
    let c = m.transform_vector3(Vec3::Z);
    let s = a.length();
    let tol = 1e-3 * s;
    (b.length() - s).abs() < tol
        && (c.length() - s).abs() < tol
        && a.dot(b).abs() < tol * s
        && a.dot(c).abs() < tol * s
        && b.dot(c).abs() < tol * s
}

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<(), SceneError> {
    let p = Props::new(node);
    let to_world = p.transform("to_world")?;
    let flip = p.bool("flip_normals", false)?;
    let shape =
        match node.plugin.as_str() {
            "obj" => mesh_file(&p, node, true, to_world, flip)?,
            "ply" => mesh_file(&p, node, false, to_world, flip)?,
            "rectangle" => finalize(primitives::rectangle(), node, to_world, false, flip)?,
            "cube" => finalize(primitives::cube(), node, to_world, false, flip)?,
            "disk" => Shape::Disk(Disk::new(to_world, flip).ok_or_else(|| {
                SceneError::invalid(p.loc_of("to_world"), "the disk's to_world is degenerate")
            })?),
            "sphere" => {
                let center = p.point("center", Vec3::ZERO)?;
                let radius = p.float("radius", 1.0)?;
                if !(radius > 0.0) {
                    return Err(SceneError::bad_value(
                        p.loc_of("radius"),
                        "radius",
                        radius.to_string(),
                        "a positive radius",
                    ));
                }
                if !is_similarity(to_world) {
                    return Err(SceneError::invalid(
                        p.loc_of("to_world"),
                        "a sphere's to_world must be a rotation, uniform scale and translation",
                    ));
                }
                Shape::Sphere(Sphere::new(center, radius, to_world, flip).ok_or_else(|| {
                    SceneError::invalid(node.loc.clone(), "the sphere is degenerate")
                })?)
            }
            other => {
                return Err(SceneError::unknown_plugin(
                    node.loc.clone(),
                    "shape",
                    other,
                    PLUGINS,
                ))
            }
        };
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
    let index = b.shapes.len() as u32;
    let emitter = match emitters.first() {
        Some(n) => {
            let e = emitter::build(b, n, Some(index))?;
            Some(b.add_emitter(e, n)?)
        }
        None => None,
    };
    let material = match bsdfs.first() {
        Some(n) => b.material_index(n)?,
        None => {
            let grey = if emitter.is_some() { 0.0 } else { 0.5 };
            b.add_material(Material::Diffuse {
                reflectance: Texture::Constant(Vec3::splat(grey)),
            })
        }
    };
    p.finish(&[], &mut b.warnings)?;
    b.shapes.push(shape);
    b.shape_info.push(ShapeInfo { material, emitter });
    Ok(())
}
