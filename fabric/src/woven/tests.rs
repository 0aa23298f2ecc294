//! Tests of the assembled model: the checks of `docs/woven-model.md`
//! section 11 and the properties of issue 5.

use super::*;
use crate::woven::floats::tests::draft_top_first;
use std::f32::consts::TAU;

pub(crate) fn plain() -> Draft {
    draft_top_first(&["10", "01"])
}
pub(crate) fn twill22() -> Draft {
    draft_top_first(&["1001", "0011", "0110", "1100"])
}
pub(crate) fn basket22() -> Draft {
    draft_top_first(&["0011", "0011", "1100", "1100"])
}
pub(crate) fn denim31() -> Draft {
    draft_top_first(&["0111", "1110", "1101", "1011"])
}
pub(crate) fn sateen5() -> Draft {
    let rows: Vec<Vec<bool>> = (0..5)
        .map(|p| (0..5).map(|e| e == (2 * p) % 5).collect())
        .collect();
    Draft::from_rows(&rows).unwrap()
}

fn drafts() -> Vec<(&'static str, Draft)> {
    vec![
        ("plain", plain()),
        ("twill", twill22()),
        ("basket", basket22()),
        ("denim", denim31()),
        ("sateen", sateen5()),
    ]
}

fn three_ply() -> SystemParams {
    SystemParams {
        plies: 3,
        psi: -0.4,
        width: 0.9,
        ..SystemParams::default()
    }
    .with_helix_angle(25f32.to_radians())
}

fn variants() -> Vec<(&'static str, YarnParams)> {
    let cyl = YarnParams::symmetric(SystemParams {
        psi: -0.52,
        ..SystemParams::default()
    });
    let helix = YarnParams::symmetric(three_ply());
    let mut slide = helix.clone();
    slide.warp.sliding = 0.6;
    slide.weft.sliding = 0.4;
    slide.repeats_u = 3;
    slide.repeats_v = 2;
    let mut fly = slide.clone();
    fly.flyaway.density = 0.5;
    let mut scaled = cyl.clone();
    scaled.warp.height_scale = 0.5;
    scaled.weft.height_scale = 1.7;
    vec![
        ("cylinder", cyl),
        ("helix", helix),
        ("sliding", slide),
        ("flyaway", fly),
        ("scaled", scaled),
    ]
}

/// A deterministic low-discrepancy UV sequence (R2).
fn uvs(n: usize) -> impl Iterator<Item = Vec2> {
    (0..n).map(|i| {
        let (a, b) = (0.754_877_7f64, 0.569_840_3f64);
        Vec2::new(
            (0.5 + a * i as f64).fract() as f32,
            (0.5 + b * i as f64).fract() as f32,
        )
    })
}

fn layers(s: &YarnSample) -> impl Iterator<Item = &LayerSample> {
    s.front.iter().chain(s.back.iter())
}

#[test]
fn normals_and_tangents_are_unit_and_orthogonal() {
    for (dn, d) in drafts() {
        for (vn, p) in variants() {
            let m = WovenModel::new(&d, &p).unwrap();
            let mut count = 0;
            for uv in uvs(4000) {
                let s = m.query(uv);
                for l in layers(&s) {
                    count += 1;
                    assert!(
                        (l.normal.length() - 1.0).abs() < 1e-5,
                        "{dn}/{vn} |n| at {uv}"
                    );
                    assert!(
                        (l.tangent.length() - 1.0).abs() < 1e-5,
                        "{dn}/{vn} |t| at {uv}"
                    );
                    assert!(l.normal.z >= 0.0, "{dn}/{vn} n_z < 0");
                    assert!(l.height.is_finite());
                    if vn != "helix" && vn != "sliding" && vn != "flyaway" {
                        // section 3 and 3.2: n·t = 0 (the printed helix normal is not ⟂ o_ply)
                        assert!(
                            l.normal.dot(l.tangent).abs() < 1e-5,
                            "{dn}/{vn} n·t at {uv}"
                        );
                    }
                }
                if let Some(f) = s.flyaway {
                    assert!(
                        (f.tangent.length() - 1.0).abs() < 1e-5 && f.mask > 0.0 && f.mask <= 1.0
                    );
                }
            }
            assert!(count > 4000, "{dn}/{vn}: only {count} layers");
        }
    }
}

