//! Weaving rules a valid draft obeys, checked on the repeat **cyclically**
//! (the tile wraps), after `docs/fabric-knowledge.md` section 4.
//!
//! | rule | check | default limit |
//! |---|---|---|
//! | [`Rule::EndInterlaces`] | every end has a warp-up and a warp-down cell | |
//! | [`Rule::PickInterlaces`] | every pick has both | |
//! | [`Rule::FloatLength`] | no warp or weft float, on face or back, longer than the limit | [`Limits::max_float`] = 9 |
//! | [`Rule::HangsTogether`] | the end/pick graph (edge e -> p where the warp is up, p -> e where it is down) is strongly connected: the cloth is one layer (Clapham, "When a fabric hangs together", Bull. London Math. Soc. 12, 1980) | |
//! | [`Rule::Shafts`] | distinct end columns (= shafts needed) at most the loom's shafts | 16 |
//! | [`Rule::Treadles`] | distinct pick rows (= treadles needed) at most the treadles, when given | none (a liftplan has no limit) |
//! | [`Rule::RepeatSize`] | width and height at most the target, when given | none |
//!
//! Floats are runs of equal cells: a **warp float** runs down a column (warp
//! up = on the face, warp down = on the back), a **weft float** along a row
//! (weft up, i.e. cell `false`, = face). Lengths count threads crossed; a
//! thread that never interlaces floats over the whole repeat (its length is
//! the repeat size, and it also breaks the interlacing rule).
//!
//! Balance (informational, section 4 rule 8): the fraction of warp-up cells;
//! within 0.05 of one half counts as [`Balance::EvenSided`].

use crate::Draft;
use std::collections::HashMap;
use std::fmt;

/// A weaving rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Rule {
    /// Every end interlaces at least once.
    EndInterlaces,
    /// Every pick interlaces at least once.
    PickInterlaces,
    /// No float longer than the limit.
    FloatLength,
    /// The cloth hangs together as one layer.
    HangsTogether,
    /// The loom has enough shafts.
    Shafts,
    /// The loom has enough treadles.
    Treadles,
    /// The repeat fits the target size.
    RepeatSize,
}

/// Limits the rules check against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Longest allowed float, in threads crossed.
    pub max_float: usize,
    /// Shafts on the loom.
    pub shafts: usize,
    /// Treadles on the loom, or `None` for a liftplan (dobby) loom.
    pub treadles: Option<usize>,
    /// Largest allowed repeat width and height, or `None`.
    pub max_repeat: Option<usize>,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_float: 9,
            shafts: 16,
            treadles: None,
            max_repeat: None,
        }
    }
}

impl Limits {
    /// The FabricGen target (paper, section "Weaving draft generation"):
    /// repeats of at most 16 x 16, woven on 16 shafts and 16 treadles.
    pub fn target_16() -> Self {
        Self {
            shafts: 16,
            treadles: Some(16),
            max_repeat: Some(16),
            ..Self::default()
        }
    }
}

/// A broken rule and where: the end and/or pick concerned (0-based), and a
/// sentence for people.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// The rule broken.
    pub rule: Rule,
    /// The end concerned, if any.
    pub end: Option<usize>,
    /// The pick concerned, if any.
    pub pick: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.rule)?;
        match (self.end, self.pick) {
            (Some(e), Some(p)) => write!(f, " at end {e}, pick {p}")?,
            (Some(e), None) => write!(f, " at end {e}")?,
            (None, Some(p)) => write!(f, " at pick {p}")?,
            (None, None) => {}
        }
        write!(f, ": {}", self.message)
    }
}

/// Longest floats of one thread, cyclic.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Floats {
    /// Longest float on the face (warp up for an end, weft up for a pick).
    pub face: usize,
    /// Longest float on the back.
    pub back: usize,
}

/// One float: its length, where it starts and which side it lies on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Float {
    /// Threads crossed.
    pub length: usize,
    /// End where it starts (the end itself for a warp float).
    pub end: usize,
    /// Pick where it starts (the pick itself for a weft float).
    pub pick: usize,
    /// On the face (else the back).
    pub face: bool,
}

/// Which yarn dominates the face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Balance {
    /// More warp than weft on the face.
    WarpFaced,
    /// About as much of each.
    EvenSided,
    /// More weft on the face.
    WeftFaced,
}

