//! Volumetric path tracer (Mitsuba `volpath`): unidirectional path tracing
//! through participating media ([`crate::medium`]) and surfaces, with
//! next-event estimation at surface and medium scattering events, multiple
//! importance sampling (power heuristic) of emitter sampling against BSDF
//! and phase-function sampling, and Russian roulette. It follows Mitsuba
//! 3.9.1's `volpath.cpp` estimator, event for event, with two unbiased
//! changes that lower the noise (the same image in expectation):
//!
//! * free flights use spectral MIS over the three channels instead of one
//!   channel per path ([`crate::medium::homogeneous`]);
//! * shadow rays carry the exact transmittance `exp(−σ_t d)` of each medium
//!   they cross instead of Mitsuba's 0-or-1 delta-tracking estimate of it.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `max_depth` | integer | −1 (∞) | longest path, in scattering events + 1: 1 = emitters seen directly, 2 = direct light |
//! | `rr_depth` | integer | 5 | Russian roulette once more than this many scattering events happened |
//! | `hide_emitters` | boolean | false | camera rays pass through area lights and see black background |
//!
//! ## The estimator
//!
//! * **Media.** A ray travels in a medium: the sensor's at first, then the
//!   one each crossed boundary leads into
//!   ([`crate::scene::Scene::target_medium`]). Along a segment in a medium a
//!   free-flight distance is sampled; if it ends before the next surface, the
//!   ray scatters there: the phase function is sampled for the new
//!   direction (its weight is 1) and, when the medium's `sample_emitters` is
//!   true, an emitter is sampled as well.
//! * **Surfaces.** At a surface the BSDF is sampled, and an emitter when the
//!   BSDF has a smooth lobe. A sample that continues the ray unchanged
//!   (a `null` BSDF, index-matched boundaries, the holes of a mask or a
//!   fabric: [`crate::bsdf::null_transmission`]) is not a scattering event:
//!   it does not count toward `max_depth`, and the path keeps its last real
//!   event for MIS.
//! * **Shadow rays** pass through every surface with a null transmission,
//!   multiplied by it and by the transmittance of the media between (the
//!   medium changes at each boundary as for the path itself), at most
//!   [`MAX_CROSSINGS`] surfaces.
//! * **MIS.** An emitter found by BSDF or phase sampling is weighted against
//!   the emitter sample of the last real event (power heuristic, the
//!   density of that sample seen from that event's position), with weight 1
//!   on camera rays, after delta lobes and after events whose medium does
//!   not sample emitters, as Mitsuba's `volpath`.
//! * **Depth.** `max_depth` counts real events (surface and medium), as in
//!   Mitsuba: an emitter seen after `k` events counts when `k < max_depth`.
//!   Up to [`MAX_CROSSINGS`] straight-through crossings in a row are
//!   followed (Mitsuba follows any number).
//!
//! Mitsuba's `volpathmis` (spectral MIS over the whole path) is loaded as
//! this integrator: both are unbiased, so they render the same image in
//! expectation. A scene with media rendered by `path` or `direct` renders
//! as if there were none (Mitsuba's `path` ignores media too).
//!
//! References: W. Jakob et al., Mitsuba 3 `src/integrators/volpath.cpp`;
//! E. Veach, "Robust Monte Carlo Methods for Light Transport Simulation",
//! PhD thesis, Stanford 1997, eq. 9.13 (power heuristic); J. Novák et al.,
//! "Monte Carlo Methods for Volumetric Light Transport Simulation",
//! Eurographics STAR 2018.
//!
//! ```xml
//! <integrator type="volpath"><integer name="max_depth" value="32"/></integrator>
//! ```

use super::{
    depths, environment_direction_sample, hit_direction_sample, mis_weight, russian_roulette,
    surface_bsdf,
};
use crate::bsdf::null_transmission::is_straight_through;
use crate::bsdf::BsdfFlags;
use crate::emitter::{DirectionSample, Light};
use crate::error::SceneError;
use crate::geometry::ray::SHADOW_EPSILON;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Rgb;
use crate::phase::Phase;
use crate::sampler::Sampler;
use crate::scene::Scene;
use crate::xml::Props;
use glam::Vec3;

/// The most surfaces a shadow ray passes through, and the most
/// straight-through crossings a path follows in a row.
pub const MAX_CROSSINGS: u32 = 256;

