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
    /// The medium the camera is in (a nested `<medium>` or `<ref>`, any name).
    pub medium: Option<u32>,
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
        Some(n) => {
            let f = film(b, n)?;
            check_film_pixels(&f, n)?;
            f
        }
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
    let medium = match single(&p, "medium")? {
        Some(n) => Some(super::medium::medium_index(b, n)?),
        None => None,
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
        medium,
    })
}

/// Refuses a film over the `film-pixels` limit ([`crate::limits`]; 2²⁶ =
/// 8192² by default): the image and its per-pixel sums are allocated
/// before the first sample.
fn check_film_pixels(f: &Film, node: &Node) -> Result<(), SceneError> {
    let max = crate::limits::get().film_pixels;
    let (w, h) = (f.width as u64, f.height as u64);
    if w.saturating_mul(h) > max {
        return Err(SceneError::invalid(
            node.loc.clone(),
            format!(
                "a {w}×{h} film has more than the limit of {max} pixels \
                 (raise it with --limit film-pixels=N)"
            ),
        ));
    }
    Ok(())
}

pub(crate) fn film(b: &mut Builder, node: &Node) -> Result<Film, SceneError> {
    if node.plugin != "hdrfilm" {
        super::lookup(&[("hdrfilm", ())], node, "film")?;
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

pub(crate) fn sampler(b: &mut Builder, node: &Node) -> Result<SamplerSettings, SceneError> {
    let p = Props::new(node);
    let s = SamplerSettings::from_props(&p, &mut b.warnings)?;
    p.finish(&[], &mut b.warnings)?;
    Ok(s)
}

#[cfg(test)]
mod tests {

    use crate::loader::load_test_scene as load;

    /// A top-level `<sampler>` is built (so its errors are reported) and
    /// ignored, as Mitsuba 3.9.1 does (measured: a top-level stratified
    /// sampler of 9 spp leaves the sensor's default independent 4 spp).
    #[test]
    fn a_top_level_sampler_is_checked_and_ignored() {
        let l = load(
            "<sampler type=\"stratified\"><integer name=\"sample_count\" value=\"9\"/></sampler>",
        )
        .unwrap();
        assert_eq!(l.scene.sampler.spp, 4);
        assert_eq!(
            l.scene.sampler.kind,
            crate::sampler::SamplerKind::Independent
        );
        assert_eq!(l.warnings.len(), 1);
        let w = l.warnings[0].to_string();
        assert!(w.contains("test.xml:3:1") && w.contains("ignored"), "{w}");
        let e =
            load("<sampler type=\"independent\"><integer name=\"bogus\" value=\"1\"/></sampler>")
                .err()
                .expect("an unknown parameter");
        assert!(e.to_string().contains("bogus"), "{e}");
    }

    /// A top-level `<film>` and `<rfilter>` are built (so their errors are
    /// reported) and ignored, as Mitsuba 3.9.1 does (measured with its
    /// `scalar_rgb`: a top-level 13×9 `hdrfilm` and a `box` rfilter left
    /// the sensor's default 768×576 film and gaussian filter).
    #[test]
    fn a_top_level_film_and_rfilter_are_checked_and_ignored() {
        let l = load(
            "<film type=\"hdrfilm\"><integer name=\"width\" value=\"13\"/><integer name=\"height\" value=\"9\"/></film><rfilter type=\"box\" id=\"bx\"/>",
        )
        .unwrap();
        assert_eq!((l.scene.film.width, l.scene.film.height), (4, 4));
        assert!(!matches!(
            l.scene.film.filter,
            crate::film::Filter::Box { .. }
        ));
        assert_eq!(l.warnings.len(), 2, "{:?}", l.warnings);
        assert!(
            l.warnings[0].message.contains("ignored"),
            "{}",
            l.warnings[0]
        );
        assert!(l.warnings[1].message.contains("bx"), "{}", l.warnings[1]);
        for bad in [
            "<film type=\"hdrfilm\"><integer name=\"widht\" value=\"13\"/></film>",
            "<rfilter type=\"boxx\"/>",
        ] {
            let e = load(bad).err().expect("an error").to_string();
            assert!(
                e.contains("test.xml:3:") && (e.contains("widht") || e.contains("boxx")),
                "{e}"
            );
        }
    }
}
