//! Light through cloth reaches what lies behind it (issue 13): shadow rays
//! pass through a fabric's holes and its unscattered transmission
//! ([`renderer::bsdf::null_transmission`], `path` and `direct` module docs).
//!
//! - **Gauze shadow.** An open plain weave of black yarns (width 0.5, repeat
//!   10) two units above a white floor (ρ = 0.8) under a directional light at
//!   45° (irradiance 1). The floor in its shadow must be `T·L_lit`: `L_lit =
//!   ρ·E·cos 45°/π` (the lit Lambertian floor, by hand) and `T` the cloth's
//!   unscattered transmission along the light, measured independently of the
//!   integrators: rays cast down the light direction through the cloth at
//!   random points, the cloth's BSDF sampled there, and the weight of the
//!   samples that leave along the ray averaged. With `shadow_crossings = 0`
//!   (Mitsuba's `path`) the shadow is black, so the test tells the two apart.
//! - **Area light.** A coloured gauze over a floor under an area light: the
//!   renders with and without shadow rays through the cloth agree within
//!   noise (the consistency test of `fabricgen compare`), and the one with
//!   them has lower error.

use glam::{Vec2, Vec3};
use renderer::bsdf::BsdfFlags;
use renderer::compare::{test_consistency, Criterion, Side};
use renderer::geometry::Ray;
use renderer::image::Image;
use renderer::loader::load_scene_str;
use renderer::math::Pcg32;
use std::path::Path;

const GAUZE: &str = r#"<scene version="3.0.0">
    <integrator type="$integrator"><integer name="shadow_crossings" value="$crossings"/></integrator>
    <sensor type="orthographic">
        <transform name="to_world"><scale x="0.4" y="0.4"/><lookat origin="2, 0, 5" target="2, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/><rfilter type="box"/></film>
    </sensor>
    <emitter type="directional"><vector name="direction" x="1" y="0" z="-1"/><rgb name="irradiance" value="1"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="10"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><translate z="2"/></transform>
        <bsdf type="fabric">
            <string name="draft" value="plain"/>
            <float name="width" value="0.5"/>
            <integer name="repeat_u" value="10"/><integer name="repeat_v" value="10"/>
            <rgb name="albedo" value="0"/>
        </bsdf>
    </shape>
</scene>"#;

fn load(xml: &str, defines: &[(&str, &str)]) -> renderer::scene::Scene {
    let d: Vec<(String, String)> = defines
        .iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
    load_scene_str(xml, Path::new("gauze.xml"), &d)
        .expect("scene loads")
        .scene
}

/// Mean of the red channel of two renders of the same scene (other seeds)
/// and its standard error, from the per-pixel differences (the pixel grid
/// covers whole periods of the weave, so the pattern itself adds none).
fn mean_se(a: &Image, b: &Image) -> (f64, f64) {
    let n = a.pixels.len() as f64;
    let (mut sum, mut var) = (0.0f64, 0.0f64);
    for (p, q) in a.pixels.iter().zip(&b.pixels) {
        sum += (p.x + q.x) as f64;
        var += ((p.x - q.x) as f64).powi(2) / 2.0;
    }
    (sum / (2.0 * n), (var / n / (2.0 * n)).sqrt())
}

/// The cloth's unscattered transmission along the light direction `d`, by
/// casting rays down `d` through the cloth at jittered points of a 200×200
/// grid over the square `|x|, |y| ≤ 0.4` whose shadow the camera sees (the
/// floor `|x − 2|, |y| ≤ 0.4`), and sampling its BSDF there: the mean weight of
/// samples that continue along the ray. Two jitter sets give the mean and,
/// from their per-cell differences, its standard error.
fn measured_transmission(scene: &renderer::scene::Scene, d: Vec3) -> (f64, f64) {
    let (a, b) = (
        transmission_pass(scene, d, 17),
        transmission_pass(scene, d, 18),
    );
    let n = a.len() as f64;
    let mean = (a.iter().sum::<f64>() + b.iter().sum::<f64>()) / (2.0 * n);
    let var = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).powi(2) / 2.0)
        .sum::<f64>()
        / n;
    (mean, (var / (2.0 * n)).sqrt())
}

