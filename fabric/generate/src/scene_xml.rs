//! `scene.xml`: the generated fabric on a draped cloth and a flat swatch,
//! with lights and two cameras, in Mitsuba 3 XML for the renderer crate.
//!
//! The parameter names of the renderer's `<bsdf type="fabric">` plugin
//! (`renderer/src/bsdf/fabric.rs`) that this file writes are the one table
//! [`param`], whose yarn parameters come from the woven model's parameter
//! set ([`fabric::woven::param_set`]): `draft`, `repeat_u`, `repeat_v`, `albedo` (texture, rgb
//! or `"yarn"`), `warp_albedo`, `weft_albedo`, `albedo_mode` (always
//! `reflectance`: the generated colours are the cloth's reflectance, not
//! the flakes' single-scattering albedo), `alpha`, `thickness`, `width`,
//! `psi`, `plies`, `helix_angle`, `sliding`, `flyaway_density`, `seed`,
//! `u_max` for a satin's straight floats and `warp_u_max_list` where ends
//! differ in take-up (seersucker).
//!
//! The file is written by the escaping writer of [`crate::xml`]: the prompt
//! (in the header comment), the file names and the mesh path cannot break
//! it.
//!
//! Layout (1 unit = 1 cm, y up): a 200 cm ground; the draped cloth
//! ([`SceneFiles::mesh`]: by default `cloth_draped.obj`, written beside the
//! scene by [`cloth_obj`], a 30 cm square falling over a rounded form, with
//! UVs over [0, 1]; or a mesh of the user's, referenced where it is) at the
//! origin; an 8 cm flat swatch at x = 24. Cameras, numbered in file order as
//! Mitsuba numbers them: the **close-up** of the swatch is sensor 0 (what
//! `fabricgen render` and Mitsuba render by default), the **full view**
//! sensor 1 (`fabricgen render --sensor 1`, `mitsuba -s 1`). Light: one
//! 30 cm area light and a dim constant environment. The area light is placed as a photographer lights the
//! fabric to show what it is known for ([`KeyLight::for_fabric`]): above
//! and to the camera's side for most; for a satin (satin, sateen, damask)
//! on the far side of the swatch, so the floats' sheen reaches the camera;
//! for a waffle a raking light from the side, which brings out its cells.
//!
//! Render settings: `path` with `max_depth` 8 and `emitter_sampling = all`
//! (both lights sampled at every vertex, not one chosen at random), and the
//! `multijitter` sampler (Mitsuba's; stratified pixel, light and BSDF
//! samples). On the 3-ply basket scenes these reach a relMSE of 0.01 in a
//! fraction of the time of `independent` with one emitter per vertex
//! (`benches/cloth_time_to_error.rs`); both converge to the same image.

use crate::family::Family;
use crate::xml::{Document, Element};
use crate::{ColorMode, Generated};

/// The area light of the scene: its centre (cm), whether it faces straight
/// down or the swatch, its radiance, and why it is there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyLight {
    /// Centre of the 30 cm square, cm.
    pub position: [f32; 3],
    /// `true`: facing the swatch centre; `false`: facing straight down.
    pub faces_swatch: bool,
    /// Radiance (grey).
    pub radiance: f32,
    /// What the placement shows.
    pub why: &'static str,
}

