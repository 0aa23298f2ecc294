//! Scene files: nesting, entity and `<default>` expansion, includes, FIFOs
//! and devices, film size, sample counts, scene extent, and size.

use super::common::*;

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let n = 10_000;
    let body = "<bsdf type=\"twosided\">".repeat(n) + &"</bsdf>".repeat(n);
    render_fails(
        "xml_deep",
        &[("s.xml", scene(&body).as_bytes())],
        &["s.xml:", "nested deeper than 256", "--limit xml-depth"],
    );
    // The same through references: a chain of 100 000 objects.
    let mut chain = String::new();
    for i in 0..100_000 {
        chain.push_str(&format!(
            "<bsdf type=\"twosided\" id=\"b{i}\"><ref id=\"b{}\"/></bsdf>\n",
            i + 1
        ));
    }
    chain.push_str("<bsdf type=\"diffuse\" id=\"b100000\"/>\n");
    render_fails(
        "xml_ref_chain",
        &[("s.xml", scene(&chain).as_bytes())],
        &["s.xml:", "through references"],
    );
}

#[test]
fn nesting_at_the_limit_loads() {
    use renderer::xml::{load_str, LoadOptions};
    let xml = |n: usize| {
        format!(
            "<scene version=\"3.0.0\">{}{}</scene>",
            "<texture type=\"t\">".repeat(n),
            "</texture>".repeat(n)
        )
    };
    let at = load_str(&xml(256), "s.xml".as_ref(), &LoadOptions::default());
    assert!(at.is_ok(), "{:?}", at.err());
    let over = load_str(&xml(257), "s.xml".as_ref(), &LoadOptions::default()).unwrap_err();
    assert!(over.to_string().contains("deeper than 256"), "{over}");
}

#[test]
fn entity_expansion_is_bounded() {
    // Billion laughs: 10 levels of 10 references, 1.2 KB of text.
    let mut dtd = String::from("<!ENTITY l0 \"lollollollollollollollollollol\">\n");
    for i in 1..10 {
        dtd.push_str(&format!(
            "<!ENTITY l{i} \"{}\">\n",
            format!("&l{};", i - 1).repeat(10)
        ));
    }
    let text = format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE scene [\n{dtd}]>\n{}",
        scene("<shape type=\"sphere\"><string name=\"x\" value=\"&l9;\"/></shape>")
    );
    assert!(text.len() < 4000);
    render_fails(
        "xml_entities",
        &[("s.xml", text.as_bytes())],
        &["s.xml:3:", "expand to at least", "--limit xml-expansion"],
    );
}

#[test]
fn default_expansion_is_bounded() {
    // Each default is ten of the one before: d8 would be 1 GB.
    let mut body = String::from("<default name=\"d0\" value=\"0123456789\"/>\n");
    for i in 1..9 {
        body.push_str(&format!(
            "<default name=\"d{i}\" value=\"{}\"/>\n",
            format!("$d{}", i - 1).repeat(10)
        ));
    }
    body.push_str("<shape type=\"sphere\"><string name=\"x\" value=\"$d8\"/></shape>");
    let text = scene(&body);
    assert!(text.len() < 2000);
    render_fails(
        "xml_defaults",
        &[("s.xml", text.as_bytes())],
        &["s.xml:", "past the limit", "--limit xml-expansion"],
    );
}

#[test]
fn include_fan_out_is_bounded() {
    // f0 includes f1 twice, f1 includes f2 twice, ...: 2^25 includes.
    let mut files: Vec<(String, String)> = Vec::new();
    for i in 0..25 {
        let inc = format!("<include filename=\"f{}.xml\"/>", i + 1);
        files.push((
            format!("f{i}.xml"),
            format!("<scene version=\"3.0.0\">{inc}{inc}</scene>"),
        ));
    }
    files.push(("f25.xml".into(), "<scene version=\"3.0.0\"/>".into()));
    let top = scene("<include filename=\"f0.xml\"/>");
    let mut all: Vec<(&str, &[u8])> = vec![("s.xml", top.as_bytes())];
    all.extend(files.iter().map(|(n, t)| (n.as_str(), t.as_bytes())));
    render_fails(
        "xml_fan_out",
        &all,
        &[".xml:", "more than 1024 includes", "--limit includes"],
    );
}

