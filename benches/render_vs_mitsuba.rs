//! Renders a scene at equal spp in our renderer and in Mitsuba 3.9.1
//! (`llvm_ad_rgb` warm and cold, and `scalar_rgb`, through
//! `reference/bench_mitsuba.py` when `.venv` has Mitsuba) and prints the time
//! ratios, plus the equal-error ratio for scenes with a reference.
//!
//! Our time is the whole `fabricgen render` process (start, scene load, BVH
//! build, render, EXR write), the median of `BENCH_RUNS` runs with seeds
//! `0..BENCH_RUNS`; the in-process render alone is printed beside it.
//! Mitsuba's times are its `mi.render` call: warm (the second render of a
//! loaded scene, JIT kernels compiled), cold (the first, JIT included) and
//! `scalar_rgb`; its load time is not counted. The ratios use our whole
//! process against Mitsuba's warm render.
//!
//! Without `BENCH_SCENE` it runs the Cornell box and one reference scene per
//! feature group of the Mitsuba material, light and camera set ([`GROUPS`]).
//!
//! ```sh
//! cargo bench --bench render_vs_mitsuba                    # every group, 64 spp
//! BENCH_SCENE=reference/shapes/scene.xml BENCH_SPP=128 cargo bench --bench render_vs_mitsuba
//! ```
//! Environment: `BENCH_SCENE` (one scene instead of the groups), `BENCH_SPP`
//! (64), `BENCH_RES` (128, passed as `-D res=`, used where the scene declares
//! it), `BENCH_RUNS` (5), `BENCH_THREADS` (all cores).
//! Equal-error ratio: relative MSE falls as 1/time for an unbiased renderer,
//! so `t_ours·relMSE_ours / (t_mitsuba·relMSE_mitsuba)` is the time ratio at
//! equal error; Mitsuba's relMSE comes from its `mitsuba_test.exr` of the
//! matching `reference/<name>/`, scaled to the bench's spp.

use renderer::compare::compare;
use renderer::image::Image;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// One scene per feature group: the foundation, metals, glass, plastics,
/// textures and normal maps, environment light, spot and directional, thin lens.
const GROUPS: &[&str] = &[
    "scenes/cbox/cbox.xml",
    "reference/metals/scene.xml",
    "reference/glass/scene.xml",
    "reference/plastics/scene.xml",
    "reference/normalmap/scene.xml",
    "reference/checkerboard/scene.xml",
    "reference/envmap/scene.xml",
    "reference/spot_directional/scene.xml",
    "reference/thinlens/scene.xml",
];

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenes: Vec<PathBuf> = match std::env::var("BENCH_SCENE") {
        Ok(s) => vec![root.join(s)],
        Err(_) => GROUPS.iter().map(|s| root.join(s)).collect(),
    };
    for scene in scenes {
        bench_scene(root, scene);
        println!();
    }
}