impl KeyLight {
    /// The light for `family` (module docs). The close-up camera looks at
    /// the swatch from +z, 35° from its normal, along the warp.
    ///
    /// - Default: 70 cm up, 28.7 cm from the swatch toward the camera's
    ///   side (x − 14, z + 25), facing down, radiance 16.
    /// - Satin-like: the same height and distance on the far side of the
    ///   swatch along the warp (z − 28.7): the light the warp floats
    ///   mirror toward the camera. On the 8-end satin close-up the mean
    ///   brightness over light azimuths about the normal ranges 1.39 : 1,
    ///   its peak here (1.04 : 1 for 2-ply yarns at a 25° helix on floats
    ///   bent to 22°; [`crate::float_straightness`] and the organzine helix
    ///   of [`crate::priors`] make the difference).
    /// - Waffle: a raking light 25° above the swatch's horizon on its +x
    ///   side at 72 cm, facing it, its radiance raised so the swatch gets
    ///   the irradiance of the default light (29.4 for 16): it doubles the
    ///   cell contrast of the top view (5.7 % to 12.0 %, (max − min)/mean
    ///   of the 36 cells' brightness; `docs/generated/fold_cells.py`).
    pub fn for_fabric(family: Family) -> Self {
        let default = Self {
            position: [10.0, 70.0, 25.0],
            faces_swatch: false,
            radiance: 16.0,
            why: "above, on the camera's side",
        };
        if family.satin_like() {
            let r = (14f32 * 14.0 + 25.0 * 25.0).sqrt();
            return Self {
                position: [SWATCH_X, 70.0, -r],
                why: "satin: on the far side along the warp floats, whose sheen it sends to the close-up camera",
                ..default
            };
        }
        if family == Family::Waffle {
            let (el, d) = (25f32.to_radians(), 72.0f32);
            // the default light on the swatch: facing down from d0 at an
            // angle whose cosine c0 enters at both ends; here facing the
            // swatch from d at elevation el (one cosine, sin el)
            let d0 = (14f32 * 14.0 + 70.0 * 70.0 + 25.0 * 25.0).sqrt();
            let c0 = 70.0 / d0;
            let radiance = 16.0 * c0 * c0 / (d0 * d0) * d * d / el.sin();
            return Self {
                position: [SWATCH_X + d * el.cos(), d * el.sin(), 0.0],
                faces_swatch: true,
                radiance: (radiance * 10.0).round() / 10.0,
                why: "waffle: a raking light from the side, which brings out the cells",
            };
        }
        default
    }
}

/// x of the flat swatch's centre, cm.
const SWATCH_X: f32 = 24.0;

/// Size of the draped cloth, mm.
pub const CLOTH_MM: f32 = 300.0;
/// Size of the flat swatch, mm.
pub const SWATCH_MM: f32 = 80.0;
/// Physical size of one albedo tile, mm.
pub const ALBEDO_TILE_MM: f32 = 50.0;

/// File names the scene refers to (relative to the scene).
#[derive(Clone, Debug)]
pub struct SceneFiles {
    /// The draft.
    pub draft: String,
    /// The albedo.
    pub albedo: String,
    /// The draped mesh, as the scene names it (relative to the scene's
    /// folder, `/`-separated; XML-escaped when written).
    pub mesh: String,
    /// Its shape plugin: `obj`, `ply` or `gltf`.
    pub mesh_type: String,
}

impl Default for SceneFiles {
    fn default() -> Self {
        Self {
            draft: "draft.wif".into(),
            albedo: "albedo.png".into(),
            mesh: "cloth_draped.obj".into(),
            mesh_type: "obj".into(),
        }
    }
}

/// The fabric material's parameters this writer names: the XML name and
/// the property tag of each. The yarn parameters are the woven model's
/// parameter set, [`fabric::woven::param_set`] (names and kinds, the ones
/// the renderer's loader and `fabricgen maps` read); the others belong to
/// the renderer's material (`renderer/src/bsdf/fabric.rs`).
pub mod param {
    use fabric::woven::param_set::{GlobalKey, Kind, Spec, SystemKey, GLOBAL, SYSTEM, YARN_LISTS};

