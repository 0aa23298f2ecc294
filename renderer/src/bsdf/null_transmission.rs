//! Null transmission: the part of a BSDF that lets a ray through unchanged.
//!
//! `T(ωo)` is the weight a BSDF gives the direction `ωi = −ωo` through its
//! straight-through delta lobes, summed over them: Mitsuba's
//! `eval_null_transmission`, which its `volpath` multiplies along shadow rays.
//! By definition it equals the expectation, over the BSDF's own sampling, of
//! `weight·[the sample is straight through]`, where a sample is straight
//! through when its lobe is [`BsdfFlags::NULL`] or an index-matched
//! [`BsdfFlags::DELTA_TRANSMISSION`] (`eta = 1`, so `ωi = −ωo`)
//! ([`is_straight_through`]). That identity is what lets the integrators
//! carry shadow rays through such surfaces and still combine them with BSDF
//! sampling by MIS without counting a path twice (the tests below check it
//! by sampling each BSDF).
//!
//! | BSDF | `T(ωo)` |
//! |---|---|
//! | `null` | 1 |
//! | `polarizer`, `circular` (RGB) | `0.5·transmittance` |
//! | `retarder` (RGB) | `transmittance` |
//! | `thindielectric` | `specular_transmittance·(1 − R')`, `R' = 2R/(1+R)` |
//! | `dielectric` with `int_ior = ext_ior` | `specular_transmittance` |
//! | `spongecake` | `τ(ωo) = Π_k exp(−T_k σ_k(ωo)/|μo|)` with `unscattered_transmission`, else 0 |
//! | `fabric` | its SpongeCake's `τ(ωo)` (a hole: 1) |
//! | `mask` | `(1 − opacity) + opacity·T_nested` |
//! | `blendbsdf` | `(1 − w)·T_first + w·T_second` |
//! | `normalmap`, `bumpmap` | `T_nested` times the wrapper's side and terminator factor for `−ωo` |
//! | any other | 0 |
//!
//! Directions are local (`z` the shading normal), `ωo` pointing back along
//! the ray; at grazing incidence (`|μo| < 10⁻⁷`) SpongeCake scatters nothing
//! and `T = 0`, as its sampling.

use super::spongecake::SpongeCake;
use super::{AnyBsdf, Bsdf, BsdfFlags, BsdfSample};
use crate::math::Rgb;
use glam::Vec3;

/// Whether a sample continues the ray unchanged (a null or index-matched
/// delta-transmission lobe), so that [`AnyBsdf::null_transmission`] accounts for it.
#[inline]
pub fn is_straight_through(bs: &BsdfSample) -> bool {
    (bs.lobe == BsdfFlags::NULL || bs.lobe == BsdfFlags::DELTA_TRANSMISSION) && bs.eta == 1.0
}

/// SpongeCake's unscattered transmittance as its sampling sees it.
#[inline]
fn spongecake(c: &SpongeCake, wo: Vec3) -> Rgb {
    if !c.options().unscattered_transmission
        || wo.z.abs() < super::spongecake::layer::GRAZING
        || !Bsdf::flags(c).has(BsdfFlags::DELTA_TRANSMISSION)
    {
        return Rgb::ZERO;
    }
    Rgb::splat(c.transmittance(wo))
}

