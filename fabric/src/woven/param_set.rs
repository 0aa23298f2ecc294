//! # The yarn parameter set, as users write it
//!
//! One definition of the woven model's user-facing parameters: their
//! names, types, units, ranges and meaning, and which of them a yarn system
//! overrides (`x` for both systems, `warp_x` / `weft_x` for one). It is read
//! by the renderer's `<bsdf type="fabric">`, by `fabricgen maps` (whose
//! flags are generated from [`SYSTEM`] and [`GLOBAL`]), and names what the
//! scene writer writes ([`YarnSettings::props`]).
//!
//! A [`YarnSettings`] holds the values a user gave; [`YarnSettings::apply`]
//! lays them over a base [`YarnParams`] (a preset, or the default yarn) in
//! the model's units. A per-system value wins over the value for both
//! systems, which wins over the base. Angles are written in degrees;
//! `helix_angle` is kept when `width` or `plies` change (the helix speed is
//! set from it on the final geometry, `α_p = tan θ_p / r`).
//!
//! | name | type | per system | range checked here | meaning |
//! |---|---|---|---|---|
//! | `width` | float | yes | — | yarn width, in the unit of `spacing` |
//! | `spacing` | float | yes | — | yarn pitch |
//! | `u_max` | degrees | yes | — | maximum inclination of the yarn spine |
//! | `psi` | degrees | yes | — | fibre twist ψ |
//! | `plies` | integer | yes | 1..=8 | plies per yarn |
//! | `helix_angle` | degrees | yes | (−90, 90) | ply helix angle θ_p (sign = twist direction) |
//! | `ply_radius` | float | yes | — | ply radius in cells (default: touching plies) |
//! | `ply_phase` | degrees | yes | — | initial phase of ply 0 |
//! | `height_scale` | float | yes | — | height-field scaling `s_h` |
//! | `sliding` | float | yes | — | yarn sliding strength |
//! | `sliding_wavelength` | float | yes | — | sliding noise wavelength, cells |
//! | `repeat_u`, `repeat_v` | integer | no | 1..=65536 | draft repeats across UV [0, 1] |
//! | `seed` | integer | no | 0..=4294967295 | seed of every noise |
//! | `flyaway_density` | float | no | — | kept fraction of flyaway level lines |
//! | `flyaway_length` | float | no | — | flyaway length scale, cells |
//! | `flyaway_width` | float | no | — | flyaway fibre width, cells |
//! | `flyaway_theta_max` | degrees | no | — | maximum elevation of a flyaway fibre |
//! | `orthogonalize_ply` | boolean | no | — | project the helix tilt out of the ply normal |
//! | `warp_u_max_list`, `weft_u_max_list` | list of degrees | one per system | each in [0, 90) | `u_max` of each warp end (weft pick) of the repeat, in order, repeating ([`YARN_LISTS`]) |
//!
//! A list is written as numbers separated by spaces or commas
//! (`"22 22 22 22 40 40 40 40"`); entry `i mod n` belongs to end (pick) `i`
//! of the draft repeat, so `n` must divide the repeat's ends (picks), which
//! the model checks ([`YarnParams::yarn_u_max`], with the take-up it sets).
//! A listed yarn takes its entry instead of `u_max` / `warp_u_max`. The
//! lists are read by `<bsdf type="fabric">` only; `fabricgen maps` has no
//! flag for them.
//!
//! The ranges not checked here are the model's ([`YarnParams::validate`]);
//! its error names the parameter by its model path ([`Spec::model`], e.g.
//! `warp.u_max`), and [`xml_names`] gives the names a user may have written
//! for it.

use super::params::{SystemParams, YarnParams};

/// How a value is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A number.
    Float,
    /// A number of degrees (radians in the model).
    Degrees,
    /// An integer.
    Int,
    /// A boolean.
    Bool,
}

/// A range a value must lie in, checked when it is read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Whether the ends are excluded.
    pub open: bool,
    /// The rule, in words (for error messages).
    pub expected: &'static str,
}

