//! Parameters of the woven model: one [`SystemParams`] per yarn system (warp,
//! weft), the flyaway layer and the global settings, with validation.
//!
//! Angles are radians; lengths are in **cell units** (one cell = one end by
//! one pick) unless stated. `docs/woven-model.md` section 8.
//!
//! | name | type | default | meaning |
//! |---|---|---|---|
//! | `width` | f32 | 1.0 | yarn width, same unit as `spacing` |
//! | `spacing` | f32 | 1.0 | yarn pitch (centre to centre); `W = width/spacing ∈ (0, 1]` |
//! | `u_max` | f32 | 22° | max inclination of the spine arc (Irawan's `u_max`) |
//! | `plies` | u32 | 1 | ply count N (1 = curved cylinder, 2..=8 = curved helix) |
//! | `ply_radius` | `Option<f32>` | None | ply radius `r_ply` in cells; None = touching plies, `r_ply = R_y sin(π/N)/(1+sin(π/N))` |
//! | `helix_speed` | f32 | 0 | ply rotation speed `α_p`, rad per unit arc length; sign = twist (>0 Z, <0 S) |
//! | `ply_phase` | f32 | 0 | initial phase `φ(0)` of ply 0 |
//! | `psi` | f32 | 0 | fibre twist angle ψ (>0 S-like tilt, <0 Z; Irawan cotton −30°) |
//! | `sliding` | f32 | 0 | sliding strength `k_sliding ∈ [0, 1)` |
//! | `sliding_wavelength` | f32 | 8 | wavelength λ_s of the sliding noise, cells |
//! | `height_scale` | f32 | 1 | height-field scaling `s_h > 0` (spec section 3.2) |
//! | `flyaway.density` | f32 | 0 | kept fraction ρ_f of noise level lines (0 = no flyaways) |
//! | `flyaway.length` | f32 | 4 | flyaway length scale in cells: the noise frequency is `s1 = 1/length` |
//! | `flyaway.fibre_width` | f32 | 0.03 | fibre width `w_f`, cells |
//! | `flyaway.levels` | f32 | 4 | K, level lines per noise unit |
//! | `flyaway.theta_max` | f32 | 30° | max elevation of a flyaway fibre |
//! | `flyaway.tilt_frequency` | f32 | 0.5 | s2, frequency of the elevation noise, per cell |
//! | `repeats_u`, `repeats_v` | u32 | 1 | pattern repeats across UV `[0, 1]` (R_U, R_V) |
//! | `seed` | u32 | 0 | seed of every noise |
//! | `orthogonalize_ply` | bool | false | make the ply normal ⟂ the ply direction (spec section 4.1) |
//! | `allow_endless_floats` | bool | false | a yarn that never interlaces is straight instead of an error |
//! | `yarn_u_max` | `[Vec<f32>; 2]` | empty | per-yarn `u_max` of the warp ends and weft picks (below) |
//!
//! ## Per-yarn take-up
//! `yarn_u_max[0]` lists the `u_max` of the warp ends of the draft repeat in
//! order, `yarn_u_max[1]` that of the weft picks; entry `i mod n` belongs to
//! yarn `i`, so the list repeats across the repeat and its length `n` must
//! divide the number of ends (picks). Empty: every yarn takes its system's
//! `u_max`. The spine inclination is what sets a yarn's **take-up** (crimp):
//! with `u = u_max·a/(L/2)` the spine's length over a float of `L` cells is
//! `∫ da / cos u = L·gd⁻¹(u_max)/u_max` (`gd⁻¹(x) = ln(sec x + tan x)`),
//! so the yarn length per cell of cloth is `gd⁻¹(u_max)/u_max` whatever the
//! float lengths: 1.026 at 22°, 1.093 at 40°. A run of ends with a larger
//! `u_max` is a stripe woven with more take-up (seersucker's slack stripe);
//! its heights follow (the spine radius `R` and the float-end height
//! `R cos u_max` are the yarn's own). The pucker such a stripe makes in a
//! real cloth is geometry of the cloth, not of the yarn model.

use super::WovenError;