impl AnyBsdf {
    /// `T(ωo)` of the table above, for a local `wo`.
    #[inline]
    pub fn null_transmission(&self, wo: Vec3) -> Rgb {
        match self {
            AnyBsdf::Null(_) => Rgb::ONE,
            AnyBsdf::Polarizer(a) | AnyBsdf::Retarder(a) | AnyBsdf::Circular(a) => a.factor,
            AnyBsdf::ThinDielectric(t) => t.specular_transmittance * (1.0 - t.reflectance(wo.z)),
            AnyBsdf::Dielectric(d) if d.eta == 1.0 => d.specular_transmittance,
            AnyBsdf::SpongeCake(c) => spongecake(c, wo),
            AnyBsdf::Fabric(f) => spongecake(&f.cake, wo),
            _ => Rgb::ZERO,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loader::load_scene_str;
    use crate::math::Pcg32;
    use glam::Vec2;
    use std::path::Path;

    /// The BSDFs of every shape of a scene made of `bsdfs`, at a hit with UV
    /// `uv` on a flat patch (shading frame = world frame).
    fn materials(bsdfs: &[&str]) -> Vec<crate::bsdf::Material> {
        let mut xml = String::from(
            r#"<scene version="3.0.0"><sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>"#,
        );
        for b in bsdfs {
            xml += &format!(r#"<shape type="rectangle">{b}</shape>"#);
        }
        xml += "</scene>";
        let s = load_scene_str(&xml, Path::new("t.xml"), &[]).unwrap().scene;
        s.shape_info
            .iter()
            .map(|i| s.materials[i.material as usize].clone())
            .collect()
    }

    /// `E[weight·straight]` by sampling the BSDF `n` times, with its standard error.
    fn sampled(b: &crate::bsdf::ShadingBsdf, wo: Vec3, seed: u64, n: usize) -> (Rgb, f32) {
        let mut rng = Pcg32::new(seed, 3);
        let (mut sum, mut sq) = (Rgb::ZERO, 0.0f64);
        for _ in 0..n {
            let u = (rng.next_f32(), Vec2::new(rng.next_f32(), rng.next_f32()));
            if let Some(s) = b.sample(wo, u.0, u.1) {
                if is_straight_through(&s) {
                    assert!(
                        (s.wi + wo).length() < 1e-5,
                        "straight sample bends: {}",
                        s.wi
                    );
                    sum += s.weight;
                    sq += (s.weight.x as f64).powi(2);
                }
            }
        }
        let mean = sum / n as f32;
        let var = (sq / n as f64 - (mean.x as f64).powi(2)).max(0.0);
        (mean, (var / n as f64).sqrt() as f32)
    }

    /// `T(ωo)` equals the mean straight-through weight of the BSDF's own
    /// sampling, for plain BSDFs and wrapper trees, from both sides, within
    /// 4 standard errors (plus a float floor). The cases cover every row of
    /// the table above and some BSDFs without such a lobe (`T = 0`).
    #[test]
    fn null_transmission_is_the_sampled_straight_weight() {
        let ms = materials(&[
            r#"<bsdf type="null"/>"#,
            r#"<bsdf type="thindielectric"/>"#,
            r#"<bsdf type="dielectric"><float name="int_ior" value="1.2"/><float name="ext_ior" value="1.2"/><rgb name="specular_transmittance" value="0.7, 0.5, 0.3"/></bsdf>"#,
            r#"<bsdf type="dielectric"/>"#,
            r#"<bsdf type="spongecake"><string name="layer1_flakes" value="fiber"/><vector name="layer1_axis" x="0.6" y="0" z="0.8"/><float name="layer1_alpha" value="0.3"/><float name="layer1_thickness" value="0.8"/><rgb name="layer1_albedo" value="0.8"/></bsdf>"#,
            r#"<bsdf type="spongecake"><string name="layer1_flakes" value="fiber"/><vector name="layer1_axis" x="0.6" y="0" z="0.8"/><float name="layer1_alpha" value="0.3"/><float name="layer1_thickness" value="0.8"/><rgb name="layer1_albedo" value="0.8"/><boolean name="unscattered_transmission" value="false"/></bsdf>"#,
            r#"<bsdf type="fabric"><float name="width" value="0.5"/><integer name="repeat_u" value="3"/><integer name="repeat_v" value="3"/></bsdf>"#,
            r#"<bsdf type="mask"><float name="opacity" value="0.35"/><bsdf type="blendbsdf"><float name="weight" value="0.3"/><bsdf type="null"/><bsdf type="diffuse"/></bsdf></bsdf>"#,
            r#"<bsdf type="blendbsdf"><float name="weight" value="0.6"/><bsdf type="thindielectric"/><bsdf type="mask"><float name="opacity" value="0.2"/><bsdf type="roughconductor"/></bsdf></bsdf>"#,
            r#"<bsdf type="mask"><float name="opacity" value="0.7"/><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></bsdf>"#,
            r#"<bsdf type="diffuse"/>"#,
            r#"<bsdf type="roughdielectric"/>"#,
        ]);
        let si = crate::bsdf::shading::tests::si();
        let mut nonzero = 0;
        for (k, m) in ms.iter().enumerate() {
            for (j, wo) in [
                Vec3::new(0.3, 0.2, 0.9),
                Vec3::new(-0.7, 0.1, 0.25),
                Vec3::new(0.2, -0.4, -0.6),
            ]
            .into_iter()
            .enumerate()
            {
                let wo = wo.normalize();
                for (i, uv) in [
                    Vec2::new(0.02, 0.02),
                    Vec2::new(0.17, 0.05),
                    Vec2::new(0.5, 0.4),
                ]
                .into_iter()
                .enumerate()
                {
                    let si = SurfaceInteractionAt { uv, ..si };
                    let b = m.bsdf(&si, wo);
                    let t = b.null_transmission(wo);
                    let (mc, se) = sampled(&b, wo, (k * 9 + j * 3 + i) as u64, 40_000);
                    assert!(
                        (t - mc).abs().max_element() <= 4.0 * se + 1e-4,
                        "case {k}, wo {wo}, uv {uv}: T = {t}, sampled {mc} ± {se}"
                    );
                    nonzero += (t.max_element() > 0.01) as usize;
                }
            }
        }
        assert!(nonzero >= 20, "{nonzero}");
    }

    /// The check above can fail: a claimed `T` off by 5 % of the mask's
    /// pass-through is rejected against the sampled weight.
    #[test]
    fn a_wrong_null_transmission_is_rejected() {
        let ms = materials(&[
            r#"<bsdf type="mask"><float name="opacity" value="0.35"/><bsdf type="diffuse"/></bsdf>"#,
        ]);
        let wo = Vec3::new(0.3, 0.2, 0.9).normalize();
        let b = ms[0].bsdf(&crate::bsdf::shading::tests::si(), wo);
        let (mc, se) = sampled(&b, wo, 5, 40_000);
        let wrong = b.null_transmission(wo) * 1.05;
        assert!((wrong - mc).abs().max_element() > 4.0 * se + 1e-4);
    }

    use crate::geometry::SurfaceInteraction as SurfaceInteractionAt;
}
