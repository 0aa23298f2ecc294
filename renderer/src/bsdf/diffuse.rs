//! Lambertian reflection (Mitsuba `diffuse`): `f = ρ/π` for `wo`, `wi` both
//! above the surface, sampled with the cosine-weighted hemisphere.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `reflectance` | rgb or texture | 0.5 | diffuse albedo ρ (a bitmap is sRGB-decoded) |
//!
//! ```xml
//! <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.25, 0.7"/></bsdf>
//! ```

use super::{AnyBsdf, BsdfPlugin};
use super::{Bsdf, BsdfFlags, BsdfSample};
use crate::error::SceneError;
use crate::geometry::SurfaceInteraction;
use crate::loader::{color_param, Builder};
use crate::math::{warp, Rgb};
use crate::texture::Texture;
use crate::xml::Props;
use glam::{Vec2, Vec3};
use std::f32::consts::FRAC_1_PI;

/// A Lambertian BSDF with albedo `reflectance`.
#[derive(Clone, Copy, Debug)]
pub struct Diffuse {
    /// Albedo ρ.
    pub reflectance: Rgb,
}

/// The scene-lifetime `diffuse`: its albedo texture.
#[derive(Clone, Debug)]
pub struct DiffuseMaterial {
    /// Albedo ρ.
    pub reflectance: Texture,
}

impl DiffuseMaterial {
    /// `<bsdf type="diffuse">` (parameters in the table above).
    pub(crate) fn from_props(b: &mut Builder, p: &Props) -> Result<Self, SceneError> {
        Ok(Self {
            reflectance: color_param(b, p, "reflectance", Vec3::splat(0.5))?,
        })
    }
}

impl BsdfPlugin for DiffuseMaterial {
    #[inline]
    fn at(&self, si: &SurfaceInteraction) -> AnyBsdf {
        AnyBsdf::Diffuse(Diffuse {
            reflectance: self.reflectance.eval(si.uv),
        })
    }

    fn lobes(&self) -> BsdfFlags {
        BsdfFlags::DIFFUSE_REFLECTION
    }
}

impl Bsdf for Diffuse {
    fn flags(&self) -> BsdfFlags {
        BsdfFlags::DIFFUSE_REFLECTION
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> Rgb {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Rgb::ZERO;
        }
        self.reflectance * (FRAC_1_PI * wi.z)
    }

    #[inline]
    fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        warp::cosine_hemisphere_pdf(wi)
    }

    #[inline]
    fn sample(&self, wo: Vec3, _u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let wi = warp::square_to_cosine_hemisphere(u);
        let pdf = warp::cosine_hemisphere_pdf(wi);
        (pdf > 0.0).then_some(BsdfSample {
            wi,
            weight: self.reflectance,
            pdf,
            lobe: BsdfFlags::DIFFUSE_REFLECTION,
            eta: 1.0,
        })
    }
}
