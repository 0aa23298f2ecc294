//! The weave library: named weaves with parameters, each building a [`Draft`].
//!
//! A [`Weave`] is the structured form of the compact text spec
//! (`crate::spec`): `Weave::draft` builds the repeat, `Display` prints the
//! canonical text, which parses back to the same weave. Constructors follow
//! `docs/fabric-knowledge.md` section 2; one file per family:
//!
//! | file | weaves |
//! |---|---|
//! | [`basic`] | plain, basket, hopsack, oxford, warp rib, weft rib |
//! | [`twill`] | twill, broken twill, herringbone, point twill, diamond, birdseye, goose-eye |
//! | [`satin`] | satin, sateen |
//! | [`damask`] | block damask: satin figure on sateen ground |
//! | [`texture`] | waffle, huck |
//! | [`houndstooth`] | houndstooth (weave plus colour order) |
//! | [`overshot`] | overshot, monk's belt |
//! | [`crepe`] | crepe: a seeded search for an irregular interlacing (no text form: a seed, not a name, picks it) |
//! | [`loom`] | threading/tie-up/treadling drawdown and shared sequences |

pub mod basic;
pub mod crepe;
pub mod damask;
pub mod houndstooth;
pub mod loom;
pub mod overshot;
pub mod satin;
pub mod texture;
pub mod twill;

use crate::Draft;
use std::fmt;

/// Twill direction with pick 0 at the bottom: Z rises to the right ("/"),
/// S to the left ("\").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Right-hand twill, `/`.
    Z,
    /// Left-hand twill, `\`.
    S,
}

/// A named weave with its parameters. Twill runs are warp first: `[3, 1]` is
/// the warp-faced 3/1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Weave {
    /// `plain`: tabby, 2 x 2.
    Plain,
    /// `basket a`: a/a basket, 2a x 2a.
    Basket(usize),
    /// `hopsack a`: the same as basket a (2/2 by default), named as worsted
    /// suiting calls it.
    Hopsack(usize),
    /// `oxford`: 2 x 1 basket.
    Oxford,
    /// `warp rib k`: ends float over k picks.
    WarpRib(usize),
    /// `weft rib k`: picks float over k ends.
    WeftRib(usize),
    /// `twill a/b[/c/d..] Z|S`.
    Twill {
        /// Up/down runs, warp first.
        runs: Vec<usize>,
        /// Direction.
        dir: Direction,
    },
    /// `broken twill a/b`, 4 shafts (a + b = 4), threading 1,2,4,3.
    BrokenTwill {
        /// Up/down runs, summing to 4.
        runs: Vec<usize>,
    },
    /// `herringbone a/b period k`: reversal with a cut every k ends.
    Herringbone {
        /// Up/down runs.
        runs: Vec<usize>,
        /// Ends per stripe before the reversal.
        period: usize,
    },
    /// `point twill a/b`: chevron, point threading, straight treadling.
    PointTwill {
        /// Up/down runs.
        runs: Vec<usize>,
    },
    /// `diamond a/b`: point threading and point treadling.
    Diamond {
        /// Up/down runs.
        runs: Vec<usize>,
    },
    /// `birdseye`: 4-shaft 6 x 6 diamond.
    Birdseye,
    /// `goose-eye`: 4-shaft 14 x 14 concentric diamonds.
    GooseEye,
    /// `satin n/m` (warp-faced) or `sateen n/m` (weft-faced).
    Satin {
        /// Ends per repeat (harness).
        n: usize,
        /// Move number.
        m: usize,
        /// Warp-faced (satin) rather than weft-faced (sateen).
        warp_faced: bool,
    },
    /// `damask n/m`: block damask, warp-faced satin figure on the weft-faced
    /// sateen ground, 2n x 2n.
    Damask {
        /// Ends per satin repeat (harness).
        n: usize,
        /// Move number.
        m: usize,
    },
    /// `waffle h`: honeycomb on h shafts.
    Waffle(usize),
    /// `huck`: 4-shaft huckaback, 10 x 10.
    Huck,
    /// `houndstooth k`: 2/2 twill with a k + k colour order.
    Houndstooth(usize),
    /// `monks belt k`: two blocks of k shaft pairs.
    MonksBelt(usize),
    /// `overshot a,b,c,d`: four blocks of the given even lengths.
    Overshot([usize; 4]),
}

/// Largest repeat (ends or picks) a constructor may produce; keeps a typo
/// such as `basket 100000` from allocating gigabytes.
pub const MAX_REPEAT: usize = 1024;

