//! Regular satins and sateens: `n` harness (ends per repeat), move number `m`.
//!
//! Rule (`docs/fabric-knowledge.md` section 2, "Satin and move-number
//! rules"): the weft-faced form (**sateen**) has the warp up exactly where
//! `e = m p (mod n)`; the warp-faced **satin** is its complement. A regular
//! satin needs `1 < m < n - 1` and `gcd(m, n) = 1`: then every row and column
//! has exactly one interlacing and no two interlacings touch. `m` and `n - m`
//! are mirror images. No regular satin exists for n = 4 (that is the
//! crowfoot, a broken twill) or n = 6.
//!
//! | spec | meaning |
//! |---|---|
//! | `satin 8/3` | warp-faced 8-end satin, move 3 (also the default `satin`) |
//! | `sateen 5/2` | weft-faced 5-end sateen, move 2 (the default `sateen`) |
//! | `satin 5` | the smallest valid move |

use super::loom::gcd;
use crate::Draft;

/// Why `m` is not a valid satin move for `n` ends, or `None` if it is.
pub fn invalid_move_reason(n: usize, m: usize) -> Option<String> {
    if n < 5 {
        return Some(format!(
            "a regular satin needs at least 5 ends, got {n} (4-end 'satin' is the crowfoot: use `broken twill 1/3`)"
        ));
    }
    if n == 6 {
        return Some(
            "no regular 6-end satin exists (every move 2..4 shares a factor with 6)".into(),
        );
    }
    if m <= 1 || m >= n - 1 {
        return Some(format!(
            "move {m} on {n} ends must lie strictly between 1 and {}: moves 1 and n-1 give a twill",
            n - 1
        ));
    }
    if gcd(m, n) != 1 {
        return Some(format!(
            "move {m} shares the factor {} with {n}: some ends would never interlace",
            gcd(m, n)
        ));
    }
    None
}

/// The smallest valid move for `n` ends, if any.
pub fn default_move(n: usize) -> Option<usize> {
    (2..n.saturating_sub(1)).find(|&m| invalid_move_reason(n, m).is_none())
}

/// The satin (`warp_faced`) or sateen on `n` ends with move `m`; `Err` with the
/// reason for an invalid move.
pub fn satin(n: usize, m: usize, warp_faced: bool) -> Result<Draft, String> {
    if let Some(r) = invalid_move_reason(n, m) {
        return Err(r);
    }
    Draft::from_fn(n, n, |e, p| (e == (m * p) % n) != warp_faced)
        .ok_or_else(|| "empty satin".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sateen_matches_the_knowledge_base() {
        let want = Draft::from_text("...#.\n.#...\n....#\n..#..\n#....").unwrap();
        assert_eq!(satin(5, 2, false).unwrap(), want);
        assert_eq!(satin(5, 2, true).unwrap(), want.complement());
    }

    #[test]
    fn valid_moves_match_the_table() {
        let table: &[(usize, &[usize])] = &[
            (5, &[2, 3]),
            (7, &[2, 3, 4, 5]),
            (8, &[3, 5]),
            (9, &[2, 4, 5, 7]),
            (10, &[3, 7]),
            (12, &[5, 7]),
            (16, &[3, 5, 7, 9, 11, 13]),
        ];
        for &(n, moves) in table {
            let got: Vec<usize> = (0..n)
                .filter(|&m| invalid_move_reason(n, m).is_none())
                .collect();
            assert_eq!(got, moves, "n = {n}");
        }
        assert!(satin(4, 1, true).unwrap_err().contains("crowfoot"));
        assert!(satin(6, 5, true).is_err());
        assert!(satin(8, 2, true).unwrap_err().contains("factor 2"));
        assert_eq!(default_move(8), Some(3));
        assert_eq!(default_move(6), None);
    }

    #[test]
    fn one_interlacing_per_row_and_column() {
        let d = satin(8, 3, true).unwrap();
        for p in 0..8 {
            assert_eq!(d.row(p).iter().filter(|&&c| !c).count(), 1);
            assert_eq!(d.column(p).iter().filter(|&&c| !c).count(), 1);
        }
    }
}
