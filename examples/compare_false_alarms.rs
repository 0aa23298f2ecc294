//! Measures the false-alarm rate of the consistency test of `fabricgen
//! compare` (`renderer::compare::consistency`) on real renders: every scene
//! of `reference/`, at its test spp, judged against itself. Each trial
//! renders four images with fresh seeds (two per side); both sides are our
//! renderer, so the renders agree by construction and every "differs" is a
//! false alarm. Prints, per family level α, how many trials the test would
//! have called "differs", and the error-ratio alarms at the default bound.
//!
//! ```sh
//! cargo run --release --example compare_false_alarms            # 5 trials per scene
//! TRIALS=10 SCENES=cbox,glass cargo run --release --example compare_false_alarms
//! ```

use renderer::compare::{test_consistency, Criterion, Side};
use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference");
    let trials: u64 = std::env::var("TRIALS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let only: Option<Vec<String>> = std::env::var("SCENES")
        .ok()
        .map(|s| s.split(',').map(str::to_string).collect());
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("index.json")).unwrap()).unwrap();
    let alphas = [1e-3, 1e-2, 5e-2];
    let mut alarms = [0usize; 3];
    let mut ratio_alarms = 0;
    let mut total = 0;
    let mut worst: Vec<(f64, String)> = Vec::new();
    for s in index["scenes"].as_array().unwrap() {
        let name = s["name"].as_str().unwrap();
        if only.as_ref().is_some_and(|o| !o.iter().any(|n| n == name)) {
            continue;
        }
        let defines: Vec<(String, String)> = s["defines"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, v)| (k.clone(), v.as_str().unwrap().to_string()))
            .collect();
        let spp = s["test_spp"].as_u64().unwrap() as u32;
        let scene = renderer::loader::load_scene(&root.join(name).join("scene.xml"), &defines)
            .unwrap()
            .scene;
        let mut line = format!("{name:<20}");
        for t in 0..trials {
            let seeds = [100 + 4 * t, 101 + 4 * t, 102 + 4 * t, 103 + 4 * t];
            let r: Vec<_> = seeds
                .iter()
                .map(|&seed| renderer::render::render(&scene, spp, seed, &|_| {}))
                .collect();
            let c = test_consistency(
                Side::pair(&r[0], &r[1], spp as f64),
                Side::pair(&r[2], &r[3], spp as f64),
                &Criterion::default(),
            )
            .unwrap();
            total += 1;
            for (k, a) in alphas.iter().enumerate() {
                if c.p_family < *a {
                    alarms[k] += 1;
                }
            }
            if c.error_ratio_exceeds() {
                ratio_alarms += 1;
            }
            worst.push((c.p_family, format!("{name} trial {t}")));
            line += &format!(" {:.2e}", c.p_family);
        }
        println!("{line}");
    }
    worst.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!("\n{total} trials (our renderer against itself, 4 fresh seeds per trial)");
    for (k, a) in alphas.iter().enumerate() {
        println!(
            "alpha {a:.0e}: {} false alarms ({:.2}%)",
            alarms[k],
            100.0 * alarms[k] as f64 / total as f64
        );
    }
    println!("error ratio significantly above 1.15: {ratio_alarms}");
    println!("smallest family p-values:");
    for (p, w) in worst.iter().take(5) {
        println!("  {p:.3e}  {w}");
    }
}
