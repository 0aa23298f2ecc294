//! Sample generators. Every sampler is seeded per pixel *and* per sample:
//! after [`Sampler::start`]`(pixel, i)` its numbers are a function of the
//! seed, the pixel, `i` and the total sample count alone, never of the
//! samples drawn before. So results do not depend on the thread count or
//! the tile order, and any share of a pixel's sample indices can be
//! rendered apart (`render --pass K/N`, `--resume`) and merged into the
//! same image, bit for bit ([`crate::render`]).
//!
//! | plugin | file | samples per pixel | per pixel and dimension |
//! |---|---|---|---|
//! | `independent` | [`independent`] | any | independent uniform numbers |
//! | `stratified` | [`stratified`] | next square | one sample per stratum (1-D `1/n`, 2-D `1/√n × 1/√n`) |
//! | `multijitter` | [`multijitter`] | `rx·ry` | 2-D cells and both 1-D projections stratified |
//! | `ldsampler` | [`ldsampler`] | 4ᵏ | digit-shifted (0, 2)-net, shuffled per dimension |
//! | `zsobol` (ours) | [`zsobol`] | 2ᵏ | Owen-scrambled Sobol' (0, 2)-net, Morton-ordered pixels |
//!
//! The render loop holds an [`AnySampler`] (closed enum, one dispatch
//! macro) built from a [`SamplerKind`]: the scene's `<sampler>` or
//! `fabricgen render --sampler NAME`. Every `next_1d`/`next_2d` call is one
//! "dimension" of the sample (pbrt and Mitsuba: padding); the stratified
//! samplers stratify each dimension separately and decorrelate them by
//! per-dimension permutations.
use crate::error::{SceneError, Warning};
use crate::scene::SamplerSettings;
use crate::xml::Props;

impl SamplerSettings {
    /// `<sampler>`: the plugin, `sample_count` (4, rounded as the pattern
    /// needs, with a warning), `seed` (0) and `jitter` (true) where it applies.
    pub(crate) fn from_props(p: &Props, warnings: &mut Vec<Warning>) -> Result<Self, SceneError> {
        let node = p.node();
        let Some(mut kind) = SamplerKind::from_name(&node.plugin) else {
            return Err(SceneError::unknown_plugin(
                node.loc.clone(),
                "sampler",
                node.plugin.clone(),
                SamplerKind::NAMES,
            ));
        };
        match &mut kind {
            SamplerKind::Stratified { jitter } | SamplerKind::Multijitter { jitter } => {
                *jitter = p.bool("jitter", true)?
            }
            _ => {}
        }
        let spp = p.int("sample_count", 4)?;
        if !(1..=1 << 24).contains(&spp) {
            return Err(SceneError::bad_value(
                p.loc_of("sample_count"),
                "sample_count",
                spp.to_string(),
                "a count between 1 and 16777216",
            ));
        }
        let seed = p.int("seed", 0)?;
        if seed < 0 {
            return Err(SceneError::bad_value(
                p.loc_of("seed"),
                "seed",
                seed.to_string(),
                "a non-negative integer",
            ));
        }
        // Mitsuba's set_sample_count: rounded to what the pattern needs, with a warning.
        let rounded = kind.sample_count(spp as u32);
        if rounded != spp as u32 {
            warnings.push(Warning {
                loc: p.loc_of("sample_count"),
                message: format!(
                    "the {} sampler needs another sample count: {spp} rounded to {rounded}",
                    kind.name()
                ),
            });
        }
        Ok(SamplerSettings {
            kind,
            spp: rounded,
            seed: seed as u64,
        })
    }
}

pub mod independent;
pub mod ldsampler;
pub mod multijitter;
pub mod permute;
pub mod stratified;
pub mod zsobol;

#[cfg(test)]
mod tests;

pub use independent::Independent;
pub use ldsampler::LdSampler;
pub use multijitter::Multijitter;
pub use stratified::Stratified;
pub use zsobol::ZSobol;

use crate::math::Pcg32;
use glam::Vec2;
use independent::mix64;

/// A source of uniform samples in `[0, 1)`.
pub trait Sampler {
    /// Prepares sample `index` of the pixel with linear index `pixel`.
    fn start(&mut self, pixel: u64, index: u32);
    /// The next 1-D sample.
    fn next_1d(&mut self) -> f32;
    /// The next 2-D sample.
    fn next_2d(&mut self) -> Vec2 {
        let x = self.next_1d();
        Vec2::new(x, self.next_1d())
    }
    /// A 64-bit seed for a BSDF whose `eval` is stochastic (SpongeCake's
    /// random walk): the bits of the next 2-D sample, mixed. It belongs to
    /// this sample and this bounce, so such a BSDF converges with the sample
    /// count. Integrators draw it only for materials that need one
    /// ([`crate::bsdf::Material::stochastic`]), so other scenes keep their
    /// sample dimensions.
    fn next_seed(&mut self) -> u64 {
        let u = self.next_2d();
        mix64(((u.x.to_bits() as u64) << 32) | u.y.to_bits() as u64)
    }
}

