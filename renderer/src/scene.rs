//! The render-ready scene: shapes with their materials and emitters, the
//! accelerator, the sensor and the render settings.

use crate::accel::Accel;
use crate::bsdf::Material;
use crate::camera::Camera;
use crate::emitter::{DirectionSample, Emitter, Light};
use crate::film::Film;
use crate::geometry::{Ray, Shape, SurfaceInteraction};
use crate::integrator::Integrator;
use crate::math::Rgb;
use glam::Vec2;

/// What a shape is made of and whether it emits.
#[derive(Clone, Copy, Debug)]
pub struct ShapeInfo {
    /// Index into [`Scene::materials`].
    pub material: u32,
    /// Index into [`Scene::emitters`] for area lights.
    pub emitter: Option<u32>,
    /// Index into [`Scene::media`] of the medium inside the shape (against its normal).
    pub interior: Option<u32>,
    /// Index into [`Scene::media`] of the medium outside the shape (on its normal's side).
    pub exterior: Option<u32>,
}

/// Render settings taken from the sensor's sampler.
#[derive(Clone, Copy, Debug)]
pub struct SamplerSettings {
    /// Which sampler, with its options.
    pub kind: crate::sampler::SamplerKind,
    /// Samples per pixel (already rounded as the sampler requires).
    pub spp: u32,
    /// Seed.
    pub seed: u64,
}

/// A loaded scene.
pub struct Scene {
    /// Shapes in world space.
    pub shapes: Vec<Shape>,
    /// Per-shape material and emitter.
    pub shape_info: Vec<ShapeInfo>,
    /// Materials.
    pub materials: Vec<Material>,
    /// Per material: whether its BSDF may let a ray straight through (a
    /// null or delta-transmission lobe), so that shadow rays look at it.
    pub passes: Vec<bool>,
    /// Whether any entry of `passes` is true (computed once at load): when
    /// none is, shadow rays are plain visibility tests.
    pub any_passes: bool,
    /// All emitters (area, point, environment).
    pub emitters: Vec<Emitter>,
    /// The environment emitter, if any.
    pub environment: Option<u32>,
    /// The accelerator.
    pub accel: Accel,
    /// The sensor.
    pub camera: Camera,
    /// The film.
    pub film: Film,
    /// Sampler settings.
    pub sampler: SamplerSettings,
    /// The integrator.
    pub integrator: Integrator,
    /// Participating media ([`crate::medium`]), seen by `volpath` only.
    pub media: Vec<crate::medium::Medium>,
    /// The medium the camera is in (`None`: vacuum).
    pub camera_medium: Option<u32>,
}

