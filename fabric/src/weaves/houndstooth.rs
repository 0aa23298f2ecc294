//! Houndstooth: a colour-and-weave effect, 2/2 Z twill with a `k` dark + `k`
//! light colour order in both warp and weft (`docs/fabric-knowledge.md`
//! section 2; k = 4 is the classic tooth, k = 2 the puppytooth).
//!
//! The draft's repeat is `lcm(4, 2k)` both ways so that weave and colour
//! repeats register. Ends `0..k` and picks `0..k` of each colour repeat are
//! dark ([`DARK`]), the next `k` light ([`LIGHT`]); colours are linear RGB.

use super::loom::lcm;
use super::twill::twill;
use super::Direction;
use crate::Draft;

/// The dark yarn of the houndstooth colour order (linear RGB).
pub const DARK: [f32; 3] = [0.015, 0.015, 0.018];
/// The light yarn of the houndstooth colour order (linear RGB).
pub const LIGHT: [f32; 3] = [0.85, 0.83, 0.78];

/// Houndstooth with a `k` + `k` colour order (`k >= 1`).
pub fn houndstooth(k: usize) -> Option<Draft> {
    if k == 0 {
        return None;
    }
    let base = twill(&[2, 2], Direction::Z)?;
    let n = lcm(4, 2 * k);
    let mut d = Draft::from_fn(n, n, |e, p| base.warp_up(e as i64, p as i64))?;
    let order: Vec<[f32; 3]> = (0..n)
        .map(|i| {
            if (i / k).is_multiple_of(2) {
                DARK
            } else {
                LIGHT
            }
        })
        .collect();
    d.warp.colors = Some(order.clone());
    d.weft.colors = Some(order);
    Some(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_result_matches_the_knowledge_base() {
        let d = houndstooth(4).unwrap();
        let want =
            "#..#....\n..##....\n.##.....\n##......\n####.##.\n######..\n#####..#\n####..##\n";
        let mut got = String::new();
        for p in (0..8).rev() {
            for e in 0..8 {
                got.push(if d.cell_color(e, p) == DARK { '#' } else { '.' });
            }
            got.push('\n');
        }
        assert_eq!(got, want);
        assert_eq!(houndstooth(2).unwrap().width, 4);
        assert_eq!(houndstooth(3).unwrap().width, 12);
    }
}
