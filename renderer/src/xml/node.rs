//! The loaded scene tree: objects with their properties and nested objects.

use super::{Location, Value};
use std::path::PathBuf;
use std::sync::Arc;

/// One `<float name="x" value="..."/>`-like property of an object.
#[derive(Debug)]
pub struct Property {
    /// The `name` attribute.
    pub name: String,
    /// The parsed value.
    pub value: Value,
    /// Where the property element starts.
    pub loc: Location,
}

/// An object: `<scene>`, or `<TAG type="PLUGIN">`.
#[derive(Debug)]
pub struct Node {
    /// `scene`, `shape`, `bsdf`, `emitter`, `sensor`, `film`, `sampler`,
    /// `rfilter`, `integrator`, `texture`, `medium`, `phase` or `volume`
    /// (a `<spectrum type="...">` object becomes a `texture`, as in Mitsuba).
    pub tag: String,
    /// The `type` attribute (`""` for the scene).
    pub plugin: String,
    /// The `id` attribute.
    pub id: Option<String>,
    /// Where the element starts.
    pub loc: Location,
    /// The properties, in document order; names are unique in one object.
    pub props: Vec<Property>,
    /// The nested objects, in document order; a `<ref>` is resolved to the
    /// shared `Arc` of the referenced node.
    pub children: Vec<Child>,
    /// Folders where relative file names are looked for after the declaring
    /// file's folder: the `<path value>` folders (last declared first), then
    /// the folder of the top-level scene file. Shared by all nodes of a load.
    pub search_paths: Arc<Vec<PathBuf>>,
}

/// A nested object, written inline or as `<ref>`.
#[derive(Debug, Clone)]
pub struct Child {
    /// The `name` attribute (the parameter it binds to), if any.
    pub name: Option<String>,
    /// The object.
    pub node: Arc<Node>,
    /// Where the child element (or the `<ref>`) is written; differs from
    /// `node.loc` for references.
    pub loc: Location,
}

impl Node {
    /// The property called `name`, if any.
    pub fn prop(&self, name: &str) -> Option<&Property> {
        self.props.iter().find(|p| p.name == name)
    }

    /// `tag "plugin"` (or just `scene`), for messages.
    pub fn describe(&self) -> String {
        if self.plugin.is_empty() {
            self.tag.clone()
        } else {
            format!("{} \"{}\"", self.tag, self.plugin)
        }
    }
}
