//! Long floats lie straight: the spine inclination `u_max` of a satin's
//! yarns, from the length of its floats.
//!
//! The woven model bends every float along an arc whose inclination grows
//! linearly from 0 at its centre to `u_max` at its ends, whatever the
//! float's length (`docs/woven-model.md` sections 2.4 and 3), so a float of
//! 7 at the default `u_max` = 22° is as curved, in angle, as a plain
//! weave's float of 1 and spreads its highlight as widely. A real float
//! bends where it passes under the crossing yarn, over about one cell, and
//! lies straight between (`docs/fabric-knowledge.md` section 6: "satin
//! floats show one bright direction"). Keeping the float's mean
//! inclination `|u|` (averaged along it) that of a one-cell bend spread over
//! the float, `u_max(L)/2 = (u_1/2)/L`, gives
//!
//! `u_max(L) = u_1 / L`,
//!
//! `u_1` the model's default (22°) and `L` the draft's longest float: 3.1°
//! for an 8-end satin (floats of 7), 5.5° for a 5-end sateen (4). Applied
//! to the satin-like families (satin, sateen, damask), whose face is all
//! long floats; other weaves mix floats of 1 with longer ones on the same
//! yarn and keep the default.
//!
//! ```
//! use fabric_generate::{generate, Options};
//! let g = generate("ivory silk satin", &Options { albedo_size: 16, ..Options::default() });
//! let u = g.yarn.u_max.expect("a satin's floats are straightened").value;
//! assert!((u - 22.0 / 7.0).abs() < 0.01);
//! ```

use crate::family::Family;
use crate::priors::{Choice, YarnPriors};
use fabric::Draft;

/// Sets `y.u_max` for a satin-like `family` from the longest float of
/// `draft` (module docs); leaves it for the other families.
pub fn apply(y: &mut YarnPriors, family: Family, draft: &Draft) {
    if !family.satin_like() {
        y.u_max = None;
        return;
    }
    let r = fabric::rules::check(draft);
    let l = r.longest_warp_float.length.max(r.longest_weft_float.length);
    if l < 2 {
        y.u_max = None;
        return;
    }
    let u1 = fabric::woven::SystemParams::default().u_max.to_degrees();
    let u = u1 / l as f32;
    y.u_max = Some(Choice {
        value: (u * 1e4).round() / 1e4,
        reason: format!(
            "satin floats of {l} lie straight between their bends: spine inclination u_max = {u1:.0}°/{l} = {u:.2}° (the one-cell bend's mean inclination spread over the float)"
        ),
    });
}
