//! From prompt words to a weave: the family, its numbers and the draft.
//!
//! Rules (`docs/fabric-knowledge.md` sections 2, 3 and 8):
//! - a fabric name (`denim`, `gabardine`, `oxford`, `taffeta`...) picks its
//!   row of the fabric table, which gives the weave and the defaults for
//!   fibre and colours ([`NamedFabric`]);
//! - a structure word (`twill`, `satin`, `herringbone`, `basket`, `waffle`...)
//!   overrides the fabric's weave;
//! - numbers refine it: `a/b[/c/d]` twill runs (warp first), `N-harness`,
//!   `N-shaft` or `N-end` (satin n, herringbone stripe, waffle shafts),
//!   `move m`, `Z`/`right-hand` and `S`/`left-hand`, `warp-faced` and
//!   `weft-faced`;
//! - numbers that would break the 16 x 16 target or the family's rules (a
//!   satin move not coprime to n) are replaced by the nearest valid ones and
//!   the change is reported;
//! - no structure at all gives plain weave, the maximum-interlacement default.
//!
//! Structures a binary 16 x 16 draft cannot hold (velvet, corduroy, terry,
//! leno, jacquard, damask) get the stand-in of section 3 and a note.

use super::prompt::Prompt;
use crate::rules::{check_with, Limits};
use crate::weaves::{Direction, Weave};
use crate::Draft;

/// The weave family, as the prompt suite checks it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
    BrokenTwill,
    /// Herringbone.
    Herringbone,
    /// Point (chevron) twill.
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
    MonksBelt,
}

