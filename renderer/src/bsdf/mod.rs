//! BSDFs: the `<bsdf>` plugins, one file each, both phases inside it.
//!
//! | plugin | file | model |
//! |---|---|---|
//! | `diffuse` | [`diffuse`] | Lambertian |
//! | `conductor` | [`conductor`] | smooth metal |
//! | `roughconductor` | [`rough_conductor`] | microfacet metal |
//! | `dielectric` | [`dielectric`] | smooth glass boundary |
//! | `thindielectric` | [`thin_dielectric`] | thin glass sheet |
//! | `roughdielectric` | [`rough_dielectric`] | microfacet glass boundary |
//! | `plastic` | [`plastic`] | smooth coated diffuse |
//! | `roughplastic` | [`rough_plastic`] | rough coated diffuse |
//! | `null` | [`null`] | pass-through (no interaction) |
//! | `principled` | [`principled`] | Disney principled BSDF (Mitsuba's definition) |
//! | `polarizer` | [`polarizer`] | RGB: pass-through absorbing half the light |
//! | `retarder` | [`retarder`] | RGB: pass-through scaled by its transmittance |
//! | `circular` | [`circular`] | RGB: pass-through absorbing half the light |
//! | `spongecake` (ours) | [`spongecake`] | layered SGGX microflakes |
//! | `fabric` (ours) | [`fabric`] | the woven model shaded with SpongeCake |
//! | `twosided` | [`twosided`] | wrapper: a BSDF per side |
//! | `blendbsdf` | [`blendbsdf`] | wrapper: linear blend of two BSDFs |
//! | `mask` | [`mask`] | wrapper: opacity over a BSDF |
//! | `normalmap` | [`normalmap`] | wrapper: tangent-space normal map |
//! | `bumpmap` | [`bumpmap`] | wrapper: height-field bump map |
//!
//! Two phases, as pbrt: a scene-lifetime plugin ([`Material`]) holds
//! textures and parameters and is read from the scene by its `from_props`;
//! at a hit, a plain BSDF plugin ([`BsdfPlugin::at`]) builds the plain BSDF
//! ([`AnyBsdf`]) in the local shading frame, and the wrappers
//! ([`WrapperPlugin`]) add their nodes to the hit's tree
//! ([`shading::ShadingBsdf`]), which nests without limit. The family table
//! at the end of this file is the one place that lists them: adding a BSDF
//! is its file and one line there.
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
    /// treat it as a delta lobe that counts as a bounce; shadow rays pass
    /// through it attenuated by [`AnyBsdf::null_transmission`] (as Mitsuba's
    /// `volpath`; see [`crate::integrator`]).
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

pub mod blendbsdf;
pub mod bumpmap;
pub mod conductor;
pub mod dielectric;
pub mod diffuse;
pub mod fabric;
pub mod fresnel;
pub mod mask;
pub mod microfacet;
pub mod normalmap;
pub mod null_transmission;
pub mod plastic;
pub mod rough_conductor;
pub mod rough_dielectric;
pub mod rough_plastic;
pub mod shading;
pub mod thin_dielectric;
pub mod twosided;

pub use blendbsdf::BlendBsdf;
pub use bumpmap::BumpMap;
pub use conductor::{Conductor, ConductorMaterial};
pub use dielectric::{Dielectric, DielectricMaterial};
pub use diffuse::{Diffuse, DiffuseMaterial};
pub use fabric::{FabricBsdf, FabricMaterial};
pub use mask::Mask;
pub use normalmap::NormalMap;
pub use plastic::{Plastic, PlasticMaterial};
pub use rough_conductor::{RoughConductor, RoughConductorMaterial};
pub use rough_dielectric::{RoughDielectric, RoughDielectricMaterial};
pub use rough_plastic::{RoughPlastic, RoughPlasticMaterial};
pub use shading::ShadingBsdf;
pub use spongecake::SpongeCake;
pub use thin_dielectric::{ThinDielectric, ThinDielectricMaterial};
pub use twosided::TwoSided;

use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::Builder;
use crate::xml::Props;
use shading::{Hit, HitTree, NodeRef};

/// A plain BSDF plugin's scene-lifetime half: it builds the plain BSDF at a hit.
pub trait BsdfPlugin {
    /// The plain BSDF at hit `si` (textures evaluated at `si.uv`), in the
    /// local shading frame.
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf;
    /// The plain BSDF at hit `si` for one sample: BSDFs whose `eval` is
    /// stochastic ([`BsdfPlugin::stochastic`]) draw their random numbers
    /// from `seed`; the others ignore it.
    fn at_seeded(&self, si: &SurfaceInteraction, seed: u64) -> AnyBsdf {
        let _ = seed;
        self.at(si)
    }
    /// Whether `eval` is a stochastic estimate that needs a per-sample seed
    /// (SpongeCake's random walk); false unless a plugin says so.
    fn stochastic(&self) -> bool {
        false
    }
    /// The lobes [`BsdfPlugin::at`] can produce (for load-time checks, as
    /// Mitsuba's `flags()`).
    fn lobes(&self) -> BsdfFlags;
}

/// A wrapper plugin: at a hit it adds its node (over its nested materials'
/// nodes) to the hit's BSDF tree.
pub trait WrapperPlugin {
    /// Adds this wrapper's subtree for `hit`; returns the subtree's root.
    fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef;
    /// Whether a nested material is [`Material::stochastic`].
    fn stochastic(&self) -> bool;
    /// The union of the lobes of the subtree (Mitsuba's `flags()`).
    fn lobes(&self) -> BsdfFlags;
}

