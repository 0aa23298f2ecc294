//! `<shape type="gltf">` end to end: a textured glTF quad placed by a node
//! transform (plus `to_world`) renders the same image as the equivalent OBJ
//! quad, and a glTF quad with its v coordinate flipped does not (so the
//! comparison can fail). Also: the XML errors of the plugin.

use renderer::compare::compare;
use renderer::image::Image;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("gltf_shape");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The unit square in xy with glTF UVs `(x, 1 − y)` (top-left origin), or
/// `(x, y)` when `flip_v`; one node "Quad" with the given TRS.
fn write_gltf(path: &Path, flip_v: bool) {
    let mut bin: Vec<u8> = Vec::new();
    let f = |bin: &mut Vec<u8>, v: &[f32]| v.iter().for_each(|x| bin.extend(x.to_le_bytes()));
    f(&mut bin, &[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.]);
    f(&mut bin, &[0., 0., 1., 0., 0., 1., 0., 0., 1., 0., 0., 1.]);
    if flip_v {
        f(&mut bin, &[0., 0., 1., 0., 1., 1., 0., 1.]);
    } else {
        f(&mut bin, &[0., 1., 1., 1., 1., 0., 0., 0.]);
    }
    [0u16, 1, 2, 0, 2, 3]
        .iter()
        .for_each(|i| bin.extend(i.to_le_bytes()));
    let bin_name = path.with_extension("bin");
    std::fs::write(&bin_name, &bin).unwrap();
    // Node: translate (-1, -1, 0) after scale 2 (glTF TRS = T·R·S), so the
    // quad covers [-1, 1]² in the node's parent space.
    let json = format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"name": "Quad", "translation": [-1, -1, 0], "scale": [2, 2, 1], "mesh": 0}}],
  "meshes": [{{"name": "QuadMesh", "primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 3}}]}}],
  "buffers": [{{"uri": "{}", "byteLength": {}}}],
  "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 48}}, {{"buffer": 0, "byteOffset": 48, "byteLength": 48}},
                  {{"buffer": 0, "byteOffset": 96, "byteLength": 32}}, {{"buffer": 0, "byteOffset": 128, "byteLength": 12}}],
  "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}},
                {{"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"}},
                {{"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"}},
                {{"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}}]}}"#,
        bin_name.file_name().unwrap().to_string_lossy(),
        bin.len()
    );
    std::fs::write(path, json).unwrap();
}

fn scene(shape: &str) -> String {
    let texture = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/assets/quadrants.png");
    format!(
        r#"<scene version="3.0.0">
    <integrator type="direct"/>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0.3, 0.2, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="8"/></sampler>
        <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="48"/></film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    {shape}
</scene>"#
    )
    .replace("TEXTURE", &texture.to_string_lossy())
}

const BSDF: &str = r#"<bsdf type="diffuse"><texture name="reflectance" type="bitmap"><string name="filename" value="TEXTURE"/></texture></bsdf>"#;
const TO_WORLD: &str =
    r#"<transform name="to_world"><rotate z="1" angle="20"/><translate x="0.1"/></transform>"#;

fn render(name: &str, xml: &str) -> Image {
    let path = dir().join(name);
    std::fs::write(&path, xml).unwrap();
    let loaded = renderer::loader::load_scene(&path, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
    renderer::render::render(&loaded.scene, 8, 3, &|_| {})
}

#[test]
fn gltf_quad_renders_as_the_obj_quad() {
    let d = dir();
    // OBJ quad over [-1, 1]² with OBJ's v-up texture coordinates.
    std::fs::write(d.join("quad.obj"), "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 1/1/1 3/3/1 4/4/1\n").unwrap();
    write_gltf(&d.join("quad.gltf"), false);
    write_gltf(&d.join("quad_flipped.gltf"), true);
    let obj = render(
        "obj.xml",
        &scene(&format!(
            r#"<shape type="obj"><string name="filename" value="quad.obj"/>{TO_WORLD}{BSDF}</shape>"#
        )),
    );
    let gltf = render(
        "gltf.xml",
        &scene(&format!(
            r#"<shape type="gltf"><string name="filename" value="quad.gltf"/><string name="node" value="Quad"/>{TO_WORLD}{BSDF}</shape>"#
        )),
    );
    let flipped = render(
        "flipped.xml",
        &scene(&format!(
            r#"<shape type="gltf"><string name="filename" value="quad_flipped.gltf"/><string name="mesh" value="QuadMesh"/>{TO_WORLD}{BSDF}</shape>"#
        )),
    );
    let same = compare(&gltf, &obj).unwrap();
    let other = compare(&flipped, &obj).unwrap();
    println!(
        "glTF vs OBJ: relMSE {:.3e}, mae {:.3e}; v-flipped glTF vs OBJ: relMSE {:.3e}",
        same.relmse, same.mae, other.relmse
    );
    // Same sampler streams, same geometry up to rounding: nearly identical.
    assert!(
        same.relmse < 1e-6 && same.mae < 1e-4,
        "glTF and OBJ quads differ: {same:?}"
    );
    assert!(
        other.relmse > 1e-3,
        "a v-flipped glTF quad should look different: {other:?}"
    );
}

#[test]
fn gltf_xml_errors_name_the_problem() {
    let d = dir();
    write_gltf(&d.join("err.gltf"), false);
    let cases = [
        (
            r#"<shape type="gltf"><string name="filename" value="err.gltf"/><string name="mesh" value="QuadMesh"/><string name="node" value="Quad"/></shape>"#,
            "either mesh or node",
        ),
        (
            r#"<shape type="gltf"><string name="filename" value="err.gltf"/><string name="node" value="Shirt"/></shape>"#,
            "no node named \"Shirt\"",
        ),
        (
            r#"<shape type="gltf"><string name="filename" value="nothere.gltf"/></shape>"#,
            "nothere.gltf",
        ),
        (
            r#"<shape type="gltf"><string name="filename" value="err.gltf"/><boolean name="flip_tex_coords" value="true"/></shape>"#,
            "flip_tex_coords",
        ),
    ];
    for (i, (shape, expect)) in cases.iter().enumerate() {
        let path = d.join(format!("err{i}.xml"));
        std::fs::write(&path, scene(shape)).unwrap();
        let e = match renderer::loader::load_scene(&path, &[]) {
            Ok(_) => panic!("case {i} loaded"),
            Err(e) => e.to_string(),
        };
        assert!(
            e.contains(expect) && e.contains(&format!("err{i}.xml")),
            "case {i}: {e}"
        );
    }
}
