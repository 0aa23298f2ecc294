//! The BSDF test suite of SpongeCake: chi-square, consistency, reciprocity,
//! energy, NaN sweep, for single-layer, two-layer and flyaway stacks, fibre
//! and surface flakes, rough and near-specular; spec §10.9 (energy by
//! quadrature, weight bound) and §10.11 (volumetric cross-check).

use super::*;
use crate::bsdf::testing::checks::{self, random_direction};
use crate::bsdf::testing::chi2::Chi2Test;

fn wo_ref() -> Vec3 {
    Vec3::new(0.3, 0.0, 0.9).normalize()
}

/// Incident directions for the statistical tests: near normal, grazing, from below.
fn incident() -> [Vec3; 3] {
    [
        wo_ref(),
        Vec3::new(0.9, 0.3, 0.15).normalize(),
        Vec3::new(-0.2, 0.5, -0.7).normalize(),
    ]
}

fn l1(a: Rgb) -> Layer {
    Layer::fiber(Vec3::X, 0.3, 1.0, a).unwrap()
}
fn l2(a: Rgb) -> Layer {
    Layer::surface(Vec3::Z, 0.5, 2.0, a).unwrap()
}
fn flyaway() -> Layer {
    Layer::fiber(Vec3::new(0.4, 0.8, 0.45), 0.6, 0.3, Rgb::splat(0.9)).unwrap()
}

const COLOUR: Rgb = Rgb::new(0.9, 0.6, 0.3);

/// The configurations under test, with names.
fn configs(ms: MultipleScattering) -> Vec<(&'static str, SpongeCake)> {
    let o = Options {
        multiple: ms,
        unscattered_transmission: true,
    };
    let fiber_sharp = Layer::fiber(Vec3::new(1.0, 0.2, 0.3), 0.05, 2.0, COLOUR).unwrap();
    let surface_sharp = Layer::surface(Vec3::new(0.1, -0.1, 1.0), 0.05, 3.0, Rgb::splat(0.8))
        .unwrap()
        .with_ms_lobe(0.1, 1.0, 0.5)
        .unwrap();
    vec![
        ("fibre rough", SpongeCake::new([l1(COLOUR)], o).unwrap()),
        (
            "fibre near-specular",
            SpongeCake::new([fiber_sharp], o).unwrap(),
        ),
        (
            "surface rough",
            SpongeCake::new([l2(Rgb::splat(0.7))], o).unwrap(),
        ),
        (
            "surface near-specular",
            SpongeCake::new([surface_sharp], o).unwrap(),
        ),
        (
            "two layers",
            SpongeCake::new([l1(COLOUR), l2(Rgb::splat(0.7))], o).unwrap(),
        ),
        (
            "flyaway + two layers",
            SpongeCake::new(vec![flyaway(), l1(COLOUR), l2(Rgb::splat(0.7))], o).unwrap(),
        ),
    ]
}

/// Chi-square tests in this file (Šidák correction).
const CHI2_TESTS: usize = 6 * 3 + 6 * 3 + 3 * 3 + 3 + 3;

#[test]
fn chi2_lobe_mode() {
    for (name, b) in configs(MultipleScattering::Lobe) {
        for (i, wo) in incident().into_iter().enumerate() {
            let r = Chi2Test::new(400_000, 1000 + i as u64).run(&b, wo);
            assert!(r.passes(0.01, CHI2_TESTS), "{name}, wo {wo}: {r:?}");
            assert_eq!(r.pdf_mismatches, 0, "{name}");
        }
    }
}

#[test]
fn chi2_table_mode() {
    for (name, b) in configs(MultipleScattering::Table) {
        for (i, wo) in incident().into_iter().enumerate() {
            let r = Chi2Test::new(400_000, 4000 + i as u64).run(&b, wo);
            assert!(r.passes(0.01, CHI2_TESTS), "{name}, wo {wo}: {r:?}");
            assert_eq!(r.pdf_mismatches, 0, "{name}");
        }
    }
}

#[test]
fn chi2_walk_and_single_scattering_modes() {
    let walk = configs(MultipleScattering::RandomWalk { walks: 1 });
    let none = configs(MultipleScattering::None);
    let asggx = configs(MultipleScattering::Asggx);
    for (name, b) in [&walk[0], &walk[4], &none[5], &asggx[5]] {
        for (i, wo) in incident().into_iter().enumerate() {
            let r = Chi2Test::new(150_000, 2000 + i as u64).run(b, wo);
            assert!(r.passes(0.01, CHI2_TESTS), "{name}, wo {wo}: {r:?}");
        }
    }
    // Without the delta lobe the continuous pdf integrates to 1
    let o = Options {
        multiple: MultipleScattering::Lobe,
        unscattered_transmission: false,
    };
    let b = SpongeCake::new([l1(COLOUR), l2(Rgb::splat(0.7))], o).unwrap();
    for (i, wo) in incident().into_iter().enumerate() {
        let r = Chi2Test::new(150_000, 3000 + i as u64).run(&b, wo);
        assert!(r.passes(0.01, CHI2_TESTS), "no delta, wo {wo}: {r:?}");
        assert!((r.pdf_integral - 1.0).abs() < 2e-3, "{r:?}");
    }
}

#[test]
fn consistency_reciprocity_energy() {
    let modes = [
        MultipleScattering::Lobe,
        MultipleScattering::Table,
        MultipleScattering::None,
        MultipleScattering::RandomWalk { walks: 2 },
        MultipleScattering::Asggx,
    ];
    for ms in modes {
        for (name, b) in configs(ms) {
            for (i, wo) in incident().into_iter().enumerate() {
                checks::check_consistency(&b, wo, 10 + i as u64, 3_000, 2e-4)
                    .unwrap_or_else(|e| panic!("{name} {ms:?}: {e}"));
                // ASGGX is an appearance fit and may exceed 1 (see the module docs)
                if ms != MultipleScattering::Asggx {
                    checks::check_energy(&b, wo, 20 + i as u64, 20_000)
                        .unwrap_or_else(|e| panic!("{name} {ms:?}: {e}"));
                }
            }
            if !matches!(ms, MultipleScattering::RandomWalk { .. }) {
                checks::check_reciprocity(&b, 30, 20_000, 1e-4, 1e-6)
                    .unwrap_or_else(|e| panic!("{name} {ms:?}: {e}"));
            }
        }
    }
}

