//! Spectra to linear RGB, exactly as Mitsuba 3.9.1's RGB variants convert
//! them at load time (`spectrum_list_to_srgb` in `src/core/spectrum.cpp`,
//! `Properties::get_texture` in `src/core/properties.cpp`).
//!
//! A `<spectrum name="..." value="400:0.1, 500:0.2, ...">` list (or a `.spd`
//! file: one `wavelength value` pair per line, `#` comments) is integrated
//! against the CIE 1931 2° colour-matching functions, then mapped to linear
//! sRGB (Rec. 709) with the XYZ → sRGB matrix:
//!
//! ```text
//! XYZ = (λmax − λmin) · N_Y / 1000 · Σ_{i<1000} cmf(λ_i) · s(λ_i) · [D65(λ_i) · N_D65]
//! λ_i = 360 + i/999 · (830 − 360) nm,  only where λ_first ≤ λ_i ≤ λ_last
//! ```
//!
//! with `s` the linear interpolant of the list (zero outside it: Mitsuba
//! skips those wavelengths), `N_Y = 1/106.7502593994140625` and `N_D65 =
//! 1/98.99741751876255` (Mitsuba's normalisations). The bracket is there for
//! reflectances and other unitless parameters, not for emitters:
//!
//! | use | D65 | clamp |
//! |---|---|---|
//! | reflectance (bounded) | yes | each channel to [0, 1] |
//! | emitter radiance, intensity, irradiance | no | below at 0 |
//! | unbounded (a conductor's `eta`, `k`) | yes | below at 0 |
//!
//! A single-valued `<spectrum value="v">` is grey `v` for a reflectance but
//! `v · M · (1, 1, 1)` = `v · (1.204794, 0.948291, 0.908916)` for an emitter
//! (an equal-energy spectrum is not white in sRGB, whose white is D65; Mitsuba
//! does this so that its RGB and spectral variants agree).
//!
//! The tables are the CIE 1931 2° standard observer and the CIE D65
//! illuminant at 5 nm from 360 to 830 nm (CIE 015:2018), as float32; Mitsuba
//! interpolates them linearly and so does [`cie1931_xyz`]. They were read back
//! from Mitsuba 3.9.1 (`mi.cie1931_xyz`, `mi.cie_d65` at the 95 knots in the
//! `scalar_rgb` variant) and agree with the CIE's published values.

/// First tabulated wavelength (nm).
pub const CIE_MIN: f64 = 360.0;
/// Last tabulated wavelength (nm).
pub const CIE_MAX: f64 = 830.0;
const SAMPLES: usize = 95;
/// Mitsuba's `MI_CIE_Y_NORMALIZATION`.
const Y_NORMALIZATION: f64 = 1.0 / 106.750_259_399_414_06;
/// Mitsuba's `MI_CIE_D65_NORMALIZATION`.
const D65_NORMALIZATION: f64 = 1.0 / 98.997_417_518_762_55;

/// Mitsuba's `xyz_to_srgb` (rows).
const XYZ_TO_SRGB: [[f64; 3]; 3] = [
    [3.240479, -1.537150, -0.498535],
    [-0.969256, 1.875991, 0.041556],
    [0.055648, -0.204043, 1.057311],
];

/// How a converted spectrum is used (see the table in the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpectrumUse {
    /// A reflectance or other unitless parameter: through D65, clamped to [0, 1].
    Reflectance,
    /// Emitted radiance: no illuminant, clamped below at 0.
    Emission,
    /// An unbounded unitless parameter (a conductor's `eta`, `k`: Mitsuba's
    /// `get_unbounded_texture`): through D65, clamped below at 0.
    Unbounded,
}

/// Linear interpolation in a 95-entry table at `w` nm (0 outside the range).
fn table(t: &[f32; SAMPLES], w: f64) -> f64 {
    if !(CIE_MIN..=CIE_MAX).contains(&w) {
        return 0.0;
    }
    let x = (w - CIE_MIN) * ((SAMPLES - 1) as f64 / (CIE_MAX - CIE_MIN));
    let i0 = (x as usize).min(SAMPLES - 2);
    let f = x - i0 as f64;
    (1.0 - f) * t[i0] as f64 + f * t[i0 + 1] as f64
}

/// The CIE 1931 colour-matching functions at `w` nm.
pub fn cie1931_xyz(w: f64) -> [f64; 3] {
    [table(&CIE_X, w), table(&CIE_Y, w), table(&CIE_Z, w)]
}

/// The D65 illuminant at `w` nm, normalised as Mitsuba's `cie_d65`.
pub fn cie_d65(w: f64) -> f64 {
    table(&D65, w) * D65_NORMALIZATION
}

