//! Unidirectional path tracer (Mitsuba `path`), with next-event estimation
//! and multiple importance sampling (power heuristic) of emitter and BSDF
//! sampling, and Russian roulette. Mirrors Mitsuba 3's `path.cpp` loop.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `max_depth` | integer | −1 (∞) | longest path, in segments: 1 = emitters seen directly, 2 = direct light |
//! | `rr_depth` | integer | 5 | depth from which Russian roulette starts |
//! | `hide_emitters` | boolean | false | camera rays pass through area lights and see black background |
//! | `shadow_crossings` | integer | 16 | surfaces a shadow ray may pass through (0: every surface occludes, as Mitsuba's `path`) |
//!
//! ## Shadow rays through cloth, masks and null surfaces
//!
//! A shadow ray passes through a surface with a straight-through lobe (a
//! fabric's holes and unscattered transmission, `mask`, `null`,
//! `thindielectric`) and is attenuated by its null transmission for the
//! ray's direction ([`crate::bsdf::null_transmission`]), through at most
//! `shadow_crossings` surfaces and no more than the depth left (each
//! crossing counts as a bounce, as a BSDF-sampled crossing does). This is
//! how Mitsuba's `volpath` treats null interfaces, with one difference:
//! crossings count toward `max_depth` here, as in Mitsuba's `path`. A
//! BSDF-sampled crossing is not a scattering vertex: the path keeps the last
//! real vertex, and an emitter reached through crossings is weighted by MIS
//! against that vertex's emitter sample (weight 1 when that sample could
//! not have reached it), so each path is counted once.
//!
//! Mitsuba 3.9.1's `path` treats every surface as an occluder of shadow
//! rays: behind a cloth, a mask or a null surface, light from area and
//! environment emitters arrives only through BSDF sampling (the same
//! expectation, more noise: the reference scenes `null_bsdf`,
//! `nested_wrappers`, `normalmap` and `glass` agree with it), and light from
//! point, spot and directional emitters not at all (a sunlit curtain casts a
//! black shadow there). `shadow_crossings = 0` renders as Mitsuba's `path`.
//!
//! ```xml
//! <integrator type="path"><integer name="max_depth" value="8"/></integrator>
//! ```

use super::{
    depths, environment_direction_sample, hit_direction_sample, mis_weight, russian_roulette,
    shadow_crossings, skip_area_emitters, surface_bsdf,
};
use crate::bsdf::null_transmission::is_straight_through;
use crate::bsdf::BsdfFlags;
use crate::emitter::Light;
use crate::error::SceneError;
use crate::geometry::Ray;
use crate::math::Rgb;
use crate::sampler::Sampler;
use crate::scene::Scene;
use crate::xml::Props;

/// Path tracer settings.
#[derive(Clone, Debug)]
pub struct Path {
    /// Maximum number of segments (`u32::MAX` for unbounded).
    pub max_depth: u32,
    /// Depth at which Russian roulette starts.
    pub rr_depth: u32,
    /// Hide directly visible emitters.
    pub hide_emitters: bool,
    /// Most surfaces a shadow ray passes through (0: all occlude).
    pub shadow_crossings: u32,
}

impl Path {
    /// `<integrator type="path">` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let (max_depth, rr_depth) = depths(p)?;
        Ok(Path {
            max_depth,
            rr_depth,
            hide_emitters: p.bool("hide_emitters", false)?,
            shadow_crossings: shadow_crossings(p)?,
        })
    }

    /// Radiance along `ray`.
    pub fn li(&self, scene: &Scene, ray: Ray, sampler: &mut impl Sampler) -> Rgb {
        if self.max_depth == 0 {
            return Rgb::ZERO;
        }
        let mut ray = ray;
        let mut throughput = Rgb::ONE;
        let mut result = Rgb::ZERO;
        let mut eta = 1.0f32;
        let mut depth = 0u32;
        // The last scattering vertex (straight-through crossings are not
        // vertices), its BSDF pdf, whether it sampled a delta lobe, how many
        // crossings its emitter sample could pass, and the crossings since.
        let mut prev: Option<crate::geometry::SurfaceInteraction> = None;
        let mut prev_pdf = 1.0f32;
        let mut prev_delta = true;
        let mut prev_reach = 0u32;
        let mut crossings = 0u32;
        let mut hit = if self.hide_emitters {
            skip_area_emitters(scene, ray)
        } else {
            scene.intersect(&ray)
        };
        if self.hide_emitters && hit.is_none() {
            return Rgb::ZERO;
        }
        loop {
            // Emission found by the previous BSDF sample (or the camera ray).
            match &hit {
                Some(si) => {
                    if let Some(em) = scene.emitter_of(si) {
                        let le = em.eval_surface(si, -ray.d);
                        if le != Rgb::ZERO {
                            let w = match (&prev, prev_delta) {
                                (Some(p), false) if crossings <= prev_reach => {
                                    let ds = hit_direction_sample(p.p, si);
                                    mis_weight(prev_pdf, scene.pdf_emitter_direction(em, p.p, &ds))
                                }
                                _ => 1.0,
                            };
                            result += throughput * le * w;
                        }
                    }
                }
                None => {
                    if let Some(env) = scene.environment {
                        let em = &scene.emitters[env as usize];
                        let le = em.eval_environment(ray.d);
                        let w = match (&prev, prev_delta) {
                            (Some(p), false) if crossings <= prev_reach => {
                                let ds = environment_direction_sample(p.p, ray.d);
                                mis_weight(prev_pdf, scene.pdf_emitter_direction(em, p.p, &ds))
                            }
                            _ => 1.0,
                        };
                        result += throughput * le * w;
                    }
                    break;
                }
            }
            let Some(si) = hit else { break };
            if depth + 1 >= self.max_depth {
                break;
            }
            let wo = -ray.d;
            let bsdf = surface_bsdf(scene, &si, wo, sampler);
            // Emitter sampling, through at most as many surfaces as depth is left.
            let reach = self
                .shadow_crossings
                .min(self.max_depth.saturating_sub(depth + 2));
            if bsdf.flags().has(BsdfFlags::SMOOTH) {
                if let Some((ds, em_weight)) =
                    scene.sample_emitter_direction(&si, sampler.next_2d(), reach)
                {
                    let (f, pdf) = bsdf.eval_pdf(wo, ds.d);
                    let w = if ds.delta {
                        1.0
                    } else {
                        mis_weight(ds.pdf, pdf)
                    };
                    result += throughput * f * em_weight * w;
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
            if prev.is_some() && is_straight_through(&bs) {
                crossings += 1;
            } else {
                prev_pdf = bs.pdf;
                prev_delta = bs.lobe.has(BsdfFlags::DELTA);
                prev_reach = reach;
                crossings = 0;
                prev = Some(si);
            }
            ray = si.spawn_ray(bs.wi);
            depth += 1;
            if !russian_roulette(&mut throughput, eta, depth >= self.rr_depth, sampler) {
                break;
            }
            hit = scene.intersect(&ray);
        }
        if result.is_finite() {
            result
        } else {
            Rgb::ZERO
        }
    }
}
