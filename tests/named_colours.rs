//! Named colours render as asked (issue 13, `albedo_mode="reflectance"`,
//! [`renderer::bsdf::fabric::reflectance`]).
//!
//! A plain cotton sheet (`preset="cotton"`, the default optical thickness 2)
//! lies under a uniform white sky (`constant` emitter, radiance 1) above a
//! black floor, which takes away the light from below. Rendered by the path
//! tracer with an orthographic camera at view cosine `μ`, a pixel's mean is
//! the cloth's directional reflectance `ρ(μ)` (averaged over many cells);
//! the bihemispherical reflectance the colour names is
//! `R = 2∫₀¹ ρ(μ) μ dμ`, integrated by 4-point Gauss-Legendre over `μ`. This
//! estimate shares nothing with the material's own measurement but the BSDF:
//! it samples light paths through the scene, not `eval` at random pairs.
//!
//! Six colours (linear RGB): white, pale blue, pale pink, cream, mid grey and
//! navy. Each must come out within 15 % per channel, and with its hue: the
//! chromaticity `c/Σc` of every channel within 5 % of the asked one. The
//! bright ones are beyond what the sheet reflects at thickness 2 (at most
//! 0.64, issue 13), so they also check that the material raises its
//! thickness to reach them.

use renderer::loader::load_scene_str;
use renderer::math::Rgb;
use std::path::Path;

const COLOURS: [(&str, [f32; 3]); 6] = [
    ("white", [0.9, 0.9, 0.9]),
    ("pale blue", [0.62, 0.79, 0.92]),
    ("pale pink", [0.95, 0.66, 0.72]),
    ("cream", [0.93, 0.87, 0.70]),
    ("mid grey", [0.214, 0.214, 0.214]),
    ("navy", [0.0137, 0.0232, 0.0578]),
];

/// Gauss-Legendre nodes and weights on [0, 1].
const GAUSS: [(f32, f32); 4] = [
    (0.069_431_84, 0.173_927_42),
    (0.330_009_5, 0.326_072_58),
    (0.669_990_5, 0.326_072_58),
    (0.930_568_2, 0.173_927_42),
];

fn scene(colour: [f32; 3], mu: f32) -> String {
    let (s, c) = ((1.0 - mu * mu).sqrt(), mu);
    format!(
        r#"<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="orthographic">
        <transform name="to_world"><scale x="0.3" y="0.3"/><lookat origin="{ox}, 0, {oz}" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/><rfilter type="box"/></film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="10"/></transform>
        <bsdf type="fabric">
            <string name="draft" value="plain"/><string name="preset" value="cotton"/>
            <integer name="repeat_u" value="150"/><integer name="repeat_v" value="150"/>
            <string name="albedo_mode" value="reflectance"/>
            <rgb name="albedo" value="{r}, {g}, {b}"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="100"/><translate z="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    </shape>
</scene>"#,
        ox = 5.0 * s,
        oz = 5.0 * c,
        r = colour[0],
        g = colour[1],
        b = colour[2],
    )
}

/// `R` of the sheet asked to reflect `colour`, and the loader's warnings.
fn rendered(colour: [f32; 3]) -> (Rgb, Vec<String>) {
    let mut sum = Rgb::ZERO;
    let mut warnings = Vec::new();
    for (i, &(mu, w)) in GAUSS.iter().enumerate() {
        let loaded = load_scene_str(&scene(colour, mu), Path::new("virtual/colours.xml"), &[])
            .expect("the scene loads");
        if i == 0 {
            warnings = loaded.warnings.iter().map(|w| w.to_string()).collect();
        }
        let img = renderer::render::render(&loaded.scene, 16, 7 + i as u64, &|_| {});
        let n = img.pixels.len() as f32;
        let rho = img.pixels.iter().fold(Rgb::ZERO, |a, &p| a + p) / n;
        sum += 2.0 * w * mu * rho;
    }
    (sum, warnings)
}

#[test]
fn named_colours_are_reflected_as_asked() {
    let mut failures = Vec::new();
    for (name, asked) in COLOURS {
        let want = Rgb::from(asked);
        let (got, warnings) = rendered(asked);
        let chroma = |c: Rgb| c / (c.x + c.y + c.z);
        let (cw, cg) = (chroma(want), chroma(got));
        let channel = (got / want - 1.0).abs().max_element();
        let hue = (cg / cw - 1.0).abs().max_element();
        eprintln!(
            "{name:>9}: asked ({:.4}, {:.4}, {:.4}) reflected ({:.4}, {:.4}, {:.4}): worst channel {:.1} %, chromaticity {:.1} %; {}",
            want.x,
            want.y,
            want.z,
            got.x,
            got.y,
            got.z,
            100.0 * channel,
            100.0 * hue,
            if warnings.is_empty() { "no warning".to_string() } else { warnings.join("; ") }
        );
        if channel > 0.15 || hue > 0.05 {
            failures.push(name);
        }
    }
    assert!(failures.is_empty(), "not as asked: {failures:?}");
}
