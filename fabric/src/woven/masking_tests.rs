//! How much neighbour masking the model leaves out (issue 13), measured.
//!
//! The model's cover is the same from every direction: a hole (no face and
//! no back yarn) passes light at any angle, so the open fraction is the hole
//! fraction `f₀` at every view. Real cloth closes at grazing angles, where a
//! slanted ray through a hole meets the neighbouring yarns. This test marches
//! slanted rays through an explicit height-field volume built from the
//! model's heights and compares the open fraction with `f₀`.
//!
//! The volume at `(x, y)` (cells) is the column `[lo, hi]`: `hi` the top of
//! what is there (the face yarn's upper surface, or the back yarn's upper
//! surface seen through a gap), `lo` the back yarn's underside, or `−hi` for
//! a lone face yarn (the yarns cross the mid-plane at their interlacings);
//! holes are empty. A ray with polar angle θ, azimuth φ uniform, starting
//! above the cloth at a uniform point, is open if it reaches below the
//! lowest `lo` without entering a column (segments of 0.01 cells along the
//! ray, each judged by the overlap of its height span with the column at
//! its midpoint).
//!
//! Measured (16 000 rays per angle) on the gauze of the issue (plain weave,
//! single ply, width 0.5, u_max 22°) and on a denser cloth (width 0.8):
//!
//! | width | holes `f₀` | open at 0° | 30° | 45° | 60° | 75° |
//! |---|---|---|---|---|---|---|
//! | 0.5 | 0.250 | 0.252 | 0.239 | 0.199 | 0.035 | 0.000 |
//! | 0.8 | 0.040 | 0.039 | 0.038 | 0.016 | 0.000 | 0.000 |
//!
//! The numbers are quoted in the fabric material's docs
//! (`renderer/src/bsdf/fabric.rs`).

use super::{SystemParams, WovenModel, YarnParams};
use crate::Draft;
use glam::Vec2;

fn model(width: f32) -> WovenModel {
    let mut yp = YarnParams::symmetric(SystemParams {
        width,
        ..SystemParams::default()
    });
    yp.repeats_u = 1;
    yp.repeats_v = 1;
    WovenModel::new(&Draft::parse_spec("plain").unwrap(), &yp).unwrap()
}

/// `(lo, hi)` of the column at `(x, y)` cells, `None` in a hole.
fn column(m: &WovenModel, x: f64, y: f64) -> Option<(f32, f32)> {
    let s = m.query_xy(x, y);
    let (e, p) = m.repeat();
    let uv = Vec2::new((x / f64::from(e)) as f32, (y / f64::from(p)) as f32);
    let hi = match s.front {
        Some(f) => f.height,
        None => m.query_above(uv).back?.height,
    };
    let lo = match s.back {
        Some(b) => b.height,
        None => -hi,
    };
    Some((lo.min(hi), hi))
}

/// A seeded uniform generator on [0, 1) (splitmix64).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as f64 / 2f64.powi(64)
    }
}

/// The open fraction at polar angle `theta` (degrees) over `n` rays.
fn open_fraction(m: &WovenModel, theta: f32, n: usize) -> f64 {
    let mut rng = uniform(0x6a05e + theta as u64);
    let (top, bottom) = (1.0f64, -1.0f64);
    let (st, ct) = (
        f64::from(theta.to_radians().sin()),
        f64::from(theta.to_radians().cos()),
    );
    let mut open = 0;
    for _ in 0..n {
        let (x0, y0, phi) = (rng() * 2.0, rng() * 2.0, rng() * std::f64::consts::TAU);
        let d = (st * phi.cos(), st * phi.sin(), -ct);
        let steps = ((top - bottom) / ct / 0.01).ceil() as usize;
        let step = (top - bottom) / ct / steps as f64;
        // segment i of the ray, judged at its midpoint's column: blocked if
        // its height span overlaps the column's (thin columns are not skipped)
        let blocked = (0..steps).any(|i| {
            let t = (i as f64 + 0.5) * step;
            let (x, y) = (x0 + d.0 * t, y0 + d.1 * t);
            let (z_hi, z_lo) = (top + d.2 * (t - 0.5 * step), top + d.2 * (t + 0.5 * step));
            column(m, x, y).is_some_and(|(lo, hi)| z_lo <= f64::from(hi) && z_hi >= f64::from(lo))
        });
        open += usize::from(!blocked);
    }
    open as f64 / n as f64
}

/// The hole fraction `f₀` (the model's open fraction at every angle).
fn hole_fraction(m: &WovenModel, n: usize) -> f64 {
    let mut holes = 0;
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (
                (i as f64 + 0.5) * 2.0 / n as f64,
                (j as f64 + 0.5) * 2.0 / n as f64,
            );
            holes += usize::from(m.query_xy(x, y).is_hole());
        }
    }
    holes as f64 / (n * n) as f64
}

#[test]
fn grazing_views_close_the_gauze_the_model_keeps_open() {
    for (width, expect) in [
        (0.5, [0.25, 0.24, 0.20, 0.035, 0.0]),
        (0.8, [0.04, 0.038, 0.016, 0.0, 0.0]),
    ] {
        let m = model(width);
        let f0 = hole_fraction(&m, 400);
        let open: Vec<f64> = [0.0, 30.0, 45.0, 60.0, 75.0]
            .iter()
            .map(|&t| open_fraction(&m, t, 16_000))
            .collect();
        eprintln!("width {width}: hole fraction {f0:.3}; open at 0/30/45/60/75°: {open:.3?}");
        // at normal incidence the march sees the holes and nothing else
        assert!((open[0] - f0).abs() < 0.012, "{} vs {f0}", open[0]);
        // it closes with the angle, where the model stays at f0
        assert!(open.windows(2).all(|w| w[1] <= w[0] + 0.01), "{open:?}");
        for (o, e) in open.iter().zip(expect) {
            assert!(
                (o - e).abs() < 0.02,
                "width {width}: {open:?} vs the documented {expect:?}"
            );
        }
    }
}