/// Parameters of one yarn system (all warp ends, or all weft picks).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SystemParams {
    /// Yarn width, in the unit of `spacing`.
    pub width: f32,
    /// Yarn pitch (distance between neighbouring yarn centres).
    pub spacing: f32,
    /// Maximum spine inclination `u_max` (radians), in `[0, π/2)`.
    pub u_max: f32,
    /// Number of plies, `1..=8`.
    pub plies: u32,
    /// Ply radius in cells; `None` means touching plies.
    pub ply_radius: Option<f32>,
    /// Ply helix rotation speed `α_p`, radians per unit spine arc length.
    pub helix_speed: f32,
    /// Initial ply phase `φ(0)`, radians.
    pub ply_phase: f32,
    /// Fibre twist angle ψ, radians, `|ψ| < π/2`.
    pub psi: f32,
    /// Sliding strength `k_sliding ∈ [0, 1)`.
    pub sliding: f32,
    /// Sliding noise wavelength λ_s in cells, `> 0`.
    pub sliding_wavelength: f32,
    /// Height-field scaling `s_h > 0`.
    pub height_scale: f32,
}

impl Default for SystemParams {
    fn default() -> Self {
        Self {
            width: 1.0,
            spacing: 1.0,
            u_max: 22f32.to_radians(),
            plies: 1,
            ply_radius: None,
            helix_speed: 0.0,
            ply_phase: 0.0,
            psi: 0.0,
            sliding: 0.0,
            sliding_wavelength: 8.0,
            height_scale: 1.0,
        }
    }
}

impl SystemParams {
    /// The relative width `W = width / spacing` used by the model.
    pub fn relative_width(&self) -> f32 {
        self.width / self.spacing
    }

    /// Ply radius, explicit or touching plies (spec section 4.2 item 1).
    pub fn resolved_ply_radius(&self) -> f32 {
        let ry = 0.5 * self.relative_width();
        match (self.plies, self.ply_radius) {
            (1, _) => ry,
            (_, Some(r)) => r,
            (n, None) => {
                let s = (std::f32::consts::PI / n as f32).sin();
                ry * s / (1.0 + s)
            }
        }
    }

    /// Distance `r` from a ply centre to the yarn axis: `R_y − r_ply` (0 for one ply).
    pub fn ply_offset(&self) -> f32 {
        if self.plies <= 1 {
            0.0
        } else {
            0.5 * self.relative_width() - self.resolved_ply_radius()
        }
    }

    /// The ply helix angle θ_p = atan(α_p·r) of this geometry (0 for one ply).
    pub fn helix_angle(&self) -> f32 {
        (self.helix_speed * self.ply_offset()).atan()
    }

    /// Sets `helix_speed` from a ply helix angle θ_p: `α_p = tan θ_p / r`
    /// (spec section 4.2 item 2). Needs `plies` and the width set first; a
    /// single ply gets `α_p = 0`.
    pub fn with_helix_angle(mut self, theta: f32) -> Self {
        let r = self.ply_offset();
        self.helix_speed = if r > 0.0 { theta.tan() / r } else { 0.0 };
        self
    }

    fn validate(&self, sys: &'static [&'static str; 11]) -> Result<(), WovenError> {
        let bad = |i: usize, value: f32, reason: &'static str| WovenError::InvalidParameter {
            name: sys[i],
            value: f64::from(value),
            reason,
        };
        let finite = [
            self.width,
            self.spacing,
            self.u_max,
            self.helix_speed,
            self.ply_phase,
            self.psi,
            self.sliding,
            self.sliding_wavelength,
            self.height_scale,
        ];
        let idx = [0, 1, 2, 5, 6, 7, 8, 9, 10];
        for (v, i) in finite.iter().zip(idx) {
            if !v.is_finite() {
                return Err(bad(i, *v, "must be finite"));
            }
        }
        if self.spacing <= 0.0 {
            return Err(bad(1, self.spacing, "must be > 0"));
        }
        let w = self.relative_width();
        if self.width <= 0.0 || w > 1.0 {
            return Err(bad(0, self.width, "must satisfy 0 < width <= spacing"));
        }
        if !(0.0..std::f32::consts::FRAC_PI_2).contains(&self.u_max) {
            return Err(bad(2, self.u_max, "must lie in [0, pi/2) radians"));
        }
        if !(1..=8).contains(&self.plies) {
            return Err(bad(3, self.plies as f32, "must lie in 1..=8"));
        }
        if let Some(r) = self.ply_radius {
            if !r.is_finite() || r <= 0.0 || (self.plies > 1 && r >= 0.5 * w) || r > 0.5 * w {
                return Err(bad(
                    4,
                    r,
                    "must satisfy 0 < ply_radius < width/2 (relative)",
                ));
            }
        }
        if self.psi.abs() >= std::f32::consts::FRAC_PI_2 {
            return Err(bad(7, self.psi, "must satisfy |psi| < pi/2"));
        }
        if !(0.0..1.0).contains(&self.sliding) {
            return Err(bad(8, self.sliding, "must lie in [0, 1)"));
        }
        if self.sliding_wavelength <= 0.0 {
            return Err(bad(9, self.sliding_wavelength, "must be > 0"));
        }
        if self.height_scale <= 0.0 {
            return Err(bad(10, self.height_scale, "must be > 0"));
        }
        Ok(())
    }
}