impl Range {
    /// Whether `v` lies in the range.
    pub fn contains(&self, v: f64) -> bool {
        if self.open {
            v > self.min && v < self.max
        } else {
            v >= self.min && v <= self.max
        }
    }
}

/// A parameter of one yarn system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SystemKey {
    /// `width`.
    Width,
    /// `spacing`.
    Spacing,
    /// `u_max`.
    UMax,
    /// `psi`.
    Psi,
    /// `plies`.
    Plies,
    /// `helix_angle`.
    HelixAngle,
    /// `ply_radius`.
    PlyRadius,
    /// `ply_phase`.
    PlyPhase,
    /// `height_scale`.
    HeightScale,
    /// `sliding`.
    Sliding,
    /// `sliding_wavelength`.
    SlidingWavelength,
}

/// A parameter of the whole fabric.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlobalKey {
    /// `repeat_u`.
    RepeatU,
    /// `repeat_v`.
    RepeatV,
    /// `seed`.
    Seed,
    /// `flyaway_density`.
    FlyawayDensity,
    /// `flyaway_length`.
    FlyawayLength,
    /// `flyaway_width`.
    FlyawayWidth,
    /// `flyaway_theta_max`.
    FlyawayThetaMax,
    /// `orthogonalize_ply`.
    OrthogonalizePly,
}

/// One parameter of the set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec<K> {
    /// Which parameter.
    pub key: K,
    /// Its name in files (`u_max`; per system also `warp_u_max`, `weft_u_max`).
    pub name: &'static str,
    /// How it is written.
    pub kind: Kind,
    /// The range checked when it is read (others are the model's).
    pub range: Option<Range>,
    /// The model's name in [`YarnParams::validate`] errors (`u_max` of
    /// `warp.u_max`), if the model validates it.
    pub model: Option<&'static str>,
    /// What it means.
    pub meaning: &'static str,
}

const PLIES: Range = Range {
    min: 1.0,
    max: 8.0,
    open: false,
    expected: "an integer in 1..=8",
};
const HELIX: Range = Range {
    min: -90.0,
    max: 90.0,
    open: true,
    expected: "degrees in (-90, 90)",
};
const REPEATS: Range = Range {
    min: 1.0,
    max: 65536.0,
    open: false,
    expected: "an integer in 1..=65536",
};
const SEED: Range = Range {
    min: 0.0,
    max: u32::MAX as f64,
    open: false,
    expected: "an integer in 0..=4294967295",
};

const fn spec<K>(
    key: K,
    name: &'static str,
    kind: Kind,
    range: Option<Range>,
    model: Option<&'static str>,
    meaning: &'static str,
) -> Spec<K> {
    Spec {
        key,
        name,
        kind,
        range,
        model,
        meaning,
    }
}

/// The per-system parameters.
pub const SYSTEM: &[Spec<SystemKey>] = &[
    spec(
        SystemKey::Width,
        "width",
        Kind::Float,
        None,
        Some("width"),
        "yarn width, in the unit of spacing",
    ),
    spec(
        SystemKey::Spacing,
        "spacing",
        Kind::Float,
        None,
        Some("spacing"),
        "yarn pitch (centre to centre)",
    ),
    spec(
        SystemKey::UMax,
        "u_max",
        Kind::Degrees,
        None,
        Some("u_max"),
        "maximum inclination of the yarn spine, degrees",
    ),
    spec(
        SystemKey::Psi,
        "psi",
        Kind::Degrees,
        None,
        Some("psi"),
        "fibre twist angle, degrees (> 0 S, < 0 Z)",
    ),
    spec(
        SystemKey::Plies,
        "plies",
        Kind::Int,
        Some(PLIES),
        Some("plies"),
        "plies per yarn (1 = curved cylinder, 2..8 = curved helix)",
    ),
    spec(
        SystemKey::HelixAngle,
        "helix_angle",
        Kind::Degrees,
        Some(HELIX),
        Some("helix_speed"),
        "ply helix angle, degrees (sign = twist direction)",
    ),
    spec(
        SystemKey::PlyRadius,
        "ply_radius",
        Kind::Float,
        None,
        Some("ply_radius"),
        "ply radius in cells (default: touching plies)",
    ),
    spec(
        SystemKey::PlyPhase,
        "ply_phase",
        Kind::Degrees,
        None,
        Some("ply_phase"),
        "initial phase of ply 0, degrees",
    ),
    spec(
        SystemKey::HeightScale,
        "height_scale",
        Kind::Float,
        None,
        Some("height_scale"),
        "height-field scaling s_h",
    ),
    spec(
        SystemKey::Sliding,
        "sliding",
        Kind::Float,
        None,
        Some("sliding"),
        "yarn sliding strength in [0, 1)",
    ),
    spec(
        SystemKey::SlidingWavelength,
        "sliding_wavelength",
        Kind::Float,
        None,
        Some("sliding_wavelength"),
        "sliding noise wavelength, cells",
    ),
];

