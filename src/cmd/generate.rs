//! `fabricgen generate "PROMPT" [--image PHOTO] [--seed S] [--llm URL --model NAME] -o DIR [--render] [--mesh PATH]`
//! `fabricgen generate --prompts FILE [--task K/N|auto] ... -o DIR`
//!
//! Writes `DIR/draft.wif`, `DIR/params.json` (every parameter with its
//! reason), `DIR/albedo.png` (sRGB, tileable), `DIR/cloth_draped.obj` and
//! `DIR/scene.xml` (the fabric on the draped cloth and a flat swatch, lights,
//! a close-up and a full-view camera; see `fabric::generate::scene_xml`).
//! With `--render`, renders the close-up (the scene's first sensor) to
//! `DIR/closeup.png` and `DIR/closeup.exr` with the renderer crate; when the
//! renderer has no `fabric` material plugin yet, says so and skips.
//! The generator itself is `fabric::generate::generate`.
//!
//! `--prompts FILE` takes one prompt per line (blank lines and lines
//! starting with `#` are skipped) and writes each prompt's files to its own
//! folder `DIR/NNN-slug`: its number among the file's prompts (counted from
//! 1, zero-padded) and the prompt in lowercase letters and digits joined by
//! `-` (at most 48 characters), e.g. `DIR/002-navy-wool-herringbone`.
//! `--task K/N` (or `auto`, from a Slurm array or a Kubernetes Indexed Job,
//! see `task.rs`) does only the K-th of N contiguous shares of the prompts,
//! so a collection runs as an array job with one command line; the folder
//! names do not depend on the split. Every file is written to a temporary
//! sibling and renamed, so an interrupted task leaves no half-written file.

use crate::cmd::task::{self, Share, ShareArg};
use anyhow::{bail, Context, Result};
use clap::Args;
use fabric::generate::{self, albedo::Photo, llm::LlmConfig, retrieval::Collection, scene_xml};
use renderer::image::write_atomic;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Arguments of `fabricgen generate`.
#[derive(Args, Debug)]
pub struct GenerateArgs {
    /// What to make: "navy wool herringbone, slightly worn".
    #[arg(required_unless_present = "prompts", conflicts_with = "prompts")]
    pub prompt: Option<String>,
    /// A file of prompts, one a line (blank lines and # comments skipped):
    /// one folder per prompt under -o.
    #[arg(long, value_name = "FILE")]
    pub prompts: Option<PathBuf>,
    /// With --prompts, do only the K-th of N shares of the prompts (K/N, auto, auto/N).
    #[arg(long, value_name = "K/N", value_parser = task::parse_share, requires = "prompts")]
    pub task: Option<ShareArg>,
    /// A photo of the fabric: made tileable, shading and weave detail removed,
    /// and used as the albedo.
    #[arg(long)]
    pub image: Option<PathBuf>,
    /// Seed of every random choice (deterministic for a seed).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// OpenAI-compatible chat-completions server (llama.cpp, Ollama, vLLM): http://HOST:PORT.
    #[arg(long, requires = "model")]
    pub llm: Option<String>,
    /// Model name on the --llm server.
    #[arg(long, requires = "llm")]
    pub model: Option<String>,
    /// Seconds to wait for the --llm server.
    #[arg(long, default_value_t = 60)]
    pub llm_timeout: u64,
    /// Output folder (created).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Albedo resolution (pixels, square).
    #[arg(long, default_value_t = 512)]
    pub albedo_size: usize,
    /// Render the close-up after writing the scene.
    #[arg(long)]
    pub render: bool,
    /// Samples per pixel for --render.
    #[arg(long, default_value_t = 64)]
    pub spp: u32,
    /// Image size for --render.
    #[arg(long, default_value_t = 256)]
    pub res: u32,
    /// Use this cloth mesh (a path as the scene should name it, relative to
    /// DIR) instead of writing DIR/cloth_draped.obj.
    #[arg(long)]
    pub mesh: Option<String>,
}

fn read_photo(path: &Path) -> Result<Photo> {
    let img = image::open(path)
        .with_context(|| format!("reading the photo {}", path.display()))?
        .to_rgb8();
    let (w, h) = (img.width() as usize, img.height() as usize);
    if w < 8 || h < 8 {
        bail!(
            "the photo {} is {w} x {h}; at least 8 x 8 is needed",
            path.display()
        );
    }
    let pixels = img
        .pixels()
        .map(|p| fabric::color::srgb8_to_linear3(p.0))
        .collect();
    Ok(Photo {
        width: w,
        height: h,
        pixels,
    })
}