    /// A parameter: its name in the scene and its tag.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Param {
        /// `name="..."`.
        pub name: &'static str,
        /// `<float>`, `<integer>`, `<boolean>`, `<string>` or `<rgb>`.
        pub tag: &'static str,
    }

    const fn p(name: &'static str, tag: &'static str) -> Param {
        Param { name, tag }
    }

    /// The tag a value of `kind` is written with (degrees are floats).
    const fn tag(kind: Kind) -> &'static str {
        match kind {
            Kind::Float | Kind::Degrees => "float",
            Kind::Int => "integer",
            Kind::Bool => "boolean",
        }
    }

    /// The parameter of `set` with `key`, looked up at compile time (a key
    /// without a spec does not compile). A macro: const functions cannot
    /// compare the two key types through a trait.
    macro_rules! lookup {
        ($set:expr, $key:expr) => {{
            let mut i = 0;
            while i < $set.len() {
                if $set[i].key as usize == $key as usize {
                    return spec(&$set[i]);
                }
                i += 1;
            }
            panic!("a yarn parameter key without a spec")
        }};
    }

    /// A per-system yarn parameter, written for both systems.
    const fn system(key: SystemKey) -> Param {
        lookup!(SYSTEM, key)
    }

    /// A yarn parameter of the whole fabric.
    const fn global(key: GlobalKey) -> Param {
        lookup!(GLOBAL, key)
    }

    const fn spec<K>(s: &Spec<K>) -> Param {
        p(s.name, tag(s.kind))
    }

    /// The draft file.
    pub const DRAFT: Param = p("draft", "string");
    /// Draft repeats across U.
    pub const REPEAT_U: Param = global(GlobalKey::RepeatU);
    /// Draft repeats across V.
    pub const REPEAT_V: Param = global(GlobalKey::RepeatV);
    /// The albedo: a texture, an rgb, or the string `yarn` (per-thread
    /// colours of the draft).
    pub const ALBEDO: Param = p("albedo", "string");
    /// The warp's colour.
    pub const WARP_ALBEDO: Param = p("warp_albedo", "rgb");
    /// The weft's colour.
    pub const WEFT_ALBEDO: Param = p("weft_albedo", "rgb");
    /// What the albedo colours mean.
    pub const ALBEDO_MODE: Param = p("albedo_mode", "string");
    /// SpongeCake fibre roughness.
    pub const ALPHA: Param = p("alpha", "float");
    /// Optical thickness of a yarn layer.
    pub const THICKNESS: Param = p("thickness", "float");
    /// Yarn width relative to its spacing.
    pub const WIDTH: Param = system(SystemKey::Width);
    /// Fibre twist angle, degrees.
    pub const PSI: Param = system(SystemKey::Psi);
    /// Plies per yarn.
    pub const PLIES: Param = system(SystemKey::Plies);
    /// Ply helix angle, degrees.
    pub const HELIX_ANGLE: Param = system(SystemKey::HelixAngle);
    /// Yarn sliding strength.
    pub const SLIDING: Param = system(SystemKey::Sliding);
    /// Flyaway density.
    pub const FLYAWAY_DENSITY: Param = global(GlobalKey::FlyawayDensity);
    /// Seed of the model's noise.
    pub const SEED: Param = global(GlobalKey::Seed);
    /// Spine inclination of both systems (a satin's straight floats).
    pub const U_MAX: Param = system(SystemKey::UMax);
    /// Per-end spine inclination of the warp (a stripe of different take-up).
    pub const WARP_U_MAX_LIST: Param = p(YARN_LISTS[0].name, "string");

    /// Every parameter, in the order the writer writes them.
    pub const ALL: &[Param] = &[
        DRAFT,
        REPEAT_U,
        REPEAT_V,
        ALBEDO,
        WARP_ALBEDO,
        WEFT_ALBEDO,
        ALBEDO_MODE,
        ALPHA,
        THICKNESS,
        WIDTH,
        PSI,
        PLIES,
        HELIX_ANGLE,
        SLIDING,
        FLYAWAY_DENSITY,
        SEED,
        U_MAX,
        WARP_U_MAX_LIST,
    ];
}

use param::Param;

fn rgb(c: [f32; 3]) -> String {
    format!("{:.5}, {:.5}, {:.5}", c[0], c[1], c[2])
}

/// Draft repeats across a piece `size_mm` wide (ends) and high (picks).
pub fn repeats(g: &Generated, size_mm: f32) -> (u32, u32) {
    let s = g.yarn.spacing_mm.value.max(1e-3);
    let r = |threads: usize| ((size_mm / (threads as f32 * s)).round() as u32).clamp(1, 65536);
    (r(g.draft.width), r(g.draft.height))
}

/// `<TAG name="NAME" value="VALUE"/>`.
fn prop(tag: &'static str, name: &'static str, value: impl std::fmt::Display) -> Element {
    Element::new(tag).attr("name", name).attr("value", value)
}

/// The property of a fabric parameter.
fn fabric_prop(p: Param, value: impl std::fmt::Display) -> Element {
    prop(p.tag, p.name, value)
}

/// A perspective sensor looking from `origin` at `target` with `fov` degrees.
fn sensor(fov: u32, origin: &str, target: &str) -> Element {
    Element::new("sensor")
        .attr("type", "perspective")
        .child(prop("float", "fov", fov))
        .child(
            Element::new("transform").attr("name", "to_world").child(
                Element::new("lookat")
                    .attr("origin", origin)
                    .attr("target", target)
                    .attr("up", "0, 1, 0"),
            ),
        )
        .child(
            Element::new("sampler")
                .attr("type", "multijitter")
                .inline()
                .child(prop("integer", "sample_count", "$spp")),
        )
        .child(
            Element::new("film")
                .attr("type", "hdrfilm")
                .child(prop("integer", "width", "$res"))
                .child(prop("integer", "height", "$res"))
                .child(Element::new("rfilter").attr("type", "gaussian")),
        )
}