/// The parameters of the whole fabric.
pub const GLOBAL: &[Spec<GlobalKey>] = &[
    spec(
        GlobalKey::RepeatU,
        "repeat_u",
        Kind::Int,
        Some(REPEATS),
        Some("repeats_u"),
        "draft repeats across U in [0, 1]",
    ),
    spec(
        GlobalKey::RepeatV,
        "repeat_v",
        Kind::Int,
        Some(REPEATS),
        Some("repeats_v"),
        "draft repeats across V in [0, 1]",
    ),
    spec(
        GlobalKey::Seed,
        "seed",
        Kind::Int,
        Some(SEED),
        None,
        "seed of the sliding and flyaway noise",
    ),
    spec(
        GlobalKey::FlyawayDensity,
        "flyaway_density",
        Kind::Float,
        None,
        Some("flyaway.density"),
        "kept fraction of flyaway level lines, [0, 1]",
    ),
    spec(
        GlobalKey::FlyawayLength,
        "flyaway_length",
        Kind::Float,
        None,
        Some("flyaway.length"),
        "flyaway length scale, cells",
    ),
    spec(
        GlobalKey::FlyawayWidth,
        "flyaway_width",
        Kind::Float,
        None,
        Some("flyaway.fibre_width"),
        "flyaway fibre width, cells",
    ),
    spec(
        GlobalKey::FlyawayThetaMax,
        "flyaway_theta_max",
        Kind::Degrees,
        None,
        Some("flyaway.theta_max"),
        "maximum elevation of a flyaway fibre, degrees",
    ),
    spec(
        GlobalKey::OrthogonalizePly,
        "orthogonalize_ply",
        Kind::Bool,
        None,
        None,
        "project the helix tilt out of the ply normal",
    ),
];

/// A per-yarn list of the set: one value per warp end or weft pick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ListSpec {
    /// The system whose yarns it lists (0 warp, 1 weft: the index into
    /// [`YarnParams::yarn_u_max`]).
    pub system: usize,
    /// Its name in files.
    pub name: &'static str,
    /// The range of each entry, checked when it is read.
    pub range: Range,
    /// What it means.
    pub meaning: &'static str,
}

const LIST_U_MAX: Range = Range {
    min: 0.0,
    max: 90.0,
    open: false,
    expected: "degrees in [0, 90)",
};

/// The per-yarn lists (the take-up of a run of ends or picks).
pub const YARN_LISTS: &[ListSpec] = &[
    ListSpec {
        system: 0,
        name: "warp_u_max_list",
        range: LIST_U_MAX,
        meaning: "u_max of each warp end of the repeat in order, degrees, repeating",
    },
    ListSpec {
        system: 1,
        name: "weft_u_max_list",
        range: LIST_U_MAX,
        meaning: "u_max of each weft pick of the repeat in order, degrees, repeating",
    },
];

/// Why a list's text was refused: the 0-based entry (`None`: the list as a
/// whole) and what was expected.
#[derive(Clone, Debug, PartialEq)]
pub struct ListError {
    /// The offending entry, counted from 0; `None` for an empty list.
    pub entry: Option<usize>,
    /// The entry's text.
    pub text: String,
    /// What was expected.
    pub expected: String,
}

