//! Error of every sampler at equal spp, relative to `independent`, on every
//! reference scene (issue 3).
//!
//! For each `reference/<name>/` the scene is rendered at its test spp with
//! each sampler (`render_with`, the scene's own sampler overridden); the
//! stratified samplers round the count (stratified to a square, multijitter
//! to `rx·ry`, ldsampler to 4ᵏ, zsobol to 2ᵏ), and `independent` is rendered
//! at each rounded count too, so every ratio compares equal spp:
//! `relMSE(sampler, n) / relMSE(independent, n)` against `ref.exr` (below 1:
//! the sampler is better), averaged over `BENCH_SEEDS` seeds. The last line
//! is the geometric mean over scenes.
//!
//! ```sh
//! cargo bench --bench samplers
//! BENCH_SEEDS=4 BENCH_THREADS=2 BENCH_FILTER=cbox cargo bench --bench samplers
//! ```

use renderer::compare::compare;
use renderer::image::Image;
use renderer::sampler::SamplerKind;
use std::collections::HashMap;
use std::path::Path;
use std::time::Instant;

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference");
    let seeds: u64 = env_or("BENCH_SEEDS", 2);
    let threads: usize = env_or(
        "BENCH_THREADS",
        std::thread::available_parallelism().map_or(2, |n| n.get()),
    );
    let filter = std::env::var("BENCH_FILTER").unwrap_or_default();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let kinds: Vec<SamplerKind> = SamplerKind::NAMES
        .iter()
        .skip(1)
        .map(|n| SamplerKind::from_name(n).unwrap())
        .collect();

    let mut names: Vec<String> = std::fs::read_dir(&root)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("meta.json").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(&filter))
        .collect();
    names.sort();
    println!("relMSE ratio to independent at equal spp (mean of {seeds} seeds, {threads} threads); spp in brackets");
    print!("{:<20} {:>5}", "scene", "spp");
    for k in &kinds {
        print!(" {:>18}", k.name());
    }
    println!();
    let start = Instant::now();
    let mut log_sum = vec![0.0f64; kinds.len()];
    for name in &names {
        let dir = root.join(name);
        let meta: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("meta.json")).unwrap()).unwrap();
        let spp = meta["test_spp"].as_u64().unwrap() as u32;
        let defines: Vec<(String, String)> = meta["defines"]
            .as_object()
            .map(|o| {
                o.iter()
                    .map(|(k, v)| {
                        (
                            k.clone(),
                            v.as_str()
                                .map(str::to_string)
                                .unwrap_or_else(|| v.to_string()),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default();
        let loaded = renderer::loader::load_scene(&dir.join("scene.xml"), &defines)
            .expect("reference scene loads");
        let reference = Image::read(&dir.join("ref.exr"), false).unwrap();
        let relmse = |kind: SamplerKind, n: u32| -> f64 {
            (0..seeds)
                .map(|s| {
                    let img = pool.install(|| {
                        renderer::render::render_with(&loaded.scene, kind, n, 1000 + s, &|_| {})
                    });
                    compare(&img, &reference).unwrap().relmse
                })
                .sum::<f64>()
                / seeds as f64
        };
        let mut independent: HashMap<u32, f64> = HashMap::new();
        print!("{name:<20} {spp:>5}");
        for (i, k) in kinds.iter().enumerate() {
            let n = k.sample_count(spp);
            let base = *independent
                .entry(n)
                .or_insert_with(|| relmse(SamplerKind::Independent, n));
            let ratio = relmse(*k, n) / base.max(1e-30);
            log_sum[i] += ratio.ln();
            print!(" {:>11.3} [{n:>4}]", ratio);
        }
        println!();
    }
    print!("{:<20} {:>5}", "geometric mean", "");
    for l in &log_sum {
        print!(" {:>18.3}", (l / names.len().max(1) as f64).exp());
    }
    println!(
        "\n{} scenes in {:.1} s",
        names.len(),
        start.elapsed().as_secs_f64()
    );
}
