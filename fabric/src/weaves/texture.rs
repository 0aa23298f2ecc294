//! Textured weaves with long floats by design: waffle (honeycomb) and huck.
//!
//! | weave | construction | repeat | floats |
//! |---|---|---|---|
//! | `waffle h` | point threading 1..h..2, tromp as writ, staircase tie-up: treadle 1 lifts {2..h}, treadle k >= 2 lifts {1..h+1-k} (`docs/fabric-knowledge.md` section 2) | (2h-2)^2 | 2h-3 |
//! | `huck` | 10-end unit of two 5-end blocks on a plain ground, see [`huck`] | 10 x 10 | 5 |

use super::loom::{drawdown, point_sequence};
use crate::Draft;

/// Waffle (honeycomb) on `h >= 3` shafts.
pub fn waffle(h: usize) -> Option<Draft> {
    if h < 3 {
        return None;
    }
    let seq = point_sequence(h);
    let mut tieup = vec![(1..h).collect::<Vec<_>>()];
    tieup.extend((1..h).map(|k| (0..h - k).collect::<Vec<_>>()));
    drawdown(&seq, &tieup, &seq)
}

/// Huck (huckaback) on 4 shafts, our construction of the knowledge base's
/// "10-end unit of two 5-end blocks" (the spec gives no matrix):
/// - threading: block A = 1,2,1,2,1, block B = 4,3,4,3,4, so odd and even
///   shafts alternate and tabby is 1+3 against 2+4;
/// - picks 1-5 (block A): 2+4, 4, 2+4, 4, 2+4; lifting shaft 4 alone leaves
///   block A down, so the weft floats over its 5 ends on the face while the
///   shaft-1 ends float on the back;
/// - picks 6-10 (block B): 1+3, 1, 1+3, 1, 1+3, the same for block B.
///
/// Every float is at most 5, every thread interlaces.
pub fn huck() -> Option<Draft> {
    let threading = [0, 1, 0, 1, 0, 3, 2, 3, 2, 3];
    let tieup = vec![vec![1, 3], vec![3], vec![0, 2], vec![0]];
    drawdown(&threading, &tieup, &[0, 1, 0, 1, 0, 2, 3, 2, 3, 2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waffle_matches_the_knowledge_base() {
        let want = Draft::from_text("###.##\n##...#\n#.....\n##...#\n###.##\n.#####").unwrap();
        assert_eq!(waffle(4).unwrap(), want);
        let w5 = waffle(5).unwrap();
        assert_eq!((w5.width, w5.height), (8, 8));
        assert!(waffle(2).is_none());
    }

    #[test]
    fn huck_by_hand() {
        let want = Draft::from_text(
            "#.#.#.#.#.
             #.#.#.....
             #.#.#.#.#.
             #.#.#.....
             #.#.#.#.#.
             .#.#.#.#.#
             .....#.#.#
             .#.#.#.#.#
             .....#.#.#
             .#.#.#.#.#",
        )
        .unwrap();
        assert_eq!(huck().unwrap(), want);
    }
}
