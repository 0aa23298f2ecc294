//! Choosing the sampler: `<sampler type=...>` in a scene (with Mitsuba's
//! sample-count rounding and its warning), `fabricgen render --sampler`, and
//! determinism for any thread count with every sampler.

use renderer::sampler::SamplerKind;
use std::path::{Path, PathBuf};
use std::process::Command;

fn scene_file(name: &str, sampler: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("sampler_choice");
    std::fs::create_dir_all(&d).unwrap();
    let path = d.join(name);
    let xml = format!(
        r#"<scene version="3.0.0">
    <integrator type="direct"/>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        {sampler}
        <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="20"/></film>
    </sensor>
    <shape type="disk"><transform name="to_world"><scale x="0.6" y="0.3"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform></shape>
    <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/></shape>
</scene>"#
    );
    std::fs::write(&path, xml).unwrap();
    path
}

#[test]
fn scene_sampler_with_mitsuba_rounding() {
    let cases = [
        (
            "stratified",
            10,
            SamplerKind::Stratified { jitter: false },
            16,
            "<boolean name=\"jitter\" value=\"false\"/>",
        ),
        (
            "multijitter",
            10,
            SamplerKind::Multijitter { jitter: true },
            12,
            "",
        ),
        ("ldsampler", 20, SamplerKind::LdSampler, 64, ""),
        ("zsobol", 5, SamplerKind::ZSobol, 8, ""),
        ("independent", 5, SamplerKind::Independent, 5, ""),
    ];
    for (name, spp, kind, rounded, extra) in cases {
        let path = scene_file(
            &format!("{name}.xml"),
            &format!(
                r#"<sampler type="{name}"><integer name="sample_count" value="{spp}"/>{extra}</sampler>"#
            ),
        );
        let loaded = renderer::loader::load_scene(&path, &[]).unwrap();
        assert_eq!(loaded.scene.sampler.kind, kind);
        assert_eq!(loaded.scene.sampler.spp, rounded, "{name}");
        let warned = loaded
            .warnings
            .iter()
            .any(|w| w.message.contains(&format!("{spp} rounded to {rounded}")));
        assert_eq!(warned, spp != rounded, "{name}: {:?}", loaded.warnings);
    }
    let bad = scene_file("bad.xml", r#"<sampler type="sobol"/>"#);
    let e = renderer::loader::load_scene(&bad, &[])
        .err()
        .expect("unknown sampler is an error")
        .to_string();
    assert!(
        e.contains("sobol") && e.contains("zsobol") && e.contains("bad.xml"),
        "{e}"
    );
    let bad = scene_file(
        "bad_jitter.xml",
        r#"<sampler type="ldsampler"><boolean name="jitter" value="false"/></sampler>"#,
    );
    assert!(
        renderer::loader::load_scene(&bad, &[]).is_err(),
        "ldsampler has no jitter parameter"
    );
}

#[test]
fn every_sampler_is_deterministic_for_any_thread_count() {
    let path = scene_file("determinism.xml", "");
    let loaded = renderer::loader::load_scene(&path, &[]).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    for name in SamplerKind::NAMES {
        let kind = SamplerKind::from_name(name).unwrap();
        let a = one.install(|| renderer::render::render_with(&loaded.scene, kind, 4, 5, &|_| {}));
        let b = three.install(|| renderer::render::render_with(&loaded.scene, kind, 4, 5, &|_| {}));
        assert!(
            a.pixels
                .iter()
                .zip(&b.pixels)
                .all(|(x, y)| x.to_array().map(f32::to_bits) == y.to_array().map(f32::to_bits)),
            "{name}"
        );
        let c = one.install(|| renderer::render::render_with(&loaded.scene, kind, 4, 6, &|_| {}));
        assert_ne!(a, c, "{name}: another seed gives other noise");
    }
}

#[test]
fn cli_sampler_override() {
    let path = scene_file("cli.xml", "");
    let out = path.with_extension("exr");
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_fabricgen"))
            .arg("render")
            .arg(&path)
            .args(args)
            .output()
            .unwrap()
    };
    let r = run(&[
        "-o",
        out.to_str().unwrap(),
        "--sampler",
        "zsobol",
        "--spp",
        "5",
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "{err}");
    assert!(
        err.contains("5 rounded to 8") && err.contains("(zsobol)"),
        "{err}"
    );
    assert!(out.is_file());
    let r = run(&["--sampler", "halton"]);
    assert!(!r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("ldsampler"));
}