/// A `<bsdf>` plugin's constructor.
pub(crate) type Constructor = fn(&mut Builder, &Props) -> Result<Material, SceneError>;

/// Generates, from one line per plugin, the closed enum of plain BSDFs
/// ([`AnyBsdf`], dispatched by one `match` per method), the closed enum of
/// scene-lifetime plugins ([`Material`]) and the name → constructor table
/// ([`PLUGINS`]). A line that starts with `mod file:` also declares the
/// plugin's module, so a new BSDF is its file plus one line here (as
/// `null`).
macro_rules! bsdf_family {
    (
        plain: [ $( $(mod $module:ident:)? $name:literal => $Var:ident($Mat:ty, $Plain:ty), )* ],
        wrappers: [ $( $wname:literal => $WVar:ident($WMat:ty), )* ] $(,)?
    ) => {
        $( $( pub mod $module; )? )*

        /// The closed set of plain BSDFs built at a shading point (pbrt's
        /// tagged dispatch).
        ///
        /// Variants are plain `Copy` values built per hit on the stack:
        /// FabricBsdf and the SpongeCake it holds (760 bytes, kept small by
        /// a test beside it) set the size, then RoughPlastic (its 64-entry
        /// transmittance table, about 270 bytes).
        #[allow(clippy::large_enum_variant)]
        #[derive(Clone, Copy, Debug)]
        pub enum AnyBsdf {
            $( #[doc = concat!("`", $name, "`: [`", stringify!($Plain), "`].")] $Var($Plain), )*
        }

        impl Bsdf for AnyBsdf {
            #[inline]
            fn flags(&self) -> BsdfFlags {
                match self { $( AnyBsdf::$Var(b) => Bsdf::flags(b), )* }
            }
            #[inline]
            fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
                match self { $( AnyBsdf::$Var(b) => b.eval(wo, wi), )* }
            }
            #[inline]
            fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
                match self { $( AnyBsdf::$Var(b) => b.pdf(wo, wi), )* }
            }
            #[inline]
            fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
                match self { $( AnyBsdf::$Var(b) => b.sample(wo, u_lobe, u), )* }
            }
        }

        /// Every `<bsdf>` plugin as loaded from the scene (the scene-lifetime phase).
        #[allow(clippy::large_enum_variant)]
        #[derive(Clone, Debug)]
        pub enum Material {
            $( #[doc = concat!("`", $name, "`: [`", stringify!($Mat), "`].")] $Var($Mat), )*
            $( #[doc = concat!("`", $wname, "`: [`", stringify!($WMat), "`].")] $WVar($WMat), )*
        }

        impl Material {
            /// Adds this material's subtree for `hit` to `tree`.
            pub(crate) fn add_to(&self, tree: &mut HitTree, hit: Hit) -> NodeRef {
                match self {
                    $( Material::$Var(m) => tree.leaf(m.at_seeded(hit.si, hit.seed), hit.frame), )*
                    $( Material::$WVar(w) => w.add_to(tree, hit), )*
                }
            }

            /// Whether this material's BSDF has a stochastic `eval` that
            /// needs a per-sample seed ([`Material::bsdf_seeded`]).
            pub fn stochastic(&self) -> bool {
                match self {
                    $( Material::$Var(m) => BsdfPlugin::stochastic(m), )*
                    $( Material::$WVar(w) => WrapperPlugin::stochastic(w), )*
                }
            }

            /// The lobes this material's BSDFs can have (Mitsuba's `flags()`).
            pub fn lobes(&self) -> BsdfFlags {
                match self {
                    $( Material::$Var(m) => BsdfPlugin::lobes(m), )*
                    $( Material::$WVar(w) => WrapperPlugin::lobes(w), )*
                }
            }
        }

        /// The family table: `<bsdf type>` name → constructor.
        pub(crate) const PLUGINS: &[(&str, Constructor)] = &[
            $( ($name, |b, p| Ok(Material::$Var(<$Mat>::from_props(b, p)?))), )*
            $( ($wname, |b, p| Ok(Material::$WVar(<$WMat>::from_props(b, p)?))), )*
        ];
    };
}

bsdf_family! {
    plain: [
        "diffuse" => Diffuse(DiffuseMaterial, Diffuse),
        "conductor" => Conductor(ConductorMaterial, Conductor),
        "roughconductor" => RoughConductor(RoughConductorMaterial, RoughConductor),
        "dielectric" => Dielectric(DielectricMaterial, Dielectric),
        "thindielectric" => ThinDielectric(ThinDielectricMaterial, ThinDielectric),
        "roughdielectric" => RoughDielectric(RoughDielectricMaterial, RoughDielectric),
        "plastic" => Plastic(PlasticMaterial, Plastic),
        "roughplastic" => RoughPlastic(RoughPlasticMaterial, RoughPlastic),
        mod null: "null" => Null(null::Null, null::Null),
        mod principled: "principled" => Principled(principled::PrincipledMaterial, principled::Principled),
        mod polarizer: "polarizer" => Polarizer(polarizer::PolarizerMaterial, null::Attenuator),
        mod retarder: "retarder" => Retarder(retarder::RetarderMaterial, null::Attenuator),
        mod circular: "circular" => Circular(circular::CircularMaterial, null::Attenuator),
        "spongecake" => SpongeCake(SpongeCake, SpongeCake),
        "fabric" => Fabric(FabricMaterial, FabricBsdf),
    ],
    wrappers: [
        "twosided" => TwoSided(TwoSided),
        "blendbsdf" => BlendBsdf(BlendBsdf),
        "mask" => Mask(Mask),
        "normalmap" => NormalMap(NormalMap),
        "bumpmap" => BumpMap(BumpMap),
    ],
}
