//! Priors: from the fibre, the fabric and the prompt's words (fineness,
//! sheen, wear, density) to yarn geometry and optics, each with its reason.
//!
//! Sources (all `docs/fabric-knowledge.md`): section 5 for counts and the
//! diameter rule `d_mm = 0.0357 sqrt(tex / (rho phi))`, twist angles and
//! plying; section 6 for the specular roughness and fuzz of each fibre,
//! which become the SpongeCake fibre roughness `alpha` and the flyaway
//! density of the fabric material; section 3 for typical counts per fabric.
//! Wear follows the paper's yarn model (sliding and flyaway fibres grow with
//! wear, `docs/woven-model.md` sections 5 and 7).
//!
//! | output | from | rule |
//! |---|---|---|
//! | `alpha` | fibre, `shiny`/`matte`, `mercerized` | section 6 mid-range, x0.7 for sheen words, x1.3 for matte |
//! | `thickness` | filament or spun, sheer | 1.5 filament, 2.5 spun, 0.8 sheer |
//! | `width` | cover: sheer, open, dense | 0.85 typical (then by weave, [`crate::cover`]), 0.5 open/sheer, 0.95 dense/satin |
//! | `psi` | singles twist angle | section 5, negative for Z singles |
//! | `plies`, `helix_angle` | fibre (worsted and organzine 2-ply) | S ply over Z singles, 25 degrees; silk organzine from its ply twist, `tan θ = π d_ply T`, T = 400 turns/m (about 5 degrees) |
//! | `sliding` | wear | `0.15 w`, w in 0..1 |
//! | `flyaway_density` | fibre fuzz, `brushed`, wear | section 6 ranking, + `0.35 w` |
//! | `tex`, `diameter_mm`, `spacing_mm` | fibre, fabric, fineness | section 5 counts, x0.5 fine, x2 coarse |

use crate::prompt::Prompt;

/// A fibre (with its spinning where that changes the character);
/// [`Fibre::name`] is its lower-case name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, strum::VariantArray, strum::IntoStaticStr)]
#[strum(serialize_all = "lowercase")]
pub enum Fibre {
    /// Spun cotton.
    Cotton,
    /// Woolen-spun wool (hairy, bulky).
    #[strum(serialize = "woolen wool")]
    Woolen,
    /// Worsted wool (smooth, parallel fibres).
    #[strum(serialize = "worsted wool")]
    Worsted,
    /// Filament silk.
    Silk,
    /// Linen (flax).
    Linen,
    /// Polyester filament.
    Polyester,
    /// Nylon filament.
    Nylon,
    /// Viscose / rayon filament.
    Viscose,
    /// Acetate filament.
    Acetate,
    /// Spun acrylic.
    Acrylic,
}

/// Every word [`Fibre::from_word`] reads.
pub const FIBRE_WORDS: &[&str] = &[
    "cotton",
    "cottons",
    "wool",
    "woolen",
    "woollen",
    "shetland",
    "cheviot",
    "lambswool",
    "tweedy",
    "worsted",
    "merino",
    "silk",
    "silken",
    "silky",
    "linen",
    "flax",
    "polyester",
    "poly",
    "nylon",
    "viscose",
    "rayon",
    "modal",
    "lyocell",
    "tencel",
    "acetate",
    "acrylic",
];

impl Fibre {
    /// The fibre a word names.
    pub fn from_word(w: &str) -> Option<Self> {
        Some(match w {
            "cotton" | "cottons" => Self::Cotton,
            "wool" | "woolen" | "woollen" | "shetland" | "cheviot" | "lambswool" | "tweedy" => {
                Self::Woolen
            }
            "worsted" | "merino" => Self::Worsted,
            "silk" | "silken" | "silky" => Self::Silk,
            "linen" | "flax" => Self::Linen,
            "polyester" | "poly" => Self::Polyester,
            "nylon" => Self::Nylon,
            "viscose" | "rayon" | "modal" | "lyocell" | "tencel" => Self::Viscose,
            "acetate" => Self::Acetate,
            "acrylic" => Self::Acrylic,
            _ => return None,
        })
    }

    /// Lower-case name (`woolen wool`).
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// Continuous filament (no fuzz, high lustre).
    pub fn filament(self) -> bool {
        matches!(
            self,
            Self::Silk | Self::Polyester | Self::Nylon | Self::Viscose | Self::Acetate
        )
    }