/// The `<bsdf type="fabric">` element for a piece `size_mm` across.
pub fn fabric_bsdf(g: &Generated, files: &SceneFiles, id: &str, size_mm: f32) -> Element {
    use param::*;
    let y = &g.yarn;
    let (ru, rv) = repeats(g, size_mm);
    let tile = size_mm / ALBEDO_TILE_MM;
    let mut b = Element::new("bsdf")
        .attr("type", "fabric")
        .attr("id", id)
        .child(fabric_prop(DRAFT, &files.draft))
        .child(fabric_prop(REPEAT_U, ru))
        .child(fabric_prop(REPEAT_V, rv));
    match &g.color_mode {
        ColorMode::Texture => b.push(
            Element::new("texture")
                .attr("type", "bitmap")
                .attr("name", ALBEDO.name)
                .child(prop("string", "filename", &files.albedo))
                .child(
                    Element::new("transform")
                        .attr("name", "to_uv")
                        .inline()
                        .child(
                            Element::new("scale")
                                .attr("x", format!("{tile:.4}"))
                                .attr("y", format!("{tile:.4}")),
                        ),
                ),
        ),
        ColorMode::Systems { warp, weft } => {
            b.push(fabric_prop(WARP_ALBEDO, rgb(*warp)));
            b.push(fabric_prop(WEFT_ALBEDO, rgb(*weft)));
        }
        ColorMode::Threads => b.push(fabric_prop(ALBEDO, "yarn")),
    }
    // the colours are what the cloth should reflect; the renderer maps them
    // to the flakes' single-scattering albedo by its measured curve
    let mut b = b
        .child(fabric_prop(ALBEDO_MODE, "reflectance"))
        .child(fabric_prop(ALPHA, format!("{:.4}", y.alpha.value)))
        .child(fabric_prop(THICKNESS, format!("{:.4}", y.thickness.value)))
        .child(fabric_prop(WIDTH, format!("{:.4}", y.width.value.min(1.0))))
        .child(fabric_prop(PSI, format!("{:.2}", y.psi.value)))
        .child(fabric_prop(PLIES, y.plies.value))
        .child(fabric_prop(
            HELIX_ANGLE,
            format!("{:.2}", y.helix_angle.value),
        ))
        .child(fabric_prop(
            SLIDING,
            format!("{:.4}", y.sliding.value.min(0.95)),
        ))
        .child(fabric_prop(
            FLYAWAY_DENSITY,
            format!("{:.4}", y.flyaway_density.value.clamp(0.0, 1.0)),
        ))
        .child(fabric_prop(SEED, g.seed % (u32::MAX as u64 + 1)));
    if let Some(u) = &y.u_max {
        b.push(fabric_prop(U_MAX, format!("{:.4}", u.value)));
    }
    if let Some(list) = &y.warp_u_max {
        let text: Vec<String> = list.value.iter().map(|u| format!("{u}")).collect();
        b.push(fabric_prop(WARP_U_MAX_LIST, text.join(" ")));
    }
    b
}

/// A `<transform name="to_world">` of the given steps.
fn to_world(steps: Vec<Element>) -> Element {
    steps.into_iter().fold(
        Element::new("transform").attr("name", "to_world"),
        Element::child,
    )
}

/// `<rotate x="1" angle="ANGLE"/>`.
fn rotate_x(angle: &str) -> Element {
    Element::new("rotate").attr("x", "1").attr("angle", angle)
}

/// `<scale value="S"/>`.
fn scale(s: &str) -> Element {
    Element::new("scale").attr("value", s)
}

/// `<ref id="ID"/>`.
fn reference(id: &str) -> Element {
    Element::new("ref").attr("id", id)
}

/// `<rgb name="NAME" value="V"/>`.
fn rgb_prop(name: &'static str, v: &str) -> Element {
    prop("rgb", name, v)
}

/// The transform of the key light's 30 cm square.
fn light_steps(l: &KeyLight) -> Vec<Element> {
    let [x, y, z] = l.position;
    if l.faces_swatch {
        vec![
            scale("15"),
            Element::new("lookat")
                .attr("origin", format!("{x:.3}, {y:.3}, {z:.3}"))
                .attr("target", format!("{SWATCH_X}, 0, 0"))
                .attr("up", "0, 1, 0"),
        ]
    } else {
        vec![
            rotate_x("90"),
            scale("15"),
            Element::new("translate")
                .attr("x", format!("{x}"))
                .attr("y", format!("{y}"))
                .attr("z", format!("{z}")),
        ]
    }
}

