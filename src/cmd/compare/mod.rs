//! `fabricgen compare`: does our renderer agree with Mitsuba 3, or one image
//! with another?
//!
//! ```text
//! fabricgen compare SCENE.xml --mitsuba [--spp N] [-D name=value]... [--sensor N] [-o REPORT_DIR]
//!           [--mitsuba-python PY] [--mitsuba-variant V] [--mitsuba-scene M.xml] [--seed S] [-t THREADS]
//! fabricgen compare A.exr B.exr [--test2 A2.exr] [--ref2 B2.exr] [-o REPORT_DIR] [--diff DIFF.png] [--scale E]
//! common: [--alpha A] [--tolerance T] [--max-error-ratio R] [-q]
//! ```
//!
//! **Scene mode** renders `SCENE.xml` with our renderer and with Mitsuba 3
//! ([`mitsuba`] says how it is found) at the same spp (`--spp`, else the
//! scene's), twice each with independent seeds (`S` and `S + 1`, `--seed`,
//! default 0), and prints the verdict of the consistency test
//! (`renderer::compare::consistency`): **consistent** or **differs**, the
//! per-channel bias with its standard error, the error ratio at equal spp,
//! the regions that differ significantly, and both renderers' times side by
//! side. `--mitsuba-scene` gives Mitsuba another file (for scenes that use
//! our own plugins, e.g. `reference/spongecake_volpath/mitsuba_scene.xml`).
//!
//! **Image mode** prints RMSE, relative MSE, MAE and the per-channel bias of
//! A against the reference B. With `--test2` (a second render of A's scene
//! with another seed) it also gives the verdict, B taken as exact unless
//! `--ref2` gives a second render of B too (then both pairs must be at one
//! spp for the error ratio to be "at equal spp").
//!
//! `-o DIR` writes the report folder ([`report`]): both images (EXR, PNG),
//! the map of significant differences, `report.json` and `index.html`.
//! Exit code: 0 consistent (or no verdict asked for), 2 differs, 1 an error
//! (an unreadable file, sizes that differ, a NaN or infinite pixel).

pub mod mitsuba;
pub mod report;

