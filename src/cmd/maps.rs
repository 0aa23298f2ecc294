//! `fabricgen maps DRAFT [params] --size N -o DIR`: writes the microstructure
//! maps of one UV tile of the procedural woven model (`fabric::woven`): the
//! normal, fibre tangent, height and yarn-id maps, each as 32-bit float EXR
//! (raw values) and 8-bit PNG (for viewing), as FabricGen's figure 5 shows
//! them. The model is queried per pixel, so any `--size` and any `--tiles`
//! (pattern repeats across the image) are exact; the maps let a user take the
//! microstructure to another renderer.
//!
//! DRAFT is a weave spec (`"twill 2/2 Z"`, `"basket 2"`, `"satin 5"`), a `.wif`
//! file, or the name of an Irawan preset (`cotton-denim`, `polyester-lining`,
//! `silk-charmeuse`, `cotton-twill`, `wool-gabardine`, `silk-shantung`), which
//! also sets that preset's yarn parameters (flags still override them).
//!
//! Files written to DIR: `normal.{exr,png}`, `tangent.{exr,png}`,
//! `height.{exr,png}` (EXR: cells above the mid-plane; PNG: normalised to the
//! tile), `yarn_id.{exr,png}` (EXR: R = system 0 hole / 1 warp / 2 weft,
//! G = yarn index in the repeat, B = ply; PNG: a colour per yarn), and with
//! `--flyaway` also `flyaway.{exr,png}` (EXR: RGBA = fibre tangent and mask;
//! PNG: the mask).
//!
//! Example: `fabricgen maps "basket 2" --plies 3 --size 512 -o out/basket`.

use anyhow::{bail, Context};
use fabric::woven::maps::MicroMaps;
use fabric::woven::{presets, SystemParams, WovenModel, YarnParams};
use fabric::Draft;
use std::path::{Path, PathBuf};

/// Arguments of `fabricgen maps`.
#[derive(clap::Args)]
pub struct MapsArgs {
    /// A weave spec, a WIF file or an Irawan preset name.
    pub draft: String,
    /// Output folder (created if missing).
    #[arg(short = 'o', long = "out", value_name = "DIR")]
    pub out: PathBuf,
    /// Image side in pixels.
    #[arg(long, default_value_t = 256)]
    pub size: u32,
    /// Pattern repeats across the image (both directions).
    #[arg(long, default_value_t = 1)]
    pub tiles: u32,
    /// Yarn width relative to the spacing, W in (0, 1].
    #[arg(long)]
    pub width: Option<f32>,
    /// Spine inclination u_max in degrees, both systems.
    #[arg(long)]
    pub u_max: Option<f32>,
    /// u_max of the warp only, degrees.
    #[arg(long)]
    pub u_max_warp: Option<f32>,
    /// u_max of the weft only, degrees.
    #[arg(long)]
    pub u_max_weft: Option<f32>,
    /// Fibre twist angle psi in degrees (> 0 S, < 0 Z).
    #[arg(long, allow_hyphen_values = true)]
    pub psi: Option<f32>,
    /// Ply count (1 = curved cylinder, 2..8 = curved helix).
    #[arg(long)]
    pub plies: Option<u32>,
    /// Ply helix angle in degrees (sets the rotation speed; < 0 S-plied). Default −25 with --plies > 1.
    #[arg(long, allow_hyphen_values = true)]
    pub helix_angle: Option<f32>,
    /// Initial ply phase, degrees.
    #[arg(long, allow_hyphen_values = true)]
    pub ply_phase: Option<f32>,
    /// Project the helix tilt out of the ply normal.
    #[arg(long)]
    pub orthogonalize_ply: bool,
    /// Yarn sliding strength in [0, 1).
    #[arg(long)]
    pub sliding: Option<f32>,
    /// Sliding noise wavelength, cells.
    #[arg(long)]
    pub sliding_wavelength: Option<f32>,
    /// Height-field scaling s_h.
    #[arg(long)]
    pub height_scale: Option<f32>,
    /// Flyaway density (kept fraction of fibre level lines), [0, 1].
    #[arg(long)]
    pub flyaway: Option<f32>,
    /// Flyaway length scale, cells.
    #[arg(long)]
    pub flyaway_length: Option<f32>,
    /// Seed of every noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u32,
}

fn load(arg: &str) -> anyhow::Result<(Draft, YarnParams)> {
    if let Some(p) = presets::by_name(arg) {
        let d = p.draft().context("preset pattern")?;
        return Ok((d, p.yarn_params()));
    }
    let d = fabric::load_draft(arg).with_context(|| format!("loading draft `{arg}`"))?;
    Ok((d, YarnParams::symmetric(presets::cotton_yarn())))
}

