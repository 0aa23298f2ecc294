//! sRGB transfer functions between 8-bit gamma-encoded values (as WIF colour
//! tables hold them once rescaled, `docs/wif.md` section 6) and the linear RGB
//! the crate uses everywhere.
//!
//! Reference: IEC 61966-2-1:1999 (sRGB), the piecewise curve with the linear
//! segment below 0.04045 (encoded) / 0.0031308 (linear).

/// Linear value of an 8-bit sRGB component (a table lookup).
pub fn srgb8_to_linear(v: u8) -> f32 {
    static TABLE: std::sync::OnceLock<[f32; 256]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|i| decode(i as u8)))[v as usize]
}

fn decode(v: u8) -> f32 {
    let c = v as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// 8-bit sRGB component of a linear value (clamped to `0..=1`, rounded).
pub fn linear_to_srgb8(v: f32) -> u8 {
    let c = v.clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round().clamp(0.0, 255.0) as u8
}

/// Linear RGB of an 8-bit sRGB triplet.
pub fn srgb8_to_linear3(c: [u8; 3]) -> [f32; 3] {
    c.map(srgb8_to_linear)
}

/// 8-bit sRGB triplet of a linear RGB colour.
pub fn linear_to_srgb8_3(c: [f32; 3]) -> [u8; 3] {
    c.map(linear_to_srgb8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_byte_round_trips() {
        for v in 0..=255u8 {
            assert_eq!(linear_to_srgb8(srgb8_to_linear(v)), v, "byte {v}");
        }
    }

    #[test]
    fn known_values() {
        assert_eq!(srgb8_to_linear(0), 0.0);
        assert!((srgb8_to_linear(255) - 1.0).abs() < 1e-6);
        // sRGB 0.5 encoded is about 0.214 linear.
        assert!((srgb8_to_linear(128) - 0.2158).abs() < 1e-3);
    }
}
