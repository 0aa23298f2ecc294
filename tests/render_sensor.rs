//! `fabricgen render --sensor N`: sensor N in file order, as Mitsuba numbers
//! sensors (`mitsuba -s N`, `mi.render(scene, sensor=N)`).
//!
//! The expected image of sensor N of a two-sensor scene is an independent
//! construction: the same scene with every other sensor deleted, rendered
//! with the default sensor. Both must agree bit for bit (same sampler, same
//! seed), and the film size tells the two sensors apart.

use std::path::{Path, PathBuf};

mod common;
use common::run;

fn dir(name: &str) -> PathBuf {
    let d = common::scratch("render_sensor", name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn sensor(origin: &str, w: u32, h: u32) -> String {
    format!(
        r#"    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="{origin}" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="2"/></sampler>
        <film type="hdrfilm"><integer name="width" value="{w}"/><integer name="height" value="{h}"/></film>
    </sensor>
"#
    )
}

fn scene(sensors: &[String]) -> String {
    format!(
        r#"<scene version="3.0.0">
{}    <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.4, 0.2"/></bsdf></shape>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
</scene>
"#,
        sensors.concat()
    )
}

fn render(scene: &Path, extra: &[&str], out: &Path) -> std::process::Output {
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-q",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    run(&args)
}

#[test]
fn sensor_n_is_the_nth_in_file_order() {
    let d = dir("order");
    let (s0, s1) = (sensor("0, 0, 4", 12, 8), sensor("3, 2, 3", 7, 9));
    let both = d.join("both.xml");
    std::fs::write(&both, scene(&[s0.clone(), s1.clone()])).unwrap();
    std::fs::write(d.join("only0.xml"), scene(&[s0])).unwrap();
    std::fs::write(d.join("only1.xml"), scene(&[s1])).unwrap();

    // the pixels, bit for bit (the EXR headers differ: each names the
    // identity of its own scene file)
    let read = |p: &Path| renderer::image::Image::read(p, false).unwrap();
    for (args, alone, size) in [
        (vec![], "only0.xml", (12, 8)),
        (vec!["--sensor", "0"], "only0.xml", (12, 8)),
        (vec!["--sensor", "1"], "only1.xml", (7, 9)),
        (vec!["-s", "1"], "only1.xml", (7, 9)),
    ] {
        let got = d.join("got.exr");
        let o = render(&both, &args, &got);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let want = d.join("want.exr");
        let o = render(&d.join(alone), &[], &want);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(read(&got), read(&want), "{args:?} against {alone}");
        let img = image::open(&got).unwrap();
        assert_eq!((img.width(), img.height()), size, "{args:?}");
    }
    // the two sensors' images differ (the test tells them apart)
    let (a, b) = (d.join("a.exr"), d.join("b.exr"));
    assert!(render(&d.join("only0.xml"), &[], &a).status.success());
    assert!(render(&d.join("only1.xml"), &[], &b).status.success());
    assert_ne!(read(&a), read(&b));
}

#[test]
fn a_sensor_out_of_range_is_an_error_and_writes_nothing() {
    let d = dir("range");
    let f = d.join("two.xml");
    std::fs::write(
        &f,
        scene(&[sensor("0, 0, 4", 4, 4), sensor("0, 4, 4", 4, 4)]),
    )
    .unwrap();
    let out = d.join("out.exr");
    let o = render(&f, &["--sensor", "2"], &out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("two.xml") && err.contains("sensor 2") && err.contains("has 2 sensors"),
        "{err}"
    );
    assert!(!out.exists());
    // a broken sensor other than the rendered one is still an error, as in Mitsuba
    let broken = scene(&[
        sensor("0, 0, 4", 4, 4),
        sensor("0, 4, 4", 4, 4).replace("\"fov\"", "\"fovv\""),
    ]);
    std::fs::write(&f, broken).unwrap();
    let o = render(&f, &[], &out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("fovv"), "{err}");
}