fn xyz_to_srgb(xyz: [f64; 3]) -> [f64; 3] {
    XYZ_TO_SRGB.map(|r| r[0] * xyz[0] + r[1] * xyz[1] + r[2] * xyz[2])
}

/// A `wavelength:value` list (wavelengths increasing, at least two) to linear
/// RGB, with the clamp of the use; also returns whether a clamp applied
/// (Mitsuba warns "clamping out-of-gamut color").
pub fn list_to_rgb(pairs: &[(f64, f64)], usage: SpectrumUse) -> ([f32; 3], bool) {
    const STEPS: usize = 1000;
    let mut xyz = [0.0f64; 3];
    let (first, last) = match (pairs.first(), pairs.last()) {
        (Some(a), Some(b)) if pairs.len() >= 2 => (a.0, b.0),
        _ => return ([0.0; 3], false),
    };
    for i in 0..STEPS {
        let w = CIE_MIN + (i as f64 / (STEPS - 1) as f64) * (CIE_MAX - CIE_MIN);
        if w < first || w > last {
            continue;
        }
        // The interval [w0, w1] holding w (Mitsuba's find_interval).
        let k = pairs
            .partition_point(|p| p.0 <= w)
            .saturating_sub(1)
            .min(pairs.len() - 2);
        let ((w0, v0), (w1, v1)) = (pairs[k], pairs[k + 1]);
        let v = ((w - w1) * v0 + (w0 - w) * v1) / (w0 - w1);
        let weight = match usage {
            SpectrumUse::Reflectance | SpectrumUse::Unbounded => v * cie_d65(w),
            SpectrumUse::Emission => v,
        };
        for (acc, c) in xyz.iter_mut().zip(cie1931_xyz(w)) {
            *acc += c * weight;
        }
    }
    let norm = (CIE_MAX - CIE_MIN) * Y_NORMALIZATION / STEPS as f64;
    let rgb = xyz_to_srgb(xyz.map(|x| x * norm)).map(|x| x as f32);
    clamp(rgb, usage)
}

/// A single-valued spectrum `v` to linear RGB (module docs).
pub fn uniform_to_rgb(v: f64, usage: SpectrumUse) -> [f32; 3] {
    match usage {
        SpectrumUse::Reflectance | SpectrumUse::Unbounded => [v as f32; 3],
        SpectrumUse::Emission => xyz_to_srgb([1.0; 3]).map(|x| (v * x) as f32),
    }
}

fn clamp(rgb: [f32; 3], usage: SpectrumUse) -> ([f32; 3], bool) {
    let (lo, hi) = match usage {
        SpectrumUse::Reflectance => (0.0, 1.0),
        SpectrumUse::Emission | SpectrumUse::Unbounded => (0.0, f32::INFINITY),
    };
    let out = rgb.map(|x| x.clamp(lo, hi));
    (out, out != rgb)
}

/// Parses a `.spd` file's text as Mitsuba does: per line a wavelength and a
/// value separated by spaces, `#` to the end of the line is a comment, blank
/// lines are skipped. Errors name the 1-based line.
pub fn parse_spd(text: &str) -> Result<Vec<(f64, f64)>, (usize, String)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        let fields: Vec<&str> = line
            .split([' ', '\t', '\r'])
            .filter(|s| !s.is_empty())
            .collect();
        if fields.is_empty() {
            continue;
        }
        if fields.len() != 2 {
            return Err((
                i + 1,
                format!(
                    "expected \"wavelength value\", found {} numbers",
                    fields.len()
                ),
            ));
        }
        let num = |s: &str| -> Result<f64, (usize, String)> {
            s.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| (i + 1, format!("\"{s}\" is not a finite number")))
        };
        let (w, v) = (num(fields[0])?, num(fields[1])?);
        if let Some(&(prev, _)) = out.last() {
            if !(w > prev) {
                return Err((
                    i + 1,
                    format!("wavelength {w} does not increase (after {prev})"),
                ));
            }
        }
        out.push((w, v));
    }
    if out.len() < 2 {
        return Err((
            text.lines().count().max(1),
            "a spectrum needs at least two wavelength value lines".into(),
        ));
    }
    Ok(out)
}

