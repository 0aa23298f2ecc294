//! `fabricgen similarity [--wif-dir DIR]`: the draft similarity bench.
//!
//! The paper's draft measure: the cosine similarity of the Fourier magnitude
//! spectra of a generated draft and real drafts of the same family
//! (`fabric_generate::retrieval::similarity`). The bench prints three
//! tables:
//!
//! 1. the collection: each real draft with its size, its structure class
//!    ([`classify`](fabric_generate::retrieval::classify)) and, for a
//!    reduced draft, how it was reduced
//!    ([`RealDraft::reduction`](fabric_generate::retrieval::RealDraft));
//! 2. the number of real drafts per family, for every family the generator
//!    names;
//! 3. for one prompt per family: the generated weave, its family, the
//!    number of real drafts of that structure (satin and sateen are one,
//!    [`Collection::of_structure`]), the best (with its name) and the mean
//!    similarity to them, the mean to the real drafts of the other
//!    families (the baseline), and what retrieval does for the same prompt
//!    with the word `traditional` in front (the real draft that replaces the
//!    generated one, its similarity, and whether it was taken mirrored,
//!    [`Collection::mirrors`]; or `-`). Each real draft scores the paper's
//!    measure as filed or mirrored left to right, whichever is higher, as
//!    retrieval does (a 5/2 sateen against a real 5/3 one: 0.157 as filed,
//!    1.000 mirrored). A family with no real draft prints `-`.

use anyhow::{Context, Result};
use clap::Args;
use fabric_generate::{
    self as generate,
    retrieval::{mirror, similarity, Collection},
    DraftSource, Family,
};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `fabricgen similarity`.
#[derive(Args, Debug)]
pub struct SimilarityArgs {
    /// A folder of WIF files to add to the embedded collection (the real
    /// drafts of `fabric/data/wif/` and `fabric/data/wif-collection/`).
    #[arg(long)]
    pub wif_dir: Option<PathBuf>,
}

/// One prompt per family, in [`Family::all`] order (two for twill).
const PROMPTS: &[&str] = &[
    "white cotton poplin",
    "grey wool hopsack",
    "blue cotton oxford",
    "cotton warp rib",
    "navy wool 2/2 twill",
    "khaki cotton drill",
    "cotton broken twill",
    "charcoal wool herringbone",
    "cotton point twill",
    "linen birdseye",
    "ivory silk satin",
    "white cotton sateen",
    "cotton waffle",
    "linen huck",
    "black and white houndstooth",
    "wool crepe",
    "wool overshot coverlet",
    "red and white monks belt",
    "linen damask",
];

/// The similarity of a generated draft to a real one, as filed or mirrored
/// left to right, whichever is higher (the file's end numbering, not the
/// cloth, decides which way a twill or a satin runs; retrieval does the
/// same, `Collection::mirrors`).
fn score(g: &fabric::Draft, r: &fabric::Draft) -> f64 {
    similarity(g, r).max(similarity(g, &mirror(r)))
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Runs the bench.
pub fn run(args: &SimilarityArgs) -> Result<()> {
    let mut c = Collection::embedded();
    if let Some(d) = &args.wif_dir {
        c.add_dir(d)
            .with_context(|| format!("reading the WIF folder {}", d.display()))?;
    }
    c.drafts.sort_by(|a, b| a.name.cmp(&b.name));
    let mut out = String::new();
    writeln!(
        out,
        "WIF collection: {} drafts within 16 x 16 obeying the rules ({} of them reduced), {} files skipped",
        c.drafts.len(),
        c.drafts.iter().filter(|r| r.reduction.is_some()).count(),
        c.skipped.len()
    )?;
    for r in &c.drafts {
        writeln!(
            out,
            "  {:<44} {:>2} x {:<2} {:<12} {}",
            r.name,
            r.draft.width,
            r.draft.height,
            r.family.map_or("(no class)", |f| f.name()),
            r.reduction.as_deref().unwrap_or("")
        )?;
    }
    writeln!(out, "real drafts per family:")?;
    for &f in Family::all() {
        writeln!(out, "  {:<12} {:>3}", f.name(), c.of_family(f).count())?;
    }
    let opts = generate::Options {
        albedo_size: 8,
        collection: Some(c.clone()),
        ..Default::default()
    };
    writeln!(
        out,
        "{:<28} {:<24} {:<12} {:>4} {:>6} {:<22} {:>6} {:>9}  retrieved (`traditional ...`)",
        "prompt", "generated", "family", "refs", "best", "(name)", "mean", "other-fam"
    )?;
    for p in PROMPTS {
        let g = generate::generate(p, &opts);
        let weave = match &g.draft_source {
            DraftSource::Library(w) => w.to_string(),
            s => s.to_string(),
        };
        let same: Vec<(&str, f64)> = c
            .of_structure(g.family)
            .map(|r| (r.name.as_str(), score(&g.draft, &r.draft)))
            .collect();
        let other: Vec<f64> = c
            .drafts
            .iter()
            .filter(|r| !c.of_structure(g.family).any(|s| s.name == r.name))
            .map(|r| score(&g.draft, &r.draft))
            .collect();
        let t = generate::generate(&format!("traditional {p}"), &opts);
        let retrieved = match &t.draft_source {
            DraftSource::Collection(name) => format!(
                "{name} ({}{})",
                t.nearest_real
                    .as_ref()
                    .map_or(String::new(), |(_, s)| format!("{s:.3}")),
                if t.reasons.iter().any(|r| r.contains(", mirrored")) {
                    ", mirrored"
                } else {
                    ""
                }
            ),
            _ => "-".into(),
        };
        let (best, name, avg) = match same
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1).then_with(|| b.0.cmp(a.0)))
        {
            Some(&(n, b)) => (
                format!("{b:.3}"),
                n.to_string(),
                format!("{:.3}", mean(&same.iter().map(|s| s.1).collect::<Vec<_>>())),
            ),
            None => ("-".into(), String::new(), "-".into()),
        };
        writeln!(
            out,
            "{:<28} {:<24} {:<12} {:>4} {:>6} {:<22} {:>6} {:>9.3}  {retrieved}",
            p,
            weave,
            g.family.name(),
            same.len(),
            best,
            name,
            avg,
            mean(&other)
        )?;
    }
    // a closed pipe (`| head`) is not an error
    match std::io::Write::write_all(&mut std::io::stdout().lock(), out.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}