    /// Density rho in g/cm^3 (section 5).
    pub fn density(self) -> f32 {
        match self {
            Self::Cotton => 1.52,
            Self::Woolen | Self::Worsted => 1.31,
            Self::Silk => 1.34,
            Self::Linen => 1.50,
            Self::Polyester => 1.38,
            Self::Nylon => 1.14,
            Self::Viscose => 1.51,
            Self::Acetate => 1.32,
            Self::Acrylic => 1.17,
        }
    }

    /// Specular roughness, the middle of section 6's range.
    pub fn roughness(self) -> f32 {
        match self {
            Self::Silk => 0.17,
            Self::Polyester | Self::Nylon | Self::Viscose | Self::Acetate => 0.22,
            Self::Linen => 0.40,
            Self::Cotton | Self::Acrylic => 0.55,
            Self::Worsted => 0.50,
            Self::Woolen => 0.72,
        }
    }

    /// Flyaway density from the fuzz ranking of section 6.
    pub fn fuzz(self) -> f32 {
        match self {
            Self::Woolen => 0.45,
            Self::Cotton => 0.15,
            Self::Acrylic => 0.12,
            Self::Worsted => 0.08,
            Self::Linen => 0.05,
            _ => 0.0,
        }
    }

    /// Singles twist angle in degrees (section 5: 20-30 cotton warp, 10-20
    /// woolen, low for filament).
    pub fn twist_deg(self) -> f32 {
        match self {
            Self::Cotton | Self::Acrylic => 24.0,
            Self::Worsted => 20.0,
            Self::Woolen => 15.0,
            Self::Linen => 15.0,
            Self::Silk => 6.0,
            Self::Polyester | Self::Nylon | Self::Viscose | Self::Acetate => 3.0,
        }
    }

    /// A typical count in tex (section 3 and 5).
    pub fn tex(self) -> f32 {
        match self {
            Self::Cotton => 19.7,                  // Ne 30
            Self::Woolen => 125.0,                 // Nm 8
            Self::Worsted => 41.7,                 // Nm 2/48
            Self::Silk => 7.3,                     // 3 x 22 den
            Self::Linen => 66.0,                   // lea 25
            Self::Polyester | Self::Nylon => 8.3,  // 75 den
            Self::Viscose | Self::Acetate => 11.1, // 100 den
            Self::Acrylic => 30.0,
        }
    }
}

/// One chosen value and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice<T> {
    /// The value.
    pub value: T,
    /// Why it was chosen.
    pub reason: String,
}

fn c<T>(value: T, reason: impl Into<String>) -> Choice<T> {
    Choice {
        value,
        reason: reason.into(),
    }
}

/// Yarn geometry and optics for both systems (warp and weft share the
/// fibre; the weft of a two-colour fabric differs only in colour).
#[derive(Clone, Debug)]
pub struct YarnPriors {
    /// The fibre.
    pub fibre: Choice<Fibre>,
    /// SpongeCake fibre roughness.
    pub alpha: Choice<f32>,
    /// Optical thickness of one yarn layer.
    pub thickness: Choice<f32>,
    /// Yarn width relative to its spacing (cover).
    pub width: Choice<f32>,
    /// Fibre twist angle, degrees.
    pub psi: Choice<f32>,
    /// Plies per yarn.
    pub plies: Choice<u32>,
    /// Ply helix angle, degrees (0 for singles).
    pub helix_angle: Choice<f32>,
    /// Yarn sliding strength.
    pub sliding: Choice<f32>,
    /// Flyaway density.
    pub flyaway_density: Choice<f32>,
    /// Yarn count.
    pub tex: Choice<f32>,
    /// Yarn diameter, mm.
    pub diameter_mm: Choice<f32>,
    /// Thread spacing, mm.
    pub spacing_mm: Choice<f32>,
    /// Wear in 0..1.
    pub wear: Choice<f32>,
    /// Spine inclination `u_max` of both systems, degrees
    /// ([`crate::float_straightness`]: a satin's long floats); `None`: the
    /// model's default.
    pub u_max: Option<Choice<f32>>,
    /// Per-end spine inclination `u_max`, degrees, one per end of the
    /// draft repeat (a stripe of different take-up: seersucker); `None`:
    /// every end takes the model's default.
    pub warp_u_max: Option<Choice<Vec<f32>>>,
}

