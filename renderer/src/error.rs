//! Scene errors and warnings.
//!
//! Every message that has a place in a file starts with it, `path:line:col: `,
//! then says what was found and what was expected. The XML loader
//! ([`crate::xml`]) produces most variants; the scene builder uses the
//! constructors ([`SceneError::unknown_plugin`], [`SceneError::missing_file`],
//! [`SceneError::invalid`], ...) for what only it can check.

use crate::xml::Location;
use std::fmt;
use std::path::{Path, PathBuf};

/// A harmless problem (an unsupported parameter that is ignored, an unused
/// `-D` define). The library collects them; the binary prints them.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// Where the problem was written.
    pub loc: Location,
    /// What happened, in a sentence.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: warning: {}", self.loc, self.message)
    }
}

/// Writes `loc: ` when there is a location, nothing otherwise.
struct LocPrefix<'a>(&'a Option<Location>);

impl fmt::Display for LocPrefix<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(loc) => write!(f, "{loc}: "),
            None => Ok(()),
        }
    }
}

/// Writes a list as `a, b, c` (or `(none)`).
struct List<'a, T>(&'a [T]);

impl<T: fmt::Display> fmt::Display for List<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return write!(f, "(none)");
        }
        for (i, item) in self.0.iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{item}")?;
        }
        Ok(())
    }
}

/// Writes the causes of an error as `: cause: cause of the cause`.
struct Causes<'a>(&'a dyn std::error::Error);

impl fmt::Display for Causes<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut s = self.0.source();
        while let Some(c) = s {
            write!(f, ": {c}")?;
            s = c.source();
        }
        Ok(())
    }
}

/// Writes an include chain as `a.xml -> b.xml -> a.xml`.
struct Chain<'a>(&'a [PathBuf]);

impl fmt::Display for Chain<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                write!(f, " -> ")?;
            }
            write!(f, "{}", p.display())?;
        }
        Ok(())
    }
}

