//! Fuzzing on stable Rust: a structure-aware mutation fuzzer run as a test.
//!
//! Targets: the XML loader (the whole scene builder, through
//! `load_scene_str`), PLY, OBJ, glTF/GLB, the texture readers (PNG, EXR),
//! WIF (reading and the drawdown), the weave spec parser, the LLM reply
//! parser and the prompt parser (`generate`, whose scene must then load).
//! Each starts from valid inputs built here and applies random mutations
//! (bit flips, byte and block insertion, deletion and duplication, numbers
//! swapped for extremes, splices between seeds); any panic is a failure that
//! prints the input (as a Rust byte string to paste into
//! [`regressions`]) and writes it under `CARGO_TARGET_TMPDIR/fuzz-crashes`.
//!
//! `cargo test --release --test fuzz` runs a fixed number of iterations per
//! target from a fixed seed (deterministic). `.ci/run` sets
//! `FABRICGEN_FUZZ_SECONDS` for a bounded timed run (split evenly across the
//! targets) and `FABRICGEN_FUZZ_SEED` to vary the stream.
//!
//! Not coverage-guided (cargo-fuzz needs nightly and libFuzzer): the
//! mutations know each format's tokens instead, and every input a run
//! found to panic is kept in [`regressions`].

#[path = "common/glb.rs"]
mod glb;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Numbers a mutation may write in place of a number.
const NUMBERS: &[&str] = &[
    "0",
    "-1",
    "1",
    "255",
    "256",
    "65535",
    "65536",
    "2147483647",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "99999999999999999999999",
    "-2147483648",
    "1e19",
    "1e39",
    "-1e39",
    "nan",
    "inf",
    "1e-45",
    "0.5",
    "16777217",
];

/// Tokens a mutation may insert (format keywords).
const TOKENS: &[&str] = &[
    "<",
    ">",
    "/>",
    "</",
    "\"",
    "'",
    "=",
    "&",
    ";",
    "$",
    "$a",
    "<!ENTITY a \"&a;&a;\">",
    "<include filename=\"x.xml\"/>",
    "<ref id=\"a\"/>",
    "id=\"a\"",
    "<default name=\"a\" value=\"$a$a\"/>",
    "<transform name=\"to_world\">",
    "<scale value=\"0\"/>",
    "<shape type=\"obj\">",
    "<bsdf type=\"fabric\">",
    "<texture type=\"bitmap\">",
    "\n",
    "\r\n",
    "\0",
    "\u{ff}",
    "mtllib /dev/zero\n",
    "f 1 2 3\n",
    "v 1e39 0 0\n",
    "vt ",
    "vn ",
    "f -1 -2 -3\n",
    "element vertex ",
    "property list uchar int vertex_indices\n",
    "end_header\n",
    "\"byteStride\": 4,",
    "\"componentType\": 5126,",
    "\"count\": 4294967295,",
    "\"uri\": \"/dev/zero\",",
    "\"uri\": \"%FF\",",
    "[LIFTPLAN]\n",
    "[THREADING]\n",
    "Threads=100000\n",
    "Shafts=1024\n",
    "1=1,2,3\n",
    "twill ",
    "satin ",
    "/",
    " Z",
    " S",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "null",
    "\"weave\"",
    "\"colors\"",
];

