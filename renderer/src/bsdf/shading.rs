//! The BSDF at a hit: a tree of the wrappers' nodes over plain BSDFs.
//!
//! [`Material::bsdf`] walks the scene-lifetime material from the root: a
//! plain BSDF plugin becomes a leaf (its BSDF built once, with the frame it
//! lives in), a wrapper adds its node over its children's nodes. The tree is
//! evaluated per query exactly as Mitsuba's wrappers nest: each node
//! combines its children's `eval`/`pdf`/`sample` by its own rule
//! ([`super::blendbsdf`], [`super::mask`], [`super::normalmap`]; `twosided`
//! is resolved while building, by the side `wo` lies on, and leaves no
//! node). Nothing limits the depth; the first two leaves and wrappers live
//! on the stack, more spill to the heap.
//!
//! Frames: every leaf holds the world frame its BSDF sees. A back side of
//! `twosided` mirrors local `z` (the frame's normal is negated, which is the
//! same arithmetic as negating `z` of local directions), and a normal or
//! bump map replaces the frame by the perturbed one, built in its parent's
//! frame.

use super::blendbsdf::BlendNode;
use super::mask::MaskNode;
use super::normalmap::PerturbedNode;
use super::{AnyBsdf, Bsdf, BsdfFlags, BsdfSample, Material};
use crate::geometry::SurfaceInteraction;
use crate::math::{Frame, Rgb};
use glam::{Vec2, Vec3};
use smallvec::SmallVec;

/// The frame a subtree is built in.
#[derive(Clone, Copy, Debug)]
pub struct HitFrame {
    /// World frame (its `n` negated on a back side of `twosided`).
    pub frame: Frame,
    /// Whether an odd number of `twosided` back sides lies above.
    pub flipped: bool,
}

/// Where a subtree is built: the hit, the viewer's world direction `wo`,
/// and the frame.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'a> {
    /// The surface interaction.
    pub si: &'a SurfaceInteraction,
    /// World direction toward the viewer.
    pub wo: Vec3,
    /// The frame the subtree lives in.
    pub frame: HitFrame,
    /// The per-sample seed of BSDFs whose `eval` is stochastic (the random
    /// walk of SpongeCake): drawn from the sampler by the integrator
    /// ([`crate::sampler::Sampler::next_seed`]), 0 when none was drawn.
    pub seed: u64,
}

impl Hit<'_> {
    /// The same hit in another frame.
    pub fn with_frame(self, frame: HitFrame) -> Self {
        Self { frame, ..self }
    }
}

/// A node of the tree: a leaf or a wrapper, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeRef {
    /// Index into the leaves.
    Leaf(u32),
    /// Index into the wrappers.
    Wrapper(u32),
}

/// A plain BSDF in the world frame it lives in.
#[derive(Clone, Copy, Debug)]
pub struct Leaf {
    /// The BSDF, in its local frame.
    pub bsdf: AnyBsdf,
    /// Its frame.
    pub frame: Frame,
}

/// A wrapper's node.
#[derive(Clone, Copy, Debug)]
pub enum Wrapper {
    /// `blendbsdf`.
    Blend(BlendNode),
    /// `mask`.
    Mask(MaskNode),
    /// `normalmap` and `bumpmap`.
    Perturbed(PerturbedNode),
}

/// The nodes of one hit.
#[derive(Clone, Debug, Default)]
pub struct HitTree {
    leaves: SmallVec<[Leaf; 2]>,
    wrappers: SmallVec<[Wrapper; 2]>,
}

impl HitTree {
    /// Adds a plain BSDF in `frame`.
    pub fn leaf(&mut self, bsdf: AnyBsdf, frame: HitFrame) -> NodeRef {
        self.leaves.push(Leaf {
            bsdf,
            frame: frame.frame,
        });
        NodeRef::Leaf(self.leaves.len() as u32 - 1)
    }

    /// Adds a wrapper node (its children already added).
    pub fn wrapper(&mut self, w: Wrapper) -> NodeRef {
        self.wrappers.push(w);
        NodeRef::Wrapper(self.wrappers.len() as u32 - 1)
    }

