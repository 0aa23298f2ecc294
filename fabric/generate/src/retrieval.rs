//! The WIF collection: real drafts, their structure class, and the draft
//! similarity measure of the paper (cosine similarity of Fourier spectra).
//!
//! Collection: the real drafts of `fabric/data/wif/` (MIT, the notices in
//! its `SOURCES.md` and `LICENSE-*` files; the deliberately broken `bad-*`
//! test files left out) and `fabric/data/wif-collection/` (historical drafts,
//! public domain by their own statement, and the WIF-Format examples,
//! CC BY 4.0; see its `SOURCES.md`), compiled into the crate by `build.rs`.
//! Nothing is looked up at run time, so the same prompt gives the same files
//! from any working directory and after `cargo install`;
//! [`Collection::add_dir`] adds a folder the caller names. A file enters
//! the collection when it reads, draws down, reduces to a repeat within
//! 16 x 16 and obeys the weaving rules; the rest are skipped (their reason
//! kept). The one exception is a profile draft (the form of the historical
//! overshot coverlet drafts, whose repeats run to hundreds of units): it
//! enters as the 16 x 16 overshot of a window of its profile, woven as
//! drawn in ([`profile`]; [`RealDraft::reduction`] says so).
//!
//! Similarity (paper, evaluation of the draft generator): both drafts are
//! tiled periodically onto a 64 x 64 grid as +1 (warp up) / -1, the 2-D DFT
//! magnitude is taken with the mean removed, and the two magnitude spectra
//! are compared by cosine similarity. The magnitude spectrum does not change
//! under cyclic shifts, so a draft and any phase of it score 1 (exactly when
//! the repeat divides 64; otherwise the phase moves the seam of the tiling
//! and the score stays near 1: 0.999 for a 5-end satin).
//!
//! Retrieval ([`Collection::nearest`]) scores each real draft as filed and
//! mirrored left to right ([`Collection::mirrors`]): the direction of a
//! twill or a satin's move in a file follows its end-numbering convention,
//! not the cloth, so a generated 5/2 sateen finds the real 5/3 ones (0.157
//! as filed, 1.000 mirrored). The similarity bench keeps the paper's
//! measure against the drafts as filed.
//!
//! Structure classes ([`classify`]) are decided from the matrix alone, in
//! this order:
//!
//! | class | test on the repeat (n = its side) |
//! |---|---|
//! | plain | checkerboard |
//! | rib (and oxford) | a plain weave with each pick (warp rib) or each end (weft rib, oxford's pairs) repeated `k >= 2` times: a repeat of 2 x 2k or 2k x 2 |
//! | satin / sateen | one interlacing per row and column (weft / warp interlacing), constant move valid by [`fabric::weaves::satin`]'s rule (`1 < m < n-1`, `gcd(m, n) = 1`) |
//! | twill | each row the previous one cyclically shifted by a constant step coprime to n |
//! | herringbone | along one axis every line (end or pick) is the first one cyclically shifted; the shifts run in diagonals of +1 and of -1, each at least 2 steps long, and every reversal is a cut (a step other than +-1), so the diagonals meet offset, not in a point |
//! | point twill | as herringbone, but every reversal is a point (only +-1 steps): the zigzag of a point threading or treadling |
//! | basket | 2a x 2a blocks of a plain weave |
//! | overshot / monk's belt | every other pick a tabby (plain) pick, the tabby picks alternating; every pattern pick floats the weft over at least 3 ends; monk's belt has 2 kinds of pattern pick (its 2 blocks), overshot more |
//!
//! Anything else has no class. A real draft whose class is satin and a
//! generated sateen (or the reverse) are the same structure seen from the
//! two faces ([`Collection::of_structure`]).

pub mod profile;

use crate::family::Family;
use fabric::rules::{check_with, minimal_repeat, Limits};
use fabric::weaves::loom::gcd;
use fabric::weaves::satin;
use fabric::wif::Wif;
use fabric::Draft;
use std::path::{Path, PathBuf};

/// The embedded files, `(file stem, bytes)`, sorted by stem (`build.rs`).
const EMBEDDED: &[(&str, &[u8])] = include!(concat!(env!("OUT_DIR"), "/wif_collection.rs"));

/// One real draft.
#[derive(Clone, Debug)]
pub struct RealDraft {
    /// File stem.
    pub name: String,
    /// The repeat (within 16 x 16).
    pub draft: Draft,
    /// Its structure class, if any.
    pub family: Option<Family>,
    /// Its [`spectrum`], computed once.
    pub spectrum: Vec<f64>,
    /// How a file whose repeat exceeds 16 x 16 was reduced to `draft`
    /// ([`profile::reduce`]); `None` for a file taken whole.
    pub reduction: Option<String>,
    /// Whether this is the file's draft mirrored left to right (an entry of
    /// [`Collection::mirrors`]).
    pub mirrored: bool,
}

