//! The drawdown of a WIF file (`docs/wif.md` section 4).
//!
//! 1. Lift source per pick: the LIFTPLAN when present and non-empty, else the
//!    union of the tie-up columns of the treadles pressed, else no drawdown.
//! 2. Rising shed: `up[p][e] = thr[e] ∩ lift[p] ≠ ∅`; sinking shed:
//!    `up[p][e] = thr[e] ∩ ({1..S} \ lift[p]) ≠ ∅` (for single-shaft threading
//!    the complement of the rising result).
//! 3. Unthreaded ends are always down, empty picks weft over all; both are
//!    kept so indices never shift (the rules report flags them).
//!
//! Shaft sets are bit masks (`u64` words), and each distinct lift is drawn
//! once and copied, so a 1200 x 1200 draft with a handful of distinct picks
//! costs little more than the copy.

use super::Wif;
use crate::error::WifError;
use crate::Draft;
use std::borrow::Cow;
use std::collections::HashMap;

fn masks(sets: &[Vec<u32>], words: usize) -> Vec<u64> {
    let mut m = vec![0u64; sets.len() * words];
    for (i, s) in sets.iter().enumerate() {
        for &x in s {
            if x >= 1 {
                let b = (x - 1) as usize;
                if b < words * 64 {
                    m[i * words + b / 64] |= 1 << (b % 64);
                }
            }
        }
    }
    m
}

impl Wif {
    /// The shafts lifted (rising shed) or listed (sinking shed) on each pick:
    /// the liftplan, or the treadling through the tie-up. Errors when the file
    /// has no weaving order, naming the section, key and line at fault.
    pub fn lifts(&self) -> Result<Cow<'_, [Vec<u32>]>, WifError> {
        if let Some(l) = &self.liftplan {
            return Ok(Cow::Borrowed(l));
        }
        match (&self.treadling, &self.tieup) {
            (Some(trd), Some(tie)) => Ok(Cow::Owned(Self::treadled(trd, tie))),
            (Some(_), None) => Err(WifError::MissingSection {
                section: "TREADLING".into(),
                missing: "TIEUP".into(),
                line: self.lines.treadling,
            }),
            (None, Some(_)) => Err(WifError::MissingSection {
                section: "TIEUP".into(),
                missing: "TREADLING".into(),
                line: self.lines.tieup,
            }),
            (None, None) if self.lines.contents_liftplan > 0 => Err(WifError::MissingSection {
                section: "CONTENTS".into(),
                missing: "LIFTPLAN".into(),
                line: self.lines.contents_liftplan,
            }),
            (None, None) => Err(WifError::NoWeavingOrder {
                line: self.lines.threading,
            }),
        }
    }

    fn treadled(trd: &[Vec<u32>], tie: &[Vec<u32>]) -> Vec<Vec<u32>> {
        trd.iter()
            .map(|ts| {
                let mut s: Vec<u32> = Vec::new();
                for &t in ts {
                    if let Some(col) = tie.get(t as usize - 1) {
                        s.extend(col.iter().filter(|x| !s.contains(x)).collect::<Vec<_>>());
                    }
                }
                s
            })
            .collect()
    }

    /// When the file has both a liftplan and a treadling with tie-up, the
    /// first pick (0-based) where they lift different shafts.
    pub fn lift_sources_disagree(&self) -> Option<usize> {
        let (lift, trd, tie) = (
            self.liftplan.as_ref()?,
            self.treadling.as_ref()?,
            self.tieup.as_ref()?,
        );
        let words = self.shafts.div_ceil(64).max(1);
        let a = masks(lift, words);
        let b = masks(&Self::treadled(trd, tie), words);
        (0..lift.len()).find(|&p| a[p * words..(p + 1) * words] != b[p * words..(p + 1) * words])
    }

    /// The drawdown: warp-up cells per the module rule, with the file's
    /// colours, thickness and spacing. The draft has no spec.
    pub fn drawdown(&self) -> Result<Draft, WifError> {
        let lifts = self.lifts()?;
        if self.ends == 0 {
            return Err(WifError::Empty {
                section: "WARP".into(),
                key: "threads".into(),
                line: self.lines.warp_threads,
            });
        }
        if self.picks == 0 {
            return Err(WifError::Empty {
                section: "WEFT".into(),
                key: "threads".into(),
                line: self.lines.weft_threads,
            });
        }
        let (w, h) = (self.ends, self.picks);
        if w.saturating_mul(h) > super::read::MAX_CELLS {
            return Err(WifError::BadValue {
                section: "WARP".into(),
                key: "threads".into(),
                line: self.lines.warp_threads,
                message: format!(
                    "{w} x {h} cells is more than the supported {}",
                    super::read::MAX_CELLS
                ),
            });
        }
        let words = self.shafts.div_ceil(64).max(1);
        let thr = masks(&self.threading, words);
        let mut lift = masks(&lifts, words);
        lift.resize(h * words, 0);
        if !self.rising_shed {
            let mut all = vec![0u64; words];
            for b in 0..self.shafts {
                all[b / 64] |= 1 << (b % 64);
            }
            for (i, m) in lift.iter_mut().enumerate() {
                *m = !*m & all[i % words];
            }
        }
        let mut cells = vec![false; w * h];
        let mut drawn: HashMap<&[u64], usize> = HashMap::new();
        for p in 0..h {
            let l = &lift[p * words..(p + 1) * words];
            if let Some(&q) = drawn.get(l) {
                cells.copy_within(q * w..(q + 1) * w, p * w);
                continue;
            }
            let row = &mut cells[p * w..(p + 1) * w];
            if words == 1 {
                let l0 = l[0];
                for (c, &t) in row.iter_mut().zip(&thr) {
                    *c = t & l0 != 0;
                }
            } else {
                for (e, c) in row.iter_mut().enumerate() {
                    *c = thr[e * words..(e + 1) * words]
                        .iter()
                        .zip(l)
                        .any(|(a, b)| a & b != 0);
                }
            }
            drawn.insert(l, p);
        }
        let mut d = Draft::from_cells(w, h, cells);
        d.warp = self.warp.clone().checked_len(w);
        d.weft = self.weft.clone().checked_len(h);
        Ok(d)
    }
}
