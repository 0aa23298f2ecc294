//! The fabric material: layers follow the model, gaps and holes, per-yarn
//! colours, the BSDF suite on BSDFs built at random points, and the loader.

use super::*;
use crate::bsdf::testing::checks;
use crate::bsdf::testing::chi2::Chi2Test;
use crate::bsdf::Bsdf;
use crate::bsdf::Material;
use crate::math::Pcg32;
use fabric::woven::{presets, SystemParams, YarnParams};
use fabric::Draft;

fn material(draft: &str, yp: YarnParams) -> FabricMaterial {
    let d = Draft::parse_spec(draft).unwrap();
    FabricMaterial {
        model: WovenModel::new(&d, &yp).unwrap(),
        uv_scale: Vec2::ONE,
        uv_offset: Vec2::ZERO,
        optics: [
            SystemOptics {
                albedo: Texture::Constant(Rgb::new(0.9, 0.3, 0.2)),
                alpha: 0.3,
                thickness: 2.0,
            },
            SystemOptics {
                albedo: Texture::Constant(Rgb::new(0.2, 0.4, 0.9)),
                alpha: 0.5,
                thickness: 1.0,
            },
        ],
        yarn_colors: None,
        albedo_exponent: 1.0,
        flyaway: FlyawayOptics {
            alpha: 0.2,
            thickness: 1.0,
            albedo: None,
        },
        options: Options::default(),
        diffuse: None,
        reflectance: None,
    }
}

fn twill() -> FabricMaterial {
    let mut yp = YarnParams::symmetric(presets::three_ply_yarn());
    yp.repeats_u = 4;
    yp.repeats_v = 4;
    yp.flyaway.density = 0.5;
    yp.flyaway.fibre_width = 0.3;
    material("twill 2/2 Z", yp)
}

fn uv(rng: &mut Pcg32) -> Vec2 {
    Vec2::new(rng.next_f32(), rng.next_f32())
}

/// The fibre axis and roughness of a fibre-like layer, read back from its
/// projected areas (`S = I + (α² − 1) t tᵀ`: `I − S` is along `t tᵀ`, and
/// `σ(t) = α`).
fn fibre_of(layer: &Layer) -> (Vec3, f32) {
    let g = layer.sggx();
    let e = [Vec3::X, Vec3::Y, Vec3::Z];
    let s2 = |w: Vec3| g.sigma(w).powi(2);
    let entry = |i: usize, j: usize| {
        if i == j {
            s2(e[i])
        } else {
            s2((e[i] + e[j]).normalize()) - 0.5 * (s2(e[i]) + s2(e[j]))
        }
    };
    let col = |j: usize| Vec3::new(-entry(0, j), -entry(1, j), -entry(2, j)) + e[j];
    let t = (0..3)
        .map(col)
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap()
        .normalize();
    (t, g.sigma(t))
}

