//! `fabricgen generate "PROMPT" [--image PHOTO] [--seed S] [--llm URL --model NAME] [--mesh MESH] -o DIR [--render [--view closeup|full|both]]`
//! `fabricgen generate --prompts FILE [--task K/N|auto] ... -o DIR`
//!
//! Writes `DIR/draft.wif`, `DIR/params.json` (every parameter with its
//! reason), `DIR/albedo.png` (sRGB, tileable), `DIR/cloth_draped.obj` (the
//! generated draped cloth) and `DIR/scene.xml` (the fabric on the draped
//! cloth and a flat swatch, lights, and two cameras: the close-up is sensor
//! 0, the full view sensor 1; see `fabric_generate::scene_xml`).
//!
//! `--mesh MESH` drapes the fabric on an existing mesh instead (`.obj`,
//! `.ply`, `.gltf` or `.glb`, with texture coordinates: the weave is mapped
//! by UV, tiled as on the 30 cm generated cloth whose UVs span [0, 1]). The
//! scene names MESH by its path relative to DIR (absolute when there is
//! none), and MESH is only read, never written; no `cloth_draped.obj` is
//! written then.
//!
//! With `--render`, renders the scene with the renderer crate: `--view
//! closeup` (the default) writes `DIR/closeup.png` and `DIR/closeup.exr`,
//! `--view full` writes `DIR/full.png` and `DIR/full.exr`, `--view both`
//! all four (`--spp`, `--res`).
//!
//! Every output goes under DIR. The command refuses, before writing
//! anything, to write over one of its inputs (`--image`, `--mesh`): see
//! [`super::outputs`]. The generator itself is `fabric_generate::generate`;
//! its real-draft collection is compiled into the program, so the files
//! written do not depend on the working directory.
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

use super::atomic::write_bytes as write_atomic;
use super::outputs::{refuse_overwrite, Named};
use crate::cmd::task::{self, Share, ShareArg};
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use fabric_generate::{self as generate, albedo::Photo, llm::LlmConfig, scene_xml};
use std::path::{Component, Path, PathBuf};
use std::time::Duration;

/// Which camera of the generated scene `--render` renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum View {
    /// The close-up of the flat swatch (sensor 0): `closeup.{png,exr}`.
    Closeup,
    /// The full view of the draped cloth and the swatch (sensor 1): `full.{png,exr}`.
    Full,
    /// Both.
    Both,
}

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
    /// A photo of the fabric, used as the albedo: shading divided out
    /// (intrinsic-image decomposition) and made tileable by image quilting.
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
    /// Seconds to wait for the --llm server (1 to 86400).
    #[arg(long, default_value_t = 60, value_parser = clap::value_parser!(u64).range(1..=86_400))]
    pub llm_timeout: u64,
    /// Output folder (created).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Albedo resolution (pixels, square).
    #[arg(long, default_value_t = 512)]
    pub albedo_size: usize,
    /// Render the scene after writing it (the close-up unless --view says otherwise).
    #[arg(long)]
    pub render: bool,
    /// Which camera --render renders.
    #[arg(long, value_enum, default_value_t = View::Closeup, requires = "render")]
    pub view: View,
    /// Samples per pixel for --render (1 to 2^24, as a scene's sample_count).
    #[arg(long, default_value_t = 64, value_parser = super::render::parse_spp)]
    pub spp: u32,
    /// Image size for --render.
    #[arg(long, default_value_t = 256)]
    pub res: u32,
    /// An existing cloth mesh (.obj, .ply, .gltf, .glb, with UVs) to drape
    /// the fabric on: referenced by the scene, never written.
    #[arg(long)]
    pub mesh: Option<PathBuf>,
}

/// Decodes a photo: a regular file within `file-bytes`, at most
/// `texture-pixels` pixels (checked from its header before decoding).
fn read_photo_pixels(path: &Path) -> Result<image::DynamicImage> {
    let bytes = renderer::limits::read_regular(path)?;
    let reader = || image::ImageReader::new(std::io::Cursor::new(&bytes[..])).with_guessed_format();
    let (w, h) = reader()?.into_dimensions()?;
    let max = renderer::limits::get().texture_pixels;
    if (w as u64) * (h as u64) > max {
        anyhow::bail!(
            "{w} x {h} pixels, more than the limit of {max} (raise it with --limit texture-pixels=N)"
        );
    }
    let mut r = reader()?;
    r.no_limits();
    Ok(r.decode()?)
}