fn mutate(rng: &mut StdRng, input: &[u8], seeds: &[Vec<u8>], max_len: usize) -> Vec<u8> {
    let mut v = input.to_vec();
    let rounds = 1 + rng.random_range(0..4);
    for _ in 0..rounds {
        let len = v.len();
        let at = if len == 0 {
            0
        } else {
            rng.random_range(0..=len)
        };
        match rng.random_range(0..10) {
            0 if len > 0 => {
                let i = rng.random_range(0..len);
                v[i] ^= 1 << rng.random_range(0..8);
            }
            1 if len > 0 => {
                let i = rng.random_range(0..len);
                v[i] = [0u8, 0xff, 0x7f, 0x80, b'0', b'9', b'-'][rng.random_range(0..7)];
            }
            2 => {
                let t = TOKENS[rng.random_range(0..TOKENS.len())];
                v.splice(at..at, t.bytes());
            }
            3 if len > 0 => {
                let end = (at + rng.random_range(1..64)).min(len);
                v.drain(at.min(end)..end);
            }
            4 if len > 0 => {
                // duplicate a block (nesting, repeated elements)
                let start = rng.random_range(0..len);
                let end = (start + rng.random_range(1..256)).min(len);
                let block = v[start..end].to_vec();
                let times = 1 + rng.random_range(0..8);
                for _ in 0..times {
                    v.splice(at..at, block.iter().copied());
                }
            }
            5 => {
                // replace the number at or after `at` with an extreme one
                let s = &v[at.min(len)..];
                if let Some(off) = s.iter().position(|b| b.is_ascii_digit()) {
                    let start = at + off;
                    let end = v[start..]
                        .iter()
                        .position(|b| {
                            !(b.is_ascii_digit() || *b == b'.' || *b == b'e' || *b == b'-')
                        })
                        .map_or(v.len(), |e| start + e);
                    let n = NUMBERS[rng.random_range(0..NUMBERS.len())];
                    v.splice(start..end, n.bytes());
                }
            }
            6 if len > 0 => {
                // splice a piece of another seed
                let other = &seeds[rng.random_range(0..seeds.len())];
                if !other.is_empty() {
                    let s = rng.random_range(0..other.len());
                    let e = (s + rng.random_range(1..512)).min(other.len());
                    v.splice(at..at, other[s..e].iter().copied());
                }
            }
            7 if len > 0 => v.truncate(rng.random_range(0..len)),
            8 if len > 3 => {
                // overwrite 4 bytes with an extreme little-endian integer (binary formats)
                let i = rng.random_range(0..len - 3);
                let x: u32 =
                    [0, 1, 4, 0x7fff_ffff, 0xffff_ffff, 0x8000_0000, 65536][rng.random_range(0..7)];
                v[i..i + 4].copy_from_slice(&x.to_le_bytes());
            }
            _ => {
                let b: u8 = rng.random();
                v.insert(at, b);
            }
        }
    }
    v.truncate(max_len);
    v
}

/// A target's function: it must not panic on any input.
type Run = Box<dyn Fn(&[u8])>;

/// One fuzz target: valid seeds and its function.
struct Target {
    name: &'static str,
    seeds: Vec<Vec<u8>>,
    run: Run,
}

fn work_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fuzz")
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const QUAD_OBJ: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";

fn quad_ply_ascii() -> String {
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n".into()
}

fn quad_ply_binary() -> Vec<u8> {
    let mut v = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n".to_vec();
    for x in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        v.extend(x.to_le_bytes());
    }
    v.push(3);
    for i in [0u32, 1, 2] {
        v.extend(i.to_le_bytes());
    }
    v
}

fn gltf_json(uri_or_blob: &str) -> String {
    format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
"nodes": [{{"mesh": 0, "children": [1]}}, {{"mesh": 0, "scale": [2, 2, 2]}}],
"meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "TEXCOORD_0": 2}}, "indices": 1, "mode": 4}}]}}],
"buffers": [{{{uri_or_blob} "byteLength": 92}}],
"bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 48, "byteStride": 12}}, {{"buffer": 0, "byteOffset": 48, "byteLength": 12}}, {{"buffer": 0, "byteOffset": 60, "byteLength": 32}}],
"accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}},
  {{"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}},
  {{"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"}}]}}"#
    )
}

