//! `fabricgen generate` end to end: the files it writes, that they read back
//! (the WIF draft equals the generated one and obeys the rules, the albedo
//! PNG is seamless, the scene loads up to the fabric plugin), determinism for
//! a seed, `--image`, and `--render` (renders when the renderer has the
//! `fabric` plugin, else says it skipped).

use std::path::{Path, PathBuf};
use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .output()
        .expect("run fabricgen")
}

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("generate_cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn albedo(path: &Path) -> fabric::generate::albedo::Albedo {
    let img = image::open(path).expect("albedo.png").to_rgb8();
    assert_eq!(img.width(), img.height());
    fabric::generate::albedo::Albedo {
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
    assert!(fabric::generate::albedo::seam_energy(&a).seamless());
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
    assert!(fabric::generate::albedo::seam_energy(&albedo(&out.join("albedo.png"))).seamless());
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
fn render_renders_or_says_it_skipped() {
    let out = dir("render");
    let o = run(&[
        "generate",
        "ivory silk satin",
        "--render",
        "--spp",
        "1",
        "--res",
        "16",
        "-o",
        out.to_str().unwrap(),
        "--albedo-size",
        "32",
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{}{}",
        stdout,
        String::from_utf8_lossy(&o.stderr)
    );
    let rendered = out.join("closeup.png").is_file();
    assert!(rendered || stdout.contains("render skipped"), "{stdout}");
    if rendered {
        assert!(out.join("closeup.exr").is_file());
    }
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
