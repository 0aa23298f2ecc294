//! Homogeneous participating medium (Mitsuba `homogeneous`): constant
//! extinction `σ_t` and single-scattering albedo `α` (so scattering
//! `σ_s = α σ_t` and absorption `σ_a = (1 − α) σ_t`) with a phase
//! function ([`crate::phase`]). The transmittance over a distance `t` is
//! `T(t) = exp(−σ_t t)` per channel.
//!
//! | parameter | type | default | meaning |
//! |---|---|---|---|
//! | `sigma_t` | float, rgb or spectrum | 1 | extinction, per scene unit (an rgb must lie in [0, 1] as Mitsuba's RGB variants require: use `scale` for denser media) |
//! | `albedo` | float, rgb or spectrum | 0.75 | single-scattering albedo, in [0, 1] |
//! | `scale` | float | 1 | factor on `sigma_t` (e.g. 1000 for coefficients per millimetre in a scene in metres) |
//! | `sample_emitters` | boolean | true | scattering events sample emitters (next-event estimation); false: light is found by phase sampling only |
//! | `has_spectral_extinction` | boolean | true | accepted; Mitsuba's switch between two unbiased estimators, here always the spectral one below (the same expectation) |
//! | (nested `<phase>`) | phase | `isotropic` | the phase function, at most one |
//!
//! A spatially varying albedo (`<volume>`) is not supported (an error).
//!
//! ## Free-flight sampling
//!
//! A distance is sampled in one colour channel `c`, picked uniformly for
//! each flight: `t = −ln(1 − u)/σ_t,c`. The flight's density is the mixture
//! over channels, `p(t) = ⅓ Σ_c σ_t,c exp(−σ_t,c t)` for an event before the
//! segment's end and `P = ⅓ Σ_c exp(−σ_t,c t_max)` for none (the balance
//! heuristic over channels: spectral MIS), and the throughput is multiplied
//! by `T(t) σ_s / p(t)` or `T(t_max) / P`. This is exact (unbiased) for
//! every channel, also where one channel's `σ_t` is 0, and reduces to
//! Mitsuba's `σ_s/σ_t` and 1 for a grey `σ_t`. Mitsuba's `volpath` picks
//! one channel per path and divides by that channel's density alone: the
//! same expectation, with more noise in coloured media. References:
//! E. Woodcock et al., "Techniques used in the GEM code for Monte Carlo
//! neutronics calculations", 1965 (delta tracking, exact here since the
//! majorant is `σ_t`); J. Novák, I. Georgiev, J. Hanika, W. Jarosz, "Monte
//! Carlo Methods for Volumetric Light Transport Simulation", Eurographics
//! STAR 2018, §4 and §6 (spectral MIS); Mitsuba 3
//! `src/media/homogeneous.cpp`, `src/render/medium.cpp`.
//!
//! ```xml
//! <medium type="homogeneous" name="interior">
//!     <rgb name="albedo" value="0.99, 0.9, 0.96"/>
//!     <float name="sigma_t" value="5"/>
//!     <phase type="hg"><float name="g" value="0.7"/></phase>
//! </medium>
//! ```

use super::FreeFlight;
use crate::error::{SceneError, Warning};
use crate::math::Rgb;
use crate::phase::{AnyPhase, Isotropic};
use crate::xml::Props;

/// A homogeneous medium.
#[derive(Clone, Debug)]
pub struct Homogeneous {
    /// Extinction per scene unit (`scale` applied), per channel, ≥ 0.
    pub sigma_t: Rgb,
    /// Single-scattering albedo, per channel, in [0, 1].
    pub albedo: Rgb,
    /// The phase function.
    pub phase: AnyPhase,
    /// Whether scattering events sample emitters.
    pub sample_emitters: bool,
}

/// `σ t` with `0·∞ = 0` (no extinction over an infinite segment).
#[inline]
fn optical_depth(sigma: Rgb, t: f32) -> Rgb {
    Rgb::select(sigma.cmpeq(Rgb::ZERO), Rgb::ZERO, sigma * t)
}

