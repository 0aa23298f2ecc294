//! The microstructure maps of FabricGen's figure 5 (plain weave and 2/2
//! twill with a single-ply cotton yarn, a 2/2 basket with the 3-ply helix
//! yarn) against what is known without the model:
//!
//! - **Yarn ids from the draft.** Near every cell centre (W = 0.9 covers
//!   it) the map shows the system the draft text puts on top there, and
//!   that yarn's end (warp) or pick (weft) number.
//! - **Frames.** Normals and tangents are unit vectors, normals face up
//!   (`n_z > 0`); with one ply every fibre lies in its surface (`t·n = 0`;
//!   the helix's ply normal keeps the helix tilt unless `orthogonalize_ply`
//!   is set) and a warp's fibre runs mostly along ±y, a weft's along ±x
//!   (twist 30°, tilt ≤ 22°: within 45° of the yarn).
//! - **Float crests, by hand.** For the single-ply cylinder the highest
//!   point of a float of `L` cells is its centre, on the yarn axis, where
//!   the normal is `+z` and the height above the mid-plane is
//!   `h = R + R_y − R cos u_max` with `R_y = W/2`, `R = L/(2 sin u_max) − R_y`
//!   (`docs/woven-model.md` §3-4): 0.5144 cells for plain (L = 1) and
//!   0.6116 for the 2/2 twill (L = 2), at W = 0.9, u_max = 22°. The float
//!   centres come from the draft (the middle of each run of equal cells).

use fabric::woven::maps::MicroMaps;
use fabric::woven::{presets, WovenModel, YarnParams};
use fabric::Draft;

const SIZE: usize = 128;

/// Rows top pick first (pick 0 at the bottom, as drafts are drawn).
fn draft(rows: &[&str]) -> Draft {
    let rows: Vec<Vec<bool>> = rows
        .iter()
        .rev()
        .map(|r| r.chars().map(|c| c == '1').collect())
        .collect();
    Draft::from_rows(&rows).expect("test draft")
}

/// `(name, draft, yarn, float crest height by hand or None)`.
fn cases() -> Vec<(&'static str, Draft, YarnParams, Option<f32>)> {
    let cotton = YarnParams::symmetric(presets::cotton_yarn());
    let ply3 = YarnParams::symmetric(presets::three_ply_yarn());
    let crest = |len: f32| {
        let (w, u) = (0.9f32, 22f32.to_radians());
        let r = len / (2.0 * u.sin()) - w / 2.0;
        r + w / 2.0 - r * u.cos()
    };
    vec![
        (
            "plain",
            draft(&["10", "01"]),
            cotton.clone(),
            Some(crest(1.0)),
        ),
        (
            "twill22",
            draft(&["1001", "0011", "0110", "1100"]),
            cotton,
            Some(crest(2.0)),
        ),
        (
            "basket3ply",
            draft(&["0011", "0011", "1100", "1100"]),
            ply3,
            None,
        ),
    ]
}

/// Pixel `(i, j)` of the maps is at `uv = ((i + ½)/n, 1 − (j + ½)/n)`.
fn pixel_cells(m: &WovenModel, i: usize, j: usize) -> (f64, f64) {
    let (e, p) = m.repeat();
    let (ru, rv) = m.repeats();
    let u = (i as f64 + 0.5) / SIZE as f64;
    let v = 1.0 - (j as f64 + 0.5) / SIZE as f64;
    (u * f64::from(ru * e), v * f64::from(rv * p))
}