/// Per-pixel seeds of the stratified samplers: a 32-bit sequence seed for
/// the permutations and a PCG32 stream per (pixel, sample) for the jitter.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PixelSeed(u64);

impl PixelSeed {
    pub(crate) fn new(seed: u64) -> Self {
        Self(mix64(seed ^ 0x243f_6a88_85a3_08d3))
    }

    #[inline]
    fn key(&self, pixel: u64) -> u64 {
        mix64(self.0 ^ mix64(pixel))
    }

    /// The pixel's sequence seed (Mitsuba's `compute_per_sequence_seed`).
    #[inline]
    pub(crate) fn sequence(&self, pixel: u64) -> u32 {
        (self.key(pixel) >> 32) as u32
    }

    /// The jitter generator of sample `index` of `pixel`.
    #[inline]
    pub(crate) fn rng(&self, pixel: u64, index: u32) -> Pcg32 {
        let k = self.key(pixel);
        Pcg32::new(mix64(k ^ index as u64), k)
    }
}

/// Which sampler to render with, and its options.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplerKind {
    /// `independent`.
    Independent,
    /// `stratified` with its `jitter` flag.
    Stratified {
        /// Jitter inside the stratum.
        jitter: bool,
    },
    /// `multijitter` with its `jitter` flag.
    Multijitter {
        /// Jitter inside the sub-stratum.
        jitter: bool,
    },
    /// `ldsampler`.
    LdSampler,
    /// `zsobol` (ours).
    ZSobol,
}

impl SamplerKind {
    /// The plugin names, in the order of the table above.
    pub const NAMES: &'static [&'static str] = &[
        "independent",
        "stratified",
        "multijitter",
        "ldsampler",
        "zsobol",
    ];

    /// The kind for a plugin name, with default options (`jitter` on).
    pub fn from_name(name: &str) -> Option<Self> {
        Some(match name {
            "independent" => Self::Independent,
            "stratified" => Self::Stratified { jitter: true },
            "multijitter" => Self::Multijitter { jitter: true },
            "ldsampler" => Self::LdSampler,
            "zsobol" => Self::ZSobol,
            _ => return None,
        })
    }

    /// The plugin name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Independent => "independent",
            Self::Stratified { .. } => "stratified",
            Self::Multijitter { .. } => "multijitter",
            Self::LdSampler => "ldsampler",
            Self::ZSobol => "zsobol",
        }
    }

    /// The samples per pixel this sampler renders when asked for `spp`
    /// (Mitsuba's `set_sample_count` rounding; at least 1).
    pub fn sample_count(&self, spp: u32) -> u32 {
        let spp = spp.max(1);
        match self {
            Self::Independent => spp,
            Self::Stratified { .. } => stratified::sample_count(spp),
            Self::Multijitter { .. } => multijitter::sample_count(spp),
            Self::LdSampler => ldsampler::sample_count(spp),
            Self::ZSobol => zsobol::sample_count(spp),
        }
    }
}

/// Every sampler, for the render loop.
#[derive(Clone, Debug)]
pub enum AnySampler {
    /// [`Independent`].
    Independent(Independent),
    /// [`Stratified`].
    Stratified(Stratified),
    /// [`Multijitter`].
    Multijitter(Multijitter),
    /// [`LdSampler`].
    LdSampler(LdSampler),
    /// [`ZSobol`].
    ZSobol(ZSobol),
}

macro_rules! dispatch {
    ($self:expr, $s:ident => $e:expr) => {
        match $self {
            AnySampler::Independent($s) => $e,
            AnySampler::Stratified($s) => $e,
            AnySampler::Multijitter($s) => $e,
            AnySampler::LdSampler($s) => $e,
            AnySampler::ZSobol($s) => $e,
        }
    };
}

impl AnySampler {
    /// A sampler of `kind` for `spp` samples per pixel (rounded by
    /// [`SamplerKind::sample_count`]) on a film of `film` = (width, height)
    /// pixels, whose pixel indices are `y·width + x`.
    pub fn new(kind: SamplerKind, spp: u32, seed: u64, film: (u32, u32)) -> Self {
        match kind {
            SamplerKind::Independent => Self::Independent(Independent::new(seed)),
            SamplerKind::Stratified { jitter } => {
                Self::Stratified(Stratified::new(spp, seed, jitter))
            }
            SamplerKind::Multijitter { jitter } => {
                Self::Multijitter(Multijitter::new(spp, seed, jitter))
            }
            SamplerKind::LdSampler => Self::LdSampler(LdSampler::new(spp, seed)),
            SamplerKind::ZSobol => Self::ZSobol(ZSobol::new(spp, seed, film.0, film.1)),
        }
    }
}

impl Sampler for AnySampler {
    #[inline]
    fn start(&mut self, pixel: u64, index: u32) {
        dispatch!(self, s => s.start(pixel, index))
    }

    #[inline]
    fn next_1d(&mut self) -> f32 {
        dispatch!(self, s => s.next_1d())
    }

    #[inline]
    fn next_2d(&mut self) -> Vec2 {
        dispatch!(self, s => s.next_2d())
    }
}
