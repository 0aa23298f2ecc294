//! Fresnel equations (unpolarised), as Mitsuba's `fresnel.h`.

use crate::math::Rgb;

/// Dielectric Fresnel reflectance for `cos_theta_i` (signed: negative means
/// the ray arrives from inside) and relative IOR `eta = η_int/η_ext`.
/// Returns `(F, cos_theta_t, eta_it, eta_ti)`; `cos_theta_t` has the sign
/// opposite to `cos_theta_i`, and is 0 under total internal reflection.
#[inline]
pub fn fresnel_dielectric(cos_theta_i: f32, eta: f32) -> (f32, f32, f32, f32) {
    let outside = cos_theta_i >= 0.0;
    let (eta_it, eta_ti) = if outside {
        (eta, 1.0 / eta)
    } else {
        (1.0 / eta, eta)
    };
    let cos_t_sqr = 1.0 - eta_ti * eta_ti * (1.0 - cos_theta_i * cos_theta_i).max(0.0);
    if eta == 1.0 {
        return (0.0, -cos_theta_i, 1.0, 1.0);
    }
    if cos_t_sqr <= 0.0 {
        return (1.0, 0.0, eta_it, eta_ti);
    }
    let ci = cos_theta_i.abs();
    let ct = cos_t_sqr.sqrt();
    let a_s = (ci - eta_it * ct) / (ci + eta_it * ct);
    let a_p = (eta_it * ci - ct) / (eta_it * ci + ct);
    let f = 0.5 * (a_s * a_s + a_p * a_p);
    (f, if outside { -ct } else { ct }, eta_it, eta_ti)
}

/// Conductor Fresnel reflectance for complex IOR `eta + i·k` (per channel),
/// exact unpolarised form (Mitsuba `fresnel_conductor`).
#[inline]
pub fn fresnel_conductor(cos_theta_i: f32, eta: Rgb, k: Rgb) -> Rgb {
    let c = cos_theta_i.clamp(0.0, 1.0);
    Rgb::new(
        conductor_1(c, eta.x, k.x),
        conductor_1(c, eta.y, k.y),
        conductor_1(c, eta.z, k.z),
    )
}

fn conductor_1(cos_i: f32, eta: f32, k: f32) -> f32 {
    let (ci, eta, k) = (cos_i as f64, eta as f64, k as f64);
    let c2 = ci * ci;
    let s2 = 1.0 - c2;
    let eta2 = eta * eta;
    let k2 = k * k;
    let t0 = eta2 - k2 - s2;
    let a2b2 = (t0 * t0 + 4.0 * eta2 * k2).sqrt();
    let a = (0.5 * (a2b2 + t0)).max(0.0).sqrt();
    let t1 = a2b2 + c2;
    let t2 = 2.0 * ci * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = c2 * a2b2 + s2 * s2;
    let t4 = t2 * s2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    (0.5 * (rp + rs)) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        // Normal incidence: ((η−1)/(η+1))².
        let (f, ct, _, _) = fresnel_dielectric(1.0, 1.5);
        assert!((f - 0.04).abs() < 1e-6 && (ct + 1.0).abs() < 1e-6);
        // Total internal reflection from inside.
        assert_eq!(fresnel_dielectric(-0.1, 1.5).0, 1.0);
        // Grazing gives 1.
        assert!((fresnel_dielectric(1e-6, 1.5).0 - 1.0).abs() < 1e-4);
        // A conductor with η = 0, k = 1 (Mitsuba's "none") is a perfect mirror.
        let f = fresnel_conductor(0.3, Rgb::ZERO, Rgb::ONE);
        assert!((f - Rgb::ONE).abs().max_element() < 1e-6);
        // A conductor with k = 0 reduces to the dielectric.
        let fc = fresnel_conductor(0.7, Rgb::splat(1.5), Rgb::ZERO).x;
        assert!((fc - fresnel_dielectric(0.7, 1.5).0).abs() < 1e-5);
    }
}
