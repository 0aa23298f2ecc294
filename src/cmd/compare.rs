//! `fabricgen compare A.exr B.exr [--diff DIFF.png]`: metrics of A against
//! the reference B (RMSE, relative MSE, MAE, per-channel mean bias) and an
//! optional false-colour error image.

use anyhow::{bail, Context, Result};
use clap::Args;
use renderer::compare::{compare, error_image};
use renderer::image::Image;
use std::path::PathBuf;

/// Arguments of `fabricgen compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The image under test.
    pub test: PathBuf,
    /// The reference image.
    pub reference: PathBuf,
    /// Write a false-colour map of |A − B| here (PNG).
    #[arg(long)]
    pub diff: Option<PathBuf>,
    /// Error that maps to the top of the colour ramp (default: 4 × MAE).
    #[arg(long)]
    pub scale: Option<f32>,
}

/// Runs `fabricgen compare`.
pub fn run(args: &CompareArgs) -> Result<()> {
    let a = Image::read(&args.test, false)
        .with_context(|| format!("reading {}", args.test.display()))?;
    let b = Image::read(&args.reference, false)
        .with_context(|| format!("reading {}", args.reference.display()))?;
    let Some(m) = compare(&a, &b) else {
        bail!(
            "image sizes differ: {}×{} against {}×{}",
            a.width,
            a.height,
            b.width,
            b.height
        );
    };
    println!("rmse    {:.6e}", m.rmse);
    println!("relmse  {:.6e}", m.relmse);
    println!("mae     {:.6e}", m.mae);
    println!(
        "bias    r {:+.4}%  g {:+.4}%  b {:+.4}%   (±1σ {:.4}% {:.4}% {:.4}%)",
        m.bias[0] * 100.0,
        m.bias[1] * 100.0,
        m.bias[2] * 100.0,
        m.bias_sigma[0] * 100.0,
        m.bias_sigma[1] * 100.0,
        m.bias_sigma[2] * 100.0
    );
    if let Some(diff) = &args.diff {
        let scale = args.scale.unwrap_or((4.0 * m.mae) as f32);
        error_image(&a, &b, scale)
            .write(diff)
            .with_context(|| format!("writing {}", diff.display()))?;
        println!("diff    {} (scale {scale:.4e})", diff.display());
    }
    Ok(())
}