/// The prompts of a `--prompts` file: (line number, prompt).
pub fn read_prompts(path: &Path) -> Result<Vec<(usize, String)>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading the prompts {}", path.display()))?;
    let prompts: Vec<(usize, String)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .map(|(i, l)| (i, l.to_string()))
        .collect();
    if prompts.is_empty() {
        bail!(
            "{}: no prompts (expected one prompt a line; blank lines and lines starting with # are skipped)",
            path.display()
        );
    }
    if let Some((line, p)) = prompts.iter().find(|(_, p)| p.chars().count() > 2000) {
        bail!(
            "{}:{line}: a prompt of {} characters; at most 2000",
            path.display(),
            p.chars().count()
        );
    }
    Ok(prompts)
}

/// `NNN-slug`: the prompt's number (from 1, padded to the width of
/// `count`, at least 3 digits) and its words in lowercase ASCII letters and
/// digits joined by `-`, at most 48 characters.
pub fn folder_name(number: usize, count: usize, prompt: &str) -> String {
    let width = count.to_string().len().max(3);
    let mut slug = String::new();
    for c in prompt.chars().flat_map(char::to_lowercase) {
        if c.is_ascii_alphanumeric() {
            slug.push(c);
        } else if !slug.is_empty() && !slug.ends_with('-') {
            slug.push('-');
        }
    }
    let mut slug: String = slug.chars().take(48).collect();
    while slug.ends_with('-') {
        slug.pop();
    }
    if slug.is_empty() {
        format!("{number:0width$}")
    } else {
        format!("{number:0width$}-{slug}")
    }
}

/// Runs `fabricgen generate`.
pub fn run(args: &GenerateArgs) -> Result<()> {
    if !(8..=8192).contains(&args.albedo_size) {
        bail!(
            "--albedo-size must be in 8..=8192, got {}",
            args.albedo_size
        );
    }
    let image = args.image.as_deref().map(read_photo).transpose()?;
    match (&args.prompt, &args.prompts) {
        (Some(prompt), None) => generate_one(prompt, &args.output, args, image),
        (None, Some(file)) => {
            let prompts = read_prompts(file)?;
            let share = match args.task {
                None => Share { index: 0, count: 1 },
                Some(t) => {
                    let (share, from) =
                        task::resolve_env(t).map_err(|e| anyhow::anyhow!("--task: {e}"))?;
                    println!("task {} (from {from})", share.label());
                    share
                }
            };
            let range = share.range(prompts.len() as u32);
            if range.is_empty() {
                println!(
                    "task {}: none of the {} prompts of {} falls to this task",
                    share.label(),
                    prompts.len(),
                    file.display()
                );
                return Ok(());
            }
            for i in range {
                let (_, prompt) = &prompts[i as usize];
                let dir = args
                    .output
                    .join(folder_name(i as usize + 1, prompts.len(), prompt));
                generate_one(prompt, &dir, args, image.clone())?;
            }
            Ok(())
        }
        _ => bail!("give a prompt or --prompts FILE"),
    }
}

