//! `fabricgen render SCENE.xml [-o OUT.exr|OUT.png] [-D name=value]... [-s SENSOR] [--spp N] [--sampler NAME] [-t THREADS] [--seed S]
//! [--pass K/N|auto] [--tile K/N|auto | --crop X,Y,W,H] [--resume FILE] [--checkpoint-every MINUTES]`
//!
//! Mitsuba's command-line conventions: `-D` overrides a `<default>` of the
//! scene; `-s`/`--sensor N` renders the scene's sensor N, counted from 0 in
//! file order (default 0, as `mitsuba -s N`); without `-o` the image is
//! written next to the scene as `<scene>.exr`. The output may not be the
//! scene or any file the scene reads (see [`super::outputs`], which also
//! states the one exception, `--resume FILE -o FILE`). The output type
//! follows the extension: EXR is linear float RGB, PNG is sRGB-encoded
//! 8-bit. `--sampler` replaces the scene's sampler (`independent`,
//! `stratified`, `multijitter`, `ldsampler` or our `zsobol`; the jittered
//! ones jitter); the sample count is rounded as that sampler requires, with
//! a warning.
//!
//! # Split renders, interrupts and resumes
//! The image depends only on which samples of which pixels were rendered,
//! never on how the work was split or ordered (`renderer::render`), so:
//! - `--pass K/N` renders the K-th of N shares of every pixel's sample
//!   indices `0..spp` (contiguous, sizes differing by at most one);
//!   `--tile K/N` the K-th of N bands of rows of the crop window, `--crop
//!   X,Y,W,H` the pixels `[X, X+W) × [Y, Y+H)` (film coordinates); `--pass`
//!   combines with either. Each writes a *part*: an EXR with a preview, the
//!   exact sums and the scene's identity (`renderer::render_file`), which
//!   `fabricgen merge` combines into the image a single render gives, bit
//!   for bit. `{part}` in `-o` becomes the share (`pass-2-of-4`,
//!   `tile-1-of-3`, `crop-0-0-64-64`, joined by `.`); without `-o` a part
//!   goes to `<scene>.{part}.exr`.
//! - `auto` (or `auto/N`) takes K and N from the scheduler: Slurm array
//!   tasks, Kubernetes Indexed Jobs (see `task.rs`).
//! - SIGINT or SIGTERM (what schedulers send before they kill a job) lets
//!   the samples in flight finish, writes the samples done so far as a part
//!   (to `OUT`, or to `OUT.partial.exr` when `OUT` is a PNG) and exits with
//!   130 or 143; a second signal exits at once. `--resume FILE` continues
//!   such a file to the full count, again bit for bit what an uninterrupted
//!   render gives. FILE may be `OUT` itself, the one case where a command
//!   writes a file it reads: the state is the render's own output, being
//!   continued, and it is replaced (atomically) only by a state of the same
//!   render with more samples, so it is never lost or damaged; this is what
//!   a requeued scheduler task does.
//! - `--checkpoint-every MINUTES` writes that state at most every MINUTES,
//!   through a temporary file and a rename, so the last one survives a
//!   SIGKILL or a crash and `--resume` takes it.

