//! Irawan & Marschner's published fabrics (Irawan & Marschner, "Specular
//! Reflection from Woven Cloth", ACM TOG 31(1) 2012; the numbers as in
//! Mitsuba 0.5's `irawan` data, ported by LuxRender/LuxCore `cloth.cpp`),
//! `docs/woven-model.md` section 9, and their explicit pattern lookup (section 2.5).
//!
//! A preset is a tile of `W_t × H_t` cells holding 1-based yarn ids (rows top
//! first) and a yarn list `(type, ψ, u_max, κ, w, l, centerU, centerV)`,
//! angles in degrees. [`IrawanPreset::lookup`] is Irawan's own lookup; for the
//! presets whose yarns are all one cell wide (denim, polyester lining, silk
//! charmeuse) it agrees with the draft lookup of [`floats`](super::floats),
//! which is what lets the draft-based model be checked against published data.
//! [`IrawanPreset::yarn_params`] gives the draft model the first warp and weft
//! yarn's ψ, u_max and width (all yarns of a system share them in the six
//! presets); κ is ignored (spec section 3, \[I\]).
//!
//! What the draft model cannot express (the fabric material's docs list it
//! for users): a yarn wider than one cell (`cotton-twill`, `wool-gabardine`,
//! `silk-shantung`) becomes that many one-cell yarns side by side
//! ([`IrawanPreset::draft`] reads the tile cell by cell); and in the tiles
//! whose rows are half-picks (`cotton-denim`, `silk-charmeuse`) every other
//! pick holds no weft cell, never interlaces, and lies straight across the
//! back (the model's back layer; Irawan models the face only).
//!
//! Usage: `fabricgen maps denim --preset cotton-denim --size 128 -o out/`.

use super::{SystemParams, YarnParams};
use crate::Draft;

/// One yarn of a preset: `(warp?, ψ°, u_max°, κ, w, l, centerU, centerV)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrawanYarn {
    /// Warp (true) or weft.
    pub warp: bool,
    /// Fibre twist ψ, degrees.
    pub psi: f32,
    /// u_max, degrees.
    pub u_max: f32,
    /// Spine curvature κ (unused by the draft model).
    pub kappa: f32,
    /// Width in cells.
    pub width: f32,
    /// Length in cells.
    pub length: f32,
    /// Centre, fraction of the tile width.
    pub center_u: f32,
    /// Centre, fraction of the tile height (V up).
    pub center_v: f32,
}

/// One Irawan fabric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrawanPreset {
    /// Name, kebab case (`cotton-denim`).
    pub name: &'static str,
    /// Tile width W_t in cells.
    pub tile_w: usize,
    /// Tile height H_t in cells.
    pub tile_h: usize,
    /// 1-based yarn ids, `pattern[r * tile_w + c]`, row r from the top.
    pub pattern: &'static [u8],
    /// The yarns.
    pub yarns: &'static [IrawanYarn],
}

#[allow(clippy::too_many_arguments)] // one table row: (type, ψ, u_max, κ, w, l, centerU, centerV)
const fn y(
    warp: bool,
    psi: f32,
    u_max: f32,
    kappa: f32,
    width: f32,
    length: f32,
    cu: f32,
    cv: f32,
) -> IrawanYarn {
    IrawanYarn {
        warp,
        psi,
        u_max,
        kappa,
        width,
        length,
        center_u: cu,
        center_v: cv,
    }
}

/// Cotton denim, 3×6.
pub const COTTON_DENIM: IrawanPreset = IrawanPreset {
    name: "cotton-denim",
    tile_w: 3,
    tile_h: 6,
    pattern: &[1, 3, 8, 1, 3, 5, 1, 7, 5, 1, 4, 5, 6, 4, 5, 2, 4, 5],
    yarns: &[
        y(true, -30.0, 12.0, 0.0, 1.0, 5.0, 0.1667, 0.75),
        y(true, -30.0, 12.0, 0.0, 1.0, 5.0, 0.1667, -0.25),
        y(true, -30.0, 12.0, 0.0, 1.0, 5.0, 0.5, 1.0833),
        y(true, -30.0, 12.0, 0.0, 1.0, 5.0, 0.5, 0.0833),
        y(true, -30.0, 12.0, 0.0, 1.0, 5.0, 0.8333, 0.4167),
        y(false, -30.0, 38.0, 0.0, 1.0, 1.0, 0.1667, 0.25),
        y(false, -30.0, 38.0, 0.0, 1.0, 1.0, 0.5, 0.5833),
        y(false, -30.0, 38.0, 0.0, 1.0, 1.0, 0.8333, 0.9167),
    ],
};

