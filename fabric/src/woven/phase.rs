//! Ply phase along each yarn (`docs/woven-model.md` section 4.2 item 3, with
//! our continuity and closure rules \[I\]).
//!
//! Inside a segment of length L the phase advances at
//! `ν = α_p R u_max/(L/2)` per cell (FabricGen eq. 5 with the linear
//! `u = u_max·a/(L/2)`); a straight segment (invalid arc) advances at `α_p`.
//! Walking a yarn through all its face and back segments of one repeat and
//! summing `ν·L` gives the phase at each segment centre, so the plies continue
//! through every float and under-pass even where float lengths differ (the
//! spec's `φ_seg = ν g_c` is continuous only for equal L). The turn per repeat
//! Φ is then rescaled to `2π m/R` (R repeats along the yarn, m the nearest
//! non-zero integer) so the UV tile closes seamlessly.

use super::cylinder;
use super::{CellLayer, System, YarnParams};
use crate::Draft;
use std::f32::consts::TAU;

/// Accumulates the ply phase along every yarn through its face and back
/// segments (module docs, "Ply phase").
pub(super) fn accumulate(
    draft: &Draft,
    params: &YarnParams,
    face: &mut [CellLayer],
    back: &mut [CellLayer],
) {
    let (w, h) = (draft.width, draft.height);
    for system in [System::Warp, System::Weft] {
        let (sp, yarns, n, reps) = match system {
            System::Warp => (&params.warp, w, h, params.repeats_v),
            System::Weft => (&params.weft, h, w, params.repeats_u),
        };
        for yarn in 0..yarns {
            // the yarn's own spine inclination (per-yarn take-up)
            let u_max = params.u_max_of(system, yarn as u32);
            let nu_of = |len: u32| {
                let l = len as f32;
                match cylinder::spine_radius(l, u_max, sp.relative_width()) {
                    Some(r) => sp.helix_speed * r * u_max / (0.5 * l),
                    None => sp.helix_speed,
                }
            };
            // cell index and side of along-position q of this yarn
            let at = |q: usize| {
                let q = q % n;
                let (e, p) = match system {
                    System::Warp => (yarn, q),
                    System::Weft => (q, yarn),
                };
                let warp_up = draft.cells[p * w + e];
                let on_face = warp_up == (system == System::Warp);
                (p * w + e, on_face)
            };
            // the first cell of a segment: the previous position is on the other side
            let Some(q0) = (0..n).find(|&q| at(q + n - 1).1 != at(q).1) else {
                // an endless (straight) yarn: φ = ν·q with ν = α_p, closed over the tile
                let turn = closure(sp.helix_speed * n as f32, reps);
                let nu = turn / n as f32;
                for q in 0..n {
                    let (idx, on_face) = at(q);
                    let cl = if on_face {
                        &mut face[idx]
                    } else {
                        &mut back[idx]
                    };
                    (cl.phase, cl.nu, cl.turn) = (nu * 0.5 * n as f32, nu, turn);
                }
                continue;
            };
            // L from the first cell of a segment, where a0 = −L/2
            let len_at = |q: usize, face: &[CellLayer], back: &[CellLayer]| -> u32 {
                let (i, on_face) = at(q);
                let a0 = if on_face { face[i].a0 } else { back[i].a0 };
                (-2.0 * a0).round() as u32
            };
            let mut q = q0;
            let mut acc = 0.0f32;
            let mut segs: Vec<(usize, f32, f32, f32)> = Vec::new(); // q start, len, nu, centre phase
            while q < q0 + n {
                let len = len_at(q, face, back).max(1);
                let nu = nu_of(len);
                let tau = nu * len as f32;
                segs.push((q, len as f32, nu, acc + 0.5 * tau));
                acc += tau;
                q += len as usize;
            }
            let turn = closure(acc, reps);
            let scale = if acc != 0.0 { turn / acc } else { 1.0 };
            for &(start, len, nu, centre) in &segs {
                for i in 0..len as usize {
                    let qq = start + i;
                    let shift = (qq / n) as f32;
                    let (idx, on_face) = at(qq);
                    let cl = if on_face {
                        &mut face[idx]
                    } else {
                        &mut back[idx]
                    };
                    cl.phase = (centre * scale - shift * turn).rem_euclid(TAU);
                    cl.nu = nu * scale;
                    cl.turn = turn;
                }
            }
        }
    }
}

/// The turn per repeat closest to `acc` with `reps·turn = 2π m`, m ≠ 0 unless `acc = 0`.
fn closure(acc: f32, reps: u32) -> f32 {
    if acc == 0.0 {
        return 0.0;
    }
    let m = (reps as f32 * acc / TAU).round();
    let m = if m == 0.0 { acc.signum() } else { m };
    TAU * m / reps as f32
}
