//! `<shape type="instance">`: a copy of a [`shapegroup`](super::shapegroup)
//! placed by a transform (Mitsuba 3.9.1 `instance`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | (nested) | `shape` | required | exactly one `shapegroup`, normally `<ref id="..."/>` |
//! | `to_world` | transform | identity | group space to world space, applied after each shape's own `to_world` |
//!
//! As in Mitsuba, the one nested object must be a shapegroup ("Only a
//! shapegroup can be specified in an instance"), there is exactly one, and
//! an instance takes no BSDF or emitter of its own: each copy keeps the
//! BSDF of its shape in the group.
//!
//! **In the BVH with everything else.** Each instance is flattened at
//! load: every shape of the group is added to the scene, moved by
//! `to_world` (mesh positions by the matrix, vertex normals by its inverse
//! transpose, as Mitsuba's `Instance` moves the intersection it finds in
//! group space; spheres, disks and cylinders by composing their own transform, curves by moving their control points and scaling their radii). The
//! image is the same as Mitsuba's two-level BVH; the memory is not shared:
//! a copy of a mesh costs what the mesh costs (about 12 bytes per vertex
//! per attribute and 16 bytes per triangle, plus the BVH's share, some 60
//! bytes per triangle), the BSDFs are shared. So the copies count against
//! the `mesh-elements` limit ([`crate::limits`], default 2²⁸): the vertices
//! and the triangles (a sphere or disk counts one) of all instances
//! together must each stay within it, checked for the whole scene before
//! the first copy is made (memory then stays at one copy of each group), so
//! a small file with many instances of a big group is refused with an
//! error that says how many it asked for.
//!
//! Not supported (an error, not a different picture): a sphere instanced
//! with a transform that is not a similarity (Mitsuba would render an
//! ellipsoid), and a mirroring `to_world` (negative determinant) on a
//! group holding a mesh (Mitsuba's instance then orients the geometric
//! normal by the transform, a flattened mesh by its moved triangles).
//!
//! ```xml
//! <shape type="instance">
//!     <ref id="tree"/>
//!     <transform name="to_world"><rotate y="1" angle="30"/><translate x="3"/></transform>
//! </shape>
//! ```

use super::{shape, shapegroup, Builder};
use crate::error::SceneError;
use crate::geometry::{cylinder::Cylinder, disk::Disk, sphere, sphere::Sphere, Shape};
use crate::scene::ShapeInfo;
use crate::xml::{Location, Node, Props};
use glam::{Mat3, Vec3};

/// Checks, before any copy is made, that the copies all the instances
/// among `shapes` (the scene's top-level shapes) would make stay within the
/// `mesh-elements` limit, vertices and triangles counted separately; the
/// error is at the instance that passes it. Instances whose group cannot
/// be found are skipped here and reported by [`build`].
pub(crate) fn check_total(b: &mut Builder, shapes: &[&Node]) -> Result<(), SceneError> {
    let limit = crate::limits::get().mesh_elements;
    let (mut vertices, mut primitives) = (0u64, 0u64);
    for node in shapes.iter().filter(|n| n.plugin == "instance") {
        let group_node = node
            .children
            .iter()
            .find(|c| c.node.tag == "shape" && c.node.plugin == "shapegroup");
        let Some(group_node) = group_node else {
            continue;
        };
        let group = shapegroup::build(b, &group_node.node)?;
        vertices += group.vertices;
        primitives += group.primitives;
        if vertices > limit || primitives > limit {
            let (what, n) = if primitives > limit {
                ("triangles", primitives)
            } else {
                ("vertices", vertices)
            };
            return Err(SceneError::invalid(
                node.loc.clone(),
                format!(
                    "the instances up to this one copy {n} {what} in all, beyond the \
                     mesh-elements limit of {limit} (each instance is a full copy of its \
                     group's {} triangles and {} vertices); raise it with \
                     --limit mesh-elements=N if this is intended",
                    group.primitives, group.vertices
                ),
            ));
        }
    }
    Ok(())
}