/// The whole scene.
pub fn scene_xml(g: &Generated, files: &SceneFiles) -> String {
    let light = KeyLight::for_fabric(g.family);
    let scene = Element::new("scene")
        .attr("version", "3.0.0")
        .child(
            Element::new("default")
                .attr("name", "spp")
                .attr("value", 64),
        )
        .child(
            Element::new("default")
                .attr("name", "res")
                .attr("value", 256),
        )
        .child(
            Element::new("integrator")
                .attr("type", "path")
                .child(prop("integer", "max_depth", 8))
                .child(prop("string", "emitter_sampling", "all")),
        )
        .blank()
        .child(sensor(11, "24, 4.5, 3.2", "24, 0.02, 0"))
        .child(sensor(40, "10, 42, 62", "8, 3, 0"))
        .blank()
        .child(fabric_bsdf(g, files, "fabric_cloth", CLOTH_MM))
        .child(fabric_bsdf(g, files, "fabric_swatch", SWATCH_MM))
        .child(
            Element::new("bsdf")
                .attr("type", "diffuse")
                .attr("id", "ground")
                .child(rgb_prop("reflectance", "0.35, 0.35, 0.35")),
        )
        .blank()
        .child(
            Element::new("shape")
                .attr("type", &files.mesh_type)
                .child(prop("string", "filename", &files.mesh))
                .child(reference("fabric_cloth")),
        )
        .child(
            Element::new("shape")
                .attr("type", "rectangle")
                .child(to_world(vec![
                    rotate_x("-90"),
                    scale("4"),
                    Element::new("translate")
                        .attr("x", format!("{SWATCH_X}"))
                        .attr("y", "0.02")
                        .attr("z", "0"),
                ]))
                .child(reference("fabric_swatch")),
        )
        .child(
            Element::new("shape")
                .attr("type", "rectangle")
                .child(to_world(vec![rotate_x("-90"), scale("100")]))
                .child(reference("ground")),
        )
        .blank()
        .child(
            Element::new("shape")
                .attr("type", "rectangle")
                .child(to_world(light_steps(&light)))
                .child(Element::new("emitter").attr("type", "area").child(rgb_prop(
                    "radiance",
                    &format!("{r}, {r}, {r}", r = light.radiance),
                ))),
        )
        .child(
            Element::new("emitter")
                .attr("type", "constant")
                .child(rgb_prop("radiance", "0.15, 0.15, 0.16")),
        );
    Document::new(scene)
        .comment(format!(
            "Generated by `fabricgen generate` from the prompt: {}\n     seed {}; parameters and their reasons in params.json.\n     Sensor 0: close-up of the flat swatch; sensor 1: full view. 1 unit = 1 cm.{}",
            g.prompt,
            g.seed,
            // only a placement other than the default is explained
            if light == KeyLight::for_fabric(Family::Plain) {
                String::new()
            } else {
                format!("\n     Light: {}.", light.why)
            }
        ))
        .to_string()
}

