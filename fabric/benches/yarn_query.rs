//! Nanoseconds per woven-model query, per model variant, on one core.
//!
//! Run with `cargo bench -p fabric --bench yarn_query`. Each variant answers
//! the same 2¹⁶ pseudo-random UVs on a 2/2 twill tiled 100×100 times, several
//! passes (40). Reported: the mean on-CPU time per query from the thread's
//! `schedstat` (so time lost to other processes on a shared machine is not
//! counted) and, beside it, the best pass's wall time. `query` evaluates the face layer,
//! the back layer and (where enabled) the flyaway layer; `query_front` only
//! the face. Targets (issue 5): cylinder < 60 ns, 3-ply helix + sliding < 150 ns.

use fabric::woven::{SystemParams, WovenModel, YarnParams};
use fabric::Draft;
use glam::Vec2;
use std::hint::black_box;
use std::time::Instant;

fn twill() -> Draft {
    let rows = [
        [true, true, false, false],
        [false, true, true, false],
        [false, false, true, true],
        [true, false, false, true],
    ];
    Draft::from_rows(&rows.iter().map(|r| r.to_vec()).collect::<Vec<_>>()).expect("static draft")
}

fn uvs(n: usize) -> Vec<Vec2> {
    let mut s = 0x9e37_79b9_u32;
    (0..n)
        .map(|_| {
            let mut next = || {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s >> 8) as f32 / 16_777_216.0
            };
            Vec2::new(next(), next())
        })
        .collect()
}