/// The flyaway fibre layer (spec section 7); all values \[I\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlyawayParams {
    /// Kept fraction ρ_f of the noise level lines, `[0, 1]`; 0 disables the layer.
    pub density: f32,
    /// Length scale in cells (`s1 = 1/length`), `> 0`.
    pub length: f32,
    /// Fibre width `w_f`, cells, `> 0`.
    pub fibre_width: f32,
    /// K, level lines per noise unit, `> 0`.
    pub levels: f32,
    /// Maximum elevation θ_max, radians, `[0, π/2)`.
    pub theta_max: f32,
    /// s2, frequency of the elevation noise per cell, `> 0`.
    pub tilt_frequency: f32,
}

impl Default for FlyawayParams {
    fn default() -> Self {
        Self {
            density: 0.0,
            length: 4.0,
            fibre_width: 0.03,
            levels: 4.0,
            theta_max: 30f32.to_radians(),
            tilt_frequency: 0.5,
        }
    }
}

/// Everything the woven model needs besides the draft.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct YarnParams {
    /// Warp (ends, running along +Y).
    pub warp: SystemParams,
    /// Weft (picks, running along +X).
    pub weft: SystemParams,
    /// Flyaway layer.
    pub flyaway: FlyawayParams,
    /// Pattern repeats across U ∈ [0, 1] (R_U), `>= 1`.
    pub repeats_u: u32,
    /// Pattern repeats across V ∈ [0, 1].
    pub repeats_v: u32,
    /// Seed of all noises.
    pub seed: u32,
    /// Orthogonalise the ply normal against the ply direction (spec section 4.1 switch, default off).
    pub orthogonalize_ply: bool,
    /// Render a yarn that never interlaces as a straight yarn instead of
    /// rejecting the draft (default off; the Irawan presets need it).
    pub allow_endless_floats: bool,
    /// Per-yarn `u_max` (radians) of the warp ends (`[0]`) and the weft
    /// picks (`[1]`) of the repeat, repeating (module docs, "Per-yarn
    /// take-up"); empty: the system's `u_max`.
    pub yarn_u_max: [Vec<f32>; 2],
}

const WARP_NAMES: [&str; 11] = [
    "warp.width",
    "warp.spacing",
    "warp.u_max",
    "warp.plies",
    "warp.ply_radius",
    "warp.helix_speed",
    "warp.ply_phase",
    "warp.psi",
    "warp.sliding",
    "warp.sliding_wavelength",
    "warp.height_scale",
];
const WEFT_NAMES: [&str; 11] = [
    "weft.width",
    "weft.spacing",
    "weft.u_max",
    "weft.plies",
    "weft.ply_radius",
    "weft.helix_speed",
    "weft.ply_phase",
    "weft.psi",
    "weft.sliding",
    "weft.sliding_wavelength",
    "weft.height_scale",
];

impl YarnParams {
    /// Default parameters for both systems, one repeat across UV.
    pub fn new() -> Self {
        Self {
            repeats_u: 1,
            repeats_v: 1,
            ..Self::default()
        }
    }

    /// The `u_max` of warp end (`System::Warp`) or weft pick `index` of the
    /// repeat: its entry in [`Self::yarn_u_max`], else the system's.
    pub fn u_max_of(&self, system: super::System, index: u32) -> f32 {
        let (list, sys) = match system {
            super::System::Warp => (&self.yarn_u_max[0], &self.warp),
            super::System::Weft => (&self.yarn_u_max[1], &self.weft),
        };
        if list.is_empty() {
            sys.u_max
        } else {
            list[index as usize % list.len()]
        }
    }