/// Volumetric path tracer settings.
#[derive(Clone, Debug)]
pub struct VolPath {
    /// Maximum number of scattering events + 1 (`u32::MAX` for unbounded).
    pub max_depth: u32,
    /// Russian roulette once more than this many events happened.
    pub rr_depth: u32,
    /// Hide directly visible emitters.
    pub hide_emitters: bool,
}

/// The state of the path at its last real scattering event, for MIS.
struct LastEvent {
    /// Where it happened.
    p: Vec3,
    /// The density of the direction it sampled.
    pdf: f32,
    /// Whether an emitter reached from it counts in full (camera ray, delta
    /// lobe, or a medium event without emitter sampling).
    count_direct: bool,
}

impl VolPath {
    /// `<integrator type="volpath">` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let (max_depth, rr_depth) = depths(p)?;
        Ok(VolPath {
            max_depth,
            rr_depth,
            hide_emitters: p.bool("hide_emitters", false)?,
        })
    }

    /// Radiance along `ray`.
    pub fn li(&self, scene: &Scene, ray: Ray, sampler: &mut impl Sampler) -> Rgb {
        if self.max_depth == 0 {
            return Rgb::ZERO;
        }
        let mut ray = ray;
        let mut medium = scene.camera_medium;
        let mut throughput = Rgb::ONE;
        let mut result = Rgb::ZERO;
        let mut eta = 1.0f32;
        let mut depth = 0u32;
        let mut crossings = 0u32;
        let mut last = LastEvent {
            p: ray.o,
            pdf: 1.0,
            count_direct: true,
        };
        loop {
            // The next surface; in a medium, a free-flight distance is
            // sampled first and the surface looked for only up to it (a
            // short query in a dense medium), as Mitsuba does for
            // homogeneous media.
            let mut flight = None;
            let hit = match medium {
                Some(m) => {
                    let med = &scene.media[m as usize];
                    let t = med.sample_distance(sampler.next_1d());
                    let mut short = ray;
                    short.tmax = t.min(ray.tmax);
                    let hit = scene.accel.intersect(&scene.shapes, &short);
                    let scattered = hit.is_none() && t < ray.tmax;
                    let end = hit.map_or(if scattered { t } else { ray.tmax }, |h| h.t);
                    throughput *= med.free_flight_weight(end, scattered);
                    if !(throughput.max_element() > 0.0) {
                        break;
                    }
                    if scattered {
                        flight = Some((med, t));
                    }
                    hit
                }
                None => scene.accel.intersect(&scene.shapes, &ray),
            };
            if let Some((med, t)) = flight {
                depth += 1;
                if depth >= self.max_depth {
                    break;
                }
                let p = ray.at(t);
                let wo = -ray.d;
                let phase = med.phase();
                if med.sample_emitters() {
                    if let Some((ds, weight)) = scene.sample_emitter(p, sampler.next_2d()) {
                        let shadow = Ray {
                            o: p,
                            d: ds.d,
                            tmax: ds.dist * (1.0 - SHADOW_EPSILON),
                        };
                        let tr = transmittance(scene, shadow, medium);
                        if tr.max_element() > 0.0 {
                            let ph = phase.eval(wo, ds.d);
                            let w = if ds.delta {
                                1.0
                            } else {
                                mis_weight(ds.pdf, ph)
                            };
                            result += throughput * weight * tr * (ph * w);
                        }
                    }
                }
                let ps = phase.sample(wo, sampler.next_2d());
                if !(ps.pdf > 0.0) {
                    break;
                }
                last = LastEvent {
                    p,
                    pdf: ps.pdf,
                    count_direct: !med.sample_emitters(),
                };
                crossings = 0;
                ray = Ray::new(p, ps.wi);
                if !russian_roulette(&mut throughput, eta, depth > self.rr_depth, sampler) {
                    break;
                }
                continue;
            }
            let Some(h) = hit else {
                // Escaped: the environment.
                if let Some(env) = scene.environment {
                    let em = &scene.emitters[env as usize];
                    if !(self.hide_emitters && depth == 0) {
                        let le = em.eval_environment(ray.d);
                        let w = if last.count_direct {
                            1.0
                        } else {
                            let ds = environment_direction_sample(last.p, ray.d);
                            mis_weight(last.pdf, scene.pdf_emitter_direction(em, last.p, &ds))
                        };
                        result += throughput * le * w;
                    }
                }
                break;
            };
            // The surface is reached: its full interaction (a flight that
            // scatters before it needs only the distance).
            let si = scene.shapes[h.shape as usize].interaction(&ray, h.t, h.prim, h.bary, h.shape);
            let emitter = scene.emitter_of(&si);
            if self.hide_emitters && depth == 0 && emitter.is_some() {
                // Camera rays pass through area lights (Mitsuba's skip_area_emitters).
                crossings += 1;
                if crossings > MAX_CROSSINGS {
                    break;
                }
                medium = scene.target_medium(&si, ray.d, medium);
                ray = si.spawn_ray(ray.d);
                continue;
            }
            // Emission found by the previous sample.
            if let Some(em) = emitter {
                let le = em.eval_surface(&si, -ray.d);
                if le != Rgb::ZERO {
                    let w = if last.count_direct {
                        1.0
                    } else {
                        let ds = hit_direction_sample(last.p, &si);
                        mis_weight(last.pdf, scene.pdf_emitter_direction(em, last.p, &ds))
                    };
                    result += throughput * le * w;
                }
            }
            let wo = -ray.d;
            let bsdf = surface_bsdf(scene, &si, wo, sampler);
            // Emitter sampling.
            if depth + 1 < self.max_depth && bsdf.flags().has(BsdfFlags::SMOOTH) {
                if let Some((ds, weight)) = scene.sample_emitter(si.p, sampler.next_2d()) {
                    let tr = surface_shadow(scene, &si, &ds, medium);
                    if tr.max_element() > 0.0 {
                        let (f, pdf) = bsdf.eval_pdf(wo, ds.d);
                        let w = if ds.delta {
                            1.0
                        } else {
                            mis_weight(ds.pdf, pdf)
                        };
                        result += throughput * f * weight * tr * w;
                    }
                }
            }
            // BSDF sampling.
            let u1 = sampler.next_1d();
            let u2 = sampler.next_2d();
            let Some(bs) = bsdf.sample(wo, u1, u2) else {
                break;
            };
            throughput *= bs.weight;
            eta *= bs.eta;
            if is_straight_through(&bs) {
                crossings += 1;
                if crossings > MAX_CROSSINGS {
                    break;
                }
            } else {
                depth += 1;
                if depth >= self.max_depth {
                    break;
                }
                crossings = 0;
                last = LastEvent {
                    p: si.p,
                    pdf: bs.pdf,
                    count_direct: bs.lobe.has(BsdfFlags::DELTA),
                };
            }
            medium = scene.target_medium(&si, bs.wi, medium);
            ray = si.spawn_ray(bs.wi);
            if !russian_roulette(&mut throughput, eta, depth > self.rr_depth, sampler) {
                break;
            }
        }
        if result.is_finite() {
            result
        } else {
            Rgb::ZERO
        }
    }
}