/// The layers follow the draft and the optics, not the model's own calls:
/// near every cell centre of a 2/2 twill (single-ply cotton yarn, W = 0.9,
/// no flyaways) the top layer is the system the draft text puts up there
/// (`Draft::warp_up`), the second the other one (the back), each with that
/// system's α, T and albedo as given to the material, its fibre running
/// along its system's direction (a warp along ±y, a weft along ±x, within
/// the 30° twist and the yarn's tilt).
#[test]
fn layers_follow_the_draft_and_the_optics() {
    let mut yp = YarnParams::symmetric(presets::cotton_yarn());
    yp.repeats_u = 3;
    yp.repeats_v = 3;
    let m = material("twill 2/2 Z", yp);
    let d = Draft::parse_spec("twill 2/2 Z").unwrap();
    let optics = |warp: bool| {
        if warp {
            (0.3, 2.0, Rgb::new(0.9, 0.3, 0.2))
        } else {
            (0.5, 1.0, Rgb::new(0.2, 0.4, 0.9))
        }
    };
    let cells = Vec2::new(12.0, 12.0); // 3 repeats of 4 × 4
    let mut rng = Pcg32::new(7, 1);
    let mut checked = 0;
    for _ in 0..3000 {
        let (ci, cj) = (
            (rng.next_f32() * 12.0) as i64,
            (rng.next_f32() * 12.0) as i64,
        );
        let f = Vec2::new(0.4 + 0.2 * rng.next_f32(), 0.4 + 0.2 * rng.next_f32());
        let p = (Vec2::new(ci as f32, cj as f32) + f) / cells;
        let (layers, n) = m.layers(p).unwrap();
        assert_eq!(n, 2, "face and back at a cell centre ({ci}, {cj})");
        let up = d.warp_up(ci, cj);
        for (layer, warp) in layers[..2].iter().zip([up, !up]) {
            let (alpha, t, a) = optics(warp);
            let (axis, got_alpha) = fibre_of(layer);
            assert!(
                (got_alpha - alpha).abs() < 1e-3,
                "α {got_alpha} for {alpha}"
            );
            assert_eq!(layer.thickness(), t);
            assert!((layer.albedo() - a).abs().max_element() < 1e-6);
            let (along, across) = if warp {
                (axis.y, axis.x)
            } else {
                (axis.x, axis.y)
            };
            assert!(
                along.abs() > across.abs() && along.abs() > axis.z.abs(),
                "cell ({ci}, {cj}), warp {warp}: axis {axis}"
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 3000);
}

/// A hole (W = 0.5: gaps in both layers) transmits everything, unscattered.
#[test]
fn holes_are_delta_transmission_of_weight_one() {
    let yp = YarnParams::symmetric(SystemParams {
        width: 0.5,
        ..SystemParams::default()
    });
    let m = material("plain", yp);
    // cell corner: between warp and weft yarns
    let p = Vec2::new(0.02, 0.02);
    let q = m.model.query(p);
    assert!(q.is_hole());
    let mut with_diffuse = m.clone();
    with_diffuse.diffuse = Some(DiffuseOptics {
        reflectance: Rgb::splat(0.3),
        transmittance: Rgb::splat(0.1),
        normal_weight: 0.5,
    });
    assert!(
        with_diffuse.bsdf(p).unwrap().diffuse.is_none(),
        "no diffuse lobe in a hole"
    );
    // only the delta transmission: no smooth lobe for an emitter sample
    assert_eq!(
        m.bsdf(p).unwrap().flags(),
        BsdfFlagsAlias::DELTA_TRANSMISSION
    );
    let b = m.bsdf(p).unwrap().cake;
    let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
    assert_eq!(b.transmittance(wo), 1.0);
    assert_eq!(b.eval(wo, -wo), Rgb::ZERO);
    let s = b.sample(wo, 0.5, Vec2::new(0.3, 0.3)).unwrap();
    assert_eq!(s.wi, -wo);
    assert_eq!(s.weight, Rgb::ONE);
    assert!(s.lobe.has(BsdfFlagsAlias::DELTA_TRANSMISSION));
    // and in a face gap only the back yarn is there
    let mut rng = Pcg32::new(3, 3);
    let mut seen = 0;
    for _ in 0..2000 {
        let p = uv(&mut rng);
        let q = m.model.query(p);
        if q.front.is_none() && q.back.is_some() {
            assert_eq!(m.layers(p).unwrap().1, 1);
            seen += 1;
        }
    }
    assert!(seen > 10);
}

use crate::bsdf::BsdfFlags as BsdfFlagsAlias;

/// `albedo = "yarn"`: each layer takes its thread's colour.
#[test]
fn per_yarn_colours() {
    let mut m = twill();
    m.model = WovenModel::new(
        &Draft::parse_spec("twill 2/2 Z").unwrap(),
        &YarnParams::new(),
    )
    .unwrap();
    let warp: Vec<Rgb> = (0..4).map(|i| Rgb::new(0.1 * i as f32, 0.5, 0.5)).collect();
    let weft: Vec<Rgb> = (0..4).map(|i| Rgb::new(0.5, 0.1 * i as f32, 0.5)).collect();
    m.yarn_colors = Some([warp.clone(), weft.clone()]);
    let mut rng = Pcg32::new(5, 5);
    for _ in 0..500 {
        let p = uv(&mut rng);
        let q = m.model.query(p);
        let (layers, _) = m.layers(p).unwrap();
        let y = q.front.unwrap();
        let want = match y.yarn.system {
            System::Warp => warp[y.yarn.index as usize],
            System::Weft => weft[y.yarn.index as usize],
        };
        assert_eq!(layers[0].albedo(), want);
    }
}

/// The BSDF suite on BSDFs built at random points of a 3-ply twill with
/// flyaways, with the yarn diffuse lobe: chi-square of sample against pdf, eval/pdf/sample consistency,
/// reciprocity, no NaN at grazing angles, energy ≤ 1.
#[test]
fn built_bsdfs_pass_the_bsdf_suite() {
    let mut m = twill();
    m.diffuse = Some(DiffuseOptics {
        reflectance: Rgb::new(0.15, 0.1, 0.05),
        transmittance: Rgb::new(0.05, 0.04, 0.02),
        normal_weight: 0.5,
    });
    let mut rng = Pcg32::new(11, 2);
    let wos = [
        Vec3::new(0.3, 0.1, 0.9).normalize(),
        Vec3::new(-0.5, 0.6, -0.4).normalize(),
    ];
    const TESTS: usize = 8;
    let mut built = 0;
    while built < TESTS / 2 {
        let p = uv(&mut rng);
        let b = m.bsdf(p).unwrap();
        if b.cake.layers().len() < 2 {
            continue; // the interesting points have two or three layers
        }
        for (j, &wo) in wos.iter().enumerate() {
            let r = Chi2Test::new(200_000, 300 + (2 * built + j) as u64).run(&b, wo);
            assert!(r.passes(0.01, TESTS), "uv {p}, wo {wo}: {r:?}");
            checks::check_consistency(&b, wo, 17, 2000, 2e-4).unwrap();
            checks::check_energy(&b, wo, 19, 20_000).unwrap();
        }
        checks::check_reciprocity(&b, 23, 5000, 1e-4, 1e-6).unwrap();
        checks::check_finite(&b).unwrap();
        built += 1;
    }
}

fn load(body: &str) -> Result<crate::loader::LoadedScene, crate::error::SceneError> {
    let xml = format!(
        r#"<scene version="3.0.0">{body}<shape type="rectangle"><ref id="m"/></shape>
        <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor></scene>"#
    );
    crate::loader::load_scene_str(&xml, std::path::Path::new("virtual/test.xml"), &[])
}

#[test]
fn loader_builds_spongecake_and_fabric() {
    let s = load(
        r#"<bsdf type="spongecake" id="m">
            <string name="multiple" value="walk"/><integer name="walks" value="2"/>
            <string name="layer1_flakes" value="fiber"/><vector name="layer1_axis" x="0" y="1" z="0"/>
            <float name="layer1_alpha" value="0.4"/><float name="layer1_thickness" value="1.5"/><rgb name="layer1_albedo" value="0.7"/>
            <string name="layer2_flakes" value="surface"/><float name="layer2_alpha" value="1"/><float name="layer2_thickness" value="0.5"/>
        </bsdf>"#,
    )
    .unwrap();
    let Material::SpongeCake(b) = &s.scene.materials[0] else {
        panic!("not a spongecake")
    };
    assert_eq!(b.layers().len(), 2);
    assert_eq!(
        b.layers()[0],
        Layer::fiber(Vec3::Y, 0.4, 1.5, Rgb::splat(0.7)).unwrap()
    );
    assert_eq!(
        b.options().multiple,
        crate::bsdf::spongecake::MultipleScattering::RandomWalk { walks: 2 }
    );

    let s = load(
        r#"<bsdf type="fabric" id="m">
            <string name="draft" value="satin 5/2"/><string name="preset" value="three-ply"/>
            <integer name="repeat_u" value="20"/><integer name="repeat_v" value="10"/>
            <rgb name="warp_albedo" value="0.8, 0.1, 0.1"/><float name="weft_alpha" value="0.5"/>
            <float name="flyaway_density" value="0.3"/><float name="psi" value="-20"/>
        </bsdf>"#,
    )
    .unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    assert_eq!(f.model.repeats(), (20, 10));
    assert_eq!(f.optics[1].alpha, 0.5);
    assert_eq!(f.optics[0].alpha, 0.3);
}

#[test]
fn loader_rejects_bad_parameters_with_their_location() {
    for (body, needle) in [
        (
            r#"<bsdf type="fabric" id="m"><float name="alpah" value="0.3"/></bsdf>"#,
            "alpah",
        ),
        (
            r#"<bsdf type="fabric" id="m"><float name="weft_alpha" value="1.5"/></bsdf>"#,
            "weft_alpha",
        ),
        (
            r#"<bsdf type="fabric" id="m"><float name="warp_u_max" value="95"/></bsdf>"#,
            "u_max",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="draft" value="twill 9/Q"/></bsdf>"#,
            "draft",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="draft" value="missing.wif"/></bsdf>"#,
            "missing.wif",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="albedo" value="yarn"/></bsdf>"#,
            "colour",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="preset" value="linen"/></bsdf>"#,
            "preset",
        ),
        (
            r#"<bsdf type="fabric" id="m"><integer name="plies" value="9"/></bsdf>"#,
            "plies",
        ),
        (
            r#"<bsdf type="spongecake" id="m"><float name="layer1_alpha" value="0"/></bsdf>"#,
            "layer1_alpha",
        ),
        (
            r#"<bsdf type="spongecake" id="m"><float name="layer1_thickness" value="-1"/></bsdf>"#,
            "layer1_thickness",
        ),
        (
            r#"<bsdf type="spongecake" id="m"><string name="multiple" value="many"/></bsdf>"#,
            "multiple",
        ),
        (r#"<bsdf type="spongecake" id="m"></bsdf>"#, "layer1"),
        (
            r#"<bsdf type="fabric" id="m"><rgb name="diffuse_reflectance" value="0.6"/><rgb name="diffuse_transmittance" value="0.5"/></bsdf>"#,
            "diffuse_reflectance + diffuse_transmittance",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="multiple" value="asggx"/></bsdf>"#,
            "ms_thickness",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="albedo_mode" value="colour"/></bsdf>"#,
            "albedo_mode",
        ),
        (
            r#"<bsdf type="fabric" id="m"><string name="albedo_mode" value="reflectance"/><float name="albedo_exponent" value="0.5"/></bsdf>"#,
            "albedo_exponent",
        ),
    ] {
        let e = match load(body) {
            Ok(_) => panic!("{body} loaded"),
            Err(e) => e,
        };
        let msg = format!("{e} {e:?}");
        assert!(msg.contains(needle), "{body}: {msg}");
        let loc = e.location().expect("a location");
        assert!(loc.line >= 1, "{loc:?}");
    }
}

/// `warp_u_max_list` / `weft_u_max_list` reach the model (a listed end's
/// fibres tilt by its own u_max at the float end) and bad lists are errors
/// naming the parameter, the entry and what was expected, at their line.
#[test]
fn loader_reads_per_yarn_u_max_lists() {
    let s = load(
        r#"<bsdf type="fabric" id="m"><string name="draft" value="basket 2"/>
            <float name="psi" value="0"/>
            <string name="warp_u_max_list" value="10, 10 40 40"/></bsdf>"#,
    )
    .unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    // basket 2: warp floats of 2 picks; at the float end (a = ±1) the
    // spine's inclination is the end's u_max, |t_z| = sin u_max on the axis
    for (end, deg) in [(0u32, 10f32), (1, 10.0), (2, 40.0), (3, 40.0)] {
        let tilt = (0..4)
            .filter_map(|p| {
                let q = f.model.query_xy(f64::from(end) + 0.5, f64::from(p) + 1e-4);
                [q.front, q.back]
                    .into_iter()
                    .flatten()
                    .find(|l| l.yarn.system == fabric::woven::System::Warp && l.yarn.index == end)
            })
            .map(|l| l.tangent.z.abs())
            .fold(0.0f32, f32::max);
        assert!(
            (tilt - deg.to_radians().sin()).abs() < 2e-3,
            "end {end}: {tilt}"
        );
    }
    for (list, needle) in [
        ("10 40 40", "does not divide the draft's 4 warp ends"),
        ("10 x", "a number at entry 2"),
        ("10 90", "degrees in [0, 90) at entry 2"),
        (" , ", "at least one number"),
    ] {
        let body = format!(
            r#"<bsdf type="fabric" id="m"><string name="draft" value="basket 2"/>
            <string name="warp_u_max_list" value="{list}"/></bsdf>"#
        );
        let e = match load(&body) {
            Ok(_) => panic!("{list} loaded"),
            Err(e) => e,
        };
        let msg = format!("{e}");
        assert!(msg.contains(needle), "{list}: {msg}");
        assert_eq!(e.location().expect("a location").line, 2, "{list}: {msg}");
    }
}

/// `draft` names a WIF file beside the scene and `albedo = "yarn"` takes its
/// colour table; `to_uv` scales the pattern (a rotation is rejected).
#[test]
fn loader_reads_wif_colours_and_to_uv() {
    let dir = std::env::temp_dir().join(format!("fabricgen-fabric-wif-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut d = Draft::parse_spec("twill 2/2 Z").unwrap();
    d.warp.colors = Some(vec![
        [0.8, 0.1, 0.1],
        [0.1, 0.8, 0.1],
        [0.1, 0.1, 0.8],
        [0.5, 0.5, 0.5],
    ]);
    d.weft.colors = Some(vec![[0.9, 0.9, 0.2]; 4]);
    fabric::wif::write_file(&dir.join("twill.wif"), &d).unwrap();
    let scene = |bsdf: &str| {
        format!(
            r#"<scene version="3.0.0">{bsdf}<shape type="rectangle"><ref id="m"/></shape>
            <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor></scene>"#
        )
    };
    let path = dir.join("scene.xml");
    std::fs::write(
        &path,
        scene(
            r#"<bsdf type="fabric" id="m"><string name="draft" value="twill.wif"/><string name="albedo" value="yarn"/>
            <transform name="to_uv"><scale x="3" y="2"/></transform></bsdf>"#,
        ),
    )
    .unwrap();
    let s = crate::loader::load_scene(&path, &[]).unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    let c = f.yarn_colors.as_ref().expect("colours from the WIF");
    assert_eq!(c[0].len(), 4);
    assert!(
        (c[0][0] - Rgb::new(0.8, 0.1, 0.1)).abs().max_element() < 1e-2,
        "{:?}",
        c[0][0]
    );
    assert_eq!(f.uv_scale, Vec2::new(3.0, 2.0));
    // every face layer takes its thread's colour
    let mut rng = Pcg32::new(9, 9);
    for _ in 0..200 {
        let p = uv(&mut rng);
        let Some(y) = f.model.query(p * f.uv_scale).front else {
            continue; // a gap (W = 0.9)
        };
        let want = c[if y.yarn.system == System::Warp { 0 } else { 1 }][y.yarn.index as usize];
        assert_eq!(f.layers(p).unwrap().0[0].albedo(), want);
    }
    std::fs::write(
        &path,
        scene(r#"<bsdf type="fabric" id="m"><transform name="to_uv"><rotate z="1" angle="30"/></transform></bsdf>"#),
    )
    .unwrap();
    let e = crate::loader::load_scene(&path, &[])
        .err()
        .expect("rotation rejected");
    assert!(e.to_string().contains("to_uv"), "{e}");
}

/// The inverse of a known curve: `R⁻¹(R(k)) = k`, clamps at both ends, and a
/// curve with a dip is made non-decreasing.
#[test]
fn reflectance_map_inverts_a_known_curve() {
    // the shape of measured curves: linear at small k, steeper towards k = 1
    let r = |k: f32| 0.01 + 0.4 * k + 0.45 * k * k * k;
    let curve = std::array::from_fn(|j| r(reflectance::curve_k(j)));
    let map = ReflectanceMap::from_curve(curve);
    for i in 1..100 {
        let k = i as f32 / 100.0;
        let back = map.apply(Rgb::splat(r(k))).x;
        // chords of R between the curve's points: ≤ h²R''/8 in R, over R' ≥ 0.4 in k
        assert!((back - k).abs() < 4e-3, "k {k}: {back}");
    }
    assert_eq!(map.apply(Rgb::splat(0.005)), Rgb::ZERO);
    // above R(1) = 0.86: the brightest the weave can be (to the table's step)
    assert!(map.apply(Rgb::splat(0.9)).min_element() > 0.999);
    // a colour brighter than R(1) = 0.86 keeps its hue: what it reflects is
    // the colour scaled as a whole, never clipped per channel
    let pink = Rgb::new(0.95, 0.66, 0.72);
    let k = map.apply(pink);
    let reflected = Rgb::new(r(k.x), r(k.y), r(k.z));
    let ratio = reflected / pink;
    assert!((ratio.x - 0.86 / 0.95).abs() < 5e-3, "{reflected}");
    assert!(
        (ratio.max_element() - ratio.min_element()) < 1e-2,
        "{reflected} for {pink}"
    );
    let mut dip = curve;
    dip[5] = 0.0;
    let m2 = ReflectanceMap::from_curve(dip);
    assert!(m2.curve.windows(2).all(|w| w[0] <= w[1]));
}

/// In reflectance mode the cloth reflects the colour it was given: an
/// independent estimate (other seed, 4x the samples) of the bihemispherical
/// reflectance matches the target within 6 %, for a mid grey, a dark navy and
/// per-system colours; in the default mode the same albedo reflects far less.
#[test]
fn reflectance_mode_reflects_the_given_colour() {
    let mut m = twill();
    let map = ReflectanceMap::measure(&m);
    eprintln!("measured R(k_j), k_j = j/16: {:?}", map.curve);
    assert!(
        map.curve[0] < 0.01 && map.curve[reflectance::CURVE - 1] > 0.3,
        "{:?}",
        map.curve
    );
    m.reflectance = Some(map);
    let navy = Rgb::new(0.0137, 0.0232, 0.0578);
    for (warp, weft) in [(Rgb::splat(0.25), Rgb::splat(0.25)), (navy, navy)] {
        m.optics[0].albedo = Texture::Constant(warp);
        m.optics[1].albedo = Texture::Constant(weft);
        let got = reflectance::reflectance(&m, 77, 4 * reflectance::SAMPLES);
        for c in 0..3 {
            let want = warp[c];
            assert!(
                (got[c] - want).abs() < 0.06 * want,
                "channel {c}: {got} for {want}"
            );
        }
    }
    // mixed colours: the reflectance is the area-weighted mix of both systems
    m.optics[0].albedo = Texture::Constant(Rgb::splat(0.1));
    m.optics[1].albedo = Texture::Constant(Rgb::splat(0.3));
    let mixed = reflectance::reflectance(&m, 78, 4 * reflectance::SAMPLES).x;
    assert!(mixed > 0.12 && mixed < 0.28, "{mixed}");
    // the test can fail: taken as k_s, a grey 0.25 reflects much less than 0.25
    let mut single = twill();
    single.optics[0].albedo = Texture::Constant(Rgb::splat(0.25));
    single.optics[1].albedo = Texture::Constant(Rgb::splat(0.25));
    let dark = reflectance::reflectance(&single, 77, 4 * reflectance::SAMPLES).x;
    eprintln!("albedo_mode single: k_s = 0.25 reflects {dark}");
    assert!(
        dark < 0.8 * 0.25,
        "single-scattering albedo 0.25 reflects {dark}"
    );
}

/// `albedo_mode="reflectance"` is read by the loader and builds the map.
#[test]
fn loader_reads_albedo_mode() {
    let s = load(
        r#"<bsdf type="fabric" id="m"><string name="albedo_mode" value="reflectance"/><rgb name="albedo" value="0.05, 0.05, 0.2"/></bsdf>"#,
    )
    .unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    let map = f.reflectance.as_ref().expect("a reflectance map");
    assert!(
        map.apply(Rgb::splat(0.05)).x > 0.05,
        "dark colours need a larger k_s"
    );
    let s = load(r#"<bsdf type="fabric" id="m"/>"#).unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    assert!(f.reflectance.is_none());
}

/// The albedo map colours the diffuse lobe: with a checkerboard albedo of
/// two colours, the lobe's `k_dR` and `k_dT` are `diffuse_reflectance` and
/// `diffuse_transmittance` times one of the two colours at every covered
/// point, both colours occur, and holes have no lobe.
#[test]
fn albedo_map_colours_the_diffuse_lobe() {
    let s = load(
        r#"<bsdf type="fabric" id="m"><integer name="repeat_u" value="8"/><integer name="repeat_v" value="8"/>
            <texture name="albedo" type="checkerboard"><rgb name="color0" value="0.9, 0.2, 0.1"/><rgb name="color1" value="0.1, 0.3, 0.8"/></texture>
            <rgb name="diffuse_reflectance" value="0.5"/><rgb name="diffuse_transmittance" value="0.25"/></bsdf>"#,
    )
    .unwrap();
    let Material::Fabric(f) = &s.scene.materials[0] else {
        panic!("not a fabric")
    };
    let colours = [Rgb::new(0.9, 0.2, 0.1), Rgb::new(0.1, 0.3, 0.8)];
    let mut seen = [0, 0];
    let mut rng = Pcg32::new(3, 4);
    for _ in 0..500 {
        let p = uv(&mut rng);
        let Some(d) = f.bsdf(p).unwrap().diffuse else {
            continue;
        };
        let k = colours
            .iter()
            .position(|&c| (d.reflectance - 0.5 * c).abs().max_element() < 1e-6)
            .unwrap_or_else(|| panic!("k_dR {} at {p} is neither colour", d.reflectance));
        assert!((d.transmittance - 0.25 * colours[k]).abs().max_element() < 1e-6);
        seen[k] += 1;
    }
    assert!(seen[0] > 100 && seen[1] > 100, "{seen:?}");
}

/// The shadow rays' shortcut (`FabricMaterial::null_transmission`, no BSDF
/// built) gives, bit for bit, what the BSDF built at the same hit reports
/// (`AnyBsdf::null_transmission`), on sheared and mirrored frames, with and
/// without the delta lobe, holes and flyaways included.
#[test]
fn null_transmission_shortcut_matches_the_built_bsdf() {
    use crate::geometry::SurfaceInteraction;
    use crate::math::Frame;
    let open = YarnParams::symmetric(SystemParams {
        width: 0.6,
        ..SystemParams::default()
    });
    let mut no_delta = twill();
    no_delta.options.unscattered_transmission = false;
    let mut rng = Pcg32::new(11, 5);
    let (mut holes, mut nonzero, mut zero) = (0, 0, 0);
    for m in [twill(), material("plain", open), no_delta] {
        let mat = Material::Fabric(m.clone());
        for i in 0..4000 {
            let n = sphere_dir(&mut rng);
            let frame = Frame::from_normal(n);
            // a sheared, sometimes mirrored UV parameterisation
            let mirror = if i % 3 == 0 { -1.0 } else { 1.0 };
            let si = SurfaceInteraction {
                p: Vec3::ZERO,
                t: 1.0,
                n,
                sh_frame: frame,
                uv: uv(&mut rng),
                dp_du: frame.s * 1.7 + frame.t * 0.4,
                dp_dv: frame.t * 0.8 * mirror,
                tangent_sign: 0.0,
                shape: 0,
                prim: 0,
            };
            let wo = sphere_dir(&mut rng);
            let want = match m.at(&si) {
                b @ crate::bsdf::AnyBsdf::Fabric(_) => b.null_transmission(frame.to_local(wo)),
                _ => panic!("fabric builds a fabric BSDF"),
            };
            let got = m.null_transmission(&si, wo);
            assert_eq!(got, want, "uv {} wo {wo}", si.uv);
            assert_eq!(mat.null_transmission(&si, wo), want);
            if m.model.query(si.uv).is_hole() {
                holes += 1;
            }
            if want == Rgb::ZERO {
                zero += 1;
            } else {
                nonzero += 1;
            }
        }
    }
    assert!(
        holes > 50 && nonzero > 1000 && zero > 4000,
        "{holes} {nonzero} {zero}"
    );
}

fn sphere_dir(rng: &mut Pcg32) -> Vec3 {
    let z = 2.0 * rng.next_f32() - 1.0;
    let phi = std::f32::consts::TAU * rng.next_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}