impl Homogeneous {
    /// `<medium type="homogeneous">` (parameters in the table above).
    pub(crate) fn from_props(
        p: &Props,
        phase: Option<AnyPhase>,
        _warnings: &mut Vec<Warning>,
    ) -> Result<Self, SceneError> {
        let in_unit = |name: &str, default: f32| -> Result<Rgb, SceneError> {
            if let Some(child) = p.named_child(name) {
                return Err(SceneError::invalid(
                    child.loc.clone(),
                    format!(
                        "{name} of a homogeneous medium: a <{} type=\"{}\"> is not supported; \
                         expected a float, rgb or spectrum",
                        child.tag, child.plugin
                    ),
                ));
            }
            let v = p.rgb(name, Rgb::splat(default))?;
            if !(v.min_element() >= 0.0 && v.max_element() <= 1.0) {
                return Err(SceneError::bad_value(
                    p.loc_of(name),
                    name,
                    format!("{}, {}, {}", v.x, v.y, v.z),
                    "values in [0, 1] (Mitsuba's RGB variants require it; use scale for a denser medium)",
                ));
            }
            Ok(v)
        };
        // A float sigma_t may exceed 1 (Mitsuba reads it as a uniform value).
        let sigma_is_float = matches!(
            p.node().prop("sigma_t").map(|q| &q.value),
            Some(crate::xml::Value::Float(_) | crate::xml::Value::Int(_))
        );
        let sigma_t = if sigma_is_float {
            let s = p.float("sigma_t", 1.0)?;
            if !(s >= 0.0) {
                return Err(SceneError::bad_value(
                    p.loc_of("sigma_t"),
                    "sigma_t",
                    s.to_string(),
                    "an extinction coefficient ≥ 0",
                ));
            }
            Rgb::splat(s)
        } else {
            in_unit("sigma_t", 1.0)?
        };
        let albedo = in_unit("albedo", 0.75)?;
        let scale = p.float("scale", 1.0)?;
        if !(scale >= 0.0) {
            return Err(SceneError::bad_value(
                p.loc_of("scale"),
                "scale",
                scale.to_string(),
                "a factor ≥ 0",
            ));
        }
        let sigma_t = sigma_t * scale;
        if !sigma_t.is_finite() {
            return Err(SceneError::bad_value(
                p.loc_of("scale"),
                "scale",
                scale.to_string(),
                "a finite extinction sigma_t·scale",
            ));
        }
        let sample_emitters = p.bool("sample_emitters", true)?;
        p.bool("has_spectral_extinction", true)?;
        Ok(Self {
            sigma_t,
            albedo,
            phase: phase.unwrap_or(AnyPhase::Isotropic(Isotropic)),
            sample_emitters,
        })
    }

    /// `T(t) = exp(−σ_t t)`, with `T(∞) = 1` in a channel where `σ_t = 0`.
    #[inline]
    pub fn transmittance(&self, t: f32) -> Rgb {
        (-optical_depth(self.sigma_t, t)).exp()
    }

    /// Samples a free-flight distance (module docs): `u` picks the channel
    /// (its first third is red) and, rescaled, the distance
    /// `−ln(1 − u′)/σ_t,c` (infinite where `σ_t,c = 0`).
    #[inline]
    pub fn sample_distance(&self, u: f32) -> f32 {
        let scaled = (u * 3.0).min(3.0 - 3.0 * f32::EPSILON);
        let c = scaled as usize;
        let u = scaled - c as f32;
        let sigma_c = self.sigma_t[c];
        if sigma_c > 0.0 {
            -(1.0 - u).ln() / sigma_c
        } else {
            f32::INFINITY
        }
    }

