//! From a Mitsuba 3 XML file to a render-ready [`Scene`].
//!
//! The XML layer ([`crate::xml`]) resolves defaults, includes, references
//! and property types; this module instantiates plugins from the tree. It
//! holds only the family tables (name → constructor, one file per family)
//! and the helpers plugins read their parameters with; each plugin's
//! `from_props` lives in the plugin's own file. Every plugin reads its parameters through
//! [`Props`](crate::xml::Props) and ends with `finish`, so a misspelt
//! parameter is an error naming the file, line and column, and a parameter
//! Mitsuba knows but we deliberately ignore is a warning printed once.

mod bsdf;
mod emitter;
mod instance;
mod integrator;
mod medium;
mod sensor;
mod shape;
mod shapegroup;
mod texture;

pub(crate) use bsdf::nested_bsdfs;
pub(crate) use texture::{color_param, emission_param, emission_rgb, float_param};

use crate::accel::Accel;
use crate::bsdf::{BsdfFlags, Material};
use crate::emitter::{Emitter, Light};
use crate::error::{SceneError, Warning};
use crate::image::Image;
use crate::scene::{Scene, ShapeInfo};
use crate::xml::{self, LoadOptions, Node, Props};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A loaded scene with what the loader noticed.
pub struct LoadedScene {
    /// The scene.
    pub scene: Scene,
    /// Warnings (each printed once by the caller).
    pub warnings: Vec<Warning>,
    /// Timings and sizes.
    pub stats: LoadStats,
}

/// Loader statistics.
#[derive(Clone, Copy, Debug, Default)]
pub struct LoadStats {
    /// Time to parse the XML and build every plugin (meshes and textures included).
    pub load_time: Duration,
    /// Time to build the BVH.
    pub bvh_build_time: Duration,
    /// Triangle count over all meshes.
    pub triangles: usize,
    /// Number of shapes.
    pub shapes: usize,
}

/// Loads a scene file; `defines` are `-D name=value` overrides. The scene
/// is seen through its first sensor ([`load_scene_sensor`] picks another).
pub fn load_scene(path: &Path, defines: &[(String, String)]) -> Result<LoadedScene, SceneError> {
    load_scene_sensor(path, defines, 0)
}

/// [`load_scene`] seen through sensor `sensor`: the index among the
/// scene's `<sensor>` elements in document order (includes in place), as
/// Mitsuba numbers them (`mitsuba -s N`, `mi.render(scene, sensor=N)`).
/// Every sensor is built, so an error in any of them is reported.
pub fn load_scene_sensor(
    path: &Path,
    defines: &[(String, String)],
    sensor: usize,
) -> Result<LoadedScene, SceneError> {
    let start = Instant::now();
    let xml = xml::load_file(
        path,
        &LoadOptions {
            defines: defines.to_vec(),
        },
    )?;
    build(xml, start, sensor)
}

/// Loads a scene from a string; relative file names resolve against `virtual_path`'s folder.
pub fn load_scene_str(
    text: &str,
    virtual_path: &Path,
    defines: &[(String, String)],
) -> Result<LoadedScene, SceneError> {
    let start = Instant::now();
    let xml = xml::load_str(
        text,
        virtual_path,
        &LoadOptions {
            defines: defines.to_vec(),
        },
    )?;
    build(xml, start, 0)
}

/// Mutable state shared by the plugin builders.
pub(crate) struct Builder {
    pub(crate) warnings: Vec<Warning>,
    pub(crate) materials: Vec<Material>,
    material_ids: HashMap<*const Node, u32>,
    pub(crate) images: HashMap<(PathBuf, bool), Arc<Image>>,
    pub(crate) shapes: Vec<crate::geometry::Shape>,
    pub(crate) shape_info: Vec<ShapeInfo>,
    pub(crate) emitters: Vec<Emitter>,
    pub(crate) environment: Option<u32>,
    /// Each `area` emitter node attached to a shape, with that shape's
    /// location: an area emitter lights one shape only (Mitsuba 3.9.1:
    /// "An endpoint can be only be attached to a single shape").
    pub(crate) area_owners: HashMap<*const Node, crate::xml::Location>,
    /// Each `shapegroup` node, built once.
    pub(crate) groups: HashMap<*const Node, Arc<shapegroup::ShapeGroup>>,
    /// The participating media ([`crate::medium`]).
    pub(crate) media: Vec<crate::medium::Medium>,
    /// Each `<medium>` node's index in `media`, built once (refs share it).
    medium_ids: HashMap<*const Node, u32>,
}

