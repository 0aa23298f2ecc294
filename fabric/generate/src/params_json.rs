//! `params.json`: every generated parameter with the reason it was chosen.
//!
//! Layout (one object; every leaf parameter is `{"value": .., "reason": ".."}`;
//! keys are written in alphabetical order at every level):
//! ```json
//! {"prompt": "...", "seed": 0,
//!  "weave": {"family": .., "draft": .., "source": .., "repeat": [e, p], "minimal_repeat": [e, p],
//!            "shafts": .., "treadles": .., "longest_warp_float": .., "longest_weft_float": ..,
//!            "warp_fraction": .., "balance": .., "rules_ok": .., "nearest_real_draft": {"name", "similarity"} | null},
//!  "yarn": {"fibre": .., "tex": .., "diameter_mm": .., "spacing_mm": .., "plies": .., "helix_angle_deg": ..,
//!           "psi_deg": .., "width": .., "sliding": .., "flyaway_density": .., "wear": ..,
//!           "u_max_deg": .. (only for a satin's straight floats),
//!           "warp_u_max_deg": [one per end] (only where ends differ in take-up: seersucker)},
//!  "optics": {"alpha": .., "thickness": ..},
//!  "color": {"mode": .., "colors": [{"name", "srgb", "linear"}], "pattern": .., "heather": .., "albedo_size": ..},
//!  "reasons": [..], "not_understood": [{"text": .., "span": [a, b]}], "notes": [..]}
//! ```
//! Colours are written as sRGB hex (what a person reads) with the linear
//! values beside them; real numbers are rounded to 4 decimals.
//!
//! The layout is the serde types below; [`params_json`] turns them into a
//! [`serde_json::Value`], whose objects keep their keys sorted.

use crate::priors::Choice;
use crate::{ColorMode, Generated};
use fabric::color::linear_to_srgb8_3;
use serde::Serialize;
use serde_json::Value;

/// `{"value": .., "reason": ..}`.
#[derive(Serialize)]
struct Entry<'a, T> {
    value: T,
    reason: &'a str,
}

impl<'a, T> Entry<'a, T> {
    fn new(value: T, reason: &'a str) -> Self {
        Self { value, reason }
    }
}

/// A real-valued choice, rounded.
fn real(c: &Choice<f32>) -> Entry<'_, f64> {
    Entry::new(round(c.value), &c.reason)
}

fn round(x: f32) -> f64 {
    round64(x as f64)
}

fn round64(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

fn hex(c: [f32; 3]) -> String {
    let s = linear_to_srgb8_3(c);
    format!("#{:02X}{:02X}{:02X}", s[0], s[1], s[2])
}

#[derive(Serialize)]
struct Params<'a> {
    prompt: &'a str,
    seed: u64,
    weave: Weave<'a>,
    yarn: Yarn<'a>,
    optics: Optics<'a>,
    color: Color<'a>,
    reasons: &'a [String],
    not_understood: Vec<Unparsed<'a>>,
    notes: &'a [String],
}

#[derive(Serialize)]
struct Weave<'a> {
    family: Entry<'a, &'static str>,
    draft: Entry<'a, String>,
    source: String,
    repeat: [usize; 2],
    minimal_repeat: [usize; 2],
    shafts: usize,
    treadles: usize,
    longest_warp_float: usize,
    longest_weft_float: usize,
    warp_fraction: f64,
    balance: String,
    rules_ok: bool,
    nearest_real_draft: Option<Nearest<'a>>,
}

#[derive(Serialize)]
struct Nearest<'a> {
    name: &'a str,
    similarity: f64,
}

#[derive(Serialize)]
struct Yarn<'a> {
    fibre: Entry<'a, &'static str>,
    tex: Entry<'a, f64>,
    diameter_mm: Entry<'a, f64>,
    spacing_mm: Entry<'a, f64>,
    plies: Entry<'a, u32>,
    helix_angle_deg: Entry<'a, f64>,
    psi_deg: Entry<'a, f64>,
    width: Entry<'a, f64>,
    sliding: Entry<'a, f64>,
    flyaway_density: Entry<'a, f64>,
    wear: Entry<'a, f64>,
    /// u_max (degrees) of both systems, only where it is not the model's default.
    #[serde(skip_serializing_if = "Option::is_none")]
    u_max_deg: Option<Entry<'a, f64>>,
    /// Per-end u_max (degrees), only where ends differ in take-up.
    #[serde(skip_serializing_if = "Option::is_none")]
    warp_u_max_deg: Option<Entry<'a, Vec<f64>>>,
}

#[derive(Serialize)]
struct Optics<'a> {
    alpha: Entry<'a, f64>,
    thickness: Entry<'a, f64>,
}