/// Everything that can go wrong while reading a scene.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file is not well-formed XML.
    #[error("{loc}: malformed XML: {message}")]
    Xml {
        /// Where the XML parser stopped.
        loc: Location,
        /// The XML parser's description.
        message: String,
    },

    /// A file (scene, include, mesh, texture) could not be read.
    #[error("{}cannot read file \"{}\": {reason}", LocPrefix(.loc), .path.display())]
    Io {
        /// Where the file was named, if it was named in a scene.
        loc: Option<Location>,
        /// The file as resolved.
        path: PathBuf,
        /// The operating system's reason (not a `#[source]`: it is part of
        /// the message, and a source would print it twice in error chains).
        reason: std::io::Error,
    },

    /// An element that is not part of the format, or not allowed where it is.
    #[error("{loc}: unexpected element <{tag}>; expected {expected}")]
    UnknownTag {
        /// Where the element starts.
        loc: Location,
        /// The element's name.
        tag: String,
        /// What is allowed at that place.
        expected: String,
    },

    /// An attribute that the element does not take.
    #[error("{loc}: unexpected attribute \"{attr}\" in <{tag}>; expected {expected}")]
    UnexpectedAttribute {
        /// Where the element starts.
        loc: Location,
        /// The element's name.
        tag: String,
        /// The attribute's name.
        attr: String,
        /// The attributes the element takes.
        expected: String,
    },

    /// A required attribute (`name`, `value`, `type`, `id`...) is absent.
    #[error("{loc}: <{tag}> is missing its required attribute \"{attr}\"")]
    MissingAttribute {
        /// Where the element starts.
        loc: Location,
        /// The element's name.
        tag: String,
        /// The missing attribute.
        attr: String,
    },

    /// A plugin type this renderer does not implement (raised by the builder).
    #[error("{loc}: unknown {tag} plugin \"{plugin}\"; expected one of: {}", List(.expected))]
    UnknownPlugin {
        /// Where the object starts.
        loc: Location,
        /// The object tag (`bsdf`, `shape`...).
        tag: String,
        /// The `type` attribute.
        plugin: String,
        /// The plugins of that tag that are implemented.
        expected: Vec<&'static str>,
    },

    /// A value that cannot be parsed as what its tag or property needs.
    #[error("{loc}: bad value \"{value}\" for \"{name}\"; expected {expected}")]
    BadValue {
        /// Where the value was written.
        loc: Location,
        /// The property or attribute name.
        name: String,
        /// The text that was found.
        value: String,
        /// What would have been accepted.
        expected: String,
    },

    /// A property of the wrong type (`<string name="fov">` read as a float).
    #[error("{loc}: property \"{name}\" is {found}, but {expected} was expected")]
    WrongType {
        /// Where the property was written.
        loc: Location,
        /// The property name.
        name: String,
        /// The type the plugin needs.
        expected: String,
        /// The type that was given.
        found: String,
    },

    /// A property the plugin requires is absent.
    #[error("{loc}: {plugin} requires the property \"{name}\" ({expected})")]
    MissingProperty {
        /// Where the object starts.
        loc: Location,
        /// The plugin, e.g. `sensor "thinlens"`.
        plugin: String,
        /// The missing property.
        name: String,
        /// Its type and meaning.
        expected: String,
    },

    /// A property or nested object that no plugin code read: a misspelling or
    /// something this plugin does not take.
    #[error("{loc}: unknown parameter \"{name}\" for {plugin}")]
    UnknownParameter {
        /// Where the property or child was written.
        loc: Location,
        /// The plugin, e.g. `bsdf "diffuse"`.
        plugin: String,
        /// The property name (or a description of an unnamed child).
        name: String,
    },

    /// The same property name twice in one object.
    #[error("{loc}: property \"{name}\" was specified multiple times (first at {first})")]
    DuplicateProperty {
        /// The second occurrence.
        loc: Location,
        /// The property name.
        name: String,
        /// The first occurrence.
        first: Location,
    },

    /// `$name` with no `<default>` and no define.
    #[error("{loc}: undefined variable ${name}; declare it with <default name=\"{name}\" value=\"...\"/> before its use, or define it (-D {name}=...)")]
    UndefinedVariable {
        /// The element whose attribute used it.
        loc: Location,
        /// The variable name, without `$`.
        name: String,
    },

    /// A file includes itself, directly or not.
    #[error("{loc}: cyclic include: {}", Chain(.chain))]
    CyclicInclude {
        /// The `<include>` that closes the cycle.
        loc: Location,
        /// The files, from the first in the cycle back to it.
        chain: Vec<PathBuf>,
    },

    /// Objects that reference each other through `<ref>`.
    #[error("{loc}: circular reference: {}", .chain.join(" -> "))]
    CyclicReference {
        /// The object whose reference closes the cycle.
        loc: Location,
        /// The ids (or tags) along the cycle.
        chain: Vec<String>,
    },

    /// Two objects with the same `id`.
    #[error("{loc}: duplicate id \"{id}\" (first defined at {first})")]
    DuplicateId {
        /// The second definition.
        loc: Location,
        /// The id.
        id: String,
        /// The first definition.
        first: Location,
    },

    /// `<ref id>` to an id no object has.
    #[error("{loc}: reference to unknown id \"{id}\"; expected the id of an object defined in the scene")]
    UnknownRef {
        /// The `<ref>`.
        loc: Location,
        /// The id that was not found.
        id: String,
    },

    /// A NaN or infinity in a number or a transform.
    #[error("{loc}: \"{name}\" is not finite (NaN or infinity); expected a finite number")]
    NonFinite {
        /// Where the number was written.
        loc: Location,
        /// The property or attribute.
        name: String,
    },

    /// The `version` attribute of the root is absent, malformed or not 2.x/3.x.
    #[error("{loc}: unsupported scene version \"{version}\"; expected {expected}")]
    UnsupportedVersion {
        /// The root element.
        loc: Location,
        /// The attribute's text (empty if absent).
        version: String,
        /// What is accepted.
        expected: String,
    },

    /// A mesh file that could not be parsed.
    #[error("{loc}: cannot load mesh \"{}\": {message}", .path.display())]
    Mesh {
        /// Where the mesh was named.
        loc: Location,
        /// The mesh file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },

    /// The woven model rejected a `fabric` material's parameters; `error`
    /// is the model's own error (its text is part of the message, not a
    /// `#[source]`, so an error chain does not print it twice).
    #[error("{loc}: fabric: {error}")]
    Woven {
        /// Where the offending parameter (or the material) was written.
        loc: Location,
        /// The model's error.
        error: fabric::woven::WovenError,
    },

    /// A `fabric` material's draft could not be read (a WIF file, a weave spec).
    #[error("{loc}: {error}{}", Causes(.error))]
    Draft {
        /// Where `draft` was written.
        loc: Location,
        /// The fabric crate's error.
        error: fabric::FabricError,
    },

    /// Anything else the builder rejects ("empty mesh", "sensor to_world must not scale").
    #[error("{loc}: {message}")]
    Invalid {
        /// Where the offending object or property was written.
        loc: Location,
        /// What is wrong and what is expected.
        message: String,
    },
}

impl SceneError {
    /// A file named at `loc` that does not exist.
    pub fn missing_file(loc: Location, path: impl Into<PathBuf>) -> Self {
        Self::Io {
            loc: Some(loc),
            path: path.into(),
            reason: std::io::Error::new(std::io::ErrorKind::NotFound, "file not found"),
        }
    }