impl ListSpec {
    /// Parses a list as written (numbers separated by spaces or commas),
    /// each entry checked against [`Self::range`] (`[0, 90)` degrees: the
    /// upper end is excluded, as the model's `u_max < π/2`).
    pub fn parse(&self, text: &str) -> Result<Vec<f64>, ListError> {
        let mut out = Vec::new();
        for (i, t) in text
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|t| !t.is_empty())
            .enumerate()
        {
            let bad = |expected: &str| ListError {
                entry: Some(i),
                text: t.to_string(),
                expected: expected.to_string(),
            };
            let v: f64 = t.parse().map_err(|_| bad("a number"))?;
            if !(v.is_finite() && self.range.contains(v) && v < self.range.max) {
                return Err(bad(self.range.expected));
            }
            out.push(v);
        }
        if out.is_empty() {
            return Err(ListError {
                entry: None,
                text: text.to_string(),
                expected: "at least one number (separated by spaces or commas)".into(),
            });
        }
        Ok(out)
    }
}

/// Which systems a value was given for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Both (`x`).
    Both,
    /// The warp (`warp_x`).
    Warp,
    /// The weft (`weft_x`).
    Weft,
}

impl Target {
    /// The three, in the order of their precedence from low to high.
    pub const ALL: [Target; 3] = [Target::Both, Target::Warp, Target::Weft];

    /// The prefix of the written name (`""`, `"warp_"`, `"weft_"`).
    pub fn prefix(self) -> &'static str {
        match self {
            Target::Both => "",
            Target::Warp => "warp_",
            Target::Weft => "weft_",
        }
    }
}

/// The values a user gave (degrees as written), by parameter.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct YarnSettings {
    system: Vec<(SystemKey, Target, f64)>,
    global: Vec<(GlobalKey, f64)>,
    /// Per-yarn `u_max` lists in degrees (warp, weft), empty if not given.
    lists: [Vec<f64>; 2],
}

impl YarnSettings {
    /// Sets a per-system value (for both systems or one).
    pub fn set(&mut self, key: SystemKey, target: Target, value: f64) {
        self.system.retain(|&(k, t, _)| (k, t) != (key, target));
        self.system.push((key, target, value));
    }

    /// Sets a value of the whole fabric (a boolean is 0 or 1).
    pub fn set_global(&mut self, key: GlobalKey, value: f64) {
        self.global.retain(|&(k, _)| k != key);
        self.global.push((key, value));
    }

    /// Sets the list of [`YARN_LISTS`] entry `list` (degrees as written).
    pub fn set_list(&mut self, list: &ListSpec, values: Vec<f64>) {
        self.lists[list.system] = values;
    }

    /// The list given for [`YARN_LISTS`] entry `list`, empty if none.
    pub fn list(&self, list: &ListSpec) -> &[f64] {
        &self.lists[list.system]
    }

    /// Every list given, as `(written name, text)` (for writers of scene files).
    pub fn list_props(&self) -> Vec<(&'static str, String)> {
        YARN_LISTS
            .iter()
            .filter(|l| !self.lists[l.system].is_empty())
            .map(|l| {
                let text: Vec<String> =
                    self.lists[l.system].iter().map(|v| v.to_string()).collect();
                (l.name, text.join(" "))
            })
            .collect()
    }

    /// The value given for `key` and `target` exactly.
    pub fn get(&self, key: SystemKey, target: Target) -> Option<f64> {
        self.system
            .iter()
            .find(|&&(k, t, _)| (k, t) == (key, target))
            .map(|e| e.2)
    }

    /// The value given for `key` of the whole fabric.
    pub fn get_global(&self, key: GlobalKey) -> Option<f64> {
        self.global.iter().find(|e| e.0 == key).map(|e| e.1)
    }

    /// The value for one system (`Warp` or `Weft`): its own, else the one for both.
    pub fn resolved(&self, key: SystemKey, system: Target) -> Option<f64> {
        self.get(key, system).or(self.get(key, Target::Both))
    }