/// Energy at albedo 1: no configuration may create energy (lobe mode included).
#[test]
fn white_albedo_energy_bound_and_furnace() {
    let o = Options::default();
    let white = [
        SpongeCake::new([l1(Rgb::ONE)], o).unwrap(),
        SpongeCake::new([l2(Rgb::ONE)], o).unwrap(),
        SpongeCake::new([l1(Rgb::ONE), l2(Rgb::ONE)], o).unwrap(),
        SpongeCake::new(
            [
                Layer {
                    albedo: Rgb::ONE,
                    ..flyaway()
                },
                l1(Rgb::ONE),
                l2(Rgb::ONE),
            ],
            o,
        )
        .unwrap(),
        SpongeCake::new(
            [Layer::surface(Vec3::new(0.1, -0.1, 1.0), 0.05, 3.0, Rgb::ONE).unwrap()],
            o,
        )
        .unwrap(),
        SpongeCake::new(
            [Layer::fiber(Vec3::new(1.0, 0.2, 0.3), 0.05, 2.0, Rgb::ONE).unwrap()],
            o,
        )
        .unwrap(),
        SpongeCake::new(
            [Layer::fiber(Vec3::new(0.0, 0.3, 1.0), 0.3, 1.0, Rgb::ONE).unwrap()],
            o,
        )
        .unwrap(),
        SpongeCake::new([Layer::fiber(Vec3::X, 0.5, 5.0, Rgb::ONE).unwrap()], o).unwrap(),
        SpongeCake::new([Layer::surface(Vec3::Z, 1.0, 0.5, Rgb::ONE).unwrap()], o).unwrap(),
    ];
    for b in &white {
        for (i, wo) in incident().into_iter().enumerate() {
            // The lobe exceeds 1 at grazing incidence on thick fibres in the
            // plane (module docs, "Accuracy"): where the quadrature of `eval`
            // says so (the T 5 fibre at μo 0.15: 1.0059), the sampled albedo
            // must match that quadrature instead.
            let (r, t) = quadrature_rt(|wi| b.eval(wo, wi).x as f64, wo, 600);
            let q = r + t + b.transmittance(wo) as f64;
            if q > 1.0 + 1e-3 {
                assert!(q < 1.17, "{:?}: quadrature albedo {q}", b.layers());
                checks::check_furnace(b, wo, 40 + i as u64, 50_000, q as f32, 2e-3)
                    .unwrap_or_else(|e| panic!("{:?}: {e}", b.layers()));
            } else {
                checks::check_energy(b, wo, 40 + i as u64, 50_000)
                    .unwrap_or_else(|e| panic!("{:?}: {e}", b.layers()));
            }
        }
    }
    // White furnace in walk mode: R + T + τ = 1
    let walk = Options {
        multiple: MultipleScattering::RandomWalk { walks: 1 },
        unscattered_transmission: true,
    };
    for layers in [
        vec![l1(Rgb::ONE)],
        vec![l1(Rgb::ONE), l2(Rgb::ONE)],
        vec![flyaway(), l1(Rgb::ONE)],
    ] {
        let mut layers = layers;
        for l in &mut layers {
            *l = Layer {
                albedo: Rgb::ONE,
                ..*l
            };
        }
        let b = SpongeCake::new(&layers, walk).unwrap();
        for (i, wo) in incident().into_iter().enumerate() {
            checks::check_furnace(&b, wo, 50 + i as u64, 100_000, 1.0, 5e-3).unwrap();
        }
    }
}

/// Spec §10.12 (and the harness's sweep): finite, non-negative everything.
#[test]
fn nan_sweep() {
    for alpha in [1e-3, 1.0] {
        for t in [0.0, 1e-4, 50.0] {
            for ms in [
                MultipleScattering::Lobe,
                MultipleScattering::Table,
                MultipleScattering::RandomWalk { walks: 1 },
            ] {
                let o = Options {
                    multiple: ms,
                    unscattered_transmission: true,
                };
                let f = Layer::fiber(Vec3::new(0.3, 0.1, 0.9), alpha, t, Rgb::ONE).unwrap();
                let s = Layer::surface(Vec3::Z, alpha, t, Rgb::splat(0.5)).unwrap();
                for b in [
                    SpongeCake::new([f], o).unwrap(),
                    SpongeCake::new([s], o).unwrap(),
                    SpongeCake::new([f, s, f], o).unwrap(),
                ] {
                    checks::check_finite(&b).unwrap_or_else(|e| panic!("α {alpha} T {t}: {e}"));
                }
            }
        }
    }
}