    /// The same systems for warp and weft.
    pub fn symmetric(system: SystemParams) -> Self {
        Self {
            warp: system,
            weft: system,
            ..Self::new()
        }
    }

    /// Checks every value; the error names the first offending parameter.
    pub fn validate(&self) -> Result<(), WovenError> {
        self.warp.validate(&WARP_NAMES)?;
        self.weft.validate(&WEFT_NAMES)?;
        let f = &self.flyaway;
        let bad = |name, value: f32, reason| WovenError::InvalidParameter {
            name,
            value: f64::from(value),
            reason,
        };
        if !(0.0..=1.0).contains(&f.density) {
            return Err(bad("flyaway.density", f.density, "must lie in [0, 1]"));
        }
        for (name, v) in [
            ("flyaway.length", f.length),
            ("flyaway.fibre_width", f.fibre_width),
            ("flyaway.levels", f.levels),
            ("flyaway.tilt_frequency", f.tilt_frequency),
        ] {
            if !v.is_finite() || v <= 0.0 {
                return Err(bad(name, v, "must be finite and > 0"));
            }
        }
        if !(0.0..std::f32::consts::FRAC_PI_2).contains(&f.theta_max) {
            return Err(bad(
                "flyaway.theta_max",
                f.theta_max,
                "must lie in [0, pi/2)",
            ));
        }
        for (name, list) in [
            ("warp.yarn_u_max", &self.yarn_u_max[0]),
            ("weft.yarn_u_max", &self.yarn_u_max[1]),
        ] {
            if let Some(&u) = list
                .iter()
                .find(|u| !(0.0..std::f32::consts::FRAC_PI_2).contains(*u))
            {
                return Err(bad(name, u, "every entry must lie in [0, pi/2) radians"));
            }
        }
        for (name, r) in [("repeats_u", self.repeats_u), ("repeats_v", self.repeats_v)] {
            if r == 0 || r > 1 << 16 {
                return Err(bad(name, r as f32, "must lie in 1..=65536"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn name_of(e: WovenError) -> &'static str {
        match e {
            WovenError::InvalidParameter { name, .. } => name,
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn defaults_are_valid() {
        YarnParams::new().validate().unwrap();
    }

    #[test]
    fn rejects_nan_and_negative_naming_the_parameter() {
        let mut p = YarnParams::new();
        p.warp.u_max = f32::NAN;
        assert_eq!(name_of(p.validate().unwrap_err()), "warp.u_max");
        let mut p = YarnParams::new();
        p.weft.width = -1.0;
        assert_eq!(name_of(p.validate().unwrap_err()), "weft.width");
        let mut p = YarnParams::new();
        p.weft.sliding = 1.0;
        assert_eq!(name_of(p.validate().unwrap_err()), "weft.sliding");
        let mut p = YarnParams::new();
        p.warp.plies = 0;
        assert_eq!(name_of(p.validate().unwrap_err()), "warp.plies");
        let mut p = YarnParams::new();
        p.flyaway.density = f32::INFINITY;
        assert_eq!(name_of(p.validate().unwrap_err()), "flyaway.density");
        let mut p = YarnParams::new();
        p.repeats_v = 0;
        assert_eq!(name_of(p.validate().unwrap_err()), "repeats_v");
        let mut p = YarnParams::new();
        p.warp.plies = 3;
        p.warp.ply_radius = Some(0.5);
        assert_eq!(name_of(p.validate().unwrap_err()), "warp.ply_radius");
    }

    #[test]
    fn touching_ply_layout() {
        let s = SystemParams {
            plies: 2,
            ..SystemParams::default()
        };
        assert!(
            (s.ply_offset() - 0.25).abs() < 1e-6 && (s.resolved_ply_radius() - 0.25).abs() < 1e-6
        );
        let s = SystemParams {
            plies: 3,
            ..SystemParams::default()
        };
        assert!((s.resolved_ply_radius() - 0.232).abs() < 1e-3);
        let one = SystemParams::default().with_helix_angle(0.5);
        assert_eq!(one.helix_speed, 0.0);
    }
}