#[test]
fn orthogonalized_helix_is_orthogonal() {
    let mut p = YarnParams::symmetric(three_ply());
    p.orthogonalize_ply = true;
    let m = WovenModel::new(&twill22(), &p).unwrap();
    for uv in uvs(3000) {
        for l in layers(&m.query(uv)) {
            assert!(l.normal.dot(l.tangent).abs() < 1e-5);
        }
    }
}

#[test]
fn tileable_under_integer_uv_shifts() {
    for (dn, d) in drafts() {
        for (vn, p) in variants() {
            let m = WovenModel::new(&d, &p).unwrap();
            for (i, uv) in uvs(1500).enumerate() {
                // dyadic UVs: uv + k is exact in f32, so the query must be bit-identical
                let uv = (uv * 4096.0).floor() / 4096.0 + Vec2::splat(1.0 / 8192.0);
                let k = Vec2::new((i % 5) as f32 - 2.0, (i % 3) as f32 - 1.0);
                assert_eq!(m.query(uv), m.query(uv + k), "{dn}/{vn} at {uv} + {k}");
            }
        }
    }
}

#[test]
fn geometry_repeats_with_the_draft_without_noise() {
    let mut p = YarnParams::symmetric(three_ply());
    p.repeats_u = 4;
    p.repeats_v = 3;
    let d = twill22();
    let m = WovenModel::new(&d, &p).unwrap();
    let (mut same, mut edge) = (0, 0);
    for uv in uvs(2000) {
        let (x, y) = (f64::from(uv.x) * 16.0, f64::from(uv.y) * 12.0);
        let a = m.query_xy(x, y);
        let b = m.query_xy(x + 4.0, y + 8.0);
        match (a.front, b.front) {
            (Some(a), Some(b)) => {
                assert!((a.normal - b.normal).length() < 2e-3, "{x} {y}");
                assert!((a.tangent - b.tangent).length() < 2e-3);
                assert_eq!((a.yarn.system, a.yarn.index), (b.yarn.system, b.yarn.index));
                same += 1;
            }
            (None, None) => same += 1,
            // only at a ply or yarn boundary may the rounding of the shifted
            // coordinates fall on the other side: a point 1e-3 cells away
            // must then be on the other side too
            (fa, _) => {
                let near = [(1e-3, 0.0), (-1e-3, 0.0), (0.0, 1e-3), (0.0, -1e-3)]
                    .iter()
                    .any(|&(dx, dy)| m.query_xy(x + dx, y + dy).front.is_some() != fa.is_some());
                assert!(near, "a gap mismatch away from any boundary at ({x}, {y})");
                edge += 1;
            }
        }
    }
    assert!(edge * 200 <= same, "{edge} boundary mismatches in {same}");
}

#[test]
fn coverage_with_full_width_and_no_sliding() {
    // spec check 11.2: W = 1, k = 0: exactly one face and one back layer everywhere
    for (dn, d) in drafts() {
        let m = WovenModel::new(&d, &YarnParams::new()).unwrap();
        for uv in uvs(5000) {
            let s = m.query(uv);
            let (f, b) = (s.front.unwrap(), s.back.unwrap());
            assert_ne!(f.yarn.system, b.yarn.system, "{dn}");
            assert!(!s.is_gap() && !s.is_hole());
        }
    }
}

#[test]
fn narrow_yarns_leave_gaps_and_holes() {
    let p = YarnParams::symmetric(SystemParams {
        width: 0.7,
        ..SystemParams::default()
    });
    let m = WovenModel::new(&plain(), &p).unwrap();
    let (mut gaps, mut holes) = (0, 0);
    for uv in uvs(10_000) {
        let s = m.query(uv);
        gaps += s.is_gap() as usize;
        holes += s.is_hole() as usize;
    }
    // face covers 1 − 0.3² − ... : gap fraction = 1 − 0.7 per cell strip, hole = 0.3²
    let (g, h) = (gaps as f64 / 1e4, holes as f64 / 1e4);
    assert!((g - 0.3).abs() < 0.02, "gap fraction {g}");
    assert!((h - 0.09).abs() < 0.01, "hole fraction {h}");
}