/// The collection.
#[derive(Clone, Debug, Default)]
pub struct Collection {
    /// Drafts that qualified.
    pub drafts: Vec<RealDraft>,
    /// Files skipped, with the reason.
    pub skipped: Vec<(String, String)>,
    /// Each draft of `drafts` mirrored left to right, where that is a
    /// different weave: its ends read from the other side, so a Z twill
    /// reads as S and a satin of move `m` as one of move `n - m`. Which of
    /// the two a file holds depends on its end-numbering convention, not on
    /// the cloth, so [`Collection::nearest`] looks at both; the similarity
    /// bench and the families list only `drafts`.
    pub mirrors: Vec<RealDraft>,
}

impl Collection {
    /// The embedded collection (built once per process, then cloned).
    pub fn embedded() -> Self {
        static BUILT: std::sync::OnceLock<Collection> = std::sync::OnceLock::new();
        BUILT
            .get_or_init(|| {
                let mut c = Self::default();
                for (name, bytes) in EMBEDDED {
                    c.add(name, fabric::wif::read_bytes(bytes));
                }
                c
            })
            .clone()
    }

    /// Adds every `.wif` file of `dir` (sorted by name, so the order and the
    /// results are deterministic); names already present are skipped, and so
    /// are `bad-*` files (the WIF test corpus's deliberately broken ones).
    pub fn add_dir(&mut self, dir: &Path) -> std::io::Result<()> {
        let mut paths: Vec<PathBuf> = Vec::new();
        for e in std::fs::read_dir(dir)? {
            let p = e?.path();
            if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("wif")) {
                paths.push(p);
            }
        }
        paths.sort();
        for p in paths {
            let name = p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            if self.drafts.iter().any(|d| d.name == name)
                || self.skipped.iter().any(|s| s.0 == name)
            {
                continue;
            }
            if name.starts_with("bad-") {
                self.skipped.push((
                    name,
                    "a deliberately broken test file (SOURCES.md kind `bad`)".into(),
                ));
                continue;
            }
            self.add(&name, fabric::wif::read_file(&p));
        }
        Ok(())
    }

    /// Adds one file: its repeat when within 16 x 16, else the
    /// [`profile::reduce`] of a profile draft; either must obey the weaving
    /// rules (floats up to 15). Anything else is skipped with its reason.
    fn add(&mut self, name: &str, wif: Result<Wif, fabric::WifError>) {
        let d = match wif.and_then(|w| Ok((w.drawdown()?, w))) {
            Ok((d, w)) => (d.reduce_to_repeat(), w),
            Err(e) => {
                self.skipped.push((name.into(), e.to_string()));
                return;
            }
        };
        let (d, reduction) = match d {
            (d, _) if d.width <= 16 && d.height <= 16 => (d, None),
            (d, w) => match profile::reduce(&w) {
                Ok((r, how)) => (r, Some(how)),
                Err(why) => {
                    self.skipped.push((
                        name.into(),
                        format!("repeat {} x {} exceeds 16 x 16 ({why})", d.width, d.height),
                    ));
                    return;
                }
            },
        };
        let report = check_with(
            &d,
            &Limits {
                max_float: 15,
                ..Limits::target_16()
            },
        );
        if !report.is_ok() {
            self.skipped.push((
                name.into(),
                format!("breaks the weaving rules: {}", report.violations[0]),
            ));
            return;
        }
        let family = classify(&d);
        let m = mirror(&d);
        if !same_up_to_shift(&m, &d) {
            self.mirrors.push(RealDraft {
                name: name.into(),
                spectrum: spectrum(&m),
                draft: m,
                family,
                reduction: reduction.clone(),
                mirrored: true,
            });
        }
        self.drafts.push(RealDraft {
            name: name.into(),
            spectrum: spectrum(&d),
            draft: d,
            family,
            reduction,
            mirrored: false,
        });
    }

    /// The most similar real draft to `d`, as filed or mirrored
    /// ([`Collection::mirrors`]), with its similarity; on a tie the first
    /// name, and the draft as filed before its mirror.
    pub fn nearest(&self, d: &Draft) -> Option<(&RealDraft, f64)> {
        let s = spectrum(d);
        self.drafts
            .iter()
            .chain(&self.mirrors)
            .map(|r| (r, cosine(&s, &r.spectrum)))
            .max_by(|a, b| {
                a.1.total_cmp(&b.1)
                    .then_with(|| b.0.name.cmp(&a.0.name))
                    .then_with(|| b.0.mirrored.cmp(&a.0.mirrored))
            })
    }

    /// Real drafts of a family.
    pub fn of_family(&self, f: Family) -> impl Iterator<Item = &RealDraft> {
        self.drafts.iter().filter(move |r| r.family == Some(f))
    }

    /// Real drafts of a family's structure: the family's own drafts, and
    /// for satin and sateen also those of the other face (a sateen is a
    /// satin turned over; the spectra of the two are equal); oxford is a
    /// rib (its pairs of ends are a weft rib of 2) and a houndstooth a 2/2
    /// twill (its tooth is the colour order, not the weave).
    pub fn of_structure(&self, f: Family) -> impl Iterator<Item = &RealDraft> {
        let structure = |f: Family| match f {
            Family::Oxford => Family::Rib,
            Family::Houndstooth => Family::Twill,
            f => f,
        };
        self.drafts.iter().filter(move |r| {
            r.family
                .is_some_and(|g| structure(g) == structure(f) || (f.satin_like() && g.satin_like()))
        })
    }

    /// The draft a prompt word names: the file stem (`hwn-2202_thunderloom`,
    /// `hw-12871`), the stem before the repository tag (`hwn-2202`), or a
    /// handweaving.net draft number (`2202`, `12871`: the number of an
    /// `hwn-` or `hw-` file). Ordinary words never match.
    pub fn by_name(&self, word: &str) -> Option<&RealDraft> {
        let w = word.to_lowercase();
        self.drafts.iter().find(|r| {
            let stem = r.name.to_lowercase();
            let short = stem.split('_').next().unwrap_or("");
            let number = short
                .strip_prefix("hwn-")
                .or_else(|| short.strip_prefix("hw-"))
                .filter(|n| n.bytes().all(|b| b.is_ascii_digit()));
            w == stem || w == short || number == Some(w.as_str())
        })
    }
}

