//! Colour vocabulary: textile colour words to linear RGB, with modifiers, and
//! CIELAB with the CIEDE2000 colour difference.
//!
//! Lookup order (`docs/fabric-knowledge.md` section 7): our curated textile
//! table first (so `navy`, `indigo`, `khaki` and `linen` mean what a weaver
//! means, not CSS's saturated values), then the xkcd colour survey (CC0), then
//! the CSS named colours (MIT). Both lists are embedded from
//! `fabric/data/colors/` (licenses and provenance in its `SOURCES.md`). Crude
//! and compound (`blue/green`) xkcd names are skipped.
//!
//! Modifiers act in CIELAB: `dark`/`deep` scale L* down, `light`/`pale`
//! raise L* and lower chroma, `bright`/`vivid` raise chroma, `dusty`/`muted`
//! lower it; `heathered`/`melange`/`marled` do not change the colour but ask
//! the albedo for fleck noise.
//!
//! References: CIE 15:2004 (CIELAB, D65); G. Sharma, W. Wu, E. N. Dalal, "The
//! CIEDE2000 color-difference formula: implementation notes, supplementary
//! test data, and mathematical observations", Color Res. Appl. 30(1), 2005,
//! eqs. 1-22 (the tests use its Table 1 pairs).

use fabric::color::srgb8_to_linear;
use std::collections::BTreeMap;

const XKCD: &str = include_str!("../../data/colors/xkcd-colors.tsv");
const CSS: &str = include_str!("../../data/colors/css-color-names.json");

/// The curated textile colours (sRGB hex), `docs/fabric-knowledge.md` section 7
/// plus a few weaving words of ours (marked in the source).
const TEXTILE: &[(&str, u32)] = &[
    ("raw denim", 0x22304D),
    ("rinse denim", 0x22304D),
    ("denim", 0x22304D),
    ("indigo", 0x263A6B),
    ("mid-wash denim", 0x4A6A9A),
    ("light-wash denim", 0x8FA9C8),
    ("navy", 0x1F2A44),
    ("navy blue", 0x1F2A44),
    ("charcoal", 0x36393D),
    ("oxford grey", 0x5F5F62),
    ("heather grey", 0x9A9A98),
    ("heather gray", 0x9A9A98),
    ("black", 0x151515),
    ("optic white", 0xF5F5F2),
    ("white", 0xF5F5F2),
    ("natural", 0xE8DCC0),
    ("undyed", 0xE8DCC0),
    ("ecru", 0xE8DCC0),
    ("oatmeal", 0xD8CCB4),
    ("cream", 0xF1E7CF),
    ("ivory", 0xF4EEDB),
    ("flax", 0xC9B99A),
    ("natural linen", 0xC9B99A),
    ("khaki", 0xC3B091),
    ("stone", 0xB8AB95),
    ("tan", 0xD2B48C),
    ("camel", 0xC19A6B),
    ("chocolate brown", 0x4A2C1D),
    ("chocolate", 0x4A2C1D),
    ("rust", 0xA2492A),
    ("madder red", 0xA33A32),
    ("madder", 0xA33A32),
    ("burgundy", 0x6D1F2F),
    ("oxblood", 0x4A1C1C),
    ("mustard", 0xC9A227),
    ("olive", 0x5B5D3A),
    ("loden", 0x4F5A3A),
    ("bottle green", 0x0F3D2E),
    ("forest green", 0x224A2F),
    ("teal", 0x1F6F6B),
    ("royal blue", 0x2B4FA2),
    ("powder blue", 0xAFC6DE),
    ("blush pink", 0xE8BFB6),
    ("blush", 0xE8BFB6),
    ("champagne", 0xE9D8B8),
    // ours: textile greys and browns the table implies
    ("grey", 0x7E7E7C),
    ("gray", 0x7E7E7C),
    ("heather brown", 0x7A6450),
    ("light blue", 0x9DB7D5),
    ("chambray blue", 0x8FA9C8),
];

