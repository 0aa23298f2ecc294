//! Block damask: a figured satin within the 16 x 16 draft limit.
//!
//! Damask is a reversible figured cloth: the figure is a warp-faced satin,
//! the ground the weft-faced sateen of the same move, so light catches the
//! warp floats in one and the weft floats in the other
//! (`docs/fabric-knowledge.md` section 3; Oelsner, *A Handbook of Weaves*,
//! 1915, "damask"). A drawn figure (flowers, scrolls) needs a jacquard or
//! many more shafts than 16 ends allow; the figure a 16 x 16 repeat can hold
//! is the **block damask** (damask check, dornick): two by two blocks of one
//! satin repeat each, figure and ground alternating as on a chessboard.
//!
//! `cell(e, p)` = satin `n/m` (warp-faced) where `(e / n + p / n)` is even,
//! else its complement, the sateen `n/m`. Complementing keeps every
//! interlacing on the same cell, so the two blocks meet cut clean: no float
//! crosses a block edge for more than `n` threads (the satin's `n - 1` plus
//! one), and a 5-end damask is 10 x 10, the 8-end one 16 x 16.
//!
//! | spec | meaning |
//! |---|---|
//! | `damask 8/3` | 8-end satin figure on 8-end sateen ground, move 3, 16 x 16 (the default `damask`) |
//! | `damask 5/2` | 5-end, 10 x 10 |
//! | `damask 5` | the smallest valid move |

use super::satin;
use crate::Draft;

/// The block damask on `n` ends with move `m`; `Err` with the reason for an
/// invalid move (the satin's rule, [`satin::invalid_move_reason`]).
pub fn damask(n: usize, m: usize) -> Result<Draft, String> {
    let figure = satin::satin(n, m, true)?;
    let ground = figure.complement();
    Draft::from_fn(2 * n, 2 * n, |e, p| {
        let block = if (e / n + p / n).is_multiple_of(2) {
            &figure
        } else {
            &ground
        };
        block.cell(e % n, p % n)
    })
    .ok_or_else(|| "empty damask".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Longest run of `v` along end `e` (cyclic).
    fn end_float(d: &Draft, e: usize, v: bool) -> usize {
        let col = d.column(e);
        let n = col.len();
        let (mut best, mut run) = (0, 0);
        for i in 0..2 * n {
            run = if col[i % n] == v { run + 1 } else { 0 };
            best = best.max(run.min(n));
        }
        best
    }

    #[test]
    fn figure_is_warp_faced_ground_weft_faced() {
        for (n, m) in [(5, 2), (5, 3), (8, 3), (8, 5), (7, 3)] {
            let d = damask(n, m).unwrap();
            assert_eq!((d.width, d.height), (2 * n, 2 * n));
            for (bx, by) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                // in each block each end and pick interlaces exactly once:
                // one down (figure) or one up (ground) per n cells
                let figure = (bx + by) % 2 == 0;
                for i in 0..n {
                    let end: usize = (0..n)
                        .filter(|&j| d.cell(bx * n + i, by * n + j) != figure)
                        .count();
                    let pick: usize = (0..n)
                        .filter(|&j| d.cell(bx * n + j, by * n + i) != figure)
                        .count();
                    assert_eq!((end, pick), (1, 1), "n {n} m {m} block {bx},{by}");
                }
            }
            // half warp, half weft on the face
            assert!((d.warp_fraction() - 0.5).abs() < 1e-12);
            // no float longer than n (the satin's n - 1 plus one across an edge)
            for e in 0..d.width {
                assert!(end_float(&d, e, true) <= n && end_float(&d, e, false) <= n);
            }
        }
        assert!(damask(6, 2).is_err() && damask(4, 1).is_err());
    }
}