/// The result of [`check`]: violations plus the measured quantities.
#[derive(Clone, Debug, PartialEq)]
pub struct RulesReport {
    /// The limits checked against.
    pub limits: Limits,
    /// Every broken rule with its position, in rule order.
    pub violations: Vec<Violation>,
    /// Longest floats of each end (warp).
    pub end_floats: Vec<Floats>,
    /// Longest floats of each pick (weft).
    pub pick_floats: Vec<Floats>,
    /// Longest warp float, face or back.
    pub longest_warp_float: Float,
    /// Longest weft float, face or back.
    pub longest_weft_float: Float,
    /// Fraction of warp-up cells.
    pub warp_fraction: f64,
    /// Which yarn dominates the face.
    pub balance: Balance,
    /// Distinct end columns: the shafts needed.
    pub shafts_needed: usize,
    /// Distinct pick rows: the treadles needed with a treadled loom.
    pub treadles_needed: usize,
    /// Smallest `(ends, picks)` tile that repeats to the draft.
    pub minimal_repeat: (usize, usize),
}

impl RulesReport {
    /// Whether no rule is broken.
    pub fn is_ok(&self) -> bool {
        self.violations.is_empty()
    }

    /// The violations of one rule.
    pub fn of(&self, rule: Rule) -> impl Iterator<Item = &Violation> {
        self.violations.iter().filter(move |v| v.rule == rule)
    }
}

/// Checks `draft` against the default [`Limits`].
pub fn check(draft: &Draft) -> RulesReport {
    check_with(draft, &Limits::default())
}

/// The number of distinct end columns: the shafts a loom needs for `draft`.
pub fn shafts_needed(draft: &Draft) -> usize {
    let cols: std::collections::HashSet<Vec<bool>> =
        (0..draft.width).map(|e| draft.column(e)).collect();
    cols.len()
}

/// Whether a loom with `shafts` shafts (and a liftplan) can weave `draft`.
pub fn can_weave_on(draft: &Draft, shafts: usize) -> bool {
    shafts_needed(draft) <= shafts
}

/// Runs of a cyclic sequence of `n` values: `(start, length, value)`. A
/// constant sequence is one run of length `n` starting at 0.
fn cyclic_runs(n: usize, get: impl Fn(usize) -> bool) -> Vec<(usize, usize, bool)> {
    let Some(first) = (0..n).find(|&i| get(i) != get((i + n - 1) % n)) else {
        return if n == 0 { vec![] } else { vec![(0, n, get(0))] };
    };
    let mut runs = Vec::new();
    let (mut start, mut len) = (first, 0);
    for k in 0..n {
        let i = (first + k) % n;
        if k > 0 && get(i) != get(start) {
            runs.push((start, len, get(start)));
            start = i;
            len = 0;
        }
        len += 1;
    }
    runs.push((start, len, get(start)));
    runs
}