/// `d` mirrored left to right: end `e` becomes end `width - 1 - e`, with
/// its warp thread data.
pub fn mirror(d: &Draft) -> Draft {
    let mut m = Draft::from_fn(d.width, d.height, |e, p| d.cell(d.width - 1 - e, p))
        .unwrap_or_else(|| d.clone());
    m.warp = d.warp.clone();
    m.warp.reverse();
    m.weft = d.weft.clone();
    m
}

/// Whether `a` is `b` shifted cyclically along the ends and picks.
pub fn same_up_to_shift(a: &Draft, b: &Draft) -> bool {
    (a.width, a.height) == (b.width, b.height)
        && (0..a.width).any(|de| {
            (0..a.height).any(|dp| {
                (0..a.height).all(|p| {
                    (0..a.width)
                        .all(|e| a.cell(e, p) == b.warp_up((e + de) as i64, (p + dp) as i64))
                })
            })
        })
}

/// Grid size of the spectra.
const N: usize = 64;

/// The DFT magnitude spectrum (mean removed) of `d` tiled onto 64 x 64.
pub fn spectrum(d: &Draft) -> Vec<f64> {
    let mut m = vec![0.0f64; N * N];
    for p in 0..N {
        for e in 0..N {
            m[p * N + e] = if d.warp_up(e as i64, p as i64) {
                1.0
            } else {
                -1.0
            };
        }
    }
    let mean = m.iter().sum::<f64>() / (N * N) as f64;
    m.iter_mut().for_each(|v| *v -= mean);
    let (cos, sin): (Vec<f64>, Vec<f64>) = (0..N)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / N as f64;
            (a.cos(), a.sin())
        })
        .unzip();
    // rows, then columns
    let mut re = vec![0.0; N * N];
    let mut im = vec![0.0; N * N];
    for p in 0..N {
        for k in 0..N {
            let (mut r, mut i) = (0.0, 0.0);
            for e in 0..N {
                let t = (k * e) % N;
                r += m[p * N + e] * cos[t];
                i -= m[p * N + e] * sin[t];
            }
            re[p * N + k] = r;
            im[p * N + k] = i;
        }
    }
    let mut mag = vec![0.0; N * N];
    for k in 0..N {
        for l in 0..N {
            let (mut r, mut i) = (0.0, 0.0);
            for p in 0..N {
                let t = (l * p) % N;
                let (a, b) = (re[p * N + k], im[p * N + k]);
                r += a * cos[t] + b * sin[t];
                i += b * cos[t] - a * sin[t];
            }
            mag[l * N + k] = (r * r + i * i).sqrt();
        }
    }
    mag
}

/// Cosine similarity of two spectra.
pub fn cosine(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let na = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    let nb = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    if na == 0.0 || nb == 0.0 {
        return 0.0;
    }
    dot / (na * nb)
}

/// The draft similarity: cosine of the two Fourier magnitude spectra.
pub fn similarity(a: &Draft, b: &Draft) -> f64 {
    cosine(&spectrum(a), &spectrum(b))
}