/// Silk charmeuse, 5×10 (its tile rows are half-picks).
pub const SILK_CHARMEUSE: IrawanPreset = IrawanPreset {
    name: "silk-charmeuse",
    tile_w: 5,
    tile_h: 10,
    pattern: &[
        10, 2, 4, 6, 8, 1, 2, 4, 6, 8, 1, 2, 4, 13, 8, 1, 2, 4, 7, 8, 1, 11, 4, 7, 8, 1, 3, 4, 7,
        8, 1, 3, 4, 7, 14, 1, 3, 4, 7, 9, 1, 3, 12, 7, 9, 1, 3, 5, 7, 9,
    ],
    yarns: &[
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.1, 0.45),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.3, 1.05),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.3, 0.05),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.5, 0.65),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.5, -0.35),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.7, 1.25),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.7, 0.25),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.9, 0.85),
        y(true, 0.0, 40.0, 2.0, 1.0, 9.0, 0.9, -0.15),
        y(false, 0.0, 60.0, 0.0, 1.0, 1.0, 0.1, 0.95),
        y(false, 0.0, 60.0, 0.0, 1.0, 1.0, 0.3, 0.55),
        y(false, 0.0, 60.0, 0.0, 1.0, 1.0, 0.5, 0.15),
        y(false, 0.0, 60.0, 0.0, 1.0, 1.0, 0.7, 0.75),
        y(false, 0.0, 60.0, 0.0, 1.0, 1.0, 0.9, 0.35),
    ],
};

/// Cotton twill, 4×8 (weft 2 cells wide).
pub const COTTON_TWILL: IrawanPreset = IrawanPreset {
    name: "cotton-twill",
    tile_w: 4,
    tile_h: 8,
    pattern: &[
        7, 2, 4, 6, 7, 2, 4, 6, 1, 8, 4, 6, 1, 8, 4, 6, 1, 3, 9, 6, 1, 3, 9, 6, 1, 3, 5, 10, 1, 3,
        5, 10,
    ],
    yarns: &[
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.125, 0.375),
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.375, 1.125),
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.375, 0.125),
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.625, 0.875),
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.625, -0.125),
        y(true, -30.0, 24.0, 0.0, 1.0, 6.0, 0.875, 0.625),
        y(false, -30.0, 36.0, 0.0, 2.0, 1.0, 0.125, 0.875),
        y(false, -30.0, 36.0, 0.0, 2.0, 1.0, 0.375, 0.625),
        y(false, -30.0, 36.0, 0.0, 2.0, 1.0, 0.625, 0.375),
        y(false, -30.0, 36.0, 0.0, 2.0, 1.0, 0.875, 0.125),
    ],
};

/// Wool gabardine, 6×9.
pub const WOOL_GABARDINE: IrawanPreset = IrawanPreset {
    name: "wool-gabardine",
    tile_w: 6,
    tile_h: 9,
    pattern: &[
        1, 1, 2, 2, 7, 7, 1, 1, 2, 2, 7, 7, 1, 1, 2, 2, 7, 7, 1, 1, 6, 6, 4, 4, 1, 1, 6, 6, 4, 4,
        1, 1, 6, 6, 4, 4, 5, 5, 3, 3, 4, 4, 5, 5, 3, 3, 4, 4, 5, 5, 3, 3, 4, 4,
    ],
    yarns: &[
        y(true, 30.0, 30.0, 0.0, 2.0, 6.0, 0.167, 0.667),
        y(true, 30.0, 30.0, 0.0, 2.0, 6.0, 0.5, 1.0),
        y(true, 30.0, 30.0, 0.0, 2.0, 6.0, 0.5, 0.0),
        y(true, 30.0, 30.0, 0.0, 2.0, 6.0, 0.833, 0.333),
        y(false, 30.0, 30.0, 0.0, 3.0, 2.0, 0.167, 0.167),
        y(false, 30.0, 30.0, 0.0, 3.0, 2.0, 0.5, 0.5),
        y(false, 30.0, 30.0, 0.0, 3.0, 2.0, 0.833, 0.833),
    ],
};

/// Polyester lining cloth, 2×2.
pub const POLYESTER_LINING: IrawanPreset = IrawanPreset {
    name: "polyester-lining",
    tile_w: 2,
    tile_h: 2,
    pattern: &[3, 2, 1, 4],
    yarns: &[
        y(true, 0.0, 22.0, -0.7, 1.0, 1.0, 0.25, 0.25),
        y(true, 0.0, 22.0, -0.7, 1.0, 1.0, 0.75, 0.75),
        y(false, 0.0, 16.0, -0.7, 1.0, 1.0, 0.25, 0.75),
        y(false, 0.0, 16.0, -0.7, 1.0, 1.0, 0.75, 0.25),
    ],
};

