//! Scene-lifetime materials. At a hit, a material evaluates its textures and
//! builds a plain-value BSDF in the local shading frame (pbrt's two phases).
//!
//! `twosided` is handled here: the side is chosen by the sign of `wo` in the
//! shading frame, and a back-side BSDF sees `wo` and `wi` with z negated
//! (Mitsuba `twosided`).

use crate::bsdf::{AnyBsdf, Bsdf, BsdfFlags, BsdfSample, Conductor, Dielectric, Diffuse};
use crate::geometry::SurfaceInteraction;
use crate::math::{Frame, Rgb};
use crate::texture::Texture;
use glam::{Vec2, Vec3};

/// A material as loaded from the scene.
#[derive(Clone, Debug)]
pub enum Material {
    /// Lambertian reflection.
    Diffuse {
        /// Albedo.
        reflectance: Texture,
    },
    /// Smooth conductor.
    Conductor {
        /// Real IOR.
        eta: Rgb,
        /// Imaginary IOR.
        k: Rgb,
        /// Multiplier.
        specular_reflectance: Texture,
    },
    /// Smooth dielectric.
    Dielectric {
        /// Relative IOR.
        eta: f32,
        /// Reflection multiplier.
        specular_reflectance: Texture,
        /// Transmission multiplier.
        specular_transmittance: Texture,
    },
    /// Different (or the same) materials on the two sides.
    TwoSided {
        /// Front side (shading normal side).
        front: Box<Material>,
        /// Back side.
        back: Box<Material>,
    },
}

/// A BSDF placed in the world: the plain BSDF, its frame, and whether the
/// frame's z is mirrored (the back side of a `twosided`).
#[derive(Clone, Copy, Debug)]
pub struct ShadingBsdf {
    /// The BSDF in its local frame.
    pub bsdf: AnyBsdf,
    /// The shading frame.
    pub frame: Frame,
    /// Mirror local z (back side of a two-sided material).
    pub flip: bool,
}

impl ShadingBsdf {
    /// World to BSDF-local coordinates.
    #[inline]
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        let l = self.frame.to_local(v);
        if self.flip {
            Vec3::new(l.x, l.y, -l.z)
        } else {
            l
        }
    }

    /// BSDF-local to world coordinates.
    #[inline]
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        let v = if self.flip {
            Vec3::new(v.x, v.y, -v.z)
        } else {
            v
        };
        self.frame.to_world(v)
    }

    /// Lobes.
    #[inline]
    pub fn flags(&self) -> BsdfFlags {
        self.bsdf.flags()
    }

    /// `(f·|cos θi|, pdf)` for world directions.
    #[inline]
    pub fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        let (lo, li) = (self.to_local(wo), self.to_local(wi));
        (self.bsdf.eval(lo, li), self.bsdf.pdf(lo, li))
    }

    /// Samples a world direction; the sample's `wi` is in world space.
    #[inline]
    pub fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let s = self.bsdf.sample(self.to_local(wo), u_lobe, u)?;
        Some(BsdfSample {
            wi: self.to_world(s.wi),
            ..s
        })
    }
}

impl Material {
    /// Builds the BSDF at a hit; `wo` is the world direction toward the viewer.
    pub fn bsdf(&self, si: &SurfaceInteraction, wo: Vec3) -> ShadingBsdf {
        let mut m = self;
        let mut flip = false;
        if let Material::TwoSided { front, back } = m {
            flip = si.sh_frame.n.dot(wo) < 0.0;
            m = if flip { back } else { front };
        }
        let bsdf = match m {
            Material::Diffuse { reflectance } => AnyBsdf::Diffuse(Diffuse {
                reflectance: reflectance.eval(si.uv),
            }),
            Material::Conductor {
                eta,
                k,
                specular_reflectance,
            } => AnyBsdf::Conductor(Conductor {
                eta: *eta,
                k: *k,
                specular_reflectance: specular_reflectance.eval(si.uv),
            }),
            Material::Dielectric {
                eta,
                specular_reflectance,
                specular_transmittance,
            } => AnyBsdf::Dielectric(Dielectric {
                eta: *eta,
                specular_reflectance: specular_reflectance.eval(si.uv),
                specular_transmittance: specular_transmittance.eval(si.uv),
            }),
            // Nested two-sided materials are rejected at load time.
            Material::TwoSided { .. } => AnyBsdf::Diffuse(Diffuse {
                reflectance: Rgb::ZERO,
            }),
        };
        ShadingBsdf {
            bsdf,
            frame: si.sh_frame,
            flip,
        }
    }
}