fn apply(s: &mut SystemParams, a: &MapsArgs, u_max_own: Option<f32>) {
    if let Some(w) = a.width {
        s.width = w;
        s.spacing = 1.0;
    }
    if let Some(u) = u_max_own.or(a.u_max) {
        s.u_max = u.to_radians();
    }
    if let Some(p) = a.psi {
        s.psi = p.to_radians();
    }
    if let Some(n) = a.plies {
        s.plies = n;
        s.ply_radius = None;
    }
    if let Some(v) = a.ply_phase {
        s.ply_phase = v.to_radians();
    }
    if let Some(k) = a.sliding {
        s.sliding = k;
    }
    if let Some(l) = a.sliding_wavelength {
        s.sliding_wavelength = l;
    }
    if let Some(h) = a.height_scale {
        s.height_scale = h;
    }
    let helix = a.helix_angle.or(if s.plies > 1 && a.plies.is_some() {
        Some(-25.0)
    } else {
        None
    });
    if let Some(t) = helix {
        *s = s.with_helix_angle(t.to_radians());
    }
}

/// Builds the parameters from the draft's defaults and the flags.
pub fn params(a: &MapsArgs, mut p: YarnParams) -> YarnParams {
    apply(&mut p.warp, a, a.u_max_warp);
    apply(&mut p.weft, a, a.u_max_weft);
    if let Some(d) = a.flyaway {
        p.flyaway.density = d;
    }
    if let Some(l) = a.flyaway_length {
        p.flyaway.length = l;
    }
    p.repeats_u = a.tiles;
    p.repeats_v = a.tiles;
    p.seed = a.seed;
    p.orthogonalize_ply |= a.orthogonalize_ply;
    p
}

fn save_png(path: &Path, size: u32, data: Vec<u8>, gray: bool) -> anyhow::Result<()> {
    if gray {
        image::GrayImage::from_raw(size, size, data)
            .context("image buffer")?
            .save(path)
    } else {
        image::RgbImage::from_raw(size, size, data)
            .context("image buffer")?
            .save(path)
    }
    .with_context(|| format!("writing {}", path.display()))
}

fn save_exr(path: &Path, size: u32, data: Vec<f32>) -> anyhow::Result<()> {
    image::Rgb32FImage::from_raw(size, size, data)
        .context("image buffer")?
        .save(path)
        .with_context(|| format!("writing {}", path.display()))
}

fn flat<V: Copy + Into<[f32; 3]>>(v: &[V]) -> Vec<f32> {
    v.iter().flat_map(|&c| c.into()).collect()
}

/// The files `run` may write under `-o`.
const OUTPUT_FILES: [&str; 10] = [
    "normal.png",
    "tangent.png",
    "height.png",
    "yarn_id.png",
    "flyaway.png",
    "normal.exr",
    "tangent.exr",
    "height.exr",
    "yarn_id.exr",
    "flyaway.exr",
];

/// Fails when `-o` is the input draft file or one of the maps would land on it.
fn check_outputs(a: &MapsArgs) -> anyhow::Result<()> {
    let input = Path::new(&a.draft);
    if !input.is_file() {
        return Ok(());
    }
    if super::outputs::same_file(&a.out, input) {
        bail!(
            "refusing to use the input draft {} as the output folder (-o)",
            input.display()
        );
    }
    let files: Vec<PathBuf> = OUTPUT_FILES.iter().map(|f| a.out.join(f)).collect();
    let outputs: Vec<super::outputs::Named> =
        files.iter().map(|p| ("a map", p.as_path())).collect();
    super::outputs::refuse_overwrite(&[("the input draft", input)], &outputs)
}

/// Runs the subcommand.
pub fn run(a: &MapsArgs) -> anyhow::Result<()> {
    if a.size == 0 || a.size > 16384 {
        bail!("--size must lie in 1..=16384, got {}", a.size);
    }
    check_outputs(a)?;
    let (draft, defaults) = load(&a.draft)?;
    let p = params(a, defaults);
    let model = WovenModel::new(&draft, &p).context("building the woven model")?;
    let maps = MicroMaps::render(&model, a.size as usize);
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let n = a.size;
    let o = |name: &str| a.out.join(name);
    save_png(&o("normal.png"), n, maps.normal_rgb8(), false)?;
    save_png(&o("tangent.png"), n, maps.tangent_rgb8(), false)?;
    save_png(&o("height.png"), n, maps.height_gray8(), true)?;
    save_png(&o("yarn_id.png"), n, maps.yarn_id_rgb8(), false)?;
    save_exr(&o("normal.exr"), n, flat(&maps.normal))?;
    save_exr(&o("tangent.exr"), n, flat(&maps.tangent))?;
    save_exr(
        &o("height.exr"),
        n,
        maps.height.iter().flat_map(|&h| [h, h, h]).collect(),
    )?;
    save_exr(&o("yarn_id.exr"), n, flat(&maps.yarn_id))?;
    if p.flyaway.density > 0.0 {
        save_png(&o("flyaway.png"), n, maps.flyaway_gray8(), true)?;
        let rgba: Vec<f32> = maps.flyaway.iter().flat_map(|f| f.to_array()).collect();
        image::Rgba32FImage::from_raw(n, n, rgba)
            .context("image buffer")?
            .save(o("flyaway.exr"))
            .context("writing flyaway.exr")?;
    }
    let (e, pk) = model.repeat();
    println!(
        "wrote normal, tangent, height and yarn_id maps ({n}x{n}, {e}x{pk} draft, {t}x{t} tiles) to {}",
        a.out.display(),
        t = a.tiles
    );
    Ok(())
}
