//! Loader tests: transforms against hand values, substitution, references,
//! includes, one test per error kind, `Props`, and real Mitsuba scenes.

use super::*;
use glam::{Mat4, Vec3};
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn load(xml: &str) -> Result<LoadedXml, SceneError> {
    load_str(xml, Path::new("test.xml"), &LoadOptions::default())
}

fn load_with(xml: &str, defines: &[(&str, &str)]) -> Result<LoadedXml, SceneError> {
    let opts = LoadOptions {
        defines: defines
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect(),
    };
    load_str(xml, Path::new("test.xml"), &opts)
}

/// Wraps `body` in a scene; the body starts on line 2, column 5.
fn scene(body: &str) -> String {
    format!("<scene version=\"3.0.0\">\n    {body}\n</scene>")
}

/// Asserts `xml` fails with a message starting `test.xml:line:col: ` and
/// containing each of `parts`.
fn expect_err(xml: &str, line: u32, col: u32, parts: &[&str]) -> SceneError {
    let e = match load(xml) {
        Ok(_) => panic!("expected an error for:\n{xml}"),
        Err(e) => e,
    };
    let msg = e.to_string();
    let prefix = format!("test.xml:{line}:{col}: ");
    assert!(
        msg.starts_with(&prefix),
        "message {msg:?} should start with {prefix:?}"
    );
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} should contain {p:?}");
    }
    e
}

/// The first child's node of the root.
fn first(l: &LoadedXml) -> &Node {
    &l.root.children[0].node
}

/// The transform `to_world` of the first object of a scene whose body is `ops`.
fn to_world(ops: &str) -> Mat4 {
    let xml = scene(&format!(
        "<shape type=\"sphere\"><transform name=\"to_world\">{ops}</transform></shape>"
    ));
    let l = load(&xml).unwrap();
    Props::new(first(&l)).transform("to_world").unwrap()
}

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).length() < 1e-5
}

/// A fresh folder under the system temp dir for one test.
fn temp_dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fabricgen-xml-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

// ---------------------------------------------------------------- transforms

