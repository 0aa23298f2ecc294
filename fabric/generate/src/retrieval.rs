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
//! kept).
//!
//! Similarity (paper, evaluation of the draft generator): both drafts are
//! tiled periodically onto a 64 x 64 grid as +1 (warp up) / -1, the 2-D DFT
//! magnitude is taken with the mean removed, and the two magnitude spectra
//! are compared by cosine similarity. The magnitude spectrum does not change
//! under cyclic shifts, so a draft and any phase of it score 1.
//!
//! Structure classes ([`classify`]) are decided from the matrix alone:
//! plain (checkerboard), satin (one interlacing per row and column, constant
//! move valid by [`fabric::weaves::satin`]'s rule: `1 < m < n-1`,
//! `gcd(m, n) = 1`), twill (each row the previous one cyclically shifted
//! by a constant step coprime to n), basket (2a x 2a blocks), else none.

use crate::family::Family;
use fabric::rules::{check_with, minimal_repeat, Limits};
use fabric::weaves::loom::gcd;
use fabric::weaves::satin;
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
}

/// The collection.
#[derive(Clone, Debug, Default)]
pub struct Collection {
    /// Drafts that qualified.
    pub drafts: Vec<RealDraft>,
    /// Files skipped, with the reason.
    pub skipped: Vec<(String, String)>,
}

impl Collection {
    /// The embedded collection (built once per process, then cloned).
    pub fn embedded() -> Self {
        static BUILT: std::sync::OnceLock<Collection> = std::sync::OnceLock::new();
        BUILT
            .get_or_init(|| {
                let mut c = Self::default();
                for (name, bytes) in EMBEDDED {
                    c.add(
                        name,
                        fabric::wif::read_bytes(bytes).and_then(|w| w.drawdown()),
                    );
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
            self.add(&name, fabric::wif::read_draft(&p));
        }
        Ok(())
    }

    fn add(&mut self, name: &str, d: Result<Draft, fabric::WifError>) {
        let d = match d {
            Ok(d) => d,
            Err(e) => {
                self.skipped.push((name.into(), e.to_string()));
                return;
            }
        };
        let d = d.reduce_to_repeat();
        if d.width > 16 || d.height > 16 {
            self.skipped.push((
                name.into(),
                format!("repeat {} x {} exceeds 16 x 16", d.width, d.height),
            ));
            return;
        }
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
        self.drafts.push(RealDraft {
            name: name.into(),
            spectrum: spectrum(&d),
            draft: d,
            family,
        });
    }

    /// The most similar real draft to `d`, with its similarity.
    pub fn nearest(&self, d: &Draft) -> Option<(&RealDraft, f64)> {
        let s = spectrum(d);
        self.drafts
            .iter()
            .map(|r| (r, cosine(&s, &r.spectrum)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then_with(|| b.0.name.cmp(&a.0.name)))
    }

    /// Real drafts of a family.
    pub fn of_family(&self, f: Family) -> impl Iterator<Item = &RealDraft> {
        self.drafts.iter().filter(move |r| r.family == Some(f))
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
    // basket: 2a x 2a blocks of a plain weave
    if w == h && w >= 4 && w % 2 == 0 {
        let a = w / 2;
        let phase = d.cell(0, 0);
        if (0..w).all(|p| (0..w).all(|e| d.cell(e, p) == (((p / a + e / a) % 2 == 0) == phase))) {
            return Some(Family::Basket);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use fabric::Weave;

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
    fn classify_the_library() {
        assert_eq!(classify(&d("plain")), Some(Family::Plain));
        assert_eq!(classify(&d("twill 3/1 Z")), Some(Family::Twill));
        assert_eq!(classify(&d("twill 2/2 S")), Some(Family::Twill));
        assert_eq!(classify(&d("satin 8/3")), Some(Family::Satin));
        assert_eq!(classify(&d("sateen 5/2")), Some(Family::Sateen));
        assert_eq!(classify(&d("basket 2")), Some(Family::Basket));
        assert_eq!(classify(&Weave::Birdseye.draft().unwrap()), None);
    }

    #[test]
    fn embedded_collection_loads() {
        // fabric/data/wif: 43 files, 6 of them `bad-*` (left out);
        // fabric/data/wif-collection: 77 + 3 (the two SOURCES.md files)
        assert_eq!(EMBEDDED.len(), 43 - 6 + 80);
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