impl Builder {
    /// The material index of a `<bsdf>` node, built once per node (refs share it).
    pub(crate) fn material_index(&mut self, node: &Node) -> Result<u32, SceneError> {
        let key = node as *const Node;
        if let Some(&i) = self.material_ids.get(&key) {
            return Ok(i);
        }
        let m = bsdf::build(self, node)?;
        let i = self.materials.len() as u32;
        self.materials.push(m);
        self.material_ids.insert(key, i);
        Ok(i)
    }

    /// Builds the `<bsdf>` `node` nested in a wrapper (owned by it, not shared).
    pub(crate) fn material(&mut self, node: &Node) -> Result<Material, SceneError> {
        bsdf::build(self, node)
    }

    /// Builds the `<rfilter>` `node`.
    pub(crate) fn rfilter(&mut self, node: &Node) -> Result<crate::film::Filter, SceneError> {
        sensor::rfilter(self, node)
    }

    /// Builds the `<texture>` `node`.
    pub(crate) fn texture(&mut self, node: &Node) -> Result<crate::texture::Texture, SceneError> {
        texture::build(self, node)
    }

    /// Adds a material that no node owns (the default diffuse).
    pub(crate) fn add_material(&mut self, m: Material) -> u32 {
        self.materials.push(m);
        self.materials.len() as u32 - 1
    }

    /// The image `path` decoded once per (file, `raw`) and shared by every
    /// texture and emitter that names it; non-finite texels are an error at
    /// the `filename` parameter of `p`.
    pub(crate) fn image(
        &mut self,
        p: &Props,
        path: &Path,
        raw: bool,
    ) -> Result<Arc<Image>, SceneError> {
        let key = (path.to_path_buf(), raw);
        if let Some(i) = self.images.get(&key) {
            return Ok(i.clone());
        }
        let img = Image::read(path, raw)
            .map_err(|e| SceneError::invalid(p.loc_of("filename"), e.to_string()))?;
        if img.pixels.iter().any(|v| !v.is_finite()) {
            return Err(SceneError::invalid(
                p.loc_of("filename"),
                format!("{}: image holds NaN or infinite texels", path.display()),
            ));
        }
        let mut img = img;
        let negative = img.pixels.iter().filter(|v| v.min_element() < 0.0).count();
        if negative > 0 {
            // A negative texel would be a negative reflectance or radiance.
            img.pixels
                .iter_mut()
                .for_each(|v| *v = v.max(glam::Vec3::ZERO));
            self.warnings.push(Warning {
                loc: p.loc_of("filename"),
                message: format!(
                    "{}: {negative} texels with negative values, clamped to 0",
                    path.display()
                ),
            });
        }
        let img = Arc::new(img);
        self.images.insert(key, img.clone());
        Ok(img)
    }

    /// Records an environment emitter; only one is allowed.
    pub(crate) fn add_emitter(&mut self, e: Emitter, node: &Node) -> Result<u32, SceneError> {
        let i = self.emitters.len() as u32;
        if e.is_environment() {
            if self.environment.is_some() {
                return Err(SceneError::invalid(
                    node.loc.clone(),
                    "only one environment emitter (constant or envmap) is allowed per scene",
                ));
            }
            self.environment = Some(i);
        }
        self.emitters.push(e);
        Ok(i)
    }
}