/// One jittered pass of [`measured_transmission`]: the estimate per grid cell.
fn transmission_pass(scene: &renderer::scene::Scene, d: Vec3, seed: u64) -> Vec<f64> {
    let mut rng = Pcg32::new(seed, 1);
    let (grid, per_ray) = (200, 8);
    let mut means = Vec::with_capacity(grid * grid);
    for cell in 0..grid * grid {
        let (i, j) = ((cell % grid) as f32, (cell / grid) as f32);
        let p = Vec3::new(
            ((i + rng.next_f32()) / grid as f32 - 0.5) * 0.8,
            ((j + rng.next_f32()) / grid as f32 - 0.5) * 0.8,
            2.0,
        );
        let ray = Ray::new(p - d * 1.0, d);
        let si = scene.intersect(&ray).expect("the ray meets the cloth");
        assert!((si.p.z - 2.0).abs() < 1e-4, "hit the cloth, not {:?}", si.p);
        let m = &scene.materials[scene.shape_info[si.shape as usize].material as usize];
        let bsdf = m.bsdf(&si, -d);
        let mut sum = 0.0f64;
        for _ in 0..per_ray {
            let u = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
            if let Some(s) = bsdf.sample(-d, u.0, u.1) {
                let straight = s.wi.dot(d) > 1.0 - 1e-6;
                if straight && s.lobe.has(BsdfFlags::DELTA) {
                    sum += s.weight.x as f64;
                }
            }
        }
        means.push(sum / per_ray as f64);
    }
    means
}

#[test]
fn gauze_shadow_is_the_measured_transmission_times_the_lit_floor() {
    let d = Vec3::new(1.0, 0.0, -1.0).normalize();
    let lit = 0.8 * std::f64::consts::FRAC_1_SQRT_2 / std::f64::consts::PI;
    let (t, t_se) = measured_transmission(
        &load(GAUZE, &[("integrator", "path"), ("crossings", "16")]),
        d,
    );
    // An open weave: the holes alone pass (1 − 0.5)² = 25 % of the cells.
    assert!(t > 0.2 && t < 0.5, "T = {t}");
    for integrator in ["path", "direct"] {
        let scene = load(GAUZE, &[("integrator", integrator), ("crossings", "16")]);
        let (m, se) = mean_se(
            &renderer::render::render(&scene, 16, 3, &|_| {}),
            &renderer::render::render(&scene, 16, 4, &|_| {}),
        );
        let expected = t * lit;
        let tol = 4.0 * (se * se + (t_se * lit).powi(2)).sqrt();
        println!(
            "{integrator}: floor in shadow {m:.5} ± {se:.5}, T·L_lit = {t:.4}·{lit:.5} = {expected:.5} ± {:.5}",
            t_se * lit
        );
        assert!(
            (m - expected).abs() < tol,
            "{integrator}: {m} vs {expected} ± {tol}"
        );
        // Mitsuba's path: the cloth is an occluder and the shadow is black.
        let opaque = load(GAUZE, &[("integrator", integrator), ("crossings", "0")]);
        let black = renderer::render::render(&opaque, 4, 3, &|_| {});
        let (m0, _) = mean_se(&black, &black);
        assert_eq!(m0, 0.0, "{integrator} with shadow_crossings = 0");
        assert!((m0 - expected).abs() > tol);
    }
}

const AREA: &str = r#"<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="6"/><integer name="shadow_crossings" value="$crossings"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, -3.5, 3" target="0, 0, 0.4" up="0, 0, 1"/></transform>
        <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="36"/></film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="180"/><translate z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="12"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.9"/><translate z="1"/></transform>
        <bsdf type="fabric">
            <string name="draft" value="plain"/>
            <float name="width" value="0.6"/>
            <float name="thickness" value="0.7"/>
            <integer name="repeat_u" value="12"/><integer name="repeat_v" value="12"/>
            <rgb name="albedo" value="0.8, 0.4, 0.2"/>
        </bsdf>
    </shape>
</scene>"#;

#[test]
fn area_light_through_cloth_same_image_less_noise() {
    let through = load(AREA, &[("crossings", "16")]);
    let opaque = load(AREA, &[("crossings", "0")]);
    let spp = 16;
    let a: Vec<Image> = [1, 2]
        .iter()
        .map(|&s| renderer::render::render(&through, spp, s, &|_| {}))
        .collect();
    let b: Vec<Image> = [3, 4]
        .iter()
        .map(|&s| renderer::render::render(&opaque, spp, s, &|_| {}))
        .collect();
    let criterion = Criterion {
        alpha: 1e-3,
        tolerance: 0.01,
        max_error_ratio: 1.0,
        min_block: 8,
    };
    let c = test_consistency(
        Side::pair(&a[0], &a[1], spp as f64),
        Side::pair(&b[0], &b[1], spp as f64),
        &criterion,
    )
    .unwrap();
    let r = c.error_ratio.unwrap();
    println!(
        "bias {:+.3}% {:+.3}% {:+.3}%, error ratio (through / opaque) {:.3} ± {:.1}%",
        c.bias.channels[0].relative() * 100.0,
        c.bias.channels[1].relative() * 100.0,
        c.bias.channels[2].relative() * 100.0,
        r.ratio,
        r.log_sigma * 100.0
    );
    assert!(c.significant.is_empty(), "{:?}", c.reasons());
    assert!(r.ratio < 0.9, "error ratio {}", r.ratio);
}
