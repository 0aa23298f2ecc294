//! Shading cost of the `fabric` material and the render time of a fabric scene.
//!
//! At random shading points (UV uniform over the cloth, `wo`, `wi` uniform on
//! the sphere) it times, per call: the woven-model query alone, the per-hit BSDF build (woven-model query +
//! SpongeCake layers), build + `eval`, build + `pdf`, build + `sample`, and
//! `eval` / `sample` of an already built BSDF. Then it renders the scene at a
//! fixed spp (median of `BENCH_RUNS`).
//!
//! ```sh
//! cargo bench --bench fabric
//! BENCH_SCENE=scenes/fabric_basket_3ply.xml BENCH_SPP=16 cargo bench --bench fabric
//! ```
//! Environment: `BENCH_SCENE` (default `scenes/fabric_twill.xml`), `BENCH_SPP`
//! (16), `BENCH_RUNS` (3), `BENCH_THREADS` (all cores), `BENCH_POINTS`
//! (200000 shading points per measurement).

use renderer::bsdf::Bsdf;
use renderer::bsdf::Material;
use renderer::math::Pcg32;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn sphere(rng: &mut Pcg32) -> glam::Vec3 {
    let z = 2.0 * rng.next_f32() - 1.0;
    let phi = std::f32::consts::TAU * rng.next_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    glam::Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

fn time_ns(n: usize, mut f: impl FnMut(usize) -> f32) -> f64 {
    let t = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        acc += f(i);
    }
    black_box(acc);
    t.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scene_path: PathBuf = root
        .join(std::env::var("BENCH_SCENE").unwrap_or_else(|_| "scenes/fabric_twill.xml".into()));
    let spp: u32 = env_or("BENCH_SPP", 16);
    let runs: usize = env_or("BENCH_RUNS", 3);
    let n: usize = env_or("BENCH_POINTS", 200_000);
    let threads: usize = env_or(
        "BENCH_THREADS",
        std::thread::available_parallelism().map_or(2, |n| n.get()),
    );
    let loaded = renderer::loader::load_scene(&scene_path, &[]).expect("scene loads");
    let fabric = loaded
        .scene
        .materials
        .iter()
        .find_map(|m| match m {
            Material::Fabric(f) => Some(f),
            _ => None,
        })
        .expect("the scene has a fabric material");

    // inputs, drawn once
    let mut rng = Pcg32::new(42, 7);
    let pts: Vec<(glam::Vec2, glam::Vec3, glam::Vec3, f32, glam::Vec2)> = (0..n)
        .map(|_| {
            let uv = glam::Vec2::new(rng.next_f32(), rng.next_f32());
            let (wo, wi) = (sphere(&mut rng), sphere(&mut rng));
            (
                uv,
                wo,
                wi,
                rng.next_f32(),
                glam::Vec2::new(rng.next_f32(), rng.next_f32()),
            )
        })
        .collect();
    let built: Vec<_> = pts
        .iter()
        .map(|p| fabric.bsdf(p.0).expect("valid"))
        .collect();
    let layers: f64 = built
        .iter()
        .map(|b| b.cake.layers().len() as f64)
        .sum::<f64>()
        / n as f64;

    println!(
        "fabric shading, {} ({n} random points, mean {layers:.2} layers, 1 thread)",
        scene_path.display()
    );
    // the whole sample is kept alive, so face, back and flyaway are all computed
    let query = time_ns(n, |i| {
        black_box(fabric.model.query(pts[i].0));
        0.0
    });
    let build = time_ns(n, |i| {
        fabric
            .bsdf(pts[i].0)
            .map_or(0.0, |b| b.cake.transmittance(pts[i].1))
    });
    let build_eval = time_ns(n, |i| {
        let p = &pts[i];
        fabric.bsdf(p.0).map_or(0.0, |b| b.eval(p.1, p.2).x)
    });
    let build_pdf = time_ns(n, |i| {
        let p = &pts[i];
        fabric.bsdf(p.0).map_or(0.0, |b| b.pdf(p.1, p.2))
    });
    let build_sample = time_ns(n, |i| {
        let p = &pts[i];
        fabric
            .bsdf(p.0)
            .ok()
            .and_then(|b| b.sample(p.1, p.3, p.4))
            .map_or(0.0, |s| s.weight.x)
    });
    let eval = time_ns(n, |i| built[i].eval(pts[i].1, pts[i].2).x);
    let sample = time_ns(n, |i| {
        built[i]
            .sample(pts[i].1, pts[i].3, pts[i].4)
            .map_or(0.0, |s| s.weight.x)
    });
    println!("  woven-model query alone                   {query:8.1} ns");
    println!("  build (query + layers + SpongeCake::new)  {build:8.1} ns");
    println!("  build + eval                              {build_eval:8.1} ns");
    println!("  build + pdf                               {build_pdf:8.1} ns");
    println!("  build + sample                            {build_sample:8.1} ns");
    println!("  eval   (prebuilt)                         {eval:8.1} ns");
    println!("  sample (prebuilt)                         {sample:8.1} ns");

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    let (cw, ch) = loaded.scene.film.crop_size;
    let _ = pool.install(|| renderer::render::render(&loaded.scene, 1, 100, &|_| {}));
    let mut times = Vec::new();
    for i in 0..runs {
        let t = Instant::now();
        let _ = black_box(
            pool.install(|| renderer::render::render(&loaded.scene, spp, i as u64, &|_| {})),
        );
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let med = times[times.len() / 2];
    println!(
        "render {cw}×{ch}, {spp} spp, {threads} threads: median {med:.3} s (min {:.3}, max {:.3}), {:.3} Msamples/s",
        times[0],
        times[times.len() - 1],
        cw as f64 * ch as f64 * spp as f64 / med / 1e6
    );
}
