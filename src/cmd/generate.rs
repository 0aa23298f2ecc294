//! `fabricgen generate "PROMPT" [--image PHOTO] [--seed S] [--llm URL --model NAME] -o DIR [--render] [--mesh PATH]`
//!
//! Writes `DIR/draft.wif`, `DIR/params.json` (every parameter with its
//! reason), `DIR/albedo.png` (sRGB, tileable), `DIR/cloth_draped.obj` and
//! `DIR/scene.xml` (the fabric on the draped cloth and a flat swatch, lights,
//! a close-up and a full-view camera; see `fabric::generate::scene_xml`).
//! With `--render`, renders the close-up (the scene's first sensor) to
//! `DIR/closeup.png` and `DIR/closeup.exr` with the renderer crate; when the
//! renderer has no `fabric` material plugin yet, says so and skips.
//! The generator itself is `fabric::generate::generate`.

use anyhow::{bail, Context, Result};
use clap::Args;
use fabric::generate::{self, albedo::Photo, llm::LlmConfig, retrieval::Collection, scene_xml};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Arguments of `fabricgen generate`.
#[derive(Args, Debug)]
pub struct GenerateArgs {
    /// What to make: "navy wool herringbone, slightly worn".
    pub prompt: String,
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

/// Runs `fabricgen generate`.
pub fn run(args: &GenerateArgs) -> Result<()> {
    if !(8..=8192).contains(&args.albedo_size) {
        bail!(
            "--albedo-size must be in 8..=8192, got {}",
            args.albedo_size
        );
    }
    let image = args.image.as_deref().map(read_photo).transpose()?;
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
    let g = generate::generate(&args.prompt, &opts);
    let dir = &args.output;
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
    fabric::wif::write_file(&dir.join(&files.draft), &draft)
        .with_context(|| format!("writing {}", files.draft))?;

    let json = serde_json::to_string_pretty(&generate::params_json::params_json(&g))?;
    std::fs::write(dir.join("params.json"), json + "\n").context("writing params.json")?;

    let n = g.albedo.size as u32;
    let bytes: Vec<u8> = g
        .albedo
        .pixels
        .iter()
        .flat_map(|&c| fabric::color::linear_to_srgb8_3(c))
        .collect();
    let png = image::RgbImage::from_raw(n, n, bytes).context("albedo buffer size")?;
    png.save(dir.join(&files.albedo))
        .with_context(|| format!("writing {}", files.albedo))?;

    std::fs::write(dir.join(&files.mesh), scene_xml::cloth_obj(96))
        .context("writing the cloth mesh")?;
    let scene_path = dir.join("scene.xml");
    std::fs::write(&scene_path, scene_xml::scene_xml(&g, &files)).context("writing scene.xml")?;

    println!(
        "{}: {} ({}), {} x {} repeat, {} shafts",
        args.prompt,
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
        "wrote {}/{{draft.wif, params.json, albedo.png, cloth_draped.obj, scene.xml}}",
        dir.display()
    );
    if args.render {
        render(&scene_path, args)?;
    }
    Ok(())
}

fn render(scene: &Path, args: &GenerateArgs) -> Result<()> {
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
        let out = args.output.join(format!("closeup.{ext}"));
        img.write(&out)
            .with_context(|| format!("writing {}", out.display()))?;
    }
    println!(
        "rendered the close-up: {}/closeup.{{png,exr}}",
        args.output.display()
    );
    Ok(())
}