fn read_photo(path: &Path) -> Result<Photo> {
    let img = read_photo_pixels(path)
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

/// `p` made absolute: its longest existing prefix canonicalised (symbolic
/// links and `..` resolved), the rest appended lexically.
fn absolute(p: &Path) -> Result<PathBuf> {
    let p = std::path::absolute(p).with_context(|| format!("resolving {}", p.display()))?;
    let mut existing = p.as_path();
    let mut rest: Vec<Component> = Vec::new();
    loop {
        if let Ok(c) = std::fs::canonicalize(existing) {
            let mut out = c;
            for comp in rest.iter().rev() {
                match comp {
                    Component::ParentDir => {
                        out.pop();
                    }
                    Component::CurDir => {}
                    other => out.push(other.as_os_str()),
                }
            }
            return Ok(out);
        }
        let Some(parent) = existing.parent() else {
            return Ok(p.clone());
        };
        if let Some(last) = existing.components().next_back() {
            rest.push(last);
        }
        existing = parent;
    }
}

/// How `scene.xml` in `dir` names `file`: the relative path from `dir`,
/// `/`-separated, or the absolute path when the two share no root.
fn scene_relative(dir: &Path, file: &Path) -> Result<String> {
    let (dir, file) = (absolute(dir)?, absolute(file)?);
    let d: Vec<Component> = dir.components().collect();
    let f: Vec<Component> = file.components().collect();
    let common = d.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let as_text = |c: &Component| {
        c.as_os_str()
            .to_str()
            .map(str::to_string)
            .with_context(|| format!("the path {} is not valid UTF-8", file.display()))
    };
    if common == 0 {
        return file
            .to_str()
            .map(|s| s.replace('\\', "/"))
            .with_context(|| format!("the path {} is not valid UTF-8", file.display()));
    }
    let mut parts: Vec<String> = vec!["..".into(); d.len() - common];
    for c in &f[common..] {
        parts.push(as_text(c)?);
    }
    Ok(parts.join("/"))
}

/// Checks the `--mesh` file (it exists, reads, has UVs) and returns its
/// shape plugin.
fn mesh_plugin(mesh: &Path) -> Result<&'static str> {
    if !mesh.is_file() {
        bail!("--mesh {}: no such file", mesh.display());
    }
    let ext = mesh
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let (plugin, read) = match ext.as_str() {
        "obj" => ("obj", renderer::meshio::obj::read(mesh, false)),
        "ply" => ("ply", renderer::meshio::ply::read(mesh, false)),
        "gltf" | "glb" => (
            "gltf",
            renderer::meshio::gltf::read(mesh, renderer::meshio::gltf::Selection::All),
        ),
        _ => bail!(
            "--mesh {}: expected an .obj, .ply, .gltf or .glb file",
            mesh.display()
        ),
    };
    let m = read.map_err(|e| anyhow::anyhow!("--mesh {}: {e}", mesh.display()))?;
    if m.uvs.is_none() {
        bail!(
            "--mesh {}: the mesh has no texture coordinates; the fabric is mapped by UV",
            mesh.display()
        );
    }
    Ok(plugin)
}

/// The render outputs of `view`: (sensor index, file stem).
fn views(view: View) -> &'static [(usize, &'static str)] {
    match view {
        View::Closeup => &[(0, "closeup")],
        View::Full => &[(1, "full")],
        View::Both => &[(0, "closeup"), (1, "full")],
    }
}

/// The prompts of a `--prompts` file: (line number, prompt).
/// `-` reads standard input; a file must be a regular file (a FIFO or a
/// device is refused before it is opened). At most 16 MiB either way.
pub fn read_prompts(path: &Path) -> Result<Vec<(usize, String)>> {
    const MAX_BYTES: u64 = 16 << 20;
    let mut bytes = Vec::new();
    if path.as_os_str() == "-" {
        use std::io::Read;
        std::io::stdin()
            .lock()
            .take(MAX_BYTES + 1)
            .read_to_end(&mut bytes)
            .context("reading the prompts from standard input")?;
    } else {
        bytes = renderer::limits::read_regular(path)
            .with_context(|| format!("reading the prompts {}", path.display()))?;
    }
    if bytes.len() as u64 > MAX_BYTES {
        bail!("{}: more than {MAX_BYTES} bytes of prompts", path.display());
    }
    let text = String::from_utf8(bytes)
        .map_err(|_| anyhow::anyhow!("{}: the prompts are not UTF-8", path.display()))?;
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
    match (&args.prompt, &args.prompts) {
        (Some(prompt), None) => generate_one(prompt, &args.output, args),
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
                generate_one(prompt, &dir, args)?;
            }
            Ok(())
        }
        _ => bail!("give a prompt or --prompts FILE"),
    }
}