use super::outputs::{refuse_overwrite, Named};
use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use renderer::compare::{compare, error_image, test_consistency, Consistency, Criterion, Side};
use renderer::image::Image;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Arguments of `fabricgen compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// `SCENE.xml` (with --mitsuba), or the image under test and the reference image.
    #[arg(num_args = 1..=2, required = true, value_name = "SCENE.xml | A.exr B.exr")]
    pub inputs: Vec<PathBuf>,
    /// Render the scene with our renderer and with Mitsuba 3 and compare.
    #[arg(long)]
    pub mitsuba: bool,
    /// The Python interpreter that has Mitsuba (else $FABRICGEN_MITSUBA_PYTHON, the `mitsuba` command's, .venv, python3).
    #[arg(long, value_name = "PYTHON")]
    pub mitsuba_python: Option<PathBuf>,
    /// Mitsuba variant (default: the fastest RGB one that runs: cuda_ad_rgb, llvm_ad_rgb, scalar_rgb).
    #[arg(long, value_name = "VARIANT")]
    pub mitsuba_variant: Option<String>,
    /// The scene file Mitsuba renders instead of SCENE.xml.
    #[arg(long, value_name = "M.xml")]
    pub mitsuba_scene: Option<PathBuf>,
    /// Samples per pixel of every render (default: the scene's).
    #[arg(long)]
    pub spp: Option<u32>,
    /// Override a scene `<default>` (both renderers): `-D res=64`.
    #[arg(short = 'D', value_name = "NAME=VALUE")]
    pub defines: Vec<String>,
    /// The sensor to render, 0-based in file order (as `mitsuba -s N`).
    #[arg(short, long, default_value_t = 0)]
    pub sensor: usize,
    /// First seed; the second render of each renderer uses seed + 1.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Render threads for both renderers (default: all cores).
    #[arg(short, long)]
    pub threads: Option<usize>,
    /// A second render of A's scene with another seed: gives the verdict.
    #[arg(long, value_name = "A2.exr")]
    pub test2: Option<PathBuf>,
    /// A second render of B's scene with another seed (else B is taken as exact).
    #[arg(long, value_name = "B2.exr", requires = "test2")]
    pub ref2: Option<PathBuf>,
    /// Write the report folder (images, significance map, index.html) here.
    #[arg(short, long, value_name = "REPORT_DIR")]
    pub output: Option<PathBuf>,
    /// Write a false-colour map of |A − B| here (PNG; image mode).
    #[arg(long)]
    pub diff: Option<PathBuf>,
    /// Error that maps to the top of the --diff colour ramp (default: 4 × MAE).
    #[arg(long)]
    pub scale: Option<f32>,
    /// Family-wise false-alarm probability of the verdict.
    #[arg(long, default_value_t = Criterion::default().alpha)]
    pub alpha: f64,
    /// Relative difference accepted even when significant.
    #[arg(long, default_value_t = Criterion::default().tolerance)]
    pub tolerance: f64,
    /// Largest error ratio at equal spp still called consistent.
    #[arg(long, default_value_t = Criterion::default().max_error_ratio)]
    pub max_error_ratio: f64,
    /// No progress bars.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Exit code of a "differs" verdict.
pub const DIFFERS: u8 = 2;

/// Runs `fabricgen compare`.
pub fn run(args: &CompareArgs) -> Result<ExitCode> {
    if !(args.alpha > 0.0 && args.alpha < 1.0) {
        bail!("--alpha must be in (0, 1), got {}", args.alpha);
    }
    if !(args.tolerance >= 0.0) || !(args.max_error_ratio > 0.0) {
        bail!("--tolerance must be ≥ 0 and --max-error-ratio > 0");
    }
    let criterion = Criterion {
        alpha: args.alpha,
        tolerance: args.tolerance,
        max_error_ratio: args.max_error_ratio,
        ..Criterion::default()
    };
    let is_scene = args.inputs[0]
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"));
    if is_scene || args.mitsuba {
        if !args.mitsuba {
            bail!(
                "{} is a scene: add --mitsuba to render and compare it with Mitsuba 3",
                args.inputs[0].display()
            );
        }
        if args.inputs.len() != 1 || !is_scene {
            bail!("--mitsuba takes one scene file (SCENE.xml)");
        }
        if args.test2.is_some() || args.diff.is_some() {
            bail!("--test2, --ref2 and --diff belong to image mode (A.exr B.exr)");
        }
        scene_mode(args, &criterion)
    } else {
        if args.inputs.len() != 2 {
            bail!("expected two images (A.exr B.exr) or a scene with --mitsuba");
        }
        image_mode(args, &criterion)
    }
}

/// Reads an image and rejects NaN or infinite pixels, naming the file.
fn read_image(path: &Path) -> Result<Image> {
    let img = Image::read(path, false).with_context(|| format!("reading {}", path.display()))?;
    if let Some(i) = img.pixels.iter().position(|p| !p.is_finite()) {
        bail!(
            "{}: pixel ({}, {}) is {} (NaN or infinite): nothing to compare",
            path.display(),
            i as u32 % img.width,
            i as u32 / img.width,
            img.pixels[i]
        );
    }
    Ok(img)
}

fn check_size(a: &Image, b: &Image, pa: &Path, pb: &Path) -> Result<()> {
    if a.width != b.width || a.height != b.height {
        bail!(
            "image sizes differ: {} is {}×{}, {} is {}×{}",
            pa.display(),
            a.width,
            a.height,
            pb.display(),
            b.width,
            b.height
        );
    }
    Ok(())
}

fn image_mode(args: &CompareArgs, criterion: &Criterion) -> Result<ExitCode> {
    let (pa, pb) = (&args.inputs[0], &args.inputs[1]);
    let a = read_image(pa)?;
    let b = read_image(pb)?;
    check_size(&a, &b, pa, pb)?;
    if let Some(dir) = &args.output {
        report::refuse(dir, ["test", "reference"], &image_inputs(args))?;
    }
    let a2 = args.test2.as_deref().map(read_image).transpose()?;
    let b2 = args.ref2.as_deref().map(read_image).transpose()?;
    if let (Some(img), Some(p)) = (&a2, &args.test2) {
        check_size(&a, img, pa, p)?;
    }
    if let (Some(img), Some(p)) = (&b2, &args.ref2) {
        check_size(&a, img, pa, p)?;
    }
    let m = compare(&a, &b).context("empty images")?;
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
        refuse_overwrite(&image_inputs(args), &[("--diff", diff.as_path())])?;
        error_image(&a, &b, scale)
            .write(diff)
            .with_context(|| format!("writing {}", diff.display()))?;
        println!("diff    {} (scale {scale:.4e})", diff.display());
    }
    let Some(a2) = &a2 else {
        if args.output.is_some() {
            bail!("-o needs a verdict: give --test2 (a second render of A with another seed)");
        }
        return Ok(ExitCode::SUCCESS);
    };
    let test = Side::pair(&a, a2, 1.0);
    let reference = match &b2 {
        Some(b2) => Side::pair(&b, b2, 1.0),
        None => Side::Exact(&b),
    };
    let result = test_consistency(test, reference, criterion)?;
    print_verdict(&result, if b2.is_some() { "the reference" } else { "B" });
    if let Some(dir) = &args.output {
        let inputs = image_inputs(args);
        let (ma, mb) = (test.mean_image(), reference.mean_image());
        let page = report::write(
            dir,
            &report::Report {
                title: command_line(),
                labels: ["test", "reference"],
                images: [&ma, &mb],
                result: &result,
                timings: Vec::new(),
                spp: None,
            },
            &inputs,
        )?;
        println!("report   {}", page.display());
    }
    Ok(exit_code(&result))
}

/// The images of image mode, named for error messages.
fn image_inputs(args: &CompareArgs) -> Vec<Named<'_>> {
    let mut out: Vec<Named> = vec![("A", &args.inputs[0]), ("B", &args.inputs[1])];
    if let Some(p) = &args.test2 {
        out.push(("--test2", p));
    }
    if let Some(p) = &args.ref2 {
        out.push(("--ref2", p));
    }
    out
}

/// The scene files (and every file they read) of scene mode.
fn scene_inputs(args: &CompareArgs, defines: &[(String, String)]) -> Result<Vec<PathBuf>> {
    let opts = renderer::xml::LoadOptions {
        defines: defines.to_vec(),
    };
    let mut out = renderer::xml::load_file(&args.inputs[0], &opts)?.input_files();
    if let Some(m) = &args.mitsuba_scene {
        // Mitsuba's file may use plugins we lack; its own path is an input regardless.
        match renderer::xml::load_file(m, &opts) {
            Ok(x) => out.extend(x.input_files()),
            Err(_) => out.push(m.clone()),
        }
    }
    Ok(out)
}

fn exit_code(c: &Consistency) -> ExitCode {
    if c.consistent() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(DIFFERS)
    }
}

fn command_line() -> String {
    std::env::args().collect::<Vec<_>>().join(" ")
}

/// Prints the verdict and its figures.
fn print_verdict(c: &Consistency, reference: &str) {
    let names = ["r", "g", "b"];
    println!(
        "verdict  {}",
        if c.consistent() {
            "consistent"
        } else {
            "DIFFERS"
        }
    );
    for r in c.reasons() {
        println!("         - {r}");
    }
    let b = &c.bias.channels;
    println!(
        "bias     {}   (against {reference})",
        (0..3)
            .map(|i| format!(
                "{} {:+.3}% ± {:.3}%",
                names[i],
                b[i].relative() * 100.0,
                b[i].relative_sigma() * 100.0
            ))
            .collect::<Vec<_>>()
            .join("  ")
    );
    if let Some(e) = c.error_ratio {
        println!(
            "error    {:.3} ± {:.1}% of {reference}'s at equal spp (bound {:.2})",
            e.ratio,
            e.log_sigma * 100.0,
            c.criterion.max_error_ratio
        );
    }
    println!(
        "tests    {} over blocks of {} px; family p {:.3e} (α {:.0e}); noise correlation ×{:.2}",
        c.tests,
        c.levels
            .iter()
            .map(|l| l.scale.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        c.p_family,
        c.criterion.alpha,
        c.correlation_inflation
    );
    if c.significant.is_empty() {
        println!("regions  none differs significantly");
    }
    for blk in c.significant.iter().take(10) {
        let k = blk.strongest();
        let t = &blk.channels[k];
        println!(
            "region   ({}, {}) {}×{}  {} {:+.2}%  z {:.1}  adjusted p {:.1e}",
            blk.x,
            blk.y,
            blk.w,
            blk.h,
            names[k],
            t.relative() * 100.0,
            t.z,
            t.p_adjusted
        );
    }
    if c.significant.len() > 10 {
        println!("         … and {} more", c.significant.len() - 10);
    }
}

/// Renders with our renderer once per seed; returns the images and times.
fn render_ours(
    scene: &renderer::scene::Scene,
    spp: u32,
    seeds: &[u64],
    threads: Option<usize>,
    quiet: bool,
) -> Result<(Vec<Image>, Vec<f64>)> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .context("creating the thread pool")?;
    let (cw, ch) = scene.film.crop_size;
    let per = cw as u64 * ch as u64 * spp as u64;
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(per * seeds.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("ours     {bar:40} {percent:>3}% eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let done = AtomicU64::new(0);
    let progress = |n: u64| {
        bar.set_position(done.fetch_add(n, Ordering::Relaxed) + n);
    };
    let mut images = Vec::new();
    let mut times = Vec::new();
    for &seed in seeds {
        let start = Instant::now();
        let img = pool.install(|| renderer::render::render(scene, spp, seed, &progress));
        times.push(start.elapsed().as_secs_f64());
        if let Some(i) = img.pixels.iter().position(|p| !p.is_finite()) {
            bail!(
                "our render (seed {seed}) has a non-finite pixel at ({}, {})",
                i as u32 % img.width,
                i as u32 / img.width
            );
        }
        images.push(img);
    }
    bar.finish_and_clear();
    Ok((images, times))
}

fn scene_mode(args: &CompareArgs, criterion: &Criterion) -> Result<ExitCode> {
    let scene_path = &args.inputs[0];
    let defines = crate::cmd::render::parse_defines(&args.defines)?;
    if args.spp == Some(0) {
        bail!("--spp must be at least 1");
    }
    let loaded = renderer::loader::load_scene_sensor(scene_path, &defines, args.sensor)?;
    if let Some(dir) = &args.output {
        let files = scene_inputs(args, &defines)?;
        let inputs: Vec<Named> = files
            .iter()
            .map(|p| ("a file the scene reads", p.as_path()))
            .collect();
        report::refuse(dir, ["ours", "mitsuba"], &inputs)?;
    }
    for w in &loaded.warnings {
        eprintln!("{w}");
    }
    let scene = &loaded.scene;
    let kind = scene.sampler.kind;
    let spp = kind.sample_count(args.spp.unwrap_or(scene.sampler.spp));
    let mitsuba = mitsuba::find(args.mitsuba_python.as_deref())?;
    let seeds = [args.seed, args.seed + 1];
    let (cw, ch) = scene.film.crop_size;
    if !args.quiet {
        eprintln!(
            "rendering {}×{} at {spp} spp ({}), seeds {} and {}: ours, then Mitsuba {} ({})",
            cw,
            ch,
            kind.name(),
            seeds[0],
            seeds[1],
            mitsuba.version,
            mitsuba.python.display()
        );
    }
    let (ours, our_times) = render_ours(scene, spp, &seeds, args.threads, args.quiet)?;

    let tmp = std::env::temp_dir().join(format!("fabricgen-compare-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
    let outputs: Vec<PathBuf> = seeds
        .iter()
        .map(|s| tmp.join(format!("mitsuba_seed{s}.exr")))
        .collect();
    let mitsuba_scene = args.mitsuba_scene.as_deref().unwrap_or(scene_path);
    let spinner = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new_spinner()
    };
    spinner.set_message("Mitsuba rendering");
    spinner.enable_steady_tick(std::time::Duration::from_millis(200));
    let run = mitsuba.render(&mitsuba::Request {
        scene: mitsuba_scene,
        defines: &defines,
        spp,
        seeds: &seeds,
        sensor: args.sensor,
        variant: args.mitsuba_variant.as_deref(),
        threads: args.threads,
        outputs: &outputs,
    });
    spinner.finish_and_clear();
    let read: Result<Vec<Image>> = run
        .as_ref()
        .map_err(|e| anyhow::anyhow!("{e:#}"))
        .and_then(|_| outputs.iter().map(|p| read_image(p)).collect());
    std::fs::remove_dir_all(&tmp).ok();
    let run = run?;
    let theirs = read?;
    if theirs[0].width != ours[0].width || theirs[0].height != ours[0].height {
        bail!(
            "Mitsuba's image is {}×{}, ours {}×{}: the renderers read the film differently",
            theirs[0].width,
            theirs[0].height,
            ours[0].width,
            ours[0].height
        );
    }
    let test = Side::pair(&ours[0], &ours[1], spp as f64);
    let reference = Side::pair(&theirs[0], &theirs[1], spp as f64);
    let result = test_consistency(test, reference, criterion)?;
    print_verdict(&result, "Mitsuba");
    let load_ours = (loaded.stats.load_time + loaded.stats.bvh_build_time).as_secs_f64();
    let timings = vec![
        report::Timing {
            label: "ours".into(),
            load_s: load_ours,
            render_s: our_times.clone(),
            note: format!(
                "{} threads",
                args.threads.map_or_else(
                    || rayon::current_num_threads().to_string(),
                    |t| t.to_string()
                )
            ),
        },
        report::Timing {
            label: format!("Mitsuba {} {}", mitsuba.version, run.variant),
            load_s: run.load_s,
            render_s: run.render_s.clone(),
            note: format!(
                "{} threads{}",
                run.threads,
                if run.variant.starts_with("scalar") {
                    ""
                } else {
                    "; the first render includes JIT compilation (unless cached)"
                }
            ),
        },
    ];
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|s| format!("{s:.3} s"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "time     ours    load {:.3} s  render {}",
        load_ours,
        fmt(&our_times)
    );
    println!(
        "time     mitsuba load {:.3} s  render {}  ({}, {})",
        run.load_s,
        fmt(&run.render_s),
        run.variant,
        timings[1].note
    );
    if let (Some(o), Some(m)) = (our_times.last(), run.render_s.last()) {
        println!(
            "time     ours / mitsuba (second render) {:.2}",
            o / m.max(1e-9)
        );
    }
    if let Some(dir) = &args.output {
        let (ma, mb) = (test.mean_image(), reference.mean_image());
        let files = scene_inputs(args, &defines)?;
        let inputs: Vec<Named> = files
            .iter()
            .map(|p| ("a file the scene reads", p.as_path()))
            .collect();
        let page = report::write(
            dir,
            &report::Report {
                title: command_line(),
                labels: ["ours", "mitsuba"],
                images: [&ma, &mb],
                result: &result,
                timings,
                spp: Some(spp),
            },
            &inputs,
        )?;
        println!("report   {}", page.display());
    }
    Ok(exit_code(&result))
}
