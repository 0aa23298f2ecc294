//! The weave families the generator names: one declaration gives the list
//! ([`Family::VARIANTS`], in this order), each family's lower-case name
//! ([`Family::name`]) and the parsing of a name back ([`Family::from_name`]).
//! The LLM's system prompt, its reply validation, `params.json` and the
//! prompt suite all take the names from here.
//!
//! | family | library weaves ([`Family::of_weave`]) | longest float ([`Family::limits`]) |
//! |---|---|---|
//! | `plain` | plain | 8 |
//! | `basket` | basket, hopsack | 8 |
//! | `oxford` | oxford | 8 |
//! | `rib` | warp rib, weft rib | 8 |
//! | `twill` | twill | 8 |
//! | `broken twill` | broken twill | 8 |
//! | `herringbone` | herringbone | 8 |
//! | `point twill` | point twill | 8 |
//! | `diamond` | diamond, birdseye, goose-eye | 8 |
//! | `satin` | warp-faced satin | 15 |
//! | `sateen` | weft-faced satin | 15 |
//! | `waffle` | waffle | 15 |
//! | `huck` | huck | 15 |
//! | `houndstooth` | houndstooth | 8 |
//! | `crepe` | the crepe search ([`fabric::weaves::crepe`]) | 3 |
//! | `overshot` | overshot | 15 |
//! | `monks belt` | monk's belt | 15 |
//! | `damask` | block damask (satin figure on sateen ground) | 15 |
//!
//! The float limits are `docs/fabric-knowledge.md` section 4, rule 5: long
//! floats belong to satins and the float-patterned weaves; everything else
//! keeps to 8 within the 16 x 16 target.

use fabric::rules::Limits;
use fabric::Weave;

/// A weave family, as the prompt suite checks it.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
)]
#[strum(serialize_all = "lowercase")]
pub enum Family {
    /// Plain weave (tabby, poplin, taffeta...).
    Plain,
    /// Basket / hopsack a/a.
    Basket,
    /// Oxford, 2 x 1 basket.
    Oxford,
    /// Warp or weft rib.
    Rib,
    /// Straight twill.
    Twill,
    /// Broken twill.
    #[strum(serialize = "broken twill")]
    BrokenTwill,
    /// Herringbone.
    Herringbone,
    /// Point (chevron) twill.
    #[strum(serialize = "point twill")]
    PointTwill,
    /// Diamond, birdseye, goose-eye.
    Diamond,
    /// Warp-faced satin.
    Satin,
    /// Weft-faced sateen.
    Sateen,
    /// Waffle / honeycomb.
    Waffle,
    /// Huck lace.
    Huck,
    /// Houndstooth (2/2 twill plus colour order).
    Houndstooth,
    /// Crepe weave.
    Crepe,
    /// Overshot.
    Overshot,
    /// Monk's belt.
    #[strum(serialize = "monks belt")]
    MonksBelt,
    /// Block damask: warp-faced satin figure on the weft-faced sateen ground.
    Damask,
}

impl Family {
    /// Every family, in the order of the table above ([`Family::VARIANTS`]).
    pub fn all() -> &'static [Family] {
        <Self as strum::VariantArray>::VARIANTS
    }

    /// Lower-case name (`broken twill`).
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The family named exactly `name` (lower case, as [`Family::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        name.parse().ok()
    }

    /// Satin, sateen or damask: long floats that shine.
    pub fn satin_like(self) -> bool {
        matches!(self, Family::Satin | Family::Sateen | Family::Damask)
    }

    /// The weaving-rule limits of the family: the 16 x 16 target with the
    /// family's longest float (table above).
    pub fn limits(self) -> Limits {
        let max_float = match self {
            Family::Satin
            | Family::Sateen
            | Family::Overshot
            | Family::MonksBelt
            | Family::Damask
            | Family::Waffle
            | Family::Huck => 15,
            Family::Crepe => fabric::weaves::crepe::limits().max_float,
            _ => 8,
        };
        Limits {
            max_float,
            ..Limits::target_16()
        }
    }

    /// The family of a library weave.
    pub fn of_weave(w: &Weave) -> Self {
        match w {
            Weave::Plain => Family::Plain,
            Weave::Basket(_) | Weave::Hopsack(_) => Family::Basket,
            Weave::Oxford => Family::Oxford,
            Weave::WarpRib(_) | Weave::WeftRib(_) => Family::Rib,
            Weave::Twill { .. } => Family::Twill,
            Weave::BrokenTwill { .. } => Family::BrokenTwill,
            Weave::Herringbone { .. } => Family::Herringbone,
            Weave::PointTwill { .. } => Family::PointTwill,
            Weave::Diamond { .. } | Weave::Birdseye | Weave::GooseEye => Family::Diamond,
            Weave::Satin {
                warp_faced: true, ..
            } => Family::Satin,
            Weave::Satin { .. } => Family::Sateen,
            Weave::Waffle(_) => Family::Waffle,
            Weave::Huck => Family::Huck,
            Weave::Houndstooth(_) => Family::Houndstooth,
            Weave::MonksBelt(_) => Family::MonksBelt,
            Weave::Overshot(_) => Family::Overshot,
            Weave::Damask { .. } => Family::Damask,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use strum::VariantArray;

    #[test]
    fn names_are_the_documented_ones_and_parse_back() {
        let names: Vec<&str> = Family::VARIANTS.iter().map(|f| f.name()).collect();
        // the table of the module docs, in order
        assert_eq!(
            names.join(", "),
            "plain, basket, oxford, rib, twill, broken twill, herringbone, point twill, \
             diamond, satin, sateen, waffle, huck, houndstooth, crepe, overshot, monks belt, damask"
        );
        for &f in Family::VARIANTS {
            assert_eq!(Family::from_name(f.name()), Some(f));
        }
        assert_eq!(Family::from_name("brokentwill"), None);
        assert_eq!(Family::from_name("Twill"), None);
    }

    #[test]
    fn library_weaves_fall_in_their_family() {
        let of = |s: &str| Family::of_weave(&fabric::spec::parse_weave(s).unwrap());
        assert_eq!(of("sateen 5/2"), Family::Sateen);
        assert_eq!(of("satin 8/3"), Family::Satin);
        assert_eq!(of("hopsack 2"), Family::Basket);
        assert_eq!(of("goose-eye"), Family::Diamond);
        assert_eq!(Family::Crepe.limits().max_float, 3);
        assert_eq!(Family::Huck.limits().max_float, 15);
        assert_eq!(Family::Twill.limits().max_float, 8);
    }
}