fn build(xml: xml::LoadedXml, start: Instant, sensor: usize) -> Result<LoadedScene, SceneError> {
    let root = &xml.root;
    let mut b = Builder {
        warnings: xml.warnings,
        materials: Vec::new(),
        material_ids: HashMap::new(),
        images: HashMap::new(),
        shapes: Vec::new(),
        shape_info: Vec::new(),
        emitters: Vec::new(),
        environment: None,
        area_owners: HashMap::new(),
        groups: HashMap::new(),
        media: Vec::new(),
        medium_ids: HashMap::new(),
    };
    let props = Props::new(root);
    let integrators = props.children_of("integrator");
    if integrators.len() > 1 {
        return Err(SceneError::invalid(
            integrators[1].loc.clone(),
            "a scene has at most one integrator",
        ));
    }
    let integrator = match integrators.first() {
        Some(n) => integrator::build(&mut b, n)?,
        None => integrator::default_integrator(),
    };
    let sensors = props.children_of("sensor");
    if sensors.is_empty() {
        return Err(SceneError::invalid(
            root.loc.clone(),
            "the scene has no <sensor>: expected one camera",
        ));
    }
    if sensor >= sensors.len() {
        return Err(SceneError::invalid(
            root.loc.clone(),
            format!(
                "sensor {sensor} asked for, but the scene has {} sensor{} (numbered from 0 in file order)",
                sensors.len(),
                if sensors.len() == 1 { "" } else { "s" }
            ),
        ));
    }
    let mut built = Vec::with_capacity(sensors.len());
    for n in &sensors {
        built.push(sensor::build(&mut b, n)?);
    }
    let sensor = built.swap_remove(sensor);
    let shapes = props.children_of("shape");
    instance::check_total(&mut b, &shapes)?;
    for n in shapes {
        shape::build(&mut b, n)?;
    }
    for n in props.children_of("emitter") {
        if n.plugin == "area" {
            // A top-level area emitter is a definition for shapes to
            // reference (Mitsuba 3.9.1's Scene adds surface emitters through
            // their shapes only). One no shape references lights nothing: it
            // is still checked, and a warning says so.
            if !b.area_owners.contains_key(&(n as *const Node)) {
                emitter::build(&mut b, n, Some(u32::MAX))?;
                b.warnings.push(Warning {
                    loc: n.loc.clone(),
                    message: format!(
                        "the area emitter{} is not referenced by any shape, so it lights nothing",
                        n.id.as_ref()
                            .map(|i| format!(" \"{i}\""))
                            .unwrap_or_default()
                    ),
                });
            }
            continue;
        }
        let e = emitter::build(&mut b, n, None)?;
        b.add_emitter(e, n)?;
    }
    // Top-level definitions used through references are built (and checked) too.
    for n in props.children_of("bsdf") {
        b.material_index(n)?;
    }
    for n in props.children_of("texture") {
        texture::build(&mut b, n)?;
    }
    // Mitsuba 3.9.1 builds a top-level <sampler>, <film> or <rfilter> (an
    // unknown plugin or parameter is an error) and then ignores it: each
    // sensor keeps its own (measured: a top-level stratified sampler of 9
    // spp left the sensor's default independent sampler of 4 spp; a
    // top-level 13×9 hdrfilm and box rfilter left the default 768×576
    // film and gaussian filter). A sensor may reference one by id. So do we,
    // with a warning.
    for tag in ["sampler", "film", "rfilter"] {
        for n in props.children_of(tag) {
            match tag {
                "sampler" => drop(sensor::sampler(&mut b, n)?),
                "film" => drop(sensor::film(&mut b, n)?),
                _ => drop(sensor::rfilter(&mut b, n)?),
            }
            let default = match tag {
                "sampler" => "independent, 4 spp",
                "film" => "hdrfilm 768×576",
                _ => "gaussian",
            };
            let message = match &n.id {
                Some(id) => format!(
                    "a <{tag}> outside the <sensor> is used only by a sensor that references it \
                     (<ref id=\"{id}\"/>); elsewhere the sensor's own is used (default: {default}), as in Mitsuba"
                ),
                None => format!(
                    "a <{tag}> outside the <sensor> is ignored (as Mitsuba does): \
                     the sensor's own is used (default: {default})"
                ),
            };
            b.warnings.push(Warning {
                loc: n.loc.clone(),
                message,
            });
        }
    }
    // Top-level media and phase functions are definitions for references;
    // they are built (and checked) even when nothing refers to them.
    for n in props.children_of("medium") {
        medium::medium_index(&mut b, n)?;
    }
    for n in props.children_of("phase") {
        medium::phase(&mut b, n)?;
    }
    // Volumes (grids for heterogeneous media) are not supported.
    if let Some(n) = props.children_of("volume").first() {
        return Err(SceneError::unknown_plugin(
            n.loc.clone(),
            "volume",
            n.plugin.clone(),
            &[],
        ));
    }
    props.finish(&[], &mut b.warnings)?;
    let load_time = start.elapsed();
    let accel = Accel::build(&b.shapes);
    let stats = LoadStats {
        load_time,
        bvh_build_time: accel.build_time,
        triangles: b
            .shapes
            .iter()
            .map(|s| {
                if let crate::geometry::Shape::Mesh(m) = s {
                    m.indices.len()
                } else {
                    0
                }
            })
            .sum(),
        shapes: b.shapes.len(),
    };
    let passes: Vec<bool> = b
        .materials
        .iter()
        .map(|m| {
            m.lobes()
                .has(BsdfFlags::NULL.union(BsdfFlags::DELTA_TRANSMISSION))
        })
        .collect();
    let scene = Scene {
        shapes: b.shapes,
        shape_info: b.shape_info,
        any_passes: passes.contains(&true),
        passes,
        materials: b.materials,
        emitters: b.emitters,
        environment: b.environment,
        accel,
        camera: sensor.camera,
        film: sensor.film,
        sampler: sensor.sampler,
        integrator,
        media: b.media,
        camera_medium: sensor.medium,
    };
    Ok(LoadedScene {
        scene,
        warnings: b.warnings,
        stats,
    })
}

