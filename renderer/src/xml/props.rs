//! Typed property access for plugin constructors, with Mitsuba's "unqueried"
//! check: every property and nested object must be read, or [`Props::finish`]
//! reports it (a misspelt parameter is an error, not a silent default).
//!
//! Conversions accepted, as Mitsuba's `Properties`:
//! * `float` reads an `<integer>` too;
//! * `rgb` reads a `<float>`/`<integer>` as grey (a single-valued `<spectrum>`
//!   is already grey rgb); a wavelength list is rejected (RGB variants only);
//! * `point` and `vector` read either `<point>` or `<vector>` (Mitsuba
//!   stores both as the same 3-vector).
//!
//! A parameter that may be a texture or a colour (`reflectance`): ask
//! [`Props::named_child`] first, then [`Props::rgb`]; a plain getter on a name
//! bound to a nested object is a `WrongType` error. A shape's BSDF and
//! emitter: [`Props::children_of`], since Mitsuba ignores their names.
//!
//! ```
//! use renderer::xml::{load_str, LoadOptions, Props};
//! let xml = r#"<scene version="3.0.0"><shape type="sphere"><float name="radius" value="2"/></shape></scene>"#;
//! let loaded = load_str(xml, "a.xml".as_ref(), &LoadOptions::default()).unwrap();
//! let sphere = &loaded.root.children[0].node;
//! let props = Props::new(sphere);
//! assert_eq!(props.float("radius", 1.0).unwrap(), 2.0);
//! let mut warnings = Vec::new();
//! props.finish(&[], &mut warnings).unwrap();
//! ```

use super::node::{Node, Property};
use super::parser::resolve;
use super::{Location, Value};
use crate::error::{SceneError, Warning};
use crate::math::spectrum::{self, SpectrumUse};
use glam::{Mat4, Vec3};
use std::cell::Cell;
use std::path::{Path, PathBuf};

/// A node's properties and children, with tracking of which were read.
pub struct Props<'a> {
    node: &'a Node,
    used_props: Vec<Cell<bool>>,
    used_children: Vec<Cell<bool>>,
}

impl<'a> Props<'a> {
    /// Starts reading `node`; nothing is marked read.
    pub fn new(node: &'a Node) -> Self {
        Self {
            node,
            used_props: node.props.iter().map(|_| Cell::new(false)).collect(),
            used_children: node.children.iter().map(|_| Cell::new(false)).collect(),
        }
    }

