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
//! | `emitter_sampling` | string | `one` | emitter samples per vertex: `one` (one emitter chosen uniformly, as Mitsuba's `path`) or `all` (one sample of every emitter) |
//!
//! ## Emitter sampling
//!
//! With `one`, each scattering vertex draws one emitter uniformly and one
//! point on it; its density includes the selection probability `1/n`, and
//! a BSDF-sampled hit on an emitter is weighted against that density.
//! With `all`, each vertex draws one point on every emitter (one shadow
//! ray each) and each emitter's sample is combined by MIS with the BSDF
//! sample against that emitter's own density, without a selection
//! probability: the same expectation, without the variance of choosing the
//! emitter, for `n − 1` more shadow rays per vertex. It pays where a few
//! emitters of similar weight light the scene together, such as cloth
//! under a key light and a sky (`scenes/fabric_basket_3ply_closeup.xml`:
//! measured with `benches/cloth_time_to_error.rs`); with many emitters,
//! keep `one`.
//!
//! `shadow_crossings` and `emitter_sampling` are this renderer's: Mitsuba
//! 3.9.1 refuses a scene that sets either ("unreferenced property in
//! integrator plugin of type path", measured), so a scene meant for both
//! renderers leaves them out (the generated cloth scenes set
//! `emitter_sampling`; their `fabric` material is ours too).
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
//! <integrator type="path">
//!     <integer name="max_depth" value="8"/>
//!     <string name="emitter_sampling" value="all"/>
//! </integrator>
//! ```

use super::{
    depths, environment_direction_sample, hit_direction_sample, mis_weight, russian_roulette,
    shadow_crossings, skip_area_emitters, surface_bsdf,
};
use crate::bsdf::null_transmission::is_straight_through;
use crate::bsdf::BsdfFlags;
use crate::emitter::{DirectionSample, Emitter, Light};
use crate::error::SceneError;
use crate::geometry::{Ray, SurfaceInteraction};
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
    /// How emitters are sampled at a vertex.
    pub emitter_sampling: EmitterSampling,
}

