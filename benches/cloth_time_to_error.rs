//! Cloth time to error: how long our renderer takes to bring a fabric
//! render to a relative MSE of 0.01 against a converged render of the same
//! scene, on the 3-ply basket close-up and the draped cloth, for each
//! sampler of `BENCH_SAMPLERS`.
//!
//! For each scene it renders a window of the film (`BENCH_CROP`, the
//! middle quarter of each side by default) once at `BENCH_REF_SPP` samples
//! per pixel with the `independent` sampler (the converged reference, cached
//! under `target/bench-cache/`, keyed by the scene file's contents, window,
//! spp and seed; delete it after a change that alters the expected image).
//! Then, per sampler, it renders the window at 1, 2, 4, 8, ... spp (each
//! rounded as the sampler needs), `BENCH_RUNS` times with other seeds, and
//! stops at the first count whose relMSE is at most 0.01. With `e(n)` the
//! mean relMSE ([`renderer::compare::compare`], `Σ (x − y)² / (y² + 0.01)`
//! per channel) less the reference's own noise, the sample count reaching
//! 0.01 is interpolated between the two counts that bracket it, linearly in
//! `log n` against `log e` (no `1/n` law is assumed: a low-discrepancy
//! sampler's error falls faster), and the time to 0.01 is that count times
//! the render time per sample per pixel (the median times of the counts
//! rendered, summed, over the counts summed).
//!
//! The reference's noise is `e_ref = e_ind(n)·n/(n + BENCH_REF_SPP)`, taken
//! from the `independent` sampler's largest count `n` (an independent
//! sampler's relMSE falls as `1/n`, so measured against a reference of the
//! same estimator it is `c/n + c/BENCH_REF_SPP`); it is subtracted from every
//! sampler's measurement. The `independent` sampler is therefore always
//! measured, first. The time is the render's alone (the window's samples,
//! no load or write); run it before and after a change on the same machine
//! and compare the ratio.
//!
//! ```sh
//! cargo bench --bench cloth_time_to_error
//! BENCH_SAMPLERS=independent,zsobol,ldsampler,multijitter cargo bench --bench cloth_time_to_error
//! ```
//! Environment: `BENCH_SCENES` (comma-separated, default the close-up and
//! the draped scene), `BENCH_SAMPLERS` (comma-separated sampler names,
//! default `independent` and the scene's own sampler), `BENCH_REF_SPP`
//! (1024), `BENCH_RUNS` (4), `BENCH_MAX_SPP` (256, the largest count
//! tried), `BENCH_THREADS` (all cores), `BENCH_CROP` (`x,y,w,h` in film
//! pixels; default the middle quarter of each side).

use renderer::compare::compare;
use renderer::film::Rect;
use renderer::image::Image;
use renderer::render::{run, Control, Job, RenderState};
use renderer::sampler::SamplerKind;
use renderer::scene::Scene;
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