    /// The node being read.
    pub fn node(&self) -> &'a Node {
        self.node
    }

    /// Whether a property or named child `name` exists (does not mark it read).
    pub fn has(&self, name: &str) -> bool {
        self.node.prop(name).is_some()
            || self
                .node
                .children
                .iter()
                .any(|c| c.name.as_deref() == Some(name))
    }

    /// The property `name`, marked read. A named child of that name (an
    /// object where a plain value is needed) is a `WrongType` error.
    fn get(&self, name: &str, expected: &str) -> Result<Option<&'a Property>, SceneError> {
        if let Some(i) = self.node.props.iter().position(|p| p.name == name) {
            self.used_props[i].set(true);
            return Ok(Some(&self.node.props[i]));
        }
        if let Some((i, c)) = self
            .node
            .children
            .iter()
            .enumerate()
            .find(|(_, c)| c.name.as_deref() == Some(name))
        {
            self.used_children[i].set(true);
            return Err(SceneError::wrong_type(
                c.loc.clone(),
                name,
                expected,
                format!(
                    "a nested <{} type=\"{}\"> object",
                    c.node.tag, c.node.plugin
                ),
            ));
        }
        Ok(None)
    }

    fn wrong(&self, p: &Property, expected: &str) -> SceneError {
        SceneError::wrong_type(p.loc.clone(), &p.name, expected, p.value.type_name())
    }

    /// A float (an integer is accepted); `default` if absent.
    pub fn float(&self, name: &str, default: f32) -> Result<f32, SceneError> {
        Ok(self.float_opt(name)?.unwrap_or(default))
    }

    /// A float (an integer is accepted), if present.
    pub fn float_opt(&self, name: &str) -> Result<Option<f32>, SceneError> {
        let Some(p) = self.get(name, "a float")? else {
            return Ok(None);
        };
        let v = match p.value {
            Value::Float(v) => v as f32,
            Value::Int(i) => i as f32,
            _ => return Err(self.wrong(p, "a float")),
        };
        if !v.is_finite() {
            return Err(SceneError::NonFinite {
                loc: p.loc.clone(),
                name: p.name.clone(),
            });
        }
        Ok(Some(v))
    }

    /// An integer; `default` if absent.
    pub fn int(&self, name: &str, default: i64) -> Result<i64, SceneError> {
        Ok(self.int_opt(name)?.unwrap_or(default))
    }

    /// An integer, if present (a float is a `WrongType` error).
    pub fn int_opt(&self, name: &str) -> Result<Option<i64>, SceneError> {
        let Some(p) = self.get(name, "an integer")? else {
            return Ok(None);
        };
        match p.value {
            Value::Int(i) => Ok(Some(i)),
            _ => Err(self.wrong(p, "an integer")),
        }
    }

    /// A boolean; `default` if absent.
    pub fn bool(&self, name: &str, default: bool) -> Result<bool, SceneError> {
        let Some(p) = self.get(name, "a boolean")? else {
            return Ok(default);
        };
        match p.value {
            Value::Bool(b) => Ok(b),
            _ => Err(self.wrong(p, "a boolean")),
        }
    }

    /// A string; `default` if absent.
    pub fn string(&self, name: &str, default: &str) -> Result<String, SceneError> {
        Ok(self
            .string_opt(name)?
            .unwrap_or_else(|| default.to_string()))
    }

    /// A string, if present.
    pub fn string_opt(&self, name: &str) -> Result<Option<String>, SceneError> {
        let Some(p) = self.get(name, "a string")? else {
            return Ok(None);
        };
        match &p.value {
            Value::String(s) => Ok(Some(s.clone())),
            _ => Err(self.wrong(p, "a string")),
        }
    }

    /// An rgb colour (a float or integer is grey); `default` if absent.
    pub fn rgb(&self, name: &str, default: Vec3) -> Result<Vec3, SceneError> {
        Ok(self.rgb_opt(name)?.unwrap_or(default))
    }

    /// An rgb colour (a float or integer is grey; a `<spectrum>` is
    /// converted as a reflectance, see [`crate::math::spectrum`]), if present.
    pub fn rgb_opt(&self, name: &str) -> Result<Option<Vec3>, SceneError> {
        self.color_opt(name, SpectrumUse::Reflectance)
    }

    /// An emitted colour (radiance, intensity, irradiance): as
    /// [`Props::rgb`], but a `<spectrum>` is converted as an emitter's
    /// (no D65, unbounded; a single value is not grey, see [`crate::math::spectrum`]).
    pub fn emission_rgb(&self, name: &str, default: Vec3) -> Result<Vec3, SceneError> {
        Ok(self
            .color_opt(name, SpectrumUse::Emission)?
            .unwrap_or(default))
    }

    /// An unbounded unitless colour (a conductor's `eta`, `k`): as
    /// [`Props::rgb`], but a `<spectrum>` is not clamped above 1.
    pub fn unbounded_rgb(&self, name: &str, default: Vec3) -> Result<Vec3, SceneError> {
        Ok(self
            .color_opt(name, SpectrumUse::Unbounded)?
            .unwrap_or(default))
    }

    fn color_opt(&self, name: &str, usage: SpectrumUse) -> Result<Option<Vec3>, SceneError> {
        let Some(p) = self.get(name, "an rgb colour")? else {
            return Ok(None);
        };
        let v = match &p.value {
            Value::Rgb(v) => *v,
            Value::Float(f) => Vec3::splat(*f as f32),
            Value::Int(i) => Vec3::splat(*i as f32),
            Value::UniformSpectrum(v) => Vec3::from(spectrum::uniform_to_rgb(*v, usage)),
            Value::Spectrum(pairs) => Vec3::from(spectrum::list_to_rgb(pairs, usage).0),
            _ => return Err(self.wrong(p, "an rgb colour")),
        };
        if !v.is_finite() {
            return Err(SceneError::NonFinite {
                loc: p.loc.clone(),
                name: p.name.clone(),
            });
        }
        Ok(Some(v))
    }

    fn vec3_opt(&self, name: &str, expected: &str) -> Result<Option<Vec3>, SceneError> {
        let Some(p) = self.get(name, expected)? else {
            return Ok(None);
        };
        match p.value {
            Value::Point(v) | Value::Vector(v) => Ok(Some(v)),
            _ => Err(self.wrong(p, expected)),
        }
    }

    /// A point (a `<vector>` is accepted); `default` if absent.
    pub fn point(&self, name: &str, default: Vec3) -> Result<Vec3, SceneError> {
        Ok(self.vec3_opt(name, "a point")?.unwrap_or(default))
    }

    /// A point (a `<vector>` is accepted), if present.
    pub fn point_opt(&self, name: &str) -> Result<Option<Vec3>, SceneError> {
        self.vec3_opt(name, "a point")
    }

    /// A vector (a `<point>` is accepted); `default` if absent.
    pub fn vector(&self, name: &str, default: Vec3) -> Result<Vec3, SceneError> {
        Ok(self.vec3_opt(name, "a vector")?.unwrap_or(default))
    }

    /// A transform; the identity if absent.
    pub fn transform(&self, name: &str) -> Result<Mat4, SceneError> {
        Ok(self.transform_opt(name)?.unwrap_or(Mat4::IDENTITY))
    }

    /// A transform, if present.
    pub fn transform_opt(&self, name: &str) -> Result<Option<Mat4>, SceneError> {
        let Some(p) = self.get(name, "a transform")? else {
            return Ok(None);
        };
        match p.value {
            Value::Transform(m) => Ok(Some(m)),
            _ => Err(self.wrong(p, "a transform")),
        }
    }

    /// A string naming a file. A relative name is looked for in the folder of
    /// the XML file that declared it, then the `<path>` folders, then the
    /// top-level scene's folder; the first that exists is returned, or, if
    /// none does, the name joined to the declaring file's folder (so the
    /// builder's "cannot read" error names where it looked first).
    pub fn path(&self, name: &str) -> Result<Option<PathBuf>, SceneError> {
        let Some(s) = self.string_opt(name)? else {
            return Ok(None);
        };
        let loc = self.loc_of(name);
        let first = loc.file.parent().unwrap_or(Path::new(""));
        let rel = Path::new(&s);
        Ok(Some(
            resolve(rel, first, &self.node.search_paths).unwrap_or_else(|| first.join(rel)),
        ))
    }

    /// The nested object bound to `name` (`<texture name="reflectance">`, or
    /// `<ref name="reflectance" id>`), marked read.
    pub fn named_child(&self, name: &str) -> Option<&'a Node> {
        let i = self
            .node
            .children
            .iter()
            .position(|c| c.name.as_deref() == Some(name))?;
        self.used_children[i].set(true);
        Some(&self.node.children[i].node)
    }

    /// The nested objects of element `tag` that have no `name`, in document
    /// order, marked read.
    pub fn unnamed_children(&self, tag: &str) -> Vec<&'a Node> {
        self.children_where(|c| c.name.is_none() && c.node.tag == tag)
    }

    /// All nested objects of element `tag`, named or not, in document order,
    /// marked read. Mitsuba ignores the names of a shape's `bsdf`/`emitter`
    /// children (`<ref name="bsdf" id="x"/>` is common), and of `twosided`'s
    /// BSDFs: use this there.
    pub fn children_of(&self, tag: &str) -> Vec<&'a Node> {
        self.children_where(|c| c.node.tag == tag)
    }

    /// Every nested object, in document order, all marked read (for the
    /// scene root, which takes every kind of child).
    pub fn all_children(&self) -> &'a [super::Child] {
        for used in &self.used_children {
            used.set(true);
        }
        &self.node.children
    }

    fn children_where(&self, pred: impl Fn(&super::Child) -> bool) -> Vec<&'a Node> {
        let mut out = Vec::new();
        for (i, c) in self.node.children.iter().enumerate() {
            if pred(c) {
                self.used_children[i].set(true);
                out.push(&*c.node);
            }
        }
        out
    }

    /// Where property or named child `name` was written (the node if absent).
    pub fn loc_of(&self, name: &str) -> Location {
        if let Some(p) = self.node.prop(name) {
            return p.loc.clone();
        }
        match self
            .node
            .children
            .iter()
            .find(|c| c.name.as_deref() == Some(name))
        {
            Some(c) => c.loc.clone(),
            None => self.node.loc.clone(),
        }
    }

    /// Ends construction. A property or nested object never read is an
    /// `UnknownParameter` error, except names in `ignored` (known to Mitsuba
    /// but harmless here), which give one warning each (not repeated if the
    /// same warning is already in `warnings`, e.g. for a shared node).
    pub fn finish(self, ignored: &[&str], warnings: &mut Vec<Warning>) -> Result<(), SceneError> {
        let plugin = self.node.describe();
        let mut unread: Vec<(Location, String)> = Vec::new();
        for (p, used) in self.node.props.iter().zip(&self.used_props) {
            if !used.get() {
                unread.push((p.loc.clone(), p.name.clone()));
            }
        }
        for (c, used) in self.node.children.iter().zip(&self.used_children) {
            if !used.get() {
                let name = match &c.name {
                    Some(n) => n.clone(),
                    None => format!("<{} type=\"{}\">", c.node.tag, c.node.plugin),
                };
                unread.push((c.loc.clone(), name));
            }
        }
        unread.sort_by_key(|(loc, _)| (loc.line, loc.col));
        for (loc, name) in unread {
            if ignored.contains(&name.as_str()) {
                let w = Warning {
                    loc,
                    message: format!(
                        "parameter \"{name}\" of {plugin} is not supported and is ignored"
                    ),
                };
                if !warnings.contains(&w) {
                    warnings.push(w);
                }
            } else {
                return Err(SceneError::UnknownParameter { loc, plugin, name });
            }
        }
        Ok(())
    }
}
