//! `fabricgen similarity [--wif-dir DIR]`: the draft similarity bench.
//!
//! The paper's draft measure: the cosine similarity of the Fourier magnitude
//! spectra of a generated draft and real drafts of the same family
//! (`fabric_generate::retrieval::similarity`). For each family prompt below,
//! the generated draft is compared with every real draft of the WIF
//! collection that [`classify`](fabric_generate::retrieval::classify) puts
//! in the same structure (best and mean; satin and sateen are one structure,
//! [`Collection::of_structure`]), and, as the baseline, with the real
//! drafts of the other families (mean). Families with no real draft in the
//! collection are listed as such.

use anyhow::{Context, Result};
use clap::Args;
use fabric_generate::{
    self as generate,
    retrieval::{similarity, Collection},
};
use std::path::PathBuf;

/// Arguments of `fabricgen similarity`.
#[derive(Args, Debug)]
pub struct SimilarityArgs {
    /// A folder of WIF files to add to the embedded collection (the real
    /// drafts of `fabric/data/wif/` and `fabric/data/wif-collection/`).
    #[arg(long)]
    pub wif_dir: Option<PathBuf>,
}

/// One prompt per family the collection can hold.
const PROMPTS: &[&str] = &[
    "white cotton poplin",
    "khaki cotton drill",
    "navy wool 2/2 twill",
    "indigo denim",
    "ivory silk satin",
    "white cotton sateen",
    "grey wool hopsack",
    "charcoal wool herringbone",
    "cotton point twill",
    "linen birdseye",
    "wool overshot coverlet",
];

/// Runs the bench.
pub fn run(args: &SimilarityArgs) -> Result<()> {
    let mut c = Collection::embedded();
    if let Some(d) = &args.wif_dir {
        c.add_dir(d)
            .with_context(|| format!("reading the WIF folder {}", d.display()))?;
    }
    c.drafts.sort_by(|a, b| a.name.cmp(&b.name));
    println!(
        "WIF collection: {} drafts within 16 x 16 obeying the rules, {} files skipped",
        c.drafts.len(),
        c.skipped.len()
    );
    for r in &c.drafts {
        println!(
            "  {:<44} {:>2} x {:<2} {}",
            r.name,
            r.draft.width,
            r.draft.height,
            r.family.map_or("(no class)", |f| f.name())
        );
    }
    println!(
        "{:<28} {:<12} {:>5} {:>8} {:>8} {:>9}",
        "prompt", "family", "refs", "best", "mean", "other-fam"
    );
    for p in PROMPTS {
        let g = generate::generate(
            p,
            &generate::Options {
                albedo_size: 8,
                ..Default::default()
            },
        );
        let same: Vec<f64> = c
            .of_structure(g.family)
            .map(|r| similarity(&g.draft, &r.draft))
            .collect();
        let other: Vec<f64> = c
            .drafts
            .iter()
            .filter(|r| !c.of_structure(g.family).any(|s| s.name == r.name))
            .map(|r| similarity(&g.draft, &r.draft))
            .collect();
        let mean = |v: &[f64]| {
            if v.is_empty() {
                f64::NAN
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        };
        if same.is_empty() {
            println!(
                "{:<28} {:<12} {:>5} {:>8} {:>8} {:>9.3}",
                p,
                g.family.name(),
                0,
                "-",
                "-",
                mean(&other)
            );
        } else {
            let best = same.iter().cloned().fold(f64::MIN, f64::max);
            println!(
                "{:<28} {:<12} {:>5} {:>8.3} {:>8.3} {:>9.3}",
                p,
                g.family.name(),
                same.len(),
                best,
                mean(&same),
                mean(&other)
            );
        }
    }
    Ok(())
}
