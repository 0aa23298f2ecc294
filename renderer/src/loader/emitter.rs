//! `<emitter>`: the family table. Each emitter reads its own parameters
//! (`from_props` in its file under [`crate::emitter`]); `area` inside a
//! `<shape>`, or at the top level with an `id` for one shape to reference
//! (`<ref id="..."/>` inside the `<shape>`, as Mitsuba 3 allows; the
//! scene builder skips it there), every other one only at the top level.

use super::Builder;
use crate::emitter::{AreaLight, Constant, Directional, Emitter, Envmap, Point, Spot};
use crate::error::SceneError;
use crate::xml::{Node, Props};
use std::sync::Arc;

/// A top-level emitter's constructor.
type Constructor = fn(&mut Builder, &Props) -> Result<Emitter, SceneError>;

/// Name → constructor of the emitters outside shapes.
const PLUGINS: &[(&str, Constructor)] = &[
    ("point", |b, p| Ok(Emitter::Point(Point::from_props(b, p)?))),
    ("constant", |b, p| {
        Ok(Emitter::Constant(Constant::from_props(b, p)?))
    }),
    ("envmap", |b, p| {
        Ok(Emitter::Envmap(Arc::new(Envmap::from_props(b, p)?)))
    }),
    ("spot", |b, p| {
        Ok(Emitter::Spot(Box::new(Spot::from_props(b, p)?)))
    }),
    ("directional", |b, p| {
        Ok(Emitter::Directional(Directional::from_props(b, p)?))
    }),
];

/// Parameters of Mitsuba's emitters that are accepted and ignored (with a warning).
const IGNORED: &[&str] = &["sampling_weight"];

/// Builds the `<emitter>` `node`; `shape` is the index of the shape it is nested in.
pub(crate) fn build(
    b: &mut Builder,
    node: &Node,
    shape: Option<u32>,
) -> Result<Emitter, SceneError> {
    let p = Props::new(node);
    let e = match (node.plugin.as_str(), shape) {
        ("area", Some(shape)) => Emitter::Area(AreaLight::from_props(b, &p, shape)?),
        ("area", None) => {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "an area emitter must be nested inside a <shape>",
            ))
        }
        (other, Some(_)) => {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "emitter inside a shape",
                other,
                &["area"],
            ))
        }
        (other, None) => match PLUGINS.iter().find(|(n, _)| *n == other) {
            Some((_, construct)) => construct(b, &p)?,
            None => {
                let mut names: Vec<&str> = PLUGINS.iter().map(|(n, _)| *n).collect();
                names.push("area (inside a shape)");
                return Err(SceneError::unknown_plugin(
                    node.loc.clone(),
                    "emitter",
                    other,
                    &names,
                ));
            }
        },
    };
    // Mitsuba's endpoints take one medium (the one they sit in); its
    // `volpath` follows the medium along the path instead and never reads
    // it, so it is built (checked) and ignored, with a warning.
    let media = p.children_of("medium");
    if let Some(extra) = media.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            "an emitter takes at most one <medium> (as in Mitsuba)",
        ));
    }
    if let Some(m) = media.first() {
        super::medium::medium_index(b, m)?;
        let w = crate::error::Warning {
            loc: m.loc.clone(),
            message:
                "an emitter's <medium> is not used (Mitsuba's volpath does not use it either: \
                      the medium a light sits in is found along each path)"
                    .to_string(),
        };
        if !b.warnings.contains(&w) {
            b.warnings.push(w);
        }
    }
    p.finish(IGNORED, &mut b.warnings)?;
    Ok(e)
}

#[cfg(test)]
mod tests {
    use crate::emitter::Emitter;

    use crate::loader::load_test_scene as load;

    /// An emitter's medium (Mitsuba's endpoint medium) is checked, then
    /// ignored with a warning; two are an error.
    #[test]
    fn an_emitters_medium_is_checked_and_ignored() {
        let l = load(
            r#"<medium type="homogeneous" id="fog"/>
<emitter type="point"><ref id="fog"/></emitter>"#,
        )
        .unwrap();
        assert!(l.warnings.iter().any(|w| w.message.contains("not used")));
        let bad = load(
            r#"<emitter type="point"><medium type="homogeneous"><float name="sigma_t" value="-1"/></medium></emitter>"#,
        );
        assert!(bad.err().expect("checked").to_string().contains("sigma_t"));
        let two = load(
            r#"<emitter type="point"><medium type="homogeneous"/><medium type="homogeneous"/></emitter>"#,
        );
        assert!(two.err().expect("two").to_string().contains("at most one"));
    }

    /// A top-level area emitter lights the shape that references it (also
    /// through a `<ref>` written before it and a named `<ref>`), and only it.
    #[test]
    fn top_level_area_emitters_attach_to_their_shape() {
        let l = load(
            r#"<shape type="sphere"><ref id="a"/></shape>
<emitter type="area" id="a"><rgb name="radiance" value="2"/></emitter>
<emitter type="area" id="b"><rgb name="radiance" value="3"/></emitter>
<shape type="rectangle"/>
<shape type="disk"><ref name="light" id="b"/></shape>"#,
        )
        .unwrap();
        let s = &l.scene;
        assert_eq!(s.emitters.len(), 2);
        let shape_of = |i: u32| match &s.emitters[i as usize] {
            Emitter::Area(a) => a.shape,
            _ => panic!("an area light"),
        };
        assert_eq!(s.shape_info[0].emitter.map(shape_of), Some(0));
        assert_eq!(s.shape_info[1].emitter, None);
        assert_eq!(s.shape_info[2].emitter.map(shape_of), Some(2));
        assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    }

    #[test]
    fn an_unreferenced_area_emitter_lights_nothing_and_warns() {
        let l = load(
            "<shape type=\"sphere\"/>\n<emitter type=\"area\" id=\"lonely\"><rgb name=\"radiance\" value=\"2\"/></emitter>",
        )
        .unwrap();
        assert!(l.scene.emitters.is_empty());
        assert_eq!(l.warnings.len(), 1);
        let w = l.warnings[0].to_string();
        assert!(
            w.contains("test.xml:4:1") && w.contains("\"lonely\"") && w.contains("lights nothing"),
            "{w}"
        );
        // It is still checked: a misspelt parameter is an error.
        let e = load("<emitter type=\"area\" id=\"x\"><rgb name=\"radiance\" value=\"2\"/><float name=\"radiancee\" value=\"1\"/></emitter>")
            .err()
            .expect("an unknown parameter");
        assert!(e.to_string().contains("radiancee"), "{e}");
    }

    /// Mitsuba 3.9.1 refuses the second shape ("An endpoint can be only be
    /// attached to a single shape"); so do we, naming both shapes.
    #[test]
    fn an_area_emitter_lights_one_shape_only() {
        let e = load(
            "<emitter type=\"area\" id=\"a\"><rgb name=\"radiance\" value=\"2\"/></emitter>\n<shape type=\"sphere\"><ref id=\"a\"/></shape>\n<shape type=\"disk\"><ref id=\"a\"/></shape>",
        )
        .err()
        .expect("two shapes, one emitter");
        let m = e.to_string();
        assert!(
            m.starts_with("test.xml:5:1: ")
                && m.contains("test.xml:4:1")
                && m.contains("one shape only"),
            "{m}"
        );
    }
}