/// The transmittance of a shadow ray leaving the surface hit `si` toward
/// the emitter sample `ds`, in the medium it enters there.
fn surface_shadow(
    scene: &Scene,
    si: &SurfaceInteraction,
    ds: &DirectionSample,
    medium: Option<u32>,
) -> Rgb {
    let shadow = if ds.dist.is_finite() {
        si.spawn_ray_to(ds.p)
    } else {
        si.spawn_ray(ds.d)
    };
    transmittance(scene, shadow, scene.target_medium(si, ds.d, medium))
}

/// The transmittance of the segment `ray` (to `ray.tmax`) that starts in
/// `medium`: the product of the media's transmittances and the surfaces'
/// null transmissions along it, 0 at an opaque surface or after
/// [`MAX_CROSSINGS`] surfaces.
pub fn transmittance(scene: &Scene, mut ray: Ray, mut medium: Option<u32>) -> Rgb {
    if scene.media.is_empty() {
        return scene.transmittance(&ray, MAX_CROSSINGS);
    }
    let mut tr = Rgb::ONE;
    for _ in 0..=MAX_CROSSINGS {
        let hit = scene.intersect(&ray);
        if let Some(m) = medium {
            tr *= scene.media[m as usize].transmittance(hit.map_or(ray.tmax, |h| h.t));
        }
        let Some(si) = hit else {
            return tr;
        };
        let m = scene.shape_info[si.shape as usize].material as usize;
        if !scene.passes[m] {
            return Rgb::ZERO;
        }
        tr *= scene.materials[m]
            .bsdf(&si, -ray.d)
            .null_transmission(-ray.d);
        if !(tr.max_element() > 0.0) {
            return Rgb::ZERO;
        }
        medium = scene.target_medium(&si, ray.d, medium);
        let rest = ray.tmax - si.t;
        ray = si.spawn_ray(ray.d);
        ray.tmax = rest;
    }
    Rgb::ZERO
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loader::load_scene_str;
    use crate::sampler::{Independent, Sampler};

    fn scene(xml: &str) -> Scene {
        load_scene_str(xml, std::path::Path::new("volpath_test.xml"), &[])
            .unwrap_or_else(|e| panic!("{e}"))
            .scene
    }

    fn wrap(integrator: &str, body: &str) -> String {
        format!(
            r#"<scene version="3.0.0">{integrator}
<sensor type="perspective"><transform name="to_world"><lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/></transform>
<film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
{body}</scene>"#
        )
    }

    /// The mean and standard error of `li` along `ray` over `n` samples.
    fn estimate(s: &Scene, ray: Ray, n: u32) -> (Rgb, Rgb) {
        let mut sampler = Independent::new(17);
        let (mut sum, mut sum2) = (Rgb::ZERO, Rgb::ZERO);
        for i in 0..n {
            sampler.start(0, i);
            let v = s.integrator.li(s, ray, &mut sampler);
            sum += v;
            sum2 += v * v;
        }
        let mean = sum / n as f32;
        let var = (sum2 / n as f32 - mean * mean).max(Rgb::ZERO);
        (mean, (var / n as f32).powf(0.5))
    }

    /// White furnace: inside a sphere of non-absorbing medium (albedo 1)
    /// bounded by a null surface under a constant environment of radiance
    /// 1, every path ends on the environment with weight 1 (energy is
    /// conserved by the phase function and the free flights): the exact
    /// answer is 1 for any σ_t, g, and colour of σ_t.
    #[test]
    fn furnace_in_a_scattering_sphere_is_one() {
        for (sigma, phase) in [
            (
                "<float name=\"sigma_t\" value=\"3\"/>",
                "<phase type=\"isotropic\"/>",
            ),
            (
                "<rgb name=\"sigma_t\" value=\"1, 0.2, 0.6\"/><float name=\"scale\" value=\"4\"/>",
                "<phase type=\"hg\"><float name=\"g\" value=\"0.7\"/></phase>",
            ),
        ] {
            let s = scene(&wrap(
                r#"<integrator type="volpath"/>"#,
                &format!(
                    r#"<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
<shape type="sphere"><float name="radius" value="1"/><point name="center" x="0" y="0" z="3"/><bsdf type="null"/>
<medium type="homogeneous" name="interior">{sigma}<float name="albedo" value="1"/>{phase}</medium></shape>"#
                ),
            ));
            let (mean, se) = estimate(&s, Ray::new(Vec3::ZERO, Vec3::Z), 20_000);
            for c in 0..3 {
                assert!(
                    (mean[c] - 1.0).abs() < 1e-3 + 4.0 * se[c],
                    "{sigma}: {mean} ± {se}"
                );
            }
        }
    }

    /// Single scattering toward nothing, absorption only: an absorbing slab
    /// (albedo 0) of optical depth τ between the camera and a constant
    /// environment leaves `exp(−τ)` per channel (Beer–Lambert), here
    /// through a cube of side 2 with σ_t = (0.5, 1, 2).
    #[test]
    fn absorbing_cube_transmits_beer_lambert() {
        let s = scene(&wrap(
            r#"<integrator type="volpath"/>"#,
            r#"<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
<shape type="cube"><transform name="to_world"><translate z="4"/></transform><bsdf type="null"/>
<medium type="homogeneous" name="interior"><rgb name="sigma_t" value="0.25, 0.5, 1"/><float name="scale" value="2"/><float name="albedo" value="0"/></medium></shape>"#,
        ));
        let (mean, se) = estimate(&s, Ray::new(Vec3::ZERO, Vec3::Z), 20_000);
        let expect = Rgb::new((-1.0f32).exp(), (-2.0f32).exp(), (-4.0f32).exp());
        for c in 0..3 {
            assert!(
                (mean[c] - expect[c]).abs() < 1e-4 + 4.0 * se[c],
                "{mean} ± {se} vs {expect}"
            );
        }
        // The shadow-ray transmittance, in closed form too.
        let tr = transmittance(&s, Ray::new(Vec3::ZERO, Vec3::Z), None);
        // (the ray offsets at the two crossings shorten the path by ~1e-3)
        assert!((tr - expect).abs().max_element() < 1e-3, "{tr}");
    }

    /// Single scattering, analytic: a camera inside an infinite medium
    /// (σ_t = 1, albedo a, isotropic) looks at a point light at distance
    /// D behind nothing; with max_depth = 2 only one scattering event is
    /// allowed. Along the camera ray, the single-scattered radiance is
    /// `∫0^∞ a σ_t e^{−σ_t t} (1/4π) I e^{−σ_t r(t)} / r(t)² dt` with the
    /// light off the ray at perpendicular distance h (independent
    /// quadrature here).
    #[test]
    fn single_scattering_matches_quadrature() {
        let (a, h, intensity) = (0.8f32, 0.5f32, 10.0f32);
        let s = scene(&wrap(
            r#"<integrator type="volpath"><integer name="max_depth" value="2"/></integrator>"#,
            &format!(r#"<medium type="homogeneous" id="fog"><float name="sigma_t" value="1"/><float name="albedo" value="{a}"/></medium>
<emitter type="point"><point name="position" x="{h}" y="0" z="1"/><rgb name="intensity" value="{intensity}"/></emitter>"#),
        )
        .replace(
            "<film type",
            "<ref id=\"fog\"/><film type",
        ));
        assert_eq!(s.camera_medium, Some(0));
        let (mean, se) = estimate(&s, Ray::new(Vec3::ZERO, Vec3::Z), 40_000);
        // Quadrature over t (midpoint rule, fine near the light's closest point).
        let mut expect = 0.0f64;
        let (n, t_end) = (2_000_000, 40.0f64);
        let dt = t_end / n as f64;
        for i in 0..n {
            let t = (i as f64 + 0.5) * dt;
            let r2 = (t - 1.0) * (t - 1.0) + (h as f64).powi(2);
            let r = r2.sqrt();
            expect += a as f64 * (-t).exp() / (4.0 * std::f64::consts::PI)
                * intensity as f64
                * (-r).exp()
                / r2
                * dt;
        }
        for c in 0..3 {
            assert!(
                (mean[c] as f64 - expect).abs() < 2e-3 * expect + 4.0 * se[c] as f64,
                "{mean} ± {se} vs {expect}"
            );
        }
    }

    /// Scenes with media under `path` ignore the media (Mitsuba's `path`).
    #[test]
    fn path_ignores_media() {
        let body = r#"<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
<shape type="cube"><transform name="to_world"><translate z="4"/></transform><bsdf type="null"/>
<medium type="homogeneous" name="interior"><float name="sigma_t" value="5"/></medium></shape>"#;
        let s = scene(&wrap(r#"<integrator type="path"/>"#, body));
        let (mean, _) = estimate(&s, Ray::new(Vec3::ZERO, Vec3::Z), 100);
        assert!((mean - Rgb::ONE).abs().max_element() < 1e-6, "{mean}");
    }

    /// A shape's media, a sensor's and top-level ones resolve to shared indices.
    #[test]
    fn media_are_shared_through_references() {
        let s = scene(&wrap(
            r#"<integrator type="volpathmis"/>"#,
            r#"<medium type="homogeneous" id="a"/>
<shape type="sphere"><bsdf type="null"/><ref name="exterior" id="a"/><medium type="homogeneous" name="interior"><phase type="hg"/></medium></shape>
<shape type="sphere"><point name="center" x="3" y="0" z="0"/><ref name="interior" id="a"/></shape>"#,
        ));
        assert_eq!(s.media.len(), 2);
        // Built in document order of first use: shape 0's interior, then "a".
        assert_eq!(
            (s.shape_info[0].interior, s.shape_info[0].exterior),
            (Some(0), Some(1))
        );
        assert_eq!(
            (s.shape_info[1].interior, s.shape_info[1].exterior),
            (Some(1), None)
        );
        assert!(matches!(s.integrator, super::super::Integrator::VolPath(_)));
    }
}