/// Reads the fibre words of the prompt, or takes the fabric's default.
pub fn fibre(p: &mut Prompt, fabric_default: Option<&str>) -> Choice<Fibre> {
    // `not wool`, `without silk`: fibres the default may not be
    let mut excluded = Vec::new();
    for i in 0..p.len() {
        if let Some(f) = Fibre::from_word(p.word(i)).filter(|_| p.is_negated(i) && !p.is_used(i)) {
            p.mark(i..i + 1);
            excluded.push((f, p.negation_text(i)));
        }
    }
    for i in 0..p.len() {
        if p.is_used(i) || p.is_negated(i) {
            continue;
        }
        if let Some(f) = Fibre::from_word(p.word(i)) {
            p.mark(i..i + 1);
            // "worsted wool", "woolen wool"
            let f = match (f, p.word(i + 1), i.checked_sub(1).map(|j| p.word(j))) {
                (Fibre::Worsted, "wool", _) | (Fibre::Woolen, _, Some("worsted")) => Fibre::Worsted,
                _ => f,
            };
            if ["wool"].contains(&p.word(i + 1)) {
                p.mark(i + 1..i + 2);
            }
            // suiting is woven from worsted (fabric-knowledge section 3)
            if f == Fibre::Woolen && p.word(i) == "wool" && suiting(p) {
                return c(
                    Fibre::Worsted,
                    "`wool` for suiting: worsted, the suiting yarn (fabric-knowledge section 3)",
                );
            }
            return c(f, format!("`{}` in the prompt", p.word(i)));
        }
    }
    let is_out = |f: Fibre| excluded.iter().any(|(x, _)| *x == f);
    let said: Vec<String> = excluded.iter().map(|(_, n)| format!("`{n}`")).collect();
    let said = if said.is_empty() {
        String::new()
    } else {
        format!(" ({} excluded)", said.join(", "))
    };
    let suit = suiting(p);
    match fabric_default
        .and_then(Fibre::from_word)
        .filter(|&f| !is_out(f))
    {
        Some(Fibre::Woolen) if suit => c(
            Fibre::Worsted,
            format!("suiting: worsted, the suiting yarn (fabric-knowledge section 3){said}"),
        ),
        Some(f) => c(f, format!("{FABRIC_FIBRE_REASON}{said}")),
        None if !is_out(Fibre::Cotton) => c(
            Fibre::Cotton,
            format!("no fibre named: cotton, the commonest weaving fibre{said}"),
        ),
        None => c(
            Fibre::Polyester,
            format!("no fibre named: polyester, the commonest fibre after cotton{said}"),
        ),
    }
}

/// The reason of a fibre taken from the named fabric.
pub const FABRIC_FIBRE_REASON: &str =
    "the named fabric's typical fibre (fabric-knowledge section 3)";

/// Roughness factor of satin floats (their sheen).
pub const SATIN_ROUGHNESS: f32 = 0.85;
/// Ply twist of silk organzine, turns per mm: the middle of section 5's
/// 300-500 turns/m.
pub const ORGANZINE_PLY_TURNS_PER_MM: f32 = 0.4;

/// The reason [`SATIN_ROUGHNESS`] adds.
pub const SATIN_REASON: &str = "; satin floats: lower roughness for sheen";

/// Words that make a wool cloth a worsted suiting.
const SUITING_WORDS: &[&str] = &["suiting", "suit", "suits", "worsteds"];

/// Whether the cloth is a suiting; a suiting word no other rule used (the
/// named fabric is another, `flannel suiting`) is marked here.
fn suiting(p: &mut Prompt) -> bool {
    p.take(SUITING_WORDS);
    SUITING_WORDS.iter().any(|w| p.has(w))
}

