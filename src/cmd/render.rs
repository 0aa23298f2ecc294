//! `fabricgen render SCENE.xml [-o OUT.exr|OUT.png] [-D name=value]... [-s SENSOR] [--spp N] [--sampler NAME] [-t THREADS] [--seed S]`
//!
//! Mitsuba's command-line conventions: `-D` overrides a `<default>` of the
//! scene; `-s`/`--sensor N` renders the scene's sensor N, counted from 0 in
//! file order (default 0, as `mitsuba -s N`); without `-o` the image is
//! written next to the scene as `<scene>.exr`. The output may not be the
//! scene or any file the scene reads (see [`super::outputs`]). The output type follows the extension: EXR is linear
//! float RGB, PNG is sRGB-encoded 8-bit. `--sampler` replaces the scene's
//! sampler (`independent`, `stratified`, `multijitter`, `ldsampler` or our
//! `zsobol`; the jittered ones jitter); the sample count is rounded as that
//! sampler requires, with a warning.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use renderer::sampler::SamplerKind;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Arguments of `fabricgen render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The Mitsuba 3 XML scene.
    pub scene: PathBuf,
    /// Output image (.exr linear float, .png sRGB 8-bit).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Override a scene `<default>`: `-D spp=64`.
    #[arg(short = 'D', value_name = "NAME=VALUE")]
    pub defines: Vec<String>,
    /// The sensor to render: its index among the scene's sensors in file order.
    #[arg(short = 's', long, default_value_t = 0)]
    pub sensor: usize,
    /// Samples per pixel (overrides the scene's sampler; 1 to 2^24, as `sample_count`).
    #[arg(long, value_parser = parse_spp)]
    pub spp: Option<u32>,
    /// Sampler (overrides the scene's): independent, stratified, multijitter, ldsampler, zsobol.
    #[arg(long, value_parser = parse_sampler)]
    pub sampler: Option<SamplerKind>,
    /// Worker threads (default: all cores).
    #[arg(short, long)]
    pub threads: Option<usize>,
    /// Sampler seed (overrides the scene's sampler).
    #[arg(long)]
    pub seed: Option<u64>,
    /// No progress bar or statistics.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Parses `--spp`: 1 to 2²⁴ ([`renderer::limits::MAX_SPP`], Mitsuba's cap
/// on `sample_count`).
pub fn parse_spp(s: &str) -> Result<u32, String> {
    match s.trim().parse::<u64>() {
        Ok(n) if (1..=renderer::limits::MAX_SPP).contains(&n) => Ok(n as u32),
        _ => Err(format!(
            "expected a sample count from 1 to {}, found {s:?}",
            renderer::limits::MAX_SPP
        )),
    }
}

/// Parses a `--sampler` name.
pub fn parse_sampler(name: &str) -> Result<SamplerKind, String> {
    SamplerKind::from_name(name).ok_or_else(|| {
        format!(
            "unknown sampler {name:?}; expected one of {}",
            SamplerKind::NAMES.join(", ")
        )
    })
}

/// Parses `-D name=value` pairs.
pub fn parse_defines(defines: &[String]) -> Result<Vec<(String, String)>> {
    defines
        .iter()
        .map(|d| match d.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() => Ok((k.trim().to_string(), v.to_string())),
            _ => bail!("-D expects NAME=VALUE, got {d:?}"),
        })
        .collect()
}

/// Fails when `output` is the scene or a file the scene reads.
fn refuse_overwriting_inputs(
    scene: &std::path::Path,
    defines: &[(String, String)],
    output: &std::path::Path,
) -> Result<()> {
    let opts = renderer::xml::LoadOptions {
        defines: defines.to_vec(),
    };
    let inputs = renderer::xml::load_file(scene, &opts)?.input_files();
    let named: Vec<super::outputs::Named> = inputs
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let what = if i == 0 {
                "the scene"
            } else {
                "a file the scene reads"
            };
            (what, p.as_path())
        })
        .collect();
    super::outputs::refuse_overwrite(&named, &[("the output image", output)])
}

/// Runs `fabricgen render`.
pub fn run(args: &RenderArgs) -> Result<()> {
    let defines = parse_defines(&args.defines)?;
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| args.scene.with_extension("exr"));
    match output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
    {
        Some(e) if e == "exr" || e == "png" => {}
        _ => bail!(
            "output {}: expected a .exr or .png file name",
            output.display()
        ),
    }
    if args.spp == Some(0) {
        bail!("--spp must be at least 1");
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .context("creating the thread pool")?;
    refuse_overwriting_inputs(&args.scene, &defines, &output)?;
    // Scene errors name their file, line and column themselves.
    let loaded = renderer::loader::load_scene_sensor(&args.scene, &defines, args.sensor)?;
    for w in &loaded.warnings {
        eprintln!("{w}");
    }
    let scene = &loaded.scene;
    let kind = args.sampler.unwrap_or(scene.sampler.kind);
    let asked = args.spp.unwrap_or(scene.sampler.spp);
    let spp = kind.sample_count(asked);
    if spp != asked {
        eprintln!(
            "warning: the {} sampler needs another sample count: {asked} rounded to {spp}",
            kind.name()
        );
    }
    let seed = args.seed.unwrap_or(scene.sampler.seed);
    let (cw, ch) = scene.film.crop_size;
    let total = cw as u64 * ch as u64 * spp as u64;
    if !args.quiet {
        eprintln!(
            "loaded {} shapes ({} triangles) in {:.1} ms, BVH built in {:.1} ms; rendering {}×{} at {} spp ({}) on {} threads",
            loaded.stats.shapes,
            loaded.stats.triangles,
            loaded.stats.load_time.as_secs_f64() * 1e3,
            loaded.stats.bvh_build_time.as_secs_f64() * 1e3,
            cw,
            ch,
            spp,
            kind.name(),
            pool.current_num_threads()
        );
    }
    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(total)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {percent:>3}% {msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let start = Instant::now();
    let done = AtomicU64::new(0);
    let progress = |n: u64| {
        let d = done.fetch_add(n, Ordering::Relaxed) + n;
        let rate = d as f64 / start.elapsed().as_secs_f64().max(1e-9);
        bar.set_position(d);
        bar.set_message(format!("{:.2} Msamples/s", rate / 1e6));
    };
    let image = pool.install(|| renderer::render::render_with(scene, kind, spp, seed, &progress));
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    if image.pixels.iter().any(|p| !p.is_finite()) {
        bail!("the render produced non-finite pixels; nothing written");
    }
    image
        .write(&output)
        .with_context(|| format!("writing {}", output.display()))?;
    if !args.quiet {
        eprintln!(
            "rendered in {secs:.3} s ({:.2} Msamples/s), wrote {}",
            total as f64 / secs / 1e6,
            output.display()
        );
    }
    Ok(())
}