/// `emitter_sampling` of `path` (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum EmitterSampling {
    /// One emitter chosen uniformly per vertex (Mitsuba's `path`).
    #[default]
    One,
    /// One sample of every emitter per vertex.
    All,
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
            emitter_sampling: match p.string("emitter_sampling", "one")?.as_str() {
                "one" => EmitterSampling::One,
                "all" => EmitterSampling::All,
                other => {
                    return Err(SceneError::bad_value(
                        p.loc_of("emitter_sampling"),
                        "emitter_sampling",
                        other.to_string(),
                        "one or all",
                    ))
                }
            },
        })
    }

    /// The density with which this integrator's emitter sampling at `from`
    /// produces the emitter point of `ds` on `em` (selection included).
    #[inline]
    fn emitter_pdf(
        &self,
        scene: &Scene,
        em: &Emitter,
        from: glam::Vec3,
        ds: &DirectionSample,
    ) -> f32 {
        match self.emitter_sampling {
            EmitterSampling::One => scene.pdf_emitter_direction(em, from, ds),
            EmitterSampling::All => em.pdf_direction(&scene.shapes, from, ds),
        }
    }

    /// The emitter samples at `si` (one per vertex, or one per emitter),
    /// each passed to `contribution` with its weight `L/pdf` before any
    /// shadow ray; where the contribution it returns is not zero, it is
    /// multiplied by the shadow ray's transmittance and added to `result`.
    /// A direction the BSDF gives nothing to traces no shadow ray.
    #[inline]
    fn emitter_samples(
        &self,
        scene: &Scene,
        si: &SurfaceInteraction,
        reach: u32,
        sampler: &mut impl Sampler,
        result: &mut Rgb,
        contribution: impl Fn(&DirectionSample, Rgb) -> Rgb,
    ) {
        let mut add = |(ds, w): (DirectionSample, Rgb)| {
            let c = contribution(&ds, w);
            if c.max_element() > 0.0 {
                let t = scene.shadow_transmittance(si, &ds, reach);
                if t.max_element() > 0.0 {
                    *result += c * t;
                }
            }
        };
        match self.emitter_sampling {
            EmitterSampling::One => {
                if let Some(s) = scene.sample_emitter(si.p, sampler.next_2d()) {
                    add(s);
                }
            }
            EmitterSampling::All => {
                for e in 0..scene.emitters.len() {
                    if let Some(s) = scene.sample_emitter_of(e, si.p, sampler.next_2d()) {
                        add(s);
                    }
                }
            }
        }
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
                                    mis_weight(prev_pdf, self.emitter_pdf(scene, em, p.p, &ds))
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
                                mis_weight(prev_pdf, self.emitter_pdf(scene, em, p.p, &ds))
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
                self.emitter_samples(scene, &si, reach, sampler, &mut result, |ds, em_weight| {
                    let (f, pdf) = bsdf.eval_pdf(wo, ds.d);
                    let w = if ds.delta {
                        1.0
                    } else {
                        mis_weight(ds.pdf, pdf)
                    };
                    throughput * f * em_weight * w
                });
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loader::load_scene_str;
    use crate::sampler::Independent;
    use glam::Vec3;

    fn scene(emitter_sampling: &str) -> Result<Scene, SceneError> {
        let xml = format!(
            r#"<scene version="3.0.0">
<integrator type="path"><integer name="max_depth" value="2"/>{emitter_sampling}</integrator>
<sensor type="perspective"><transform name="to_world"><lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/></transform>
<film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
<shape type="rectangle"><transform name="to_world"><scale value="100"/><rotate x="1" angle="180"/><translate z="3"/></transform>
<bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
<shape type="sphere"><point name="center" x="0" y="1" z="2"/><float name="radius" value="0.2"/>
<emitter type="area"><rgb name="radiance" value="50"/></emitter></shape>
</scene>"#
        );
        load_scene_str(&xml, std::path::Path::new("path_test.xml"), &[]).map(|l| l.scene)
    }

    /// The mean and standard error of `li` along `ray` over `n` samples.
    fn estimate(s: &Scene, ray: Ray, n: u32) -> (f32, f32) {
        let mut sampler = Independent::new(23);
        let (mut sum, mut sum2) = (0.0f64, 0.0f64);
        for i in 0..n {
            sampler.start(0, i);
            let v = s.integrator.li(s, ray, &mut sampler).x as f64;
            sum += v;
            sum2 += v * v;
        }
        let mean = sum / n as f64;
        let var = (sum2 / n as f64 - mean * mean).max(0.0);
        (mean as f32, (var / n as f64).sqrt() as f32)
    }

    /// Direct light on a diffuse plane (ρ = 0.5, at z = 3, facing the
    /// camera) from a constant sky (L = 1) and a sphere light (radius
    /// r = 0.2, L_s = 50, centre 1 above the plane and 1 to the side of the
    /// camera ray's foot point P): a sphere wholly above the horizon subtends
    /// the projected solid angle `π k`, `k = (r/D)² cos θ` (D = √2 the
    /// distance to its centre, cos θ = 1/√2), which it takes from the sky, so
    /// `L(P) = ρ (L (1 − k) + L_s k)`. Both emitter samplings converge to it,
    /// and sampling every emitter removes the choice between them: its
    /// standard error is less than half that of `one`.
    #[test]
    fn emitter_sampling_one_and_all_converge_to_the_closed_form() {
        let k = 0.2f32 * 0.2 / 2.0 * std::f32::consts::FRAC_1_SQRT_2;
        let want = 0.5 * ((1.0 - k) + 50.0 * k);
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        let mut errors = Vec::new();
        for mode in ["", r#"<string name="emitter_sampling" value="all"/>"#] {
            let s = scene(mode).unwrap();
            let (mean, se) = estimate(&s, ray, 40_000);
            assert!(
                (mean - want).abs() < 4.0 * se + 1e-4,
                "{mode:?}: {mean} ± {se}, want {want}"
            );
            errors.push(se);
        }
        assert!(errors[1] < 0.5 * errors[0], "standard errors {errors:?}");
    }

    /// A misspelt value names the parameter and what is expected.
    #[test]
    fn emitter_sampling_rejects_unknown_values() {
        let e = scene(r#"<string name="emitter_sampling" value="each"/>"#)
            .err()
            .expect("rejected")
            .to_string();
        assert!(
            e.contains("emitter_sampling") && e.contains("one or all"),
            "{e}"
        );
    }
}