impl Scene {
    /// The closest surface hit along `ray`.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<SurfaceInteraction> {
        let h = self.accel.intersect(&self.shapes, ray)?;
        Some(self.shapes[h.shape as usize].interaction(ray, h.t, h.prim, h.bary, h.shape))
    }

    /// Whether `ray` is blocked before `ray.tmax`.
    #[inline]
    pub fn occluded(&self, ray: &Ray) -> bool {
        self.accel.occluded(&self.shapes, ray)
    }

    /// The transmittance of the segment `ray` (from `ray.o` to `ray.tmax`,
    /// infinite for a direction): the product of the null transmission
    /// ([`crate::bsdf::null_transmission`]) of every surface it crosses, for
    /// the ray's direction, or 0 when it meets an opaque one or more than
    /// `max_crossings` surfaces. With `max_crossings = 0` this is plain
    /// visibility, as Mitsuba's `path` tests it.
    pub fn transmittance(&self, ray: &Ray, max_crossings: u32) -> Rgb {
        // Plain visibility: one any-hit traversal. Otherwise the crossing
        // loop's closest-hit traversal is the only one for an unblocked or
        // opaquely blocked ray.
        if max_crossings == 0 || !self.any_passes {
            return if self.occluded(ray) {
                Rgb::ZERO
            } else {
                Rgb::ONE
            };
        }
        let mut ray = *ray;
        let mut t = Rgb::ONE;
        for _ in 0..max_crossings {
            let Some(h) = self.accel.intersect(&self.shapes, &ray) else {
                return t;
            };
            let m = self.shape_info[h.shape as usize].material as usize;
            if !self.passes[m] {
                return Rgb::ZERO;
            }
            // the hit's record only for a surface the ray may cross
            let si = self.shapes[h.shape as usize].interaction(&ray, h.t, h.prim, h.bary, h.shape);
            t *= self.materials[m].null_transmission(&si, -ray.d);
            if !(t.max_element() > 0.0) {
                return Rgb::ZERO;
            }
            let rest = ray.tmax - si.t;
            ray = si.spawn_ray(ray.d);
            ray.tmax = rest;
        }
        if self.occluded(&ray) {
            Rgb::ZERO
        } else {
            t
        }
    }

    /// The area emitter of a hit shape.
    #[inline]
    pub fn emitter_of(&self, si: &SurfaceInteraction) -> Option<&Emitter> {
        self.shape_info[si.shape as usize]
            .emitter
            .map(|e| &self.emitters[e as usize])
    }

    /// Samples an emitter uniformly, then a direction on it, and finds the
    /// shadow ray's [`Scene::transmittance`] through at most `max_crossings`
    /// surfaces. The density includes the selection probability; the weight
    /// is `L·T / pdf`. `None` when nothing is sampled or nothing arrives.
    pub fn sample_emitter_direction(
        &self,
        si: &SurfaceInteraction,
        u: Vec2,
        max_crossings: u32,
    ) -> Option<(DirectionSample, Rgb)> {
        let (ds, weight) = self.sample_emitter(si.p, u)?;
        let t = self.shadow_transmittance(si, &ds, max_crossings);
        if !(t.max_element() > 0.0) {
            return None;
        }
        Some((ds, weight * t))
    }

    /// A direction on the emitter `index` alone seen from `ref_p`, without a
    /// shadow ray: the density and weight `L / pdf` are that emitter's,
    /// without a selection probability. `None` when nothing is sampled.
    pub fn sample_emitter_of(
        &self,
        index: usize,
        ref_p: glam::Vec3,
        u: Vec2,
    ) -> Option<(DirectionSample, Rgb)> {
        let (ds, weight) = self.emitters[index].sample_direction(&self.shapes, ref_p, u)?;
        (ds.pdf > 0.0).then_some((ds, weight))
    }

    /// The [`Scene::transmittance`] of the shadow ray from `si` to the
    /// emitter sample `ds` (toward its direction when it is at infinity).
    pub fn shadow_transmittance(
        &self,
        si: &SurfaceInteraction,
        ds: &DirectionSample,
        max_crossings: u32,
    ) -> Rgb {
        let shadow = if ds.dist.is_finite() {
            si.spawn_ray_to(ds.p)
        } else {
            si.spawn_ray(ds.d)
        };
        self.transmittance(&shadow, max_crossings)
    }

    /// Samples an emitter uniformly, then a direction on it seen from
    /// `ref_p`, without a shadow ray: the density includes the selection
    /// probability, the weight is `L / pdf`. `None` when nothing is sampled.
    pub fn sample_emitter(&self, ref_p: glam::Vec3, u: Vec2) -> Option<(DirectionSample, Rgb)> {
        let n = self.emitters.len();
        if n == 0 {
            return None;
        }
        let scaled = u.x * n as f32;
        let idx = (scaled as usize).min(n - 1);
        let u = Vec2::new((scaled - idx as f32).min(1.0 - f32::EPSILON), u.y);
        let (mut ds, mut weight) = self.emitters[idx].sample_direction(&self.shapes, ref_p, u)?;
        if !(ds.pdf > 0.0) {
            return None;
        }
        ds.pdf /= n as f32;
        weight *= n as f32;
        Some((ds, weight))
    }

    /// The medium a ray leaving the hit `si` in direction `d` travels in,
    /// coming from `current` ([`crate::medium`]): the shape's exterior when
    /// `d` is on its geometric normal's side, else its interior, when the
    /// shape bounds a medium; `current` when it bounds none.
    #[inline]
    pub fn target_medium(
        &self,
        si: &SurfaceInteraction,
        d: glam::Vec3,
        current: Option<u32>,
    ) -> Option<u32> {
        let info = &self.shape_info[si.shape as usize];
        if info.interior.is_none() && info.exterior.is_none() {
            current
        } else if d.dot(si.n) > 0.0 {
            info.exterior
        } else {
            info.interior
        }
    }

    /// The density of [`Scene::sample_emitter_direction`] for a point found by
    /// BSDF sampling (selection probability included).
    pub fn pdf_emitter_direction(
        &self,
        emitter: &Emitter,
        ref_p: glam::Vec3,
        ds: &DirectionSample,
    ) -> f32 {
        emitter.pdf_direction(&self.shapes, ref_p, ds) / self.emitters.len().max(1) as f32
    }
}
