//! # drape: the draped cloth mesh of `scenes/meshes/`
//!
//! A square cloth of side `L` = 2.4 (a 64 × 64 grid of particles) is dropped
//! over a sphere of radius 0.5 resting on a floor, and relaxed by position-based
//! dynamics (Müller et al., "Position Based Dynamics", VRIPHYS 2006): Verlet
//! steps under gravity, then, per step, Gauss-Seidel projection of distance
//! constraints (structural, stiff; shear and bending, softer), sphere and floor
//! collisions with friction. Everything is deterministic (fixed order, no
//! randomness; f64).
//!
//! UVs are the grid parameters, `u = i/(N−1)`, `v = j/(N−1)`: with near
//! inextensible structural constraints they are proportional to arc length, so
//! a woven pattern on it is undistorted. The program measures this and prints
//! the UV stretch: for every triangle the singular values of the map from UV
//! (scaled by `L`) to 3-D, their range and area-weighted mean deviation from 1.
//!
//! Writes `scenes/meshes/cloth_draped.obj` (v, vt, vn, f) and
//! `scenes/meshes/cloth_draped.gltf` + `.bin` (POSITION, NORMAL, TEXCOORD_0 with
//! glTF's flipped t = 1 − v, u32 indices). No self-collision is handled (the
//! drape here does not fold onto itself enough to need it).
//!
//! Run: `cargo run --release --example drape [-- OUT_DIR]`.

use std::fmt::Write as _;
use std::io::Write as _;

const N: usize = 64;
const SIDE: f64 = 2.4;
const RADIUS: f64 = 0.5;
const FLOOR: f64 = -0.5;
const STEPS: usize = 700;
const ITERATIONS: usize = 24;
const DT: f64 = 1.0 / 120.0;
const THICK: f64 = 0.006; // collision offset of the cloth

