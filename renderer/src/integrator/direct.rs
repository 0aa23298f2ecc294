//! Direct illumination (Mitsuba `direct`): `emitter_samples` emitter samples
//! and `bsdf_samples` BSDF samples per shading point, combined with the power
//! heuristic on sample-count-weighted densities (Mitsuba's `direct.cpp`).
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `shading_samples` | integer | 1 | sets both counts below |
//! | `emitter_samples` | integer | `shading_samples` | emitter samples per hit |
//! | `bsdf_samples` | integer | `shading_samples` | BSDF samples per hit |
//! | `hide_emitters` | boolean | false | camera rays pass through area lights |
//! | `shadow_crossings` | integer | 16 | surfaces a shadow ray may pass through (0: every surface occludes, as Mitsuba's `direct`) |
//!
//! Shadow rays pass through surfaces with a straight-through lobe, attenuated
//! by its null transmission ([`crate::bsdf::null_transmission`]), as in
//! [`super::path`]; a BSDF sample's ray crosses the same surfaces with the
//! same attenuation before it looks for an emitter, so the two strategies
//! reach the same paths and MIS counts each once. Mitsuba 3.9.1's `direct`
//! stops both at the first surface: light behind a cloth, a mask or a null
//! surface is black there (`shadow_crossings = 0` renders that way).
//!
//! ```xml
//! <integrator type="direct"><integer name="emitter_samples" value="4"/></integrator>
//! ```

use super::{
    environment_direction_sample, hit_direction_sample, mis_weight, shadow_crossings,
    skip_area_emitters, surface_bsdf,
};
use crate::bsdf::BsdfFlags;
use crate::emitter::Light;
use crate::error::SceneError;
use crate::geometry::Ray;
use crate::math::Rgb;
use crate::sampler::Sampler;
use crate::scene::Scene;
use crate::xml::Props;

/// Direct illumination settings.
#[derive(Clone, Debug)]
pub struct Direct {
    /// Emitter samples per shading point.
    pub emitter_samples: u32,
    /// BSDF samples per shading point.
    pub bsdf_samples: u32,
    /// Hide directly visible emitters.
    pub hide_emitters: bool,
    /// Most surfaces a shadow ray passes through (0: all occlude).
    pub shadow_crossings: u32,
}

/// A sample count: an integer in 0..=u32::MAX.
fn count(p: &Props, name: &str, default: i64) -> Result<u32, SceneError> {
    let v = p.int(name, default)?;
    if v < 0 || v > u32::MAX as i64 {
        return Err(SceneError::bad_value(
            p.loc_of(name),
            name,
            v.to_string(),
            "a non-negative integer",
        ));
    }
    Ok(v as u32)
}

impl Direct {
    /// `<integrator type="direct">` (parameters in the table above).
    pub(crate) fn from_props(p: &Props) -> Result<Self, SceneError> {
        let node = p.node();
        if p.has("shading_samples") && (p.has("emitter_samples") || p.has("bsdf_samples")) {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "give either shading_samples or emitter_samples/bsdf_samples, not both",
            ));
        }
        let shading = count(p, "shading_samples", 1)?;
        let e = count(p, "emitter_samples", shading as i64)?;
        let s = count(p, "bsdf_samples", shading as i64)?;
        if e + s == 0 {
            return Err(SceneError::invalid(
                node.loc.clone(),
                "direct needs at least one emitter or BSDF sample",
            ));
        }
        Ok(Direct {
            emitter_samples: e,
            bsdf_samples: s,
            hide_emitters: p.bool("hide_emitters", false)?,
            shadow_crossings: shadow_crossings(p)?,
        })
    }

    /// Radiance along `ray`.
    pub fn li(&self, scene: &Scene, ray: Ray, sampler: &mut impl Sampler) -> Rgb {
        let sum = (self.emitter_samples + self.bsdf_samples) as f32;
        let frac_lum = self.emitter_samples as f32 / sum;
        let frac_bsdf = self.bsdf_samples as f32 / sum;
        let mut result = Rgb::ZERO;
        let hit = if self.hide_emitters {
            skip_area_emitters(scene, ray)
        } else {
            scene.intersect(&ray)
        };
        let Some(si) = hit else {
            if !self.hide_emitters {
                if let Some(env) = scene.environment {
                    result += scene.emitters[env as usize].eval_environment(ray.d);
                }
            }
            return result;
        };
        let wo = -ray.d;
        if !self.hide_emitters {
            if let Some(em) = scene.emitter_of(&si) {
                result += em.eval_surface(&si, wo);
            }
        }
        let bsdf = surface_bsdf(scene, &si, wo, sampler);
        if bsdf.flags().has(BsdfFlags::SMOOTH) {
            for _ in 0..self.emitter_samples {
                if let Some((ds, em_weight)) =
                    scene.sample_emitter_direction(&si, sampler.next_2d(), self.shadow_crossings)
                {
                    let (f, pdf) = bsdf.eval_pdf(wo, ds.d);
                    let w = if ds.delta {
                        1.0
                    } else {
                        mis_weight(ds.pdf * frac_lum, pdf * frac_bsdf) / self.emitter_samples as f32
                    };
                    result += f * em_weight * w;
                }
            }
        }
        for _ in 0..self.bsdf_samples {
            let u1 = sampler.next_1d();
            let u2 = sampler.next_2d();
            let Some(bs) = bsdf.sample(wo, u1, u2) else {
                continue;
            };
            if bs.weight == Rgb::ZERO {
                continue;
            }
            let delta = bs.lobe.has(BsdfFlags::DELTA);
            let mut ray2 = si.spawn_ray(bs.wi);
            let mut weight = bs.weight / self.bsdf_samples as f32;
            // Along the sampled direction, every emitter met, through the
            // surfaces an emitter sample's shadow ray would pass.
            for crossings in 0..=self.shadow_crossings {
                let Some(hit) = scene.intersect(&ray2) else {
                    if let Some(env) = scene.environment {
                        let em = &scene.emitters[env as usize];
                        let le = em.eval_environment(ray2.d);
                        let ds = environment_direction_sample(si.p, ray2.d);
                        let em_pdf = if delta {
                            0.0
                        } else {
                            scene.pdf_emitter_direction(em, si.p, &ds)
                        };
                        result += weight * le * mis_weight(bs.pdf * frac_bsdf, em_pdf * frac_lum);
                    }
                    break;
                };
                if let Some(em) = scene.emitter_of(&hit) {
                    let le = em.eval_surface(&hit, -ray2.d);
                    let em_pdf = if delta {
                        0.0
                    } else {
                        scene.pdf_emitter_direction(em, si.p, &hit_direction_sample(si.p, &hit))
                    };
                    result += weight * le * mis_weight(bs.pdf * frac_bsdf, em_pdf * frac_lum);
                }
                let m = scene.shape_info[hit.shape as usize].material as usize;
                if crossings == self.shadow_crossings || !scene.passes[m] {
                    break;
                }
                weight *= scene.materials[m].null_transmission(&hit, -ray2.d);
                if !(weight.max_element() > 0.0) {
                    break;
                }
                ray2 = hit.spawn_ray(ray2.d);
            }
        }
        if result.is_finite() {
            result
        } else {
            Rgb::ZERO
        }
    }
}
