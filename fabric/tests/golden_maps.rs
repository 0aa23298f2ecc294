//! Golden images: the normal, tangent, height and yarn-id maps (64×64, 8-bit
//! PNG) of three drafts, as in FabricGen's figure 5: plain weave and 2/2 twill
//! with a single-ply cotton yarn, and a 2/2 basket with the 3-ply helix yarn
//! (`fabric::woven::presets::{cotton_yarn, three_ply_yarn}`).
//!
//! The committed images live in `fabric/tests/golden/`. A pixel channel may
//! differ by 3 levels, and 1% of the pixels (those on yarn edges, where float
//! rounding can flip which yarn is hit) by more. On failure the rendered image
//! and an error map are written under `CARGO_TARGET_TMPDIR`.
//!
//! Regenerate after an intended change with
//! `FABRICGEN_BLESS=1 cargo test -p fabric --test golden_maps`, look at the
//! images, and commit them.

use fabric::woven::maps::MicroMaps;
use fabric::woven::{presets, WovenModel, YarnParams};
use fabric::Draft;
use std::path::{Path, PathBuf};

const SIZE: usize = 64;

/// Rows top pick first (pick 0 at the bottom, as drafts are drawn).
fn draft(rows: &[&str]) -> Draft {
    let rows: Vec<Vec<bool>> = rows
        .iter()
        .rev()
        .map(|r| r.chars().map(|c| c == '1').collect())
        .collect();
    Draft::from_rows(&rows).expect("test draft")
}

fn cases() -> Vec<(&'static str, Draft, YarnParams)> {
    let cotton = YarnParams::symmetric(presets::cotton_yarn());
    let ply3 = YarnParams::symmetric(presets::three_ply_yarn());
    vec![
        ("plain", draft(&["10", "01"]), cotton),
        ("twill22", draft(&["1001", "0011", "0110", "1100"]), cotton),
        ("basket3ply", draft(&["0011", "0011", "1100", "1100"]), ply3),
    ]
}

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
}

/// Compares `got` with the golden PNG; returns a failure message.
fn compare(name: &str, got: &[u8], channels: usize) -> Option<String> {
    let path = golden_dir().join(format!("{name}.png"));
    let s = SIZE as u32;
    let write = |p: &Path, data: &[u8]| {
        let r = if channels == 1 {
            image::GrayImage::from_raw(s, s, data.to_vec()).map(|i| i.save(p))
        } else {
            image::RgbImage::from_raw(s, s, data.to_vec()).map(|i| i.save(p))
        };
        match r {
            Some(Ok(())) => {}
            other => panic!("cannot write {}: {other:?}", p.display()),
        }
    };
    if std::env::var_os("FABRICGEN_BLESS").is_some() {
        std::fs::create_dir_all(golden_dir()).expect("golden dir");
        write(&path, got);
        return None;
    }
    let want = match image::open(&path) {
        Ok(img) if channels == 1 => img.to_luma8().into_raw(),
        Ok(img) => img.to_rgb8().into_raw(),
        Err(e) => {
            return Some(format!(
                "{name}: cannot read {}: {e} (bless with FABRICGEN_BLESS=1)",
                path.display()
            ))
        }
    };
    if want.len() != got.len() {
        return Some(format!("{name}: size differs"));
    }
    let mut bad_pixels = 0;
    let mut err = vec![0u8; SIZE * SIZE];
    for (i, (a, b)) in got.chunks(channels).zip(want.chunks(channels)).enumerate() {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        err[i] = d.saturating_mul(8);
        if d > 3 {
            bad_pixels += 1;
        }
    }
    if bad_pixels * 100 > SIZE * SIZE {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden");
        std::fs::create_dir_all(&dir).expect("tmp dir");
        write(&dir.join(format!("{name}.got.png")), got);
        if let Some(img) = image::GrayImage::from_raw(s, s, err) {
            let _ = img.save(dir.join(format!("{name}.err.png")));
        }
        return Some(format!(
            "{name}: {bad_pixels} of {} pixels differ by more than 3 levels; see {}",
            SIZE * SIZE,
            dir.display()
        ));
    }
    None
}

#[test]
fn maps_match_the_golden_images() {
    let mut failures = Vec::new();
    for (name, d, p) in cases() {
        let model = WovenModel::new(&d, &p).expect("valid test model");
        let m = MicroMaps::render(&model, SIZE);
        for (map, data, ch) in [
            ("normal", m.normal_rgb8(), 3),
            ("tangent", m.tangent_rgb8(), 3),
            ("height", m.height_gray8(), 1),
            ("yarn_id", m.yarn_id_rgb8(), 3),
        ] {
            failures.extend(compare(&format!("{name}_{map}"), &data, ch));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The comparison must be able to fail: a map of another draft is rejected.
#[test]
fn a_different_map_is_rejected() {
    if std::env::var_os("FABRICGEN_BLESS").is_some() {
        return;
    }
    let (_, d, p) = cases().remove(1); // twill
    let m = MicroMaps::render(&WovenModel::new(&d, &p).expect("valid"), SIZE);
    assert!(compare("plain_normal", &m.normal_rgb8(), 3).is_some());
}