    /// The throughput factor of a flight sampled by
    /// [`Homogeneous::sample_distance`] that ends at `t`: `T(t) σ_s / p(t)`
    /// when it scatters there, `T(t) / P(no event before t)` when it reaches
    /// a surface (or infinity) at `t`. 0 where the density is 0 or not finite.
    pub fn free_flight_weight(&self, t: f32, scattered: bool) -> Rgb {
        let sigma = self.sigma_t;
        // exp(−σ t) relative to the channel of least extinction, which
        // cancels in the ratios and keeps the denominator from underflowing.
        let e = (-optical_depth(sigma - Rgb::splat(sigma.min_element()), t)).exp();
        if scattered {
            let pdf = (sigma * e).dot(Rgb::ONE) / 3.0;
            if pdf > 0.0 && pdf.is_finite() {
                sigma * self.albedo * e / pdf
            } else {
                Rgb::ZERO
            }
        } else {
            let p = e.dot(Rgb::ONE) / 3.0;
            if p > 0.0 {
                e / p
            } else {
                Rgb::ZERO
            }
        }
    }

    /// Free-flight sampling over a segment `[0, t_max)`: the distance of
    /// [`Homogeneous::sample_distance`], clipped to `t_max`, with its weight.
    pub fn sample_free_flight(&self, t_max: f32, u: f32) -> FreeFlight {
        let t = self.sample_distance(u);
        let scattered = t < t_max;
        let end = if scattered { t } else { t_max };
        FreeFlight {
            t: end,
            scattered,
            weight: self.free_flight_weight(end, scattered),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Pcg32;

    fn medium(sigma_t: Rgb, albedo: Rgb) -> Homogeneous {
        Homogeneous {
            sigma_t,
            albedo,
            phase: AnyPhase::Isotropic(Isotropic),
            sample_emitters: true,
        }
    }

    /// Grey extinction: the sampled distances follow exp(σ) — the
    /// fraction escaping a segment is exp(−σ t_max) and the mean free path
    /// of those that scatter is the truncated exponential's mean
    /// `1/σ − t_max e^{−σ t_max} / (1 − e^{−σ t_max})` (closed forms).
    #[test]
    fn grey_free_paths_are_exponential() {
        let m = medium(Rgb::splat(2.0), Rgb::splat(0.6));
        let (n, t_max) = (400_000, 0.8f32);
        let mut rng = Pcg32::new(7, 1);
        let (mut escaped, mut sum_t) = (0usize, 0.0f64);
        for _ in 0..n {
            let f = m.sample_free_flight(t_max, rng.next_f32());
            if f.scattered {
                sum_t += f.t as f64;
                assert!((f.weight - Rgb::splat(0.6)).abs().max_element() < 1e-5);
            } else {
                escaped += 1;
                assert!((f.weight - Rgb::ONE).abs().max_element() < 1e-5);
            }
        }
        let p_esc = (-2.0f64 * 0.8).exp();
        let frac = escaped as f64 / n as f64;
        let sd = (p_esc * (1.0 - p_esc) / n as f64).sqrt();
        assert!((frac - p_esc).abs() < 5.0 * sd, "escape {frac} vs {p_esc}");
        let mean = sum_t / (n - escaped) as f64;
        let expect = 0.5 - 0.8 * p_esc / (1.0 - p_esc);
        assert!(
            (mean - expect).abs() < 2e-3,
            "mean free path {mean} vs {expect}"
        );
    }

    /// Coloured extinction: for each channel, the estimator's expectation
    /// of `weight·g(t)` equals `∫ σ_s e^{−σ t} g(t) dt + e^{−σ t_max} g(t_max)`
    /// (here with `g(t) = cos t`, closed form), also in a channel with σ = 0.
    #[test]
    fn spectral_estimator_is_unbiased_per_channel() {
        let sigma = Rgb::new(3.0, 0.5, 0.0);
        let albedo = Rgb::new(0.9, 0.5, 0.7);
        let m = medium(sigma, albedo);
        let t_max = 1.3f32;
        let n = 1_000_000;
        let mut rng = Pcg32::new(3, 9);
        let mut sum = [0.0f64; 3];
        let mut sum2 = [0.0f64; 3];
        for _ in 0..n {
            let f = m.sample_free_flight(t_max, rng.next_f32());
            let g = (f.t as f64).cos();
            for c in 0..3 {
                let v = f.weight[c] as f64 * g;
                sum[c] += v;
                sum2[c] += v * v;
            }
        }
        for c in 0..3 {
            let (s, a, tm) = (sigma[c] as f64, albedo[c] as f64, t_max as f64);
            // ∫0^tm a s e^{-s t} cos t dt = a s (s - e^{-s tm}(s cos tm - sin tm)) / (s² + 1)
            let scatter = a * s * (s - (-s * tm).exp() * (s * tm.cos() - tm.sin())) / (s * s + 1.0);
            let expect = scatter + (-s * tm).exp() * tm.cos();
            let mean = sum[c] / n as f64;
            let var = sum2[c] / n as f64 - mean * mean;
            let sd = (var / n as f64).sqrt();
            assert!(
                (mean - expect).abs() < 5.0 * sd + 1e-6,
                "channel {c}: {mean} vs {expect} (sd {sd})"
            );
        }
    }

    #[test]
    fn transmittance_is_beer_lambert() {
        let m = medium(Rgb::new(1.0, 0.0, 2.0), Rgb::ONE);
        let t = m.transmittance(0.5);
        assert!(
            (t - Rgb::new((-0.5f32).exp(), 1.0, (-1.0f32).exp()))
                .abs()
                .max_element()
                < 1e-6
        );
        assert_eq!(m.transmittance(f32::INFINITY), Rgb::new(0.0, 1.0, 0.0));
    }

    fn error(medium: &str) -> String {
        crate::loader::load_test_scene(&format!(
            "<shape type=\"sphere\"><bsdf type=\"null\"/>\n{medium}</shape>"
        ))
        .err()
        .expect("an error")
        .to_string()
    }

    #[test]
    fn hostile_parameters_are_errors_with_their_line() {
        for (m, what) in [
            (
                r#"<medium type="homogeneous" name="interior"><float name="sigma_t" value="-1"/></medium>"#,
                "sigma_t",
            ),
            (
                r#"<medium type="homogeneous" name="interior"><rgb name="sigma_t" value="2, 1, 0.5"/></medium>"#,
                "[0, 1]",
            ),
            (
                r#"<medium type="homogeneous" name="interior"><rgb name="albedo" value="1.5, 0.5, 0.2"/></medium>"#,
                "albedo",
            ),
            (
                r#"<medium type="homogeneous" name="interior"><float name="scale" value="-2"/></medium>"#,
                "scale",
            ),
            (
                r#"<medium type="homogeneous" name="interior"><float name="sigmat" value="1"/></medium>"#,
                "sigmat",
            ),
            (
                r#"<medium type="heterogeneous" name="interior"/>"#,
                "heterogeneous",
            ),
            (r#"<medium type="fog" name="interior"/>"#, "homogeneous"),
            (
                r#"<medium type="homogeneous" name="interior"><phase type="isotropic"/><phase type="hg"/></medium>"#,
                "phase",
            ),
            (r#"<medium type="homogeneous" name="inside"/>"#, "inside"),
        ] {
            let e = error(m);
            assert!(e.contains(what) && e.contains("test.xml:4:"), "{m}: {e}");
        }
    }

    #[test]
    fn defaults_and_scale_as_mitsuba() {
        let s = crate::loader::load_test_scene(
            r#"<shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior"><float name="scale" value="10"/></medium></shape>"#,
        )
        .unwrap()
        .scene;
        let crate::medium::Medium::Homogeneous(m) = &s.media[0];
        assert_eq!(m.sigma_t, Rgb::splat(10.0));
        assert_eq!(m.albedo, Rgb::splat(0.75));
        assert_eq!(m.phase, AnyPhase::Isotropic(Isotropic));
        assert!(m.sample_emitters);
        assert_eq!(s.shape_info[0].interior, Some(0));
        assert_eq!(s.shape_info[0].exterior, None);
    }
}
