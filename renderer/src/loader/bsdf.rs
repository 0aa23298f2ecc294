//! `<bsdf>`: every plugin reads its own parameters (`from_props` in its
//! file under [`crate::bsdf`], whose family table maps the names to them);
//! this builds one node through that table.

use super::{lookup, Builder};
use crate::bsdf::{Material, PLUGINS};
use crate::error::SceneError;
use crate::xml::{Node, Props};

/// Builds the `<bsdf>` `node` (a nested one too: wrappers call this through
/// [`Builder::material`]).
pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Material, SceneError> {
    let p = Props::new(node);
    let construct = lookup(PLUGINS, node, "bsdf")?;
    let m = construct(b, &p)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(m)
}

/// The nested `<bsdf>` children of a wrapper, exactly `n` of them.
pub(crate) fn nested_bsdfs<'a>(p: &Props<'a>, n: usize) -> Result<Vec<&'a Node>, SceneError> {
    let node = p.node();
    let kids = p.children_of("bsdf");
    if kids.len() != n {
        return Err(SceneError::invalid(
            node.loc.clone(),
            format!(
                "{} expects {n} nested <bsdf>, found {}",
                node.plugin,
                kids.len()
            ),
        ));
    }
    Ok(kids)
}

#[cfg(test)]
mod tests {
    use crate::loader::load_scene_str;
    use std::path::Path;

    fn load(bsdf: &str) -> Result<crate::loader::LoadedScene, String> {
        let text = format!(
            r#"<scene version="3.0.0">
<sensor type="perspective"><float name="fov" value="40"/>
  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
<shape type="sphere">
{bsdf}
</shape>
</scene>"#
        );
        load_scene_str(&text, Path::new("/nonexistent/scene.xml"), &[]).map_err(|e| e.to_string())
    }

    /// Every new plugin loads with its defaults and with its parameters.
    #[test]
    fn plugins_load() {
        for b in [
            r#"<bsdf type="roughconductor"/>"#,
            r#"<bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="GGX"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.3"/><boolean name="sample_visible" value="false"/></bsdf>"#,
            r#"<bsdf type="roughconductor"><rgb name="eta" value="0.2"/><rgb name="k" value="3"/><rgb name="specular_reflectance" value="0.5"/></bsdf>"#,
            r#"<bsdf type="thindielectric"><string name="int_ior" value="diamond"/><float name="ext_ior" value="1.2"/></bsdf>"#,
            r#"<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>"#,
            r#"<bsdf type="plastic"><boolean name="nonlinear" value="true"/></bsdf>"#,
            r#"<bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>"#,
            r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="diffuse"/><bsdf type="twosided"><bsdf type="conductor"/></bsdf></bsdf>"#,
            r#"<bsdf type="mask"><float name="opacity" value="0.3"/><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></bsdf>"#,
            // nestings without limits
            r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="mask"><bsdf type="diffuse"/></bsdf><bsdf type="blendbsdf"><float name="weight" value="0.5"/><bsdf type="null"/><bsdf type="twosided"><bsdf type="twosided"><bsdf type="conductor"/></bsdf></bsdf></bsdf></bsdf>"#,
            r#"<bsdf type="null"/>"#,
        ] {
            load(b).unwrap_or_else(|e| panic!("{b}: {e}"));
        }
    }

    /// Bad parameters are errors that name the problem and the file:line:column, never defaults.
    #[test]
    fn bad_parameters_are_errors() {
        for (b, expect) in [
            (
                r#"<bsdf type="roughconductor"><string name="distribution" value="phong"/></bsdf>"#,
                "beckmann or ggx",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha" value="0.1"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.1"/></bsdf>"#,
                "not both",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha_u" value="0.1"/></bsdf>"#,
                "both alpha_u and alpha_v",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpah" value="0.1"/></bsdf>"#,
                "alpah",
            ),
            (
                r#"<bsdf type="roughconductor"><float name="alpha" value="-0.1"/></bsdf>"#,
                "non-negative",
            ),
            (
                r#"<bsdf type="roughconductor"><string name="material" value="Xx"/></bsdf>"#,
                "Au",
            ),
            (
                r#"<bsdf type="roughdielectric"><float name="int_ior" value="1.3"/><float name="ext_ior" value="1.3"/></bsdf>"#,
                "differ",
            ),
            (
                r#"<bsdf type="thindielectric"><string name="int_ior" value="glass"/></bsdf>"#,
                "known material name",
            ),
            (
                r#"<bsdf type="roughplastic"><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.2"/></bsdf>"#,
                "anisotropic",
            ),
            (
                r#"<bsdf type="blendbsdf"><bsdf type="diffuse"/><bsdf type="diffuse"/></bsdf>"#,
                "weight",
            ),
            (
                r#"<bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="diffuse"/></bsdf>"#,
                "expects 2 nested",
            ),
            (
                r#"<bsdf type="twosided"><bsdf type="mask"><bsdf type="diffuse"/></bsdf></bsdf>"#,
                "transmission",
            ),
            (
                r#"<bsdf type="twosided"><bsdf type="diffuse"/><bsdf type="dielectric"/></bsdf>"#,
                "transmission",
            ),
            (
                r#"<bsdf type="normalmap"><bsdf type="diffuse"/></bsdf>"#,
                "normalmap",
            ),
            (
                r#"<bsdf type="bumpmap"><bsdf type="diffuse"/></bsdf>"#,
                "exactly one nested <texture>",
            ),
            (
                r#"<bsdf type="plastic"><boolean name="nonlinear" value="yes please"/></bsdf>"#,
                "nonlinear",
            ),
        ] {
            match load(b) {
                Ok(_) => panic!("{b} loaded"),
                Err(e) => assert!(e.contains(expect) && e.contains("scene.xml:"), "{b}: {e}"),
            }
        }
    }
}
