//! Per-yarn take-up ([`YarnParams::yarn_u_max`]): the spine of a listed
//! yarn is longer per cell of cloth by the crimp formula of the params
//! docs, `gd⁻¹(u_max)/u_max`, measured here by integrating the model's own
//! fibre tangents along the yarn axis; its crest height follows its own
//! spine radius; bad lists are refused naming what was expected.

use super::*;
use crate::woven::tests::{plain, sateen5, twill22};

/// The crimp formula, derived by hand: `∫ da / cos(u_max·a/(L/2))` over a
/// float of `L` cells, divided by `L`, is `ln(sec u + tan u)/u`.
fn length_per_cell(u_max: f32) -> f64 {
    let u = f64::from(u_max);
    (1.0 / u.cos() + u.tan()).ln() / u
}

/// A cylinder yarn without twist: the fibre tangent is the spine tangent.
fn straight_fibres() -> YarnParams {
    YarnParams::symmetric(SystemParams {
        width: 0.9,
        ..SystemParams::default()
    })
}

/// The layer of yarn `(system, index)` at `(x, y)`: the face or the back.
fn layer_of(m: &WovenModel, x: f64, y: f64, system: System, index: u32) -> LayerSample {
    let s = m.query_xy(x, y);
    [s.front, s.back]
        .into_iter()
        .flatten()
        .find(|l| l.yarn.system == system && l.yarn.index == index)
        .expect("a yarn on its axis is on the face or on the back")
}

/// Length of the spine of yarn `index` over one repeat, per cell, by the
/// midpoint rule on `ds = da/|t_along|` (the model's tangents on the axis).
fn measured_length(m: &WovenModel, system: System, index: u32) -> f64 {
    let (e, p) = m.repeat();
    let cells = match system {
        System::Warp => p,
        System::Weft => e,
    };
    let n = 4000 * cells as usize;
    let mut s = 0.0f64;
    for k in 0..n {
        let a = (k as f64 + 0.5) / n as f64 * f64::from(cells);
        let (x, y, along) = match system {
            System::Warp => (f64::from(index) + 0.5, a, 1),
            System::Weft => (a, f64::from(index) + 0.5, 0),
        };
        let t = layer_of(m, x, y, system, index).tangent;
        s += 1.0 / f64::from(t[along].abs());
    }
    s / n as f64
}

#[test]
fn listed_ends_take_up_the_length_of_the_crimp_formula() {
    let (ground, slack) = (22f32.to_radians(), 40f32.to_radians());
    // plain (floats of 1), 2/2 twill (2), 5-end sateen (1 and 4): the
    // length per cell does not depend on the float length
    for (name, draft, stripe) in [
        ("plain", plain(), vec![ground, slack]),
        ("twill", twill22(), vec![ground, ground, slack, slack]),
        (
            "sateen",
            sateen5(),
            vec![slack, ground, ground, ground, ground],
        ),
    ] {
        let mut yp = straight_fibres();
        yp.yarn_u_max[0] = stripe.clone();
        let m = WovenModel::new(&draft, &yp).unwrap();
        for (i, &u) in stripe.iter().enumerate() {
            let got = measured_length(&m, System::Warp, i as u32);
            let want = length_per_cell(u);
            assert!((got - want).abs() < 2e-4, "{name} end {i}: {got} vs {want}");
        }
        // the picks keep the system's u_max
        let got = measured_length(&m, System::Weft, 0);
        assert!(
            (got - length_per_cell(ground)).abs() < 2e-4,
            "{name} pick: {got}"
        );
    }
    // the slack stripe takes up 1.0928 − 1.0256 = 6.6 % more yarn per cell
    let extra = length_per_cell(slack) - length_per_cell(ground);
    assert!((extra - 0.0672).abs() < 5e-4, "{extra}");
}

#[test]
fn listed_picks_and_heights_follow_their_own_spine() {
    let mut yp = straight_fibres();
    yp.yarn_u_max[1] = vec![35f32.to_radians(), 10f32.to_radians()];
    let m = WovenModel::new(&plain(), &yp).unwrap();
    for (pick, deg) in [(0u32, 35f32), (1, 10.0)] {
        let u = deg.to_radians();
        let got = measured_length(&m, System::Weft, pick);
        assert!(
            (got - length_per_cell(u)).abs() < 2e-4,
            "pick {pick}: {got}"
        );
        // the crest of a one-cell float above the mid-plane, by hand:
        // R = 1/(2 sin u) − R_y, crest (R + R_y) − R cos u
        let ry = 0.45f32;
        let r = 1.0 / (2.0 * u.sin()) - ry;
        let crest = r + ry - r * u.cos();
        // the pick's face cell: where the warp is down
        let e = (0..2u32)
            .find(|&e| {
                m.floats(Side::Face)
                    .get(i64::from(e), i64::from(pick))
                    .system
                    == System::Weft
            })
            .unwrap();
        let top = layer_of(
            &m,
            f64::from(e) + 0.5,
            f64::from(pick) + 0.5,
            System::Weft,
            pick,
        );
        assert!(
            (top.height - crest).abs() < 1e-4,
            "pick {pick}: {} vs {crest}",
            top.height
        );
    }
}

#[test]
fn a_list_of_the_system_value_changes_nothing() {
    let base = straight_fibres();
    let mut listed = base.clone();
    listed.yarn_u_max = [vec![base.warp.u_max; 4], vec![base.weft.u_max]];
    let (a, b) = (
        WovenModel::new(&twill22(), &base).unwrap(),
        WovenModel::new(&twill22(), &listed).unwrap(),
    );
    for i in 0..997 {
        let uv = Vec2::new(
            (i as f32 * 0.618_034).fract(),
            (i as f32 * 0.414_213_6).fract(),
        );
        assert_eq!(a.query(uv), b.query(uv));
    }
}

#[test]
fn bad_lists_are_refused_naming_what_was_expected() {
    let mut yp = straight_fibres();
    yp.yarn_u_max[0] = vec![0.3; 3];
    let e = WovenModel::new(&twill22(), &yp).unwrap_err();
    assert_eq!(
        e,
        WovenError::YarnListLength {
            system: System::Warp,
            len: 3,
            yarns: 4
        }
    );
    assert!(
        e.to_string()
            .contains("does not divide the draft's 4 warp ends"),
        "{e}"
    );
    for bad in [f32::NAN, -0.1, std::f32::consts::FRAC_PI_2] {
        let mut yp = straight_fibres();
        yp.yarn_u_max[1] = vec![0.3, bad];
        match WovenModel::new(&plain(), &yp) {
            Err(WovenError::InvalidParameter { name, .. }) => assert_eq!(name, "weft.yarn_u_max"),
            other => panic!("{bad}: {other:?}"),
        }
    }
}