    /// A file named at `loc` that exists but could not be read.
    pub fn io(loc: Option<Location>, path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            loc,
            path: path.to_path_buf(),
            reason: source,
        }
    }

    /// An unknown plugin `type` for object tag `tag`.
    pub fn unknown_plugin(
        loc: Location,
        tag: impl Into<String>,
        plugin: impl Into<String>,
        expected: &[&'static str],
    ) -> Self {
        Self::UnknownPlugin {
            loc,
            tag: tag.into(),
            plugin: plugin.into(),
            expected: expected.to_vec(),
        }
    }

    /// A value that does not parse as `expected`.
    pub fn bad_value(
        loc: Location,
        name: impl Into<String>,
        value: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        Self::BadValue {
            loc,
            name: name.into(),
            value: value.into(),
            expected: expected.into(),
        }
    }

    /// A property of the wrong type.
    pub fn wrong_type(
        loc: Location,
        name: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        Self::WrongType {
            loc,
            name: name.into(),
            expected: expected.into(),
            found: found.into(),
        }
    }

    /// A required property that is absent.
    pub fn missing_property(
        loc: Location,
        plugin: impl Into<String>,
        name: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        Self::MissingProperty {
            loc,
            plugin: plugin.into(),
            name: name.into(),
            expected: expected.into(),
        }
    }

    /// A mesh file that could not be parsed.
    pub fn mesh(loc: Location, path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Self::Mesh {
            loc,
            path: path.into(),
            message: message.into(),
        }
    }

    /// A general rejection by the builder.
    pub fn invalid(loc: Location, message: impl Into<String>) -> Self {
        Self::Invalid {
            loc,
            message: message.into(),
        }
    }

    /// The location the error refers to, if it has one.
    pub fn location(&self) -> Option<&Location> {
        match self {
            Self::Io { loc, .. } => loc.as_ref(),
            Self::Xml { loc, .. }
            | Self::UnknownTag { loc, .. }
            | Self::UnexpectedAttribute { loc, .. }
            | Self::MissingAttribute { loc, .. }
            | Self::UnknownPlugin { loc, .. }
            | Self::BadValue { loc, .. }
            | Self::WrongType { loc, .. }
            | Self::MissingProperty { loc, .. }
            | Self::UnknownParameter { loc, .. }
            | Self::DuplicateProperty { loc, .. }
            | Self::UndefinedVariable { loc, .. }
            | Self::CyclicInclude { loc, .. }
            | Self::CyclicReference { loc, .. }
            | Self::DuplicateId { loc, .. }
            | Self::UnknownRef { loc, .. }
            | Self::NonFinite { loc, .. }
            | Self::UnsupportedVersion { loc, .. }
            | Self::Mesh { loc, .. }
            | Self::Woven { loc, .. }
            | Self::Draft { loc, .. }
            | Self::Invalid { loc, .. } => Some(loc),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn loc() -> Location {
        Location::start_of("a.xml")
    }

    #[test]
    fn messages_start_with_the_location() {
        let e = SceneError::unknown_plugin(loc(), "bsdf", "difuse", &["diffuse", "conductor"]);
        assert_eq!(
            e.to_string(),
            "a.xml:1:1: unknown bsdf plugin \"difuse\"; expected one of: diffuse, conductor"
        );
        let e = SceneError::missing_file(loc(), "meshes/x.obj");
        assert_eq!(
            e.to_string(),
            "a.xml:1:1: cannot read file \"meshes/x.obj\": file not found"
        );
        let e = SceneError::invalid(loc(), "empty mesh");
        assert_eq!(e.to_string(), "a.xml:1:1: empty mesh");
        assert_eq!(e.location(), Some(&loc()));
    }

    #[test]
    fn builder_constructors() {
        let e = SceneError::mesh(
            loc(),
            "m.obj",
            "line 3: face index 9 out of range (4 vertices)",
        );
        assert_eq!(
            e.to_string(),
            "a.xml:1:1: cannot load mesh \"m.obj\": line 3: face index 9 out of range (4 vertices)"
        );
        let e = SceneError::bad_value(
            loc(),
            "fov_axis",
            "w",
            "one of x, y, diagonal, smaller, larger",
        );
        assert_eq!(
            e.to_string(),
            "a.xml:1:1: bad value \"w\" for \"fov_axis\"; expected one of x, y, diagonal, smaller, larger"
        );
    }

    #[test]
    fn io_without_location_has_no_prefix() {
        let e = SceneError::io(
            None,
            Path::new("x.xml"),
            std::io::ErrorKind::NotFound.into(),
        );
        assert!(e.to_string().starts_with("cannot read file \"x.xml\""));
    }

    #[test]
    fn warning_display() {
        let w = Warning {
            loc: loc(),
            message: "ignored".into(),
        };
        assert_eq!(w.to_string(), "a.xml:1:1: warning: ignored");
    }
}
