//! `fabricgen generate` end to end: the files it writes, that they read back
//! (the WIF draft equals the generated one and obeys the rules, the albedo
//! PNG is seamless, the scene loads), determinism for a seed, `--image`,
//! `--render` with `--view closeup|full|both` (the same images as `render
//! --sensor 0|1` of the written scene), `--mesh` (the mesh is referenced and
//! never written, also through `../`), that the files written do not
//! depend on the working directory or on a `shared/` folder beside it, and
//! that a prompt's numbers give the draft `fabricgen draft` builds or a
//! repair stated in `params.json` and on stderr.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::run;

fn dir(name: &str) -> PathBuf {
    common::scratch("generate_cli", name)
}

fn albedo(path: &Path) -> fabric_generate::albedo::Albedo {
    let img = image::open(path).expect("albedo.png").to_rgb8();
    assert_eq!(img.width(), img.height());
    fabric_generate::albedo::Albedo {
        size: img.width() as usize,
        pixels: img
            .pixels()
            .map(|p| fabric::color::srgb8_to_linear3(p.0))
            .collect(),
    }
}

#[test]
fn writes_the_files_and_they_read_back() {
    let out = dir("herringbone");
    let o = run(&[
        "generate",
        "navy wool herringbone, slightly worn",
        "-o",
        out.to_str().unwrap(),
        "--albedo-size",
        "128",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "draft.wif",
        "params.json",
        "albedo.png",
        "cloth_draped.obj",
        "scene.xml",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let d = fabric::wif::read_draft(&out.join("draft.wif")).expect("draft.wif reads");
    assert_eq!((d.width, d.height), (16, 4));
    assert!(fabric::rules::check_with(&d, &fabric::rules::Limits::target_16()).is_ok());
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("params.json")).unwrap()).unwrap();
    assert_eq!(p["weave"]["family"]["value"], "herringbone");
    assert_eq!(p["yarn"]["fibre"]["value"], "woolen wool");
    assert!(p["optics"]["alpha"]["reason"]
        .as_str()
        .unwrap()
        .contains("roughness"));
    assert!(p["yarn"]["sliding"]["value"].as_f64().unwrap() > 0.0);
    let a = albedo(&out.join("albedo.png"));
    assert_eq!(a.size, 128);
    assert!(fabric_generate::albedo::seam_energy(&a).seamless());
    let xml = std::fs::read_to_string(out.join("scene.xml")).unwrap();
    assert!(
        xml.contains("type=\"fabric\"")
            && xml.contains("draft.wif")
            && xml.contains("albedo.png")
            && xml.contains("cloth_draped.obj")
            && xml.contains("<string name=\"albedo_mode\" value=\"reflectance\"/>")
    );
    assert_eq!(xml.matches("<sensor").count(), 2);
}