/// xkcd names never offered (crude or misleading for cloth).
const XKCD_SKIP: &[&str] = &[
    "puke",
    "shit",
    "poo",
    "vomit",
    "barf",
    "booger",
    "baby shit",
    "puke",
];

/// A named colour.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedColor {
    /// The name as matched (lower case).
    pub name: String,
    /// Linear RGB.
    pub rgb: [f32; 3],
    /// Which vocabulary: `textile`, `xkcd` or `css`.
    pub source: &'static str,
}

/// The colour vocabulary.
#[derive(Clone, Debug)]
pub struct Vocabulary {
    entries: Vec<NamedColor>,
}

fn hex_to_linear(h: u32) -> [f32; 3] {
    [
        srgb8_to_linear((h >> 16) as u8),
        srgb8_to_linear((h >> 8) as u8),
        srgb8_to_linear(h as u8),
    ]
}

/// The CSS list: one JSON object of `"name": "#rrggbb"` (embedded, so its
/// parsing is checked by the tests; a failure would leave the CSS names out,
/// never the textile or xkcd ones).
fn css_names() -> BTreeMap<String, String> {
    serde_json::from_str(CSS).unwrap_or_default()
}

fn parse_hex(s: &str) -> Option<u32> {
    let s = s.trim().trim_start_matches('#');
    if s.len() != 6 {
        return None;
    }
    u32::from_str_radix(s, 16).ok()
}

impl Vocabulary {
    /// The embedded vocabulary (textile, then xkcd, then CSS).
    pub fn embedded() -> Self {
        let mut entries: Vec<NamedColor> = TEXTILE
            .iter()
            .map(|&(n, h)| NamedColor {
                name: n.to_string(),
                rgb: hex_to_linear(h),
                source: "textile",
            })
            .collect();
        for line in XKCD.lines().skip(1) {
            let mut f = line.split('\t');
            let (Some(name), Some(hex)) = (f.next(), f.next()) else {
                continue;
            };
            if name.contains('/') || XKCD_SKIP.iter().any(|s| name.contains(s)) {
                continue;
            }
            if let Some(h) = parse_hex(hex) {
                entries.push(NamedColor {
                    name: name.to_string(),
                    rgb: hex_to_linear(h),
                    source: "xkcd",
                });
            }
        }
        for (name, hex) in css_names() {
            if let Some(h) = parse_hex(&hex) {
                entries.push(NamedColor {
                    name,
                    rgb: hex_to_linear(h),
                    source: "css",
                });
            }
        }
        Self { entries }
    }

    /// The first entry named exactly `name` (spaces and hyphens equivalent).
    pub fn lookup(&self, name: &str) -> Option<&NamedColor> {
        let norm = |s: &str| s.replace('-', " ");
        let n = norm(name);
        self.entries.iter().find(|e| norm(&e.name) == n)
    }

    /// Number of names known.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether the vocabulary is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

/// A colour modifier word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Modifier {
    /// `dark`, `deep`.
    Dark,
    /// `light`, `pale`, `pastel`.
    Light,
    /// `bright`, `vivid`.
    Bright,
    /// `dusty`, `muted`, `faded`.
    Muted,
    /// `heathered`, `melange`, `marled`: fleck noise, colour unchanged.
    Heathered,
}

impl Modifier {
    /// The modifier a word names.
    pub fn from_word(w: &str) -> Option<Self> {
        Some(match w {
            "dark" | "deep" => Self::Dark,
            "light" | "pale" | "pastel" => Self::Light,
            "bright" | "vivid" => Self::Bright,
            "dusty" | "muted" | "faded" | "washed" => Self::Muted,
            "heathered" | "heather" | "melange" | "marled" | "flecked" => Self::Heathered,
            _ => return None,
        })
    }

    /// Applies the modifier to a linear RGB colour.
    pub fn apply(self, rgb: [f32; 3]) -> [f32; 3] {
        if self == Self::Heathered {
            return rgb;
        }
        let [l, a, b] = linear_to_lab(rgb);
        let lab = match self {
            Self::Dark => [l * 0.6, a * 0.9, b * 0.9],
            Self::Light => [l + (95.0 - l) * 0.5, a * 0.6, b * 0.6],
            Self::Bright => [l, a * 1.3, b * 1.3],
            Self::Muted => [l, a * 0.55, b * 0.55],
            Self::Heathered => [l, a, b],
        };
        lab_to_linear(lab)
    }
}

