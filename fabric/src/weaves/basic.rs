//! Plain weave and its relatives: basket/hopsack, oxford, warp and weft ribs.
//!
//! Rules from `docs/fabric-knowledge.md` section 2 (Watson's textile design
//! tradition), with `(x + 1) mod 2` so that end 0 is up on pick 0:
//!
//! | weave | cell rule | repeat (ends x picks) |
//! |---|---|---|
//! | `plain` | `(p + e + 1) mod 2` | 2 x 2 |
//! | `basket a`, `hopsack a` | `(p/a + e/a + 1) mod 2` | 2a x 2a |
//! | `oxford` | `(p + e/2 + 1) mod 2` | 4 x 2 |
//! | `warp rib k` | `(e + p/k + 1) mod 2`, each end floats over k picks | 2 x 2k |
//! | `weft rib k` | `(p + e/k + 1) mod 2` | 2k x 2 |

use crate::Draft;

/// Plain weave (tabby), 2 x 2.
pub fn plain() -> Option<Draft> {
    Draft::from_fn(2, 2, |e, p| (p + e + 1) % 2 == 1)
}

/// Basket `a/a` (hopsack for a = 2), 2a x 2a.
pub fn basket(a: usize) -> Option<Draft> {
    Draft::from_fn(2 * a, 2 * a, |e, p| (p / a + e / a + 1) % 2 == 1)
}

/// Oxford: pairs of ends weave as one, single picks; 4 x 2.
pub fn oxford() -> Option<Draft> {
    Draft::from_fn(4, 2, |e, p| (p + e / 2 + 1) % 2 == 1)
}

/// Warp rib: each end floats over `k` picks; 2 x 2k.
pub fn warp_rib(k: usize) -> Option<Draft> {
    Draft::from_fn(2, 2 * k, |e, p| (e + p / k + 1) % 2 == 1)
}

/// Weft rib: each pick floats over `k` ends; 2k x 2.
pub fn weft_rib(k: usize) -> Option<Draft> {
    Draft::from_fn(2 * k, 2, |e, p| (p + e / k + 1) % 2 == 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pic(s: &str) -> Draft {
        Draft::from_text(s).unwrap()
    }

    #[test]
    fn hand_checked() {
        assert_eq!(plain().unwrap(), pic(".#\n#."));
        assert_eq!(basket(2).unwrap(), pic("..##\n..##\n##..\n##.."));
        assert_eq!(oxford().unwrap(), pic("..##\n##.."));
        // warp rib 2: ends alternate, each over 2 picks
        assert_eq!(warp_rib(2).unwrap(), pic(".#\n.#\n#.\n#."));
        assert_eq!(weft_rib(3).unwrap(), pic("...###\n###..."));
        assert!(basket(0).is_none());
    }
}