/// Adds the copies the instance `node` makes of its group to the scene.
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<(), SceneError> {
    let p = Props::new(node);
    let to_world = p.transform("to_world")?;
    let mut group_node = None;
    for c in &node.children {
        if c.node.tag != "shape" || c.node.plugin != "shapegroup" {
            return Err(SceneError::invalid(
                c.loc.clone(),
                format!(
                    "an instance holds only a shapegroup (a <ref id> to one), found a <{} type=\"{}\">",
                    c.node.tag, c.node.plugin
                ),
            ));
        }
        if group_node.is_some() {
            return Err(SceneError::invalid(
                c.loc.clone(),
                "an instance holds exactly one shapegroup",
            ));
        }
        group_node = Some(&*c.node);
    }
    let Some(group_node) = group_node else {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "an instance needs the shapegroup it copies: <ref id=\"...\"/> to a \
             <shape type=\"shapegroup\" id=\"...\">",
        ));
    };
    p.children_of("shape");
    let to_world_loc = p.loc_of("to_world");
    p.finish(&[], &mut b.warnings)?;
    let group = shapegroup::build(b, group_node)?;
    if group.has_mesh && Mat3::from_mat4(to_world).determinant() < 0.0 {
        return Err(SceneError::invalid(
            to_world_loc.clone(),
            "an instance's to_world mirrors (negative determinant) a shapegroup holding a \
             mesh: not supported (Mitsuba orients an instanced mesh's geometric normal by \
             the transform, which a flattened copy cannot reproduce)",
        ));
    }
    for (s, info) in &group.shapes {
        let moved = match s {
            Shape::Mesh(m) => m.transformed(to_world).map(Shape::Mesh),
            Shape::Sphere(sp) => {
                if !sphere::is_similarity(to_world) {
                    return Err(SceneError::invalid(
                        to_world_loc.clone(),
                        "the instanced group holds a sphere, and this to_world is not a \
                         rotation, uniform scale and translation: not supported (an \
                         analytic sphere stays a sphere)",
                    ));
                }
                Sphere::new(Vec3::ZERO, 1.0, to_world * sp.to_world, sp.flip_normals)
                    .map(Shape::Sphere)
            }
            Shape::Disk(d) => Disk::new(to_world * d.to_world, false).map(Shape::Disk),
            Shape::Cylinder(c) => {
                if !sphere::is_similarity(to_world)
                    || Mat3::from_mat4(to_world).determinant() <= 0.0
                {
                    return Err(SceneError::invalid(
                        to_world_loc.clone(),
                        "the instanced group holds a cylinder, and this to_world is not a \
                         rotation, uniform scale and translation without mirroring: not \
                         supported (an analytic cylinder stays a cylinder)",
                    ));
                }
                Cylinder::from_matrix(to_world * c.to_world, c.flip_normals).map(Shape::Cylinder)
            }
            Shape::LinearCurve(c) => {
                curve_similarity(to_world, &to_world_loc)?;
                c.transformed(to_world).map(Shape::LinearCurve)
            }
            Shape::BSplineCurve(c) => {
                curve_similarity(to_world, &to_world_loc)?;
                c.transformed(to_world).map(Shape::BSplineCurve)
            }
        };
        let moved = moved.ok_or_else(|| {
            SceneError::invalid(
                to_world_loc.clone(),
                "the instance's to_world makes a shape of its group degenerate or non-finite",
            )
        })?;
        shape::check_extent(&moved, node)?;
        b.shapes.push(moved);
        b.shape_info.push(ShapeInfo {
            material: info.material,
            emitter: None,
            interior: info.interior,
            exterior: info.exterior,
        });
    }
    Ok(())
}

