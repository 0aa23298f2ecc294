//! Overshot and monk's belt: block weaves with a pattern weft floating over
//! blocks, alternating with tabby picks (`docs/fabric-knowledge.md` section 2).
//!
//! Shafts are 1-based in this text, 0-based in the code. Tabby is 1+3 against
//! 2+4; threadings alternate odd and even shafts so the tabby is a true plain
//! weave. A pattern pick for block X lifts the two shafts *not* in X, so the
//! weft floats over X on the face. Treadling is "as writ": each block is woven
//! for half its length in pattern picks, each followed by a tabby pick, tabby
//! alternating throughout.
//!
//! | weave | threading | pattern picks per block |
//! |---|---|---|
//! | `monks belt k` | A = (1,2) x k, B = (3,4) x k | k (lifts 3+4 for A, 1+2 for B) |
//! | `overshot a,b,c,d` | A = (1,2) x a/2, B = (3,2) x b/2, C = (3,4) x c/2, D = (1,4) x d/2 | half the block length |
//!
//! Overshot block lengths must be even, and the total of pattern picks even so
//! the tabby alternates across the repeat seam.

use super::loom::drawdown;
use crate::Draft;

const TABBY_A: usize = 0;
const TABBY_B: usize = 1;

fn weave_blocks(threading: Vec<usize>, blocks: &[(usize, usize)]) -> Option<Draft> {
    // treadles: 0 = tabby 1+3, 1 = tabby 2+4, 2 + X = pattern for block X
    let mut tieup = vec![vec![0, 2], vec![1, 3]];
    let mut treadling = Vec::new();
    let mut tabby = 0;
    for &(pattern_picks, lift) in blocks {
        let t = tieup.len();
        tieup.push(match lift {
            0 => vec![2, 3],
            1 => vec![0, 3],
            2 => vec![0, 1],
            _ => vec![1, 2],
        });
        for _ in 0..pattern_picks {
            treadling.push(t);
            treadling.push(if tabby % 2 == 0 { TABBY_A } else { TABBY_B });
            tabby += 1;
        }
    }
    drawdown(&threading, &tieup, &treadling)
}

/// Monk's belt with blocks of `k` shaft pairs (`k >= 1`): 4k ends, 4k picks.
pub fn monks_belt(k: usize) -> Option<Draft> {
    if k == 0 {
        return None;
    }
    let mut threading = Vec::new();
    for pair in [[0, 1], [2, 3]] {
        for _ in 0..k {
            threading.extend(pair);
        }
    }
    // block A pattern lifts 3+4 (code 0), block B lifts 1+2 (code 2)
    weave_blocks(threading, &[(k, 0), (k, 2)])
}

/// Overshot on four blocks A..D of the given even lengths; `Err` with the reason.
pub fn overshot(lengths: &[usize; 4]) -> Result<Draft, String> {
    if let Some(l) = lengths.iter().find(|&&l| l == 0 || l % 2 == 1) {
        return Err(format!(
            "overshot block lengths must be even and positive, got {l}"
        ));
    }
    let picks: usize = lengths.iter().map(|l| l / 2).sum();
    if picks % 2 == 1 {
        return Err(format!(
            "the blocks give {picks} pattern picks; an even number is needed so the tabby alternates across the repeat"
        ));
    }
    let pairs = [[0, 1], [2, 1], [2, 3], [0, 3]];
    let mut threading = Vec::new();
    for (pair, &l) in pairs.iter().zip(lengths) {
        for _ in 0..l / 2 {
            threading.extend(pair);
        }
    }
    let blocks: Vec<(usize, usize)> = lengths
        .iter()
        .enumerate()
        .map(|(x, &l)| (l / 2, x))
        .collect();
    weave_blocks(threading, &blocks).ok_or_else(|| "empty overshot".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monks_belt_by_hand() {
        // k = 1: threading 1,2,3,4; picks: A pattern (3+4), tabby 1+3,
        // B pattern (1+2), tabby 2+4
        let want = Draft::from_text(".#.#\n##..\n#.#.\n..##").unwrap();
        assert_eq!(monks_belt(1).unwrap(), want);
        assert_eq!(monks_belt(3).unwrap().width, 12);
    }

    #[test]
    fn overshot_by_hand() {
        // blocks of 2: threading 1,2,3,2,3,4,1,4
        let d = overshot(&[2, 2, 2, 2]).unwrap();
        assert_eq!((d.width, d.height), (8, 8));
        // pick 0: pattern A lifts 3+4
        let row0: Vec<bool> = "..#.##.#".chars().map(|c| c == '#').collect();
        assert_eq!(d.row(0), row0.as_slice());
        // pick 1: tabby 1+3 lifts every other end starting at end 0
        assert_eq!(
            d.row(1),
            &[true, false, true, false, true, false, true, false]
        );
        assert!(overshot(&[3, 2, 2, 2]).unwrap_err().contains("even"));
        assert!(overshot(&[2, 2, 2, 4])
            .unwrap_err()
            .contains("pattern picks"));
    }
}