    /// The lobes of the subtree `n`.
    pub fn flags(&self, n: NodeRef) -> BsdfFlags {
        match n {
            NodeRef::Leaf(i) => self.leaves[i as usize].bsdf.flags(),
            NodeRef::Wrapper(i) => match &self.wrappers[i as usize] {
                Wrapper::Blend(b) => self.flags(b.first).union(self.flags(b.second)),
                Wrapper::Mask(m) => {
                    let f = self.flags(m.nested);
                    if m.opacity < 1.0 {
                        f.union(BsdfFlags::NULL)
                    } else {
                        f
                    }
                }
                Wrapper::Perturbed(p) => self.flags(p.nested),
            },
        }
    }

    /// `(f·|cos θi|, pdf)` of the subtree `n` for world directions.
    #[inline]
    pub fn eval_pdf(&self, n: NodeRef, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        match n {
            NodeRef::Leaf(i) => {
                let l = &self.leaves[i as usize];
                let (a, b) = (l.frame.to_local(wo), l.frame.to_local(wi));
                (l.bsdf.eval(a, b), l.bsdf.pdf(a, b))
            }
            NodeRef::Wrapper(i) => match &self.wrappers[i as usize] {
                Wrapper::Blend(b) => b.eval_pdf(self, wo, wi),
                Wrapper::Mask(m) => m.eval_pdf(self, wo, wi),
                Wrapper::Perturbed(p) => p.eval_pdf(self, wo, wi),
            },
        }
    }

    /// The null transmission of the subtree `n` for the world direction `wo`
    /// ([`super::null_transmission`]).
    pub fn null_transmission(&self, n: NodeRef, wo: Vec3) -> Rgb {
        match n {
            NodeRef::Leaf(i) => {
                let l = &self.leaves[i as usize];
                l.bsdf.null_transmission(l.frame.to_local(wo))
            }
            NodeRef::Wrapper(i) => match &self.wrappers[i as usize] {
                Wrapper::Blend(b) => b.null_transmission(self, wo),
                Wrapper::Mask(m) => m.null_transmission(self, wo),
                Wrapper::Perturbed(p) => p.null_transmission(self, wo),
            },
        }
    }

    /// Samples the subtree `n`; the sample's `wi` is in world space.
    #[inline]
    pub fn sample(&self, n: NodeRef, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        match n {
            NodeRef::Leaf(i) => {
                let l = &self.leaves[i as usize];
                let s = l.bsdf.sample(l.frame.to_local(wo), u_lobe, u)?;
                Some(BsdfSample {
                    wi: l.frame.to_world(s.wi),
                    ..s
                })
            }
            NodeRef::Wrapper(i) => match &self.wrappers[i as usize] {
                Wrapper::Blend(b) => b.sample(self, wo, u_lobe, u),
                Wrapper::Mask(m) => m.sample(self, wo, u_lobe, u),
                Wrapper::Perturbed(p) => p.sample(self, wo, u_lobe, u),
            },
        }
    }
}

/// A material's BSDF at one hit, in world space.
#[derive(Clone, Debug)]
pub struct ShadingBsdf {
    tree: HitTree,
    root: NodeRef,
}

impl ShadingBsdf {
    /// Lobes.
    #[inline]
    pub fn flags(&self) -> BsdfFlags {
        self.tree.flags(self.root)
    }

    /// `(f·|cos θi|, pdf)` for world directions.
    #[inline]
    pub fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Rgb, f32) {
        self.tree.eval_pdf(self.root, wo, wi)
    }

    /// The weight of the straight-through lobes for the world direction `wo`
    /// (toward the viewer): what a shadow ray along `−wo` keeps
    /// ([`super::null_transmission`]).
    #[inline]
    pub fn null_transmission(&self, wo: Vec3) -> Rgb {
        self.tree.null_transmission(self.root, wo)
    }

    /// Samples a world direction; the sample's `wi` is in world space. A
    /// continuous sample of zero weight is `None`.
    #[inline]
    pub fn sample(&self, wo: Vec3, u_lobe: f32, u: Vec2) -> Option<BsdfSample> {
        let bs = self.tree.sample(self.root, wo, u_lobe, u)?;
        (bs.weight.max_element() > 0.0 || bs.lobe.has(BsdfFlags::DELTA)).then_some(bs)
    }
}

impl Material {
    /// Builds the BSDF at a hit; `wo` is the world direction toward the viewer.
    /// A stochastic BSDF ([`Material::stochastic`]) gets seed 0: use
    /// [`Material::bsdf_seeded`] where samples must be independent.
    pub fn bsdf(&self, si: &SurfaceInteraction, wo: Vec3) -> ShadingBsdf {
        self.bsdf_seeded(si, wo, 0)
    }