/// Nanoseconds this thread has run on a CPU (Linux `schedstat`), so time lost
/// to other processes on a loaded machine is not counted; `None` elsewhere.
fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// Passes of `f` over `pts`: (best wall ns, mean on-CPU ns) per query.
fn best_of(pts: &[Vec2], mut f: impl FnMut(Vec2) -> f32) -> (f64, Option<f64>) {
    let passes: usize = std::env::var("YARN_BENCH_PASSES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(40);
    let mut wall = f64::INFINITY;
    let c0 = cpu_ns();
    for _ in 0..passes {
        let t = Instant::now();
        let mut acc = 0.0f32;
        for &uv in pts {
            acc += f(black_box(uv));
        }
        black_box(acc);
        wall = wall.min(t.elapsed().as_secs_f64() * 1e9 / pts.len() as f64);
    }
    let cpu = match (c0, cpu_ns()) {
        (Some(a), Some(b)) => Some((b - a) as f64 / (passes * pts.len()) as f64),
        _ => None,
    };
    (wall, cpu)
}

fn time(name: &str, model: &WovenModel, pts: &[Vec2]) {
    let full = best_of(pts, |uv| {
        let s = model.query(uv);
        // use every layer, so none is optimised away
        s.front.map_or(0.0, |l| l.normal.z)
            + s.back.map_or(0.0, |l| l.height)
            + s.flyaway.map_or(0.0, |f| f.mask)
    });
    let front = best_of(pts, |uv| model.query_front(uv).map_or(0.0, |l| l.tangent.x));
    let show = |(w, c): (f64, Option<f64>)| match c {
        Some(c) => format!("{c:6.1} ns (wall {w:6.1})"),
        None => format!("{w:6.1} ns (wall)"),
    };
    println!(
        "{name:<32} query {}   query_front {}",
        show(full),
        show(front)
    );
}

/// A building block timed on its own.
type Component = Box<dyn Fn(Vec2) -> f32>;

/// Per-call cost of the building blocks, for finding where the time goes.
fn components(pts: &[Vec2]) {
    use fabric::woven::{fastmath, noise, sliding};
    let noise = sliding::SlidingNoise::new(400, 400, 8.0, 1);
    use fabric::woven::{cylinder, helix::Helix, twist::Twist};
    let hx = Helix::new(3, 0.2, 0.23, 2.0, false);
    let tw = Twist::new(-0.5);
    let rows: [(&str, Component); 7] = [
        (
            "cylinder::eval",
            Box::new(move |uv: Vec2| {
                cylinder::eval(uv.x - 0.5, uv.y * 3.0 - 1.5, 1.0, 0.45, tw).height
            }),
        ),
        (
            "Helix::eval (3 plies)",
            Box::new(move |uv: Vec2| {
                hx.eval(uv.x - 0.5, uv.y * 0.9 - 0.45, uv.x * 7.0, 1.0, tw)
                    .map_or(0.0, |p| p.0.height)
            }),
        ),
        (
            "perlin1 (sliding noise)",
            Box::new(move |uv: Vec2| noise.eval((uv.x * 399.0) as u32, f64::from(uv.y) * 400.0)),
        ),
        (
            "sliding::inverse",
            Box::new(|uv: Vec2| sliding::inverse(uv.x, 0.5, uv.y * 2.0 - 1.0)),
        ),
        (
            "sin_cos_small",
            Box::new(|uv: Vec2| {
                let (s, c) = fastmath::sin_cos_small(uv.x * 3.0 - 1.5);
                s + c
            }),
        ),
        (
            "exp2 + log2",
            Box::new(|uv: Vec2| fastmath::exp2(uv.y * 4.0 * fastmath::log2(uv.x + 1e-3))),
        ),
        (
            "perlin2 (flyaway noise)",
            Box::new(|uv: Vec2| {
                noise::perlin2(
                    f64::from(uv.x) * 100.0,
                    f64::from(uv.y) * 100.0,
                    (100, 100),
                    7,
                )
                .0
            }),
        ),
    ];
    for (name, f) in rows {
        let (w, c) = best_of(pts, &f);
        println!(
            "  component {name:<26} {:6.1} ns (wall {w:6.1})",
            c.unwrap_or(w)
        );
    }
}

fn main() {
    let pts = uvs(1 << 16);
    let draft = twill();
    let base = YarnParams {
        repeats_u: 100,
        repeats_v: 100,
        ..YarnParams::new()
    };
    let cyl = SystemParams {
        psi: (-30f32).to_radians(),
        width: 0.9,
        ..SystemParams::default()
    };
    let helix = SystemParams { plies: 3, ..cyl }.with_helix_angle(25f32.to_radians());
    let sliding = SystemParams {
        sliding: 0.5,
        ..helix
    };
    let mut fly = YarnParams {
        warp: sliding,
        weft: sliding,
        ..base.clone()
    };
    fly.flyaway.density = 0.3;
    let variants = [
        (
            "cylinder",
            YarnParams {
                warp: cyl,
                weft: cyl,
                ..base.clone()
            },
        ),
        (
            "cylinder + sliding",
            YarnParams {
                warp: SystemParams {
                    sliding: 0.5,
                    ..cyl
                },
                weft: SystemParams {
                    sliding: 0.5,
                    ..cyl
                },
                ..base.clone()
            },
        ),
        (
            "helix 3-ply",
            YarnParams {
                warp: helix,
                weft: helix,
                ..base.clone()
            },
        ),
        (
            "helix 3-ply + sliding",
            YarnParams {
                warp: sliding,
                weft: sliding,
                ..base.clone()
            },
        ),
        ("helix 3-ply + sliding + flyaway", fly),
    ];
    // an optional argument keeps only the variants whose name contains it
    // (`NAME$`: exactly that variant)
    let filter = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_default();
    if filter.is_empty() {
        components(&pts);
    }
    println!(
        "yarn_query: {} queries x 40 passes, one thread; on-CPU mean (wall best)",
        pts.len()
    );
    for (name, p) in variants {
        let keep = match filter.strip_suffix('$') {
            Some(exact) => name == exact,
            None => name.contains(filter.as_str()),
        };
        if !keep {
            continue;
        }
        match WovenModel::new(&draft, &p) {
            Ok(m) => time(name, &m, &pts),
            Err(e) => println!("{name}: {e}"),
        }
    }
}