/// Degree words before `worn`.
fn wear(p: &mut Prompt) -> Choice<f32> {
    const WORN: &[&str] = &[
        "worn",
        "used",
        "threadbare",
        "distressed",
        "well-worn",
        "pilled",
        "aged",
        "old",
        "vintage",
    ];
    const NEW: &[&str] = &["new", "crisp", "pristine"];
    if let Some(n) = p.take_negated(WORN) {
        return c(0.0, format!("`{n}`: new cloth"));
    }
    if let Some(n) = p.take_negated(NEW) {
        return c(0.4, format!("`{n}`: lightly worn, 0.4"));
    }
    let words: Vec<&str> = WORN.iter().chain(NEW).copied().collect();
    let Some(i) = p.find(&words) else {
        return c(0.0, "no wear named: new cloth");
    };
    let w = p.word(i).to_string();
    p.mark(i..i + 1);
    let before = i
        .checked_sub(1)
        .map(|j| p.word(j).to_string())
        .unwrap_or_default();
    let scale = match before.as_str() {
        "slightly" | "lightly" | "a-bit" | "little" | "gently" => 0.4,
        "very" | "heavily" | "badly" | "well" | "really" => 1.0,
        _ => 0.7,
    };
    let base = match w.as_str() {
        "new" | "crisp" | "pristine" => 0.0,
        "threadbare" | "distressed" | "well-worn" => 1.0,
        _ => scale,
    };
    c(
        base,
        format!(
            "`{}{}` in the prompt",
            if before.is_empty() {
                String::new()
            } else {
                format!("{before} ")
            },
            w
        ),
    )
}

/// Sheen words (roughness x0.7).
pub(crate) const SHINY_WORDS: &[&str] = &[
    "shiny",
    "lustrous",
    "glossy",
    "sheen",
    "sheeny",
    "shimmering",
    "shimmery",
    "lustre",
    "luster",
];
/// Matte words (roughness x1.3).
pub(crate) const MATTE_WORDS: &[&str] = &["matte", "matt", "dull", "flat"];
/// Raised-surface words (flyaways 0.7).
pub(crate) const BRUSHED_WORDS: &[&str] =
    &["brushed", "napped", "fuzzy", "hairy", "fluffy", "felted"];
/// Sheer words (thin optical layer, open cover).
pub(crate) const SHEER_WORDS: &[&str] = &["sheer", "transparent", "see-through"];
/// Open-sett words.
pub(crate) const OPEN_WORDS: &[&str] = &["open", "loose", "airy", "gauzy"];
/// Dense-sett words.
pub(crate) const DENSE_WORDS: &[&str] = &["dense", "tight", "tightly", "compact", "heavy-duty"];
/// Fineness words (half the count).
pub(crate) const FINE_WORDS: &[&str] = &[
    "fine",
    "lightweight",
    "light-weight",
    "delicate",
    "thin",
    "superfine",
];
/// Coarseness words (twice the count).
pub(crate) const COARSE_WORDS: &[&str] = &[
    "coarse",
    "heavy",
    "heavyweight",
    "chunky",
    "thick",
    "rugged",
    "rustic",
    "scratchy",
    "prickly",
    "itchy",
    "harsh",
];

