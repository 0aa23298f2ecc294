//! Cloth time to error: how long our renderer takes to bring a fabric
//! render to a relative MSE of 0.01 against a converged render of the same
//! scene, on the 3-ply basket close-up and the draped cloth.
//!
//! For each scene it renders a window of the film (`BENCH_CROP`, the
//! middle quarter of each side by default) once at `BENCH_REF_SPP` samples
//! per pixel (the converged reference, cached under
//! `target/bench-cache/`, keyed by the scene file's contents, window, spp
//! and seed; delete it after a change that alters the expected image), then
//! `BENCH_RUNS` times at `BENCH_SPP` with other seeds. With `t` the median
//! render time and `e` the mean relMSE ([`renderer::compare::compare`],
//! `Σ (x − y)² / (y² + 0.01)` per channel), an unbiased estimator's relMSE
//! falls as `1/spp`, so the time to relMSE 0.01 is
//!
//! `t₀.₀₁ = t · e_true / 0.01`, `e_true = e / (1 + BENCH_SPP/BENCH_REF_SPP)`,
//!
//! the factor removing the reference's own noise (its relMSE is
//! `e_true·BENCH_SPP/BENCH_REF_SPP` for the same estimator). It prints
//! `t`, `e`, the samples per second and `t₀.₀₁` per scene. The time is
//! the render's alone (the window's samples, no load or write); run it
//! before and after a change on the same machine and compare the ratio.
//!
//! ```sh
//! cargo bench --bench cloth_time_to_error
//! BENCH_REF_SPP=2048 BENCH_SPP=32 cargo bench --bench cloth_time_to_error
//! ```
//! Environment: `BENCH_SCENES` (comma-separated, default the close-up and
//! the draped scene), `BENCH_SPP` (16), `BENCH_REF_SPP` (1024), `BENCH_RUNS`
//! (3), `BENCH_THREADS` (all cores), `BENCH_CROP` (`x,y,w,h` in film
//! pixels; default the middle quarter of each side).

use renderer::compare::compare;
use renderer::film::Rect;
use renderer::image::Image;
use renderer::render::{run, Control, Job, RenderState};
use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::time::Instant;

const SCENES: &[&str] = &[
    "scenes/fabric_basket_3ply_closeup.xml",
    "scenes/fabric_basket_3ply.xml",
];

/// The relMSE the time is measured to.
const TARGET: f64 = 0.01;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenes: Vec<PathBuf> = match std::env::var("BENCH_SCENES") {
        Ok(s) => s.split(',').map(|s| root.join(s.trim())).collect(),
        Err(_) => SCENES.iter().map(|s| root.join(s)).collect(),
    };
    for scene in scenes {
        bench_scene(root, &scene);
        println!();
    }
}

/// Renders the window `region` of `scene` at `spp` with `seed`; the image and the seconds.
fn render_window(
    scene: &renderer::scene::Scene,
    pool: &rayon::ThreadPool,
    region: Rect,
    spp: u32,
    seed: u64,
) -> (Image, f64) {
    let job = Job {
        region,
        ..Job::full(scene, scene.sampler.kind, spp, seed)
    };
    let t = Instant::now();
    let state = pool.install(|| {
        run(
            scene,
            &job,
            RenderState::new(scene, &job),
            &Control::default(),
        )
    });
    let secs = t.elapsed().as_secs_f64();
    (state.develop(), secs)
}

fn bench_scene(root: &Path, scene_path: &Path) {
    let spp: u32 = env_or("BENCH_SPP", 16);
    let ref_spp: u32 = env_or("BENCH_REF_SPP", 1024);
    let runs: usize = env_or("BENCH_RUNS", 3).max(1);
    let threads: usize = env_or(
        "BENCH_THREADS",
        std::thread::available_parallelism().map_or(2, |n| n.get()),
    );
    let loaded = renderer::loader::load_scene(scene_path, &[]).expect("scene loads");
    let scene = &loaded.scene;
    let full = scene.film.crop_rect();
    let region = match std::env::var("BENCH_CROP") {
        Ok(s) => {
            let v: Vec<u32> = s
                .split(',')
                .map(|x| x.trim().parse().expect("BENCH_CROP is x,y,w,h"))
                .collect();
            assert_eq!(v.len(), 4, "BENCH_CROP is x,y,w,h");
            Rect {
                x: v[0],
                y: v[1],
                w: v[2],
                h: v[3],
            }
        }
        Err(_) => Rect {
            x: full.x + full.w * 3 / 8,
            y: full.y + full.h * 3 / 8,
            w: (full.w / 4).max(1),
            h: (full.h / 4).max(1),
        },
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    println!(
        "scene {} (window {},{} {}×{}, {spp} spp × {runs} runs, reference {ref_spp} spp, {threads} threads)",
        scene_path.display(),
        region.x,
        region.y,
        region.w,
        region.h
    );

    // The converged reference, cached by scene contents, window, spp and seed.
    let ref_seed = 0x7e57_u64;
    let mut h = DefaultHasher::new();
    std::fs::read(scene_path)
        .expect("scene readable")
        .hash(&mut h);
    (region.x, region.y, region.w, region.h, ref_spp, ref_seed).hash(&mut h);
    let cache = root.join("target/bench-cache");
    let stem = scene_path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ref_path = cache.join(format!("{stem}-{:016x}.exr", h.finish()));
    let reference = match Image::read(&ref_path, false) {
        Ok(img) => {
            println!("reference       cached {}", ref_path.display());
            img
        }
        Err(_) => {
            let (img, secs) = render_window(scene, &pool, region, ref_spp, ref_seed);
            std::fs::create_dir_all(&cache).expect("target/bench-cache");
            img.write(&ref_path).expect("reference written");
            println!(
                "reference       rendered in {secs:.1} s, {}",
                ref_path.display()
            );
            img
        }
    };

    let mut times = Vec::new();
    let mut errors = Vec::new();
    for i in 0..runs {
        let (img, secs) = render_window(scene, &pool, region, spp, 1 + i as u64);
        let m = compare(&img, &reference).expect("same window");
        times.push(secs);
        errors.push(m.relmse);
    }
    times.sort_by(f64::total_cmp);
    let t = times[times.len() / 2];
    let e = errors.iter().sum::<f64>() / errors.len() as f64;
    let e_true = e / (1.0 + spp as f64 / ref_spp as f64);
    let samples = region.w as f64 * region.h as f64 * spp as f64;
    println!(
        "render          median {t:.3} s (min {:.3}, max {:.3}), {:.3} Msamples/s",
        times[0],
        times[times.len() - 1],
        samples / t / 1e6
    );
    println!(
        "relMSE          mean {e:.4e} (runs {}), reference noise removed {e_true:.4e}",
        errors
            .iter()
            .map(|e| format!("{e:.3e}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!(
        "time to relMSE {TARGET}: {:.2} s ({:.0} spp)",
        t * e_true / TARGET,
        spp as f64 * e_true / TARGET
    );
}
