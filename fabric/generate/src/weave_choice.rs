//! From prompt words to a weave: the family, its numbers and the draft.
//!
//! Rules (`docs/fabric-knowledge.md` sections 2, 3 and 8), in the order
//! [`choose`] applies them:
//! 1. a fabric name (`denim`, `gabardine`, `oxford`, `taffeta`...) picks its
//!    row of the fabric table, which gives the weave and the defaults for
//!    fibre and colours ([`crate::fabrics`]);
//! 2. numbers and hand words are read ([`Numbers`]);
//! 3. a structure word (`twill`, `satin`, `herringbone`, `basket`,
//!    `waffle`... [`STRUCTURE_WORDS`], most specific first) overrides the
//!    fabric's weave; crepe with silk is the crepe-yarn plain weave
//!    (section 8);
//! 4. without one: a/b numbers mean a twill, a named fabric its weave, a
//!    tartan or glen check a 2/2 twill, and nothing at all plain weave, the
//!    maximum-interlacement default;
//! 5. the numbers refine the family's library weave, as written when they
//!    fit the 16 x 16 target and the family's rules (`twill 5/5` is a 10-end
//!    twill, `satin 11/4` an 11-end satin); a number that does not fit (a
//!    float over 8, a repeat over 16, a satin move not coprime to n) is
//!    replaced by the nearest one that does, and the repair is stated
//!    ([`WeaveChoice::repairs`]: the notes of `params.json`, and stderr);
//! 6. the draft is built (the crepe family by the seeded search of
//!    [`fabric::weaves::crepe`]) and checked; one that does not fit 16 x 16
//!    or breaks a rule is replaced by plain weave, with the reason.
//!
//! Structures a binary 16 x 16 draft cannot hold (velvet, corduroy, terry,
//! leno, jacquard, damask) get the stand-in of section 3
//! ([`crate::fabrics::NamedFabric::stand_in`]).

use crate::fabrics::{named_fabric, NamedFabric};
use crate::family::Family;
use crate::numbers::Numbers;
use crate::prompt::Prompt;
use crate::variety;
use crate::DraftSource;
use fabric::rules::check_with;
use fabric::weaves::{satin, Direction, Weave};
use fabric::Draft;

/// What the weave choice decided.
#[derive(Clone, Debug)]
pub struct WeaveChoice {
    /// Family.
    pub family: Family,
    /// Where the draft comes from: a library weave or the crepe search.
    pub source: DraftSource,
    /// The draft (within 16 x 16, rules checked).
    pub draft: Draft,
    /// The named fabric, if one was recognised.
    pub fabric: Option<&'static NamedFabric>,
    /// Reasons, in the order the decisions were taken.
    pub reasons: Vec<String>,
    /// Numbers of the prompt that could not be woven as written, each with
    /// what was woven instead (`repaired: ...`; notes and stderr).
    pub repairs: Vec<String>,
}

