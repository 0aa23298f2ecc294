//! Every scene in `reference/` rendered by us at the test spp and compared
//! with Mitsuba 3.9.1's high-spp reference: the per-channel mean bias must be
//! within 1 % or the noise bound (4σ of the mean difference), whichever is
//! larger, and our error must be at most 1.15 times Mitsuba's own error at
//! the same spp (`mitsuba_test.exr`, rendered with another seed). "Error" is
//! the square root of the relative MSE: plain RMSE is dominated by the few
//! pixels on the edges of directly visible emitters, whose estimate over one
//! image varies by ±15 % between seeds for either renderer; it is printed,
//! not asserted.
//! On failure the render, the reference and an error map are written under
//! `CARGO_TARGET_TMPDIR/reference/<name>/` for a person to look at.

use renderer::compare::{compare, error_image};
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
    out
}

/// One line of results, or the reason the case failed.
fn check(case: &Case) -> Result<String, String> {
    let loaded = renderer::loader::load_scene(&case.dir.join("scene.xml"), &case.defines)
        .map_err(|e| format!("load: {e}"))?;
    let ours = renderer::render::render(&loaded.scene, case.spp, 7, &|_| {});
    let reference = Image::read(&case.dir.join("ref.exr"), false).map_err(|e| e.to_string())?;
    let mitsuba =
        Image::read(&case.dir.join("mitsuba_test.exr"), false).map_err(|e| e.to_string())?;
    let m = compare(&ours, &reference).ok_or("our image size differs from the reference")?;
    let mi = compare(&mitsuba, &reference).ok_or("mitsuba_test size differs from the reference")?;
    let mut problems = Vec::new();
    for c in 0..3 {
        let bound = (4.0 * m.bias_sigma[c]).max(0.01);
        if m.reference_mean[c] > 1e-4 && m.bias[c].abs() > bound {
            problems.push(format!(
                "channel {c} bias {:+.3}% exceeds {:.3}%",
                m.bias[c] * 100.0,
                bound * 100.0
            ));
        }
    }
    let ratio = m.rmse / mi.rmse.max(1e-12);
    let rel_ratio = (m.relmse / mi.relmse.max(1e-20)).sqrt();
    if rel_ratio > 1.15 {
        problems.push(format!(
            "error (sqrt relMSE) is {rel_ratio:.3}× Mitsuba's at equal spp"
        ));
    }
    let line = format!(
        "{:<18} bias {:+.3}% {:+.3}% {:+.3}%  error ratio {rel_ratio:.3} (rmse ratio {ratio:.3})",
        case.name,
        m.bias[0] * 100.0,
        m.bias[1] * 100.0,
        m.bias[2] * 100.0
    );
    if problems.is_empty() {
        Ok(line)
    } else {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("reference")
            .join(&case.name);
        std::fs::create_dir_all(&out).ok();
        ours.write(&out.join("ours.exr")).ok();
        reference.write(&out.join("ref.exr")).ok();
        error_image(&ours, &reference, (4.0 * m.mae) as f32)
            .write(&out.join("error.png"))
            .ok();
        Err(format!(
            "{line}\n    {}\n    images in {}",
            problems.join("; "),
            out.display()
        ))
    }
}

#[test]
fn reference_scenes_match_mitsuba() {
    let cases = cases();
    assert!(
        cases.len() >= 10,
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