/// Checks `draft` against `limits`.
pub fn check_with(draft: &Draft, limits: &Limits) -> RulesReport {
    let (w, h) = (draft.width, draft.height);
    let mut v = Vec::new();
    if w == 0 || h == 0 || draft.cells.len() != w * h {
        // only reachable through the public fields; nothing else is defined
        v.push(Violation {
            rule: Rule::RepeatSize,
            end: None,
            pick: None,
            message: format!(
                "malformed draft: {w} x {h} with {} cells",
                draft.cells.len()
            ),
        });
        return RulesReport {
            limits: *limits,
            violations: v,
            end_floats: Vec::new(),
            pick_floats: Vec::new(),
            longest_warp_float: Float::default(),
            longest_weft_float: Float::default(),
            warp_fraction: 0.0,
            balance: Balance::EvenSided,
            shafts_needed: 0,
            treadles_needed: 0,
            minimal_repeat: (w, h),
        };
    }

    // interlacing
    for e in 0..w {
        let up = (0..h).filter(|&p| draft.cell(e, p)).count();
        if up == 0 || up == h {
            let side = if up == h { "over" } else { "under" };
            v.push(Violation {
                rule: Rule::EndInterlaces,
                end: Some(e),
                pick: None,
                message: format!("end {e} stays {side} every pick"),
            });
        }
    }
    for p in 0..h {
        let up = draft.row(p).iter().filter(|&&c| c).count();
        if up == 0 || up == w {
            let side = if up == 0 { "over" } else { "under" };
            v.push(Violation {
                rule: Rule::PickInterlaces,
                end: None,
                pick: Some(p),
                message: format!("pick {p} stays {side} every end"),
            });
        }
    }

    // floats
    let mut end_floats = vec![Floats::default(); w];
    let mut pick_floats = vec![Floats::default(); h];
    let mut longest_warp = Float::default();
    let mut longest_weft = Float::default();
    let mut float_violations = Vec::new();
    for (e, ef) in end_floats.iter_mut().enumerate() {
        for (start, len, up) in cyclic_runs(h, |p| draft.cell(e, p)) {
            let slot = if up { &mut ef.face } else { &mut ef.back };
            *slot = (*slot).max(len);
            if len > longest_warp.length {
                longest_warp = Float {
                    length: len,
                    end: e,
                    pick: start,
                    face: up,
                };
            }
            if len > limits.max_float {
                float_violations.push(Violation {
                    rule: Rule::FloatLength,
                    end: Some(e),
                    pick: Some(start),
                    message: format!(
                        "warp float of {len} on the {} (limit {})",
                        if up { "face" } else { "back" },
                        limits.max_float
                    ),
                });
            }
        }
    }
    for (p, pf) in pick_floats.iter_mut().enumerate() {
        for (start, len, up) in cyclic_runs(w, |e| draft.cell(e, p)) {
            let face = !up;
            let slot = if face { &mut pf.face } else { &mut pf.back };
            *slot = (*slot).max(len);
            if len > longest_weft.length {
                longest_weft = Float {
                    length: len,
                    end: start,
                    pick: p,
                    face,
                };
            }
            if len > limits.max_float {
                float_violations.push(Violation {
                    rule: Rule::FloatLength,
                    end: Some(start),
                    pick: Some(p),
                    message: format!(
                        "weft float of {len} on the {} (limit {})",
                        if face { "face" } else { "back" },
                        limits.max_float
                    ),
                });
            }
        }
    }
    v.extend(float_violations);

    // hangs together: strongly connected end/pick graph
    if let Some((node, forward)) = first_unreachable(draft) {
        let (end, pick, what) = if node < w {
            (Some(node), None, format!("end {node}"))
        } else {
            (None, Some(node - w), format!("pick {}", node - w))
        };
        let how = if forward {
            "cannot be reached from"
        } else {
            "cannot reach"
        };
        v.push(Violation {
            rule: Rule::HangsTogether,
            end,
            pick,
            message: format!(
                "{what} {how} end 0: the cloth falls apart into layers or loose threads"
            ),
        });
    }

    // loomability
    let mut cols: HashMap<Vec<bool>, usize> = HashMap::new();
    for e in 0..w {
        let n = cols.len();
        cols.entry(draft.column(e)).or_insert(n);
        if cols.len() == limits.shafts + 1 && n == limits.shafts {
            v.push(Violation {
                rule: Rule::Shafts,
                end: Some(e),
                pick: None,
                message: format!(
                    "end {e} needs shaft {} but the loom has {}",
                    limits.shafts + 1,
                    limits.shafts
                ),
            });
        }
    }
    let shafts_needed = cols.len();
    let mut rows: HashMap<&[bool], usize> = HashMap::new();
    for p in 0..h {
        let n = rows.len();
        rows.entry(draft.row(p)).or_insert(n);
        if let Some(t) = limits.treadles {
            if rows.len() == t + 1 && n == t {
                v.push(Violation {
                    rule: Rule::Treadles,
                    end: None,
                    pick: Some(p),
                    message: format!("pick {p} needs treadle {} but the loom has {t}", t + 1),
                });
            }
        }
    }
    let treadles_needed = rows.len();
    if let Some(m) = limits.max_repeat {
        if w > m || h > m {
            v.push(Violation {
                rule: Rule::RepeatSize,
                end: (w > m).then_some(m),
                pick: (h > m).then_some(m),
                message: format!("the repeat is {w} x {h}, larger than {m} x {m}"),
            });
        }
    }

    let warp_fraction = draft.warp_fraction();
    let balance = if (warp_fraction - 0.5).abs() <= 0.05 {
        Balance::EvenSided
    } else if warp_fraction > 0.5 {
        Balance::WarpFaced
    } else {
        Balance::WeftFaced
    };
    RulesReport {
        limits: *limits,
        violations: v,
        end_floats,
        pick_floats,
        longest_warp_float: longest_warp,
        longest_weft_float: longest_weft,
        warp_fraction,
        balance,
        shafts_needed,
        treadles_needed,
        minimal_repeat: minimal_repeat(draft),
    }
}

