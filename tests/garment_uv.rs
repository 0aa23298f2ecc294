//! The woven material on garment UVs (issue 13): the glTF tangent's sign sets
//! the handedness of the weave, and stretched or sheared UVs are followed
//! through the UV-to-surface Jacobian ([`renderer::bsdf::fabric::uv_frame`]).
//!
//! The meshes are GLB files built here (quads with positions, normals +z,
//! UVs and tangents), loaded through `<shape type="gltf">`; the BSDF is the
//! one the material builds at a ray's hit.
//!
//! - **Mirrored island.** Quad A has `uv = (x, y)`, tangent `(+x, w = +1)`;
//!   quad B, beside it, has `uv = (x − 2, 1 − y)`, tangent `(+x, w = −1)`: the
//!   point of B with a given UV is the mirror image (`y → 1 − y`) of A's. The
//!   cloth there is the mirror image of A's, so by symmetry alone
//!   `f_B(ωo, ωi) = f_A(Mωo, Mωi)`, `M = diag(1, −1, 1)` (twill line, ply
//!   helix, twist and flyaways mirrored together). Reading B as if it were
//!   not mirrored (`f_B(ωo, ωi) = f_A(ωo, ωi)`) fails the same comparison,
//!   which shows the test can fail.
//! - **Stretched and sheared patch.** On a mesh, a warp end occupies a
//!   constant `u` and a weft pick a constant `v` (the model's definition),
//!   so on the surface a warp's fibre (ψ = 0, at its axis) runs along
//!   `∂P/∂v` and a weft's along `∂P/∂u`, in the plane. Heights are in cells
//!   of side `ℓ = √(cell area)` (the documented convention), so with
//!   `repeat_u = 2·repeat_v` on a square patch (cells `1/40 × 1/20`) the
//!   slope of a weft fibre is `ℓ/(1/40) = √2` times, and of a warp
//!   `ℓ/(1/20) = 1/√2` times, that on a `1 × 0.5` patch with the same UVs,
//!   where the cells are square. These expectations come from the mesh
//!   geometry alone.

#[path = "common/glb.rs"]
mod glb;

use glam::{Vec2, Vec3, Vec4};
use renderer::bsdf::{AnyBsdf, Bsdf, BsdfPlugin, Material};
use renderer::geometry::Ray;
use renderer::loader::load_scene_str;
use renderer::math::Pcg32;
use renderer::scene::Scene;
use std::path::PathBuf;

/// A quad: corners counter-clockwise seen from +z, their UVs, one tangent.
struct Quad {
    p: [Vec3; 4],
    uv: [Vec2; 4],
    tangent: Vec4,
}

