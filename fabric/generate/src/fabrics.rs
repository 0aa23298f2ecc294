//! The fabric table (`docs/fabric-knowledge.md` section 3): fabric names a
//! prompt may use, the weave each is woven in, and the fibre and colours it
//! implies. A name picks its row ([`named_fabric`]); a structure word or
//! numbers in the prompt may still change the weave (`crate::weave_choice`).
//!
//! Rows whose structure a binary 16 x 16 draft cannot hold (velvet,
//! corduroy, terry, leno, damask) give the stand-in weave of section 3 and
//! are marked [`NamedFabric::stand_in`].

use crate::prompt::Prompt;

/// A row of the fabric table: the words, the weave, and the defaults it
/// implies.
#[derive(Clone, Copy, Debug)]
pub struct NamedFabric {
    /// The prompt words naming it (first is the canonical name).
    pub words: &'static [&'static str],
    /// The weave spec in the library's text form.
    pub weave: &'static str,
    /// Default fibre word.
    pub fibre: &'static str,
    /// Default warp colour name (textile vocabulary).
    pub warp: &'static str,
    /// Default weft colour name, when the fabric is yarn-dyed in two colours.
    pub weft: Option<&'static str>,
    /// Why (quoted into params.json).
    pub note: &'static str,
    /// The weave is a stand-in: the fabric's structure is one a binary
    /// 16 x 16 draft cannot hold (pile, crossed warps, more than 16 shafts),
    /// and [`NamedFabric::note`] says so in the notes.
    pub stand_in: bool,
}

impl NamedFabric {
    /// The canonical name (the first of [`NamedFabric::words`]).
    pub fn name(&self) -> &'static str {
        self.words[0]
    }
}

