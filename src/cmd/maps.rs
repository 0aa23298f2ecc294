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
//! The yarn flags are the woven model's parameter set
//! ([`fabric::woven::param_set`], the same names as the renderer's
//! `<bsdf type="fabric">`, `_` written `-`): `--NAME` for both systems,
//! `--warp-NAME` / `--weft-NAME` for one (`--width`, `--u-max`,
//! `--weft-u-max`, `--psi`, `--plies`, `--helix-angle`, `--ply-radius`,
//! `--ply-phase`, `--height-scale`, `--sliding`, `--sliding-wavelength`,
//! `--seed`, `--flyaway-density` (also `--flyaway`), `--flyaway-length`,
//! `--flyaway-width`, `--flyaway-theta-max`, `--orthogonalize-ply`). They
//! are laid over the preset's yarn, or, for a weave spec or WIF file, over
//! Irawan's cotton yarn (W 0.9, ψ −30°); `--plies` above 1 without
//! `--helix-angle` gives a −25° helix. `--tiles` sets `repeat_u` and `repeat_v`.
//!
//! Example: `fabricgen maps "basket 2" --plies 3 --size 512 -o out/basket`.

use anyhow::{bail, Context};
use clap::{Arg, ArgAction, ArgMatches, Command};
use fabric::woven::maps::MicroMaps;
use fabric::woven::param_set::{self, GlobalKey, Kind, Spec, SystemKey, Target, YarnSettings};
use fabric::woven::{presets, WovenModel, YarnParams};
use fabric::Draft;
use renderer::image::Image;
use renderer::math::Rgb;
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
    /// The yarn parameters (see the module docs).
    #[command(flatten)]
    pub yarn: YarnFlags,
}

/// The yarn parameter set as flags, generated from [`param_set`].
#[derive(Clone, Debug, Default)]
pub struct YarnFlags(pub YarnSettings);

/// The flag id of a parameter written `name`.
fn flag(name: &str) -> String {
    name.replace('_', "-")
}

/// The global parameters given as flags (`--tiles` stands for the repeats).
fn global_flags() -> impl Iterator<Item = &'static Spec<GlobalKey>> {
    param_set::GLOBAL
        .iter()
        .filter(|s| !matches!(s.key, GlobalKey::RepeatU | GlobalKey::RepeatV))
}

/// One flag of the set.
fn arg<K>(spec: &Spec<K>, name: String) -> Arg {
    let id = flag(&name);
    let mut help = match spec.range {
        Some(r) => format!("{} ({})", spec.meaning, r.expected),
        None => spec.meaning.to_string(),
    };
    for system in ["warp", "weft"] {
        if name.starts_with(&format!("{system}_")) {
            help += &format!("; {system} only");
        }
    }
    let a = Arg::new(id.clone()).long(id).help(help);
    match spec.kind {
        Kind::Bool => a.action(ArgAction::SetTrue),
        _ => a.value_name("VALUE").allow_hyphen_values(true),
    }
}

impl clap::Args for YarnFlags {
    fn augment_args(mut cmd: Command) -> Command {
        for s in param_set::SYSTEM {
            for t in Target::ALL {
                let mut a = arg(s, format!("{}{}", t.prefix(), s.name));
                if s.key == SystemKey::UMax && t != Target::Both {
                    // the flags' former names
                    a = a.alias(format!("u-max-{}", &t.prefix()[..4]));
                }
                cmd = cmd.arg(a);
            }
        }
        for s in global_flags() {
            let mut a = arg(s, s.name.to_string());
            if s.key == GlobalKey::FlyawayDensity {
                a = a.alias("flyaway");
            }
            cmd = cmd.arg(a);
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

/// A flag's value as a number of its kind, checked against its range.
fn value<K>(m: &ArgMatches, spec: &Spec<K>, name: &str) -> Result<Option<f64>, clap::Error> {
    let id = flag(name);
    if spec.kind == Kind::Bool {
        return Ok(m.get_flag(&id).then_some(1.0));
    }
    let Some(text) = m.get_one::<String>(&id) else {
        return Ok(None);
    };
    let bad = |why: &str| {
        clap::Error::raw(
            clap::error::ErrorKind::ValueValidation,
            format!("invalid value '{text}' for '--{id}': {why}\n"),
        )
    };
    let v: f64 = text.trim().parse().map_err(|_| bad("expected a number"))?;
    if !v.is_finite() || (spec.kind == Kind::Int && v.fract() != 0.0) {
        return Err(bad(match spec.kind {
            Kind::Int => "expected an integer",
            _ => "expected a finite number",
        }));
    }
    if let Some(r) = spec.range.filter(|r| !r.contains(v)) {
        return Err(bad(&format!("expected {}", r.expected)));
    }
    Ok(Some(v))
}

impl clap::FromArgMatches for YarnFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut s = YarnSettings::default();
        for spec in param_set::SYSTEM {
            for t in Target::ALL {
                if let Some(v) = value(m, spec, &format!("{}{}", t.prefix(), spec.name))? {
                    s.set(spec.key, t, v);
                }
            }
        }
        for spec in global_flags() {
            if let Some(v) = value(m, spec, spec.name)? {
                s.set_global(spec.key, v);
            }
        }
        Ok(Self(s))
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

fn load(arg: &str) -> anyhow::Result<(Draft, YarnParams)> {
    if let Some(p) = presets::by_name(arg) {
        let d = p.draft().context("preset pattern")?;
        return Ok((d, p.yarn_params()));
    }
    let d = fabric::load_draft(arg).with_context(|| format!("loading draft `{arg}`"))?;
    Ok((d, YarnParams::symmetric(presets::cotton_yarn())))
}

/// The model parameters: the flags laid over the draft's defaults.
pub fn params(a: &MapsArgs, base: YarnParams) -> YarnParams {
    let mut s = a.yarn.0.clone();
    // plies above 1 without an angle: a -25 degree helix, per system
    for t in [Target::Warp, Target::Weft] {
        let plies_given = s
            .get(SystemKey::Plies, t)
            .or(s.get(SystemKey::Plies, Target::Both));
        if plies_given.is_some_and(|n| n > 1.0) && s.resolved(SystemKey::HelixAngle, t).is_none() {
            s.set(SystemKey::HelixAngle, t, -25.0);
        }
    }
    s.set_global(GlobalKey::RepeatU, f64::from(a.tiles));
    s.set_global(GlobalKey::RepeatV, f64::from(a.tiles));
    s.apply(&base)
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

fn save_exr(path: &Path, size: u32, data: &[Rgb]) -> anyhow::Result<()> {
    let img = Image {
        width: size,
        height: size,
        pixels: data.to_vec(),
    };
    img.write(path)
        .with_context(|| format!("writing {}", path.display()))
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
    save_exr(&o("normal.exr"), n, &maps.normal)?;
    save_exr(&o("tangent.exr"), n, &maps.tangent)?;
    let height: Vec<Rgb> = maps.height.iter().map(|&h| Rgb::splat(h)).collect();
    save_exr(&o("height.exr"), n, &height)?;
    save_exr(&o("yarn_id.exr"), n, &maps.yarn_id)?;
    if p.flyaway.density > 0.0 {
        save_png(&o("flyaway.png"), n, maps.flyaway_gray8(), true)?;
        let rgba: Vec<[f32; 4]> = maps.flyaway.iter().map(|f| f.to_array()).collect();
        renderer::image::write_exr_rgba(&o("flyaway.exr"), n, n, &rgba)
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
