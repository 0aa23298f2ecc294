//! `fabricgen draft SPEC_OR_FILE [--png OUT.png] [--wif OUT.wif]`: prints a
//! weaving draft (one row per pick, last pick first so pick 0 is at the
//! bottom; `#` = warp on top, `.` = weft), its weaving-rules report and float
//! lengths, and optionally draws it as a PNG (warp/weft colours where known)
//! and writes it as WIF.
//!
//! SPEC_OR_FILE is a weave spec such as `"twill 2/2 Z"` or a `.wif` path
//! (see `fabric::load_draft`). WIF reader warnings go to stderr.

use anyhow::Context;
use fabric::rules::{self, Limits};
use fabric::{wif, Draft};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `fabricgen draft`.
#[derive(clap::Args)]
pub struct DraftArgs {
    /// A weave spec (`"twill 2/2 Z"`, `"satin 8/3"`) or a WIF file.
    pub spec_or_file: String,
    /// Draw the draft as a PNG image here.
    #[arg(long, value_name = "OUT.png")]
    pub png: Option<PathBuf>,
    /// Write the draft as a WIF file here.
    #[arg(long, value_name = "OUT.wif")]
    pub wif: Option<PathBuf>,
    /// Reduce the draft to its smallest exact repeat first.
    #[arg(long)]
    pub repeat: bool,
    /// Pixels per cell in the PNG.
    #[arg(long, default_value_t = 8)]
    pub scale: usize,
    /// Shafts on the loom, for the loomability rule.
    #[arg(long, default_value_t = 16)]
    pub shafts: usize,
    /// Treadles on the loom (default: a liftplan loom, no limit).
    #[arg(long)]
    pub treadles: Option<usize>,
    /// Largest repeat (ends and picks) to accept, e.g. 16 for the paper's target.
    #[arg(long)]
    pub max_repeat: Option<usize>,
    /// Longest allowed float, in threads.
    #[arg(long, default_value_t = 9)]
    pub max_float: usize,
}

fn load(arg: &str) -> anyhow::Result<Draft> {
    let path = Path::new(arg);
    let is_wif = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("wif"));
    if is_wif || path.is_file() {
        let w = wif::read_file(path).with_context(|| format!("reading {}", path.display()))?;
        for warning in &w.warnings {
            eprintln!("warning: {}: {warning}", path.display());
        }
        return w
            .drawdown()
            .with_context(|| format!("drawdown of {}", path.display()));
    }
    Ok(fabric::load_draft(arg)?)
}

fn list(v: impl Iterator<Item = usize>) -> String {
    v.map(|x| x.to_string()).collect::<Vec<_>>().join(" ")
}

/// Runs the subcommand.
pub fn run(args: &DraftArgs) -> anyhow::Result<()> {
    let input = Path::new(&args.spec_or_file);
    let inputs: Vec<super::outputs::Named> = if input.is_file() {
        vec![("the input draft", input)]
    } else {
        Vec::new()
    };
    let outputs: Vec<super::outputs::Named> = [("--png", &args.png), ("--wif", &args.wif)]
        .into_iter()
        .filter_map(|(what, p)| p.as_deref().map(|p| (what, p)))
        .collect();
    super::outputs::refuse_overwrite(&inputs, &outputs)?;
    let mut d = load(&args.spec_or_file)?;
    if args.repeat {
        d = d.reduce_to_repeat();
    }
    let mut out = String::new();
    report(&d, args, &mut out)?;
    // a closed pipe (`| head`) is not an error
    match std::io::Write::write_all(&mut std::io::stdout().lock(), out.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
        _ => {}
    }

    if let Some(png) = &args.png {
        let (w, h, px) = d.to_rgb8(args.scale);
        let img = image::RgbImage::from_raw(w as u32, h as u32, px).context("image buffer size")?;
        img.save(png)
            .with_context(|| format!("writing {}", png.display()))?;
        eprintln!("wrote {}", png.display());
    }
    if let Some(out) = &args.wif {
        wif::write_file(out, &d)?;
        eprintln!("wrote {}", out.display());
    }
    Ok(())
}

/// The text report: draft, rules, floats.
fn report(d: &Draft, args: &DraftArgs, o: &mut String) -> std::fmt::Result {
    match d.to_spec() {
        Some(s) => writeln!(o, "draft: {s}"),
        None => writeln!(o, "draft: {}", args.spec_or_file),
    }?;
    writeln!(
        o,
        "{} ends x {} picks (pick 0 at the bottom, # = warp up)",
        d.width, d.height
    )?;
    write!(o, "{}", d.to_text())?;

    let limits = Limits {
        max_float: args.max_float,
        shafts: args.shafts,
        treadles: args.treadles,
        max_repeat: args.max_repeat,
    };
    let r = rules::check_with(d, &limits);
    writeln!(o)?;
    writeln!(o, "rules: {}", if r.is_ok() { "ok" } else { "VIOLATED" })?;
    for v in &r.violations {
        writeln!(o, "  {v}")?;
    }
    writeln!(
        o,
        "balance: {:?} ({:.1}% warp up)",
        r.balance,
        100.0 * r.warp_fraction
    )?;
    writeln!(
        o,
        "shafts needed: {} (loom: {}), treadles needed: {}",
        r.shafts_needed, args.shafts, r.treadles_needed
    )?;
    writeln!(
        o,
        "minimal repeat: {} ends x {} picks",
        r.minimal_repeat.0, r.minimal_repeat.1
    )?;
    let lw = r.longest_warp_float;
    let lf = r.longest_weft_float;
    let side = |face: bool| if face { "face" } else { "back" };
    writeln!(
        o,
        "longest warp float: {} on the {} (end {}, from pick {})",
        lw.length,
        side(lw.face),
        lw.end,
        lw.pick
    )?;
    writeln!(
        o,
        "longest weft float: {} on the {} (pick {}, from end {})",
        lf.length,
        side(lf.face),
        lf.pick,
        lf.end
    )?;
    writeln!(
        o,
        "warp floats per end, face: {}",
        list(r.end_floats.iter().map(|f| f.face))
    )?;
    writeln!(
        o,
        "warp floats per end, back: {}",
        list(r.end_floats.iter().map(|f| f.back))
    )?;
    writeln!(
        o,
        "weft floats per pick, face: {}",
        list(r.pick_floats.iter().map(|f| f.face))
    )?;
    writeln!(
        o,
        "weft floats per pick, back: {}",
        list(r.pick_floats.iter().map(|f| f.back))
    )?;

    Ok(())
}
