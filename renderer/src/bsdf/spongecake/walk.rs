//! The exact 1-D ("position-free") random walk through the layer stack
//! (spec §5.2): ground truth for the tests and the quality mode.
//!
//! Layer `k` occupies normal depth `z ∈ [k, k+1]` (top face `z = 0`, `+z` of the
//! local frame points up, toward smaller depth). Along a direction `d` its optical
//! depth per unit `z` is `T_k σ_k(d) / |μ(d)|`. A scattering in layer `k`
//! multiplies the throughput by `A_k` and samples the next direction from the
//! layer's SGGX phase function by visible normals (weight 1).

use super::layer::{Layer, GRAZING};
use crate::math::{luminance, Pcg32, Rgb};
use glam::{Vec2, Vec3};

/// Hard cap on scattering events per walk.
pub const MAX_BOUNCES: u32 = 256;
/// Russian roulette starts after this many scattering events.
const RR_START: u32 = 3;

/// Where a free flight ended.
enum Flight {
    /// Scattered in layer `k` at local depth `u ∈ [0, 1]` (0 = top of the layer).
    Scatter(usize, f32),
    /// Left the stack.
    Exit,
}

/// A position inside the stack.
#[derive(Clone, Copy, Debug)]
struct Pos {
    k: usize,
    u: f32,
}

/// Free flight from `p` along `d` with exponential optical depth `tau_star`.
fn free_flight(layers: &[Layer], p: Pos, d: Vec3, mut tau_star: f32) -> Flight {
    let down = d.z < 0.0;
    let (mut k, mut u) = (p.k as isize, p.u);
    let n = layers.len() as isize;
    while (0..n).contains(&k) {
        let l = &layers[k as usize];
        let lambda = l.extinction(d);
        let dz = if down { 1.0 - u } else { u };
        let opt = dz * lambda;
        if tau_star < opt && lambda > 0.0 {
            let step = tau_star / lambda;
            let u_new = if down { u + step } else { u - step };
            return Flight::Scatter(k as usize, u_new.clamp(0.0, 1.0));
        }
        tau_star -= opt;
        if down {
            k += 1;
            u = 0.0;
        } else {
            k -= 1;
            u = 1.0;
        }
    }
    Flight::Exit
}

/// Transmittance from `p` to the face that `w` points to, along `w`.
fn transmittance_to_face(layers: &[Layer], p: Pos, w: Vec3) -> f32 {
    let mut od = 0.0;
    if w.z > 0.0 {
        od += p.u * layers[p.k].extinction(w);
        for l in &layers[..p.k] {
            od += l.extinction(w);
        }
    } else {
        od += (1.0 - p.u) * layers[p.k].extinction(w);
        for l in &layers[p.k + 1..] {
            od += l.extinction(w);
        }
    }
    (-od).exp()
}

fn start(layers: &[Layer], wo: Vec3) -> Pos {
    if wo.z > 0.0 {
        Pos { k: 0, u: 0.0 }
    } else {
        Pos {
            k: layers.len() - 1,
            u: 1.0,
        }
    }
}

fn exp_sample(rng: &mut Pcg32) -> f32 {
    -(1.0 - rng.next_f32()).ln()
}

/// Russian roulette; returns false when the path dies.
fn roulette(beta: &mut Rgb, bounces: u32, rng: &mut Pcg32) -> bool {
    if bounces >= MAX_BOUNCES {
        return false;
    }
    if bounces >= RR_START {
        let q = beta.max_element().min(1.0);
        if q <= 0.0 || rng.next_f32() >= q {
            return false;
        }
        *beta /= q;
    }
    true
}

/// The outcome of one walk from `wo`.
#[derive(Clone, Copy, Debug)]
pub struct WalkExit {
    /// Exit direction (the sampled `wi`).
    pub wi: Vec3,
    /// Path throughput: an unbiased estimate of `f|μi|/p`.
    pub weight: Rgb,
    /// Number of scattering events (0: unscattered, `wi = −wo`).
    pub bounces: u32,
}

/// Samples a light path by walking from `wo` (spec §5.2, `sample`). `None`
/// when the path was absorbed by Russian roulette or the bounce cap, or `wo`
/// is grazing.
pub fn sample_walk(layers: &[Layer], wo: Vec3, rng: &mut Pcg32) -> Option<WalkExit> {
    if wo.z.abs() < GRAZING || layers.is_empty() {
        return None;
    }
    let mut p = start(layers, wo);
    let mut d = -wo;
    let mut beta = Rgb::ONE;
    let mut bounces = 0;
    loop {
        match free_flight(layers, p, d, exp_sample(rng)) {
            Flight::Exit => {
                return Some(WalkExit {
                    wi: d,
                    weight: beta,
                    bounces,
                })
            }
            Flight::Scatter(k, u) => {
                if !roulette(&mut beta, bounces, rng) {
                    return None;
                }
                p = Pos { k, u };
                let l = &layers[k];
                beta *= l.albedo;
                bounces += 1;
                d = l
                    .sggx
                    .sample_phase(-d, Vec2::new(rng.next_f32(), rng.next_f32()));
                if d.z.abs() < GRAZING {
                    return None;
                }
            }
        }
    }
}