/// Silk shantung, 6×8.
pub const SILK_SHANTUNG: IrawanPreset = IrawanPreset {
    name: "silk-shantung",
    tile_w: 6,
    tile_h: 8,
    pattern: &[
        3, 3, 3, 3, 2, 2, 3, 3, 3, 3, 2, 2, 3, 3, 3, 3, 2, 2, 3, 3, 3, 3, 2, 2, 4, 1, 1, 5, 5, 5,
        4, 1, 1, 5, 5, 5, 4, 1, 1, 5, 5, 5, 4, 1, 1, 5, 5, 5,
    ],
    yarns: &[
        y(true, 0.0, 50.0, -0.5, 2.0, 4.0, 0.3333, 0.25),
        y(true, 0.0, 50.0, -0.5, 2.0, 4.0, 0.8333, 0.75),
        y(false, 0.0, 23.0, -0.3, 4.0, 4.0, 0.3333, 0.75),
        y(false, 0.0, 23.0, -0.3, 4.0, 4.0, -0.1667, 0.25),
        y(false, 0.0, 23.0, -0.3, 4.0, 4.0, 0.8333, 0.25),
    ],
};

/// All six public presets.
pub const ALL: [IrawanPreset; 6] = [
    COTTON_DENIM,
    SILK_CHARMEUSE,
    COTTON_TWILL,
    WOOL_GABARDINE,
    POLYESTER_LINING,
    SILK_SHANTUNG,
];

/// A preset by its kebab-case name.
pub fn by_name(name: &str) -> Option<&'static IrawanPreset> {
    ALL.iter().find(|p| p.name == name)
}

/// A 3-ply yarn for figure-5-style maps [I: FabricGen's parameters are in
/// its unavailable supplement]: touching plies, W = 0.9, u_max = 22°, ply
/// helix angle 25° (S-plied, `α_p < 0`), fibre twist ψ = −30° (Z singles).
pub fn three_ply_yarn() -> SystemParams {
    SystemParams {
        plies: 3,
        width: 0.9,
        psi: (-30f32).to_radians(),
        ..SystemParams::default()
    }
    .with_helix_angle((-25f32).to_radians())
}

/// A staple single-ply yarn as in Irawan's cotton presets: W = 0.9, u_max = 22°, ψ = −30°.
pub fn cotton_yarn() -> SystemParams {
    SystemParams {
        width: 0.9,
        psi: (-30f32).to_radians(),
        ..SystemParams::default()
    }
}

/// Result of Irawan's lookup at one point (spec section 2.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrawanHit {
    /// 0-based index into `yarns`.
    pub yarn: usize,
    /// Segment centre in draft cell coordinates (X right, Y up), tile-local.
    pub centre: (f32, f32),
}

impl IrawanPreset {
    /// Irawan's lookup at tile-local draft coordinates `(x, y)` (cells, Y up),
    /// one repeat.
    pub fn lookup(&self, x: f32, y_up: f32) -> Option<IrawanHit> {
        let (w, h) = (self.tile_w as f32, self.tile_h as f32);
        let yd = h - y_up; // y grows downward
        let c = (x.floor() as i64).rem_euclid(self.tile_w as i64) as usize;
        let r = (yd.floor() as i64).rem_euclid(self.tile_h as i64) as usize;
        let id = *self.pattern.get(r * self.tile_w + c)? as usize;
        let yarn = self.yarns.get(id.checked_sub(1)?)?;
        let ox = (x / w).floor() * w;
        let oy = (yd / h).floor() * h;
        let (cx, cy_down) = (ox + yarn.center_u * w, oy + (1.0 - yarn.center_v) * h);
        Some(IrawanHit {
            yarn: id - 1,
            centre: (cx, h - cy_down),
        })
    }

    /// The draft read cell by cell: warp where the cell's yarn is a warp.
    /// Pattern row r is pick `H_t − 1 − r`. Exact for one-cell-wide yarns only.
    pub fn draft(&self) -> Option<Draft> {
        let rows: Option<Vec<Vec<bool>>> = (0..self.tile_h)
            .rev()
            .map(|r| {
                (0..self.tile_w)
                    .map(|c| {
                        let id = *self.pattern.get(r * self.tile_w + c)? as usize;
                        Some(self.yarns.get(id.checked_sub(1)?)?.warp)
                    })
                    .collect()
            })
            .collect();
        Draft::from_rows(&rows?)
    }

    /// Whether every yarn is one cell wide (the draft is then exact).
    pub fn one_cell_wide(&self) -> bool {
        self.yarns.iter().all(|y| y.width == 1.0)
    }