/// Builds an `<integrator>` node (for integrators that nest others).
pub(crate) fn build_integrator(
    b: &mut Builder,
    node: &Node,
) -> Result<crate::integrator::Integrator, SceneError> {
    integrator::build(b, node)
}

/// The variant a plugin needs, for the plugins that Mitsuba 3.9.1's RGB
/// variants refuse (measured with `scalar_rgb`: "This integrator should
/// only be used in polarized mode!", "In non-spectral modes, the measured
/// polarized plugin can only render...", "This film can only be used in
/// Mitsuba variants that perform a spectral simulation").
fn variant_only(tag: &str, plugin: &str) -> Option<&'static str> {
    match (tag, plugin) {
        ("integrator", "stokes") => Some("a polarized variant (e.g. scalar_spectral_polarized)"),
        ("bsdf", "measured_polarized") => {
            Some("a spectral variant (e.g. scalar_spectral_polarized)")
        }
        ("film", "specfilm") => Some("a spectral variant (e.g. scalar_spectral)"),
        _ => None,
    }
}

/// The constructor of `node`'s plugin in a family table (name →
/// constructor), or the error that lists the family's plugins.
pub(crate) fn lookup<C: Copy>(
    table: &[(&'static str, C)],
    node: &Node,
    tag: &str,
) -> Result<C, SceneError> {
    match table.iter().find(|(n, _)| *n == node.plugin) {
        Some((_, c)) => Ok(*c),
        None if variant_only(tag, &node.plugin).is_some() => Err(SceneError::invalid(
            node.loc.clone(),
            format!(
                "<{tag} type=\"{}\"> needs {} of Mitsuba; its RGB variants, which this renderer follows, refuse it",
                node.plugin,
                variant_only(tag, &node.plugin).unwrap_or_default()
            ),
        )),
        None => {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            Err(SceneError::unknown_plugin(
                node.loc.clone(),
                tag,
                node.plugin.clone(),
                &names,
            ))
        }
    }
}

/// A required file parameter: the resolved path, checked to be a regular
/// file within the `file-bytes` limit ([`crate::limits::check_regular`]:
/// a device, FIFO or folder is refused before anything opens it).
pub fn required_file(p: &Props, name: &str) -> Result<PathBuf, SceneError> {
    let node = p.node();
    let path = p.path(name)?.ok_or_else(|| {
        SceneError::missing_property(node.loc.clone(), node.describe(), name, "a file name")
    })?;
    if !path.exists() {
        return Err(SceneError::missing_file(p.loc_of(name), path));
    }
    crate::limits::check_regular(&path)
        .map_err(|e| SceneError::input(Some(p.loc_of(name)), &path, e))?;
    Ok(path)
}

/// A scene around `body` (a 4×4 perspective sensor, then `body` at the top
/// level), loaded from text: the scene the loader's unit tests read.
#[cfg(test)]
pub(crate) fn load_test_scene(body: &str) -> Result<LoadedScene, crate::error::SceneError> {
    let text = format!(
        "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor>\n{body}\n</scene>"
    );
    load_scene_str(&text, std::path::Path::new("test.xml"), &[])
}
