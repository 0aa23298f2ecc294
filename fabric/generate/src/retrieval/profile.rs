//! Overshot from a real profile draft: a window of its profile threading,
//! expanded into overshot blocks and woven as drawn in, within 16 x 16.
//!
//! Historical overshot coverlet drafts are profile (block) drafts: each end
//! of the profile stands for one unit of a block, its shaft for the block.
//! Their repeats run from 18 to several hundred units, far beyond the
//! generator's 16 x 16 (paper, section 3.2), so a real overshot cannot be
//! taken whole. This module reduces one to the generator's size by the
//! weaver's own profile-to-draft substitution, applied to a window:
//!
//! 1. the window is [`UNITS`] = 4 consecutive profile ends, in the order
//!    of [`Wif::threading`] (the drawdown's order), each on one profile
//!    shaft `s` of 1..=4 (block A..D): of all such windows, the first with
//!    the most different blocks and, among those, the most block changes
//!    (the busiest part of the pattern, since a window inside one long
//!    block would hold only one or two of the draft's blocks);
//! 2. each unit becomes 4 ends, its block's shaft pair twice, the pairs of
//!    [`fabric::weaves::overshot`]: A = 1,2; B = 3,2; C = 3,4; D = 1,4, so
//!    the ends alternate odd and even shafts and the tabby is a true plain
//!    weave, and a unit's pattern float spans at least its 4 ends (a unit
//!    of 2 ends between two blocks of the opposite pair would float over 2,
//!    fewer than an overshot's 3);
//! 3. it is woven as drawn in ("tromp as writ", the usual treadling of an
//!    overshot coverlet): each unit gets 2 pattern picks, each lifting the
//!    two shafts *not* in the unit's block so the pattern weft floats over
//!    it, and each followed by a tabby pick, 1+3 and 2+4 alternately.
//!
//! The result is 16 ends by 16 picks: the generator's `overshot 4,4,4,4`
//! is the window `ABCD`. What it keeps of the real draft is the
//! order and the lengths of its first blocks; what it drops is the rest of
//! the repeat and the profile's own treadling. The profile's shaft numbers
//! are those of the WIF file, which may differ from the source book's
//! (Loomination re-derived its drafts from drawdown images), so which blocks
//! are neighbours (and so share half-tones) follows the file. A file is a
//! profile draft when its `[TEXT] Title` says so (`Profile`), as the
//! Handweaving.net transcriptions of the coverlet books do.
//!
//! ```text
//! profile window 1 1 2 3  ->  ends 1212 1212 3232 3434
//! picks: pattern A, tabby 1+3, pattern A, tabby 2+4, pattern A, ...
//! ```

use fabric::weaves::loom::drawdown;
use fabric::wif::Wif;
use fabric::Draft;

/// Profile units in the window; 4 ends and 4 picks (2 pattern, 2 tabby)
/// each.
pub const UNITS: usize = 4;

/// The shaft pair (0-based) of each block A..D.
const PAIRS: [[usize; 2]; 4] = [[0, 1], [2, 1], [2, 3], [0, 3]];

/// Whether the file calls itself a profile draft (its title contains
/// `profile`, any case).
pub fn is_profile(w: &Wif) -> bool {
    w.title
        .as_deref()
        .is_some_and(|t| t.to_lowercase().contains("profile"))
}

/// The window of the module docs: its first end (0-based) and its blocks
/// (0-based, A = 0); `Err` with the reason when the profile has fewer than
/// [`UNITS`] ends, an end on no shaft or on several, or a shaft above 4.
pub fn window_blocks(w: &Wif) -> Result<(usize, Vec<usize>), String> {
    if w.threading.len() < UNITS {
        return Err(format!(
            "a profile of {} ends is shorter than the {UNITS}-unit window",
            w.threading.len()
        ));
    }
    let blocks = profile_blocks(w)?;
    let score = |o: usize| {
        let win = &blocks[o..o + UNITS];
        let distinct = (0..4).filter(|b| win.contains(b)).count();
        let changes = win.windows(2).filter(|p| p[0] != p[1]).count();
        (distinct, changes)
    };
    let mut best = 0;
    for o in 1..=blocks.len() - UNITS {
        if score(o) > score(best) {
            best = o;
        }
    }
    Ok((best, blocks[best..best + UNITS].to_vec()))
}

/// The block (0-based) of every profile end.
fn profile_blocks(w: &Wif) -> Result<Vec<usize>, String> {
    w.threading
        .iter()
        .enumerate()
        .map(|(e, shafts)| match *shafts.as_slice() {
            [s] if (1..=4).contains(&s) => Ok(s as usize - 1),
            [s] => Err(format!(
                "profile end {} is on shaft {s}; an overshot profile has at most 4 blocks",
                e + 1
            )),
            _ => Err(format!(
                "profile end {} is on {} shafts; a profile end is on one",
                e + 1,
                shafts.len()
            )),
        })
        .collect()
}