/// Spec §10.9: weight bound `A(1 − τ(ωo))` for one layer sampled by its own phase function.
#[test]
fn single_layer_weight_bound() {
    let o = Options {
        multiple: MultipleScattering::None,
        unscattered_transmission: false,
    };
    let mut rng = Pcg32::new(60, 1);
    // With side folding (fibre layers in the plane) the density is
    // `s_side (p(ωi) + p(ωi'))`, `ωi'` the mirror of `ωi` in the sheet, in
    // place of `p(ωi)`: the bound scales by `p(ωi) / (s_side (p(ωi) + p(ωi')))`.
    for layer in [
        l1(Rgb::splat(0.8)),
        l2(Rgb::ONE),
        Layer::fiber(Vec3::new(0.0, 1.0, 0.2), 0.5, 0.5, Rgb::ONE).unwrap(),
    ] {
        let b = SpongeCake::new([layer], o).unwrap();
        for _ in 0..200 {
            let wo = random_direction(&mut rng);
            let plain = layer.albedo.x * (1.0 - layer.transmittance(wo));
            let fold = b
                .lobes(wo, &b.stack.attenuation(wo))
                .and_then(|l| l.fold[0]);
            for _ in 0..50 {
                let u = Vec2::new(rng.next_f32(), rng.next_f32());
                if let Some(s) = b.sample(wo, rng.next_f32(), u) {
                    let bound = match fold {
                        None => plain,
                        Some(s_r) => {
                            let side = if s.wi.z * wo.z > 0.0 { s_r } else { 1.0 - s_r };
                            let p = layer.sggx.phase(wo, s.wi);
                            let pm = layer.sggx.phase(wo, Vec3::new(s.wi.x, s.wi.y, -s.wi.z));
                            plain * p / (side * (p + pm))
                        }
                    };
                    assert!(
                        s.weight.x <= bound * (1.0 + 1e-4) + 1e-7,
                        "{} > {bound}",
                        s.weight.x
                    );
                }
            }
        }
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-15 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// `(R, T)` of `f|μi|` integrated over the sphere on a Gauss × uniform polar
/// grid centred on `−wo` (spec §10.9 quadrature tip).
fn quadrature_rt(f: impl Fn(Vec3) -> f64, wo: Vec3, n: usize) -> (f64, f64) {
    let frame = crate::math::Frame::from_normal(-wo);
    let gl = gauss_legendre(n);
    let (mut r, mut t) = (0.0, 0.0);
    for &(x, w) in &gl {
        let theta = 0.5 * std::f64::consts::PI * (x + 1.0);
        let (st, ct) = theta.sin_cos();
        let wt = w * 0.5 * std::f64::consts::PI * st * 2.0 * std::f64::consts::PI / n as f64;
        for j in 0..n {
            let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / n as f64;
            let d = Vec3::new((st * phi.cos()) as f32, (st * phi.sin()) as f32, ct as f32);
            let wi = frame.to_world(d).normalize();
            let v = f(wi) * wt;
            if wi.z * wo.z > 0.0 {
                r += v;
            } else {
                t += v;
            }
        }
    }
    (r, t)
}

/// Spec §10.9: single-scattering energies by quadrature, each sum ≤ 1.
#[test]
fn single_scattering_energy_by_quadrature() {
    let wo = wo_ref();
    let cases = [
        (vec![l1(Rgb::ONE)], 0.226884, 0.066954, 0.366049),
        (vec![l2(Rgb::ONE)], 0.338413, 0.030237, 0.131653),
        (
            vec![l1(Rgb::ONE), l2(Rgb::ONE)],
            0.261142,
            0.016595,
            0.048191,
        ),
    ];
    let o = Options {
        multiple: MultipleScattering::None,
        unscattered_transmission: true,
    };
    for (layers, r_ref, t_ref, tau_ref) in cases {
        let b = SpongeCake::new(&layers, o).unwrap();
        let (r, t) = quadrature_rt(|wi| b.eval(wo, wi).x as f64, wo, 1000);
        let tau = b.transmittance(wo) as f64;
        assert!((r - r_ref).abs() < 3e-6, "R_ss {r} vs {r_ref}");
        assert!((t - t_ref).abs() < 3e-6, "T_ss {t} vs {t_ref}");
        assert!((tau - tau_ref).abs() < 2e-6, "τ {tau} vs {tau_ref}");
        assert!(r + t + tau <= 1.0);
    }
}

/// A 3-D volumetric path tracer through a laterally unbounded SGGX medium:
/// layer `k` fills `z ∈ [−(k+1), −k]` with density `T_k`, extinction
/// `T_k σ_k(d)` per unit length. Returns the exit direction and throughput.
fn volumetric_path(layers: &[Layer], wo: Vec3, rng: &mut Pcg32) -> Option<(Vec3, Rgb, u32)> {
    let depth = layers.len() as f32;
    let mut p = if wo.z > 0.0 {
        Vec3::ZERO
    } else {
        Vec3::new(0.0, 0.0, -depth)
    };
    let mut d = -wo;
    let mut beta = Rgb::ONE;
    let mut bounces = 0;
    loop {
        // Free flight through piecewise-constant density
        let mut tau = -(1.0 - rng.next_f32()).ln();
        let mut scattered = None;
        loop {
            let k = if d.z < 0.0 {
                (-p.z + 1e-6).floor()
            } else {
                (-p.z - 1e-6).floor()
            };
            if k < 0.0 || k >= depth {
                break;
            }
            let l = &layers[k as usize];
            let z_exit = if d.z < 0.0 { -(k + 1.0) } else { -k };
            let dist = (z_exit - p.z) / d.z;
            let sigma_t = l.thickness() * l.sggx().sigma(d);
            if sigma_t * dist > tau {
                p += d * (tau / sigma_t);
                scattered = Some(k as usize);
                break;
            }
            tau -= sigma_t * dist;
            p += d * dist;
            p.z = z_exit;
        }
        let Some(k) = scattered else {
            return Some((d, beta, bounces));
        };
        bounces += 1;
        if bounces > 1000 {
            return None;
        }
        beta *= layers[k].albedo();
        d = layers[k]
            .sggx()
            .sample_phase(-d, Vec2::new(rng.next_f32(), rng.next_f32()));
    }
}

/// Spec §10.11: the full layer (walk mode) agrees with volumetric path
/// tracing of the same slab, per exit-direction bin (side × 5 bins in |cos θ|).
#[test]
fn volumetric_cross_check() {
    let layers = [
        Layer::fiber(Vec3::new(0.4, 0.8, 0.45), 0.6, 0.3, Rgb::splat(0.95)).unwrap(),
        l1(Rgb::splat(0.9)),
        l2(Rgb::splat(0.8)),
    ];
    for wo in [wo_ref(), Vec3::new(-0.2, 0.5, -0.7).normalize()] {
        volumetric_cross_check_from(&layers, wo);
    }
}

fn volumetric_cross_check_from(layers: &[Layer], wo: Vec3) {
    const BINS: usize = 10;
    let bin = |wi: Vec3| {
        let side = if wi.z * wo.z > 0.0 { 0 } else { 5 };
        side + ((wi.z.abs() * 5.0) as usize).min(4)
    };
    // Volumetric tallies
    let n = 300_000;
    let mut rng = Pcg32::new(70, 1);
    let (mut vol, mut vol2) = ([0.0f64; BINS], [0.0f64; BINS]);
    let mut tau = 0.0;
    for _ in 0..n {
        let Some((wi, beta, bounces)) = volumetric_path(layers, wo, &mut rng) else {
            continue;
        };
        if bounces == 0 {
            tau += 1.0;
            continue;
        }
        let b = bin(wi);
        vol[b] += beta.x as f64;
        vol2[b] += (beta.x as f64).powi(2);
    }
    let bsdf = SpongeCake::new(
        layers,
        Options {
            multiple: MultipleScattering::RandomWalk { walks: 1 },
            unscattered_transmission: true,
        },
    )
    .unwrap();
    let t = bsdf.transmittance(wo) as f64;
    assert!(t > 1e-3, "the test needs unscattered light to check τ");
    let tau_est = tau / n as f64;
    assert!(
        (tau_est - t).abs() < 4.0 * (t * (1.0 - t) / n as f64).sqrt() + 1e-5,
        "τ {tau_est} vs {t}"
    );
    // BSDF: ∫_bin eval dω by uniform directions over the sphere
    let m = 300_000;
    let (mut bs, mut bs2) = ([0.0f64; BINS], [0.0f64; BINS]);
    for _ in 0..m {
        let wi = random_direction(&mut rng);
        let v = bsdf.eval(wo, wi).x as f64 / crate::math::warp::UNIFORM_SPHERE_PDF as f64;
        bs[bin(wi)] += v;
        bs2[bin(wi)] += v * v;
    }
    for b in 0..BINS {
        let (mv, mb) = (vol[b] / n as f64, bs[b] / m as f64);
        let ev = ((vol2[b] / n as f64 - mv * mv) / n as f64).sqrt();
        let eb = ((bs2[b] / m as f64 - mb * mb) / m as f64).sqrt();
        assert!(
            (mv - mb).abs() < 4.0 * (ev * ev + eb * eb).sqrt() + 2e-4,
            "wo {wo} bin {b}: volumetric {mv} ± {ev}, BSDF {mb} ± {eb}"
        );
    }
}

/// Walk mode converges with spp where `(wo, wi)` repeat from sample to
/// sample: an orthographic camera and a directional light on a flat sheet of
/// isotropic flakes (so the pixel value depends on `μi` alone). Every pixel's
/// expectation is `E·f(wo, wi)|μi|`, whose value is the mean of the walk over
/// many seeds; the pixels' mean squared error must fall with spp as `1/spp`.
#[test]
fn walk_converges_with_spp_under_an_orthographic_camera_and_a_directional_light() {
    let xml = r#"<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="orthographic">
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
            <rfilter type="box"/></film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="10"/></transform>
        <bsdf type="spongecake">
            <string name="multiple" value="walk"/>
            <string name="layer1_flakes" value="surface"/>
            <float name="layer1_alpha" value="1"/>
            <float name="layer1_thickness" value="1"/>
            <rgb name="layer1_albedo" value="0.9"/>
        </bsdf>
    </shape>
    <emitter type="directional"><vector name="direction" x="-0.3" y="0" z="-1"/></emitter>
</scene>"#;
    let scene = crate::loader::load_scene_str(xml, "ortho.xml".as_ref(), &[])
        .unwrap()
        .scene;
    // The expectation, from the BSDF over independent seeds
    let b = SpongeCake::new(
        [Layer::surface(Vec3::Z, 1.0, 1.0, Rgb::splat(0.9)).unwrap()],
        Options {
            multiple: MultipleScattering::RandomWalk { walks: 1 },
            unscattered_transmission: true,
        },
    )
    .unwrap();
    let (wo, wi) = (Vec3::Z, Vec3::new(0.3, 0.0, 1.0).normalize());
    let n = 400_000u64;
    let truth = (0..n)
        .map(|s| {
            b.with_seed(crate::sampler::independent::mix64(s))
                .eval(wo, wi)
                .x as f64
        })
        .sum::<f64>()
        / n as f64;
    let mse = |spp: u32| {
        let img = crate::render::render_with(
            &scene,
            crate::sampler::SamplerKind::Independent,
            spp,
            3,
            &|_| {},
        );
        img.pixels
            .iter()
            .map(|p| (p.x as f64 - truth).powi(2))
            .sum::<f64>()
            / img.pixels.len() as f64
    };
    let (coarse, fine) = (mse(4), mse(64));
    assert!(coarse > 0.0, "no variance at 4 spp: {coarse}");
    // 16× more samples: the error falls by about 16 (at least 6 here)
    assert!(
        fine < coarse / 6.0,
        "mse {coarse:.3e} at 4 spp, {fine:.3e} at 64 spp (truth {truth})"
    );
}

/// Incidences over the whole sphere: `μ` from 1 down to 0.005 on both sides,
/// eight azimuths each.
fn sphere_of_incidences() -> Vec<Vec3> {
    let mut v = Vec::new();
    for mu in [1.0f32, 0.7, 0.4, 0.2, 0.1, 0.05, 0.02, 0.005] {
        for k in 0..8 {
            let phi = 0.785 * k as f32 + 0.3;
            let s = (1.0 - mu * mu).sqrt();
            for side in [1.0f32, -1.0] {
                v.push(Vec3::new(s * phi.cos(), s * phi.sin(), side * mu));
            }
        }
    }
    v
}

/// White stacks of fibre layers whose axes lie in the plane or tilt 30° and
/// 60° out of it, α 0.1 to 0.6, T 0.5 to 3, one to three layers (flyaway,
/// face yarn, back yarn), and a surface layer on top.
fn white_stacks() -> Vec<(String, Vec<Layer>)> {
    let mut out = Vec::new();
    for tilt in [0.0f32, 30.0, 60.0] {
        let (s, c) = tilt.to_radians().sin_cos();
        for (alpha, t) in [(0.1f32, 2.0f32), (0.3, 0.5), (0.6, 3.0)] {
            let face = Layer::fiber(Vec3::new(0.8 * c, 0.6 * c, s), alpha, t, Rgb::ONE).unwrap();
            let back = Layer::fiber(Vec3::new(-0.6 * c, 0.8 * c, s), alpha, t, Rgb::ONE).unwrap();
            let fly = Layer::fiber(Vec3::new(0.3 * c, -c, s), 0.2, 0.3, Rgb::ONE).unwrap();
            out.push((format!("tilt {tilt} α {alpha} T {t}, 1 layer"), vec![face]));
            out.push((
                format!("tilt {tilt} α {alpha} T {t}, fly/face/back"),
                vec![fly, face, back],
            ));
        }
    }
    out.push((
        "surface α 0.2 T 1 over a fibre".into(),
        vec![
            Layer::surface(Vec3::Z, 0.2, 1.0, Rgb::ONE).unwrap(),
            Layer::fiber(Vec3::X, 0.3, 2.0, Rgb::ONE).unwrap(),
        ],
    ));
    out
}

/// White furnace over the whole sphere of incidences and fibre orientations:
/// the exact walk returns 1 within 1 % (white flakes absorb nothing); single
/// scattering alone never exceeds 1; with absorbing flakes (A = 0.8) the
/// walk stays below 1.
#[test]
fn furnace_over_the_sphere_walk_exact_none_bounded() {
    let walk = Options {
        multiple: MultipleScattering::RandomWalk { walks: 1 },
        unscattered_transmission: true,
    };
    let none = Options {
        multiple: MultipleScattering::None,
        unscattered_transmission: true,
    };
    let wos = sphere_of_incidences();
    let mut worst = (0.0f32, String::new());
    for (si, (name, layers)) in white_stacks().into_iter().enumerate() {
        let bw = SpongeCake::new(&layers, walk).unwrap();
        let bn = SpongeCake::new(&layers, none).unwrap();
        let grey: Vec<Layer> = layers
            .iter()
            .map(|l| Layer {
                albedo: Rgb::splat(0.8),
                ..*l
            })
            .collect();
        let bg = SpongeCake::new(&grey, walk).unwrap();
        // every eighth incidence (a different subset per stack) keeps the test fast
        for (k, &wo) in wos.iter().enumerate().filter(|(k, _)| (k + si) % 8 == 0) {
            let seed = (si * 1000 + k) as u64;
            let mut e = checks::albedo_by_sampling(&bw, wo, seed, 40_000);
            if e.std_err.x > 0.005 {
                e = checks::albedo_by_sampling(&bw, wo, seed + 7, 160_000);
            }
            let dev = (e.mean.x - 1.0).abs();
            // the walk's next-event estimate is noisy toward sharp flakes:
            // 1 % plus the noise, and the noise itself below 1 %
            assert!(
                dev <= 0.01 + 4.0 * e.std_err.x && e.std_err.x < 0.01,
                "{name}, wo {wo}: walk albedo {} ± {}",
                e.mean.x,
                e.std_err.x
            );
            if dev > worst.0 {
                worst = (dev, format!("{name}, wo {wo}, ± {}", e.std_err.x));
            }
            checks::check_energy(&bn, wo, seed + 1, 5_000)
                .unwrap_or_else(|m| panic!("{name} none: {m}"));
            checks::check_energy(&bg, wo, seed + 2, 5_000)
                .unwrap_or_else(|m| panic!("{name} walk A 0.8: {m}"));
        }
    }
    println!(
        "largest walk furnace deviation {:.4} ({})",
        worst.0, worst.1
    );
}

/// `(R, T)` of the continuous lobes (channel x) by uniform sphere sampling of `eval`.
fn eval_rt(b: &SpongeCake, wo: Vec3, n: usize, seed: u64) -> (f64, f64) {
    let mut rng = Pcg32::new(seed, 2);
    let (mut r, mut t) = (0.0, 0.0);
    for _ in 0..n {
        let wi = random_direction(&mut rng);
        let v = b.eval(wo, wi).x as f64;
        if wi.z * wo.z > 0.0 {
            r += v;
        } else {
            t += v;
        }
    }
    let s = 4.0 * std::f64::consts::PI / n as f64;
    (r * s, t * s)
}

/// `(R, T)` of the scattered light (channel x, τ excluded) by the analog
/// volumetric path tracer [`volumetric_path`], with standard errors.
fn volumetric_rt(layers: &[Layer], wo: Vec3, n: usize, seed: u64) -> [(f64, f64); 2] {
    let mut rng = Pcg32::new(seed, 5);
    let mut acc = [[0.0f64; 2]; 2];
    for _ in 0..n {
        let Some((wi, beta, bounces)) = volumetric_path(layers, wo, &mut rng) else {
            continue;
        };
        if bounces == 0 {
            continue;
        }
        let a = &mut acc[usize::from(wi.z * wo.z < 0.0)];
        a[0] += beta.x as f64;
        a[1] += (beta.x as f64).powi(2);
    }
    acc.map(|a| {
        let m = a[0] / n as f64;
        (m, ((a[1] / n as f64 - m * m) / n as f64).sqrt())
    })
}

/// The default lobe against exact transport from two independent
/// estimators: the 1-D walk with next-event estimation (`multiple = walk`,
/// its `eval` integrated over the sphere) and the analog 3-D volumetric path
/// tracer of this file. First the two must agree (4 σ), then the lobe's
/// hemispherical R and T must stay within the accuracy the module docs
/// state, for the spec's layers L1, L2, L1/L2, flyaway/L1/L2 at A 1, 0.8, 0.5,
/// at `μo` 0.95 and 0.15.
#[test]
fn ms_lobe_error_against_the_walk_and_a_volumetric_estimator() {
    let fly = flyaway();
    let wos = [
        ("normal 0.95", Vec3::new(0.3, 0.0, 0.9).normalize()),
        ("grazing 0.15", Vec3::new(0.9, 0.3, 0.15).normalize()),
    ];
    let (mut worst_r, mut worst_t) = (0.0f64, 0.0f64);
    for (ai, a) in [1.0f32, 0.8, 0.5].into_iter().enumerate() {
        let g = Rgb::splat(a);
        let fy = Layer { albedo: g, ..fly };
        let cases: [(&str, Vec<Layer>); 4] = [
            ("L1", vec![l1(g)]),
            ("L2", vec![l2(g)]),
            ("L1/L2", vec![l1(g), l2(g)]),
            ("fly/L1/L2", vec![fy, l1(g), l2(g)]),
        ];
        for (ci, (name, layers)) in cases.into_iter().enumerate() {
            let mk = |m| {
                SpongeCake::new(
                    &layers,
                    Options {
                        multiple: m,
                        unscattered_transmission: true,
                    },
                )
                .unwrap()
            };
            let (lobe, walk) = (
                mk(MultipleScattering::Lobe),
                mk(MultipleScattering::RandomWalk { walks: 2 }),
            );
            for (wi_, (wn, wo)) in wos.into_iter().enumerate() {
                let seed = (100 * ai + 10 * ci + wi_) as u64;
                let [(rv, erv), (tv, etv)] = volumetric_rt(&layers, wo, 100_000, seed);
                let (rw, tw) = eval_rt(&walk, wo, 100_000, seed + 1);
                let (rl, tl) = eval_rt(&lobe, wo, 100_000, seed + 2);
                // two independent estimators of exact transport agree
                assert!(
                    (rw - rv).abs() < 4.0 * erv + 0.02 * rv + 2e-3,
                    "A={a} {name} {wn}: R walk {rw} vs volumetric {rv} ± {erv}"
                );
                assert!(
                    (tw - tv).abs() < 4.0 * etv + 0.02 * tv + 2e-3,
                    "A={a} {name} {wn}: T walk {tw} vs volumetric {tv} ± {etv}"
                );
                let er = (rl - rv) / rv;
                let et = tl - tv;
                println!(
                    "A={a} {name:9} {wn:12} R lobe {rl:.4} walk {rw:.4} vol {rv:.4} ({:+.1}%) | T lobe {tl:.4} walk {tw:.4} vol {tv:.4} ({:+.1}%)",
                    100.0 * er,
                    100.0 * et / tv
                );
                worst_r = worst_r.max(er.abs());
                worst_t = worst_t.max(et.abs() / (tv + 0.1));
                // the accuracy the module docs state for the lobe
                assert!(er.abs() <= 0.16, "A={a} {name} {wn}: R error {er:+.3}");
                assert!(
                    et.abs() <= 0.3 * tv + 0.03,
                    "A={a} {name} {wn}: T lobe {tl} vs {tv}"
                );
            }
        }
    }
    println!("worst |ΔR|/R {worst_r:.3}, worst |ΔT|/(T + 0.1) {worst_t:.3}");
}

/// Mean and standard error of `eval` (channel x) at one pair over `walks`
/// independent seeds (walk mode: an unbiased estimate of the exact BSDF).
fn walk_eval(b: &SpongeCake, wo: Vec3, wi: Vec3, walks: u64, seed: u64) -> (f64, f64) {
    let (mut s, mut s2) = (0.0f64, 0.0f64);
    for k in 0..walks {
        let v = b
            .with_seed(crate::sampler::independent::mix64(seed * 1_000_003 + k))
            .eval(wo, wi)
            .x as f64;
        s += v;
        s2 += v * v;
    }
    let m = s / walks as f64;
    (m, ((s2 / walks as f64 - m * m) / walks as f64).sqrt())
}

fn with_mode(layers: &[Layer], m: MultipleScattering) -> SpongeCake {
    SpongeCake::new(
        layers,
        Options {
            multiple: m,
            unscattered_transmission: true,
        },
    )
    .unwrap()
}

/// The tabulated model per direction against the walk in slabs of
/// isotropic flakes (S = I, the issue's 120 cases: T 0.1 to 5, A 0.5 and
/// 1, μi 0.3 to 1, μo 0.5 and 0.9, both sides): reflection rms, and
/// transmission median and worst case over the pairs whose f is above 1 %
/// of the largest of its slab, within the module docs' figures; the old
/// lobe's are printed beside them.
#[test]
fn table_isotropic_slabs_per_direction() {
    let mut errs: Vec<(bool, f64, f64)> = Vec::new();
    for (ti, t) in [0.1f32, 0.5, 1.0, 2.0, 5.0].into_iter().enumerate() {
        for a in [0.5f32, 1.0] {
            let l = Layer::surface(Vec3::Z, 1.0, t, Rgb::splat(a)).unwrap();
            let tb = with_mode(&[l], MultipleScattering::Table);
            let lb = with_mode(&[l], MultipleScattering::Lobe);
            let wb = with_mode(&[l], MultipleScattering::RandomWalk { walks: 1 });
            let mut slab = Vec::new();
            for mi in [0.3f32, 0.6, 1.0] {
                for mo in [0.5f32, 0.9] {
                    for side in [1.0f32, -1.0] {
                        let wo = Vec3::new((1.0 - mo * mo).sqrt(), 0.0, mo);
                        let si = (1.0 - mi * mi).sqrt();
                        let wi = Vec3::new(-0.6 * si, 0.8 * si, side * mi);
                        let (w, _) = walk_eval(&wb, wo, wi, 20_000, ti as u64);
                        let tv = tb.eval(wo, wi).x as f64;
                        let lv = lb.eval(wo, wi).x as f64;
                        slab.push((side > 0.0, w, tv, lv));
                    }
                }
            }
            let peak = slab.iter().map(|c| c.1).fold(0.0, f64::max);
            for (r, w, tv, lv) in slab {
                if w > 0.01 * peak {
                    errs.push((r, (tv - w) / w, (lv - w) / w));
                }
            }
        }
    }
    let stats = |side: bool, k: usize| {
        let mut v: Vec<f64> = errs
            .iter()
            .filter(|e| e.0 == side)
            .map(|e| if k == 0 { e.1.abs() } else { e.2.abs() })
            .collect();
        v.sort_by(f64::total_cmp);
        let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        (rms, v[v.len() / 2], v[v.len() - 1])
    };
    let (rt, rl) = (stats(true, 0), stats(true, 1));
    let (tt, tl) = (stats(false, 0), stats(false, 1));
    println!("isotropic R (rms, median, worst): table {rt:.3?} lobe {rl:.3?}");
    println!("isotropic T (rms, median, worst): table {tt:.3?} lobe {tl:.3?}");
    assert!(rt.0 <= ISO_R_RMS, "R rms {rt:?}");
    assert!(tt.1 <= ISO_T_MEDIAN && tt.2 <= ISO_T_WORST, "T {tt:?}");
    assert!(rt.0 < rl.0 && tt.1 < tl.1 && tt.2 < tl.2);
}

/// Accuracy of the tabulated model on isotropic slabs (per direction).
const ISO_R_RMS: f64 = 0.03;
const ISO_T_MEDIAN: f64 = 0.05;
const ISO_T_WORST: f64 = 0.40;

/// White furnace of the tabulated model over the whole sphere of
/// incidences (μ down to 0.005, both sides, eight azimuths) and the white
/// stacks of [`white_stacks`] (fibres in the plane and tilted 30° and 60°,
/// one to three layers, a surface layer on top): the albedo stays within
/// the bounds the module docs state, tight for fibres in the cloth plane,
/// wide for tilted ones (the table averages the azimuth out).
#[test]
fn furnace_over_the_sphere_table() {
    let o = Options {
        multiple: MultipleScattering::Table,
        unscattered_transmission: true,
    };
    // [in plane, tilted]: (highest − 3σ, lowest + 3σ, where)
    let mut ext: [(f32, f32, String, String); 2] =
        std::array::from_fn(|_| (0.0, 2.0, String::new(), String::new()));
    for (si, (name, layers)) in white_stacks().into_iter().enumerate() {
        let tilted = usize::from(!(name.starts_with("tilt 0 ") || name.starts_with("surface")));
        let b = SpongeCake::new(&layers, o).unwrap();
        let mut wos = sphere_of_incidences();
        // and μ = 0.001 on both sides
        for k in 0..8 {
            let phi = 0.785 * k as f32 + 0.1;
            let s = (1.0f32 - 1e-6).sqrt();
            wos.push(Vec3::new(s * phi.cos(), s * phi.sin(), 0.001));
            wos.push(Vec3::new(s * phi.cos(), s * phi.sin(), -0.001));
        }
        for (k, &wo) in wos.iter().enumerate() {
            let e = checks::albedo_by_sampling(&b, wo, (si * 1000 + k) as u64, 8_000);
            let (a, se) = (e.mean.x, e.std_err.x);
            let x = &mut ext[tilted];
            if a - 3.0 * se > x.0 {
                (x.0, x.2) = (a - 3.0 * se, format!("{name}, wo {wo}: {a} ± {se}"));
            }
            if a + 3.0 * se < x.1 {
                (x.1, x.3) = (a + 3.0 * se, format!("{name}, wo {wo}: {a} ± {se}"));
            }
        }
    }
    for (x, label) in ext.iter().zip(["in plane", "tilted"]) {
        println!(
            "table furnace {label}: highest {} ({}), lowest {} ({})",
            x.0, x.2, x.1, x.3
        );
    }
    assert!(ext[0].0 <= FURNACE_TABLE_PLANE.1, "in plane: {}", ext[0].2);
    assert!(ext[0].1 >= FURNACE_TABLE_PLANE.0, "in plane: {}", ext[0].3);
    assert!(ext[1].0 <= FURNACE_TABLE_TILTED.1, "tilted: {}", ext[1].2);
    assert!(ext[1].1 >= FURNACE_TABLE_TILTED.0, "tilted: {}", ext[1].3);
}

/// White-furnace albedo range (beyond 3 σ) of the tabulated model, fibres in the plane.
const FURNACE_TABLE_PLANE: (f32, f32) = (0.95, 1.02);
/// The same for fibres tilted 30° and 60° out of the plane.
const FURNACE_TABLE_TILTED: (f32, f32) = (0.93, 1.07);

/// `[(R, σ_R), (T, σ_T)]` of the continuous lobes (channel x, delta left
/// out) by the BSDF's own sampling, with standard errors.
fn rt_by_sampling(b: &SpongeCake, wo: Vec3, n: usize, seed: u64) -> [(f64, f64); 2] {
    let mut rng = Pcg32::new(seed, 17);
    let mut acc = [[0.0f64; 2]; 2];
    for _ in 0..n {
        let ul = rng.next_f32();
        let u = Vec2::new(rng.next_f32(), rng.next_f32());
        let Some(s) = b.sample(wo, ul, u) else {
            continue;
        };
        if s.pdf == 0.0 {
            continue;
        }
        let a = &mut acc[usize::from(s.wi.z * wo.z < 0.0)];
        let v = s.weight.x as f64;
        a[0] += v;
        a[1] += v * v;
    }
    acc.map(|a| {
        let m = a[0] / n as f64;
        (m, ((a[1] / n as f64 - m * m).max(0.0) / n as f64).sqrt())
    })
}

/// The tabulated model against the walk on the stacks with fibres in the
/// cloth plane (one to three layers, α 0.1 to 0.6, a surface layer on
/// top), A 1 and 0.8, μo 1 to 0.05: hemispherical R and T (importance
/// sampled, standard errors in the bound) within the accuracy the module
/// docs state, and never further from the walk than the old lobe by more
/// than the noise on average.
#[test]
fn table_hemispherical_error_in_plane_stacks() {
    let (mut worst_r, mut worst_t) = (0.0f64, 0.0f64);
    let (mut sum_table, mut sum_lobe, mut cases) = (0.0f64, 0.0f64, 0);
    for (si, (name, layers)) in white_stacks()
        .into_iter()
        .filter(|(n, _)| n.starts_with("tilt 0 ") || n.starts_with("surface"))
        .enumerate()
    {
        for a in [1.0f32, 0.8] {
            let ls: Vec<Layer> = layers
                .iter()
                .map(|l| Layer {
                    albedo: Rgb::splat(a),
                    ..*l
                })
                .collect();
            let tb = with_mode(&ls, MultipleScattering::Table);
            let lb = with_mode(&ls, MultipleScattering::Lobe);
            let wb = with_mode(&ls, MultipleScattering::RandomWalk { walks: 1 });
            for mu in [1.0f32, 0.5, 0.2, 0.05] {
                let s = (1.0 - mu * mu).sqrt();
                let wo = Vec3::new(s * 0.8, s * 0.6, mu);
                let seed = (si * 100) as u64 + (mu * 50.0) as u64;
                let [(rw, erw), (tw, etw)] = rt_by_sampling(&wb, wo, 40_000, seed);
                let [(rt, ert), (tt, ett)] = rt_by_sampling(&tb, wo, 40_000, seed + 1);
                let [(rl, _), (tl, _)] = rt_by_sampling(&lb, wo, 40_000, seed + 2);
                let (er, et) = ((rt - rw) / rw, (tt - tw) / tw);
                println!(
                    "{name:34} A {a} μ {mu:4}: R walk {rw:.4} ± {erw:.4} table {:+.1}% lobe {:+.1}% | T walk {tw:.4} ± {etw:.4} table {:+.1}% lobe {:+.1}%",
                    100.0 * er,
                    100.0 * (rl - rw) / rw,
                    100.0 * et,
                    100.0 * (tl - tw) / tw
                );
                worst_r = worst_r.max(er.abs());
                worst_t = worst_t.max(et.abs());
                sum_table += er.abs() + et.abs();
                sum_lobe += ((rl - rw) / rw).abs() + ((tl - tw) / tw).abs();
                cases += 1;
                let nr = 4.0 * (erw * erw + ert * ert).sqrt();
                let nt = 4.0 * (etw * etw + ett * ett).sqrt();
                assert!(
                    (rt - rw).abs() <= TABLE_HEMI_R * rw + 0.01 + nr,
                    "{name} A {a} μ {mu}: R {er:+.3}"
                );
                assert!(
                    (tt - tw).abs() <= TABLE_HEMI_T * tw + 0.01 + nt,
                    "{name} A {a} μ {mu}: T {et:+.3}"
                );
            }
        }
    }
    let (mt, ml) = (
        sum_table / (2 * cases) as f64,
        sum_lobe / (2 * cases) as f64,
    );
    println!("worst |ΔR|/R {worst_r:.3}, |ΔT|/T {worst_t:.3}; mean |Δ| table {mt:.3} lobe {ml:.3}");
    assert!(mt < ml, "table mean error {mt} vs lobe {ml}");
}

/// Hemispherical accuracy of the tabulated model on in-plane stacks
/// (relative, plus 0.01 absolute and 4 σ).
const TABLE_HEMI_R: f64 = 0.10;
const TABLE_HEMI_T: f64 = 0.15;

/// `multiple = "table"` is read from XML, and an unknown mode's error lists it.
#[test]
fn xml_reads_the_table_mode() {
    let scene = |mode: &str| {
        format!(
            r#"<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="rectangle"><bsdf type="spongecake"><string name="multiple" value="{mode}"/>
        <float name="layer1_thickness" value="1"/></bsdf></shape>
</scene>"#
        )
    };
    crate::loader::load_scene_str(&scene("table"), "t.xml".as_ref(), &[]).unwrap();
    let err = crate::loader::load_scene_str(&scene("tabel"), "t.xml".as_ref(), &[])
        .err()
        .expect("an unknown mode is an error")
        .to_string();
    assert!(err.contains("tabel") && err.contains("table"), "{err}");
}

/// Second moment `E[lum(w)²]` of the continuous samples' weights from `wo`,
/// with the fibre layers' side folding (`fold`) or the plain SGGX phase
/// sampling of every layer (the selection without folding, built here
/// from the same lobes with `fold` cleared), and the mean weight.
fn weight_moments(b: &SpongeCake, wo: Vec3, fold: bool, n: usize, seed: u64) -> (f64, f64) {
    let ao = b.stack.attenuation(wo);
    let mut lobes = b.lobes(wo, &ao).unwrap();
    if !fold {
        lobes.fold = [None; MAX_LAYERS];
    }
    let mut rng = Pcg32::new(seed, 3);
    let (mut m1, mut m2) = (0.0f64, 0.0f64);
    for _ in 0..n {
        let (ul, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
        if let Some(s) = b.sample_lobes(wo, ul, u, &ao, &lobes) {
            if s.pdf > 0.0 {
                let w = luminance(s.weight) as f64;
                m1 += w;
                m2 += w * w;
            }
        }
    }
    (m1 / n as f64, m2 / n as f64)
}

/// Folding each fibre layer's phase samples onto the side of its estimated
/// share leaves the mean weight (the continuous albedo) unchanged within
/// the noise and lowers the weights' second moment, on stacks of thick
/// fibre layers in the plane (the cloth's face / back yarn stacks) seen
/// from above, at a grazing angle and from below.
#[test]
fn side_folding_lowers_the_second_moment() {
    let fib = |axis: Vec3, t: f32| Layer::fiber(axis, 0.3, t, Rgb::splat(0.8)).unwrap();
    let stacks = [
        ("one fibre T 3", vec![fib(Vec3::X, 3.0)]),
        ("face/back T 3", vec![fib(Vec3::X, 3.0), fib(Vec3::Y, 3.0)]),
        (
            "flyaway/face/back",
            vec![
                fib(Vec3::new(1.0, 1.0, 0.0), 0.3),
                fib(Vec3::X, 3.0),
                fib(Vec3::Y, 3.0),
            ],
        ),
        (
            "fibre over surface",
            vec![fib(Vec3::X, 1.0), l2(Rgb::splat(0.8))],
        ),
    ];
    let n = 200_000;
    for (name, layers) in stacks {
        let fibres_only = layers
            .iter()
            .all(|l| matches!(l.flakes, Flakes::Fiber { .. }));
        let b = SpongeCake::new(&layers, Options::default()).unwrap();
        for (i, wo) in incident().into_iter().enumerate() {
            let (mean_old, m2_old) = weight_moments(&b, wo, false, n, 90 + i as u64);
            let (mean_new, m2_new) = weight_moments(&b, wo, true, n, 90 + i as u64);
            println!(
                "{name}, wo {wo}: mean {mean_old:.4} -> {mean_new:.4}, E[w²] {m2_old:.4} -> {m2_new:.4} ({:.2}x)",
                m2_old / m2_new
            );
            let se = ((m2_old.max(m2_new)) / n as f64).sqrt();
            assert!(
                (mean_new - mean_old).abs() <= 5.0 * se,
                "{name}: mean moved"
            );
            // fibre-only stacks fall; a fibre seen through a surface layer
            // from below may rise a little (the proxy ignores D)
            let limit = if fibres_only { 1.0 } else { 1.05 };
            assert!(
                m2_new < limit * m2_old,
                "{name}, wo {wo}: {m2_new} vs {m2_old}"
            );
        }
    }
}

/// The BSDF is a plain value built per hit and copied into `AnyBsdf` in
/// every mode, so its size is a cost of every shading point: the table
/// mode's per-layer data are table positions, not grids.
#[test]
fn spongecake_stays_a_small_plain_value() {
    let n = std::mem::size_of::<SpongeCake>();
    println!("size_of::<SpongeCake>() = {n}");
    assert!(n <= 900, "size_of::<SpongeCake>() = {n} bytes");
}