    /// Every value given, as `(written name, kind, value)`, in the order of
    /// [`SYSTEM`] then [`GLOBAL`] (for writers of scene files).
    pub fn props(&self) -> Vec<(String, Kind, f64)> {
        let mut out = Vec::new();
        for s in SYSTEM {
            for t in Target::ALL {
                if let Some(v) = self.get(s.key, t) {
                    out.push((format!("{}{}", t.prefix(), s.name), s.kind, v));
                }
            }
        }
        for s in GLOBAL {
            if let Some(v) = self.get_global(s.key) {
                out.push((s.name.to_string(), s.kind, v));
            }
        }
        out
    }

    /// The model parameters: the given values laid over `base`. Ranges are
    /// checked by the reader ([`Spec::range`]) and by the model.
    pub fn apply(&self, base: &YarnParams) -> YarnParams {
        let mut yp = base.clone();
        for (target, sys) in [(Target::Warp, &mut yp.warp), (Target::Weft, &mut yp.weft)] {
            *sys = self.apply_system(sys, target);
        }
        let g = |k| self.get_global(k);
        if let Some(v) = g(GlobalKey::RepeatU) {
            yp.repeats_u = v as u32;
        }
        if let Some(v) = g(GlobalKey::RepeatV) {
            yp.repeats_v = v as u32;
        }
        if let Some(v) = g(GlobalKey::Seed) {
            yp.seed = v as u32;
        }
        let f = &mut yp.flyaway;
        f.density = g(GlobalKey::FlyawayDensity).map_or(f.density, |v| v as f32);
        f.length = g(GlobalKey::FlyawayLength).map_or(f.length, |v| v as f32);
        f.fibre_width = g(GlobalKey::FlyawayWidth).map_or(f.fibre_width, |v| v as f32);
        f.theta_max = degrees(g(GlobalKey::FlyawayThetaMax), f.theta_max);
        if let Some(v) = g(GlobalKey::OrthogonalizePly) {
            yp.orthogonalize_ply = v != 0.0;
        }
        for (out, list) in yp.yarn_u_max.iter_mut().zip(&self.lists) {
            if !list.is_empty() {
                *out = list.iter().map(|&d| (d as f32).to_radians()).collect();
            }
        }
        yp
    }

    fn apply_system(&self, base: &SystemParams, target: Target) -> SystemParams {
        let v = |k| self.resolved(k, target);
        let float = |k, b: f32| v(k).map_or(b, |x| x as f32);
        let s = SystemParams {
            width: float(SystemKey::Width, base.width),
            spacing: float(SystemKey::Spacing, base.spacing),
            u_max: degrees(v(SystemKey::UMax), base.u_max),
            psi: degrees(v(SystemKey::Psi), base.psi),
            plies: v(SystemKey::Plies).map_or(base.plies, |x| x as u32),
            ply_radius: v(SystemKey::PlyRadius)
                .map(|x| x as f32)
                .or(base.ply_radius),
            ply_phase: degrees(v(SystemKey::PlyPhase), base.ply_phase),
            height_scale: float(SystemKey::HeightScale, base.height_scale),
            sliding: float(SystemKey::Sliding, base.sliding),
            sliding_wavelength: float(SystemKey::SlidingWavelength, base.sliding_wavelength),
            ..*base
        };
        // the helix angle is the kept quantity: the base's, recovered from
        // its speed on its own geometry, unless one is given
        let angle = v(SystemKey::HelixAngle)
            .map_or_else(|| base.helix_angle(), |d| (d as f32).to_radians());
        s.with_helix_angle(angle)
    }
}

/// A value given in degrees, in radians; else the base value (radians).
fn degrees(given: Option<f64>, base: f32) -> f32 {
    given.map_or(base, |d| (d as f32).to_radians())
}

