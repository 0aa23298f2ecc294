//! `scene.xml`: the generated fabric on a draped cloth and a flat swatch,
//! with lights and two cameras, in Mitsuba 3 XML for the renderer crate.
//!
//! This is the one place that knows the XML parameter names of the
//! renderer's `<bsdf type="fabric">` plugin (`renderer/src/material/fabric.rs`):
//! `draft`, `repeat_u`, `repeat_v`, `albedo`
//! (texture, rgb or `"yarn"`), `warp_albedo`, `weft_albedo`, `albedo_mode`
//! (always `reflectance`: the generated colours are the cloth's
//! reflectance, not the flakes' single-scattering albedo), `alpha`,
//! `thickness`, `width`, `psi`, `plies`, `helix_angle`, `sliding`,
//! `flyaway_density`, `seed`. If they change, change [`fabric_bsdf`].
//!
//! Layout (1 unit = 1 cm, y up): a 200 cm ground; the draped cloth
//! ([`SceneFiles::mesh`]: by default `cloth_draped.obj`, written beside the
//! scene by [`cloth_obj`], a 30 cm square falling over a rounded form, with
//! UVs over [0, 1]; or a mesh of the user's, referenced where it is) at the
//! origin; an 8 cm flat swatch at x = 24. Cameras, numbered in file order as
//! Mitsuba numbers them: the **close-up** of the swatch is sensor 0 (what
//! `fabricgen render` and Mitsuba render by default), the **full view**
//! sensor 1 (`fabricgen render --sensor 1`, `mitsuba -s 1`). Light: one 30 cm
//! area light above and a dim constant environment.

use super::{ColorMode, Generated};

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

/// `s` as XML attribute text (`&`, `<`, `>`, `"`, `'` as entities).
fn xml_attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

fn rgb(c: [f32; 3]) -> String {
    format!("{:.5}, {:.5}, {:.5}", c[0], c[1], c[2])
}

/// Draft repeats across a piece `size_mm` wide (ends) and high (picks).
pub fn repeats(g: &Generated, size_mm: f32) -> (u32, u32) {
    let s = g.yarn.spacing_mm.value.max(1e-3);
    let r = |threads: usize| ((size_mm / (threads as f32 * s)).round() as u32).clamp(1, 65536);
    (r(g.draft.width), r(g.draft.height))
}

/// Appends one `<KIND name="NAME" value="VALUE"/>` property line.
fn prop(x: &mut String, kind: &str, name: &str, value: impl std::fmt::Display) {
    *x += &format!("        <{kind} name=\"{name}\" value=\"{value}\"/>\n");
}

/// A perspective sensor looking from `origin` at `target` with `fov` degrees.
fn sensor(fov: u32, origin: &str, target: &str) -> String {
    format!(
        r#"    <sensor type="perspective">
        <float name="fov" value="{fov}"/>
        <transform name="to_world">
            <lookat origin="{origin}" target="{target}" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>
"#
    )
}

/// The `<bsdf type="fabric">` element for a piece `size_mm` across.
pub fn fabric_bsdf(g: &Generated, files: &SceneFiles, id: &str, size_mm: f32) -> String {
    let y = &g.yarn;
    let (ru, rv) = repeats(g, size_mm);
    let tile = size_mm / ALBEDO_TILE_MM;
    let albedo = match &g.color_mode {
        ColorMode::Texture => format!(
            "        <texture type=\"bitmap\" name=\"albedo\">\n            <string name=\"filename\" value=\"{}\"/>\n            <transform name=\"to_uv\"><scale x=\"{tile:.4}\" y=\"{tile:.4}\"/></transform>\n        </texture>\n",
            files.albedo
        ),
        ColorMode::Systems { warp, weft } => format!(
            "        <rgb name=\"warp_albedo\" value=\"{}\"/>\n        <rgb name=\"weft_albedo\" value=\"{}\"/>\n",
            rgb(*warp),
            rgb(*weft)
        ),
        ColorMode::Threads => "        <string name=\"albedo\" value=\"yarn\"/>\n".to_string(),
    };
    let mut x = format!("    <bsdf type=\"fabric\" id=\"{id}\">\n");
    prop(&mut x, "string", "draft", files.draft.clone());
    prop(&mut x, "integer", "repeat_u", ru.to_string());
    prop(&mut x, "integer", "repeat_v", rv.to_string());
    x += &albedo;
    // the colours are what the cloth should reflect; the renderer maps them
    // to the flakes' single-scattering albedo by its measured curve
    prop(&mut x, "string", "albedo_mode", "reflectance");
    prop(&mut x, "float", "alpha", format!("{:.4}", y.alpha.value));
    prop(
        &mut x,
        "float",
        "thickness",
        format!("{:.4}", y.thickness.value),
    );
    prop(
        &mut x,
        "float",
        "width",
        format!("{:.4}", y.width.value.min(1.0)),
    );
    prop(&mut x, "float", "psi", format!("{:.2}", y.psi.value));
    prop(&mut x, "integer", "plies", y.plies.value.to_string());
    prop(
        &mut x,
        "float",
        "helix_angle",
        format!("{:.2}", y.helix_angle.value),
    );
    prop(
        &mut x,
        "float",
        "sliding",
        format!("{:.4}", y.sliding.value.min(0.95)),
    );
    prop(
        &mut x,
        "float",
        "flyaway_density",
        format!("{:.4}", y.flyaway_density.value.clamp(0.0, 1.0)),
    );
    prop(
        &mut x,
        "integer",
        "seed",
        (g.seed % (u32::MAX as u64 + 1)).to_string(),
    );
    x + "    </bsdf>\n"
}

/// The whole scene.
pub fn scene_xml(g: &Generated, files: &SceneFiles) -> String {
    let cloth = fabric_bsdf(g, files, "fabric_cloth", CLOTH_MM);
    let swatch = fabric_bsdf(g, files, "fabric_swatch", SWATCH_MM);
    let prompt = g.prompt.replace("--", "- -").replace(['<', '>', '&'], " ");
    let close_up = sensor(11, "24, 4.5, 3.2", "24, 0.02, 0");
    let full_view = sensor(40, "10, 42, 62", "8, 3, 0");
    format!(
        r#"<?xml version="1.0" encoding="utf-8"?>
<!-- Generated by `fabricgen generate` from the prompt: {prompt}
     seed {seed}; parameters and their reasons in params.json.
     Sensor 0: close-up of the flat swatch; sensor 1: full view. 1 unit = 1 cm. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="256"/>
    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

{close_up}{full_view}
{cloth}{swatch}    <bsdf type="diffuse" id="ground">
        <rgb name="reflectance" value="0.35, 0.35, 0.35"/>
    </bsdf>

    <shape type="{mesh_type}">
        <string name="filename" value="{mesh}"/>
        <ref id="fabric_cloth"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="4"/>
            <translate x="24" y="0.02" z="0"/>
        </transform>
        <ref id="fabric_swatch"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="100"/>
        </transform>
        <ref id="ground"/>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <scale value="15"/>
            <translate x="10" y="70" z="25"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="16, 16, 16"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.15, 0.15, 0.16"/>
    </emitter>
</scene>
"#,
        seed = g.seed,
        mesh = xml_attr(&files.mesh),
        mesh_type = files.mesh_type,
    )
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
