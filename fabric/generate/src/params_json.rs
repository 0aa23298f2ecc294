//! `params.json`: every generated parameter with the reason it was chosen.
//!
//! Layout (one object; every leaf parameter is `{"value": .., "reason": ".."}`):
//! ```json
//! {"prompt": "...", "seed": 0,
//!  "weave": {"family": .., "draft": .., "source": .., "repeat": [e, p], "shafts": .., "treadles": ..,
//!            "longest_warp_float": .., "longest_weft_float": .., "balance": .., "nearest_real_draft": ..},
//!  "yarn": {"fibre": .., "tex": .., "diameter_mm": .., "spacing_mm": .., "plies": .., "helix_angle_deg": ..,
//!           "psi_deg": .., "width": .., "sliding": .., "flyaway_density": .., "wear": ..},
//!  "optics": {"alpha": .., "thickness": ..},
//!  "color": {"mode": .., "colors": [..], "pattern": .., "heather": ..},
//!  "reasons": [..], "not_understood": [{"text": .., "span": [a, b]}], "notes": [..]}
//! ```
//! Colours are written as sRGB hex (what a person reads) with the linear
//! values beside them.

use crate::priors::Choice;
use crate::{ColorMode, Generated};
use fabric::color::linear_to_srgb8_3;
use serde_json::{json, Value};

fn hex(c: [f32; 3]) -> String {
    let s = linear_to_srgb8_3(c);
    format!("#{:02X}{:02X}{:02X}", s[0], s[1], s[2])
}

fn entry<T: Into<Value> + Clone>(c: &Choice<T>) -> Value {
    json!({"value": c.value.clone().into(), "reason": c.reason})
}

fn round(x: f32) -> f64 {
    ((x as f64) * 1e4).round() / 1e4
}

fn fentry(c: &Choice<f32>) -> Value {
    json!({"value": round(c.value), "reason": c.reason})
}

/// The `params.json` value of `g`.
pub fn params_json(g: &Generated) -> Value {
    let r = &g.rules;
    let y = &g.yarn;
    let mode = match &g.color_mode {
        ColorMode::Texture => {
            json!({"value": "texture", "reason": "both systems take albedo.png (print or macro-scale pattern)"})
        }
        ColorMode::Systems { warp, weft } => json!({
            "value": "warp and weft", "warp": hex(*warp), "weft": hex(*weft),
            "reason": "yarn-dyed in two colours: the scene colours warp and weft separately; albedo.png holds their face mix for reference"}),
        ColorMode::Threads => {
            json!({"value": "threads", "reason": "colour-and-weave effect: per-thread colours in draft.wif (albedo = \"yarn\"); albedo.png holds the face mix"})
        }
    };
    json!({
        "prompt": g.prompt,
        "seed": g.seed,
        "weave": {
            "family": {"value": g.family.name(), "reason": g.reasons.first().cloned().unwrap_or_default()},
            "draft": {"value": g.draft.to_text(), "reason": format!("from {}; rows drawn last pick at the top, # = warp up", g.draft_source)},
            "source": g.draft_source,
            "repeat": [g.draft.width, g.draft.height],
            "minimal_repeat": [r.minimal_repeat.0, r.minimal_repeat.1],
            "shafts": r.shafts_needed,
            "treadles": r.treadles_needed,
            "longest_warp_float": r.longest_warp_float.length,
            "longest_weft_float": r.longest_weft_float.length,
            "warp_fraction": (r.warp_fraction * 1e4).round() / 1e4,
            "balance": format!("{:?}", r.balance),
            "rules_ok": r.is_ok(),
            "nearest_real_draft": g.nearest_real.as_ref().map(|(n, s)| json!({"name": n, "similarity": (s * 1e4).round() / 1e4})),
        },
        "yarn": {
            "fibre": {"value": y.fibre.value.name(), "reason": y.fibre.reason},
            "tex": fentry(&y.tex),
            "diameter_mm": fentry(&y.diameter_mm),
            "spacing_mm": fentry(&y.spacing_mm),
            "plies": entry(&y.plies),
            "helix_angle_deg": fentry(&y.helix_angle),
            "psi_deg": fentry(&y.psi),
            "width": fentry(&y.width),
            "sliding": fentry(&y.sliding),
            "flyaway_density": fentry(&y.flyaway_density),
            "wear": fentry(&y.wear),
        },
        "optics": {
            "alpha": fentry(&y.alpha),
            "thickness": fentry(&y.thickness),
        },
        "color": {
            "mode": mode,
            "colors": g.colors.iter().map(|(n, c)| json!({"name": n, "srgb": hex(*c), "linear": [round(c[0]), round(c[1]), round(c[2])]})).collect::<Vec<_>>(),
            "pattern": {"value": g.pattern.name(), "reason": if g.pattern.name() == "solid" { "no pattern named" } else { "pattern word in the prompt" }},
            "heather": {"value": round(g.heather), "reason": if g.heather > 0.0 { "heathered yarn (named, or typical of the fabric)" } else { "plain dyed" }},
            "albedo_size": g.albedo.size,
        },
        "reasons": g.reasons,
        "not_understood": g.not_understood.iter().map(|u| json!({"text": u.text, "span": [u.span.start, u.span.end]})).collect::<Vec<_>>(),
        "notes": g.notes,
    })
}