/// The names a user may have written for the model parameter `path` of a
/// [`YarnParams::validate`] error (`warp.u_max` → `warp_u_max`, `u_max`),
/// most specific first; empty if the set does not name it.
pub fn xml_names(path: &str) -> Vec<String> {
    for s in SYSTEM {
        for (sys, target) in [("warp", Target::Warp), ("weft", Target::Weft)] {
            if s.model.is_some_and(|m| {
                path.strip_prefix(sys).and_then(|r| r.strip_prefix('.')) == Some(m)
            }) {
                return vec![format!("{}{}", target.prefix(), s.name), s.name.to_string()];
            }
        }
    }
    GLOBAL
        .iter()
        .filter(|s| s.model == Some(path))
        .map(|s| s.name.to_string())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Precedence: per-system over both over the base; degrees to radians;
    /// the helix angle kept when the geometry changes.
    #[test]
    fn apply_layers_values_over_the_base() {
        let base = YarnParams::symmetric(
            SystemParams {
                plies: 3,
                width: 0.9,
                ..SystemParams::default()
            }
            .with_helix_angle((-25f32).to_radians()),
        );
        let mut s = YarnSettings::default();
        s.set(SystemKey::UMax, Target::Both, 10.0);
        s.set(SystemKey::UMax, Target::Weft, 30.0);
        s.set(SystemKey::Width, Target::Warp, 0.6);
        s.set_global(GlobalKey::RepeatU, 4.0);
        let yp = s.apply(&base);
        assert_eq!(yp.warp.u_max, 10f32.to_radians());
        assert_eq!(yp.weft.u_max, 30f32.to_radians());
        assert_eq!((yp.warp.width, yp.weft.width), (0.6, 0.9));
        assert_eq!((yp.repeats_u, yp.repeats_v), (4, base.repeats_v));
        // θ_p = atan(α_p·r) is −25° on both systems, whatever their width
        for sys in [yp.warp, yp.weft] {
            assert!((sys.helix_angle().to_degrees() + 25.0).abs() < 1e-3);
        }
        assert_ne!(yp.warp.helix_speed, yp.weft.helix_speed);
        assert_eq!(
            s.props().iter().map(|p| p.0.as_str()).collect::<Vec<_>>(),
            ["warp_width", "u_max", "weft_u_max", "repeat_u"]
        );
    }

    /// Lists: spaces or commas, each entry in [0, 90) degrees, laid over
    /// the base in radians, written back as they were given.
    #[test]
    fn lists_parse_apply_and_write() {
        let warp = &YARN_LISTS[0];
        assert_eq!(
            warp.parse("22, 22 40,40").unwrap(),
            [22.0, 22.0, 40.0, 40.0]
        );
        let e = warp.parse("22 4o").unwrap_err();
        assert_eq!(
            (e.entry, e.text.as_str(), e.expected.as_str()),
            (Some(1), "4o", "a number")
        );
        for bad in ["90", "-1", "NaN", "inf"] {
            assert_eq!(warp.parse(bad).unwrap_err().entry, Some(0), "{bad}");
        }
        assert_eq!(warp.parse(" ,, ").unwrap_err().entry, None);
        let mut s = YarnSettings::default();
        s.set_list(warp, vec![22.0, 40.0]);
        let yp = s.apply(&YarnParams::new());
        assert_eq!(yp.yarn_u_max[0], [22f32.to_radians(), 40f32.to_radians()]);
        assert!(yp.yarn_u_max[1].is_empty());
        assert_eq!(s.list_props(), [("warp_u_max_list", "22 40".to_string())]);
    }

    #[test]
    fn names_of_model_errors() {
        assert_eq!(xml_names("warp.u_max"), ["warp_u_max", "u_max"]);
        assert_eq!(
            xml_names("weft.helix_speed"),
            ["weft_helix_angle", "helix_angle"]
        );
        assert_eq!(xml_names("flyaway.fibre_width"), ["flyaway_width"]);
        assert!(xml_names("warp.nothing").is_empty());
        let r = PLIES;
        assert!(r.contains(1.0) && r.contains(8.0) && !r.contains(9.0));
        assert!(!HELIX.contains(90.0) && HELIX.contains(-89.9));
    }
}