/// The draped cloth: a `CLOTH_MM` square (in cm) on a `n` x `n` vertex grid
/// falling over a rounded form, with folds, UVs over [0, 1] and normals
/// (finite differences of the height function). Deterministic.
pub fn cloth_obj(n: usize) -> String {
    let n = n.max(2);
    let half = CLOTH_MM / 20.0;
    let height = |x: f32, z: f32| {
        let r2 = x * x + z * z;
        let form = 9.0 * (-r2 / 45.0).exp();
        let fold = 0.9
            * (0.8 * x + 0.35 * z).sin()
            * (0.6 * z - 0.2 * x).cos()
            * (1.0 - (-r2 / 45.0).exp());
        (form + fold).max(0.0) + 0.05
    };
    let mut s =
        String::from("# draped cloth, generated by fabricgen (30 cm square, 1 unit = 1 cm)\n");
    for j in 0..n {
        for i in 0..n {
            let (u, v) = (i as f32 / (n - 1) as f32, j as f32 / (n - 1) as f32);
            let (x, z) = (-half + 2.0 * half * u, half - 2.0 * half * v);
            s += &format!("v {x:.5} {:.5} {z:.5}\n", height(x, z));
        }
    }
    for j in 0..n {
        for i in 0..n {
            s += &format!(
                "vt {:.6} {:.6}\n",
                i as f32 / (n - 1) as f32,
                j as f32 / (n - 1) as f32
            );
        }
    }
    let e = 1e-2;
    for j in 0..n {
        for i in 0..n {
            let (u, v) = (i as f32 / (n - 1) as f32, j as f32 / (n - 1) as f32);
            let (x, z) = (-half + 2.0 * half * u, half - 2.0 * half * v);
            let dx = (height(x + e, z) - height(x - e, z)) / (2.0 * e);
            let dz = (height(x, z + e) - height(x, z - e)) / (2.0 * e);
            let len = (dx * dx + 1.0 + dz * dz).sqrt();
            s += &format!("vn {:.5} {:.5} {:.5}\n", -dx / len, 1.0 / len, -dz / len);
        }
    }
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let a = j * n + i + 1;
            let (b, c, d) = (a + 1, a + n, a + n + 1);
            // counter-clockwise seen from +y: a (u0,v0) -> c (u0,v1) -> d, upward normal
            s += &format!(
                "f {a}/{a}/{a} {b}/{b}/{b} {d}/{d}/{d}\nf {a}/{a}/{a} {d}/{d}/{d} {c}/{c}/{c}\n"
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{generate, Options};

    fn gen(prompt: &str) -> Generated {
        generate(
            prompt,
            &Options {
                albedo_size: 8,
                ..Options::default()
            },
        )
    }

    #[test]
    fn a_hostile_prompt_and_path_cannot_break_the_scene() {
        let prompt = "navy <twill> & \"denim\" 'x' -- ---> <!-- ]]> \u{1}\u{7f} tab\tend-";
        let g = gen(prompt);
        let files = SceneFiles {
            mesh: "../my \"cloth\" & <folds>'s.obj".into(),
            ..SceneFiles::default()
        };
        let text = scene_xml(&g, &files);
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "scene");
        // one comment, holding the prompt's words
        let comments: Vec<&str> = doc
            .root()
            .children()
            .filter_map(|n| n.is_comment().then(|| n.text()).flatten())
            .collect();
        assert_eq!(comments.len(), 1);
        for w in ["<twill>", "&", "\"denim\"", "'x'", "]]>", "tab\tend-"] {
            assert!(
                comments[0].contains(w),
                "{w} missing from {:?}",
                comments[0]
            );
        }
        // the mesh path reads back exactly
        let filenames: Vec<&str> = root
            .descendants()
            .filter(|n| n.attribute("name") == Some("filename"))
            .filter_map(|n| n.attribute("value"))
            .collect();
        assert!(filenames.contains(&files.mesh.as_str()), "{filenames:?}");
        // everything else is the usual scene: two sensors, two fabrics
        let count = |tag: &str| root.children().filter(|n| n.has_tag_name(tag)).count();
        assert_eq!((count("sensor"), count("bsdf"), count("shape")), (2, 3, 4));
    }

    #[test]
    fn the_fabric_takes_the_parameters_of_the_table() {
        for (prompt, colours) in [
            ("red floral cotton", &[param::ALBEDO][..]),
            (
                "raw indigo denim",
                &[param::WARP_ALBEDO, param::WEFT_ALBEDO][..],
            ),
            ("black and white houndstooth", &[param::ALBEDO][..]),
            (
                "blue and white seersucker",
                &[param::ALBEDO, param::WARP_U_MAX_LIST][..],
            ),
            ("black silk satin", &[param::ALBEDO, param::U_MAX][..]),
        ] {
            let g = gen(prompt);
            let text = scene_xml(&g, &SceneFiles::default());
            let doc = roxmltree::Document::parse(&text).unwrap();
            let bsdf = doc
                .descendants()
                .find(|n| n.attribute("id") == Some("fabric_swatch"))
                .unwrap();
            let written: Vec<(&str, &str)> = bsdf
                .children()
                .filter(|n| n.is_element())
                .map(|n| (n.tag_name().name(), n.attribute("name").unwrap()))
                .collect();
            let want: Vec<(&str, &str)> = param::ALL
                .iter()
                .filter(|p| {
                    ![
                        param::ALBEDO,
                        param::WARP_ALBEDO,
                        param::WEFT_ALBEDO,
                        param::U_MAX,
                        param::WARP_U_MAX_LIST,
                    ]
                    .contains(p)
                        || colours.contains(p)
                })
                .map(|p| {
                    // a texture albedo is a <texture name="albedo">
                    let tag = if *p == param::ALBEDO && g.color_mode == ColorMode::Texture {
                        "texture"
                    } else {
                        p.tag
                    };
                    (tag, p.name)
                })
                .collect();
            assert_eq!(written, want, "{prompt}");
        }
    }
}