#[derive(Serialize)]
struct Color<'a> {
    mode: Mode,
    colors: Vec<NamedColor<'a>>,
    pattern: Entry<'a, &'static str>,
    heather: Entry<'a, f64>,
    albedo_size: usize,
}

/// The colour mode; `warp` and `weft` only for two yarn colours.
#[derive(Serialize)]
struct Mode {
    value: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    warp: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    weft: Option<String>,
    reason: &'static str,
}

#[derive(Serialize)]
struct NamedColor<'a> {
    name: &'a str,
    srgb: String,
    linear: [f64; 3],
}

#[derive(Serialize)]
struct Unparsed<'a> {
    text: &'a str,
    span: [usize; 2],
}

fn mode(m: &ColorMode) -> Mode {
    let (value, systems, reason) = match m {
        ColorMode::Texture => (
            "texture",
            None,
            "both systems take albedo.png (print or macro-scale pattern)",
        ),
        ColorMode::Systems { warp, weft } => (
            "warp and weft",
            Some((hex(*warp), hex(*weft))),
            "yarn-dyed in two colours: the scene colours warp and weft separately; albedo.png holds their face mix for reference",
        ),
        ColorMode::Threads => (
            "threads",
            None,
            "colour-and-weave effect: per-thread colours in draft.wif (albedo = \"yarn\"); albedo.png holds the face mix",
        ),
    };
    let (warp, weft) = systems.unzip();
    Mode {
        value,
        warp,
        weft,
        reason,
    }
}

/// The `params.json` value of `g`.
pub fn params_json(g: &Generated) -> Value {
    let r = &g.rules;
    let y = &g.yarn;
    let params = Params {
        prompt: &g.prompt,
        seed: g.seed,
        weave: Weave {
            family: Entry::new(
                g.family.name(),
                g.reasons.first().map_or("", String::as_str),
            ),
            draft: Entry {
                value: g.draft.to_text(),
                reason: &format!(
                    "from {}; rows drawn last pick at the top, # = warp up",
                    g.draft_source
                ),
            },
            source: g.draft_source.to_string(),
            repeat: [g.draft.width, g.draft.height],
            minimal_repeat: [r.minimal_repeat.0, r.minimal_repeat.1],
            shafts: r.shafts_needed,
            treadles: r.treadles_needed,
            longest_warp_float: r.longest_warp_float.length,
            longest_weft_float: r.longest_weft_float.length,
            warp_fraction: round64(r.warp_fraction),
            balance: format!("{:?}", r.balance),
            rules_ok: r.is_ok(),
            nearest_real_draft: g.nearest_real.as_ref().map(|(n, s)| Nearest {
                name: n,
                similarity: round64(*s),
            }),
        },
        yarn: Yarn {
            fibre: Entry::new(y.fibre.value.name(), &y.fibre.reason),
            tex: real(&y.tex),
            diameter_mm: real(&y.diameter_mm),
            spacing_mm: real(&y.spacing_mm),
            plies: Entry::new(y.plies.value, &y.plies.reason),
            helix_angle_deg: real(&y.helix_angle),
            psi_deg: real(&y.psi),
            width: real(&y.width),
            sliding: real(&y.sliding),
            flyaway_density: real(&y.flyaway_density),
            wear: real(&y.wear),
            u_max_deg: y.u_max.as_ref().map(real),
            warp_u_max_deg: y
                .warp_u_max
                .as_ref()
                .map(|c| Entry::new(c.value.iter().map(|&u| round(u)).collect(), &c.reason)),
        },
        optics: Optics {
            alpha: real(&y.alpha),
            thickness: real(&y.thickness),
        },
        color: Color {
            mode: mode(&g.color_mode),
            colors: g
                .colors
                .iter()
                .map(|(n, c)| NamedColor {
                    name: n,
                    srgb: hex(*c),
                    linear: [round(c[0]), round(c[1]), round(c[2])],
                })
                .collect(),
            pattern: Entry::new(
                g.pattern.name(),
                if g.pattern.name() == "solid" {
                    "no pattern named"
                } else {
                    "pattern word in the prompt"
                },
            ),
            heather: Entry::new(
                round(g.heather),
                if g.heather > 0.0 {
                    "heathered yarn (named, or typical of the fabric)"
                } else {
                    "plain dyed"
                },
            ),
            albedo_size: g.albedo.size,
        },
        reasons: &g.reasons,
        not_understood: g
            .not_understood
            .iter()
            .map(|u| Unparsed {
                text: &u.text,
                span: [u.span.start, u.span.end],
            })
            .collect(),
        notes: &g.notes,
    };
    serde_json::to_value(&params)
        .expect("params.json holds only strings, numbers, arrays and objects with string keys")
}