    /// Parameters for the draft model from the first warp and weft yarn:
    /// ψ, u_max, and `width = min(w, 1)` per cell.
    pub fn yarn_params(&self) -> YarnParams {
        let sys = |warp: bool| {
            let y = self
                .yarns
                .iter()
                .find(|y| y.warp == warp)
                .copied()
                .unwrap_or(self.yarns[0]);
            SystemParams {
                psi: y.psi.to_radians(),
                u_max: y.u_max.to_radians(),
                width: y.width.min(1.0),
                ..SystemParams::default()
            }
        };
        YarnParams {
            warp: sys(true),
            weft: sys(false),
            allow_endless_floats: true,
            ..YarnParams::new()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{FloatTable, Side, System, WovenModel};
    use super::*;

    /// The documented limits hold: exactly the twill, gabardine and shantung
    /// have yarns wider than a cell, and in the denim and charmeuse tiles
    /// every other row holds no weft cell (a pick that never interlaces).
    #[test]
    fn documented_limits_of_the_presets() {
        for p in ALL {
            let wide = !p.one_cell_wide();
            let expect_wide = matches!(p.name, "cotton-twill" | "wool-gabardine" | "silk-shantung");
            assert_eq!(wide, expect_wide, "{}", p.name);
            let d = p.draft().unwrap();
            let weftless = (0..d.height)
                .filter(|&r| d.row(r).iter().all(|&w| w))
                .count();
            let half_picks = matches!(p.name, "cotton-denim" | "silk-charmeuse");
            if half_picks {
                assert_eq!(2 * weftless, d.height, "{}", p.name);
            } else {
                assert_eq!(weftless, 0, "{}", p.name);
            }
        }
    }

    /// Spec check 11.9: Irawan's lookup agrees with the draft lookup on the
    /// one-cell-wide presets (centres and lengths, face only).
    #[test]
    fn irawan_lookup_matches_draft_floats() {
        for p in [COTTON_DENIM, POLYESTER_LINING, SILK_CHARMEUSE] {
            assert!(p.one_cell_wide());
            let d = p.draft().unwrap();
            let t = FloatTable::build(&d, Side::Face).unwrap();
            for pick in 0..p.tile_h {
                for end in 0..p.tile_w {
                    let (x, yy) = (end as f32 + 0.5, pick as f32 + 0.5);
                    let hit = p.lookup(x, yy).unwrap();
                    let yarn = p.yarns[hit.yarn];
                    let fc = t.get(end as i64, pick as i64);
                    assert_eq!(
                        fc.system == System::Warp,
                        yarn.warp,
                        "{} cell ({end}, {pick})",
                        p.name
                    );
                    assert_eq!(
                        fc.len as f32, yarn.length,
                        "{} cell ({end}, {pick})",
                        p.name
                    );
                    let (cx, cy) = fc.centre_in_cell();
                    let (dx, dy) = (
                        end as f32 + cx - hit.centre.0,
                        pick as f32 + cy - hit.centre.1,
                    );
                    assert!(
                        dx.abs() < 2e-3 && dy.abs() < 2e-3,
                        "{} cell ({end}, {pick}): d = ({dx}, {dy})",
                        p.name
                    );
                }
            }
        }
    }

    #[test]
    fn cotton_twill_does_not_match_because_its_weft_is_two_cells_wide() {
        assert!(!COTTON_TWILL.one_cell_wide());
        let d = COTTON_TWILL.draft().unwrap();
        let t = FloatTable::build(&d, Side::Face).unwrap();
        let mut mismatches = 0;
        for pick in 0..8 {
            for end in 0..4 {
                let hit = COTTON_TWILL
                    .lookup(end as f32 + 0.5, pick as f32 + 0.5)
                    .unwrap();
                let (cx, cy) = t.get(end, pick).centre_in_cell();
                let d = (end as f32 + cx - hit.centre.0).abs()
                    + (pick as f32 + cy - hit.centre.1).abs();
                if d > 1e-2 {
                    mismatches += 1;
                }
            }
        }
        assert!(mismatches > 0);
    }

    #[test]
    fn presets_build_models() {
        for p in [COTTON_DENIM, POLYESTER_LINING, COTTON_TWILL] {
            let d = p.draft().unwrap();
            let m = WovenModel::new(&d, &p.yarn_params()).unwrap();
            assert!(m.query(glam::Vec2::new(0.4, 0.6)).visible().is_some());
        }
        assert!(by_name("cotton-denim").is_some() && by_name("linen").is_none());
        // charmeuse read as a draft has all-warp rows: the back is an endless weft,
        // rejected unless endless floats are allowed (the preset allows them)
        let d = SILK_CHARMEUSE.draft().unwrap();
        let mut strict = SILK_CHARMEUSE.yarn_params();
        strict.allow_endless_floats = false;
        assert!(WovenModel::new(&d, &strict).is_err());
        let m = WovenModel::new(&d, &SILK_CHARMEUSE.yarn_params()).unwrap();
        let back = m.query_xy(2.5, 0.5).back.unwrap();
        assert_eq!(back.yarn.system, crate::woven::System::Weft);
    }
}