type V = [f64; 3];
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn mul(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn len(a: V) -> f64 {
    dot(a, a).sqrt()
}
fn norm(a: V) -> V {
    let l = len(a);
    if l > 0.0 {
        mul(a, 1.0 / l)
    } else {
        [0.0, 1.0, 0.0]
    }
}

struct Constraint {
    a: usize,
    b: usize,
    rest: f64,
    stiffness: f64,
}

fn idx(i: usize, j: usize) -> usize {
    j * N + i
}

fn simulate() -> Vec<V> {
    let h = SIDE / (N - 1) as f64;
    // flat, 0.05 above the sphere, turned 20 degrees about y and shifted so the drape is not symmetric
    let (s, c) = 20f64.to_radians().sin_cos();
    let mut x: Vec<V> = (0..N * N)
        .map(|k| {
            let (i, j) = (k % N, k / N);
            let (px, pz) = (
                i as f64 * h - 0.5 * SIDE + 0.12,
                j as f64 * h - 0.5 * SIDE - 0.05,
            );
            [c * px + s * pz, RADIUS + 0.05, -s * px + c * pz]
        })
        .collect();
    let mut prev = x.clone();
    let mut cons = Vec::new();
    let mut link = |a: usize, b: usize, k: f64, x: &[V]| {
        cons.push(Constraint {
            a,
            b,
            rest: len(sub(x[a], x[b])),
            stiffness: k,
        })
    };
    for j in 0..N {
        for i in 0..N {
            if i + 1 < N {
                link(idx(i, j), idx(i + 1, j), 1.0, &x);
            }
            if j + 1 < N {
                link(idx(i, j), idx(i, j + 1), 1.0, &x);
            }
            if i + 1 < N && j + 1 < N {
                link(idx(i, j), idx(i + 1, j + 1), 0.5, &x);
                link(idx(i + 1, j), idx(i, j + 1), 0.5, &x);
            }
            if i + 2 < N {
                link(idx(i, j), idx(i + 2, j), 0.1, &x);
            }
            if j + 2 < N {
                link(idx(i, j), idx(i, j + 2), 0.1, &x);
            }
        }
    }
    let g = [0.0, -9.81, 0.0];
    for _ in 0..STEPS {
        // Verlet step with light damping
        for k in 0..x.len() {
            let v = mul(sub(x[k], prev[k]), 0.985);
            prev[k] = x[k];
            x[k] = add(add(x[k], v), mul(g, DT * DT));
        }
        for _ in 0..ITERATIONS {
            for c in &cons {
                let d = sub(x[c.b], x[c.a]);
                let l = len(d);
                if l <= 1e-12 {
                    continue;
                }
                let corr = mul(d, 0.5 * c.stiffness * (l - c.rest) / l);
                x[c.a] = add(x[c.a], corr);
                x[c.b] = sub(x[c.b], corr);
            }
            for k in 0..x.len() {
                collide(&mut x[k], &prev[k]);
            }
        }
    }
    x
}

/// Sphere and floor contacts, with friction (the tangential motion of the step is removed).
fn collide(p: &mut V, prev: &V) {
    let r = RADIUS + THICK;
    if len(*p) < r {
        // push out to the surface, then friction: most of the tangential slide is undone
        let slid = add(mul(*p, 0.2), mul(*prev, 0.8));
        *p = mul(norm(slid), r);
    }
    if p[1] < FLOOR + THICK {
        p[1] = FLOOR + THICK;
        p[0] = prev[0];
        p[2] = prev[2];
    }
}

fn normals(x: &[V], tris: &[[u32; 3]]) -> Vec<V> {
    let mut n = vec![[0.0; 3]; x.len()];
    for t in tris {
        let (a, b, c) = (x[t[0] as usize], x[t[1] as usize], x[t[2] as usize]);
        let f = cross(sub(b, a), sub(c, a)); // area weighted
        for &v in t {
            n[v as usize] = add(n[v as usize], f);
        }
    }
    n.into_iter().map(norm).collect()
}

/// Singular values of the UV → 3-D map of each triangle, UV scaled by `SIDE`.
fn stretch(x: &[V], uv: &[[f64; 2]], tris: &[[u32; 3]]) -> (f64, f64, f64) {
    let (mut lo, mut hi, mut dev, mut area) = (f64::MAX, 0.0f64, 0.0, 0.0);
    for t in tris {
        let [a, b, c] = t.map(|v| v as usize);
        let (e1, e2) = (sub(x[b], x[a]), sub(x[c], x[a]));
        let (d1, d2) = (
            [(uv[b][0] - uv[a][0]) * SIDE, (uv[b][1] - uv[a][1]) * SIDE],
            [(uv[c][0] - uv[a][0]) * SIDE, (uv[c][1] - uv[a][1]) * SIDE],
        );
        let det = d1[0] * d2[1] - d2[0] * d1[1];
        // J = [e1 e2] · inverse([d1 d2])
        let ju = mul(sub(mul(e1, d2[1]), mul(e2, d1[1])), 1.0 / det);
        let jv = mul(sub(mul(e2, d1[0]), mul(e1, d2[0])), 1.0 / det);
        let (p, q, r) = (dot(ju, ju), dot(jv, jv), dot(ju, jv));
        let tr = 0.5 * (p + q);
        let disc = (0.25 * (p - q) * (p - q) + r * r).sqrt();
        let (s1, s2) = ((tr + disc).sqrt(), (tr - disc).max(0.0).sqrt());
        let w = 0.5 * det.abs();
        lo = lo.min(s2);
        hi = hi.max(s1);
        dev += w * ((s1 - 1.0).abs() + (s2 - 1.0).abs()) * 0.5;
        area += w;
    }
    (lo, hi, dev / area)
}

fn main() -> std::io::Result<()> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "scenes/meshes".into()),
    );
    std::fs::create_dir_all(&out)?;
    let x = simulate();
    let uv: Vec<[f64; 2]> = (0..N * N)
        .map(|k| {
            [
                (k % N) as f64 / (N - 1) as f64,
                (k / N) as f64 / (N - 1) as f64,
            ]
        })
        .collect();
    let mut tris = Vec::new();
    for j in 0..N - 1 {
        for i in 0..N - 1 {
            let (a, b, c, d) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            // counter-clockwise seen from +y at rest: normals point up, away from the sphere
            tris.push([a as u32, d as u32, c as u32]);
            tris.push([a as u32, c as u32, b as u32]);
        }
    }
    let n = normals(&x, &tris);
    let (lo, hi, dev) = stretch(&x, &uv, &tris);
    println!("cloth {N}x{N}, side {SIDE}: UV stretch singular values in [{lo:.4}, {hi:.4}], area-weighted mean |sigma - 1| = {dev:.5}");
    let up = n.iter().filter(|v| v[1] > 0.0).count();
    println!("{up} of {} vertex normals point up", n.len());

    // OBJ
    let mut obj = String::from("# draped cloth: examples/drape.rs (position-based dynamics over a sphere); UVs proportional to arc length\n");
    for p in &x {
        let _ = writeln!(obj, "v {:.5} {:.5} {:.5}", p[0], p[1], p[2]);
    }
    for t in &uv {
        let _ = writeln!(obj, "vt {:.5} {:.5}", t[0], t[1]);
    }
    for v in &n {
        let _ = writeln!(obj, "vn {:.4} {:.4} {:.4}", v[0], v[1], v[2]);
    }
    for t in &tris {
        let [a, b, c] = t.map(|v| v + 1);
        let _ = writeln!(obj, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}");
    }
    std::fs::write(out.join("cloth_draped.obj"), obj)?;

    // glTF 2.0: one buffer (positions, normals, texcoords, indices)
    let mut bin = Vec::new();
    let (mut lo_p, mut hi_p) = ([f32::MAX; 3], [f32::MIN; 3]);
    for p in &x {
        for c in 0..3 {
            let v = p[c] as f32;
            lo_p[c] = lo_p[c].min(v);
            hi_p[c] = hi_p[c].max(v);
            bin.extend_from_slice(&v.to_le_bytes());
        }
    }
    for v in &n {
        for c in v {
            bin.extend_from_slice(&(*c as f32).to_le_bytes());
        }
    }
    for t in &uv {
        bin.extend_from_slice(&(t[0] as f32).to_le_bytes());
        bin.extend_from_slice(&((1.0 - t[1]) as f32).to_le_bytes());
    }
    for t in &tris {
        for v in t {
            bin.extend_from_slice(&v.to_le_bytes());
        }
    }
    let nv = x.len();
    let (pos_len, uv_len, idx_len) = (nv * 12, nv * 8, tris.len() * 12);
    let gltf = format!(
        r#"{{
  "asset": {{"version": "2.0", "generator": "FabricGen-rs examples/drape.rs"}},
  "scene": 0,
  "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"mesh": 0, "name": "cloth_draped"}}],
  "meshes": [{{"name": "cloth_draped", "primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 3, "mode": 4}}]}}],
  "buffers": [{{"uri": "cloth_draped.bin", "byteLength": {total}}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": {pos_len}, "target": 34962}},
    {{"buffer": 0, "byteOffset": {pos_len}, "byteLength": {pos_len}, "target": 34962}},
    {{"buffer": 0, "byteOffset": {o2}, "byteLength": {uv_len}, "target": 34962}},
    {{"buffer": 0, "byteOffset": {o3}, "byteLength": {idx_len}, "target": 34963}}
  ],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": {nv}, "type": "VEC3", "min": [{:.6}, {:.6}, {:.6}], "max": [{:.6}, {:.6}, {:.6}]}},
    {{"bufferView": 1, "componentType": 5126, "count": {nv}, "type": "VEC3"}},
    {{"bufferView": 2, "componentType": 5126, "count": {nv}, "type": "VEC2"}},
    {{"bufferView": 3, "componentType": 5125, "count": {ni}, "type": "SCALAR"}}
  ]
}}
"#,
        lo_p[0],
        lo_p[1],
        lo_p[2],
        hi_p[0],
        hi_p[1],
        hi_p[2],
        total = bin.len(),
        o2 = 2 * pos_len,
        o3 = 2 * pos_len + uv_len,
        ni = tris.len() * 3,
    );
    std::fs::write(out.join("cloth_draped.gltf"), gltf)?;
    std::fs::File::create(out.join("cloth_draped.bin"))?.write_all(&bin)?;
    println!(
        "wrote {}",
        out.join("cloth_draped.{obj,gltf,bin}").display()
    );
    Ok(())
}