const WHITE: [f32; 3] = [0.950_47, 1.0, 1.088_83];

fn f_lab(t: f32) -> f32 {
    if t > (6.0f32 / 29.0).powi(3) {
        t.cbrt()
    } else {
        t / (3.0 * (6.0f32 / 29.0).powi(2)) + 4.0 / 29.0
    }
}

fn f_inv(t: f32) -> f32 {
    if t > 6.0 / 29.0 {
        t * t * t
    } else {
        3.0 * (6.0f32 / 29.0).powi(2) * (t - 4.0 / 29.0)
    }
}

/// Linear sRGB (D65) to CIELAB (D65 white).
pub fn linear_to_lab(c: [f32; 3]) -> [f32; 3] {
    let x = 0.412_456_4 * c[0] + 0.357_576_1 * c[1] + 0.180_437_5 * c[2];
    let y = 0.212_672_9 * c[0] + 0.715_152_2 * c[1] + 0.072_175 * c[2];
    let z = 0.019_333_9 * c[0] + 0.119_192 * c[1] + 0.950_304_1 * c[2];
    let (fx, fy, fz) = (
        f_lab(x / WHITE[0]),
        f_lab(y / WHITE[1]),
        f_lab(z / WHITE[2]),
    );
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIELAB to linear sRGB, clamped to `[0, 1]`.
pub fn lab_to_linear(lab: [f32; 3]) -> [f32; 3] {
    let fy = (lab[0] + 16.0) / 116.0;
    let (fx, fz) = (fy + lab[1] / 500.0, fy - lab[2] / 200.0);
    let (x, y, z) = (
        WHITE[0] * f_inv(fx),
        WHITE[1] * f_inv(fy),
        WHITE[2] * f_inv(fz),
    );
    let r = 3.240_454_2 * x - 1.537_138_5 * y - 0.498_531_4 * z;
    let g = -0.969_266 * x + 1.876_010_8 * y + 0.041_556 * z;
    let b = 0.055_643_4 * x - 0.204_025_9 * y + 1.057_225_2 * z;
    [r.clamp(0.0, 1.0), g.clamp(0.0, 1.0), b.clamp(0.0, 1.0)]
}

/// CIEDE2000 colour difference of two CIELAB colours (kL = kC = kH = 1),
/// Sharma et al. 2005, eqs. 1-22.
pub fn delta_e_2000(lab1: [f32; 3], lab2: [f32; 3]) -> f32 {
    let (l1, a1, b1) = (lab1[0] as f64, lab1[1] as f64, lab1[2] as f64);
    let (l2, a2, b2) = (lab2[0] as f64, lab2[1] as f64, lab2[2] as f64);
    let c_bar = ((a1 * a1 + b1 * b1).sqrt() + (a2 * a2 + b2 * b2).sqrt()) / 2.0;
    let c7 = c_bar.powi(7);
    let g = 0.5 * (1.0 - (c7 / (c7 + 25f64.powi(7))).sqrt());
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = ((a1p * a1p + b1 * b1).sqrt(), (a2p * a2p + b2 * b2).sqrt());
    let hue = |b: f64, a: f64| {
        if b == 0.0 && a == 0.0 {
            0.0
        } else {
            b.atan2(a).to_degrees().rem_euclid(360.0)
        }
    };
    let (h1p, h2p) = (hue(b1, a1p), hue(b2, a2p));
    let dl = l2 - l1;
    let dc = c2p - c1p;
    let dh = if c1p * c2p == 0.0 {
        0.0
    } else if (h2p - h1p).abs() <= 180.0 {
        h2p - h1p
    } else if h2p - h1p > 180.0 {
        h2p - h1p - 360.0
    } else {
        h2p - h1p + 360.0
    };
    let d_hh = 2.0 * (c1p * c2p).sqrt() * (dh.to_radians() / 2.0).sin();
    let l_bar = (l1 + l2) / 2.0;
    let c_bar_p = (c1p + c2p) / 2.0;
    let h_bar = if c1p * c2p == 0.0 {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        (h1p + h2p) / 2.0
    } else if h1p + h2p < 360.0 {
        (h1p + h2p + 360.0) / 2.0
    } else {
        (h1p + h2p - 360.0) / 2.0
    };
    let t = 1.0 - 0.17 * (h_bar - 30.0).to_radians().cos()
        + 0.24 * (2.0 * h_bar).to_radians().cos()
        + 0.32 * (3.0 * h_bar + 6.0).to_radians().cos()
        - 0.20 * (4.0 * h_bar - 63.0).to_radians().cos();
    let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
    let cb7 = c_bar_p.powi(7);
    let r_c = 2.0 * (cb7 / (cb7 + 25f64.powi(7))).sqrt();
    let s_l = 1.0 + 0.015 * (l_bar - 50.0).powi(2) / (20.0 + (l_bar - 50.0).powi(2)).sqrt();
    let s_c = 1.0 + 0.045 * c_bar_p;
    let s_h = 1.0 + 0.015 * c_bar_p * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (tl, tc, th) = (dl / s_l, dc / s_c, d_hh / s_h);
    (tl * tl + tc * tc + th * th + r_t * tc * th).sqrt() as f32
}

/// CIEDE2000 between two linear RGB colours.
pub fn delta_e_rgb(a: [f32; 3], b: [f32; 3]) -> f32 {
    delta_e_2000(linear_to_lab(a), linear_to_lab(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ciede2000_matches_sharma_table() {
        // Sharma, Wu, Dalal 2005, Table 1: pairs 1, 7, 17 and 25
        let cases = [
            ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
            ([50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
            ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
            (
                [60.2574, -34.0099, 36.2677],
                [60.4626, -34.1751, 39.4387],
                1.2644,
            ),
        ];
        for (a, b, want) in cases {
            let got = delta_e_2000(a, b);
            assert!((got - want).abs() < 1e-3, "{a:?} {b:?}: {got} vs {want}");
            assert!((delta_e_2000(b, a) - want).abs() < 1e-3);
        }
    }

    #[test]
    fn lab_round_trip() {
        for c in [[0.1, 0.5, 0.9], [0.8, 0.2, 0.05], [0.5, 0.5, 0.5]] {
            let back = lab_to_linear(linear_to_lab(c));
            for k in 0..3 {
                assert!((back[k] - c[k]).abs() < 1e-4, "{c:?} -> {back:?}");
            }
        }
        let w = linear_to_lab([1.0, 1.0, 1.0]);
        assert!((w[0] - 100.0).abs() < 0.01 && w[1].abs() < 0.01 && w[2].abs() < 0.01);
    }

    #[test]
    fn textile_table_wins_over_css() {
        let v = Vocabulary::embedded();
        assert!(v.len() > 1000, "{}", v.len());
        let navy = v.lookup("navy").unwrap();
        assert_eq!(navy.source, "textile");
        assert!(delta_e_rgb(navy.rgb, hex_to_linear(0x1F2A44)) < 0.01);
        assert_eq!(v.lookup("rebeccapurple").unwrap().source, "css");
        // the whole CSS list (148 names, W3C CSS Color 4) parses
        assert_eq!(css_names().len(), 148);
        assert_eq!(css_names()["rebeccapurple"], "#663399");
        assert_eq!(v.lookup("cloudy blue").unwrap().source, "xkcd");
        assert!(v.lookup("blue/green").is_none());
    }

    #[test]
    fn modifiers_move_lightness_the_right_way() {
        let red = hex_to_linear(0xA33A32);
        let l = |c| linear_to_lab(c)[0];
        assert!(l(Modifier::Dark.apply(red)) < l(red) - 10.0);
        assert!(l(Modifier::Light.apply(red)) > l(red) + 10.0);
        assert_eq!(Modifier::Heathered.apply(red), red);
    }
}
