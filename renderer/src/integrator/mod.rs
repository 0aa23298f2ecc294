//! Integrators: estimate the radiance arriving along a camera ray.

pub mod aov;
pub mod direct;
pub mod direct_projective;
pub mod moment;
pub mod path;
pub mod volpath;

pub use direct::Direct;
pub use path::Path;
pub use volpath::VolPath;

use crate::emitter::DirectionSample;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Rgb;
use crate::sampler::Sampler;
use crate::scene::Scene;

/// The closed set of integrators.
#[derive(Clone, Debug)]
pub enum Integrator {
    /// Unidirectional path tracing with NEE and MIS.
    Path(Path),
    /// Direct illumination with MIS.
    Direct(Direct),
    /// Volumetric path tracing (participating media).
    VolPath(VolPath),
}

impl Integrator {
    /// Radiance along `ray`.
    #[inline]
    pub fn li(&self, scene: &Scene, ray: Ray, sampler: &mut impl Sampler) -> Rgb {
        match self {
            Integrator::Path(p) => p.li(scene, ray, sampler),
            Integrator::Direct(d) => d.li(scene, ray, sampler),
            Integrator::VolPath(v) => v.li(scene, ray, sampler),
        }
    }
}

/// Russian roulette (Mitsuba's `path` and `volpath`): a path whose
/// throughput is zero or not a number ends; where `active`, it survives with
/// probability `q = min(max(throughput) · η², 0.95)` and is divided by `q`.
/// Returns whether the path goes on.
#[inline]
pub fn russian_roulette(
    throughput: &mut Rgb,
    eta: f32,
    active: bool,
    sampler: &mut impl Sampler,
) -> bool {
    let tmax = throughput.max_element();
    if !(tmax > 0.0) {
        return false;
    }
    if active {
        let q = (tmax * eta * eta).min(0.95);
        if sampler.next_1d() >= q {
            return false;
        }
        *throughput /= q;
    }
    true
}

/// The BSDF at a surface hit, seen from `wo`: the hit shape's material built
/// there, drawing a per-sample seed from `sampler` only for materials whose
/// `eval` is stochastic (the `walk` of SpongeCake), so the sample streams of
/// other scenes stay as they are.
pub fn surface_bsdf(
    scene: &Scene,
    si: &SurfaceInteraction,
    wo: glam::Vec3,
    sampler: &mut impl Sampler,
) -> crate::bsdf::ShadingBsdf {
    let material = &scene.materials[scene.shape_info[si.shape as usize].material as usize];
    let seed = if material.stochastic() {
        sampler.next_seed()
    } else {
        0
    };
    material.bsdf_seeded(si, wo, seed)
}

/// Power heuristic with β = 2 (Veach 1997, eq. 9.13), 0 when not finite.
#[inline]
pub fn mis_weight(pdf_a: f32, pdf_b: f32) -> f32 {
    let (a, b) = (pdf_a * pdf_a, pdf_b * pdf_b);
    let w = a / (a + b);
    if w.is_finite() {
        w
    } else {
        0.0
    }
}

/// The direction record of a BSDF-sampled hit on an emitter, seen from `from`.
#[inline]
pub fn hit_direction_sample(from: glam::Vec3, hit: &SurfaceInteraction) -> DirectionSample {
    let v = hit.p - from;
    let dist = v.length();
    DirectionSample {
        p: hit.p,
        n: hit.sh_frame.n,
        d: v / dist,
        dist,
        pdf: 0.0,
        delta: false,
    }
}

/// The direction record of a BSDF-sampled ray from `from` along the unit
/// `d` that escapes to the environment: the far point `from + d`, seen head
/// on, at infinite distance (what `pdf_emitter_direction` of an infinite
/// emitter reads; its own samples carry the same fields).
#[inline]
pub fn environment_direction_sample(from: glam::Vec3, d: glam::Vec3) -> DirectionSample {
    DirectionSample {
        p: from + d,
        n: -d,
        d,
        dist: f32::INFINITY,
        pdf: 0.0,
        delta: false,
    }
}

/// `max_depth` (−1 = unbounded, stored as `u32::MAX`; default −1) and
/// `rr_depth` (> 0, default 5) of `path` and `volpath`.
pub(crate) fn depths(p: &crate::xml::Props) -> Result<(u32, u32), crate::error::SceneError> {
    use crate::error::SceneError;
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
    let max_depth = if max_depth < 0 {
        u32::MAX
    } else {
        max_depth.min(u32::MAX as i64 - 1) as u32
    };
    Ok((max_depth, rr.min(u32::MAX as i64) as u32))
}

/// The default `shadow_crossings` of `path` and `direct`.
pub const DEFAULT_SHADOW_CROSSINGS: u32 = 16;

/// `shadow_crossings` of `path` and `direct`: an integer in `0..=2²⁰`.
pub(crate) fn shadow_crossings(p: &crate::xml::Props) -> Result<u32, crate::error::SceneError> {
    let v = p.int("shadow_crossings", DEFAULT_SHADOW_CROSSINGS as i64)?;
    if !(0..=1 << 20).contains(&v) {
        return Err(crate::error::SceneError::bad_value(
            p.loc_of("shadow_crossings"),
            "shadow_crossings",
            v.to_string(),
            "an integer in 0..=1048576",
        ));
    }
    Ok(v as u32)
}

/// Continues a camera ray through area emitters (Mitsuba's
/// `skip_area_emitters`, used by `hide_emitters`).
pub fn skip_area_emitters(scene: &Scene, mut ray: Ray) -> Option<SurfaceInteraction> {
    for _ in 0..64 {
        let si = scene.intersect(&ray)?;
        if scene.emitter_of(&si).is_none() {
            return Some(si);
        }
        ray = si.spawn_ray(ray.d);
    }
    None
}