#[test]
fn fifos_and_devices_are_refused_before_opening() {
    let dir = case_dir("xml_fifo");
    mkfifo(&dir.join("pipe.xml"));
    std::fs::write(dir.join("s.xml"), scene("<include filename=\"pipe.xml\"/>")).unwrap();
    let run = run_capped(&dir, &["render", "s.xml", "-o", "out.exr", "-q"]);
    assert_clean_failure("xml_fifo", &run, &["s.xml:", "pipe.xml", "a FIFO"]);
    // The scene itself.
    let run = run_capped(&dir, &["render", "pipe.xml", "-o", "out.exr", "-q"]);
    assert_clean_failure("xml_fifo_scene", &run, &["pipe.xml", "a FIFO"]);
    let run = run_capped(&dir, &["render", "/dev/zero", "-o", "out.exr", "-q"]);
    assert_clean_failure("xml_dev_zero", &run, &["/dev/zero", "a device"]);
    // A mesh or texture named as a device is not "file not found".
    render_fails(
        "xml_dev_zero_mesh",
        &[("s.xml", mesh_scene("ply", "/dev/zero").as_bytes())],
        &["s.xml:", "/dev/zero", "a device"],
    );
}

#[test]
fn huge_films_and_sample_counts_are_refused() {
    let film = |w: u32, h: u32| {
        format!(
            r#"<scene version="3.0.0"><sensor type="perspective">
  <film type="hdrfilm"><integer name="width" value="{w}"/><integer name="height" value="{h}"/></film></sensor></scene>"#
        )
    };
    render_fails(
        "xml_film",
        &[("s.xml", film(65536, 65536).as_bytes())],
        &["s.xml:2:", "65536×65536", "--limit film-pixels"],
    );
    let spp = scene("").replace("value=\"1\"/></sampler>", "value=\"16777217\"/></sampler>");
    render_fails(
        "xml_spp",
        &[("s.xml", spp.as_bytes())],
        &["s.xml:", "sample_count"],
    );
}

#[test]
fn a_scene_reaching_1e19_is_refused() {
    let body = r#"<shape type="sphere"><point name="center" value="1e19, 0, 0"/></shape>
<shape type="rectangle"><transform name="to_world"><scale value="1e19"/></transform></shape>"#;
    render_fails(
        "xml_extent",
        &[("s.xml", scene(body).as_bytes())],
        &["s.xml:", "coordinates must lie within"],
    );
}

#[test]
fn many_shapes_and_transform_ops_load() {
    // Large but legitimate: 20 000 shapes and one transform of 200 000
    // operations whose product is known (rotations by 0.0018° summing to
    // 360°: the identity). These were quadratic (line and column from the
    // start of the file for every element); the loader is linear now (see
    // the report for the measured times; no timing is asserted).
    use renderer::xml::{load_str, LoadOptions, Value};
    let mut body = String::new();
    for i in 0..20_000 {
        body.push_str(&format!(
            "<shape type=\"sphere\"><float name=\"radius\" value=\"{}\"/></shape>\n",
            1.0 + i as f64
        ));
    }
    body.push_str("<shape type=\"sphere\"><transform name=\"to_world\">");
    body.push_str(&"<rotate y=\"1\" angle=\"0.0018\"/>".repeat(200_000));
    body.push_str("</transform></shape>");
    let xml = format!("<scene version=\"3.0.0\">{body}</scene>");
    let loaded = load_str(&xml, "s.xml".as_ref(), &LoadOptions::default()).unwrap();
    assert_eq!(loaded.root.children.len(), 20_001);
    let last = &loaded.root.children[20_000].node;
    let Value::Transform(m) = last.props[0].value else {
        panic!("not a transform")
    };
    assert!(
        m.abs_diff_eq(glam::Mat4::IDENTITY, 1e-3),
        "200 000 rotations by 0.0018° about y: {m}"
    );
    // An error far into the file still names its line and column.
    let bad = xml.replacen("</transform></shape>", "</transform><oops/></shape>", 1);
    let e = load_str(&bad, "s.xml".as_ref(), &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().starts_with("s.xml:20001:"), "{e}");
}