#[test]
fn float_lengths_seen_by_the_model_match_the_draft() {
    for (dn, d) in drafts() {
        let m = WovenModel::new(&d, &YarnParams::new()).unwrap();
        for (side, flip) in [(Side::Face, false), (Side::Back, true)] {
            let t = m.floats(side);
            for p in 0..d.height as i64 {
                for e in 0..d.width as i64 {
                    let warp = d.warp_up(e, p) != flip;
                    // naive run length, counted cyclically
                    let same = |de: i64, dp: i64| (d.warp_up(e + de, p + dp) != flip) == warp;
                    let mut len = 1;
                    let (step_e, step_p) = if warp { (0, 1) } else { (1, 0) };
                    let mut k = 1;
                    while same(k * step_e, k * step_p) {
                        len += 1;
                        k += 1;
                    }
                    let mut k = 1;
                    while same(-k * step_e, -k * step_p) {
                        len += 1;
                        k += 1;
                    }
                    let fc = t.get(e, p);
                    assert_eq!(fc.len, len, "{dn} {side:?} ({e}, {p})");
                    assert_eq!(fc.system == System::Warp, warp);
                    assert!(fc.a0 >= -(len as f32) / 2.0 && fc.a0 + 1.0 <= len as f32 / 2.0);
                }
            }
        }
    }
}

/// Samples the face across a cell border inside a float: values just below and
/// just above must agree (spec check 11.3; issue: height continuous).
#[test]
fn continuous_across_cell_borders_inside_a_float() {
    for (dn, d) in drafts() {
        for (vn, p) in variants() {
            if vn == "scaled" {
                continue;
            }
            let m = WovenModel::new(&d, &p).unwrap();
            let (ew, ph) = (d.width as i64, d.height as i64);
            let mut checked = 0;
            for pk in 0..ph {
                for e in 0..ew {
                    let c = m.floats(Side::Face).get(e, pk);
                    let eps = 1e-4;
                    // the next cell along the yarn in the same float
                    let (e2, p2) = match c.system {
                        System::Warp => (e, pk + 1),
                        System::Weft => (e + 1, pk),
                    };
                    let c2 = m.floats(Side::Face).get(e2, p2);
                    if c2.system != c.system || c2.a0 != c.a0 + 1.0 {
                        continue;
                    }
                    for s in 1..16 {
                        let t = s as f64 / 16.0;
                        let (x0, y0, x1, y1) = match c.system {
                            System::Warp => {
                                (e as f64 + t, p2 as f64 - eps, e as f64 + t, p2 as f64 + eps)
                            }
                            System::Weft => (
                                e2 as f64 - eps,
                                pk as f64 + t,
                                e2 as f64 + eps,
                                pk as f64 + t,
                            ),
                        };
                        let (a, b) = (m.query_xy(x0, y0).front, m.query_xy(x1, y1).front);
                        if let (Some(a), Some(b)) = (a, b) {
                            if a.yarn.ply != b.yarn.ply {
                                continue;
                            }
                            checked += 1;
                            assert!(
                                (a.normal - b.normal).length() < 1e-2,
                                "{dn}/{vn} n at ({x0}, {y0})"
                            );
                            assert!((a.tangent - b.tangent).length() < 1e-2, "{dn}/{vn} t");
                            assert!(
                                (a.height - b.height).abs() < 1e-3,
                                "{dn}/{vn} h {} {}",
                                a.height,
                                b.height
                            );
                        }
                    }
                }
            }
            if dn != "plain" {
                assert!(checked > 0, "{dn}/{vn}: no border inside a float");
            }
        }
    }
}