/// The fabric table (`docs/fabric-knowledge.md` section 3), binary rows and
/// the stand-ins for the others.
pub const FABRICS: &[NamedFabric] = &[
    NamedFabric {
        words: &["denim", "jeans", "jean"],
        weave: "twill 3/1 Z",
        fibre: "cotton",
        warp: "indigo",
        weft: Some("ecru"),
        note: "denim: 3/1 Z twill, indigo warp, undyed weft",
        stand_in: false,
    },
    NamedFabric {
        words: &["chambray"],
        weave: "plain",
        fibre: "cotton",
        warp: "light blue",
        weft: Some("white"),
        note: "chambray: plain weave, coloured warp, white weft",
        stand_in: false,
    },
    NamedFabric {
        words: &["oxford"],
        weave: "oxford",
        fibre: "cotton",
        warp: "light blue",
        weft: Some("white"),
        note: "oxford: 2x1 basket, coloured warp, white weft",
        stand_in: false,
    },
    NamedFabric {
        words: &["poplin"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "poplin: plain weave, fine combed cotton",
        stand_in: false,
    },
    NamedFabric {
        words: &["broadcloth"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "broadcloth: tight plain weave",
        stand_in: false,
    },
    NamedFabric {
        words: &["canvas"],
        weave: "plain",
        fibre: "cotton",
        warp: "ecru",
        weft: None,
        note: "canvas: plain weave, heavy ply yarns",
        stand_in: false,
    },
    NamedFabric {
        words: &["duck"],
        weave: "oxford",
        fibre: "cotton",
        warp: "ecru",
        weft: None,
        note: "duck: 2x1 warp basket, heavy ply yarns",
        stand_in: false,
    },
    NamedFabric {
        words: &[
            "muslin", "calico", "voile", "lawn", "percale", "batiste", "cambric",
        ],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "a plain-woven cotton",
        stand_in: false,
    },
    NamedFabric {
        words: &["gabardine"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "khaki",
        weft: None,
        note: "gabardine: steep 2/2 twill in worsted (its warp dominates the face through a warp sett about twice the weft's, which one thread spacing for both systems does not model)",
        stand_in: false,
    },
    NamedFabric {
        words: &["drill"],
        weave: "twill 2/1 S",
        fibre: "cotton",
        warp: "khaki",
        weft: None,
        note: "drill: 2/1 warp-faced twill, often left-hand",
        stand_in: false,
    },
    NamedFabric {
        words: &["chino", "chinos", "twill-chino"],
        weave: "twill 2/1 Z",
        fibre: "cotton",
        warp: "khaki",
        weft: None,
        note: "chino: 2/1 twill, combed cotton",
        stand_in: false,
    },
    NamedFabric {
        words: &["serge"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "navy",
        weft: None,
        note: "serge: 2/2 twill, worsted",
        stand_in: false,
    },
    NamedFabric {
        words: &["tweed"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "heather brown",
        weft: None,
        note: "tweed: 2/2 twill in woolen-spun yarn",
        stand_in: false,
    },
    NamedFabric {
        words: &["flannel"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "heather grey",
        weft: None,
        note: "flannel: 2/2 twill, napped after weaving",
        stand_in: false,
    },
    NamedFabric {
        words: &["shirting", "shirtings"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "shirting: fine plain-woven cotton, as poplin and broadcloth (oxford when named)",
        stand_in: false,
    },
    NamedFabric {
        words: &["coating", "coatings", "overcoating"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "charcoal",
        weft: None,
        note: "coating: heavy 2/2 twill in woolen-spun wool",
        stand_in: false,
    },
    NamedFabric {
        words: &["blanket", "blankets", "blanketing"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "cream",
        weft: None,
        note: "blanket: 2/2 twill in lofty woolen-spun wool, napped after weaving",
        stand_in: false,
    },
    NamedFabric {
        words: &["coverlet", "coverlets"],
        weave: "overshot 4,2,4,2",
        fibre: "cotton",
        warp: "natural",
        weft: Some("indigo"),
        note: "coverlet: overshot bed cover, a wool pattern weft (indigo) on a natural cotton tabby",
        stand_in: false,
    },
    NamedFabric {
        words: &["charmeuse"],
        weave: "satin 8/3",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "charmeuse: warp-faced silk satin",
        stand_in: false,
    },
    NamedFabric {
        words: &["taffeta"],
        weave: "plain",
        fibre: "silk",
        warp: "burgundy",
        weft: None,
        note: "taffeta: plain weave, filament, fine weft rib",
        stand_in: false,
    },
    NamedFabric {
        words: &["organza"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "organza: open plain weave, hard-twisted filament",
        stand_in: false,
    },
    NamedFabric {
        words: &["chiffon", "georgette"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "chiffon: open plain weave, crepe yarns",
        stand_in: false,
    },
    NamedFabric {
        words: &["shantung", "dupion", "dupioni"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "shantung: plain weave with a slubbed weft",
        stand_in: false,
    },
    NamedFabric {
        words: &["chine"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "crepe de chine: plain weave in high-twist silk crepe yarns",
        stand_in: false,
    },
    NamedFabric {
        words: &["habotai", "pongee"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "a plain-woven silk",
        stand_in: false,
    },
    NamedFabric {
        words: &["velvet", "velour"],
        weave: "plain",
        fibre: "viscose",
        warp: "burgundy",
        weft: None,
        note: "velvet is a pile fabric (not binary); stand-in: its plain ground",
        stand_in: true,
    },
    NamedFabric {
        words: &["corduroy", "velveteen"],
        weave: "twill 2/1 Z",
        fibre: "cotton",
        warp: "tan",
        weft: None,
        note: "corduroy is a weft-pile fabric (not binary); stand-in: its twill ground",
        stand_in: true,
    },
    NamedFabric {
        words: &["terry", "towelling", "toweling"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "terry is a loop-pile fabric (not binary); stand-in: its plain ground",
        stand_in: true,
    },
    NamedFabric {
        words: &["leno", "gauze", "cheesecloth"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "leno has crossed warps (not binary); stand-in: open plain weave",
        stand_in: true,
    },
    NamedFabric {
        words: &["damask"],
        weave: "damask 8/3",
        fibre: "silk",
        warp: "champagne",
        weft: None,
        note: "damask: a block damask, warp-faced satin figure on its weft-faced sateen ground (16 x 16); a drawn figure (flowers, scrolls) needs a jacquard, so the figure woven is the check of two blocks",
        stand_in: false,
    },
    NamedFabric {
        words: &["jacquard", "brocade"],
        weave: "satin 8/3",
        fibre: "silk",
        warp: "champagne",
        weft: None,
        note: "jacquard figures need a jacquard head (far more than 16 shafts); stand-in: its satin ground",
        stand_in: true,
    },
    NamedFabric {
        words: &["suiting", "suit", "worsteds"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "navy",
        weft: None,
        note: "suiting: 2/2 twill in worsted (as serge)",
        stand_in: false,
    },
    NamedFabric {
        words: &["ottoman", "grosgrain", "bengaline"],
        weave: "warp rib 2",
        fibre: "silk",
        warp: "black",
        weft: None,
        note: "ottoman/grosgrain: warp rib with a thick weft",
        stand_in: false,
    },
];

/// Finds the named fabric in the prompt (marking its word).
pub fn named_fabric(p: &mut Prompt) -> Option<&'static NamedFabric> {
    FABRICS.iter().find(|f| p.take(f.words))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_parses_and_stand_ins_say_so() {
        for f in FABRICS {
            let w = fabric::spec::parse_weave(f.weave).unwrap();
            let d = w.draft().unwrap();
            assert!(d.width <= 16 && d.height <= 16, "{}", f.name());
            assert!(f.note.starts_with(f.name()) || !f.stand_in, "{}", f.note);
            assert_eq!(f.stand_in, f.note.contains("stand-in"), "{}", f.name());
        }
        let stand_ins: Vec<&str> = FABRICS
            .iter()
            .filter(|f| f.stand_in)
            .map(|f| f.name())
            .collect();
        assert_eq!(
            stand_ins,
            ["velvet", "corduroy", "terry", "leno", "jacquard"]
        );
    }
}
