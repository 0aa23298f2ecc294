//! `<sensor>`: the family table, with the sensor's `<film>` (its
//! `<rfilter>`) and `<sampler>`. Each reads its own parameters
//! (`from_props` in [`crate::camera`], [`crate::film`], [`crate::sampler`]).

use super::{lookup, Builder};
use crate::camera::{Camera, Orthographic, Perspective, ThinLens};
use crate::error::SceneError;
use crate::film::{Film, Filter};
use crate::sampler::SamplerKind;
use crate::scene::SamplerSettings;
use crate::xml::{Node, Props};

pub(crate) struct Sensor {
    pub camera: Camera,
    pub film: Film,
    pub sampler: SamplerSettings,
}

/// A camera's constructor, given the film.
type Constructor = fn(&mut Builder, &Props, &Film) -> Result<Camera, SceneError>;

/// Name → constructor.
const PLUGINS: &[(&str, Constructor)] = &[
    ("perspective", |_, p, f| {
        Ok(Camera::Perspective(Perspective::from_props(p, f)?))
    }),
    ("thinlens", |b, p, f| {
        Ok(Camera::ThinLens(ThinLens::from_props(
            p,
            f,
            &mut b.warnings,
        )?))
    }),
    ("orthographic", |_, p, f| {
        Ok(Camera::Orthographic(Orthographic::from_props(p, f)?))
    }),
];

fn single<'a>(p: &Props<'a>, tag: &str) -> Result<Option<&'a Node>, SceneError> {
    let v = p.children_of(tag);
    if let Some(extra) = v.get(1) {
        return Err(SceneError::invalid(
            extra.loc.clone(),
            format!("more than one <{tag}>"),
        ));
    }
    Ok(v.first().copied())
}

pub(crate) fn build(b: &mut Builder, node: &Node) -> Result<Sensor, SceneError> {
    let p = Props::new(node);
    let film = match single(&p, "film")? {
        Some(n) => film(b, n)?,
        None => Film {
            width: 768,
            height: 576,
            crop_offset: (0, 0),
            crop_size: (768, 576),
            filter: Filter::default(),
        },
    };
    let sampler = match single(&p, "sampler")? {
        Some(n) => sampler(b, n)?,
        None => SamplerSettings {
            kind: SamplerKind::Independent,
            spp: 4,
            seed: 0,
        },
    };
    let construct = lookup(PLUGINS, node, "sensor")?;
    let camera = construct(b, &p, &film)?;
    p.finish(
        &["focus_distance", "shutter_open", "shutter_close", "srf"],
        &mut b.warnings,
    )?;
    Ok(Sensor {
        camera,
        film,
        sampler,
    })
}

fn film(b: &mut Builder, node: &Node) -> Result<Film, SceneError> {
    if node.plugin != "hdrfilm" {
        return Err(SceneError::unknown_plugin(
            node.loc.clone(),
            "film",
            node.plugin.clone(),
            &["hdrfilm"],
        ));
    }
    let p = Props::new(node);
    let f = Film::from_props(b, &p)?;
    p.finish(&["banner", "high_quality_edges"], &mut b.warnings)?;
    Ok(f)
}

pub(crate) fn rfilter(b: &mut Builder, node: &Node) -> Result<Filter, SceneError> {
    let p = Props::new(node);
    let f = Filter::from_props(&p)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(f)
}

fn sampler(b: &mut Builder, node: &Node) -> Result<SamplerSettings, SceneError> {
    let p = Props::new(node);
    let s = SamplerSettings::from_props(&p, &mut b.warnings)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(s)
}