/// Curves copied by an instance keep round cross-sections only under a
/// similarity (their radii scale with it): anything else is an error at the
/// instance's `to_world`.
fn curve_similarity(to_world: glam::Mat4, loc: &Location) -> Result<(), SceneError> {
    if sphere::is_similarity(to_world) {
        return Ok(());
    }
    Err(SceneError::invalid(
        loc.clone(),
        "the instanced group holds curves, and this to_world is not a \
         rotation, uniform scale and translation: not supported (an \
         instance scales the curves' radii with the whole geometry)",
    ))
}

#[cfg(test)]
mod tests {
    use crate::geometry::Shape;
    use glam::Vec3;

    use crate::loader::load_test_scene as load;

    fn error(body: &str) -> String {
        load(body).err().expect("an error").to_string()
    }

    const GROUP: &str = r#"<shape type="shapegroup" id="g">
<shape type="rectangle"><transform name="to_world"><translate z="1"/></transform>
<bsdf type="diffuse"><rgb name="reflectance" value="0.3"/></bsdf></shape>
<shape type="sphere"><point name="center" x="1" y="0" z="0"/><float name="radius" value="0.5"/></shape>
</shape>"#;

    /// The group alone adds nothing; each instance adds a copy of every
    /// shape moved by its `to_world` after the shape's own, sharing the
    /// BSDF. Expected positions by hand: the rectangle's corners (±1, ±1, 1)
    /// scaled by 2 then moved by x + 3 are (3 ± 2, ±2, 2); the sphere's
    /// centre (1, 0, 0) goes to (5, 0, 0), its radius 0.5 to 1.
    #[test]
    fn instances_copy_the_group_moved_by_to_world() {
        let alone = load(GROUP).unwrap();
        assert!(alone.scene.shapes.is_empty());
        let l = load(&format!(
            r#"<shape type="instance"><ref id="g"/></shape>
{GROUP}
<shape type="instance"><ref id="g"/><transform name="to_world"><scale value="2"/><translate x="3"/></transform></shape>"#
        ))
        .unwrap();
        let s = &l.scene;
        assert_eq!(s.shapes.len(), 4);
        assert_eq!(s.shape_info[0].material, s.shape_info[2].material);
        assert_eq!(s.shape_info[1].material, s.shape_info[3].material);
        assert!(s.shape_info.iter().all(|i| i.emitter.is_none()));
        let Shape::Mesh(m) = &s.shapes[2] else {
            panic!("a mesh")
        };
        for p in &m.positions {
            assert!(
                ((p.x - 3.0).abs() - 2.0).abs() < 1e-5
                    && (p.y.abs() - 2.0).abs() < 1e-5
                    && (p.z - 2.0).abs() < 1e-5,
                "{p}"
            );
        }
        assert!((m.area_total - 16.0).abs() < 1e-4, "{}", m.area_total);
        let Shape::Mesh(m0) = &s.shapes[0] else {
            panic!("a mesh")
        };
        assert!((m0.area_total - 4.0).abs() < 1e-5);
        let Shape::Sphere(sp) = &s.shapes[3] else {
            panic!("a sphere")
        };
        assert!((sp.center - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-5);
        assert!((sp.radius - 1.0).abs() < 1e-5);
        assert_eq!(l.stats.triangles, 4);
    }

    /// Vertex normals move by the inverse transpose: the rectangle's +z
    /// normal stays +z under a scale along x; rotated 90° about x it
    /// becomes −y (right-handed rotation of +z about +x).
    #[test]
    fn instanced_normals_follow_the_inverse_transpose() {
        let l = load(
            r#"<shape type="shapegroup" id="q"><shape type="obj"><string name="filename" value="q.obj"/></shape></shape>"#,
        );
        // No file: the group's own error surfaces although nothing instances it.
        assert!(l.err().expect("missing file").to_string().contains("q.obj"));
        let l = load(
            r#"<shape type="shapegroup" id="d"><shape type="disk"/></shape>
<shape type="instance"><ref id="d"/><transform name="to_world"><scale x="3"/><rotate x="1" angle="90"/></transform></shape>"#,
        )
        .unwrap();
        let Shape::Disk(d) = &l.scene.shapes[0] else {
            panic!("a disk")
        };
        assert!((d.n - Vec3::new(0.0, -1.0, 0.0)).length() < 1e-5, "{}", d.n);
        assert!((d.surface_area() - 3.0 * std::f32::consts::PI).abs() < 1e-4);
        // A mesh normal (sin 45°, 0, cos 45°) under a scale of 2 along x:
        // by the inverse transpose (0.5, 0, 1) normalised = (1, 0, 2)/√5,
        // where moving it as a vector would give (2, 0, 1)/√5.
        let l = load(
            r#"<shape type="shapegroup" id="r"><shape type="rectangle"><transform name="to_world"><rotate y="1" angle="45"/></transform></shape></shape>
<shape type="instance"><ref id="r"/><transform name="to_world"><scale x="2"/></transform></shape>"#,
        )
        .unwrap();
        let Shape::Mesh(m) = &l.scene.shapes[0] else {
            panic!("a mesh")
        };
        let want = Vec3::new(1.0, 0.0, 2.0) / 5f32.sqrt();
        for n in m.normals.as_ref().expect("vertex normals") {
            assert!((*n - want).length() < 1e-5, "{n}");
        }
    }

    #[test]
    fn an_unknown_id_is_an_error() {
        let m = error(r#"<shape type="instance"><ref id="nope"/></shape>"#);
        assert!(m.contains("nope") && m.contains("test.xml:3:"), "{m}");
    }

    #[test]
    fn an_instance_of_something_else_than_a_shapegroup_is_an_error() {
        let m = error(
            r#"<shape type="sphere" id="s"/>
<shape type="instance"><ref id="s"/></shape>"#,
        );
        assert!(
            m.contains("test.xml:4:") && m.contains("only a shapegroup"),
            "{m}"
        );
        let m = error(r#"<shape type="instance"><bsdf type="diffuse"/></shape>"#);
        assert!(m.contains("only a shapegroup"), "{m}");
        let m = error(r#"<shape type="instance"/>"#);
        assert!(m.contains("needs the shapegroup"), "{m}");
        let m = error(&format!(
            r#"{GROUP}<shape type="instance"><ref id="g"/><ref id="g"/></shape>"#
        ));
        assert!(m.contains("exactly one shapegroup"), "{m}");
    }

    #[test]
    fn nested_instances_and_groups_are_errors() {
        let m = error(&format!(
            r#"{GROUP}
<shape type="shapegroup" id="h"><shape type="instance"><ref id="g"/></shape></shape>"#
        ));
        assert!(m.contains("instances of instances"), "{m}");
        let m = error(&format!(
            r#"{GROUP}
<shape type="shapegroup" id="h"><ref id="g"/></shape>"#
        ));
        assert!(m.contains("cannot hold another shapegroup"), "{m}");
        let m = error(
            r#"<shape type="shapegroup" id="h"><shape type="sphere"><emitter type="area"><rgb name="radiance" value="1"/></emitter></shape></shape>"#,
        );
        assert!(m.contains("instancing of emitters"), "{m}");
        let m = error(r#"<shape type="shapegroup" id="h"><bsdf type="diffuse"/></shape>"#);
        assert!(m.contains("holds only shapes"), "{m}");
    }

    #[test]
    fn unsupported_transforms_are_errors_not_other_pictures() {
        let m = error(&format!(
            r#"{GROUP}<shape type="instance"><ref id="g"/><transform name="to_world"><scale x="-1"/></transform></shape>"#
        ));
        assert!(m.contains("mirrors"), "{m}");
        let m = error(
            r#"<shape type="shapegroup" id="s"><shape type="sphere"/></shape>
<shape type="instance"><ref id="s"/><transform name="to_world"><scale x="2"/></transform></shape>"#,
        );
        assert!(m.contains("not a rotation, uniform scale"), "{m}");
    }
}
