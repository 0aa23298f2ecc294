//! Mitsuba 3 XML scene loader.
//!
//! Reads a scene file into a tree of [`Node`]s (objects with typed
//! [`Property`] values and nested [`Child`] objects); the scene builder then
//! reads each node through [`Props`]. The format follows Mitsuba 3.9.1
//! (`src/core/parser.cpp`), so a file that loads here loads in Mitsuba too;
//! `docs/mitsuba-scene-format.md` gives the conventions.
//!
//! # The format, as read here
//! * Root: `<scene version="X.Y.Z">`. `version` is required and must be three
//!   numbers (as Mitsuba), major 0 to 3 ([`SceneError::UnsupportedVersion`]
//!   otherwise). Objects written in a file below 2.0.0 (Mitsuba 0.4–0.6) are
//!   upgraded as Mitsuba 3 does: camelCase names to snake_case,
//!   `diffuseReflectance` of `diffuse` to `reflectance`, `uoffset`/`voffset`/
//!   `uscale`/`vscale` to `to_uv` (see [`upgrade`]); an included file carries
//!   its own version.
//! * Objects: `<TAG type="PLUGIN" id="..." name="...">` with TAG one of
//!   `shape bsdf emitter sensor film sampler rfilter integrator texture medium
//!   phase volume`; `<spectrum type="...">` is a `texture` object, as in Mitsuba.
//!   The `name` binds an object to a parameter (`<texture name="reflectance">`).
//! * Properties: `integer float boolean string rgb spectrum point vector
//!   transform`, each `name` + `value` (see [`value`] for the number syntax).
//!   A name may appear once per object, properties and named children together
//!   ([`SceneError::DuplicateProperty`]; Mitsuba: "was specified multiple times").
//!   - `rgb`: 1 (grey) or 3 numbers separated by commas and/or spaces.
//!   - `spectrum`: `value="v"` (a uniform spectrum), a `wavelength:value`
//!     list ([`Value::Spectrum`]), or `filename="x.spd"` (read at load, looked
//!     for as an include is); converted to RGB when read, as Mitsuba's RGB
//!     variants do: reflectances and emitters differently (see
//!     [`crate::math::spectrum`]).
//!   - `point`/`vector`: `x`, `y` and `z`, **all three required** (Mitsuba
//!     gives no default for a missing component), or `value` with 3 numbers,
//!     or 1 number used for all three (Mitsuba's `expand_value_to_xyz`).
//!     Mixing `value` and `x/y/z` is an error.
//!   - `transform`: operations in document order, each multiplied from the
//!     left (see [`transform`] for each op). Only operations
//!     may appear inside; the result must be finite.
//! * `$name` in any attribute value is replaced by a `<default name value>`
//!   declared before it (in document order, includes included) or by a
//!   define in [`LoadOptions::defines`] (which wins over `<default>`, and
//!   need not be declared). At each `$` the longest defined name the text
//!   starts with is taken (Mitsuba's substring replacement: with only `spp`
//!   defined, `$spp2` is `<spp>2`); `\$` is a literal `$`; anything else is
//!   [`SceneError::UndefinedVariable`]. A define that is never used gives a
//!   warning, as Mitsuba does.
//! * `id`/`<ref>`: `<ref id="x"/>` is an unnamed child, `<ref name="p"
//!   id="x"/>` binds `p`; both share the referenced node's `Arc`. References
//!   are resolved after the whole file is read, so a `<ref>` may come
//!   **before** the object it names (Mitsuba 3.9.1 resolves them in a
//!   second pass, `transform_resolve`; `docs/scenes/integrator_depth_inf.xml`
//!   relies on it). Reference cycles are [`SceneError::CyclicReference`];
//!   duplicate ids [`SceneError::DuplicateId`]. `<alias id="x" as="y"/>`
//!   gives an existing id a second name.
//! * `<include filename="..."/>`: if the included file's root is `<scene>`,
//!   its children are inserted at that point; if it is another object, that
//!   object is inserted (named by the include's `name`), as in Mitsuba.
//!   Defaults declared in an included file stay visible after it. A cycle is
//!   [`SceneError::CyclicInclude`] with the chain of files (Mitsuba only
//!   stops at a maximum depth).
//! * `<path value="dir"/>` (only directly in a file's root): adds a folder
//!   where relative file names are looked for; a relative `dir` is taken
//!   from the declaring file's folder, else (Mitsuba's file resolver) from
//!   the `<path>` folders so far and the top-level scene's folder.
//! * File names (includes, and [`Props::path`]) are looked for in the folder
//!   of the XML file that names them, then the `<path>` folders (last
//!   declared first), then the top-level scene's folder.
//! * Limits ([`crate::limits`], each raised by `fabricgen --limit NAME=N`):
//!   objects nest at most `xml-depth` (256) deep, counting nesting through
//!   `<ref>`; entity and `$name` expansion produce at most `xml-expansion`
//!   (64 MiB) in one load (see `entities.rs`: measured before parsing);
//!   at most `includes` (1024) `<include>` elements are read in one load;
//!   the scene and included files must be regular files (a FIFO or device
//!   is refused before it is opened) within `file-bytes`. Loading is
//!   linear in the size of the files: lines and columns are counted in one
//!   pass as the document is walked.
//! * Anything else (an unknown element or attribute, an element inside a
//!   property, a transform op outside `<transform>`) is an error with file,
//!   line and column.
//!
//! # Example
//! ```
//! use renderer::xml::{load_str, LoadOptions, Value};
//! let xml = r#"<scene version="3.0.0">
//!     <default name="spp" value="16"/>
//!     <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
//! </scene>"#;
//! let opts = LoadOptions { defines: vec![("spp".into(), "64".into())] };
//! let loaded = load_str(xml, "scene.xml".as_ref(), &opts).unwrap();
//! let sampler = &loaded.root.children[0].node;
//! assert_eq!(sampler.props[0].value, Value::Int(64));
//! ```

mod element;
mod entities;
mod inputs;
mod location;
mod node;
mod parser;
mod props;
pub mod transform;
pub mod upgrade;
pub mod value;

pub use crate::error::{SceneError, Warning};
pub use location::Location;
pub use node::{Child, Node, Property};
pub use props::Props;
pub use value::Value;

use std::path::Path;

/// Options of a load.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// `-D name=value` defines: they override `<default>` and may name
    /// variables no `<default>` declares.
    pub defines: Vec<(String, String)>,
}

/// The result of a load: the scene root and the warnings met on the way.
#[derive(Debug)]
pub struct LoadedXml {
    /// The `<scene>` node.
    pub root: Node,
    /// Harmless problems (an unused define, ...), in the order met.
    pub warnings: Vec<Warning>,
    /// The XML files read: the scene file, then each included file in the
    /// order met (as resolved, not canonicalised). See also
    /// [`LoadedXml::input_files`].
    pub files: Vec<std::path::PathBuf>,
}

/// Loads the scene file `path` (and what it includes).
pub fn load_file(path: &Path, opts: &LoadOptions) -> Result<LoadedXml, SceneError> {
    let text =
        crate::limits::read_regular_string(path).map_err(|e| SceneError::input(None, path, e))?;
    parser::load(&text, path, opts)
}

/// Loads a scene from `xml`, as if it were the file `virtual_path`: includes
/// and file names are relative to its folder, and locations name it.
pub fn load_str(
    xml: &str,
    virtual_path: &Path,
    opts: &LoadOptions,
) -> Result<LoadedXml, SceneError> {
    parser::load(xml, virtual_path, opts)
}

#[cfg(test)]
mod tests;