impl Weave {
    /// Builds the repeat, or explains why the parameters are invalid.
    /// The draft's `spec` is the canonical text of `self`.
    pub fn draft(&self) -> Result<Draft, String> {
        self.check_size()?;
        let built = match self {
            Weave::Plain => basic::plain(),
            Weave::Basket(a) | Weave::Hopsack(a) => basic::basket(*a),
            Weave::Oxford => basic::oxford(),
            Weave::WarpRib(k) => basic::warp_rib(*k),
            Weave::WeftRib(k) => basic::weft_rib(*k),
            Weave::Twill { runs, dir } => twill::twill(runs, *dir),
            Weave::BrokenTwill { runs } => {
                if sum(runs) != 4 {
                    return Err("broken twill is defined on 4 shafts: the runs must sum to 4 (2/2, 3/1 or 1/3)".into());
                }
                twill::broken_twill(runs)
            }
            Weave::Herringbone { runs, period } => twill::herringbone(runs, *period),
            Weave::PointTwill { runs } => twill::point_twill(runs),
            Weave::Diamond { runs } => twill::diamond(runs),
            Weave::Birdseye => twill::birdseye(),
            Weave::GooseEye => twill::goose_eye(),
            Weave::Satin { n, m, warp_faced } => Some(satin::satin(*n, *m, *warp_faced)?),
            Weave::Damask { n, m } => Some(damask::damask(*n, *m)?),
            Weave::Waffle(h) => {
                if *h < 3 {
                    return Err(format!("waffle needs at least 3 shafts, got {h}"));
                }
                texture::waffle(*h)
            }
            Weave::Huck => texture::huck(),
            Weave::Houndstooth(k) => houndstooth::houndstooth(*k),
            Weave::MonksBelt(k) => overshot::monks_belt(*k),
            Weave::Overshot(l) => Some(overshot::overshot(l)?),
        };
        let mut d = built.ok_or_else(|| format!("`{self}` gives an empty draft"))?;
        d.spec = Some(self.to_string());
        Ok(d)
    }

    fn check_size(&self) -> Result<(), String> {
        let runs_ok = |runs: &[usize]| -> Result<(), String> {
            if runs.len() < 2 || runs.len() % 2 == 1 {
                return Err("twill runs come in up/down pairs: a/b or a/b/c/d".into());
            }
            if runs.contains(&0) {
                return Err("twill runs must be at least 1".into());
            }
            Ok(())
        };
        let (size, what) = match self {
            Weave::Basket(a) | Weave::Hopsack(a) => (a.saturating_mul(2), "block"),
            Weave::WarpRib(k) | Weave::WeftRib(k) => (k.saturating_mul(2), "rib"),
            Weave::Twill { runs, .. }
            | Weave::BrokenTwill { runs }
            | Weave::PointTwill { runs }
            | Weave::Diamond { runs } => {
                runs_ok(runs)?;
                (sum(runs).saturating_mul(2), "twill")
            }
            Weave::Herringbone { runs, period } => {
                runs_ok(runs)?;
                ((*period).max(sum(runs)).saturating_mul(2), "herringbone")
            }
            Weave::Satin { n, .. } => (*n, "satin"),
            Weave::Damask { n, .. } => (n.saturating_mul(2), "damask"),
            Weave::Waffle(h) => (h.saturating_mul(2), "waffle"),
            Weave::Houndstooth(k) | Weave::MonksBelt(k) => (k.saturating_mul(4), "block"),
            Weave::Overshot(l) => (sum(l), "overshot"),
            _ => (0, ""),
        };
        let zero = matches!(
            self,
            Weave::Basket(0)
                | Weave::Hopsack(0)
                | Weave::WarpRib(0)
                | Weave::WeftRib(0)
                | Weave::Houndstooth(0)
                | Weave::MonksBelt(0)
                | Weave::Herringbone { period: 0, .. }
        );
        if zero {
            return Err("the size parameter must be at least 1".into());
        }
        if size > MAX_REPEAT {
            return Err(format!(
                "the {what} repeat would be about {size} threads, more than {MAX_REPEAT}"
            ));
        }
        Ok(())
    }
}

/// Sum that saturates instead of overflowing on absurd user numbers.
fn sum(v: &[usize]) -> usize {
    v.iter().fold(0, |a, &b| a.saturating_add(b))
}

fn runs_text(runs: &[usize]) -> String {
    runs.iter()
        .map(|r| r.to_string())
        .collect::<Vec<_>>()
        .join("/")
}

impl fmt::Display for Weave {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Weave::Plain => write!(f, "plain"),
            Weave::Basket(a) => write!(f, "basket {a}"),
            Weave::Hopsack(a) => write!(f, "hopsack {a}"),
            Weave::Oxford => write!(f, "oxford"),
            Weave::WarpRib(k) => write!(f, "warp rib {k}"),
            Weave::WeftRib(k) => write!(f, "weft rib {k}"),
            Weave::Twill { runs, dir } => write!(f, "twill {} {dir:?}", runs_text(runs)),
            Weave::BrokenTwill { runs } => write!(f, "broken twill {}", runs_text(runs)),
            Weave::Herringbone { runs, period } => {
                write!(f, "herringbone {} period {period}", runs_text(runs))
            }
            Weave::PointTwill { runs } => write!(f, "point twill {}", runs_text(runs)),
            Weave::Diamond { runs } => write!(f, "diamond {}", runs_text(runs)),
            Weave::Birdseye => write!(f, "birdseye"),
            Weave::GooseEye => write!(f, "goose-eye"),
            Weave::Satin {
                n,
                m,
                warp_faced: true,
            } => write!(f, "satin {n}/{m}"),
            Weave::Satin {
                n,
                m,
                warp_faced: false,
            } => write!(f, "sateen {n}/{m}"),
            Weave::Damask { n, m } => write!(f, "damask {n}/{m}"),
            Weave::Waffle(h) => write!(f, "waffle {h}"),
            Weave::Huck => write!(f, "huck"),
            Weave::Houndstooth(k) => write!(f, "houndstooth {k}"),
            Weave::MonksBelt(k) => write!(f, "monks belt {k}"),
            Weave::Overshot([a, b, c, d]) => write!(f, "overshot {a},{b},{c},{d}"),
        }
    }
}