/// A GLB of one mesh holding `quads` (normals +z).
fn quads_glb(quads: &[Quad]) -> Vec<u8> {
    let n = quads.len() * 4;
    let mut bin: Vec<u8> = Vec::new();
    let put = |v: f32, bin: &mut Vec<u8>| bin.extend(v.to_le_bytes());
    for q in quads {
        q.p.iter()
            .for_each(|p| p.to_array().iter().for_each(|&x| put(x, &mut bin)));
    }
    for _ in 0..n {
        [0.0, 0.0, 1.0].iter().for_each(|&x| put(x, &mut bin));
    }
    for q in quads {
        q.uv.iter()
            .for_each(|t| t.to_array().iter().for_each(|&x| put(x, &mut bin)));
    }
    for q in quads {
        for _ in 0..4 {
            q.tangent.to_array().iter().for_each(|&x| put(x, &mut bin));
        }
    }
    for k in 0..quads.len() as u16 {
        [0u16, 1, 2, 0, 2, 3]
            .iter()
            .for_each(|i| bin.extend((i + 4 * k).to_le_bytes()));
    }
    let (p, nrm, uv, tan) = (0, 12 * n, 24 * n, 32 * n);
    let idx = 48 * n;
    let (lo, hi) = quads.iter().flat_map(|q| q.p).fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    );
    let json = format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"name": "Cloth", "mesh": 0}}],
  "meshes": [{{"name": "Cloth", "primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3}}, "indices": 4}}]}}],
  "buffers": [{{"byteLength": {len}}}],
  "bufferViews": [{{"buffer": 0, "byteOffset": {p}, "byteLength": {l3}}}, {{"buffer": 0, "byteOffset": {nrm}, "byteLength": {l3}}},
                  {{"buffer": 0, "byteOffset": {uv}, "byteLength": {l2}}}, {{"buffer": 0, "byteOffset": {tan}, "byteLength": {l4}}},
                  {{"buffer": 0, "byteOffset": {idx}, "byteLength": {li}}}],
  "accessors": [{{"bufferView": 0, "componentType": 5126, "count": {n}, "type": "VEC3", "min": [{}, {}, {}], "max": [{}, {}, {}]}},
                {{"bufferView": 1, "componentType": 5126, "count": {n}, "type": "VEC3"}},
                {{"bufferView": 2, "componentType": 5126, "count": {n}, "type": "VEC2"}},
                {{"bufferView": 3, "componentType": 5126, "count": {n}, "type": "VEC4"}},
                {{"bufferView": 4, "componentType": 5123, "count": {ni}, "type": "SCALAR"}}]}}"#,
        lo.x,
        lo.y,
        lo.z,
        hi.x,
        hi.y,
        hi.z,
        len = bin.len(),
        l3 = 12 * n,
        l2 = 8 * n,
        l4 = 16 * n,
        li = 12 * quads.len(),
        ni = 6 * quads.len(),
    );
    glb::glb(&json, &bin, None)
}

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("garment_uv")
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A scene of the GLB `quads` with the fabric `bsdf` body.
fn scene(name: &str, quads: &[Quad], bsdf: &str) -> Scene {
    let d = dir(name);
    std::fs::write(d.join("cloth.glb"), quads_glb(quads)).unwrap();
    let xml = format!(
        r#"<scene version="3.0.0">
    <shape type="gltf"><string name="filename" value="cloth.glb"/><bsdf type="fabric">{bsdf}</bsdf></shape>
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
</scene>"#
    );
    load_scene_str(&xml, &d.join("scene.xml"), &[])
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .scene
}

/// The fabric BSDF at the hit straight below `(x, y, 1)`, and the shading frame.
fn bsdf_at(s: &Scene, x: f32, y: f32) -> (renderer::bsdf::FabricBsdf, renderer::math::Frame) {
    let si = s
        .intersect(&Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z))
        .unwrap_or_else(|| panic!("no hit at ({x}, {y})"));
    let Material::Fabric(m) = &s.materials[0] else {
        panic!("not a fabric")
    };
    match m.at(&si) {
        AnyBsdf::Fabric(b) => (b, si.sh_frame),
        _ => panic!("not a fabric BSDF"),
    }
}

fn unit(rng: &mut Pcg32) -> Vec3 {
    loop {
        let v = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 - 1.0;
        if v.length_squared() > 0.01 && v.length_squared() < 1.0 && v.z.abs() > 0.05 {
            return v.normalize();
        }
    }
}

fn rel(a: Vec3, b: Vec3) -> f32 {
    (a - b).abs().max_element() / (a.abs().max_element().max(b.abs().max_element())).max(1e-4)
}