use crate::cmd::task::{self, Share, ShareArg};
use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use renderer::film::Rect;
use renderer::render::{Checkpoint, Control, Job, RenderState};
use renderer::render_file::{self, Contents, PartInfo, RenderInfo};
use renderer::sampler::SamplerKind;
use renderer::scene::Scene;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Arguments of `fabricgen render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The Mitsuba 3 XML scene.
    pub scene: PathBuf,
    /// Output image (.exr linear float, .png sRGB 8-bit); `{part}` is replaced by the share.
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
    /// Render the K-th of N shares of the samples (K/N, auto, auto/N) and write a part for `merge`.
    #[arg(long, value_name = "K/N", value_parser = task::parse_share)]
    pub pass: Option<ShareArg>,
    /// Render the K-th of N bands of rows (K/N, auto, auto/N) and write a part for `merge`.
    #[arg(long, value_name = "K/N", value_parser = task::parse_share, conflicts_with = "crop")]
    pub tile: Option<ShareArg>,
    /// Render the pixels X..X+W × Y..Y+H (film coordinates) and write a part for `merge`.
    #[arg(long, value_name = "X,Y,W,H", value_parser = parse_crop)]
    pub crop: Option<Rect>,
    /// Continue the part or interrupted render FILE to the full sample count.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Write the state at most every MINUTES (atomically), for --resume after a crash.
    #[arg(long, value_name = "MINUTES")]
    pub checkpoint_every: Option<f64>,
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

/// Parses `--crop X,Y,W,H`.
pub fn parse_crop(s: &str) -> Result<Rect, String> {
    let v: Vec<u32> = s
        .split(',')
        .map(|p| p.trim().parse::<u32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{s:?}: expected X,Y,W,H (four whole numbers)"))?;
    match v[..] {
        [x, y, w, h] if w > 0 && h > 0 => Ok(Rect::new(x, y, w, h)),
        [_, _, _, _] => Err(format!("{s:?}: the width and height must be at least 1")),
        _ => Err(format!("{s:?}: expected X,Y,W,H (four whole numbers)")),
    }
}

/// Fails when an output is the scene or a file the scene reads, or when
/// the `--resume` file is. The `--resume` file may be an output: the
/// render's own state continued in place, the one exception
/// ([`super::outputs::refuse_overwrite_resuming`]).
fn refuse_overwriting_inputs(
    scene: &Path,
    defines: &[(String, String)],
    resume: Option<&Path>,
    outputs: &[super::outputs::Named],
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
    super::outputs::refuse_overwrite_resuming(&named, resume.map(|r| ("--resume", r)), outputs)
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

/// The render stopped on a signal; the samples done are written.
#[derive(Debug)]
pub struct Interrupted {
    /// The signal number.
    pub signal: i32,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "interrupted by signal {}", self.signal)
    }
}

impl std::error::Error for Interrupted {}

/// The split asked for on the command line, resolved.
struct Split {
    pass: Option<Share>,
    tile: Option<Share>,
    crop: Option<Rect>,
}

impl Split {
    fn is_part(&self) -> bool {
        self.pass.is_some() || self.tile.is_some() || self.crop.is_some()
    }

    /// `pass-2-of-4.tile-1-of-3`, for file names.
    fn label(&self) -> String {
        let mut l = Vec::new();
        if let Some(p) = self.pass {
            l.push(format!("pass-{}", p.file_label()));
        }
        if let Some(t) = self.tile {
            l.push(format!("tile-{}", t.file_label()));
        }
        if let Some(c) = self.crop {
            l.push(format!("crop-{}-{}-{}-{}", c.x, c.y, c.w, c.h));
        }
        l.join(".")
    }
}

fn resolve_split(args: &RenderArgs, quiet: bool) -> Result<Split> {
    if matches!(args.pass, Some(ShareArg::Auto(_))) && matches!(args.tile, Some(ShareArg::Auto(_)))
    {
        bail!("--pass auto and --tile auto cannot both take the one task index of the scheduler");
    }
    let resolve = |flag: &str, a: Option<ShareArg>| -> Result<Option<Share>> {
        let Some(a) = a else { return Ok(None) };
        let (share, from) = task::resolve_env(a).map_err(|e| anyhow::anyhow!("--{flag}: {e}"))?;
        if !quiet && matches!(a, ShareArg::Auto(_)) {
            eprintln!("--{flag} {} (from {from})", share.label());
        }
        Ok(Some(share))
    };
    Ok(Split {
        pass: resolve("pass", args.pass)?,
        tile: resolve("tile", args.tile)?,
        crop: args.crop,
    })
}

/// The job of the split: its samples and its region, checked against the scene.
fn job_of(scene: &Scene, kind: SamplerKind, spp: u32, seed: u64, split: &Split) -> Result<Job> {
    let mut job = Job::full(scene, kind, spp, seed);
    if let Some(p) = split.pass {
        if p.count > job.spp {
            bail!(
                "--pass {}: {} samples per pixel make at most {} passes",
                p.label(),
                job.spp,
                job.spp
            );
        }
        job.samples = p.range(job.spp);
    }
    let film = &scene.film;
    let (cw, ch) = film.crop_size;
    if let Some(t) = split.tile {
        if t.count > ch {
            bail!(
                "--tile {}: a crop window of {ch} rows makes at most {ch} bands",
                t.label()
            );
        }
        let rows = t.range(ch);
        job.region = Rect::new(0, rows.start, cw, rows.end - rows.start);
    }
    if let Some(c) = split.crop {
        let (ox, oy) = film.crop_offset;
        let inside = c.x >= ox
            && c.y >= oy
            && Rect::new(0, 0, cw, ch).contains(&Rect::new(c.x - ox, c.y - oy, c.w, c.h));
        if !inside {
            bail!(
                "--crop {},{},{},{} is not inside the film's crop window {ox},{oy},{cw},{ch} (film coordinates)",
                c.x,
                c.y,
                c.w,
                c.h
            );
        }
        job.region = Rect::new(c.x - ox, c.y - oy, c.w, c.h);
    }
    if let Some(e) = job.check(scene) {
        bail!("{e}");
    }
    Ok(job)
}

/// Where the state of an interrupted or checkpointed render goes.
fn state_path(output: &Path) -> PathBuf {
    if is_exr(output) {
        output.to_path_buf()
    } else {
        output.with_extension("partial.exr")
    }
}

fn is_exr(p: &Path) -> bool {
    p.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("exr"))
}

/// Explains how the file `what` differs from this render, if it does.
pub fn differs(info: &RenderInfo, ours: &RenderInfo) -> Option<String> {
    let d =
        |what: &str, a: String, b: String| Some(format!("its {what} is {a}, this render's is {b}"));
    if info.sampler != ours.sampler {
        return d(
            "sampler",
            render_file::sampler_text(info.sampler),
            render_file::sampler_text(ours.sampler),
        );
    }
    if info.spp != ours.spp {
        return d("sample count", info.spp.to_string(), ours.spp.to_string());
    }
    if info.seed != ours.seed {
        return d("seed", info.seed.to_string(), ours.seed.to_string());
    }
    if info.identity != ours.identity {
        return d(
            "scene identity (the scene, its includes or assets, the -D defines or the program version differ)",
            info.identity.clone(),
            ours.identity.clone(),
        );
    }
    None
}

/// The state `--resume FILE` continues, checked to be this render's.
fn resumed_state(file: &Path, info: &RenderInfo, scene: &Scene, job: &Job) -> Result<RenderState> {
    let f = render_file::read(file).with_context(|| "--resume")?;
    let name = file.display();
    if let Some(d) = differs(&f.info, info) {
        bail!("--resume {name} is not a state of this render: {d}");
    }
    if f.crop != scene.film.crop_size {
        bail!(
            "--resume {name}: its crop window is {}×{}, the scene's {}×{}",
            f.crop.0,
            f.crop.1,
            scene.film.crop_size.0,
            scene.film.crop_size.1
        );
    }
    let (part, state) = match f.contents {
        Contents::Part(p, s) => (p, s),
        Contents::Image(_) => bail!(
            "--resume {name} is a finished image; it holds no sums to continue (only parts and interrupted renders do)"
        ),
    };
    if part.samples != job.samples || part.region != job.region {
        let r = |r: &Rect| format!("{},{},{},{}", r.x, r.y, r.w, r.h);
        bail!(
            "--resume {name} holds samples {}..{} of the region {} (crop-relative), this command renders samples {}..{} of {}: give it the same --pass, --tile or --crop",
            part.samples.start,
            part.samples.end,
            r(&part.region),
            job.samples.start,
            job.samples.end,
            r(&job.region)
        );
    }
    if let Some(e) = state.check(scene, job) {
        bail!("--resume {name}: {e}");
    }
    Ok(state)
}

/// The render's identity: the scene, includes, assets, defines and options.
pub fn render_info(
    scene_path: &Path,
    defines: &[(String, String)],
    sensor: usize,
    kind: SamplerKind,
    spp: u32,
    seed: u64,
) -> Result<RenderInfo> {
    let options = vec![
        ("sensor".to_string(), sensor.to_string()),
        ("sampler".to_string(), render_file::sampler_text(kind)),
        ("spp".to_string(), spp.to_string()),
        ("seed".to_string(), seed.to_string()),
        (
            "fabricgen".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
    ];
    let identity = renderer::identity::identity(scene_path, defines, &options)?;
    Ok(RenderInfo {
        identity: identity.hash,
        sampler: kind,
        spp,
        seed,
    })
}

/// Stops the render on SIGINT and SIGTERM; a second signal exits at once.
/// `signal-hook` (not a hand-written handler: that needs `unsafe`, and the
/// crate's handlers only set atomics, which is all a handler may safely do).
fn install_signals(stop: &Arc<AtomicBool>, which: &Arc<AtomicUsize>) -> Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    for sig in [SIGINT, SIGTERM] {
        // registered first, so it sees the flag as it was before this signal
        signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(stop))
            .context("installing the signal handlers")?;
        signal_hook::flag::register_usize(sig, Arc::clone(which), sig as usize)
            .context("installing the signal handlers")?;
        signal_hook::flag::register(sig, Arc::clone(stop))
            .context("installing the signal handlers")?;
    }
    Ok(())
}

/// Runs `fabricgen render`.
pub fn run(args: &RenderArgs) -> Result<()> {
    let defines = parse_defines(&args.defines)?;
    if args.spp == Some(0) {
        bail!("--spp must be at least 1");
    }
    let checkpoint_every = match args.checkpoint_every {
        None => None,
        Some(m) if m.is_finite() && m > 0.0 && m < 1e7 => Some(Duration::from_secs_f64(m * 60.0)),
        Some(m) => bail!("--checkpoint-every {m}: expected a positive number of minutes"),
    };
    let split = resolve_split(args, args.quiet)?;
    let output = match &args.output {
        Some(o) => {
            let s = o.to_string_lossy();
            if s.contains("{part}") {
                if !split.is_part() {
                    bail!("-o {s}: {{part}} names the share of --pass, --tile or --crop, and none is given");
                }
                PathBuf::from(s.replace("{part}", &split.label()))
            } else {
                o.clone()
            }
        }
        None if split.is_part() => {
            let stem = args.scene.with_extension("");
            PathBuf::from(format!("{}.{}.exr", stem.display(), split.label()))
        }
        None => args.scene.with_extension("exr"),
    };
    match output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
    {
        Some(e) if e == "exr" => {}
        Some(e) if e == "png" && !split.is_part() => {}
        Some(e) if e == "png" => bail!(
            "output {}: a part of a split render is an EXR (it holds the sums merge needs)",
            output.display()
        ),
        _ => bail!(
            "output {}: expected a .exr or .png file name",
            output.display()
        ),
    }
    let state_file = state_path(&output);
    let mut outputs = vec![("the output image", output.as_path())];
    if state_file != output {
        outputs.push(("the interrupted render's state", state_file.as_path()));
    }
    refuse_overwriting_inputs(&args.scene, &defines, args.resume.as_deref(), &outputs)?;
    // A missing folder or a read-only output is reported before the render.
    super::atomic::check_output("the output image", &output)?;
    let target = renderer::image::resolve_link(&output);
    if target != output {
        eprintln!(
            "note: {} is a symbolic link; writing its target {}",
            output.display(),
            target.display()
        );
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()
        .context("creating the thread pool")?;
    // Scene errors name their file, line and column themselves. Loaded in
    // the render's pool, so the BVH builder's parallel passes use its
    // threads instead of starting rayon's global pool.
    let loaded =
        pool.install(|| renderer::loader::load_scene_sensor(&args.scene, &defines, args.sensor))?;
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
    let job = job_of(scene, kind, spp, seed, &split)?;
    let info = render_info(&args.scene, &defines, args.sensor, kind, spp, seed)?;
    let part = PartInfo {
        samples: job.samples.clone(),
        region: job.region,
    };
    let state = match &args.resume {
        Some(f) => resumed_state(f, &info, scene, &job)?,
        None => RenderState::new(scene, &job),
    };
    let crop = scene.film.crop_size;
    let total = job.region.area() * job.share() as u64;
    let already = state.samples_done();
    if !args.quiet {
        eprintln!(
            "loaded {} shapes ({} triangles) in {:.1} ms, BVH built in {:.1} ms; rendering {}×{} at {} spp ({}){} on {} threads",
            loaded.stats.shapes,
            loaded.stats.triangles,
            loaded.stats.load_time.as_secs_f64() * 1e3,
            loaded.stats.bvh_build_time.as_secs_f64() * 1e3,
            job.region.w,
            job.region.h,
            spp,
            kind.name(),
            if split.is_part() {
                format!(", samples {}..{} of pixels {},{},{},{}", job.samples.start, job.samples.end, job.region.x, job.region.y, job.region.w, job.region.h)
            } else {
                String::new()
            },
            pool.current_num_threads()
        );
        if args.resume.is_some() {
            eprintln!("resuming with {already} of {total} samples done");
        }
    }

    let stop = Arc::new(AtomicBool::new(false));
    let which = Arc::new(AtomicUsize::new(0));
    install_signals(&stop, &which)?;

    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(total)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {percent:>3}% {msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_position(already);
    bar.reset_eta();
    let start = Instant::now();
    let done = AtomicU64::new(0);
    let progress = |n: u64| {
        let d = done.fetch_add(n, Ordering::Relaxed) + n;
        let rate = d as f64 / start.elapsed().as_secs_f64().max(1e-9);
        bar.set_position(already + d);
        bar.set_message(format!("{:.2} Msamples/s", rate / 1e6));
    };
    let checkpointed = AtomicBool::new(false);
    let write_state =
        |s: &RenderState| match render_file::write_part(&state_file, &info, crop, &part, s) {
            Ok(()) => checkpointed.store(true, Ordering::Relaxed),
            Err(e) => bar.suspend(|| eprintln!("warning: checkpoint not written: {e}")),
        };
    let clamped = AtomicU64::new(0);
    let control = Control {
        stop: Some(&stop),
        progress: Some(&progress),
        clamped: Some(&clamped),
        checkpoint: checkpoint_every.map(|every| Checkpoint {
            every,
            write: &write_state,
        }),
    };
    let state = pool.install(|| renderer::render::run(scene, &job, state, &control));
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    let rendered = state.samples_done() - already;
    if clamped.load(Ordering::Relaxed) > 0 {
        eprintln!(
            "warning: {} sample channels were brighter than 1.1e12 and were clamped to it",
            clamped.load(Ordering::Relaxed)
        );
    }
    if state.saturated_pixels() > 0 {
        eprintln!(
            "warning: {} pixels summed radiance near the range of the exact sums (1.4e17 per pixel); their values may be wrong",
            state.saturated_pixels()
        );
    }

    if !state.is_complete(&job) {
        render_file::write_part(&state_file, &info, crop, &part, &state).with_context(|| {
            format!("writing the interrupted render to {}", state_file.display())
        })?;
        let (lo, hi) = state.done_range();
        eprintln!(
            "interrupted: wrote {} with {} of {} samples ({}..{} per pixel of {}); continue with --resume {}",
            state_file.display(),
            state.samples_done(),
            total,
            lo,
            hi,
            job.share(),
            state_file.display()
        );
        let signal = which.load(Ordering::Relaxed) as i32;
        return Err(Interrupted { signal }.into());
    }

    if split.is_part() {
        render_file::write_part(&output, &info, crop, &part, &state)?;
    } else {
        let image = state.develop();
        if image.pixels.iter().any(|p| !p.is_finite()) {
            bail!("the render produced non-finite pixels; nothing written");
        }
        if is_exr(&output) {
            render_file::write_image(&output, &image, &info)?;
        } else {
            image
                .write(&output)
                .with_context(|| format!("writing {}", output.display()))?;
            // the checkpoints of this run beside a PNG are done with
            if checkpointed.load(Ordering::Relaxed) && args.resume.as_deref() != Some(&state_file) {
                let _ = std::fs::remove_file(&state_file);
            }
        }
    }
    if !args.quiet {
        eprintln!(
            "rendered {} samples in {secs:.3} s ({:.2} Msamples/s), wrote {}",
            rendered,
            rendered as f64 / secs / 1e6,
            output.display()
        );
    }
    Ok(())
}