/// Renders the window `region` of `scene` with `kind` at `spp` with `seed`; the image and the seconds.
fn render_window(
    scene: &Scene,
    pool: &rayon::ThreadPool,
    region: Rect,
    kind: SamplerKind,
    spp: u32,
    seed: u64,
) -> (Image, f64) {
    let job = Job {
        region,
        ..Job::full(scene, kind, spp, seed)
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

/// One sample count of one sampler: mean relMSE over the runs and the median seconds.
struct Point {
    spp: u32,
    relmse: f64,
    secs: f64,
}

/// Renders `kind` at 1, 2, 4, ... spp (rounded as it needs) until the
/// relMSE less `e_ref` is at most [`TARGET`] or `max_spp` is passed.
#[allow(clippy::too_many_arguments)]
fn ladder(
    scene: &Scene,
    pool: &rayon::ThreadPool,
    region: Rect,
    kind: SamplerKind,
    reference: &Image,
    runs: usize,
    max_spp: u32,
    e_ref: impl Fn(&[Point]) -> f64,
) -> Vec<Point> {
    let mut points: Vec<Point> = Vec::new();
    let mut n = 1u32;
    while n <= max_spp {
        let spp = kind.sample_count(n);
        n *= 2;
        if points.last().is_some_and(|p| p.spp >= spp) {
            continue;
        }
        let mut times = Vec::new();
        let mut err = 0.0;
        for i in 0..runs {
            let (img, secs) = render_window(scene, pool, region, kind, spp, 1 + i as u64);
            err += compare(&img, reference).expect("same window").relmse;
            times.push(secs);
        }
        times.sort_by(f64::total_cmp);
        points.push(Point {
            spp,
            relmse: err / runs as f64,
            secs: times[times.len() / 2],
        });
        if points.last().unwrap().relmse - e_ref(&points) <= TARGET {
            break;
        }
    }
    points
}

/// The sample count at which `e` (relMSE less the reference noise) crosses
/// [`TARGET`], interpolated in `log n` against `log e` between the bracketing
/// counts; `None` when the ladder never reached it.
fn crossing(points: &[(u32, f64)]) -> Option<f64> {
    let hi = points.iter().position(|&(_, e)| e <= TARGET)?;
    let (n1, e1) = points[hi];
    if hi == 0 {
        return Some(n1 as f64);
    }
    let (n0, e0) = points[hi - 1];
    if !(e1 > 0.0) || e0 <= e1 {
        return Some(n1 as f64);
    }
    let (l0, l1) = ((n0 as f64).ln(), (n1 as f64).ln());
    let s = (TARGET.ln() - e0.ln()) / (e1.ln() - e0.ln());
    Some((l0 + s * (l1 - l0)).exp())
}

fn bench_scene(root: &Path, scene_path: &Path) {
    let ref_spp: u32 = env_or("BENCH_REF_SPP", 1024);
    let runs: usize = env_or("BENCH_RUNS", 4).max(1);
    let max_spp: u32 = env_or("BENCH_MAX_SPP", 256).max(1);
    let threads: usize = env_or(
        "BENCH_THREADS",
        std::thread::available_parallelism().map_or(2, |n| n.get()),
    );
    let loaded = renderer::loader::load_scene(scene_path, &[]).expect("scene loads");
    let scene = &loaded.scene;
    let mut kinds = vec![SamplerKind::Independent];
    match std::env::var("BENCH_SAMPLERS") {
        Ok(s) => {
            for name in s.split(',').map(str::trim) {
                let k = SamplerKind::from_name(name)
                    .unwrap_or_else(|| panic!("BENCH_SAMPLERS: unknown sampler {name:?}"));
                if !kinds.contains(&k) {
                    kinds.push(k);
                }
            }
        }
        Err(_) => {
            if !kinds.contains(&scene.sampler.kind) {
                kinds.push(scene.sampler.kind);
            }
        }
    }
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
        "scene {} (window {},{} {}×{}, {runs} runs per count, reference {ref_spp} spp independent, {threads} threads)",
        scene_path.display(),
        region.x,
        region.y,
        region.w,
        region.h
    );

    // The converged reference (independent sampler), cached by scene contents, window, spp and seed.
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
            let (img, secs) = render_window(
                scene,
                &pool,
                region,
                SamplerKind::Independent,
                ref_spp,
                ref_seed,
            );
            std::fs::create_dir_all(&cache).expect("target/bench-cache");
            img.write(&ref_path).expect("reference written");
            println!(
                "reference       rendered in {secs:.1} s, {}",
                ref_path.display()
            );
            img
        }
    };

    let pixels = region.w as f64 * region.h as f64;
    // The reference's own relMSE, from the independent sampler's largest count.
    let ref_noise = |p: &[Point]| {
        p.last()
            .map_or(0.0, |q| q.relmse * q.spp as f64 / (q.spp + ref_spp) as f64)
    };
    let mut e_ref = 0.0;
    let mut first: Option<(f64, f64)> = None;
    for (i, &kind) in kinds.iter().enumerate() {
        let points = if i == 0 {
            let p = ladder(
                scene, &pool, region, kind, &reference, runs, max_spp, ref_noise,
            );
            e_ref = ref_noise(&p);
            p
        } else {
            ladder(
                scene,
                &pool,
                region,
                kind,
                &reference,
                runs,
                max_spp,
                |_| e_ref,
            )
        };
        let name = kind.name();
        for p in &points {
            println!(
                "{name:<12} {:>4} spp: relMSE {:.4e} (less reference noise {:.4e}), median {:.3} s, {:.3} Msamples/s",
                p.spp,
                p.relmse,
                p.relmse - e_ref,
                p.secs,
                pixels * p.spp as f64 / p.secs / 1e6
            );
        }
        // seconds per sample per pixel, pooled over the ladder (less noisy than one count)
        let per_spp = points.iter().map(|p| p.secs).sum::<f64>()
            / points.iter().map(|p| p.spp as f64).sum::<f64>();
        let e: Vec<(u32, f64)> = points.iter().map(|p| (p.spp, p.relmse - e_ref)).collect();
        match crossing(&e) {
            Some(n) if e[0].1 <= TARGET => println!(
                "{name:<12} time to relMSE {TARGET}: at most {:.3} s (reached at its first count, {n:.0} spp)",
                n * per_spp
            ),
            Some(n) => {
                let t = n * per_spp;
                let ratio = match first {
                    Some((t0, n0)) => format!(
                        ", {:.2}× the independent sampler's time, {:.2}× its spp",
                        t / t0,
                        n / n0
                    ),
                    None => {
                        first = Some((t, n));
                        String::new()
                    }
                };
                println!("{name:<12} time to relMSE {TARGET}: {t:.3} s ({n:.1} spp){ratio}");
            }
            None => println!("{name:<12} time to relMSE {TARGET}: not reached by {max_spp} spp"),
        }
    }
    println!("reference noise {e_ref:.3e} (subtracted)");
}