/// The overshot of the module docs for a window of profile blocks
/// (0-based, each below 4); `None` for an empty window.
pub fn overshot_as_drawn_in(blocks: &[usize]) -> Option<Draft> {
    let threading: Vec<usize> = blocks
        .iter()
        .flat_map(|&b| [PAIRS[b % 4], PAIRS[b % 4]].concat())
        .collect();
    // treadles 0, 1: tabby 1+3, 2+4; 2 + b: the pattern of block b
    let mut tieup = vec![vec![0, 2], vec![1, 3]];
    for pair in PAIRS {
        tieup.push((0..4).filter(|s| !pair.contains(s)).collect());
    }
    let treadling: Vec<usize> = blocks
        .iter()
        .flat_map(|&b| [2 + b % 4, 0, 2 + b % 4, 1])
        .collect();
    drawdown(&threading, &tieup, &treadling)
}

/// The reduction of a profile draft: `(draft, description)`, or `Err` with
/// the reason it does not apply.
pub fn reduce(w: &Wif) -> Result<(Draft, String), String> {
    if !is_profile(w) {
        return Err("not a profile draft by its title".into());
    }
    let (first, blocks) = window_blocks(w)?;
    let d = overshot_as_drawn_in(&blocks).ok_or("an empty profile window")?;
    let letters: String = blocks.iter().map(|&b| (b'A' + b as u8) as char).collect();
    Ok((
        d,
        format!(
            "profile window: ends {}-{} of {} (blocks {letters}) as overshot, woven as drawn in",
            first + 1,
            first + UNITS,
            w.threading.len()
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_expansion_by_hand() {
        // block A then B: ends on shafts 1 2 1 2 | 3 2 3 2 (0-based
        // 0 1 0 1 2 1 2 1); A's pattern lifts 3, 4 (only B's ends on shaft 3
        // rise), B's lifts 1, 4; tabby 1+3, 2+4 (text: last pick on top)
        let d = overshot_as_drawn_in(&[0, 1]).unwrap();
        let want = Draft::from_text(
            ".#.#.#.#\n#.#.....\n#.#.#.#.\n#.#.....\n\
             .#.#.#.#\n....#.#.\n#.#.#.#.\n....#.#.",
        )
        .unwrap();
        assert_eq!(d, want);
        // the generator's overshot 4,4,4,4 is the window A B C D
        let g = fabric::weaves::overshot::overshot(&[4, 4, 4, 4]).unwrap();
        assert_eq!(overshot_as_drawn_in(&[0, 1, 2, 3]).unwrap(), g);
        assert_eq!(overshot_as_drawn_in(&[]), None);
    }

    #[test]
    fn profile_files_are_read_and_checked() {
        let wif = |threading: &str, title: &str| {
            let ends = threading.split(',').count();
            let lines: String = threading
                .split(',')
                .enumerate()
                .map(|(i, s)| format!("{}={s}\n", i + 1))
                .collect();
            let text = format!(
                "[WIF]\nVersion=1.1\nDate=April 20, 1997\nDevelopers=x\nSource Program=x\n\
                 [CONTENTS]\nTEXT=true\nWEAVING=true\nWARP=true\nWEFT=true\nTHREADING=true\n\
                 TIEUP=true\nTREADLING=true\n[TEXT]\nTitle={title}\n[WEAVING]\nShafts=5\n\
                 Treadles=1\nRising Shed=true\n[WARP]\nThreads={ends}\n[WEFT]\nThreads=1\n\
                 [THREADING]\n{lines}[TIEUP]\n1=1\n[TREADLING]\n1=1\n"
            );
            fabric::wif::read_str(&text).unwrap()
        };
        // windows: AAAB, AABB (2 blocks), ABBC (3 blocks, 2 changes),
        // BBCD, BCDD (3, 2), CDDA (3, 2), DDAB (3, 2), DABC (4: the most)
        let ok = wif("1,1,1,2,2,3,4,4,1,2,3", "Page 9 (Profile Draft)");
        let (d, how) = reduce(&ok).unwrap();
        assert_eq!(d, overshot_as_drawn_in(&[3, 0, 1, 2]).unwrap());
        assert!(how.contains("ends 8-11 of 11 (blocks DABC)"), "{how}");
        assert!(reduce(&wif("1,1,2,3,3,4,1,2", "Figure 12"))
            .unwrap_err()
            .contains("title"));
        assert!(reduce(&wif("1,2,3", "Profile No. 3"))
            .unwrap_err()
            .contains("shorter"));
        assert!(reduce(&wif("1,2,3,4,5,1", "Profile No. 3"))
            .unwrap_err()
            .contains("shaft 5"));
    }
}