#[test]
fn a_mirrored_gltf_island_shows_the_mirrored_weave() {
    let corners = |x0: f32| {
        [
            Vec3::new(x0, 0.0, 0.0),
            Vec3::new(x0 + 1.0, 0.0, 0.0),
            Vec3::new(x0 + 1.0, 1.0, 0.0),
            Vec3::new(x0, 1.0, 0.0),
        ]
    };
    let quads = [
        Quad {
            p: corners(0.0),
            uv: [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(u, v)| Vec2::new(u, v)),
            tangent: Vec4::new(1.0, 0.0, 0.0, 1.0),
        },
        Quad {
            p: corners(2.0),
            uv: [(0., 1.), (1., 1.), (1., 0.), (0., 0.)].map(|(u, v)| Vec2::new(u, v)),
            tangent: Vec4::new(1.0, 0.0, 0.0, -1.0),
        },
    ];
    let s = scene(
        "mirror",
        &quads,
        r#"<string name="draft" value="twill 2/1 Z"/><string name="preset" value="three-ply"/>
           <integer name="repeat_u" value="3"/><integer name="repeat_v" value="3"/>
           <float name="flyaway_density" value="0.6"/><float name="flyaway_width" value="0.2"/>
           <rgb name="diffuse_reflectance" value="0.2"/>"#,
    );
    let m = Vec3::new(1.0, -1.0, 1.0);
    let mut rng = Pcg32::new(13, 5);
    let (mut checked, mut naive_fails, mut worst) = (0, 0, 0f32);
    for _ in 0..400 {
        let (u, v) = (0.02 + 0.96 * rng.next_f32(), 0.02 + 0.96 * rng.next_f32());
        let (fa, frame_a) = bsdf_at(&s, u, v);
        let (fb, frame_b) = bsdf_at(&s, 2.0 + u, 1.0 - v);
        let (wo, wi) = (unit(&mut rng), unit(&mut rng));
        let b = fb.eval(frame_b.to_local(wo), frame_b.to_local(wi));
        let a = fa.eval(frame_a.to_local(wo * m), frame_a.to_local(wi * m));
        let naive = fa.eval(frame_a.to_local(wo), frame_a.to_local(wi));
        if a.max_element().max(b.max_element()) < 1e-3 {
            continue;
        }
        worst = worst.max(rel(a, b));
        naive_fails += usize::from(rel(naive, b) > 0.05);
        checked += 1;
    }
    eprintln!("mirror: {checked} pairs, worst relative difference {worst:.2e}, naive reading fails {naive_fails}");
    assert!(checked > 300, "{checked}");
    assert!(worst < 2e-3, "worst relative difference {worst}");
    assert!(naive_fails * 3 > checked, "naive {naive_fails}/{checked}");
}

/// The fibre axis of a fibre-like SpongeCake layer (`S = I + (α² − 1) t tᵀ`),
/// read back through its projected areas `σ(ω)²`.
fn axis(layer: &renderer::bsdf::spongecake::Layer) -> Vec3 {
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
    // I − S = (1 − α²) t tᵀ: its largest column is along t
    (0..3)
        .map(|j| e[j] - Vec3::new(entry(0, j), entry(1, j), entry(2, j)))
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap()
        .normalize()
}

/// In-plane angle (degrees) between `a` projected on the plane and `b`.
fn plane_angle(a: Vec3, b: Vec3) -> f32 {
    let a = Vec3::new(a.x, a.y, 0.0).normalize();
    let b = Vec3::new(b.x, b.y, 0.0).normalize();
    a.dot(b).abs().min(1.0).acos().to_degrees()
}

fn slope(t: Vec3) -> f32 {
    t.z.abs() / Vec3::new(t.x, t.y, 0.0).length()
}

const ONE_PLY: &str = r#"<string name="draft" value="plain"/><float name="width" value="0.8"/>
    <integer name="repeat_u" value="20"/><integer name="repeat_v" value="10"/>
    <float name="u_max" value="30"/>"#;

fn patch(name: &str, p: [Vec3; 4]) -> Scene {
    let uv = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)].map(|(u, v)| Vec2::new(u, v));
    scene(
        name,
        &[Quad {
            p,
            uv,
            tangent: Vec4::new(1.0, 0.0, 0.0, 1.0),
        }],
        ONE_PLY,
    )
}

