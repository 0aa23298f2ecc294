//! Crepe weave: an irregular interlacing found by a seeded search, so the
//! cloth shows no twill line, no rib and no repeat smaller than its tile
//! (`docs/fabric-knowledge.md` section 2, crepe row: "irregular
//! interlacing, floats at most 3").
//!
//! | weave | construction | repeat | floats |
//! |---|---|---|---|
//! | [`crepe`]`(seed)` | depth-first search over 8-bit rows, candidate order shuffled by the seed | 8 x 8 | at most 3 |
//!
//! Constraints of the search: every row and every column has 3..=5 warp-up
//! cells and cyclic floats of at most 3; no diagonal or anti-diagonal run of
//! 3 equal cells; every weaving rule of [`crate::rules`] with floats at most
//! 3 ([`limits`]); the minimal repeat is the whole 8 x 8. The result is
//! deterministic for a seed; a seed whose search exhausts its budget gives
//! none (the caller chooses another weave and says so).

use crate::rules::{check_with, minimal_repeat, Limits};
use crate::woven::noise::{hash3, pcg};
use crate::Draft;

/// Nodes the depth-first search may visit before it gives up (about half a
/// second); about 5 % of seeds exhaust it without a draft.
pub const BUDGET: u64 = 5_000_000;

/// Salt of the shuffle's hash.
const SHUFFLE_SALT: u32 = 0x0c2e_9e00;

/// The weaving-rule limits a crepe obeys: the 16 x 16 target with floats of
/// at most 3.
pub fn limits() -> Limits {
    Limits {
        max_float: 3,
        ..Limits::target_16()
    }
}

/// A crepe weave: seeded depth-first search on 8 x 8 for an irregular
/// interlacing (`docs/fabric-knowledge.md` section 2, crepe row): rows with
/// 3..=5 warp-up cells and cyclic floats of at most 3, columns the same, no
/// diagonal or anti-diagonal run of 3 equal cells (no twill line), every
/// weaving rule, minimal repeat 8 x 8. Candidate rows are tried in an order
/// shuffled by `seed` (the PCG hash of [`crate::woven::noise`]), so the
/// result is deterministic for a seed; `None` when the search visits
/// [`BUDGET`] nodes without finding one.
pub fn crepe(seed: u64) -> Option<Draft> {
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
    // Fisher-Yates with the crate's one hash: swap i with pcg(h ^ i) mod (i + 1)
    let h = hash3(seed as u32, (seed >> 32) as u32, SHUFFLE_SALT);
    for i in (1..cands.len()).rev() {
        cands.swap(i, pcg(h ^ i as u32) as usize % (i + 1));
    }
    let limits = limits();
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
        if nodes > BUDGET {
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
            if let Some(d) = d
                .filter(|d| closed && check_with(d, &limits).is_ok() && minimal_repeat(d) == (8, 8))
            {
                let balanced =
                    (0..8).all(|e| (3..=5).contains(&d.column(e).iter().filter(|&&b| b).count()));
                if balanced {
                    return Some(d);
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
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seeds 0..40 and the drafts their searches find (searched once).
    fn found() -> &'static [(u64, Draft)] {
        static FOUND: std::sync::OnceLock<Vec<(u64, Draft)>> = std::sync::OnceLock::new();
        FOUND.get_or_init(|| (0..40).filter_map(|s| crepe(s).map(|d| (s, d))).collect())
    }

    #[test]
    fn crepe_search_is_deterministic_and_valid() {
        let found = found();
        // the budget is what keeps the search bounded; most seeds succeed
        assert!(
            found.len() >= 36,
            "{} of 40 seeds found a crepe",
            found.len()
        );
        for (seed, d) in found.iter().take(4) {
            assert_eq!(Some(d), crepe(*seed).as_ref());
        }
        for (seed, d) in found {
            assert!(check_with(d, &limits()).is_ok(), "seed {seed}");
            assert_eq!((d.width, d.height), (8, 8), "seed {seed}");
            assert_eq!(minimal_repeat(d), (8, 8), "seed {seed}");
        }
        assert_ne!(found[0].1, found[1].1, "the seed changes the search order");
    }

    #[test]
    fn no_twill_line_and_balanced_threads() {
        // an independent check of the constraints on the finished draft,
        // cyclic in both directions
        for (seed, d) in found() {
            let at = |e: usize, p: usize| d.cell(e % 8, p % 8);
            for i in 0..8 {
                let row = (0..8).filter(|&e| at(e, i)).count();
                let col = (0..8).filter(|&p| at(i, p)).count();
                assert!(
                    (3..=5).contains(&row) && (3..=5).contains(&col),
                    "seed {seed}"
                );
            }
            for p in 0..8 {
                for e in 0..8 {
                    let v = at(e, p);
                    let diag = at(e + 1, p + 1) == v && at(e + 2, p + 2) == v;
                    let anti = at(e + 7, p + 1) == v && at(e + 6, p + 2) == v;
                    assert!(!diag && !anti, "seed {seed}: a twill line at ({e}, {p})");
                }
            }
        }
    }
}