#[test]
fn maps_agree_with_the_draft_and_the_geometry() {
    for (name, d, p, crest) in cases() {
        let model = WovenModel::new(&d, &p).expect("valid test model");
        let maps = MicroMaps::render(&model, SIZE);
        let (mut centres, mut crests) = (0, 0);
        for j in 0..SIZE {
            for i in 0..SIZE {
                let k = j * SIZE + i;
                let (x, y) = pixel_cells(&model, i, j);
                let (e, pk) = (x.floor() as i64, y.floor() as i64);
                let (fx, fy) = (x - x.floor(), y - y.floor());
                let (n, t, id) = (maps.normal[k], maps.tangent[k], maps.yarn_id[k]);
                if id.x == 0.0 {
                    continue; // a gap between plies or yarns
                }
                assert!(
                    (n.length() - 1.0).abs() < 1e-4 && n.z > 0.0,
                    "{name}: n {n}"
                );
                assert!((t.length() - 1.0).abs() < 1e-4, "{name}: t {t}");
                let warp = id.x == 1.0;
                if crest.is_some() {
                    // (the helix's ply normal keeps its tilt unless
                    // orthogonalize_ply is set: |t·n| reaches 0.32 there)
                    assert!(t.dot(n).abs() < 1e-4, "{name}: t·n = {}", t.dot(n));
                    // one ply: twist 30°, tilt ≤ 22° keep the fibre within 45° of its yarn
                    let (along, across) = if warp { (t.y, t.x) } else { (t.x, t.y) };
                    assert!(along.abs() > across.abs(), "{name} at ({x}, {y}): t {t}");
                }
                if (fx - 0.5).abs() < 0.2 && (fy - 0.5).abs() < 0.2 {
                    let up = d.warp_up(e, pk);
                    assert_eq!(warp, up, "{name}: system at cell ({e}, {pk})");
                    let want = if up {
                        e.rem_euclid(d.width as i64)
                    } else {
                        pk.rem_euclid(d.height as i64)
                    };
                    assert_eq!(id.y as i64, want, "{name}: yarn at cell ({e}, {pk})");
                    centres += 1;
                }
                let Some(h) = crest else { continue };
                // the float centre along the yarn, from the draft: the middle
                // of the run of cells of the same system through this cell
                let (pos, run_start, run_len) = if warp {
                    let mut s = pk;
                    while d.warp_up(e, s - 1) {
                        s -= 1;
                    }
                    let mut l = 1;
                    while d.warp_up(e, s + l) {
                        l += 1;
                    }
                    (y, s, l)
                } else {
                    let mut s = e;
                    while !d.warp_up(s - 1, pk) {
                        s -= 1;
                    }
                    let mut l = 1;
                    while !d.warp_up(s + l, pk) {
                        l += 1;
                    }
                    (x, s, l)
                };
                let centre = run_start as f64 + run_len as f64 / 2.0;
                let axis = if warp { fx } else { fy };
                let half_pixel =
                    0.5 * f64::from(model.repeat().0 * model.repeats().0) / SIZE as f64;
                if (pos - centre).abs() <= half_pixel && (axis - 0.5).abs() <= half_pixel {
                    // within half a pixel of the crest: a tilt below π·(1/64)/W
                    assert!(n.z > 0.995, "{name}: crest normal {n}");
                    assert!(
                        (maps.height[k] - h).abs() < 2e-3,
                        "{name}: crest height {} for {h}",
                        maps.height[k]
                    );
                    crests += 1;
                }
            }
        }
        eprintln!("{name}: {centres} cell-centre pixels, {crests} crest pixels checked");
        assert!(centres > SIZE * SIZE / 10, "{name}: {centres}");
        assert!(crest.is_none() || crests >= 4, "{name}: {crests} crests");
    }
}

/// The checks can fail: maps of the twill judged against the plain draft
/// disagree on the system at many cell centres.
#[test]
fn the_draft_check_rejects_another_draft() {
    let (_, twill, p, _) = cases().remove(1);
    let plain = draft(&["1010", "0101", "1010", "0101"]);
    let model = WovenModel::new(&twill, &p).unwrap();
    let maps = MicroMaps::render(&model, SIZE);
    let mut wrong = 0;
    for j in 0..SIZE {
        for i in 0..SIZE {
            let (x, y) = pixel_cells(&model, i, j);
            if (x.fract() - 0.5).abs() < 0.2 && (y.fract() - 0.5).abs() < 0.2 {
                let id = maps.yarn_id[j * SIZE + i];
                wrong += usize::from((id.x == 1.0) != plain.warp_up(x as i64, y as i64));
            }
        }
    }
    assert!(wrong > 500, "{wrong}");
}
