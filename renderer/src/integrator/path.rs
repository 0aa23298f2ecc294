//! Unidirectional path tracer (Mitsuba `path`), with next-event estimation
//! and multiple importance sampling (power heuristic) of emitter and BSDF
//! sampling, and Russian roulette. Mirrors Mitsuba 3's `path.cpp` loop.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `max_depth` | integer | −1 (∞) | longest path, in segments: 1 = emitters seen directly, 2 = direct light |
//! | `rr_depth` | integer | 5 | depth from which Russian roulette starts |
//! | `hide_emitters` | boolean | false | camera rays pass through area lights and see black background |
//!
//! ```xml
//! <integrator type="path"><integer name="max_depth" value="8"/></integrator>
//! ```

use super::{hit_direction_sample, mis_weight, skip_area_emitters};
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
}

impl Path {
    /// `<integrator type="path">` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let max_depth = p.int("max_depth", -1)?;
        if max_depth < -1 {
            return Err(SceneError::bad_value(
                p.loc_of("max_depth"),
                "max_depth",
                max_depth.to_string(),
                "-1 (unbounded) or a depth ≥ 0",
            ));
        }
        let rr = p.int("rr_depth", 5)?;
        if rr <= 0 {
            return Err(SceneError::bad_value(
                p.loc_of("rr_depth"),
                "rr_depth",
                rr.to_string(),
                "a depth > 0",
            ));
        }
        Ok(Path {
            max_depth: if max_depth < 0 {
                u32::MAX
            } else {
                max_depth as u32
            },
            rr_depth: rr as u32,
            hide_emitters: p.bool("hide_emitters", false)?,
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
        let mut prev: Option<crate::geometry::SurfaceInteraction> = None;
        let mut prev_pdf = 1.0f32;
        let mut prev_delta = true;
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
                                (Some(p), false) => {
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
                            (Some(p), false) => {
                                let ds = crate::emitter::DirectionSample {
                                    p: p.p + ray.d,
                                    n: -ray.d,
                                    d: ray.d,
                                    dist: f32::INFINITY,
                                    pdf: 0.0,
                                    delta: false,
                                };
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
            let bsdf = scene.materials[scene.shape_info[si.shape as usize].material as usize]
                .bsdf(&si, wo);
            // Emitter sampling.
            if bsdf.flags().has(BsdfFlags::SMOOTH) {
                if let Some((ds, em_weight)) =
                    scene.sample_emitter_direction(&si, sampler.next_2d())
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
            prev_pdf = bs.pdf;
            prev_delta = bs.lobe.has(BsdfFlags::DELTA);
            ray = si.spawn_ray(bs.wi);
            prev = Some(si);
            depth += 1;
            // Russian roulette.
            let tmax = throughput.max_element();
            if !(tmax > 0.0) {
                break;
            }
            if depth >= self.rr_depth {
                let q = (tmax * eta * eta).min(0.95);
                if sampler.next_1d() >= q {
                    break;
                }
                throughput /= q;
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
