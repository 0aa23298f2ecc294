//! The upgrade of Mitsuba 0.x files (scene `version` below 2.0.0), as
//! Mitsuba 3.9.1 does it (`upgrade_from_v1` in `src/core/parser.cpp`).
//!
//! Mitsuba 0.4 to 0.6 wrote parameter names in camelCase; Mitsuba 3 reads
//! such a file by rewriting each object's parameters before the plugins see
//! them. The same rules, applied to every object written in a file whose root
//! `version` is below 2.0.0 (an included file carries its own version: an
//! object follows the version of the file it is written in, whatever the
//! including file says):
//!
//! 1. **camelCase → snake_case**, for every property and every named child
//!    (`<texture name="diffuseReflectance">` too): an upper-case letter that
//!    follows a lower-case one starts a new word; it and the upper-case
//!    letters right after it become lower case behind a `_`. So `maxDepth` →
//!    `max_depth`, `toWorld` → `to_world`, `intIOR` → `int_ior`,
//!    `sampleCount` → `sample_count`; a leading capital stays (`A`, `Bx`).
//!    A rename whose new name is already taken is skipped, as in Mitsuba (the
//!    old name then stays, and the plugin reports it as unused).
//! 2. **`diffuse`**: `diffuse_reflectance` (the 0.x name) → `reflectance`.
//! 3. **`uoffset` `voffset` `uscale` `vscale`** (numbers, on any object) are
//!    removed and become `<transform name="to_uv">` = scale(uscale, vscale, 1)
//!    · translate(uoffset, voffset, 0), so `uv' = s ⊙ (uv + o)`; missing ones
//!    default to offset 0 and scale 1.
//!
//! Nothing else changes: a plugin 0.x had and Mitsuba 3 lacks (`ldrfilm`,
//! `<srgb>`, `<blackbody>` as a tag) stays an error, as in Mitsuba 3.
//!
//! ```xml
//! <scene version="0.5.0">
//!     <integrator type="path"><integer name="maxDepth" value="3"/></integrator>
//!     <bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.5"/></bsdf>
//! </scene>
//! ```
//! reads as `max_depth` 3 and a diffuse `reflectance` 0.5.

use super::node::{Child, Property};
use super::value::Value;
use crate::error::SceneError;
use glam::{Mat4, Vec3};

/// Whether a root `version` (three numbers) needs the upgrade: below 2.0.0.
pub(crate) fn needs_upgrade(version: [u32; 3]) -> bool {
    version < [2, 0, 0]
}

/// Mitsuba's `camel_to_underscore_case`: an upper-case ASCII letter after a
/// lower-case one becomes `_` + its lower case, with the upper-case letters
/// that follow it lowered too.
pub fn camel_to_snake(name: &str) -> String {
    let b = name.as_bytes();
    let mut out = String::with_capacity(name.len() + 4);
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if i > 0 && b[i - 1].is_ascii_lowercase() && c.is_ascii_uppercase() {
            out.push('_');
            out.push(c.to_ascii_lowercase() as char);
            while i + 1 < b.len() && b[i + 1].is_ascii_uppercase() {
                i += 1;
                out.push(b[i].to_ascii_lowercase() as char);
            }
            i += 1;
        } else {
            // Copy the whole (possibly multi-byte) character.
            let ch = name[i..].chars().next().unwrap_or_default();
            out.push(ch);
            i += ch.len_utf8().max(1);
        }
    }
    out
}

/// Applies the three rules of the module docs to one object (`plugin` is its
/// `type`): its properties and the names of its children.
pub(crate) fn upgrade_object(
    plugin: &str,
    props: &mut Vec<Property>,
    children: &mut [Child],
) -> Result<(), SceneError> {
    // 1. camelCase names, in document order per list, skipping taken names.
    let mut taken: std::collections::HashSet<String> = props
        .iter()
        .map(|p| p.name.clone())
        .chain(children.iter().filter_map(|c| c.name.clone()))
        .collect();
    let mut rename = |name: &mut String| {
        let new = camel_to_snake(name);
        if new != *name && !taken.contains(&new) {
            taken.remove(name.as_str());
            taken.insert(new.clone());
            *name = new;
        }
    };
    for p in props.iter_mut() {
        rename(&mut p.name);
    }
    for c in children.iter_mut() {
        if let Some(n) = c.name.as_mut() {
            rename(n);
        }
    }
    // 2. diffuse_reflectance of `diffuse`.
    if plugin == "diffuse" && !taken.contains("reflectance") {
        if let Some(p) = props.iter_mut().find(|p| p.name == "diffuse_reflectance") {
            p.name = "reflectance".into();
        } else if let Some(c) = children
            .iter_mut()
            .find(|c| c.name.as_deref() == Some("diffuse_reflectance"))
        {
            c.name = Some("reflectance".into());
        }
    }
    // 3. uoffset/voffset/uscale/vscale → to_uv.
    const UV: [&str; 4] = ["uoffset", "voffset", "uscale", "vscale"];
    if !props.iter().any(|p| UV.contains(&p.name.as_str())) {
        return Ok(());
    }
    let mut v = [0.0f32, 0.0, 1.0, 1.0];
    let mut loc = None;
    for (k, name) in UV.iter().enumerate() {
        let Some(i) = props.iter().position(|p| p.name == *name) else {
            continue;
        };
        let p = props.remove(i);
        v[k] = match p.value {
            Value::Float(x) => x as f32,
            Value::Int(x) => x as f32,
            ref other => {
                return Err(SceneError::invalid(
                    p.loc.clone(),
                    format!(
                        "\"{name}\" (a Mitsuba 0.x parameter, upgraded to to_uv) must be a \
                         float, not {}",
                        other.type_name()
                    ),
                ))
            }
        };
        loc.get_or_insert(p.loc);
    }
    let loc = loc.expect("one of the four was found");
    if let Some(p) = props.iter().find(|p| p.name == "to_uv") {
        return Err(SceneError::invalid(
            loc,
            format!(
                "uoffset/voffset/uscale/vscale become to_uv in a Mitsuba 0.x file, but to_uv is \
                 also given at {}",
                p.loc
            ),
        ));
    }
    let m = Mat4::from_scale(Vec3::new(v[2], v[3], 1.0))
        * Mat4::from_translation(Vec3::new(v[0], v[1], 0.0));
    props.push(Property {
        name: "to_uv".into(),
        value: Value::Transform(m),
        loc,
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Expected names written by hand from the rule (not from the code).
    #[test]
    fn camel_case_rule() {
        for (a, b) in [
            ("maxDepth", "max_depth"),
            ("toWorld", "to_world"),
            ("intIOR", "int_ior"),
            ("extIOR", "ext_ior"),
            ("diffuseReflectance", "diffuse_reflectance"),
            ("sampleCount", "sample_count"),
            ("fovAxis", "fov_axis"),
            ("hideEmitters", "hide_emitters"),
            ("specularReflectance", "specular_reflectance"),
            ("max_depth", "max_depth"),
            ("A", "A"),
            ("Bx", "Bx"),
            ("fooBARbaz", "foo_barbaz"),
            ("aB1C", "a_b1C"),
            ("éA", "éA"),
        ] {
            assert_eq!(camel_to_snake(a), b, "{a}");
        }
    }

    #[test]
    fn versions_below_two_are_upgraded() {
        assert!(needs_upgrade([0, 6, 0]));
        assert!(needs_upgrade([1, 9, 9]));
        assert!(!needs_upgrade([2, 0, 0]));
        assert!(!needs_upgrade([3, 0, 0]));
    }
}