/// The structure class of a repeat.
pub fn classify(d: &Draft) -> Option<Family> {
    let d = d.reduce_to_repeat();
    let (w, h) = minimal_repeat(&d);
    if (w, h) == (2, 2) && d.cell(0, 0) != d.cell(1, 0) && d.cell(0, 0) != d.cell(0, 1) {
        return Some(Family::Plain);
    }
    if rib(&d, w, h) {
        return Some(Family::Rib);
    }
    if w == h && w >= 3 {
        let n = w;
        // one interlacing per row/column: satin (or twill 1/(n-1))
        let single =
            |warp: bool| (0..n).all(|p| (0..n).filter(|&e| d.cell(e, p) == warp).count() == 1);
        for warp in [false, true] {
            if single(warp) {
                let pos: Vec<usize> = (0..n)
                    .map(|p| (0..n).find(|&e| d.cell(e, p) == warp).unwrap_or(0))
                    .collect();
                let m = (pos[1] + n - pos[0]) % n;
                let constant = (1..n).all(|p| (pos[p] + n - pos[p - 1]) % n == m);
                if constant && satin::invalid_move_reason(n, m).is_none() {
                    return Some(if warp { Family::Sateen } else { Family::Satin });
                }
            }
        }
        // twill: constant cyclic shift
        for s in 1..n {
            if gcd(s, n) != 1 {
                continue;
            }
            if (1..n).all(|p| (0..n).all(|e| d.cell(e, p) == d.cell((e + n - s) % n, p - 1))) {
                return Some(Family::Twill);
            }
        }
    }
    if let Some(f) = reversing_twill(&d) {
        return Some(f);
    }
    // basket: 2a x 2a blocks of a plain weave
    if w == h && w >= 4 && w % 2 == 0 {
        let a = w / 2;
        let phase = d.cell(0, 0);
        if (0..w).all(|p| (0..w).all(|e| d.cell(e, p) == (((p / a + e / a) % 2 == 0) == phase))) {
            return Some(Family::Basket);
        }
    }
    float_weave(&d)
}

/// Warp or weft rib: the weave's repeat (`w` x `h`, colours aside) is a
/// plain weave whose picks (2 x 2k) or ends (2k x 2) come in groups of
/// `k >= 2`, up to a cyclic shift.
fn rib(d: &Draft, w: usize, h: usize) -> bool {
    let (k, weft) = match (w, h) {
        (2, h) if h >= 4 && h % 2 == 0 => (h / 2, false),
        (w, 2) if w >= 4 && w % 2 == 0 => (w / 2, true),
        _ => return false,
    };
    let want = Draft::from_fn(w, h, |e, p| {
        let (a, b) = if weft { (e / k, p) } else { (e, p / k) };
        (a + b) % 2 == 0
    });
    let repeat = Draft::from_fn(w, h, |e, p| d.cell(e, p));
    match (want, repeat) {
        (Some(want), Some(repeat)) => same_up_to_shift(&repeat, &want),
        _ => false,
    }
}

/// The shift of each line against the first (`line = first` shifted by
/// `k`, `line[i + k] = first[i]`, the smallest such `k`), or `None` when a
/// line is not a cyclic shift of the first.
fn line_shifts(lines: &[Vec<bool>]) -> Option<Vec<usize>> {
    let first = lines.first()?;
    let n = first.len();
    lines
        .iter()
        .map(|l| (0..n).find(|&k| (0..n).all(|i| l[(i + k) % n] == first[i])))
        .collect()
}

/// How a sequence of lines of length `n` reverses: `Some(true)` for a
/// herringbone (diagonal runs of +1 and -1 steps, each run at least 2 long,
/// every reversal a single cut step), `Some(false)` for a point (runs of
/// +1 and -1 meeting directly), `None` for anything else (straight lines,
/// broken twills, fancy threadings).
fn reversal(lines: &[Vec<bool>]) -> Option<bool> {
    let n = lines.first()?.len();
    if n < 3 || lines.len() < 4 {
        return None;
    }
    let k = line_shifts(lines)?;
    let m = k.len();
    let steps: Vec<usize> = (0..m).map(|i| (k[(i + 1) % m] + n - k[i]) % n).collect();
    let (up, down) = (1, n - 1);
    if !steps.contains(&up) || !steps.contains(&down) {
        return None;
    }
    // cyclic runs of equal steps, starting where a run starts
    let start = (0..m).find(|&i| steps[i] != steps[(i + m - 1) % m])?;
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for j in 0..m {
        let s = steps[(start + j) % m];
        match runs.last_mut() {
            Some((v, len)) if *v == s => *len += 1,
            _ => runs.push((s, 1)),
        }
    }
    let diagonal = |s: usize| s == up || s == down;
    let r = runs.len();
    let mut cut = false;
    for (i, &(s, len)) in runs.iter().enumerate() {
        if diagonal(s) {
            if len < 2 {
                return None;
            }
        } else {
            // a cut: a single step between diagonals of opposite directions
            let (before, after) = (runs[(i + r - 1) % r].0, runs[(i + 1) % r].0);
            if len != 1 || !diagonal(before) || !diagonal(after) || before == after {
                return None;
            }
            cut = true;
        }
    }
    Some(cut)
}

