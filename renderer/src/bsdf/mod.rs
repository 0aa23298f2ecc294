//! BSDFs in the local shading frame.
//!
//! Conventions (pbrt-v4 / Mitsuba, see the crate docs): `z` is the shading
//! normal, `wo` points to the viewer (Mitsuba's `si.wi`), `wi` to the light,
//! both unit length and away from the surface. `eval` returns `f(wo, wi)·|cos θi|`;
//! `sample` returns `wi` with `weight = f·|cos θi| / pdf`. Delta lobes have
//! `eval = pdf = 0` and are reached only through `sample`, whose `lobe` flag
//! then says delta and whose `pdf` is the lobe's selection probability (as
//! Mitsuba reports it; integrators and the test harness go by the flag).
//! A [`BsdfFlags::NULL`] sample continues the ray unchanged (`wi = −wo`).

pub mod sggx;
pub mod spongecake;
#[cfg(test)]
pub mod testing;

use crate::math::Rgb;
use glam::{Vec2, Vec3};

/// Which kinds of scattering a BSDF or a sampled lobe contains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct BsdfFlags(pub u8);

impl BsdfFlags {
    /// Lambertian-like reflection.
    pub const DIFFUSE_REFLECTION: Self = Self(1);
    /// Rough (non-delta) reflection.
    pub const GLOSSY_REFLECTION: Self = Self(2);
    /// Rough (non-delta) transmission.
    pub const GLOSSY_TRANSMISSION: Self = Self(4);
    /// Mirror reflection (a Dirac delta in direction).
    pub const DELTA_REFLECTION: Self = Self(8);
    /// Specular or unscattered transmission (a Dirac delta in direction).
    pub const DELTA_TRANSMISSION: Self = Self(16);
    /// Diffuse transmission.
    pub const DIFFUSE_TRANSMISSION: Self = Self(32);
    /// Pass-through without scattering (`wi = −wo`; Mitsuba's `Null`, used by
    /// `mask` and `thindielectric`). Like Mitsuba 3's `path`, the integrators
    /// treat it as a delta lobe: it counts as a bounce and blocks shadow rays.
    pub const NULL: Self = Self(64);
    /// All delta lobes (Mitsuba's `Delta = Null | DeltaReflection | DeltaTransmission`).
    pub const DELTA: Self = Self(8 | 16 | 64);
    /// All transmission lobes.
    pub const TRANSMISSION: Self = Self(4 | 16 | 32 | 64);
    /// All non-delta lobes (those `eval` and `pdf` see).
    pub const SMOOTH: Self = Self(1 | 2 | 4 | 32);

    /// Whether any flag of `other` is set in `self`.
    #[inline]
    pub const fn has(self, other: Self) -> bool {
        self.0 & other.0 != 0
    }

    /// Union of two flag sets.
    #[inline]
    pub const fn union(self, other: Self) -> Self {
        Self(self.0 | other.0)
    }
}

/// The result of sampling a BSDF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BsdfSample {
    /// The sampled direction toward the light, local frame, unit length.
    pub wi: Vec3,
    /// `f·|cos θi| / pdf` (for a delta lobe: the lobe's weight / its selection probability).
    pub weight: Rgb,
    /// Solid-angle density of `wi` (0 for a delta lobe).
    pub pdf: f32,
    /// The lobe that produced `wi` (a single flag).
    pub lobe: BsdfFlags,
    /// Relative IOR `η_i/η_t` crossed by the sample (1 for reflection).
    pub eta: f32,
}

/// A BSDF evaluated in its local shading frame.
pub trait Bsdf {
    /// The lobes this BSDF contains.
    fn flags(&self) -> BsdfFlags;
    /// `f(wo, wi)·|cos θi|` of the non-delta lobes.
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb;
    /// Solid-angle density with which `sample` produces `wi` (non-delta lobes).
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32;
    /// Samples `wi` from two uniform numbers: `u_lobe` picks a lobe, `u` drives the lobe.
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample>;
}

pub mod conductor;
pub mod dielectric;
pub mod diffuse;
pub mod fabric;
pub mod fresnel;
pub mod microfacet;
pub mod plastic;
pub mod rough_conductor;
pub mod rough_dielectric;
pub mod rough_plastic;
pub mod thin_dielectric;

pub use conductor::Conductor;
pub use dielectric::Dielectric;
pub use diffuse::Diffuse;
pub use fabric::FabricBsdf;
pub use plastic::Plastic;
pub use rough_conductor::RoughConductor;
pub use rough_dielectric::RoughDielectric;
pub use rough_plastic::RoughPlastic;
pub use spongecake::SpongeCake;
pub use thin_dielectric::ThinDielectric;

/// The closed set of BSDFs built at a shading point (pbrt's tagged dispatch).
///
/// Variants are plain `Copy` values built per hit on the stack: SpongeCake
/// (368 bytes), FabricBsdf and RoughPlastic (its 64-entry transmittance
/// table, about 270 bytes) set the size. Boxing would be a heap allocation
/// per shading point; an index into scene-level tables would shrink it.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug)]
pub enum AnyBsdf {
    /// Lambertian.
    Diffuse(Diffuse),
    /// Smooth conductor.
    Conductor(Conductor),
    /// Smooth dielectric.
    Dielectric(Dielectric),
    /// Layered microflake BSDF (`spongecake`, and `fabric` per hit).
    SpongeCake(SpongeCake),
    /// SpongeCake plus the yarn diffuse lobe (`fabric`, per hit).
    Fabric(FabricBsdf),
    /// Thin dielectric sheet.
    ThinDielectric(ThinDielectric),
    /// Rough conductor.
    RoughConductor(RoughConductor),
    /// Rough dielectric.
    RoughDielectric(RoughDielectric),
    /// Smooth plastic.
    Plastic(Plastic),
    /// Rough plastic.
    RoughPlastic(RoughPlastic),
}

macro_rules! dispatch {
    ($self:expr, $b:ident => $e:expr) => {
        match $self {
            AnyBsdf::Diffuse($b) => $e,
            AnyBsdf::Conductor($b) => $e,
            AnyBsdf::Dielectric($b) => $e,
            AnyBsdf::SpongeCake($b) => $e,
            AnyBsdf::Fabric($b) => $e,
            AnyBsdf::ThinDielectric($b) => $e,
            AnyBsdf::RoughConductor($b) => $e,
            AnyBsdf::RoughDielectric($b) => $e,
            AnyBsdf::Plastic($b) => $e,
            AnyBsdf::RoughPlastic($b) => $e,
        }
    };
}

impl Bsdf for AnyBsdf {
    #[inline]
    fn flags(&self) -> BsdfFlags {
        dispatch!(self, b => b.flags())
    }
    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        dispatch!(self, b => b.eval(wo, wi))
    }
    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        dispatch!(self, b => b.pdf(wo, wi))
    }
    #[inline]
    fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        dispatch!(self, b => b.sample(wo, u_lobe, u))
    }
}
