//! Every scene in `reference/` rendered by us at the test spp, twice (seeds
//! 7 and 8), and judged against Mitsuba 3.9.1 exactly as `fabricgen compare
//! SCENE --mitsuba` judges (`renderer::compare::consistency`, default
//! [`Criterion`]): our two renders against Mitsuba's two at the same spp
//! (`mitsuba_test.exr`, `mitsuba_test2.exr`, seeds 1 and 2). A scene passes
//! when no channel's mean bias, and no block at any scale, differs
//! significantly by more than 1 % of its value (family-wise α = 10⁻³ per
//! scene), and our error at equal spp is not significantly above 1.15×
//! Mitsuba's. The 1 % tolerance is the former test's bias floor, now applied
//! per block too. Without it `twosided` fails: its red channel is 0.15 %
//! darker than Mitsuba's over the image (z 4.1) and 1.1 % darker on the
//! front of the one-child `twosided` rectangle (`fabricgen compare
//! reference/twosided/scene.xml --mitsuba` shows the region), a real
//! difference the former whole-image bias test could not see.
//!
//! Both sides are at the same spp on purpose. At a low spp, a region lit by
//! rare paths (the caustic of cbox's glass sphere on the floor) is darker
//! in most renders than in the converged `ref.exr` (Mitsuba's own 32-spp
//! render is 7 % low there), and two renders that both miss those paths
//! cannot see the variance they carry: against `ref.exr`, a correct
//! renderer would be called biased. At equal spp both sides share that
//! skew. `ref.exr` is kept for people and for the failure images.
//! On failure our renders, the reference and the significance map are
//! written under `CARGO_TARGET_TMPDIR/reference/<name>/` for a person to
//! look at. `FABRICGEN_REFERENCE_SCENES=name,name` checks only the named
//! scenes (while developing one; CI runs them all).

use renderer::compare::{significance_map, test_consistency, Criterion, Side};
use renderer::image::Image;
use std::path::{Path, PathBuf};

fn reference_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference")
}

struct Case {
    name: String,
    dir: PathBuf,
    defines: Vec<(String, String)>,
    spp: u32,
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(reference_dir()).expect("reference/ exists") {
        let dir = entry.unwrap().path();
        let meta = dir.join("meta.json");
        if !meta.is_file() {
            continue;
        }
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&meta).unwrap()).unwrap();
        let defines = m["defines"]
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
        out.push(Case {
            name: dir.file_name().unwrap().to_string_lossy().into_owned(),
            spp: m["test_spp"].as_u64().expect("test_spp") as u32,
            dir,
            defines,
        });
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    if let Ok(only) = std::env::var("FABRICGEN_REFERENCE_SCENES") {
        let names: Vec<&str> = only.split(',').map(str::trim).collect();
        out.retain(|c| names.contains(&c.name.as_str()));
        assert_eq!(
            out.len(),
            names.len(),
            "FABRICGEN_REFERENCE_SCENES names a scene reference/ lacks: {only}"
        );
    }
    out
}

/// The default criterion with a 1 % tolerance (module docs).
const CRITERION: Criterion = Criterion {
    alpha: 1e-3,
    tolerance: 0.01,
    max_error_ratio: 1.15,
    min_block: 8,
};

/// Our seeds: the test side is a pair of renders with these.
const SEEDS: [u64; 2] = [7, 8];

/// One line of results, or the reason the case failed.
fn check(case: &Case) -> Result<String, String> {
    let loaded = renderer::loader::load_scene(&case.dir.join("scene.xml"), &case.defines)
        .map_err(|e| format!("load: {e}"))?;
    let ours: Vec<Image> = SEEDS
        .iter()
        .map(|&s| renderer::render::render(&loaded.scene, case.spp, s, &|_| {}))
        .collect();
    let reference = Image::read(&case.dir.join("ref.exr"), false).map_err(|e| e.to_string())?;
    let mitsuba: Vec<Image> = ["mitsuba_test.exr", "mitsuba_test2.exr"]
        .iter()
        .map(|f| Image::read(&case.dir.join(f), false).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let spp = case.spp as f64;
    let c = test_consistency(
        Side::pair(&ours[0], &ours[1], spp),
        Side::pair(&mitsuba[0], &mitsuba[1], spp),
        &CRITERION,
    )
    .map_err(|e| e.to_string())?;
    let ratio = c.error_ratio.expect("both sides are pairs");
    let line = format!(
        "{:<20} bias {:+.3}% {:+.3}% {:+.3}% (±{:.3}%)  error ratio {:.3} ±{:.1}%  p {:.2}",
        case.name,
        c.bias.channels[0].relative() * 100.0,
        c.bias.channels[1].relative() * 100.0,
        c.bias.channels[2].relative() * 100.0,
        c.bias.channels[1].relative_sigma() * 100.0,
        ratio.ratio,
        ratio.log_sigma * 100.0,
        c.p_family
    );
    if c.consistent() {
        Ok(line)
    } else {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("reference")
            .join(&case.name);
        std::fs::create_dir_all(&out).ok();
        ours[0].write(&out.join("ours.exr")).ok();
        ours[1].write(&out.join("ours_2.exr")).ok();
        reference.write(&out.join("ref.exr")).ok();
        significance_map(&c, &reference)
            .write(&out.join("significance.png"))
            .ok();
        let regions: Vec<String> = c
            .significant
            .iter()
            .take(5)
            .map(|b| {
                let t = &b.channels[b.strongest()];
                format!(
                    "({}, {}) {}×{}: {:+.2}% (z {:.1})",
                    b.x,
                    b.y,
                    b.w,
                    b.h,
                    t.relative() * 100.0,
                    t.z
                )
            })
            .collect();
        Err(format!(
            "{line}\n    {}\n    regions: {}\n    images in {}",
            c.reasons().join("; "),
            regions.join(", "),
            out.display()
        ))
    }
}

#[test]
fn reference_scenes_match_mitsuba() {
    let cases = cases();
    assert!(
        cases.len() >= 10 || std::env::var_os("FABRICGEN_REFERENCE_SCENES").is_some(),
        "expected the reference scenes, found {}",
        cases.len()
    );
    let mut failures = Vec::new();
    for case in &cases {
        match check(case) {
            Ok(line) => println!("ok   {line}"),
            Err(e) => {
                println!("FAIL {e}");
                failures.push(e);
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} reference scenes differ from Mitsuba:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn same_seed_same_image_for_any_thread_count() {
    let case = cases()
        .into_iter()
        .find(|c| c.name == "cbox")
        .expect("cbox reference");
    let loaded = renderer::loader::load_scene(&case.dir.join("scene.xml"), &case.defines).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    let a = one.install(|| renderer::render::render(&loaded.scene, 2, 11, &|_| {}));
    let b = three.install(|| renderer::render::render(&loaded.scene, 2, 11, &|_| {}));
    assert!(a
        .pixels
        .iter()
        .zip(&b.pixels)
        .all(|(x, y)| x.to_array().map(f32::to_bits) == y.to_array().map(f32::to_bits)));
    let c = one.install(|| renderer::render::render(&loaded.scene, 2, 12, &|_| {}));
    assert_ne!(a, c, "another seed gives other noise");
}