/// The median of `v` (sorted in place).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Times one scene in both renderers and prints the ratios.
fn bench_scene(root: &Path, scene_path: PathBuf) {
    let spp: u32 = env_or("BENCH_SPP", 64);
    let res: u32 = env_or("BENCH_RES", 128);
    let runs: usize = env_or("BENCH_RUNS", 5);
    let threads: usize = env_or(
        "BENCH_THREADS",
        std::thread::available_parallelism().map_or(2, |n| n.get()),
    );
    // `-D res=` only where the scene declares it (both renderers warn otherwise).
    let declares_res =
        std::fs::read_to_string(&scene_path).is_ok_and(|t| t.contains("name=\"res\""));
    let defines = if declares_res {
        vec![("res".to_string(), res.to_string())]
    } else {
        Vec::new()
    };
    let loaded = renderer::loader::load_scene(&scene_path, &defines).expect("scene loads");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let (cw, ch) = loaded.scene.film.crop_size;
    println!(
        "scene {} ({cw}×{ch}, {spp} spp, {threads} threads); BVH build {:.2} ms",
        scene_path.display(),
        loaded.stats.bvh_build_time.as_secs_f64() * 1e3
    );
    let samples = cw as f64 * ch as f64 * spp as f64;
    // The render alone, in this process (after one warm-up render).
    let _ = pool.install(|| renderer::render::render(&loaded.scene, spp, 100, &|_| {}));
    let mut render_times = Vec::new();
    for i in 0..runs {
        let t = Instant::now();
        let _ = pool.install(|| renderer::render::render(&loaded.scene, spp, i as u64, &|_| {}));
        render_times.push(t.elapsed().as_secs_f64());
    }
    let render_only = median(&mut render_times);
    // The whole process: `fabricgen render` writing an EXR.
    let out_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("render_vs_mitsuba");
    std::fs::create_dir_all(&out_dir).expect("bench output folder");
    let out_exr = out_dir.join("ours.exr");
    let mut times = Vec::new();
    for i in 0..runs {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_fabricgen"));
        cmd.arg("render")
            .arg(&scene_path)
            .args(["--spp", &spp.to_string()])
            .args(["--threads", &threads.to_string()])
            .args(["--seed", &i.to_string()])
            .arg("--quiet")
            .arg("-o")
            .arg(&out_exr);
        for (k, v) in &defines {
            cmd.arg("-D").arg(format!("{k}={v}"));
        }
        let t = Instant::now();
        let status = cmd.output().expect("fabricgen runs");
        times.push(t.elapsed().as_secs_f64());
        assert!(
            status.status.success(),
            "fabricgen render failed: {}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    let image = Image::read(&out_exr, false).ok();
    let (lo, hi) = (
        times.iter().copied().fold(f64::INFINITY, f64::min),
        times.iter().copied().fold(0.0, f64::max),
    );
    let ours = median(&mut times);
    println!(
        "ours process    median {ours:.4} s  (min {lo:.4}, max {hi:.4})  {:.2} Msamples/s; render alone {render_only:.4} s",
        samples / ours / 1e6
    );

    // Mitsuba, side by side in the same run.
    let python = root.join(".venv/bin/python");
    let script = root.join("reference/bench_mitsuba.py");
    if !python.is_file() {
        println!("mitsuba         skipped: no .venv with mitsuba==3.9.1 (see README)");
        return;
    }
    let out = Command::new(&python)
        .arg(&script)
        .arg(&scene_path)
        .args([
            "--spp",
            &spp.to_string(),
            "--threads",
            &threads.max(2).to_string(),
        ])
        .args(
            defines
                .iter()
                .flat_map(|(k, v)| ["-D".to_string(), format!("{k}={v}")]),
        )
        .output()
        .expect("bench_mitsuba.py runs");
    let text = String::from_utf8_lossy(&out.stdout);
    let Some(line) = text.lines().rev().find(|l| l.trim_start().starts_with('{')) else {
        println!(
            "mitsuba         failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return;
    };
    let m: serde_json::Value = serde_json::from_str(line).expect("JSON from bench_mitsuba.py");
    for (label, key) in [
        ("llvm_ad_rgb warm", "llvm_warm_s"),
        ("llvm_ad_rgb cold", "llvm_cold_s"),
        ("scalar_rgb", "scalar_s"),
    ] {
        match m[key].as_f64() {
            Some(t) => println!(
                "mitsuba {label:<16} {t:.4} s   time ratio ours/mitsuba {:.3}",
                ours / t
            ),
            None => println!(
                "mitsuba {label:<16} unavailable ({})",
                m[format!("{}_error", key.trim_end_matches("_s"))]
            ),
        }
    }
    // Equal error, where a reference of this scene exists.
    let refdir = root.join("reference").join(
        scene_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
    );
    let refdir = if refdir.join("ref.exr").is_file() {
        refdir
    } else {
        scene_path.parent().unwrap().to_path_buf()
    };
    let (Ok(reference), Ok(mitsuba), Some(img)) = (
        Image::read(&refdir.join("ref.exr"), false),
        Image::read(&refdir.join("mitsuba_test.exr"), false),
        image,
    ) else {
        return;
    };
    let meta: Option<serde_json::Value> = std::fs::read_to_string(refdir.join("meta.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    let test_spp = meta
        .as_ref()
        .and_then(|m| m["test_spp"].as_f64())
        .unwrap_or(spp as f64);
    if let (Some(a), Some(b), Some(tw)) = (
        compare(&img, &reference),
        compare(&mitsuba, &reference),
        m["llvm_warm_s"].as_f64(),
    ) {
        let mi_rel = b.relmse * test_spp / spp as f64;
        println!(
            "equal error     relMSE ours {:.3e}, mitsuba {:.3e} (scaled from {test_spp} spp); time ratio at equal error vs llvm warm {:.3}",
            a.relmse,
            mi_rel,
            ours * a.relmse / (tw * mi_rel)
        );
    }
}