/// CIE 1931 x̄ at 360, 365, ..., 830 nm.
pub(crate) const CIE_X: [f32; 95] = [
    0.0001299,
    0.0002321,
    0.0004149,
    0.0007416,
    0.001368,
    0.002236,
    0.004243,
    0.00765,
    0.01431,
    0.02319,
    0.04351,
    0.07763,
    0.13438,
    0.21477,
    0.2839,
    0.3285,
    0.34828,
    0.34806,
    0.3362,
    0.3187,
    0.2908,
    0.2511,
    0.19536,
    0.1421,
    0.09564,
    0.05795001,
    0.03201,
    0.0147,
    0.0049,
    0.0024,
    0.0093,
    0.0291,
    0.06327,
    0.1096,
    0.1655,
    0.2257499,
    0.2904,
    0.3597,
    0.4334499,
    0.5120501,
    0.5945,
    0.6784,
    0.7621,
    0.8425,
    0.9163,
    0.9786,
    1.0263,
    1.0567,
    1.0622,
    1.0456,
    1.0026,
    0.9384,
    0.8544499,
    0.7514,
    0.6424,
    0.5419,
    0.4479,
    0.3608,
    0.2835,
    0.2187,
    0.1649,
    0.1212,
    0.0874,
    0.0636,
    0.04677,
    0.0329,
    0.0227,
    0.01584,
    0.01135916,
    0.008110916,
    0.005790346,
    0.004109457,
    0.002899327,
    0.00204919,
    0.001439971,
    0.0009999493,
    0.0006900786,
    0.0004760213,
    0.0003323011,
    0.0002348261,
    0.0001661505,
    0.000117413,
    8.307527e-05,
    5.870652e-05,
    4.150994e-05,
    2.935326e-05,
    2.067383e-05,
    1.455977e-05,
    1.025398e-05,
    7.221456e-06,
    5.085868e-06,
    3.581652e-06,
    2.522525e-06,
    1.776509e-06,
    1.251141e-06,
];
/// CIE 1931 ȳ.
pub(crate) const CIE_Y: [f32; 95] = [
    3.917e-06, 6.965e-06, 1.239e-05, 2.202e-05, 3.9e-05, 6.4e-05, 0.00012, 0.000217, 0.000396,
    0.00064, 0.00121, 0.00218, 0.004, 0.0073, 0.0116, 0.01684, 0.023, 0.0298, 0.038, 0.048, 0.06,
    0.0739, 0.09098, 0.1126, 0.13902, 0.1693, 0.20802, 0.2586, 0.323, 0.4073, 0.503, 0.6082, 0.71,
    0.7932, 0.862, 0.9148501, 0.954, 0.9803, 0.9949501, 1.0, 0.995, 0.9786, 0.952, 0.9154, 0.87,
    0.8163, 0.757, 0.6949, 0.631, 0.5668, 0.503, 0.4412, 0.381, 0.321, 0.265, 0.217, 0.175, 0.1382,
    0.107, 0.0816, 0.061, 0.04458, 0.032, 0.0232, 0.017, 0.01192, 0.00821, 0.005723, 0.004102,
    0.002929, 0.002091, 0.001484, 0.001047, 0.00074, 0.00052, 0.0003611, 0.0002492, 0.0001719,
    0.00012, 8.48e-05, 6e-05, 4.24e-05, 3e-05, 2.12e-05, 1.499e-05, 1.06e-05, 7.4657e-06,
    5.2578e-06, 3.7029e-06, 2.6078e-06, 1.8366e-06, 1.2934e-06, 9.1093e-07, 6.4153e-07, 4.5181e-07,
];
/// CIE 1931 z̄.
pub(crate) const CIE_Z: [f32; 95] = [
    0.0006061,
    0.001086,
    0.001946,
    0.003486,
    0.006450001,
    0.01054999,
    0.02005001,
    0.03621,
    0.06785001,
    0.1102,
    0.2074,
    0.3713,
    0.6456,
    1.0390501,
    1.3856,
    1.62296,
    1.74706,
    1.7826,
    1.77211,
    1.7441,
    1.6692,
    1.5281,
    1.28764,
    1.0419,
    0.8129501,
    0.6162,
    0.46518,
    0.3533,
    0.272,
    0.2123,
    0.1582,
    0.1117,
    0.07824999,
    0.05725001,
    0.04216,
    0.02984,
    0.0203,
    0.0134,
    0.008749999,
    0.005749999,
    0.0039,
    0.002749999,
    0.0021,
    0.0018,
    0.001650001,
    0.0014,
    0.0011,
    0.001,
    0.0008,
    0.0006,
    0.00034,
    0.00024,
    0.00019,
    1e-04,
    4.999999e-05,
    3e-05,
    2e-05,
    1e-05,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
];
/// CIE D65 relative spectral power (100 at 560 nm).
pub(crate) const D65: [f32; 95] = [
    46.6383, 49.3637, 52.0891, 51.0323, 49.9755, 52.3118, 54.6482, 68.7015, 82.7549, 87.1204,
    91.486, 92.4589, 93.4318, 90.057, 86.6823, 95.7736, 104.865, 110.936, 117.008, 117.41, 117.812,
    116.336, 114.861, 115.392, 115.923, 112.367, 108.811, 109.082, 109.354, 108.578, 107.802,
    106.296, 104.79, 106.239, 107.689, 106.047, 104.405, 104.225, 104.046, 102.023, 100.0, 98.1671,
    96.3342, 96.0611, 95.788, 92.2368, 88.6856, 89.3459, 90.0062, 89.8026, 89.5991, 88.6489,
    87.6987, 85.4936, 83.2886, 83.4939, 83.6992, 81.863, 80.0268, 80.1207, 80.2146, 81.2462,
    82.2778, 80.281, 78.2842, 74.0027, 69.7213, 70.6652, 71.6091, 72.979, 74.349, 67.9765, 61.604,
    65.7448, 69.8856, 72.4863, 75.087, 69.3398, 63.5927, 55.0054, 46.4182, 56.6118, 66.8054,
    65.0941, 63.3828, 63.8434, 64.304, 61.8779, 59.4519, 55.7054, 51.959, 54.6998, 57.4406,
    58.8765, 60.3125,
];

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f32; 3], b: [f32; 3]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 2e-6 * y.abs().max(1.0))
    }

    /// Expected values: what Mitsuba 3.9.1 (scalar_rgb) reads back through
    /// `mi.traverse` for the same spectra, printed by
    /// `reference/spectra/mitsuba_conversion.py` (run once, pasted here).
    #[test]
    // The expected values are pasted as the script printed them (9 digits).
    #[allow(clippy::excessive_precision)]
    fn spectra_match_mitsuba() {
        let refl = |v: &[(f64, f64)]| list_to_rgb(v, SpectrumUse::Reflectance).0;
        let emit = |v: &[(f64, f64)]| list_to_rgb(v, SpectrumUse::Emission).0;
        let list = [(400.0, 0.2), (500.0, 0.5), (600.0, 0.8), (700.0, 0.3)];
        assert!(
            close(refl(&list), [0.755029976, 0.641415298, 0.32323873]),
            "{:?}",
            refl(&list)
        );
        let clamp = [(400.0, 0.9), (550.0, 1.5), (700.0, -0.5)];
        assert!(
            close(refl(&clamp), [0.437585086, 1.0, 1.0]),
            "{:?}",
            refl(&clamp)
        );
        assert!(list_to_rgb(&clamp, SpectrumUse::Reflectance).1);
        let spd = parse_spd(include_str!("../../../reference/spectra/white.spd")).unwrap();
        assert_eq!(spd.len(), 8);
        assert!(
            close(refl(&spd), [0.754209697, 0.673538446, 0.456056505]),
            "{:?}",
            refl(&spd)
        );
        let cbox = [(400.0, 1.0), (500.0, 8.0), (600.0, 15.6), (700.0, 18.4)];
        assert!(
            close(emit(&cbox), [20.741684, 10.8156376, 3.2593801]),
            "{:?}",
            emit(&cbox)
        );
        let neg = [(400.0, -1.0), (500.0, 2.0), (700.0, 3.0)];
        assert!(
            close(emit(&neg), [3.13288021, 2.20385408, 0.305139452]),
            "{:?}",
            emit(&neg)
        );
        assert_eq!(uniform_to_rgb(0.5, SpectrumUse::Reflectance), [0.5; 3]);
        assert!(close(
            uniform_to_rgb(10.0, SpectrumUse::Emission),
            [12.0479393, 9.48291016, 9.08916092]
        ));
    }

    /// Independent checks of the tables: D65 is 100 at 560 nm, ȳ peaks at
    /// 1 near 555 nm, and a flat reflectance of 1 is white (D65 is sRGB's
    /// white point, to the precision of the matrix: within 0.5 %).
    #[test]
    fn tables_and_white() {
        assert_eq!(D65[40], 100.0);
        assert!((cie1931_xyz(555.0)[1] - 1.0).abs() < 1e-3);
        assert_eq!(cie1931_xyz(300.0), [0.0; 3]);
        let (white, _) = list_to_rgb(&[(360.0, 1.0), (830.0, 1.0)], SpectrumUse::Reflectance);
        for c in white {
            assert!((c - 1.0).abs() < 5e-3, "{white:?}");
        }
    }

    #[test]
    fn spd_errors_name_the_line() {
        assert_eq!(
            parse_spd("400 1\n\n# c\n500 2 # c\n").unwrap(),
            [(400.0, 1.0), (500.0, 2.0)]
        );
        assert_eq!(parse_spd("400 1\n500 x\n").unwrap_err().0, 2);
        assert_eq!(parse_spd("400 1\n300 2\n").unwrap_err().0, 2);
        assert_eq!(parse_spd("400 1 3\n").unwrap_err().0, 1);
        assert!(parse_spd("400 1\n").is_err());
        assert!(parse_spd("400 nan\n500 1").is_err());
    }
}