/// Structure words and the family each names, most specific first: every
/// group's first unused word is marked; the first group found names the
/// family.
pub const STRUCTURE_WORDS: &[(&[&str], Family)] = &[
    (
        &[
            "houndstooth",
            "hounds-tooth",
            "dogtooth",
            "puppytooth",
            "puppy-tooth",
            "dogstooth",
            "dog's-tooth",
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
    (&["damask"], Family::Damask),
    (&["sateen"], Family::Sateen),
    (&["satin"], Family::Satin),
    (&["waffle", "honeycomb"], Family::Waffle),
    (&["huck", "huckaback"], Family::Huck),
    (&["overshot"], Family::Overshot),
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

/// Houndstooth words that mean the small (2-thread block) houndstooth.
const PUPPY_WORDS: &[&str] = &["puppytooth", "puppy-tooth"];

/// Diamond words that mean the 6 x 6 birdseye.
const BIRDSEYE_WORDS: &[&str] = &["birdseye", "bird's-eye", "birds-eye", "diaper"];

/// Words that make a crepe the crepe-yarn plain weave (section 8).
const SILK_WORDS: &[&str] = &["silk", "chine", "chiffon", "georgette"];

/// Patterns woven in plain weave whatever the fabric named (section 3).
const PLAIN_PATTERN_WORDS: &[&str] = &["madras", "seersucker"];

/// Check words woven in 2/2 twill (section 2).
const CHECK_WORDS: &[&str] = &["tartan", "plaid", "glen", "prince"];

/// What the structure words named.
#[derive(Clone, Copy, Debug, Default)]
struct Structure {
    /// The family of the first group found.
    family: Option<Family>,
    /// A birdseye word.
    birdseye: bool,
    /// `goose-eye`, or `goose` and `eye`.
    goose: bool,
}

/// Chooses the weave for the prompt. `seed` drives the crepe search.
pub fn choose(p: &mut Prompt, seed: u64) -> WeaveChoice {
    let fabric = named_fabric(p);
    let nums = Numbers::read(p);
    let mut reasons = Vec::new();
    let structure = structure_words(p, &mut reasons);
    let named = crepe_with_silk(p, structure.family, &mut reasons);
    let fabric_weave = fabric.and_then(|f| fabric::spec::parse_weave(f.weave).ok());
    let family = family_for(p, named, fabric, fabric_weave.as_ref(), &nums, &mut reasons);
    let mut refine = Refine {
        nums: &nums,
        fabric_weave: fabric_weave.as_ref(),
        repairs: Vec::new(),
        seed,
        free: Vec::new(),
    };
    let weave = refine.weave(p, family, structure);
    let repairs = refine.repairs;
    reasons.extend(refine.free);
    let (source, draft, family) = build(weave, family, seed, &mut reasons);
    if let DraftSource::Library(w) = &source {
        reasons.push(format!(
            "draft `{w}`, {} x {} repeat",
            draft.width, draft.height
        ));
    }
    WeaveChoice {
        family,
        source,
        draft,
        fabric,
        reasons,
        repairs,
    }
}

/// Marks the structure words of every group and reports what they named.
fn structure_words(p: &mut Prompt, reasons: &mut Vec<String>) -> Structure {
    let mut s = Structure::default();
    for &(words, family) in STRUCTURE_WORDS {
        if let Some(n) = p.take_negated(words) {
            reasons.push(format!("`{n}`: not woven as {}", family.name()));
        }
        if let Some(i) = p.find(words) {
            s.birdseye |= BIRDSEYE_WORDS.contains(&p.word(i));
            s.goose |= p.word(i) == "goose-eye";
            p.mark(i..i + 1);
            if family == Family::MonksBelt {
                p.take(&["belt"]);
            }
            s.family.get_or_insert(family);
        }
    }
    if p.find(&["goose"]).is_some() && p.find(&["eye"]).is_some() {
        p.take(&["goose"]);
        p.take(&["eye"]);
        s.goose = true;
        s.family.get_or_insert(Family::Diamond);
    }
    s
}

/// Crepe with silk is plain weave in high-twist crepe yarns (section 8);
/// `crepe de chine` takes its words.
fn crepe_with_silk(
    p: &mut Prompt,
    named: Option<Family>,
    reasons: &mut Vec<String>,
) -> Option<Family> {
    let silk = SILK_WORDS.iter().any(|w| p.has(w));
    if named != Some(Family::Crepe) || !silk {
        return named;
    }
    reasons.push(
        "crepe with silk: plain weave in high-twist crepe yarns (fabric-knowledge section 8)"
            .into(),
    );
    if p.take(&["de"]) {
        p.take(&["chine"]);
    }
    Some(Family::Plain)
}

/// The family: the one a structure word named, else what the numbers, the
/// named fabric or a check word imply, else plain weave.
fn family_for(
    p: &Prompt,
    named: Option<Family>,
    fabric: Option<&NamedFabric>,
    fabric_weave: Option<&Weave>,
    nums: &Numbers,
    reasons: &mut Vec<String>,
) -> Family {
    if let Some(f) = named {
        reasons.push(format!("`{}` named in the prompt", f.name()));
        return f;
    }
    if let Some(w) = PLAIN_PATTERN_WORDS.iter().find(|w| p.has(w)) {
        reasons.push(format!(
            "{w} is woven in plain weave (fabric-knowledge section 3)"
        ));
        return Family::Plain;
    }
    match (fabric_weave, &nums.runs) {
        (_, Some(r)) if r.len() >= 2 && r.len() % 2 == 0 && fabric.is_none() => {
            reasons.push("a/b numbers without a structure word: a twill".into());
            Family::Twill
        }
        (Some(w), _) => {
            reasons.push(format!(
                "{} (fabric-knowledge section 3)",
                fabric.map_or("", |f| f.note)
            ));
            Family::of_weave(w)
        }
        _ if CHECK_WORDS.iter().any(|w| p.has(w)) => {
            reasons.push(
                "tartan and glen checks are woven in 2/2 twill (fabric-knowledge section 2)".into(),
            );
            Family::Twill
        }
        _ => {
            reasons
                .push("no weave named: plain weave, the default of maximum interlacement".into());
            Family::Plain
        }
    }
}

/// Builds the draft of `weave` (`None`: the crepe search) and checks it
/// against the family's limits; the family follows the weave built (a
/// warp-faced `sateen` is a satin). A draft that does not fit 16 x 16 or
/// breaks a rule, or a crepe search that finds none, gives plain weave and
/// the reason.
fn build(
    weave: Option<Weave>,
    family: Family,
    seed: u64,
    reasons: &mut Vec<String>,
) -> (DraftSource, Draft, Family) {
    let (source, built) = match weave {
        Some(w) => {
            let d = w.draft().ok();
            (DraftSource::Library(w), d)
        }
        None => (
            DraftSource::Crepe { seed },
            fabric::weaves::crepe::crepe(seed),
        ),
    };
    let family = match &source {
        DraftSource::Library(w) => Family::of_weave(w),
        _ => family,
    };
    match built {
        Some(d) if d.width <= 16 && d.height <= 16 && check_with(&d, &family.limits()).is_ok() => {
            (source, d, family)
        }
        None if source == (DraftSource::Crepe { seed }) => {
            reasons.push(format!(
                "the crepe search found no draft for seed {seed} within its budget: plain weave"
            ));
            plain()
        }
        _ => {
            reasons.push(format!(
                "the {} draft did not fit 16 x 16 or broke a weaving rule: plain weave",
                family.name()
            ));
            plain()
        }
    }
}

/// Plain weave, the fallback of [`build`].
fn plain() -> (DraftSource, Draft, Family) {
    (
        DraftSource::Library(Weave::Plain),
        Weave::Plain.draft().unwrap_or_else(|_| unreachable!()),
        Family::Plain,
    )
}

/// The numbers of the prompt and the named fabric's weave, which refine a
/// family into its library weave; every number that cannot be woven as
/// written is changed to the nearest one that can and the change goes to
/// `repairs`.
struct Refine<'a> {
    nums: &'a Numbers,
    fabric_weave: Option<&'a Weave>,
    repairs: Vec<String>,
    /// The seed of the choices the prompt leaves free ([`crate::variety`]).
    seed: u64,
    /// Reasons of those choices.
    free: Vec<String>,
}

/// Longest float of the twill-derived families ([`Family::limits`]).
const TWILL_FLOAT: usize = 8;

/// The runs as written (`5/5`).
fn runs_text(r: &[usize]) -> String {
    r.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join("/")
}

/// The nearest runs to `r` with every run in `1..=max_float` and a sum of
/// at most `max_sum`: runs are clamped, then the longest is shortened one
/// thread at a time (`None` when `r` fits already).
fn fit_runs(r: &[usize], max_float: usize, max_sum: usize) -> Option<Vec<usize>> {
    let mut out: Vec<usize> = r.iter().map(|&x| x.clamp(1, max_float)).collect();
    while out.iter().sum::<usize>() > max_sum {
        let Some(i) = (0..out.len())
            .filter(|&i| out[i] > 1)
            .max_by_key(|&i| (out[i], usize::MAX - i))
        else {
            break;
        };
        out[i] -= 1;
    }
    (out != r).then_some(out)
}

/// The nearest overshot blocks to `w` that can be woven
/// ([`fabric::weaves::overshot`]): four blocks (one length is used for all
/// four, fewer are repeated in order, more are cut to four), each even and
/// at least 2 (an odd length is shortened by one, 1 becomes 2), at most 16
/// ends in all (the longest block is shortened by 2 until they fit), and an
/// even number of pattern picks, i.e. a total divisible by 4 (the longest
/// block is shortened by 2 once more).
fn fit_overshot(w: &[usize]) -> [usize; 4] {
    let mut b = [2; 4];
    if !w.is_empty() {
        for (k, x) in b.iter_mut().enumerate() {
            *x = w[k % w.len()];
        }
    }
    for x in &mut b {
        *x = (*x - *x % 2).clamp(2, 16);
    }
    let shorten = |b: &mut [usize; 4]| {
        let i = (0..4).filter(|&i| b[i] > 2).max_by_key(|&i| (b[i], 4 - i));
        if let Some(i) = i {
            b[i] -= 2;
        }
    };
    while b.iter().sum::<usize>() > 16 {
        shorten(&mut b);
    }
    if b.iter().sum::<usize>() % 4 != 0 {
        shorten(&mut b);
    }
    b
}

impl Refine<'_> {
    /// The library weave of `family` (`None` for the crepe search).
    fn weave(&mut self, p: &mut Prompt, family: Family, s: Structure) -> Option<Weave> {
        Some(match family {
            Family::Plain => Weave::Plain,
            Family::Basket => Weave::Basket(self.basket_size()),
            Family::Oxford => Weave::Oxford,
            Family::Rib => self.rib(p),
            Family::Twill => self.twill(p),
            Family::BrokenTwill => self.broken_twill(),
            Family::Herringbone => self.herringbone(),
            // (2n - 2) ends within 16: n <= 9
            Family::PointTwill => Weave::PointTwill {
                runs: self.twill_runs(&[2, 2], 9, "point twill"),
            },
            Family::Diamond if s.goose => Weave::GooseEye,
            Family::Diamond if s.birdseye || self.nums.runs.is_none() => Weave::Birdseye,
            Family::Diamond => Weave::Diamond {
                runs: self.twill_runs(&[2, 2], 9, "diamond"),
            },
            Family::Satin | Family::Sateen => self.satin(family),
            Family::Damask => self.damask(),
            Family::Waffle => self.waffle(),
            Family::Huck => Weave::Huck,
            Family::Houndstooth => {
                let puppy = PUPPY_WORDS.iter().any(|w| p.has(w));
                Weave::Houndstooth(if puppy { 2 } else { 4 })
            }
            Family::Overshot => Weave::Overshot(self.overshot()),
            Family::MonksBelt => Weave::MonksBelt(2),
            Family::Crepe => return None,
        })
    }

    /// The twill direction: written, else the named fabric's, else drawn
    /// from the seed (Z for seed 0).
    fn dir(&mut self) -> Direction {
        if let Some(d) = self.nums.dir {
            return d;
        }
        if let Some(Weave::Twill { dir, .. }) = self.fabric_weave {
            return *dir;
        }
        let d = [Direction::Z, Direction::S]
            [variety::draw(self.seed, variety::key::DIRECTION, 2) as usize];
        if self.seed != 0 {
            self.free.push(format!(
                "no twill direction written: {d:?}, drawn from seed {}",
                self.seed
            ));
        }
        d
    }

    /// The named fabric's twill runs.
    fn fabric_runs(&self) -> Option<Vec<usize>> {
        match self.fabric_weave {
            Some(Weave::Twill { runs, .. }) => Some(runs.clone()),
            _ => None,
        }
    }

    /// The written runs (up/down pairs) as written when every float is at
    /// most 8 and the twill repeat (their sum) at most `max_sum`, else
    /// fitted ([`fit_runs`]) and the repair noted; without written runs the
    /// named fabric's, else `default`.
    fn twill_runs(&mut self, default: &[usize], max_sum: usize, what: &str) -> Vec<usize> {
        match &self.nums.runs {
            Some(r) if r.len() % 2 == 0 => match fit_runs(r, TWILL_FLOAT, max_sum) {
                None => r.clone(),
                Some(fit) => {
                    self.repairs.push(format!(
                        "repaired: {what} {} cannot be woven within the 16 x 16 target (floats at most {TWILL_FLOAT}, a repeat of at most {max_sum} ends): {what} {}",
                        runs_text(r),
                        runs_text(&fit)
                    ));
                    fit
                }
            },
            Some(r) => {
                self.repairs.push(format!(
                    "repaired: {} is not a twill (twill runs come in up/down pairs): {what} {}",
                    runs_text(r),
                    runs_text(&self.fabric_runs().unwrap_or(default.to_vec()))
                ));
                self.fabric_runs().unwrap_or(default.to_vec())
            }
            None => self.fabric_runs().unwrap_or(default.to_vec()),
        }
    }

    /// A written size in `2..=max`, or the nearest with the repair noted.
    fn size(&mut self, written: Option<usize>, default: usize, max: usize, what: &str) -> usize {
        let Some(k) = written else { return default };
        let fit = k.clamp(2, max);
        if fit != k {
            self.repairs.push(format!(
                "repaired: {what} {k} cannot be woven within the 16 x 16 target (sizes 2 to {max}): {what} {fit}"
            ));
        }
        fit
    }

    fn basket_size(&mut self) -> usize {
        let n = self.nums;
        let written = n.runs.as_ref().map(|r| r[0]).or(n.harness).or(n.bare);
        if let Some(r) = n.runs.as_ref().filter(|r| r.iter().any(|&x| x != r[0])) {
            self.repairs.push(format!(
                "repaired: basket {} has unequal blocks; the library's basket is square: basket {}",
                runs_text(r),
                r[0].clamp(2, 8)
            ));
        }
        self.size(written, 2, 8, "basket")
    }

    /// Warp rib unless `weft` is written; a named fabric's warp rib unless
    /// a number is.
    fn rib(&mut self, p: &mut Prompt) -> Weave {
        let n = self.nums;
        let written = n.harness.or(n.bare).or(n.runs.as_ref().map(|r| r[0]));
        let k = self.size(written, 2, 8, "rib");
        if p.take(&["weft"]) {
            return Weave::WeftRib(k);
        }
        p.take(&["warp"]);
        match self.fabric_weave {
            Some(w @ Weave::WarpRib(_)) if n.harness.is_none() && n.bare.is_none() => w.clone(),
            _ => Weave::WarpRib(k),
        }
    }

    /// `weft-faced` turns a warp-faced run pair around. What the prompt
    /// leaves free is drawn from the seed ([`crate::variety`]): the runs
    /// where none are written, none come from the fabric and no check word
    /// fixes 2/2; and, where in addition no direction, no face and no
    /// `straight` is written, a broken 2/2 twill for one seed in five.
    fn twill(&mut self, p: &mut Prompt) -> Weave {
        const FREE_RUNS: [[usize; 2]; 4] = [[2, 2], [2, 1], [3, 1], [3, 3]];
        let check = CHECK_WORDS.iter().any(|w| p.has(w));
        let straight = p.take(&["straight", "regular"]);
        let free_runs = self.nums.runs.is_none() && self.fabric_runs().is_none() && !check;
        let free = if check {
            [2, 2]
        } else {
            FREE_RUNS[variety::draw(self.seed, variety::key::RUNS, 4) as usize]
        };
        let free_dir = self.nums.dir.is_none()
            && !matches!(self.fabric_weave, Some(Weave::Twill { .. }))
            && self.nums.warp_faced.is_none();
        if free_runs
            && free_dir
            && !straight
            && self.seed != 0
            && variety::draw(self.seed, variety::key::BROKEN, 5) == 1
        {
            self.free.push(format!(
                "no twill runs, direction or `straight` written: broken twill 2/2, drawn from seed {}",
                self.seed
            ));
            return Weave::BrokenTwill { runs: vec![2, 2] };
        }
        if straight {
            self.free.push("`straight` twill: not broken".into());
        }
        if free_runs && self.seed != 0 {
            self.free.push(format!(
                "no twill runs written: {}, drawn from seed {}",
                runs_text(&free),
                self.seed
            ));
        }
        let mut runs = self.twill_runs(&free, 16, "twill");
        if let (Some(false), true) = (self.nums.warp_faced, runs[0] > runs[1]) {
            runs.reverse();
        }
        Weave::Twill {
            runs,
            dir: self.dir(),
        }
    }

    /// Runs summing to 4 (written, else the named fabric's, else 2/2).
    fn broken_twill(&mut self) -> Weave {
        let runs = match &self.nums.runs {
            Some(r)
                if r.len() == 2 && r.iter().sum::<usize>() == 4 && r.iter().all(|&x| x >= 1) =>
            {
                r.clone()
            }
            Some(r) => {
                self.repairs.push(format!(
                    "repaired: broken twill {} is not a 4-shaft twill (runs summing to 4): broken twill 2/2",
                    runs_text(r)
                ));
                vec![2, 2]
            }
            None => self
                .fabric_runs()
                .filter(|r| r.iter().sum::<usize>() == 4)
                .unwrap_or(vec![2, 2]),
        };
        Weave::BrokenTwill { runs }
    }

    /// The stripe is the harness number (default 8), at least the run sum,
    /// at most 8 (two stripes within 16 ends); the runs sum to at most 8.
    fn herringbone(&mut self) -> Weave {
        let runs = self.twill_runs(&[2, 2], 8, "herringbone");
        let n: usize = runs.iter().sum();
        let free = 4 + variety::draw(self.seed, variety::key::STRIPE, 5) as usize;
        if self.nums.harness.is_none() && self.seed != 0 {
            self.free.push(format!(
                "no herringbone stripe written: {} ends, drawn from seed {}",
                free.max(n),
                self.seed
            ));
        }
        let free = if self.seed == 0 { 8 } else { free };
        let mut period = self.nums.harness.unwrap_or(free).max(n);
        if 2 * period > 16 {
            self.repairs.push(format!(
                "repaired: a herringbone stripe of {period} ends would exceed 16 ends: stripes of 8"
            ));
            period = 8;
        }
        Weave::Herringbone { runs, period }
    }

    /// `n` ends (`N-end`, or `satin n/m` as the library writes it; else 8
    /// for satin, 5 for sateen) and move `m` (written when valid, else the
    /// smallest valid: [`satin::default_move`]).
    fn satin(&mut self, family: Family) -> Weave {
        let warp_faced = self.nums.warp_faced.unwrap_or(family == Family::Satin);
        let default_n = if family == Family::Satin { 8 } else { 5 };
        let pair = self.nums.runs.as_ref().filter(|r| r.len() == 2);
        let written_n = self.nums.harness.or(pair.map(|r| r[0]));
        let written_m = self.nums.moves.or(pair.map(|r| r[1]));
        let mut n = written_n.unwrap_or(default_n);
        if n > 16 {
            self.repairs.push(format!(
                "repaired: a {n}-end satin cannot be woven within the 16 x 16 target: 16-end"
            ));
            n = 16;
        } else if n < 5 || satin::default_move(n).is_none() {
            self.repairs.push(format!(
                "repaired: no regular {n}-end satin exists (n = 4 and 6 have none, fewer than 5 ends none): {default_n}-end"
            ));
            n = default_n;
        }
        let default_m = satin::default_move(n).unwrap_or(2);
        let m = match written_m {
            Some(m) if satin::invalid_move_reason(n, m).is_none() => m,
            Some(m) => {
                self.repairs.push(format!(
                    "repaired: move {m} is not valid for {n}-end satin (needs 1 < m < n-1, gcd(m, n) = 1): move {default_m}"
                ));
                default_m
            }
            None => default_m,
        };
        Weave::Satin { n, m, warp_faced }
    }

    /// The satin of a block damask: as [`Refine::satin`] (default 8/3), at
    /// most 8 ends so the two blocks fit 16.
    fn damask(&mut self) -> Weave {
        let Weave::Satin { mut n, mut m, .. } = self.satin(Family::Satin) else {
            unreachable!()
        };
        if n > 8 {
            let fit = [8, 7, 5].into_iter().find(|&k| k <= n).unwrap_or(8);
            self.repairs.push(format!(
                "repaired: a damask of {n}-end satin is {} ends, more than the 16 x 16 target: {fit}-end",
                2 * n
            ));
            n = fit;
            m = satin::default_move(n).unwrap_or(3);
        }
        Weave::Damask { n, m }
    }

    /// Overshot block lengths A..D: written (`4,4,4,4`, `4/2/4/2`, or one
    /// length for all four) and woven as written when they fit
    /// ([`fit_overshot`]), else fitted with the repair stated; default
    /// 4,2,4,2.
    fn overshot(&mut self) -> [usize; 4] {
        let n = self.nums;
        let written = n
            .list
            .clone()
            .or(n.runs.clone())
            .or(n.bare.map(|b| vec![b]));
        let Some(w) = written else {
            return [4, 2, 4, 2];
        };
        let fit = fit_overshot(&w);
        if fit[..] != w[..] && !(w.len() == 1 && fit == [w[0]; 4]) {
            self.repairs.push(format!(
                "repaired: overshot blocks {} cannot be woven within the 16 x 16 target (four blocks, each of even length, at most 16 ends, an even number of pattern picks): overshot {}",
                w.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(","),
                fit.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")
            ));
        }
        fit
    }

    /// 3..=9 shafts fit 16 x 16 ((2h - 2)^2); default 4.
    fn waffle(&mut self) -> Weave {
        let h = match self.nums.harness {
            Some(h) if (3..=9).contains(&h) => h,
            Some(h) => {
                self.repairs.push(format!(
                    "repaired: waffle on {h} shafts cannot be woven within 16 x 16 (3 to 9 shafts): 4 shafts"
                ));
                4
            }
            None => 4,
        };
        Weave::Waffle(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pick(s: &str) -> WeaveChoice {
        choose(&mut Prompt::new(s), 0)
    }

    fn library(s: &str) -> Weave {
        match pick(s).source {
            DraftSource::Library(w) => w,
            other => panic!("{s}: {other}"),
        }
    }

    #[test]
    fn numbers_refine_the_family() {
        assert_eq!(
            library("navy 3/1 twill, left-hand"),
            Weave::Twill {
                runs: vec![3, 1],
                dir: Direction::S
            }
        );
        assert_eq!(
            library("5-harness satin"),
            Weave::Satin {
                n: 5,
                m: 2,
                warp_faced: true
            }
        );
        assert_eq!(
            library("8 shaft satin move 5"),
            Weave::Satin {
                n: 8,
                m: 5,
                warp_faced: true
            }
        );
    }

    #[test]
    fn invalid_numbers_are_repaired_with_a_reason() {
        let c = pick("satin 8-harness move 4");
        assert_eq!(
            c.source,
            DraftSource::Library(Weave::Satin {
                n: 8,
                m: 3,
                warp_faced: true
            })
        );
        assert!(c.repairs.iter().any(|r| r.contains("move 4 is not valid")));
        let c = pick("6-harness satin");
        assert!(c.repairs.iter().any(|r| r.contains("n = 4 and 6")));
    }

    #[test]
    fn written_numbers_are_woven_or_repaired_aloud() {
        // within the limits: as written
        assert_eq!(
            library("twill 6/6"),
            Weave::Twill {
                runs: vec![6, 6],
                dir: Direction::Z
            }
        );
        assert_eq!(
            library("satin 13/5"),
            Weave::Satin {
                n: 13,
                m: 5,
                warp_faced: true
            }
        );
        // a float of 60 cannot be woven (at most 8): the nearest that can
        let c = pick("twill 60/3");
        assert_eq!(
            c.source,
            DraftSource::Library(Weave::Twill {
                runs: vec![8, 3],
                dir: Direction::Z
            })
        );
        assert!(c
            .repairs
            .iter()
            .any(|r| r.contains("60/3") && r.contains("8/3")));
        let c = pick("satin 24/5");
        assert_eq!(
            c.source,
            DraftSource::Library(Weave::Satin {
                n: 16,
                m: 5,
                warp_faced: true
            })
        );
        assert!(c.repairs.iter().any(|r| r.contains("24-end")));
        // nothing repaired, nothing said
        assert!(pick("twill 3/1").repairs.is_empty());
    }

    #[test]
    fn overshot_blocks_are_woven_as_written_or_repaired_aloud() {
        // four even blocks of 16 ends in all, 8 pattern picks: as written
        for (prompt, want) in [
            ("overshot 4,4,4,4", [4, 4, 4, 4]),
            ("overshot coverlet, blocks 2, 6, 6, 2", [2, 6, 6, 2]),
            ("overshot 4/2/4/2", [4, 2, 4, 2]),
            ("overshot 2", [2, 2, 2, 2]),
        ] {
            let c = pick(prompt);
            assert_eq!(
                c.source,
                DraftSource::Library(Weave::Overshot(want)),
                "{prompt}"
            );
            assert!(c.repairs.is_empty(), "{prompt}: {:?}", c.repairs);
            // one end per block thread: the repeat is the sum of the blocks
            assert_eq!(c.draft.width, want.iter().sum::<usize>(), "{prompt}");
        }
        // 24 ends do not fit 16, odd blocks cannot be threaded in pairs,
        // 2+2+2+4 gives 5 pattern picks: the nearest that can, stated
        for (prompt, want) in [
            ("overshot 6,6,6,6", [4, 4, 4, 4]),
            ("overshot 3,3,3,3", [2, 2, 2, 2]),
            ("overshot 2,2,2,4", [2, 2, 2, 2]),
            ("overshot 4,2", [4, 2, 4, 2]),
        ] {
            let c = pick(prompt);
            assert_eq!(
                c.source,
                DraftSource::Library(Weave::Overshot(want)),
                "{prompt}"
            );
            let written = prompt.trim_start_matches("overshot ");
            assert!(
                c.repairs.iter().any(|r| r.contains(written)),
                "{prompt}: {:?}",
                c.repairs
            );
        }
        for w in [[1, 1, 1, 1], [16, 16, 16, 16], [2, 2, 2, 4], [9, 2, 5, 2]] {
            let b = fit_overshot(&w);
            let sum: usize = b.iter().sum();
            assert!(
                b.iter().all(|&x| x >= 2 && x.is_multiple_of(2))
                    && sum <= 16
                    && sum.is_multiple_of(4)
            );
            assert!(fabric::weaves::overshot::overshot(&b).is_ok());
        }
    }

    #[test]
    fn fitting_runs_keeps_floats_and_repeat_within_bounds() {
        assert_eq!(fit_runs(&[3, 1], 8, 16), None);
        assert_eq!(fit_runs(&[9, 9], 8, 16), Some(vec![8, 8]));
        assert_eq!(fit_runs(&[8, 8, 8, 8], 8, 16), Some(vec![4, 4, 4, 4]));
        assert_eq!(fit_runs(&[5, 5], 8, 8), Some(vec![4, 4]));
        for r in [[1, 40], [40, 40], [2, 9]] {
            let f = fit_runs(&r, 8, 9).unwrap();
            assert!(f.iter().all(|&x| (1..=8).contains(&x)) && f.iter().sum::<usize>() <= 9);
        }
    }

    #[test]
    fn fabric_names_structure_words_and_the_default() {
        // the fabric's weave, then a structure word over it
        assert_eq!(
            library("denim"),
            Weave::Twill {
                runs: vec![3, 1],
                dir: Direction::Z
            }
        );
        assert_eq!(pick("denim").family, Family::Twill);
        assert_eq!(pick("herringbone denim").family, Family::Herringbone);
        assert_eq!(
            pick("goose eye linen").source,
            DraftSource::Library(Weave::GooseEye)
        );
        assert_eq!(pick("glen check wool").family, Family::Twill);
        assert_eq!(pick("silk crepe de chine").family, Family::Plain);
        // the crepe search, or plain weave with the reason where it finds none
        for seed in 0..8 {
            let c = choose(&mut Prompt::new("crepe"), seed);
            match fabric::weaves::crepe::crepe(seed) {
                Some(d) => {
                    assert_eq!(
                        (c.family, c.source),
                        (Family::Crepe, DraftSource::Crepe { seed })
                    );
                    assert_eq!(c.draft, d);
                }
                None => {
                    assert_eq!(
                        (c.family, c.source),
                        (Family::Plain, DraftSource::Library(Weave::Plain))
                    );
                    assert!(
                        c.reasons.iter().any(|r| r.contains("found no draft")),
                        "{:?}",
                        c.reasons
                    );
                }
            }
        }
        let c = pick("velvet");
        assert!(c.fabric.is_some_and(|f| f.stand_in));
        assert_eq!(pick("zxqv").source, DraftSource::Library(Weave::Plain));
    }

    #[test]
    fn seeds_vary_only_the_twill_the_prompt_leaves_free() {
        let weave = |s: &str, seed: u64| match choose(&mut Prompt::new(s), seed).source {
            DraftSource::Library(w) => w,
            other => panic!("{s}: {other}"),
        };
        let bare: Vec<Weave> = (0..40).map(|seed| weave("wool twill", seed)).collect();
        assert_eq!(
            bare[0],
            Weave::Twill {
                runs: vec![2, 2],
                dir: Direction::Z
            }
        );
        let broken = bare
            .iter()
            .filter(|w| matches!(w, Weave::BrokenTwill { .. }))
            .count();
        // one seed in five is broken (binomial, 40 draws: 8 expected, sd 2.5)
        assert!((2..=16).contains(&broken), "{broken} broken of 40");
        for runs in [[2, 2], [2, 1], [3, 1], [3, 3]] {
            assert!(
                bare.iter()
                    .any(|w| matches!(w, Weave::Twill { runs: r, .. } if r[..] == runs)),
                "{runs:?} never drawn"
            );
        }
        for seed in 0..40 {
            // written runs, direction, `straight`, a fabric or a check fix what they name
            assert!(
                matches!(weave("wool 3/1 twill", seed), Weave::Twill { runs, .. } if runs == [3, 1])
            );
            assert!(matches!(
                weave("wool twill, left-hand", seed),
                Weave::Twill {
                    dir: Direction::S,
                    ..
                }
            ));
            assert!(matches!(weave("straight twill", seed), Weave::Twill { .. }));
            assert!(matches!(
                weave("warp-faced twill", seed),
                Weave::Twill { .. }
            ));
            assert_eq!(
                weave("denim", seed),
                Weave::Twill {
                    runs: vec![3, 1],
                    dir: Direction::Z
                }
            );
            assert!(matches!(weave("tartan", seed), Weave::Twill { runs, .. } if runs == [2, 2]));
            // same seed, same draft
            assert_eq!(weave("wool twill", seed), bare[seed as usize]);
        }
        // `straight` is used, not listed as not understood
        let mut p = Prompt::new("straight twill");
        choose(&mut p, 3);
        assert!(p.unused().is_empty(), "{:?}", p.unused());
    }
}