fn gltf_bin() -> Vec<u8> {
    let mut bin = Vec::new();
    for x in [0f32, 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.] {
        bin.extend(x.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0, 2, 3] {
        bin.extend(i.to_le_bytes());
    }
    for x in [0f32, 0., 1., 0., 1., 1., 0., 1.] {
        bin.extend(x.to_le_bytes());
    }
    bin
}

fn glb() -> Vec<u8> {
    glb::glb(&gltf_json(""), &gltf_bin(), None)
}

fn data_uri_gltf() -> Vec<u8> {
    const B64: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let bin = gltf_bin();
    let mut s = String::new();
    for c in bin.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                s.push(B64[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    gltf_json(&format!(
        "\"uri\": \"data:application/octet-stream;base64,{s}\","
    ))
    .into_bytes()
}

fn small_image(dir: &Path, name: &str) -> Vec<u8> {
    let mut img = renderer::image::Image::new(3, 2);
    for (i, p) in img.pixels.iter_mut().enumerate() {
        *p = glam::Vec3::new(i as f32 * 0.1, 0.5, 1.0);
    }
    let path = dir.join(name);
    img.write(&path).unwrap();
    std::fs::read(path).unwrap()
}

fn wif_seed() -> String {
    "[WIF]\nVersion=1.1\nDate=April 20, 1997\nDeveloper=x\nSource Program=x\n[CONTENTS]\nCOLOR PALETTE=yes\nWEAVING=yes\nWARP=yes\nWEFT=yes\nCOLOR TABLE=yes\nTHREADING=yes\nTIEUP=yes\nTREADLING=yes\nWARP COLORS=yes\n[COLOR PALETTE]\nEntries=2\nRange=0,255\n[COLOR TABLE]\n1=255,0,0\n2=0,0,255\n[WEAVING]\nShafts=4\nTreadles=4\nRising Shed=yes\n[WARP]\nThreads=4\nColor=1\nUnits=centimeters\nThickness=0.05\n[WEFT]\nThreads=4\nColor=2\n[THREADING]\n1=1\n2=2\n3=3\n4=4\n[TIEUP]\n1=1,2\n2=2,3\n3=3,4\n4=4,1\n[TREADLING]\n1=1\n2=2\n3=3\n4=4\n[WARP COLORS]\n1=2\n".into()
}

fn scene_seeds() -> Vec<Vec<u8>> {
    let sensor = r#"<sensor type="perspective"><float name="fov" value="40"/><transform name="to_world"><lookat origin="0,0,4" target="0,0,0" up="0,1,0"/></transform><sampler type="independent"><integer name="sample_count" value="4"/></sampler><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/><rfilter type="gaussian"/></film></sensor>"#;
    let bodies = [
        r#"<default name="r" value="0.5"/><shape type="sphere"><float name="radius" value="$r"/><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.6"/></bsdf></shape><emitter type="constant"/>"#,
        r#"<bsdf type="roughconductor" id="m"><float name="alpha" value="0.2"/></bsdf><shape type="obj"><string name="filename" value="m.obj"/><ref id="m"/><transform name="to_world"><rotate y="1" angle="30"/><scale value="2"/><translate x="1"/></transform></shape><shape type="rectangle"><emitter type="area"><rgb name="radiance" value="4"/></emitter></shape>"#,
        r#"<shape type="ply"><string name="filename" value="m.ply"/><bsdf type="twosided"><bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="t.png"/></texture></bsdf></bsdf></shape><emitter type="point"><point name="position" value="0,2,2"/></emitter>"#,
        r#"<shape type="rectangle"><bsdf type="fabric"><string name="draft" value="twill 2/2 Z"/><float name="repeat_u" value="8"/></bsdf></shape><emitter type="envmap"><string name="filename" value="t.exr"/></emitter>"#,
        r#"<shape type="gltf"><string name="filename" value="m.glb"/><bsdf type="roughplastic"/></shape><shape type="cube"><bsdf type="dielectric"/></shape><shape type="disk"/><emitter type="directional"><vector name="direction" value="0,-1,0"/></emitter>"#,
        r#"<shape type="rectangle"><bsdf type="fabric"><string name="draft" value="d.wif"/></bsdf></shape><include filename="inc.xml"/>"#,
    ];
    bodies
        .iter()
        .map(|b| format!("<scene version=\"3.0.0\">{sensor}{b}</scene>").into_bytes())
        .collect()
}

fn targets() -> Vec<Target> {
    // The tests of this file build the targets in parallel; their files are
    // written once.
    static SETUP: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = SETUP.lock().unwrap_or_else(|e| e.into_inner());
    let dir = work_dir("files");
    // Files the scene seeds name, next to the virtual scene path.
    std::fs::write(dir.join("m.obj"), QUAD_OBJ).unwrap();
    std::fs::write(dir.join("m.ply"), quad_ply_ascii()).unwrap();
    std::fs::write(dir.join("m.glb"), glb()).unwrap();
    std::fs::write(dir.join("d.wif"), wif_seed()).unwrap();
    std::fs::write(
        dir.join("inc.xml"),
        "<scene version=\"3.0.0\"><shape type=\"sphere\"/></scene>",
    )
    .unwrap();
    let png = small_image(&dir, "t.png");
    let exr = small_image(&dir, "t.exr");
    let scene_path = dir.join("scene.xml");
    let gltf_dir = work_dir("gltf");
    let image_dir = work_dir("image");
    vec![
        Target {
            name: "xml",
            seeds: scene_seeds(),
            run: Box::new(move |b| {
                if let Ok(text) = std::str::from_utf8(b) {
                    let _ = renderer::loader::load_scene_str(text, &scene_path, &[]);
                }
            }),
        },
        Target {
            name: "obj",
            seeds: vec![
                QUAD_OBJ.into(),
                "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\ng b\nf 1 2 3\nf -3 -2 -1\n".into(),
            ],
            run: Box::new(|b| {
                let _ = renderer::meshio::obj::read_bytes(b, true)
                    .map(|m| m.finalize(glam::Mat4::IDENTITY, false, false));
            }),
        },
        Target {
            name: "ply",
            seeds: vec![quad_ply_ascii().into_bytes(), quad_ply_binary()],
            run: Box::new(|b| {
                let _ = renderer::meshio::ply::read_bytes(b, false)
                    .map(|m| m.finalize(glam::Mat4::IDENTITY, false, false));
            }),
        },
        Target {
            name: "gltf",
            seeds: vec![glb(), data_uri_gltf()],
            run: Box::new(move |b| {
                let path = gltf_dir.join(if b.starts_with(b"glTF") {
                    "m.glb"
                } else {
                    "m.gltf"
                });
                std::fs::write(&path, b).unwrap();
                let _ = renderer::meshio::gltf::read(&path, renderer::meshio::gltf::Selection::All)
                    .map(|m| m.finalize(glam::Mat4::IDENTITY, false, false));
            }),
        },
        Target {
            name: "texture",
            seeds: vec![png, exr],
            run: Box::new(move |b| {
                let name = if b.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
                    "t.exr"
                } else {
                    "t.png"
                };
                let path = image_dir.join(name);
                std::fs::write(&path, b).unwrap();
                let _ = renderer::image::Image::read(&path, false);
            }),
        },
        Target {
            name: "wif",
            seeds: vec![wif_seed().into_bytes()],
            run: Box::new(|b| {
                if let Ok(w) = fabric::wif::read_bytes(b) {
                    if let Ok(d) = w.drawdown() {
                        let _ = fabric::wif::write(&d);
                    }
                }
            }),
        },
        Target {
            name: "weave-spec",
            seeds: [
                "twill 2/2 Z",
                "satin 8/3",
                "plain",
                "basket 2",
                "herringbone 4/4 8",
                "hopsack 3",
            ]
            .iter()
            .map(|s| s.as_bytes().to_vec())
            .collect(),
            run: Box::new(|b| {
                if let Ok(s) = std::str::from_utf8(b) {
                    let _ = fabric::load_draft(s);
                }
            }),
        },
        Target {
            name: "llm-reply",
            seeds: vec![
                br#"{"weave": "twill 2/2 Z", "colors": ["navy", "white"], "fibre": "wool"}"#
                    .to_vec(),
                br#"```json
{"weave": "satin 5/2", "colors": []}
```"#
                    .to_vec(),
            ],
            run: Box::new(|b| {
                if let Ok(s) = std::str::from_utf8(b) {
                    let vocab = fabric_generate::colors::Vocabulary::embedded();
                    let _ = fabric_generate::llm::parse_reply(s, &vocab);
                }
            }),
        },
        Target {
            name: "prompt",
            seeds: [
                "navy wool herringbone, slightly worn",
                "hw-33578 in navy",
                "red and white gingham 4mm",
                "traditional plain cotton",
            ]
            .iter()
            .map(|s| s.as_bytes().to_vec())
            .collect(),
            run: Box::new(|b| {
                let text = String::from_utf8_lossy(b);
                let opts = fabric_generate::Options {
                    albedo_size: 8,
                    ..Default::default()
                };
                let g = fabric_generate::generate(&text, &opts);
                // The scene written for any prompt must load (the XML layer).
                let files = fabric_generate::scene_xml::SceneFiles::default();
                let xml = fabric_generate::scene_xml::scene_xml(&g, &files);
                if let Err(e) =
                    renderer::xml::load_str(&xml, "scene.xml".as_ref(), &Default::default())
                {
                    panic!("generate wrote a scene that does not load: {e}\n{xml}");
                }
            }),
        },
    ]
}

/// Prints and saves an input that panicked.
fn report(target: &str, input: &[u8]) -> String {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-crashes");
    std::fs::create_dir_all(&dir).unwrap();
    let hash = input.iter().fold(0xcbf29ce484222325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    });
    let path = dir.join(format!("{target}-{hash:016x}.bin"));
    std::fs::write(&path, input).unwrap();
    let escaped: String = input
        .iter()
        .flat_map(|&b| std::ascii::escape_default(b))
        .map(char::from)
        .collect();
    format!(
        "{target}: panicked on {} (saved as {}):\nb\"{escaped}\"",
        input.len(),
        path.display()
    )
}

#[test]
fn fuzz_targets_never_panic() {
    let seconds: Option<f64> = std::env::var("FABRICGEN_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok());
    let seed: u64 = std::env::var("FABRICGEN_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(14);
    let targets = targets();
    let per_target = seconds.map(|s| Duration::from_secs_f64(s / targets.len() as f64));
    // Panics are caught and reported here; the default hook would print each.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut failures = Vec::new();
    let mut summary = Vec::new();
    for (k, t) in targets.iter().enumerate() {
        let mut rng = StdRng::seed_from_u64(seed.wrapping_mul(1000).wrapping_add(k as u64));
        let start = Instant::now();
        let mut corpus = t.seeds.clone();
        let mut n = 0u64;
        loop {
            let done = match per_target {
                Some(d) => start.elapsed() >= d,
                None => n >= 300,
            };
            if done {
                break;
            }
            let base = corpus[rng.random_range(0..corpus.len())].clone();
            let input = if n < t.seeds.len() as u64 {
                base
            } else {
                mutate(&mut rng, &base, &t.seeds, 1 << 16)
            };
            n += 1;
            let result = catch_unwind(AssertUnwindSafe(|| (t.run)(&input)));
            if result.is_err() {
                failures.push(report(t.name, &input));
                break;
            }
            // Keep some mutants as bases, so mutations accumulate.
            if corpus.len() < 256 && rng.random_range(0..8) == 0 {
                corpus.push(input);
            }
        }
        summary.push(format!(
            "{}: {n} inputs in {:.1} s",
            t.name,
            start.elapsed().as_secs_f64()
        ));
    }
    std::panic::set_hook(hook);
    eprintln!("fuzz (seed {seed}): {}", summary.join("; "));
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// Inputs the fuzzer found to panic, kept so each fix stays fixed: each
/// runs through its target's function.
mod regressions {
    use super::targets;

    fn check(target: &str, input: &[u8]) {
        let t = targets().into_iter().find(|t| t.name == target).unwrap();
        (t.run)(input);
    }

    /// A POSITION accessor index past the accessors: the gltf crate's
    /// lookup unwrapped.
    #[test]
    fn gltf_attribute_index_past_the_accessors() {
        let json = super::gltf_json("").replace("\"POSITION\": 0", "\"POSITION\": 4294967295");
        check("gltf", json.as_bytes());
    }

    /// NUL bytes in a prompt went into the scene's XML comment, which then
    /// did not parse.
    #[test]
    fn prompt_with_nul_bytes() {
        check("prompt", b"hw-\x00\x00\x00\x00vy8 in navy");
    }
}
