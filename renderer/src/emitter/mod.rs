//! Emitters, one plugin per file. Conventions follow Mitsuba 3.
//!
//! | plugin | file | emits |
//! |---|---|---|
//! | `area` | [`area`] | radiance from the front side of the shape it is nested in |
//! | `point` | [`point`] | an isotropic point of intensity in W/sr |
//! | `spot` | [`spot`] | a point light with an angular falloff and an optional projected texture |
//! | `directional` | [`directional`] | a delta in direction (irradiance in W/m²) |
//! | `constant` | [`constant`] | uniform radiance over the sphere, visible as the background |
//! | `envmap` | [`envmap`] | an importance-sampled lat-long image |
//!
//! Every emitter implements the small [`Light`] trait; the render loop holds
//! the closed enum [`Emitter`] dispatched by one macro. Direction sampling
//! returns the sampled point, the solid-angle density (1 for delta lights)
//! and the weight `L / pdf`; visibility is the scene's job. Each file's
//! `from_props` reads its parameters; the loader's family table maps the
//! names to them.

pub mod area;
pub mod constant;
pub mod directional;
pub mod envmap;
pub mod point;
pub mod spot;

pub use area::AreaLight;
pub use constant::Constant;
pub use directional::Directional;
pub use envmap::Envmap;
pub use point::Point;
pub use spot::Spot;

use crate::geometry::{Shape, SurfaceInteraction};
use crate::math::Rgb;
use glam::{Vec2, Vec3};
use std::sync::Arc;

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

impl DirectionSample {
    /// The delta sample of the point `p` seen from `ref_p`, with the squared
    /// distance; `None` at `p` itself.
    #[inline]
    pub fn toward_point(ref_p: Vec3, p: Vec3) -> Option<(Self, f32)> {
        let v = p - ref_p;
        let dist2 = v.length_squared();
        let dist = dist2.sqrt();
        (dist > 0.0).then(|| {
            let ds = DirectionSample {
                p,
                n: Vec3::ZERO,
                d: v / dist,
                dist,
                pdf: 1.0,
                delta: true,
            };
            (ds, dist2)
        })
    }
}

/// A sampled direction and its weight `L/pdf`.
pub type Sample = (DirectionSample, Rgb);

/// What every emitter does.
pub trait Light {
    /// Samples a direction from `ref_p` toward the emitter. Returns the
    /// sample and its weight `L/pdf`, or `None` if nothing can be sampled.
    fn sample_direction(&self, shapes: &[Shape], ref_p: Vec3, u: Vec2) -> Option<Sample>;

    /// Solid-angle density with which `sample_direction` from `ref_p`
    /// produces the point `ds.p` with normal `ds.n` (direction `ds.d`,
    /// distance `ds.dist`); 0 for delta emitters.
    fn pdf_direction(&self, shapes: &[Shape], ref_p: Vec3, ds: &DirectionSample) -> f32;

    /// Radiance leaving a hit on the emitter toward `wo` (world, pointing
    /// away from the surface toward the viewer); only area lights have a surface.
    fn eval_surface(&self, _si: &SurfaceInteraction, _wo: Vec3) -> Rgb {
        Rgb::ZERO
    }

    /// Radiance arriving from direction `d`; only environment emitters have it.
    fn eval_environment(&self, _d: Vec3) -> Rgb {
        Rgb::ZERO
    }

    /// Whether this is an environment (infinitely distant) emitter.
    fn is_environment(&self) -> bool {
        false
    }
}

/// The closed set of emitters.
#[derive(Clone, Debug)]
pub enum Emitter {
    /// [`AreaLight`].
    Area(AreaLight),
    /// [`Point`].
    Point(Point),
    /// [`Constant`].
    Constant(Constant),
    /// [`Envmap`].
    Envmap(Arc<Envmap>),
    /// [`Spot`].
    Spot(Box<Spot>),
    /// [`Directional`].
    Directional(Directional),
}

macro_rules! dispatch {
    ($self:expr, $e:ident => $body:expr) => {
        match $self {
            Emitter::Area($e) => $body,
            Emitter::Point($e) => $body,
            Emitter::Constant($e) => $body,
            Emitter::Envmap($e) => $body,
            Emitter::Spot($e) => $body,
            Emitter::Directional($e) => $body,
        }
    };
}

impl Light for Emitter {
    #[inline]
    fn sample_direction(&self, shapes: &[Shape], ref_p: Vec3, u: Vec2) -> Option<Sample> {
        dispatch!(self, e => e.sample_direction(shapes, ref_p, u))
    }

    #[inline]
    fn pdf_direction(&self, shapes: &[Shape], ref_p: Vec3, ds: &DirectionSample) -> f32 {
        dispatch!(self, e => e.pdf_direction(shapes, ref_p, ds))
    }

    #[inline]
    fn eval_surface(&self, si: &SurfaceInteraction, wo: Vec3) -> Rgb {
        dispatch!(self, e => e.eval_surface(si, wo))
    }

    #[inline]
    fn eval_environment(&self, d: Vec3) -> Rgb {
        dispatch!(self, e => e.eval_environment(d))
    }

    #[inline]
    fn is_environment(&self) -> bool {
        dispatch!(self, e => e.is_environment())
    }
}