/// Stochastic estimate of `f(wo, wi)|μi|` from one walk (spec §5.2, `eval`):
/// next-event estimation toward `wi` at every scattering vertex. With
/// `skip_first` the first vertex is left out (orders ≥ 2 only: the hybrid
/// that adds the analytic single scattering).
pub fn eval_walk(layers: &[Layer], wo: Vec3, wi: Vec3, skip_first: bool, rng: &mut Pcg32) -> Rgb {
    if wo.z.abs() < GRAZING || wi.z.abs() < GRAZING || layers.is_empty() {
        return Rgb::ZERO;
    }
    let mut p = start(layers, wo);
    let mut d = -wo;
    let mut beta = Rgb::ONE;
    let mut sum = Rgb::ZERO;
    let mut bounces = 0;
    loop {
        match free_flight(layers, p, d, exp_sample(rng)) {
            Flight::Exit => return sum,
            Flight::Scatter(k, u) => {
                if !roulette(&mut beta, bounces, rng) {
                    return sum;
                }
                p = Pos { k, u };
                let l = &layers[k];
                beta *= l.albedo;
                let back = -d;
                if bounces > 0 || !skip_first {
                    let fp = l.sggx.phase(back, wi);
                    if fp > 0.0 {
                        sum += beta * (fp * transmittance_to_face(layers, p, wi));
                    }
                }
                bounces += 1;
                d = l
                    .sggx
                    .sample_phase(back, Vec2::new(rng.next_f32(), rng.next_f32()));
                if d.z.abs() < GRAZING || luminance(beta) <= 0.0 {
                    return sum;
                }
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values kept as the spec prints them
mod tests {
    use super::*;
    use crate::bsdf::spongecake::stack::Stack;
    use crate::bsdf::testing::checks::random_direction;

    fn l1() -> Layer {
        Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::ONE).unwrap()
    }
    fn l2() -> Layer {
        Layer::surface(Vec3::Z, 0.5, 2.0, Rgb::ONE).unwrap()
    }
    fn wo() -> Vec3 {
        Vec3::new(0.3, 0.0, 0.9).normalize()
    }

    /// Tallies of R, T and τ (with the one-bounce R and T) over `n` walks.
    struct Tally {
        r: [f64; 2],
        t: [f64; 2],
        r1: [f64; 2],
        t1: [f64; 2],
        tau: f64,
        n: f64,
    }

    impl Tally {
        fn run(layers: &[Layer], wo: Vec3, n: usize, seed: u64) -> Self {
            let mut rng = Pcg32::new(seed, 3);
            let mut t = Tally {
                r: [0.0; 2],
                t: [0.0; 2],
                r1: [0.0; 2],
                t1: [0.0; 2],
                tau: 0.0,
                n: n as f64,
            };
            let add = |a: &mut [f64; 2], v: f64| {
                a[0] += v;
                a[1] += v * v;
            };
            for _ in 0..n {
                let Some(e) = sample_walk(layers, wo, &mut rng) else {
                    continue;
                };
                let w = e.weight.x as f64;
                if e.bounces == 0 {
                    t.tau += w;
                } else if e.wi.z * wo.z > 0.0 {
                    add(&mut t.r, w);
                    if e.bounces == 1 {
                        add(&mut t.r1, w);
                    }
                } else {
                    add(&mut t.t, w);
                    if e.bounces == 1 {
                        add(&mut t.t1, w);
                    }
                }
            }
            t
        }
        fn mean(&self, a: [f64; 2]) -> (f64, f64) {
            let m = a[0] / self.n;
            (m, ((a[1] / self.n - m * m) / self.n).sqrt())
        }
    }

    fn within(est: (f64, f64), reference: f64, extra: f64) -> bool {
        (est.0 - reference).abs() <= 4.0 * est.1 + extra
    }

    /// Spec §10.10: one-bounce tallies reproduce R_ss, T_ss (and scale by A);
    /// white furnace R + T + τ = 1 with the reference totals.
    #[test]
    fn walk_matches_analytic_and_furnace() {
        let t = Tally::run(&[l1()], wo(), 400_000, 1);
        let (r1, t1) = (t.mean(t.r1), t.mean(t.t1));
        assert!(within(r1, 0.226884, 0.0), "R_ss {r1:?}");
        assert!(within(t1, 0.066954, 0.0), "T_ss {t1:?}");
        let (r, tr) = (t.mean(t.r), t.mean(t.t));
        assert!(within(r, 0.4042, 5e-4), "R {r:?}");
        assert!(within(tr, 0.2298, 5e-4), "T {tr:?}");
        assert!((t.tau / t.n - 0.36605).abs() < 4.0 * (0.366 * 0.634 / t.n).sqrt());
        let total = (t.r[0] + t.t[0] + t.tau) / t.n;
        assert!((total - 1.0).abs() < 1e-6, "white furnace {total}");

        // A = 0.8: the one-bounce tallies scale by 0.8
        let grey = Layer::fiber(Vec3::X, 0.3, 1.0, Rgb::splat(0.8)).unwrap();
        let t = Tally::run(&[grey], wo(), 400_000, 2);
        assert!(within(t.mean(t.r1), 0.8 * 0.226884, 0.0));
        assert!(within(t.mean(t.t1), 0.8 * 0.066954, 0.0));

        // Stack L1 over L2
        let t = Tally::run(&[l1(), l2()], wo(), 400_000, 3);
        assert!(within(t.mean(t.r1), 0.261142, 0.0), "{:?}", t.mean(t.r1));
        assert!(within(t.mean(t.t1), 0.016595, 0.0), "{:?}", t.mean(t.t1));
        assert!(within(t.mean(t.r), 0.6919, 5e-4), "{:?}", t.mean(t.r));
        assert!(within(t.mean(t.t), 0.2599, 5e-4), "{:?}", t.mean(t.t));
        let total = (t.r[0] + t.t[0] + t.tau) / t.n;
        assert!((total - 1.0).abs() < 1e-6, "white furnace {total}");
    }

    /// Spec §10.10, last item: the same totals from integrating the
    /// stochastic eval over the sphere; the first vertex alone is `f_ss|μi|`.
    #[test]
    fn eval_walk_integrates_to_totals() {
        for (layers, r_ref, t_ref) in [
            (vec![l1()], 0.4042, 0.2298),
            (vec![l1(), l2()], 0.6919, 0.2599),
        ] {
            let mut rng = Pcg32::new(8, 8);
            let n = 200_000;
            let (mut r, mut t) = ([0.0f64; 2], [0.0f64; 2]);
            let stack = Stack::new(&layers);
            for _ in 0..n {
                let wi = random_direction(&mut rng);
                let ss = stack.single_scatter(wo(), wi).x * wi.z.abs();
                let v = (ss + eval_walk(&layers, wo(), wi, true, &mut rng).x) as f64
                    * 4.0
                    * std::f64::consts::PI;
                let a = if wi.z > 0.0 { &mut r } else { &mut t };
                a[0] += v;
                a[1] += v * v;
            }
            for (acc, reference) in [(r, r_ref), (t, t_ref)] {
                let m = acc[0] / n as f64;
                let se = ((acc[1] / n as f64 - m * m) / n as f64).sqrt();
                assert!(
                    (m - reference).abs() <= 4.0 * se + 5e-4,
                    "{m} ± {se} vs {reference}"
                );
            }
        }
        // First vertex only = analytic single scattering
        let layers = [l1(), l2()];
        let stack = Stack::new(&layers);
        let wi = Vec3::new(-0.4, 0.2, 0.7).normalize();
        let mut rng = Pcg32::new(9, 9);
        let n = 200_000;
        let (mut s, mut s2) = (0.0f64, 0.0f64);
        for _ in 0..n {
            // Same random numbers: the difference is the first vertex's term
            let mut twin = rng.clone();
            let full = eval_walk(&layers, wo(), wi, false, &mut rng).x as f64;
            let ms = eval_walk(&layers, wo(), wi, true, &mut twin).x as f64;
            let first = full - ms;
            s += first;
            s2 += first * first;
        }
        let m = s / n as f64;
        let se = ((s2 / n as f64 - m * m) / n as f64).sqrt();
        let ss = (stack.single_scatter(wo(), wi).x * wi.z) as f64;
        assert!(
            (m - ss).abs() < 4.0 * se,
            "first vertex {m} ± {se} vs analytic {ss}"
        );
    }

    /// Spec §10.8 for the estimator: `f(wo, wi) = f(wi, wo)` within MC error.
    #[test]
    fn eval_walk_reciprocity() {
        let layers = [l1(), l2()];
        let (a, b) = (wo(), Vec3::new(-0.4, 0.2, 0.7).normalize());
        for (x, y) in [(a, b), (a, Vec3::new(-0.2, 0.1, -0.8).normalize())] {
            let mut rng = Pcg32::new(10, 10);
            let n = 300_000;
            let est = |p: Vec3, q: Vec3, rng: &mut Pcg32| {
                let (mut s, mut s2) = (0.0f64, 0.0f64);
                for _ in 0..n {
                    let v = (eval_walk(&layers, p, q, true, rng).x / q.z.abs()) as f64;
                    s += v;
                    s2 += v * v;
                }
                let m = s / n as f64;
                (m, ((s2 / n as f64 - m * m) / n as f64).sqrt())
            };
            let (f1, e1) = est(x, y, &mut rng);
            let (f2, e2) = est(y, x, &mut rng);
            assert!(
                (f1 - f2).abs() < 4.0 * (e1 * e1 + e2 * e2).sqrt(),
                "{f1} ± {e1} vs {f2} ± {e2}"
            );
        }
    }
}
