//! Shading cost of the SpongeCake BSDF: ns per construction, `eval`, `pdf`
//! and `sample`, for one fibre layer, two layers and flyaway + two layers,
//! with the default lobe, the tabulated model, ASGGX, single scattering
//! only, and the random walk (quality mode).
//!
//! Run with `cargo bench --bench spongecake`. Each figure is the
//! fastest of five rounds (the build machine is shared).

use glam::{Vec2, Vec3};
use renderer::bsdf::spongecake::{Layer, MultipleScattering, Options, SpongeCake};
use renderer::bsdf::Bsdf;
use renderer::math::{warp, Pcg32, Rgb};
use std::hint::black_box;
use std::time::Instant;

fn layers(n: usize) -> Vec<Layer> {
    let fly = Layer::fiber(Vec3::new(0.4, 0.8, 0.45), 0.6, 0.3, Rgb::splat(0.9)).expect("valid");
    let front = Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::new(0.9, 0.6, 0.3)).expect("valid");
    let back = Layer::fiber(Vec3::Y, 0.3, 2.0, Rgb::splat(0.7)).expect("valid");
    match n {
        1 => vec![front],
        2 => vec![front, back],
        _ => vec![fly, front, back],
    }
}

/// Runs `f` `n` times, five rounds, and returns the fastest round's ns per
/// call (the machine is shared: the minimum is the least disturbed).
fn time(n: usize, mut f: impl FnMut(usize)) -> f64 {
    for i in 0..n / 10 {
        f(i);
    }
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for i in 0..n {
            f(i);
        }
        best = best.min(t.elapsed().as_nanos() as f64 / n as f64);
    }
    best
}

fn main() {
    const N: usize = 1 << 16;
    let mut rng = Pcg32::new(1, 1);
    let dirs: Vec<Vec3> = (0..N)
        .map(|_| warp::square_to_uniform_sphere(Vec2::new(rng.next_f32(), rng.next_f32())))
        .collect();
    let us: Vec<(f32, Vec2)> = (0..N)
        .map(|_| (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32())))
        .collect();
    let wo = Vec3::new(0.3, 0.1, 0.9).normalize();
    println!(
        "size_of::<SpongeCake>() = {} bytes, size_of::<Layer>() = {} bytes",
        std::mem::size_of::<SpongeCake>(),
        std::mem::size_of::<Layer>()
    );
    let axes: Vec<Vec3> = dirs
        .iter()
        .map(|d| Vec3::new(d.x, d.y, 0.2 * d.z))
        .collect();
    let t_layer = time(N * 4, |i| {
        black_box(Layer::fiber(black_box(axes[i % N]), 0.3, 1.0, Rgb::splat(0.8)).ok());
    });
    println!("Layer::fiber: {t_layer:.1} ns");
    println!(
        "{:<22} {:<16} {:>10} {:>10} {:>10} {:>10}",
        "stack", "multiple", "new ns", "eval ns", "pdf ns", "sample ns"
    );
    for (name, n) in [
        ("1 fibre layer", 1),
        ("2 layers", 2),
        ("flyaway + 2 layers", 3),
    ] {
        let ls = layers(n);
        for (mname, ms) in [
            ("lobe (default)", MultipleScattering::Lobe),
            ("table", MultipleScattering::Table),
            ("asggx", MultipleScattering::Asggx),
            ("none", MultipleScattering::None),
            ("walk x1", MultipleScattering::RandomWalk { walks: 1 }),
            ("walk x4", MultipleScattering::RandomWalk { walks: 4 }),
        ] {
            let opts = Options {
                multiple: ms,
                unscattered_transmission: true,
            };
            let iters = if matches!(ms, MultipleScattering::RandomWalk { .. }) {
                N / 4
            } else {
                N * 4
            };
            let t_new = time(iters, |_| {
                black_box(SpongeCake::new(black_box(&ls[..]), opts).ok());
            });
            let b = SpongeCake::new(&ls, opts).expect("valid");
            let t_eval = time(iters, |i| {
                black_box(b.eval(wo, dirs[i % N]));
            });
            let t_pdf = time(iters, |i| {
                black_box(b.pdf(wo, dirs[i % N]));
            });
            let t_sample = time(iters, |i| {
                let (ul, u) = us[i % N];
                black_box(b.sample(wo, ul, u));
            });
            println!("{name:<22} {mname:<16} {t_new:>10.1} {t_eval:>10.1} {t_pdf:>10.1} {t_sample:>10.1}");
        }
    }
}
