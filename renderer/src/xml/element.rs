//! One XML element after `$name` substitution: attribute checks, the root's
//! `version`, and the values of property elements.

use super::value::{
    parse_bool, parse_float, parse_floats, parse_int, parse_spectrum, vec3_checked, Value,
};
use super::Location;
use crate::error::SceneError;
use glam::Vec3;

/// An element with its attributes after `$name` substitution.
pub(crate) struct Elem {
    /// The element name.
    pub tag: String,
    /// (name, substituted value), in document order.
    pub attrs: Vec<(String, String)>,
    /// Where the element starts.
    pub loc: Location,
}

impl Elem {
    /// The attribute `name`, if present.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// The attribute `name`, or `MissingAttribute`.
    pub fn require(&self, name: &str) -> Result<&str, SceneError> {
        self.attr(name).ok_or_else(|| SceneError::MissingAttribute {
            loc: self.loc.clone(),
            tag: self.tag.clone(),
            attr: name.to_string(),
        })
    }

    /// Every attribute is in `allowed`, every one of `required` is present.
    pub fn check_attrs(&self, allowed: &[&str], required: &[&str]) -> Result<(), SceneError> {
        for (name, _) in &self.attrs {
            if !allowed.contains(&name.as_str()) {
                return Err(SceneError::UnexpectedAttribute {
                    loc: self.loc.clone(),
                    tag: self.tag.clone(),
                    attr: name.clone(),
                    expected: if allowed.is_empty() {
                        "no attributes".into()
                    } else {
                        allowed.join(", ")
                    },
                });
            }
        }
        for name in required {
            self.require(name)?;
        }
        Ok(())
    }
}

/// The root's `version`: required, three numbers, major 0 to 3 (below 2.0.0
/// the file is upgraded, see [`super::upgrade`]).
pub(crate) fn check_version(elem: &Elem) -> Result<[u32; 3], SceneError> {
    let expected = "\"0.x.y\" to \"3.x.y\" (three numbers, e.g. version=\"3.0.0\"; 0.x and \
                    1.x files are upgraded as Mitsuba 3 does)";
    let bad = |v: &str| SceneError::UnsupportedVersion {
        loc: elem.loc.clone(),
        version: v.to_string(),
        expected: expected.into(),
    };
    let Some(v) = elem.attr("version") else {
        return Err(SceneError::MissingAttribute {
            loc: elem.loc.clone(),
            tag: elem.tag.clone(),
            attr: "version".into(),
        });
    };
    let parts: Vec<&str> = v.split(['.', ' ']).filter(|p| !p.is_empty()).collect();
    if parts.len() != 3 || !parts.iter().all(|p| p.bytes().all(|b| b.is_ascii_digit())) {
        return Err(bad(v));
    }
    let mut n = [0u32; 3];
    for (k, part) in parts.iter().enumerate() {
        n[k] = part.parse().map_err(|_| bad(v))?;
    }
    if n[0] > 3 {
        return Err(bad(v));
    }
    Ok(n)
}

/// The (name, value) of a non-transform property element.
pub(crate) fn property_value(elem: &Elem) -> Result<(String, Value), SceneError> {
    let loc = &elem.loc;
    let tag = elem.tag.as_str();
    if matches!(tag, "point" | "vector") {
        elem.check_attrs(&["name", "value", "x", "y", "z"], &["name"])?;
    } else if tag == "spectrum" {
        elem.check_attrs(&["name", "value", "filename"], &["name"])?;
    } else {
        elem.check_attrs(&["name", "value"], &["name", "value"])?;
    }
    let name = elem.require("name")?.to_string();
    let text = elem.attr("value").unwrap_or_default();
    let value =
        match tag {
            "float" => Value::Float(parse_float(text, &name, loc)?),
            "integer" => Value::Int(parse_int(text, &name, loc)?),
            "boolean" => Value::Bool(parse_bool(text, &name, loc)?),
            "string" => Value::String(text.to_string()),
            "rgb" => {
                let v = parse_floats(text, &[1, 3], &name, loc, "1 or 3 numbers")?;
                let c = if v.len() == 1 {
                    [v[0]; 3]
                } else {
                    [v[0], v[1], v[2]]
                };
                Value::Rgb(vec3_checked(c, &name, loc)?)
            }
            "spectrum" => match (elem.attr("value"), elem.attr("filename")) {
                (Some(v), None) => parse_spectrum(v, &name, loc)?,
                (None, Some(f)) => return Err(SceneError::bad_value(
                    loc.clone(),
                    name,
                    f,
                    "a value: spectrum files are not supported (only RGB variants are); use <rgb>",
                )),
                _ => {
                    return Err(SceneError::invalid(
                        loc.clone(),
                        "<spectrum> needs either \"value\" or \"filename\" (not both)",
                    ))
                }
            },
            "point" | "vector" => {
                let v = point_xyz(elem, &name)?;
                if tag == "point" {
                    Value::Point(v)
                } else {
                    Value::Vector(v)
                }
            }
            _ => unreachable!("property_value is called for property tags only"),
        };
    Ok((name, value))
}

/// `x y z` (all three required) or `value` with 1 (replicated) or 3 numbers.
fn point_xyz(elem: &Elem, name: &str) -> Result<Vec3, SceneError> {
    let loc = &elem.loc;
    if let Some(text) = elem.attr("value") {
        if ["x", "y", "z"].iter().any(|a| elem.attr(a).is_some()) {
            return Err(SceneError::invalid(
                loc.clone(),
                format!("<{}> cannot mix \"value\" with \"x\"/\"y\"/\"z\"", elem.tag),
            ));
        }
        let v = parse_floats(text, &[1, 3], name, loc, "1 or 3 numbers")?;
        let c = if v.len() == 1 {
            [v[0]; 3]
        } else {
            [v[0], v[1], v[2]]
        };
        return vec3_checked(c, name, loc);
    }
    let mut c = [0.0; 3];
    for (i, a) in ["x", "y", "z"].iter().enumerate() {
        c[i] = parse_float(elem.require(a)?, name, loc)?;
    }
    vec3_checked(c, name, loc)
}