/// All priors for the prompt and the chosen fabric.
pub fn priors(
    p: &mut Prompt,
    fabric_fibre: Option<&str>,
    fabric_name: Option<&str>,
    satin_like: bool,
) -> YarnPriors {
    let fibre = fibre(p, fabric_fibre);
    let f = fibre.value;
    let mercerized = p.take(&["mercerized", "mercerised"]);
    let mut shiny = p.take(SHINY_WORDS);
    let mut matte = p.take(MATTE_WORDS);
    let brushed = p.take(BRUSHED_WORDS) || matches!(fabric_name, Some("flannel" | "blanket"));
    let sheer = p.take(SHEER_WORDS) || matches!(fabric_name, Some("organza" | "chiffon" | "leno"));
    let open = p.take(OPEN_WORDS);
    let mut dense = p.take(DENSE_WORDS);
    let fine = p.take(FINE_WORDS);
    let coarse = p.take(COARSE_WORDS);
    // negations: the opposite where the scale has one, else the typical value
    let mut negations = Vec::new();
    if let Some(n) = p.take_negated(SHINY_WORDS) {
        matte = true;
        negations.push(format!("`{n}`: matte"));
    }
    if let Some(n) = p.take_negated(MATTE_WORDS) {
        shiny = true;
        negations.push(format!("`{n}`: sheen"));
    }
    let unbrushed = p.take_negated(BRUSHED_WORDS);
    for words in [SHEER_WORDS, OPEN_WORDS] {
        if let Some(n) = p.take_negated(words) {
            dense = true;
            negations.push(format!("`{n}`: dense sett"));
        }
    }
    for (words, what) in [
        (DENSE_WORDS, "typical cover"),
        (FINE_WORDS, "typical count"),
        (COARSE_WORDS, "typical count"),
    ] {
        if let Some(n) = p.take_negated(words) {
            negations.push(format!("`{n}`: {what}"));
        }
    }
    let wear = wear(p);

    let mut alpha = f.roughness();
    let mut why = format!(
        "{}: roughness {:.2} (fabric-knowledge section 6)",
        f.name(),
        alpha
    );
    if mercerized && f == Fibre::Cotton {
        alpha = 0.38;
        why = "mercerized cotton: roughness 0.38 (section 6)".into();
    }
    if satin_like {
        alpha *= SATIN_ROUGHNESS;
        why += SATIN_REASON;
    }
    if shiny {
        alpha *= 0.7;
        why += "; sheen asked for: x0.7";
    }
    if matte {
        alpha *= 1.3;
        why += "; matte asked for: x1.3";
    }
    for n in &negations {
        why += &format!("; {n}");
    }
    let alpha = c(alpha.clamp(0.05, 1.0), why);

    let thickness = if sheer {
        c(0.8, "sheer: thin optical layer so light passes")
    } else if f.filament() {
        c(1.5, "filament yarn: compact, optical thickness 1.5")
    } else {
        c(2.5, "spun yarn: bulky, optical thickness 2.5")
    };
    let width = if sheer || open {
        c(
            0.5,
            "open/sheer sett: cover about 0.5 (section 5, chiffon and organza 0.3-0.5)",
        )
    } else if dense
        || satin_like
        || matches!(
            fabric_name,
            Some("canvas" | "poplin" | "taffeta" | "gabardine")
        )
    {
        c(0.95, "dense sett: cover about 0.95 (section 5)")
    } else {
        c(crate::cover::PLAIN_COVER, crate::cover::TYPICAL_REASON)
    };
    let crepe = ["crepe", "crêpe", "georgette", "chiffon"]
        .iter()
        .any(|w| p.has(w));
    let psi = if crepe {
        c(
            -40.0,
            "crepe yarn: high twist, about 40 degrees (section 5)",
        )
    } else {
        c(
            -f.twist_deg(),
            format!(
                "{} singles twist about {} degrees, Z (section 5)",
                f.name(),
                f.twist_deg()
            ),
        )
    };
    let plied = matches!(f, Fibre::Worsted | Fibre::Silk) || fabric_name == Some("canvas");
    let (plies, helix) = if plied {
        (
            c(2, format!("{}: 2-ply (section 3)", f.name())),
            c(25.0, "S ply over Z singles, 25 degrees (section 5)"),
        )
    } else {
        (c(1, "singles (section 3)"), c(0.0, "singles: no ply helix"))
    };
    let w = wear.value;
    let sliding = c(
        0.15 * w,
        format!("wear {w:.1}: sliding 0.15 x wear (yarns shift as cloth is used)"),
    );
    let mut fuzz = f.fuzz();
    let mut why = format!("{}: fuzz {:.2} (section 6 ranking)", f.name(), fuzz);
    if brushed {
        fuzz = fuzz.max(0.7);
        why += "; brushed/napped: 0.7 (fibres hide the weave)";
    }
    if let Some(n) = &unbrushed {
        fuzz *= 0.3;
        why += &format!("; `{n}`: a clean (singed, cropped) surface, x0.3");
    }
    if w > 0.0 && !f.filament() {
        fuzz += 0.35 * w;
        why += &format!("; wear {w:.1}: + 0.35 x wear");
    } else if w > 0.0 {
        fuzz += 0.1 * w;
        why += &format!("; wear {w:.1} on filament: + 0.1 x wear (broken filaments)");
    }
    let flyaway = c(fuzz.min(1.0), why);

    let mut tex = f.tex();
    let mut why = format!("typical {} count {tex} tex (section 3, 5)", f.name());
    if fabric_name == Some("denim") || fabric_name == Some("canvas") {
        tex = 74.0;
        why = "denim/canvas: Ne 8, 74 tex (section 3)".into();
    }
    if fine {
        tex *= 0.5;
        why += "; fine: half the count";
    }
    if coarse {
        tex *= 2.0;
        why += "; coarse: twice the count";
    }
    let phi = if f.filament() { 0.65 } else { 0.6 };
    let d = 0.0357 * (tex / (f.density() * phi)).sqrt();
    let diameter = c(
        d,
        format!(
            "d = 0.0357 sqrt(tex / (rho phi)), rho {}, phi {phi} (section 5)",
            f.density()
        ),
    );
    let spacing = c(d / width.value, "spacing = diameter / cover");
    // filament organzine is plied with few turns on a fine yarn: its helix
    // angle follows from the twist, tan θ = π d_ply T (section 5), d_ply =
    // d/√2 for two plies (d_plied ≈ √n d_single)
    let helix = if plied && f == Fibre::Silk {
        let d_ply = d / std::f32::consts::SQRT_2;
        let theta = (std::f32::consts::PI * d_ply * ORGANZINE_PLY_TURNS_PER_MM)
            .atan()
            .to_degrees();
        c(
            (theta * 100.0).round() / 100.0,
            format!(
                "silk organzine: plied {:.0} turns/m (section 5), tan θ = π d_ply T with d_ply {d_ply:.4} mm: {theta:.1} degrees",
                ORGANZINE_PLY_TURNS_PER_MM * 1000.0
            ),
        )
    } else {
        helix
    };
    YarnPriors {
        fibre,
        alpha,
        thickness,
        width,
        psi,
        plies,
        helix_angle: helix,
        sliding,
        flyaway_density: flyaway,
        tex: c(tex, why),
        diameter_mm: diameter,
        spacing_mm: spacing,
        wear,
        u_max: None,
        warp_u_max: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pri(s: &str) -> YarnPriors {
        priors(&mut Prompt::new(s), None, None, false)
    }

    #[test]
    fn cotton_diameter_matches_peirce() {
        // Ne 30 cotton: 0.17 mm (section 5 example)
        let y = pri("cotton");
        assert!(
            (y.diameter_mm.value - 0.17).abs() < 0.01,
            "{}",
            y.diameter_mm.value
        );
    }

    #[test]
    fn every_fibre_name_reads_back_as_the_fibre() {
        use strum::VariantArray;
        for &f in Fibre::VARIANTS {
            // the name's first word is a fibre word of the prompt
            let first = f.name().split(' ').next().unwrap_or("");
            assert_eq!(Fibre::from_word(first), Some(f), "{}", f.name());
        }
        assert_eq!(Fibre::Woolen.name(), "woolen wool");
        assert_eq!(Fibre::Silk.name(), "silk");
    }

    #[test]
    fn wear_and_fibre_move_the_right_way() {
        let new = pri("wool");
        let worn = pri("very worn wool");
        assert!(worn.sliding.value > new.sliding.value);
        assert!(worn.flyaway_density.value > new.flyaway_density.value);
        assert!(pri("silk").alpha.value < pri("cotton").alpha.value);
        assert!(pri("shiny cotton").alpha.value < pri("cotton").alpha.value);
        assert_eq!(pri("silk").flyaway_density.value, 0.0);
        assert!((pri("slightly worn wool").wear.value - 0.4).abs() < 1e-6);
    }

    #[test]
    fn the_fibre_word_list_is_what_from_word_reads() {
        for w in FIBRE_WORDS {
            assert!(Fibre::from_word(w).is_some(), "{w}");
        }
    }

    #[test]
    fn negations_turn_the_word_around() {
        assert!(pri("not fuzzy wool").flyaway_density.value < pri("wool").flyaway_density.value);
        assert!(pri("cotton, not shiny").alpha.value > pri("cotton").alpha.value);
        assert!(pri("silk, not matte").alpha.value < pri("silk").alpha.value);
        assert_eq!(pri("wool, not worn").wear.value, 0.0);
        assert!(pri("linen, not sheer").width.value > pri("linen").width.value);
        assert_eq!(pri("not fine cotton").tex.value, pri("cotton").tex.value);
        assert_eq!(pri("not wool").fibre.value, Fibre::Cotton);
        assert_eq!(pri("not cotton, not wool").fibre.value, Fibre::Polyester);
        let y = priors(
            &mut Prompt::new("tweed, not wool"),
            Some("woolen"),
            None,
            false,
        );
        assert_eq!(y.fibre.value, Fibre::Cotton);
        assert!(y.fibre.reason.contains("`not wool`"), "{}", y.fibre.reason);
    }
}