    /// Builds the BSDF at a hit with the per-sample `seed` of the BSDFs whose
    /// `eval` is stochastic (mixed with the directions they are evaluated at).
    pub fn bsdf_seeded(&self, si: &SurfaceInteraction, wo: Vec3, seed: u64) -> ShadingBsdf {
        let mut tree = HitTree::default();
        let frame = HitFrame {
            frame: si.sh_frame,
            flipped: false,
        };
        let root = self.add_to(
            &mut tree,
            Hit {
                si,
                wo,
                frame,
                seed,
            },
        );
        ShadingBsdf { tree, root }
    }

    /// The null transmission at a hit for the world direction `wo` (toward
    /// the viewer; [`super::null_transmission`]): what a shadow ray along
    /// `−wo` keeps. `fabric` computes it from its layers' extinction alone
    /// ([`super::FabricMaterial::null_transmission`]); the others build
    /// their BSDF and ask it.
    #[inline]
    pub fn null_transmission(&self, si: &SurfaceInteraction, wo: Vec3) -> Rgb {
        match self {
            Material::Fabric(f) => f.null_transmission(si, wo),
            _ => self.bsdf(si, wo).null_transmission(wo),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::bsdf::microfacet::{Microfacet, MicrofacetType, Roughness};
    use crate::bsdf::rough_plastic::CoatingTables;
    use crate::bsdf::{
        BlendBsdf, DiffuseMaterial, Mask, PlasticMaterial, RoughConductor, RoughConductorMaterial,
        RoughDielectricMaterial, RoughPlasticMaterial,
    };
    use crate::math::Frame;
    use crate::texture::Texture;

    pub(crate) fn si() -> SurfaceInteraction {
        SurfaceInteraction {
            p: Vec3::ZERO,
            t: 1.0,
            n: Vec3::Z,
            sh_frame: Frame {
                s: Vec3::X,
                t: Vec3::Y,
                n: Vec3::Z,
            },
            uv: Vec2::new(0.3, 0.4),
            dp_du: Vec3::X,
            dp_dv: Vec3::Y,
            tangent_sign: 0.0,
            shape: 0,
            prim: 0,
        }
    }

    pub(crate) fn diffuse(r: f32) -> Box<Material> {
        Box::new(Material::Diffuse(DiffuseMaterial {
            reflectance: Texture::Constant(Rgb::splat(r)),
        }))
    }

    /// Samples `m`'s BSDF at [`si`] `n` times: every continuous sample's pdf
    /// and weight must agree with `eval_pdf`, a pass-through continues the
    /// ray. Returns the sum of the continuous samples' weights (red) and the
    /// fraction of pass-throughs.
    fn sample_tree(m: &Material, wo: Vec3, seed: (u64, u64), n: usize) -> (f64, f64) {
        let b = m.bsdf(&si(), wo);
        let mut rng = crate::math::Pcg32::new(seed.0, seed.1);
        let (mut sum, mut nulls) = (0.0f64, 0usize);
        for _ in 0..n {
            let u = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
            let Some(s) = b.sample(wo, u.0, u.1) else {
                continue;
            };
            if s.lobe == BsdfFlags::NULL {
                assert_eq!(s.wi, -wo);
                nulls += 1;
                continue;
            }
            let (f, p) = b.eval_pdf(wo, s.wi);
            assert!((p - s.pdf).abs() <= 1e-3 * p, "{p} vs {}", s.pdf);
            let w = s.weight.max_element();
            assert!(
                (f / p - s.weight).abs().max_element() <= 1e-3 * w + 1e-6,
                "{} vs {}",
                f / p,
                s.weight
            );
            sum += s.weight.x as f64;
        }
        (sum, nulls as f64 / n as f64)
    }

    /// Blend: eval is the weighted sum; sampled weights equal eval/pdf; the
    /// sampled albedo equals the blend of albedos (white furnace of the mixture).
    #[test]
    fn blend_and_mask_consistency() {
        let rc = Box::new(Material::RoughConductor(RoughConductorMaterial {
            roughness: Roughness {
                kind: MicrofacetType::Ggx,
                alpha_u: Texture::Constant(Rgb::splat(0.3)),
                alpha_v: Texture::Constant(Rgb::splat(0.3)),
                sample_visible: true,
            },
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Texture::Constant(Rgb::ONE),
        }));
        let blend = Material::BlendBsdf(BlendBsdf {
            weight: Texture::Constant(Rgb::splat(0.3)),
            first: diffuse(0.8),
            second: rc,
        });
        let masked = Material::Mask(Mask {
            opacity: Texture::Constant(Rgb::splat(0.6)),
            nested: Box::new(blend.clone()),
        });
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        for (m, opacity) in [(&blend, 1.0f32), (&masked, 0.6)] {
            let n = 200_000;
            let (sum, frac_null) = sample_tree(m, wo, (1, 2), n);
            assert!(
                (frac_null - (1.0 - opacity as f64)).abs() < 5e-3,
                "{frac_null}"
            );
            // Albedo of the opaque part: 0.7·0.8 + 0.3·A(rough mirror).
            let mirror = RoughConductor {
                distr: Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true),
                eta: Rgb::ZERO,
                k: Rgb::ONE,
                specular_reflectance: Rgb::ONE,
            };
            let a = crate::bsdf::testing::checks::albedo_by_sampling(&mirror, wo, 9, 400_000);
            let albedo = sum / n as f64 / opacity as f64;
            let expected = 0.7 * 0.8 + 0.3 * a.mean.x as f64;
            assert!((albedo - expected).abs() < 5e-3, "{albedo} vs {expected}");
        }
    }

    /// A blend of a continuous and a delta child: `blend(0.5; diffuse 0.8,
    /// smooth conductor with specular reflectance s)`. Its albedo is, by
    /// linearity, `0.5·0.8 + 0.5·s` (the mirror's albedo is `s`, the
    /// diffuse's 0.8): 0.4 for a black mirror, 0.9 for a white one. A delta
    /// sample carries only the mirror's own weight `s`, never the diffuse
    /// child's value in the mirror direction (which the diffuse child's own
    /// samples already count). Mitsuba 3.9.1 adds it (module docs of
    /// `blendbsdf`) and returns 0.496 for the black mirror under a white
    /// furnace; this test fails on that estimator.
    #[test]
    fn blend_with_a_delta_child_keeps_energy() {
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        for s in [0.0f32, 1.0] {
            let blend = Material::BlendBsdf(BlendBsdf {
                weight: Texture::Constant(Rgb::splat(0.5)),
                first: diffuse(0.8),
                second: Box::new(Material::Conductor(crate::bsdf::ConductorMaterial {
                    eta: Rgb::ZERO,
                    k: Rgb::ONE,
                    specular_reflectance: Texture::Constant(Rgb::splat(s)),
                })),
            });
            let b = blend.bsdf(&si(), wo);
            let mut rng = crate::math::Pcg32::new(3, 4);
            let n = 400_000;
            let mut sum = 0.0f64;
            for _ in 0..n {
                let (u1, u) = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
                let Some(bs) = b.sample(wo, u1, u) else {
                    continue;
                };
                if bs.lobe.has(BsdfFlags::DELTA) {
                    assert!(
                        (bs.weight.x - s).abs() < 1e-5,
                        "delta weight {} for a mirror of reflectance {s}",
                        bs.weight.x
                    );
                }
                sum += bs.weight.x as f64;
            }
            // Standard deviation of the mean: at most 0.8/sqrt(n) ≈ 1.3e-3.
            let albedo = sum / n as f64;
            let expected = 0.5 * 0.8 + 0.5 * s as f64;
            assert!((albedo - expected).abs() < 5e-3, "{albedo} vs {expected}");
        }
    }

    /// A tree three levels deep, `blend(0.4; blend(0.5; diffuse 0.8,
    /// mask(0.5; diffuse 0.6)), twosided(mask(0.7; rough mirror)))`, seen
    /// from both sides: sampled pdfs and weights agree with `eval_pdf`, the
    /// pass-through fraction is `0.6·0.5·0.5 + 0.4·0.3 = 0.27`, and the
    /// sampled albedo is the mixture of the leaves' albedos computed
    /// separately (`0.6·(0.5·0.8 + 0.25·0.6) + 0.28·A(mirror)`) on the front;
    /// on the back only the rough mirror's side reflects (diffuse and masks
    /// are one-sided), `0.28·A(mirror)` with the mask's pass-through.
    #[test]
    fn deep_tree_consistency() {
        let c = |v: f32| Texture::Constant(Rgb::splat(v));
        let rc = Material::RoughConductor(RoughConductorMaterial {
            roughness: Roughness {
                kind: MicrofacetType::Ggx,
                alpha_u: c(0.3),
                alpha_v: c(0.3),
                sample_visible: true,
            },
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: c(1.0),
        });
        let tree = Material::BlendBsdf(BlendBsdf {
            weight: c(0.4),
            first: Box::new(Material::BlendBsdf(BlendBsdf {
                weight: c(0.5),
                first: diffuse(0.8),
                second: Box::new(Material::Mask(Mask {
                    opacity: c(0.5),
                    nested: diffuse(0.6),
                })),
            })),
            second: Box::new(Material::Mask(Mask {
                opacity: c(0.7),
                nested: Box::new(Material::TwoSided(crate::bsdf::TwoSided {
                    front: Box::new(rc),
                    back: None,
                })),
            })),
        });
        let mirror = RoughConductor {
            distr: Microfacet::new(MicrofacetType::Ggx, 0.3, 0.3, true),
            eta: Rgb::ZERO,
            k: Rgb::ONE,
            specular_reflectance: Rgb::ONE,
        };
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        let a = crate::bsdf::testing::checks::albedo_by_sampling(&mirror, wo, 9, 400_000);
        let a = a.mean.x as f64;
        for (wo, expected) in [
            (wo, 0.6 * (0.5 * 0.8 + 0.25 * 0.6) + 0.28 * a),
            (-wo, 0.28 * a),
        ] {
            let n = 400_000;
            let (sum, frac_null) = sample_tree(&tree, wo, (5, 6), n);
            assert!((frac_null - 0.27).abs() < 4e-3, "{frac_null}");
            let albedo = sum / n as f64;
            assert!((albedo - expected).abs() < 5e-3, "{albedo} vs {expected}");
        }
    }

    /// `eval` and `pdf` of materials built as the loader builds them agree with
    /// Mitsuba 3.9.1 (`scalar_rgb`, `BSDF.eval_pdf`) at fixed direction pairs to
    /// 1e-3 relative: the microfacet terms, the rough-plastic tables (`t(μ)`,
    /// `R_int`), the nonlinear term and the lobe-selection weights.
    #[test]
    #[allow(clippy::excessive_precision)] // Mitsuba's printed values, kept as printed
    fn matches_mitsuba_values() {
        type Row = ([f32; 3], f32);
        #[rustfmt::skip]
        let expected: [(&str, [Row; 4]); 6] = [
        ("rp_beck", [([3.669164330e-02, 9.099860489e-02, 2.267659903e-01], 0.27472326159477234), ([1.709433459e-02, 5.128300190e-02, 1.367546767e-01], 0.13633114099502563), ([6.300610304e-02, 1.240808144e-01, 2.767675817e-01], 0.3601192235946655), ([1.602976397e-02, 4.808929190e-02, 1.282381117e-01], 0.14910505712032318)]),
        ("rp_ggx_nl", [([3.160367161e-02, 5.843885243e-02, 1.540502012e-01], 0.30394601821899414), ([2.567885257e-02, 4.264406487e-02, 1.030896083e-01], 0.22258096933364868), ([3.612839803e-02, 6.653570384e-02, 1.748742163e-01], 0.3415655493736267), ([8.978334256e-03, 2.433446608e-02, 7.904699445e-02], 0.15068471431732178)]),
        ("rc_ggx_aniso", [([5.109941959e-01, 5.053445697e-01, 5.059610009e-01], 0.5518653392791748), ([5.269403104e-03, 5.209805444e-03, 5.224843044e-03], 0.005866378545761108), ([4.267773032e-02, 4.220663384e-02, 4.225747660e-02], 0.045987896621227264), ([3.841950384e-04, 3.798868274e-04, 3.804462613e-04], 0.0004419762990437448)]),
        ("rc_beck", [([6.410006881e-01, 4.173019230e-01, 3.439138532e-01], 0.6733880043029785), ([2.573915422e-01, 1.692633778e-01, 1.427508444e-01], 0.2717496454715729), ([6.857079864e-01, 4.464140236e-01, 3.677364886e-01], 0.7202695608139038), ([1.400020206e-03, 9.121429757e-04, 7.557262434e-04], 0.0014726488152518868)]),
        ("rd_ggx", [([1.740555465e-02, 1.740555465e-02, 1.740555465e-02], 0.03920948877930641), ([2.074370719e-02, 2.074370719e-02, 2.074370719e-02], 0.047009121626615524), ([5.934100226e-02, 5.934100226e-02, 5.934100226e-02], 0.13347460329532623), ([0.000000000e+00, 0.000000000e+00, 0.000000000e+00], 0.0)]),
        ("pl_nl", [([1.751769334e-01, 2.620077506e-02, 1.227829512e-02], 0.2502218782901764), ([1.104258746e-01, 1.651612110e-02, 7.739840075e-03], 0.13240982592105865), ([1.969510168e-01, 2.945747226e-02, 1.380445901e-02], 0.2810452878475189), ([1.037015170e-01, 1.551037654e-02, 7.268524729e-03], 0.1476450115442276)]),
        ];
        let pairs = [
            (Vec3::new(0.3, 0.1, 0.9), Vec3::new(-0.4, 0.2, 0.8)),
            (Vec3::new(0.8, -0.2, 0.3), Vec3::new(-0.5, 0.5, 0.6)),
            (Vec3::new(0.1, 0.0, 1.0), Vec3::new(0.2, 0.0, 0.98)),
            (Vec3::new(0.6, 0.3, 0.5), Vec3::new(0.1, -0.6, 0.4)),
        ];
        let c = |v: f32| Texture::Constant(Rgb::splat(v));
        let rough = |kind, au: f32, av: f32| Roughness {
            kind,
            alpha_u: c(au),
            alpha_v: c(av),
            sample_visible: true,
        };
        let air = 1.000277f32;
        let blue = Texture::Constant(Rgb::new(0.1, 0.3, 0.8));
        let red = Texture::Constant(Rgb::new(0.8, 0.2, 0.1));
        let rp = |kind, alpha: f32, nonlinear| {
            Material::RoughPlastic(RoughPlasticMaterial {
                distr: Microfacet::new(kind, alpha, alpha, true),
                eta: 1.49 / air,
                diffuse_reflectance: blue.clone(),
                specular_reflectance: c(1.0),
                nonlinear,
                specular_sampling_weight: 1.0 / (0.4 + 1.0),
                tables: Box::new(CoatingTables::new(kind, alpha, 1.49 / air)),
            })
        };
        let (al, cu) = (
            crate::bsdf::conductor::conductor_preset("Al").unwrap(),
            crate::bsdf::conductor::conductor_preset("Cu").unwrap(),
        );
        let materials = [
            rp(MicrofacetType::Beckmann, 0.1, false),
            rp(MicrofacetType::Ggx, 0.3, true),
            Material::RoughConductor(RoughConductorMaterial {
                roughness: rough(MicrofacetType::Ggx, 0.05, 0.35),
                eta: al.0,
                k: al.1,
                specular_reflectance: c(1.0),
            }),
            Material::RoughConductor(RoughConductorMaterial {
                roughness: rough(MicrofacetType::Beckmann, 0.3, 0.3),
                eta: cu.0,
                k: cu.1,
                specular_reflectance: c(1.0),
            }),
            Material::RoughDielectric(RoughDielectricMaterial {
                roughness: rough(MicrofacetType::Ggx, 0.15, 0.15),
                eta: 1.5 / air,
                specular_reflectance: c(1.0),
                specular_transmittance: c(1.0),
            }),
            Material::Plastic(PlasticMaterial {
                eta: 1.49 / air,
                diffuse_reflectance: red.clone(),
                specular_reflectance: c(1.0),
                nonlinear: true,
                specular_sampling_weight: 1.0 / (1.1 / 3.0 + 1.0),
            }),
        ];
        for ((name, rows), m) in expected.iter().zip(&materials) {
            for ((wo, wi), (f_mi, p_mi)) in pairs.iter().zip(rows) {
                let (wo, mut wi) = (wo.normalize(), wi.normalize());
                if name.starts_with("rd") {
                    wi.z = -wi.z;
                }
                let (f, p) = m.bsdf(&si(), wo).eval_pdf(wo, wi);
                let close = |a: f32, b: f32| (a - b).abs() <= 1e-3 * b.abs() + 1e-7;
                assert!(
                    close(p, *p_mi),
                    "{name} wo {wo} wi {wi}: pdf {p} vs Mitsuba {p_mi}"
                );
                for k in 0..3 {
                    assert!(
                        close(f[k], f_mi[k]),
                        "{name} wo {wo} wi {wi}: eval {f} vs Mitsuba {f_mi:?}"
                    );
                }
            }
        }
    }
}