#[test]
fn deterministic_for_a_seed_and_seed_sensitive() {
    let (a, b, c) = (dir("seed_a"), dir("seed_b"), dir("seed_c"));
    for (d, s) in [(&a, "3"), (&b, "3"), (&c, "4")] {
        let o = run(&[
            "generate",
            "pale pink floral cotton",
            "--seed",
            s,
            "--albedo-size",
            "64",
            "-o",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success());
    }
    let read = |d: &Path, f: &str| std::fs::read(d.join(f)).unwrap();
    for f in ["draft.wif", "params.json", "albedo.png", "scene.xml"] {
        assert_eq!(read(&a, f), read(&b, f), "{f}");
    }
    assert_ne!(read(&a, "albedo.png"), read(&c, "albedo.png"));
}

#[test]
fn image_becomes_a_tileable_albedo() {
    let out = dir("photo");
    std::fs::create_dir_all(&out).unwrap();
    // a non-tileable "photo": a shaded print
    let img = image::RgbImage::from_fn(90, 70, |x, y| {
        let s = 0.4 + 0.6 * x as f32 / 90.0;
        let c = if (x / 15 + y / 15) % 2 == 0 {
            [200.0, 40.0, 40.0]
        } else {
            [40.0, 40.0, 180.0]
        };
        image::Rgb([(c[0] * s) as u8, (c[1] * s) as u8, (c[2] * s) as u8])
    });
    let photo = out.join("photo.png");
    img.save(&photo).unwrap();
    let o = run(&[
        "generate",
        "cotton print",
        "--image",
        photo.to_str().unwrap(),
        "--albedo-size",
        "64",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(fabric_generate::albedo::seam_energy(&albedo(&out.join("albedo.png"))).seamless());
    // a missing photo is an error naming it
    let o = run(&[
        "generate",
        "x",
        "--image",
        "/nonexistent/p.png",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/p.png"));
}

#[test]
fn render_views_are_the_scene_sensors() {
    let out = dir("render");
    let small = ["--spp", "1", "--res", "16", "--albedo-size", "32"];
    let mut args = vec!["generate", "ivory silk satin", "--render"];
    args.extend(small);
    let o_dir = out.to_str().unwrap();
    args.extend(["-o", o_dir]);
    let o = run(&args);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{}{}",
        stdout,
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.join("closeup.png").is_file() && out.join("closeup.exr").is_file());
    assert!(!out.join("full.png").exists());
    let closeup = std::fs::read(out.join("closeup.exr")).unwrap();

    args.extend(["--view", "both"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(out.join("closeup.exr")).unwrap(), closeup);
    let full = std::fs::read(out.join("full.exr")).unwrap();
    assert_ne!(full, closeup, "the full view is another camera");

    // the same images as rendering the written scene's sensors 0 and 1
    let scene = out.join("scene.xml");
    for (sensor, name) in [("0", "closeup.exr"), ("1", "full.exr")] {
        let img = out.join(format!("sensor{sensor}.exr"));
        let o = run(&[
            "render",
            scene.to_str().unwrap(),
            "--sensor",
            sensor,
            "--spp",
            "1",
            "-D",
            "res=16",
            "-q",
            "-o",
            img.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        // the same pixels, bit for bit (render's header also names the
        // render's identity, which generate's close-up does not)
        let pixels = |p: &Path| renderer::image::Image::read(p, false).unwrap();
        assert_eq!(pixels(&img), pixels(&out.join(name)), "sensor {sensor}");
    }
    // --view without --render is an error
    let o = run(&["generate", "x", "--view", "full", "-o", o_dir]);
    assert!(!o.status.success());
}

/// A 2 x 2 cm quad with UVs, as a user's own mesh.
const QUAD_OBJ: &str = "# a user's mesh\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";

#[test]
fn mesh_is_referenced_and_never_written() {
    let base = dir("mesh");
    let out = base.join("out");
    std::fs::create_dir_all(base.join("meshes/sub")).unwrap();
    let mesh = base.join("meshes/garment.obj");
    std::fs::write(&mesh, QUAD_OBJ).unwrap();
    // the mesh through `../`, and a mesh where the generated cloth would go
    std::fs::create_dir_all(out.join("sub")).unwrap();
    let inside = out.join("cloth_draped.obj");
    std::fs::write(&inside, QUAD_OBJ).unwrap();
    for (given, expected_ref) in [
        (
            base.join("meshes/sub/../garment.obj"),
            "../meshes/garment.obj",
        ),
        (out.join("sub/../cloth_draped.obj"), "cloth_draped.obj"),
    ] {
        let o = run(&[
            "generate",
            "navy wool twill",
            "--albedo-size",
            "32",
            "--mesh",
            given.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(std::fs::read_to_string(&mesh).unwrap(), QUAD_OBJ);
        assert_eq!(std::fs::read_to_string(&inside).unwrap(), QUAD_OBJ);
        let xml = std::fs::read_to_string(out.join("scene.xml")).unwrap();
        assert!(
            xml.contains(&format!(
                "<shape type=\"obj\">\n        <string name=\"filename\" value=\"{expected_ref}\"/>"
            )),
            "{xml}"
        );
        // the scene loads with the user's 2 triangles as the cloth
        let l = renderer::loader::load_scene(&out.join("scene.xml"), &[]).unwrap();
        assert_eq!(
            l.stats.triangles,
            2 + 2 + 2 + 2,
            "quad + swatch + ground + light"
        );
    }
    // not a mesh, no UVs, missing: errors naming the file, nothing written
    let no_uv = base.join("meshes/no_uv.obj");
    std::fs::write(&no_uv, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let fresh = base.join("fresh");
    for (m, why) in [
        (no_uv.clone(), "no texture coordinates"),
        (base.join("meshes/none.obj"), "no such file"),
        (out.join("scene.xml"), "expected an .obj"),
    ] {
        let o = run(&[
            "generate",
            "x",
            "--mesh",
            m.to_str().unwrap(),
            "-o",
            fresh.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(why), "{err}");
        assert!(
            err.contains(m.file_name().unwrap().to_str().unwrap()),
            "{err}"
        );
        assert!(!fresh.exists(), "nothing is written on an error");
    }
}

#[test]
fn an_input_inside_the_output_folder_is_not_overwritten() {
    let out = dir("photo_inside");
    std::fs::create_dir_all(&out).unwrap();
    let photo = out.join("albedo.png");
    image::RgbImage::from_fn(16, 16, |x, y| {
        image::Rgb([(x * 16) as u8, (y * 16) as u8, 90])
    })
    .save(&photo)
    .unwrap();
    let before = std::fs::read(&photo).unwrap();
    let o = run(&[
        "generate",
        "cotton print",
        "--image",
        out.join("./albedo.png").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("refusing to write the albedo"),
        "{err}"
    );
    assert_eq!(std::fs::read(&photo).unwrap(), before);
    assert!(!out.join("scene.xml").exists(), "nothing is written");
}

/// The files `generate` writes, run from `cwd` with only `envs` set.
fn generate_in(cwd: &Path, out: &Path, envs: &[(&str, &Path)]) -> Vec<(String, Vec<u8>)> {
    let mut c = Command::new(env!("CARGO_BIN_EXE_fabricgen"));
    c.current_dir(cwd)
        .args([
            "generate",
            "traditional plain cotton",
            "--albedo-size",
            "32",
            "-o",
        ])
        .arg(out)
        .env_clear();
    for (k, v) in envs {
        c.env(k, v);
    }
    let o = c.output().expect("run fabricgen");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn output_does_not_depend_on_the_directory_or_a_shared_folder() {
    let base = dir("cwd");
    let alone = base.join("alone");
    // a checkout with `shared/` beside it (and the variable that once named
    // a WIF folder), whose WIF folder holds a plain weave that would win the
    // tie of the collection's plain drafts by name if it were read
    let work = base.join("beside/work");
    let shared = base.join("beside/shared");
    std::fs::create_dir_all(&alone).unwrap();
    std::fs::create_dir_all(&work).unwrap();
    std::fs::create_dir_all(shared.join("data/wif")).unwrap();
    let plain = fabric::spec::parse_weave("plain").unwrap().draft().unwrap();
    fabric::wif::write_file(&shared.join("data/wif/aaa-plain_decoy.wif"), &plain).unwrap();
    let a = generate_in(&alone, &base.join("out_alone"), &[]);
    let b = generate_in(
        &work,
        &base.join("out_beside"),
        &[("FABRICGEN_WIF_DIR", shared.join("data/wif").as_path())],
    );
    assert_eq!(
        a.iter().map(|f| &f.0).collect::<Vec<_>>(),
        [
            "albedo.png",
            "cloth_draped.obj",
            "draft.wif",
            "params.json",
            "scene.xml"
        ]
    );
    for (fa, fb) in a.iter().zip(&b) {
        assert!(fa == fb, "{} differs", fa.0);
    }
    let params =
        String::from_utf8_lossy(&a.iter().find(|f| f.0 == "params.json").unwrap().1).into_owned();
    assert!(
        params.contains("hw-12871") && !params.contains("decoy"),
        "{params}"
    );
}

#[test]
fn a_prompt_collection_runs_as_an_array_job() {
    let out = dir("collection");
    std::fs::create_dir_all(&out).unwrap();
    let list = out.join("prompts.txt");
    std::fs::write(
        &list,
        "# a collection\nraw indigo denim\n\nred tartan wool\n  ivory silk satin, 8-end  \n",
    )
    .unwrap();
    let gen = |task: &[(&str, &str)], args: &[&str], to: &Path| {
        let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
            .args([
                "generate",
                "--prompts",
                list.to_str().unwrap(),
                "--albedo-size",
                "32",
                "-o",
            ])
            .arg(to)
            .args(args)
            .env_remove("SLURM_ARRAY_TASK_ID")
            .env_remove("JOB_COMPLETION_INDEX")
            .envs(task.iter().copied())
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let names = [
        "001-raw-indigo-denim",
        "002-red-tartan-wool",
        "003-ivory-silk-satin-8-end",
    ];
    let all = out.join("all");
    gen(&[], &[], &all);
    let mut listed: Vec<String> = std::fs::read_dir(&all)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    listed.sort();
    assert_eq!(listed, names);

    // two Slurm array tasks split the collection; the folders are the same
    let split = out.join("split");
    for id in ["1", "2"] {
        let env = [
            ("SLURM_ARRAY_TASK_ID", id),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
        ];
        let said = gen(&env, &["--task", "auto"], &split);
        assert!(
            said.contains(&format!("task {id}/2 (from Slurm array task {id})")),
            "{said}"
        );
    }
    for name in names {
        for f in ["draft.wif", "params.json", "albedo.png", "scene.xml"] {
            assert_eq!(
                std::fs::read(all.join(name).join(f)).unwrap(),
                std::fs::read(split.join(name).join(f)).unwrap(),
                "{name}/{f}"
            );
        }
    }
    // a Kubernetes task beyond the prompts has nothing to do, and says so
    let said = gen(
        &[("JOB_COMPLETION_INDEX", "0"), ("FABRICGEN_TASK_COUNT", "5")],
        &["--task", "auto"],
        &out.join("k8s"),
    );
    assert!(said.contains("none of the 3 prompts"), "{said}");

    let empty = out.join("empty.txt");
    std::fs::write(&empty, "# nothing\n\n").unwrap();
    let o = run(&[
        "generate",
        "--prompts",
        empty.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("empty.txt") && e.contains("no prompts"), "{e}");
    let o = run(&[
        "generate",
        "a prompt",
        "--prompts",
        list.to_str().unwrap(),
        "-o",
        "x",
    ]);
    assert!(
        !o.status.success(),
        "a prompt and --prompts exclude each other"
    );
}

#[test]
fn written_numbers_agree_with_the_draft_command_and_repairs_reach_stderr() {
    // within the limits: `generate` weaves the draft `fabricgen draft` builds
    let out = dir("twill_5_5");
    let o = run(&[
        "generate",
        "grey twill 5/5",
        "-o",
        out.to_str().unwrap(),
        "--albedo-size",
        "16",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!String::from_utf8_lossy(&o.stderr).contains("repaired"));
    let wif = out.join("draft.wif");
    let generated = fabric::wif::read_draft(&wif).expect("draft.wif reads");
    let draft = run(&["draft", "twill 5/5 Z"]);
    let by_draft = run(&["draft", wif.to_str().unwrap()]);
    assert!(draft.status.success() && by_draft.status.success());
    let picture = |o: &std::process::Output| {
        let t = String::from_utf8_lossy(&o.stdout).to_string();
        t.lines()
            .filter(|l| !l.is_empty() && l.chars().all(|c| c == '#' || c == '.'))
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    assert_eq!((generated.width, generated.height), (10, 10));
    assert_eq!(picture(&draft).len(), 10, "{:?}", picture(&draft));
    assert_eq!(picture(&draft), picture(&by_draft));
    // beyond them: the repair is in params.json and on stderr
    let out = dir("twill_99_1");
    let o = run(&[
        "generate",
        "twill 99/1",
        "-o",
        out.to_str().unwrap(),
        "--albedo-size",
        "16",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("repaired: twill 99/1") && err.contains("8/1"),
        "{err}"
    );
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("params.json")).unwrap()).unwrap();
    assert!(p["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().starts_with("repaired: twill 99/1")));
    assert_eq!(p["weave"]["repeat"], serde_json::json!([9, 9]));
}
