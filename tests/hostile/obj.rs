//! OBJ meshes: `mtllib` naming a device or a FIFO, the OBJ itself a device,
//! bad indices, degenerate and coincident triangles.

use super::common::*;

const QUAD: &str = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n";

#[test]
fn mtllib_is_never_opened() {
    for (name, target) in [("obj_mtl_zero", "/dev/zero"), ("obj_mtl_fifo", "pipe.mtl")] {
        let dir = case_dir(name);
        mkfifo(&dir.join("pipe.mtl"));
        std::fs::write(dir.join("m.obj"), format!("mtllib {target}\n{QUAD}")).unwrap();
        std::fs::write(dir.join("s.xml"), mesh_scene("obj", "m.obj")).unwrap();
        let run = run_capped(&dir, &["render", "s.xml", "-o", "out.exr", "-q"]);
        assert_eq!(run.code, Some(0), "{name}: {}", run.stderr);
    }
}

#[test]
fn bad_obj_files_fail_cleanly() {
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "obj_index",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
            &["m.obj"],
        ),
        ("obj_negative", "v 0 0 0\nf -5 -6 -7\n", &["m.obj"]),
        (
            "obj_nan",
            "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
            &["m.obj"],
        ),
        ("obj_no_faces", "v 0 0 0\n", &["m.obj", "no faces"]),
        ("obj_binary", "\u{0}\u{1}\u{2}\u{ff}garbage", &["m.obj"]),
    ];
    for (name, obj, expect) in cases {
        let s = mesh_scene("obj", "m.obj");
        render_fails(
            name,
            &[("s.xml", s.as_bytes()), ("m.obj", obj.as_bytes())],
            expect,
        );
    }
}

#[test]
fn degenerate_and_coincident_triangles_load() {
    // 20 000 degenerate triangles (three equal corners) and 30 000 copies of
    // one triangle, beside a quad that faces the camera.
    let mut obj = String::from(QUAD);
    obj.push_str("v 0.5 0.5 0\nv 0.2 0.1 0\nv 0.1 0.3 0\n");
    for _ in 0..20_000 {
        obj.push_str("f 5 5 5\n");
    }
    for _ in 0..30_000 {
        obj.push_str("f 5 6 7\n");
    }
    let s = mesh_scene("obj", "m.obj");
    render_succeeds(
        "obj_degenerate",
        &[("s.xml", s.as_bytes()), ("m.obj", obj.as_bytes())],
    );
}