#[test]
fn ply_phase_is_continuous_along_the_whole_yarn() {
    // twill 2/2: each warp alternates face and back floats of length 2; the
    // back layer of the same end continues the face one's plies at the float end
    let mut p = YarnParams::symmetric(three_ply());
    p.repeats_u = 8;
    p.repeats_v = 8;
    let m = WovenModel::new(&twill22(), &p).unwrap();
    let t = m.floats(Side::Face);
    let mut checked = 0;
    for pk in 0..4i64 {
        for e in 0..4i64 {
            let c = t.get(e, pk);
            if c.system != System::Warp || c.a0 + 1.0 != c.len as f32 / 2.0 {
                continue;
            }
            // top edge of this warp float at Y = pk + 1: face below, back above
            for s in 1..32 {
                let x = e as f64 + s as f64 / 32.0;
                let below = m.query_xy(x, pk as f64 + 1.0 - 1e-4).front;
                let above = m.query_xy(x, pk as f64 + 1.0 + 1e-4).back;
                if let (Some(a), Some(b)) = (below, above) {
                    assert_eq!((a.yarn.system, a.yarn.index), (b.yarn.system, b.yarn.index));
                    if a.yarn.ply == b.yarn.ply {
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(
        checked > 20,
        "plies continue through the interlacing: {checked}"
    );
}

#[test]
fn visible_ply_map_period_along_the_yarn() {
    // spec check 11.7: period 2π/(N ν) cells along the yarn, ν = α_p R u_max/(L/2)
    let n = 3;
    let mut sp = three_ply();
    sp.u_max = 0.02;
    sp.psi = 0.0;
    let mut p = YarnParams::symmetric(sp);
    p.repeats_u = 64;
    // 8-end sateen: weft floats of 7 cells
    let rows: Vec<Vec<bool>> = (0..8)
        .map(|pk| (0..8).map(|e| e == (3 * pk) % 8).collect())
        .collect();
    let d = Draft::from_rows(&rows).unwrap();
    let m = WovenModel::new(&d, &p).unwrap();
    let nu = m.ply_phase_rate(1, 0, Side::Face);
    let r = cylinder::spine_radius(7.0, sp.u_max, sp.relative_width()).unwrap();
    let nu_formula = sp.helix_speed * r * sp.u_max / 3.5;
    assert!(
        (nu - nu_formula).abs() < 0.02 * nu_formula,
        "ν {nu} vs {nu_formula}"
    );
    let period = f64::from(TAU / (n as f32 * nu));
    assert!(period < 2.0, "period {period} must fit in the float");
    let start = (0..8)
        .find(|&e| !rows[0][e] && !rows[0][(e + 1) % 8])
        .unwrap() as f64;
    let (mut same, mut total) = (0, 0);
    for i in 0..200 {
        let x = start + 0.3 + 4.0 * i as f64 / 200.0;
        if x + period > start + 6.9 {
            break;
        }
        for j in 0..10 {
            let y = 0.05 + 0.9 * j as f64 / 10.0;
            let (a, b) = (m.query_xy(x, y).front, m.query_xy(x + period, y).front);
            if let (Some(a), Some(b)) = (a, b) {
                assert_eq!(a.yarn.system, System::Weft);
                total += 1;
                // φ + 2π/N: ply k then looks like ply k + 1 did
                if (b.yarn.ply + 1) % n == a.yarn.ply {
                    same += 1;
                }
            }
        }
    }
    assert!(
        total > 200 && same as f64 > 0.97 * total as f64,
        "{same}/{total}"
    );
}

#[test]
fn one_ply_helix_with_zero_twist_is_the_cylinder_in_the_model() {
    let cyl = SystemParams::default();
    let m = WovenModel::new(&twill22(), &YarnParams::symmetric(cyl)).unwrap();
    let mut hp = YarnParams::symmetric(cyl);
    hp.warp.helix_speed = 2.0; // ignored for N = 1 (r α_p = 0)
                               // force the helix code path with one ply
    let mut hm = WovenModel::new(&twill22(), &hp).unwrap();
    hm.systems[0].cylinder = false;
    hm.systems[1].cylinder = false;
    for uv in uvs(3000) {
        let (a, b) = (m.query(uv), hm.query(uv));
        for (a, b) in [(a.front, b.front), (a.back, b.back)] {
            let (a, b) = (a.unwrap(), b.unwrap());
            assert!((a.normal - b.normal).length() < 1e-6);
            assert!((a.tangent - b.tangent).length() < 1e-6);
            assert!((a.height - b.height).abs() < 1e-6);
        }
    }
}

#[test]
fn rotated_draft_gives_rotated_normal_map() {
    // spec check 11.6: rotate the fabric by +90°: X' = P − Y, Y' = X; warp ↔ weft
    let p = YarnParams::symmetric(SystemParams {
        psi: -0.52,
        ..SystemParams::default()
    });
    for (dn, d) in drafts() {
        let (w, h) = (d.width, d.height);
        // D'[p' = e][e' = P − 1 − p] = !D[p][e]
        let rows: Vec<Vec<bool>> = (0..w)
            .map(|e| (0..h).map(|q| !d.cells[(h - 1 - q) * w + e]).collect())
            .collect();
        let dr = Draft::from_rows(&rows).unwrap();
        let (m, mr) = (
            WovenModel::new(&d, &p).unwrap(),
            WovenModel::new(&dr, &p).unwrap(),
        );
        for uv in uvs(2000) {
            let (x, y) = (f64::from(uv.x) * w as f64, f64::from(uv.y) * h as f64);
            let near_border = |t: f64| (t - t.round()).abs() < 1e-3;
            if near_border(x) || near_border(y) {
                continue; // on a cell border the two drafts may pick different cells
            }
            let (a, b) = (
                m.query_xy(x, y).front.unwrap(),
                mr.query_xy(h as f64 - y, x).front.unwrap(),
            );
            let rot = |v: Vec3| Vec3::new(-v.y, v.x, v.z);
            assert!(
                (rot(a.normal) - b.normal).length() < 1e-4,
                "{dn} at ({x}, {y})"
            );
            // same handedness of twist: t rotates too (up to the even sign)
            assert!(
                rot(a.tangent).dot(b.tangent).abs() > 1.0 - 1e-4,
                "{dn} t at ({x}, {y})"
            );
            assert!((a.height - b.height).abs() < 1e-4);
            assert_ne!(a.yarn.system, b.yarn.system);
        }
    }
}

#[test]
fn warp_and_weft_highlights_are_mirror_consistent() {
    // at the top of a float (n = z) the fibre tilt relative to the yarn axis has
    // the same sign for warp and weft: t_b / t_a = tan ψ in the yarn frame
    let p = YarnParams::symmetric(SystemParams {
        psi: 0.4,
        ..SystemParams::default()
    });
    let m = WovenModel::new(&plain(), &p).unwrap();
    let weft = m.query_xy(0.5, 0.5).front.unwrap(); // cell (0, 0): weft
    let warp = m.query_xy(1.5, 0.5).front.unwrap(); // cell (1, 0): warp
    assert_eq!(
        (weft.yarn.system, warp.yarn.system),
        (System::Weft, System::Warp)
    );
    let weft_tilt = weft.tangent.y / weft.tangent.x; // t_b / t_a, â = x̂, b̂ = ŷ
    let warp_tilt = -warp.tangent.x / warp.tangent.y; // â = ŷ, b̂ = −x̂
    assert!((weft_tilt - 0.4f32.tan()).abs() < 1e-4 && (warp_tilt - weft_tilt).abs() < 1e-4);
}

#[test]
fn sliding_opens_gaps_and_zero_strength_is_identity() {
    let mut p = YarnParams::new();
    let base = WovenModel::new(&twill22(), &p).unwrap();
    p.warp.sliding_wavelength = 3.0; // k = 0 with another noise: still identical
    let same = WovenModel::new(&twill22(), &p).unwrap();
    for uv in uvs(1000) {
        assert_eq!(base.query(uv), same.query(uv));
    }
    p.warp.sliding = 0.7;
    p.weft.sliding = 0.7;
    p.repeats_u = 4;
    p.repeats_v = 4;
    let slid = WovenModel::new(&twill22(), &p).unwrap();
    let gaps = uvs(10_000).filter(|&uv| slid.query(uv).is_gap()).count();
    assert!(gaps > 300 && gaps < 5000, "sliding gaps {gaps}");
}

#[test]
fn sliding_is_continuous_along_a_yarn_through_interlacings() {
    // the warp of plain weave alternates face and back at every pick; its slid
    // coverage edge must not jump at Y = integer
    let mut p = YarnParams::new();
    p.warp.sliding = 0.8;
    p.repeats_u = 4;
    p.repeats_v = 4;
    let m = WovenModel::new(&plain(), &p).unwrap();
    let mut mismatch = 0;
    let mut total = 0;
    for pk in 1..8 {
        for e in 0..8 {
            for s in 0..64 {
                let x = e as f64 + (s as f64 + 0.5) / 64.0;
                let y = pk as f64;
                let below = m.query_xy(x, y - 1e-5);
                let above = m.query_xy(x, y + 1e-5);
                let warp_cov = |s: &YarnSample| {
                    layers(s).any(|l| l.yarn.system == System::Warp && l.yarn.index == e as u32 % 2)
                };
                total += 1;
                if warp_cov(&below) != warp_cov(&above) {
                    mismatch += 1;
                }
            }
        }
    }
    assert!(mismatch <= total / 200, "{mismatch}/{total} jumps");
}

#[test]
fn height_scaling_keeps_orthogonality_and_divides_k() {
    let (u, v) = (0.3f32, -0.4f32);
    let n = Vec3::new(u.sin() * v.cos(), v.sin(), u.cos() * v.cos());
    let t = twist::twist_orthogonal(Vec3::new(u.cos(), 0.0, -u.sin()), n, Twist::new(0.5));
    for s in [0.1f32, 0.5, 1.0, 2.0] {
        let (n2, t2) = scale_height(n, t, s);
        assert!(n2.dot(t2).abs() < 1e-5, "s_h = {s}");
        // k = 1/s_h: t_xy/t_z scales by 1/s_h
        let ratio = (t2.x / t2.z) / (t.x / t.z);
        assert!(
            (ratio - 1.0 / s).abs() < 1e-3 * (1.0 / s),
            "k = {ratio} for s_h = {s}"
        );
    }
}

#[test]
fn yarn_ids_follow_the_draft() {
    let m = WovenModel::new(&denim31(), &YarnParams::new()).unwrap();
    let d = denim31();
    for pk in 0..4 {
        for e in 0..4 {
            let s = m.query_xy(e as f64 + 0.5, pk as f64 + 0.5).front.unwrap();
            if d.warp_up(e, pk) {
                assert_eq!((s.yarn.system, s.yarn.index), (System::Warp, e as u32));
            } else {
                assert_eq!((s.yarn.system, s.yarn.index), (System::Weft, pk as u32));
            }
        }
    }
}

#[test]
fn invalid_input_is_an_error_not_a_panic() {
    let mut p = YarnParams::new();
    p.weft.psi = f32::NAN;
    assert!(matches!(
        WovenModel::new(&plain(), &p),
        Err(WovenError::InvalidParameter {
            name: "weft.psi",
            ..
        })
    ));
    let mut bad = plain();
    bad.cells.pop();
    assert!(matches!(
        WovenModel::new(&bad, &YarnParams::new()),
        Err(WovenError::MalformedDraft { .. })
    ));
    let endless = draft_top_first(&["11", "01"]);
    assert!(WovenModel::new(&endless, &YarnParams::new()).is_err());
    // absurd, infinite and NaN UVs neither panic nor give non-finite values
    let m = WovenModel::new(&plain(), &YarnParams::new()).unwrap();
    for uv in [
        Vec2::new(-1e9, 3e7),
        Vec2::new(f32::MAX, f32::MIN),
        Vec2::new(0.9999999, 1.0),
        Vec2::new(f32::NAN, 0.5),
        Vec2::new(f32::INFINITY, f32::NEG_INFINITY),
    ] {
        let s = m.query(uv);
        for l in layers(&s) {
            assert!(
                l.normal.is_finite() && l.tangent.is_finite() && l.height.is_finite(),
                "{uv}"
            );
        }
    }
    assert!(m.query_xy(f64::NAN, -1e300).front.is_some());
}

#[test]
fn floats_agree_with_the_weaving_rules_report() {
    // the drafts module measures floats independently (rules::check)
    for spec in [
        "plain",
        "twill 2/2 Z",
        "twill 3/1 S",
        "satin 5",
        "sateen 8",
        "basket 2",
        "herringbone",
    ] {
        let Ok(d) = crate::load_draft(spec) else {
            panic!("library weave `{spec}` should parse");
        };
        let r = crate::rules::check(&d);
        let m = WovenModel::new(&d, &YarnParams::new()).unwrap();
        let longest = |side: Side, system: System, index: usize| {
            m.floats(side)
                .cells
                .iter()
                .filter(|c| c.system == system && c.yarn as usize == index)
                .map(|c| c.len as usize)
                .max()
                .unwrap_or(0)
        };
        for (e, f) in r.end_floats.iter().enumerate() {
            assert_eq!(
                longest(Side::Face, System::Warp, e),
                f.face,
                "{spec} end {e}"
            );
            assert_eq!(
                longest(Side::Back, System::Warp, e),
                f.back,
                "{spec} end {e}"
            );
        }
        for (p, f) in r.pick_floats.iter().enumerate() {
            assert_eq!(
                longest(Side::Face, System::Weft, p),
                f.face,
                "{spec} pick {p}"
            );
            assert_eq!(
                longest(Side::Back, System::Weft, p),
                f.back,
                "{spec} pick {p}"
            );
        }
    }
}