/// Herringbone or point twill: the ends (a reversing threading) or the
/// picks (a reversing treadling) of a twill reverse direction.
fn reversing_twill(d: &Draft) -> Option<Family> {
    let columns: Vec<Vec<bool>> = (0..d.width).map(|e| d.column(e)).collect();
    let rows: Vec<Vec<bool>> = (0..d.height).map(|p| d.row(p).to_vec()).collect();
    match reversal(&columns).or_else(|| reversal(&rows))? {
        true => Some(Family::Herringbone),
        false => Some(Family::PointTwill),
    }
}

/// Overshot or monk's belt: tabby picks alternating with pattern picks
/// whose weft floats over blocks of at least 3 ends.
fn float_weave(d: &Draft) -> Option<Family> {
    let (w, h) = (d.width, d.height);
    if h < 4 || !h.is_multiple_of(4) || !w.is_multiple_of(2) {
        return None;
    }
    let tabby = |p: usize| (0..w).all(|e| d.cell(e, p) != d.cell((e + 1) % w, p));
    let longest_weft_float = |p: usize| {
        let row = d.row(p);
        if row.iter().all(|&up| !up) {
            return w;
        }
        let start = (0..w).find(|&e| row[e]).unwrap_or(0);
        let (mut best, mut run) = (0, 0);
        for j in 1..=w {
            if row[(start + j) % w] {
                run = 0;
            } else {
                run += 1;
                best = best.max(run);
            }
        }
        best
    };
    for parity in 0..2 {
        let tabby_rows: Vec<usize> = (parity..h).step_by(2).collect();
        let pattern_rows: Vec<usize> = ((1 - parity)..h).step_by(2).collect();
        let alternating = tabby_rows.iter().all(|&p| tabby(p))
            && (0..tabby_rows.len()).all(|i| {
                let next = tabby_rows[(i + 1) % tabby_rows.len()];
                d.cell(0, tabby_rows[i]) != d.cell(0, next)
            });
        if alternating && pattern_rows.iter().all(|&p| longest_weft_float(p) >= 3) {
            let mut kinds: Vec<&[bool]> = pattern_rows.iter().map(|&p| d.row(p)).collect();
            kinds.sort();
            kinds.dedup();
            return Some(if kinds.len() <= 2 {
                Family::MonksBelt
            } else {
                Family::Overshot
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use fabric::Weave;

    /// The pipeline's threshold for taking a real draft (`pipeline.rs`).
    const REAL_SIMILARITY_FOR_TEST: f64 = 0.8;

    fn d(spec: &str) -> Draft {
        fabric::spec::parse_weave(spec).unwrap().draft().unwrap()
    }

    #[test]
    fn similarity_is_one_for_shifts_and_lower_across_families() {
        let t = d("twill 2/2 Z");
        let shifted = Draft::from_fn(4, 4, |e, p| t.warp_up(e as i64 + 1, p as i64 + 2)).unwrap();
        assert!((similarity(&t, &shifted) - 1.0).abs() < 1e-9);
        let s = similarity(&t, &d("plain"));
        assert!(s < 0.5, "twill vs plain {s}");
        // the back (complement) has the same spectrum once the mean is removed
        let sat = d("satin 8/3");
        assert!((similarity(&sat, &sat.complement()) - 1.0).abs() < 1e-9);
        assert!(similarity(&sat, &d("twill 2/2 Z")) < 0.9);
    }

    #[test]
    fn mirrors_are_the_other_direction() {
        // a Z twill read from the other side is the S twill, a sateen of
        // move 2 one of move 3; a plain weave is its own mirror
        assert!(same_up_to_shift(
            &mirror(&d("twill 3/1 Z")),
            &d("twill 3/1 S")
        ));
        assert!(!same_up_to_shift(&d("twill 3/1 Z"), &d("twill 3/1 S")));
        assert!(same_up_to_shift(
            &mirror(&d("sateen 5/2")),
            &d("sateen 5/3")
        ));
        assert!(same_up_to_shift(&mirror(&d("plain")), &d("plain")));
        // the paper's measure tells the directions apart; nearest does not
        assert!(similarity(&d("sateen 5/2"), &d("sateen 5/3")) < 0.5);
        let mut c = Collection::default();
        let wif = |spec: &str| fabric::wif::read_str(&fabric::wif::write(&d(spec)));
        c.add("s53", wif("sateen 5/3"));
        c.add("t22", wif("twill 2/2 Z"));
        assert_eq!(c.mirrors.len(), 2);
        let (r, s) = c.nearest(&d("sateen 5/2")).unwrap();
        // (a 5-end repeat does not divide the 64 grid, so its phase moves
        // the tiling's seam: near 1, not exactly)
        assert!(
            r.mirrored && r.name == "s53" && s > 0.999,
            "{} {} {s}",
            r.name,
            r.mirrored
        );
        // on a tie the draft as filed wins over its mirror
        let (r, _) = c.nearest(&d("twill 2/2 Z")).unwrap();
        assert!(!r.mirrored && r.name == "t22");
    }

    #[test]
    fn classify_the_library() {
        assert_eq!(classify(&d("plain")), Some(Family::Plain));
        assert_eq!(classify(&d("twill 3/1 Z")), Some(Family::Twill));
        assert_eq!(classify(&d("twill 2/2 S")), Some(Family::Twill));
        assert_eq!(classify(&d("satin 8/3")), Some(Family::Satin));
        assert_eq!(classify(&d("sateen 5/2")), Some(Family::Sateen));
        assert_eq!(classify(&d("basket 2")), Some(Family::Basket));
        for rib in [
            "warp rib 2",
            "warp rib 3",
            "weft rib 2",
            "weft rib 4",
            "oxford",
        ] {
            assert_eq!(classify(&d(rib)), Some(Family::Rib), "{rib}");
        }
        // a rib shifted by one pick is still one; a rib of uneven groups is not
        let r = d("warp rib 3");
        let shifted = Draft::from_fn(2, 6, |e, p| r.warp_up(e as i64, p as i64 + 1)).unwrap();
        assert_eq!(classify(&shifted), Some(Family::Rib));
        let uneven = Draft::from_fn(2, 6, |e, p| (e + usize::from(p >= 2)) % 2 == 0).unwrap();
        assert_eq!(classify(&uneven), None);
        assert_eq!(classify(&Weave::Birdseye.draft().unwrap()), None);
    }

    #[test]
    fn classify_reversing_twills_and_float_weaves() {
        // knowledge base: herringbone is reversed with a cut, point twill at a point
        let h = d("herringbone 2/2 period 4");
        assert_eq!(classify(&h), Some(Family::Herringbone));
        assert_eq!(
            classify(&d("herringbone 3/1 period 8")),
            Some(Family::Herringbone)
        );
        assert_eq!(classify(&d("point twill 2/2")), Some(Family::PointTwill));
        assert_eq!(classify(&d("point twill 3/1")), Some(Family::PointTwill));
        // the same weaves turned a quarter (a reversing treadling)
        let turned = |x: &Draft| Draft::from_fn(x.height, x.width, |e, p| x.cell(p, e)).unwrap();
        assert_eq!(classify(&turned(&h)), Some(Family::Herringbone));
        assert_eq!(
            classify(&turned(&d("point twill 2/2"))),
            Some(Family::PointTwill)
        );
        // a herringbone stripe of 2 ends has diagonals of one step: a broken
        // twill pattern, not a herringbone; nor is the broken twill itself
        assert_eq!(classify(&d("herringbone 2/2 period 2")), None);
        assert_eq!(classify(&d("broken twill 2/2")), None);
        // tabby between pattern picks: 4 kinds of pattern pick, or monk's belt's 2
        let o = Weave::Overshot([4, 4, 4, 4]).draft().unwrap();
        assert_eq!(classify(&o), Some(Family::Overshot));
        assert_eq!(
            classify(&Weave::MonksBelt(2).draft().unwrap()),
            Some(Family::MonksBelt)
        );
        // without its tabby picks it is no longer an overshot
        let no_tabby = Draft::from_fn(o.width, o.height / 2, |e, p| o.cell(e, 2 * p)).unwrap();
        assert_ne!(classify(&no_tabby), Some(Family::Overshot));
    }

    #[test]
    fn real_drafts_classify_as_their_threading_and_treadling_say() {
        let c = Collection::embedded();
        let class = |name: &str| {
            c.drafts
                .iter()
                .find(|r| r.name == name)
                .unwrap_or_else(|| panic!("{name} is not in the collection"))
                .family
        };
        // Oelsner figs. 389 and 1525: threading 1234 2143 and 12341234
        // 21432143 on a 2/2 twill tie-up, straight treadling: reversed with a cut
        assert_eq!(class("hw-33976"), Some(Family::Herringbone));
        assert_eq!(class("hw-33582"), Some(Family::Herringbone));
        // Bronson's "No. 5. Herring Bone": straight threading, treadling
        // 1234 3214, a point (the old name for a point twill)
        assert_eq!(class("hw-115"), Some(Family::PointTwill));
        // 2 shafts, threading and treadling 1122 and 111222: 2/2 and 3/3 basket
        assert_eq!(class("hw-13160"), Some(Family::Basket));
        assert_eq!(class("hw-50097"), Some(Family::Basket));
        // 2 shafts, tie-up 1 = 1, 2 = 2: threading 1122 or 111222 with
        // treadling 12 (weft ribs of 2 and 3), threading 12 with treadling
        // 1221 (a warp rib of 2); threading 12 with treadling 1222 1112 ...
        // (groups of 1 and 3) is no regular rib
        assert_eq!(class("hw-22084"), Some(Family::Rib));
        assert_eq!(class("hw-12917"), Some(Family::Rib));
        assert_eq!(class("hw-64253"), Some(Family::Rib));
        assert_eq!(class("hw-12872"), None);
        // one shaft per treadle in the orders 3,6,1,4,7,2,5,8 and 3,1,4,2,5:
        // weft-faced satins of 8 (move 3) and 5 (move 2)
        assert_eq!(class("hw-33136"), Some(Family::Sateen));
        assert_eq!(class("hw-50092"), Some(Family::Sateen));
        // both faces count as one structure
        assert!(c.of_structure(Family::Satin).count() >= 4);
        assert_eq!(
            c.of_structure(Family::Satin).count(),
            c.of_structure(Family::Sateen).count()
        );
    }

    /// `a` is `b` shifted cyclically, or `b` mirrored left to right and
    /// shifted (a file whose ends are numbered from the other side).
    fn same_weave(a: &Draft, b: &Draft) -> bool {
        same_up_to_shift(a, b) || same_up_to_shift(a, &mirror(b))
    }

    #[test]
    fn added_drafts_are_what_their_threading_tieup_and_treadling_weave() {
        use fabric::weaves::loom::drawdown;
        let c = Collection::embedded();
        let real = |name: &str| {
            c.drafts
                .iter()
                .find(|r| r.name == name)
                .unwrap_or_else(|| panic!("{name} is not in the collection"))
        };
        // Dolivo-Dobrovolsky No. 24 (a), as its file writes it (0-based):
        // threading 1234 1234 2143 2143, tie-up 14 34 23 12, straight
        // treadling: a 2/2 twill reversed with a cut every 8 ends
        let threading = [0, 1, 2, 3, 0, 1, 2, 3, 1, 0, 3, 2, 1, 0, 3, 2];
        let tieup = vec![vec![0, 3], vec![2, 3], vec![1, 2], vec![0, 1]];
        let hb = drawdown(&threading, &tieup, &[0, 1, 2, 3]).unwrap();
        let r = real("hw-74248");
        assert!(same_weave(&r.draft, &hb), "{:?}", r.draft);
        assert_eq!(r.family, Some(Family::Herringbone));
        assert_eq!(r.reduction, None);
        // Posselt Plate 16, Figure 1: threading 123214 (up 1,2,3, down
        // 2,1,4: diagonals of 3 meeting in points), tie-up 23 12 14 34,
        // straight treadling: a 2/2 point twill reversed in the threading
        let tieup = vec![vec![1, 2], vec![0, 1], vec![0, 3], vec![2, 3]];
        let pt = drawdown(&[0, 1, 2, 1, 0, 3], &tieup, &[0, 1, 2, 3]).unwrap();
        let r = real("hw-9348");
        assert!(same_weave(&r.draft, &pt), "{:?}", r.draft);
        assert_eq!(r.family, Some(Family::PointTwill));
        // profile drafts: the window the reduction takes, read by hand from
        // each file's [THREADING], and the class its blocks make: 3 or more
        // kinds of pattern pick an overshot, 2 a monk's belt (float_weave)
        for (name, window, blocks, family) in [
            ("hw-80315", "3-6 of 36", [0, 1, 2, 1], Family::Overshot),
            ("hw-80219", "24-27 of 56", [2, 0, 1, 3], Family::Overshot),
            ("hw-80489", "16-19 of 52", [2, 3, 2, 3], Family::MonksBelt),
            ("hw-80497", "7-10 of 68", [1, 1, 0, 1], Family::MonksBelt),
            ("hw-80215", "4-7 of 44", [0, 0, 1, 0], Family::MonksBelt),
            ("hw-80230", "4-7 of 60", [0, 1, 2, 3], Family::Overshot),
            ("hw-80496", "1-4 of 96", [0, 1, 2, 3], Family::Overshot),
        ] {
            let r = real(name);
            let how = r.reduction.as_deref().unwrap_or("");
            assert!(how.contains(&format!("ends {window} ")), "{name}: {how}");
            // each block as 4 ends on its pair (A 1212, B 3232, C 3434,
            // D 1414), 2 pattern picks lifting the other two shafts, tabby
            let pairs = [[0, 1], [2, 1], [2, 3], [0, 3]];
            let th: Vec<usize> = blocks
                .iter()
                .flat_map(|&b| [pairs[b], pairs[b]].concat())
                .collect();
            let lift = |b: usize| (0..4).filter(|s| !pairs[b].contains(s)).collect::<Vec<_>>();
            let mut tie = vec![vec![0, 2], vec![1, 3]];
            let mut tr = Vec::new();
            for &b in &blocks {
                tie.push(lift(b));
                tr.extend([tie.len() - 1, 0, tie.len() - 1, 1]);
            }
            let want = drawdown(&th, &tie, &tr).unwrap();
            assert_eq!(r.draft, want, "{name}");
            assert_eq!(r.family, Some(family), "{name}");
        }
    }

    #[test]
    fn retrieval_triggers_for_each_family() {
        let opts = crate::Options {
            albedo_size: 8,
            ..Default::default()
        };
        let c = Collection::embedded();
        for (prompt, family) in [
            ("traditional white cotton poplin", Family::Plain),
            ("traditional navy wool 2/2 twill", Family::Twill),
            ("traditional ivory silk satin", Family::Satin),
            ("traditional grey wool hopsack", Family::Basket),
            ("traditional charcoal wool herringbone", Family::Herringbone),
            ("traditional red and white monks belt", Family::MonksBelt),
            ("traditional white cotton sateen", Family::Sateen),
            ("traditional cotton point twill", Family::PointTwill),
        ] {
            let g = crate::generate(prompt, &opts);
            assert_eq!(g.family, family, "{prompt}");
            let crate::DraftSource::Collection(name) = &g.draft_source else {
                panic!(
                    "{prompt}: no real draft ({:?}, notes {:?})",
                    g.draft_source, g.notes
                );
            };
            let real = c.drafts.iter().find(|r| &r.name == name).unwrap();
            let structure = real.family.unwrap_or_else(|| panic!("{name} has no class"));
            assert!(
                structure == family || (structure.satin_like() && family.satin_like()),
                "{prompt}: {name} is {structure:?}"
            );
            // the face the prompt asks for: a satin is warp-faced, a sateen weft-faced
            if family == Family::Satin {
                assert!(g.draft.warp_fraction() > 0.5, "{prompt}");
            }
            if family == Family::Sateen {
                assert!(g.draft.warp_fraction() < 0.5, "{prompt}");
                // the real 5-end satins run the other way: taken mirrored
                assert!(
                    g.reasons.iter().any(|r| r.contains(", mirrored")),
                    "{prompt}: {:?}",
                    g.reasons
                );
            }
            assert!(g.rules.is_ok(), "{prompt}");
        }
        // overshot 4,4,4,4 (blocks ABCD) is the profile window ABCD of
        // hw-80230 and hw-80496 (the first name wins the tie); the window
        // CABD of hw-80219 is within the rule's similarity too
        let o = d("overshot 4,4,4,4");
        let (r, s) = c.nearest(&o).unwrap();
        assert_eq!(
            (r.name.as_str(), r.family),
            ("hw-80230", Some(Family::Overshot))
        );
        assert!((s - 1.0).abs() < 1e-9, "{s}");
        let cabd = c.drafts.iter().find(|r| r.name == "hw-80219").unwrap();
        assert!(similarity(&o, &cabd.draft) >= REAL_SIMILARITY_FOR_TEST);
        // overshot: the real drafts are reduced profile windows, none within
        // the similarity the rule asks of the generated overshot 4,2,4,2, so
        // the library draft stays and the note names the nearest
        let g = crate::generate("traditional wool overshot coverlet", &opts);
        assert_eq!(g.family, Family::Overshot);
        assert!(matches!(g.draft_source, crate::DraftSource::Library(_)));
        let (nearest, s) = g.nearest_real.clone().unwrap();
        assert!(s < REAL_SIMILARITY_FOR_TEST, "{nearest} {s}");
        assert!(
            g.notes
                .iter()
                .any(|n| n.contains("a real draft asked for, but the nearest")),
            "{:?}",
            g.notes
        );
    }

    #[test]
    fn embedded_collection_loads() {
        // fabric/data/wif: 43 files, 6 of them `bad-*` (left out);
        // fabric/data/wif-collection: 92 + 3 (the two SOURCES.md files)
        assert_eq!(EMBEDDED.len(), 43 - 6 + 95);
        let c = Collection::embedded();
        assert_eq!(c.drafts.len() + c.skipped.len(), EMBEDDED.len());
        for (name, why) in &c.skipped {
            assert!(
                why.contains("exceeds 16 x 16") || why.contains("breaks the weaving rules"),
                "{name} does not read or draw down: {why}"
            );
        }
        // the structure classes SOURCES.md's rough families lead one to expect
        // (hw-12871 plain, hw-33578 twill, hw-33268 8-end sateen, hwn-16 block)
        for f in [Family::Plain, Family::Twill, Family::Sateen, Family::Basket] {
            assert!(c.of_family(f).next().is_some(), "no {f:?} draft");
        }
        let (best, s) = c.nearest(&d("plain")).unwrap();
        assert_eq!(best.family, Some(Family::Plain));
        assert!((s - 1.0).abs() < 1e-9);
        assert_eq!(
            c.by_name("2202").map(|r| r.name.as_str()),
            Some("hwn-2202_thunderloom")
        );
        assert_eq!(
            c.by_name("12871").map(|r| r.name.as_str()),
            Some("hw-12871")
        );
        assert!(c.by_name("hwn-16").is_some() && c.by_name("HW-12871").is_some());
        assert!(
            c.by_name("color").is_none()
                && c.by_name("two").is_none()
                && c.by_name("thunderloom").is_none()
        );
    }
}
