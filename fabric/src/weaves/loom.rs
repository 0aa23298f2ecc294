//! Building blocks shared by the weave constructors: a drawdown from a
//! threading, tie-up and treadling (rising shed, one shaft per end), the twill
//! tie-up and point (straight-then-reversed) sequences.
//!
//! Indices here are 0-based: shaft 0 is WIF shaft 1, treadle 0 is treadle 1.

use crate::Draft;

/// Drawdown of a single-shaft threading: `cell(e, p)` = the treadle
/// `treadling[p]` lifts the shaft `threading[e]` (rising shed,
/// `docs/wif.md` section 4). `tieup[t]` lists the shafts treadle `t` lifts.
/// `None` if a sequence is empty or a treadle has no tie-up entry.
pub fn drawdown(threading: &[usize], tieup: &[Vec<usize>], treadling: &[usize]) -> Option<Draft> {
    if treadling.iter().any(|&t| t >= tieup.len()) {
        return None;
    }
    Draft::from_fn(threading.len(), treadling.len(), |e, p| {
        tieup[treadling[p]].contains(&threading[e])
    })
}

/// The up/down pattern of a multi-part twill `a/b/c/...` (up a, down b, up c,
/// ...), one entry per shaft offset; its length is the twill's `n`.
pub fn twill_pattern(runs: &[usize]) -> Vec<bool> {
    runs.iter()
        .enumerate()
        .flat_map(|(i, &r)| std::iter::repeat_n(i % 2 == 0, r))
        .collect()
}

/// Twill tie-up on `n = pattern.len()` shafts: treadle `t` lifts shaft `s`
/// where `pattern[(s - t) mod n]`. With a straight threading and straight
/// treadling this weaves the Z twill.
pub fn twill_tieup(pattern: &[bool]) -> Vec<Vec<usize>> {
    let n = pattern.len();
    (0..n)
        .map(|t| (0..n).filter(|&s| pattern[(s + n - t) % n]).collect())
        .collect()
}

/// The point sequence `0, 1, .., n-1, n-2, .., 1` (length `2n - 2`, or `[0]`
/// for `n = 1`, `[0, 1]` for `n = 2`).
pub fn point_sequence(n: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).collect();
    if n > 2 {
        v.extend((1..n - 1).rev());
    }
    v
}

/// Least common multiple.
pub fn lcm(a: usize, b: usize) -> usize {
    a / gcd(a, b) * b
}

/// Greatest common divisor (`gcd(0, b) = b`).
pub fn gcd(mut a: usize, mut b: usize) -> usize {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces() {
        assert_eq!(
            twill_pattern(&[2, 1, 1, 2]),
            vec![true, true, false, true, false, false]
        );
        assert_eq!(
            twill_tieup(&twill_pattern(&[2, 2])),
            vec![vec![0, 1], vec![1, 2], vec![2, 3], vec![0, 3]]
        );
        assert_eq!(point_sequence(4), vec![0, 1, 2, 3, 2, 1]);
        assert_eq!(point_sequence(2), vec![0, 1]);
        assert_eq!((gcd(8, 12), lcm(4, 6)), (4, 12));
        assert!(drawdown(&[0], &[vec![0]], &[1]).is_none());
        let d = drawdown(&[0, 1], &[vec![0], vec![1]], &[0, 1]).unwrap();
        assert_eq!(d.cells, vec![true, false, false, true]);
    }
}
