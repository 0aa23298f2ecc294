//! Participating media: the space inside or outside a shape (its
//! `interior` and `exterior`) or around the camera, which absorbs and
//! scatters light along a ray. Only the `volpath` integrator
//! ([`crate::integrator::volpath`]) sees them; `path` and `direct` ignore
//! media, as Mitsuba's do.
//!
//! | plugin | file |
//! |---|---|
//! | `homogeneous` | [`homogeneous`] |
//!
//! Conventions: coefficients in inverse scene units, linear RGB per
//! channel. A ray leaving a surface enters the shape's `exterior` when its
//! direction is on the side of the geometric normal (`d·n > 0`), else its
//! `interior` (Mitsuba's `SurfaceInteraction::target_medium`); a shape that
//! names no medium for that side sends the ray into vacuum, and a shape
//! that names none at all leaves the ray's medium unchanged.
//!
//! Where media are declared (Mitsuba 3.9.1's rules):
//! * `<medium name="interior" ...>` / `<medium name="exterior" ...>` (or
//!   `<ref name="interior" id="..."/>`) nested in a `<shape>`;
//! * one `<medium>` (any name, or a `<ref>`) nested in the `<sensor>`: the
//!   medium the camera sits in;
//! * `<medium id="...">` at the top level, for shapes and sensors to refer to.
//!
//! ```xml
//! <medium type="homogeneous" id="fog"><float name="sigma_t" value="0.3"/></medium>
//! <sensor type="perspective"><ref id="fog"/></sensor>
//! <shape type="cube"><bsdf type="null"/><ref name="exterior" id="fog"/></shape>
//! ```

pub mod homogeneous;

pub use homogeneous::Homogeneous;

use crate::math::Rgb;
use crate::phase::AnyPhase;

/// The result of sampling a free-flight distance along a ray segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeFlight {
    /// Distance to the sampled scattering event (the segment's end when
    /// none happened before it).
    pub t: f32,
    /// Whether a real scattering event happened before the segment's end.
    pub scattered: bool,
    /// The path throughput factor: `T(t)·σ_s / pdf(t)` for a scattering
    /// event, `T(t_max) / P(no event)` otherwise.
    pub weight: Rgb,
}

/// The closed set of media.
#[derive(Clone, Debug)]
pub enum Medium {
    /// `homogeneous`.
    Homogeneous(Homogeneous),
}

impl Medium {
    /// Samples where the ray `o + t·d`, `t ∈ [0, t_max)`, first scatters.
    #[inline]
    pub fn sample_free_flight(&self, t_max: f32, u: f32) -> FreeFlight {
        match self {
            Medium::Homogeneous(m) => m.sample_free_flight(t_max, u),
        }
    }

    /// Samples a free-flight distance (infinite when the sampled channel
    /// has no extinction); [`Medium::free_flight_weight`] weighs it.
    #[inline]
    pub fn sample_distance(&self, u: f32) -> f32 {
        match self {
            Medium::Homogeneous(m) => m.sample_distance(u),
        }
    }

    /// The throughput factor of a flight that ends at `t`, scattering there
    /// (`scattered`) or reaching a surface or infinity.
    #[inline]
    pub fn free_flight_weight(&self, t: f32, scattered: bool) -> Rgb {
        match self {
            Medium::Homogeneous(m) => m.free_flight_weight(t, scattered),
        }
    }

    /// Transmittance over a segment of length `t` (infinite allowed).
    #[inline]
    pub fn transmittance(&self, t: f32) -> Rgb {
        match self {
            Medium::Homogeneous(m) => m.transmittance(t),
        }
    }

    /// The phase function.
    #[inline]
    pub fn phase(&self) -> &AnyPhase {
        match self {
            Medium::Homogeneous(m) => &m.phase,
        }
    }

    /// Whether scattering events in this medium sample emitters (`sample_emitters`).
    #[inline]
    pub fn sample_emitters(&self) -> bool {
        match self {
            Medium::Homogeneous(m) => m.sample_emitters,
        }
    }
}
