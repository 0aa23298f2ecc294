//! `fabricgen merge PARTS... -o OUT.exr|OUT.png`
//!
//! Combines the parts of a split render (`render --pass`, `--tile`,
//! `--crop`, in any mixture) into the finished image: the parts must be of
//! one render (same scene identity, sampler, sample count and seed), each
//! complete, and together hold each pixel's samples `0..spp` exactly once
//! (`renderer::merge`); otherwise nothing is written and the error says
//! which file or which pixels and samples are at fault. The EXR written is
//! byte for byte the one a single `render` of the same scene and options
//! writes. OUT may not be one of the parts.

use anyhow::{bail, Context, Result};
use clap::Args;
use renderer::merge::{self, Part};
use renderer::render_file::{self, Contents};
use std::path::PathBuf;

/// Arguments of `fabricgen merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The parts (EXR files written by render --pass/--tile/--crop).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// The merged image (.exr linear float, .png sRGB 8-bit).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Print nothing but errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Runs `fabricgen merge`.
pub fn run(args: &MergeArgs) -> Result<()> {
    let inputs: Vec<super::outputs::Named> =
        args.parts.iter().map(|p| ("a part", p.as_path())).collect();
    super::outputs::refuse_overwrite(&inputs, &[("the merged image", args.output.as_path())])?;
    match args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
    {
        Some(e) if e == "exr" || e == "png" => {}
        _ => bail!(
            "output {}: expected a .exr or .png file name",
            args.output.display()
        ),
    }
    let files = args
        .parts
        .iter()
        .map(|p| render_file::read(p).map_err(anyhow::Error::from))
        .collect::<Result<Vec<_>>>()?;
    let names: Vec<String> = args.parts.iter().map(|p| p.display().to_string()).collect();
    let mut parts = Vec::new();
    for (f, name) in files.iter().zip(&names) {
        match &f.contents {
            Contents::Part(part, state) => parts.push(Part {
                name: name.clone(),
                part,
                state,
            }),
            Contents::Image(_) => bail!(
                "{name} is a finished image, not a part: it holds no sums (parts come from render --pass, --tile or --crop)"
            ),
        }
    }
    let infos: Vec<_> = files
        .iter()
        .zip(&names)
        .map(|(f, n)| (n.as_str(), &f.info, f.crop))
        .collect();
    let (info, crop) = merge::same_render(&infos)?;
    let sums = merge::merge(crop, info.spp, &parts)?;
    let image = merge::develop(crop, &sums);
    let is_exr = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("exr"));
    if is_exr {
        render_file::write_image(&args.output, &image, info)?;
    } else {
        image
            .write(&args.output)
            .with_context(|| format!("writing {}", args.output.display()))?;
    }
    if !args.quiet {
        eprintln!(
            "merged {} parts ({}×{}, {} spp, {}, seed {}, {}) into {}",
            parts.len(),
            crop.0,
            crop.1,
            info.spp,
            render_file::sampler_text(info.sampler),
            info.seed,
            info.identity,
            args.output.display()
        );
    }
    Ok(())
}