/// The first node (ends `0..w`, then picks) not reachable from end 0 in the
/// interlacing graph (`true`) or in its reverse (`false`); `None` if the graph
/// is strongly connected.
fn first_unreachable(d: &Draft) -> Option<(usize, bool)> {
    let (w, h) = (d.width, d.height);
    for forward in [true, false] {
        let mut seen = vec![false; w + h];
        let mut stack = vec![0usize];
        seen[0] = true;
        while let Some(n) = stack.pop() {
            if n < w {
                // end -> pick where the warp is up (forward) / down (reverse)
                for p in 0..h {
                    if d.cell(n, p) == forward && !seen[w + p] {
                        seen[w + p] = true;
                        stack.push(w + p);
                    }
                }
            } else {
                let row = d.row(n - w);
                for (e, s) in seen[..w].iter_mut().enumerate() {
                    if row[e] != forward && !*s {
                        *s = true;
                        stack.push(e);
                    }
                }
            }
        }
        if let Some(n) = seen.iter().position(|s| !s) {
            return Some((n, forward));
        }
    }
    None
}

/// The smallest `(px, py)` dividing the size such that the draft is made of
/// copies of its `px x py` corner.
pub fn minimal_repeat(d: &Draft) -> (usize, usize) {
    let px = (1..=d.width)
        .filter(|&px| d.width.is_multiple_of(px))
        .find(|&px| (0..d.height).all(|p| (px..d.width).all(|e| d.cell(e, p) == d.cell(e - px, p))))
        .unwrap_or(d.width);
    let py = (1..=d.height)
        .filter(|&py| d.height.is_multiple_of(py))
        .find(|&py| (py..d.height).all(|p| d.row(p) == d.row(p - py)))
        .unwrap_or(d.height);
    (px, py)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(s: &str) -> Draft {
        Draft::parse_spec(s).unwrap()
    }

    #[test]
    fn library_weaves_pass() {
        for s in [
            "plain",
            "basket 2",
            "twill 2/2 Z",
            "twill 3/1 S",
            "satin 8/3",
            "sateen 5/2",
            "herringbone 2/2 period 8",
            "birdseye",
            "goose-eye",
            "waffle 4",
            "waffle 5",
            "huck",
            "houndstooth 4",
            "monks belt 3",
            "overshot 4,4,4,4",
            "point twill 2/2",
            "diamond 2/2",
            "broken twill 3/1",
            "warp rib 3",
            "oxford",
        ] {
            let r = check(&spec(s));
            assert!(r.is_ok(), "{s}: {:?}", r.violations);
            let t = check_with(&spec(s), &Limits::target_16());
            assert!(t.is_ok(), "{s}: {:?}", t.violations);
        }
    }

    #[test]
    fn floats_and_balance_by_hand() {
        let r = check(&spec("twill 3/1 Z"));
        assert_eq!(r.longest_warp_float.length, 3);
        assert!(r.longest_warp_float.face);
        assert!(r
            .end_floats
            .iter()
            .all(|f| *f == Floats { face: 3, back: 1 }));
        assert!(r
            .pick_floats
            .iter()
            .all(|f| *f == Floats { face: 1, back: 3 }));
        assert_eq!(r.balance, Balance::WarpFaced);
        assert_eq!(r.shafts_needed, 4);
        assert!(can_weave_on(&spec("twill 3/1 Z"), 4));
        assert!(!can_weave_on(&spec("goose-eye"), 3));
        assert_eq!(shafts_needed(&spec("goose-eye")), 4);
        assert_eq!(shafts_needed(&spec("satin 8/3")), 8);
        assert_eq!(check(&spec("twill 2/2 Z")).balance, Balance::EvenSided);
        assert_eq!(check(&spec("sateen 5/2")).balance, Balance::WeftFaced);
        assert_eq!(check(&spec("waffle 4")).longest_weft_float.length, 5);
        assert_eq!(check(&spec("satin 8/3")).longest_warp_float.length, 7);
        // a float wrapping across the repeat edge: column 1,0,0,1 -> warp float 2
        let d = Draft::from_text("#\n.\n.\n#").unwrap();
        let runs = cyclic_runs(4, |p| d.cell(0, p));
        assert_eq!(runs, vec![(1, 2, false), (3, 2, true)]);
    }

    #[test]
    fn minimal_repeat_of_a_tiled_draft() {
        let t = spec("twill 2/2 Z");
        let big = Draft::from_fn(8, 12, |e, p| t.warp_up(e as i64, p as i64)).unwrap();
        assert_eq!(minimal_repeat(&big), (4, 4));
        assert_eq!(check(&big).shafts_needed, 4);
    }

    /// A crafted bad draft breaking every rule; each violation is found with
    /// its position.
    #[test]
    fn every_violation_is_detected() {
        // pick 0 (bottom line) stays under every end; end 5 stays over every
        // pick; pick 2 has a weft float of 5 starting at end 0
        let bad = Draft::from_text(
            ".#.#.#
             #.#.##
             .....#
             #.#.##
             ######",
        )
        .unwrap();
        let limits = Limits {
            max_float: 3,
            shafts: 2,
            treadles: Some(2),
            max_repeat: Some(4),
        };
        let r = check_with(&bad, &limits);
        let ends: Vec<_> = r.of(Rule::EndInterlaces).map(|v| v.end).collect();
        assert_eq!(ends, vec![Some(5)]);
        let picks: Vec<_> = r.of(Rule::PickInterlaces).map(|v| v.pick).collect();
        assert_eq!(picks, vec![Some(0)]);
        let f: Vec<_> = r.of(Rule::FloatLength).map(|v| (v.end, v.pick)).collect();
        // end 5 floats over all 5 picks; pick 0 under all 6 ends (back);
        // pick 2 over ends 0..=4 (face)
        assert_eq!(
            f,
            vec![(Some(5), Some(0)), (Some(0), Some(0)), (Some(0), Some(2))]
        );
        let hang: Vec<_> = r.of(Rule::HangsTogether).map(|v| v.end).collect();
        assert_eq!(hang, vec![Some(5)]);
        let s: Vec<_> = r.of(Rule::Shafts).map(|v| v.end).collect();
        assert_eq!(s, vec![Some(5)]); // columns A B A B A C: end 5 needs a third shaft
        let t: Vec<_> = r.of(Rule::Treadles).map(|v| v.pick).collect();
        assert_eq!(t, vec![Some(2)]);
        assert_eq!(r.of(Rule::RepeatSize).count(), 1);
        assert_eq!(r.shafts_needed, 3);
        assert_eq!(r.treadles_needed, 4);
        // with default limits only the structural rules remain
        let r = check(&bad);
        let rules: Vec<Rule> = r.violations.iter().map(|v| v.rule).collect();
        assert_eq!(
            rules,
            vec![
                Rule::EndInterlaces,
                Rule::PickInterlaces,
                Rule::HangsTogether
            ]
        );
    }

    #[test]
    fn malformed_draft_is_reported_not_a_panic() {
        let d = Draft {
            width: 0,
            ..Draft::from_text("#.").unwrap()
        };
        let r = check(&d);
        assert_eq!(r.violations.len(), 1);
        assert_eq!(r.violations[0].rule, Rule::RepeatSize);
    }

    #[test]
    fn double_weave_does_not_hang_together() {
        // two separate plain layers: face = ends 0,2 and picks 0,2; back =
        // ends 1,3 and picks 1,3 (face ends lifted on back picks)
        let d = Draft::from_text(
            "#.##
             ..#.
             ###.
             #...",
        )
        .unwrap();
        let r = check(&d);
        assert_eq!(r.violations.len(), 1, "{:?}", r.violations);
        assert_eq!(r.of(Rule::HangsTogether).count(), 1);
        // plain weave does
        assert_eq!(check(&spec("plain")).of(Rule::HangsTogether).count(), 0);
    }
}