/// Generates the fabric of `prompt` into `dir`.
fn generate_one(prompt: &str, dir: &Path, args: &GenerateArgs, image: Option<Photo>) -> Result<()> {
    let llm = match (&args.llm, &args.model) {
        (Some(url), Some(model)) => Some(LlmConfig {
            url: url.clone(),
            model: model.clone(),
            timeout: Duration::from_secs(args.llm_timeout.max(1)),
        }),
        _ => None,
    };
    let opts = generate::Options {
        seed: args.seed,
        albedo_size: args.albedo_size,
        image,
        llm,
        collection: Some(Collection::discover()),
    };
    let g = generate::generate(prompt, &opts);
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut files = scene_xml::SceneFiles::default();
    if let Some(m) = &args.mesh {
        files.mesh = m.clone();
    }

    // draft with the yarn sizes
    let mut draft = g.draft.clone();
    let (d, s) = (g.yarn.diameter_mm.value, g.yarn.spacing_mm.value);
    draft.warp.thickness_mm = Some(vec![d; draft.width]);
    draft.warp.spacing_mm = Some(vec![s; draft.width]);
    draft.weft.thickness_mm = Some(vec![d; draft.height]);
    draft.weft.spacing_mm = Some(vec![s; draft.height]);
    write_atomic(
        &dir.join(&files.draft),
        fabric::wif::write(&draft).as_bytes(),
    )
    .with_context(|| format!("writing {}", files.draft))?;

    let json = serde_json::to_string_pretty(&generate::params_json::params_json(&g))?;
    write_atomic(&dir.join("params.json"), (json + "\n").as_bytes())
        .context("writing params.json")?;

    let n = g.albedo.size as u32;
    let bytes: Vec<u8> = g
        .albedo
        .pixels
        .iter()
        .flat_map(|&c| fabric::color::linear_to_srgb8_3(c))
        .collect();
    let png = image::RgbImage::from_raw(n, n, bytes).context("albedo buffer size")?;
    let mut encoded = std::io::Cursor::new(Vec::new());
    png.write_to(&mut encoded, image::ImageFormat::Png)
        .context("encoding the albedo")?;
    write_atomic(&dir.join(&files.albedo), encoded.get_ref())
        .with_context(|| format!("writing {}", files.albedo))?;

    if args.mesh.is_none() {
        write_atomic(&dir.join(&files.mesh), scene_xml::cloth_obj(96).as_bytes())
            .context("writing the cloth mesh")?;
    }
    let scene_path = dir.join("scene.xml");
    write_atomic(&scene_path, scene_xml::scene_xml(&g, &files).as_bytes())
        .context("writing scene.xml")?;

    println!(
        "{}: {} ({}), {} x {} repeat, {} shafts",
        prompt,
        g.family.name(),
        g.draft_source,
        g.draft.width,
        g.draft.height,
        g.rules.shafts_needed
    );
    println!(
        "fibre {}, alpha {:.2}, flyaway {:.2}, sliding {:.2}; pattern {}",
        g.yarn.fibre.value.name(),
        g.yarn.alpha.value,
        g.yarn.flyaway_density.value,
        g.yarn.sliding.value,
        g.pattern.name()
    );
    for n in &g.notes {
        println!("note: {n}");
    }
    println!(
        "wrote {}/{{draft.wif, params.json, albedo.png, {}scene.xml}}",
        dir.display(),
        if args.mesh.is_none() {
            "cloth_draped.obj, "
        } else {
            ""
        }
    );
    if args.render {
        render(&scene_path, dir, args)?;
    }
    Ok(())
}

fn render(scene: &Path, dir: &Path, args: &GenerateArgs) -> Result<()> {
    let defines = vec![
        ("spp".to_string(), args.spp.to_string()),
        ("res".to_string(), args.res.to_string()),
    ];
    let loaded = match renderer::loader::load_scene(scene, &defines) {
        Ok(l) => l,
        Err(renderer::error::SceneError::UnknownPlugin { plugin, .. }) if plugin == "fabric" => {
            println!("render skipped: this build's renderer has no `fabric` material plugin yet (issue: the fabric material); scene.xml is ready for it");
            return Ok(());
        }
        Err(e) => return Err(e.into()),
    };
    for w in &loaded.warnings {
        if !w.message.contains("only the first sensor") {
            eprintln!("{w}");
        }
    }
    let img = renderer::render::render(&loaded.scene, args.spp, args.seed, &|_| {});
    if img.pixels.iter().any(|p| !p.is_finite()) {
        bail!("the render produced non-finite pixels; nothing written");
    }
    for ext in ["exr", "png"] {
        let out = dir.join(format!("closeup.{ext}"));
        img.write(&out)
            .with_context(|| format!("writing {}", out.display()))?;
    }
    println!(
        "rendered the close-up: {}/closeup.{{png,exr}}",
        dir.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folder_names() {
        assert_eq!(
            folder_name(2, 40, "Navy wool, herringbone!"),
            "002-navy-wool-herringbone"
        );
        assert_eq!(
            folder_name(17, 1234, "raw  indigo denim"),
            "0017-raw-indigo-denim"
        );
        assert_eq!(folder_name(1, 1, "¡¿…!"), "001");
        assert_eq!(folder_name(1, 1, "Crêpe de Chine"), "001-cr-pe-de-chine");
        let long = folder_name(1, 9, &"very long prompt ".repeat(10));
        assert!(long.len() <= 3 + 1 + 48 && !long.ends_with('-'), "{long}");
    }
}
