//! Emitters. Conventions follow Mitsuba 3: an area light radiates from the
//! front side only (`cos θ > 0` against the shading normal), a point light
//! has intensity in W/sr, the `constant` emitter is uniform over the sphere
//! and visible as the background.
//!
//! Direction sampling returns the sampled point, the solid-angle density
//! (1 for delta lights) and the weight `L / pdf`; visibility is the scene's job.

pub mod area;

use crate::geometry::{Shape, SurfaceInteraction};
use crate::math::{warp, Rgb};
use crate::texture::Texture;
use glam::{Vec2, Vec3};

/// A direction toward a point on an emitter, seen from a reference point.
#[derive(Clone, Copy, Debug)]
pub struct DirectionSample {
    /// The point on the emitter (for infinite emitters, a far point along `d`).
    pub p: Vec3,
    /// The emitter's normal at `p` (zero for point and infinite emitters).
    pub n: Vec3,
    /// Unit direction from the reference point to `p`.
    pub d: Vec3,
    /// Distance to `p` (infinite for environment emitters).
    pub dist: f32,
    /// Solid-angle density (1 for a delta emitter).
    pub pdf: f32,
    /// Whether the emitter is a Dirac delta (point light).
    pub delta: bool,
}

/// The closed set of emitters.
#[derive(Clone, Debug)]
pub enum Emitter {
    /// Uniform emission from the front side of shape `shape`.
    Area {
        /// Index of the emitting shape.
        shape: u32,
        /// Emitted radiance.
        radiance: Texture,
    },
    /// An isotropic point light.
    Point {
        /// Position.
        position: Vec3,
        /// Radiant intensity (W/sr).
        intensity: Rgb,
    },
    /// Uniform radiance from every direction.
    Constant {
        /// Emitted radiance.
        radiance: Rgb,
    },
}

impl Emitter {
    /// Whether this is an environment (infinitely distant) emitter.
    pub fn is_environment(&self) -> bool {
        matches!(self, Emitter::Constant { .. })
    }

    /// Samples a direction from `ref_p` toward the emitter. Returns the
    /// sample and its weight `L/pdf`, or `None` if nothing can be sampled.
    pub fn sample_direction(
        &self,
        shapes: &[Shape],
        ref_p: Vec3,
        u: Vec2,
    ) -> Option<(DirectionSample, Rgb)> {
        match self {
            Emitter::Area { shape, radiance } => {
                let (ds, uv) = area::sample_direction(&shapes[*shape as usize], ref_p, u)?;
                if ds.d.dot(ds.n) >= 0.0 || !(ds.pdf > 0.0) {
                    return None;
                }
                Some((ds, radiance.eval(uv) / ds.pdf))
            }
            Emitter::Point {
                position,
                intensity,
            } => {
                let v = *position - ref_p;
                let dist2 = v.length_squared();
                let dist = dist2.sqrt();
                (dist > 0.0).then(|| {
                    let ds = DirectionSample {
                        p: *position,
                        n: Vec3::ZERO,
                        d: v / dist,
                        dist,
                        pdf: 1.0,
                        delta: true,
                    };
                    (ds, *intensity / dist2)
                })
            }
            Emitter::Constant { radiance } => {
                let d = warp::square_to_uniform_sphere(u);
                let ds = DirectionSample {
                    p: ref_p + d,
                    n: -d,
                    d,
                    dist: f32::INFINITY,
                    pdf: warp::UNIFORM_SPHERE_PDF,
                    delta: false,
                };
                Some((ds, *radiance / warp::UNIFORM_SPHERE_PDF))
            }
        }
    }

    /// Solid-angle density with which [`Emitter::sample_direction`] from `ref_p`
    /// produces the point `p` with normal `n` (direction `d`, distance `dist`).
    pub fn pdf_direction(&self, shapes: &[Shape], ref_p: Vec3, ds: &DirectionSample) -> f32 {
        match self {
            Emitter::Area { shape, .. } => {
                if ds.d.dot(ds.n) >= 0.0 {
                    return 0.0;
                }
                area::pdf_direction(&shapes[*shape as usize], ref_p, ds)
            }
            Emitter::Point { .. } => 0.0,
            Emitter::Constant { .. } => warp::UNIFORM_SPHERE_PDF,
        }
    }

    /// Radiance leaving a hit on the emitter toward `wo` (world, pointing
    /// away from the surface toward the viewer).
    #[inline]
    pub fn eval_surface(&self, si: &SurfaceInteraction, wo: Vec3) -> Rgb {
        match self {
            Emitter::Area { radiance, .. } if si.sh_frame.n.dot(wo) > 0.0 => radiance.eval(si.uv),
            _ => Rgb::ZERO,
        }
    }

    /// Radiance arriving from direction `d` for environment emitters.
    #[inline]
    pub fn eval_environment(&self, _d: Vec3) -> Rgb {
        match self {
            Emitter::Constant { radiance } => *radiance,
            _ => Rgb::ZERO,
        }
    }
}
