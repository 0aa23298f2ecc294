//! Arbitrary output variables (Mitsuba `aov`): writes the AOVs listed in
//! `aovs` (depth, normals, ...) as extra channels, plus the images of its
//! nested integrators. What Mitsuba 3.9.1 writes in the first RGB layer of
//! the film (`R`, `G`, `B`, measured with its `scalar_rgb` variant) is the
//! first nested integrator's image, and black without one. This renderer
//! writes one RGB image, so `aov` renders as its first nested integrator;
//! the AOV channels are not computed (a warning says so), and an `aov`
//! without a nested integrator, whose RGB image would be black, is an error.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `aovs` | string | required | comma-separated `name:type` pairs, `type` one of `albedo`, `depth`, `position`, `uv`, `geo_normal`, `sh_normal`, `dp_du`, `dp_dv`, `duv_dx`, `duv_dy`, `prim_index`, `shape_index` |
//! | `<integrator>` | child | — | nested integrators; the first one's image is rendered |
//!
//! Reference: Mitsuba 3 `src/integrators/aov.cpp`.
//!
//! ```xml
//! <integrator type="aov">
//!     <string name="aovs" value="dd.y:depth,nn:sh_normal"/>
//!     <integrator type="path"/>
//! </integrator>
//! ```

use super::Integrator;
use crate::error::{SceneError, Warning};
use crate::loader::Builder;
use crate::xml::Props;

/// The AOV types of Mitsuba 3.9.1's `aov`.
const TYPES: &[&str] = &[
    "albedo",
    "depth",
    "position",
    "uv",
    "geo_normal",
    "sh_normal",
    "dp_du",
    "dp_dv",
    "duv_dx",
    "duv_dy",
    "prim_index",
    "shape_index",
];

/// `<integrator type="aov">`: its first nested integrator.
pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Integrator, SceneError> {
    let node = p.node();
    let Some(spec) = p.string_opt("aovs")? else {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "aov needs the string \"aovs\" (name:type pairs)",
        ));
    };
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let ok = match item.split_once(':') {
            Some((name, ty)) => !name.is_empty() && TYPES.contains(&ty),
            None => false,
        };
        if !ok {
            return Err(SceneError::bad_value(
                p.loc_of("aovs"),
                "aovs",
                item,
                &format!("name:type with type one of {}", TYPES.join(", ")),
            ));
        }
    }
    let Some(first) = p.children_of("integrator").first().copied() else {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "aov without a nested <integrator> writes only AOV channels (its RGB image is black); \
             this renderer writes the RGB image only: nest the integrator to render",
        ));
    };
    let integrator = crate::loader::build_integrator(b, first)?;
    b.warnings.push(Warning {
        loc: node.loc.clone(),
        message: format!(
            "aov renders its first nested integrator's image (Mitsuba's RGB layer); the AOV channels \"{spec}\" are not written"
        ),
    });
    Ok(integrator)
}

#[cfg(test)]
mod tests {
    use crate::integrator::Integrator;
    use crate::loader::load_test_scene;

    /// It renders as its nested integrator, with a warning; bad `aovs` and a
    /// missing nested integrator are errors naming the file.
    #[test]
    fn renders_the_nested_integrator() {
        let s = load_test_scene(r#"<integrator type="aov"><string name="aovs" value="dd.y:depth, nn:sh_normal"/><integrator type="direct"/></integrator>"#).unwrap();
        assert!(matches!(s.scene.integrator, Integrator::Direct(_)));
        assert!(
            s.warnings.iter().any(|w| w.message.contains("dd.y:depth")),
            "{:?}",
            s.warnings
        );
        for (bad, expect) in [
            (
                r#"<integrator type="aov"><string name="aovs" value="dd:depth"/></integrator>"#,
                "nested",
            ),
            (
                r#"<integrator type="aov"><string name="aovs" value="dd:deepness"/><integrator type="path"/></integrator>"#,
                "deepness",
            ),
            (
                r#"<integrator type="aov"><string name="aovs" value="depth"/><integrator type="path"/></integrator>"#,
                "name:type",
            ),
            (
                r#"<integrator type="aov"><integrator type="path"/></integrator>"#,
                "aovs",
            ),
        ] {
            let e = load_test_scene(bad).err().expect("an error").to_string();
            assert!(e.contains(expect) && e.contains("test.xml:"), "{bad}: {e}");
        }
    }
}