/// At the axis of a weft (cell `x` at the float's quarter) and of a warp:
/// `(uv, which layer system)`; plain weave with E = P = 2, cells 40 × 20.
fn axis_points() -> Vec<(Vec2, bool)> {
    let mut out = Vec::new();
    for ci in 0..6 {
        for cj in 0..4 {
            for f in [0.2f32, 0.35, 0.65, 0.8] {
                // along the yarn at fraction f, across at the axis (0.5)
                out.push((
                    Vec2::new((ci as f32 + f) / 40.0, (cj as f32 + 0.5) / 20.0),
                    true,
                ));
                out.push((
                    Vec2::new((ci as f32 + 0.5) / 40.0, (cj as f32 + f) / 20.0),
                    false,
                ));
            }
        }
    }
    out
}

#[test]
fn stretched_and_sheared_cells_follow_the_surface() {
    // square cells: a 1 × 0.5 patch; stretched: the unit square; sheared:
    // the unit square's top edge moved by 0.5 along x
    let rect = |w: f32, h: f32, shear: f32| {
        [
            Vec3::ZERO,
            Vec3::new(w, 0.0, 0.0),
            Vec3::new(w + shear, h, 0.0),
            Vec3::new(shear, h, 0.0),
        ]
    };
    let square = patch("square", rect(1.0, 0.5, 0.0));
    let stretched = patch("stretched", rect(1.0, 1.0, 0.0));
    let sheared = patch("sheared", rect(1.0, 1.0, 0.5));
    let on = |s: &Scene, c: [Vec3; 4], uv: Vec2| {
        let p = c[0] + (c[1] - c[0]) * uv.x + (c[3] - c[0]) * uv.y;
        bsdf_at(s, p.x, p.y)
    };
    let (mut ratios_weft, mut ratios_warp, mut worst_angle) = (Vec::new(), Vec::new(), 0f32);
    let mut naive_angle = 0f32;
    for (uv, is_weft) in axis_points() {
        let (fq, frq) = on(&square, rect(1.0, 0.5, 0.0), uv);
        let (fs, frs) = on(&stretched, rect(1.0, 1.0, 0.0), uv);
        let (fh, frh) = on(&sheared, rect(1.0, 1.0, 0.5), uv);
        // the face yarn is the layer on top (no flyaways here)
        let world = |f: &renderer::bsdf::FabricBsdf, fr: &renderer::math::Frame| {
            fr.to_world(axis(&f.cake.layers()[0]))
        };
        let (tq, ts, th) = (world(&fq, &frq), world(&fs, &frs), world(&fh, &frh));
        // which system is on top at this point: the square patch's fibre
        // runs along x for a weft and along y for a warp
        let weft_on_top = tq.x.abs() > tq.y.abs();
        if weft_on_top != is_weft {
            continue; // the other system covers this axis point
        }
        let along = if is_weft {
            Vec3::X
        } else {
            Vec3::new(0.5, 1.0, 0.0)
        };
        worst_angle = worst_angle.max(plane_angle(th, along));
        if !is_weft {
            // the model's +Y read as n × ∂P/∂u, ignoring the shear
            naive_angle = naive_angle.max(plane_angle(frh.to_world(Vec3::Y), along));
        }
        if slope(tq) > 0.05 {
            let r = slope(ts) / slope(tq);
            if is_weft {
                ratios_weft.push(r);
            } else {
                ratios_warp.push(r);
            }
        }
    }
    let span = |v: &[f32]| {
        v.iter()
            .fold((f32::MAX, f32::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)))
    };
    eprintln!(
        "sheared: worst in-plane angle {worst_angle:.3}° (naive {naive_angle:.1}°); slope ratios weft {:?} (√2), warp {:?} (1/√2)",
        span(&ratios_weft),
        span(&ratios_warp)
    );
    assert!(ratios_weft.len() > 10 && ratios_warp.len() > 10);
    assert!(worst_angle < 0.05, "{worst_angle}°");
    assert!(naive_angle > 20.0, "{naive_angle}°");
    let r2 = 2f32.sqrt();
    for r in ratios_weft {
        assert!((r / r2 - 1.0).abs() < 2e-3, "weft slope ratio {r}");
    }
    for r in ratios_warp {
        assert!((r * r2 - 1.0).abs() < 2e-3, "warp slope ratio {r}");
    }
}