#[test]
fn translate_then_rotate_sends_origin_to_0_2_0() {
    let m = to_world(r#"<translate x="2"/><rotate z="1" angle="90"/>"#);
    assert!(close(
        m.transform_point3(Vec3::ZERO),
        Vec3::new(0.0, 2.0, 0.0)
    ));
}

#[test]
fn rotate_y_90_maps_x_to_minus_z_and_x_minus_90_maps_z_to_y() {
    let m = to_world(r#"<rotate y="1" angle="90"/>"#);
    assert!(close(m.transform_vector3(Vec3::X), -Vec3::Z));
    let m = to_world(r#"<rotate x="1" angle="-90"/>"#);
    assert!(close(m.transform_vector3(Vec3::Z), Vec3::Y));
}

#[test]
fn rotate_axis_is_not_normalised() {
    let m = to_world(r#"<rotate value="0 2 0" angle="90"/>"#);
    assert!(close(
        m.transform_vector3(Vec3::X),
        Vec3::new(0.0, 0.0, -2.0)
    ));
}

#[test]
fn matrix_is_row_major_with_translation_in_last_column() {
    let m = to_world(r#"<matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/>"#);
    assert!(close(
        m.transform_point3(Vec3::ZERO),
        Vec3::new(5.0, 6.0, 7.0)
    ));
    let m = to_world(r#"<matrix value="0 -1 0, 1 0 0, 0 0 1"/>"#);
    assert!(close(m.transform_vector3(Vec3::X), Vec3::Y));
    assert!(close(m.transform_point3(Vec3::ZERO), Vec3::ZERO));
}

#[test]
fn lookat_columns_are_left_up_dir_origin() {
    let m = to_world(r#"<lookat origin="1, 2, 3" target="1, 2, 4" up="0, 1, 0"/>"#);
    // dir = +z, left = normalize(up × dir) = +x, up' = dir × left = +y.
    assert!(close(m.x_axis.truncate(), Vec3::X));
    assert!(close(m.y_axis.truncate(), Vec3::Y));
    assert!(close(m.z_axis.truncate(), Vec3::Z));
    assert!(close(m.w_axis.truncate(), Vec3::new(1.0, 2.0, 3.0)));
    let m = to_world(r#"<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>"#);
    assert!(close(m.x_axis.truncate(), -Vec3::X));
    assert!(close(m.z_axis.truncate(), -Vec3::Z));
}

#[test]
fn scale_and_translate_forms() {
    let m = to_world(r#"<scale value="2"/>"#);
    assert!(close(m.transform_point3(Vec3::ONE), Vec3::splat(2.0)));
    // Missing components of scale are 1, of translate 0.
    let m = to_world(r#"<scale x="3"/><translate y="1"/>"#);
    assert!(close(
        m.transform_point3(Vec3::ONE),
        Vec3::new(3.0, 2.0, 1.0)
    ));
    let m = to_world(r#"<translate value="1 2 3"/>"#);
    assert!(close(
        m.transform_point3(Vec3::ZERO),
        Vec3::new(1.0, 2.0, 3.0)
    ));
    // Later operations multiply from the left: scale after translate scales the offset.
    let m = to_world(r#"<translate x="1"/><scale value="2"/>"#);
    assert!(close(
        m.transform_point3(Vec3::ZERO),
        Vec3::new(2.0, 0.0, 0.0)
    ));
}

#[test]
fn empty_or_absent_transform_is_identity() {
    assert_eq!(to_world(""), Mat4::IDENTITY);
    let l = load(&scene(r#"<shape type="sphere"/>"#)).unwrap();
    assert_eq!(
        Props::new(first(&l)).transform("to_world").unwrap(),
        Mat4::IDENTITY
    );
}

// ---------------------------------------------------------------- values

#[test]
fn property_values() {
    let xml = scene(
        r#"<bsdf type="x">
        <integer name="i" value="-3"/><float name="f" value=".5"/><float name="e" value="1e-3"/>
        <boolean name="b" value="True"/><string name="s" value="a b"/>
        <rgb name="c1" value="0.5"/><rgb name="c3" value="0.1, 0.2 0.3"/>
        <spectrum name="sp" value="0.25"/>
        <point name="p" x="1" y="2" z="3"/><vector name="v" value="4, 5, 6"/><point name="q" value="7"/>
    </bsdf>"#,
    );
    let l = load(&xml).unwrap();
    let p = Props::new(first(&l));
    assert_eq!(p.int("i", 0).unwrap(), -3);
    assert_eq!(p.float("f", 0.0).unwrap(), 0.5);
    assert_eq!(p.float("e", 0.0).unwrap(), 1e-3);
    assert!(p.bool("b", false).unwrap());
    assert_eq!(p.string("s", "").unwrap(), "a b");
    assert_eq!(p.rgb("c1", Vec3::ZERO).unwrap(), Vec3::splat(0.5));
    assert_eq!(p.rgb("c3", Vec3::ZERO).unwrap(), Vec3::new(0.1, 0.2, 0.3));
    assert_eq!(p.rgb("sp", Vec3::ZERO).unwrap(), Vec3::splat(0.25));
    assert_eq!(p.point("p", Vec3::ZERO).unwrap(), Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(p.vector("v", Vec3::ZERO).unwrap(), Vec3::new(4.0, 5.0, 6.0));
    assert_eq!(p.point("q", Vec3::ZERO).unwrap(), Vec3::splat(7.0));
    p.finish(&[], &mut Vec::new()).unwrap();
}

#[test]
fn point_needs_all_three_components() {
    expect_err(
        &scene(r#"<point name="p" x="1" y="2"/>"#),
        2,
        5,
        &["<point> is missing its required attribute \"z\""],
    );
    expect_err(
        &scene(r#"<point name="p" value="1 2"/>"#),
        2,
        5,
        &["expected 1 or 3 numbers (got 2"],
    );
    expect_err(
        &scene(r#"<point name="p" value="1" x="2"/>"#),
        2,
        5,
        &["cannot mix"],
    );
}

#[test]
// The expected values are pasted as Mitsuba's script printed them (9 digits).
#[allow(clippy::excessive_precision)]
fn wavelength_spectra_are_converted_like_mitsuba() {
    // Expected: Mitsuba 3.9.1's own conversion of the same lists, read back
    // with mi.traverse (reference/spectra/mitsuba_conversion.py).
    let l = load(&scene(
        r#"<bsdf type="x"><spectrum name="r" value="400:0.2, 500:0.5, 600:0.8, 700:0.3"/>
        <spectrum name="e" value="400:1, 500:8, 600:15.6, 700:18.4"/><spectrum name="u" value="10"/></bsdf>"#,
    ))
    .unwrap();
    let p = Props::new(first(&l));
    let close =
        |a: Vec3, b: Vec3| (a - b).abs().max_element() < 2e-5 * b.abs().max_element().max(1.0);
    let r = p.rgb("r", Vec3::ZERO).unwrap();
    assert!(
        close(r, Vec3::new(0.755029976, 0.641415298, 0.32323873)),
        "{r}"
    );
    let e = p.emission_rgb("e", Vec3::ZERO).unwrap();
    assert!(close(e, Vec3::new(20.741684, 10.8156376, 3.2593801)), "{e}");
    assert_eq!(p.rgb("u", Vec3::ZERO).unwrap(), Vec3::splat(10.0));
    let u = p.emission_rgb("u", Vec3::ZERO).unwrap();
    assert!(
        close(u, Vec3::new(12.0479393, 9.48291016, 9.08916092)),
        "{u}"
    );
}

#[test]
fn spectrum_files() {
    let d = temp_dir("spd");
    std::fs::write(d.join("a.spd"), "# comment\n400 1\n700 1\n").unwrap();
    std::fs::write(d.join("bad.spd"), "400 1\n\n350 2\n").unwrap();
    let xml = |f: &str| {
        format!("<scene version=\"3.0.0\">\n<bsdf type=\"x\"><spectrum name=\"r\" filename=\"{f}\"/></bsdf></scene>")
    };
    std::fs::write(d.join("s.xml"), xml("a.spd")).unwrap();
    let l = load_file(&d.join("s.xml"), &LoadOptions::default()).unwrap();
    assert_eq!(
        l.root.children[0].node.props[0].value,
        Value::Spectrum(vec![(400.0, 1.0), (700.0, 1.0)])
    );
    std::fs::write(d.join("s.xml"), xml("bad.spd")).unwrap();
    let e = load_file(&d.join("s.xml"), &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.spd:3:1: ") && e.contains("does not increase") && e.contains("s.xml:2:"),
        "{e}"
    );
    std::fs::write(d.join("s.xml"), xml("none.spd")).unwrap();
    let e = load_file(&d.join("s.xml"), &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("s.xml:2:") && e.contains("none.spd"), "{e}");
}

// ---------------------------------------------------------------- substitution

#[test]
fn defaults_and_defines() {
    let xml = scene(
        r#"<default name="spp" value="16"/><default name="res" value="$spp"/>
    <sampler type="independent"><integer name="sample_count" value="$spp"/><string name="s" value="\$spp x$res"/></sampler>"#,
    );
    let l = load(&xml).unwrap();
    let p = Props::new(first(&l));
    assert_eq!(p.int("sample_count", 0).unwrap(), 16);
    assert_eq!(p.string("s", "").unwrap(), "$spp x16");
    assert!(l.warnings.is_empty());

    // -D overrides the default, everywhere it is used.
    let l = load_with(&xml, &[("spp", "64")]).unwrap();
    let p = Props::new(first(&l));
    assert_eq!(p.int("sample_count", 0).unwrap(), 64);
    assert_eq!(p.string("s", "").unwrap(), "$spp x64");

    // A define nobody declared is usable; one nobody uses is a warning.
    let xml2 = scene(r#"<integrator type="$integrator"/>"#);
    let l = load_with(&xml2, &[("integrator", "path"), ("unused", "1")]).unwrap();
    assert_eq!(first(&l).plugin, "path");
    assert_eq!(l.warnings.len(), 1);
    assert!(
        l.warnings[0].to_string().contains("unused=1 is never used"),
        "{}",
        l.warnings[0]
    );
}

#[test]
fn substitution_takes_the_longest_defined_prefix_like_mitsuba() {
    let xml = scene(
        r#"<default name="a" value="1"/><default name="ab" value="2"/>
    <bsdf type="x"><string name="s" value="$ab-$a-$abc"/></bsdf>"#,
    );
    let l = load(&xml).unwrap();
    assert_eq!(Props::new(first(&l)).string("s", "").unwrap(), "2-1-2c");
}

#[test]
fn a_lone_dollar_is_an_error_and_escaped_dollars_are_literal() {
    expect_err(
        &scene(r#"<bsdf type="x" id="price$"/>"#),
        2,
        5,
        &["a variable name after '$'"],
    );
    let l = load(&scene(
        r#"<bsdf type="x"><string name="s" value="\$a\$"/></bsdf>"#,
    ))
    .unwrap();
    assert_eq!(Props::new(first(&l)).string("s", "").unwrap(), "$a$");
}

#[test]
fn a_default_must_come_before_its_use() {
    let xml = "<scene version=\"3.0.0\">\n    <sampler type=\"independent\" id=\"$spp\"/>\n    <default name=\"spp\" value=\"4\"/>\n</scene>";
    let e = expect_err(
        xml,
        2,
        5,
        &["undefined variable $spp", "<default name=\"spp\""],
    );
    assert!(matches!(e, SceneError::UndefinedVariable { .. }));
}

// ---------------------------------------------------------------- references

#[test]
fn refs_share_the_same_arc() {
    let xml = scene(
        r#"<bsdf type="diffuse" id="white"/>
    <shape type="sphere"><ref id="white"/></shape>
    <shape type="cube"><ref name="bsdf" id="white"/></shape>"#,
    );
    let l = load(&xml).unwrap();
    let c = &l.root.children;
    assert_eq!(c.len(), 3);
    let a = &c[1].node.children[0];
    let b = &c[2].node.children[0];
    assert!(Arc::ptr_eq(&c[0].node, &a.node) && Arc::ptr_eq(&a.node, &b.node));
    assert_eq!(a.name, None);
    assert_eq!(b.name.as_deref(), Some("bsdf"));
    // The child's location is the <ref>, the node's is the definition.
    assert_eq!((a.loc.line, b.node.loc.line), (3, 2));
    let p = Props::new(&c[2].node);
    assert_eq!(p.children_of("bsdf").len(), 1);
    assert!(p.unnamed_children("bsdf").is_empty());
}

#[test]
fn forward_refs_resolve_and_aliases_work() {
    let xml = scene(
        r#"<shape type="sphere"><ref id="later"/></shape>
    <emitter type="area" id="later"/><alias id="later" as="other"/>
    <shape type="cube"><ref id="other"/></shape>"#,
    );
    let l = load(&xml).unwrap();
    let c = &l.root.children;
    assert!(Arc::ptr_eq(&c[0].node.children[0].node, &c[1].node));
    assert!(Arc::ptr_eq(&c[2].node.children[0].node, &c[1].node));
}

#[test]
fn unknown_ref() {
    let e = expect_err(
        &scene(r#"<shape type="sphere"><ref id="nope"/></shape>"#),
        2,
        26,
        &["unknown id \"nope\""],
    );
    assert!(matches!(e, SceneError::UnknownRef { .. }));
}

#[test]
fn cyclic_ref() {
    let xml = scene(
        r#"<shape type="sphere" id="a"><ref name="c" id="b"/></shape>
    <shape type="cube" id="b"><ref name="c" id="a"/></shape>"#,
    );
    let e = expect_err(&xml, 3, 31, &["circular reference: a -> b -> a"]);
    assert!(matches!(e, SceneError::CyclicReference { .. }));
    expect_err(
        &scene(r#"<bsdf type="x" id="s"><ref id="s"/></bsdf>"#),
        2,
        27,
        &["s -> s"],
    );
}

#[test]
fn duplicate_id() {
    let xml = scene("<bsdf type=\"a\" id=\"x\"/>\n    <bsdf type=\"b\" id=\"x\"/>");
    let e = expect_err(
        &xml,
        3,
        5,
        &["duplicate id \"x\"", "first defined at test.xml:2:5"],
    );
    assert!(matches!(e, SceneError::DuplicateId { .. }));
}

// ---------------------------------------------------------------- includes

#[test]
fn include_merges_scene_children_and_inserts_objects() {
    let d = temp_dir("include");
    std::fs::create_dir_all(d.join("sub")).unwrap();
    std::fs::write(
        d.join("sub/part.xml"),
        r#"<scene version="3.0.0"><default name="r" value="2"/><bsdf type="diffuse" id="w"/>
           <include filename="obj.xml" name="inner"/></scene>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("sub/obj.xml"),
        r#"<texture type="bitmap" version="3.0.0"/>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("main.xml"),
        r#"<scene version="3.0.0">
    <shape type="sphere"/>
    <include filename="sub/part.xml"/>
    <shape type="cube"><float name="r" value="$r"/><ref id="w"/></shape>
</scene>"#,
    )
    .unwrap();
    let l = load_file(&d.join("main.xml"), &LoadOptions::default()).unwrap();
    let tags: Vec<_> = l
        .root
        .children
        .iter()
        .map(|c| c.node.plugin.as_str())
        .collect();
    assert_eq!(tags, ["sphere", "diffuse", "bitmap", "cube"]);
    assert_eq!(l.root.children[2].name.as_deref(), Some("inner"));
    assert!(l.root.children[1].node.loc.file.ends_with("sub/part.xml"));
    let cube = &l.root.children[3].node;
    assert_eq!(Props::new(cube).float("r", 0.0).unwrap(), 2.0);
    assert!(Arc::ptr_eq(
        &cube.children[0].node,
        &l.root.children[1].node
    ));
}

#[test]
fn cyclic_include_names_the_chain() {
    let d = temp_dir("cycle");
    std::fs::write(
        d.join("a.xml"),
        "<scene version=\"3.0.0\">\n  <include filename=\"b.xml\"/>\n</scene>",
    )
    .unwrap();
    std::fs::write(
        d.join("b.xml"),
        "<scene version=\"3.0.0\">\n\n  <include filename=\"a.xml\"/>\n</scene>",
    )
    .unwrap();
    let e = load_file(&d.join("a.xml"), &LoadOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, SceneError::CyclicInclude { .. }), "{msg}");
    assert!(msg.contains("b.xml:3:3: cyclic include: "), "{msg}");
    assert!(
        msg.contains("a.xml -> ") && msg.contains("b.xml -> ") && msg.ends_with("a.xml"),
        "{msg}"
    );
}

#[test]
fn missing_include_file() {
    let e = expect_err(
        &scene(r#"<include filename="nope.xml"/>"#),
        2,
        5,
        &["cannot read file \"nope.xml\"", "not found"],
    );
    assert!(matches!(e, SceneError::Io { .. }));
}

#[test]
fn missing_scene_file_has_no_location() {
    let e = load_file(
        Path::new("/nonexistent/fabricgen/scene.xml"),
        &LoadOptions::default(),
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cannot read file \"/nonexistent/fabricgen/scene.xml\""),
        "{e}"
    );
}

#[test]
fn path_resolves_relative_to_the_declaring_file_then_search_paths() {
    let d = temp_dir("paths");
    std::fs::create_dir_all(d.join("inc")).unwrap();
    std::fs::create_dir_all(d.join("common/meshes")).unwrap();
    std::fs::create_dir_all(d.join("inc/meshes")).unwrap();
    std::fs::write(d.join("common/meshes/a.obj"), "").unwrap();
    std::fs::write(d.join("inc/meshes/b.obj"), "").unwrap();
    std::fs::write(
        d.join("inc/part.xml"),
        r#"<scene version="3.0.0">
        <shape type="obj"><string name="filename" value="meshes/a.obj"/></shape>
        <shape type="obj"><string name="filename" value="meshes/b.obj"/></shape>
        <shape type="obj"><string name="filename" value="meshes/c.obj"/></shape></scene>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("main.xml"),
        r#"<scene version="3.0.0"><path value="common"/><include filename="inc/part.xml"/></scene>"#,
    )
    .unwrap();
    let l = load_file(&d.join("main.xml"), &LoadOptions::default()).unwrap();
    let path = |i: usize| {
        Props::new(&l.root.children[i].node)
            .path("filename")
            .unwrap()
            .unwrap()
    };
    assert_eq!(path(0), d.join("common/meshes/a.obj"));
    assert_eq!(path(1), d.join("inc/meshes/b.obj"));
    assert_eq!(
        path(2),
        d.join("inc/meshes/c.obj"),
        "a missing file is reported where it was looked for first"
    );
}

/// Mitsuba's docs scenes (mitsuba-data `docs/scenes/include/*.xml`) write
/// `<path value="../../common"/>` in an included file, meant from the
/// top-level scene's folder: Mitsuba 3.9.1 falls back to its file resolver.
#[test]
fn path_in_an_included_file_falls_back_to_the_scene_folder() {
    let d = temp_dir("paths_fallback");
    std::fs::create_dir_all(d.join("scenes/include")).unwrap();
    std::fs::create_dir_all(d.join("common")).unwrap();
    std::fs::write(d.join("common/a.obj"), "").unwrap();
    std::fs::write(
        d.join("scenes/include/part.xml"),
        r#"<scene version="3.0.0"><path value="../common"/>
        <shape type="obj"><string name="filename" value="a.obj"/></shape></scene>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("scenes/main.xml"),
        r#"<scene version="3.0.0"><include filename="include/part.xml"/></scene>"#,
    )
    .unwrap();
    let l = load_file(&d.join("scenes/main.xml"), &LoadOptions::default()).unwrap();
    let p = Props::new(&l.root.children[0].node)
        .path("filename")
        .unwrap()
        .unwrap();
    assert!(p.ends_with("common/a.obj") && p.exists(), "{}", p.display());
}

#[test]
fn path_element_errors() {
    expect_err(
        &scene(r#"<path value="no/such/folder"/>"#),
        2,
        5,
        &["cannot read file \"no/such/folder\"", "folder not found"],
    );
    expect_err(
        &scene(r#"<shape type="obj"><path value="."/></shape>"#),
        2,
        23,
        &["<path> only as a direct child of the root"],
    );
}

// ---------------------------------------------------------------- errors

#[test]
fn malformed_xml() {
    let e = expect_err(
        "<scene version=\"3.0.0\">\n  <shape type=\"x\">\n</scene>",
        3,
        1,
        &["malformed XML"],
    );
    assert!(matches!(e, SceneError::Xml { .. }));
}

#[test]
fn unknown_tag() {
    let e = expect_err(
        &scene(r#"<shaep type="sphere"/>"#),
        2,
        5,
        &["unexpected element <shaep>", "expected an object (shape"],
    );
    assert!(matches!(e, SceneError::UnknownTag { .. }));
    expect_err(
        &scene(r#"<translate x="1"/>"#),
        2,
        5,
        &["only inside <transform"],
    );
    expect_err(
        &scene(
            "<transform name=\"to_world\">\n        <float name=\"x\" value=\"1\"/></transform>",
        ),
        3,
        9,
        &["<float>", "translate, rotate, scale, matrix or lookat"],
    );
    expect_err(
        &scene("<float name=\"x\" value=\"1\">\n  <float name=\"y\" value=\"1\"/></float>"),
        3,
        3,
        &["no elements inside the property <float>"],
    );
    expect_err(
        "<shape type=\"sphere\" version=\"3.0.0\"/>",
        1,
        1,
        &["<scene version=\"3.0.0\"> as the root"],
    );
}

#[test]
fn unexpected_and_missing_attributes() {
    let e = expect_err(
        &scene(r#"<float name="x" valeu="1"/>"#),
        2,
        5,
        &[
            "unexpected attribute \"valeu\" in <float>",
            "expected name, value",
        ],
    );
    assert!(matches!(e, SceneError::UnexpectedAttribute { .. }));
    let e = expect_err(
        &scene(r#"<shape id="s"/>"#),
        2,
        5,
        &["<shape> is missing its required attribute \"type\""],
    );
    assert!(matches!(e, SceneError::MissingAttribute { .. }));
    expect_err(
        &scene(r#"<float value="1"/>"#),
        2,
        5,
        &["missing its required attribute \"name\""],
    );
    expect_err(
        &scene(r#"<transform name="m"><rotate x="1"/></transform>"#),
        2,
        25,
        &["<rotate> is missing", "\"angle\""],
    );
}

#[test]
fn bad_values() {
    let cases: &[(&str, &[&str])] = &[
        (
            r#"<float name="fov" value="abc"/>"#,
            &[
                "bad value \"abc\" for \"fov\"",
                "expected a floating-point number",
            ],
        ),
        (
            r#"<integer name="n" value="1.5"/>"#,
            &["bad value \"1.5\" for \"n\"", "expected an integer"],
        ),
        (
            r#"<boolean name="b" value="yes"/>"#,
            &["expected \"true\" or \"false\""],
        ),
        (
            r#"<rgb name="c" value="1 2"/>"#,
            &["expected 1 or 3 numbers (got 2 numbers)"],
        ),
        (
            r#"<spectrum name="c" value="500:1, 400:2"/>"#,
            &["increasing \"wavelength:value\" pairs"],
        ),
    ];
    for (body, parts) in cases {
        let e = expect_err(&scene(body), 2, 5, parts);
        assert!(matches!(e, SceneError::BadValue { .. }), "{e}");
    }
    expect_err(
        &scene(r#"<transform name="m"><matrix value="1 2 3"/></transform>"#),
        2,
        25,
        &["expected 9 or 16 numbers (got 3"],
    );
    expect_err(
        &scene(r#"<transform name="m"><translate x="1cm"/></transform>"#),
        2,
        25,
        &["\"1cm\"", "floating-point"],
    );
    expect_err(
        &scene(r#"<transform name="m"><rotate x="0" angle="4"/></transform>"#),
        2,
        25,
        &["a non-zero rotation axis"],
    );
}

#[test]
fn wrong_type() {
    let l = load(&scene(
        r#"<sensor type="perspective"><string name="fov" value="45"/><float name="n" value="2"/>
        <texture type="bitmap" name="t"/></sensor>"#,
    ))
    .unwrap();
    let p = Props::new(first(&l));
    let e = p.float("fov", 0.0).unwrap_err();
    assert!(matches!(e, SceneError::WrongType { .. }));
    assert_eq!(
        e.to_string(),
        "test.xml:2:32: property \"fov\" is a string, but a float was expected"
    );
    let e = p.int("n", 0).unwrap_err();
    assert!(
        e.to_string()
            .contains("\"n\" is a float, but an integer was expected"),
        "{e}"
    );
    let e = p.float("t", 0.0).unwrap_err();
    assert!(e.to_string().starts_with("test.xml:3:9: "), "{e}");
    assert!(
        e.to_string()
            .contains("is a nested <texture type=\"bitmap\"> object, but a float"),
        "{e}"
    );
}

#[test]
fn missing_property_constructor() {
    let l = load(&scene(r#"<sensor type="thinlens"/>"#)).unwrap();
    let n = first(&l);
    let e = SceneError::missing_property(
        n.loc.clone(),
        n.describe(),
        "aperture_radius",
        "a float, the lens radius",
    );
    assert_eq!(
        e.to_string(),
        "test.xml:2:5: sensor \"thinlens\" requires the property \"aperture_radius\" (a float, the lens radius)"
    );
}

#[test]
fn unknown_plugin_constructor() {
    let l = load(&scene(r#"<bsdf type="difuse"/>"#)).unwrap();
    let n = first(&l);
    let e = SceneError::unknown_plugin(n.loc.clone(), &n.tag, &n.plugin, &["diffuse", "conductor"]);
    assert_eq!(
        e.to_string(),
        "test.xml:2:5: unknown bsdf plugin \"difuse\"; expected one of: diffuse, conductor"
    );
}

#[test]
fn duplicate_property() {
    let xml = scene("<bsdf type=\"x\"><float name=\"a\" value=\"1\"/>\n    <float name=\"a\" value=\"2\"/></bsdf>");
    let e = expect_err(
        &xml,
        3,
        5,
        &[
            "property \"a\" was specified multiple times",
            "first at test.xml:2:20",
        ],
    );
    assert!(matches!(e, SceneError::DuplicateProperty { .. }));
    let xml = scene(
        r#"<bsdf type="x"><rgb name="reflectance" value="1"/><texture type="bitmap" name="reflectance"/></bsdf>"#,
    );
    expect_err(
        &xml,
        2,
        55,
        &["\"reflectance\" was specified multiple times"],
    );
}

#[test]
fn non_finite_numbers() {
    for (body, col) in [
        (r#"<float name="x" value="nan"/>"#, 5),
        (r#"<float name="x" value="1e999"/>"#, 5),
        (r#"<rgb name="x" value="1, inf, 0"/>"#, 5),
        (
            r#"<transform name="x"><translate x="NaN"/></transform>"#,
            25,
        ),
        (
            r#"<transform name="x"><matrix value="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 nan"/></transform>"#,
            25,
        ),
        // Each number is finite, the product is not: the error is at the op that overflows.
        (
            r#"<transform name="x"><scale value="1e300"/><scale value="1e300"/></transform>"#,
            47,
        ),
    ] {
        let e = expect_err(&scene(body), 2, col, &["not finite"]);
        assert!(matches!(e, SceneError::NonFinite { .. }), "{e}");
    }
    // A float that is finite in f64 but not in f32.
    let l = load(&scene(
        r#"<bsdf type="x"><float name="x" value="1e300"/></bsdf>"#,
    ))
    .unwrap();
    assert!(matches!(
        Props::new(first(&l)).float("x", 0.0),
        Err(SceneError::NonFinite { .. })
    ));
    // A degenerate lookat.
    expect_err(
        &scene(
            r#"<transform name="x"><lookat origin="0 0 0" target="0 1 0" up="0 1 0"/></transform>"#,
        ),
        2,
        25,
        &["invalid lookat"],
    );
}

#[test]
fn versions() {
    for ok in ["3.0.0", "2.1.0", "3.5.2", "1.0.0", "0.6.0", "0.4.4"] {
        load(&format!("<scene version=\"{ok}\"/>")).unwrap();
    }
    for bad in ["4.0.0", "3.0", "abc", "3.0.0.1", "0.6"] {
        let e = expect_err(
            &format!("<scene version=\"{bad}\"/>"),
            1,
            1,
            &["unsupported scene version", "\"3.x.y\""],
        );
        assert!(matches!(e, SceneError::UnsupportedVersion { .. }));
    }
    expect_err(
        "<scene/>",
        1,
        1,
        &["<scene> is missing its required attribute \"version\""],
    );
}

// ---------------------------------------------------------------- 0.x upgrade

/// Names and the `to_uv` matrix expected from Mitsuba's `upgrade_from_v1`
/// rules as written in its source, worked out by hand.
#[test]
fn version_0x_objects_are_upgraded() {
    let xml = r#"<scene version="0.5.0">
    <integrator type="path"><integer name="maxDepth" value="3"/><integer name="max_depth" value="1"/></integrator>
    <bsdf type="diffuse" id="d"><texture type="bitmap" name="diffuseReflectance">
        <float name="uoffset" value="0.5"/><float name="vscale" value="4"/>
    </texture></bsdf>
    <bsdf type="dielectric" id="g"><float name="intIOR" value="1.3"/><rgb name="diffuseReflectance" value="1"/></bsdf>
    <shape type="sphere"><transform name="toWorld"><translate x="1"/></transform><ref id="d"/></shape>
</scene>"#;
    let l = load(xml).unwrap();
    let names = |n: &Node| -> Vec<String> {
        n.props
            .iter()
            .map(|p| p.name.clone())
            .chain(n.children.iter().filter_map(|c| c.name.clone()))
            .collect()
    };
    let c = &l.root.children;
    // maxDepth cannot become max_depth (taken): it stays, as in Mitsuba.
    assert_eq!(names(&c[0].node), ["maxDepth", "max_depth"]);
    // A named child is renamed, then diffuse_reflectance → reflectance.
    assert_eq!(names(&c[1].node), ["reflectance"]);
    let tex = &c[1].node.children[0].node;
    assert_eq!(names(tex), ["to_uv"]);
    // scale(1, 4, 1) · translate(0.5, 0, 0): (u, v) → (u + 0.5, 4 v).
    let Value::Transform(m) = tex.props[0].value else {
        panic!("to_uv is a transform")
    };
    let p = m.transform_point3(Vec3::new(0.25, 0.5, 0.0));
    assert!((p - Vec3::new(0.75, 2.0, 0.0)).length() < 1e-6, "{p}");
    // Only `diffuse` renames diffuse_reflectance.
    assert_eq!(names(&c[2].node), ["int_ior", "diffuse_reflectance"]);
    assert_eq!(names(&c[3].node), ["to_world"]);
}

#[test]
fn an_included_file_keeps_its_own_version() {
    let d = temp_dir("upgrade_include");
    std::fs::write(
        d.join("old.xml"),
        r#"<scene version="0.6.0"><sampler type="independent"><integer name="sampleCount" value="4"/></sampler></scene>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("new.xml"),
        r#"<scene version="3.0.0"><film type="hdrfilm"><integer name="cropWidth" value="4"/></film></scene>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("main.xml"),
        r#"<scene version="3.0.0"><include filename="old.xml"/><include filename="new.xml"/>
        <integrator type="path"><integer name="maxDepth" value="2"/></integrator></scene>"#,
    )
    .unwrap();
    let l = load_file(&d.join("main.xml"), &LoadOptions::default()).unwrap();
    let c = &l.root.children;
    assert_eq!(c[0].node.props[0].name, "sample_count");
    assert_eq!(c[1].node.props[0].name, "cropWidth");
    assert_eq!(c[2].node.props[0].name, "maxDepth");
    // And the other way round: a 0.x file including a 3.x one.
    std::fs::write(
        d.join("main_old.xml"),
        r#"<scene version="0.5.0"><include filename="new.xml"/><integrator type="path"><integer name="maxDepth" value="2"/></integrator></scene>"#,
    )
    .unwrap();
    let l = load_file(&d.join("main_old.xml"), &LoadOptions::default()).unwrap();
    assert_eq!(l.root.children[0].node.props[0].name, "cropWidth");
    assert_eq!(l.root.children[1].node.props[0].name, "max_depth");
}

#[test]
fn version_0x_uv_parameter_errors() {
    let xml = "<scene version=\"0.5.0\">\n<texture type=\"checkerboard\">\n<string name=\"uscale\" value=\"x\"/></texture></scene>";
    let e = load(xml).unwrap_err().to_string();
    assert!(
        e.starts_with("test.xml:3:1: ") && e.contains("\"uscale\"") && e.contains("float"),
        "{e}"
    );
    let xml = "<scene version=\"0.5.0\">\n<texture type=\"checkerboard\">\n<float name=\"uscale\" value=\"2\"/><transform name=\"toUV\"><scale x=\"2\"/></transform></texture></scene>";
    // toUV becomes to_uv by rule 1, then uscale collides with it.
    let e = load(xml).unwrap_err().to_string();
    assert!(
        e.starts_with("test.xml:3:1: ") && e.contains("also given"),
        "{e}"
    );
}

// ---------------------------------------------------------------- Props

#[test]
fn finish_rejects_a_misspelt_parameter_and_warns_for_an_ignored_one() {
    let xml = scene(
        r#"<shape type="sphere"><float name="raduis" value="2"/><boolean name="foo" value="true"/></shape>"#,
    );
    let l = load(&xml).unwrap();
    let p = Props::new(first(&l));
    assert_eq!(p.float("radius", 1.0).unwrap(), 1.0);
    let mut w = Vec::new();
    let e = p.finish(&["foo"], &mut w).unwrap_err();
    assert!(matches!(e, SceneError::UnknownParameter { .. }));
    assert_eq!(
        e.to_string(),
        "test.xml:2:26: unknown parameter \"raduis\" for shape \"sphere\""
    );

    let xml = scene(
        r#"<shape type="sphere"><boolean name="foo" value="true"/><bsdf type="diffuse"/></shape>"#,
    );
    let l = load(&xml).unwrap();
    let mut w = Vec::new();
    for _ in 0..2 {
        let p = Props::new(first(&l));
        assert_eq!(p.unnamed_children("bsdf").len(), 1);
        p.finish(&["foo"], &mut w).unwrap();
    }
    assert_eq!(w.len(), 1, "printed once: {w:?}");
    assert_eq!(
        w[0].to_string(),
        "test.xml:2:26: warning: parameter \"foo\" of shape \"sphere\" is not supported and is ignored"
    );
    // An unread nested object is an unknown parameter too.
    let e = Props::new(first(&l)).finish(&["foo"], &mut w).unwrap_err();
    assert!(
        e.to_string()
            .contains("unknown parameter \"<bsdf type=\"diffuse\">\""),
        "{e}"
    );
}

#[test]
fn props_conversions_and_children() {
    let xml = scene(
        r#"<bsdf type="x"><integer name="f" value="3"/><float name="c" value="0.5"/>
        <texture type="bitmap" name="reflectance"/><bsdf type="a"/><bsdf type="b" name="second"/></bsdf>"#,
    );
    let l = load(&xml).unwrap();
    let p = Props::new(first(&l));
    assert_eq!(p.float("f", 0.0).unwrap(), 3.0);
    assert_eq!(p.rgb("c", Vec3::ZERO).unwrap(), Vec3::splat(0.5));
    assert_eq!(p.float_opt("absent").unwrap(), None);
    assert_eq!(p.loc_of("c").line, 2);
    assert_eq!(p.loc_of("reflectance").line, 3);
    assert_eq!(
        p.named_child("reflectance").map(|n| n.plugin.as_str()),
        Some("bitmap")
    );
    assert!(p.named_child("nothing").is_none());
    let plugins: Vec<_> = p
        .children_of("bsdf")
        .iter()
        .map(|n| n.plugin.as_str())
        .collect();
    assert_eq!(plugins, ["a", "b"]);
    p.finish(&[], &mut Vec::new()).unwrap();
}

// ---------------------------------------------------------------- real scenes

/// Real Mitsuba scenes in the repository: the tutorial scenes beside their
/// references (`reference/cbox`, `reference/simple`) and the documentation
/// scenes of `mitsuba-data` (`renderer/testdata/mitsuba-data`, see its
/// `SOURCES.md`).
fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

#[test]
fn real_mitsuba_scenes_load() {
    let mut files = vec![
        repo("../reference/cbox/scene.xml"),
        repo("../reference/simple/scene.xml"),
    ];
    let docs = repo("testdata/mitsuba-data/docs/scenes");
    let mut doc_files: Vec<_> = std::fs::read_dir(&docs)
        .unwrap_or_else(|e| panic!("{}: {e}", docs.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    doc_files.sort();
    assert_eq!(doc_files.len(), 4, "{doc_files:?}");
    files.extend(doc_files);
    for f in files {
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        match load_file(&f, &LoadOptions::default()) {
            Ok(l) => assert!(!l.root.children.is_empty(), "{name}"),
            // This scene includes a file that is not in the data set.
            Err(e) if name == "bsdf_dielectric_diamond.xml" => {
                let msg = e.to_string();
                assert!(matches!(e, SceneError::Io { .. }), "{msg}");
                assert!(
                    msg.contains("bsdf_dielectric_diamond.xml:9:5")
                        && msg.contains("matpreview_no_rr.xml"),
                    "{msg}"
                );
            }
            Err(e) => panic!("{name}: {e}"),
        }
    }
}

#[test]
fn cbox_structure() {
    let l = load_file(
        &repo("../reference/cbox/scene.xml"),
        &LoadOptions::default(),
    )
    .unwrap();
    let sensor = l
        .root
        .children
        .iter()
        .find(|c| c.node.tag == "sensor")
        .unwrap();
    let p = Props::new(&sensor.node);
    assert_eq!(p.float("fov", 0.0).unwrap(), 39.3077);
    let m = p.transform("to_world").unwrap();
    assert!(close(m.w_axis.truncate(), Vec3::new(0.0, 0.0, 4.0)));
    let film = p.unnamed_children("film")[0];
    assert_eq!(Props::new(film).int("width", 0).unwrap(), 256);
    let light = l
        .root
        .children
        .iter()
        .find(|c| c.node.id.as_deref() == Some("light"))
        .unwrap();
    let path = Props::new(&light.node).path("filename").unwrap().unwrap();
    assert!(
        path.ends_with("reference/cbox/meshes/cbox_luminaire.obj") && path.exists(),
        "{}",
        path.display()
    );
}

#[test]
fn input_files_are_the_scene_its_includes_and_the_files_it_names() {
    // the veach MIS scene: one include, five meshes named in the include and
    // found in the top-level scene's folder (not the include's, not <path>)
    let scene = repo("testdata/mitsuba-data/docs/scenes/integrator_direct_both.xml");
    let l = load_file(&scene, &LoadOptions::default()).unwrap();
    let names: Vec<String> = l
        .input_files()
        .iter()
        .map(|p| p.to_string_lossy().replace('\\', "/"))
        .collect();
    assert!(
        names[0].ends_with("docs/scenes/integrator_direct_both.xml"),
        "{names:?}"
    );
    assert!(
        names[1].ends_with("docs/scenes/include/veach_mis.xml"),
        "{names:?}"
    );
    let meshes: Vec<&String> = names.iter().filter(|n| n.ends_with(".obj")).collect();
    assert_eq!(meshes.len(), 5, "{names:?}");
    assert!(meshes
        .iter()
        .all(|m| m.contains("docs/scenes/meshes/veach/")));
    assert_eq!(names.len(), 7, "{names:?}");

    // a weave spec is not a file; a shared (referenced) node counts once
    let dir = std::env::temp_dir().join(format!("fabricgen-xml-inputs-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("inc")).unwrap();
    std::fs::write(dir.join("tex.png"), b"not read by the XML layer").unwrap();
    std::fs::write(
        dir.join("inc/part.xml"),
        r#"<scene version="3.0.0"><default name="n" value="tex.png"/></scene>"#,
    )
    .unwrap();
    let xml = r#"<scene version="3.0.0">
        <include filename="inc/part.xml"/>
        <texture type="bitmap" id="t"><string name="filename" value="$n"/></texture>
        <bsdf type="fabric" id="f"><string name="draft" value="twill 2/2 Z"/><ref name="albedo" id="t"/></bsdf>
        <bsdf type="twosided"><ref id="f"/></bsdf>
    </scene>"#;
    let l = load_str(xml, &dir.join("scene.xml"), &LoadOptions::default()).unwrap();
    assert_eq!(
        l.input_files(),
        vec![
            dir.join("scene.xml"),
            dir.join("inc/part.xml"),
            dir.join("tex.png")
        ]
    );
}

// ---------------------------------------------------------------- robustness

/// A scene using most features, for the no-panic sweeps.
const RICH: &str = r#"<scene version="3.0.0">
    <default name="spp" value="4"/>
    <bsdf type="diffuse" id="w"><rgb name="reflectance" value="0.5, 0.5 0.5"/></bsdf>
    <shape type="sphere"><ref id="w"/><point name="center" x="1" y="2" z="3"/>
        <transform name="to_world"><translate value="1 2 3"/><rotate y="1" angle="90"/>
        <scale value="2"/><matrix value="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"/>
        <lookat origin="0,0,4" target="0,0,0" up="0,1,0"/></transform></shape>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <emitter type="point"><spectrum name="intensity" value="400:1, 700:2"/><boolean name="b" value="true"/></emitter>
</scene>"#;

#[test]
fn truncated_scenes_error_without_panicking() {
    load(RICH).unwrap();
    for (i, _) in RICH.char_indices() {
        let _ = load(&RICH[..i]);
    }
}

#[test]
fn mutated_scenes_error_without_panicking() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let alphabet = b"<>/=\"' $\\0.-e,:abcxyz";
    let bytes = RICH.as_bytes();
    for _ in 0..3000 {
        let mut b = bytes.to_vec();
        for _ in 0..rng.random_range(1..4) {
            let i = rng.random_range(0..b.len());
            b[i] = alphabet[rng.random_range(0..alphabet.len())];
        }
        if let Ok(text) = std::str::from_utf8(&b) {
            let _ = load(text);
        }
    }
}