/// Generates the fabric of `prompt` into `dir`.
fn generate_one(prompt: &str, dir: &Path, args: &GenerateArgs) -> Result<()> {
    let mut files = scene_xml::SceneFiles::default();
    if let Some(m) = &args.mesh {
        files.mesh_type = mesh_plugin(m)?.into();
        files.mesh = scene_relative(dir, m)?;
        if files.mesh.contains('$') {
            bail!(
                "--mesh {}: a `$` in the path would be read as a scene variable",
                m.display()
            );
        }
        if !generate::xml::representable(&files.mesh) {
            bail!(
                "--mesh {}: the path holds a control character, which an XML scene cannot name",
                m.display()
            );
        }
    }

    // every file this run writes, checked against what it reads
    let mut outputs: Vec<(String, PathBuf)> = vec![
        ("the draft".into(), dir.join(&files.draft)),
        ("the parameters".into(), dir.join("params.json")),
        ("the albedo".into(), dir.join(&files.albedo)),
        ("the scene".into(), dir.join("scene.xml")),
    ];
    if args.mesh.is_none() {
        outputs.push(("the cloth mesh".into(), dir.join(&files.mesh)));
    }
    if args.render {
        for (_, stem) in views(args.view) {
            for ext in ["png", "exr"] {
                outputs.push(("the render".into(), dir.join(format!("{stem}.{ext}"))));
            }
        }
    }
    let mut inputs: Vec<Named> = Vec::new();
    if let Some(p) = &args.image {
        inputs.push(("the photo (--image)", p));
    }
    if let Some(m) = &args.mesh {
        inputs.push(("the mesh (--mesh)", m));
    }
    if let Some(p) = &args.prompts {
        inputs.push(("the prompts (--prompts)", p));
    }
    let named: Vec<Named> = outputs
        .iter()
        .map(|(w, p)| (w.as_str(), p.as_path()))
        .collect();
    refuse_overwrite(&inputs, &named)?;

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
        collection: None,
    };
    let g = generate::generate(prompt, &opts);
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;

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
    // a number of the prompt that could not be woven as written goes to
    // stderr, so it is not lost in a batch's output: one line per repair
    for n in &g.notes {
        if n.starts_with("repaired: ") {
            eprintln!("warning: {n}");
        } else {
            println!("note: {n}");
        }
    }
    let mesh_note = match &args.mesh {
        Some(_) => format!(" (the cloth is {})", files.mesh),
        None => String::new(),
    };
    let written = if args.mesh.is_none() {
        "draft.wif, params.json, albedo.png, cloth_draped.obj, scene.xml"
    } else {
        "draft.wif, params.json, albedo.png, scene.xml"
    };
    println!("wrote {}/{{{written}}}{mesh_note}", dir.display());
    if args.render {
        for &(sensor, stem) in views(args.view) {
            render(&scene_path, dir, args, sensor, stem)?;
        }
    }
    Ok(())
}

fn render(scene: &Path, dir: &Path, args: &GenerateArgs, sensor: usize, stem: &str) -> Result<()> {
    let defines = vec![
        ("spp".to_string(), args.spp.to_string()),
        ("res".to_string(), args.res.to_string()),
    ];
    let loaded = renderer::loader::load_scene_sensor(scene, &defines, sensor)?;
    for w in &loaded.warnings {
        eprintln!("{w}");
    }
    let img = renderer::render::render(&loaded.scene, args.spp, args.seed, &|_| {});
    if img.pixels.iter().any(|p| !p.is_finite()) {
        bail!("the render produced non-finite pixels; nothing written");
    }
    for ext in ["exr", "png"] {
        let out = dir.join(format!("{stem}.{ext}"));
        img.write(&out)
            .with_context(|| format!("writing {}", out.display()))?;
    }
    println!(
        "rendered the {} (sensor {sensor}): {}/{stem}.{{png,exr}}",
        if sensor == 0 { "close-up" } else { "full view" },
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