impl Family {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Family::Plain => "plain",
            Family::Basket => "basket",
            Family::Oxford => "oxford",
            Family::Rib => "rib",
            Family::Twill => "twill",
            Family::BrokenTwill => "broken twill",
            Family::Herringbone => "herringbone",
            Family::PointTwill => "point twill",
            Family::Diamond => "diamond",
            Family::Satin => "satin",
            Family::Sateen => "sateen",
            Family::Waffle => "waffle",
            Family::Huck => "huck",
            Family::Houndstooth => "houndstooth",
            Family::Crepe => "crepe",
            Family::Overshot => "overshot",
            Family::MonksBelt => "monks belt",
        }
    }
}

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
    },
    NamedFabric {
        words: &["chambray"],
        weave: "plain",
        fibre: "cotton",
        warp: "light blue",
        weft: Some("white"),
        note: "chambray: plain weave, coloured warp, white weft",
    },
    NamedFabric {
        words: &["oxford"],
        weave: "oxford",
        fibre: "cotton",
        warp: "light blue",
        weft: Some("white"),
        note: "oxford: 2x1 basket, coloured warp, white weft",
    },
    NamedFabric {
        words: &["poplin"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "poplin: plain weave, fine combed cotton",
    },
    NamedFabric {
        words: &["broadcloth"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "broadcloth: tight plain weave",
    },
    NamedFabric {
        words: &["canvas"],
        weave: "plain",
        fibre: "cotton",
        warp: "ecru",
        weft: None,
        note: "canvas: plain weave, heavy ply yarns",
    },
    NamedFabric {
        words: &["duck"],
        weave: "oxford",
        fibre: "cotton",
        warp: "ecru",
        weft: None,
        note: "duck: 2x1 warp basket, heavy ply yarns",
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
    },
    NamedFabric {
        words: &["gabardine"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "khaki",
        weft: None,
        note: "gabardine: warp-faced 2/2 twill, worsted",
    },
    NamedFabric {
        words: &["drill"],
        weave: "twill 2/1 S",
        fibre: "cotton",
        warp: "khaki",
        weft: None,
        note: "drill: 2/1 warp-faced twill, often left-hand",
    },
    NamedFabric {
        words: &["chino", "chinos", "twill-chino"],
        weave: "twill 2/1 Z",
        fibre: "cotton",
        warp: "khaki",
        weft: None,
        note: "chino: 2/1 twill, combed cotton",
    },
    NamedFabric {
        words: &["serge"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "navy",
        weft: None,
        note: "serge: 2/2 twill, worsted",
    },
    NamedFabric {
        words: &["tweed"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "heather brown",
        weft: None,
        note: "tweed: 2/2 twill in woolen-spun yarn",
    },
    NamedFabric {
        words: &["flannel"],
        weave: "twill 2/2 Z",
        fibre: "woolen",
        warp: "heather grey",
        weft: None,
        note: "flannel: 2/2 twill, napped after weaving",
    },
    NamedFabric {
        words: &["charmeuse"],
        weave: "satin 8/3",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "charmeuse: warp-faced silk satin",
    },
    NamedFabric {
        words: &["taffeta"],
        weave: "plain",
        fibre: "silk",
        warp: "burgundy",
        weft: None,
        note: "taffeta: plain weave, filament, fine weft rib",
    },
    NamedFabric {
        words: &["organza"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "organza: open plain weave, hard-twisted filament",
    },
    NamedFabric {
        words: &["chiffon", "georgette"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "chiffon: open plain weave, crepe yarns",
    },
    NamedFabric {
        words: &["shantung", "dupion", "dupioni"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "shantung: plain weave with a slubbed weft",
    },
    NamedFabric {
        words: &["habotai", "pongee"],
        weave: "plain",
        fibre: "silk",
        warp: "ivory",
        weft: None,
        note: "a plain-woven silk",
    },
    NamedFabric {
        words: &["velvet", "velour"],
        weave: "plain",
        fibre: "viscose",
        warp: "burgundy",
        weft: None,
        note: "velvet is a pile fabric (not binary); stand-in: its plain ground",
    },
    NamedFabric {
        words: &["corduroy", "velveteen"],
        weave: "twill 2/1 Z",
        fibre: "cotton",
        warp: "tan",
        weft: None,
        note: "corduroy is a weft-pile fabric (not binary); stand-in: its twill ground",
    },
    NamedFabric {
        words: &["terry", "towelling", "toweling"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "terry is a loop-pile fabric (not binary); stand-in: its plain ground",
    },
    NamedFabric {
        words: &["leno", "gauze", "cheesecloth"],
        weave: "plain",
        fibre: "cotton",
        warp: "white",
        weft: None,
        note: "leno has crossed warps (not binary); stand-in: open plain weave",
    },
    NamedFabric {
        words: &["damask", "jacquard", "brocade"],
        weave: "satin 8/3",
        fibre: "silk",
        warp: "champagne",
        weft: None,
        note: "damask needs more than 16 shafts; stand-in: its satin ground",
    },
    NamedFabric {
        words: &["suiting", "suit", "worsteds"],
        weave: "twill 2/2 Z",
        fibre: "worsted",
        warp: "navy",
        weft: None,
        note: "suiting: 2/2 twill in worsted (as serge)",
    },
    NamedFabric {
        words: &["ottoman", "grosgrain", "bengaline"],
        weave: "warp rib 2",
        fibre: "silk",
        warp: "black",
        weft: None,
        note: "ottoman/grosgrain: warp rib with a thick weft",
    },
];

/// What the weave choice decided.
#[derive(Clone, Debug)]
pub struct WeaveChoice {
    /// Family.
    pub family: Family,
    /// The library weave, when one was used.
    pub weave: Option<Weave>,
    /// The draft (within 16 x 16, rules checked).
    pub draft: Draft,
    /// The named fabric, if one was recognised.
    pub fabric: Option<&'static NamedFabric>,
    /// Reasons, in the order the decisions were taken.
    pub reasons: Vec<String>,
}

/// Numbers written in the prompt.
#[derive(Clone, Debug, Default)]
struct Numbers {
    runs: Option<Vec<usize>>,
    harness: Option<usize>,
    moves: Option<usize>,
    dir: Option<Direction>,
    warp_faced: Option<bool>,
    /// A bare integer (`warp rib 3`).
    bare: Option<usize>,
}

fn parse_int(s: &str) -> Option<usize> {
    if s.is_empty() || s.len() > 4 || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

fn numbers(p: &mut Prompt) -> Numbers {
    let mut n = Numbers::default();
    let mut i = 0;
    while i < p.len() {
        let w = p.word(i).to_string();
        if p.is_used(i) {
            i += 1;
            continue;
        }
        // a/b[/c/d] runs, or axb basket
        let parts: Vec<&str> = w.split(['/', 'x']).collect();
        if parts.len() >= 2 && parts.iter().all(|s| parse_int(s).is_some()) {
            let v: Vec<usize> = parts.iter().filter_map(|s| parse_int(s)).collect();
            n.runs = Some(v);
            p.mark(i..i + 1);
            i += 1;
            continue;
        }
        // N-harness / N-shaft / N-end / N harness
        let suffixes = [
            "-harness", "-shaft", "-end", "-ends", "-leaf", "harness", "shaft",
        ];
        if let Some(num) = suffixes
            .iter()
            .find_map(|s| w.strip_suffix(s).and_then(parse_int))
        {
            n.harness = Some(num);
            p.mark(i..i + 1);
            i += 1;
            continue;
        }
        if let Some(num) = parse_int(&w) {
            if ["harness", "shaft", "shafts", "end", "ends", "leaf"].contains(&p.word(i + 1)) {
                n.harness = Some(num);
                p.mark(i..i + 2);
                i += 2;
                continue;
            }
        }
        if w == "move" || w == "m" {
            if let Some(num) = parse_int(p.word(i + 1)) {
                n.moves = Some(num);
                p.mark(i..i + 2);
                i += 2;
                continue;
            }
        }
        if let Some(num) = parse_int(&w).filter(|n| (1..=16).contains(n)) {
            n.bare = Some(num);
            p.mark(i..i + 1);
            i += 1;
            continue;
        }
        if let Some(num) = w.strip_prefix("m=").and_then(parse_int) {
            n.moves = Some(num);
            p.mark(i..i + 1);
        }
        match w.as_str() {
            "z" | "right-hand" | "righthand" | "/" => {
                n.dir = Some(Direction::Z);
                p.mark(i..i + 1);
            }
            "s" | "left-hand" | "lefthand" | "\\" => {
                n.dir = Some(Direction::S);
                p.mark(i..i + 1);
            }
            "warp-faced" => {
                n.warp_faced = Some(true);
                p.mark(i..i + 1);
            }
            "weft-faced" => {
                n.warp_faced = Some(false);
                p.mark(i..i + 1);
            }
            _ => {}
        }
        if (w == "right" || w == "left") && p.word(i + 1) == "hand" {
            n.dir = Some(if w == "right" {
                Direction::Z
            } else {
                Direction::S
            });
            p.mark(i..i + 2);
        }
        i += 1;
    }
    n
}

/// Finds the named fabric in the prompt (marking its word).
pub fn named_fabric(p: &mut Prompt) -> Option<&'static NamedFabric> {
    FABRICS.iter().find(|f| p.take(f.words))
}

fn valid_satin_moves(n: usize) -> Vec<usize> {
    let gcd = |mut a: usize, mut b: usize| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    (2..n.saturating_sub(1))
        .filter(|&m| gcd(m, n) == 1)
        .collect()
}

/// The default move for an n-end satin: the table's first (`8/3`, `5/2`).
fn default_move(n: usize) -> Option<usize> {
    let v = valid_satin_moves(n);
    if n == 8 {
        return Some(3);
    }
    v.first().copied()
}

/// A crepe weave: seeded depth-first search on 8 x 8 for an irregular
/// interlacing (`docs/fabric-knowledge.md` section 2, crepe row): rows with
/// 3..=5 warp-up cells and cyclic floats of at most 3, columns the same, no
/// diagonal or anti-diagonal run of 3 equal cells (no twill line), every
/// weaving rule, minimal repeat 8 x 8. Candidate rows are tried in an order
/// shuffled by `seed`, so the result is deterministic for a seed.
pub fn crepe(seed: u64) -> Draft {
    let mut state = seed ^ 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) as u32
    };
    let bit = |row: u8, e: i64| row >> (e.rem_euclid(8) as u32) & 1 == 1;
    let max_run = |get: &dyn Fn(i64) -> bool| {
        let mut best = 0;
        for s in 0..8 {
            let mut n = 0;
            while n < 8 && get(s + n) == get(s) {
                n += 1;
            }
            best = best.max(n);
        }
        best
    };
    let mut cands: Vec<u8> = (0..=255u8)
        .filter(|&r| (3..=5).contains(&r.count_ones()) && max_run(&|e| bit(r, e)) <= 3)
        .collect();
    for i in (1..cands.len()).rev() {
        cands.swap(i, next() as usize % (i + 1));
    }
    let limits = Limits {
        max_float: 3,
        ..Limits::target_16()
    };
    // local rules between row p and the rows before it (non-cyclic in p)
    let fits = |rows: &[u8], r: u8| {
        let p = rows.len();
        for e in 0..8i64 {
            if p >= 3 && (1..=3).all(|k| bit(rows[p - k], e) == bit(r, e)) {
                return false;
            }
            if p >= 2 {
                for s in [1i64, -1] {
                    if bit(rows[p - 1], e - s) == bit(r, e)
                        && bit(rows[p - 2], e - 2 * s) == bit(r, e)
                    {
                        return false;
                    }
                }
            }
        }
        true
    };
    let mut rows: Vec<u8> = Vec::new();
    let mut idx: Vec<usize> = vec![0];
    let mut nodes = 0u64;
    while let Some(i) = idx.last_mut() {
        nodes += 1;
        if nodes > 5_000_000 {
            break;
        }
        if *i >= cands.len() {
            idx.pop();
            rows.pop();
            if let Some(j) = idx.last_mut() {
                *j += 1;
            }
            continue;
        }
        let r = cands[*i];
        if !fits(&rows, r) {
            *i += 1;
            continue;
        }
        rows.push(r);
        if rows.len() == 8 {
            // cyclic closure in p: repeat the first rows after the last
            let ext: Vec<u8> = rows.iter().chain(rows.iter().take(3)).copied().collect();
            let closed = (8..11).all(|p| fits(&ext[..p], ext[p]));
            let d = Draft::from_fn(8, 8, |e, p| bit(rows[p], e as i64));
            if let Some(d) = d.filter(|d| {
                closed
                    && check_with(d, &limits).is_ok()
                    && crate::rules::minimal_repeat(d) == (8, 8)
            }) {
                let balanced =
                    (0..8).all(|e| (3..=5).contains(&d.column(e).iter().filter(|&&b| b).count()));
                if balanced {
                    return d;
                }
            }
            rows.pop();
            if let Some(j) = idx.last_mut() {
                *j += 1;
            }
            continue;
        }
        idx.push(0);
    }
    // not reached for any seed tried (the tests run several); a valid
    // fallback keeps the contract
    Weave::Plain.draft().unwrap_or_else(|_| unreachable!())
}

/// Chooses the weave for the prompt. `seed` drives the crepe search.
pub fn choose(p: &mut Prompt, seed: u64) -> WeaveChoice {
    let fabric = named_fabric(p);
    let nums = numbers(p);
    let mut reasons = Vec::new();
    let mut family = None;
    // structure words, most specific first
    let words: &[(&[&str], Family)] = &[
        (
            &[
                "houndstooth",
                "hounds-tooth",
                "dogtooth",
                "puppytooth",
                "pied-de-poule",
            ],
            Family::Houndstooth,
        ),
        (&["herringbone", "chevron-twill"], Family::Herringbone),
        (
            &[
                "birdseye",
                "bird's-eye",
                "birds-eye",
                "goose-eye",
                "diamond",
                "diamonds",
                "diaper",
            ],
            Family::Diamond,
        ),
        (
            &["chevron", "point", "zigzag", "zig-zag"],
            Family::PointTwill,
        ),
        (&["broken"], Family::BrokenTwill),
        (&["sateen"], Family::Sateen),
        (&["satin"], Family::Satin),
        (&["waffle", "honeycomb"], Family::Waffle),
        (&["huck", "huckaback"], Family::Huck),
        (&["overshot", "coverlet"], Family::Overshot),
        (&["monk's", "monks"], Family::MonksBelt),
        (&["crepe", "crêpe", "crape"], Family::Crepe),
        (
            &["basket", "hopsack", "panama", "matt", "basketweave"],
            Family::Basket,
        ),
        (&["rib", "ribbed", "repp", "rep"], Family::Rib),
        (&["twill", "twilled", "twills"], Family::Twill),
        (&["plain", "tabby"], Family::Plain),
    ];
    let mut birdseye = false;
    let mut goose = false;
    for (ws, fam) in words {
        if let Some(i) = p.find(ws) {
            birdseye |= ["birdseye", "bird's-eye", "birds-eye", "diaper"].contains(&p.word(i));
            goose |= p.word(i) == "goose-eye";
            p.mark(i..i + 1);
            if *fam == Family::MonksBelt {
                p.take(&["belt"]);
            }
            if *fam == Family::Diamond && p.word(i) == "goose" {
                goose = true;
            }
            if family.is_none() {
                family = Some(*fam);
            }
        }
    }
    if p.find(&["goose"]).is_some() && p.find(&["eye"]).is_some() {
        p.take(&["goose"]);
        p.take(&["eye"]);
        goose = true;
        family.get_or_insert(Family::Diamond);
    }
    // crepe with silk is the crepe-yarn plain weave (section 8)
    let silk = ["silk", "chine", "chiffon", "georgette"]
        .iter()
        .any(|w| p.tokens.iter().any(|t| t.text == *w));
    if family == Some(Family::Crepe) && silk {
        family = Some(Family::Plain);
        reasons.push(
            "crepe with silk: plain weave in high-twist crepe yarns (fabric-knowledge section 8)"
                .into(),
        );
        if p.take(&["de"]) {
            p.take(&["chine"]);
        }
    }
    // a twill number with no word means a twill
    let fabric_weave = fabric.and_then(|f| crate::spec::parse_weave(f.weave).ok());
    let family = match family {
        Some(f) => {
            reasons.push(format!("`{}` named in the prompt", f.name()));
            f
        }
        None => {
            match (&fabric_weave, &nums.runs) {
                (_, Some(r)) if r.len() >= 2 && r.len() % 2 == 0 && fabric.is_none() => {
                    reasons.push("a/b numbers without a structure word: a twill".into());
                    Family::Twill
                }
                (Some(w), _) => {
                    reasons.push(format!(
                        "{} (fabric-knowledge section 3)",
                        fabric.map_or("", |f| f.note)
                    ));
                    family_of(w)
                }
                _ if p
                    .tokens
                    .iter()
                    .any(|t| ["tartan", "plaid", "glen", "prince"].contains(&t.text.as_str())) =>
                {
                    reasons.push("tartan and glen checks are woven in 2/2 twill (fabric-knowledge section 2)".into());
                    Family::Twill
                }
                _ => {
                    reasons.push(
                        "no weave named: plain weave, the default of maximum interlacement".into(),
                    );
                    Family::Plain
                }
            }
        }
    };
    let dir = nums.dir.unwrap_or(match &fabric_weave {
        Some(Weave::Twill { dir, .. }) => *dir,
        _ => Direction::Z,
    });
    let fabric_runs = match &fabric_weave {
        Some(Weave::Twill { runs, .. }) => Some(runs.clone()),
        _ => None,
    };
    let twill_runs = |default: &[usize]| -> Vec<usize> {
        match &nums.runs {
            Some(r)
                if r.len() % 2 == 0
                    && r.iter().all(|&x| x >= 1)
                    && r.iter().sum::<usize>() <= 8 =>
            {
                r.clone()
            }
            _ => fabric_runs.clone().unwrap_or(default.to_vec()),
        }
    };
    let weave = match family {
        Family::Plain => Some(Weave::Plain),
        Family::Basket => {
            let a = nums
                .runs
                .as_ref()
                .map(|r| r[0])
                .or(nums.harness)
                .or(nums.bare)
                .unwrap_or(2)
                .clamp(2, 8);
            Some(Weave::Basket(a))
        }
        Family::Oxford => Some(Weave::Oxford),
        Family::Rib => {
            let k = nums
                .harness
                .or(nums.bare)
                .or(nums.runs.as_ref().map(|r| r[0]))
                .unwrap_or(2)
                .clamp(2, 8);
            if p.take(&["weft"]) {
                Some(Weave::WeftRib(k))
            } else {
                p.take(&["warp"]);
                match fabric_weave {
                    Some(w @ Weave::WarpRib(_))
                        if nums.harness.is_none() && nums.bare.is_none() =>
                    {
                        Some(w)
                    }
                    _ => Some(Weave::WarpRib(k)),
                }
            }
        }
        Family::Twill => {
            let mut runs = twill_runs(&[2, 2]);
            if let (Some(false), true) = (nums.warp_faced, runs[0] > runs[1]) {
                runs.reverse();
            }
            Some(Weave::Twill { runs, dir })
        }
        Family::BrokenTwill => {
            let runs = match &nums.runs {
                Some(r)
                    if r.len() == 2
                        && r.iter().sum::<usize>() == 4
                        && r.iter().all(|&x| x >= 1) =>
                {
                    r.clone()
                }
                _ => fabric_runs
                    .clone()
                    .filter(|r| r.iter().sum::<usize>() == 4)
                    .unwrap_or(vec![2, 2]),
            };
            Some(Weave::BrokenTwill { runs })
        }
        Family::Herringbone => {
            let runs = twill_runs(&[2, 2]);
            let n: usize = runs.iter().sum();
            let mut period = nums.harness.unwrap_or(8).max(n);
            if 2 * period > 16 {
                reasons.push(format!(
                    "herringbone stripe {period} would exceed 16 ends: 8"
                ));
                period = 8;
            }
            Some(Weave::Herringbone { runs, period })
        }
        Family::PointTwill => Some(Weave::PointTwill {
            runs: twill_runs(&[2, 2]),
        }),
        Family::Diamond if goose => Some(Weave::GooseEye),
        Family::Diamond if birdseye || nums.runs.is_none() => Some(Weave::Birdseye),
        Family::Diamond => Some(Weave::Diamond {
            runs: twill_runs(&[2, 2]),
        }),
        Family::Satin | Family::Sateen => {
            let warp_faced = nums.warp_faced.unwrap_or(family == Family::Satin);
            let default_n = if family == Family::Satin { 8 } else { 5 };
            let mut n = nums.harness.unwrap_or(default_n);
            if !(5..=16).contains(&n) || default_move(n).is_none() {
                reasons.push(format!(
                    "no regular {n}-end satin within 16 (n = 4 and 6 have none): {default_n}-end"
                ));
                n = default_n;
            }
            let m = match nums.moves {
                Some(m) if valid_satin_moves(n).contains(&m) => m,
                Some(m) => {
                    let d = default_move(n).unwrap_or(2);
                    reasons.push(format!("move {m} is not valid for {n}-end satin (needs 1 < m < n-1, gcd(m, n) = 1): move {d}"));
                    d
                }
                None => default_move(n).unwrap_or(2),
            };
            Some(Weave::Satin { n, m, warp_faced })
        }
        Family::Waffle => {
            let h = match nums.harness {
                Some(h) if (3..=9).contains(&h) => h,
                Some(h) => {
                    reasons.push(format!("waffle on {h} shafts exceeds 16 x 16: 4 shafts"));
                    4
                }
                None => 4,
            };
            Some(Weave::Waffle(h))
        }
        Family::Huck => Some(Weave::Huck),
        Family::Houndstooth => {
            let puppy = p.tokens.iter().any(|t| t.text == "puppytooth");
            Some(Weave::Houndstooth(if puppy { 2 } else { 4 }))
        }
        Family::Overshot => Some(Weave::Overshot([4, 2, 4, 2])),
        Family::MonksBelt => Some(Weave::MonksBelt(2)),
        Family::Crepe => None,
    };
    let built = match &weave {
        Some(w) => w.draft().ok(),
        None => Some(crepe(seed)),
    };
    // the family follows the draft built (a warp-faced `sateen` is a satin)
    let family = weave.as_ref().map_or(family, family_of);
    let (weave, draft, family) = match built {
        Some(d)
            if d.width <= 16 && d.height <= 16 && check_with(&d, &limits_for(family)).is_ok() =>
        {
            (weave, d, family)
        }
        _ => {
            reasons.push(format!(
                "the {} draft did not fit 16 x 16 or broke a weaving rule: plain weave",
                family.name()
            ));
            (
                Some(Weave::Plain),
                Weave::Plain.draft().unwrap_or_else(|_| unreachable!()),
                Family::Plain,
            )
        }
    };
    if let Some(w) = &weave {
        reasons.push(format!(
            "draft `{w}`, {} x {} repeat",
            draft.width, draft.height
        ));
    }
    WeaveChoice {
        family,
        weave,
        draft,
        fabric,
        reasons,
    }
}

/// The float limit a family allows (fabric-knowledge section 4, rule 5).
pub fn limits_for(family: Family) -> Limits {
    let max_float = match family {
        Family::Satin
        | Family::Sateen
        | Family::Overshot
        | Family::MonksBelt
        | Family::Waffle
        | Family::Huck => 15,
        Family::Crepe => 3,
        _ => 8,
    };
    Limits {
        max_float,
        ..Limits::target_16()
    }
}

/// The family of a library weave.
pub fn family_of(w: &Weave) -> Family {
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
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pick(s: &str) -> WeaveChoice {
        choose(&mut Prompt::new(s), 1)
    }

    #[test]
    fn numbers_refine_the_family() {
        let c = pick("navy 3/1 twill, left-hand");
        assert_eq!(
            c.weave,
            Some(Weave::Twill {
                runs: vec![3, 1],
                dir: Direction::S
            })
        );
        let c = pick("5-harness satin");
        assert_eq!(
            c.weave,
            Some(Weave::Satin {
                n: 5,
                m: 2,
                warp_faced: true
            })
        );
        let c = pick("8 shaft satin move 5");
        assert_eq!(
            c.weave,
            Some(Weave::Satin {
                n: 8,
                m: 5,
                warp_faced: true
            })
        );
    }

    #[test]
    fn invalid_numbers_are_repaired_with_a_reason() {
        let c = pick("satin 8-harness move 4");
        assert_eq!(
            c.weave,
            Some(Weave::Satin {
                n: 8,
                m: 3,
                warp_faced: true
            })
        );
        assert!(c.reasons.iter().any(|r| r.contains("move 4 is not valid")));
        let c = pick("6-harness satin");
        assert!(c.reasons.iter().any(|r| r.contains("n = 4 and 6")));
    }

    #[test]
    fn crepe_search_is_deterministic_and_valid() {
        for seed in [0, 1, 7, 12345] {
            let a = crepe(seed);
            assert_eq!(a, crepe(seed));
            assert!(check_with(&a, &limits_for(Family::Crepe)).is_ok());
            assert_eq!((a.width, a.height), (8, 8), "seed {seed}");
        }
    }
}
