//! Twills and the threading-derived twill family: straight twill (any a/b,
//! multi-part a/b/c/d, S or Z), broken twill, herringbone, point (chevron)
//! twill, diamond twill, birdseye and goose-eye.
//!
//! Rules from `docs/fabric-knowledge.md` section 2:
//!
//! | weave | construction | repeat (ends x picks) |
//! |---|---|---|
//! | `twill a/b Z` | `cell = pattern[(e - s p) mod n]`, s = +1 (Z) or -1 (S), `pattern` = up a, down b, ... | n x n |
//! | `broken twill a/b` (n = 4) | threading 1,2,4,3, twill tie-up, straight treadling | 4 x 4 |
//! | `herringbone a/b period k` | straight twill for k ends, then reversed **with a cut** (the reversed run starts n/2 shafts on, so the ends at the reversal are complements) | 2k x n |
//! | `point twill a/b` | point threading 1..n..2, twill tie-up, straight treadling | (2n-2) x n |
//! | `diamond a/b` | point threading, point treadling (tromp as writ), twill tie-up | (2n-2) x (2n-2) |
//! | `birdseye` | `diamond 2/2`: 1,2,3,4,3,2 both ways | 6 x 6 |
//! | `goose-eye` | 1,2,3,4,1,2,3,4,3,2,1,4,3,2 both ways, 2/2 tie-up | 14 x 14 |
//!
//! Twill notation is warp first (handweaving usage): `3/1` is warp-faced.
//! Z rises to the right with pick 0 at the bottom.

use super::loom::{drawdown, point_sequence, twill_pattern, twill_tieup};
use super::Direction;
use crate::Draft;

/// Straight twill with the given up/down runs and direction.
pub fn twill(runs: &[usize], dir: Direction) -> Option<Draft> {
    let pat = twill_pattern(runs);
    let n = pat.len();
    let s = match dir {
        Direction::Z => 1,
        Direction::S => n - 1,
    };
    Draft::from_fn(n, n, |e, p| pat[(e + n * n - (s * p) % n) % n])
}

/// Broken twill on 4 shafts: threading 1,2,4,3.
pub fn broken_twill(runs: &[usize]) -> Option<Draft> {
    let pat = twill_pattern(runs);
    if pat.len() != 4 {
        return None;
    }
    drawdown(&[0, 1, 3, 2], &twill_tieup(&pat), &[0, 1, 2, 3])
}

/// The herringbone threading: `k` ends straight, `k` ends reversed with a cut.
pub fn herringbone_threading(n: usize, k: usize) -> Vec<usize> {
    let mut t: Vec<usize> = (0..k).map(|e| e % n).collect();
    let last = (k + n - 1) % n;
    t.extend((0..k).map(|j| (last + n / 2 + n * k - j) % n));
    t
}

/// Herringbone: reversed twill with a cut every `period` ends.
pub fn herringbone(runs: &[usize], period: usize) -> Option<Draft> {
    let pat = twill_pattern(runs);
    let n = pat.len();
    let treadling: Vec<usize> = (0..n).collect();
    drawdown(
        &herringbone_threading(n, period),
        &twill_tieup(&pat),
        &treadling,
    )
}

/// Point (chevron) twill: point threading, straight treadling.
pub fn point_twill(runs: &[usize]) -> Option<Draft> {
    let pat = twill_pattern(runs);
    let n = pat.len();
    let treadling: Vec<usize> = (0..n).collect();
    drawdown(&point_sequence(n), &twill_tieup(&pat), &treadling)
}

/// Diamond twill: point threading and the same point treadling.
pub fn diamond(runs: &[usize]) -> Option<Draft> {
    let pat = twill_pattern(runs);
    let seq = point_sequence(pat.len());
    drawdown(&seq, &twill_tieup(&pat), &seq)
}

/// Birdseye: the 4-shaft 2/2 diamond, 6 x 6.
pub fn birdseye() -> Option<Draft> {
    diamond(&[2, 2])
}

/// The goose-eye threading (and treadling), 0-based.
pub const GOOSE_EYE: [usize; 14] = [0, 1, 2, 3, 0, 1, 2, 3, 2, 1, 0, 3, 2, 1];

/// Goose-eye: concentric diamonds on 4 shafts, 14 x 14.
pub fn goose_eye() -> Option<Draft> {
    drawdown(
        &GOOSE_EYE,
        &twill_tieup(&twill_pattern(&[2, 2])),
        &GOOSE_EYE,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pic(s: &str) -> Draft {
        Draft::from_text(s).unwrap()
    }

    #[test]
    fn straight_twills_match_the_knowledge_base() {
        assert_eq!(
            twill(&[2, 2], Direction::Z).unwrap(),
            pic("#..#\n..##\n.##.\n##..")
        );
        assert_eq!(
            twill(&[2, 2], Direction::S).unwrap(),
            pic(".##.\n..##\n#..#\n##..")
        );
        assert_eq!(
            twill(&[3, 1], Direction::Z).unwrap(),
            pic("##.#\n#.##\n.###\n###.")
        );
        // 1/2 S by hand: pick 0 = #.., each pick moves one end left
        assert_eq!(twill(&[1, 2], Direction::S).unwrap(), pic(".#.\n..#\n#.."));
        // multi-part 2/1/1/2 Z: row 0 = ##.#.., shifted right each pick
        let d = twill(&[2, 1, 1, 2], Direction::Z).unwrap();
        assert_eq!(d.row(0), &[true, true, false, true, false, false]);
        assert_eq!(d.row(1), &[false, true, true, false, true, false]);
    }

    #[test]
    fn broken_twill_by_hand() {
        // threading 1,2,4,3 on the 2/2 twill: column order 0,1,3,2
        assert_eq!(
            broken_twill(&[2, 2]).unwrap(),
            pic("#.#.\n..##\n.#.#\n##..")
        );
        assert!(broken_twill(&[2, 1]).is_none());
    }

    #[test]
    fn herringbone_matches_the_knowledge_base() {
        let want = pic("#..##..#.##..##.\n..##..##..##..##\n.##..##.#..##..#\n##..##..##..##..");
        assert_eq!(herringbone(&[2, 2], 8).unwrap(), want);
        assert_eq!(
            herringbone_threading(4, 8),
            vec![0, 1, 2, 3, 0, 1, 2, 3, 1, 0, 3, 2, 1, 0, 3, 2]
        );
    }

    #[test]
    fn point_and_diamond() {
        // point twill 2/2: threading 1,2,3,4,3,2; picks 1..4 straight
        assert_eq!(
            point_twill(&[2, 2]).unwrap(),
            pic("#..#..\n..###.\n.##.##\n##...#")
        );
        assert_eq!(
            birdseye().unwrap(),
            pic(".##.##\n..###.\n#..#..\n..###.\n.##.##\n##...#")
        );
    }

    #[test]
    fn goose_eye_by_hand() {
        let d = goose_eye().unwrap();
        assert_eq!((d.width, d.height), (14, 14));
        let row0: Vec<bool> = "##..##...##..#".chars().map(|c| c == '#').collect();
        assert_eq!(d.row(0), row0.as_slice());
        let col0: Vec<bool> = "#..##..#..##..".chars().map(|c| c == '#').collect();
        assert_eq!(d.column(0), col0);
    }
}
