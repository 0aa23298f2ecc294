//! The parser proper: XML elements to a flat list of raw nodes (references
//! still by id), then to the [`Node`] tree with references resolved.
//!
//! Two passes, as Mitsuba 3.9.1: references are resolved after the whole
//! file (includes too) is read, so `<ref id="x"/>` may come before the object
//! with `id="x"`; a cycle of references is an error.

use super::element::{check_version, property_value, Elem};
use super::location::Cursor;
use super::node::{Child, Node, Property};
use super::transform::apply_op;
use super::value::Value;
use super::{LoadOptions, LoadedXml, Location};
use crate::error::{SceneError, Warning};
use glam::DMat4;
use std::collections::{BTreeSet, HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Object tags (`<TAG type="...">`).
pub(crate) const OBJECT_TAGS: &[&str] = &[
    "shape",
    "bsdf",
    "emitter",
    "sensor",
    "film",
    "sampler",
    "rfilter",
    "integrator",
    "texture",
    "medium",
    "phase",
    "volume",
];

/// Property tags.
const PROPERTY_TAGS: &[&str] = &[
    "integer",
    "float",
    "boolean",
    "string",
    "rgb",
    "spectrum",
    "point",
    "vector",
    "transform",
];

/// Transform operation tags (only inside `<transform>`).
const TRANSFORM_OPS: &[&str] = &["translate", "rotate", "scale", "matrix", "lookat"];

/// What may appear inside an object, for "unexpected element" messages.
const EXPECTED_IN_OBJECT: &str =
    "an object (shape, bsdf, emitter, sensor, film, sampler, rfilter, \
    integrator, texture, medium, phase, volume), a property (integer, float, boolean, string, rgb, \
    spectrum, point, vector, transform), or default, include, ref, alias, path";

/// Includes nested deeper than this are an error (Mitsuba's `max_include_depth` is 15).
const MAX_INCLUDE_DEPTH: usize = 64;

/// A child before reference resolution.
enum Target {
    /// An object written in place (index into `Parser::nodes`).
    Inline(usize),
    /// `<ref id>`.
    Ref(String),
}

struct RawChild {
    name: Option<String>,
    target: Target,
    loc: Location,
}

struct RawNode {
    tag: String,
    plugin: String,
    id: Option<String>,
    loc: Location,
    props: Vec<Property>,
    children: Vec<RawChild>,
    /// Names of `props` and named `children`, for the uniqueness check.
    names: HashSet<String>,
    /// Written in a Mitsuba 0.x file: upgraded when built.
    legacy: bool,
}

/// A substitution variable: a `-D` define or a `<default>`.
struct Var {
    name: String,
    value: String,
    /// Index into the defines, for the "unused define" warning.
    define: Option<usize>,
}

/// Per-file context while walking its elements.
#[derive(Clone)]
struct FileCtx {
    file: Arc<PathBuf>,
    /// The file's folder, where its relative names are looked for first.
    doc_dir: PathBuf,
    /// The file's root `version` is below 2.0.0: its objects are upgraded
    /// (see [`super::upgrade`]).
    legacy: bool,
}

/// State of the second pass.
struct BuildCtx {
    states: Vec<BuildState>,
    /// Nodes being built, outermost first.
    stack: Vec<usize>,
    /// Each raw node's label for cycle messages.
    labels: Vec<String>,
    search_paths: Arc<Vec<PathBuf>>,
}

enum BuildState {
    Todo,
    InProgress,
    Done(Arc<Node>),
}

/// State of one load.
struct Parser {
    nodes: Vec<Option<RawNode>>,
    ids: HashMap<String, usize>,
    vars: Vec<Var>,
    defines_used: Vec<bool>,
    /// Canonical paths of the files being read, outermost first.
    include_stack: Vec<PathBuf>,
    /// `<path>` folders, last declared first.
    path_dirs: Vec<PathBuf>,
    /// Folder of the top-level file.
    root_dir: PathBuf,
    warnings: Vec<Warning>,
    /// Every file read, top-level first.
    files: Vec<PathBuf>,
    /// Line and column of the document being walked.
    cursor: Cursor,
    /// Index into `vars` of each variable name.
    var_index: HashMap<String, usize>,
    /// The distinct lengths of the variable names, for the longest match.
    var_lengths: BTreeSet<usize>,
    /// Bytes produced by `$name` substitution so far.
    expanded: u64,
    /// Object elements open (nesting depth, includes included).
    depth: usize,
    /// `<include>` elements read so far.
    includes: usize,
    /// The limits of this load.
    limits: crate::limits::Limits,
}

/// Loads `text` as the top-level scene file `path`.
pub(crate) fn load(text: &str, path: &Path, opts: &LoadOptions) -> Result<LoadedXml, SceneError> {
    let mut p = Parser {
        nodes: Vec::new(),
        ids: HashMap::new(),
        vars: opts
            .defines
            .iter()
            .enumerate()
            .map(|(i, (n, v))| Var {
                name: n.clone(),
                value: v.clone(),
                define: Some(i),
            })
            .collect(),
        defines_used: vec![false; opts.defines.len()],
        include_stack: vec![canonical(path)],
        path_dirs: Vec::new(),
        root_dir: parent_dir(path),
        warnings: Vec::new(),
        files: vec![path.to_path_buf()],
        cursor: Cursor::default(),
        var_index: HashMap::new(),
        var_lengths: BTreeSet::new(),
        expanded: 0,
        depth: 0,
        includes: 0,
        limits: crate::limits::get(),
    };
    for (i, v) in p.vars.iter().enumerate() {
        p.var_index.entry(v.name.clone()).or_insert(i);
        p.var_lengths.insert(v.name.len());
    }
    let ctx = FileCtx {
        file: Arc::new(path.to_path_buf()),
        doc_dir: parent_dir(path),
        legacy: false,
    };
    p.document(text, &ctx, None)?;
    let root_loc = p
        .nodes
        .first()
        .and_then(Option::as_ref)
        .map(|n| n.loc.clone())
        .unwrap_or_else(|| Location::start_of(path));
    for (i, used) in p.defines_used.iter().enumerate() {
        if !used {
            let (name, value) = &opts.defines[i];
            p.warnings.push(Warning {
                loc: root_loc.clone(),
                message: format!("the define {name}={value} is never used as ${name}"),
            });
        }
    }
    let root = p.build_root()?;
    Ok(LoadedXml {
        root,
        warnings: p.warnings,
        files: p.files,
    })
}

fn parent_dir(path: &Path) -> PathBuf {
    path.parent().map(Path::to_path_buf).unwrap_or_default()
}

fn canonical(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

impl Parser {
    /// The location of byte offset `pos` of `doc` (see [`Cursor`]: linear
    /// over a document walked in order).
    fn loc_at(&mut self, doc: &roxmltree::Document, file: &Arc<PathBuf>, pos: usize) -> Location {
        let (line, col) = self.cursor.at(doc.input_text(), pos);
        Location::new(file.clone(), line, col)
    }

    /// Reads one file's document. `include` is `Some((parent, name, loc))`
    /// for an included file: a `<scene>` root merges its children into
    /// `parent`, any other object root becomes a child of `parent` named
    /// `name`. For the top-level file the root must be `<scene>`.
    fn document(
        &mut self,
        text: &str,
        ctx: &FileCtx,
        include: Option<(usize, Option<String>, Location)>,
    ) -> Result<(), SceneError> {
        if let Some((pos, size)) = super::entities::expansion(text, self.limits.xml_expansion) {
            let (line, col) = Cursor::default().at(text, pos);
            return Err(SceneError::Xml {
                loc: Location::new(ctx.file.clone(), line, col),
                message: format!(
                    "the entities declared here expand to at least {size} bytes, more than the \
                     limit of {} (raise it with --limit xml-expansion=N)",
                    self.limits.xml_expansion
                ),
            });
        }
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        let doc = roxmltree::Document::parse_with_options(text, options).map_err(|e| {
            let pos = e.pos();
            let message = e.to_string();
            let suffix = format!(" at {}:{}", pos.row, pos.col);
            SceneError::Xml {
                loc: Location::new(ctx.file.clone(), pos.row, pos.col),
                message: message
                    .strip_suffix(&suffix)
                    .unwrap_or(&message)
                    .to_string(),
            }
        })?;
        let saved_cursor = std::mem::take(&mut self.cursor);
        let result = self.document_root(&doc, ctx, include);
        self.cursor = saved_cursor;
        result
    }

    /// [`Parser::document`] after parsing.
    fn document_root(
        &mut self,
        doc: &roxmltree::Document,
        ctx: &FileCtx,
        include: Option<(usize, Option<String>, Location)>,
    ) -> Result<(), SceneError> {
        let root = doc.root_element();
        let elem = self.elem(doc, root, ctx)?;
        let version = check_version(&elem)?;
        let ctx = &FileCtx {
            legacy: super::upgrade::needs_upgrade(version),
            ..ctx.clone()
        };
        let is_scene = elem.tag == "scene";
        match include {
            None => {
                if !is_scene {
                    return Err(SceneError::UnknownTag {
                        loc: elem.loc.clone(),
                        tag: elem.tag.clone(),
                        expected: "<scene version=\"3.0.0\"> as the root element".into(),
                    });
                }
                elem.check_attrs(&["version", "type", "id", "name"], &["version"])?;
                self.nodes.push(Some(RawNode {
                    tag: "scene".into(),
                    plugin: String::new(),
                    id: None,
                    loc: elem.loc.clone(),
                    props: Vec::new(),
                    children: Vec::new(),
                    names: HashSet::new(),
                    legacy: ctx.legacy,
                }));
                if let Some(id) = elem.attr("id") {
                    self.register_id(id, 0, &elem.loc)?;
                    if let Some(n) = self.nodes[0].as_mut() {
                        n.id = Some(id.to_string());
                    }
                }
                self.children(doc, root, 0, ctx, true)
            }
            Some((parent, _, _)) if is_scene => {
                elem.check_attrs(&["version", "type", "id", "name"], &["version"])?;
                self.children(doc, root, parent, ctx, true)
            }
            Some((parent, name, inc_loc)) => {
                if !OBJECT_TAGS.contains(&elem.tag.as_str()) {
                    return Err(SceneError::UnknownTag {
                        loc: elem.loc.clone(),
                        tag: elem.tag.clone(),
                        expected: "<scene> or an object element as the root of an included file"
                            .into(),
                    });
                }
                self.object(doc, root, elem, parent, name, Some(inc_loc), ctx)
            }
        }
    }

    /// Turns an XML element into an [`Elem`], substituting `$name` in every attribute.
    fn elem(
        &mut self,
        doc: &roxmltree::Document,
        xml: roxmltree::Node,
        ctx: &FileCtx,
    ) -> Result<Elem, SceneError> {
        let loc = self.loc_at(doc, &ctx.file, xml.range().start);
        let mut attrs = Vec::new();
        for a in xml.attributes() {
            let value = self.substitute(a.value(), &loc)?;
            attrs.push((a.name().to_string(), value));
        }
        Ok(Elem {
            tag: xml.tag_name().name().to_string(),
            attrs,
            loc,
        })
    }

    /// `$name` substitution as Mitsuba: at each `$`, the longest defined name
    /// that the following text starts with is replaced; `\$` is a literal `$`.
    fn substitute(&mut self, text: &str, loc: &Location) -> Result<String, SceneError> {
        if !text.contains('$') {
            return Ok(text.to_string());
        }
        let mut out = String::with_capacity(text.len());
        let mut rest = text;
        while let Some(i) = rest.find('$') {
            if rest[..i].ends_with('\\') {
                out.push_str(&rest[..i - 1]);
                out.push('$');
                rest = &rest[i + 1..];
                continue;
            }
            out.push_str(&rest[..i]);
            let after = &rest[i + 1..];
            let best = self
                .var_lengths
                .iter()
                .rev()
                .filter(|&&n| n > 0)
                .find_map(|&n| after.get(..n).and_then(|pre| self.var_index.get(pre)))
                .copied();
            let Some(k) = best else {
                if !after.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_') {
                    return Err(SceneError::bad_value(
                        loc.clone(),
                        "attribute",
                        text,
                        "a variable name after '$' (write \\$ for a literal '$')",
                    ));
                }
                let name: String = after
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                return Err(SceneError::UndefinedVariable {
                    loc: loc.clone(),
                    name,
                });
            };
            let var = &self.vars[k];
            let total = self.expanded + (out.len() + var.value.len()) as u64;
            if total > self.limits.xml_expansion {
                return Err(SceneError::invalid(
                    loc.clone(),
                    format!(
                        "${} expands this load's attributes past the limit of {} bytes \
                         (raise it with --limit xml-expansion=N)",
                        var.name, self.limits.xml_expansion
                    ),
                ));
            }
            out.push_str(&var.value);
            rest = &after[var.name.len()..];
            if let Some(d) = var.define {
                self.defines_used[d] = true;
            }
        }
        out.push_str(rest);
        self.expanded += out.len() as u64;
        Ok(out)
    }

    /// Walks the element children of `xml` into node `parent`.
    fn children(
        &mut self,
        doc: &roxmltree::Document,
        xml: roxmltree::Node,
        parent: usize,
        ctx: &FileCtx,
        at_file_root: bool,
    ) -> Result<(), SceneError> {
        for child in xml.children().filter(|c| c.is_element()) {
            self.element(doc, child, parent, ctx, at_file_root)?;
        }
        Ok(())
    }

    /// One element inside object `parent`.
    fn element(
        &mut self,
        doc: &roxmltree::Document,
        xml: roxmltree::Node,
        parent: usize,
        ctx: &FileCtx,
        at_file_root: bool,
    ) -> Result<(), SceneError> {
        let elem = self.elem(doc, xml, ctx)?;
        let tag = elem.tag.as_str();
        let is_object =
            OBJECT_TAGS.contains(&tag) || (tag == "spectrum" && elem.attr("type").is_some());
        if is_object {
            elem.check_attrs(&["type", "id", "name"], &["type"])?;
            let name = elem.attr("name").map(str::to_string);
            return self.object(doc, xml, elem, parent, name, None, ctx);
        }
        if PROPERTY_TAGS.contains(&tag) {
            if let Some(bad) = xml.children().find(|c| c.is_element()) {
                if tag != "transform" {
                    return Err(SceneError::UnknownTag {
                        loc: self.loc_at(doc, &ctx.file, bad.range().start),
                        tag: bad.tag_name().name().to_string(),
                        expected: format!("no elements inside the property <{tag}>"),
                    });
                }
            }
            let (name, value) = if tag == "transform" {
                self.transform(doc, xml, &elem, ctx)?
            } else if tag == "spectrum"
                && elem.attr("value").is_none()
                && elem.attr("filename").is_some()
            {
                self.spectrum_file(&elem, ctx)?
            } else {
                property_value(&elem)?
            };
            return self.add_property(parent, name, value, elem.loc);
        }
        match tag {
            "ref" => {
                elem.check_attrs(&["id", "name"], &["id"])?;
                let name = elem.attr("name").map(str::to_string);
                if let Some(n) = &name {
                    self.check_unique(parent, n, &elem.loc)?;
                }
                let id = elem.require("id")?.to_string();
                self.push_child(
                    parent,
                    RawChild {
                        name,
                        target: Target::Ref(id),
                        loc: elem.loc,
                    },
                );
                Ok(())
            }
            "default" => {
                elem.check_attrs(&["name", "value"], &["name", "value"])?;
                let name = elem.require("name")?;
                if name.is_empty() {
                    return Err(SceneError::bad_value(
                        elem.loc.clone(),
                        "name",
                        "",
                        "a non-empty variable name",
                    ));
                }
                if !self.var_index.contains_key(name) {
                    let value = elem.require("value")?.to_string();
                    self.var_index.insert(name.to_string(), self.vars.len());
                    self.var_lengths.insert(name.len());
                    self.vars.push(Var {
                        name: name.to_string(),
                        value,
                        define: None,
                    });
                }
                Ok(())
            }
            "include" => {
                elem.check_attrs(&["filename", "name"], &["filename"])?;
                self.include(&elem, parent, ctx)
            }
            "alias" => {
                elem.check_attrs(&["id", "as"], &["id", "as"])?;
                let (src, dst) = (elem.require("id")?, elem.require("as")?);
                let Some(&idx) = self.ids.get(src) else {
                    return Err(SceneError::UnknownRef {
                        loc: elem.loc.clone(),
                        id: src.to_string(),
                    });
                };
                self.register_id(dst, idx, &elem.loc)
            }
            "path" => {
                elem.check_attrs(&["value"], &["value"])?;
                if !at_file_root {
                    return Err(SceneError::UnknownTag {
                        loc: elem.loc.clone(),
                        tag: "path".into(),
                        expected: "<path> only as a direct child of the root <scene>".into(),
                    });
                }
                let value = Path::new(elem.require("value")?);
                let dir = if value.is_absolute() {
                    value.to_path_buf()
                } else {
                    // The declaring file's folder first; then, as Mitsuba
                    // 3.9.1's file resolver, the <path> folders and the
                    // top-level scene's folder.
                    let here = ctx.doc_dir.join(value);
                    if here.is_dir() {
                        here
                    } else {
                        self.path_dirs
                            .iter()
                            .chain(std::iter::once(&self.root_dir))
                            .map(|d| d.join(value))
                            .find(|d| d.is_dir())
                            .unwrap_or(here)
                    }
                };
                if !dir.is_dir() {
                    return Err(SceneError::Io {
                        loc: Some(elem.loc.clone()),
                        path: dir,
                        reason: std::io::Error::new(
                            std::io::ErrorKind::NotFound,
                            "folder not found",
                        ),
                    });
                }
                self.path_dirs.insert(0, dir);
                Ok(())
            }
            _ if TRANSFORM_OPS.contains(&tag) => Err(SceneError::UnknownTag {
                loc: elem.loc.clone(),
                tag: elem.tag.clone(),
                expected: "transform operations only inside <transform name=\"...\">".into(),
            }),
            _ => Err(SceneError::UnknownTag {
                loc: elem.loc.clone(),
                tag: elem.tag.clone(),
                expected: if tag == "scene" {
                    "<scene> only as the root element".into()
                } else {
                    EXPECTED_IN_OBJECT.into()
                },
            }),
        }
    }

    /// An object element: a new raw node, a child of `parent`, then its own children.
    #[allow(clippy::too_many_arguments)]
    fn object(
        &mut self,
        doc: &roxmltree::Document,
        xml: roxmltree::Node,
        elem: Elem,
        parent: usize,
        name: Option<String>,
        include_loc: Option<Location>,
        ctx: &FileCtx,
    ) -> Result<(), SceneError> {
        if include_loc.is_some() {
            elem.check_attrs(&["type", "id", "name", "version"], &["type"])?;
        }
        let plugin = elem.require("type")?.to_string();
        let tag = if elem.tag == "spectrum" {
            "texture".to_string()
        } else {
            elem.tag.clone()
        };
        if let Some(n) = &name {
            self.check_unique(parent, n, &elem.loc)?;
        }
        if self.depth >= self.limits.xml_depth {
            return Err(SceneError::invalid(
                elem.loc.clone(),
                format!(
                    "objects nested deeper than {} (raise it with --limit xml-depth=N)",
                    self.limits.xml_depth
                ),
            ));
        }
        let idx = self.nodes.len();
        let id = elem.attr("id").map(str::to_string);
        if let Some(id) = &id {
            self.register_id(id, idx, &elem.loc)?;
        }
        self.nodes.push(Some(RawNode {
            tag,
            plugin,
            id,
            loc: elem.loc.clone(),
            props: Vec::new(),
            children: Vec::new(),
            names: HashSet::new(),
            legacy: ctx.legacy,
        }));
        let child_loc = include_loc.unwrap_or_else(|| elem.loc.clone());
        self.push_child(
            parent,
            RawChild {
                name,
                target: Target::Inline(idx),
                loc: child_loc,
            },
        );
        self.depth += 1;
        let result = self.children(doc, xml, idx, ctx, false);
        self.depth -= 1;
        result
    }

    /// `<transform name>`: the product of its operations.
    fn transform(
        &mut self,
        doc: &roxmltree::Document,
        xml: roxmltree::Node,
        elem: &Elem,
        ctx: &FileCtx,
    ) -> Result<(String, Value), SceneError> {
        elem.check_attrs(&["name"], &["name"])?;
        let name = elem.require("name")?.to_string();
        let mut m = DMat4::IDENTITY;
        for op in xml.children().filter(|c| c.is_element()) {
            let op_elem = self.elem(doc, op, ctx)?;
            if let Some(bad) = op.children().find(|c| c.is_element()) {
                return Err(SceneError::UnknownTag {
                    loc: self.loc_at(doc, &ctx.file, bad.range().start),
                    tag: bad.tag_name().name().to_string(),
                    expected: format!("no elements inside <{}>", op_elem.tag),
                });
            }
            m = apply_op(&op_elem, m)?;
        }
        let m = m.as_mat4();
        if !m.is_finite() {
            return Err(SceneError::NonFinite {
                loc: elem.loc.clone(),
                name,
            });
        }
        Ok((name, Value::Transform(m)))
    }

    /// `<spectrum name filename="x.spd">`: the file's (wavelength, value)
    /// pairs (format: [`crate::math::spectrum::parse_spd`]), looked for as
    /// an include is.
    fn spectrum_file(&mut self, elem: &Elem, ctx: &FileCtx) -> Result<(String, Value), SceneError> {
        elem.check_attrs(&["name", "filename"], &["name", "filename"])?;
        let name = elem.require("name")?.to_string();
        let filename = Path::new(elem.require("filename")?);
        let mut dirs = self.path_dirs.clone();
        dirs.push(self.root_dir.clone());
        let path = resolve(filename, &ctx.doc_dir, &dirs).ok_or_else(|| {
            SceneError::missing_file(elem.loc.clone(), ctx.doc_dir.join(filename))
        })?;
        let text = crate::limits::read_regular_string(&path)
            .map_err(|e| SceneError::input(Some(elem.loc.clone()), &path, e))?;
        let pairs = crate::math::spectrum::parse_spd(&text).map_err(|(line, message)| {
            SceneError::invalid(
                Location::new(Arc::new(path.clone()), line as u32, 1),
                format!(
                    "spectrum file (read for \"{name}\" at {}): {message}",
                    elem.loc
                ),
            )
        })?;
        Ok((name, Value::Spectrum(pairs)))
    }

    /// `<include filename>`: resolves, checks for cycles, reads and merges the file.
    fn include(&mut self, elem: &Elem, parent: usize, ctx: &FileCtx) -> Result<(), SceneError> {
        let filename = Path::new(elem.require("filename")?);
        let mut dirs = self.path_dirs.clone();
        dirs.push(self.root_dir.clone());
        let path = resolve(filename, &ctx.doc_dir, &dirs).ok_or_else(|| {
            SceneError::missing_file(elem.loc.clone(), ctx.doc_dir.join(filename))
        })?;
        let canon = canonical(&path);
        if let Some(start) = self.include_stack.iter().position(|p| *p == canon) {
            let mut chain = self.include_stack[start..].to_vec();
            chain.push(canon);
            return Err(SceneError::CyclicInclude {
                loc: elem.loc.clone(),
                chain,
            });
        }
        if self.include_stack.len() > MAX_INCLUDE_DEPTH {
            return Err(SceneError::invalid(
                elem.loc.clone(),
                format!("includes nested deeper than {MAX_INCLUDE_DEPTH} files"),
            ));
        }
        self.includes += 1;
        if self.includes > self.limits.includes {
            return Err(SceneError::invalid(
                elem.loc.clone(),
                format!(
                    "more than {} includes in one scene (raise it with --limit includes=N)",
                    self.limits.includes
                ),
            ));
        }
        let text = crate::limits::read_regular_string(&path)
            .map_err(|e| SceneError::input(Some(elem.loc.clone()), &path, e))?;
        let inc_ctx = FileCtx {
            file: Arc::new(path.clone()),
            doc_dir: parent_dir(&path),
            legacy: false,
        };
        self.include_stack.push(canon);
        if !self.files.contains(&path) {
            self.files.push(path.clone());
        }
        let name = elem.attr("name").map(str::to_string);
        let result = self.document(&text, &inc_ctx, Some((parent, name, elem.loc.clone())));
        self.include_stack.pop();
        result
    }

    fn raw_mut(&mut self, idx: usize) -> &mut RawNode {
        self.nodes[idx]
            .as_mut()
            .expect("raw nodes are taken only after parsing")
    }

    fn register_id(&mut self, id: &str, idx: usize, loc: &Location) -> Result<(), SceneError> {
        if let Some(&prev) = self.ids.get(id) {
            let first = self.nodes[prev]
                .as_ref()
                .map(|n| n.loc.clone())
                .unwrap_or_else(|| loc.clone());
            return Err(SceneError::DuplicateId {
                loc: loc.clone(),
                id: id.to_string(),
                first,
            });
        }
        self.ids.insert(id.to_string(), idx);
        Ok(())
    }

    /// Property and named-child names are unique within an object.
    fn check_unique(&self, parent: usize, name: &str, loc: &Location) -> Result<(), SceneError> {
        let Some(node) = self.nodes[parent].as_ref() else {
            return Ok(());
        };
        if !node.names.contains(name) {
            return Ok(());
        }
        let first = node
            .props
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.loc.clone())
            .or_else(|| {
                node.children
                    .iter()
                    .find(|c| c.name.as_deref() == Some(name))
                    .map(|c| c.loc.clone())
            });
        match first {
            Some(first) => Err(SceneError::DuplicateProperty {
                loc: loc.clone(),
                name: name.to_string(),
                first,
            }),
            None => Ok(()),
        }
    }

    fn add_property(
        &mut self,
        parent: usize,
        name: String,
        value: Value,
        loc: Location,
    ) -> Result<(), SceneError> {
        self.check_unique(parent, &name, &loc)?;
        let raw = self.raw_mut(parent);
        raw.names.insert(name.clone());
        raw.props.push(Property { name, value, loc });
        Ok(())
    }

    /// Appends a child to `parent`, recording its name.
    fn push_child(&mut self, parent: usize, child: RawChild) {
        let raw = self.raw_mut(parent);
        if let Some(n) = &child.name {
            raw.names.insert(n.clone());
        }
        raw.children.push(child);
    }

    /// Second pass: the tree, references resolved, shared nodes built once.
    fn build_root(&mut self) -> Result<Node, SceneError> {
        let search_paths = {
            let mut v = self.path_dirs.clone();
            v.push(self.root_dir.clone());
            Arc::new(v)
        };
        let states: Vec<BuildState> = (0..self.nodes.len()).map(|_| BuildState::Todo).collect();
        let labels: Vec<String> = self
            .nodes
            .iter()
            .map(|n| n.as_ref().map(label).unwrap_or_default())
            .collect();
        let mut ctx = BuildCtx {
            states,
            stack: Vec::new(),
            labels,
            search_paths,
        };
        self.build(0, &mut ctx)
    }

    fn build(&mut self, idx: usize, ctx: &mut BuildCtx) -> Result<Node, SceneError> {
        if ctx.stack.len() > self.limits.xml_depth {
            let loc = self.nodes[idx]
                .as_ref()
                .map(|n| n.loc.clone())
                .unwrap_or_else(|| Location::start_of(""));
            return Err(SceneError::invalid(
                loc,
                format!(
                    "objects nested deeper than {} through references \
                     (raise it with --limit xml-depth=N)",
                    self.limits.xml_depth
                ),
            ));
        }
        ctx.states[idx] = BuildState::InProgress;
        ctx.stack.push(idx);
        let raw = self.nodes[idx].take().expect("each raw node is built once");
        let mut children = Vec::with_capacity(raw.children.len());
        for child in raw.children {
            let target = match &child.target {
                Target::Inline(i) => *i,
                Target::Ref(id) => match self.ids.get(id) {
                    Some(&i) => i,
                    None => {
                        return Err(SceneError::UnknownRef {
                            loc: child.loc,
                            id: id.clone(),
                        })
                    }
                },
            };
            let node = match &ctx.states[target] {
                BuildState::Done(n) => n.clone(),
                BuildState::InProgress => {
                    let start = ctx.stack.iter().position(|&s| s == target).unwrap_or(0);
                    let mut chain: Vec<String> = ctx.stack[start..]
                        .iter()
                        .map(|&s| ctx.labels[s].clone())
                        .collect();
                    chain.push(ctx.labels[target].clone());
                    return Err(SceneError::CyclicReference {
                        loc: child.loc,
                        chain,
                    });
                }
                BuildState::Todo => {
                    let n = Arc::new(self.build(target, ctx)?);
                    ctx.states[target] = BuildState::Done(n.clone());
                    n
                }
            };
            children.push(Child {
                name: child.name,
                node,
                loc: child.loc,
            });
        }
        ctx.stack.pop();
        let mut props = raw.props;
        if raw.legacy {
            super::upgrade::upgrade_object(&raw.plugin, &mut props, &mut children)?;
        }
        Ok(Node {
            tag: raw.tag,
            plugin: raw.plugin,
            id: raw.id,
            loc: raw.loc,
            props,
            children,
            search_paths: ctx.search_paths.clone(),
        })
    }
}

/// A node's id, or `<tag type="plugin">` without one.
fn label(node: &RawNode) -> String {
    match &node.id {
        Some(id) => id.clone(),
        None => format!("<{} type=\"{}\">", node.tag, node.plugin),
    }
}

/// Looks for a relative `name` in `first`, then in `dirs`; an absolute name
/// is taken as is. `None` if it exists nowhere.
pub(crate) fn resolve(name: &Path, first: &Path, dirs: &[PathBuf]) -> Option<PathBuf> {
    if name.is_absolute() {
        return name.exists().then(|| name.to_path_buf());
    }
    std::iter::once(first)
        .chain(dirs.iter().map(PathBuf::as_path))
        .map(|d| d.join(name))
        .find(|p| p.exists())
}
