//! Moment integrator (Mitsuba `moment`): runs nested integrators and adds,
//! for each, its image in XYZ and the second moment of its samples as AOV
//! channels. What Mitsuba 3.9.1 writes in the first RGB layer of the film
//! (`R`, `G`, `B`, measured with its `scalar_rgb` variant) is the first
//! nested integrator's image, unchanged; this renderer writes one RGB image,
//! so `moment` renders as its first nested integrator. The further nested
//! integrators and the moment channels are not computed; a warning says so.
//!
//! | child | meaning |
//! |---|---|
//! | `<integrator>` (one or more) | the integrators whose moments Mitsuba records; the first one's image is rendered |
//!
//! Reference: Mitsuba 3 `src/integrators/moment.cpp`.
//!
//! ```xml
//! <integrator type="moment">
//!     <integrator type="path"><integer name="max_depth" value="8"/></integrator>
//! </integrator>
//! ```

use super::Integrator;
use crate::error::{SceneError, Warning};
use crate::loader::Builder;
use crate::xml::Props;

/// `<integrator type="moment">`: its first nested integrator.
pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Integrator, SceneError> {
    let node = p.node();
    let kids = p.children_of("integrator");
    let Some(first) = kids.first() else {
        return Err(SceneError::invalid(
            node.loc.clone(),
            "moment needs a nested <integrator> (its image is what is rendered)",
        ));
    };
    let integrator = crate::loader::build_integrator(b, first)?;
    b.warnings.push(Warning {
        loc: node.loc.clone(),
        message: format!(
            "moment renders its first nested integrator's image (Mitsuba's RGB layer); \
             its moment channels{} are not written",
            if kids.len() > 1 {
                " and the other nested integrators"
            } else {
                ""
            }
        ),
    });
    Ok(integrator)
}

#[cfg(test)]
mod tests {
    use crate::integrator::Integrator;
    use crate::loader::load_test_scene;

    /// It renders as its first nested integrator, with a warning; without one it is an error.
    #[test]
    fn renders_the_first_nested_integrator() {
        let s = load_test_scene(r#"<integrator type="moment"><integrator type="path" name="a"><integer name="max_depth" value="3"/></integrator><integrator type="direct"/></integrator>"#).unwrap();
        match s.scene.integrator {
            Integrator::Path(p) => assert_eq!(p.max_depth, 3),
            other => panic!("{other:?}"),
        }
        assert!(
            s.warnings.iter().any(|w| w.message.contains("moment")),
            "{:?}",
            s.warnings
        );
        let e = load_test_scene(r#"<integrator type="moment"/>"#)
            .err()
            .expect("an error")
            .to_string();
        assert!(e.contains("nested") && e.contains("test.xml:"), "{e}");
        let e =
            load_test_scene(r#"<integrator type="moment"><integrator type="pth"/></integrator>"#)
                .err()
                .expect("an error")
                .to_string();
        assert!(e.contains("pth"), "{e}");
    }
}
